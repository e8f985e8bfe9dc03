"""OMPL's side of the benchmark: set-up as a Python user of ompl 2.0.1 would write it, and solve.

- :func:`import_ompl`: ``(ob, og, ou)`` with logging off, or None.
- :func:`validity_function`: a numpy state-validity function over the obstacle arrays.
- :func:`exact_motion_validator`: an ``ob.MotionValidator`` subclass written in Python
  whose ``checkMotion(s1, s2)`` is the analytic segment-to-disk test against every
  obstacle and the box (one numpy pass; borderline cases go to :mod:`exact_check`).
- :func:`solve`: one planner object, one or two timed queries, every OMPL object freed.

How the bindings allow this (ompl 2.0.1, nanobind): ``ob.MotionValidator`` has a
trampoline, so a Python subclass that calls ``super().__init__(si)`` and defines
``checkMotion(self, s1, s2) -> bool`` can be installed with ``si.setMotionValidator``;
the planners then call it for every motion. The binding exposes only the two-state
``checkMotion``; the C++ overload with a ``lastValid`` out-argument is not bindable
from Python and (as measured with KPIECE1, which uses it) lands on the same Python
method without filling ``lastValid``. RRT, RRTConnect, PRM, RRT* and BIT* use the
two-state form only. ``ob.PathLengthOptimizationObjective(si)`` is set with
``ss.setOptimizationObjective``; its cost threshold is 0, which no path reaches, so
RRT* and BIT* (``setStopOnSolnImprovement(False)``, the default) refine until the
``ob.timedPlannerTerminationCondition`` ends them.
"""

from __future__ import annotations

import gc
import time
from dataclasses import dataclass
from typing import Any
from collections.abc import Callable, Sequence

import numpy as np

from exact_check import path_violations

__all__ = ["OmplSolve", "import_ompl", "validity_function", "exact_motion_validator", "solve", "START_GOAL_THRESHOLD"]

#: OMPL's goal threshold: how far its path may end from qG
START_GOAL_THRESHOLD = 1e-9
#: relative rounding band of the motion validator's float pass (wider than exact_check's)
_BAND = 1e-9


@dataclass
class OmplSolve:
    """One ``ss.solve()`` call: the path (empty when no exact solution), wall-clock seconds,
    OMPL's status string and the exact motion validator's checkMotion calls (0 without it)."""

    path: list[tuple[float, float]]
    seconds: float
    status: str
    motion_checks: int = 0


def import_ompl():
    """(ob, og, ou) with OMPL's logging off, or None when ``ompl`` does not import."""
    try:
        from ompl import base as ob, geometric as og, util as ou
    except ImportError:
        return None
    ou.setLogLevel(ou.LogLevel.LOG_NONE)
    return ob, og, ou


def validity_function(robot_radius: float, obstacles: Sequence[Sequence[float]]) -> Callable[[Any], bool]:
    """A numpy state-validity function, as a Python user of OMPL would write it."""
    array = np.asarray(obstacles, dtype=float).reshape(-1, 3)
    cx, cy = array[:, 0].copy(), array[:, 1].copy()
    grown_sq = (array[:, 2] + robot_radius) ** 2

    def is_valid(state: Any) -> bool:
        x, y = state[0], state[1]
        return bool(np.all((cx - x) ** 2 + (cy - y) ** 2 > grown_sq))

    return is_valid


_VALIDATOR_CLASSES: dict[int, type] = {}


def exact_motion_validator(ob, si, robot_radius: float, xmax: float, ymax: float, obstacles: Sequence[Sequence[float]]):
    """A Python ``ob.MotionValidator`` whose checkMotion is exact; its ``calls`` counts motions.

    A motion s1 -> s2 is valid iff both ends lie in the closed box [r, Xmax - r] x
    [r, Ymax - r] (the box is convex, so the segment does too) and the segment keeps a
    distance > r + r_o from every obstacle centre. One numpy pass computes the squared
    segment-to-centre distances of all n obstacles; when the smallest margin is within a
    rounding band of 0, or an end lies within the band of the box, the motion is decided
    by :func:`exact_check.path_violations` (rational arithmetic), so the answer is exact.
    About 10-20 us per call for tens of obstacles, ~60 us for 3000 (measured).
    """
    cls = _VALIDATOR_CLASSES.get(id(ob))
    if cls is None:
        class ExactMotionValidator(ob.MotionValidator):
            def __init__(self, si, r, xmax, ymax, obstacles):
                super().__init__(si)
                self.calls = 0
                self.exact_calls = 0
                array = np.asarray(obstacles, dtype=float).reshape(-1, 3)
                self.world = (r, xmax, ymax, array)
                self.cx, self.cy = array[:, 0].copy(), array[:, 1].copy()
                self.grown_sq = (array[:, 2] + r) ** 2
                scale = max(abs(xmax), abs(ymax), float(np.abs(array[:, :2]).max(initial=0.0))) + r + float(array[:, 2].max(initial=0.0))
                self.scale = scale
                band = _BAND * (abs(r) + abs(xmax) + abs(ymax) + 1.0)
                self.box = (r + band, xmax - r - band, r + band, ymax - r - band)

            def checkMotion(self, s1, s2) -> bool:
                self.calls += 1
                ax, ay, bx, by = s1[0], s1[1], s2[0], s2[1]
                xlo, xhi, ylo, yhi = self.box
                if not (xlo < ax < xhi and xlo < bx < xhi and ylo < ay < yhi and ylo < by < yhi):
                    return self._exact(ax, ay, bx, by)
                if not len(self.cx):
                    return True
                dx, dy = bx - ax, by - ay
                length_sq = dx * dx + dy * dy
                fx, fy = self.cx - ax, self.cy - ay
                if length_sq > 0:
                    t = np.clip((fx * dx + fy * dy) / length_sq, 0.0, 1.0)
                    fx, fy = fx - t * dx, fy - t * dy
                margin = float(np.min(fx * fx + fy * fy - self.grown_sq))
                band = _BAND * (2 * self.scale + length_sq ** 0.5) ** 2  # >= exact_check's band for every pair
                if margin > band:
                    return True
                if margin < -band:
                    return False
                return self._exact(ax, ay, bx, by)

            def _exact(self, ax, ay, bx, by) -> bool:
                self.exact_calls += 1
                r, xmax, ymax, array = self.world
                return not path_violations([(ax, ay), (bx, by)], r, xmax, ymax, array)

        cls = _VALIDATOR_CLASSES[id(ob)] = ExactMotionValidator
    return cls(si, float(robot_radius), float(xmax), float(ymax), obstacles)


def solve(
    modules,
    planner_name: str,
    robot_radius: float,
    xmax: float,
    ymax: float,
    obstacles: Sequence[Sequence[float]],
    queries: Sequence[tuple[Sequence[float], Sequence[float]]],
    seed: int,
    seconds: float,
    *,
    is_valid: Callable[[Any], bool] | None = None,
    goal_bias: float | None = None,
    simplify: bool = False,
    exact_motions: bool = False,
    optimize_length: bool = False,
) -> list[OmplSolve]:
    """Time OMPL's ``ss.solve()`` for each query on one planner object (PRM: the roadmap is kept).

    Args:
        modules: :func:`import_ompl`'s triple.
        planner_name: a class of ``ompl.geometric`` ("RRT", "RRTConnect", "PRM", "RRTstar", "BITstar").
        robot_radius, xmax, ymax, obstacles: the world; OMPL's state space is
            ``RealVectorStateSpace(2)`` with bounds [r, X - r] x [r, Y - r].
        queries: (start, goal) pairs; a later query calls ``clearQuery()`` first, as OMPL's
            PRM documentation describes.
        seed: ``ou.RNG.setSeed(seed + 1)`` before set-up (OMPL ignores seed 0).
        seconds: the time limit of each ``solve`` (a ``timedPlannerTerminationCondition``).
        is_valid: the state-validity function (default: :func:`validity_function`).
        goal_bias: ``setGoalBias`` where the planner has it (None: OMPL's default).
        simplify: ``ss.simplifySolution()`` after a solved query, inside the timing.
        exact_motions: install :func:`exact_motion_validator` instead of OMPL's default
            sampled one (``DiscreteMotionValidator``).
        optimize_length: set ``PathLengthOptimizationObjective`` (cost threshold 0: never
            met, so optimising planners use the whole time).

    Returns:
        One :class:`OmplSolve` per query. Only ``solve`` (plus ``simplifySolution``) is timed.
    """
    ob, og, ou = modules
    ou.RNG.setSeed(seed + 1)
    r = robot_radius
    space = ob.RealVectorStateSpace(2)
    bounds = ob.RealVectorBounds(2)
    bounds.setLow(0, r)
    bounds.setHigh(0, xmax - r)
    bounds.setLow(1, r)
    bounds.setHigh(1, ymax - r)
    space.setBounds(bounds)
    ss = og.SimpleSetup(space)
    ss.setStateValidityChecker(is_valid or validity_function(r, obstacles))
    si = ss.getSpaceInformation()
    validator = None
    if exact_motions:
        validator = exact_motion_validator(ob, si, r, xmax, ymax, obstacles)
        si.setMotionValidator(validator)
    objective = None
    if optimize_length:
        objective = ob.PathLengthOptimizationObjective(si)
        objective.setCostThreshold(ob.Cost(0.0))
        ss.setOptimizationObjective(objective)
    start, goal = space.allocState(), space.allocState()
    planner = getattr(og, planner_name)(si)
    if goal_bias is not None and hasattr(planner, "setGoalBias"):
        planner.setGoalBias(goal_bias)
    if hasattr(planner, "setStopOnSolnImprovement"):
        planner.setStopOnSolnImprovement(False)
    ss.setPlanner(planner)
    results = []
    for number, (q_start, q_goal) in enumerate(queries):
        start[0], start[1] = float(q_start[0]), float(q_start[1])
        goal[0], goal[1] = float(q_goal[0]), float(q_goal[1])
        if number:
            planner.clearQuery()
            ss.getProblemDefinition().clearSolutionPaths()
        ss.setStartAndGoalStates(start, goal, START_GOAL_THRESHOLD)
        if not number:
            ss.setup()
        checks_before = validator.calls if validator is not None else 0
        gc.collect()
        began = time.perf_counter()
        termination = ob.timedPlannerTerminationCondition(seconds)  # its clock starts here
        ss.solve(termination)
        if simplify and ss.haveExactSolutionPath():
            ss.simplifySolution()
        elapsed = time.perf_counter() - began
        path = []
        if ss.haveExactSolutionPath():
            solution = ss.getSolutionPath()
            path = [(solution.getState(i)[0], solution.getState(i)[1]) for i in range(solution.getStateCount())]
        checks = validator.calls - checks_before if validator is not None else 0
        results.append(OmplSolve(path, elapsed, str(ss.getLastPlannerStatus()), checks))
        del termination
    # free every OMPL object here, so that nanobind finds no leaked instance at exit
    del planner, objective, validator, si, ss, start, goal, space, bounds
    gc.collect()
    return results
