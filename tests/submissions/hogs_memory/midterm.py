"""Planted submission: asks for 16 GiB (the grader's memory cap makes that a MemoryError)."""


class CircularMobileRobotPathPlanning:
    def __init__(self, robot_radius, Xmax, Ymax, circular_obstacles):
        pass

    def plan(self, qI, qG):
        block = bytearray(16 << 30)
        return None, [block]
