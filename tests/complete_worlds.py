"""Random worlds for the complete-planning tests, with no solvability known in advance
(the oracles of tests/oracles.py decide it), some with exact tangencies built on purpose.

Pure functions of their arguments (a numpy Generator is made from ``seed``); nothing here
imports package code.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from oracles import exact_point_free

__all__ = ["DiskWorld", "random_world", "chain_world", "dyadic_world"]


@dataclass
class DiskWorld:
    name: str
    robot_radius: float
    xmax: float
    ymax: float
    obstacles: list = field(default_factory=list)
    qI: tuple = (0.0, 0.0)
    qG: tuple = (0.0, 0.0)

    def describe(self) -> str:
        return (
            f"{self.name}: r={self.robot_radius!r}, X={self.xmax!r}, Y={self.ymax!r}, "
            f"obstacles={self.obstacles!r}, qI={self.qI!r}, qG={self.qG!r}"
        )

    def args(self):
        return (self.robot_radius, self.xmax, self.ymax, self.obstacles, self.qI, self.qG)


def _free_point(rng, r, X, Y, obstacles, clearance, snap=None, on_wall=False):
    for _ in range(20_000):
        q = (float(rng.uniform(r, X - r)), float(rng.uniform(r, Y - r)))
        if snap is not None:
            q = (min(max(round(q[0] / snap) * snap, r), X - r), min(max(round(q[1] / snap) * snap, r), Y - r))
        if on_wall:
            # On a wall of the C-space box (X - r, Y - r exact: dyadic worlds only).
            wall = int(rng.integers(4))
            q = [(r, q[1]), (X - r, q[1]), (q[0], r), (q[0], Y - r)][wall]
        ok = all(math.hypot(q[0] - x, q[1] - y) > r + ro + clearance for x, y, ro in obstacles)
        if ok and exact_point_free(q, r, X, Y, obstacles):
            return q
    return None


def random_world(seed: int, n_obstacles: int, radius_kind: str = "normal", density: float = 1.0) -> DiskWorld | None:
    """A box of aspect 1/2..2 (shorter side 1), ``n_obstacles`` disks (centres up to 15 % of
    the box outside it, radii log-uniform), a robot of radius 0, 1e-9 or 0.2-3 % of the
    box, qI and qG free by more than 1e-6. ``density`` scales the radii (about 1: roughly
    half of the worlds separated). None when no free qI / qG was found."""
    rng = np.random.default_rng(seed)
    aspect = math.exp(rng.uniform(math.log(0.5), math.log(2.0)))
    X, Y = (aspect, 1.0) if aspect >= 1 else (1.0, 1.0 / aspect)
    r = {"zero": 0.0, "tiny": 1e-9, "normal": float(rng.uniform(0.002, 0.03))}[radius_kind]
    scale = density * 0.6 / math.sqrt(max(n_obstacles, 1))
    obstacles = []
    for _ in range(n_obstacles):
        x = float(rng.uniform(-0.15 * X, 1.15 * X))
        y = float(rng.uniform(-0.15 * Y, 1.15 * Y))
        ro = float(math.exp(rng.uniform(math.log(0.15), math.log(1.0)))) * scale
        obstacles.append((x, y, ro))
    qI = _free_point(rng, r, X, Y, obstacles, 1e-6)
    qG = _free_point(rng, r, X, Y, obstacles, 1e-6)
    if qI is None or qG is None:
        return None
    return DiskWorld(f"random(seed={seed}, n={n_obstacles}, {radius_kind}, density={density})", r, X, Y, obstacles, qI, qG)


def chain_world(seed: int, n_clutter: int = 0, radius_kind: str = "normal") -> DiskWorld | None:
    """A chain of disks that may or may not close: a ring around qI or qG (partly outside the
    box at times, the walls then closing it) or a wavy wall from one side of the box to the
    opposite one, every link's C-space gap a random fraction in [-0.15, 0.05] of the disks'
    spacing (negative: overlap), plus ``n_clutter`` random disks. About half are separated,
    many by gaps or overlaps far below any grid's cell size."""
    rng = np.random.default_rng(seed)
    aspect = math.exp(rng.uniform(math.log(0.5), math.log(2.0)))
    X, Y = (aspect, 1.0) if aspect >= 1 else (1.0, 1.0 / aspect)
    r = {"zero": 0.0, "tiny": 1e-9, "normal": float(rng.uniform(0.002, 0.02))}[radius_kind]
    # A per-world tightness and a small per-link jitter: most links alike, some the odd one out.
    tightness = float(rng.uniform(-0.12, 0.04))
    jitter = 10.0 ** float(rng.uniform(-7, -1.5))
    obstacles = []
    if rng.random() < 0.5:
        kind = "ring"
        centre = (float(rng.uniform(0.1, 0.9)) * X, float(rng.uniform(0.1, 0.9)) * Y)
        rho = float(rng.uniform(0.1, 0.3))
        n = int(rng.integers(8, 24))
        spacing = 2 * rho * math.sin(math.pi / n)
        for k in range(n):
            a = 2 * math.pi * k / n
            R = 0.5 * spacing * (1 - tightness + jitter * float(rng.standard_normal()))
            obstacles.append((centre[0] + rho * math.cos(a), centre[1] + rho * math.sin(a), max(R - r, 1e-3)))
    else:
        kind = "wall"
        vertical = rng.random() < 0.5
        length, across = (Y, X) if vertical else (X, Y)
        n = int(rng.integers(6, 20))
        spacing = (length + 0.1) / n
        base = float(rng.uniform(0.3, 0.7)) * across
        for k in range(n + 1):
            along = -0.05 + spacing * k
            wave = 0.3 * spacing * math.sin(3.0 * along + float(rng.uniform(0, 0.3)))
            R = 0.5 * spacing * (1 - tightness + jitter * float(rng.standard_normal()))
            c = (base + wave, along) if vertical else (along, base + wave)
            obstacles.append((c[0], c[1], max(R - r, 1e-3)))
    for _ in range(n_clutter):
        obstacles.append((float(rng.uniform(-0.1, 1.1)) * X, float(rng.uniform(-0.1, 1.1)) * Y, float(rng.uniform(0.005, 0.05))))
    order = rng.permutation(len(obstacles))
    obstacles = [obstacles[i] for i in order]
    if kind == "ring" and rng.random() < 0.5:
        # One point inside the ring (if it is free there), the other anywhere.
        inner = [(x, y, ro) for x, y, ro in obstacles]
        qI = centre if exact_point_free(centre, r, X, Y, inner) and r <= centre[0] <= X - r and r <= centre[1] <= Y - r else None
    else:
        qI = None
    if qI is None:
        qI = _free_point(rng, r, X, Y, obstacles, 1e-6)
    qG = _free_point(rng, r, X, Y, obstacles, 1e-6)
    if qI is None or qG is None:
        return None
    if rng.random() < 0.5:
        qI, qG = qG, qI
    return DiskWorld(f"chain(seed={seed}, {kind}, n_clutter={n_clutter}, {radius_kind})", r, X, Y, obstacles, qI, qG)


def dyadic_world(seed: int, n_obstacles: int, robot_zero: bool = False, wall_points: bool = False) -> DiskWorld | None:
    """A world on a grid of 1/64 (all sums exact in floats) where about half the obstacles are
    built exactly tangent to an earlier one (offsets (5, 0) / (3, 4) / (0, 5) times a unit
    that makes |c_i - c_j| = R_i + R_j exactly) or exactly touching a wall, and some are
    coincident with an earlier one. Box 2 x 1 or 1 x 1, r = 0 or 1/64. ``wall_points``: qI
    and qG on walls of the C-space box, where disks touching a wall from outside touch them."""
    rng = np.random.default_rng(seed)
    unit = 1.0 / 64.0
    X, Y = (2.0, 1.0) if rng.random() < 0.5 else (1.0, 1.0)
    r = 0.0 if robot_zero else unit
    obstacles: list[tuple[float, float, float]] = []
    for _ in range(n_obstacles):
        kind = rng.random()
        if obstacles and kind < 0.45:
            # Tangent to an earlier obstacle: R_i + R_j = 5 k unit, offset a (3,4,5) multiple.
            xi, yi, roi = obstacles[int(rng.integers(len(obstacles)))]
            Ri = roi + r
            k = int(rng.integers(2, 7))
            total = 5 * k * unit  # = R_i + R_j
            Rj = total - Ri
            if Rj - r <= 0:
                continue
            dx, dy = [(5, 0), (3, 4), (4, 3), (0, 5), (-3, 4), (-5, 0), (-4, -3), (0, -5), (3, -4)][int(rng.integers(9))]
            obstacles.append((xi + dx * k * unit, yi + dy * k * unit, Rj - r))
        elif obstacles and kind < 0.55:
            obstacles.append(obstacles[int(rng.integers(len(obstacles)))])
        elif kind < 0.7:
            # Exactly touching a wall from inside (x - r_o - r = r) or from outside.
            ro = int(rng.integers(4, 16)) * unit
            along = int(rng.integers(0, 64)) * unit
            wall = int(rng.integers(4))
            side = 1 if rng.random() < 0.8 else -1
            off = r + side * (ro + r)
            obstacles.append([(off, along * Y), (X - off, along * Y), (along * X, off), (along * X, Y - off)][wall] + (ro,))
        else:
            x = int(rng.integers(-6, int(X * 64) + 7)) * unit
            y = int(rng.integers(-6, int(Y * 64) + 7)) * unit
            obstacles.append((x, y, int(rng.integers(4, 16)) * unit))
    qI = _free_point(rng, r, X, Y, obstacles, 1e-6, snap=unit / 4, on_wall=wall_points)
    qG = _free_point(rng, r, X, Y, obstacles, 1e-6, snap=unit / 4, on_wall=wall_points)
    if qI is None or qG is None:
        return None
    name = f"dyadic(seed={seed}, n={n_obstacles}, r={r}{', on walls' if wall_points else ''})"
    return DiskWorld(name, r, X, Y, obstacles, qI, qG)
