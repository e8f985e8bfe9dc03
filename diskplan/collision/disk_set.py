"""The C-space obstacle set: every grown disk in arrays, one vectorised call per question.

:class:`DiskObstacleSet` holds all C-space obstacles as numpy arrays so that one call
answers a question about a point or a segment against every obstacle at once, and, for
many obstacles, a uniform grid limits each segment query to the obstacles near it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from diskplan.geometry.grids import grid_cells_on_segments, grid_index
from diskplan.geometry.index_arrays import expand_ranges
from diskplan.world.world import World
from diskplan.geometry.kernels import entering_parameter, first_contact, point_segment_distance_sq, segment_offset_distance_sq

__all__ = ["DiskObstacleSet"]


class DiskObstacleSet:
    """All C-space obstacles as closed disks, held in arrays for vectorised queries.

    A point collides with disk i iff its distance to ``centres[i]`` is <= ``radii[i]``.
    Segment queries take the segment inside the box ``bounds`` (the planner never makes
    others), which lets obstacles that cannot reach the box be dropped and the grid cover
    only the box.

    For queries that build a plan, every disk is also padded by ``padding`` (a small
    length): the planner stops short of the padded disk so that each stopping
    configuration keeps a clearance of at least ``padding`` from every obstacle, far
    above floating-point rounding.

    Attributes:
        centres: (n, 2) disk centres of the obstacles that can reach the box.
        radii: (n,) their radii (obstacle radius + robot radius).
        source_index: (n,) index of each disk in the caller's obstacle list.
    """

    #: below this many disks a query tests all of them; above, a uniform grid is used
    GRID_THRESHOLD = 48

    def __init__(
        self,
        centres: ArrayLike,
        radii: ArrayLike,
        bounds: tuple[tuple[float, float], tuple[float, float]],
        padding: float = 0.0,
    ):
        centres = np.asarray(centres, dtype=float).reshape(-1, 2)
        radii = np.asarray(radii, dtype=float).reshape(-1)
        (xmin, xmax), (ymin, ymax) = bounds
        self.bounds = ((float(xmin), float(xmax)), (float(ymin), float(ymax)))
        self.padding = float(padding)
        # Disks farther than their padded radius from the box never touch a segment in it.
        gap_x = np.maximum(np.maximum(xmin - centres[:, 0], centres[:, 0] - xmax), 0.0)
        gap_y = np.maximum(np.maximum(ymin - centres[:, 1], centres[:, 1] - ymax), 0.0)
        keep = gap_x * gap_x + gap_y * gap_y <= (radii + self.padding) ** 2
        self.source_index = np.flatnonzero(keep)
        self.centres = np.ascontiguousarray(centres[keep])
        self.radii = radii[keep].copy()
        self.radii_sq = self.radii**2
        self.padded_radii = self.radii + self.padding
        self.padded_sq = self.padded_radii**2
        self._cx = np.ascontiguousarray(self.centres[:, 0])
        self._cy = np.ascontiguousarray(self.centres[:, 1])
        self._grid = _ObstacleGrid(self) if len(self.radii) > self.GRID_THRESHOLD else None

    @classmethod
    def from_world(cls, world: World, padding: float = 0.0) -> DiskObstacleSet:
        """The C-space obstacle set of ``world``: its grown disks, segments in its box of centres."""
        return cls(world.centres, world.grown_radii, world.bounds, padding)

    def __len__(self) -> int:
        return len(self.radii)

    # ------------------------------------------------------------------ points
    def colliding_obstacle(self, p: Sequence[float]) -> int | None:
        """Index (into the caller's list) of the first disk containing point p, else None."""
        diff = self.centres - np.asarray(p, dtype=float)[:2]
        hits = np.flatnonzero(np.einsum("ij,ij->i", diff, diff) <= self.radii_sq)
        return int(self.source_index[hits[0]]) if len(hits) else None

    def points_in_collision(self, points: ArrayLike) -> np.ndarray:
        """For points of shape (m, 2), a bool array (m,): True where a disk contains the point."""
        points = np.asarray(points, dtype=float).reshape(-1, 2)
        hit = np.zeros(len(points), dtype=bool)
        # Chunks keep the (chunk, n) temporaries small for big inputs.
        for start in range(0, len(points) if len(self) else 0, 4096):
            diff = points[start : start + 4096, None, :] - self.centres[None, :, :]
            dist_sq = np.einsum("ijk,ijk->ij", diff, diff)
            hit[start : start + 4096] = np.any(dist_sq <= self.radii_sq[None, :], axis=1)
        return hit

    # ---------------------------------------------------------------- segments
    def near_segment(self, a: Sequence[float], b: Sequence[float]) -> np.ndarray | slice:
        """Indices of the disks that can come within padded distance of segment a-b.

        A superset (it may repeat disks): every disk of every grid cell the segment
        crosses, or all disks (a full slice) when the set is too small for a grid.
        """
        if self._grid is None:
            return slice(None)
        start = np.asarray(a, dtype=float)[None, :2]
        end = np.asarray(b, dtype=float)[None, :2]
        return self._grid.pairs(start, end)[1]

    def near_segments(self, starts: np.ndarray, ends: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
        """(segment, disk) index pairs for the segments starts[i] -> ends[i] ((K, 2) each):
        every disk that can come within padded distance of a segment is paired with it (a
        superset; a pair may repeat). None when the set is too small for a grid (then every
        disk is near every segment)."""
        if self._grid is None:
            return None
        return self._grid.pairs(np.asarray(starts, dtype=float).reshape(-1, 2), np.asarray(ends, dtype=float).reshape(-1, 2))

    def segment_clearance_sq(self, a: Sequence[float], b: Sequence[float]) -> np.ndarray:
        """Squared distance from the closed segment a-b to each nearby centre, minus R^2.

        Positive everywhere iff the segment is collision-free. The array runs over the
        disks of :meth:`near_segment`.
        """
        near = self.near_segment(a, b)
        return point_segment_distance_sq(self.centres[near], a, b) - self.radii_sq[near]

    def segment_free(self, a: Sequence[float], b: Sequence[float]) -> bool:
        """Whether every point of the closed segment a-b is outside every disk (exact)."""
        clearance = self.segment_clearance_sq(a, b)
        return bool(clearance.size == 0 or clearance.min() > 0.0)

    def first_contact(self, a: Sequence[float], b: Sequence[float]) -> float | None:
        """Smallest t in [0, 1] at which a + t (b - a) enters a disk (unpadded), else None."""
        near = self.near_segment(a, b)
        t = first_contact(a, b, self.centres[near], self.radii[near])
        t_min = float(t.min()) if t.size else math.inf
        return t_min if t_min <= 1.0 else None

    def stopping_parameter(self, a: np.ndarray, b: np.ndarray) -> float:
        """How far along a-b the planner may go: 1.0 if all of it, else t in [0, 1).

        The single-segment form of :meth:`stopping_parameters` (same rule, same kernels),
        written for the few dozen disks of a small set without the batch bookkeeping.
        """
        if self._grid is not None:
            start = np.asarray(a, dtype=float)[None, :2]
            end = np.asarray(b, dtype=float)[None, :2]
            return float(self.stopping_parameters(start, end)[0])
        if len(self) == 0:
            return 1.0
        ax, ay = float(a[0]), float(a[1])
        dx, dy = float(b[0]) - ax, float(b[1]) - ay
        fx = ax - self._cx
        fy = ay - self._cy
        t = entering_parameter(fx, fy, dx, dy, self.padded_sq)
        hit = (t <= 1.0).nonzero()[0]
        if hit.size == 0:
            return 1.0
        fx, fy, t = fx[hit], fy[hit], t[hit]
        ex = fx + dx
        ey = fy + dy
        excused = (ex * ex + ey * ey < self.padded_sq[hit]) & (segment_offset_distance_sq(fx, fy, dx, dy) > self.radii_sq[hit])
        if np.count_nonzero(excused) == hit.size:
            return 1.0
        return float(t[t.argmin()])

    def stopping_parameters(self, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
        """How far each motion starts[i] -> ends[i] may go: 1.0 (all of it) or t in [0, 1).

        Args:
            starts, ends: (K, 2) arrays; every start must be collision-free.

        Returns:
            (K,) array. A motion stops where it would enter a padded disk, so every point
            it passes keeps at least ``padding`` from every obstacle, with two exceptions
            that keep configurations near an obstacle usable: a motion may leave a padded
            disk it starts in, and may end at a point inside padded disks provided the
            whole segment clears them unpadded (so a goal within ``padding`` of an
            obstacle stays reachable). 1.0 means the whole closed segment may be driven.

        A small set tests every (segment, disk) pair in one pass. A large one marches
        each segment through the grid in chunks of growing length (2, 8, 32, ... cells),
        testing the disks near each chunk and dropping a segment as soon as a blocking
        entry is found within what it has covered: no disk met later can be entered
        earlier, so the first entry is already known.
        """
        starts = np.asarray(starts, dtype=float)
        ends = np.asarray(ends, dtype=float)
        count = len(starts)
        if len(self) == 0 or count == 0:
            return np.ones(count)
        delta = ends - starts
        first = np.full(count, np.inf)  # earliest entry seen, excused or not
        blocking = np.full(count, np.inf)  # earliest entry that is not excused
        if self._grid is None:
            t = self.entering_matrix(starts, ends)
            first = t[np.arange(count), t.argmin(axis=1)]
            # A motion ending inside a padded disk it enters may be excused (see
            # _record_hits); only rows where that can happen need the precise rule.
            ex = ends[:, 0, None] - self.centres[None, :, 0]
            ey = ends[:, 1, None] - self.centres[None, :, 1]
            maybe = np.count_nonzero((t <= 1.0) & (ex * ex + ey * ey < self.padded_sq[None, :]), axis=1).nonzero()[0]
            if maybe.size == 0:
                return np.where(first <= 1.0, first, 1.0)
            blocking = np.where(first <= 1.0, first, np.inf)
            blocking[maybe] = np.inf
            rows, disks = np.nonzero(t[maybe] <= 1.0)
            self._record_hits(starts, delta, maybe[rows], disks, t[maybe][rows, disks], first, blocking)
        else:
            cells = np.hypot(delta[:, 0], delta[:, 1]) / self._grid.cell
            covered = np.zeros(count)
            pending = np.arange(count)
            chunk = 2.0
            while pending.size:
                reach = np.minimum(1.0, covered[pending] + chunk / np.maximum(cells[pending], 1e-300))
                a = starts[pending] + covered[pending, None] * delta[pending]
                b = starts[pending] + reach[:, None] * delta[pending]
                local, disks = self._grid.pairs(a, b)
                self._record_entries(starts, delta, pending[local], disks, first, blocking)
                covered[pending] = reach
                pending = pending[(blocking[pending] > reach) & (reach < 1.0)]
                chunk *= 4.0
        return np.where(blocking <= 1.0, first, 1.0)

    def entering_matrix(self, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
        """Where each motion starts[i] -> ends[i] enters each padded disk: (K, n) parameters.

        Every (segment, disk) pair at once (segments along axis 0, disks along axis 1),
        ``inf`` where a disk is not entered; see :func:`geometry.entering_parameter`.
        """
        delta = ends - starts
        return entering_parameter(
            starts[:, 0, None] - self.centres[None, :, 0],
            starts[:, 1, None] - self.centres[None, :, 1],
            delta[:, 0, None],
            delta[:, 1, None],
            self.padded_sq[None, :],
        )

    def _record_entries(self, starts, delta, seg, disk, first, blocking) -> None:
        """Lower ``first``/``blocking`` of segments ``seg`` with their entries into ``disk``."""
        if seg.size == 0:
            return
        t = entering_parameter(
            starts[seg, 0] - self.centres[disk, 0],
            starts[seg, 1] - self.centres[disk, 1],
            delta[seg, 0],
            delta[seg, 1],
            self.padded_sq[disk],
        )
        hit = (t <= 1.0).nonzero()[0]
        self._record_hits(starts, delta, seg[hit], disk[hit], t[hit], first, blocking)

    def _record_hits(self, starts, delta, seg, disk, t, first, blocking) -> None:
        """Record entries at parameters ``t`` (<= 1) of segments ``seg`` into ``disk``.

        A motion may end inside a padded disk it enters if it clears the disk unpadded:
        such an entry is excused (it lowers ``first`` only). If any entry is not excused,
        the motion stops at its first entry of all.
        """
        if seg.size == 0:
            return
        fx = starts[seg, 0] - self.centres[disk, 0]
        fy = starts[seg, 1] - self.centres[disk, 1]
        dx = delta[seg, 0]
        dy = delta[seg, 1]
        ex = fx + dx
        ey = fy + dy
        excused = (ex * ex + ey * ey < self.padded_sq[disk]) & (segment_offset_distance_sq(fx, fy, dx, dy) > self.radii_sq[disk])
        np.minimum.at(first, seg, t)
        np.minimum.at(blocking, seg[~excused], t[~excused])


class _ObstacleGrid:
    """Uniform grid over the box; each cell lists the disks whose padded bounding box meets it.

    Stored as CSR arrays (``starts``, ``items``) so that gathering the disks of many
    cells is a handful of numpy calls. A segment's candidates are the disks of every cell
    it crosses: a superset of the disks within padded distance of it, so tests on the
    candidates stay exact.
    """

    MAX_CELLS = 1 << 20

    def __init__(self, obstacles: DiskObstacleSet):
        (xmin, xmax), (ymin, ymax) = obstacles.bounds
        n = len(obstacles)
        width = max(xmax - xmin, 1e-12)
        height = max(ymax - ymin, 1e-12)
        reach = obstacles.radii + obstacles.padding
        # About one obstacle per cell, but never cells much smaller than an obstacle.
        cell = max(math.sqrt(width * height / n), float(np.median(reach)))
        cell = max(cell, math.sqrt(width * height / self.MAX_CELLS))
        self.cell = cell
        self.x0, self.y0 = xmin, ymin
        self.nx = max(1, int(math.ceil(width / cell)))
        self.ny = max(1, int(math.ceil(height / cell)))
        reach = reach + 1e-7 * cell  # absorbs rounding in the cell arithmetic
        ix0 = grid_index(obstacles.centres[:, 0] - reach, xmin, cell, self.nx)
        ix1 = grid_index(obstacles.centres[:, 0] + reach, xmin, cell, self.nx)
        iy0 = grid_index(obstacles.centres[:, 1] - reach, ymin, cell, self.ny)
        iy1 = grid_index(obstacles.centres[:, 1] + reach, ymin, cell, self.ny)
        spans_x = ix1 - ix0 + 1
        spans_y = iy1 - iy0 + 1
        counts = spans_x * spans_y
        # Position of each registration inside its obstacle's block of cells.
        owner, offset = expand_ranges(np.zeros(n, dtype=np.int64), counts)
        cell_x = ix0[owner] + offset % spans_x[owner]
        cell_y = iy0[owner] + offset // spans_x[owner]
        cell_id = cell_y * self.nx + cell_x
        order = np.argsort(cell_id, kind="stable")
        self.items = owner[order]
        self.starts = np.searchsorted(cell_id[order], np.arange(self.nx * self.ny + 1))
        self.counts = np.diff(self.starts)

    def pairs(self, starts: np.ndarray, ends: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(segment index, disk index) pairs for the segments starts[i] -> ends[i].

        Every disk listed in a cell a segment crosses is paired with it (a disk may be
        paired with the same segment more than once): a superset of the disks within
        padded distance of the segment.
        """
        seg, cells = grid_cells_on_segments(starts, ends, (self.x0, self.y0), self.cell, (self.nx, self.ny))
        # CSR gather without a Python loop: item positions start[c] .. start[c] + count[c].
        which, position = expand_ranges(self.starts[cells], self.counts[cells])
        return seg[which], self.items[position]
