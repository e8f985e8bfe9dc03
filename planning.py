"""Sampling-based planners and the strategy objects they are built from.

In the manner of OMPL, each concern is a separate piece with a small interface:

- state and motion validity: a :class:`CollisionChecker` answers for points and for
  whole segments (free or not, where the first contact is, how far a motion may go);
- sampling: a :class:`UniformSampler` draws from a ``numpy.random.Generator``;
- nearest neighbours: the tree itself (:meth:`graph.Graph.nearest_in_swath`);
- termination: a :class:`TerminationCondition` (iterations, time) says when and why to stop;
- the planner loop: :func:`rrt`, which returns the tree and a :class:`PlannerResult`.

Edge creators and distance computators keep the course's interface (``make_edge``,
``get_distance``).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np
import numpy.random  # noqa: F401  (numpy imports it lazily: pay that at import, not in plan())

from edge import EdgeStraight
from geometry import get_euclidean_distance, segment_offset_distance_sq
from graph import Tree
from obstacle import DiskObstacleSet
from rrt_engine import extend_batch

__all__ = [
    "EdgeCreator",
    "StraightEdgeCreator",
    "DistanceComputator",
    "EuclideanDistanceComputator",
    "CollisionChecker",
    "EmptyCollisionChecker",
    "DiskCollisionChecker",
    "UniformSampler",
    "TerminationCondition",
    "PlannerResult",
    "path_length",
    "rrt",
]


# ----------------------------------------------------------------------------- edges
class EdgeCreator:
    """Makes the edge object between two states."""

    def make_edge(self, s1: Sequence[float], s2: Sequence[float]) -> Any:
        """Return an Edge from state s1 to state s2."""
        raise NotImplementedError


class StraightEdgeCreator(EdgeCreator):
    """Straight edges; ``step_size`` spaces the states drawn along them."""

    def __init__(self, step_size: float = 0.1):
        self.step_size = step_size

    def make_edge(self, s1: Sequence[float], s2: Sequence[float]) -> EdgeStraight:
        return EdgeStraight(s1, s2, self.step_size)


# -------------------------------------------------------------------------- distance
class DistanceComputator:
    """Distance between two states."""

    def get_distance(self, s1: Sequence[float], s2: Sequence[float]) -> float:
        raise NotImplementedError


class EuclideanDistanceComputator(DistanceComputator):
    """Euclidean distance between positions (the swath nearest query assumes it)."""

    def get_distance(self, s1: Sequence[float], s2: Sequence[float]) -> float:
        return get_euclidean_distance(s1[:2], s2[:2])


def path_length(path: Sequence[Sequence[float]]) -> float:
    """Total Euclidean length of a polyline given as a sequence of (x, y); 0 for < 2 points."""
    if len(path) < 2:
        return 0.0
    xy = np.asarray(path, dtype=float)[:, :2]
    return float(np.sum(np.hypot(*np.diff(xy, axis=0).T)))


# ------------------------------------------------------------------ collision checking
class CollisionChecker:
    """State and motion validity for a point robot in C-space.

    ``is_in_collision`` and ``is_checking_required`` are the course's interface; the
    segment methods are what exact planners need.
    """

    def is_in_collision(self, state: Sequence[float]) -> bool:
        """Whether the state is in collision (outside the free space)."""
        raise NotImplementedError

    def is_checking_required(self) -> bool:
        """Whether any state can be in collision at all."""
        return True

    def is_state_valid(self, state: Sequence[float]) -> bool:
        """Whether the state is collision-free."""
        return not self.is_in_collision(state)

    def is_segment_free(self, a: Sequence[float], b: Sequence[float]) -> bool:
        """Whether every point of the straight segment a-b is collision-free."""
        raise NotImplementedError

    def first_contact(self, a: Sequence[float], b: Sequence[float]) -> float | None:
        """Smallest t in [0, 1] where a + t (b - a) is in collision, or None."""
        raise NotImplementedError

    def stopping_parameter(self, a: np.ndarray, b: np.ndarray) -> float:
        """How far a planner may move from collision-free a toward b: 1.0 (all the way) or t < 1."""
        raise NotImplementedError

    def stopping_parameters(self, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
        """:meth:`stopping_parameter` for many motions: (K, 2) starts and ends -> (K,)."""
        return np.array([self.stopping_parameter(a, b) for a, b in zip(starts, ends)], dtype=float).reshape(len(starts))

    def stopping_configuration(self, a: Sequence[float], b: Sequence[float]) -> tuple[np.ndarray, bool]:
        """The stopping configuration q_s of the motion from a toward b.

        Returns ``(q_s, reached)``: ``q_s`` of shape (2,) is ``b`` itself if the whole
        segment is free (``reached`` True), else the last configuration before the
        first contact, backed off so that it is strictly free (possibly ``a``).
        """
        a = np.asarray(a, dtype=float)[:2]
        b = np.asarray(b, dtype=float)[:2]
        t = self.stopping_parameter(a, b)
        if t >= 1.0:
            return b.copy(), True
        return a + t * (b - a), False


class EmptyCollisionChecker(CollisionChecker):
    """No obstacles at all."""

    def is_in_collision(self, state: Sequence[float]) -> bool:
        return False

    def is_checking_required(self) -> bool:
        return False

    def is_segment_free(self, a: Sequence[float], b: Sequence[float]) -> bool:
        return True

    def first_contact(self, a: Sequence[float], b: Sequence[float]) -> float | None:
        return None

    def stopping_parameter(self, a: np.ndarray, b: np.ndarray) -> float:
        return 1.0

    def stopping_parameters(self, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
        return np.ones(len(starts))


class DiskCollisionChecker(CollisionChecker):
    """Exact collision checking for a disk robot among disk obstacles in a rectangle.

    A centre position is free iff it lies in [r, Xmax - r] x [r, Ymax - r] (walls may be
    touched) and farther than r + r_o from every obstacle centre (obstacles may not).
    A segment with both ends in the box stays in it (the box is convex), so segments are
    checked against the obstacles only, analytically.

    Args:
        robot_radius: r, the robot's radius.
        xmax, ymax: the workspace is [0, xmax] x [0, ymax].
        obstacles: (n, 3) array of (x, y, r_o), e.g. from
            :func:`obstacle.parse_circular_obstacles`.
        clearance: the margin (a length) that planners keep from obstacles at stopping
            configurations; default ``1e-9 * max(xmax, ymax)``, far above rounding
            error and far below any gap worth planning through.
    """

    def __init__(self, robot_radius: float, xmax: float, ymax: float, obstacles: np.ndarray, clearance: float | None = None):
        self.robot_radius = float(robot_radius)
        self.xmax = float(xmax)
        self.ymax = float(ymax)
        if clearance is None:
            clearance = 1e-9 * max(self.xmax, self.ymax)
        self.clearance = float(clearance)
        self.obstacles = DiskObstacleSet.from_obstacles(obstacles, self.robot_radius, self.xmax, self.ymax, self.clearance)
        self.bounds = self.obstacles.bounds

    def in_bounds(self, state: Sequence[float]) -> bool:
        """Whether the centre position lies in the closed box [r, Xmax - r] x [r, Ymax - r]."""
        (xmin, xmax), (ymin, ymax) = self.bounds
        return xmin <= state[0] <= xmax and ymin <= state[1] <= ymax

    def colliding_obstacle(self, state: Sequence[float]) -> int | None:
        """Index (in the caller's obstacle list) of an obstacle the robot at ``state`` touches."""
        return self.obstacles.colliding_obstacle(state)

    def is_in_collision(self, state: Sequence[float]) -> bool:
        return not self.in_bounds(state) or self.obstacles.colliding_obstacle(state) is not None

    def is_checking_required(self) -> bool:
        return True

    def is_segment_free(self, a: Sequence[float], b: Sequence[float]) -> bool:
        return self.in_bounds(a) and self.in_bounds(b) and self.obstacles.segment_free(a, b)

    def first_contact(self, a: Sequence[float], b: Sequence[float]) -> float | None:
        return self.obstacles.first_contact(a, b)

    def stopping_parameter(self, a: np.ndarray, b: np.ndarray) -> float:
        return self.obstacles.stopping_parameter(a, b)

    def stopping_parameters(self, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
        return self.obstacles.stopping_parameters(starts, ends)


# --------------------------------------------------------------------------- sampling
class UniformSampler:
    """Uniform samples from a box, drawn from a ``numpy.random.Generator`` in blocks.

    Every sample comes with a uniform "coin" in [0, 1) that a planner may use for its own
    random choices (such as goal bias). The stream of (coin, sample) pairs is a pure
    function of the generator's state: however the caller groups its requests (one at a
    time or in batches), the i-th pair is always the same.

    Args:
        bounds: ``((xmin, xmax), (ymin, ymax))``.
        rng: the generator to draw from.
        block: how many pairs to draw per call to the generator.
    """

    def __init__(self, bounds: Sequence[Sequence[float]], rng: np.random.Generator, block: int = 1024):
        (xmin, xmax), (ymin, ymax) = bounds
        self.low = np.array([xmin, ymin], dtype=float)
        self.span = np.array([xmax - xmin, ymax - ymin], dtype=float)
        self.rng = rng
        self.block = int(block)
        self._buffer = np.empty((0, 3))
        self._next = 0

    def _fill(self, count: int) -> None:
        """Make sure at least ``count`` unread pairs are buffered."""
        while len(self._buffer) - self._next < count:
            draws = self.rng.random((self.block, 3))
            draws[:, 1:] = self.low + draws[:, 1:] * self.span
            self._buffer = np.concatenate((self._buffer[self._next :], draws))
            self._next = 0

    def draw(self, count: int) -> tuple[np.ndarray, np.ndarray]:
        """The next ``count`` pairs: coins of shape (count,) and samples of shape (count, 2)."""
        self._fill(count)
        rows = self._buffer[self._next : self._next + count]
        self._next += count
        return rows[:, 0], rows[:, 1:]

    def unread(self, count: int) -> None:
        """Give back the last ``count`` pairs drawn: the next draws return them again."""
        if not 0 <= count <= self._next:
            raise ValueError(f"cannot give back {count} pairs, only {self._next} are buffered")
        self._next -= count

    def sample_with_coin(self) -> tuple[float, float, float]:
        """The next pair as plain floats: (coin, x, y)."""
        self._fill(1)
        u, x, y = self._buffer[self._next].tolist()
        self._next += 1
        return u, x, y

    def sample(self) -> np.ndarray:
        """The next sample, shape (2,) (its coin is consumed too)."""
        _, x, y = self.sample_with_coin()
        return np.array([x, y])


# ------------------------------------------------------------------------ termination
class TerminationCondition:
    """Stop after ``max_iterations`` iterations or ``time_limit`` seconds (None: no limit).

    Call :meth:`start` when planning starts, then :meth:`reason` with the number of
    iterations done so far: it returns None to go on, else the sentence saying why to stop.
    """

    def __init__(self, max_iterations: int | None = None, time_limit: float | None = None):
        self.max_iterations = max_iterations
        self.time_limit = time_limit
        self._deadline = math.inf
        self.started = 0.0

    def start(self) -> None:
        self.started = time.perf_counter()
        self._deadline = self.started + self.time_limit if self.time_limit is not None else math.inf

    def elapsed(self) -> float:
        """Seconds since :meth:`start`."""
        return time.perf_counter() - self.started

    def reason(self, iterations: int) -> str | None:
        if self.max_iterations is not None and iterations >= self.max_iterations:
            return f"iteration limit: no path after {iterations} iterations"
        if time.perf_counter() >= self._deadline:
            return f"time limit: no path after {self.time_limit:g} s"
        return None


@dataclass
class PlannerResult:
    """What a planning call did.

    Attributes:
        solved: whether a path was found.
        reason: a sentence: "solved", or which limit stopped the search.
        iterations: planner iterations (samples) used.
        seconds: wall-clock time of the call.
        tree_size: vertices in the tree (or trees, or roadmap).
        path_length: length of the returned path (0.0 if none).
        algorithm: the planner's name.
        details: anything planner-specific (e.g. shortcut lengths).
    """

    solved: bool
    reason: str
    iterations: int
    seconds: float
    tree_size: int
    path_length: float = 0.0
    algorithm: str = "rrt"
    details: dict = field(default_factory=dict)


# ---------------------------------------------------------------------------- planners
def rrt(
    cspace: Sequence[Sequence[float]],
    qI: Sequence[float],
    qG: Sequence[float],
    edge_creator: EdgeCreator,
    distance_computator: DistanceComputator,
    collision_checker: CollisionChecker,
    pG: float = 0.1,
    numIt: int | None = 100_000,
    tol: float = 1e-3,
    *,
    rng: np.random.Generator | None = None,
    time_limit: float | None = None,
) -> tuple[Tree, int, int | None, PlannerResult]:
    """Single-tree RRT of LaValle, Planning Algorithms, section 5.5.3, with exact motions.

    Each iteration takes alpha = qG with probability ``pG``, else a uniform sample of
    ``cspace``; finds the nearest point q_n of the tree's swath (splitting the edge there
    when it is interior); and extends the segment q_n -> alpha to the stopping
    configuration q_s given by the collision checker (alpha itself if the segment is
    free). Planning ends when qG joins the tree or the termination condition fires.

    Args:
        cspace: ``((xmin, xmax), (ymin, ymax))`` to sample from.
        qI, qG: start and goal positions (extra entries such as a heading are ignored).
        edge_creator: makes the tree's ``Edge`` objects on request.
        distance_computator: measures the result's path length.
        collision_checker: a :class:`CollisionChecker`; qI and qG must be free.
        pG: probability of sampling the goal, in [0, 1].
        numIt: iteration limit (None: none).
        tol: a length; a nearest point closer than this to a vertex uses the vertex, and
            motions shorter than this are not added.
        rng: random generator (a fresh unseeded one by default).
        time_limit: seconds (None: none).

    Returns:
        ``(tree, root, goal, result)``: the tree, the root's id, the goal's vertex id or
        None when no path was found, and a :class:`PlannerResult`.
    """
    termination = TerminationCondition(numIt, time_limit)
    termination.start()
    rng = np.random.default_rng() if rng is None else rng
    tree = Tree(edge_creator, bounds=cspace)
    start = np.array([float(qI[0]), float(qI[1])])
    goal_xy = np.array([float(qG[0]), float(qG[1])])
    root = tree.add_vertex(start)
    if start[0] == goal_xy[0] and start[1] == goal_xy[1]:
        return tree, root, root, PlannerResult(True, "solved", 0, termination.elapsed(), 1)
    sampler = UniformSampler(cspace, rng)
    goal = None
    iterations = 0
    batch = _BATCH_MIN
    while True:
        reason = termination.reason(iterations)
        if reason is not None:
            break
        if numIt is not None:
            batch = min(batch, numIt - iterations)
        coins, points = sampler.draw(batch)
        to_goal = coins < pG
        alpha = np.where(to_goal[:, None], goal_xy, points)
        done, goal = extend_batch(tree, alpha, to_goal, collision_checker, tol)
        iterations += done
        sampler.unread(batch - done)  # samples the batch did not use come again next time
        if goal is not None:
            reason = "solved"
            break
        # Small batches while the tree is small (most samples add), larger as it fills.
        batch = min(2 * batch, _BATCH_MAX)
    seconds = termination.elapsed()
    result = PlannerResult(goal is not None, reason, iterations, seconds, tree.num_vertices())
    if goal is not None:
        path = tree.get_path(root, goal)
        result.path_length = float(sum(distance_computator.get_distance(p, q) for p, q in zip(path, path[1:])))
    return tree, root, goal, result


#: bounds on how many RRT iterations are computed together (see rrt_engine)
_BATCH_MIN = 8
_BATCH_MAX = 256

# ------------------------------------------------------------------ more planners
# Bidirectional RRT, PRM and exact shortcutting on the same strategy objects as rrt().
# Nothing here samples along an edge: every motion and every segment is decided by the
# collision checker's exact stopping parameter or segment test.

# Imported here, with the planners that need them, to keep this section self-contained.
from graph import GraphCC, SwathNearest, TreePair, frontiers  # noqa: E402

__all__ += ["rrt_connect", "ProbabilisticRoadmap", "prm", "shortcut_path"]


#: rrt_connect draws its samples in rounds of adaptive size within these bounds
_ROUND_MIN = 8
_ROUND_MAX = 1024
#: ... sized so that about this many samples of a round pass the dynamic-domain test
_ROUND_ACCEPTED = 6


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

    Two trees grow, T_a from qI and T_b from qG. For each uniform sample alpha of
    ``cspace``, the tree with fewer vertices grows toward alpha as in :func:`rrt` (the
    nearest point q_n of its swath, splitting the edge there, and the motion to the
    stopping configuration q_s); the other tree then extends from the nearest point of
    its own swath toward q_s, to its stopping configuration. When it reaches q_s the
    trees meet and the path is qI ... q_s ... qG. The first sample is qG itself, so a free
    straight line is found at once.

    Two additions keep the trees growing among many obstacles, where a tree's frontier
    vertices sit on obstacle boundaries and most samples pull them straight into the
    obstacle they touch:

    - dynamic domain (Yershova, Jaillet, Simeon, LaValle, ICRA 2005): a sample whose
      nearest point is a *boundary vertex* (where a motion was blocked) and lies farther
      than ``domain_radius`` from it is skipped at the cost of a nearest-point query;
    - sliding (``slide``): a motion blocked by an obstacle disk continues from where it
      stopped along the disk's tangent, toward the projection of its target on the
      tangent, again to the exact stopping configuration (clipped to the box).

    Samples are drawn in rounds; a round's dynamic-domain test looks at the trees as
    they were when it began (one vectorised query), and the tree that grows is chosen
    anew each round (the smaller one). Everything else is done sample by sample, in
    order, on the current trees, with exact motions only.

    Args:
        cspace: ``((xmin, xmax), (ymin, ymax))`` to sample from.
        qI, qG: start and goal positions (extra entries such as a heading are ignored);
            both must be free.
        edge_creator: makes the trees' ``Edge`` objects on request.
        distance_computator: measures the result's path length.
        collision_checker: a :class:`CollisionChecker`; ``stopping_parameter`` decides
            every motion. Sliding needs the disk obstacles of a :class:`DiskCollisionChecker`
            and is skipped for other checkers.
        numIt: iteration limit (samples drawn, skipped ones included; None: none).
        tol: a length; nearest points closer than this to a vertex use the vertex, and
            motions shorter than this add nothing.
        rng: random generator (a fresh unseeded one by default).
        time_limit: seconds (None: none).
        domain_radius: the dynamic-domain radius (a length); None: twice the median
            C-space obstacle radius (r + r_o), at least 1 % of the box's diagonal;
            ``math.inf``: no dynamic domain (plain balanced RRT-Connect).
        slide: whether blocked motions slide along the obstacle they hit.

    Returns:
        ``(trees, path, result)``: a :class:`graph.TreePair` (``draw(ax)`` draws both
        trees; ``connection`` is where they met), the path as a list of ``(x, y)`` tuples
        of floats from exactly qI's position to exactly qG's, ``[]`` when no path was
        found within the limits (``result.reason`` says which limit), and a
        :class:`PlannerResult` with ``algorithm="rrt_connect"`` whose ``details`` hold
        the two trees' sizes, the samples that passed the dynamic-domain test and the
        domain radius used.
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
    if not isinstance(obstacles, DiskObstacleSet):
        obstacles = None
    if domain_radius is None:
        domain_radius = _default_domain_radius(cspace, obstacles)
    domain_radius = float(domain_radius)
    if not domain_radius > 0:
        raise ValueError(f"domain_radius must be a positive length (or math.inf), got {domain_radius!r}")
    growers = (
        _Grower(trees.start_tree, collision_checker, cspace, tol, domain_radius, obstacles if slide else None),
        _Grower(trees.goal_tree, collision_checker, cspace, tol, domain_radius, obstacles if slide else None),
    )
    (xmin, xmax), (ymin, ymax) = cspace
    low = np.array([xmin, ymin], dtype=float)
    span = np.array([xmax - xmin, ymax - ymin], dtype=float)
    iterations = 0
    accepted = 0
    reason = None
    meeting: tuple[int, int] | None = None  # (vertex of the start tree, vertex of the goal tree)
    if start[0] == goal[0] and start[1] == goal[1]:
        meeting = (trees.start_root, trees.goal_root)
    round_size = _ROUND_MIN
    first = True
    while meeting is None:
        reason = termination.reason(iterations)
        if reason is not None:
            break
        if first:
            samples = goal[None, :]  # the straight line first
            first = False
        else:
            count = round_size if numIt is None else max(1, min(round_size, numIt - iterations))
            samples = low + rng.random((count, 2)) * span
        # Balanced: the smaller tree grows toward the samples (ties: the start tree).
        a_side = 0 if trees.start_tree.num_vertices() <= trees.goal_tree.num_vertices() else 1
        grower_a, grower_b = growers[a_side], growers[1 - a_side]
        passed = np.flatnonzero(grower_a.in_domain(samples))
        accepted += len(passed)
        used = len(samples)
        grown = grower_a.grow_many(samples[passed], connect=False)
        if grown:
            # T_b reaches for T_a's new vertices in the order they were added.
            joined = grower_b.grow_many(np.array([q for _, _, q, _ in grown]), connect=True)
            if joined and joined[-1][3]:
                index, vertex_b, _, _ = joined[-1]
                vertex_a = grown[index][1]
                meeting = (vertex_a, vertex_b) if a_side == 0 else (vertex_b, vertex_a)
        iterations += used
        # About _ROUND_ACCEPTED samples per round pass the test: cheap rounds when most are skipped.
        rate = max(len(passed), 1) / len(samples)
        round_size = int(min(max(_ROUND_ACCEPTED / rate, _ROUND_MIN), _ROUND_MAX))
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
            "samples_in_domain": accepted,
            "domain_radius": domain_radius,
        },
    )
    if path:
        result.path_length = float(sum(distance_computator.get_distance(p, q) for p, q in zip(path, path[1:])))
    return trees, path, result


def _default_domain_radius(cspace: Sequence[Sequence[float]], obstacles: DiskObstacleSet | None) -> float:
    """Twice the median C-space obstacle radius, at least 1 % of the box's diagonal."""
    (xmin, xmax), (ymin, ymax) = cspace
    floor = 0.01 * math.hypot(xmax - xmin, ymax - ymin)
    if obstacles is None or len(obstacles) == 0:
        return max(floor, 5.0 * floor)
    return max(2.0 * float(np.median(obstacles.radii)), floor)


def _nearest_swath_points(tree: Tree, queries: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For (K, 2) queries: the nearest point of the tree's swath, its squared distance, and
    whether it is a vertex (an edge's end within ``tol``, as :meth:`Graph.nearest_in_swath`
    decides). One vectorised query; the tree needs at least one vertex."""
    if tree.num_edges() == 0:
        root = tree.vertices[0]
        offset = queries - root
        return np.repeat(root[None, :], len(queries), axis=0), np.einsum("ij,ij->i", offset, offset), np.ones(len(queries), dtype=bool)
    origins = tree.edge_origins
    ends = tree.edge_destinations
    if hasattr(tree, "nearest_edges"):
        slot, t, dist_sq = tree.nearest_edges(queries)
    else:  # a dense scan, for graphs without the batched query
        step = ends - origins
        fx = origins[None, :, 0] - queries[:, 0, None]
        fy = origins[None, :, 1] - queries[:, 1, None]
        len_sq = np.maximum(step[:, 0] ** 2 + step[:, 1] ** 2, 1e-300)[None, :]
        t_all = np.clip(-(fx * step[None, :, 0] + fy * step[None, :, 1]) / len_sq, 0.0, 1.0)
        d_all = (fx + t_all * step[None, :, 0]) ** 2 + (fy + t_all * step[None, :, 1]) ** 2
        slot = np.argmin(d_all, axis=1)
        rows = np.arange(len(queries))
        t, dist_sq = t_all[rows, slot], d_all[rows, slot]
    a = origins[slot]
    b = ends[slot]
    length = np.hypot(b[:, 0] - a[:, 0], b[:, 1] - a[:, 1])
    at_a = t * length <= tol
    at_b = ~at_a & ((1.0 - t) * length <= tol)
    t_used = np.where(at_a, 0.0, np.where(at_b, 1.0, t))
    return a + t_used[:, None] * (b - a), dist_sq, at_a | at_b


def _stopping_parameters(collision_checker: CollisionChecker, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """``stopping_parameter`` of every motion starts[i] -> ends[i] ((K, 2) each) in one call
    where the checker offers ``stopping_parameters``; (K,) array."""
    if len(starts) == 0:
        return np.ones(0)
    batched = getattr(collision_checker, "stopping_parameters", None)
    if batched is not None:
        return np.asarray(batched(starts, ends), dtype=float).reshape(len(starts))
    return np.array([collision_checker.stopping_parameter(a, b) for a, b in zip(starts, ends)], dtype=float)


class _Grower:
    """One tree of :func:`rrt_connect`: exact extensions, sliding and the dynamic domain.

    Boundary vertices (where a motion stopped at an obstacle, or from which one was
    blocked at once) are kept by position, which is how batched nearest-point queries
    report them.
    """

    def __init__(self, tree: Tree, collision_checker: CollisionChecker, cspace: Sequence[Sequence[float]], tol: float, domain_radius: float, obstacles: DiskObstacleSet | None):
        self.tree = tree
        self.checker = collision_checker
        self.stopping_parameter = collision_checker.stopping_parameter
        self.low = np.array([cspace[0][0], cspace[1][0]], dtype=float)
        self.high = np.array([cspace[0][1], cspace[1][1]], dtype=float)
        self.tol = float(tol)
        self.domain_radius = domain_radius
        self.obstacles = obstacles if obstacles is not None and len(obstacles) else None
        self.boundary: set[tuple[float, float]] = set()

    def in_domain(self, samples: np.ndarray) -> np.ndarray:
        """(K,) bool: which samples the dynamic domain lets this tree grow toward."""
        accept = np.ones(len(samples), dtype=bool)
        if not self.boundary or math.isinf(self.domain_radius):
            return accept
        points, dist_sq, at_vertex = _nearest_swath_points(self.tree, samples, self.tol)
        far = np.flatnonzero(at_vertex & (dist_sq > self.domain_radius**2))
        boundary = self.boundary
        for j, key in zip(far.tolist(), points[far].tolist()):
            if tuple(key) in boundary:
                accept[j] = False
        return accept

    def grow_many(self, targets: np.ndarray, connect: bool) -> list[tuple[int, int, np.ndarray, bool]]:
        """Extend the tree toward each of ``targets`` (K, 2) in order: one exact motion, then a slide.

        Each target is handled on the tree as the earlier ones left it. The motions are
        first computed in one batch against the tree as it is now; a target whose nearest
        point is still the same reuses its batched motion, the others are recomputed.
        With ``connect`` (the tree reaching for the other tree's new vertices) it stops at
        the first target reached, and a target within ``tol`` of the swath whose
        connecting segment is free counts as reached at its nearest point.

        Returns ``(index, vertex, q, reached)`` for every target that added something: the
        vertex now at the end q of what was added and whether q is the target itself.
        """
        outcomes: list[tuple[int, int, np.ndarray, bool]] = []
        if len(targets) == 0:
            return outcomes
        tree, tol = self.tree, self.tol
        points, dist_sq, _ = _nearest_swath_points(tree, targets, tol)
        stops = _stopping_parameters(self.checker, points, targets)
        slides = self._slides(points, targets, stops, np.sqrt(dist_sq))
        for j in range(len(targets)):
            target = targets[j]
            nearest = tree.nearest_in_swath(target, tol)
            q_n = nearest.point
            fresh = not (q_n[0] == points[j, 0] and q_n[1] == points[j, 1])
            if nearest.distance <= tol:
                if connect and (self.stopping_parameter(q_n, target) if fresh else stops[j]) >= 1.0:
                    outcomes.append((j, self._attach(nearest), target, True))
                    break
                continue  # a sample on the tree adds nothing
            t = self.stopping_parameter(q_n, target) if fresh else float(stops[j])
            if t >= 1.0:
                outcomes.append((j, tree.add_child(self._attach(nearest), target), target, True))
                if connect:
                    break
                continue
            tip: int | None = None
            if t * nearest.distance >= tol:
                tip_xy = q_n + t * (target - q_n)
                tip = tree.add_child(self._attach(nearest), tip_xy)
                self._mark(tip_xy)
            else:  # blocked at once
                tip_xy = q_n
                if nearest.edge is None:
                    self._mark(q_n)
            if self.obstacles is not None:
                if fresh:
                    end, length, slide_t = self._slides(tip_xy[None, :], target[None, :], None, None, start_is_stop=True)
                    end, length, slide_t = end[0], float(length[0]), float(slide_t[0])
                else:
                    end, length, slide_t = slides[0][j], float(slides[1][j]), float(slides[2][j])
                if length > tol and slide_t * length >= tol:
                    stopped = slide_t < 1.0
                    end = end if not stopped else tip_xy + slide_t * (end - tip_xy)
                    tip = tree.add_child(self._attach(nearest) if tip is None else tip, end)
                    tip_xy = end
                    if stopped:
                        self._mark(end)
            if tip is not None:
                outcomes.append((j, tip, tip_xy, False))
        return outcomes

    def _mark(self, q: np.ndarray) -> None:
        self.boundary.add((float(q[0]), float(q[1])))

    def _attach(self, nearest: SwathNearest) -> int:
        """The vertex at a nearest point, splitting its edge if it lies inside one."""
        if nearest.edge is None:
            return nearest.vertex
        return self.tree.split_edge(*nearest.edge, nearest.t)

    def _slides(self, starts: np.ndarray, targets: np.ndarray, stops: np.ndarray | None, distances: np.ndarray | None, start_is_stop: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The slides of blocked motions along the obstacle each one stopped at.

        A motion from starts[k] toward targets[k] that stops at parameter stops[k] < 1
        ends on (within the clearance of) a disk; the slide goes from there along that
        disk's tangent toward the projection of the target on it. The tangent leaves the
        disk, so only another disk can block it. It is clipped to the box (convex, so
        all of it stays inside) and its stopping parameter computed exactly.

        Returns ``(ends, lengths, t)``: the slide's unclipped-by-obstacles end (K, 2), its
        length (K,) (0 where there is no slide: the motion was not blocked, or does not
        press into the disk) and its stopping parameter (K,). With ``start_is_stop``,
        ``starts`` are already the points where the motions stopped.
        """
        count = len(starts)
        ends = np.zeros((count, 2))
        lengths = np.zeros(count)
        slide_t = np.zeros(count)
        if self.obstacles is None or count == 0:
            return ends, lengths, slide_t
        if start_is_stop:
            rows = np.arange(count)
            at = starts
        else:
            rows = np.flatnonzero(stops < 1.0)
            if rows.size == 0:
                return ends, lengths, slide_t
            # Where each blocked motion stopped (its start when blocked at once).
            at_once = stops[rows] * distances[rows] < self.tol
            t = np.where(at_once, 0.0, stops[rows])
            at = starts[rows] + t[:, None] * (targets[rows] - starts[rows])
        centres = self.obstacles.centres
        offset = at[:, None, :] - centres[None, :, :]
        distance = np.hypot(offset[..., 0], offset[..., 1])
        disk = np.argmin(distance - self.obstacles.padded_radii[None, :], axis=1)
        pick = np.arange(len(rows))
        normal = offset[pick, disk] / np.maximum(distance[pick, disk], 1e-300)[:, None]
        push = targets[rows] - at
        inward = np.einsum("ij,ij->i", push, normal)
        tangent = push - inward[:, None] * normal
        # Clip to the box: the largest s <= 1 with at + s * tangent inside.
        with np.errstate(divide="ignore", invalid="ignore"):
            room = np.where(tangent > 0.0, (self.high - at) / tangent, np.where(tangent < 0.0, (self.low - at) / tangent, np.inf))
        scale = np.clip(np.min(room, axis=1), 0.0, 1.0)
        tangent *= scale[:, None]
        length = np.hypot(tangent[:, 0], tangent[:, 1])
        length = np.where((inward < 0.0) & (distance[pick, disk] > 0.0), length, 0.0)
        end = at + tangent
        moving = np.flatnonzero(length > self.tol)
        ends[rows] = end
        lengths[rows] = length
        if moving.size:
            slide_t[rows[moving]] = _stopping_parameters(self.checker, at[moving], end[moving])
        return ends, lengths, slide_t


# ------------------------------------------------------------------------------ PRM
def _segments_free(collision_checker: CollisionChecker, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """Exact freeness of the segments starts[i]-ends[i] ((K, 2) each, starts free): (K,) bool.

    One batched call where the checker offers ``stopping_parameters`` (a motion that may
    be driven all the way is free; the test keeps the checker's clearance, so it can only
    err on the safe side), else ``is_segment_free`` segment by segment.
    """
    if len(starts) == 0:
        return np.zeros(0, dtype=bool)
    if getattr(collision_checker, "stopping_parameters", None) is not None:
        return _stopping_parameters(collision_checker, starts, ends) >= 1.0
    return np.array([collision_checker.is_segment_free(a, b) for a, b in zip(starts, ends)], dtype=bool)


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
        collision_checker: a :class:`CollisionChecker` (points and segments).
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
        block = 4096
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
        free = _segments_free(self.collision_checker, vertices[u], vertices[v])[inverse]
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
        free = np.flatnonzero(_segments_free(self.collision_checker, vertices[a], vertices[b]))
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
        collision_checker: a :class:`CollisionChecker`.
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
        and names the limit), and a :class:`PlannerResult` (``algorithm="prm"``;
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


# ------------------------------------------------------------------------ shortcut
#: shortcut_path: candidate pairs drawn per round, and rounds at most
SHORTCUT_CANDIDATES = 96
SHORTCUT_ROUNDS = 24


def shortcut_path(
    path: Sequence[Sequence[float]],
    collision_checker: CollisionChecker,
    *,
    rng: np.random.Generator | None = None,
    rounds: int = SHORTCUT_ROUNDS,
    candidates: int = SHORTCUT_CANDIDATES,
) -> list[tuple[float, float]]:
    """A shorter path: sub-paths replaced by straight segments that are exactly free.

    1. Greedy pass: from each kept vertex, jump to the farthest later vertex that a free
       segment reaches (all candidates of a vertex checked in one batched call).
    2. Random shortcuts between points *inside* segments: each round draws
       ``candidates`` pairs of positions along the path (by arc length, from ``rng``;
       half of them near each other, which cuts corners), checks all their segments at
       once, and applies the non-overlapping free ones that shorten the path most. Rounds
       stop after ``rounds`` or when one gains (almost) nothing.
    3. The greedy pass again, then collinear vertices are dropped (where the merged
       segment is free, checked again).

    Every segment of the result is an exactly checked straight segment or a piece of
    one of the input's; the pieces are checked once more at the end, and if anything
    fails (it cannot in exact arithmetic) or the result is not shorter, the input is
    returned. So the result is never longer than ``path``, starts and ends at exactly
    its first and last points, and is free wherever ``path`` was.

    Args:
        path: ``(x, y)`` positions, every segment free.
        collision_checker: the checker that certified ``path``.
        rng: the generator for step 2 (None: step 2 is skipped; the rest is
            deterministic anyway).
        rounds, candidates: the size of step 2.

    Returns:
        The new path as a list of ``(x, y)`` tuples of floats (a copy of ``path`` when
        it has fewer than 3 points or nothing could be gained).
    """
    original = [(float(q[0]), float(q[1])) for q in path]
    if len(original) < 3:
        return original
    points = np.array(original)
    checked = _greedy_shortcut(points, collision_checker)
    if rng is not None and len(checked) >= 3:
        checked = _random_shortcuts(checked, collision_checker, rng, rounds, candidates)
        checked = _greedy_shortcut(checked, collision_checker)
    checked = _drop_collinear(checked, collision_checker)
    result = [(float(x), float(y)) for x, y in checked.tolist()]
    result[0], result[-1] = original[0], original[-1]
    # Pieces of input segments start at rounded points: check every segment once more.
    ends = np.array(result)
    if not np.all(_segments_free(collision_checker, ends[:-1], ends[1:])) or path_length(result) > path_length(original):
        return original
    return result


def _greedy_shortcut(points: np.ndarray, collision_checker: CollisionChecker) -> np.ndarray:
    """From vertex 0, repeatedly jump to the farthest later vertex joined by a free segment."""
    kept = [0]
    i = 0
    last = len(points) - 1
    while i < last:
        later = np.arange(i + 2, last + 1)
        j = i + 1
        if later.size:
            free = _segments_free(collision_checker, np.repeat(points[i][None, :], later.size, axis=0), points[later])
            reach = later[free]
            if reach.size:
                j = int(reach[-1])
        kept.append(j)
        i = j
    return points[kept]


def _random_shortcuts(points: np.ndarray, collision_checker: CollisionChecker, rng: np.random.Generator, rounds: int, candidates: int) -> np.ndarray:
    """Step 2 of :func:`shortcut_path`."""
    for _ in range(int(rounds)):
        if len(points) < 3:
            break
        steps = np.hypot(*np.diff(points, axis=0).T)
        cumulative = np.concatenate(([0.0], np.cumsum(steps)))
        total = cumulative[-1]
        if total <= 0.0:
            break
        # Half global pairs, half local ones (within a few segments' length: corners).
        s1 = rng.random(candidates) * total
        spread = np.where(np.arange(candidates) % 2 == 0, total, np.minimum(total, 3.0 * float(np.median(steps))))
        s2 = np.clip(s1 + (rng.random(candidates) - 0.5) * spread, 0.0, total)
        lo, hi = np.minimum(s1, s2), np.maximum(s1, s2)
        seg_lo = np.clip(np.searchsorted(cumulative, lo, side="right") - 1, 0, len(steps) - 1)
        seg_hi = np.clip(np.searchsorted(cumulative, hi, side="right") - 1, 0, len(steps) - 1)
        useful = seg_hi > seg_lo  # within one segment nothing can be gained
        if not useful.any():
            continue
        lo, hi, seg_lo, seg_hi = lo[useful], hi[useful], seg_lo[useful], seg_hi[useful]
        frac_lo = np.where(steps[seg_lo] > 0, (lo - cumulative[seg_lo]) / np.maximum(steps[seg_lo], 1e-300), 0.0)
        frac_hi = np.where(steps[seg_hi] > 0, (hi - cumulative[seg_hi]) / np.maximum(steps[seg_hi], 1e-300), 0.0)
        a = points[seg_lo] + frac_lo[:, None] * (points[seg_lo + 1] - points[seg_lo])
        b = points[seg_hi] + frac_hi[:, None] * (points[seg_hi + 1] - points[seg_hi])
        gain = (hi - lo) - np.hypot(*(b - a).T)
        worth = np.flatnonzero(gain > 1e-12 * total)
        if worth.size == 0:
            continue
        free = _segments_free(collision_checker, a[worth], b[worth])
        good = worth[free]
        if good.size == 0:
            continue
        # Apply the best non-overlapping shortcuts (each replaces segments seg_lo..seg_hi).
        order = good[np.argsort(-gain[good], kind="stable")]
        taken: list[int] = []
        busy_lo: list[int] = []
        busy_hi: list[int] = []
        for c in order.tolist():
            if all(seg_hi[c] < l or seg_lo[c] > h for l, h in zip(busy_lo, busy_hi)):
                taken.append(c)
                busy_lo.append(int(seg_lo[c]))
                busy_hi.append(int(seg_hi[c]))
        taken.sort(key=lambda c: seg_lo[c])
        pieces = []
        cursor = 0  # next original vertex to copy
        for c in taken:
            pieces.append(points[cursor : seg_lo[c] + 1])
            pieces.append(a[c][None, :])
            pieces.append(b[c][None, :])
            cursor = int(seg_hi[c]) + 1
        pieces.append(points[cursor:])
        new_points = np.concatenate(pieces)
        # Points equal to their neighbours (a shortcut starting at a vertex) are dropped.
        keep = np.ones(len(new_points), dtype=bool)
        keep[1:] = np.any(new_points[1:] != new_points[:-1], axis=1)
        new_points = new_points[keep]
        gained = float(gain[taken].sum())
        points = new_points
        if gained <= 1e-9 * total:
            break
    return points


def _drop_collinear(points: np.ndarray, collision_checker: CollisionChecker) -> np.ndarray:
    """Drop vertices that lie (to rounding) on the segment between their neighbours, when
    that segment is free."""
    if len(points) < 3:
        return points
    kept = [points[0]]
    for i in range(1, len(points) - 1):
        a, b, c = kept[-1], points[i], points[i + 1]
        ab, bc = b - a, c - b
        cross = abs(ab[0] * bc[1] - ab[1] * bc[0])
        scale = math.hypot(*ab) * math.hypot(*bc)
        if scale == 0.0 or (cross <= 1e-12 * scale and ab @ bc > 0.0 and bool(_segments_free(collision_checker, a[None, :], c[None, :])[0])):
            continue
        kept.append(b)
    kept.append(points[-1])
    return np.array(kept)
