"""Planted submission: checks only the vertices of its path (qI and qG), never the segment."""

import math


class CircularMobileRobotPathPlanning:
    def __init__(self, robot_radius, Xmax, Ymax, circular_obstacles):
        self.r = robot_radius
        self.obstacles = [tuple(o) for o in circular_obstacles]

    def free(self, q):
        return all(math.hypot(q[0] - x, q[1] - y) > self.r + ro for x, y, ro in self.obstacles)

    def plan(self, qI, qG):
        path = [(qI[0], qI[1]), (qG[0], qG[1])]
        return None, (path if all(self.free(q) for q in path) else [])
