"""Planted submission: a correct planner that returns numpy arrays: the straight line, or a
detour through one waypoint of a grid; an empty (0, 2) array when it finds nothing."""

import numpy as np


def segment_clear(a, b, centres, reach):
    d = b - a
    length_sq = float(d @ d)
    t = np.zeros(len(centres)) if length_sq == 0 else np.clip(((centres - a) @ d) / length_sq, 0.0, 1.0)
    nearest = a + t[:, None] * d
    return bool(np.all(np.hypot(*(nearest - centres).T) > reach + 1e-9))


class Graph:
    def __init__(self, points):
        self.points = np.asarray(points, dtype=float).reshape(-1, 2)

    def num_vertices(self):
        return len(self.points)

    def draw(self, ax):
        ax.plot(self.points[:, 0], self.points[:, 1], ".", color="0.5")


class CircularMobileRobotPathPlanning:
    def __init__(self, robot_radius, Xmax, Ymax, circular_obstacles):
        self.r, self.X, self.Y = robot_radius, Xmax, Ymax
        obstacles = np.asarray(circular_obstacles, dtype=float).reshape(-1, 3)
        self.centres, self.reach = obstacles[:, :2], obstacles[:, 2] + robot_radius

    def plan(self, qI, qG):
        a, b = np.array(qI[:2], dtype=float), np.array(qG[:2], dtype=float)
        if segment_clear(a, b, self.centres, self.reach):
            return Graph([a, b]), np.array([a, b])
        xs = np.linspace(self.r + 1e-6, self.X - self.r - 1e-6, 25)
        ys = np.linspace(self.r + 1e-6, self.Y - self.r - 1e-6, 25)
        tried = []
        for x in xs:
            for y in ys:
                w = np.array([x, y])
                tried.append(w)
                if segment_clear(a, w, self.centres, self.reach) and segment_clear(w, b, self.centres, self.reach):
                    return Graph(tried), np.array([a, w, b])
        return Graph(tried), np.empty((0, 2))
