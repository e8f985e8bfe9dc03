"""Collision checking: the C-space obstacle set and the checkers the planners ask.
"""

from diskplan.collision.disk_set import DiskObstacleSet
from diskplan.collision.checker import CollisionChecker, EmptyCollisionChecker, DiskCollisionChecker, stopping_parameters, segments_free

__all__ = ["DiskObstacleSet", "CollisionChecker", "EmptyCollisionChecker", "DiskCollisionChecker", "stopping_parameters", "segments_free"]
