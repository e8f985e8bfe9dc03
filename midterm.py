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
from typing import Any, Sequence

import numpy as np
import numpy.random  # noqa: F401  (numpy imports it lazily: pay that at import, not in plan())

from graph import Graph, TreePair
from motion_plan import apply_motions, format_motions, motion_parameterisation, motions_from_path
from obstacle import parse_circular_obstacles
from planning import DiskCollisionChecker, EuclideanDistanceComputator, PlannerResult, StraightEdgeCreator, path_length, rrt
from prm import ProbabilisticRoadmap, prm
from rrt_connect import rrt_connect
from shortcut import shortcut_path
from validation import finite_number, real_number, workspace

__all__ = [
    "ALGORITHMS",
    "CircularMobileRobotPathPlanning",
    "DEFAULT_MAX_ITERATIONS",
    "DEFAULT_TIME_LIMIT",
    "apply_motions",
    "format_motions",
    "motion_parameterisation",
    "motions_from_path",
]

#: iteration limit of :meth:`CircularMobileRobotPathPlanning.plan` by default
DEFAULT_MAX_ITERATIONS = 2_000_000
#: time limit in seconds of :meth:`CircularMobileRobotPathPlanning.plan` by default
DEFAULT_TIME_LIMIT = 10.0
#: the planners behind ``algorithm=``: single-tree RRT, balanced bidirectional RRT, PRM
ALGORITHMS = ("rrt", "rrt_connect", "prm")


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
        algorithm: ``"rrt"`` (:func:`planning.rrt`), ``"rrt_connect"``
            (:func:`planning.rrt_connect`, two trees; ``pr`` is not used) or ``"prm"``
            (:func:`planning.prm`; the roadmap is built at the first ``plan`` and kept
            for later calls on this object, growing when a query needs it).
        shortcut: shorten every path found with :func:`planning.shortcut_path` (exact;
            ``last_result.details`` then holds the lengths before and after).

    Raises:
        TypeError, ValueError: for bad input, naming what is wrong.

    After every :meth:`plan` call, ``last_result`` is a :class:`planning.PlannerResult`
    (``solved``, ``reason``, ``iterations``, ``seconds``, ``tree_size``, ``path_length``).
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
    ):
        self.robot_radius, self.Xmax, self.Ymax = workspace(robot_radius, Xmax, Ymax)
        self.obstacles = parse_circular_obstacles(circular_obstacles)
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
        scale = max(self.Xmax, self.Ymax)
        self.clearance = 1e-9 * scale if clearance is None else finite_number(clearance, "clearance")
        if self.clearance < 0:
            raise ValueError(f"clearance must be >= 0, got {clearance!r}")
        self.tol = 1e-7 * scale if tol is None else finite_number(tol, "tol")
        if self.tol < 0:
            raise ValueError(f"tol must be >= 0, got {tol!r}")
        r = self.robot_radius
        self.cspace = ((r, self.Xmax - r), (r, self.Ymax - r))
        self.edge_creator = StraightEdgeCreator(0.1 * min(self.Xmax, self.Ymax) / 10)
        self.distance_computator = EuclideanDistanceComputator()
        self.collision_checker = DiskCollisionChecker(r, self.Xmax, self.Ymax, self.obstacles, self.clearance)
        if not isinstance(algorithm, str):
            raise TypeError(f"algorithm must be a str, one of {', '.join(map(repr, ALGORITHMS))}; got {algorithm!r}")
        if algorithm not in ALGORITHMS:
            raise ValueError(f"unknown algorithm {algorithm!r}: choose one of {', '.join(map(repr, ALGORITHMS))}")
        if not isinstance(shortcut, (bool, np.bool_)):
            raise TypeError(f"shortcut must be True or False, got {shortcut!r}")
        self.algorithm = algorithm
        self.shortcut = bool(shortcut)
        #: the PRM roadmap (algorithm="prm"), made by the first plan() and kept
        self.roadmap: ProbabilisticRoadmap | None = None
        self.last_result: PlannerResult | None = None

    # ----------------------------------------------------------------- checks
    def _configuration(self, q: Any, name: str) -> tuple[float, ...]:
        """Validate qI / qG: 2 or 3 finite numbers, position in the box and collision-free."""
        if isinstance(q, (str, bytes)) or not hasattr(q, "__len__"):
            raise TypeError(f"{name} must be (x, y) or (x, y, theta), got {q!r}")
        if len(q) not in (2, 3):
            raise ValueError(f"{name} must have 2 entries (x, y) or 3 (x, y, theta), got {len(q)}: {q!r}")
        values = tuple(finite_number(v, f"{name}[{i}]") for i, v in enumerate(q))
        (xmin, xmax), (ymin, ymax) = self.cspace
        for axis, value, low, high, size in (("x", values[0], xmin, xmax, self.Xmax), ("y", values[1], ymin, ymax, self.Ymax)):
            if not low <= value <= high:
                raise ValueError(
                    f"{name} {axis} = {value:g} is outside [{low:g}, {high:g}]: a robot of radius "
                    f"{self.robot_radius:g} centred there would leave the workspace [0, {size:g}]"
                )
        hit = self.collision_checker.colliding_obstacle(values)
        if hit is not None:
            ox, oy, orad = self.obstacles[hit]
            distance = math.hypot(values[0] - ox, values[1] - oy)
            raise ValueError(
                f"{name} = ({values[0]:g}, {values[1]:g}) is in collision with obstacle {hit} "
                f"(x={ox:g}, y={oy:g}, r={orad:g}): the centre is {distance:g} from it, "
                f"not more than r + r_o = {self.robot_radius + orad:g}"
            )
        return values

    # --------------------------------------------------------------- planning
    def plan(self, qI: Sequence[float], qG: Sequence[float]) -> tuple[Graph | TreePair, list[tuple[float, float]]]:
        """Plan a collision-free path of centre positions from qI to qG.

        Args:
            qI, qG: ``(x, y)`` or ``(x, y, theta)``; only the positions are planned.

        Returns:
            ``(G, p)``: what the planner built (``G.draw(ax)`` draws it: the tree for
            ``"rrt"``, both trees for ``"rrt_connect"``, the roadmap for ``"prm"``) and
            the path as a list of ``(x, y)`` tuples of floats with ``p[0]`` = qI's
            position and ``p[-1]`` = qG's, exactly; every straight segment of p is
            collision-free (exact check). No path within the limits: ``(G, [])``;
            ``last_result`` says why (for ``"prm"``: that qI and qG lie in different
            components of the roadmap, and which limit stopped its growth).

        Raises:
            TypeError, ValueError: qI or qG malformed, outside the box or in collision.
        """
        start = self._configuration(qI, "qI")
        goal = self._configuration(qG, "qG")
        rng = np.random.default_rng(self.seed)
        # The problem and the strategy objects, as every planner of planning.py takes them.
        problem = (self.cspace, start, goal, self.edge_creator, self.distance_computator, self.collision_checker)
        limits = dict(numIt=self.max_iterations, time_limit=self.time_limit)
        if self.algorithm == "rrt":
            tree, root, goal_vertex, result = rrt(*problem, pG=self.pr, tol=self.tol, rng=rng, **limits)
            G, path = tree, (tree.get_path(root, goal_vertex) if goal_vertex is not None else [])
        elif self.algorithm == "rrt_connect":
            G, path, result = rrt_connect(*problem, tol=self.tol, rng=rng, **limits)
        else:
            if self.roadmap is None:
                # Built once per planner (world and seed fixed), then reused by every query.
                self.roadmap = ProbabilisticRoadmap(self.cspace, self.collision_checker, rng=np.random.default_rng(self.seed), edge_creator=self.edge_creator)
            G, path, result = prm(*problem, roadmap=self.roadmap, **limits)
        if self.shortcut and len(path) >= 2:
            # The plan's own generator (after planning) draws the shortcut pairs.
            began = time.perf_counter()
            before = result.path_length
            path = shortcut_path(path, self.collision_checker, rng=rng)
            result.path_length = path_length(path)
            spent = time.perf_counter() - began
            result.seconds += spent
            result.details.update(length_before_shortcut=before, length_after_shortcut=result.path_length, shortcut_seconds=spent)
        self.last_result = result
        return G, path
