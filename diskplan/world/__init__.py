"""The world: user input checked, obstacles, the robot in its box (:class:`World`), scenario files.
"""
from diskplan.world.obstacles import CircularObstacle, Obstacle, WorldBoundary2D, construct_cspace_obstacle, parse_circular_obstacles
from diskplan.world.scenario import COURSE_EXAMPLE, Scenario, load_world, save_world
from diskplan.world.validation import configuration, finite_number, real_number, workspace

__all__ = ['real_number', 'finite_number', 'workspace', 'configuration', 'Obstacle', 'CircularObstacle', 'WorldBoundary2D', 'construct_cspace_obstacle', 'parse_circular_obstacles', 'Scenario', 'COURSE_EXAMPLE', 'load_world', 'save_world']
