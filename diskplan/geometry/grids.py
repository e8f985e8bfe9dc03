"""Uniform grids over the plane: the cell of a coordinate and every cell a segment crosses.

The obstacle grid (:mod:`diskplan.collision.disk_set`), the swath index
(:mod:`diskplan.graphs.swath_index`) and the contact graph's cull use these; each answer
is a superset of the cells a segment meets, so exact tests on the candidates stay exact.
"""

from __future__ import annotations

import numpy as np

from diskplan.geometry.index_arrays import sorted_unique

__all__ = ["grid_index", "grid_cells_on_segments", "grid_cells_on_segment"]


def grid_index(values: np.ndarray, origin: float, cell: float, count: int) -> np.ndarray:
    """Index of the grid cell (of side ``cell``, the first starting at ``origin``) holding
    each coordinate, clamped to [0, count - 1]: values beyond the grid fall in its border
    cells."""
    index = np.floor((values - origin) / cell)
    return np.minimum(np.maximum(index, 0), count - 1).astype(np.int64)


def grid_cells_on_segments(
    a: np.ndarray, b: np.ndarray, origin: tuple[float, float], cell: float, shape: tuple[int, int]
) -> tuple[np.ndarray, np.ndarray]:
    """Every cell of a uniform grid that each segment a[i]-b[i] passes through.

    The grid has square cells of side ``cell`` starting at ``origin`` and ``shape = (nx,
    ny)`` cells; points beyond it count as lying in its border cells (each coordinate is
    clamped into the grid). The answer is a superset of the cells the segment meets.

    Clamping is affine between the parameters where the segment enters or leaves the
    grid's x and y ranges, so each segment is first cut there (into at most 5 parts whose
    clamped images are segments inside the grid). Each part is then cut into pieces no
    longer than a cell, and each piece's bounding box, which spans at most 2 x 2 cells,
    is taken whole.

    Args:
        a, b: segment endpoints, shape (m, 2).

    Returns:
        ``(segment, cell)``: two int arrays of equal length listing each (segment index,
        cell id ``iy * nx + ix``) pair once, sorted by cell id, then segment index.
    """
    nx, ny = shape
    a = np.asarray(a, dtype=float).reshape(-1, 2)
    b = np.asarray(b, dtype=float).reshape(-1, 2)
    m = len(a)
    if m == 0:
        empty = np.empty(0, dtype=np.int64)
        return empty, empty
    g0 = (a - origin) / cell
    g1 = (b - origin) / cell
    size = np.array([nx, ny], dtype=float)
    inside = (g0 >= 0.0).all() and (g1 >= 0.0).all() and (g0 <= size).all() and (g1 <= size).all()
    if inside:  # the usual case: nothing to clamp
        p0, p1, part_owner = g0, g1, np.arange(m)
    else:
        delta = g1 - g0
        # Parameters where each coordinate crosses 0 or its grid size (kept inside [0, 1]).
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            crossings = np.concatenate(((0.0 - g0) / delta, (size - g0) / delta), axis=1)
        crossings = np.where(np.isfinite(crossings) & (crossings > 0.0) & (crossings < 1.0), crossings, 1.0)
        cuts = np.sort(np.concatenate((np.zeros((m, 1)), crossings, np.ones((m, 1))), axis=1), axis=1)
        low = cuts[:, :-1].ravel()
        high = cuts[:, 1:].ravel()
        part_owner = np.repeat(np.arange(m), 5)
        keep = (high > low) | (np.arange(5 * m) % 5 == 0)  # every segment keeps a part, even a point
        low, high, part_owner = low[keep], high[keep], part_owner[keep]
        p0 = np.clip(g0[part_owner] + low[:, None] * delta[part_owner], 0.0, size)
        p1 = np.clip(g0[part_owner] + high[:, None] * delta[part_owner], 0.0, size)
    span = np.abs(p1 - p0).max(axis=1)
    pieces = span.astype(np.int64) + 1
    owner = np.repeat(np.arange(len(p0)), pieces)
    k = np.arange(len(owner)) - (np.cumsum(pieces) - pieces)[owner]
    step = (p1 - p0)[owner] / pieces[owner, None]
    q0 = p0[owner] + k[:, None] * step
    q1 = q0 + step
    ix0 = grid_index(q0[:, 0], 0.0, 1.0, nx)
    iy0 = grid_index(q0[:, 1], 0.0, 1.0, ny)
    ix1 = grid_index(q1[:, 0], 0.0, 1.0, nx)
    iy1 = grid_index(q1[:, 1], 0.0, 1.0, ny)
    # A piece's box is covered by the cells of its two ends and the two mixed corners.
    cells = np.concatenate((iy0 * nx + ix0, iy1 * nx + ix1, iy1 * nx + ix0, iy0 * nx + ix1))
    segment = np.tile(part_owner[owner], 4)
    keys = sorted_unique(cells * m + segment)
    return keys % m, keys // m


def grid_cells_on_segment(
    a: tuple[float, float], b: tuple[float, float], origin: tuple[float, float], cell: float, shape: tuple[int, int]
) -> np.ndarray:
    """Ids ``iy * nx + ix`` of every grid cell that segment a-b passes through (unique,
    sorted, a superset); see :func:`grid_cells_on_segments` for the grid."""
    return grid_cells_on_segments(np.asarray(a, dtype=float)[None, :2], np.asarray(b, dtype=float)[None, :2], origin, cell, shape)[1]
