"""Probabilistic roadmaps (PRM): built once from exactly free edges, queried many times with A*.

:class:`ProbabilisticRoadmap` is the roadmap (a :class:`graph.GraphCC` kept a forest by
union-find) with its growth and its queries; :func:`prm` is the planner call with the
interface of :func:`planning.rrt`. The private helpers are PRM's own: batched exact
point tests (:class:`_PointCollisions`), exact k nearest neighbours (:func:`_k_nearest`)
and a termination condition seen from a nested call (:class:`_Offset`). Nothing here
samples along an edge: every edge is decided by :func:`planning.segments_free`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from diskplan.collision.checker import CollisionChecker, segments_free
from diskplan.collision.disk_set import DiskObstacleSet
from diskplan.graphs.components import GraphCC
from diskplan.planning.planner import Planner
from diskplan.planning.result import PlannerResult
from diskplan.planning.strategies import DistanceComputator, EdgeCreator
from diskplan.planning.termination import TerminationCondition

__all__ = ["ProbabilisticRoadmap", "PRM_DEFAULT_SAMPLES", "PRM_DEFAULT_K", "prm", "PRMPlanner"]


class _PointCollisions:
    """Exact point-in-collision tests for many points at once: the box and every disk.

    Disks are registered in the cells of a uniform grid that their bounding boxes meet
    (CSR arrays), so a batch of points is tested against the few disks of its cells in
    a handful of numpy calls, whatever the number of obstacles. The test is the
    checker's: a centre collides when outside the closed box or at distance <= r + r_o
    from an obstacle centre. Other checkers are asked point by point.
    """

    def __init__(self, collision_checker: CollisionChecker, cspace: Sequence[Sequence[float]]):
        self.checker = collision_checker
        (self.xmin, self.xmax), (self.ymin, self.ymax) = cspace
        obstacles = getattr(collision_checker, "obstacles", None)
        self.disks = obstacles if isinstance(obstacles, DiskObstacleSet) else None
        if self.disks is None or len(self.disks) == 0:
            return
        centres, radii = self.disks.centres, self.disks.radii
        width, height = max(self.xmax - self.xmin, 1e-12), max(self.ymax - self.ymin, 1e-12)
        cell = max(math.sqrt(width * height / len(radii)), float(np.median(radii)), 1e-9 * max(width, height))
        self.cell = cell
        self.nx, self.ny = max(1, int(math.ceil(width / cell))), max(1, int(math.ceil(height / cell)))
        reach = radii + 1e-7 * cell  # rounding slack: a superset of cells is harmless
        ix0 = np.clip(np.floor((centres[:, 0] - reach - self.xmin) / cell), 0, self.nx - 1).astype(np.int64)
        ix1 = np.clip(np.floor((centres[:, 0] + reach - self.xmin) / cell), 0, self.nx - 1).astype(np.int64)
        iy0 = np.clip(np.floor((centres[:, 1] - reach - self.ymin) / cell), 0, self.ny - 1).astype(np.int64)
        iy1 = np.clip(np.floor((centres[:, 1] + reach - self.ymin) / cell), 0, self.ny - 1).astype(np.int64)
        span_x = ix1 - ix0 + 1
        counts = span_x * (iy1 - iy0 + 1)
        owner = np.repeat(np.arange(len(radii)), counts)
        offset = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
        cell_id = (iy0[owner] + offset // span_x[owner]) * self.nx + ix0[owner] + offset % span_x[owner]
        order = np.argsort(cell_id, kind="stable")
        self.items = owner[order]
        self.starts = np.searchsorted(cell_id[order], np.arange(self.nx * self.ny + 1))

    def free(self, points: np.ndarray) -> np.ndarray:
        """(K,) bool: which of the points (K, 2) are collision-free."""
        points = np.asarray(points, dtype=float).reshape(-1, 2)
        inside = (points[:, 0] >= self.xmin) & (points[:, 0] <= self.xmax) & (points[:, 1] >= self.ymin) & (points[:, 1] <= self.ymax)
        if self.disks is None:
            return np.array([ok and not self.checker.is_in_collision(q) for ok, q in zip(inside.tolist(), points)], dtype=bool)
        if len(self.disks) == 0:
            return inside
        free = inside.copy()
        rows = np.flatnonzero(inside)
        ix = np.clip(((points[rows, 0] - self.xmin) / self.cell).astype(np.int64), 0, self.nx - 1)
        iy = np.clip(((points[rows, 1] - self.ymin) / self.cell).astype(np.int64), 0, self.ny - 1)
        cells = iy * self.nx + ix
        counts = self.starts[cells + 1] - self.starts[cells]
        total = int(counts.sum())
        if total:
            owner = np.repeat(rows, counts)
            first = np.repeat(self.starts[cells] - (np.cumsum(counts) - counts), counts)
            disk = self.items[first + np.arange(total)]
            offset = points[owner] - self.disks.centres[disk]
            hit = offset[:, 0] ** 2 + offset[:, 1] ** 2 <= self.disks.radii_sq[disk]
            free[owner[hit]] = False
        return free


def _k_nearest(points: np.ndarray, queries: np.ndarray, k: int, bounds: Sequence[Sequence[float]]) -> np.ndarray:
    """Indices (Q, k) of the k nearest of ``points`` (N, 2) to each of ``queries`` (Q, 2)
    (row ids into ``points``), nearest first, excluding exact coincidences (a point is not
    its own neighbour); -1 pads rows with fewer than k. Exact.

    Small inputs compare all pairs; large ones look at the 3 x 3 block of grid cells
    around each query (cells holding about k points) and fall back to all pairs for the
    queries the block cannot certify.
    """
    n, q = len(points), len(queries)
    out = np.full((q, k), -1, dtype=np.int64)
    if n == 0 or q == 0 or k <= 0:
        return out
    if n * q <= 1 << 22 or n < 4 * k:
        return _k_nearest_dense(points, queries, k, np.arange(q), out)
    (xmin, xmax), (ymin, ymax) = bounds
    width, height = max(xmax - xmin, 1e-12), max(ymax - ymin, 1e-12)
    cell = math.sqrt(width * height * k / n)
    nx, ny = max(1, int(math.ceil(width / cell))), max(1, int(math.ceil(height / cell)))
    ix = np.clip(((points[:, 0] - xmin) / cell).astype(np.int64), 0, nx - 1)
    iy = np.clip(((points[:, 1] - ymin) / cell).astype(np.int64), 0, ny - 1)
    order = np.argsort(iy * nx + ix, kind="stable")
    starts = np.searchsorted((iy * nx + ix)[order], np.arange(nx * ny + 1))
    qx = np.clip(((queries[:, 0] - xmin) / cell).astype(np.int64), 0, nx - 1)
    qy = np.clip(((queries[:, 1] - ymin) / cell).astype(np.int64), 0, ny - 1)
    offsets = np.array([-1, 0, 1])
    bx = qx[:, None, None] + offsets[None, :, None]
    by = qy[:, None, None] + offsets[None, None, :]
    inside = ((bx >= 0) & (bx < nx) & (by >= 0) & (by < ny)).reshape(q, 9)
    cells = np.where(inside, (by * nx + bx).reshape(q, 9), 0)
    counts = np.where(inside, starts[cells + 1] - starts[cells], 0)
    width_max = int(counts.sum(axis=1).max())
    # Candidates of each query in a padded (q, width_max) table.
    cand = np.full((q, max(width_max, 1)), -1, dtype=np.int64)
    column = np.zeros(q, dtype=np.int64)
    for c in range(9):
        size = counts[:, c]
        most = int(size.max()) if q else 0
        for i in range(most):
            rows = np.flatnonzero(size > i)
            cand[rows, column[rows] + i] = order[starts[cells[rows, c]] + i]
        column += size
    valid = cand >= 0
    diff = points[np.maximum(cand, 0)] - queries[:, None, :]
    dist_sq = np.where(valid, diff[..., 0] ** 2 + diff[..., 1] ** 2, np.inf)
    dist_sq[valid & (dist_sq == 0.0)] = np.inf  # the query itself
    take = min(k, dist_sq.shape[1])
    part = np.argpartition(dist_sq, take - 1, axis=1)[:, :take] if take < dist_sq.shape[1] else np.tile(np.arange(dist_sq.shape[1]), (q, 1))
    part_d = np.take_along_axis(dist_sq, part, axis=1)
    rank = np.argsort(part_d, axis=1, kind="stable")
    best = np.take_along_axis(part, rank, axis=1)
    best_d = np.take_along_axis(part_d, rank, axis=1)
    ids = np.where(np.isfinite(best_d), np.take_along_axis(cand, best, axis=1), -1)
    out[:, :take] = ids
    # Certified when the k-th distance is within the block (walls have nothing beyond).
    inf = np.inf
    gap = np.minimum.reduce(
        [
            np.where(qx > 1, queries[:, 0] - (xmin + (qx - 1) * cell), inf),
            np.where(qx + 2 < nx, xmin + (qx + 2) * cell - queries[:, 0], inf),
            np.where(qy > 1, queries[:, 1] - (ymin + (qy - 1) * cell), inf),
            np.where(qy + 2 < ny, ymin + (qy + 2) * cell - queries[:, 1], inf),
        ]
    )
    kth = best_d[:, take - 1] if take == k else np.full(q, np.inf)
    unsure = np.flatnonzero(~(kth <= gap * gap))
    if unsure.size:
        _k_nearest_dense(points, queries, k, unsure, out)
    return out


def _k_nearest_dense(points: np.ndarray, queries: np.ndarray, k: int, rows: np.ndarray, out: np.ndarray) -> np.ndarray:
    """Fill out[rows] with the k nearest of all points to queries[rows] (see :func:`_k_nearest`)."""
    n = len(points)
    chunk = max(1, (1 << 20) // max(n, 1))
    for begin in range(0, len(rows), chunk):
        r = rows[begin : begin + chunk]
        diff = points[None, :, :] - queries[r][:, None, :]
        dist_sq = diff[..., 0] ** 2 + diff[..., 1] ** 2
        dist_sq[dist_sq == 0.0] = np.inf
        take = min(k, n)
        part = np.argpartition(dist_sq, take - 1, axis=1)[:, :take] if take < n else np.tile(np.arange(n), (len(r), 1))
        part_d = np.take_along_axis(dist_sq, part, axis=1)
        rank = np.argsort(part_d, axis=1, kind="stable")
        best = np.take_along_axis(part, rank, axis=1)
        best_d = np.take_along_axis(part_d, rank, axis=1)
        out[r, :take] = np.where(np.isfinite(best_d), best, -1)
        out[r, take:] = -1
    return out


class ProbabilisticRoadmap:
    """A probabilistic roadmap (PRM) of the free space: built once, queried many times.

    The roadmap is a :class:`graph.GraphCC` whose vertices are free configurations and
    whose edges are exactly free straight segments. Samples come in batches: each batch
    draws uniform configurations of ``cspace``, keeps the free ones, and connects every
    new vertex to its ``k`` nearest vertices (old or new, nearest first) that lie in
    *other* connected components at that moment, over segments the collision checker
    finds free (exact). So the roadmap stays a forest: a new edge always joins two
    components.

    A query (:meth:`query`) adds qI and qG as vertices connected the same way (positions
    already in the roadmap are reused), grows the roadmap while they lie in different
    components and the limits allow, and searches it with A* (Euclidean heuristic,
    ``graph.frontiers.QueueAstar`` through :meth:`graph.Graph.get_vertex_path`). Nothing
    is rebuilt between queries; ``builds`` counts the batches sampled so far.

    Args:
        cspace: ``((xmin, xmax), (ymin, ymax))`` to sample from.
        collision_checker: a :class:`planning.CollisionChecker` (points and segments).
        rng: random generator the roadmap owns (a fresh unseeded one by default); the
            roadmap is a pure function of its seed and the sequence of calls.
        k: neighbours tried per new vertex.
        edge_creator: makes the roadmap's ``Edge`` objects on request.

    Attributes:
        graph: the roadmap (``graph.draw(ax)`` draws it).
        builds: how many batches have been sampled (:meth:`build` calls, including those
            made by queries to grow the roadmap).
        samples_drawn: configurations drawn so far, free or not.
    """

    def __init__(self, cspace: Sequence[Sequence[float]], collision_checker: CollisionChecker, *, rng: np.random.Generator | None = None, k: int = 10, edge_creator: EdgeCreator | None = None, bridge: bool = True):
        if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or k < 1:
            raise ValueError(f"k (neighbours per vertex) must be a positive int, got {k!r}")
        self.cspace = ((float(cspace[0][0]), float(cspace[0][1])), (float(cspace[1][0]), float(cspace[1][1])))
        self.collision_checker = collision_checker
        self.rng = np.random.default_rng() if rng is None else rng
        self.k = int(k)
        self.graph = GraphCC(edge_creator, bounds=self.cspace)
        self.builds = 0
        self.samples_drawn = 0
        self._points = _PointCollisions(collision_checker, self.cspace)
        disks = self._points.disks
        diagonal = math.hypot(self.cspace[0][1] - self.cspace[0][0], self.cspace[1][1] - self.cspace[1][0])
        typical = float(np.median(disks.radii)) if disks is not None and len(disks) else 0.05 * diagonal
        if bridge:
            self.bridge_scale: float | None = max(typical, 0.01 * diagonal)
        else:
            self.bridge_scale = None
        self._scale = max(typical if bridge else 0.05 * diagonal, 0.01 * diagonal)
        self._parent: list[int] = []  # union-find over the roadmap's vertices, mirrors graph's components
        self._index: dict[tuple[float, float], int] = {}  # position -> vertex id

    # ----------------------------------------------------------- components
    def _find(self, v: int) -> int:
        parent = self._parent
        root = v
        while parent[root] != root:
            root = parent[root]
        while parent[v] != root:
            parent[v], v = root, parent[v]
        return root

    def num_components(self) -> int:
        """Connected components of the roadmap."""
        return sum(1 for v in range(len(self._parent)) if self._parent[v] == v)

    # --------------------------------------------------------------- growth
    def build(self, num_samples: int, termination: TerminationCondition | None = None, around: np.ndarray | None = None) -> int:
        """Draw ``num_samples`` configurations, add the free ones and connect them.

        Samples are uniform over the box, or, with ``around`` ((m, 2) positions), normal
        around randomly chosen ones of them (standard deviation ``bridge_scale``): the
        roadmap's expansion step for a component that needs to grow. Each colliding
        sample also makes one bridge-test candidate (see the class docs).

        Returns how many were drawn (fewer if ``termination`` fired first; it is asked
        once per block of samples, with the number drawn in this call).
        """
        if isinstance(num_samples, bool) or not isinstance(num_samples, (int, np.integer)) or num_samples < 0:
            raise ValueError(f"num_samples must be a non-negative int, got {num_samples!r}")
        (xmin, xmax), (ymin, ymax) = self.cspace
        low = np.array([xmin, ymin])
        span = np.array([xmax - xmin, ymax - ymin])
        drawn = 0
        block = 2048  # termination is asked between blocks
        while drawn < num_samples:
            if termination is not None and drawn and termination.reason(drawn) is not None:
                break
            count = min(block, num_samples - drawn)
            if around is None:
                points = low + self.rng.random((count, 2)) * span
            else:
                centre = around[self.rng.integers(len(around), size=count)]
                points = centre + self.rng.normal(0.0, self._scale, (count, 2))
            drawn += count
            free = self._points.free(points)
            found = [points[free]]
            if self.bridge_scale is not None and not free.all():
                # Bridge test: a colliding sample, a second one nearby also colliding (or
                # outside the box), and their midpoint free: a point in a narrow passage.
                hit = points[~free]
                other = hit + self.rng.normal(0.0, self.bridge_scale, hit.shape)
                both = ~self._points.free(other)
                middle = 0.5 * (hit[both] + other[both])
                found.append(middle[self._points.free(middle)])
            found = np.concatenate(found)
            if len(found):
                self._add_and_connect(found)
        self.samples_drawn += drawn
        self.builds += 1
        return drawn

    def add_configuration(self, q: Sequence[float]) -> int:
        """The vertex at position q (added and connected like a sample if new); q must be free."""
        key = (float(q[0]), float(q[1]))
        vid = self._index.get(key)
        if vid is None:
            vid = self._add_and_connect(np.array([key]))[0]
        return vid

    def _add_and_connect(self, points: np.ndarray) -> list[int]:
        """Add the free points (m, 2) as vertices and connect them (see the class docs)."""
        graph = self.graph
        first = graph.num_vertices()
        ids = []
        for x, y in points.tolist():
            vid = graph.add_vertex((x, y))
            self._index.setdefault((x, y), vid)
            self._parent.append(vid)
            ids.append(vid)
        vertices = graph.vertices
        neighbours = _k_nearest(vertices, vertices[first:], self.k, self.cspace)
        new = np.repeat(np.arange(first, first + len(ids)), self.k)
        other = neighbours.ravel()
        keep = other >= 0
        new, other = new[keep], other[keep]
        if new.size == 0:
            return ids
        # Each unordered pair is checked once, all in one batched exact test.
        low, high = np.minimum(new, other), np.maximum(new, other)
        pair_key = low * graph.num_vertices() + high
        unique_keys, inverse = np.unique(pair_key, return_inverse=True)
        u = unique_keys // graph.num_vertices()
        v = unique_keys % graph.num_vertices()
        free = segments_free(self.collision_checker, vertices[u], vertices[v])[inverse]
        # In order, nearest first: join only vertices of different components.
        find, parent = self._find, self._parent
        joined = []
        for a, b in zip(new[free].tolist(), other[free].tolist()):
            ra, rb = find(a), find(b)
            if ra != rb:
                parent[max(ra, rb)] = min(ra, rb)
                joined.append((a, b))
        for a, b in joined:
            graph.add_edge(a, b)
        return ids

    def _smaller_component(self, u: int, v: int) -> np.ndarray | None:
        """Vertex ids of the smaller of the components of u and v if it holds at most a
        quarter of the roadmap, else None."""
        roots = np.array([self._find(w) for w in range(len(self._parent))])
        side_u = np.flatnonzero(roots == roots[u])
        side_v = np.flatnonzero(roots == roots[v])
        small = side_u if len(side_u) <= len(side_v) else side_v
        return small if 4 * len(small) <= len(roots) else None

    #: bridging tries at most this many pairs (times k) between the query's components
    BRIDGE_PAIRS = 64
    #: ... and asks at most this many (vertex, vertex) distances of the nearest-neighbour search
    BRIDGE_WORK = 1 << 22

    def _bridge(self, u: int, v: int) -> bool:
        """Try to join the components of vertices u and v directly; True if joined.

        Every vertex of the smaller of the two components is paired with its k nearest
        vertices of the other one (k nearest neighbours in the other component, as for a
        new vertex); the closest ``BRIDGE_PAIRS * k`` pairs are checked in one batched
        exact test and the shortest free one becomes an edge.
        """
        ru, rv = self._find(u), self._find(v)
        roots = np.array([self._find(w) for w in range(len(self._parent))])
        side_u = np.flatnonzero(roots == ru)
        side_v = np.flatnonzero(roots == rv)
        small, large = (side_u, side_v) if len(side_u) <= len(side_v) else (side_v, side_u)
        if len(small) * len(large) > self.BRIDGE_WORK:
            # Bounded work: an evenly spread subset of the smaller component asks.
            small = small[np.linspace(0, len(small) - 1, max(1, self.BRIDGE_WORK // len(large))).astype(np.int64)]
        vertices = self.graph.vertices
        near = _k_nearest(vertices[large], vertices[small], self.k, self.cspace)
        a = np.repeat(small, self.k)
        b_local = near.ravel()
        keep = b_local >= 0
        a, b = a[keep], large[b_local[keep]]
        if a.size == 0:
            return False
        length = np.hypot(*(vertices[b] - vertices[a]).T)
        order = np.argsort(length, kind="stable")[: self.BRIDGE_PAIRS * self.k]
        a, b = a[order], b[order]
        free = np.flatnonzero(segments_free(self.collision_checker, vertices[a], vertices[b]))
        if free.size == 0:
            return False
        i = int(free[0])
        ra, rb = self._find(int(a[i])), self._find(int(b[i]))
        self._parent[max(ra, rb)] = min(ra, rb)
        self.graph.add_edge(int(a[i]), int(b[i]))
        return True

    # --------------------------------------------------------------- queries
    def query(self, qI: Sequence[float], qG: Sequence[float], termination: TerminationCondition | None = None, grow: int = 0) -> tuple[list[tuple[float, float]], str]:
        """A path from qI to qG through the roadmap, growing it while they are apart.

        Args:
            qI, qG: free positions.
            termination: limits for the growth (``reason`` is asked with the number of
                samples drawn during this query); None: no growth.
            grow: samples of the first growth batch; later batches double, never less
                than the roadmap's samples so far (0: no growth).

        Returns:
            ``(path, reason)``: the path as ``(x, y)`` float tuples from exactly qI to
            exactly qG (``[]`` if none) and ``"solved"``, or a sentence that says the two
            lie in different components of the roadmap and which limit stopped it.
        """
        start = self.add_configuration(qI)
        target = self.add_configuration(qG)
        drawn = 0
        batch = int(grow)
        reason = None
        while self._find(start) != self._find(target) and not self._bridge(start, target):
            limit = termination.reason(drawn) if termination is not None else None
            if limit is not None or batch <= 0:
                reason = limit or "no growth allowed"
                break
            count = batch
            if termination is not None and termination.max_iterations is not None:
                count = min(count, termination.max_iterations - drawn)
            # Half uniform, half around the smaller of the two components when it is
            # small (a start or goal in a pocket of the free space).
            small = self._smaller_component(start, target)
            focused = count // 2 if small is not None else 0
            drawn += self.build(count - focused, _Offset(termination, drawn) if termination is not None else None)
            if focused:
                drawn += self.build(focused, _Offset(termination, drawn) if termination is not None else None, around=self.graph.vertices[small])
            batch = max(2 * batch, self.samples_drawn)
        self.last_query_samples = drawn
        if reason is not None:
            return [], (
                f"{reason}: qI and qG lie in different components of the roadmap "
                f"({self.graph.num_vertices()} vertices, {self.num_components()} components)"
            )
        ids = self.graph.get_vertex_path(start, target)
        path = [self.graph.get_vertex(v) for v in ids]
        path[0] = (float(qI[0]), float(qI[1]))
        path[-1] = (float(qG[0]), float(qG[1]))
        return path, "solved"


class _Offset:
    """A termination condition seen from inside a nested call: counts continue from ``done``."""

    def __init__(self, termination: TerminationCondition, done: int):
        self.termination = termination
        self.done = done

    @property
    def max_iterations(self) -> int | None:
        limit = self.termination.max_iterations
        return None if limit is None else limit - self.done

    def reason(self, iterations: int) -> str | None:
        return self.termination.reason(self.done + iterations)


#: PRM's first batch of samples when none is given
PRM_DEFAULT_SAMPLES = 256
#: PRM's neighbours per vertex by default (OMPL's default too)
PRM_DEFAULT_K = 10


def prm(
    cspace: Sequence[Sequence[float]],
    qI: Sequence[float],
    qG: Sequence[float],
    edge_creator: EdgeCreator,
    distance_computator: DistanceComputator,
    collision_checker: CollisionChecker,
    num_samples: int = PRM_DEFAULT_SAMPLES,
    k: int = PRM_DEFAULT_K,
    numIt: int | None = 100_000,
    *,
    rng: np.random.Generator | None = None,
    time_limit: float | None = None,
    roadmap: ProbabilisticRoadmap | None = None,
) -> tuple[GraphCC, list[tuple[float, float]], PlannerResult]:
    """Probabilistic roadmap planning (the homework's PRM) with exact edges and A* queries.

    Without ``roadmap`` (or with one never built), a :class:`ProbabilisticRoadmap` is
    built from ``num_samples`` samples; a built one is reused as it is (multi-query:
    nothing is rebuilt). Then qI
    and qG join it and, while they lie in different components, it grows by batches of
    samples (``num_samples``, then doubling) within ``numIt`` samples and ``time_limit``
    seconds for this call.

    Args:
        cspace: ``((xmin, xmax), (ymin, ymax))`` to sample from.
        qI, qG: start and goal positions (extra entries are ignored); both must be free.
        edge_creator: makes the roadmap's ``Edge`` objects on request.
        distance_computator: measures the result's path length.
        collision_checker: a :class:`planning.CollisionChecker`.
        num_samples: samples of the first batch (and of the first growth batch).
        k: neighbours tried per new vertex (only used when the roadmap is made here).
        numIt: samples this call may draw (None: no limit).
        rng: random generator of a new roadmap (a fresh unseeded one by default); a
            given roadmap keeps drawing from its own.
        time_limit: seconds (None: none).
        roadmap: a roadmap to reuse.

    Returns:
        ``(graph, path, result)``: the roadmap's :class:`graph.GraphCC` (``draw(ax)``),
        the path from exactly qI's position to exactly qG's as ``(x, y)`` float tuples
        (``[]`` when qI and qG stay in different components: ``result.reason`` says so
        and names the limit), and a :class:`planning.PlannerResult` (``algorithm="prm"``;
        ``iterations`` are the samples drawn by this call; ``details`` hold the
        roadmap's size, components and build count and whether it was reused). The
        roadmap object itself is ``result.details["roadmap"]``.
    """
    termination = TerminationCondition(numIt, time_limit)
    termination.start()
    if roadmap is None:
        roadmap = ProbabilisticRoadmap(cspace, collision_checker, rng=rng, k=k, edge_creator=edge_creator)
    reused = roadmap.builds > 0
    drawn = 0
    if not reused:
        count = num_samples if numIt is None else min(num_samples, numIt)
        drawn = roadmap.build(count, termination)
    path, reason = roadmap.query(qI, qG, _Offset(termination, drawn), grow=num_samples)
    drawn += roadmap.last_query_samples
    graph = roadmap.graph
    result = PlannerResult(
        bool(path),
        reason,
        drawn,
        termination.elapsed(),
        graph.num_vertices(),
        algorithm="prm",
        details={
            "roadmap": roadmap,
            "roadmap_reused": reused,
            "roadmap_edges": graph.num_edges(),
            "roadmap_components": roadmap.num_components(),
            "builds": roadmap.builds,
            "samples_drawn": roadmap.samples_drawn,
        },
    )
    if path:
        result.path_length = float(sum(distance_computator.get_distance(p, q) for p, q in zip(path, path[1:])))
    return graph, path, result


class PRMPlanner(Planner):
    """:func:`prm` behind the one planner interface: the roadmap is built by the first
    query (from the seed's own generator) and kept for later ones; its G is the roadmap."""

    name = "prm"
    label = "PRM"
    graph_label = "roadmap"
    summary = "probabilistic roadmap searched with A*, kept for later queries"
    options = ("seed", "clearance")

    def __init__(self, setup):
        super().__init__(setup)
        #: the roadmap, made by the first query and kept
        self.roadmap: ProbabilisticRoadmap | None = None

    def solve(self, start, goal, termination, rng):
        s = self.setup
        if self.roadmap is None:
            # Built once per planner (world and seed fixed), then reused by every query.
            self.roadmap = ProbabilisticRoadmap(s.cspace, s.collision_checker, rng=np.random.default_rng(s.seed), edge_creator=s.edge_creator)
        return prm(
            s.cspace, start, goal, s.edge_creator, s.distance_computator, s.collision_checker,
            numIt=termination.max_iterations, time_limit=termination.time_limit, roadmap=self.roadmap,
        )

    def no_path_graph(self, start, goal):
        """The roadmap's graph as it is (earlier queries built it), else the start alone."""
        if self.roadmap is not None:
            return self.roadmap.graph
        graph = GraphCC()
        graph.add_vertex((float(start[0]), float(start[1])))
        return graph
