"""The world: user input checked, obstacles, the robot in its box (:class:`World`), scenario files.
"""

from diskplan.world.validation import real_number, finite_number, workspace, configuration
from diskplan.world.obstacles import Obstacle, CircularObstacle, WorldBoundary2D, construct_cspace_obstacle, parse_circular_obstacles
from diskplan.world.world import World, planning_radius
from diskplan.world.scenario import Scenario, COURSE_EXAMPLE, load_world, save_world

__all__ = ["real_number", "finite_number", "workspace", "configuration", "Obstacle", "CircularObstacle", "WorldBoundary2D", "construct_cspace_obstacle", "parse_circular_obstacles", "World", "planning_radius", "Scenario", "COURSE_EXAMPLE", "load_world", "save_world"]
