"""Independent oracles for complete planning: is there a path, how short is the shortest, is a
"no path" certificate right.

Written for the tests only: plain Python, numpy and fractions, nothing imported from the
package (geometry.py, obstacle.py, barrier.py ...), so that a shared mistake cannot hide.
Notation as in docs: R_k = r + r_o,k, D_k the closed C-space disk of radius R_k around c_k,
B = [r, Xmax - r] x [r, Ymax - r] (closed), F = B minus the union of the D_k (free),
E = (plane minus B) union the D_k (forbidden). Floats are rationals; every predicate whose
answer could flip on rounding is settled in ``fractions.Fraction`` arithmetic.

- :func:`flood_fill_decision`: True / False / None by grid cells, sound both ways.
- :func:`brute_force_shortest_length`: the O(n^3) tangent graph and Dijkstra.
- :func:`certificate_problems`: an exact check of a barrier certificate.
"""

from __future__ import annotations

import heapq
import math
from fractions import Fraction
from numbers import Integral

import numpy as np

__all__ = [
    "WALLS",
    "flood_fill_decision",
    "brute_force_shortest_length",
    "certificate_problems",
    "exact_point_free",
    "exact_segment_free",
]

WALLS = ("left", "right", "bottom", "top")
#: consecutive walls of a chain must be adjacent sides of the box
_ADJACENT_WALLS = {frozenset(p) for p in (("left", "bottom"), ("bottom", "right"), ("right", "top"), ("top", "left"))}
#: float filters: a float answer farther than this (times the world's coordinate scale) from
#: the borderline is trusted; rounding errors of the float formulas are ~1e-15 of that scale
_FILTER = 1e-9


# ------------------------------------------------------------------------ exact primitives
def _xyr(o) -> tuple[float, float, float]:
    if hasattr(o, "x"):
        return float(o.x), float(o.y), float(o.r)
    return float(o[0]), float(o[1]), float(o[2])


def _world_scale(X, Y, obs, *points) -> float:
    """An upper bound of the coordinates' size, for the float filters' margins."""
    s = max(1e-300, abs(X), abs(Y))
    for x, y, ro in obs:
        s = max(s, abs(x) + ro, abs(y) + ro)
    for p in points:
        s = max(s, abs(p[0]), abs(p[1]))
    return s


def _segment_distance_float(ax, ay, bx, by, px, py) -> float:
    dx, dy = bx - ax, by - ay
    length_sq = dx * dx + dy * dy
    if length_sq == 0.0:
        return math.hypot(px - ax, py - ay)
    t = ((px - ax) * dx + (py - ay) * dy) / length_sq
    t = 0.0 if t < 0.0 else 1.0 if t > 1.0 else t
    return math.hypot(px - (ax + t * dx), py - (ay + t * dy))


def _segment_distance_sq_exact(ax, ay, bx, by, px, py) -> Fraction:
    ax, ay, bx, by, px, py = map(Fraction, (ax, ay, bx, by, px, py))
    dx, dy = bx - ax, by - ay
    length_sq = dx * dx + dy * dy
    if length_sq == 0:
        return (px - ax) ** 2 + (py - ay) ** 2
    t = ((px - ax) * dx + (py - ay) * dy) / length_sq
    t = min(max(t, Fraction(0)), Fraction(1))
    return (px - ax - t * dx) ** 2 + (py - ay - t * dy) ** 2


def _segment_vs_disk(a, b, cx, cy, R_float, R_exact, margin) -> int:
    """Sign of (distance from segment a-b to (cx, cy)) - R, exactly (float filter first)."""
    d = _segment_distance_float(a[0], a[1], b[0], b[1], cx, cy)
    if d > R_float + margin:
        return 1
    if d < R_float - margin:
        return -1
    d2 = _segment_distance_sq_exact(a[0], a[1], b[0], b[1], cx, cy)
    R2 = R_exact * R_exact
    return (d2 > R2) - (d2 < R2)


def _reach(r, ro) -> Fraction:
    return Fraction(r) + Fraction(ro)


def exact_segment_free(a, b, r, X, Y, obstacles) -> bool:
    """Whether the closed segment a-b lies in F: end points in B and every point farther than
    R_k from every centre, decided exactly."""
    r, X, Y = float(r), float(X), float(Y)
    obs = [_xyr(o) for o in obstacles]
    Qr = Fraction(r)
    for q in (a, b):
        qx, qy = Fraction(float(q[0])), Fraction(float(q[1]))
        if not (Qr <= qx <= Fraction(X) - Qr and Qr <= qy <= Fraction(Y) - Qr):
            return False
    margin = _FILTER * _world_scale(X, Y, obs, a, b)
    a = (float(a[0]), float(a[1]))
    b = (float(b[0]), float(b[1]))
    return all(_segment_vs_disk(a, b, x, y, r + ro, _reach(r, ro), margin) > 0 for x, y, ro in obs)


def exact_point_free(q, r, X, Y, obstacles) -> bool:
    """Whether the point q lies in F, decided exactly."""
    return exact_segment_free(q, q, r, X, Y, obstacles)


def _check_query(r, X, Y, obstacles, qI, qG):
    for name, q in (("qI", qI), ("qG", qG)):
        if not exact_point_free(q, r, X, Y, obstacles):
            raise ValueError(f"oracle input: {name} = {tuple(q)} is not a free position")


# ------------------------------------------------------------------------- flood fill
def _grid_edges(low: float, high_exact: Fraction, n: int) -> np.ndarray:
    """n + 1 float cell edges from ``low`` (exact) to a float >= ``high_exact``: the cells
    [e_i, e_(i+1)] share their edges exactly, so their union covers [low, high] entirely."""
    high = float(high_exact)
    while Fraction(high) < high_exact:
        high = math.nextafter(high, math.inf)
    edges = low + (high - low) * (np.arange(n + 1) / n)
    edges[0], edges[-1] = low, high
    return edges


class _Components:
    """Connected components of the True cells of a boolean grid under 8-neighbourhood.

    Runs of True cells along axis 1, then a union-find over runs of neighbouring rows
    that overlap or touch diagonally (start <= other end + 1 both ways)."""

    def __init__(self, allowed: np.ndarray):
        nx, ny = allowed.shape
        padded = np.zeros((nx, ny + 2), dtype=np.int8)
        padded[:, 1:-1] = allowed
        step = np.diff(padded, axis=1)
        rows, self.starts = np.nonzero(step == 1)
        _, ends = np.nonzero(step == -1)  # row-major: the k-th end closes the k-th start
        self.ends = ends - 1
        self.row_offsets = np.searchsorted(rows, np.arange(nx + 1))
        self.parent = list(range(len(rows)))
        starts, last = self.starts.tolist(), self.ends.tolist()
        offsets = self.row_offsets.tolist()
        for i in range(nx - 1):
            p, p_end = offsets[i], offsets[i + 1]
            q, q_end = offsets[i + 1], offsets[i + 2]
            while p < p_end and q < q_end:
                if starts[p] <= last[q] + 1 and starts[q] <= last[p] + 1:
                    self._union(p, q)
                if last[p] < last[q]:
                    p += 1
                else:
                    q += 1

    def _find(self, a: int) -> int:
        parent = self.parent
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    def _union(self, a: int, b: int) -> None:
        a, b = self._find(a), self._find(b)
        if a != b:
            self.parent[max(a, b)] = min(a, b)

    def label(self, i: int, j: int) -> int | None:
        """The component of cell (i, j), None when the cell is not True."""
        lo, hi = int(self.row_offsets[i]), int(self.row_offsets[i + 1])
        k = lo + int(np.searchsorted(self.starts[lo:hi], j, side="right")) - 1
        if k < lo or self.ends[k] < j:
            return None
        return self._find(k)


def _cells_containing(edges: np.ndarray, value: float) -> list[int]:
    """Indices i of the cells [e_i, e_(i+1)] that contain ``value`` (one, or two on an edge)."""
    n = len(edges) - 1
    i = int(np.searchsorted(edges, value, side="right")) - 1
    out = [k for k in (i - 1, i) if 0 <= k < n and edges[k] <= value <= edges[k + 1]]
    return out


def _flood_fill_at(r, X, Y, obs, qI, qG, n_long: int, margin: float):
    W, H = X - 2 * r, Y - 2 * r
    h = max(W, H) / n_long
    nx, ny = max(1, math.ceil(W / h)), max(1, math.ceil(H / h))
    ex = _grid_edges(r, Fraction(X) - Fraction(r), nx)
    ey = _grid_edges(r, Fraction(Y) - Fraction(r), ny)
    free = np.ones((nx, ny), dtype=bool)
    blocked = np.zeros((nx, ny), dtype=bool)
    for x, y, ro in obs:
        R = r + ro
        # Nearest point of each closed cell to the centre: the clamp of the centre (exact).
        dx = np.maximum(np.maximum(ex[:-1] - x, 0.0), x - ex[1:])
        dy = np.maximum(np.maximum(ey[:-1] - y, 0.0), y - ey[1:])
        d2 = dx[:, None] ** 2 + dy[None, :] ** 2
        free &= d2 > (R + margin) ** 2
        if R > margin:
            # Every corner inside the disk (it is convex) => the whole cell is.
            cx2 = (ex - x) ** 2
            cy2 = (ey - y) ** 2
            inside = cx2[:, None] + cy2[None, :] < (R - margin) ** 2
            blocked |= inside[:-1, :-1] & inside[1:, :-1] & inside[:-1, 1:] & inside[1:, 1:]
    # Connected: qI and qG see (by an exactly free segment) free cells of one component.
    free_parts = _Components(free)
    access = []
    for q in (qI, qG):
        reached = set()
        ci, cj = _cells_containing(ex, q[0])[0], _cells_containing(ey, q[1])[0]
        candidates = [
            (math.hypot(0.5 * (ex[i] + ex[i + 1]) - q[0], 0.5 * (ey[j] + ey[j + 1]) - q[1]), i, j)
            for i in range(max(0, ci - 3), min(nx, ci + 4))
            for j in range(max(0, cj - 3), min(ny, cj + 4))
            if free[i, j]
        ]
        for _, i, j in sorted(candidates)[:12]:
            part = free_parts.label(i, j)
            if part in reached:
                continue
            centre = (0.5 * (ex[i] + ex[i + 1]), 0.5 * (ey[j] + ey[j + 1]))
            if exact_segment_free(q, centre, r, X, Y, obs):
                reached.add(part)
        access.append(reached)
    if access[0] & access[1]:
        return True
    # Separated: no 8-connected chain of not-blocked cells joins a cell holding qI to one
    # holding qG (a free path would visit only not-blocked cells, each meeting the next).
    open_parts = _Components(~blocked)
    start = {open_parts.label(i, j) for i in _cells_containing(ex, qI[0]) for j in _cells_containing(ey, qI[1])}
    goal = {open_parts.label(i, j) for i in _cells_containing(ex, qG[0]) for j in _cells_containing(ey, qG[1])}
    if not (start & goal):
        return False
    return None


def flood_fill_decision(r, X, Y, obstacles, qI, qG, cells: int = 512):
    """Whether qI and qG are connected in F, decided on grids of cells, or None.

    The C-space box B is cut into square-ish closed cells, ``32, 64, ...`` up to ``cells``
    along its longer side, until one grid decides. Float cell edges share their values, the
    first is r exactly and the last the first float >= Xmax - r, so the cells cover B.

    - True (certainly connected): a cell is *free* when its nearest point to every centre is
      farther than R_k + margin: the closed cell lies in F (the part of it inside B; the
      last cells may stick out of B by less than an ulp). 8-neighbouring free cells share
      a point, so a connected set of free cells is a connected subset of F. qI (and qG) is
      joined to a free cell's centre by a segment that :func:`exact_segment_free` accepts;
      if both reach one component, a free path exists.
    - False (certainly separated): a cell is *blocked* when its four corners lie inside one
      disk D_k by more than the margin: by convexity the closed cell lies in D_k, hence in E.
      A free path from qI to qG meets only not-blocked cells, and the cells it meets, in
      order, each share a point with the next, so they are 8-neighbours: all in one
      component of not-blocked cells. If no cell containing qI is in a component with a
      cell containing qG, no free path exists.
    - None: neither, at every resolution (a passage or a closure narrower than the cells,
      e.g. an exactly touching pair).

    margin = 1e-9 times the world's coordinate scale, a million times the float formulas'
    rounding error, so the floats' cell tests are sound.

    Returns:
        True, False or None.
    """
    r, X, Y = float(r), float(X), float(Y)
    obs = [_xyr(o) for o in obstacles]
    qI = (float(qI[0]), float(qI[1]))
    qG = (float(qG[0]), float(qG[1]))
    _check_query(r, X, Y, obs, qI, qG)
    if exact_segment_free(qI, qG, r, X, Y, obs):
        return True
    margin = _FILTER * _world_scale(X, Y, obs, qI, qG)
    n = 32
    while True:
        answer = _flood_fill_at(r, X, Y, obs, qI, qG, min(n, cells), margin)
        if answer is not None or n >= cells:
            return answer
        n *= 2


# ----------------------------------------------------------------------- tangent graph
class _Circle:
    """A C-space circle: centre (x, y), radius R as a float and as the exact rational."""

    __slots__ = ("x", "y", "R", "exact")

    def __init__(self, x: float, y: float, R_exact: Fraction):
        self.x, self.y, self.exact = x, y, R_exact
        self.R = float(R_exact)


def _prepared_circles(r, X, Y, obs, bridge_radius) -> list[_Circle]:
    """The C-space disks with every disk inside another dropped (coincident: one kept), plus a
    tiny *bridge* disk on every point where two disks touch exactly, or a disk touches a
    wall of B from inside exactly (all decided in rationals).

    Dropping contained disks leaves the forbidden set E as it is. A touching point p is
    in the closure of F but no free path passes it; the bridge (radius ``bridge_radius``)
    overlaps both disks by far more than rounding, so the float tangent graph cannot pass
    either. It removes from F only points within that radius of p, in the cusps beside p,
    which a shortest path from a start and goal farther from p never comes near (it would
    have to turn back there)."""
    disks = [(Fraction(x), Fraction(y), _reach(r, ro), x, y) for x, y, ro in obs]
    keep = []
    for k, (xk, yk, Rk, _, _) in enumerate(disks):
        contained = False
        for m, (xm, ym, Rm, _, _) in enumerate(disks):
            if m == k or Rm < Rk:
                continue
            d2 = (xk - xm) ** 2 + (yk - ym) ** 2
            if d2 <= (Rm - Rk) ** 2 and (Rm > Rk or d2 > 0 or m < k):
                contained = True  # D_k inside D_m (equal disks: keep the first)
                break
        if not contained:
            keep.append(disks[k])
    circles = [_Circle(fx, fy, R) for _, _, R, fx, fy in keep]
    bridge = Fraction(bridge_radius)
    Qr = Fraction(r)
    for a in range(len(keep)):
        xa, ya, Ra, fxa, fya = keep[a]
        for b in range(a + 1, len(keep)):
            xb, yb, Rb, fxb, fyb = keep[b]
            if (xa - xb) ** 2 + (ya - yb) ** 2 == (Ra + Rb) ** 2:
                t = Ra / (Ra + Rb)
                circles.append(_Circle(float(xa + t * (xb - xa)), float(ya + t * (yb - ya)), bridge))
        # Inner tangency with a wall line: the disk's extreme point on the wall.
        if xa - Ra == Qr:
            circles.append(_Circle(r, fya, bridge))
        if xa + Ra == Fraction(X) - Qr:
            circles.append(_Circle(X - r, fya, bridge))
        if ya - Ra == Qr:
            circles.append(_Circle(fxa, r, bridge))
        if ya + Ra == Fraction(Y) - Qr:
            circles.append(_Circle(fxa, Y - r, bridge))
    return circles


def _angle_gap(a: float, b: float) -> float:
    """|a - b| as angles, in [0, pi]."""
    return abs((a - b + math.pi) % (2 * math.pi) - math.pi)


def _blocked_intervals(i: int, circles: list[_Circle], r, X, Y) -> list[tuple[float, float]]:
    """(centre angle, half-width) of the closed arcs of circle i inside another disk or
    outside B; a half-width of 0 is a single touching point and still blocks."""
    c = circles[i]
    out = []
    for k, o in enumerate(circles):
        if k == i:
            continue
        dx, dy = Fraction(o.x) - Fraction(c.x), Fraction(o.y) - Fraction(c.y)
        d2 = dx * dx + dy * dy
        if d2 <= (o.exact - c.exact) ** 2:
            if o.exact >= c.exact:
                out.append((0.0, math.pi))  # inside D_o: all blocked (only a bridge can be)
            continue  # D_o inside D_c: it changes nothing on circle c
        if d2 <= (c.exact + o.exact) ** 2:
            # Law of cosines in the half-angle form, accurate for a tiny disk (a bridge):
            # sin^2(w / 2) = (R_o - d + R)(R_o + d - R) / (4 R d).
            d = math.hypot(o.x - c.x, o.y - c.y)
            s2 = (o.R - d + c.R) * (o.R + d - c.R) / (4 * c.R * d)
            out.append((math.atan2(o.y - c.y, o.x - c.x), 2 * math.asin(math.sqrt(min(1.0, max(0.0, s2))))))
    Qr = Fraction(r)
    # Signed distance from the centre to each wall line, positive inside B.
    for angle, inside in (
        (math.pi, Fraction(c.x) - Qr),
        (0.0, Fraction(X) - Qr - Fraction(c.x)),
        (-0.5 * math.pi, Fraction(c.y) - Qr),
        (0.5 * math.pi, Fraction(Y) - Qr - Fraction(c.y)),
    ):
        if inside <= c.exact:
            out.append((angle, math.acos(min(1.0, max(-1.0, float(inside) / c.R)))))
    return out


def brute_force_shortest_length(r, X, Y, obstacles, qI, qG, bridge: float = 1e-9) -> float:
    """The length of the shortest path from qI to qG in F (the infimum over free paths), or
    inf when there is none, by the full tangent graph and Dijkstra.

    Graph: qI, qG and tangent points on the C-space circles (after
    :func:`_prepared_circles`: contained disks dropped, touching points bridged). Segments:
    qI-qG, the two tangents from qI and from qG to each circle, the two outer and two inner
    bitangents of each pair (inner ones when the disks are apart). A segment is kept when its
    end points are nodes and its exact distance to every other centre is >= R_k (grazing a
    circle is a limit of free paths; touching points are bridged). Arcs join angularly
    consecutive nodes of one circle unless a blocked interval (another disk, a wall) meets
    the arc; a node inside a blocked interval is no node. O(n^2) segments, each tested
    against n disks.

    ``bridge``: the bridges' radius as a fraction of the world's scale. Tangent points are
    float constructions (rounded to ~1e-16 relative); the length is good to ~1e-14 relative.
    """
    r, X, Y = float(r), float(X), float(Y)
    obs = [_xyr(o) for o in obstacles]
    qI = (float(qI[0]), float(qI[1]))
    qG = (float(qG[0]), float(qG[1]))
    _check_query(r, X, Y, obs, qI, qG)
    if qI == qG:
        return 0.0
    if exact_segment_free(qI, qG, r, X, Y, obs):
        return math.dist(qI, qG)
    scale = _world_scale(X, Y, obs, qI, qG)
    margin = _FILTER * scale
    circles = _prepared_circles(r, X, Y, obs, bridge * scale)
    blocked = [_blocked_intervals(i, circles, r, X, Y) for i in range(len(circles))]

    # Nodes: 0 = qI, 1 = qG, then (circle, angle, point); a node id per (circle, angle) kept.
    points: list[tuple[float, float]] = [qI, qG]
    node_circle: list[int] = [-1, -1]
    node_angle: list[float] = [0.0, 0.0]

    def node(i: int, angle: float) -> int | None:
        if any(_angle_gap(angle, centre) <= half for centre, half in blocked[i]):
            return None
        c = circles[i]
        points.append((c.x + c.R * math.cos(angle), c.y + c.R * math.sin(angle)))
        node_circle.append(i)
        node_angle.append(angle)
        return len(points) - 1

    edges: list[tuple[int, int, float]] = []

    def segment(u: int | None, v: int | None) -> None:
        if u is None or v is None:
            return
        a, b = points[u], points[v]
        own = (node_circle[u], node_circle[v])
        for k, c in enumerate(circles):
            if k in own:
                continue
            if _segment_vs_disk(a, b, c.x, c.y, c.R, c.exact, margin) < 0:
                return
        edges.append((u, v, math.dist(a, b)))

    segment(0, 1)  # it may still graze a circle (free paths beside it tend to it)
    for i, c in enumerate(circles):
        for q_id, q in ((0, qI), (1, qG)):
            d = math.hypot(q[0] - c.x, q[1] - c.y)
            base = math.atan2(q[1] - c.y, q[0] - c.x)
            if d <= c.R:
                # On the circle in floats: a free point (checked exactly above) closer to it
                # than rounding resolves, whose tangent points are within rounding of it: q's
                # own direction is the node. Inside a bridge (exactly): no tangent.
                dx, dy = Fraction(q[0]) - Fraction(c.x), Fraction(q[1]) - Fraction(c.y)
                if dx * dx + dy * dy > c.exact * c.exact:
                    segment(q_id, node(i, base))
                continue
            half = math.acos(c.R / d)
            for sign in (1.0, -1.0):
                segment(q_id, node(i, base + sign * half))
    for i, ci in enumerate(circles):
        for j in range(i + 1, len(circles)):
            cj = circles[j]
            d = math.hypot(cj.x - ci.x, cj.y - ci.y)
            base = math.atan2(cj.y - ci.y, cj.x - ci.x)
            # Outer tangents: the same normal n at both ends, (c_j - c_i) . n = R_i - R_j.
            if d > abs(ci.R - cj.R):
                half = math.acos(max(-1.0, min(1.0, (ci.R - cj.R) / d)))
                for sign in (1.0, -1.0):
                    angle = base + sign * half
                    segment(node(i, angle), node(j, angle))
            # Inner tangents, only for disks strictly apart (decided exactly).
            gap2 = (Fraction(cj.x) - Fraction(ci.x)) ** 2 + (Fraction(cj.y) - Fraction(ci.y)) ** 2
            if gap2 > (ci.exact + cj.exact) ** 2:
                half = math.acos(min(1.0, (ci.R + cj.R) / d))
                for sign in (1.0, -1.0):
                    angle = base + sign * half
                    segment(node(i, angle), node(j, angle + math.pi))

    # Arcs between angularly consecutive nodes of each circle.
    by_circle: dict[int, list[tuple[float, int]]] = {}
    for v in range(2, len(points)):
        by_circle.setdefault(node_circle[v], []).append((node_angle[v] % (2 * math.pi), v))
    for i, nodes in by_circle.items():
        nodes.sort()
        if len(nodes) < 2:
            continue
        R = circles[i].R
        for k in range(len(nodes)):
            (a, u), (b, v) = nodes[k], nodes[(k + 1) % len(nodes)]
            sweep = (b - a) % (2 * math.pi)  # counter-clockwise from u to v
            # The end nodes lie outside every blocked interval, so an interval meets the arc
            # iff its centre lies on it.
            if any((centre - a) % (2 * math.pi) <= sweep for centre, _ in blocked[i]):
                continue
            edges.append((u, v, R * sweep))

    adjacency: list[list[tuple[int, float]]] = [[] for _ in points]
    for u, v, w in edges:
        adjacency[u].append((v, w))
        adjacency[v].append((u, w))
    dist = [math.inf] * len(points)
    dist[0] = 0.0
    heap = [(0.0, 0)]
    while heap:
        du, u = heapq.heappop(heap)
        if u == 1:
            return du
        if du > dist[u]:
            continue
        for v, w in adjacency[u]:
            if du + w < dist[v]:
                dist[v] = du + w
                heapq.heappush(heap, (du + w, v))
    return math.inf


# --------------------------------------------------------------------------- certificates
def _wall_reached(wall: str, x, y, ro, r, X, Y) -> bool:
    """Exactly: the C-space disk of obstacle (x, y, ro) reaches the wall's line of B."""
    x, y, ro, r, X, Y = map(Fraction, (x, y, ro, r, X, Y))
    if wall == "left":
        return x - ro <= 2 * r
    if wall == "right":
        return x + ro >= X - 2 * r
    if wall == "bottom":
        return y - ro <= 2 * r
    return y + ro >= Y - 2 * r


def _winding_number(polygon: list[tuple[Fraction, Fraction]], q: tuple[Fraction, Fraction]) -> int | None:
    """The winding number of the closed polygon around q (exact), None if q is on it."""
    qx, qy = q
    winding = 0
    n = len(polygon)
    for k in range(n):
        (ax, ay), (bx, by) = polygon[k], polygon[(k + 1) % n]
        cross = (bx - ax) * (qy - ay) - (by - ay) * (qx - ax)
        if cross == 0 and min(ax, bx) <= qx <= max(ax, bx) and min(ay, by) <= qy <= max(ay, by):
            return None
        if ay <= qy < by and cross > 0:
            winding += 1  # upward crossing with q on its left
        elif by <= qy < ay and cross < 0:
            winding -= 1
    return winding


def certificate_problems(cert, r, X, Y, obstacles, qI, qG) -> list[str]:
    """Sentences for every way ``cert`` fails to prove that no free path joins qI and qG;
    empty when it is a valid certificate.

    ``cert.chain`` is read cyclically: obstacle indices (positions in ``obstacles``) and wall
    names. Checked exactly: consecutive obstacles' C-space disks touch
    (|c_i - c_j| <= r_i + r_j + 2r), an obstacle next to a wall reaches it (left:
    x - r_o <= 2r, right: x + r_o >= Xmax - 2r, bottom, top likewise), consecutive walls are
    adjacent sides. The polygon - an obstacle's centre; for an obstacle next to wall w, the
    centre's projection onto a line far beyond w; for consecutive walls, the far corner
    between them - then lies in the forbidden set E (centre to centre inside D_i union D_j,
    centre to wall inside D_i or outside B, the rest outside B), so a free path cannot cross
    it, and different winding numbers around qI and qG (computed here exactly) prove them
    separated. Why this suffices does not depend on how far the far lines are.
    """
    r, X, Y = float(r), float(X), float(Y)
    obs = [_xyr(o) for o in obstacles]
    chain = getattr(cert, "chain", None)
    if chain is None:
        return [f"certificate {cert!r} has no .chain"]
    try:
        chain = list(chain)
    except TypeError:
        return [f"certificate's chain {chain!r} is not a list"]
    if not chain:
        return ["certificate's chain is empty"]
    problems = []
    for k, e in enumerate(chain):
        if isinstance(e, str):
            if e not in WALLS:
                problems.append(f"chain element {k} is {e!r}, not a wall name of {WALLS}")
        elif isinstance(e, bool) or not isinstance(e, Integral):
            problems.append(f"chain element {k} is {e!r}, neither an obstacle index nor a wall name")
        elif not 0 <= int(e) < len(obs):
            problems.append(f"chain element {k} is obstacle {e}, but there are {len(obs)} obstacles")
    if problems:
        return problems
    chain = [e if isinstance(e, str) else int(e) for e in chain]
    n = len(chain)
    for k in range(n):
        a, b = chain[k], chain[(k + 1) % n]
        if isinstance(a, int) and isinstance(b, int):
            (xa, ya, ra), (xb, yb, rb) = obs[a], obs[b]
            d2 = (Fraction(xa) - Fraction(xb)) ** 2 + (Fraction(ya) - Fraction(yb)) ** 2
            if d2 > (Fraction(ra) + Fraction(rb) + 2 * Fraction(r)) ** 2:
                problems.append(f"obstacles {a} and {b} (chain positions {k}, {(k + 1) % n}) do not touch in C-space")
        elif isinstance(a, str) and isinstance(b, str):
            if frozenset((a, b)) not in _ADJACENT_WALLS:
                problems.append(f"walls {a} and {b} (chain positions {k}, {(k + 1) % n}) are not adjacent sides")
        else:
            o, wall = (a, b) if isinstance(a, int) else (b, a)
            if not _wall_reached(wall, *obs[o], r, X, Y):
                problems.append(f"obstacle {o} does not reach the {wall} wall in C-space (chain positions {k}, {(k + 1) % n})")
    if problems:
        return problems
    if all(isinstance(e, str) for e in chain):
        return ["the chain has only walls: walls alone enclose nothing"]
    # The polygon, with far lines beyond every centre, the box and the query points.
    far = Fraction(1) + max(abs(X), abs(Y), max((abs(x) + abs(y) for x, y, _ in obs), default=0.0))
    lines = {"left": -far, "right": Fraction(X) + far, "bottom": -far, "top": Fraction(Y) + far}

    def projection(o: int, wall: str):
        x, y, _ = obs[o]
        if wall in ("left", "right"):
            return (lines[wall], Fraction(y))
        return (Fraction(x), lines[wall])

    def corner(w1: str, w2: str):
        vertical = w1 if w1 in ("left", "right") else w2
        horizontal = w2 if vertical == w1 else w1
        return (lines[vertical], lines[horizontal])

    polygon = []
    for k in range(n):
        a, b = chain[k], chain[(k + 1) % n]
        if isinstance(a, int):
            polygon.append((Fraction(obs[a][0]), Fraction(obs[a][1])))
            if isinstance(b, str):
                polygon.append(projection(a, b))
        elif isinstance(b, int):
            polygon.append(projection(b, a))
        else:
            polygon.append(corner(a, b))
    winding = {}
    for name, q in (("qI", qI), ("qG", qG)):
        w = _winding_number(polygon, (Fraction(float(q[0])), Fraction(float(q[1]))))
        if w is None:
            problems.append(f"the chain's polygon passes through {name}")
        winding[name] = w
    if not problems and winding["qI"] == winding["qG"]:
        problems.append(f"the chain's polygon winds {winding['qI']} times around both qI and qG: it separates nothing")
    return problems
