"""The course's ``geometry`` module: plane geometry of the package, re-exported.

Distances, nearest points and first contacts (:mod:`diskplan.geometry.kernels`), grid
cells (:mod:`diskplan.geometry.grids`) and the exact predicates
(:mod:`diskplan.geometry.predicates`). Every name is the package's own object.
"""

from diskplan.geometry.grids import grid_cells_on_segment, grid_cells_on_segments, grid_index
from diskplan.geometry.kernels import (
    entering_parameter,
    euclidean_distance,
    first_contact,
    get_euclidean_distance,
    nearest_point_on_segment,
    point_segment_distance,
    point_segment_distance_sq,
    segment_offset_distance_sq,
    segment_segment_distance,
    segments_intersect,
    timed_min_distance,
)
from diskplan.geometry.predicates import exact_sum_sign, polygon_winding, side_sign, swept_angle, swept_angles, within_reach

__all__ = [
    "euclidean_distance",
    "get_euclidean_distance",
    "nearest_point_on_segment",
    "point_segment_distance",
    "point_segment_distance_sq",
    "segments_intersect",
    "segment_segment_distance",
    "first_contact",
    "entering_parameter",
    "segment_offset_distance_sq",
    "timed_min_distance",
    "grid_cells_on_segment",
    "grid_cells_on_segments",
    "grid_index",
    "within_reach",
    "exact_sum_sign",
    "side_sign",
    "swept_angle",
    "swept_angles",
    "polygon_winding",
]
