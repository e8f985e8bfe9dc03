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
from typing import Any

import numpy as np

from diskplan.complete.tangent_graph import TangentGraph
from diskplan.geometry.kernels import segment_offset_distance_sq
from diskplan.world.world import World
from diskplan.planning.planner import Planner
from diskplan.planning.result import PlannerResult, path_length
from diskplan.planning.termination import TerminationCondition

__all__ = ["CHECK_EVERY", "shortest_path", "ShortestPathPlanner"]


#: the termination condition is asked every this many expansions
CHECK_EVERY = 64
#: rounds of (more chords, smaller delta) before the edges next to a failure are banned
REFINE_ROUNDS = 24
#: searches (the first and those after banning edges) before giving up on a polyline
MAX_SEARCHES = 6
#: a polyline must clear every disk by this many ulps of the largest coordinate (see _PolylineChecker)
MARGIN_ULPS = 4.0
#: the largest chord angle (radians), whatever the length tolerance
MAX_CHORD_ANGLE = 1.0
#: chords one arc may add to its tolerance-driven count by halving chords near tight gaps
LOCAL_CHORDS = 256
#: chords in one polyline at most; the length tolerance may not ask for more
MAX_CHORDS = 50_000
#: a chord narrower than this (radians) is not halved further near a gap
MIN_CHORD_ANGLE = 1e-10
#: an arc widened by this (radians) on each side decides which neighbours limit delta
NEAR_ARC = 0.05
#: gaps narrower than this many polyline margins (_PolylineChecker.distance_margin) are closed
#: when the optimum passes one and its polyline fails (delta <= gap / 4 needs room above the margin)
GAP_MARGIN_FACTOR = 64.0


def shortest_path(
    world: World,
    start: tuple[float, float],
    goal: tuple[float, float],
    *,
    clearance: float,
    length_tolerance: float = 1e-3,
    termination: TerminationCondition | None = None,
) -> tuple[TangentGraph, list[tuple[float, float]], PlannerResult]:
    """The shortest free path from start to goal, as a strictly free polyline.

    Args:
        world: the robot, its box and the obstacles (:class:`diskplan.world.World`); the
            optimum is that of a robot of the planning radius R (r plus the margin).
        start, goal: validated free (x, y) positions in [R, X - R] x [R, Y - R] (walls allowed).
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
    start = (float(start[0]), float(start[1]))
    goal = (float(goal[0]), float(goal[1]))
    tolerance = float(length_tolerance)
    if not tolerance > 0.0:
        raise ValueError(f"length_tolerance must be positive, got {length_tolerance!r}")
    graph = TangentGraph(world, start, goal)
    details: dict[str, Any] = {}

    def result(solved: bool, reason: str, expansions: int, path: list, optimum: float | None) -> PlannerResult:
        details.update(circles_opened=graph.circles_opened, segments=len(graph.segments), arcs=len(graph.arcs), segment_tests=graph.segment_tests, disks_dropped=graph.disks["dropped"])
        return PlannerResult(solved, reason, expansions, time.perf_counter() - began, len(graph), path_length(path), "shortest", details, optimal_length=optimum)

    if start == goal:
        return graph, [start], result(True, "solved", 0, [start], 0.0)
    banned: set[tuple[int, int]] = set()
    expansions = 0
    checker = _PolylineChecker(world)
    infimum = None  # the first search's optimum: the infimum over free paths
    for search in range(MAX_SEARCHES):
        nodes, sweeps, optimum, spent, stop = _astar(graph, banned, termination, expansions)
        expansions = spent
        if nodes is None:
            if infimum is not None:
                details["optimal_length_unrealised"] = infimum
                if graph.gap_margin:
                    stop += f"; every path passes a gap narrower than {graph.gap_margin:.3g} (closed in this search: no polyline can keep the float margin there)"
            return graph, [], result(False, stop, expansions, [], None)
        if infimum is None:
            infimum = optimum
        path, bad_edges, info, stop = _free_polyline(graph, nodes, sweeps, optimum, clearance, tolerance, checker, start, goal, termination, expansions)
        details.update(info, searches=search + 1, searched_length=optimum)
        if path is not None:
            reason = "solved"
            length = path_length(path)
            if length > (1.0 + tolerance) * infimum:
                why = details.get("narrow_gaps_why", "the polyline could not be built near the optimum (edges next to its failures were banned)")
                details.update(tolerance_met=False, tolerance_note=f"path {length:.9g} > (1 + {tolerance:g}) * optimum {infimum:.9g}: {why}")
                reason = f"solved; the length tolerance {tolerance:g} is not met (details['tolerance_note'] says why)"
            return graph, path, result(True, reason, expansions, path, infimum)
        if stop is not None:
            details["optimal_length_unrealised"] = infimum
            return graph, [], result(False, stop, expansions, [], None)
        if not graph.gap_margin:
            margin = GAP_MARGIN_FACTOR * checker.distance_margin
            narrow = _narrow_gaps(graph, nodes, sweeps, margin)
            if narrow:
                # The optimum passes gaps no polyline can keep the checker's margin in: close
                # gaps that narrow and search again (the infimum stays the first optimum).
                details["narrow_gaps"] = narrow
                details["narrow_gaps_why"] = "the optimum passes " + ", ".join(f"a gap of {g:.3g} between {a} and {b}" for a, b, g in narrow) + f", narrower than {margin:.3g} (a returned polyline keeps {checker.distance_margin:.3g} from every disk, so that float checks agree); gaps that narrow were closed"
                graph = TangentGraph(world, start, goal, gap_margin=margin)
                banned = set()
                continue
        banned.update(bad_edges)
    details["optimal_length_unrealised"] = infimum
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
    """The test of a whole polyline: vertices in the closed box, every segment farther than
    R_k from every centre by more than the rounding of any float evaluation (MARGIN_ULPS
    ulps of the largest coordinate M): d^2 - R_k^2 > 2 R_k MARGIN_ULPS eps M. A segment it
    accepts is strictly free in exact arithmetic and under a float check done in absolute
    coordinates (as tests/exact_checker.py does); one grazing a disk by less is refused."""

    def __init__(self, world: World):
        obstacles, X, Y = world.obstacles, world.Xmax, world.Ymax
        (xmin, xmax), (ymin, ymax) = world.bounds
        self.bounds = (xmin, xmax, ymin, ymax)
        self.cx, self.cy = obstacles[:, 0].copy(), obstacles[:, 1].copy()
        R = world.grown_radii
        self.R2 = R**2
        M = max(abs(X), abs(Y), float((np.abs(obstacles[:, :2]).max(axis=1) + R).max()) if len(R) else 0.0)
        #: the least distance (beyond R_k) a segment keeps: MARGIN_ULPS ulps of M
        self.distance_margin = MARGIN_ULPS * float(np.finfo(float).eps) * M
        self.margin = 2.0 * self.distance_margin * R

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
                bad[s:e] = ~((segment_offset_distance_sq(fx, fy, dx, dy) - self.R2[None, :]) > self.margin[None, :]).all(axis=1)
        return bad_vertices, np.flatnonzero(bad)


def _narrow_gaps(graph: TangentGraph, nodes: list[int], sweeps: list, margin: float) -> list[tuple[str, str, float]]:
    """Gaps of width in (0, margin] the optimum passes: between consecutive circles turning
    opposite ways (an inner tangent runs through their gap) and between an arc's circle and
    a disk or wall facing it inside the arc. Rows (name, name, gap); disks are named by
    their obstacle rows; the gap is d - R_i - R_k (from Fractions for disk pairs)."""
    from fractions import Fraction

    elements, _ = _visits(graph, nodes, sweeps)
    src, ro, r = graph.disks["source"], graph.disks["ro"], Fraction(graph.r)

    def pair_gap(i, k):
        d2 = (Fraction(float(graph.cx[i])) - Fraction(float(graph.cx[k]))) ** 2 + (Fraction(float(graph.cy[i])) - Fraction(float(graph.cy[k]))) ** 2
        s = Fraction(float(ro[i])) + Fraction(float(ro[k])) + 2 * r
        return float((d2 - s * s) / (2 * s)) if s > 0 else math.inf

    found = []
    for a, b in zip(elements, elements[1:]):
        if a[0] == b[0] == "circle" and a[1] != b[1] and (a[2] > 0.0) != (b[2] > 0.0):
            g = pair_gap(a[1], b[1])
            if 0.0 < g <= margin:
                found.append((f"obstacle {min(src[a[1]], src[b[1]])}", f"obstacle {max(src[a[1]], src[b[1]])}", g))
    for el in elements:
        if el[0] != "circle":
            continue
        i, sweep, a0 = el[1], el[2], graph.angle[el[3]]
        R = float(graph.R[i])
        for nb in _neighbours(graph, i, margin):
            if nb[0] == "wall" and _arc_distance(_arc_angle(nb[1], a0, sweep), abs(sweep)) <= 1e-6 and 0.0 < nb[2] - R <= margin:
                found.append((f"obstacle {src[i]}", "a wall", nb[2] - R))
        dx, dy = graph.cx - graph.cx[i], graph.cy - graph.cy[i]
        for k in np.flatnonzero(np.hypot(dx, dy) - graph.R - R <= margin).tolist():
            if k == i:
                continue
            u = _arc_angle(math.atan2(float(dy[k]), float(dx[k])), a0, sweep)
            if _arc_distance(u, abs(sweep)) <= 1e-6:
                g = pair_gap(i, k)
                if 0.0 < g <= margin:
                    found.append((f"obstacle {min(src[i], src[k])}", f"obstacle {max(src[i], src[k])}", g))
    return list(dict.fromkeys(found))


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


def _free_polyline(graph, nodes, sweeps, optimum, clearance, tolerance, checker, start, goal, termination=None, expansions=0):
    """Turn the optimum into a strictly free polyline (see the module docs).

    Returns (path or None, graph edges to ban when None, details, reason to stop or None).
    The reason is set when refining must end for every search (the clock, or more than
    :data:`MAX_CHORDS` chords); the work is bounded by REFINE_ROUNDS builds of at most
    MAX_CHORDS chords each.
    """
    elements, edges = _visits(graph, nodes, sweeps)
    circles = [k for k, el in enumerate(elements) if el[0] == "circle"]
    scale = max(graph.bounds[1], graph.bounds[3], 1.0)
    theta_tol = min(math.sqrt(6.0 * tolerance), MAX_CHORD_ANGLE)
    delta = clearance if clearance > 0.0 else 1e-10 * scale
    # Neighbours each circle's polygon could reach (an upper bound: delta and chords only shrink).
    near = {}
    for k in circles:
        i = elements[k][1]
        R = float(graph.R[i])
        near[k] = _neighbours(graph, i, delta + (R + delta) * (1.0 / math.cos(0.5 * theta_tol) - 1.0))
    # delta: at most the clearance and a quarter of the gaps the path passes - only gaps near the
    # arcs (their windows meet the arc widened by NEAR_ARC) and between consecutive circles.
    for k in circles:
        el = elements[k]
        i = el[1]
        R = float(graph.R[i])
        a0, sweep = graph.angle[el[3]], el[2]
        reach = R + delta + (R + delta) * (1.0 / math.cos(0.5 * theta_tol) - 1.0)
        for nb in near[k]:
            gap = nb[2] - nb[3] - R if nb[0] == "disk" else nb[2] - R
            if gap > 0.0 and _arc_distance(_arc_angle(nb[1], a0, sweep), abs(sweep)) <= _window(nb, reach) + NEAR_ARC:
                delta = min(delta, 0.25 * gap)
    for a, b in zip(elements, elements[1:]):
        if a[0] == "circle" and b[0] == "circle" and a[1] != b[1]:
            i, j = a[1], b[1]
            gap = math.hypot(float(graph.cx[i] - graph.cx[j]), float(graph.cy[i] - graph.cy[j])) - float(graph.R[i]) - float(graph.R[j])
            if gap > 0.0:
                delta = min(delta, 0.25 * gap)
    theta = {k: theta_tol for k in circles}  # the largest chord angle per circle
    last_bad: list = []
    for _round in range(REFINE_ROUNDS):
        if termination is not None and _round:
            # asked with the expansions the search already had approved: only the clock stops here
            stop = termination.reason(expansions - expansions % CHECK_EVERY)
            if stop is not None:
                return None, set(), dict(delta=delta, refine_rounds=_round), stop
        points, owner = _build(graph, elements, delta, theta, near, start, goal)
        if points is None:
            delta *= 0.25
            continue
        if points == "too many":
            if last_bad:
                break  # refining a failure ran out of chords: ban the edges next to it
            return None, set(), dict(delta=delta, refine_rounds=_round + 1), f"the length tolerance {tolerance:g} needs more than {MAX_CHORDS} chords"
        if len(graph.disks["wall_contacts"]):
            points, owner = _bend_at_wall_contacts(points, owner, graph.disks["wall_contacts"], delta, tolerance)
        arr = np.array(points)
        bad_vertices, bad_segments = checker.failures(arr)
        length = float(np.hypot(*(arr[1:] - arr[:-1]).T).sum())
        if bad_vertices.size == 0 and bad_segments.size == 0:
            if length <= (1.0 + tolerance) * optimum:
                return [(float(q[0]), float(q[1])) for q in points], [], dict(delta=delta, chords=len(points) - 1, refine_rounds=_round + 1), None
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
    return None, ban, dict(delta=delta), None


def _neighbours(graph, i: int, reach: float) -> list[tuple]:
    """What circle i's grown polygon could meet: ("disk", direction, distance d, R_k) for the
    other disks with d - R_k - R_i < reach (overlapping ones too), ("wall", outward normal
    direction, distance from c_i to the wall line) for walls closer than R_i + reach."""
    cx, cy, R = float(graph.cx[i]), float(graph.cy[i]), float(graph.R[i])
    found = []
    if graph.n > 1:
        dx, dy = graph.cx - cx, graph.cy - cy
        d = np.hypot(dx, dy)
        for k in np.flatnonzero(d - graph.R - R < reach).tolist():
            if k != i and d[k] > 0.0:
                found.append(("disk", math.atan2(float(dy[k]), float(dx[k])), float(d[k]), float(graph.R[k])))
    xmin, xmax, ymin, ymax = graph.bounds
    for dist, direction in ((cx - xmin, math.pi), (xmax - cx, 0.0), (cy - ymin, -0.5 * math.pi), (ymax - cy, 0.5 * math.pi)):
        if dist - R < reach:
            found.append(("wall", direction, dist))
    return found


def _arc_angle(direction: float, a_in: float, sweep: float) -> float:
    """``direction`` as an arc parameter: the angle from a_in in the sense of sweep, in [0, 2 pi)."""
    u = (direction - a_in) if sweep >= 0.0 else (a_in - direction)
    return u % (2.0 * math.pi)


def _arc_distance(u: float, lo: float, hi: float | None = None) -> float:
    """Angular distance (radians, at most pi) from the arc parameter u to [lo, hi]; with one
    bound given, to [0, lo]."""
    if hi is None:
        lo, hi = 0.0, lo
    two_pi = 2.0 * math.pi
    a = (u - lo) % two_pi
    if a <= hi - lo:
        return 0.0
    return min(a - (hi - lo), (lo - u) % two_pi)


def _window(nb: tuple, reach: float, grow: float = 0.0) -> float:
    """Half-width (radians) of the directions from c_i in which the circle of radius ``reach``
    about c_i comes within ``grow`` of neighbour ``nb`` (pi: all of them; -1: none)."""
    if nb[0] == "wall":
        c = (nb[2] - grow) / reach
        return -1.0 if c > 1.0 and grow > 0.0 else math.acos(max(-1.0, min(1.0, c)))
    _, _, d, Rk = nb
    if grow > 0.0:
        # the circle against the disk grown by ``grow``
        c = (reach * reach + d * d - (Rk + grow) ** 2) / (2.0 * reach * d)
        return -1.0 if c > 1.0 else math.acos(max(-1.0, c))
    if Rk >= d:
        return math.pi
    if d * d - Rk * Rk <= reach * reach:
        return math.asin(Rk / d)
    return math.acos(max(-1.0, min(1.0, (reach * reach + d * d - Rk * Rk) / (2.0 * reach * d))))


def _clearance(nb: tuple, off: float, rho: float, rho_out: float) -> float:
    """Least distance from neighbour nb to the annular sector of radii [rho, rho_out] about c_i
    whose directions lie within ``off`` radians of nb's direction (negative: they meet).
    Rounding: a few ulps of the distances."""
    if nb[0] == "wall":
        return nb[2] - rho_out * math.cos(off) if off < 0.5 * math.pi else nb[2]
    _, _, d, Rk = nb
    p = d * math.cos(off) if off > 0.0 else d
    q = min(max(p, rho), rho_out)
    s = math.sin(0.5 * off)
    # |c_k - q u|^2 = (d - q)^2 + 4 d q sin^2(off / 2), without cancellation
    return math.sqrt((d - q) ** 2 + 4.0 * d * q * s * s) - Rk


def _tangent_angles(sweep_abs: float, step_cap: float, rho: float, nbs: list, u_of: list, limit: int):
    """Tangent-point parameters 0 = t_0 < ... < t_m = sweep_abs of the circumscribed polygon.

    Uniform chords of at most ``step_cap`` radians, split at the direction of every neighbour
    inside the arc (there a chord, not a vertex, faces the neighbour), then each chord halved
    while its tent (the annular sector [t_j, t_j+1] x [rho, rho / cos(half)]) comes closer to
    a neighbour than half the room the grown circle has there. The halving stops at
    MIN_CHORD_ANGLE or ``limit`` chords in all; the exact check decides what is left.
    """
    cuts = sorted({u for u in u_of if 0.0 < u < sweep_abs})
    bounds = [0.0] + cuts + [sweep_abs]
    ts = [0.0]
    for lo, hi in zip(bounds, bounds[1:]):
        count = max(1, math.ceil((hi - lo) / step_cap))
        step = (hi - lo) / count
        ts.extend(lo + m * step for m in range(1, count))
        ts.append(hi)
    if not nbs:
        return ts
    out = [0.0]
    stack = [(b, a) for a, b in zip(ts, ts[1:])][::-1]  # (hi, lo), next interval on top
    chords = len(ts) - 1
    while stack:
        hi, lo = stack.pop()
        if chords < limit and hi - lo > MIN_CHORD_ANGLE:
            rho_out = rho / math.cos(0.5 * (hi - lo))
            tight = False
            for nb, u in zip(nbs, u_of):
                off = _arc_distance(u, lo, hi)
                room = _clearance(nb, off, rho, rho)
                # room <= 0: the grown arc itself meets nb there; shorter chords cannot help
                if room > 0.0 and _clearance(nb, off, rho, rho_out) < 0.5 * room:
                    tight = True
                    break
            if tight:
                mid = 0.5 * (lo + hi)
                stack.append((hi, mid))
                stack.append((mid, lo))
                chords += 1
                continue
        out.append(hi)
    return out


def _build(graph, elements, delta, theta, near, start, goal):
    """The polyline for one delta and chord angles; (points, owner) where owner[s] lists the
    elements segment s belongs to. (None, None) when a grown tangent does not exist,
    ("too many", None) when the chord angles ask for more than MAX_CHORDS chords."""
    tangents = []
    for a, b in zip(elements, elements[1:]):
        t = _common_tangent(graph, a, b, delta)
        if t is None:
            return None, None
        tangents.append(t)
    arcs = []
    for k, el in enumerate(elements):
        if el[0] != "circle":
            continue
        i = el[1]
        cx, cy = float(graph.cx[i]), float(graph.cy[i])
        entry, leave = tangents[k - 1][1], tangents[k][0]
        a_in = math.atan2(entry[1] - cy, entry[0] - cx)
        a_out = math.atan2(leave[1] - cy, leave[0] - cx)
        change = ((a_out - graph.angle[el[4]]) - (a_in - graph.angle[el[3]]) + math.pi) % (2.0 * math.pi) - math.pi
        arcs.append((k, a_in, el[2] + change))
    if sum(math.ceil(abs(sweep) / theta[k]) for k, _, sweep in arcs) > MAX_CHORDS:
        return "too many", None
    budget = MAX_CHORDS
    points = [start]
    owner: list[list[int]] = []
    for k, a_in, sweep in arcs:
        el = elements[k]
        i = el[1]
        cx, cy, rho = float(graph.cx[i]), float(graph.cy[i]), float(graph.R[i]) + delta
        sign = 1.0 if sweep >= 0.0 else -1.0
        base = math.ceil(abs(sweep) / theta[k])
        limit = min(base + LOCAL_CHORDS, budget)
        # only neighbours closer than twice the largest bulge to the arc can make a tent tight
        # (a tent's clearance is at least the room minus the bulge)
        double_bulge = 2.0 * rho * (1.0 / math.cos(0.5 * min(theta[k], abs(sweep))) - 1.0)
        nbs, u_of = [], []
        for nb in near[k]:
            u = _arc_angle(nb[1], a_in, sweep)
            if _arc_distance(u, abs(sweep)) <= _window(nb, rho, double_bulge):
                nbs.append(nb)
                u_of.append(u)
        ts = _tangent_angles(abs(sweep), theta[k], rho, nbs, u_of, limit)
        budget -= len(ts) - 1
        owner.append([k - 1, k])  # the segment arriving at this circle
        for m in range(len(ts) - 1):
            half = 0.5 * (ts[m + 1] - ts[m])
            ang = a_in + sign * (ts[m] + half)
            radius = rho / math.cos(half)
            points.append((cx + radius * math.cos(ang), cy + radius * math.sin(ang)))
            if m:
                owner.append([k])
    owner.append([len(elements) - 2, len(elements) - 1])
    points.append(goal)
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


class ShortestPathPlanner(Planner):
    """:func:`shortest_path` behind the one planner interface (its G is the part of the
    tangent graph that was built). Draws no samples: ``seed`` and ``pr`` do not change it;
    ``max_iterations`` counts A* expansions."""

    name = "shortest"
    label = "shortest path"
    graph_label = "tangent graph built"
    summary = "exact shortest path on the tangent graph; complete: proves no path exists"
    samples = False
    options = ("length_tolerance", "clearance")

    def solve(self, start, goal, termination, rng):
        s = self.setup
        return shortest_path(s.world, start[:2], goal[:2], clearance=s.clearance, length_tolerance=s.length_tolerance, termination=termination)
