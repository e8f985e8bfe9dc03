"""Exact predicates: a float is a rational number, and these decide for those rationals.

Each runs a float filter with a bound on its rounding error first; only the few cases
inside the bound (tangencies, overflow) are decided again in ``Fraction`` arithmetic.
Also the swept angles and winding numbers that the proof that no path exists uses.
"""

from __future__ import annotations

import math
from fractions import Fraction
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["within_reach", "exact_sum_sign", "side_sign", "swept_angle", "swept_angles", "polygon_winding"]


# --------------------------------------------------------------------- exact predicates
# A float is a rational number. The predicates below decide for those rationals, exactly:
# floats first, with a bound on their rounding error; only the few cases inside the bound
# (tangencies, overflow) are decided again in Fraction arithmetic.

#: relative bound on the rounding error of the float filters below (about 90 ulps; their
#: longest chain of roundings is under 10)
_FILTER_RELATIVE = 1e-14
#: absolute part of the bound: below it, squares may have lost digits to underflow
_FILTER_ABSOLUTE = 1e-300


def within_reach(p: ArrayLike, q: ArrayLike, reach_terms: ArrayLike) -> np.ndarray:
    """Whether |p - q| <= reach, decided exactly, where reach is the exact sum of terms.

    Used for "these C-space disks touch": ``reach_terms`` = (r_i, r_j, r, r) decides
    |c_i - c_j| <= r_i + r_j + 2r with no rounding, so tangency (equality) counts as
    touching however the floats fall.

    Args:
        p, q: points, shape (m, 2) (or (2,)).
        reach_terms: shape (m, k) (or (k,)): the terms whose exact sum is the reach;
            a negative reach is never reached.

    Returns:
        bool array of shape (m,) (a 0-d array for single points).
    """
    p = np.asarray(p, dtype=float)
    q = np.asarray(q, dtype=float)
    terms = np.asarray(reach_terms, dtype=float)
    with np.errstate(over="ignore", invalid="ignore", under="ignore"):
        dx = p[..., 0] - q[..., 0]
        dy = p[..., 1] - q[..., 1]
        reach = terms.sum(axis=-1)
        d2 = dx * dx + dy * dy
        s2 = reach * reach
        gap = d2 - s2
        bound = _FILTER_RELATIVE * (d2 + s2) + _FILTER_ABSOLUTE
        result = (gap < 0.0) & (reach > 0.0)
        # nan (overflow) fails the comparison and lands here, as do near-ties and reach ~ 0.
        unsure = ~((np.abs(gap) > bound) & (np.abs(reach) > _FILTER_RELATIVE * np.abs(terms).sum(axis=-1)))
    if unsure.any():
        flat_p, flat_q = p.reshape(-1, 2), q.reshape(-1, 2)
        flat_terms = np.broadcast_to(terms, unsure.shape + terms.shape[-1:]).reshape(-1, terms.shape[-1])
        flat = result.reshape(-1).copy()
        for i in np.flatnonzero(unsure.reshape(-1)):
            j = i if len(flat_p) > 1 else 0
            k = i if len(flat_q) > 1 else 0
            exact_reach = sum(map(Fraction, flat_terms[i].tolist()), Fraction(0))
            ex = Fraction(float(flat_p[j, 0])) - Fraction(float(flat_q[k, 0]))
            ey = Fraction(float(flat_p[j, 1])) - Fraction(float(flat_q[k, 1]))
            flat[i] = exact_reach >= 0 and ex * ex + ey * ey <= exact_reach * exact_reach
        result = flat.reshape(result.shape)
    return result


def exact_sum_sign(terms: ArrayLike) -> np.ndarray:
    """The sign (-1, 0 or +1) of the exact sum of each row of float ``terms``.

    Used for "this C-space disk reaches the wall": x_o - r_o - 2r <= 0 is
    ``exact_sum_sign([x_o, -r_o, -r, -r]) <= 0``, with equality decided exactly.

    Args:
        terms: shape (m, k) (or (k,)), finite floats.

    Returns:
        int array of shape (m,) (0-d for one row).
    """
    terms = np.asarray(terms, dtype=float)
    with np.errstate(over="ignore", invalid="ignore"):
        total = terms.sum(axis=-1)
        bound = _FILTER_RELATIVE * np.abs(terms).sum(axis=-1) + _FILTER_ABSOLUTE
        sign = np.sign(total).astype(np.int64)
        unsure = ~(np.abs(total) > bound)
    if unsure.any():
        rows = terms.reshape(-1, terms.shape[-1])
        flat = sign.reshape(-1).copy()
        for i in np.flatnonzero(unsure.reshape(-1)):
            exact = sum(map(Fraction, rows[i].tolist()), Fraction(0))
            flat[i] = (exact > 0) - (exact < 0)
        sign = flat.reshape(sign.shape)
    return sign


# ------------------------------------------------------------------------ swept angles
# Winding numbers from swept angles: the angles are floats, but only their rounding to
# whole turns is used, and the one place where rounding could flip that (a point nearly
# on a segment, seen at about +-pi) is decided by an exact side test.

#: relative rounding bound of the float side test (a cross product of two differences)
_SIDE_FILTER = 1e-14


def side_sign(ax: float, ay: float, bx: float, by: float, px: float, py: float) -> int:
    """Sign of (a - p) x (b - p), exactly (Fraction arithmetic)."""
    ux, uy = Fraction(ax) - Fraction(px), Fraction(ay) - Fraction(py)
    vx, vy = Fraction(bx) - Fraction(px), Fraction(by) - Fraction(py)
    cross = ux * vy - uy * vx
    return (cross > 0) - (cross < 0)


def _power_of_two_scaled(x: float, y: float) -> tuple[float, float]:
    """(x, y) times the power of two that brings its larger component into [0.5, 1)."""
    largest = max(abs(x), abs(y))
    if largest == 0.0:
        return x, y
    exponent = math.frexp(largest)[1]
    return math.ldexp(x, -exponent), math.ldexp(y, -exponent)


def _carefulswept_angle(ax: float, ay: float, bx: float, by: float, px: float, py: float) -> float:
    """:func:`swept_angle` where the float side test is unsure: the two vectors rescaled
    (exactly) so that products neither overflow nor underflow, and for a point nearly on
    the segment, the side decided in Fraction arithmetic."""
    ux, uy = _power_of_two_scaled(ax - px, ay - py)
    vx, vy = _power_of_two_scaled(bx - px, by - py)
    cross = ux * vy - uy * vx
    dot = ux * vx + uy * vy
    angle = math.atan2(cross, dot)
    if abs(cross) > _SIDE_FILTER * (abs(ux * vy) + abs(uy * vx)) + 1e-300 or dot >= 0.0:
        return angle  # the side is sure, or the angle is about 0 whichever it is
    # About +-pi: the side decides which. Exactly on the segment (side 0) means p is not
    # free; any answer will do, pi is taken.
    side = side_sign(ax, ay, bx, by, px, py)
    return -abs(angle) if side < 0 else abs(angle)


def swept_angle(ax: float, ay: float, bx: float, by: float, px: float, py: float) -> float:
    """The angle in [-pi, pi] swept by the segment a -> b as seen from p (not on it)."""
    ux, uy, vx, vy = ax - px, ay - py, bx - px, by - py
    cross = ux * vy - uy * vx
    if abs(cross) > _SIDE_FILTER * (abs(ux * vy) + abs(uy * vx)) + 1e-300:
        return math.atan2(cross, ux * vx + uy * vy)
    return _carefulswept_angle(ax, ay, bx, by, px, py)


def swept_angles(ax: np.ndarray, ay: np.ndarray, bx: np.ndarray, by: np.ndarray, px: float, py: float) -> np.ndarray:
    """:func:`swept_angle` for arrays of segments (shape (P,)) and one point."""
    ux, uy, vx, vy = ax - px, ay - py, bx - px, by - py
    with np.errstate(over="ignore", invalid="ignore", under="ignore"):
        a, b = ux * vy, uy * vx
        cross = a - b
        angle = np.arctan2(cross, ux * vx + uy * vy)
        sure = np.abs(cross) > _SIDE_FILTER * (np.abs(a) + np.abs(b)) + 1e-300
    unsure = (~sure).nonzero()[0]
    for k in unsure.tolist():
        angle[k] = _carefulswept_angle(float(ax[k]), float(ay[k]), float(bx[k]), float(by[k]), px, py)
    return angle


def polygon_winding(vertices: Sequence[tuple[float, float]], px: float, py: float) -> int:
    """Winding number of the closed polygon about p (not on it)."""
    total = 0.0
    previous = vertices[-1]
    for vertex in vertices:
        total += swept_angle(previous[0], previous[1], vertex[0], vertex[1], px, py)
        previous = vertex
    return round(total / (2.0 * math.pi))
