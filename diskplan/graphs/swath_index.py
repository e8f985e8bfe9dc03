"""The swath index: exact nearest-edge queries in bulk for a graph's straight edges.

:class:`graph.Graph` keeps its edges as two (m, 2) arrays of endpoints, ``ea`` (origins)
and ``eb`` (destinations), indexed by edge slot. For few edges :func:`nearest_segments`
scans them all in one vectorised pass; for many, a :class:`SwathIndex` (a fine grid of
cell lists under a coarse grid of counts) answers each query from the edges near it,
with an exact stopping rule. Both return, per query point, the nearest edge's slot, the
parameter t of the nearest point on it (0 at ``ea[slot]``, 1 at ``eb[slot]``) and the
squared distance; :func:`diskplan.geometry.kernels.segment_offset_projection` is the formula they share.
"""

from __future__ import annotations

import math

import numpy as np

from diskplan.geometry.kernels import segment_offset_projection
from diskplan.geometry.grids import grid_cells_on_segments, grid_index
from diskplan.geometry.index_arrays import expand_ranges, run_sizes, run_starts

__all__ = ["nearest_segments", "SwathIndex"]


def nearest_segments(ea: np.ndarray, eb: np.ndarray, queries: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(slot, t, dist^2) of the nearest of the segments ea[i]-eb[i] to each query (K, 2)."""
    count = len(queries)
    slots = np.empty(count, dtype=np.int64)
    ts = np.empty(count)
    dist_sq = np.empty(count)
    # Rows of queries per block, so that a block's (rows, m) temporaries stay moderate.
    rows = max(1, (1 << 18) // max(len(ea), 1))
    dx = (eb[:, 0] - ea[:, 0])[None, :]
    dy = (eb[:, 1] - ea[:, 1])[None, :]
    for start in range(0, count, rows):
        q = queries[start : start + rows]
        fx = ea[None, :, 0] - q[:, 0, None]
        fy = ea[None, :, 1] - q[:, 1, None]
        t, d = segment_offset_projection(fx, fy, dx, dy)
        best = np.argmin(d, axis=1)
        pick = np.arange(len(q))
        slots[start : start + rows] = best
        ts[start : start + rows] = t[pick, best]
        dist_sq[start : start + rows] = d[pick, best]
    return slots, ts, dist_sq


_BLOCK_OFFSETS = np.array([-1, 0, 1])


class _CellLists:
    """A uniform grid whose cells list edge slots, kept as (cell, slot) pairs sorted by cell.

    New registrations go to a small sorted "recent" array that is merged into the main
    one when it has grown to a quarter of it, so registering is cheap and memory stays
    proportional to the registrations however unevenly they fall. Gathering the slots of
    many cells is a binary search per cell and one vectorised gather per level.
    """

    def __init__(self, origin: tuple[float, float], cell: float, nx: int, ny: int):
        self.origin = origin
        self.cell = cell
        self.nx = nx
        self.ny = ny
        self.counts = np.zeros(nx * ny, dtype=np.int64)
        empty = np.empty(0, dtype=np.int64)
        self.main_cells, self.main_slots = empty, empty
        self.recent_cells, self.recent_slots = empty, empty

    def insert(self, slots: np.ndarray, ea: np.ndarray, eb: np.ndarray) -> None:
        """Register edge ``slots[i]`` (segment ea[i]-eb[i]) in every cell it crosses."""
        owner, cells = grid_cells_on_segments(ea, eb, self.origin, self.cell, (self.nx, self.ny))
        if cells.size == 0:
            return
        np.add.at(self.counts, cells, 1)
        cells = np.concatenate((self.recent_cells, cells))
        slots = np.concatenate((self.recent_slots, slots[owner]))
        order = np.argsort(cells, kind="stable")
        self.recent_cells, self.recent_slots = cells[order], slots[order]
        if len(self.recent_cells) > max(1024, len(self.main_cells) // 4):
            cells = np.concatenate((self.main_cells, self.recent_cells))
            slots = np.concatenate((self.main_slots, self.recent_slots))
            order = np.argsort(cells, kind="stable")
            self.main_cells, self.main_slots = cells[order], slots[order]
            self.recent_cells, self.recent_slots = self.recent_cells[:0], self.recent_slots[:0]

    def gather(self, cells: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The slots listed in ``cells`` (a flat int array): (index into cells, slot) pairs,
        grouped by ascending index."""
        which_parts, slot_parts = [], []
        for keys, values in ((self.main_cells, self.main_slots), (self.recent_cells, self.recent_slots)):
            if keys.size == 0:
                continue
            low = np.searchsorted(keys, cells, side="left")
            which, position = expand_ranges(low, np.searchsorted(keys, cells, side="right") - low)
            if which.size:
                which_parts.append(which)
                slot_parts.append(values[position])
        if not which_parts:
            empty = np.empty(0, dtype=np.int64)
            return empty, empty
        if len(which_parts) == 1:
            return which_parts[0], slot_parts[0]
        which = np.concatenate(which_parts)
        order = np.argsort(which, kind="stable")
        return which[order], np.concatenate(slot_parts)[order]


class SwathIndex:
    """A grid over a graph's edges, for exact nearest-edge queries in bulk.

    Every edge is registered in every cell it crosses, on a fine grid of about one edge
    per cell; blocks of F x F fine cells form a coarse grid of at most a few hundred
    cells that only counts what its fine cells hold. New edges are registered as they
    come (:meth:`sync`); an edge split later keeps its registration, which still covers
    its pieces, and distances always use the slots' current geometry, so the answers stay
    exact. When the graph has grown fourfold the index is rebuilt with finer cells.

    A query first looks at the 3 x 3 fine cells around it: the nearest edge found there
    is the true nearest if it is no farther than that block's border. The others (queries
    far from every edge) use branch and bound: the nearest non-empty fine cell of the
    nearest non-empty coarse cell gives an upper bound, then every fine cell that could
    beat it, found through the coarse cells that could, is scanned.
    """

    COARSE_SIDE = 16

    def __init__(self, bounds: tuple[tuple[float, float], tuple[float, float]], m: int):
        (xmin, xmax), (ymin, ymax) = bounds
        width = max(xmax - xmin, 1e-12)
        height = max(ymax - ymin, 1e-12)
        h = max(math.sqrt(width * height / max(m, 1)), 1e-9 * max(width, height))
        nx, ny = max(1, math.ceil(width / h)), max(1, math.ceil(height / h))
        self.fine = _CellLists((xmin, ymin), h, nx, ny)
        self.factor = max(1, math.ceil(max(nx, ny) / self.COARSE_SIDE))
        self.cnx = math.ceil(nx / self.factor)
        self.cny = math.ceil(ny / self.factor)
        self.coarse_counts = np.zeros(self.cnx * self.cny, dtype=np.int64)
        fine_i = np.arange(nx * ny) % nx
        fine_j = np.arange(nx * ny) // nx
        self.coarse_of_fine = (fine_j // self.factor) * self.cnx + fine_i // self.factor
        # Offsets of the fine cells inside a coarse cell.
        a, b = np.meshgrid(np.arange(self.factor), np.arange(self.factor), indexing="ij")
        self.sub_i = a.ravel()
        self.sub_j = b.ravel()
        self.registered = 0
        self.built_for = max(m, 1)

    def needs_rebuild(self, m: int) -> bool:
        """Whether the graph has outgrown the cell size chosen for it."""
        return m > 4 * self.built_for

    def sync(self, ea: np.ndarray, eb: np.ndarray) -> None:
        """Register the slots added since the last call (all slots below len(ea))."""
        m = len(ea)
        if m > self.registered:
            before = self.fine.counts.copy()
            self.fine.insert(np.arange(self.registered, m), ea[self.registered :], eb[self.registered :])
            changed = (self.fine.counts != before).nonzero()[0]
            np.add.at(self.coarse_counts, self.coarse_of_fine[changed], self.fine.counts[changed] - before[changed])
            self.registered = m

    def nearest(self, ea: np.ndarray, eb: np.ndarray, queries: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(slot, t, dist^2) of the nearest edge to each query; see :meth:`graph.Graph.nearest_edges`."""
        count = len(queries)
        best_slot = np.zeros(count, dtype=np.int64)
        best_t = np.zeros(count)
        best_d = np.full(count, np.inf)
        grid = self.fine
        x0, y0 = grid.origin
        h = grid.cell
        ci = grid_index(queries[:, 0], x0, h, grid.nx)
        cj = grid_index(queries[:, 1], y0, h, grid.ny)
        offsets = _BLOCK_OFFSETS
        bi = ci[:, None, None] + offsets[None, :, None]
        bj = cj[:, None, None] + offsets[None, None, :]
        valid = ((bi >= 0) & (bi < grid.nx) & (bj >= 0) & (bj < grid.ny)).reshape(count, 9)
        block = (bj * grid.nx + bi).reshape(count, 9)
        rows, cols = np.nonzero(valid)
        which, slots = grid.gather(block[rows, cols])
        _improve(ea, eb, queries, rows[which], slots, best_slot, best_t, best_d)
        # Certified if nothing unseen can be nearer: the block's border (beyond the grid's
        # walls there is nothing) is at least that far away.
        gap = np.minimum.reduce(
            [
                np.where(ci > 1, queries[:, 0] - (x0 + (ci - 1) * h), np.inf),
                np.where(ci + 2 < grid.nx, x0 + (ci + 2) * h - queries[:, 0], np.inf),
                np.where(cj > 1, queries[:, 1] - (y0 + (cj - 1) * h), np.inf),
                np.where(cj + 2 < grid.ny, y0 + (cj + 2) * h - queries[:, 1], np.inf),
            ]
        )
        unsure = (~(best_d <= gap * gap)).nonzero()[0]
        if unsure.size:
            self._branch_and_bound(ea, eb, queries, unsure, best_slot, best_t, best_d)
        return best_slot, best_t, best_d

    def _box_distance_sq(self, q: np.ndarray, i: np.ndarray, j: np.ndarray, side: float, nx: int, ny: int) -> np.ndarray:
        """Squared distance from points q (.., 2) to grid boxes (i, j) of the given side;
        border boxes reach to infinity (the grid maps everything beyond into them)."""
        x0, y0 = self.fine.origin
        lo_x = np.where(i == 0, -np.inf, x0 + i * side)
        hi_x = np.where(i == nx - 1, np.inf, x0 + (i + 1) * side)
        lo_y = np.where(j == 0, -np.inf, y0 + j * side)
        hi_y = np.where(j == ny - 1, np.inf, y0 + (j + 1) * side)
        dx = np.maximum(np.maximum(lo_x - q[..., 0], q[..., 0] - hi_x), 0.0)
        dy = np.maximum(np.maximum(lo_y - q[..., 1], q[..., 1] - hi_y), 0.0)
        return dx * dx + dy * dy

    def _fine_cells(self, q: np.ndarray, coarse: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """For points q (p, 2) and one coarse cell each: the non-empty fine cells inside it,
        as (index into q, fine cell id, squared distance from the point)."""
        grid = self.fine
        fi = (coarse % self.cnx)[:, None] * self.factor + self.sub_i[None, :]
        fj = (coarse // self.cnx)[:, None] * self.factor + self.sub_j[None, :]
        inside = (fi < grid.nx) & (fj < grid.ny)
        cell = np.where(inside, fj * grid.nx + fi, 0)
        rows, cols = np.nonzero(inside & (grid.counts[cell] > 0))
        fi, fj = fi[rows, cols], fj[rows, cols]
        lower = self._box_distance_sq(q[rows], fi, fj, grid.cell, grid.nx, grid.ny)
        return rows, cell[rows, cols], lower

    def _branch_and_bound(self, ea, eb, queries, which, best_slot, best_t, best_d) -> None:
        """Exact nearest edges for the queries ``which``, found through the coarse cells."""
        q = queries[which]
        ci = np.arange(self.cnx * self.cny) % self.cnx
        cj = np.arange(self.cnx * self.cny) // self.cnx
        side = self.fine.cell * self.factor
        lower = self._box_distance_sq(q[:, None, :], ci[None, :], cj[None, :], side, self.cnx, self.cny)
        lower = np.where(self.coarse_counts[None, :] > 0, lower, np.inf)
        # Upper bound: the nearest non-empty fine cell of the nearest non-empty coarse cell.
        rows, cells, fine_lower = self._fine_cells(q, np.argmin(lower, axis=1))
        if rows.size:
            order = np.lexsort((fine_lower, rows))
            first = order[run_starts(rows[order])]
            owner, slots = self.fine.gather(cells[first])
            _improve(ea, eb, queries, which[rows[first][owner]], slots, best_slot, best_t, best_d)
        # Then every fine cell, in every coarse cell, that could hold something nearer.
        rows, coarse = np.nonzero(lower < best_d[which][:, None])
        sub, cells, fine_lower = self._fine_cells(q[rows], coarse)
        owner_row = rows[sub]
        keep = fine_lower < best_d[which][owner_row]
        owner, slots = self.fine.gather(cells[keep])
        _improve(ea, eb, queries, which[owner_row[keep][owner]], slots, best_slot, best_t, best_d)


def _improve(ea, eb, queries, owner, slots, best_slot, best_t, best_d) -> None:
    """Improve best_* of the queries ``owner`` (ascending) with the candidate edges ``slots``."""
    if owner.size == 0:
        return
    origin = ea[slots]
    t, d = segment_offset_projection(origin[:, 0] - queries[owner, 0], origin[:, 1] - queries[owner, 1], eb[slots, 0] - origin[:, 0], eb[slots, 1] - origin[:, 1])
    _keep_minimum(owner, slots, t, d, best_slot, best_t, best_d)


def _keep_minimum(owner: np.ndarray, slots: np.ndarray, t: np.ndarray, d: np.ndarray, best_slot: np.ndarray, best_t: np.ndarray, best_d: np.ndarray) -> None:
    """For candidates grouped by ascending ``owner``, improve each owner's best_* with its nearest."""
    starts = run_starts(owner)
    group_min = np.minimum.reduceat(d, starts)
    rank = np.repeat(np.arange(len(starts)), run_sizes(starts, len(owner)))
    hit = (d == group_min[rank]).nonzero()[0]
    first = hit[run_starts(rank[hit])]
    groups = owner[starts]
    better = d[first] < best_d[groups]
    groups, first = groups[better], first[better]
    best_slot[groups] = slots[first]
    best_t[groups] = t[first]
    best_d[groups] = d[first]
