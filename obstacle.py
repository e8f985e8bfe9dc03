"""The course's ``obstacle`` module: obstacle shapes and the C-space obstacle set, re-exported
from :mod:`diskplan.world.obstacles` and :mod:`diskplan.collision.disk_set`."""

from diskplan.collision.disk_set import DiskObstacleSet
from diskplan.world.obstacles import CircularObstacle, Obstacle, WorldBoundary2D, construct_cspace_obstacle, parse_circular_obstacles

__all__ = ["Obstacle", "CircularObstacle", "WorldBoundary2D", "construct_cspace_obstacle", "parse_circular_obstacles", "DiskObstacleSet"]
