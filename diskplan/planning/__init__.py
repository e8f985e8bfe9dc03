"""The planners' common base: strategy objects, termination, :class:`PlannerResult`.
"""
from diskplan.planning.result import PlannerResult, path_length
from diskplan.planning.strategies import DistanceComputator, EdgeCreator, EuclideanDistanceComputator, StraightEdgeCreator, UniformSampler
from diskplan.planning.termination import TerminationCondition

__all__ = ['EdgeCreator', 'StraightEdgeCreator', 'DistanceComputator', 'EuclideanDistanceComputator', 'UniformSampler', 'TerminationCondition', 'path_length', 'PlannerResult']
