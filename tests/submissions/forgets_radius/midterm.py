"""Planted submission: tests the straight line against the obstacles, forgetting the robot's radius."""

import math


def segment_distance(a, b, c):
    dx, dy = b[0] - a[0], b[1] - a[1]
    length_sq = dx * dx + dy * dy
    t = 0.0 if length_sq == 0 else max(0.0, min(1.0, ((c[0] - a[0]) * dx + (c[1] - a[1]) * dy) / length_sq))
    return math.hypot(a[0] + t * dx - c[0], a[1] + t * dy - c[1])


class CircularMobileRobotPathPlanning:
    def __init__(self, robot_radius, Xmax, Ymax, circular_obstacles):
        self.obstacles = [tuple(o) for o in circular_obstacles]

    def plan(self, qI, qG):
        a, b = (qI[0], qI[1]), (qG[0], qG[1])
        if all(segment_distance(a, b, (x, y)) > ro for x, y, ro in self.obstacles):
            return None, [a, b]
        return None, []
