"""Plane geometry: analytic distances and first contacts (kernels), grids, exact predicates.

The bottom layer: it imports nothing else of the package.
"""

from diskplan.geometry.index_arrays import expand_ranges, run_starts, run_sizes, sorted_unique
from diskplan.geometry.kernels import euclidean_distance, get_euclidean_distance, nearest_point_on_segment, point_segment_distance_sq, segment_offset_distance_sq, segment_offset_projection, point_segment_distance, segments_intersect, segment_segment_distance, first_contact, entering_parameter, timed_min_distance
from diskplan.geometry.grids import grid_index, grid_cells_on_segments, grid_cells_on_segment
from diskplan.geometry.predicates import within_reach, exact_sum_sign, side_sign, swept_angle, swept_angles, polygon_winding

__all__ = ["expand_ranges", "run_starts", "run_sizes", "sorted_unique", "euclidean_distance", "get_euclidean_distance", "nearest_point_on_segment", "point_segment_distance_sq", "segment_offset_distance_sq", "segment_offset_projection", "point_segment_distance", "segments_intersect", "segment_segment_distance", "first_contact", "entering_parameter", "timed_min_distance", "grid_index", "grid_cells_on_segments", "grid_cells_on_segment", "within_reach", "exact_sum_sign", "side_sign", "swept_angle", "swept_angles", "polygon_winding"]
