"""The course's ``planning`` module: strategy objects, collision checkers and planners.

Every name is the package's own object (``planning.rrt is diskplan.sampling.rrt.rrt``):
the strategies, termination and result of :mod:`diskplan.planning`, the checkers of
:mod:`diskplan.collision.checker`, and the planners of :mod:`diskplan.sampling`.
"""

from diskplan.collision.checker import CollisionChecker, DiskCollisionChecker, EmptyCollisionChecker, segments_free, stopping_parameters
from diskplan.planning.result import PlannerResult, path_length
from diskplan.planning.strategies import DistanceComputator, EdgeCreator, EuclideanDistanceComputator, StraightEdgeCreator, UniformSampler
from diskplan.planning.termination import TerminationCondition
from diskplan.sampling.roadmap import PRM_DEFAULT_K, PRM_DEFAULT_SAMPLES, ProbabilisticRoadmap, prm
from diskplan.sampling.single_tree import rrt
from diskplan.sampling.bidirectional import rrt_connect
from diskplan.sampling.shortcut import SHORTCUT_CANDIDATES, SHORTCUT_ROUNDS, shortcut_path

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
    "rrt_connect",
    "ProbabilisticRoadmap",
    "prm",
    "PRM_DEFAULT_SAMPLES",
    "PRM_DEFAULT_K",
    "shortcut_path",
    "SHORTCUT_CANDIDATES",
    "SHORTCUT_ROUNDS",
]
