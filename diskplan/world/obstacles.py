"""Obstacle shapes and the workspace boundary, and reading obstacles from user input.

A disk robot of radius r collides with a disk obstacle (x_o, y_o, r_o) exactly when its
centre lies in the closed disk of radius r + r_o around (x_o, y_o): the C-space obstacle.
"""

from __future__ import annotations

import math
from typing import Any
from collections.abc import Iterable, Sequence

import numpy as np

from diskplan.world.validation import finite_number

__all__ = ["Obstacle", "CircularObstacle", "WorldBoundary2D", "construct_cspace_obstacle", "parse_circular_obstacles"]


class Obstacle:
    """Interface of an obstacle: a set of states that ``contain`` answers for."""

    def contain(self, s: Sequence[float]) -> bool:
        """Return whether state ``s`` lies in the obstacle."""
        raise NotImplementedError

    def get_boundary(self) -> list[tuple[float, float]]:
        """Return points on the obstacle's boundary, for plotting."""
        raise NotImplementedError


class CircularObstacle(Obstacle):
    """The closed disk of radius ``r`` centred at (``x``, ``y``).

    Closed because touching an obstacle counts as a collision: ``contain`` is True on the
    boundary circle too.
    """

    def __init__(self, x: float, y: float, r: float):
        self.x = float(x)
        self.y = float(y)
        self.r = float(r)

    def contain(self, s: Sequence[float]) -> bool:
        """Whether the point (s[0], s[1]) lies in the closed disk."""
        dx = float(s[0]) - self.x
        dy = float(s[1]) - self.y
        return dx * dx + dy * dy <= self.r * self.r

    def get_boundary(self, num_points: int = 64) -> list[tuple[float, float]]:
        """``num_points + 1`` points around the circle, the first repeated at the end."""
        theta = np.linspace(0.0, 2.0 * math.pi, num_points + 1)
        points = list(zip((self.x + self.r * np.cos(theta)).tolist(), (self.y + self.r * np.sin(theta)).tolist()))
        points[-1] = points[0]  # closed exactly, not up to the rounding of cos(2 pi)
        return points

    def __repr__(self) -> str:
        return f"CircularObstacle(x={self.x!r}, y={self.y!r}, r={self.r!r})"


class WorldBoundary2D(Obstacle):
    """Everything outside the rectangle [xmin, xmax] x [ymin, ymax] (its boundary is free).

    For a disk robot of radius r in the workspace [0, Xmax] x [0, Ymax] the C-space
    boundary is ``WorldBoundary2D((r, Xmax - r), (r, Ymax - r))``: the centre may touch it.
    """

    def __init__(self, xlim: Sequence[float], ylim: Sequence[float]):
        self.xmin, self.xmax = float(xlim[0]), float(xlim[1])
        self.ymin, self.ymax = float(ylim[0]), float(ylim[1])

    def contain(self, s: Sequence[float]) -> bool:
        """Whether (s[0], s[1]) lies outside the closed rectangle."""
        x, y = float(s[0]), float(s[1])
        return not (self.xmin <= x <= self.xmax and self.ymin <= y <= self.ymax)

    def get_boundary(self) -> list[tuple[float, float]]:
        """The rectangle's corners, closed."""
        return [
            (self.xmin, self.ymin),
            (self.xmax, self.ymin),
            (self.xmax, self.ymax),
            (self.xmin, self.ymax),
            (self.xmin, self.ymin),
        ]


def construct_cspace_obstacle(obstacle: CircularObstacle, robot_radius: float) -> CircularObstacle:
    """The C-space obstacle of a disk robot: the obstacle grown by the robot's radius."""
    return CircularObstacle(obstacle.x, obstacle.y, obstacle.r + robot_radius)


def parse_circular_obstacles(circular_obstacles: Iterable[Any]) -> np.ndarray:
    """Read obstacles given as ``(x, y, r)`` sequences or objects with ``.x``, ``.y``, ``.r``.

    Both forms may be mixed. Obstacles may lie outside the workspace or overlap.

    Returns:
        Array of shape (n, 3) with rows (x, y, r).

    Raises:
        TypeError: the container is not iterable, or an item is neither form, or a
            coordinate is not a real number; the message names the item's index.
        ValueError: a coordinate is not finite or a radius is not positive.
    """
    fast = _plain_rows(circular_obstacles)
    if fast is not None:
        return fast
    if isinstance(circular_obstacles, (str, bytes)) or not isinstance(circular_obstacles, Iterable):
        raise TypeError(
            f"circular_obstacles must be a list of (x, y, r) or objects with .x .y .r, "
            f"got {type(circular_obstacles).__name__}"
        )
    rows = []
    for index, item in enumerate(circular_obstacles):
        if all(hasattr(item, name) for name in ("x", "y", "r")):
            values = (item.x, item.y, item.r)
        elif isinstance(item, (Sequence, np.ndarray)) and not isinstance(item, (str, bytes)):
            if len(item) != 3:
                raise TypeError(f"obstacle {index} must have 3 numbers (x, y, r), got {len(item)}: {item!r}")
            values = tuple(item)
        else:
            raise TypeError(
                f"obstacle {index} must be (x, y, r) or have attributes .x .y .r, got {type(item).__name__}: {item!r}"
            )
        parsed = [finite_number(value, f"obstacle {index}: {name}") for name, value in zip(("x", "y", "r"), values)]
        if parsed[2] <= 0.0:
            raise ValueError(f"obstacle {index}: radius must be positive, got {parsed[2]!r}")
        rows.append(parsed)
    return np.array(rows, dtype=float).reshape(-1, 3)


#: the types of a plain coordinate: the fast path takes these only (bool is its own type)
_PLAIN_NUMBERS = (float, int)


def _plain_rows(obstacles: Any) -> np.ndarray | None:
    """The common case fast: a list or tuple of 3-tuples/lists of plain floats and ints, or
    an (n, 3) float array, all finite with positive radii. None for anything else (the
    general path then parses it, with its messages). Plain type checks cost a fraction of
    the general path's per-item ``isinstance`` tests against ABCs (24 ms for 3 000
    obstacles before this path, about 1.5 ms with it)."""
    if isinstance(obstacles, np.ndarray):
        if obstacles.dtype.kind != "f" or obstacles.ndim != 2 or obstacles.shape[1] != 3:
            return None
        rows = obstacles.astype(float)
    elif type(obstacles) in (list, tuple):
        plain = _PLAIN_NUMBERS
        for item in obstacles:
            if type(item) not in (tuple, list) or len(item) != 3:
                return None
            x, y, r = item
            if type(x) not in plain or type(y) not in plain or type(r) not in plain:
                return None
        try:
            rows = np.array(obstacles, dtype=float).reshape(-1, 3)
        except OverflowError:  # an int too large for a float: the general path says so
            return None
    else:
        return None
    if not (np.isfinite(rows).all() and (rows[:, 2] > 0.0).all()):
        return None
    return rows
