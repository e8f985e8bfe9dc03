"""Two disk robots on a grid: the joint planner, its pictures and the command-line demo.
"""
from diskplan.multirobot.demo import DEFAULT_FIGURE, add_cli_arguments, run_demo
from diskplan.multirobot.drawing import (
    animate_two_robot_plan,
    draw_two_robot_plan,
    draw_two_robot_snapshot,
    interaction_steps,
    two_robot_figure,
)
from diskplan.multirobot.planner import (
    CHECKS,
    COOPERATIVE_EXAMPLE,
    MAX_GRID_POINTS,
    SEARCHES,
    TwoRobotExample,
    TwoRobotGridPlanning,
    TwoRobotResult,
    cooperative_example_obstacles,
    format_joint_plan,
)

__all__ = ['MAX_GRID_POINTS', 'CHECKS', 'SEARCHES', 'TwoRobotResult', 'TwoRobotGridPlanning', 'format_joint_plan', 'TwoRobotExample', 'cooperative_example_obstacles', 'COOPERATIVE_EXAMPLE', 'draw_two_robot_plan', 'draw_two_robot_snapshot', 'two_robot_figure', 'interaction_steps', 'animate_two_robot_plan', 'add_cli_arguments', 'DEFAULT_FIGURE', 'run_demo']
