"""The planners' common base: strategy objects, termination, :class:`PlannerResult`, and the one planner interface (:class:`Planner`).
"""

from diskplan.planning.strategies import EdgeCreator, StraightEdgeCreator, DistanceComputator, EuclideanDistanceComputator, UniformSampler
from diskplan.planning.termination import TerminationCondition
from diskplan.planning.result import path_length, PlannerResult
from diskplan.planning.planner import PlannerSetup, Planner

__all__ = ["EdgeCreator", "StraightEdgeCreator", "DistanceComputator", "EuclideanDistanceComputator", "UniformSampler", "TerminationCondition", "path_length", "PlannerResult", "PlannerSetup", "Planner"]
