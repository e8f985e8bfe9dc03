"""The proof that no path exists, as an object: a closed chain of obstacles and walls.

:class:`BarrierCertificate` is what :func:`barrier.find_barrier` and every planner's
``last_result.certificate`` give; :func:`chain_polygon` builds the chain's polygon, the
curve in the forbidden set whose winding numbers about qI and qG differ. The search for
such a chain is :class:`barrier.ContactGraph`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any
from collections.abc import Sequence

import numpy as np

__all__ = ["WALLS", "WALLS_COUNTER_CLOCKWISE", "BarrierCertificate", "far_point", "far_corner", "chain_polygon", "wall_routes"]


#: the walls' names: x = 0, x = Xmax, y = 0, y = Ymax
WALLS = ("left", "right", "bottom", "top")
#: the walls counter-clockwise round the box: a route outside it passes them in this order
WALLS_COUNTER_CLOCKWISE = ("bottom", "right", "top", "left")


@dataclass(frozen=True)
class BarrierCertificate:
    """A closed chain of obstacles and walls that separates qI from qG: the proof that no
    path exists.

    Attributes:
        chain: obstacle indices (positions in the caller's ``circular_obstacles``, plain
            ints) and wall names (``"left"`` x = 0, ``"right"`` x = Xmax, ``"bottom"``
            y = 0, ``"top"`` y = Ymax), read cyclically (the last item is followed by the
            first). Consecutive obstacles touch in C-space (|c_i - c_j| <= r_i + r_j + 2r);
            an obstacle next to a wall reaches it (left: x_i - r_i <= 2r, right:
            x_i + r_i >= Xmax - 2r, bottom: y_i - r_i <= 2r, top: y_i + r_i >= Ymax - 2r);
            consecutive walls are adjacent sides of the box, joined round the corner between
            them outside the workspace. Walls, if any, come last; no obstacle repeats.
        around: ``"qG"`` or ``"qI"``: the point the chain encloses, i.e. whose winding is
            non-zero. If both windings are non-zero (a chain that crosses itself), the one
            of larger absolute winding, and ``"qG"`` when they are equal and opposite.
        winding: (winding number about qI, winding number about qG) of :attr:`polygon`,
            ints; they differ, and the chain is oriented so that the winding about
            :attr:`around` is positive (counter-clockwise).
        far_box: ``(x_low, y_low, x_high, y_high)``, the far lines beyond the walls:
            x = x_low < 0 beyond the left wall, y = y_low < 0 beyond the bottom,
            x = x_high > Xmax, y = y_high > Ymax.
        polygon: the chain's polygon as a list of (x, y) vertices, closed implicitly
            (:func:`chain_polygon`): each obstacle gives its centre; each wall w gives the
            projection onto w's far line of the obstacle before it (if an obstacle comes
            before), then the far corner between w and the next wall (if a wall comes
            next) or the projection onto w's far line of the next obstacle. A
            construction: it copies centre coordinates and far-line coordinates, so no
            vertex rounds beyond the far lines themselves (``Xmax + M`` and ``Ymax + M``
            round to nearest, M = max(Xmax, Ymax)). It lies in the forbidden set: a
            segment between touching centres lies in the two disks, and the straight
            piece from a centre to its far line lies in the disk up to the wall and
            outside the box beyond it.

    ``str(certificate)`` says it in words, e.g. "obstacles 3, 7, 12 and the left wall form
    a closed barrier around qG".
    """

    chain: list
    around: str
    winding: tuple
    far_box: tuple
    polygon: list

    def __str__(self) -> str:
        obstacles = [str(item) for item in self.chain if not isinstance(item, str)]
        walls: list[str] = []
        for item in self.chain:
            if isinstance(item, str) and item not in walls:
                walls.append(item)
        if len(obstacles) == 1:
            subject = f"obstacle {obstacles[0]}"
        elif walls:
            subject = "obstacles " + ", ".join(obstacles)
        else:
            subject = "obstacles " + ", ".join(obstacles[:-1]) + " and " + obstacles[-1]
        if walls:
            names = walls[0] if len(walls) == 1 else ", ".join(walls[:-1]) + " and " + walls[-1]
            subject += f" and the {names} wall" + ("s" if len(walls) > 1 else "")
        return f"{subject} form a closed barrier around {self.around}"


def far_point(x: float, y: float, wall: str, far_box: tuple) -> tuple[float, float]:
    """The projection of (x, y) onto the far line beyond ``wall``."""
    x_low, y_low, x_high, y_high = far_box
    if wall == "left":
        return (x_low, y)
    if wall == "right":
        return (x_high, y)
    if wall == "bottom":
        return (x, y_low)
    return (x, y_high)


def far_corner(first: str, second: str, far_box: tuple) -> tuple[float, float]:
    """The far corner between two adjacent walls."""
    x_low, y_low, x_high, y_high = far_box
    pair = {first, second}
    if len(pair) != 2 or pair in ({"left", "right"}, {"bottom", "top"}):
        raise ValueError(f"walls {first!r} and {second!r} are not adjacent sides of the box")
    x = x_low if "left" in pair else x_high
    y = y_low if "bottom" in pair else y_high
    return (x, y)


def chain_polygon(chain: Sequence[Any], obstacles: np.ndarray, far_box: tuple) -> list[tuple[float, float]]:
    """The polygon of a barrier chain, as :class:`BarrierCertificate` defines it.

    Args:
        chain: obstacle indices and wall names, read cyclically.
        obstacles: (n, 3) array of (x, y, r_o) (:func:`obstacle.parse_circular_obstacles`).
        far_box: ``(x_low, y_low, x_high, y_high)``, the far lines.

    Returns:
        The vertices, a list of (x, y) tuples of floats (the last joins the first).
    """
    def centre(item):
        return float(obstacles[item][0]), float(obstacles[item][1])

    vertices = []
    count = len(chain)
    for k, item in enumerate(chain):
        if not isinstance(item, str):
            vertices.append(centre(item))
            continue
        before, after = chain[k - 1], chain[(k + 1) % count]
        if not isinstance(before, str):
            vertices.append(far_point(*centre(before), item, far_box))
        if isinstance(after, str):
            vertices.append(far_corner(item, after, far_box))
        else:
            vertices.append(far_point(*centre(after), item, far_box))
    return vertices


def wall_routes(entering: str, leaving: str) -> list[list[str]]:
    """The routes round the outside of the box from wall ``entering`` to wall ``leaving``:
    counter-clockwise and clockwise (and straight along the far line for one wall)."""
    forward = list(WALLS_COUNTER_CLOCKWISE)
    backward = forward[::-1]
    routes = []
    for order in (forward, backward):
        start = order.index(entering)
        walk = [entering]
        while True:
            walk.append(order[(start + len(walk)) % 4])
            if walk[-1] == leaving:
                break
        routes.append(walk)
    if entering == leaving:
        routes.insert(0, [entering])
    return routes
