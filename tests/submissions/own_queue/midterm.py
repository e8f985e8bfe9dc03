"""Planted submission: breadth-first search on a grid with its own queue.py (the course's
QueueBFS) while using the standard library's queue through concurrent.futures."""

import math
from concurrent.futures import ThreadPoolExecutor

import queue
from graph import Graph
from queue import QueueBFS

assert hasattr(queue, "QueueBFS"), "the submission's own queue.py must be the one imported"


def segment_distance(a, b, c):
    dx, dy = b[0] - a[0], b[1] - a[1]
    length_sq = dx * dx + dy * dy
    t = 0.0 if length_sq == 0 else max(0.0, min(1.0, ((c[0] - a[0]) * dx + (c[1] - a[1]) * dy) / length_sq))
    return math.hypot(a[0] + t * dx - c[0], a[1] + t * dy - c[1])


class CircularMobileRobotPathPlanning:
    def __init__(self, robot_radius, Xmax, Ymax, circular_obstacles):
        self.r, self.X, self.Y = robot_radius, Xmax, Ymax
        self.obstacles = [tuple(o) for o in circular_obstacles]

    def clear(self, a, b):
        return all(segment_distance(a, b, (x, y)) > self.r + ro + 1e-9 for x, y, ro in self.obstacles)

    def plan(self, qI, qG):
        start, goal = (qI[0], qI[1]), (qG[0], qG[1])
        G = Graph()
        h = min(self.X, self.Y) / 24
        nx, ny = int((self.X - 2 * self.r) / h), int((self.Y - 2 * self.r) / h)
        cells = {(i, j): (self.r + 1e-6 + i * h, self.r + 1e-6 + j * h) for i in range(nx + 1) for j in range(ny + 1)}
        # The standard library's queue at work (threads hand results back through it).
        with ThreadPoolExecutor(max_workers=2) as pool:
            seen = dict(zip(cells, pool.map(lambda c: self.clear(cells[c], cells[c]), cells)))
        free = [c for c in cells if seen[c]]
        starts = [c for c in free if self.clear(start, cells[c])]
        goals = {c for c in free if self.clear(cells[c], goal)}
        if self.clear(start, goal):
            G.add_vertex(start), G.add_vertex(goal)
            return G, [start, goal]
        frontier, parent = QueueBFS(), {}
        for c in sorted(starts, key=lambda c: math.dist(cells[c], start))[:1]:
            frontier.insert(c)
            parent[c] = None
        while len(frontier):
            c = frontier.pop()
            G.add_vertex(cells[c])
            if c in goals:
                chain = []
                while c is not None:
                    chain.append(cells[c])
                    c = parent[c]
                return G, [start, *reversed(chain), goal]
            for di in (-1, 0, 1):
                for dj in (-1, 0, 1):
                    n = (c[0] + di, c[1] + dj)
                    if n in seen and seen[n] and n not in parent and self.clear(cells[c], cells[n]):
                        parent[n] = c
                        frontier.insert(n)
        return G, []
