"""Random worlds that are unsolvable by construction, for timing ``find_barrier`` on unseen input.

Each world is a random forest plus a barrier that separates qI from qG:

- ``"ring"``: a closed ring of disks around qG;
- ``"wall"``: a wall of disks across the box from the bottom wall to the top wall,
  between qI (left) and qG (right).

Neighbouring barrier disks are spaced at most ``min R`` apart (``R = r + r_o``, the
C-space radius), half of what touching needs (``2 min R``), so each neighbour pair
overlaps by a wide margin and no rounding can open a gap; the end disks of a wall
overlap the walls by at least ``min R`` too. Forest disks are drawn uniformly and
dropped when their C-space disk reaches qI or qG (plus a margin), so both are free.
The world has exactly ``n_obstacles`` obstacles (forest plus barrier, in shuffled order).
"""

from __future__ import annotations

import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from diskplan.world.scenario import Scenario  # noqa: E402

__all__ = ["HELD_OUT_SIZES", "held_out_world", "held_out_worlds"]

#: obstacle counts of the held-out worlds
HELD_OUT_SIZES = (100, 500, 1500)
#: robot radius of every held-out world
ROBOT_RADIUS = 0.5
#: forest obstacle radii are uniform in this range
FOREST_RADII = (0.2, 0.8)
#: barrier obstacle radii are uniform in this range
BARRIER_RADII = (0.4, 0.6)
#: free margin kept around qI and qG (a length)
QUERY_MARGIN = 0.05


def _ring(centre: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """A closed ring of disks around ``centre``: (m, 3) rows (x, y, r_o)."""
    ring_radius = rng.uniform(2.5, 4.0)
    spacing = ROBOT_RADIUS + BARRIER_RADII[0]  # = min R: neighbours overlap by >= min R
    m = math.ceil(math.pi / math.asin(spacing / (2 * ring_radius)))  # chord 2 rho sin(pi/m) <= spacing
    angles = rng.uniform(0, 2 * math.pi) + 2 * math.pi * np.arange(m) / m
    radii = rng.uniform(*BARRIER_RADII, m)
    return np.column_stack([centre[0] + ring_radius * np.cos(angles), centre[1] + ring_radius * np.sin(angles), radii])


def _wall(x: float, ymax: float, rng: np.random.Generator) -> np.ndarray:
    """A wall of disks at about ``x`` from below y = 0 to above y = Ymax: (m, 3) rows."""
    spacing = ROBOT_RADIUS + BARRIER_RADII[0]
    m = math.ceil(ymax / spacing) + 3
    ys = -spacing + spacing * np.arange(m)  # from -spacing to beyond ymax + spacing
    xs = x + rng.uniform(-0.25, 0.25, m) * spacing  # a little zigzag, still overlapping
    # the zigzag moves neighbours apart by at most 0.5 * spacing sideways: distance <= 1.12 spacing < 2 min R
    return np.column_stack([xs, ys, rng.uniform(*BARRIER_RADII, m)])


def held_out_world(n_obstacles: int, seed: int, kind: str | None = None) -> Scenario:
    """One unsolvable world with ``n_obstacles`` obstacles.

    Args:
        n_obstacles: total obstacles (barrier plus forest); at least the barrier's size.
        seed: seeds ``numpy.random.default_rng``; the same seed gives the same world.
        kind: ``"ring"`` or ``"wall"``; None picks ``"ring"`` for even seeds, ``"wall"`` for odd.

    Returns:
        A :class:`world_files.Scenario` with ``solvable=False`` and ``extra`` holding
        ``{"held_out": {"n": ..., "seed": ..., "kind": ...}, "barrier": chain}``, the
        barrier as a certificate chain (obstacle indices, and for a wall the walls it
        joins) that :mod:`certificate_check` accepts. The box side grows like
        sqrt(n) so that the forest's density is about the same at every size.

    Raises:
        ValueError: for an unknown kind or too few obstacles for the barrier.
    """
    kind = kind or ("ring" if seed % 2 == 0 else "wall")
    if kind not in ("ring", "wall"):
        raise ValueError(f"kind must be 'ring' or 'wall', got {kind!r}")
    rng = np.random.default_rng([n_obstacles, seed])
    side = max(30.0, 3.0 * math.sqrt(n_obstacles))
    q_start = np.array([2.0, side / 2])
    if kind == "ring":
        q_goal = np.array([rng.uniform(0.55, 0.8), rng.uniform(0.3, 0.7)]) * side
        barrier = _ring(q_goal + rng.uniform(-0.5, 0.5, 2), rng)
    else:
        q_goal = np.array([side - 2.0, rng.uniform(0.2, 0.8) * side])
        barrier = _wall(rng.uniform(0.4, 0.6) * side, side, rng)
    if len(barrier) > n_obstacles:
        raise ValueError(f"{n_obstacles} obstacles are too few for a {kind} of {len(barrier)} disks")
    forest = np.empty((0, 3))
    while len(forest) < n_obstacles - len(barrier):
        draw = np.column_stack([rng.uniform(0, side, (256, 2)), rng.uniform(*FOREST_RADII, 256)])
        reach = draw[:, 2] + ROBOT_RADIUS + QUERY_MARGIN
        free = ((np.hypot(*(draw[:, :2] - q_start).T) > reach) & (np.hypot(*(draw[:, :2] - q_goal).T) > reach))
        forest = np.vstack([forest, draw[free]])
    obstacles = np.vstack([barrier, forest[: n_obstacles - len(barrier)]])
    order = rng.permutation(len(obstacles))
    obstacles = obstacles[order]
    where = np.argsort(order)  # where[k]: the new index of stacked row k
    chain: list = [int(where[k]) for k in range(len(barrier))]
    if kind == "wall":
        chain = ["bottom"] + chain + ["top"]
    return Scenario(
        name=f"held_out_{kind}_{n_obstacles}_s{seed}",
        robot_radius=ROBOT_RADIUS,
        Xmax=side,
        Ymax=side,
        obstacles=[(float(x), float(y), float(r)) for x, y, r in obstacles],
        qI=(float(q_start[0]), float(q_start[1])),
        qG=(float(q_goal[0]), float(q_goal[1])),
        solvable=False,
        note=f"random forest plus a {kind} of {len(barrier)} overlapping disks separating qI from qG",
        extra={"held_out": {"n": n_obstacles, "seed": seed, "kind": kind}, "barrier": chain},
    )


def held_out_worlds(per_size: int, sizes: tuple[int, ...] = HELD_OUT_SIZES) -> list[Scenario]:
    """``per_size`` worlds (seeds 0 .. per_size - 1) for each size in ``sizes``."""
    return [held_out_world(n, seed) for n in sizes for seed in range(per_size)]


def _self_check() -> None:
    """Each world's own barrier passes the benchmark's certificate check, and qI, qG are free."""
    from certificate_check import certificate_problems

    for world in held_out_worlds(2):
        obstacles = np.asarray(world.obstacles)
        for q in (world.qI, world.qG):
            assert np.all(np.hypot(*(obstacles[:, :2] - q).T) > obstacles[:, 2] + world.robot_radius), world.name
        problems = certificate_problems(world.extra["barrier"], world.robot_radius, world.Xmax, world.Ymax,
                                        world.obstacles, world.qI, world.qG)
        assert not problems, (world.name, problems)
        assert len(world.obstacles) == world.extra["held_out"]["n"]
    assert held_out_world(100, 0).obstacles == held_out_world(100, 0).obstacles  # reproducible


if __name__ == "__main__":
    _self_check()
    print("unsolvable_worlds: self-check passed")
