"""The world: a disk robot in its box among disk obstacles, and what follows from them.

One object holds the robot radius r, the safety margin m, the workspace [0, Xmax] x
[0, Ymax] and the obstacles, and derives, once, what every planner, the collision checker,
the contact graph and the tangent graph read:

- the planning radius R: the smallest float >= r + m exactly (the robot keeps at least m
  from every obstacle and wall; with m = 0, R = r);
- the grown (C-space) radii r_o + R, as floats (the exact predicates take the terms r_o
  and R apart, so tangency is decided for the exact sum);
- the box of centres B = [R, Xmax - R] x [R, Ymax - R] (closed), its upper ends rounded
  down to floats: a float lies in the float box exactly when it lies in B, so comparing
  floats with the bounds decides the box exactly;
- the length scale max(Xmax, Ymax).

Whether a position is free (:meth:`World.colliding_obstacle`, :meth:`World.in_box`) is
decided exactly: floats are rationals, and near-ties are settled in ``Fraction``s.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction
from typing import Any

import numpy as np

from diskplan.geometry.predicates import within_reach
from diskplan.world.obstacles import parse_circular_obstacles
from diskplan.world.validation import finite_number, workspace

__all__ = ["World", "planning_radius"]


def _difference_down(a: float, b: float) -> float:
    """The largest float <= a - b exactly (a, b finite floats)."""
    d = a - b
    if Fraction(d) > Fraction(a) - Fraction(b):
        d = math.nextafter(d, -math.inf)
    return d


def planning_radius(robot_radius: float, margin: float) -> float:
    """The smallest float R with R >= robot_radius + margin exactly (both finite, >= 0)."""
    total = robot_radius + margin
    if margin and Fraction(total) < Fraction(robot_radius) + Fraction(margin):
        total = math.nextafter(total, math.inf)
    return total


class World:
    """A disk robot of radius r in [0, Xmax] x [0, Ymax] among disk obstacles.

    Args:
        robot_radius: r >= 0 (a length).
        Xmax, Ymax: the workspace [0, Xmax] x [0, Ymax]; each must exceed 2 (r + margin).
        circular_obstacles: ``(x, y, r_o)`` tuples/lists or objects with ``.x .y .r``
            (mixed is fine; overlapping or outside the workspace is legal), or an (n, 3)
            array.
        margin: m >= 0, the distance the robot keeps from every obstacle (more than m)
            and every wall (at least m). Planning, certificates and optima are for a
            robot of radius r + m.

    Raises:
        TypeError, ValueError: bad input, naming what is wrong.

    Attributes:
        robot_radius: r. margin: m. radius: R, the planning radius (>= r + m exactly).
        Xmax, Ymax: the workspace's size.
        obstacles: (n, 3) float array of (x, y, r_o), the workspace disks.
        centres: (n, 2) view of their centres; obstacle_radii: (n,) view of r_o.
        grown_radii: (n,) float array r_o + R (rounded to nearest; exact tests use the
            terms r_o and R).
        bounds: ``((R, Xmax - R), (R, Ymax - R))``, the box of centres B: floats, the upper
            ends rounded down (so ``low <= x <= high`` in floats is exact membership).
        scale: max(Xmax, Ymax), the length scale (defaults of clearance and tolerances).
    """

    __slots__ = ("robot_radius", "margin", "radius", "Xmax", "Ymax", "obstacles", "grown_radii", "bounds", "scale")

    def __init__(self, robot_radius: Any, Xmax: Any, Ymax: Any, circular_obstacles: Sequence[Any] | np.ndarray, *, margin: Any = 0.0):
        margin = finite_number(margin, "margin")
        if margin < 0:
            raise ValueError(f"margin must be >= 0, got {margin!r}")
        r, X, Y = workspace(robot_radius, Xmax, Ymax)
        R = planning_radius(r, margin)
        if margin:
            for name, size in (("Xmax", X), ("Ymax", Y)):
                if size <= 2 * R:
                    raise ValueError(
                        f"{name} = {size:g} must be larger than 2 (r + margin) = {2 * R:g}, "
                        f"or the robot with its margin does not fit in the workspace"
                    )
        self._set(r, margin, R, X, Y, parse_circular_obstacles(circular_obstacles))

    @classmethod
    def from_checked(cls, robot_radius: float, Xmax: float, Ymax: float, obstacles: np.ndarray, margin: float = 0.0) -> World:
        """A world from values already checked (floats, and an (n, 3) array of
        :func:`diskplan.world.obstacles.parse_circular_obstacles`): no checks again."""
        world = cls.__new__(cls)
        world._set(float(robot_radius), float(margin), planning_radius(float(robot_radius), float(margin)), float(Xmax), float(Ymax), np.asarray(obstacles, dtype=float).reshape(-1, 3))
        return world

    def _set(self, r: float, margin: float, R: float, X: float, Y: float, obstacles: np.ndarray) -> None:
        self.robot_radius, self.margin, self.radius = r, margin, R
        self.Xmax, self.Ymax = X, Y
        self.obstacles = obstacles
        self.grown_radii = obstacles[:, 2] + R
        self.bounds = ((R, _difference_down(X, R)), (R, _difference_down(Y, R)))
        self.scale = max(X, Y)

    @property
    def centres(self) -> np.ndarray:
        return self.obstacles[:, :2]

    @property
    def obstacle_radii(self) -> np.ndarray:
        return self.obstacles[:, 2]

    def __len__(self) -> int:
        return len(self.obstacles)

    def in_box(self, q: Sequence[float]) -> bool:
        """Whether the centre position ``q`` (floats) lies in the closed box B, exactly."""
        (xmin, xmax), (ymin, ymax) = self.bounds
        return xmin <= q[0] <= xmax and ymin <= q[1] <= ymax

    def colliding_obstacle(self, q: Sequence[float]) -> int | None:
        """The index of the first obstacle whose closed C-space disk holds the position
        ``q`` ((x, y) floats), decided exactly (|q - c_o| <= r_o + R), or None if none."""
        n = len(self.obstacles)
        if n == 0:
            return None
        x, y = float(q[0]), float(q[1])
        with np.errstate(over="ignore", invalid="ignore"):
            dx = self.obstacles[:, 0] - x
            dy = self.obstacles[:, 1] - y
            d2 = dx * dx + dy * dy
            R2 = self.grown_radii * self.grown_radii
            # Far outside, whatever the rounding (nan from overflow is not sure: kept).
            sure_free = d2 > R2 * (1.0 + 1e-12) + 1e-300
        near = (~sure_free).nonzero()[0]
        if near.size == 0:
            return None
        terms = np.empty((near.size, 2))
        terms[:, 0] = self.obstacles[near, 2]
        terms[:, 1] = self.radius
        hit = within_reach(np.array([x, y]), self.obstacles[near, :2], terms)
        hits = near[np.asarray(hit, dtype=bool).reshape(-1)]
        return int(hits[0]) if hits.size else None

    def __repr__(self) -> str:
        extra = f", margin={self.margin!r}" if self.margin else ""
        return f"World(robot_radius={self.robot_radius!r}, Xmax={self.Xmax!r}, Ymax={self.Ymax!r}, {len(self)} obstacles{extra})"
