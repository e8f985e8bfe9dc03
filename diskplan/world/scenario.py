"""Reading and writing planning worlds as JSON.

The JSON world format (docs/worlds.md), for example::

    {"name": "course_default", "robot_radius": 0.5, "Xmax": 6.0, "Ymax": 5.0,
     "obstacles": [[3.0, 1.5, 1.12], [2.5, 3.0, 0.5]],
     "qI": [1.0, 1.0, 0.0], "qG": [5.0, 3.0, 0.0], "solvable": true}

``solvable`` and ``note`` are optional; any further keys are kept in ``Scenario.extra`` and
written back (:func:`diskplan.random_world` stores its known answer there). :func:`load_world` checks the file's shape and
raises ``ValueError`` with one line naming the problem; the planner checks the geometry.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from typing import Any

__all__ = ["Scenario", "COURSE_EXAMPLE", "load_world", "save_world"]


@dataclass
class Scenario:
    """A planning problem: robot, workspace, obstacles, start and goal."""

    name: str
    robot_radius: float
    Xmax: float
    Ymax: float
    obstacles: list[tuple[float, float, float]]
    qI: tuple[float, ...]
    qG: tuple[float, ...]
    solvable: bool | None = None
    note: str = ""
    extra: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        data = {
            "name": self.name,
            "robot_radius": self.robot_radius,
            "Xmax": self.Xmax,
            "Ymax": self.Ymax,
            "obstacles": [list(o) for o in self.obstacles],
            "qI": list(self.qI),
            "qG": list(self.qG),
        }
        if self.solvable is not None:
            data["solvable"] = self.solvable
        if self.note:
            data["note"] = self.note
        for key, value in self.extra.items():
            data.setdefault(key, value)  # further keys (e.g. a known answer) round-trip
        return data


#: the course's example: r = 0.5 in [0, 6] x [0, 5], two obstacles
COURSE_EXAMPLE = Scenario(
    name="course_default",
    robot_radius=0.5,
    Xmax=6.0,
    Ymax=5.0,
    obstacles=[(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)],
    qI=(1.0, 1.0),
    qG=(5.0, 3.0),
    solvable=True,
)


def _number(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{where} must be a number, got {value!r}")
    if not math.isfinite(value):
        raise ValueError(f"{where} must be finite, got {value!r}")
    return float(value)


def _numbers(value: Any, where: str, lengths: tuple[int, ...]) -> tuple[float, ...]:
    if not isinstance(value, list) or len(value) not in lengths:
        expected = " or ".join(str(n) for n in lengths)
        raise ValueError(f"{where} must be a list of {expected} numbers, got {value!r}")
    return tuple(_number(v, f"{where}[{i}]") for i, v in enumerate(value))


def load_world(path: str) -> Scenario:
    """Read a world file; ``ValueError`` with a one-line reason if it is unusable."""
    try:
        with open(path, encoding="utf-8") as handle:
            data = json.load(handle)
    except FileNotFoundError:
        raise ValueError(f"{path}: no such file") from None
    except OSError as error:
        raise ValueError(f"{path}: cannot read: {error.strerror or error}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as error:
        raise ValueError(f"{path}: not valid JSON: {error}") from None
    if not isinstance(data, dict):
        raise ValueError(f"{path}: the top level must be a JSON object, got {type(data).__name__}")
    missing = [key for key in ("robot_radius", "Xmax", "Ymax", "obstacles", "qI", "qG") if key not in data]
    if missing:
        raise ValueError(f"{path}: missing key(s) {', '.join(missing)}")
    obstacles = data["obstacles"]
    if not isinstance(obstacles, list):
        raise ValueError(f"{path}: obstacles must be a list of [x, y, r], got {type(obstacles).__name__}")
    solvable = data.get("solvable")
    if solvable is not None and not isinstance(solvable, bool):
        raise ValueError(f"{path}: solvable must be true or false, got {solvable!r}")
    return Scenario(
        name=str(data.get("name", os.path.splitext(os.path.basename(path))[0])),
        robot_radius=_number(data["robot_radius"], f"{path}: robot_radius"),
        Xmax=_number(data["Xmax"], f"{path}: Xmax"),
        Ymax=_number(data["Ymax"], f"{path}: Ymax"),
        obstacles=[_numbers(o, f"{path}: obstacle {i}", (3,)) for i, o in enumerate(obstacles)],
        qI=_numbers(data["qI"], f"{path}: qI", (2, 3)),
        qG=_numbers(data["qG"], f"{path}: qG", (2, 3)),
        solvable=solvable,
        note=str(data.get("note", "")),
        extra={k: v for k, v in data.items() if k not in {"name", "robot_radius", "Xmax", "Ymax", "obstacles", "qI", "qG", "solvable", "note"}},
    )


def save_world(world: Scenario, path: str) -> None:
    """Write a world file (indented JSON)."""
    with open(path, "w", encoding="utf-8") as handle:
        json.dump(world.to_json(), handle, indent=1)
        handle.write("\n")
