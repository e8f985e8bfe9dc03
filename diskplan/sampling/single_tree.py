"""The single-tree RRT of LaValle, Planning Algorithms, section 5.5.3, with exact motions.

The iterations run in batches (:mod:`diskplan.sampling.rrt_engine`) with the
one-at-a-time result.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.random  # noqa: F401  (numpy imports it lazily: pay that at import, not in plan())

from diskplan.collision.checker import CollisionChecker
from diskplan.graphs.tree import Tree
from diskplan.planning.planner import Planner
from diskplan.planning.result import PlannerResult
from diskplan.planning.strategies import DistanceComputator, EdgeCreator, UniformSampler
from diskplan.planning.termination import TerminationCondition
from diskplan.sampling.rrt_engine import extend_batch, extend_one_by_one

__all__ = ["rrt", "RRTPlanner"]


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


class RRTPlanner(Planner):
    """:func:`rrt` behind the one planner interface (its G is the tree)."""

    name = "rrt"
    label = "RRT"
    graph_label = "RRT tree"
    summary = "the book's single-tree RRT (LaValle 5.5.3), batched, exact"
    options = ("pr", "seed", "tol", "clearance")

    def solve(self, start, goal, termination, rng):
        s = self.setup
        tree, root, goal_vertex, result = rrt(
            s.cspace, start, goal, s.edge_creator, s.distance_computator, s.collision_checker,
            pG=s.pr, numIt=termination.max_iterations, tol=s.tol, rng=rng, time_limit=termination.time_limit,
        )
        return tree, (tree.get_path(root, goal_vertex) if goal_vertex is not None else []), result
