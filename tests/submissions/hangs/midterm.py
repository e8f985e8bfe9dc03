"""Planted submission: loops forever on worlds with two obstacles, says "no path" on others."""


class CircularMobileRobotPathPlanning:
    def __init__(self, robot_radius, Xmax, Ymax, circular_obstacles):
        self.n = len(circular_obstacles)

    def plan(self, qI, qG):
        while self.n == 2:
            pass
        return None, []
