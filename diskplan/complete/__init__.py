"""Complete planning: the proof that no path exists, and the exact shortest path.
"""

from diskplan.complete.certificate import WALLS, WALLS_COUNTER_CLOCKWISE, BarrierCertificate, far_point, far_corner, chain_polygon, wall_routes
from diskplan.complete.contact_graph import ContactGraph, find_barrier
from diskplan.complete.angle_intervals import TWO_PI, HIDE_MARGIN, FIRST_HIDERS, HIDER_GROWTH, mod2pi, in_intervals, AngleUnion, staged_unions, staged_hidden
from diskplan.complete.junctions import PINCH_HALF, SNAP_WINDOW, Junctions, segments_meet
from diskplan.complete.polyline_check import ExactPolylineChecker, exact_segment_clear
from diskplan.complete.small_world_tangents import DENSE_LIMIT, SmallWorldTables, pairs, small_world_tables
from diskplan.complete.prepared_disks import SLACK_ULPS, prepare_disks, segment_slack
from diskplan.complete.tangent_graph import TangentGraph
from diskplan.complete.shortest import CHECK_EVERY, shortest_path, ShortestPathPlanner

__all__ = ["WALLS", "WALLS_COUNTER_CLOCKWISE", "BarrierCertificate", "far_point", "far_corner", "chain_polygon", "wall_routes", "ContactGraph", "find_barrier", "TWO_PI", "HIDE_MARGIN", "FIRST_HIDERS", "HIDER_GROWTH", "mod2pi", "in_intervals", "AngleUnion", "staged_unions", "staged_hidden", "DENSE_LIMIT", "SmallWorldTables", "pairs", "small_world_tables", "PINCH_HALF", "SNAP_WINDOW", "Junctions", "segments_meet", "ExactPolylineChecker", "exact_segment_clear", "SLACK_ULPS", "prepare_disks", "segment_slack", "TangentGraph", "CHECK_EVERY", "shortest_path", "ShortestPathPlanner"]
