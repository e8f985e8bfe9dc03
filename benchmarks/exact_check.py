"""The benchmark's own exact path checker, the same for this package's paths and OMPL's.

It uses none of the package's geometry code (``geometry.py``, ``obstacle.py``), so a bug
there cannot hide a bad path. A path of centre positions is valid iff

- it is not empty and starts and ends at the given start and goal positions (exactly,
  or within ``endpoint_tolerance`` for planners such as OMPL that copy states through
  their own representation);
- every vertex lies in the closed box [r, Xmax - r] x [r, Ymax - r] (the robot may
  touch a wall);
- every straight segment keeps a distance strictly greater than r + r_o from every
  obstacle centre (the robot may not touch an obstacle); a one-point path must keep
  that distance at its point.

"Exact" means exact over the real numbers that the floats stand for: a float pass
(vectorised with numpy over segments x obstacles) decides every pair that is clearly
free or clearly in collision, and every pair within a generous rounding band of the
threshold (relative 1e-9, millions of ulps) is decided again in exact rational
arithmetic with :class:`fractions.Fraction`. The same holds for the box test.

Run ``python benchmarks/exact_check.py`` for a self-check on hand-made cases.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any
from collections.abc import Sequence

import numpy as np

__all__ = ["path_violations", "is_valid_path", "segment_collisions", "obstacle_array"]

#: relative width of the band around a threshold inside which floats are not trusted
_BAND = 1e-9
#: segments x obstacles handled per numpy pass (bounds the temporary arrays' memory)
_CHUNK = 1 << 20


def obstacle_array(obstacles: Any) -> np.ndarray:
    """Obstacles as an (n, 3) float array of (x, y, r_o) from rows or objects with .x .y .r."""
    rows = [(o.x, o.y, o.r) if hasattr(o, "x") else tuple(o) for o in obstacles]
    array = np.asarray(rows, dtype=float).reshape(-1, 3)
    return array


def _exact_segment_clear(a: Sequence[float], b: Sequence[float], p: Sequence[float], threshold: Fraction) -> bool:
    """Whether the segment a-b keeps squared distance > threshold**2 from p, in rationals."""
    ax, ay, bx, by, px, py = (Fraction(float(v)) for v in (*a, *b, *p))
    dx, dy = bx - ax, by - ay
    length_sq = dx * dx + dy * dy
    if length_sq == 0:
        qx, qy = ax, ay
    else:
        t = ((px - ax) * dx + (py - ay) * dy) / length_sq
        t = min(max(t, Fraction(0)), Fraction(1))
        qx, qy = ax + t * dx, ay + t * dy
    return (px - qx) ** 2 + (py - qy) ** 2 > threshold * threshold


def _segment_obstacle_hits(points: np.ndarray, obstacles: np.ndarray, robot_radius: float) -> list[tuple[int, int, float]]:
    """(segment index, obstacle index, distance) for every segment touching a grown obstacle.

    ``points`` is (m, 2) with m >= 2 (segments points[i] -> points[i + 1]); ``obstacles``
    is (n, 3). Borderline pairs are decided exactly.
    """
    a_all, b_all = points[:-1], points[1:]
    centres, radii = obstacles[:, :2], obstacles[:, 2]
    threshold = robot_radius + radii  # floats, only for the float pass
    hits: list[tuple[int, int, float]] = []
    per_chunk = max(1, _CHUNK // max(1, len(obstacles)))
    for start in range(0, len(a_all), per_chunk):
        a = a_all[start:start + per_chunk, None, :]  # (s, 1, 2)
        d = b_all[start:start + per_chunk, None, :] - a
        f = centres[None, :, :] - a  # (s, n, 2)
        length_sq = np.sum(d * d, axis=-1)  # (s, 1)
        with np.errstate(invalid="ignore", divide="ignore"):
            t = np.where(length_sq > 0, np.sum(f * d, axis=-1) / np.where(length_sq > 0, length_sq, 1.0), 0.0)
        t = np.clip(t, 0.0, 1.0)
        gap = f - t[..., None] * d
        dist_sq = np.sum(gap * gap, axis=-1)  # (s, n)
        thr_sq = threshold[None, :] ** 2
        # magnitude of the numbers involved, for the rounding band (a length squared)
        scale = (np.abs(a).max(axis=-1) + np.abs(centres).max(axis=-1)[None, :] + np.sqrt(length_sq) + threshold[None, :]) ** 2
        band = _BAND * scale
        clear_hit = dist_sq < thr_sq - band
        borderline = np.abs(dist_sq - thr_sq) <= band
        for i, k in zip(*np.nonzero(clear_hit)):
            hits.append((start + int(i), int(k), float(np.sqrt(dist_sq[i, k]))))
        for i, k in zip(*np.nonzero(borderline)):
            seg = start + int(i)
            exact_threshold = Fraction(float(robot_radius)) + Fraction(float(radii[k]))
            if not _exact_segment_clear(a_all[seg], b_all[seg], centres[k], exact_threshold):
                hits.append((seg, int(k), float(np.sqrt(dist_sq[i, k]))))
    hits.sort()
    return hits


def segment_collisions(path: Sequence[Sequence[float]], robot_radius: float, obstacles: Any) -> list[tuple[int, int, float]]:
    """Every (segment index, obstacle index, float distance) with distance <= r + r_o, exactly.

    ``path`` has at least two points; segment i runs from path[i] to path[i + 1]. Sorted.
    """
    points = np.asarray([(float(p[0]), float(p[1])) for p in path], dtype=float).reshape(-1, 2)
    obs = obstacle_array(obstacles)
    if len(points) < 2 or len(obs) == 0:
        return []
    return _segment_obstacle_hits(points, obs, float(robot_radius))


def _outside_box(points: np.ndarray, robot_radius: float, xmax: float, ymax: float) -> list[int]:
    """Indices of vertices outside the closed box [r, Xmax - r] x [r, Ymax - r], exactly."""
    r = Fraction(float(robot_radius))
    limits = ((r, Fraction(float(xmax)) - r), (r, Fraction(float(ymax)) - r))
    bad = []
    for axis, (low, high) in enumerate(limits):
        values = points[:, axis]
        lowf, highf = float(low), float(high)
        band = _BAND * (abs(lowf) + abs(highf) + 1.0)
        suspicious = np.nonzero((values < lowf + band) | (values > highf - band) | ~np.isfinite(values))[0]
        for i in suspicious:
            value = float(values[i])
            if not np.isfinite(value) or not (low <= Fraction(value) <= high):
                bad.append(int(i))
    return sorted(set(bad))


def path_violations(
    path: Sequence[Sequence[float]],
    robot_radius: float,
    xmax: float,
    ymax: float,
    obstacles: Any,
    q_start: Sequence[float] | None = None,
    q_goal: Sequence[float] | None = None,
    endpoint_tolerance: float = 0.0,
    max_reports: int = 20,
) -> list[str]:
    """Every way in which ``path`` is not a valid plan, as sentences; empty when valid.

    Args:
        path: sequence of (x, y) centre positions (extra entries are ignored).
        robot_radius: r (length units of the world).
        xmax, ymax: the workspace [0, xmax] x [0, ymax].
        obstacles: (n, 3) array-like of (x, y, r_o), or objects with .x .y .r.
        q_start, q_goal: the positions the path must start and end at (None: not checked).
        endpoint_tolerance: largest allowed |p[0] - q_start| and |p[-1] - q_goal| per
            coordinate; 0.0 demands equality.
        max_reports: at most this many collision sentences (a count of the rest follows).

    Returns:
        A list of strings, one per violation (``["empty path"]`` for an empty path).
    """
    if path is None or len(path) == 0:
        return ["empty path"]
    points = np.asarray([(float(p[0]), float(p[1])) for p in path], dtype=float).reshape(-1, 2)
    obs = obstacle_array(obstacles)
    problems: list[str] = []
    for name, q, index in (("starts", q_start, 0), ("ends", q_goal, -1)):
        if q is None:
            continue
        off = max(abs(points[index, 0] - float(q[0])), abs(points[index, 1] - float(q[1])))
        if not off <= endpoint_tolerance:
            problems.append(f"path {name} at {tuple(points[index].tolist())}, not at {(float(q[0]), float(q[1]))} (off by {off:g})")
    for i in _outside_box(points, robot_radius, xmax, ymax):
        problems.append(f"vertex {i} {tuple(points[i].tolist())} outside the box [r, Xmax - r] x [r, Ymax - r]")
    if len(obs):
        # a one-point path is the degenerate segment from the point to itself
        segments = points if len(points) >= 2 else np.vstack([points, points])
        hits = _segment_obstacle_hits(segments, obs, float(robot_radius))
        for seg, k, dist in hits[:max_reports]:
            problems.append(
                f"segment {seg} comes {dist:.17g} from obstacle {k} {tuple(obs[k].tolist())}, "
                f"not more than r + r_o = {float(robot_radius) + obs[k, 2]:.17g}"
            )
        if len(hits) > max_reports:
            problems.append(f"... and {len(hits) - max_reports} more segment-obstacle collisions")
    return problems


def is_valid_path(path: Sequence[Sequence[float]], robot_radius: float, xmax: float, ymax: float, obstacles: Any,
                  q_start: Sequence[float] | None = None, q_goal: Sequence[float] | None = None,
                  endpoint_tolerance: float = 0.0) -> bool:
    """True iff :func:`path_violations` finds nothing."""
    return not path_violations(path, robot_radius, xmax, ymax, obstacles, q_start, q_goal, endpoint_tolerance)


def _self_check() -> None:
    """Hand-made cases whose answers are known; raises AssertionError on a wrong answer."""
    obstacles = [(5.0, 5.0, 1.0)]
    r = 0.5
    # passes 1.5 + 1e-12 above the centre: free, but only rational arithmetic can tell
    y_free = 5.0 + 1.5 + 2.0 ** -40
    assert is_valid_path([(1.0, y_free), (9.0, y_free)], r, 10, 10, obstacles)
    # touching exactly (distance == r + r_o) is a collision
    assert not is_valid_path([(1.0, 6.5), (9.0, 6.5)], r, 10, 10, obstacles)
    # a segment whose ends are free but whose middle crosses the obstacle
    assert not is_valid_path([(1.0, 5.0), (9.0, 5.0)], r, 10, 10, obstacles)
    # the closest point is an end point (t clipped at 1)
    assert is_valid_path([(1.0, 1.0), (3.4, 5.0)], r, 10, 10, obstacles)
    assert not is_valid_path([(1.0, 1.0), (3.6, 5.0)], r, 10, 10, obstacles)
    # the box is closed: a centre at x = r is legal, a hair less is not
    assert is_valid_path([(0.5, 1.0), (0.5, 2.0)], r, 10, 10, obstacles)
    assert not is_valid_path([(np.nextafter(0.5, 0.0), 1.0), (0.5, 2.0)], r, 10, 10, obstacles)
    # the box limit Xmax - r is taken over the reals, not rounded: 6 - 0.1 rounds up to the
    # float 5.9, which lies 3.6e-16 beyond the real 6 - 0.1 (0.1 being 0.1000000000000000055...)
    assert not is_valid_path([(5.9, 1.0)], 0.1, 6.0, 10, [])
    assert is_valid_path([(np.nextafter(5.9, 0.0), 1.0)], 0.1, 6.0, 10, [])
    # 10.3 - 0.3 rounds down to 10.0, which lies inside the real limit
    assert is_valid_path([(10.0, 1.0)], 0.3, 10.3, 10, [])
    # endpoints: exact unless a tolerance is given
    assert not is_valid_path([(1.0, 1.0), (2.0, 1.0 + 1e-12)], r, 10, 10, obstacles, (1, 1), (2, 1))
    assert is_valid_path([(1.0, 1.0), (2.0, 1.0 + 1e-12)], r, 10, 10, obstacles, (1, 1), (2, 1), endpoint_tolerance=1e-9)
    # one-point paths and empty paths
    assert is_valid_path([(1.0, 1.0)], r, 10, 10, obstacles)
    assert not is_valid_path([(5.0, 6.4)], r, 10, 10, obstacles)
    assert path_violations([], r, 10, 10, obstacles) == ["empty path"]
    # a curtain of tiny disks whose grown disks overlap: every crossing collides
    curtain = [(5.0, 0.02 * k, 0.012) for k in range(501)]
    assert not is_valid_path([(1.0, 5.001), (9.0, 5.003)], 0.02, 10, 10, curtain)
    # many segments x many obstacles in several chunks agree with a brute-force loop
    rng = np.random.default_rng(7)
    many = rng.uniform(0, 100, (3000, 3)) * [1, 1, 0.01]
    walk = rng.uniform(1, 99, (500, 2))
    reported = {(seg, k) for seg, k, _ in segment_collisions(walk, 0.1, many)}
    brute = set()
    for i in range(len(walk) - 1):
        a, b = walk[i], walk[i + 1]
        d = b - a
        t = np.clip(((many[:, :2] - a) @ d) / (d @ d), 0, 1)
        dist = np.hypot(*(a + t[:, None] * d - many[:, :2]).T)
        brute |= {(i, int(k)) for k in np.nonzero(dist <= 0.1 + many[:, 2])[0]}
    assert reported == brute, (len(reported), len(brute))


if __name__ == "__main__":
    _self_check()
    print("exact_check: self-check passed")
