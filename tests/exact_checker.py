"""An exact path checker written for the tests, independent of the package's code.

It shares nothing with geometry.py / obstacle.py: plain Python floats, one obstacle at a
time, the closest point of each segment by its own projection formula. A path is valid
iff it starts and ends at the given positions, every vertex lies in the closed box
[r, Xmax - r] x [r, Ymax - r], and every segment keeps a distance strictly greater than
r + r_o from every obstacle centre.
"""

from __future__ import annotations

import math


def _segment_point_distance(ax, ay, bx, by, px, py):
    dx, dy = bx - ax, by - ay
    length_sq = dx * dx + dy * dy
    if length_sq == 0.0:
        return math.hypot(px - ax, py - ay)
    t = ((px - ax) * dx + (py - ay) * dy) / length_sq
    t = 0.0 if t < 0.0 else 1.0 if t > 1.0 else t
    return math.hypot(px - (ax + t * dx), py - (ay + t * dy))


def _obstacle_xyr(o):
    if hasattr(o, "x"):
        return float(o.x), float(o.y), float(o.r)
    return float(o[0]), float(o[1]), float(o[2])


def path_violations(path, robot_radius, xmax, ymax, obstacles, q_start=None, q_goal=None):
    """A list of sentences, one per violation; empty when the path is valid."""
    problems = []
    if not path:
        return ["empty path"]
    if q_start is not None and (path[0][0] != q_start[0] or path[0][1] != q_start[1]):
        problems.append(f"path starts at {path[0]}, not at {tuple(q_start[:2])}")
    if q_goal is not None and (path[-1][0] != q_goal[0] or path[-1][1] != q_goal[1]):
        problems.append(f"path ends at {path[-1]}, not at {tuple(q_goal[:2])}")
    r = robot_radius
    for i, (x, y) in enumerate(path):
        if not (r <= x <= xmax - r and r <= y <= ymax - r):
            problems.append(f"vertex {i} ({x}, {y}) outside the box")
    obs = [_obstacle_xyr(o) for o in obstacles]
    for i in range(len(path) - 1):
        (ax, ay), (bx, by) = path[i], path[i + 1]
        for k, (ox, oy, orad) in enumerate(obs):
            d = _segment_point_distance(ax, ay, bx, by, ox, oy)
            if not d > r + orad:
                problems.append(f"segment {i} comes {d} from obstacle {k}, not more than {r + orad}")
    if len(path) == 1:
        (x, y) = path[0]
        for k, (ox, oy, orad) in enumerate(obs):
            if not math.hypot(x - ox, y - oy) > r + orad:
                problems.append(f"single vertex in collision with obstacle {k}")
    return problems


def is_valid_path(path, robot_radius, xmax, ymax, obstacles, q_start=None, q_goal=None):
    """True iff :func:`path_violations` finds nothing."""
    return not path_violations(path, robot_radius, xmax, ymax, obstacles, q_start, q_goal)


def path_type_problems(path):
    """Sentences for every way ``path`` is not a list of (x, y) tuples of plain Python floats."""
    if type(path) is not list:
        return [f"path is a {type(path).__name__}, not a list"]
    problems = []
    for i, q in enumerate(path):
        if type(q) is not tuple or len(q) != 2:
            problems.append(f"vertex {i} is {q!r}, not a 2-tuple")
            continue
        for axis, value in zip("xy", q):
            # type() is float, not isinstance: numpy.float64 is a float subclass.
            if type(value) is not float:
                problems.append(f"vertex {i} {axis} is a {type(value).__name__}, not a float")
            elif not math.isfinite(value):
                problems.append(f"vertex {i} {axis} = {value!r} is not finite")
    return problems


def segment_clearance(a, b, robot_radius, obstacles):
    """min over obstacles of (distance from segment a-b to the centre) - (r + r_o); inf if none.

    Positive iff the closed segment is collision-free; used to certify worlds the tests build.
    """
    best = math.inf
    for ox, oy, orad in (_obstacle_xyr(o) for o in obstacles):
        d = _segment_point_distance(float(a[0]), float(a[1]), float(b[0]), float(b[1]), ox, oy)
        best = min(best, d - (robot_radius + orad))
    return best


def point_clearance(q, robot_radius, obstacles):
    """min over obstacles of |q - centre| - (r + r_o); positive iff the centre position q is free."""
    return segment_clearance(q, q, robot_radius, obstacles)
