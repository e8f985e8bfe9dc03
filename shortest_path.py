"""The exact shortest path among disks (``algorithm="shortest"``) and a strictly free polyline of it.

:func:`shortest_path` searches the lazily built :class:`tangent_graph.TangentGraph` with A*
(Euclidean distance to the goal, consistent), so only the circles the search reaches are
opened. The optimum (a taut string of tangent segments and arcs, touching the circles) is
then turned into a polyline that is strictly free:

- keep the optimum's combinatorial structure (its circles, in order, with their turning
  sides) and rebuild it on the circles grown by a small ``delta`` (<= the clearance and a
  quarter of the gaps the path passes): each segment lies on a common tangent line of two
  grown circles, so it keeps ``delta`` from both;
- replace each arc by the polygon circumscribed about the grown circle: vertices at radius
  (R + delta) / cos(theta / 2), every chord tangent to the grown circle (its excess over the
  arc is about theta^2 / 12 relative; theta is chosen from the length tolerance);
- check the whole polyline with the exact segment test (strict, against every obstacle) and
  the box; where it fails, use more chords at the circles next to the failure and a smaller
  delta, and try again. A polyline that does not pass is never returned: after a few rounds
  the graph edges next to the failure are banned and the search runs again.
"""

from __future__ import annotations

import heapq
import math
import time
from typing import Any, Sequence

import numpy as np

from planning import PlannerResult, TerminationCondition, path_length
from tangent_graph import TangentGraph

__all__ = ["shortest_path", "CHECK_EVERY"]

#: the termination condition is asked every this many expansions
CHECK_EVERY = 64
#: rounds of (more chords, smaller delta) before the edges next to a failure are banned
REFINE_ROUNDS = 24
#: searches (the first and those after banning edges) before giving up on a polyline
MAX_SEARCHES = 6


def shortest_path(
    robot_radius: float,
    Xmax: float,
    Ymax: float,
    obstacles: np.ndarray,
    start: tuple[float, float],
    goal: tuple[float, float],
    *,
    clearance: float,
    length_tolerance: float = 1e-3,
    termination: TerminationCondition | None = None,
) -> tuple[TangentGraph, list[tuple[float, float]], PlannerResult]:
    """The shortest free path from start to goal, as a strictly free polyline.

    Args:
        robot_radius: r >= 0; Xmax, Ymax: the workspace [0, Xmax] x [0, Ymax].
        obstacles: (n, 3) array of (x, y, r_o) (:func:`obstacle.parse_circular_obstacles`).
        start, goal: validated free (x, y) positions in [r, X - r] x [r, Y - r] (walls allowed).
        clearance: a length; the polyline keeps at most this much margin from the circles
            it turns on (less where gaps are tighter).
        length_tolerance: len(p) <= (1 + length_tolerance) * optimal_length.
        termination: asked every :data:`CHECK_EVERY` expansions (None: no limit); started
            here if it was not.

    Returns:
        ``(G, p, result)``: the part of the tangent graph built (``G.draw(ax)``); the path as
        (x, y) float tuples with p[0] == start and p[-1] == goal exactly, every segment
        strictly free (exact test) - or [] when the search exhausts the graph (reason
        "search exhausted: ...") or a limit stops it (reason as the limit says);
        ``result.optimal_length`` is the optimum's length (None when unsolved).
    """
    began = time.perf_counter()
    if termination is not None and termination.started == 0.0:
        termination.start()
    r, X, Y = float(robot_radius), float(Xmax), float(Ymax)
    start = (float(start[0]), float(start[1]))
    goal = (float(goal[0]), float(goal[1]))
    tolerance = float(length_tolerance)
    if not tolerance > 0.0:
        raise ValueError(f"length_tolerance must be positive, got {length_tolerance!r}")
    graph = TangentGraph(r, X, Y, obstacles, start, goal)
    details: dict[str, Any] = {}

    def result(solved: bool, reason: str, expansions: int, path: list, optimum: float | None) -> PlannerResult:
        details.update(circles_opened=graph.circles_opened, segments=len(graph.segments), arcs=len(graph.arcs), segment_tests=graph.segment_tests, disks_dropped=graph.disks["dropped"])
        return PlannerResult(solved, reason, expansions, time.perf_counter() - began, len(graph), path_length(path), "shortest", details, optimal_length=optimum)

    if start == goal:
        return graph, [start], result(True, "solved", 0, [start], 0.0)
    banned: set[tuple[int, int]] = set()
    expansions = 0
    checker = _PolylineChecker(obstacles, r, X, Y)
    for search in range(MAX_SEARCHES):
        nodes, sweeps, optimum, spent, stop = _astar(graph, banned, termination, expansions)
        expansions = spent
        if nodes is None:
            return graph, [], result(False, stop, expansions, [], None)
        path, bad_edges, info = _free_polyline(graph, nodes, sweeps, optimum, clearance, tolerance, checker, start, goal)
        details.update(info, searches=search + 1)
        if path is not None:
            return graph, path, result(True, "solved", expansions, path, optimum)
        banned.update(bad_edges)
    details["optimal_length_unrealised"] = optimum
    return graph, [], result(False, "no strictly free polyline found near the optimum (degenerate tangencies)", expansions, [], None)


def _astar(graph: TangentGraph, banned: set, termination: TerminationCondition | None, expansions: int):
    """A* from START to GOAL; returns (nodes, sweeps, length, expansions, reason).

    ``sweeps[k]`` is the signed arc angle from nodes[k] to nodes[k + 1] (None for a segment).
    nodes is None when the search stops without the goal (reason says why).
    """
    inf = math.inf
    g: dict[int, float] = {TangentGraph.START: 0.0}
    parent: dict[int, tuple[int, float | None]] = {}
    closed: set[int] = set()
    h = graph.h
    heap = [(h[TangentGraph.START], 0.0, TangentGraph.START)]
    adjacency = graph.adjacency
    while heap:
        _, gu, u = heapq.heappop(heap)
        if u in closed:
            continue
        closed.add(u)
        if u == TangentGraph.GOAL:
            nodes, sweeps = [u], []
            while u != TangentGraph.START:
                u, sweep = parent[u]
                nodes.append(u)
                sweeps.append(sweep)
            return nodes[::-1], sweeps[::-1], gu, expansions, "solved"
        expansions += 1
        if termination is not None and expansions % CHECK_EVERY == 0:
            stop = termination.reason(expansions)
            if stop is not None:
                return None, None, None, expansions, stop
        graph.expand(u)
        for v, w, sweep in adjacency[u]:
            if v in closed or (banned and ((u, v) in banned or (v, u) in banned)):
                continue
            gv = gu + w
            if gv < g.get(v, inf):
                g[v] = gv
                parent[v] = (u, sweep)
                heapq.heappush(heap, (gv + h[v], gv, v))
    return None, None, None, expansions, f"search exhausted: the tangent graph has no path from qI to qG ({graph.circles_opened} circles opened)"


class _PolylineChecker:
    """The exact test of a whole polyline: vertices in the closed box, every segment
    strictly farther than R_k from every centre (floats, as DiskObstacleSet.segment_free)."""

    def __init__(self, obstacles: np.ndarray, r: float, X: float, Y: float):
        obstacles = np.asarray(obstacles, dtype=float).reshape(-1, 3)
        self.bounds = (r, X - r, r, Y - r)
        self.cx, self.cy = obstacles[:, 0].copy(), obstacles[:, 1].copy()
        self.R2 = (obstacles[:, 2] + r) ** 2

    def failures(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(bad vertex indices, bad segment indices) of the polyline ``points`` (m, 2)."""
        xmin, xmax, ymin, ymax = self.bounds
        px, py = points[:, 0], points[:, 1]
        bad_vertices = np.flatnonzero(~((xmin <= px) & (px <= xmax) & (ymin <= py) & (py <= ymax)))
        m = len(points) - 1
        bad = np.zeros(m, dtype=bool)
        n = len(self.R2)
        if n and m > 0:
            rows = max(1, (1 << 19) // n)
            for s in range(0, m, rows):
                e = min(s + rows, m)
                ax, ay = px[s:e, None], py[s:e, None]
                dx = px[s + 1 : e + 1, None] - ax
                dy = py[s + 1 : e + 1, None] - ay
                fx, fy = ax - self.cx[None, :], ay - self.cy[None, :]
                len_sq = dx * dx + dy * dy
                t = -(fx * dx + fy * dy) / np.where(len_sq > 0.0, len_sq, 1.0)
                t = np.minimum(np.maximum(t, 0.0), 1.0)
                ex, ey = fx + t * dx, fy + t * dy
                bad[s:e] = ~((ex * ex + ey * ey - self.R2[None, :]) > 0.0).all(axis=1)
        return bad_vertices, np.flatnonzero(bad)


def _visits(graph: TangentGraph, nodes: list[int], sweeps: list):
    """The optimum as elements: ('point', x, y, node, node) for start/goal and
    ('circle', i, sweep, entry node, exit node) for each run of arcs on one circle; and the
    graph edge arriving at each element (None for the start), for banning."""
    elements, edges = [], []
    k = 0
    while k < len(nodes):
        u = nodes[k]
        edges.append((nodes[k - 1], u) if k else None)
        i = graph.circle[u]
        if i < 0:
            elements.append(("point", graph.x[u], graph.y[u], u, u))
            k += 1
            continue
        total = 0.0
        while k < len(sweeps) and sweeps[k] is not None:
            total += sweeps[k]
            k += 1
        elements.append(("circle", i, total, u, nodes[k]))
        k += 1
    return elements, edges


def _common_tangent(graph: TangentGraph, a, b, grow: float):
    """The tangent line of the grown elements a, b of the same type as the optimum's.

    Returns the two tangent points ((x, y) on a, (x, y) on b) of the grown circles (a point
    stays a point), or None when the grown circles have no such tangent.
    """
    ta = (graph.x[a[4]], graph.y[a[4]])
    tb = (graph.x[b[3]], graph.y[b[3]])
    ex, ey = tb[0] - ta[0], tb[1] - ta[1]
    length = math.hypot(ex, ey)
    if length == 0.0:
        return None
    nx, ny = -ey / length, ex / length

    def centre(el, t):
        if el[0] == "point":
            return el[1], el[2], 0.0, 0.0
        i = el[1]
        cx, cy = float(graph.cx[i]), float(graph.cy[i])
        # side: the sign of <c - t, n>, the side of the line the disk lies on
        return cx, cy, float(graph.R[i]) + grow, math.copysign(1.0, (cx - t[0]) * nx + (cy - t[1]) * ny)

    ax, ay, ra, sa = centre(a, ta)
    bx, by, rb, sb = centre(b, tb)
    wx, wy = bx - ax, by - ay
    d = math.hypot(wx, wy)
    k = sb * rb - sa * ra  # <c_b - c_a, n'> for the new normal n'
    if d == 0.0 or abs(k) > d:
        return None
    beta = math.atan2(wy, wx)
    spread = math.acos(k / d)
    best = None
    for angle in (beta + spread, beta - spread):
        cx_, cy_ = math.cos(angle), math.sin(angle)
        closeness = cx_ * nx + cy_ * ny
        if best is None or closeness > best[0]:
            best = (closeness, cx_, cy_)
    _, mx, my = best
    return (ax - sa * ra * mx, ay - sa * ra * my), (bx - sb * rb * mx, by - sb * rb * my)


def _free_polyline(graph, nodes, sweeps, optimum, clearance, tolerance, checker, start, goal):
    """Turn the optimum into a strictly free polyline (see the module docs).

    Returns (path or None, graph edges to ban when None, details).
    """
    elements, edges = _visits(graph, nodes, sweeps)
    circles = [k for k, el in enumerate(elements) if el[0] == "circle"]
    scale = max(graph.bounds[1], graph.bounds[3], 1.0)
    # delta: at most the clearance and a quarter of the gaps next to the circles passed.
    delta = clearance if clearance > 0.0 else 1e-10 * scale
    if circles and graph.n > 1:
        for k in circles:
            i = elements[k][1]
            d = np.hypot(graph.cx - graph.cx[i], graph.cy - graph.cy[i]) - graph.R - graph.R[i]
            d[i] = np.inf
            d = d[d > 0.0]
            if d.size:
                delta = min(delta, 0.25 * float(d.min()))
    delta = max(delta, 1e-13 * scale)
    theta = {k: math.sqrt(6.0 * tolerance) for k in circles}  # chord angle per circle
    xmin, xmax, ymin, ymax = graph.bounds
    for k in circles:
        i = elements[k][1]
        cx, cy, R = float(graph.cx[i]), float(graph.cy[i]), float(graph.R[i])
        d = np.hypot(graph.cx - cx, graph.cy - cy) - graph.R - R
        d[i] = np.inf
        walls = np.array([cx - xmin, xmax - cx, cy - ymin, ymax - cy]) - R
        d = np.concatenate((d, walls))
        d = d[d > 0.0]
        if d.size:
            # the chord bulge R (1 / cos(theta / 2) - 1) ~ R theta^2 / 8 below half the gap
            theta[k] = min(theta[k], math.sqrt(4.0 * float(d.min()) / float(graph.R[i])))
    last_bad: list = []
    for _round in range(REFINE_ROUNDS):
        points, owner = _build(graph, elements, delta, theta, start, goal)
        if points is None:
            delta *= 0.25
            continue
        if len(graph.disks["wall_contacts"]):
            points, owner = _bend_at_wall_contacts(points, owner, graph.disks["wall_contacts"], delta, tolerance)
        arr = np.array(points)
        bad_vertices, bad_segments = checker.failures(arr)
        length = float(np.hypot(*(arr[1:] - arr[:-1]).T).sum())
        if bad_vertices.size == 0 and bad_segments.size == 0:
            if length <= (1.0 + tolerance) * optimum:
                return [(float(q[0]), float(q[1])) for q in points], [], dict(delta=delta, chords=len(points) - 1, refine_rounds=_round + 1)
            for k in circles:
                theta[k] *= 0.5
            continue
        touched = set()
        for v in bad_vertices.tolist():
            touched.update(owner[max(v - 1, 0)] + owner[min(v, len(owner) - 1)])
        for s in bad_segments.tolist():
            touched.update(owner[s])
        last_bad = sorted(touched)
        for k in touched:
            if k in theta:
                theta[k] *= 0.5
        delta = max(delta * 0.25, 1e-14 * scale)
    ban = set()
    for k in last_bad:
        if edges[k] is not None:
            ban.add(edges[k])
        if k + 1 < len(edges) and edges[k + 1] is not None:
            ban.add(edges[k + 1])
    return None, ban, dict(delta=delta)


def _build(graph, elements, delta, theta, start, goal):
    """The polyline for one delta and chord angles; (points, owner) where owner[s] lists the
    elements segment s belongs to. (None, None) when a grown tangent does not exist."""
    tangents = []
    for a, b in zip(elements, elements[1:]):
        t = _common_tangent(graph, a, b, delta)
        if t is None:
            return None, None
        tangents.append(t)
    points = [start]
    owner: list[list[int]] = []
    for k, el in enumerate(elements):
        if el[0] == "point":
            if k == len(elements) - 1:
                owner.append([k - 1, k])
                points.append(goal)
            continue
        i, sweep = el[1], el[2]
        cx, cy, rho = float(graph.cx[i]), float(graph.cy[i]), float(graph.R[i]) + delta
        entry = tangents[k - 1][1]
        leave = tangents[k][0]
        a_in = math.atan2(entry[1] - cy, entry[0] - cx)
        a_out = math.atan2(leave[1] - cy, leave[0] - cx)
        old_in = graph.angle[el[3]]
        old_out = graph.angle[el[4]]
        change = ((a_out - old_out) - (a_in - old_in) + math.pi) % (2.0 * math.pi) - math.pi
        sweep = sweep + change
        count = max(1, math.ceil(abs(sweep) / theta[k]))
        step = sweep / count
        radius = rho / math.cos(0.5 * step)
        owner.append([k - 1, k])  # the segment arriving at this circle
        for m in range(count):
            ang = a_in + (m + 0.5) * step
            points.append((cx + radius * math.cos(ang), cy + radius * math.sin(ang)))
            if m:
                owner.append([k])
    return points, owner


def _bend_at_wall_contacts(points, owner, contacts, delta, tolerance):
    """Bend every segment that runs along a wall through a point P where a disk touches the
    wall from outside (``contacts`` rows (px, py, nx, ny), from :func:`tangent_graph.prepare_disks`;
    the graph leaves those disks out): a vertex at P + offset * (nx, ny), the inward normal.

    That disk lies beyond the wall line and meets it only at P; the two new segments meet
    the wall line only at their old ends (not P), so they miss the disk whatever the offset.
    The offset is delta, at most tolerance / 2 times the distance from P to the nearer end
    (the detour, about offset^2 / (2 distance) per side, stays far below the tolerance);
    whether the bend clears the other disks the exact check of the polyline decides.
    Returns (points, owner) with the new vertices (owned as the segment they split).
    """
    out, out_owner = [points[0]], []
    for s in range(len(points) - 1):
        a, b = points[s], points[s + 1]
        bends = []
        for px, py, nx, ny in contacts.tolist():
            # along = the coordinate along the wall; across must equal the wall's on both ends
            if nx:
                on_wall, along, lo, hi = a[0] == px == b[0], py, a[1], b[1]
            else:
                on_wall, along, lo, hi = a[1] == py == b[1], px, a[0], b[0]
            if on_wall and min(lo, hi) < along < max(lo, hi):
                offset = min(delta, 0.5 * tolerance * min(abs(along - lo), abs(hi - along)))
                bends.append((abs(along - lo), (px + offset * nx, py + offset * ny)))
        for _, vertex in sorted(bends):
            out.append(vertex)
            out_owner.append(owner[s])
        out.append(b)
        out_owner.append(owner[s])
    return out, out_owner
