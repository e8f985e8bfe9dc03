"""diskplan: exact motion planning for a disk robot among disk obstacles.

The entry point is :class:`CircularMobileRobotPathPlanning` (the course's interface)::

    import diskplan
    planner = diskplan.CircularMobileRobotPathPlanning(0.5, 6, 5, [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)], seed=0)
    G, p = planner.plan((1, 1), (5, 3))
"""

from diskplan.complete import BarrierCertificate, ContactGraph, find_barrier, shortest_path
from diskplan.motion import apply_motions, format_motions, motion_parameterisation, motions_from_path
from diskplan.multirobot import TwoRobotGridPlanning
from diskplan.path_planning import ALGORITHMS, CircularMobileRobotPathPlanning
from diskplan.planning import PlannerResult, TerminationCondition, path_length
from diskplan.sampling import ProbabilisticRoadmap, prm, rrt, rrt_connect, shortcut_path
from diskplan.world import COURSE_EXAMPLE, Scenario, load_world, save_world

__version__ = "1.0.0"

__all__ = [
    "ALGORITHMS",
    "BarrierCertificate",
    "COURSE_EXAMPLE",
    "CircularMobileRobotPathPlanning",
    "ContactGraph",
    "PlannerResult",
    "ProbabilisticRoadmap",
    "Scenario",
    "TerminationCondition",
    "TwoRobotGridPlanning",
    "apply_motions",
    "find_barrier",
    "format_motions",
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
]
