"""Figures and animations (matplotlib, imported only when something is drawn).
"""

from diskplan.drawing.cspace import draw_configuration, draw, draw_circular_obstacles, draw_cspace_obstacles, draw_robot, draw_path, draw_cspace_boundary, draw_barrier, draw_plan, graph_legend
from diskplan.drawing.animation import ANIMATION_FORMATS, TreeReplay, tree_replay, check_animation_target, PlanAnimation, animate_plan, write_plan_animation

__all__ = ["draw_configuration", "draw", "draw_circular_obstacles", "draw_cspace_obstacles", "draw_robot", "draw_path", "draw_cspace_boundary", "draw_barrier", "draw_plan", "graph_legend", "ANIMATION_FORMATS", "TreeReplay", "tree_replay", "check_animation_target", "PlanAnimation", "animate_plan", "write_plan_animation"]
