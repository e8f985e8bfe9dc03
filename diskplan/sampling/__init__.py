"""The sampling planners: RRT (with its batched engine), RRT-Connect, PRM, and shortcutting.
"""
from diskplan.sampling.bidirectional import rrt_connect
from diskplan.sampling.roadmap import PRM_DEFAULT_K, PRM_DEFAULT_SAMPLES, ProbabilisticRoadmap, prm
from diskplan.sampling.rrt_engine import extend_batch, extend_one_by_one
from diskplan.sampling.shortcut import SHORTCUT_CANDIDATES, SHORTCUT_ROUNDS, shortcut_path
from diskplan.sampling.single_tree import rrt

__all__ = ['extend_batch', 'extend_one_by_one', 'rrt', 'rrt_connect', 'ProbabilisticRoadmap', 'PRM_DEFAULT_SAMPLES', 'PRM_DEFAULT_K', 'prm', 'SHORTCUT_CANDIDATES', 'SHORTCUT_ROUNDS', 'shortcut_path']
