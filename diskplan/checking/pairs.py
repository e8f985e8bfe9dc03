"""Which (segment, disk) pairs of a path and a world need testing: all of them for small
inputs, else those a uniform grid puts near each other (a superset, so the exact test on
the candidates stays exact)."""

from __future__ import annotations

import math

import numpy as np

from diskplan.geometry.grids import grid_cells_on_segments, grid_index
from diskplan.geometry.index_arrays import expand_ranges, sorted_unique

__all__ = ["ALL_PAIRS_LIMIT", "candidate_pairs"]

#: up to this many (segment, disk) pairs every pair is tested; above, a grid culls them
ALL_PAIRS_LIMIT = 1 << 18
#: the grid has at most this many cells
MAX_CELLS = 1 << 20


def candidate_pairs(starts: np.ndarray, ends: np.ndarray, centres: np.ndarray, reach: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(segment index, disk index) pairs, sorted by segment then disk, without repeats:
    every pair whose disk (centre, radius ``reach``) can meet the segment is listed.

    Args:
        starts, ends: (K, 2) segment endpoints (finite floats).
        centres: (n, 2) disk centres; reach: (n,) their radii (>= 0).
    """
    K, n = len(starts), len(centres)
    if K == 0 or n == 0:
        empty = np.empty(0, dtype=np.int64)
        return empty, empty
    if K * n <= ALL_PAIRS_LIMIT:
        return np.repeat(np.arange(K), n), np.tile(np.arange(n), K)
    points = np.concatenate((starts, ends))
    low, high = points.min(axis=0), points.max(axis=0)
    # Disks whose bounding box misses the segments' bounding box meet no segment.
    slack = 1e-9 * (np.abs(centres).max(axis=1) + reach) + 1e-300
    near = (centres + (reach + slack)[:, None] >= low).all(axis=1) & (centres - (reach + slack)[:, None] <= high).all(axis=1)
    kept = np.flatnonzero(near)
    if kept.size == 0:
        empty = np.empty(0, dtype=np.int64)
        return empty, empty
    width, height = max(float(high[0] - low[0]), 0.0), max(float(high[1] - low[1]), 0.0)
    extent = max(width, height, 1e-300)
    area = max(width, extent * 1e-6) * max(height, extent * 1e-6)
    cell = max(math.sqrt(area / max(kept.size, K)), float(np.median(reach[kept])), math.sqrt(area / MAX_CELLS))
    nx = max(1, min(int(math.ceil(width / cell)), MAX_CELLS))
    ny = max(1, min(int(math.ceil(height / cell)), MAX_CELLS // nx))
    # A disk is listed in every cell its bounding box (widened by a little for rounding in
    # the cell arithmetic) covers; the grid's border cells also hold what lies beyond.
    pad = reach[kept] + slack[kept] + 1e-7 * cell
    cx, cy = centres[kept, 0], centres[kept, 1]
    ix0, ix1 = grid_index(cx - pad, low[0], cell, nx), grid_index(cx + pad, low[0], cell, nx)
    iy0, iy1 = grid_index(cy - pad, low[1], cell, ny), grid_index(cy + pad, low[1], cell, ny)
    spans_x = ix1 - ix0 + 1
    counts = spans_x * (iy1 - iy0 + 1)
    owner, offset = expand_ranges(np.zeros(kept.size, dtype=np.int64), counts)
    cell_id = (iy0[owner] + offset // spans_x[owner]) * nx + ix0[owner] + offset % spans_x[owner]
    order = np.argsort(cell_id, kind="stable")
    items = kept[owner[order]]
    cell_starts = np.searchsorted(cell_id[order], np.arange(nx * ny + 1))
    seg, cells = grid_cells_on_segments(starts, ends, (float(low[0]), float(low[1])), cell, (nx, ny))
    which, position = expand_ranges(cell_starts[cells], cell_starts[cells + 1] - cell_starts[cells])
    keys = sorted_unique(seg[which] * n + items[position])
    return keys // n, keys % n
