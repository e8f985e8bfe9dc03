"""diskplan: exact motion planning for a disk robot among disk obstacles.

The entry point is :class:`CircularMobileRobotPathPlanning` (the course's interface)::

    import diskplan
    planner = diskplan.CircularMobileRobotPathPlanning(0.5, 6, 5, [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)], seed=0)
    G, p = planner.plan((1, 1), (5, 3))

Subpackages, bottom up (each imports only those before it): :mod:`~diskplan.geometry`,
:mod:`~diskplan.world`, :mod:`~diskplan.collision`, :mod:`~diskplan.graphs`,
:mod:`~diskplan.planning` (the common base), :mod:`~diskplan.sampling`,
:mod:`~diskplan.complete`, then :mod:`diskplan.registry` and the course's class
(:mod:`diskplan.path_planning`); beside them :mod:`~diskplan.motion`,
:mod:`~diskplan.multirobot`, :mod:`~diskplan.drawing` and the command line
(:mod:`diskplan.cli`, ``python -m diskplan``).
"""

from diskplan.complete import BarrierCertificate, ContactGraph, find_barrier, shortest_path
from diskplan.motion import apply_motions, format_motions, motion_parameterisation, motions_from_path
from diskplan.multirobot import TwoRobotGridPlanning
from diskplan.path_planning import DEFAULT_LENGTH_TOLERANCE, DEFAULT_MAX_ITERATIONS, DEFAULT_TIME_LIMIT, CircularMobileRobotPathPlanning
from diskplan.planning import Planner, PlannerResult, PlannerSetup, TerminationCondition, path_length
from diskplan.registry import ALGORITHMS, PLANNERS, get_planner
from diskplan.sampling import ProbabilisticRoadmap, prm, rrt, rrt_connect, shortcut_path
from diskplan.world import COURSE_EXAMPLE, Scenario, World, load_world, save_world
from diskplan.checking import check_path
from diskplan.random_worlds import random_world

__version__ = "1.0.0"

__all__ = [
    "ALGORITHMS",
    "BarrierCertificate",
    "COURSE_EXAMPLE",
    "CircularMobileRobotPathPlanning",
    "ContactGraph",
    "DEFAULT_LENGTH_TOLERANCE",
    "DEFAULT_MAX_ITERATIONS",
    "DEFAULT_TIME_LIMIT",
    "PLANNERS",
    "Planner",
    "PlannerResult",
    "PlannerSetup",
    "ProbabilisticRoadmap",
    "Scenario",
    "TerminationCondition",
    "TwoRobotGridPlanning",
    "World",
    "apply_motions",
    "find_barrier",
    "format_motions",
    "get_planner",
    "load_world",
    "motion_parameterisation",
    "motions_from_path",
    "path_length",
    "prm",
    "rrt",
    "rrt_connect",
    "save_world",
    "shortcut_path",
    "shortest_path",
    "check_path",
    "random_world",
]
