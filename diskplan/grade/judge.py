"""Judging one answer: what a submission returned for one world, against the known answer.

The statuses (:data:`STATUSES`), best first:

- ``ok``: a valid path where a path exists, or ``[]`` where none exists.
- ``too_long``: a valid path longer than ``max_ratio`` times the optimum (only with that option).
- ``missed``: ``[]`` where a path exists (the optimum's length is shown).
- ``wrong``: a path where no path exists (the proof is shown: the barrier certificate).
- ``invalid``: a path that collides, leaves the box or does not start at qI / end at qG.
- ``bad_return``: not ``(G, path)``, or a path that is not a sequence of points.
- ``raised``: the constructor or ``plan`` raised (``SystemExit`` too).
- ``timeout``: no answer within the time limit (the process was killed).
- ``crashed``: the process died during the call (a signal, ``os._exit``, out of memory).
- ``broken``: the submission could not be loaded (no ``midterm.py``, no class, import failed).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from diskplan.checking.path_check import Verdict, check_path
from diskplan.grade.wire import decode
from diskplan.random_worlds import GeneratedWorld

__all__ = ["STATUSES", "RIGHT", "WorldResult", "judge", "failed_result", "answer_text"]

STATUSES = ("ok", "too_long", "missed", "wrong", "invalid", "bad_return", "raised", "timeout", "crashed", "broken")
#: the statuses that earn a world's points
RIGHT = ("ok",)


@dataclass
class WorldResult:
    """The grade of one answer.

    Attributes:
        index: the world's position in the run; world: its record (name, kind, answer).
        status: one of :data:`STATUSES`; message: one line saying why.
        seconds: wall-clock time of the call (constructor and ``plan``) in the child, or the
            limit for a timeout; construct_seconds, plan_seconds: its parts (None if unknown).
        length: the path's length; ratio: length / optimum (valid paths only).
        verdict: :func:`diskplan.check_path`'s verdict on the path (None without a path).
        draw: "ok", "failed: <error>", "no draw method", "timed out", "not checked" or
            "skipped" (``--no-draw``).
        graph: what the child saw of G (type, vertex count); output: what the call printed
            (truncated; ``output_chars`` counts all); exception: type, message, traceback.
        notes: what was accepted but is not the course's form.
        points: the path's vertices, (m, 2) floats (for pictures), or None.
    """

    index: int
    world: GeneratedWorld
    status: str
    message: str
    seconds: float | None = None
    construct_seconds: float | None = None
    plan_seconds: float | None = None
    length: float | None = None
    ratio: float | None = None
    verdict: Verdict | None = None
    draw: str = "not checked"
    graph: dict = field(default_factory=dict)
    output: str = ""
    output_chars: int = 0
    exception: dict | None = None
    notes: list = field(default_factory=list)
    points: np.ndarray | None = field(default=None, repr=False, compare=False)

    @property
    def right(self) -> bool:
        return self.status in RIGHT

    def to_json(self, *, path: bool | None = None) -> dict:
        """JSON-able data; the path's vertices only for answers that are not right
        (``path`` True or False forces it)."""
        world = self.world
        data = {
            "world": self.index,
            "name": world.name,
            "kind": world.kind,
            "solvable": world.solvable,
            "optimal_length": world.optimal_length,
            "status": self.status,
            "message": self.message,
            "seconds": self.seconds,
            "construct_seconds": self.construct_seconds,
            "plan_seconds": self.plan_seconds,
            "length": self.length,
            "ratio": self.ratio,
            "draw": self.draw,
            "graph": self.graph,
            "notes": self.notes,
            "output": self.output,
            "output_chars": self.output_chars,
        }
        if not world.solvable and world.certificate is not None:
            data["certificate"] = str(world.certificate)
        if self.verdict is not None:
            data["verdict"] = self.verdict.to_json()
        if self.exception is not None:
            data["exception"] = self.exception
        if (path if path is not None else not self.right) and self.points is not None:
            data["path"] = self.points.tolist()
        return data


def failed_result(index: int, world: GeneratedWorld, status: str, message: str, **fields: Any) -> WorldResult:
    """A result for a call that gave no answer (timeout, crashed, broken)."""
    return WorldResult(index, world, status, message, **fields)


def _is_empty(path: Any) -> bool:
    if isinstance(path, np.ndarray):
        return path.size == 0
    return isinstance(path, (list, tuple)) and len(path) == 0


def answer_text(world: GeneratedWorld) -> str:
    """The known answer in words: "a path exists (the shortest is L long)" or "no path exists: <the barrier>"."""
    if world.solvable:
        return f"a path exists (the shortest is {world.optimal_length:.6g} long)" if world.optimal_length is not None else "a path exists"
    return f"no path exists: {world.certificate}" if world.certificate is not None else "no path exists"


def judge(index: int, world: GeneratedWorld, event: dict, *, max_ratio: float | None = None) -> WorldResult:
    """The grade of the child's ``planned`` event for ``world``."""
    times = dict(seconds=event.get("seconds"), construct_seconds=event.get("construct_seconds"), plan_seconds=event.get("plan_seconds"))
    output = dict(output=event.get("output", ""), output_chars=event.get("output_chars", 0), graph=event.get("graph", {}))
    if event.get("status") == "raised":
        error = event.get("exception", {})
        where = "plan" if event.get("construct_seconds") is not None else "the constructor"
        return WorldResult(index, world, "raised", f"{where} raised {error.get('type')}: {error.get('message')}", exception=error, **times, **output)
    if "returned" in event:
        returned = event["returned"]
        what = f"a {returned['type']} of {returned['length']} items" if returned.get("length") is not None else f"{returned['type']} {returned['repr']}"
        return WorldResult(index, world, "bad_return", f"plan returned {what}, not (G, path)", **times, **output)
    notes = []
    if event.get("returned_type") not in (None, "tuple"):
        notes.append(f"plan returned a {event['returned_type']}, not a tuple (G, path): read as one")
    path, problem = decode(event.get("path"))
    if problem:
        return WorldResult(index, world, "bad_return", problem, notes=notes, **times, **output)
    if path is None:
        return WorldResult(index, world, "bad_return", "the path is None (the course's answer for no path is [])", notes=notes, **times, **output)
    if _is_empty(path):
        if world.solvable:
            return WorldResult(index, world, "missed", f"returned [] but {answer_text(world)}", notes=notes, **times, **output)
        return WorldResult(index, world, "ok", f"returned [], right: {answer_text(world)}", notes=notes, **times, **output)
    verdict = check_path(world, world.qI, world.qG, path)
    notes += verdict.notes
    fields = dict(verdict=verdict, length=verdict.length, points=verdict.points, notes=notes, **times, **output)
    if verdict.points is None:
        return WorldResult(index, world, "bad_return", verdict.violations[0].message if verdict.violations else "the path is malformed", **fields)
    first = verdict.violations[0].message if verdict.violations else ""
    more = len(verdict.violations) + verdict.omitted - 1
    found = f"{first}" + (f" (and {more} more violation{'s' if more > 1 else ''})" if more > 0 else "")
    if not world.solvable:
        why = found if not verdict.valid else "check_path found no violation: a grader inconsistency, please report it"
        return WorldResult(index, world, "wrong", f"returned a path but {answer_text(world)}; {why}", **fields)
    if not verdict.valid:
        return WorldResult(index, world, "invalid", found, **fields)
    optimum = world.optimal_length
    ratio = None
    if optimum is not None:
        ratio = verdict.length / optimum if optimum > 0 else (1.0 if verdict.length == 0 else math.inf)
    fields["ratio"] = ratio
    against = f", {ratio:.4f} x the optimum {optimum:.6g}" if ratio is not None else ""
    if max_ratio is not None and ratio is not None and ratio > max_ratio:
        return WorldResult(index, world, "too_long", f"valid path of length {verdict.length:.6g}{against}: over the allowed {max_ratio:g} x", **fields)
    return WorldResult(index, world, "ok", f"valid path of length {verdict.length:.6g}{against}", **fields)
