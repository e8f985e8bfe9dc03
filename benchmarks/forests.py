"""Random forests generated inside the benchmark (issue 15's density).

:func:`dense_forest`: ``n`` disks covering about 25 % of a square box (radii uniform in
[0.5, 1.5], robot radius 0.3, qI and qG near opposite corners, both free), deterministic
in ``(n, seed)``, redrawn while qI and qG are separated.

The density is the nominal coverage: the sum of the obstacles' areas over the box's area
(overlaps counted twice), with the mean area pi * E[r^2] = pi * (1/12 + 1) of radii
uniform in [0.5, 1.5]. So the side is L = sqrt(n * pi * 13/12 / 0.25), about 45.2 for
150 obstacles, 142.9 for 1 500 and 639 for 30 000.
"""

from __future__ import annotations

import math
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from certificate_check import certificate_problems  # noqa: E402
from diskplan.complete.contact_graph import find_barrier  # noqa: E402
from diskplan.world.scenario import Scenario  # noqa: E402

__all__ = ["dense_forest", "dense_forest_side", "DENSE_COVERAGE", "DENSE_RADII",
           "DENSE_ROBOT_RADIUS", "DENSE_CORNER"]

#: nominal coverage of the box by the obstacles (sum of their areas / the box's area)
DENSE_COVERAGE = 0.25
#: obstacle radii, uniform
DENSE_RADII = (0.5, 1.5)
DENSE_ROBOT_RADIUS = 0.3
#: qI = (c, c), qG = (L - c, L - c)
DENSE_CORNER = 1.0
#: an obstacle whose grown disk comes within this of qI or qG is drawn again
DENSE_START_MARGIN = 0.05
#: mean obstacle area: pi * E[r^2] for r uniform in DENSE_RADII
_MEAN_AREA = math.pi * ((DENSE_RADII[1] - DENSE_RADII[0]) ** 2 / 12 + (sum(DENSE_RADII) / 2) ** 2)


def dense_forest_side(n: int) -> float:
    """The side L of the square box of ``n`` obstacles at DENSE_COVERAGE."""
    return math.sqrt(n * _MEAN_AREA / DENSE_COVERAGE)


def _draw(n: int, seed: int, attempt: int) -> tuple[float, np.ndarray, tuple[float, float], tuple[float, float]]:
    side = dense_forest_side(n)
    start, goal = (DENSE_CORNER, DENSE_CORNER), (side - DENSE_CORNER, side - DENSE_CORNER)
    rng = np.random.default_rng([seed, n, attempt])
    obstacles = np.column_stack([rng.uniform(0.0, side, (n, 2)), rng.uniform(*DENSE_RADII, n)])
    for q in (start, goal):  # obstacles on qI or qG are moved elsewhere (the count stays n)
        while True:
            hit = np.hypot(obstacles[:, 0] - q[0], obstacles[:, 1] - q[1]) <= obstacles[:, 2] + DENSE_ROBOT_RADIUS + DENSE_START_MARGIN
            if not hit.any():
                break
            obstacles[hit, :2] = rng.uniform(0.0, side, (int(hit.sum()), 2))
    for q in (start, goal):
        assert np.all(np.hypot(obstacles[:, 0] - q[0], obstacles[:, 1] - q[1]) > obstacles[:, 2] + DENSE_ROBOT_RADIUS)
    return side, obstacles, start, goal


def dense_forest(n: int, seed: int = 0, *, attempt: int | None = None, attempts: int = 20) -> Scenario:
    """``n`` random disks covering about 25 % of a square box, with a path from qI to qG.

    Centres uniform in [0, L]^2, radii uniform in [0.5, 1.5] (:func:`dense_forest_side`),
    robot radius 0.3, qI = (1, 1) and qG = (L - 1, L - 1); an obstacle whose grown disk
    comes within 0.05 of qI or qG is drawn again (the count stays n). Draws use
    ``np.random.default_rng([seed, n, attempt])``, attempt 0, 1, ..., until one has a
    path. The decision is the package's ``find_barrier`` (exact), but a draw is rejected
    only when its certificate passes the benchmark's own :mod:`certificate_check`, so a
    rejected draw is proven unsolvable independently of the package; an accepted one is
    confirmed by every path the benchmark then checks exactly. (A conservative grid flood
    fill, like ``scaling.certified_connected``, would also reject solvable draws whose
    only routes are narrow, and so bias the sample towards open forests.) Measured: 2 of
    42 draws at 150 obstacles (seeds 0-39) and 4 of 44 at 1 500 were rejected (qI or qG
    walled into its corner), none of the first draws of seeds 0-9 at 10 000 and 0-5 at
    30 000.

    With ``attempt`` given, that draw is returned without the decision (for a child
    process that must not pay for it). The world's ``note`` names the draw; ``extra``
    holds ``{"seed", "attempt", "coverage"}`` (coverage: the obstacles' total area over
    the box's).
    """
    if n < 1:
        raise ValueError(f"n must be positive, got {n}")
    chosen = range(attempts) if attempt is None else [attempt]
    for k in chosen:
        side, obstacles, start, goal = _draw(n, seed, k)
        coverage = float(np.sum(math.pi * obstacles[:, 2] ** 2)) / side ** 2
        world = Scenario(f"random_forest_{n}" + (f"_s{seed}" if seed else ""), DENSE_ROBOT_RADIUS, side, side,
                         [tuple(map(float, o)) for o in obstacles], start, goal, solvable=True,
                         note=f"random forest: {n} disks, radii {DENSE_RADII[0]}-{DENSE_RADII[1]}, nominal coverage "
                              f"{coverage:.3f}, box {side:.2f}, draw [seed {seed}, n {n}, attempt {k}]",
                         extra={"seed": seed, "attempt": k, "coverage": coverage})
        if attempt is not None:
            return world
        certificate = find_barrier(world.robot_radius, side, side, world.obstacles, start, goal)
        if certificate is None:
            return world
        chain = [int(e) if isinstance(e, (int, np.integer)) else e for e in certificate.chain]
        problems = certificate_problems(chain, world.robot_radius, side, side, world.obstacles, start, goal)
        if problems:
            raise RuntimeError(f"find_barrier's certificate on draw [{seed}, {n}, {k}] fails the benchmark's check: {problems[0]}")
    raise RuntimeError(f"each of {attempts} draws for n={n}, seed={seed} is unsolvable")
