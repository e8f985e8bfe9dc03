"""Planted submission: prints megabytes and raises; calls sys.exit; kills its own process."""

import os
import sys


class CircularMobileRobotPathPlanning:
    def __init__(self, robot_radius, Xmax, Ymax, circular_obstacles):
        self.n = len(circular_obstacles)

    def plan(self, qI, qG):
        if self.n == 2:
            print("x" * 3_000_000)
            return 1 / 0
        if self.n == 1:
            print("giving up")
            sys.exit(3)
        os._exit(7)
