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
from geometry import get_euclidean_distance
from graph import Tree
from obstacle import DiskObstacleSet
from rrt_engine import extend_batch, extend_one_by_one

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
        certificate: when no path exists, the proof (a :class:`barrier.BarrierCertificate`:
            a closed chain of touching C-space obstacles between qI and qG); else None.
        optimal_length: the length of the shortest path (the infimum over free paths),
            where the planner knows it (``algorithm="shortest"``); else None.
    """

    solved: bool
    reason: str
    iterations: int
    seconds: float
    tree_size: int
    path_length: float = 0.0
    algorithm: str = "rrt"
    details: dict = field(default_factory=dict)
    certificate: Any = None
    optimal_length: float | None = None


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

    The iterations run in batches (:mod:`rrt_engine`) with the one-at-a-time result up
    to rounding; the termination condition is asked between batches (of at most 256
    samples), so an iteration limit is met exactly and a time limit within one batch.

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
    growth = 1.0  # vertices added per sample lately
    while True:
        reason = termination.reason(iterations)
        if reason is not None:
            break
        if numIt is not None:
            batch = min(batch, numIt - iterations)
        coins, points = sampler.draw(batch)
        to_goal = coins < pG
        alpha = np.where(to_goal[:, None], goal_xy, points)
        # One sample at a time while the tree is small and most samples add to it: nearly
        # every motion then moves the nearest points of the samples after it, which a
        # batch would have to redo. (A small tree whose samples are blocked, as in a
        # pocket, is batched: its samples do not depend on each other.)
        sequential = tree.num_edges() < _SEQUENTIAL_BELOW and growth >= 0.5
        before = tree.num_vertices()
        done, goal = (extend_one_by_one if sequential else extend_batch)(tree, alpha, to_goal, collision_checker, tol)
        growth = (tree.num_vertices() - before) / max(done, 1)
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
#: below this many edges, rrt runs its iterations one at a time
_SEQUENTIAL_BELOW = 32

# ------------------------------------------------------------------ more planners
# Bidirectional RRT, PRM and exact shortcutting on the same strategy objects as rrt().
# Nothing here samples along an edge: every motion and every segment is decided by the
# collision checker's exact stopping parameter or segment test.

# Imported here, with the planners that need them, to keep this section self-contained.
from graph import GraphCC, TreePair  # noqa: E402

__all__ += ["rrt_connect", "ProbabilisticRoadmap", "prm", "shortcut_path"]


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
    toward uniform samples alpha of ``cspace`` as in :func:`rrt`: from the nearest point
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
        collision_checker: a :class:`CollisionChecker`; its ``stopping_parameters`` (or
            ``stopping_parameter`` one motion at a time) decides every motion. Sliding
            needs the disks of a :class:`DiskCollisionChecker`; other checkers get none.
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
        :class:`PlannerResult` with ``algorithm="rrt_connect"``; its ``details`` hold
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


def _stopping_parameters(collision_checker: CollisionChecker, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """``stopping_parameter`` of every motion starts[i] -> ends[i] ((K, 2) each): one call
    where the checker offers ``stopping_parameters``; (K,) array."""
    if len(starts) == 0:
        return np.ones(0)
    batched = getattr(collision_checker, "stopping_parameters", None)
    if batched is not None:
        return np.asarray(batched(starts, ends), dtype=float).reshape(len(starts))
    return np.array([collision_checker.stopping_parameter(a, b) for a, b in zip(starts, ends)], dtype=float)


class _Grower:
    """One tree of :func:`rrt_connect`: rounds of exact extensions, slides, dynamic domain.

    Boundary vertices (where a motion stopped at an obstacle, or from which one was
    blocked at once) are kept by position, as the batched nearest-point query reports
    points. Slides need ``obstacles`` (a :class:`DiskObstacleSet`); None: no slides.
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
            return _stopping_parameters(self.checker, start, goal).tolist(), {}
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
        decided = _stopping_parameters(self.checker, np.concatenate((start, slide_starts)), np.concatenate((goal, slide_ends))).tolist()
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
            stops = _stopping_parameters(self.checker, np.array([at[i] for i in moving], dtype=float), np.array([ends[i] for i in moving], dtype=float)).tolist()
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
