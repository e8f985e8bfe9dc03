"""Exact shortcutting of a free path: sub-paths replaced by straight segments checked exactly.

:func:`shortcut_path` takes any path whose segments are free under a
:class:`planning.CollisionChecker` and returns one that is never longer and as free:
a greedy pass over the vertices, random shortcuts between points inside segments, the
greedy pass again and dropping collinear vertices, every new segment decided by
:func:`planning.segments_free`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from diskplan.collision.checker import CollisionChecker, segments_free
from diskplan.planning.result import path_length

__all__ = ["SHORTCUT_CANDIDATES", "SHORTCUT_ROUNDS", "shortcut_path"]


#: shortcut_path: candidate pairs drawn per round, and rounds at most
SHORTCUT_CANDIDATES = 96
SHORTCUT_ROUNDS = 24


def shortcut_path(
    path: Sequence[Sequence[float]],
    collision_checker: CollisionChecker,
    *,
    rng: np.random.Generator | None = None,
    rounds: int = SHORTCUT_ROUNDS,
    candidates: int = SHORTCUT_CANDIDATES,
) -> list[tuple[float, float]]:
    """A shorter path: sub-paths replaced by straight segments that are exactly free.

    1. Greedy pass: from each kept vertex, jump to the farthest later vertex that a free
       segment reaches (all candidates of a vertex checked in one batched call).
    2. Random shortcuts between points *inside* segments: each round draws
       ``candidates`` pairs of positions along the path (by arc length, from ``rng``;
       half of them near each other, which cuts corners), checks all their segments at
       once, and applies the non-overlapping free ones that shorten the path most. Rounds
       stop after ``rounds`` or when one gains (almost) nothing.
    3. The greedy pass again, then collinear vertices are dropped (where the merged
       segment is free, checked again).

    Every segment of the result is an exactly checked straight segment or a piece of
    one of the input's; the pieces are checked once more at the end, and if anything
    fails (it cannot in exact arithmetic) or the result is not shorter, the input is
    returned. So the result is never longer than ``path``, starts and ends at exactly
    its first and last points, and is free wherever ``path`` was.

    Args:
        path: ``(x, y)`` positions, every segment free.
        collision_checker: the checker that certified ``path``.
        rng: the generator for step 2 (None: step 2 is skipped; the rest is
            deterministic anyway).
        rounds, candidates: the size of step 2.

    Returns:
        The new path as a list of ``(x, y)`` tuples of floats (a copy of ``path`` when
        it has fewer than 3 points or nothing could be gained).
    """
    original = [(float(q[0]), float(q[1])) for q in path]
    if len(original) < 3:
        return original
    points = np.array(original)
    checked = _greedy_shortcut(points, collision_checker)
    if rng is not None and len(checked) >= 3:
        checked = _random_shortcuts(checked, collision_checker, rng, rounds, candidates)
        checked = _greedy_shortcut(checked, collision_checker)
    checked = _drop_collinear(checked, collision_checker)
    result = [(float(x), float(y)) for x, y in checked.tolist()]
    result[0], result[-1] = original[0], original[-1]
    # Pieces of input segments start at rounded points: check every segment once more.
    ends = np.array(result)
    if not np.all(segments_free(collision_checker, ends[:-1], ends[1:])) or path_length(result) > path_length(original):
        return original
    return result


def _greedy_shortcut(points: np.ndarray, collision_checker: CollisionChecker) -> np.ndarray:
    """From vertex 0, repeatedly jump to the farthest later vertex joined by a free segment."""
    kept = [0]
    i = 0
    last = len(points) - 1
    while i < last:
        later = np.arange(i + 2, last + 1)
        j = i + 1
        if later.size:
            free = segments_free(collision_checker, np.repeat(points[i][None, :], later.size, axis=0), points[later])
            reach = later[free]
            if reach.size:
                j = int(reach[-1])
        kept.append(j)
        i = j
    return points[kept]


def _random_shortcuts(points: np.ndarray, collision_checker: CollisionChecker, rng: np.random.Generator, rounds: int, candidates: int) -> np.ndarray:
    """Step 2 of :func:`shortcut_path`."""
    for _ in range(int(rounds)):
        if len(points) < 3:
            break
        steps = np.hypot(*np.diff(points, axis=0).T)
        cumulative = np.concatenate(([0.0], np.cumsum(steps)))
        total = cumulative[-1]
        if total <= 0.0:
            break
        # Half global pairs, half local ones (within a few segments' length: corners).
        s1 = rng.random(candidates) * total
        spread = np.where(np.arange(candidates) % 2 == 0, total, np.minimum(total, 3.0 * float(np.median(steps))))
        s2 = np.clip(s1 + (rng.random(candidates) - 0.5) * spread, 0.0, total)
        lo, hi = np.minimum(s1, s2), np.maximum(s1, s2)
        seg_lo = np.clip(np.searchsorted(cumulative, lo, side="right") - 1, 0, len(steps) - 1)
        seg_hi = np.clip(np.searchsorted(cumulative, hi, side="right") - 1, 0, len(steps) - 1)
        useful = seg_hi > seg_lo  # within one segment nothing can be gained
        if not useful.any():
            continue
        lo, hi, seg_lo, seg_hi = lo[useful], hi[useful], seg_lo[useful], seg_hi[useful]
        frac_lo = np.where(steps[seg_lo] > 0, (lo - cumulative[seg_lo]) / np.maximum(steps[seg_lo], 1e-300), 0.0)
        frac_hi = np.where(steps[seg_hi] > 0, (hi - cumulative[seg_hi]) / np.maximum(steps[seg_hi], 1e-300), 0.0)
        a = points[seg_lo] + frac_lo[:, None] * (points[seg_lo + 1] - points[seg_lo])
        b = points[seg_hi] + frac_hi[:, None] * (points[seg_hi + 1] - points[seg_hi])
        gain = (hi - lo) - np.hypot(*(b - a).T)
        worth = np.flatnonzero(gain > 1e-12 * total)
        if worth.size == 0:
            continue
        free = segments_free(collision_checker, a[worth], b[worth])
        good = worth[free]
        if good.size == 0:
            continue
        # Apply the best non-overlapping shortcuts (each replaces segments seg_lo..seg_hi).
        order = good[np.argsort(-gain[good], kind="stable")]
        taken: list[int] = []
        busy_lo: list[int] = []
        busy_hi: list[int] = []
        for c in order.tolist():
            if all(seg_hi[c] < l or seg_lo[c] > h for l, h in zip(busy_lo, busy_hi)):
                taken.append(c)
                busy_lo.append(int(seg_lo[c]))
                busy_hi.append(int(seg_hi[c]))
        taken.sort(key=lambda c: seg_lo[c])
        pieces = []
        cursor = 0  # next original vertex to copy
        for c in taken:
            pieces.append(points[cursor : seg_lo[c] + 1])
            pieces.append(a[c][None, :])
            pieces.append(b[c][None, :])
            cursor = int(seg_hi[c]) + 1
        pieces.append(points[cursor:])
        new_points = np.concatenate(pieces)
        # Points equal to their neighbours (a shortcut starting at a vertex) are dropped.
        keep = np.ones(len(new_points), dtype=bool)
        keep[1:] = np.any(new_points[1:] != new_points[:-1], axis=1)
        new_points = new_points[keep]
        gained = float(gain[taken].sum())
        points = new_points
        if gained <= 1e-9 * total:
            break
    return points


def _drop_collinear(points: np.ndarray, collision_checker: CollisionChecker) -> np.ndarray:
    """Drop vertices that lie (to rounding) on the segment between their neighbours, when
    that segment is free."""
    if len(points) < 3:
        return points
    kept = [points[0]]
    for i in range(1, len(points) - 1):
        a, b, c = kept[-1], points[i], points[i + 1]
        ab, bc = b - a, c - b
        cross = abs(ab[0] * bc[1] - ab[1] * bc[0])
        scale = math.hypot(*ab) * math.hypot(*bc)
        if scale == 0.0 or (cross <= 1e-12 * scale and ab @ bc > 0.0 and bool(segments_free(collision_checker, a[None, :], c[None, :])[0])):
            continue
        kept.append(b)
    kept.append(points[-1])
    return np.array(kept)
