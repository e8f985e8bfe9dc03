"""Angle intervals on circles and ray families: membership, unions, staged hiding.

Angles are radians; an interval [lo, hi] is closed and taken mod 2 pi (hi - lo >= 2 pi covers
everything). :class:`AngleUnion` answers "is this ray direction inside some interval" for many
rays at once; :func:`staged_unions` / :func:`staged_hidden` build and query the hidden-interval
unions of the disks nearest a circle (or point) in stages of growing size, for the visibility
pruning of :mod:`tangent_graph`.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["TWO_PI", "HIDE_MARGIN", "FIRST_HIDERS", "HIDER_GROWTH", "mod2pi", "in_intervals", "AngleUnion", "staged_unions", "staged_hidden"]


TWO_PI = 2.0 * math.pi
#: hidden intervals are shrunk by this much (radians) on each side before use (rounding)
HIDE_MARGIN = 1e-9
#: first number of disks taken as hiders when a circle is opened, and the growth factor
FIRST_HIDERS, HIDER_GROWTH = 24, 3


def mod2pi(x):
    """x mod 2 pi, in [0, 2 pi) (elementwise)."""
    return np.mod(x, TWO_PI)


def in_intervals(angles: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """(K,) bool: whether each angle lies in one of the closed intervals [lo, hi] (mod 2 pi)."""
    if lo.size == 0 or angles.size == 0:
        return np.zeros(angles.shape, dtype=bool)
    return (mod2pi(angles[:, None] - lo[None, :]) <= (hi - lo)[None, :]).any(axis=1)


class AngleUnion:
    """Unions of closed angle intervals [lo, hi] (mod 2 pi), one per ray family, for
    membership tests.

    One sorted array for all families: family f's intervals are shifted by 4 pi f, each also
    shifted down by 2 pi (for wrap-around), with the running maximum of their ends. An angle
    a in [0, 2 pi) of family f is inside iff the last start <= a + 4 pi f has a running end
    >= it (the families cannot mix: an interval narrower than 2 pi ends below the next one).
    """

    def __init__(self, families: list[tuple[np.ndarray, np.ndarray]] | None = None, flat: tuple[np.ndarray, np.ndarray, np.ndarray, int] | None = None):
        """``families``: per family (lo, hi) arrays; or ``flat``: (lo, hi, family, count)."""
        if flat is not None:
            lo, hi, fam, self.count = flat
        else:
            self.count = len(families)
            lo = np.concatenate([f[0] for f in families])
            hi = np.concatenate([f[1] for f in families])
            fam = np.repeat(np.arange(self.count), [len(f[0]) for f in families])
        width = hi - lo
        full_rows = width >= TWO_PI
        self.full = np.zeros(self.count, dtype=bool)
        if full_rows.any():
            self.full[np.unique(fam[full_rows])] = True
        ok = (width >= 0.0) & ~full_rows
        l0 = mod2pi(lo[ok]) + 2.0 * TWO_PI * fam[ok]
        w = width[ok]
        starts = np.concatenate((l0, l0 - TWO_PI))
        ends = np.concatenate((l0 + w, l0 + w - TWO_PI))
        order = np.argsort(starts)
        self.starts = starts[order]
        self.run = np.maximum.accumulate(ends[order]) if len(order) else ends
        # Gaps of the union; family f is covered iff none meets [4 pi f, 4 pi f + 2 pi].
        gap_lo = np.concatenate(([-np.inf], self.run))
        gap_hi = np.concatenate((self.starts, [np.inf]))
        real = gap_hi > gap_lo
        gap_lo, gap_hi = gap_lo[real], gap_hi[real]
        base = 2.0 * TWO_PI * np.arange(self.count)
        open_gap = ((gap_lo[None, :] < (base + TWO_PI)[:, None]) & (gap_hi[None, :] > base[:, None])).any(axis=1)
        #: per family: whether its union covers every angle
        self.covered = self.full | ~open_gap
        self.covers = bool(self.covered.all())

    def contains(self, angles: np.ndarray, family: np.ndarray) -> np.ndarray:
        """(K,) bool for angles (K,) of the given families (K,) ints."""
        if self.starts.size == 0:
            return self.full[family]
        a = mod2pi(angles) + 2.0 * TWO_PI * family
        k = np.searchsorted(self.starts, a, side="right") - 1
        return ((k >= 0) & (self.run[np.maximum(k, 0)] >= a)) | self.full[family]


def staged_unions(order: np.ndarray, F: np.ndarray, count_all: int, intervals) -> tuple[list[float], list[AngleUnion]]:
    """Hidden sets of the disks nearest by far reach F, in stages of growing size.

    Stage s takes the first FIRST_HIDERS * HIDER_GROWTH^s disks of ``order`` (F ascending);
    D_s is the largest F among them; ``intervals(hiders, D)`` gives, per ray family, the
    (lo, hi) arrays those disks (and the walls, at distance D) hide. Stops at the first
    stage whose union covers every family, or when all ``count_all`` disks are in. Returns
    (D per stage, union per stage): a target wholly beyond D_s (N > D_s) in a direction of
    stage s's union is blocked, and when the last union covers, everything beyond its D is.
    """
    Ds: list[float] = []
    unions: list[AngleUnion] = []
    count = min(FIRST_HIDERS, count_all)
    while count_all > 0:
        hiders = order[:count]
        D = float(F[hiders[-1]])
        union = AngleUnion(intervals(hiders, D))
        Ds.append(D)
        unions.append(union)
        if union.covers or count >= count_all:
            break
        count = min(count_all, count * HIDER_GROWTH)
    return Ds, unions


def staged_hidden(angles: np.ndarray, near: np.ndarray, family: np.ndarray, Ds: list[float], unions: list[AngleUnion]) -> np.ndarray:
    """(K,) bool: candidate rays hidden by the last stage wholly nearer than their target."""
    hidden = np.zeros(len(angles), dtype=bool)
    if not Ds:
        return hidden
    stage = np.searchsorted(np.array(Ds), near, side="left") - 1
    for s in range(len(Ds)):
        rows = np.flatnonzero(stage == s)
        if rows.size:
            hidden[rows] = unions[s].contains(angles[rows], family[rows])
    return hidden
