"""Planted submission: returns its path backwards (from qG to qI); its G cannot draw."""


class Graph:
    def num_vertices(self):
        return 2

    def draw(self, ax):
        raise NotImplementedError("draw is not written yet")


class CircularMobileRobotPathPlanning:
    def __init__(self, robot_radius, Xmax, Ymax, circular_obstacles):
        pass

    def plan(self, qI, qG):
        return Graph(), [(qG[0], qG[1]), (qI[0], qI[1])]
