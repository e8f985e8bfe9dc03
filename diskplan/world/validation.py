"""Checks of user input shared by the planners: numbers, the workspace and configurations.

Each raises at once with a message that names what is wrong: ``TypeError`` for a value
of the wrong type, ``ValueError`` for a value of the right type but out of range.
"""

from __future__ import annotations

import math
from numbers import Real
from typing import Any
from collections.abc import Callable, Sequence

import numpy as np

__all__ = ["real_number", "finite_number", "workspace", "configuration"]


def real_number(value: Any, what: str) -> float:
    """``value`` as a float; ``TypeError`` unless it is a real number (bools excluded)."""
    if isinstance(value, bool) or not isinstance(value, (Real, np.integer, np.floating)):
        raise TypeError(f"{what} must be a real number, got {value!r}")
    try:
        return float(value)
    except OverflowError:  # an int (or Fraction) beyond the largest float
        raise ValueError(f"{what} must be finite, got a number too large for a float (about 10^{len(str(abs(int(value)))) - 1})") from None


def finite_number(value: Any, what: str) -> float:
    """``value`` as a finite float: :func:`real_number`, then ``ValueError`` for inf or nan."""
    number = real_number(value, what)
    if not math.isfinite(number):
        raise ValueError(f"{what} must be finite, got {value!r}")
    return number


def workspace(robot_radius: Any, Xmax: Any, Ymax: Any) -> tuple[float, float, float]:
    """A disk robot's radius and its workspace [0, Xmax] x [0, Ymax], checked.

    Returns:
        ``(r, Xmax, Ymax)`` as floats.

    Raises:
        TypeError: a value is not a real number.
        ValueError: a value is not finite, r < 0, or Xmax / Ymax is not larger than 2r.
    """
    r = finite_number(robot_radius, "robot_radius")
    if r < 0:
        raise ValueError(f"robot_radius must be >= 0, got {robot_radius!r}")
    sizes = (finite_number(Xmax, "Xmax"), finite_number(Ymax, "Ymax"))
    for name, value in zip(("Xmax", "Ymax"), sizes):
        if value <= 2 * r:
            raise ValueError(
                f"{name} = {value:g} must be larger than the robot's diameter 2r = {2 * r:g}, "
                f"or the robot does not fit in the workspace"
            )
    return r, sizes[0], sizes[1]


def configuration(
    q: Any,
    name: str,
    world: Any,
    colliding_obstacle: Callable[[Sequence[float]], int | None],
) -> tuple[float, ...]:
    """A start or goal configuration (qI / qG), checked: 2 or 3 finite numbers, its position
    in the closed box [r, Xmax - r] x [r, Ymax - r] and not in collision.

    Args:
        q: ``(x, y)`` or ``(x, y, theta)``.
        name: what to call it in messages ("qI", "qG").
        world: the :class:`diskplan.world.World` (its planning radius R, box and obstacles).
        colliding_obstacle: the planner's collision test of a position: the index (into
            ``obstacles``) of an obstacle the robot there touches, or None.

    Returns:
        The entries as a tuple of floats (2 or 3 of them).

    Raises:
        TypeError: q is not a sequence, or an entry is not a real number.
        ValueError: wrong length, an entry not finite, outside the box, or in collision
            (the message names the obstacle, its centre's distance and r + r_o).
    """
    if isinstance(q, (str, bytes)) or not hasattr(q, "__len__"):
        raise TypeError(f"{name} must be (x, y) or (x, y, theta), got {q!r}")
    if len(q) not in (2, 3):
        raise ValueError(f"{name} must have 2 entries (x, y) or 3 (x, y, theta), got {len(q)}: {q!r}")
    values = tuple(finite_number(v, f"{name}[{i}]") for i, v in enumerate(q))
    r, obstacles = world.radius, world.obstacles
    for axis, value, size, (low, high) in (("x", values[0], world.Xmax, world.bounds[0]), ("y", values[1], world.Ymax, world.bounds[1])):
        # The bounds' upper ends are rounded down: the float test is exact.
        if not low <= value <= high:
            raise ValueError(
                f"{name} {axis} = {value:g} is outside [{low:g}, {high:g}]: a robot of radius "
                f"{_radius_words(world)} centred there would leave the workspace [0, {size:g}]"
            )
    hit = colliding_obstacle(values)
    if hit is not None:
        ox, oy, orad = (float(v) for v in obstacles[hit])
        distance = math.hypot(values[0] - ox, values[1] - oy)
        raise ValueError(
            f"{name} = ({values[0]:g}, {values[1]:g}) is in collision with obstacle {hit} "
            f"(x={ox:g}, y={oy:g}, r={orad:g}): the centre is {distance:g} from it, "
            f"not more than {'R' if world.margin else 'r'} + r_o = {r + orad:g}"
            + (f" (R = r + margin = {r:g})" if world.margin else "")
        )
    return values


def _radius_words(world: Any) -> str:
    """The robot's radius for messages: "0.5", or "0.6 (0.5 plus the margin 0.1)"."""
    if not world.margin:
        return f"{world.radius:g}"
    return f"{world.radius:g} ({world.robot_radius:g} plus the margin {world.margin:g})"
