"""Figures and animations (matplotlib, imported only when something is drawn).
"""
from diskplan.drawing.animation import (
    ANIMATION_FORMATS,
    PlanAnimation,
    TreeReplay,
    animate_plan,
    check_animation_target,
    tree_replay,
    write_plan_animation,
)
from diskplan.drawing.cspace import (
    draw,
    draw_barrier,
    draw_circular_obstacles,
    draw_configuration,
    draw_cspace_boundary,
    draw_cspace_obstacles,
    draw_path,
    draw_plan,
    draw_robot,
)

__all__ = ['draw_configuration', 'draw', 'draw_circular_obstacles', 'draw_cspace_obstacles', 'draw_robot', 'draw_path', 'draw_cspace_boundary', 'draw_barrier', 'draw_plan', 'ANIMATION_FORMATS', 'TreeReplay', 'tree_replay', 'check_animation_target', 'PlanAnimation', 'animate_plan', 'write_plan_animation']
