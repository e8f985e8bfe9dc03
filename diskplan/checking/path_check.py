"""Checking someone else's path exactly: :func:`check_path` and its :class:`Verdict`.

A path is a polyline of centre positions p[0], ..., p[m-1]. It is valid when it is a
sequence of points of 2 finite numbers each (a third entry, a heading, is ignored and the
verdict says so), p[0] and p[-1] are qI's and qG's positions, every vertex lies in the
closed box of centres [R, Xmax - R] x [R, Ymax - R], and every straight segment keeps a
distance of more than r_o + R from every obstacle's centre (touching is a collision), with
R the planning radius (the robot's radius r, plus the margin if the world has one).

Every yes/no is exact, with the planners' semantics (:class:`diskplan.world.World`): floats
are rationals; the box test compares with the world's bounds (rounded down, so the float
comparison is exact) and each (segment, obstacle) pair is decided by
:func:`diskplan.checking.exact.segment_disk_signs` (a float filter, then ``Fraction`` for
the pairs near a tie). Clearances reported in messages are floats.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from numbers import Real
from typing import Any

import numpy as np

from diskplan.checking.exact import segment_disk_signs
from diskplan.checking.pairs import pair_chunks
from diskplan.world.world import World

__all__ = ["KINDS", "Violation", "Verdict", "check_path", "as_world"]

#: the kinds of violation, in the order a verdict lists them
KINDS = ("type", "empty", "shape", "start", "goal", "box", "collision")


@dataclass(frozen=True)
class Violation:
    """One way a path is not valid.

    Attributes:
        kind: one of :data:`KINDS`: ``"type"`` (the path is not a list, tuple or array of
            points), ``"empty"``, ``"shape"`` (a vertex is not 2 or 3 finite numbers),
            ``"start"`` / ``"goal"`` (p[0] / p[-1] is not qI's / qG's position),
            ``"box"`` (a vertex outside the box of centres: the robot crosses a wall),
            ``"collision"`` (a segment comes within r_o + R of an obstacle's centre).
        message: one line saying what and where.
        segment: index i of the segment p[i] -> p[i + 1] (``"collision"``), else None.
        vertex: index of the vertex (``"shape"``, ``"box"``, ``"start"`` 0, ``"goal"``
            m - 1, and ``"collision"`` of a one-vertex path), else None.
        obstacle: index of the obstacle in the world's list (``"collision"``), else None.
        wall: ``"left"``, ``"right"``, ``"bottom"`` or ``"top"`` (``"box"``), else None.
        clearance: what was found (a float length): for ``"collision"`` the least distance
            between the robot's disk and the obstacle's disk along the segment (negative:
            they overlap by that much); for ``"box"`` the distance from the robot's disk to
            the wall (negative: it crosses it); for ``"start"``/``"goal"`` the distance from
            the given position. None for shape problems.
        required: what the rules ask: the clearance must be more than ``required`` from an
            obstacle and at least ``required`` from a wall (the world's margin, 0 without
            one); an endpoint may be at most ``required`` away (the endpoint tolerance).
        point: where (x, y): the segment's point nearest the obstacle, the vertex, or the
            wrong endpoint; None for shape problems.
    """

    kind: str
    message: str
    segment: int | None = None
    vertex: int | None = None
    obstacle: int | None = None
    wall: str | None = None
    clearance: float | None = None
    required: float | None = None
    point: tuple[float, float] | None = None

    def to_json(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if v is not None}


@dataclass
class Verdict:
    """What :func:`check_path` found. ``bool(verdict)`` is ``verdict.valid``.

    Attributes:
        valid: the path is valid (exact).
        violations: every violation found, in the order of :data:`KINDS`, then by segment or
            vertex, then by obstacle; at most ``max_violations`` of them (``omitted`` counts
            the rest). Shape problems stop the check: a path that is not a sequence of
            points gets no geometric check.
        notes: what was accepted but is not the course's form (a tuple or numpy array for
            the list, 3-entry points whose headings were ignored, numpy or int numbers).
        length: the path's length (float sum of the segments), None when its shape is bad.
        vertices: the number of vertices, None when the path is not a sequence.
        omitted: violations found but not listed.
        points: the vertices as an (m, 2) float array (None when the shape is bad); not
            compared, not in ``repr``.
    """

    valid: bool
    violations: list[Violation] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    length: float | None = None
    vertices: int | None = None
    omitted: int = 0
    points: np.ndarray | None = field(default=None, compare=False, repr=False)

    def __bool__(self) -> bool:
        return self.valid

    @property
    def kinds(self) -> list[str]:
        """The distinct kinds of the violations, in the order of :data:`KINDS`."""
        found = {v.kind for v in self.violations}
        return [k for k in KINDS if k in found]

    def __str__(self) -> str:
        if self.valid:
            head = f"valid path: {self.vertices} vertices, length {self.length:.6g}"
        else:
            total = len(self.violations) + self.omitted
            head = f"invalid path: {total} violation{'s' if total != 1 else ''}"
        lines = [head]
        lines += [f"  - {v.message}" for v in self.violations[:20]]
        hidden = max(0, len(self.violations) - 20) + self.omitted
        if hidden > 0:
            lines.append(f"  ... and {hidden} more")
        lines += [f"  note: {n}" for n in self.notes]
        return "\n".join(lines)

    def to_json(self) -> dict:
        """The verdict as JSON-able data (without ``points``)."""
        return {
            "valid": self.valid,
            "violations": [v.to_json() for v in self.violations],
            "notes": list(self.notes),
            "length": self.length,
            "vertices": self.vertices,
            "omitted": self.omitted,
        }


# ------------------------------------------------------------------------ the world
def as_world(world: Any, margin: float | None = None) -> World:
    """The :class:`World` of ``world``: a World itself; anything with a ``.world`` World (the
    course's planner object); a :class:`diskplan.world.Scenario`, a mapping or any object
    with ``robot_radius``, ``Xmax``, ``Ymax`` and ``obstacles`` (and optionally ``margin``).
    ``margin`` (not None) overrides the world's.

    Raises:
        TypeError: none of these. TypeError, ValueError: the world's own checks.
    """
    if isinstance(world, World):
        if margin is None or margin == world.margin:
            return world
        return World(world.robot_radius, world.Xmax, world.Ymax, world.obstacles, margin=margin)
    inner = getattr(world, "world", None)
    if isinstance(inner, World):
        return as_world(inner, margin)
    keys = ("robot_radius", "Xmax", "Ymax", "obstacles")
    if isinstance(world, Mapping):
        if not all(k in world for k in keys):
            raise TypeError(f"a world mapping needs the keys {', '.join(keys)}; got {', '.join(map(str, world))}")
        values = [world[k] for k in keys]
        own_margin = world.get("margin", 0.0)
    elif all(hasattr(world, k) for k in keys):
        values = [getattr(world, k) for k in keys]
        own_margin = getattr(world, "margin", 0.0)
    else:
        raise TypeError(
            f"world must be a diskplan.World, a diskplan.Scenario or have robot_radius, Xmax, Ymax and obstacles; got {type(world).__name__}"
        )
    return World(*values, margin=own_margin if margin is None else margin)


def _position(q: Any, name: str) -> tuple[float, float] | None:
    """qI / qG as (x, y) floats (None stays None); TypeError / ValueError if malformed."""
    if q is None:
        return None
    if isinstance(q, (str, bytes)) or not hasattr(q, "__len__"):
        raise TypeError(f"{name} must be (x, y) or (x, y, theta), got {q!r}")
    if len(q) not in (2, 3):
        raise ValueError(f"{name} must have 2 or 3 entries, got {len(q)}: {q!r}")
    values = []
    for i, v in enumerate(q):
        if not _is_number(v):
            raise TypeError(f"{name}[{i}] must be a real number, got {v!r}")
        if not math.isfinite(float(v)):
            raise ValueError(f"{name}[{i}] must be finite, got {v!r}")
        values.append(float(v))
    return values[0], values[1]


# ------------------------------------------------------------------------- the shape
def _is_number(v: Any) -> bool:
    return isinstance(v, Real) and not isinstance(v, (bool, np.bool_))


def _describe(v: Any) -> str:
    text = repr(v)
    if len(text) > 60:
        text = text[:57] + "..."
    return f"a {type(v).__name__} ({text})"


def _parse(p: Any, violations: list, notes: list, limit: int) -> np.ndarray | None:
    """The vertices of ``p`` as an (m, 2) float array, or None with the shape violations added."""
    if isinstance(p, np.ndarray):
        notes.append(f"the path is a numpy array (shape {p.shape}, dtype {p.dtype}): read as a list of points")
        if p.dtype.kind in "iuf" and p.ndim == 2 and p.shape[1] in (2, 3):
            values = p.astype(float)
            bad = np.argwhere(~np.isfinite(values))
            for i, axis in bad[:limit].tolist():
                violations.append(Violation("shape", f"vertex {i}: entry {axis} = {values[i, axis]!r} is not finite", vertex=i))
            if len(bad):
                return None
            if p.shape[1] == 3 and len(p):
                notes.append("points have 3 entries: the headings (third entries) are ignored")
            if len(p) == 0:
                violations.append(Violation("empty", "the path is empty (no vertices)"))
                return None
            return np.ascontiguousarray(values[:, :2])
        if p.dtype.kind == "O" and p.ndim in (1, 2):
            p = list(p)
        else:
            violations.append(Violation("type", f"the path is a numpy array of shape {p.shape} and dtype {p.dtype}, not a list of (x, y) points"))
            return None
    if p is None or isinstance(p, (str, bytes, bytearray, Mapping)) or not isinstance(p, Sequence):
        what = "None" if p is None else _describe(p)
        violations.append(Violation("type", f"the path is {what}, not a list of (x, y) points"))
        return None
    if not isinstance(p, list):
        notes.append(f"the path is a {type(p).__name__}, not a list: read as a list")
    if len(p) == 0:
        violations.append(Violation("empty", "the path is empty (no vertices)"))
        return None
    out = np.empty((len(p), 2))
    headings, kinds = [], set()
    problems = 0
    for i, q in enumerate(p):
        container = type(q).__name__
        if isinstance(q, np.ndarray) and q.ndim == 1:
            container = "numpy array"
            q = q.tolist()
        elif isinstance(q, (str, bytes, np.ndarray)) or not isinstance(q, Sequence):
            problems += 1
            if problems <= limit:
                violations.append(Violation("shape", f"vertex {i} is {_describe(q)}, not (x, y)", vertex=i))
            continue
        if len(q) not in (2, 3):
            problems += 1
            if problems <= limit:
                violations.append(Violation("shape", f"vertex {i} has {len(q)} entries, not 2 (x, y) or 3 (x, y, theta): {_describe(q)}", vertex=i))
            continue
        if len(q) == 3:
            headings.append(i)
        for axis, v in enumerate(q):
            if not _is_number(v):
                problems += 1
                if problems <= limit:
                    violations.append(Violation("shape", f"vertex {i}: entry {axis} is {_describe(v)}, not a number", vertex=i))
                continue
            if type(v) is not float:
                kinds.add(f"{type(v).__name__} numbers")
            try:
                value = float(v)
            except (OverflowError, ValueError, TypeError):
                value = math.nan
            if not math.isfinite(value):
                problems += 1
                if problems <= limit:
                    text = repr(v) if len(repr(v)) <= 40 else repr(v)[:37] + "..."
                    violations.append(Violation("shape", f"vertex {i}: entry {axis} = {text} is not finite (as a float)", vertex=i))
            elif axis < 2:
                out[i, axis] = value
        if container != "tuple":
            kinds.add(f"{container} vertices")
    if problems:
        return None
    if kinds:
        notes.append("not tuples of floats, read as floats: " + ", ".join(sorted(kinds)))
    if headings:
        which = "every vertex" if len(headings) == len(p) else f"{len(headings)} of {len(p)} vertices (the first: vertex {headings[0]})"
        notes.append(f"points have 3 entries at {which}: the headings (third entries) are ignored")
    return out


# ------------------------------------------------------------------------ the check
def _xy(point: np.ndarray | Sequence[float]) -> str:
    return f"({float(point[0]):.6g}, {float(point[1]):.6g})"


def _exactly(found: float, required: float, strict: bool) -> str:
    """A remark for a clearance whose float value looks allowed though the exact one is not."""
    allowed = found > required if strict else found >= required
    return " (exactly it is not: the difference is below float rounding)" if allowed else ""


def check_path(
    world: Any,
    qI: Sequence[float] | None,
    qG: Sequence[float] | None,
    p: Any,
    *,
    margin: float | None = None,
    endpoint_tolerance: float = 0.0,
    max_violations: int = 100,
) -> Verdict:
    """Whether ``p`` is a valid path from qI to qG in ``world``, exactly, and every violation.

    Args:
        world: a :class:`diskplan.World` (its margin counts), the course's planner object,
            a :class:`diskplan.Scenario` (a world file's record), a mapping or any object
            with ``robot_radius``, ``Xmax``, ``Ymax``, ``obstacles`` (obstacles as
            ``(x, y, r)`` or objects with ``.x .y .r``) and optionally ``margin``
            (:func:`as_world`).
        qI, qG: ``(x, y)`` or ``(x, y, theta)``: p[0] and p[-1] must be these positions
            (float equality, or within ``endpoint_tolerance``); None skips that check.
        p: the path: a list, tuple or numpy array of points, each a list, tuple or array of
            2 numbers (x, y), or 3 (x, y, theta: the heading is ignored, and the notes say
            so). Anything else is a violation (``"type"``, ``"shape"``), not an exception.
        margin: overrides the world's margin (a length >= 0; None keeps the world's).
        endpoint_tolerance: how far (Euclidean, float) p[0] / p[-1] may be from qI / qG;
            0 asks for equality.
        max_violations: at most this many violations are listed (the verdict's ``omitted``
            counts the rest); the decision is the same.

    Returns:
        A :class:`Verdict`. An empty path is a violation (``"empty"``): whether "no path"
        is the right answer is the caller's question (the grader's).

    Raises:
        TypeError, ValueError: the world, qI or qG (not p) is malformed, or a bad option.

    A 1000-vertex path against 1000 obstacles takes about 20 ms: a uniform grid culls the
    (segment, obstacle) pairs (every pair is tested when there are at most 4096), the
    candidates are tested in vectorised passes, Fractions only for the pairs near a tie.
    """
    w = as_world(world, margin)
    start, goal = _position(qI, "qI"), _position(qG, "qG")
    if isinstance(endpoint_tolerance, bool) or not isinstance(endpoint_tolerance, Real) or not endpoint_tolerance >= 0 or not math.isfinite(endpoint_tolerance):
        raise ValueError(f"endpoint_tolerance must be a finite length >= 0, got {endpoint_tolerance!r}")
    if isinstance(max_violations, bool) or not isinstance(max_violations, int) or max_violations < 1:
        raise ValueError(f"max_violations must be an int >= 1, got {max_violations!r}")
    violations: list[Violation] = []
    notes: list[str] = []
    points = _parse(p, violations, notes, max_violations)
    if points is None:
        vertices = len(p) if isinstance(p, (Sequence, np.ndarray)) and not isinstance(p, (str, bytes)) else None
        return Verdict(False, violations[:max_violations], notes, None, vertices, max(0, len(violations) - max_violations))
    m = len(points)
    found: list[Violation] = []
    tolerance = float(endpoint_tolerance)
    for kind, index, target, name in (("start", 0, start, "qI"), ("goal", m - 1, goal, "qG")):
        if target is None:
            continue
        x, y = float(points[index, 0]), float(points[index, 1])
        if (x, y) != target:
            distance = math.hypot(x - target[0], y - target[1])
            if tolerance == 0.0 or not distance <= tolerance:
                which = "p[0]" if kind == "start" else "p[-1]"
                found.append(Violation(kind, f"{which} = {_xy((x, y))} is not {name}'s position {_xy(target)} (off by {distance:.3g})", vertex=index, clearance=distance, required=tolerance, point=(x, y)))
    box, unlisted_box = _box_violations(w, points, max_violations)
    collisions, unlisted = _collisions(w, points, max_violations)
    found += box + collisions
    unlisted += unlisted_box
    order = {k: i for i, k in enumerate(KINDS)}
    found.sort(key=lambda v: (order[v.kind], v.segment if v.segment is not None else -1, v.vertex if v.vertex is not None else -1, v.obstacle if v.obstacle is not None else -1))
    length = float(np.hypot(*(points[1:] - points[:-1]).T).sum()) if m > 1 else 0.0
    omitted = max(0, len(found) - max_violations) + unlisted
    return Verdict(not found, found[:max_violations], notes, length, m, omitted, points)


def _box_violations(world: World, points: np.ndarray, limit: int) -> tuple[list[Violation], int]:
    """Vertices outside the closed box of centres (exact: the bounds are rounded down): the
    first ``limit`` (vertex, wall) violations, and how many more there are."""
    (xmin, xmax), (ymin, ymax) = world.bounds
    x, y = points[:, 0], points[:, 1]
    out = []
    r, margin = world.robot_radius, world.margin
    low_x, high_x, low_y, high_y = x < xmin, x > xmax, y < ymin, y > ymax
    total = int(np.count_nonzero(low_x) + np.count_nonzero(high_x) + np.count_nonzero(low_y) + np.count_nonzero(high_y))
    outside = np.flatnonzero(low_x | high_x | low_y | high_y)
    for i in outside[:limit].tolist():
        px, py = float(x[i]), float(y[i])
        for wall, bad, clearance in (
            ("left", px < xmin, px - r),
            ("right", px > xmax, world.Xmax - px - r),
            ("bottom", py < ymin, py - r),
            ("top", py > ymax, world.Ymax - py - r),
        ):
            if bad:
                verb = f"crosses the {wall} wall by {-clearance:.3g}" if clearance < 0 else f"keeps only {clearance:.3g} from the {wall} wall"
                rule = f"at least the margin {margin:.3g}" if margin else "at least 0"
                out.append(Violation(
                    "box", f"vertex {i} {_xy((px, py))} is outside the box of centres: the robot (r = {r:g}) {verb}; it must keep {rule}{_exactly(clearance, margin, False)}",
                    vertex=i, wall=wall, clearance=clearance, required=margin, point=(px, py),
                ))
    return out[:limit], total - min(len(out), limit)


def _collisions(world: World, points: np.ndarray, limit: int) -> tuple[list[Violation], int]:
    """(segment, obstacle) pairs that touch or overlap, decided exactly: the first ``limit``
    as violations, and how many more there are."""
    n = len(world)
    if n == 0:
        return [], 0
    single = len(points) == 1
    starts = points[:1] if single else points[:-1]
    ends = points[:1] if single else points[1:]
    obstacles = world.obstacles
    hits_seg, hits_obs, hits_d2, hits_t = [], [], [], []
    for a, k in pair_chunks(starts, ends, obstacles[:, :2], world.grown_radii):
        sign, d2, t = segment_disk_signs(starts[a, 0], starts[a, 1], ends[a, 0], ends[a, 1], obstacles[k, 0], obstacles[k, 1], obstacles[k, 2], world.radius)
        hit = np.flatnonzero(sign <= 0)
        hits_seg.append(a[hit]), hits_obs.append(k[hit]), hits_d2.append(d2[hit]), hits_t.append(t[hit])
    if not hits_seg:
        return [], 0
    out: list[Violation] = []
    hit_seg, hit_obs = np.concatenate(hits_seg), np.concatenate(hits_obs)
    hit_d2, hit_t = np.concatenate(hits_d2), np.concatenate(hits_t)
    r, margin = world.robot_radius, world.margin
    rule = f"more than the margin {margin:.3g}" if margin else "more than 0"
    for j in range(min(hit_seg.size, limit)):
        i, k = int(hit_seg[j]), int(hit_obs[j])
        ox, oy, ro = (float(v) for v in obstacles[k])
        clearance = math.sqrt(float(hit_d2[j])) - ro - r
        a, b = starts[i], ends[i]
        t = float(hit_t[j])
        point = (float(a[0] + t * (b[0] - a[0])), float(a[1] + t * (b[1] - a[1])))
        what = f"obstacle {k} (x {ox:g}, y {oy:g}, r {ro:g})"
        if clearance < 0:
            verb = f"overlaps {what} by {-clearance:.3g}"
        elif clearance == 0:
            verb = f"touches {what}"
        else:
            verb = f"comes within {clearance:.3g} of {what}"
        where = f"vertex 0 {_xy(a)}" if single else f"segment {i} {_xy(a)} -> {_xy(b)}"
        out.append(Violation(
            "collision",
            f"{where}: the robot {verb} at {_xy(point)}; it must keep {rule}{_exactly(clearance, margin, True)}",
            segment=None if single else i, vertex=0 if single else None, obstacle=k, clearance=clearance, required=margin, point=point,
        ))
    return out, max(0, hit_seg.size - limit)
