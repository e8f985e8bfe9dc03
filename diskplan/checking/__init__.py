"""Checking answers: :func:`check_path` decides exactly whether someone's path is valid and
lists every violation (:class:`Verdict`, :class:`Violation`).

Above :mod:`diskplan.geometry` and :mod:`diskplan.world` in the import order; no planner.
"""

from diskplan.checking.exact import exact_distance_sq, exact_segment_disk_sign, segment_disk_signs
from diskplan.checking.pairs import grid_pairs, pair_chunks
from diskplan.checking.path_check import KINDS, Verdict, Violation, as_world, check_path

__all__ = ["exact_distance_sq", "exact_segment_disk_sign", "segment_disk_signs", "grid_pairs", "pair_chunks", "KINDS", "Verdict", "Violation", "as_world", "check_path"]
