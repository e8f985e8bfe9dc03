"""Random worlds with known answers, the same on every platform: :func:`random_world`.

Each world is a :class:`GeneratedWorld` (a :class:`diskplan.world.Scenario`, so it saves
and loads as a JSON world file) with qI, qG and its answer: no path (``solvable`` False,
with the proof, a :class:`diskplan.complete.BarrierCertificate`) or the optimum's length
(``optimal_length``, the exact shortest path's, :func:`diskplan.complete.shortest_path`).

Kinds (:data:`WORLD_KINDS`):

- ``"uniform"``: like the course's: a box of 4 to 12 per side, a robot of 3 to 10 % of the
  shorter side, 1 to 10 disks anywhere in the box, qI and qG free, with headings.
- ``"forest"``: 30 to 90 disks in a 10 to 20 box, qI in the lower left quarter and qG in
  the upper right one.
- ``"narrow_gap"``: a wall of overlapping disks from wall to wall with one gap, and a few
  more disks; qI and qG on either side. Every number is dyadic (exact in binary), so the
  gap is exact: open by r/8 to r, or closed: exactly touching (a tangency) or overlapping.
- ``"enclosed_goal"``: a ring of disks around qG, closed (every neighbour overlapping) or
  with one disk left out, and a few disks outside it.

**Stability.** A world is a function of (seed, kind, solvable, n_obstacles) and
:data:`GENERATOR_VERSION` alone: the generator is a splitmix64 stream in plain Python ints,
and the numbers are made with +, -, *, /, sqrt and ``round`` only (correctly rounded in
IEEE arithmetic on every platform; no ``math.sin``, ``exp`` or ``log``, whose last bits may
differ between C libraries; no ``random`` or numpy generators, whose algorithms may change).
So the same call gives the same world, bit for bit, on every platform and in every later
version of diskplan; a change to the worlds would come with a new ``GENERATOR_VERSION``
(tests/test_grading.py pins worlds of each kind). The answer is computed by this package's
complete planners: exact for solvability; the optimum's length to the planner's precision.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from numbers import Integral
from typing import Any

from diskplan.complete.certificate import BarrierCertificate
from diskplan.complete.contact_graph import ContactGraph
from diskplan.complete.shortest import shortest_path
from diskplan.planning.termination import TerminationCondition
from diskplan.world.scenario import Scenario
from diskplan.world.world import World

__all__ = ["GENERATOR_VERSION", "WORLD_KINDS", "MAX_ATTEMPTS", "StableRandom", "GeneratedWorld", "random_world", "world_series", "derive_seed"]

#: the version of the worlds :func:`random_world` makes (see the module's "Stability")
GENERATOR_VERSION = 1
#: the kinds of world, in the order graders cycle through them
WORLD_KINDS = ("uniform", "forest", "narrow_gap", "enclosed_goal")
#: worlds tried (derived seeds) before :func:`random_world` gives up on a wish
MAX_ATTEMPTS = 1000

_MASK = (1 << 64) - 1


def _mix(z: int) -> int:
    """splitmix64's finaliser: a bijection of 64-bit ints that scrambles every bit."""
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & _MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & _MASK
    return z ^ (z >> 31)


def derive_seed(seed: int, *keys: int) -> int:
    """A 64-bit seed derived from ``seed`` (any int >= 0) and further int keys, stably."""
    state = 0x243F6A8885A308D3
    for value in (seed, *keys):
        value = int(value)
        while True:
            state = _mix((state ^ (value & _MASK)) + 0x9E3779B97F4A7C15 & _MASK)
            value >>= 64
            if not value:
                break
    return state


class StableRandom:
    """splitmix64 in plain Python ints: the same numbers on every platform, forever.

    ``random()`` is a multiple of 2^-53 in [0, 1); ``uniform(a, b)`` is ``a + (b - a) *
    random()``; ``integer(lo, hi)`` is in [lo, hi] (inclusive).
    """

    def __init__(self, seed: int):
        self.state = int(seed) & _MASK

    def next64(self) -> int:
        self.state = (self.state + 0x9E3779B97F4A7C15) & _MASK
        return _mix(self.state)

    def random(self) -> float:
        return (self.next64() >> 11) * (1.0 / 9007199254740992.0)

    def uniform(self, a: float, b: float) -> float:
        return a + (b - a) * self.random()

    def integer(self, lo: int, hi: int) -> int:
        return lo + ((self.next64() * (hi - lo + 1)) >> 64)

    def coin(self) -> bool:
        return bool(self.next64() >> 63)


def _cos_sin(angle: float) -> tuple[float, float]:
    """cos and sin by their Taylor series (|angle| <= 4): + and * only, so every platform
    rounds alike (libm's cos and sin may differ in the last bit)."""
    x2 = angle * angle
    c, s = 1.0, angle
    term_c, term_s = 1.0, angle
    for k in range(1, 18):
        term_c *= -x2 / ((2 * k - 1) * (2 * k))
        term_s *= -x2 / ((2 * k) * (2 * k + 1))
        c += term_c
        s += term_s
    return c, s


@dataclass
class GeneratedWorld(Scenario):
    """A :class:`diskplan.world.Scenario` made by :func:`random_world`, with its answer.

    ``solvable`` says whether a path exists. ``extra`` (written to and read from world
    files) holds ``generator`` ("diskplan.random_world/<version>"), ``kind``, ``seed``,
    ``attempt`` (the derived seed that gave the world), ``optimal_length`` (solvable) or
    ``barrier`` (the certificate's chain) and ``certificate`` (it in words).

    Attributes:
        certificate: the proof that no path exists (:class:`BarrierCertificate`), or None.
    """

    certificate: BarrierCertificate | None = field(default=None, compare=False, repr=False)

    def __str__(self) -> str:
        """The name: a good pytest id."""
        return self.name

    @property
    def kind(self) -> str | None:
        return self.extra.get("kind")

    @property
    def seed(self) -> int | None:
        return self.extra.get("seed")

    @property
    def optimal_length(self) -> float | None:
        """The shortest path's length (the infimum over free paths), None without a path
        (or when it was not computed: ``random_world(..., optimum=False)``)."""
        return self.extra.get("optimal_length")

    def world(self) -> World:
        """The :class:`diskplan.World` of this record."""
        return World(self.robot_radius, self.Xmax, self.Ymax, self.obstacles)

    def planner_arguments(self) -> tuple:
        """``(robot_radius, Xmax, Ymax, obstacles)`` as the course's class takes them."""
        return (self.robot_radius, self.Xmax, self.Ymax, list(self.obstacles))

    @classmethod
    def from_scenario(cls, scenario: Scenario) -> GeneratedWorld:
        """A world file's record (:func:`diskplan.load_world`) with its answer: ``solvable``
        and ``optimal_length`` read from the file where it has them, else computed (the
        certificate always is, when no path exists)."""
        record = cls(
            scenario.name, scenario.robot_radius, scenario.Xmax, scenario.Ymax, [tuple(o) for o in scenario.obstacles],
            tuple(scenario.qI), tuple(scenario.qG), scenario.solvable, scenario.note, dict(scenario.extra),
        )
        certificate = _certificate(record.world(), record.qI, record.qG)
        if record.solvable is not None and record.solvable != (certificate is None):
            raise ValueError(f"{scenario.name}: the file says solvable = {record.solvable}, but {'no path exists: ' + str(certificate) if certificate else 'a path exists'}")
        record.solvable = certificate is None
        record.certificate = certificate
        if certificate is None and record.optimal_length is None:
            record.extra["optimal_length"] = _optimum(record.world(), record.qI, record.qG, 60.0)
        if certificate is not None:
            record.extra.update(barrier=list(certificate.chain), certificate=str(certificate))
        return record


def _certificate(world: World, qI: tuple, qG: tuple) -> BarrierCertificate | None:
    return ContactGraph(world).barrier(qI, qG)


def _optimum(world: World, qI: tuple, qG: tuple, time_limit: float) -> float | None:
    _, path, result = shortest_path(world, qI[:2], qG[:2], clearance=1e-9 * world.scale, termination=TerminationCondition(None, time_limit))
    return float(result.optimal_length) if path else None


# --------------------------------------------------------------------------- kinds
def _free_point(rng: StableRandom, world: World, x_range: tuple, y_range: tuple, clearance: float, digits: int | None = 4) -> tuple[float, float] | None:
    """A position in the given ranges (within the box of centres) free by more than
    ``clearance`` (float test) and free exactly, rounded to ``digits`` decimals."""
    (xlo, xhi), (ylo, yhi) = world.bounds
    x0, x1 = max(x_range[0], xlo), min(x_range[1], xhi)
    y0, y1 = max(y_range[0], ylo), min(y_range[1], yhi)
    if not (x0 <= x1 and y0 <= y1):
        return None
    for _ in range(400):
        x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
        if digits is not None:
            x, y = round(x, digits), round(y, digits)
        if not world.in_box((x, y)):
            continue
        if all(_distance((x, y), (ox, oy)) > ro + world.radius + clearance for ox, oy, ro in world.obstacles.tolist()):
            if world.colliding_obstacle((x, y)) is None:
                return (x, y)
    return None


def _distance(p: tuple, q: tuple) -> float:
    """|p - q| with sqrt (correctly rounded), not math.hypot (whose algorithm changed in 3.10)."""
    return math.sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]))


def _heading(rng: StableRandom) -> float:
    return round(rng.uniform(-math.pi, math.pi), 4)


def _uniform(rng: StableRandom, wish: bool | None, n: int | None):
    X, Y = round(rng.uniform(4.0, 12.0), 2), round(rng.uniform(4.0, 12.0), 2)
    side = min(X, Y)
    r = round(side * rng.uniform(0.03, 0.1), 3)
    count = rng.integer(1, 10) if n is None else n
    obstacles = [(round(rng.uniform(0.0, X), 3), round(rng.uniform(0.0, Y), 3), round(side * rng.uniform(0.04, 0.2), 3)) for _ in range(count)]
    world = World(r, X, Y, obstacles)
    qI = _free_point(rng, world, (0.0, X), (0.0, Y), 0.01 * r)
    qG = _free_point(rng, world, (0.0, X), (0.0, Y), 0.01 * r)
    return world, qI, qG, f"uniform: {count} disks in {X:g} x {Y:g}, r = {r:g}"


def _forest(rng: StableRandom, wish: bool | None, n: int | None):
    X = round(rng.uniform(10.0, 20.0), 2)
    Y = round(X * rng.uniform(0.7, 1.0), 2)
    r = round(rng.uniform(0.15, 0.4), 3)
    count = rng.integer(30, 90) if n is None else n
    obstacles = [(round(rng.uniform(-1.0, X + 1.0), 3), round(rng.uniform(-1.0, Y + 1.0), 3), round(rng.uniform(0.2, 0.9), 3)) for _ in range(count)]
    world = World(r, X, Y, obstacles)
    qI = _free_point(rng, world, (0.0, 0.25 * X), (0.0, 0.25 * Y), 0.01 * r)
    qG = _free_point(rng, world, (0.75 * X, X), (0.75 * Y, Y), 0.01 * r)
    return world, qI, qG, f"forest: {count} disks in {X:g} x {Y:g}, r = {r:g}"


def _narrow_gap(rng: StableRandom, wish: bool | None, n: int | None):
    # Dyadic numbers throughout, so the gap below is exact in floats.
    X, Y = rng.integer(32, 64) / 4.0, rng.integer(24, 48) / 4.0
    r = rng.integer(8, 32) / 64.0
    ro = rng.integer(16, 48) / 64.0
    open_gap = rng.coin() if wish is None else wish
    e = rng.integer(0, 3)
    if open_gap:
        gap, words = r / 2.0**e, f"open by r/{2**e}" if e else "open by r"
    elif rng.coin():
        gap, words = 0.0, "closed: the two disks' C-space disks touch (a tangency)"
    else:
        gap, words = -r / 2.0**e, f"closed: the C-space disks overlap by r/{2**e}" if e else "closed: the C-space disks overlap by r"
    transpose = rng.coin()
    length, across = (Y, X) if not transpose else (X, Y)  # the wall runs along `length`
    position = rng.integer(int(across * 16 * 0.4), int(across * 16 * 0.6)) / 16.0
    step = 1.5 * (ro + r)  # neighbours' C-space disks overlap by a quarter of a diameter
    gap_at = rng.integer(int(length * 8 * 0.2), int(length * 8 * 0.8)) / 8.0
    along = []
    c = gap_at - (ro + r + gap / 2.0)
    while c + ro + 2 * r > -step:
        along.append(c)
        c -= step
    c = gap_at + (ro + r + gap / 2.0)
    while c - ro - 2 * r < length + step:
        along.append(c)
        c += step
    along.sort()
    wall = [(position, a, ro) if not transpose else (a, position, ro) for a in along]
    clutter = rng.integer(0, 6) if n is None else max(0, n - len(wall))
    side = min(X, Y)
    extra = [(rng.integer(0, int(X * 16)) / 16.0, rng.integer(0, int(Y * 16)) / 16.0, rng.integer(8, 32) / 64.0 * side / 8.0) for _ in range(clutter)]
    # Clutter that would touch the gap's disks could close or narrow it: moved out of the way.
    gap_centre = (position, gap_at) if not transpose else (gap_at, position)
    extra = [o for o in extra if _distance(o, gap_centre) > o[2] + 3 * (ro + 2 * r)]
    world = World(r, X, Y, wall + extra)
    low, high = (0.0, position - (ro + r)), (position + ro + r, across)  # either side of the wall
    if transpose:
        qI = _free_point(rng, world, (0.0, X), low, 0.01 * r, digits=None)
        qG = _free_point(rng, world, (0.0, X), high, 0.01 * r, digits=None)
    else:
        qI = _free_point(rng, world, low, (0.0, Y), 0.01 * r, digits=None)
        qG = _free_point(rng, world, high, (0.0, Y), 0.01 * r, digits=None)
    if qI is not None and qG is not None:
        qI, qG = _dyadic(qI), _dyadic(qG)
        if world.colliding_obstacle(qI) is not None or world.colliding_obstacle(qG) is not None or not world.in_box(qI) or not world.in_box(qG):
            qI = None
    return world, qI, qG, f"narrow gap: a wall of {len(wall)} disks (r_o = {ro:g}, r = {r:g}) with one gap, {words}; {len(extra)} more disks"


def _dyadic(q: tuple[float, float]) -> tuple[float, float]:
    return (round(q[0] * 1024) / 1024.0, round(q[1] * 1024) / 1024.0)


def _enclosed_goal(rng: StableRandom, wish: bool | None, n: int | None):
    X, Y = round(rng.uniform(8.0, 16.0), 2), round(rng.uniform(8.0, 16.0), 2)
    r = round(rng.uniform(0.1, 0.4), 3)
    ro = round(rng.uniform(0.3, 0.8), 3)
    k = rng.integer(8, 16)
    # Neighbours' C-space disks overlap: the chord is 0.7 to 0.9 of their diameter sum.
    chord = 2.0 * (ro + r) * rng.uniform(0.7, 0.9)
    half = math.pi / k
    rho = chord / (2.0 * _cos_sin(half)[1])
    closed = (not rng.coin()) if wish is None else not wish
    margin_box = rho + ro
    centre = (round(rng.uniform(margin_box * 0.6, X - margin_box * 0.6), 3), round(rng.uniform(margin_box * 0.6, Y - margin_box * 0.6), 3))
    phase = rng.uniform(-math.pi, math.pi)
    ring = []
    for j in range(k):
        angle = phase + 2.0 * math.pi * j / k
        angle -= 2.0 * math.pi * round(angle / (2.0 * math.pi))
        c, s = _cos_sin(angle)
        ring.append((round(centre[0] + rho * c, 4), round(centre[1] + rho * s, 4), ro))
    left_out = None
    if not closed:
        left_out = rng.integer(0, k - 1)
        ring.pop(left_out)
    clutter = rng.integer(0, 8) if n is None else max(0, n - len(ring))
    extra = []
    for _ in range(clutter):
        o = (round(rng.uniform(0.0, X), 3), round(rng.uniform(0.0, Y), 3), round(rng.uniform(0.2, 0.8), 3))
        if _distance(o, centre) > rho + ro + o[2] + 2.5 * r:
            extra.append(o)
    world = World(r, X, Y, ring + extra)
    inner = rho - ro - r
    qG = _free_point(rng, world, (centre[0] - 0.5 * inner, centre[0] + 0.5 * inner), (centre[1] - 0.5 * inner, centre[1] + 0.5 * inner), 0.01 * r)
    qI = None
    for _ in range(20):
        q = _free_point(rng, world, (0.0, X), (0.0, Y), 0.01 * r)
        if q is not None and _distance(q, centre) > rho + ro + r:
            qI = q
            break
    words = "closed" if closed else f"open (disk {left_out} of {k} left out)"
    return world, qI, qG, f"enclosed goal: a ring of {len(ring)} disks (r_o = {ro:g}, r = {r:g}) around qG, {words}; {len(extra)} more disks"


_MAKERS = {"uniform": _uniform, "forest": _forest, "narrow_gap": _narrow_gap, "enclosed_goal": _enclosed_goal}


def random_world(
    seed: int,
    kind: str = "uniform",
    solvable: bool | None = None,
    *,
    n_obstacles: int | None = None,
    optimum: bool = True,
    time_limit: float = 60.0,
) -> GeneratedWorld:
    """A random world of ``kind`` with qI, qG (3 entries: headings) and its known answer.

    Args:
        seed: an int >= 0. The same arguments give the same world on every platform and
            in every later version (module docstring, "Stability").
        kind: one of :data:`WORLD_KINDS`.
        solvable: True or False asks for a world with or without a path (derived seeds are
            tried, at most :data:`MAX_ATTEMPTS`); None takes the first world made.
        n_obstacles: the number of disks (for ``"narrow_gap"`` and ``"enclosed_goal"``: the
            total, the wall or ring included, where it leaves room for clutter); None: the
            kind's own random count.
        optimum: compute ``optimal_length`` for a world with a path (the exact shortest
            path; tens of milliseconds, more for forests); False leaves it None.
        time_limit: seconds for that computation; a world whose optimum is not found in
            time is replaced by the next derived seed's.

    Returns:
        A :class:`GeneratedWorld`: ``name`` "<kind>-<seed>" (with "-path" or "-nopath" when
        ``solvable`` asked for one), ``note`` a sentence describing
        it, ``solvable``, ``certificate`` (no path) and ``optimal_length``.

    Raises:
        TypeError, ValueError: bad arguments. RuntimeError: no world with the wished answer
        in :data:`MAX_ATTEMPTS` tries (not seen in practice).
    """
    if isinstance(seed, bool) or not isinstance(seed, Integral) or seed < 0:
        raise ValueError(f"seed must be an int >= 0, got {seed!r}")
    if kind not in _MAKERS:
        raise ValueError(f"kind must be one of {', '.join(map(repr, WORLD_KINDS))}; got {kind!r}")
    if solvable is not None and not isinstance(solvable, bool):
        raise TypeError(f"solvable must be True, False or None, got {solvable!r}")
    if n_obstacles is not None and (isinstance(n_obstacles, bool) or not isinstance(n_obstacles, Integral) or n_obstacles < 0):
        raise ValueError(f"n_obstacles must be an int >= 0 or None, got {n_obstacles!r}")
    maker = _MAKERS[kind]
    for attempt in range(MAX_ATTEMPTS):
        rng = StableRandom(derive_seed(seed, WORLD_KINDS.index(kind), attempt, GENERATOR_VERSION))
        world, qI, qG, note = maker(rng, solvable, n_obstacles)
        if qI is None or qG is None:
            continue
        qI, qG = (*qI, _heading(rng)), (*qG, _heading(rng))
        certificate = _certificate(world, qI, qG)
        if solvable is not None and solvable != (certificate is None):
            continue
        extra: dict[str, Any] = {"generator": f"diskplan.random_world/{GENERATOR_VERSION}", "kind": kind, "seed": int(seed), "attempt": attempt}
        if certificate is None and optimum:
            length = _optimum(world, qI, qG, time_limit)
            if length is None:
                continue
            extra["optimal_length"] = length
        if certificate is not None:
            extra.update(barrier=list(certificate.chain), certificate=str(certificate))
        suffix = "" if solvable is None else "-path" if solvable else "-nopath"
        return GeneratedWorld(
            f"{kind}-{seed}{suffix}", world.robot_radius, world.Xmax, world.Ymax, [tuple(o) for o in world.obstacles.tolist()],
            qI, qG, certificate is None, note, extra, certificate=certificate,
        )
    raise RuntimeError(f"no {kind} world with solvable={solvable} in {MAX_ATTEMPTS} attempts from seed {seed}")


def world_series(
    count: int,
    seed: int = 0,
    kinds: str | tuple[str, ...] = WORLD_KINDS,
    *,
    solvable: bool | None | str = "mixed",
    n_obstacles: int | None = None,
    optimum: bool = True,
) -> list[GeneratedWorld]:
    """``count`` worlds for grading or tests: world i is ``random_world(seed * 1_000_000 + i,
    kinds[i % len(kinds)], wish)``, the wish being ``solvable`` (True, False or None), or for
    ``"mixed"`` (the default) True and False alternating per round of kinds. Stable like
    :func:`random_world`.

    Raises:
        ValueError: a bad count, seed, kind or ``solvable``.
    """
    if isinstance(count, bool) or not isinstance(count, Integral) or not 0 <= count < 1_000_000:
        raise ValueError(f"count must be an int in [0, 1000000), got {count!r}")
    if isinstance(seed, bool) or not isinstance(seed, Integral) or seed < 0:
        raise ValueError(f"seed must be an int >= 0, got {seed!r}")
    kinds = (kinds,) if isinstance(kinds, str) else tuple(kinds)
    unknown = [k for k in kinds if k not in _MAKERS]
    if not kinds or unknown:
        raise ValueError(f"kinds must be a non-empty choice of {', '.join(WORLD_KINDS)}; got {', '.join(map(repr, unknown or kinds)) or 'none'}")
    if not (solvable is None or isinstance(solvable, bool) or solvable == "mixed"):
        raise ValueError(f"solvable must be True, False, None or 'mixed', got {solvable!r}")
    out = []
    for i in range(count):
        wish = ((i // len(kinds)) % 2 == 0) if solvable == "mixed" else solvable
        out.append(random_world(seed * 1_000_000 + i, kinds[i % len(kinds)], wish, n_obstacles=n_obstacles, optimum=optimum))
    return out
