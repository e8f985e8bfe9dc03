"""The course's ``draw_cspace`` module: ``draw(ax, cspace, obstacles, qI, qG, G, path, title)``
and the package's figures, from :mod:`diskplan.drawing.cspace` (matplotlib is imported
only when something is drawn)."""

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

__all__ = [
    "draw",
    "draw_circular_obstacles",
    "draw_cspace_obstacles",
    "draw_configuration",
    "draw_robot",
    "draw_path",
    "draw_cspace_boundary",
    "draw_plan",
    "draw_barrier",
]
