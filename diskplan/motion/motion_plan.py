"""From centre positions to the robot's motion: rotations in place and translations.

The planner returns the centre path p = (x_0, y_0) ... (x_n, y_n). The robot executes
R(theta) (turn in place by theta radians, counter-clockwise positive) and T(d) (drive d
along its heading; d < 0 drives backwards). This module turns p into that sequence,
simulates it, and parameterises the whole motion by s in [0, 1]::

    motions = motions_from_path(qI, qG, p)          # [("R", theta), ("T", d), ...]
    apply_motions(qI, motions)                      # == qG (heading in (-pi, pi])
    tau = motion_parameterisation(qI, motions, rotation_radius=r)
    tau(0.5), tau(np.linspace(0, 1, 100))           # (x, y, theta) / (100, 3) array

Conventions:

- Configurations are ``(x, y)`` (heading 0) or ``(x, y, theta)``, theta in radians.
- Headings are normalised to (-pi, pi] after every rotation (:func:`normalize_angle`),
  so every rotation angle lies in [-pi, pi] and the simulated heading stays bounded.
- The simulation is the robot's own dead reckoning: R(a): theta <- norm(theta + a);
  T(d): x <- x + d cos(theta), y <- y + d sin(theta). :func:`motions_from_path` runs
  the same formulas while it builds the plan and computes each rotation from the
  simulated heading, so rounding errors never accumulate: every translation ends on the
  next vertex of p, and the plan ends at qG, to within a few units of rounding
  (about 1e-15 of the path's extent per segment).
"""

from __future__ import annotations

import math
from typing import Any
from collections.abc import Iterable, Sequence

import numpy as np

from diskplan.world.validation import finite_number

__all__ = ["Motion", "ANGLE_ZERO", "normalize_angle", "motion_waypoints", "apply_motions", "motions_from_path", "total_rotation", "total_translation", "format_motions", "MotionParameterisation", "motion_parameterisation"]


#: a motion: ("R", angle in radians) or ("T", signed distance in the world's length unit)
Motion = tuple[str, float]

#: rotations of at most this many radians are zero up to rounding and are left out
#: (64 ulps of pi: far below any real turn between two segments of a path)
ANGLE_ZERO = 64 * math.ulp(math.pi)

_TWO_PI = 2.0 * math.pi


# ------------------------------------------------------------------ angles
def normalize_angle(theta: Any) -> Any:
    """``theta`` (radians, a float or an array) wrapped into (-pi, pi].

    Floats use ``math.remainder`` (exact: no rounding at all); arrays use numpy's
    floored remainder. Returns a float for a scalar, an array for an array.
    """
    if isinstance(theta, np.ndarray):
        wrapped = np.remainder(theta + math.pi, _TWO_PI) - math.pi  # in [-pi, pi)
        return np.where(wrapped <= -math.pi, math.pi, wrapped)
    wrapped = math.remainder(float(theta), _TWO_PI)  # in [-pi, pi], exact
    return math.pi if wrapped <= -math.pi else wrapped


# --------------------------------------------------------------- validation
def _configuration(q: Any, name: str) -> tuple[float, float, float]:
    """``(x, y)`` or ``(x, y, theta)`` as three floats (heading 0 for two entries)."""
    if isinstance(q, (str, bytes)) or not hasattr(q, "__len__"):
        raise TypeError(f"{name} must be (x, y) or (x, y, theta), got {q!r}")
    if len(q) not in (2, 3):
        raise ValueError(f"{name} must have 2 entries (x, y) or 3 (x, y, theta), got {len(q)}: {q!r}")
    values = [finite_number(v, f"{name}[{i}]") for i, v in enumerate(q)]
    return (values[0], values[1], values[2] if len(values) == 3 else 0.0)


def _path_points(p: Any) -> list[tuple[float, float]]:
    """The path as a list of (x, y) floats; ValueError when empty or malformed."""
    if p is None:
        raise ValueError("there is no path: p is None (the planner found none)")
    if isinstance(p, (str, bytes)) or not hasattr(p, "__len__"):
        raise TypeError(f"p must be a sequence of (x, y) points, got {p!r}")
    if len(p) == 0:
        raise ValueError("there is no path: p is empty (the planner found none), so there is no motion plan")
    points = []
    for i, point in enumerate(p):
        if isinstance(point, (str, bytes)) or not hasattr(point, "__len__"):
            raise TypeError(f"p[{i}] must be an (x, y) point, got {point!r}")
        if len(point) != 2:
            raise ValueError(f"p[{i}] must have 2 entries (x, y), got {len(point)}: {point!r}")
        points.append((finite_number(point[0], f"p[{i}][0]"), finite_number(point[1], f"p[{i}][1]")))
    return points


def _motions(motions: Any) -> list[tuple[str, float]]:
    """Validate a motion list: pairs ("R", angle) / ("T", distance) of finite numbers."""
    if isinstance(motions, (str, bytes)) or not isinstance(motions, Iterable):
        raise TypeError(f"motions must be a list of ('R', angle) / ('T', distance) pairs, got {motions!r}")
    checked = []
    for i, motion in enumerate(motions):
        if isinstance(motion, (str, bytes)) or not hasattr(motion, "__len__") or len(motion) != 2:
            raise TypeError(f"motion {i} must be a pair ('R', angle) or ('T', distance), got {motion!r}")
        kind, amount = motion
        if kind not in ("R", "T"):
            raise ValueError(f"motion {i} has kind {kind!r}: it must be 'R' (rotate) or 'T' (translate)")
        checked.append((kind, finite_number(amount, f"motion {i} ({kind}) amount")))
    return checked


# --------------------------------------------------------------- simulation
def _rotate(theta: float, angle: float) -> float:
    """The heading after R(angle): the robot's formula, normalised to (-pi, pi]."""
    return normalize_angle(theta + angle)


def _translate(x: float, y: float, theta: float, d: float) -> tuple[float, float]:
    """The position after T(d) at heading theta: the robot's formula."""
    return (x + d * math.cos(theta), y + d * math.sin(theta))


def motion_waypoints(qI: Sequence[float], motions: Iterable[Motion]) -> list[tuple[float, float, float]]:
    """The configuration before the first motion and after each one, simulated exactly.

    Args:
        qI: the start, ``(x, y)`` or ``(x, y, theta)``.
        motions: ``[("R", angle), ("T", d), ...]``.

    Returns:
        ``len(motions) + 1`` tuples ``(x, y, theta)``, headings in (-pi, pi]; the first
        is qI (heading normalised), the last is :func:`apply_motions`'s result.

    Raises:
        TypeError, ValueError: malformed qI or motions, naming the culprit.
    """
    x, y, theta = _configuration(qI, "qI")
    theta = normalize_angle(theta)
    waypoints = [(x, y, theta)]
    for kind, amount in _motions(motions):
        if kind == "R":
            theta = _rotate(theta, amount)
        else:
            x, y = _translate(x, y, theta, amount)
        waypoints.append((x, y, theta))
    return waypoints


def apply_motions(qI: Sequence[float], motions: Iterable[Motion]) -> tuple[float, float, float]:
    """Simulate the motions from qI; return the final configuration ``(x, y, theta)``.

    R(a) sets theta to norm(theta + a); T(d) moves the centre by d (cos theta, sin theta);
    norm wraps into (-pi, pi]. qI with two entries has heading 0. No motions: qI itself
    (heading normalised).

    Raises:
        TypeError, ValueError: malformed qI or motions, naming the culprit.
    """
    return motion_waypoints(qI, motions)[-1]


# ------------------------------------------------------------------ planning
def _segments(points: list[tuple[float, float]]) -> list[tuple[float, float, float, float]]:
    """Per segment of positive length: (start x, start y, direction angle, length).

    Repeated vertices (zero-length segments) are skipped: they need no motion.
    """
    segments = []
    for (ax, ay), (bx, by) in zip(points, points[1:]):
        dx, dy = bx - ax, by - ay
        length = math.hypot(dx, dy)
        if length > 0.0:
            segments.append((ax, ay, math.atan2(dy, dx), length))
    return segments


def _choose_directions(theta_start: float, headings: list[float], theta_goal: float, allow_reverse: bool) -> list[bool]:
    """For each segment, whether to drive it backwards, minimising the total rotation.

    Dynamic programming over the two possible headings per segment (the segment's
    direction, or that plus pi for driving backwards), the final turn to theta_goal
    included; the forward-only plan is one of the candidates, so the optimum never turns
    more. Reversing is kept only when it saves more than rounding (ANGLE_ZERO per
    segment), so ties go to driving forwards.
    """
    n = len(headings)
    if not allow_reverse or n == 0:
        return [False] * n

    def turn(a: float, b: float) -> float:
        return abs(normalize_angle(b - a))

    options = [(h, normalize_angle(h + math.pi)) for h in headings]
    cost = [turn(theta_start, options[0][0]), turn(theta_start, options[0][1])]
    back_pointers: list[tuple[int, int]] = []
    for k in range(1, n):
        new_cost, pointers = [], []
        for j in (0, 1):
            via = [cost[i] + turn(options[k - 1][i], options[k][j]) for i in (0, 1)]
            best = 0 if via[0] <= via[1] else 1
            new_cost.append(via[best])
            pointers.append(best)
        cost = new_cost
        back_pointers.append((pointers[0], pointers[1]))
    total = [cost[j] + turn(options[-1][j], theta_goal) for j in (0, 1)]
    state = 0 if total[0] <= total[1] else 1
    choice = [state]
    for pointers in reversed(back_pointers):
        state = pointers[state]
        choice.append(state)
    choice.reverse()
    forward_total = sum(turn(a, b) for a, b in zip([theta_start] + headings, headings + [theta_goal]))
    if min(total) >= forward_total - ANGLE_ZERO * (n + 1):
        return [False] * n
    return [bool(c) for c in choice]


def motions_from_path(qI: Sequence[float], qG: Sequence[float], p: Sequence[Sequence[float]], *, allow_reverse: bool = False) -> list[Motion]:
    """The rotations and translations that drive the robot from qI along p to qG.

    For each segment of p: a rotation in place to face along it (the shortest turn, an
    angle in [-pi, pi]; counter-clockwise positive), then a translation by its length.
    At the end a rotation to qG's heading. Rotations that are zero up to rounding
    (at most :data:`ANGLE_ZERO` rad) are left out, and the translations on either side of
    one are merged into one (no two translations follow each other on one heading);
    repeated vertices of p give no motion, so no translation has zero length.

    Args:
        qI, qG: ``(x, y)`` (heading 0) or ``(x, y, theta)``; theta in radians, any real.
        p: the centre path, a sequence of ``(x, y)`` with ``p[0]`` at qI's position and
            ``p[-1]`` at qG's (exactly, as :meth:`midterm.CircularMobileRobotPathPlanning.plan`
            returns them). A single point (qI and qG at the same place) gives at most one
            rotation.
        allow_reverse: let a segment be driven backwards (``("T", -length)``) when that
            needs less turning; the plan is chosen to minimise the total rotation
            (final turn included), and it never turns more than the forward-only plan.

    Returns:
        ``[("R", theta), ("T", d), ...]`` (angles in radians, distances in the world's
        length unit). :func:`apply_motions` of it ends at qG, heading included (the
        heading normalised to (-pi, pi]), and every translation ends on the next vertex
        of p, to within rounding.

    Raises:
        ValueError: p is empty or None (there is no path), p does not start at qI's
            position or end at qG's, a point or configuration has the wrong length or a
            non-finite entry.
        TypeError: an entry is not a number, or p / a point is not a sequence.
    """
    x_start, y_start, theta_start = _configuration(qI, "qI")
    x_goal, y_goal, theta_goal = _configuration(qG, "qG")
    if not isinstance(allow_reverse, (bool, np.bool_)):
        raise TypeError(f"allow_reverse must be True or False, got {allow_reverse!r}")
    points = _path_points(p)
    if points[0] != (x_start, y_start):
        raise ValueError(f"p must start at qI's position ({x_start!r}, {y_start!r}), but p[0] = {points[0]!r}")
    if points[-1] != (x_goal, y_goal):
        raise ValueError(f"p must end at qG's position ({x_goal!r}, {y_goal!r}), but p[-1] = {points[-1]!r}")
    segments = _segments(points)
    theta_start = normalize_angle(theta_start)
    theta_goal = normalize_angle(theta_goal)
    reverse = _choose_directions(theta_start, [s[2] for s in segments], theta_goal, bool(allow_reverse))

    motions: list[Motion] = []
    theta = theta_start  # the simulated heading, exactly as apply_motions will have it

    def face(target: float) -> bool:
        """Turn to ``target`` unless the turn is zero up to rounding; whether it turned."""
        nonlocal theta
        angle = normalize_angle(target - theta)
        if abs(angle) > ANGLE_ZERO:
            motions.append(("R", angle))
            theta = _rotate(theta, angle)
            return True
        return False

    for (_, _, direction, length), backwards in zip(segments, reverse):
        turned = face(normalize_angle(direction + math.pi) if backwards else direction)
        distance = -length if backwards else length
        if not turned and motions and motions[-1][0] == "T" and (motions[-1][1] > 0) == (distance > 0):
            # The same heading (a vertex where the planner split a straight edge): one
            # translation, the sum of the two.
            motions[-1] = ("T", motions[-1][1] + distance)
        else:
            motions.append(("T", distance))
    face(theta_goal)
    return motions


# ------------------------------------------------------------------- summaries
def total_rotation(motions: Iterable[Motion]) -> float:
    """Sum of |angle| over the rotations (radians)."""
    return float(sum(abs(a) for kind, a in _motions(motions) if kind == "R"))


def total_translation(motions: Iterable[Motion]) -> float:
    """Sum of |d| over the translations (the distance the centre travels)."""
    return float(sum(abs(d) for kind, d in _motions(motions) if kind == "T"))


def format_motions(motions: Iterable[Motion], digits: int = 3) -> str:
    """The plan as ``R(+0.785) T(1.414) ...``: angles signed in radians, distances as given.

    Amounts too small to show with ``digits`` decimals are written in exponent form
    (``R(+4.9e-14)``: a genuine turn at a path vertex that is collinear up to rounding),
    so no motion prints as zero. An empty plan (nothing to do) gives ``"(no motion)"``.
    """
    parts = []
    for kind, amount in _motions(motions):
        small = amount != 0.0 and abs(amount) < 0.5 * 10.0 ** (-digits)
        if kind == "R":
            parts.append(f"R({amount:+.1e})" if small else f"R({amount:+.{digits}f})")
        else:
            parts.append(f"T({amount:.1e})" if small else f"T({amount:.{digits}f})")
    return " ".join(parts) if parts else "(no motion)"


# ------------------------------------------------------------ parameterisation
class MotionParameterisation:
    """tau(s), s in [0, 1]: the configuration along the whole motion, rotations included.

    The parameter runs at constant speed of the robot's rim: a translation by d takes
    |d|, a rotation by a takes ``rotation_radius * |a|`` (the arc length a point on the
    rim of a disk of that radius sweeps). With the robot's radius, no point of the robot
    moves faster than 1 length per length of s, and turns take time in proportion to
    their size. Within a motion the configuration is interpolated linearly (position
    along the translation, heading along the rotation), so tau is continuous (the
    heading modulo 2 pi: it is reported in (-pi, pi]).

    Attributes:
        waypoints: (m + 1, 3) array, the configuration before the first and after each motion.
        breakpoints: (m + 1,) array of s at those configurations (0 ... 1).
        total_length: the motion's length in the weighting above (0 for no motion).

    ``tau(0)`` is qI (heading normalised) and ``tau(1)`` is ``apply_motions(qI, motions)``
    exactly. Without motions, tau(s) is qI for every s.
    """

    def __init__(self, qI: Sequence[float], motions: Iterable[Motion], rotation_radius: float = 1.0):
        radius = finite_number(rotation_radius, "rotation_radius")
        if not radius > 0:
            raise ValueError(f"rotation_radius must be positive (a zero radius makes rotations take no time), got {rotation_radius!r}")
        self.motions = _motions(motions)
        self.rotation_radius = radius
        self.waypoints = np.array(motion_waypoints(qI, self.motions), dtype=float).reshape(-1, 3)
        kinds = np.array([kind == "R" for kind, _ in self.motions], dtype=bool)
        amounts = np.array([amount for _, amount in self.motions], dtype=float)
        self._is_rotation = kinds
        self._amounts = amounts
        durations = np.where(kinds, radius * np.abs(amounts), np.abs(amounts))
        cumulative = np.concatenate(([0.0], np.cumsum(durations)))
        self.total_length = float(cumulative[-1])
        self._cumulative = cumulative
        self.breakpoints = cumulative / self.total_length if self.total_length > 0 else np.zeros_like(cumulative)

    def __len__(self) -> int:
        """Number of motions."""
        return len(self.motions)

    def __call__(self, s: Any) -> Any:
        """The configuration at s in [0, 1].

        Args:
            s: a float or an array of floats in [0, 1].

        Returns:
            ``(x, y, theta)`` as a tuple of floats for a scalar s, an array of shape
            ``s.shape + (3,)`` for an array; theta in (-pi, pi].

        Raises:
            ValueError: s outside [0, 1] or not finite. TypeError: s not numeric.
        """
        scalar = np.ndim(s) == 0
        if scalar:
            finite_number(s, "s")
        values = np.asarray(s, dtype=float)
        if not np.all(np.isfinite(values)) or np.any(values < 0.0) or np.any(values > 1.0):
            raise ValueError(f"s must lie in [0, 1], got {s!r}")
        flat = values.reshape(-1)
        result = np.empty((flat.size, 3))
        m = len(self.motions)
        if m == 0 or self.total_length == 0.0:
            result[:] = self.waypoints[-1]
        else:
            arc = flat * self.total_length
            index = np.clip(np.searchsorted(self._cumulative, arc, side="right") - 1, 0, m - 1)
            start = self.waypoints[index]
            span = self._cumulative[index + 1] - self._cumulative[index]
            # a motion of zero length (e.g. a user's ("T", 0)) is done as soon as it starts
            fraction = np.where(span > 0, np.clip((arc - self._cumulative[index]) / np.where(span > 0, span, 1.0), 0.0, 1.0), 1.0)
            amount = self._amounts[index] * fraction
            rotation = self._is_rotation[index]
            heading = np.where(rotation, normalize_angle(start[:, 2] + amount), start[:, 2])
            step = np.where(rotation, 0.0, amount)
            result[:, 0] = start[:, 0] + step * np.cos(start[:, 2])
            result[:, 1] = start[:, 1] + step * np.sin(start[:, 2])
            result[:, 2] = heading
            # s = 1 (and every breakpoint) gives the simulated configuration exactly
            at_end = fraction >= 1.0
            result[at_end] = self.waypoints[index[at_end] + 1]
        if scalar:
            return (float(result[0, 0]), float(result[0, 1]), float(result[0, 2]))
        return result.reshape(values.shape + (3,))


def motion_parameterisation(qI: Sequence[float], motions: Iterable[Motion], *, rotation_radius: float = 1.0) -> MotionParameterisation:
    """tau(s) over the whole motion from qI; see :class:`MotionParameterisation`.

    Args:
        qI: the start configuration.
        motions: ``[("R", angle), ("T", d), ...]``.
        rotation_radius: a rotation by a counts as ``rotation_radius * |a|`` of length;
            pass the robot's radius so the rim moves at a constant speed (must be > 0).

    Returns:
        A callable ``tau(s) -> (x, y, theta)``, vectorised over arrays of s.
    """
    return MotionParameterisation(qI, motions, rotation_radius)
