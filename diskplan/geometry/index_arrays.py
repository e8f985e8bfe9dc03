"""Index arithmetic on flat int arrays: ragged ranges, runs of equal keys, distinct values.

The vectorised planners handle variable-length groups (the obstacles of each grid cell,
the candidate edges of each query) with these idioms instead of Python loops. They also
avoid numpy's general-purpose wrappers (``np.unique``, ``np.flatnonzero``, ``.sum()``),
whose fixed cost dominates on the small arrays of a planner iteration.
"""

from __future__ import annotations

import numpy as np

__all__ = ["expand_ranges", "run_starts", "run_sizes", "sorted_unique"]


def expand_ranges(starts: np.ndarray, counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """All indices of the ranges starts[i] .. starts[i] + counts[i] - 1, concatenated.

    Returns:
        ``(owner, index)``: for each produced index, the range ``i`` it came from (in
        ascending order) and the index itself. Empty arrays when every count is 0.
    """
    if len(counts) == 0:
        empty = np.empty(0, dtype=np.int64)
        return empty, empty
    ends = np.add.accumulate(counts)
    total = int(ends[-1])
    owner = np.repeat(np.arange(len(counts)), counts)
    # Each index is its range's start plus its position inside the range.
    index = np.arange(total) + np.repeat(starts - (ends - counts), counts)
    return owner, index


def run_starts(keys: np.ndarray) -> np.ndarray:
    """Indices at which a run of equal values begins in ``keys`` (grouped, e.g. sorted)."""
    change = np.empty(len(keys), dtype=bool)
    change[:1] = True
    np.not_equal(keys[1:], keys[:-1], out=change[1:])
    return change.nonzero()[0]


def run_sizes(starts: np.ndarray, total: int) -> np.ndarray:
    """Lengths of the runs that begin at ``starts`` in an array of ``total`` items."""
    sizes = np.empty(len(starts), dtype=np.int64)
    sizes[:-1] = starts[1:] - starts[:-1]
    sizes[-1:] = total - starts[-1:]
    return sizes


def sorted_unique(values: np.ndarray) -> np.ndarray:
    """The distinct values of an int array, ascending (what ``np.unique`` returns)."""
    ordered = np.sort(values)
    keep = np.empty(len(ordered), dtype=bool)
    keep[:1] = True
    np.not_equal(ordered[1:], ordered[:-1], out=keep[1:])
    return ordered[keep]
