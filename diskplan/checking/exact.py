"""An exact segment-against-disk predicate for checking paths: is the closed segment a-b
farther than the exact sum r_o + R from the centre c?

Floats are rationals, and the answer is decided for those rationals. A float filter with a
proven bound on its rounding error runs first (vectorised over every pair); only the pairs
inside the bound (tangencies, grazes, overflow, underflow) are decided again in
``Fraction`` arithmetic, as :mod:`diskplan.geometry.predicates` does for points.

The error bound (u = 2^-53, f = a - c, d = b - a, S = |fx| + |fy| + |dx| + |dy|, s = r_o + R):
the kernel's parameter t' lies in [0, 1], and its squared distance |f + t' d|^2 is computed
within about 9 u S^2; the exact minimum D^2 lies in [|f + t' d|^2 - 81 u^2 |f|^2,
|f + t' d|^2] (the quadratic's excess at t' is |d|^2 (t' - t*)^2, and |t' - t*| <= 9 u |f| / |d|);
s^2 is computed within about 3 u s^2. So |computed (d^2 - s^2) - (D^2 - s^2)| <= 10 u S^2 +
4 u s^2 + O(u^2), well inside the filter's 1e-14 (about 45 u) times (S^2 + s^2). Below
1e-300 products may have underflowed, and inf or nan means overflow: both are unsure.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from diskplan.geometry.kernels import segment_offset_projection

__all__ = ["segment_disk_signs", "exact_segment_disk_sign", "exact_distance_sq"]

#: relative part of the filter's bound (about 45 ulps; the error analysis above needs ~14)
_FILTER_RELATIVE = 1e-14
#: absolute part: below it, squares may have lost digits to underflow
_FILTER_ABSOLUTE = 1e-300


def exact_distance_sq(ax: float, ay: float, bx: float, by: float, cx: float, cy: float) -> tuple[Fraction, Fraction]:
    """The squared distance from the closed segment a-b to the point c and the parameter t
    in [0, 1] of the nearest point a + t (b - a), both exact (``Fraction``)."""
    ax, ay, bx, by, cx, cy = (Fraction(float(v)) for v in (ax, ay, bx, by, cx, cy))
    dx, dy = bx - ax, by - ay
    fx, fy = ax - cx, ay - cy
    length_sq = dx * dx + dy * dy
    t = Fraction(0) if length_sq == 0 else min(max(-(fx * dx + fy * dy) / length_sq, Fraction(0)), Fraction(1))
    ex, ey = fx + t * dx, fy + t * dy
    return ex * ex + ey * ey, t


def exact_segment_disk_sign(ax: float, ay: float, bx: float, by: float, cx: float, cy: float, ro: float, R: float) -> int:
    """Sign of D^2 - (r_o + R)^2 in exact arithmetic, D the distance from segment a-b to c:
    +1 the segment is free of the closed disk, 0 it touches it, -1 it enters it. A negative
    r_o + R is a disk that nothing enters (+1)."""
    reach = Fraction(float(ro)) + Fraction(float(R))
    if reach < 0:
        return 1
    d2, _ = exact_distance_sq(ax, ay, bx, by, cx, cy)
    s2 = reach * reach
    return (d2 > s2) - (d2 < s2)


def segment_disk_signs(ax, ay, bx, by, cx, cy, ro, R) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For pairs of a segment a-b and a disk (c, r_o + R), all arrays of one shape (m,)
    (or broadcastable): the exact sign of D^2 - (r_o + R)^2, the float D^2 and the float t.

    Returns:
        ``(sign, distance_sq, t)``: int array (+1 free, 0 touching, -1 entering; decided
        exactly), float array of the squared distance (the exact value rounded where the
        filter was unsure, possibly inf there for huge coordinates) and the parameter of the
        nearest point in [0, 1] (floats; exact values rounded where unsure).
    """
    ax, ay, bx, by, cx, cy, ro, R = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (ax, ay, bx, by, cx, cy, ro, R)))
    with np.errstate(over="ignore", invalid="ignore", under="ignore"):
        fx, fy = ax - cx, ay - cy
        dx, dy = bx - ax, by - ay
        t, d2 = segment_offset_projection(fx, fy, dx, dy)
        reach = ro + R
        s2 = reach * reach
        gap = d2 - s2
        size = np.abs(fx) + np.abs(fy) + np.abs(dx) + np.abs(dy)
        bound = _FILTER_RELATIVE * (size * size + s2) + _FILTER_ABSOLUTE
        sign = np.where(gap > 0.0, 1, -1).astype(np.int64)
        # nan (overflow) fails the comparisons and is unsure; so is a negative reach.
        unsure = ~((np.abs(gap) > bound) & (reach >= 0.0))
    if unsure.any():
        d2, t = d2.copy(), t.copy()
        for i in zip(*np.nonzero(unsure)):
            args = (float(ax[i]), float(ay[i]), float(bx[i]), float(by[i]), float(cx[i]), float(cy[i]))
            sign[i] = exact_segment_disk_sign(*args, float(ro[i]), float(R[i]))
            exact_d2, exact_t = exact_distance_sq(*args)
            d2[i] = _to_float(exact_d2)
            t[i] = float(exact_t)
    return sign, d2, t


def _to_float(value: Fraction) -> float:
    """``float(value)``, or inf where it overflows."""
    try:
        return float(value)
    except OverflowError:
        return math.inf
