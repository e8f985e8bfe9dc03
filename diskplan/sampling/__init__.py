"""The sampling planners: RRT (with its batched engine), RRT-Connect, PRM, and shortcutting.
"""

from diskplan.sampling.rrt_engine import extend_batch, extend_one_by_one
from diskplan.sampling.single_tree import rrt, RRTPlanner
from diskplan.sampling.bidirectional import rrt_connect, RRTConnectPlanner
from diskplan.sampling.roadmap import ProbabilisticRoadmap, PRM_DEFAULT_SAMPLES, PRM_DEFAULT_K, prm, PRMPlanner
from diskplan.sampling.shortcut import SHORTCUT_CANDIDATES, SHORTCUT_ROUNDS, shortcut_path

__all__ = ["extend_batch", "extend_one_by_one", "rrt", "RRTPlanner", "rrt_connect", "RRTConnectPlanner", "ProbabilisticRoadmap", "PRM_DEFAULT_SAMPLES", "PRM_DEFAULT_K", "prm", "PRMPlanner", "SHORTCUT_CANDIDATES", "SHORTCUT_ROUNDS", "shortcut_path"]
