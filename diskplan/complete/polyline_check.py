"""The exact test of a returned polyline: vertices in the closed box, segments strictly free.

A float is a rational number; a segment a-b is free of the closed C-space disk (c, R = r_o + r)
when min over t in [0, 1] of |a + t (b - a) - c|^2 > (r_o + r)^2 for those rationals. The float
value of that distance decides where it is farther from the borderline than its rounding bound;
the few pairs inside the bound (tangencies, sub-ulp gaps) are decided again in ``Fraction``
arithmetic. Nothing is refused for lying "too close": a polyline that threads a gap of one ulp
passes when it is free.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from diskplan.geometry.index_arrays import expand_ranges
from diskplan.geometry.kernels import segment_offset_distance_sq
from diskplan.world.world import World

__all__ = ["exact_segment_clear", "ExactPolylineChecker"]


#: relative rounding bound of the float squared distance (far above its ~10 roundings)
_FILTER = 1e-13
#: polylines with at most this many (segment, disk) pairs are checked in plain floats
SCALAR_PAIRS = 128


def exact_segment_clear(ax: float, ay: float, bx: float, by: float, cx: float, cy: float, ro: float, r: float) -> bool:
    """Whether the closed segment a-b keeps a distance > r_o + r from (cx, cy), exactly."""
    fx, fy = Fraction(ax) - Fraction(cx), Fraction(ay) - Fraction(cy)
    dx, dy = Fraction(bx) - Fraction(ax), Fraction(by) - Fraction(ay)
    length_sq = dx * dx + dy * dy
    t = Fraction(0)
    if length_sq:
        t = min(max(-(fx * dx + fy * dy) / length_sq, Fraction(0)), Fraction(1))
    ex, ey = fx + t * dx, fy + t * dy
    reach = Fraction(ro) + Fraction(r)
    return ex * ex + ey * ey > reach * reach


class ExactPolylineChecker:
    """Exact checks of polylines in one world (every obstacle, none dropped).

    Args:
        world: :class:`diskplan.world.World`; the box is its float box of centres
            (``world.bounds``, exact membership), the disks r_o + R with R its planning radius.
    """

    def __init__(self, world: World):
        (xmin, xmax), (ymin, ymax) = world.bounds
        self.bounds = (xmin, xmax, ymin, ymax)
        self.r = world.radius
        obstacles = world.obstacles
        order = np.argsort(obstacles[:, 0], kind="stable")
        self.order = order
        self.cx, self.cy, self.ro = obstacles[order, 0].copy(), obstacles[order, 1].copy(), obstacles[order, 2].copy()
        self.R = self.ro + self.r
        self.R2 = self.R * self.R
        self.Rmax = float(self.R.max()) if len(self.R) else 0.0
        self.exact_tests = 0
        self._lists = (self.cx.tolist(), self.cy.tolist(), self.ro.tolist(), self.R2.tolist(), order.tolist(), self.r)

    def vertex_outside(self, points: np.ndarray) -> np.ndarray:
        """Indices of the vertices of ``points`` (m, 2) outside the closed box."""
        xmin, xmax, ymin, ymax = self.bounds
        px, py = points[:, 0], points[:, 1]
        return np.flatnonzero(~((xmin <= px) & (px <= xmax) & (ymin <= py) & (py <= ymax)))

    def failures(self, points: np.ndarray, fragile: dict[int, list[int]] | None = None) -> tuple[np.ndarray, dict[int, list[int]]]:
        """(vertices outside the box, {segment index: obstacle rows it is not free of}) for
        the polyline ``points`` (m, 2) floats; both empty when the polyline is free.

        ``fragile``: when given, filled with {segment: obstacle rows} of the pairs that are
        free only by less than float rounding resolves (decided in Fractions): a float check
        of the same path may call them collisions."""
        bad_vertices = self.vertex_outside(points)
        m = len(points) - 1
        hits: dict[int, list[int]] = {}
        if m <= 0 or len(self.R) == 0:
            return bad_vertices, hits
        if m * len(self.R) <= SCALAR_PAIRS:
            self._failures_scalar(points.tolist(), hits, fragile)
            return bad_vertices, hits
        ax, ay = points[:-1, 0], points[:-1, 1]
        bx, by = points[1:, 0], points[1:, 1]
        # candidate disks per segment: centres within Rmax of the segment's x-range (sorted by
        # x), padded far beyond rounding so that no borderline disk is left out
        size = float(np.abs(points).max()) + self.Rmax
        pad = self.Rmax + 1e-9 * size + 1e-300
        lo = np.searchsorted(self.cx, np.minimum(ax, bx) - pad, side="left")
        hi = np.searchsorted(self.cx, np.maximum(ax, bx) + pad, side="right")
        seg, disk = expand_ranges(lo, hi - lo)
        if seg.size == 0:
            return bad_vertices, hits
        cy, R = self.cy[disk], self.R[disk] + 1e-9 * size
        keep = (cy >= np.minimum(ay[seg], by[seg]) - R) & (cy <= np.maximum(ay[seg], by[seg]) + R)
        seg, disk = seg[keep], disk[keep]
        fx, fy = ax[seg] - self.cx[disk], ay[seg] - self.cy[disk]
        dx, dy = bx[seg] - ax[seg], by[seg] - ay[seg]
        with np.errstate(over="ignore", invalid="ignore"):
            gap = segment_offset_distance_sq(fx, fy, dx, dy) - self.R2[disk]
            size = np.abs(fx) + np.abs(fy) + np.abs(dx) + np.abs(dy)
            bound = _FILTER * (size * size + self.R2[disk]) + 1e-300
            sure_hit = gap < -bound
            unsure = ~((gap > bound) | sure_hit)
        for s, k in zip(seg[sure_hit].tolist(), disk[sure_hit].tolist()):
            hits.setdefault(s, []).append(int(self.order[k]))
        for s, k in zip(seg[unsure].tolist(), disk[unsure].tolist()):
            self.exact_tests += 1
            if not exact_segment_clear(float(ax[s]), float(ay[s]), float(bx[s]), float(by[s]), float(self.cx[k]), float(self.cy[k]), float(self.ro[k]), self.r):
                hits.setdefault(s, []).append(int(self.order[k]))
            elif fragile is not None:
                fragile.setdefault(s, []).append(int(self.order[k]))
        return bad_vertices, hits

    def _failures_scalar(self, points: list, hits: dict, fragile: dict | None) -> None:
        """:meth:`failures`' segment tests in plain floats (few segments and disks: numpy's
        per-call cost would dominate), the same filter and exact fallback."""
        cx, cy, ro, R2, order, r = self._lists
        for s in range(len(points) - 1):
            (ax, ay), (bx, by) = points[s], points[s + 1]
            dx, dy = bx - ax, by - ay
            length_sq = dx * dx + dy * dy
            for k in range(len(cx)):
                fx, fy = ax - cx[k], ay - cy[k]
                t = -(fx * dx + fy * dy) / length_sq if length_sq > 0.0 else 0.0
                t = 0.0 if t < 0.0 else 1.0 if t > 1.0 else t
                ex, ey = fx + t * dx, fy + t * dy
                gap = ex * ex + ey * ey - R2[k]
                size = abs(fx) + abs(fy) + abs(dx) + abs(dy)
                bound = _FILTER * (size * size + R2[k]) + 1e-300
                if gap > bound and gap == gap:
                    continue
                if gap < -bound:
                    hits.setdefault(s, []).append(order[k])
                    continue
                self.exact_tests += 1
                if not exact_segment_clear(ax, ay, bx, by, cx[k], cy[k], ro[k], r):
                    hits.setdefault(s, []).append(order[k])
                elif fragile is not None:
                    fragile.setdefault(s, []).append(order[k])

    def is_free(self, points: np.ndarray) -> bool:
        """Whether the whole polyline passes."""
        bad_vertices, hits = self.failures(points)
        return bad_vertices.size == 0 and not hits
