"""Collision checking: the C-space obstacle set and the checkers the planners ask.
"""
from diskplan.collision.checker import CollisionChecker, DiskCollisionChecker, EmptyCollisionChecker, segments_free, stopping_parameters
from diskplan.collision.disk_set import DiskObstacleSet

__all__ = ['DiskObstacleSet', 'CollisionChecker', 'EmptyCollisionChecker', 'DiskCollisionChecker', 'stopping_parameters', 'segments_free']
