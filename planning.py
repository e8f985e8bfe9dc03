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

The other planners are built from the same pieces, each in a module of its own:
:func:`rrt_connect.rrt_connect`, :class:`prm.ProbabilisticRoadmap` with :func:`prm.prm`,
and :func:`shortcut.shortcut_path`. They import this module; it names them too
(``from planning import prm``), loading them on first use.
"""

from __future__ import annotations

import importlib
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
    "stopping_parameters",
    "segments_free",
    "rrt",
    # in modules of their own (see __getattr__)
    "rrt_connect",
    "ProbabilisticRoadmap",
    "prm",
    "shortcut_path",
]

#: names from the planners' own modules that ``planning`` offers too: name -> module
_PLANNER_MODULES = {
    "rrt_connect": "rrt_connect",
    "ProbabilisticRoadmap": "prm",
    "prm": "prm",
    "PRM_DEFAULT_SAMPLES": "prm",
    "PRM_DEFAULT_K": "prm",
    "shortcut_path": "shortcut",
    "SHORTCUT_CANDIDATES": "shortcut",
    "SHORTCUT_ROUNDS": "shortcut",
}


def __getattr__(name: str) -> Any:
    """``planning.prm`` and the like (PEP 562): the planners' modules import this one, so
    it imports them only when one of their names is first asked for."""
    module = _PLANNER_MODULES.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value  # later look-ups do not come here
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_PLANNER_MODULES))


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


# Batched questions for any checker, whether or not it offers the batched method itself:
# the planners ask these rather than a checker's optional methods.
def stopping_parameters(collision_checker: CollisionChecker, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """``stopping_parameter`` of every motion starts[i] -> ends[i] ((K, 2) each): one call
    where the checker offers ``stopping_parameters``; (K,) array."""
    if len(starts) == 0:
        return np.ones(0)
    batched = getattr(collision_checker, "stopping_parameters", None)
    if batched is not None:
        return np.asarray(batched(starts, ends), dtype=float).reshape(len(starts))
    return np.array([collision_checker.stopping_parameter(a, b) for a, b in zip(starts, ends)], dtype=float)


def segments_free(collision_checker: CollisionChecker, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """Exact freeness of the segments starts[i]-ends[i] ((K, 2) each, starts free): (K,) bool.

    One batched call where the checker offers ``stopping_parameters`` (a motion that may
    be driven all the way is free; the test keeps the checker's clearance, so it can only
    err on the safe side), else ``is_segment_free`` segment by segment.
    """
    if len(starts) == 0:
        return np.zeros(0, dtype=bool)
    if getattr(collision_checker, "stopping_parameters", None) is not None:
        return stopping_parameters(collision_checker, starts, ends) >= 1.0
    return np.array([collision_checker.is_segment_free(a, b) for a, b in zip(starts, ends)], dtype=bool)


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
