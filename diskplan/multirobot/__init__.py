"""Two disk robots on a grid: the joint planner, its pictures and the command-line demo.
"""

from diskplan.multirobot.planner import MAX_GRID_POINTS, CHECKS, SEARCHES, TwoRobotResult, TwoRobotGridPlanning, format_joint_plan, TwoRobotExample, cooperative_example_obstacles, COOPERATIVE_EXAMPLE
from diskplan.multirobot.drawing import draw_two_robot_plan, draw_two_robot_snapshot, two_robot_figure, interaction_steps, animate_two_robot_plan
from diskplan.multirobot.demo import add_cli_arguments, DEFAULT_FIGURE, run_demo

__all__ = ["MAX_GRID_POINTS", "CHECKS", "SEARCHES", "TwoRobotResult", "TwoRobotGridPlanning", "format_joint_plan", "TwoRobotExample", "cooperative_example_obstacles", "COOPERATIVE_EXAMPLE", "draw_two_robot_plan", "draw_two_robot_snapshot", "two_robot_figure", "interaction_steps", "animate_two_robot_plan", "add_cli_arguments", "DEFAULT_FIGURE", "run_demo"]
