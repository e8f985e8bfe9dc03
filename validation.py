"""Checks of user input shared by the planners: numbers and the workspace.

Each raises at once with a message that names what is wrong: ``TypeError`` for a value
of the wrong type, ``ValueError`` for a value of the right type but out of range.
"""

from __future__ import annotations

import math
from numbers import Real
from typing import Any

import numpy as np

__all__ = ["real_number", "finite_number", "workspace"]


def real_number(value: Any, what: str) -> float:
    """``value`` as a float; ``TypeError`` unless it is a real number (bools excluded)."""
    if isinstance(value, bool) or not isinstance(value, (Real, np.integer, np.floating)):
        raise TypeError(f"{what} must be a real number, got {value!r}")
    return float(value)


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
