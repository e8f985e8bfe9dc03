"""Which (segment, disk) pairs of a path and a world need testing: every pair for inputs up
to :data:`ALL_PAIRS_LIMIT` pairs (in chunks), else those a uniform grid puts near each other
(a superset, so the exact test on the candidates stays exact)."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np

from diskplan.geometry.grids import grid_cells_on_segments, grid_index
from diskplan.geometry.index_arrays import expand_ranges, sorted_unique

__all__ = ["ALL_PAIRS_LIMIT", "CHUNK_PAIRS", "pair_chunks", "grid_pairs"]

#: up to this many (segment, disk) pairs every pair is tested; above, a grid culls them (the
#: exact test costs about 150 ns a pair, the grid a fixed ~0.3 ms: measured, it wins from
#: about a thousand pairs on paths of short segments, from a few thousand on random ones)
ALL_PAIRS_LIMIT = 4096
#: pairs handed out at once (bounds the temporaries: about 100 bytes a pair)
CHUNK_PAIRS = 1 << 18
#: the grid has at most this many cells
MAX_CELLS = 1 << 20


def pair_chunks(starts: np.ndarray, ends: np.ndarray, centres: np.ndarray, reach: np.ndarray) -> Iterator[tuple[np.ndarray, np.ndarray]]:
    """(segment index, disk index) arrays, in chunks of at most about :data:`CHUNK_PAIRS`,
    sorted by segment then disk, without repeats: every pair whose disk (centre, radius
    ``reach``) can meet the segment is in one of them.

    Args:
        starts, ends: (K, 2) segment endpoints (finite floats).
        centres: (n, 2) disk centres; reach: (n,) their radii (>= 0).
    """
    K, n = len(starts), len(centres)
    if K == 0 or n == 0:
        return
    if K * n <= ALL_PAIRS_LIMIT:
        yield np.repeat(np.arange(K), n), np.tile(np.arange(n), K)
        return
    seg, disk = grid_pairs(starts, ends, centres, reach)
    for s in range(0, seg.size, CHUNK_PAIRS):
        yield seg[s : s + CHUNK_PAIRS], disk[s : s + CHUNK_PAIRS]


def grid_pairs(starts: np.ndarray, ends: np.ndarray, centres: np.ndarray, reach: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The (segment, disk) pairs a uniform grid puts near each other: every pair whose disk
    can meet the segment (a superset), sorted by segment then disk, without repeats.

    The grid covers the segments' bounding box with about one disk per cell (never cells
    much smaller than a disk); each disk is listed in every cell its bounding box covers,
    each segment meets the cells :func:`diskplan.geometry.grids.grid_cells_on_segments`
    gives (points beyond the grid count in its border cells, for disks and segments alike,
    so the border cells also hold what lies beyond).
    """
    K, n = len(starts), len(centres)
    empty = np.empty(0, dtype=np.int64)
    if K == 0 or n == 0:
        return empty, empty
    points = np.concatenate((starts, ends))
    low, high = points.min(axis=0), points.max(axis=0)
    # Disks whose bounding box misses the segments' bounding box meet no segment.
    slack = 1e-9 * (np.abs(centres).max(axis=1) + reach) + 1e-300
    near = (centres + (reach + slack)[:, None] >= low).all(axis=1) & (centres - (reach + slack)[:, None] <= high).all(axis=1)
    kept = np.flatnonzero(near)
    if kept.size == 0:
        return empty, empty
    width, height = max(float(high[0] - low[0]), 0.0), max(float(high[1] - low[1]), 0.0)
    extent = max(width, height, 1e-300)
    area = max(width, extent * 1e-6) * max(height, extent * 1e-6)
    cell = max(math.sqrt(area / kept.size), float(np.median(reach[kept])), math.sqrt(area / MAX_CELLS))
    nx = max(1, min(int(math.ceil(width / cell)), MAX_CELLS))
    ny = max(1, min(int(math.ceil(height / cell)), MAX_CELLS // nx))
    # Each bounding box widened by a little for rounding in the cell arithmetic.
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
