"""Random planning worlds for the tests, solvable or unsolvable by construction.

Whether a world is solvable is known without the planner:

- solvable worlds come with a *witness*, a polyline from qI to qG that the tests' own
  exact checker (tests/exact_checker.py) certifies collision-free;
- unsolvable worlds separate qI from qG by a closed chain of overlapping C-space disks
  (a ring around the goal, or a wall from below the bottom wall to above the top wall),
  checked by :func:`chain_covers_ring` / :func:`chain_covers_wall`.

Every generator is a pure function of its arguments (a numpy ``Generator`` is built from
``seed``), so hypothesis can draw the arguments and shrink them. Nothing here imports
package code, and nothing reads ../shared/scenarios.

Sizes: a world is ``xmax`` x ``ymax`` with ``min(xmax, ymax)`` about ``scale``; the robot's
radius is 0, tiny (1e-9 of the size) or up to 4 % of the size.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from exact_checker import path_violations, point_clearance, segment_clearance

__all__ = [
    "RandomWorld",
    "RADIUS_KINDS",
    "straight_line_world",
    "wall_world",
    "ring_world",
    "chain_covers_ring",
    "chain_covers_wall",
]

#: how the robot's radius is drawn: exactly 0, tiny, or a fraction of the world
RADIUS_KINDS = ("zero", "tiny", "normal")


@dataclass
class RandomWorld:
    """One planning problem with its solvability known by construction.

    Attributes:
        name: what kind of world it is (for failure messages).
        robot_radius, xmax, ymax: the robot and the workspace [0, xmax] x [0, ymax].
        obstacles: list of (x, y, r) tuples of floats; some may lie outside the workspace.
        qI, qG: start and goal positions (x, y).
        solvable: True (a witness exists) or False (separated by a chain of disks).
        witness: for solvable worlds, a free polyline from qI to qG (else None).
    """

    name: str
    robot_radius: float
    xmax: float
    ymax: float
    obstacles: list = field(default_factory=list)
    qI: tuple = (0.0, 0.0)
    qG: tuple = (0.0, 0.0)
    solvable: bool = True
    witness: list | None = None

    def describe(self) -> str:
        return (
            f"{self.name}: r={self.robot_radius!r} box={self.xmax!r}x{self.ymax!r} "
            f"{len(self.obstacles)} obstacles qI={self.qI!r} qG={self.qG!r}"
        )


def _box(rng: np.random.Generator, scale: float, aspect_range=(0.5, 2.0)) -> tuple[float, float]:
    aspect = math.exp(rng.uniform(math.log(aspect_range[0]), math.log(aspect_range[1])))
    return (scale * aspect, scale) if aspect >= 1.0 else (scale, scale / aspect)


def _radius(rng: np.random.Generator, kind: str, size: float) -> float:
    if kind == "zero":
        return 0.0
    if kind == "tiny":
        return 1e-9 * size
    if kind == "normal":
        return float(rng.uniform(0.001, 0.04)) * size
    raise ValueError(f"unknown radius kind {kind!r}")


def _free_point(rng, r, xmax, ymax, obstacles, margin, xlim=None, ylim=None, tries=10_000):
    """A uniform point of [xlim] x [ylim] (default the C-space box) at least ``margin`` from every C-space disk."""
    x0, x1 = xlim if xlim is not None else (r, xmax - r)
    y0, y1 = ylim if ylim is not None else (r, ymax - r)
    for _ in range(tries):
        q = (float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1)))
        if point_clearance(q, r, obstacles) > margin:
            return q
    raise RuntimeError("no free point found: the generator's parameters leave no room")


def _clutter(rng, count, r, xmax, ymax, keep_free, margin, size, outside=0.1, radius_range=(0.004, 0.06)):
    """``count`` random obstacles (centres up to ``outside`` of the size beyond the walls) clear of
    every segment in ``keep_free`` by more than ``margin``."""
    out = []
    attempts = 0
    while len(out) < count and attempts < 200 * (count + 1):
        attempts += 1
        ox = float(rng.uniform(-outside * xmax, (1 + outside) * xmax))
        oy = float(rng.uniform(-outside * ymax, (1 + outside) * ymax))
        orad = float(math.exp(rng.uniform(math.log(radius_range[0]), math.log(radius_range[1])))) * size
        candidate = [(ox, oy, orad)]
        if all(segment_clearance(a, b, r, candidate) > margin for a, b in keep_free):
            out.append((ox, oy, orad))
    return out


def _certify(world: RandomWorld) -> RandomWorld:
    """Check the witness (or the start and goal) with the exact checker; raise if it fails."""
    r, X, Y = world.robot_radius, world.xmax, world.ymax
    for name, q in (("qI", world.qI), ("qG", world.qG)):
        if not (r <= q[0] <= X - r and r <= q[1] <= Y - r) or point_clearance(q, r, world.obstacles) <= 0:
            raise AssertionError(f"generator bug: {name} not free in {world.describe()}")
    if world.witness is not None:
        problems = path_violations(world.witness, r, X, Y, world.obstacles, world.qI, world.qG)
        if problems:
            raise AssertionError(f"generator bug: witness invalid in {world.describe()}: {problems[:3]}")
    return world


# ------------------------------------------------------------------ solvable worlds
def straight_line_world(seed: int, radius_kind: str, n_obstacles: int, scale: float = 1.0) -> RandomWorld:
    """A random forest of ``n_obstacles`` disks (about 30 % centred outside the workspace)
    that all keep clear of the straight segment qI-qG: solvable by that segment."""
    rng = np.random.default_rng(seed)
    X, Y = _box(rng, scale)
    size = min(X, Y)
    r = _radius(rng, radius_kind, size)
    margin = 1e-6 * size
    qI = _free_point(rng, r, X, Y, [], margin)
    qG = _free_point(rng, r, X, Y, [], margin)
    obstacles = _clutter(rng, n_obstacles, r, X, Y, [(qI, qG)], margin, size)
    world = RandomWorld("straight_line", r, X, Y, obstacles, qI, qG, True, [qI, qG])
    return _certify(world)


def _wall(r, Y, n_wall):
    """``n_wall`` disk centres' y on a vertical line from y = -s to Y + s, spaced s, with
    consecutive C-space disks overlapping (R = r_o + r >= 0.6 s > s / 2); returns (ys, r_o, R)."""
    s = Y / (n_wall - 3)
    ys = -s + s * np.arange(n_wall)  # from -s to Y + s
    ro = 0.6 * s  # R = r_o + r >= 0.6 s > s / 2: the chain covers the line x = x_wall
    return ys, ro, ro + r


def wall_world(seed: int, radius_kind: str, n_wall: int, gap: float | None, n_clutter: int = 0, scale: float = 1.0) -> RandomWorld:
    """A wall of ``n_wall`` overlapping disks across the workspace between qI (left) and qG (right).

    ``gap``: None for an unbroken wall (unsolvable), else the width of a free gap in
    C-space as a fraction of Ymax (solvable; the witness goes through the gap).
    ``n_clutter`` extra random disks keep clear of the witness (or of qI and qG).
    """
    rng = np.random.default_rng(seed)
    X, Y = _box(rng, scale)
    size = min(X, Y)
    r = _radius(rng, radius_kind, size)
    margin = 1e-6 * size
    x_wall = float(rng.uniform(0.4, 0.6)) * X
    ys, ro, R = _wall(r, Y, n_wall)
    # qI left of the wall's leftmost point, qG right of its rightmost, with room to spare.
    left = (r, x_wall - R - 0.02 * X)
    right = (x_wall + R + 0.02 * X, X - r)
    if left[1] <= left[0] or right[1] <= right[0]:
        raise AssertionError("generator bug: no room beside the wall")
    witness = None
    if gap is not None:
        half = 0.5 * gap * Y
        yg = float(rng.uniform(r + half, Y - r - half)) if Y - 2 * r > 2 * half else 0.5 * Y
        # Removing the disks within R + half of yg leaves a C-space gap of width >= 2 * half.
        ys = ys[np.abs(ys - yg) >= R + half]
    obstacles = [(x_wall, float(y), ro) for y in ys]
    qI = _free_point(rng, r, X, Y, obstacles, margin, xlim=left)
    qG = _free_point(rng, r, X, Y, obstacles, margin, xlim=right)
    if gap is not None:
        witness = [qI, (left[1], yg), (right[0], yg), qG]
        keep_free = list(zip(witness, witness[1:]))
    else:
        keep_free = [(qI, qI), (qG, qG)]
    obstacles = obstacles + _clutter(rng, n_clutter, r, X, Y, keep_free, margin, size, radius_range=(0.004, 0.03))
    world = RandomWorld("wall" if gap is None else "wall_with_gap", r, X, Y, obstacles, qI, qG, gap is not None, witness)
    world = _certify(world)
    if gap is None:
        wall = [o for o in obstacles if o[0] == x_wall and o[2] == ro]
        assert chain_covers_wall(wall, r, Y), "generator bug: the wall does not block"
        assert qI[0] < x_wall - R and qG[0] > x_wall + R
    return world


def ring_world(seed: int, radius_kind: str, n_clutter: int = 0, enclose: str = "goal", scale: float = 1.0) -> RandomWorld:
    """The goal (or the start, ``enclose="start"``) inside a ring of overlapping disks: unsolvable.

    The ring's disks are centred on a circle of radius rho around the enclosed point;
    consecutive C-space disks overlap so much that they cover that circle, which every
    path from inside to outside must cross.
    """
    rng = np.random.default_rng(seed)
    X, Y = _box(rng, scale)
    size = min(X, Y)
    r = _radius(rng, radius_kind, size)
    margin = 1e-6 * size
    rho = 0.15 * size
    ro = float(rng.uniform(0.01, 0.04)) * size
    R = ro + r
    # 2 rho sin(pi / (2 n)) < 0.9 R: every point of the circle is within 0.9 R of a centre.
    n_ring = int(math.floor(math.pi / (2.0 * math.asin(0.9 * R / (2.0 * rho))))) + 1
    cx = float(rng.uniform(r, X - r))
    cy = float(rng.uniform(r, Y - r))
    phase = float(rng.uniform(0, 2 * math.pi))
    angles = phase + 2 * math.pi * np.arange(n_ring) / n_ring
    ring = [(cx + rho * math.cos(a), cy + rho * math.sin(a), ro) for a in angles]
    assert chain_covers_ring(ring, r, (cx, cy), rho), "generator bug: the ring has holes"
    inside = (cx, cy)
    # The other point: outside the ring's outer radius.
    for _ in range(10_000):
        outside = _free_point(rng, r, X, Y, ring, margin)
        if math.hypot(outside[0] - cx, outside[1] - cy) > rho + R + margin:
            break
    else:
        raise AssertionError("generator bug: no room outside the ring")
    qI, qG = (outside, inside) if enclose == "goal" else (inside, outside)
    obstacles = ring + _clutter(rng, n_clutter, r, X, Y, [(qI, qI), (qG, qG)], margin, size, radius_range=(0.004, 0.03))
    world = RandomWorld(f"ring_around_{enclose}", r, X, Y, obstacles, qI, qG, False, None)
    return _certify(world)


# ------------------------------------------------------------- blocking certificates
def chain_covers_ring(ring, robot_radius, centre, rho) -> bool:
    """Whether the C-space disks of ``ring`` (centred on the circle (centre, rho), in
    angular order) cover that whole circle: each arc between neighbours is within R of
    an end, and the enclosed centre itself is free."""
    n = len(ring)
    for k in range(n):
        x1, y1, r1 = ring[k]
        x2, y2, r2 = ring[(k + 1) % n]
        # The arc's farthest point from both ends is its midpoint, at half the chord's
        # angular distance; covered iff that distance is below the smaller grown radius.
        a1 = math.atan2(y1 - centre[1], x1 - centre[0])
        a2 = math.atan2(y2 - centre[1], x2 - centre[0])
        half = ((a2 - a1) % (2 * math.pi)) / 2.0
        mid_dist = 2.0 * rho * math.sin(half / 2.0)
        if not mid_dist < min(r1, r2) + robot_radius:
            return False
    return all(math.hypot(x - centre[0], y - centre[1]) > ro + robot_radius for x, y, ro in ring)


def chain_covers_wall(wall, robot_radius, ymax) -> bool:
    """Whether the C-space disks of ``wall`` (one vertical line, sorted by y) cover that line
    from y <= r to y >= ymax - r (the C-space box's bottom and top)."""
    wall = sorted(wall, key=lambda o: o[1])
    if len({o[0] for o in wall}) != 1:
        return False
    if not (wall[0][1] <= robot_radius and wall[-1][1] >= ymax - robot_radius):
        return False
    for (_x1, y1, r1), (_x2, y2, r2) in zip(wall, wall[1:]):
        # On the line, disk k covers [y_k - R_k, y_k + R_k]: consecutive intervals must overlap.
        if not y2 - y1 < (r1 + robot_radius) + (r2 + robot_radius):
            return False
    return True
