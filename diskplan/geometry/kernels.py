"""Pure, vectorised plane geometry for disk robots among disk obstacles.

Every function here is exact in the analytic sense: distances come from closed-form
projections and first contacts from the roots of a quadratic, never from sampling a
segment. Points are arrays whose last axis has length 2 (``(2,)`` or ``(n, 2)``);
all functions broadcast over the leading axes, so one call handles many obstacles or
many segments. Units are whatever length unit the caller uses; parameters ``t`` are
dimensionless, 0 at a segment's origin and 1 at its destination.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["euclidean_distance", "get_euclidean_distance", "nearest_point_on_segment", "point_segment_distance_sq", "segment_offset_distance_sq", "segment_offset_projection", "point_segment_distance", "segments_intersect", "segment_segment_distance", "first_contact", "entering_parameter", "timed_min_distance"]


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
    f = a - np.asarray(p, dtype=float)
    t = segment_offset_projection(f[..., 0], f[..., 1], d[..., 0], d[..., 1])[0]
    return a + t[..., None] * d, t


def point_segment_distance_sq(p: ArrayLike, a: ArrayLike, b: ArrayLike) -> np.ndarray:
    """Squared distance from points ``p`` to closed segments ``a``-``b`` (broadcast, shape (...))."""
    a = np.asarray(a, dtype=float)
    d = np.asarray(b, dtype=float) - a
    f = a - np.asarray(p, dtype=float)
    return segment_offset_distance_sq(f[..., 0], f[..., 1], d[..., 0], d[..., 1])


def segment_offset_projection(fx: np.ndarray, fy: np.ndarray, dx: np.ndarray, dy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The nearest point of the segment a -> a + d to a point c, from the offset f = a - c:
    its parameter t in [0, 1] and the squared distance |f + t d|^2.

    The package's one segment-to-point kernel: every segment-to-disk test calls it (or
    :func:`segment_offset_distance_sq`). Component-wise and broadcast (x and y parts as
    separate arrays), so that hot loops can pass (K, 1) segments against (1, n) points,
    or flat pairs, without stacking. A zero-length segment gives t = 0 (its only point).
    """
    len_sq = dx * dx + dy * dy
    # Zero length: the numerator is 0 too, and dividing by 1 keeps t = 0 defined.
    t = -(fx * dx + fy * dy) / np.where(len_sq > 0.0, len_sq, 1.0)
    t = np.minimum(np.maximum(t, 0.0), 1.0)
    ex = fx + t * dx
    ey = fy + t * dy
    return t, ex * ex + ey * ey


def segment_offset_distance_sq(fx: np.ndarray, fy: np.ndarray, dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
    """Squared distance from a point c to the segment a -> a + d, from the offset f = a - c
    (:func:`segment_offset_projection`'s second part)."""
    return segment_offset_projection(fx, fy, dx, dy)[1]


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
