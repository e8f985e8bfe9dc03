"""The course's problem class: path planning for a circular mobile robot.

A disk robot of radius r in [0, Xmax] x [0, Ymax] among disk obstacles rotates in place
and translates along its heading, so whether it collides depends on its centre only and
the planner searches the positions

    C_free^p = {(x, y) in [r, Xmax - r] x [r, Ymax - r] :
                (x - x_o)^2 + (y - y_o)^2 > (r + r_o)^2 for every obstacle o}.

Example (the course's)::

    from midterm import CircularMobileRobotPathPlanning
    planner = CircularMobileRobotPathPlanning(0.5, 6, 5, [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)])
    G, p = planner.plan((1, 1), (5, 3))
"""

from __future__ import annotations

import math
import time
from numbers import Integral
from typing import Any
from collections.abc import Sequence

import numpy as np
import numpy.random  # noqa: F401  (numpy imports it lazily: pay that at import, not in plan())

from diskplan.collision.checker import DiskCollisionChecker
from diskplan.complete.certificate import BarrierCertificate
from diskplan.complete.contact_graph import ContactGraph
from diskplan.planning.planner import Planner, PlannerSetup
from diskplan.planning.result import PlannerResult, path_length
from diskplan.planning.strategies import EuclideanDistanceComputator, StraightEdgeCreator
from diskplan.planning.termination import TerminationCondition
from diskplan.registry import ALGORITHMS, get_planner
from diskplan.sampling.shortcut import shortcut_path
from diskplan.world.validation import configuration, finite_number, real_number
from diskplan.world.world import World

__all__ = ["DEFAULT_MAX_ITERATIONS", "DEFAULT_TIME_LIMIT", "ALGORITHMS", "DEFAULT_LENGTH_TOLERANCE", "CircularMobileRobotPathPlanning"]


#: iteration limit of :meth:`CircularMobileRobotPathPlanning.plan` by default
DEFAULT_MAX_ITERATIONS = 2_000_000
#: time limit in seconds of :meth:`CircularMobileRobotPathPlanning.plan` by default
DEFAULT_TIME_LIMIT = 10.0
#: how much longer than the optimum ``algorithm="shortest"``'s path may be, by default (0.1 %)
DEFAULT_LENGTH_TOLERANCE = 1e-3


class CircularMobileRobotPathPlanning:
    """Plans collision-free centre paths for a disk robot among disk obstacles.

    Args:
        robot_radius: r >= 0, the robot's radius.
        Xmax, Ymax: the workspace is [0, Xmax] x [0, Ymax]; each must exceed 2r.
        circular_obstacles: a list of ``(x, y, r_o)`` tuples/lists or objects with
            ``.x``, ``.y``, ``.r`` (mixed is fine). Obstacles may overlap each other or
            lie partly or wholly outside the workspace.
        pr: probability of sampling the goal in each RRT iteration, in [0, 1].
        seed: an int for reproducible runs (every ``plan`` call with the same seed and
            inputs returns the same tree and path), or None for fresh randomness.
        max_iterations: iteration limit per ``plan`` call (None: no limit).
        time_limit: seconds per ``plan`` call (None: no limit). At least one of the two
            limits must be set, so that an unsolvable world cannot hang.
        clearance: the margin kept from obstacles at stopping configurations (a length;
            default ``1e-9 * max(Xmax, Ymax)``).
        tol: nearest points closer than this to a vertex use the vertex, and motions
            shorter than this are dropped (default ``1e-7 * max(Xmax, Ymax)``).
        algorithm: a name of the registry (:data:`diskplan.registry.PLANNERS`):
            ``"rrt"`` (:func:`diskplan.sampling.rrt`), ``"rrt_connect"``
            (:func:`diskplan.sampling.rrt_connect`, two trees; ``pr`` is not used),
            ``"prm"`` (:func:`diskplan.sampling.prm`; the roadmap is built at the first
            ``plan`` and kept for later calls on this object, growing when a query needs
            it) or ``"shortest"`` (:func:`diskplan.complete.shortest_path`: the exact
            shortest path on the tangent graph, searched with A*; complete; ``pr`` and
            ``seed`` are not used, ``max_iterations`` counts A* expansions).
        shortcut: shorten every path found with :func:`shortcut.shortcut_path` (exact;
            ``last_result.details`` then holds the lengths before and after).
        length_tolerance: ``"shortest"`` only: the returned path is at most
            ``(1 + length_tolerance)`` times the optimum (``last_result.optimal_length``);
            positive.
        margin: m >= 0 (a length): the robot keeps more than m from every obstacle and
            at least m from every wall. Planning, the proof that no path exists and the
            optimum are for a robot of radius r + m (:class:`diskplan.world.World`).

    Every ``plan`` first decides exactly whether a path exists (:class:`barrier.ContactGraph`,
    built here, like the collision checker's obstacle grid, since it depends on the world
    only): if not, it returns at once with the proof in ``last_result.certificate``.

    Raises:
        TypeError, ValueError: for bad input, naming what is wrong.

    After every :meth:`plan` call, ``last_result`` is a :class:`planning.PlannerResult`
    (``solved``, ``reason``, ``iterations``, ``seconds``, ``tree_size``, ``path_length``,
    ``certificate``, ``optimal_length``).
    """

    def __init__(
        self,
        robot_radius: float,
        Xmax: float,
        Ymax: float,
        circular_obstacles: Sequence[Any],
        *,
        pr: float = 0.1,
        seed: int | None = None,
        max_iterations: int | None = DEFAULT_MAX_ITERATIONS,
        time_limit: float | None = DEFAULT_TIME_LIMIT,
        clearance: float | None = None,
        tol: float | None = None,
        algorithm: str = "rrt",
        shortcut: bool = False,
        length_tolerance: float = DEFAULT_LENGTH_TOLERANCE,
        margin: float = 0.0,
    ):
        #: the robot, its box and the obstacles, and what follows from them
        self.world = World(robot_radius, Xmax, Ymax, circular_obstacles, margin=margin)
        self.robot_radius, self.Xmax, self.Ymax = self.world.robot_radius, self.world.Xmax, self.world.Ymax
        self.margin = self.world.margin
        self.obstacles = self.world.obstacles
        planner_class = get_planner(algorithm)
        self.pr = finite_number(pr, "pr")
        if not 0.0 <= self.pr <= 1.0:
            raise ValueError(f"pr is a probability and must lie in [0, 1], got {pr!r}")
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, Integral)):
            raise TypeError(f"seed must be an int or None, got {seed!r}")
        if seed is not None and seed < 0:
            raise ValueError(f"seed must be non-negative, got {seed!r}")
        self.seed = None if seed is None else int(seed)
        if max_iterations is not None:
            if isinstance(max_iterations, bool) or not isinstance(max_iterations, Integral):
                raise TypeError(f"max_iterations must be an int or None, got {max_iterations!r}")
            if max_iterations < 1:
                raise ValueError(f"max_iterations must be at least 1, got {max_iterations!r}")
            max_iterations = int(max_iterations)
        if time_limit is not None:
            time_limit = real_number(time_limit, "time_limit")
            if not time_limit > 0 or math.isnan(time_limit):
                raise ValueError(f"time_limit must be positive seconds, got {time_limit!r}")
            if math.isinf(time_limit):
                time_limit = None
        if max_iterations is None and time_limit is None:
            raise ValueError("set max_iterations or time_limit (or both): without a limit an unsolvable world never returns")
        self.max_iterations = max_iterations
        self.time_limit = time_limit
        scale = self.world.scale
        self.clearance = 1e-9 * scale if clearance is None else finite_number(clearance, "clearance")
        if self.clearance < 0:
            raise ValueError(f"clearance must be >= 0, got {clearance!r}")
        self.tol = 1e-7 * scale if tol is None else finite_number(tol, "tol")
        if self.tol < 0:
            raise ValueError(f"tol must be >= 0, got {tol!r}")
        self.cspace = self.world.bounds
        self.edge_creator = StraightEdgeCreator(0.1 * min(self.Xmax, self.Ymax) / 10)
        self.distance_computator = EuclideanDistanceComputator()
        self.collision_checker = DiskCollisionChecker(self.world, self.clearance)
        if not isinstance(shortcut, (bool, np.bool_)):
            raise TypeError(f"shortcut must be True or False, got {shortcut!r}")
        self.algorithm = algorithm
        self.shortcut = bool(shortcut)
        self.length_tolerance = finite_number(length_tolerance, "length_tolerance")
        if not self.length_tolerance > 0:
            raise ValueError(f"length_tolerance must be positive (a relative excess over the optimum, e.g. 1e-3), got {length_tolerance!r}")
        #: the graph of touching C-space obstacles and walls: a property of the world, made
        #: here with the obstacle grid, so that every plan() only asks it (tens of us)
        self.contact_graph = ContactGraph(self.world)
        #: the planner of the registry, built once for this world and asked every query
        self.planner: Planner = planner_class(
            PlannerSetup(
                self.world, self.collision_checker, self.edge_creator, self.distance_computator, self.contact_graph,
                pr=self.pr, tol=self.tol, clearance=self.clearance, length_tolerance=self.length_tolerance, seed=self.seed,
            )
        )
        self.last_result: PlannerResult | None = None

    @property
    def roadmap(self) -> Any:
        """PRM's roadmap (``algorithm="prm"``) once the first plan() built it, else None."""
        return getattr(self.planner, "roadmap", None)

    # ----------------------------------------------------------------- checks
    def _configuration(self, q: Any, name: str) -> tuple[float, ...]:
        """Validate qI / qG: 2 or 3 finite numbers, position in the box and collision-free."""
        return configuration(q, name, self.world, self.collision_checker.colliding_obstacle)

    # --------------------------------------------------------------- planning
    def plan(self, qI: Sequence[float], qG: Sequence[float]) -> tuple[Any, list[tuple[float, float]]]:
        """Plan a collision-free path of centre positions from qI to qG.

        Args:
            qI, qG: ``(x, y)`` or ``(x, y, theta)``; only the positions are planned.

        Returns:
            ``(G, p)``: what the planner built (``G.draw(ax)`` draws it: the tree for
            ``"rrt"``, both trees for ``"rrt_connect"``, the roadmap for ``"prm"``, the part
            of the tangent graph built for ``"shortest"``) and
            the path as a list of ``(x, y)`` tuples of floats with ``p[0]`` = qI's
            position and ``p[-1]`` = qG's, exactly; every straight segment of p is
            collision-free (exact check). No path exists: ``(G, [])`` at once, with
            ``last_result.reason`` "no path exists: <the barrier in words>" and
            ``last_result.certificate`` the proof (:class:`barrier.BarrierCertificate`).
            A path exists but none was found within the limits: ``(G, [])``;
            ``last_result.reason`` names the limit and ends "; a path exists" (for
            ``"prm"`` it also says that qI and qG lie in different components of the
            roadmap).

        Raises:
            TypeError, ValueError: qI or qG malformed, outside the box or in collision.
        """
        start = self._configuration(qI, "qI")
        goal = self._configuration(qG, "qG")
        began = time.perf_counter()
        certificate = self.contact_graph.barrier(start[:2], goal[:2])
        if certificate is not None:
            return self._no_path(start, goal, certificate, time.perf_counter() - began)
        deciding = time.perf_counter() - began
        rng = np.random.default_rng(self.seed)
        G, path, result = self.planner.solve(start, goal, TerminationCondition(self.max_iterations, self.time_limit), rng)
        result.algorithm = self.algorithm
        if self.shortcut and len(path) >= 2:
            # The plan's own generator (after planning) draws the shortcut pairs.
            began = time.perf_counter()
            before = result.path_length
            path = shortcut_path(path, self.collision_checker, rng=rng)
            result.path_length = path_length(path)
            spent = time.perf_counter() - began
            result.seconds += spent
            result.details.update(length_before_shortcut=before, length_after_shortcut=result.path_length, shortcut_seconds=spent)
        if not result.solved:
            # The decision above proved that a path exists: only a limit stopped the search.
            result.reason += "; a path exists"
        result.seconds += deciding
        result.details["decision_seconds"] = deciding
        self.last_result = result
        return G, path

    def _no_path(self, start: tuple[float, ...], goal: tuple[float, ...], certificate: BarrierCertificate, seconds: float) -> tuple[Any, list]:
        """``(G, [])`` for a world without a path: G is the planner's graph for that case
        (:meth:`diskplan.planning.Planner.no_path_graph`), ``last_result`` holds the proof."""
        G = self.planner.no_path_graph(start, goal)
        self.last_result = PlannerResult(
            False, f"no path exists: {certificate}", 0, seconds, G.num_vertices(),
            algorithm=self.algorithm, details={"decision_seconds": seconds}, certificate=certificate,
        )
        return G, []
