"""The benchmark's own check of a "no path exists" certificate, independent of the package.

A certificate's ``chain`` is a closed walk of obstacle indices and wall names ("left",
"right", "bottom", "top", matched as words inside the name). It proves that qI and qG
are in different components of the free space when

- each consecutive pair links up (the chain is cyclic; a repeated first element at the
  end is dropped): two obstacles touch or overlap, |c_i - c_j| <= R_i + R_j with
  R = r + r_o, and an obstacle next to a wall reaches it (left: x_i - R_i <= r, ...);
  two walls in a row are joined outside the box. These tests are exact
  (:class:`fractions.Fraction` over the floats' values);
- the closed polygon through the chain winds differently around qI and qG. Obstacle
  links are the segments c_i c_j (inside D_i union D_j); a wall link runs from c_i
  perpendicular to the wall and on to a square far outside the box, and consecutive
  points on that square are joined counter-clockwise along it. Every route outside
  the box adds the same winding around qI and qG (both lie inside), so the difference
  does not depend on the route chosen.

It uses none of the package's code, as :mod:`exact_check` does for paths.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any
from collections.abc import Sequence

import numpy as np

from exact_check import obstacle_array

__all__ = ["WALL_NAMES", "certificate_problems"]

WALL_NAMES = ("left", "right", "bottom", "top")


def _wall_name(element: Any) -> str | None:
    if not isinstance(element, str):
        return None
    words = element.lower().replace("_", " ").replace("-", " ").replace(":", " ").split()
    found = [name for name in WALL_NAMES if name in words]
    return found[0] if len(found) == 1 else None


def _touch(a: np.ndarray, b: np.ndarray, r: float) -> bool:
    """|c_a - c_b| <= (r + r_a) + (r + r_b), exactly."""
    ax, ay, ar, bx, by, br, rr = (Fraction(float(v)) for v in (*a, *b, r))
    return (ax - bx) ** 2 + (ay - by) ** 2 <= (2 * rr + ar + br) ** 2


def _reaches(o: np.ndarray, wall: str, r: float, xmax: float, ymax: float) -> bool:
    """Whether obstacle o's C-space disk meets the wall line (or lies beyond it), exactly."""
    x, y, ro, rr, big_x, big_y = (Fraction(float(v)) for v in (*o, r, xmax, ymax))
    reach = rr + ro
    return {"left": x - reach <= rr, "right": x + reach >= big_x - rr,
            "bottom": y - reach <= rr, "top": y + reach >= big_y - rr}[wall]


def _winding(polygon: np.ndarray, q: Sequence[float]) -> float:
    """Winding number of the closed polygon (k, 2) about q (float; an integer up to rounding)."""
    u = polygon - np.asarray(q[:2], dtype=float)
    v = np.roll(u, -1, axis=0)
    cross = u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]
    dot = np.sum(u * v, axis=1)
    return float(np.sum(np.arctan2(cross, dot)) / (2 * math.pi))


def certificate_problems(chain: Sequence[Any], robot_radius: float, xmax: float, ymax: float, obstacles: Any,
                         q_start: Sequence[float], q_goal: Sequence[float]) -> list[str]:
    """Every reason why ``chain`` does not prove qI and qG separated; empty when it does.

    Args:
        chain: obstacle indices (ints) and wall names, a closed walk.
        robot_radius, xmax, ymax, obstacles: the world (obstacles (n, 3) or objects .x .y .r).
        q_start, q_goal: qI and qG (free positions; extra entries ignored).

    Returns:
        A list of sentences (at most one per link plus one for the winding).
    """
    obs = obstacle_array(obstacles)
    r = float(robot_radius)
    items: list[tuple[str, Any]] = []
    problems: list[str] = []
    for element in chain:
        if isinstance(element, (int, np.integer)) and not isinstance(element, bool):
            if not 0 <= element < len(obs):
                return [f"chain names obstacle {element}, but there are {len(obs)}"]
            items.append(("obstacle", int(element)))
        elif _wall_name(element) is not None:
            items.append(("wall", _wall_name(element)))
        else:
            return [f"chain element {element!r} is neither an obstacle index nor a wall ({', '.join(WALL_NAMES)})"]
    if len(items) > 1 and items[0] == items[-1]:
        items.pop()
    if not any(kind == "obstacle" for kind, _ in items):
        return ["chain holds no obstacle"]
    # the big square far outside the box and every centre
    margin = 1.0 + xmax + ymax
    xlo, xhi = min(0.0, float(obs[:, 0].min())) - margin, max(xmax, float(obs[:, 0].max())) + margin
    ylo, yhi = min(0.0, float(obs[:, 1].min())) - margin, max(ymax, float(obs[:, 1].max())) + margin

    def leg(i: int, wall: str) -> list[tuple[tuple[float, float], bool]]:
        """Points from c_i out to the far square through ``wall`` (flag: on the far square)."""
        x, y = float(obs[i, 0]), float(obs[i, 1])
        inside = {"left": x >= r, "right": x <= xmax - r, "bottom": y >= r, "top": y <= ymax - r}[wall]
        wall_point = {"left": (r, y), "right": (xmax - r, y), "bottom": (x, r), "top": (x, ymax - r)}[wall]
        far = {"left": (xlo, y), "right": (xhi, y), "bottom": (x, ylo), "top": (x, yhi)}[wall]
        return ([(wall_point, False)] if inside else []) + [(far, True)]

    points: list[tuple[tuple[float, float], bool]] = []
    for k, (kind, value) in enumerate(items):
        next_kind, next_value = items[(k + 1) % len(items)]
        if kind == "obstacle":
            points.append(((float(obs[value, 0]), float(obs[value, 1])), False))
            if next_kind == "obstacle" and next_value != value and not _touch(obs[value], obs[next_value], r):
                problems.append(f"obstacles {value} and {next_value} do not touch")
            if next_kind == "wall":
                if not _reaches(obs[value], next_value, r, xmax, ymax):
                    problems.append(f"obstacle {value} does not reach the {next_value} wall")
                points += leg(value, next_value)
        elif next_kind == "obstacle":
            if not _reaches(obs[next_value], value, r, xmax, ymax):
                problems.append(f"obstacle {next_value} does not reach the {value} wall")
            points += leg(next_value, value)[::-1]
    if problems:
        return problems
    polygon = _with_square_routes(points, (xlo, xhi, ylo, yhi))
    difference = _winding(polygon, q_goal) - _winding(polygon, q_start)
    if abs(difference - round(difference)) > 1e-6:
        return [f"winding difference {difference:.9g} is not an integer (a degenerate polygon?)"]
    if round(difference) == 0:
        return ["the chain's polygon winds the same way around qI and qG: it does not separate them"]
    return []


def _with_square_routes(points: list[tuple[tuple[float, float], bool]], square: tuple[float, float, float, float]) -> np.ndarray:
    """The polygon's vertices, with the far square's corners inserted between consecutive far points."""
    xlo, xhi, ylo, yhi = square
    corners = [(xhi, ylo), (xhi, yhi), (xlo, yhi), (xlo, ylo)]  # counter-clockwise, each ends a side

    def position(p: tuple[float, float]) -> float:
        """Counter-clockwise perimeter coordinate in [0, 4): side k runs from corner k - 1 to corner k."""
        x, y = p
        if y == ylo:
            return 0 + (x - xlo) / (xhi - xlo)
        if x == xhi:
            return 1 + (y - ylo) / (yhi - ylo)
        if y == yhi:
            return 2 + (xhi - x) / (xhi - xlo)
        return 3 + (yhi - y) / (yhi - ylo)

    out: list[tuple[float, float]] = []
    for k, (p, far) in enumerate(points):
        out.append(p)
        q, q_far = points[(k + 1) % len(points)]
        if far and q_far:
            s, t = position(p), position(q)
            if t <= s:
                t += 4
            for c in range(math.floor(s) + 1, math.ceil(t)):
                out.append(corners[(c - 1) % 4])
    return np.asarray(out, dtype=float)


def _self_check() -> None:
    """Hand-made certificates whose verdicts are known; raises AssertionError on a wrong one."""
    r = 0.5
    ring = [(5 + 2 * math.cos(a), 5 + 2 * math.sin(a), 0.5) for a in np.linspace(0, 2 * math.pi, 12, endpoint=False)]
    assert certificate_problems(list(range(12)), r, 10, 10, ring, (1, 1), (5, 5)) == []
    assert certificate_problems(list(range(12)) + [0], r, 10, 10, ring, (1, 1), (5, 5)) == []
    # the same ring with qI inside too does not separate them
    assert certificate_problems(list(range(12)), r, 10, 10, ring, (5.3, 5), (5, 5))
    # a gap: obstacle 6 removed from the chain leaves 5 and 7 apart
    assert certificate_problems([k for k in range(12) if k != 6], r, 10, 10, ring, (1, 1), (5, 5))
    # a wall across the box, bottom to top, closed outside through the walls
    wall = [(5.0, y, 0.5) for y in np.arange(0.0, 10.01, 0.9)]
    chain = ["bottom"] + list(range(len(wall))) + ["top"]
    assert certificate_problems(chain, r, 10, 10, wall, (1, 5), (9, 5)) == []
    assert certificate_problems(chain, r, 10, 10, wall, (1, 5), (2, 8))  # both on one side
    assert certificate_problems(["bottom wall"] + list(range(len(wall))) + ["top wall"], r, 10, 10, wall, (1, 5), (9, 5)) == []
    # a disk closing off the corner with the left and bottom walls
    corner = [(2.0, 2.0, 1.7)]  # R = 2 reaches x = r and y = r; (0.35, 0.35) is 2.33 away: free
    assert certificate_problems([0, "left", "bottom"], 0.3, 10, 10, corner, (5, 5), (0.35, 0.35)) == []
    assert certificate_problems([0, "left", "top"], 0.3, 10, 10, corner, (5, 5), (0.35, 0.35))  # 0 does not reach the top
    assert certificate_problems([0, "middle"], 0.3, 10, 10, corner, (5, 5), (0.35, 0.35))


if __name__ == "__main__":
    _self_check()
    print("certificate_check: self-check passed")
