"""Pure, vectorised plane geometry for disk robots among disk obstacles.

Every function here is exact in the analytic sense: distances come from closed-form
projections and first contacts from the roots of a quadratic, never from sampling a
segment. Points are arrays whose last axis has length 2 (``(2,)`` or ``(n, 2)``);
all functions broadcast over the leading axes, so one call handles many obstacles or
many segments. Units are whatever length unit the caller uses; parameters ``t`` are
dimensionless, 0 at a segment's origin and 1 at its destination.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike

from index_arrays import sorted_unique

__all__ = [
    "euclidean_distance",
    "get_euclidean_distance",
    "nearest_point_on_segment",
    "point_segment_distance",
    "point_segment_distance_sq",
    "segments_intersect",
    "segment_segment_distance",
    "first_contact",
    "entering_parameter",
    "segment_offset_distance_sq",
    "timed_min_distance",
    "grid_cells_on_segment",
    "grid_cells_on_segments",
    "grid_index",
    "within_reach",
    "exact_sum_sign",
    "side_sign",
    "swept_angle",
    "swept_angles",
    "polygon_winding",
]


def _dot(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Dot product over the last axis (length 2), broadcast over the rest."""
    return u[..., 0] * v[..., 0] + u[..., 1] * v[..., 1]


def euclidean_distance(p: ArrayLike, q: ArrayLike) -> np.ndarray | float:
    """Euclidean distance |p - q| between points of shape (..., 2) (broadcast)."""
    diff = np.asarray(p, dtype=float) - np.asarray(q, dtype=float)
    d = np.hypot(diff[..., 0], diff[..., 1])
    return float(d) if d.ndim == 0 else d


def get_euclidean_distance(s1: ArrayLike, s2: ArrayLike) -> float:
    """Course name for :func:`euclidean_distance` on two single points."""
    return float(euclidean_distance(s1, s2))


def nearest_point_on_segment(p: ArrayLike, a: ArrayLike, b: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Nearest point to ``p`` on the closed segment ``a``-``b``, and its parameter.

    Args:
        p, a, b: points of shape (..., 2), broadcast against each other.

    Returns:
        ``(point, t)``: the nearest points, shape (..., 2), and ``t`` in [0, 1], shape
        (...), with ``point = a + t (b - a)``. A degenerate segment (a == b) gives t = 0.
    """
    a = np.asarray(a, dtype=float)
    d = np.asarray(b, dtype=float) - a
    t = _segment_parameter(np.asarray(p, dtype=float) - a, d)
    return a + t[..., None] * d, t


def _segment_parameter(w: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Clamped parameter of the projection of offset ``w`` (from a) onto direction ``d``."""
    len_sq = _dot(d, d)
    # A zero-length segment: t = 0 (its only point); dividing by 1 keeps this defined.
    t = _dot(w, d) / np.where(len_sq > 0.0, len_sq, 1.0)
    return np.minimum(np.maximum(t, 0.0), 1.0)


def point_segment_distance_sq(p: ArrayLike, a: ArrayLike, b: ArrayLike) -> np.ndarray:
    """Squared distance from points ``p`` to closed segments ``a``-``b`` (broadcast, shape (...))."""
    a = np.asarray(a, dtype=float)
    d = np.asarray(b, dtype=float) - a
    f = a - np.asarray(p, dtype=float)
    return segment_offset_distance_sq(f[..., 0], f[..., 1], d[..., 0], d[..., 1])


def segment_offset_distance_sq(fx: np.ndarray, fy: np.ndarray, dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
    """Squared distance from a point c to the segment a -> a + d, from the offset f = a - c.

    Component-wise and broadcast (x and y parts as separate arrays), so that hot loops can
    pass (K, 1) segments against (1, n) points, or flat pairs, without stacking.
    """
    len_sq = dx * dx + dy * dy
    # A zero-length segment: t = 0 (its only point); dividing by 1 keeps this defined.
    t = -(fx * dx + fy * dy) / np.where(len_sq > 0.0, len_sq, 1.0)
    t = np.minimum(np.maximum(t, 0.0), 1.0)
    ex = fx + t * dx
    ey = fy + t * dy
    return ex * ex + ey * ey


def point_segment_distance(p: ArrayLike, a: ArrayLike, b: ArrayLike) -> np.ndarray:
    """D_pls: distance from points ``p`` to the closed segments ``a``-``b`` (broadcast)."""
    return np.sqrt(point_segment_distance_sq(p, a, b))


def _orientation(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Sign of the cross product (b - a) x (c - a): +1 left turn, -1 right, 0 collinear."""
    cross = (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (c[..., 0] - a[..., 0])
    return np.sign(cross)


def segments_intersect(a1: ArrayLike, b1: ArrayLike, a2: ArrayLike, b2: ArrayLike) -> np.ndarray:
    """Whether closed segments a1-b1 and a2-b2 cross properly (broadcast, bool array).

    Touching or collinear overlaps are not reported here; :func:`segment_segment_distance`
    finds those as a zero endpoint distance.
    """
    a1, b1, a2, b2 = (np.asarray(v, dtype=float) for v in (a1, b1, a2, b2))
    o1 = _orientation(a1, b1, a2)
    o2 = _orientation(a1, b1, b2)
    o3 = _orientation(a2, b2, a1)
    o4 = _orientation(a2, b2, b1)
    return (o1 * o2 < 0) & (o3 * o4 < 0)


def segment_segment_distance(a1: ArrayLike, b1: ArrayLike, a2: ArrayLike, b2: ArrayLike) -> np.ndarray:
    """D_lsls: minimum distance between closed segments a1-b1 and a2-b2 (broadcast).

    Two segments that do not cross are closest at an endpoint of one of them, so the
    distance is the smallest of four point-to-segment distances, or 0 if they cross.
    """
    a1, b1, a2, b2 = (np.asarray(v, dtype=float) for v in (a1, b1, a2, b2))
    d = np.minimum(
        np.minimum(point_segment_distance_sq(a1, a2, b2), point_segment_distance_sq(b1, a2, b2)),
        np.minimum(point_segment_distance_sq(a2, a1, b1), point_segment_distance_sq(b2, a1, b1)),
    )
    return np.where(segments_intersect(a1, b1, a2, b2), 0.0, np.sqrt(d))


def first_contact(a: ArrayLike, b: ArrayLike, centres: ArrayLike, radii: ArrayLike) -> np.ndarray:
    """First parameter at which a point moving from ``a`` to ``b`` enters each closed disk.

    The moving point is ``a + t (b - a)``, t in [0, 1]. It enters disk (c, R) at the
    smallest t with |a + t (b - a) - c| <= R while its distance is not increasing. A
    point that starts inside or on a disk and moves inward enters it at t = 0; one that
    starts there and moves outward never enters it (the squared distance is convex in t,
    so it keeps growing).

    Args:
        a, b: the segment's endpoints, shape (2,) (or broadcastable against ``centres``).
        centres: disk centres, shape (m, 2).
        radii: disk radii, shape (m,).

    Returns:
        Array of shape (m,) with t in [0, 1], or ``inf`` where the disk is not entered
        (also for every disk when a == b: a point that does not move enters nothing).
    """
    a = np.asarray(a, dtype=float)
    d = np.asarray(b, dtype=float) - a
    f = a - np.asarray(centres, dtype=float)
    radii = np.asarray(radii, dtype=float)
    return entering_parameter(f[..., 0], f[..., 1], d[..., 0], d[..., 1], radii * radii)


def entering_parameter(fx: np.ndarray, fy: np.ndarray, dx: np.ndarray, dy: np.ndarray, radius_sq: np.ndarray) -> np.ndarray:
    """The rule of :func:`first_contact`, component-wise and broadcast.

    For a point moving on a + t d (t in [0, 1]) and a disk of squared radius
    ``radius_sq`` centred at c, given the offset f = a - c: the entering parameter, or
    ``inf`` where the disk is not entered.
    """
    half_b = fx * dx + fy * dy  # half the linear coefficient of |f + t d|^2 - R^2
    c = fx * fx + fy * fy - radius_sq
    disc = half_b * half_b - (dx * dx + dy * dy) * c
    approaching = (half_b < 0.0) & (disc >= 0.0)
    # Smaller root as c / (-half_b + sqrt(disc)): no cancellation since half_b < 0; c <= 0
    # (starting inside) gives t <= 0, clamped to 0. Elsewhere the denominator is made 1.
    denominator = np.where(approaching, np.sqrt(np.where(approaching, disc, 0.0)) - half_b, 1.0)
    root = np.maximum(c / denominator, 0.0)
    return np.where(approaching & (root <= 1.0), root, np.inf)


def timed_min_distance(p1a: ArrayLike, p1b: ArrayLike, p2a: ArrayLike, p2b: ArrayLike) -> np.ndarray:
    """Minimum over t in [0, 1] of |p1(t) - p2(t)| for two simultaneous straight moves.

    Both points move at constant speed, p_k(t) = p_ka + t (p_kb - p_ka), starting and
    ending together. Their difference moves on the segment from p1a - p2a to p1b - p2b,
    so the answer is that segment's distance to the origin (broadcast over leading axes).
    """
    rel_a = np.asarray(p1a, dtype=float) - np.asarray(p2a, dtype=float)
    rel_b = np.asarray(p1b, dtype=float) - np.asarray(p2b, dtype=float)
    return point_segment_distance(np.zeros(2), rel_a, rel_b)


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
