"""Balanced bidirectional RRT (RRT-Connect) with exact motions, slides and a dynamic domain.

:func:`rrt_connect` grows two trees, from qI and from qG, on the strategy objects of
:mod:`planning` (edge creator, distance computator, collision checker) and returns both
trees as a :class:`graph.TreePair`, the path and a :class:`planning.PlannerResult`.
:class:`_Grower` is one of the two trees: rounds of batched exact extensions, slides
round the disk a motion hit, and the dynamic domain. Nothing here samples along an edge:
every motion is decided by the collision checker's exact stopping parameter.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from diskplan.collision.checker import CollisionChecker, stopping_parameters
from diskplan.collision.disk_set import DiskObstacleSet
from diskplan.graphs.tree import Tree, TreePair
from diskplan.planning.planner import Planner
from diskplan.planning.result import PlannerResult
from diskplan.planning.strategies import DistanceComputator, EdgeCreator
from diskplan.planning.termination import TerminationCondition

__all__ = ["rrt_connect", "RRTConnectPlanner"]


#: rrt_connect draws its samples in rounds, of adaptive size within these bounds ...
_ROUND_MIN = 16
_ROUND_MAX = 1024
#: ... so that about this many samples of a round extend the tree (the others are skipped)
_ROUND_EXTENDED = 8
#: a slide wraps at most this angle (radians) round the disk it goes round
_SLIDE_WRAP = 2.0
#: the default dynamic-domain radius, in median C-space obstacle radii
_DOMAIN_FACTOR = 5.0
#: up to this many disks, motions' stops are guessed so that slides are decided with them
_GUESS_MAX_DISKS = 64


def rrt_connect(
    cspace: Sequence[Sequence[float]],
    qI: Sequence[float],
    qG: Sequence[float],
    edge_creator: EdgeCreator,
    distance_computator: DistanceComputator,
    collision_checker: CollisionChecker,
    numIt: int | None = 100_000,
    tol: float = 1e-3,
    *,
    rng: np.random.Generator | None = None,
    time_limit: float | None = None,
    domain_radius: float | None = None,
    slide: bool = True,
) -> tuple[TreePair, list[tuple[float, float]], PlannerResult]:
    """Balanced bidirectional RRT (LaValle, Planning Algorithms, section 5.5.3) with exact motions.

    Two trees grow, one from qI and one from qG. The tree with fewer vertices, T_a, grows
    toward uniform samples alpha of ``cspace`` as in :func:`planning.rrt`: from the nearest point
    q_n of its swath (splitting the edge there) to the exact stopping configuration q_s
    of the motion toward alpha. The other tree, T_b, then extends toward each new q_s in
    the same way, to its own stopping configuration; when it reaches a q_s the trees
    meet, and the path is qI ... q_s ... qG. The first sample is qG itself, so a free
    straight line is found in the first round.

    Samples come in rounds (16 at first, then sized so that about 8 per round extend
    T_a): a round's nearest points are those of the trees as they were when it began
    (one vectorised query), its motions are decided by one batched call of the checker,
    and T_b reaches for all of the round's new vertices, in order, in the next step.
    With rounds of one sample this is the book's algorithm; rounds make it a handful of
    numpy calls per round instead of per sample, and the tree that grows is chosen anew
    each round.

    Two additions keep the trees growing among many disks, where the frontier of a tree
    sits on obstacle boundaries and most samples pull it straight into the disk it
    touches:

    - sliding (``slide``): a motion blocked by a disk continues from where it stopped
      along the disk's tangent, on the side of its target, to where the line on to the
      target clears that disk (at most ``_SLIDE_WRAP`` radians round it per slide); the
      slide is again an exact motion to its stopping configuration, clipped to the box;
    - dynamic domain (Yershova, Jaillet, Simeon and LaValle, ICRA 2005): a sample whose
      nearest point is a *boundary vertex* (where a motion stopped at an obstacle), or
      lies on an edge between two of them, and is farther than ``domain_radius`` from
      it is skipped; skipping costs only its share of the round's nearest-point query.

    Args:
        cspace: ``((xmin, xmax), (ymin, ymax))`` to sample from.
        qI, qG: start and goal positions (extra entries such as a heading are ignored);
            both must be free.
        edge_creator: makes the trees' ``Edge`` objects on request.
        distance_computator: measures the result's path length.
        collision_checker: a :class:`planning.CollisionChecker`; its ``stopping_parameters`` (or
            ``stopping_parameter`` one motion at a time) decides every motion. Sliding
            needs the disks of a :class:`planning.DiskCollisionChecker`; other checkers get none.
        numIt: iteration limit: samples drawn, skipped ones included (None: none).
        tol: a length; nearest points closer than this to a vertex use the vertex, and
            motions shorter than this add nothing.
        rng: random generator (a fresh unseeded one by default).
        time_limit: seconds (None: none).
        domain_radius: the dynamic-domain radius (a length); None: five median C-space
            obstacle radii (r + r_o), at least 1 % of the box's diagonal (5 % without
            obstacles); ``math.inf``: no dynamic domain.
        slide: whether blocked motions slide round the disk they hit.

    Returns:
        ``(trees, path, result)``: a :class:`graph.TreePair` (``draw(ax)`` draws both
        trees; ``connection`` says where they met), the path as a list of ``(x, y)``
        tuples of floats from exactly qI's position to exactly qG's, ``[]`` when no path
        was found within the limits (``result.reason`` names the limit), and a
        :class:`planning.PlannerResult` with ``algorithm="rrt_connect"``; its ``details`` hold
        the two trees' sizes, the rounds, the samples that extended a tree and the
        domain radius used.

    Raises:
        ValueError: ``domain_radius`` is not a positive length.
    """
    termination = TerminationCondition(numIt, time_limit)
    termination.start()
    rng = np.random.default_rng() if rng is None else rng
    start = np.array([float(qI[0]), float(qI[1])])
    goal = np.array([float(qG[0]), float(qG[1])])
    trees = TreePair(Tree(edge_creator, bounds=cspace), Tree(edge_creator, bounds=cspace))
    trees.start_root = trees.start_tree.add_vertex(start)
    trees.goal_root = trees.goal_tree.add_vertex(goal)
    obstacles = getattr(collision_checker, "obstacles", None)
    if not isinstance(obstacles, DiskObstacleSet) or len(obstacles) == 0:
        obstacles = None
    if domain_radius is None:
        domain_radius = _default_domain_radius(cspace, obstacles)
    domain_radius = float(domain_radius)
    if not domain_radius > 0:
        raise ValueError(f"domain_radius must be a positive length (or math.inf), got {domain_radius!r}")
    growers = tuple(_Grower(tree, collision_checker, cspace, tol, domain_radius, obstacles if slide else None) for tree in (trees.start_tree, trees.goal_tree))
    (xmin, xmax), (ymin, ymax) = cspace
    low = np.array([xmin, ymin], dtype=float)
    span = np.array([xmax - xmin, ymax - ymin], dtype=float)
    iterations = rounds = extended = 0
    reason = None
    meeting: tuple[int, int] | None = None  # (vertex of the start tree, vertex of the goal tree)
    if start[0] == goal[0] and start[1] == goal[1]:
        meeting = (trees.start_root, trees.goal_root)
    round_size = _ROUND_MIN
    while meeting is None:
        reason = termination.reason(iterations)
        if reason is not None:
            break
        count = round_size if numIt is None else max(1, min(round_size, numIt - iterations))
        samples = low + rng.random((count, 2)) * span
        if rounds == 0:
            samples[0] = goal  # the straight line first
        rounds += 1
        # Balanced: the smaller tree grows toward the samples (ties: the start tree).
        a_side = 0 if trees.start_tree.num_vertices() <= trees.goal_tree.num_vertices() else 1
        grown = growers[a_side].extend_round(samples, connect=False)
        extended += len(grown)
        if grown:
            # T_b reaches for T_a's new vertices, in the order they were added.
            joined = growers[1 - a_side].extend_round(np.array([q for _, _, q, _ in grown], dtype=float), connect=True)
            hit = next((j for j in joined if j[3]), None)
            if hit is not None:
                vertex_a, vertex_b = grown[hit[0]][1], hit[1]
                meeting = (vertex_a, vertex_b) if a_side == 0 else (vertex_b, vertex_a)
        iterations += len(samples)
        # Rounds where most samples are skipped grow, so that each extends ~_ROUND_EXTENDED.
        round_size = int(min(max(_ROUND_EXTENDED * len(samples) / max(len(grown), 1), _ROUND_MIN), _ROUND_MAX))
    trees.connection = meeting
    path = trees.get_path() if meeting is not None else []
    if path:
        # The ends are the given positions exactly.
        path[0] = (float(start[0]), float(start[1]))
        path[-1] = (float(goal[0]), float(goal[1]))
    result = PlannerResult(
        bool(path),
        "solved" if path else (reason or "no path"),
        iterations,
        termination.elapsed(),
        trees.num_vertices(),
        algorithm="rrt_connect",
        details={
            "start_tree_size": trees.start_tree.num_vertices(),
            "goal_tree_size": trees.goal_tree.num_vertices(),
            "rounds": rounds,
            "samples_extended": extended,
            "domain_radius": domain_radius,
        },
    )
    if path:
        result.path_length = float(sum(distance_computator.get_distance(p, q) for p, q in zip(path, path[1:])))
    return trees, path, result


def _default_domain_radius(cspace: Sequence[Sequence[float]], obstacles: DiskObstacleSet | None) -> float:
    """``_DOMAIN_FACTOR`` median C-space obstacle radii, at least 1 % of the box's diagonal
    (5 % without obstacles)."""
    (xmin, xmax), (ymin, ymax) = cspace
    floor = 0.01 * math.hypot(xmax - xmin, ymax - ymin)
    if obstacles is None or len(obstacles) == 0:
        return 5.0 * floor
    radii = np.sort(obstacles.radii)
    return max(_DOMAIN_FACTOR * float(radii[len(radii) // 2]), floor)


class _Grower:
    """One tree of :func:`rrt_connect`: rounds of exact extensions, slides, dynamic domain.

    Boundary vertices (where a motion stopped at an obstacle, or from which one was
    blocked at once) are kept by position, as the batched nearest-point query reports
    points. Slides need ``obstacles`` (a :class:`obstacle.DiskObstacleSet`); None: no slides.
    """

    def __init__(self, tree: Tree, collision_checker: CollisionChecker, cspace: Sequence[Sequence[float]], tol: float, domain_radius: float, obstacles: DiskObstacleSet | None):
        self.tree = tree
        self.checker = collision_checker
        self.xmin, self.xmax = float(cspace[0][0]), float(cspace[0][1])
        self.ymin, self.ymax = float(cspace[1][0]), float(cspace[1][1])
        self.tol = float(tol)
        self.domain_radius_sq = float(domain_radius) ** 2
        self.obstacles = obstacles
        self.guess = obstacles is not None and len(obstacles) <= _GUESS_MAX_DISKS
        if obstacles is not None:
            # Slides end one clearance outside the padded disk they go round (at least rounding's worth).
            scale = max(abs(self.xmax), abs(self.ymax), float(np.max(np.abs(obstacles.centres))))
            self.margin = max(obstacles.padding, 1e-12 * scale)
        self.boundary: set[tuple[float, float]] = set()

    # ----------------------------------------------------------------- a round
    def extend_round(self, targets: np.ndarray, connect: bool) -> list[tuple[int, int, tuple[float, float], bool]]:
        """Extend the tree toward each of ``targets`` ((K, 2)): exact motions, then slides.

        Each target is extended from its nearest point of the swath of the tree as it was
        when the round began, splitting the edge there, to the motion's exact stopping
        configuration; a blocked motion then slides round the disk it stopped at. Without
        ``connect``, targets outside the dynamic domain or on the swath already are
        skipped; with it (T_b reaching for T_a's vertices), a target within ``tol`` of the
        swath over a free segment is reached where it is.

        Returns ``(index, vertex, q, reached)`` for every target that added something, in
        order: its index in ``targets``, the vertex at the end q of what it added, and
        whether q is the target itself (or, with ``connect``, its point on the swath).
        """
        tol, boundary = self.tol, self.boundary
        points, attach, slot, t_edge, dist_sq = self._nearest(targets)
        rows = np.arange(len(targets)) if connect else self._extendable(points, attach, slot, dist_sq)
        if rows.size == 0:
            return []
        attach_l = attach[rows].tolist()
        start, goal = points[rows], targets[rows]
        start_l, goal_l = start.tolist(), goal.tolist()
        distance_l = np.sqrt(dist_sq[rows]).tolist()
        stops, decided_slides = self._decide(start, goal, start_l, goal_l, distance_l)
        # Where each motion ends: its target, its stop, or nowhere (blocked at once).
        firsts: list[tuple[float, float] | None] = []
        blocked: list[int] = []
        for i, (t, p, g, d) in enumerate(zip(stops, start_l, goal_l, distance_l)):
            if t >= 1.0:
                firsts.append((g[0], g[1]))
                continue
            blocked.append(i)
            if t * d >= tol:
                q = (p[0] + t * (g[0] - p[0]), p[1] + t * (g[1] - p[1]))
                boundary.add(q)
                firsts.append(q)
            else:
                if attach_l[i] >= 0:
                    boundary.add((p[0], p[1]))
                firsts.append(None)
        slides: dict[int, tuple[tuple[float, float], bool]] = {}
        if blocked and self.obstacles is not None:
            undecided = [i for i in blocked if i not in decided_slides]
            if undecided:
                at = [firsts[i] or (start_l[i][0], start_l[i][1]) for i in undecided]
                decided_slides.update(zip(undecided, self._slide_ends(at, [goal_l[i] for i in undecided])))
            for i in blocked:
                slid = decided_slides[i]
                if slid is not None:
                    slides[i] = slid
                    if slid[1]:
                        boundary.add(slid[0])
        # Insert: one batched call for the first vertex of every extension (the motion's
        # end, or the slide's when blocked at once; edges split where needed, several
        # splits of one edge chained in order), one more for slides after a motion.
        rows_l = rows.tolist()
        out: list[tuple[int, int, tuple[float, float], bool]] = []
        inserted, child_xy = [], []
        for i, first in enumerate(firsts):
            slid = slides.get(i)
            if first is None and slid is None:
                continue
            if connect and attach_l[i] >= 0 and distance_l[i] <= tol and stops[i] >= 1.0:
                # The target is at a vertex of this tree already (within tol, over a free segment).
                out.append((rows_l[i], attach_l[i], (start_l[i][0], start_l[i][1]), True))
                continue
            inserted.append(i)
            child_xy.append(first if first is not None else slid[0])
        if inserted:
            tree = self.tree
            chosen = rows[inserted]
            ids = tree.add_children(attach[chosen], slot[chosen], t_edge[chosen], points[chosen], np.array(child_xy, dtype=float)).tolist()
            then = [k for k, i in enumerate(inserted) if firsts[i] is not None and i in slides]
            if then:
                ends = np.array([slides[inserted[k]][0] for k in then], dtype=float)
                more = tree.add_children(np.array([ids[k] for k in then], dtype=np.int64), np.full(len(then), -1, dtype=np.int64), np.zeros(len(then)), ends, ends).tolist()
                for k, vertex in zip(then, more):
                    ids[k] = vertex
                    child_xy[k] = slides[inserted[k]][0]
            for k, i in enumerate(inserted):
                out.append((rows_l[i], ids[k], child_xy[k], i not in slides and stops[i] >= 1.0))
        out.sort()
        return out

    def _nearest(self, targets: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Nearest points of the swath: ``(points, attach, slot, t, dist_sq)``.

        ``attach`` is the vertex id where the nearest point is a vertex (an edge's end
        within ``tol``), else -1 and the point lies at parameter ``t`` of edge ``slot``.
        """
        return self.tree.nearest_points(targets, self.tol)

    def _extendable(self, points: np.ndarray, attach: np.ndarray, slot: np.ndarray, dist_sq: np.ndarray) -> np.ndarray:
        """Rows of the targets to extend toward: not on the swath and inside the dynamic domain.

        A boundary vertex's domain is the disk of the domain radius around it; so is that
        of a point inside an edge between two boundary vertices. Other points' domains
        are the whole plane.
        """
        active = dist_sq > self.tol * self.tol
        if self.boundary:
            far = np.flatnonzero(active & (dist_sq > self.domain_radius_sq))
            if far.size:
                boundary = self.boundary
                tree = self.tree
                has_edges = tree.num_edges() > 0
                ends_a = tree.edge_origins[slot[far]].tolist() if has_edges else [None] * far.size
                ends_b = tree.edge_destinations[slot[far]].tolist() if has_edges else [None] * far.size
                for j, vertex, q, a, b in zip(far.tolist(), attach[far].tolist(), points[far].tolist(), ends_a, ends_b):
                    if (q[0], q[1]) in boundary if vertex >= 0 else ((a[0], a[1]) in boundary and (b[0], b[1]) in boundary):
                        active[j] = False
        return np.flatnonzero(active)

    def _decide(self, start: np.ndarray, goal: np.ndarray, start_l: list, goal_l: list, distance_l: list) -> tuple[list[float], dict[int, tuple[tuple[float, float], bool] | None]]:
        """The motions' stopping parameters, and the slides of those whose stop was guessed.

        With few disks, the stops are guessed first (the first entry into a padded disk),
        the slides proposed from the guessed stops, and motions and slides decided by the
        checker in one batched call; a slide counts only where the checker's stop is the
        guess exactly. Otherwise the motions alone are decided. Returns ``(stops,
        slides)`` with ``slides[i]`` as :meth:`_slide_ends` gives it.
        """
        if not self.guess:
            return stopping_parameters(self.checker, start, goal).tolist(), {}
        tol = self.tol
        guess, disk = self._guess_stops(start, goal)
        guess = guess.tolist()
        rows, at = [], []
        for i, (t, p, g, d) in enumerate(zip(guess, start_l, goal_l, distance_l)):
            if t < 1.0:
                rows.append(i)
                at.append((p[0] + t * (g[0] - p[0]), p[1] + t * (g[1] - p[1])) if t * d >= tol else (p[0], p[1]))
        proposed = self._slide_moves(at, [goal_l[i] for i in rows], disk[rows]) if rows else []
        moving = [k for k, end in enumerate(proposed) if end is not None]
        slide_starts = np.array([at[k] for k in moving], dtype=float).reshape(-1, 2)
        slide_ends = np.array([proposed[k] for k in moving], dtype=float).reshape(-1, 2)
        decided = stopping_parameters(self.checker, np.concatenate((start, slide_starts)), np.concatenate((goal, slide_ends))).tolist()
        count = len(start_l)
        stops = decided[:count]
        slide_t = dict(zip(moving, decided[count:]))
        slides = {}
        for k, i in enumerate(rows):
            if stops[i] == guess[i]:
                slides[i] = self._slide_outcome(at[k], proposed[k], slide_t.get(k, 0.0))
        return stops, slides

    # ------------------------------------------------------------------ slides
    def _slide_moves(self, at: list[tuple[float, float]], targets: list, disk: np.ndarray | None = None) -> list[tuple[float, float] | None]:
        """The slides of blocked motions round the disk each one stopped at (before any stop).

        ``at`` are where motions toward ``targets`` stopped, each on (within the
        clearance of) a disk of centre c. The slide leaves along that disk's tangent, on
        the side toward the target, to where the tangent meets the tangent from the target
        to the disk grown by one clearance: from there the straight line to the target
        clears that disk. At most ``_SLIDE_WRAP`` radians are wrapped per slide; a target
        within the grown disk gets the plain tangent step toward its projection. The
        tangent leaves the disk, so only another disk can block the slide (the checker
        decides how far it goes); it is clipped to the box (convex, so all of it stays
        inside).

        ``disk`` (indices into the obstacle set) says which disk each motion stopped at
        when known; else it is the one with the nearest padded boundary.

        Returns, per motion, the slide's end, or None when there is no slide (the motion
        does not press into the disk, or the slide would be shorter than ``tol``).
        """
        obstacles = self.obstacles
        centres = obstacles.centres
        if disk is None:
            # The nearest padded boundary (chunks bound memory).
            points = np.array(at, dtype=float)
            disk = np.empty(len(points), dtype=np.int64)
            rows = max(1, (1 << 18) // len(centres))
            for begin in range(0, len(points), rows):
                part = points[begin : begin + rows]
                gap = np.hypot(part[:, None, 0] - centres[None, :, 0], part[:, None, 1] - centres[None, :, 1]) - obstacles.padded_radii[None, :]
                disk[begin : begin + rows] = np.argmin(gap, axis=1)
        centre_l = centres[disk].tolist()
        padded_l = obstacles.padded_radii[disk].tolist()
        tol, margin, wrap_max = self.tol, self.margin, _SLIDE_WRAP
        ends: list[tuple[float, float] | None] = []
        for (px, py), (tx, ty), (cx, cy), padded in zip(at, targets, centre_l, padded_l):
            ox, oy = px - cx, py - cy
            rho = math.hypot(ox, oy)
            ux, uy = tx - px, ty - py
            if rho == 0.0 or ux * ox + uy * oy >= 0.0:
                ends.append(None)  # not pressing into this disk
                continue
            nx, ny = ox / rho, oy / rho
            inward = ux * nx + uy * ny
            vx, vy = ux - inward * nx, uy - inward * ny  # the target's pull along the tangent
            turn = 1.0 if nx * vy - ny * vx >= 0.0 else -1.0
            grown = max(rho, padded) + margin
            sx, sy = tx - cx, ty - cy
            far = math.hypot(sx, sy)
            if far > grown:
                # Round to where the tangent from the target touches the grown disk.
                half = math.acos(grown / far)
                ahead = math.atan2(sy, sx) - math.atan2(ny, nx)
                wrap = min((turn * (ahead + half)) % (2 * math.pi), (turn * (ahead - half)) % (2 * math.pi), wrap_max)
                cw, sw = math.cos(wrap), turn * math.sin(wrap)
                ex, ey = nx * cw - ny * sw, nx * sw + ny * cw
                k = grown / (1.0 + cw)
                mx, my = cx + k * (nx + ex) - px, cy + k * (ny + ey) - py
            else:
                mx, my = vx, vy
            # Clip to the box: the largest s <= 1 with p + s m inside.
            scale = 1.0
            for value, m, low, high in ((px, mx, self.xmin, self.xmax), (py, my, self.ymin, self.ymax)):
                if m > 0.0:
                    scale = min(scale, (high - value) / m)
                elif m < 0.0:
                    scale = min(scale, (low - value) / m)
            scale = max(scale, 0.0)
            mx, my = mx * scale, my * scale
            ends.append((px + mx, py + my) if math.hypot(mx, my) > tol else None)
        return ends

    def _slide_outcome(self, at: tuple[float, float], end: tuple[float, float] | None, t: float) -> tuple[tuple[float, float], bool] | None:
        """``(end, blocked)`` of the slide from ``at`` toward ``end`` stopped at parameter t,
        or None if there is no slide or it adds less than ``tol``."""
        if end is None:
            return None
        (px, py), (ex, ey) = at, end
        if t >= 1.0:
            return (ex, ey), False
        if t * math.hypot(ex - px, ey - py) >= self.tol:
            return (px + t * (ex - px), py + t * (ey - py)), True
        return None

    def _slide_ends(self, at: list[tuple[float, float]], targets: list) -> list[tuple[tuple[float, float], bool] | None]:
        """The slides (:meth:`_slide_moves`) decided by the checker in one batched call: per
        motion ``(end, blocked)``, or None when there is none or it adds less than ``tol``."""
        ends = self._slide_moves(at, targets)
        moving = [i for i, end in enumerate(ends) if end is not None]
        result: list[tuple[tuple[float, float], bool] | None] = [None] * len(at)
        if moving:
            stops = stopping_parameters(self.checker, np.array([at[i] for i in moving], dtype=float), np.array([ends[i] for i in moving], dtype=float)).tolist()
            for i, t in zip(moving, stops):
                result[i] = self._slide_outcome(at[i], ends[i], t)
        return result

    def _guess_stops(self, starts: np.ndarray, ends: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """A guess of the checker's stopping parameters: the first entry into a padded disk
        (1.0 if none), and that disk's index. Only a guess, which the checker confirms or not."""
        t = self.obstacles.entering_matrix(starts, ends)
        disk = t.argmin(axis=1)
        first = t[np.arange(len(t)), disk]
        return np.where(first <= 1.0, first, 1.0), disk


class RRTConnectPlanner(Planner):
    """:func:`rrt_connect` behind the one planner interface (its G is both trees)."""

    name = "rrt_connect"
    label = "RRT-Connect"
    graph_label = "RRT-Connect trees"
    summary = "balanced bidirectional RRT with sliding and a dynamic domain"
    options = ("seed", "tol", "clearance")

    def solve(self, start, goal, termination, rng):
        s = self.setup
        return rrt_connect(
            s.cspace, start, goal, s.edge_creator, s.distance_computator, s.collision_checker,
            numIt=termination.max_iterations, tol=s.tol, rng=rng, time_limit=termination.time_limit,
        )

    def no_path_graph(self, start, goal):
        """Both trees, each holding its root only."""
        start_tree, goal_tree = Tree(), Tree()
        start_tree.add_vertex((float(start[0]), float(start[1])))
        goal_tree.add_vertex((float(goal[0]), float(goal[1])))
        return TreePair(start_tree, goal_tree)
