"""``algorithm="shortest"`` at every edge (issue 14, items 3 and 4): the issue's examples and a
randomized suite of degenerate worlds, every answer checked by the tests' own oracles.

- The path: p[0] / p[-1] are qI / qG exactly and every segment lies in C_free, decided in
  rationals (:func:`oracles.exact_segment_free`): paths through gaps of an ulp keep less
  clearance than float distances resolve, so the float checker is not the judge here.
- The optimum: ``optimal_length`` against :func:`oracles.brute_force_shortest_length` (1e-9
  relative), and never above the returned free path.

The suite: worlds on a dyadic grid with exact tangencies (:func:`complete_worlds.dyadic_world`:
disks touching each other and walls from inside and outside), qI / qG placed 1e-16 to 1e-6
outside a disk or in the cusp next to an exact contact, and copies scaled by powers of two
(exact). In a cusp closer to the contact than the oracle's bridges, the oracle is asked at a
point farther up the cusp axis, H away (the segment between is free, so the optima differ by
at most H).
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest

import diskplan
from complete_worlds import DiskWorld, dyadic_world
from oracles import brute_force_shortest_length, exact_point_free, exact_segment_free
from diskplan.complete.shortest import shortest_path
from diskplan.world.world import World

TOLERANCE = 1e-3


def _length(p):
    return sum(math.dist(a, b) for a, b in zip(p, p[1:]))


def _assert_exactly_free(p, r, X, Y, obstacles, qI, qG):
    assert p, "no path"
    assert p[0] == (float(qI[0]), float(qI[1])) and p[-1] == (float(qG[0]), float(qG[1])), (p[0], p[-1])
    for a, b in zip(p, p[1:]):
        assert exact_segment_free(a, b, r, X, Y, obstacles), (a, b)
    if len(p) == 1:
        assert exact_point_free(p[0], r, X, Y, obstacles)


def _assert_optimal(p, optimum, reference, rel=1e-9, absolute=0.0):
    """The path is within the tolerance of its optimum, never shorter, and the optimum is the
    oracle's (``reference``) to ``rel`` (plus ``absolute``)."""
    length = _length(p)
    assert optimum is not None
    assert length >= optimum * (1 - 1e-12) - 1e-300, (length, optimum)
    assert length <= (1 + TOLERANCE) * optimum * (1 + 1e-12), (length, optimum)
    assert abs(optimum - reference) <= rel * reference + absolute, (optimum, reference)


def _plan(r, X, Y, obstacles, qI, qG):
    planner = diskplan.CircularMobileRobotPathPlanning(r, X, Y, obstacles, algorithm="shortest", time_limit=20.0)
    G, p = planner.plan(qI, qG)
    return p, planner.last_result


# ----------------------------------------------------------------- the issue's examples
RING = [[16, 12, 2.5 - 4e-16], [21, 12, 2.5], [24, 16, 3], [24, 21, 3], [20, 24, 3], [15, 24, 3], [12, 20, 3], [12, 15, 3]]
TOUCHING_RING = [[16, 12, 2.5]] + RING[1:]
FIVE = [[4.557338290042523, 3.1674138444061204, 1.524745157280285], [5.020369800046394, 4.60245889806955, 0.5724357810434552],
        [3.2552966607490266, 5.839443302356081, 0.5321511017923323], [5.0911965382112045, 5.2332118644165675, 0.9702674639424015],
        [2.7504452977451903, 2.3201187208202407, 1.5756249531025124]]
COURSE = [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)]

EXAMPLES = {
    "goal one ulp outside a disk": (0.0, 10.0, 10.0, [[5, 5, 1]], (1, 5), (6.000000000000001, 5)),
    "straight segment exactly free": (0.01, 1.0, 0.8, [[-0.29000000000000004, -0.39, 0.49]], (0.01, 0.01), (0.99, 0.79)),
    "a 4e-16 gap in a ring": (0.0, 40.0, 40.0, RING, (1, 1), (18, 18)),
    "start in the cusp below a contact": (0.0, 40.0, 40.0, TOUCHING_RING, (18.5, 12 - 2.0**-20), (1, 1)),
    "start in the cusp above a contact": (0.0, 40.0, 40.0, [[16, 12, 2.5], [21, 12, 2.5]], (18.5, 12 + 5 * 2.0**-40), (1, 1)),
    "the course in a long strip": (0.5, 1e7, 5.0, COURSE, (1, 1), (5, 3)),
    "the course in a long strip, far goal": (0.5, 1e7, 5.0, COURSE, (1, 1), (9e6, 3)),
    "a pocket where a disk touches the wall": (0.25, 10.0, 10.0, [[2.75, 5.75, 2.25], [6.75, 2.75, 2.25]], (0.25, 0.25), (0.25, 5.75 - 2.0**-20)),
    "goal 1e-13 outside a disk": (0.0, 7.5, 6.0, FIVE, (0.38671200374948395, 1.754017241447463), (3.5697097218547853, 4.32906680719216)),
}
#: the optimum of the far-goal strip: its first 15 units are the course's (the oracle's own world)
#: and the rest a straight line; the oracle's O(n^3) graph in a 1e7 box is exact but slow, so
#: it is asked about the course example's part only
_FAR = (1, 1), (9e6, 3)


@pytest.mark.parametrize("name", list(EXAMPLES))
def test_the_issues_examples_are_solved_optimally(name):
    r, X, Y, obstacles, qI, qG = EXAMPLES[name]
    p, result = _plan(r, X, Y, obstacles, qI, qG)
    assert result.solved and result.reason == "solved", result.reason
    _assert_exactly_free(p, r, X, Y, obstacles, qI, qG)
    # the cusp examples sit closer to the contact than the oracle's default bridges
    reference = brute_force_shortest_length(r, X, Y, obstacles, qI, qG, bridge=1e-14)
    _assert_optimal(p, result.optimal_length, reference)
    assert result.optimal_length <= _length(p)


def test_the_wrong_optimum_examples_are_never_above_a_free_path():
    """Issue 14 item 4: optimal_length 11.2208 with a path of 11.0328, where the straight wall
    segment (5.4999990...) is free; and 5.1213 where a free polyline of 4.23968 exists."""
    r, X, Y, obstacles, qI, qG = EXAMPLES["a pocket where a disk touches the wall"]
    assert exact_segment_free(qI, qG, r, X, Y, obstacles)
    p, result = _plan(r, X, Y, obstacles, qI, qG)
    assert result.optimal_length == pytest.approx(math.dist(qI, qG), rel=1e-12) and p == [qI, qG]
    r, X, Y, obstacles, qI, qG = EXAMPLES["goal 1e-13 outside a disk"]
    p, result = _plan(r, X, Y, obstacles, qI, qG)
    assert result.optimal_length < 4.23968 and _length(p) < 4.2397 * (1 + TOLERANCE)


def test_the_strip_needs_few_vertices():
    """The length tolerance bounds the whole path, not each arc relative to its own length."""
    r, X, Y, obstacles, qI, qG = EXAMPLES["the course in a long strip, far goal"]
    p, result = _plan(r, X, Y, obstacles, qI, qG)
    assert len(p) < 30


def test_pair_one_ulp_apart_through_the_course_class():
    """Two disks one ulp (1.1e-16) apart, a point robot through the gap: the infimum 0.8 is
    realised by a float polyline that threads the gap (checked in rationals)."""
    pair = [(0.25, 0.5, 0.25), (math.nextafter(0.75, 1.0), 0.5, 0.25)]
    qI, qG = (0.5, 0.1), (0.5, 0.9)
    p, result = _plan(0.0, 1.0, 1.0, pair, qI, qG)
    assert result.solved and result.certificate is None
    _assert_exactly_free(p, 0.0, 1.0, 1.0, pair, qI, qG)
    _assert_optimal(p, result.optimal_length, 0.8, rel=1e-12)


def test_no_float_polyline_is_decided_exactly():
    """A chain of disks from the left wall whose last disk ends 2.8e-17 short of the right
    wall of the box of centres, beyond the last float inside it (0.8999999999999999): a path
    exists (around the chain's end, in that sliver), but no float polyline: every float
    point of the box left of the sliver and level with the disk's centre lies in the disk.
    The planner says so, and why, instead of guessing."""
    r, X, Y = 0.1, 1.0, 1.0
    ro = math.nextafter(0.2, 0.0)
    obstacles = [(0.1, 0.5, 0.2), (0.35, 0.5, 0.2), (0.6, 0.5, ro)]
    (_, xmax), _ = World(r, X, Y, obstacles).bounds
    edge = Fraction(0.6) + Fraction(ro) + Fraction(r)
    assert Fraction(xmax) < edge < Fraction(X) - Fraction(r)
    assert exact_segment_free((0.5, 0.15), (0.5, 0.15), r, X, Y, obstacles)
    assert not exact_segment_free((xmax, 0.5), (xmax, 0.5), r, X, Y, obstacles)  # the float wall is in the disk there
    planner = diskplan.CircularMobileRobotPathPlanning(r, X, Y, obstacles, algorithm="shortest")
    G, p = planner.plan((0.5, 0.15), (0.5, 0.85))
    result = planner.last_result
    assert p == [] and result.certificate is None
    assert result.reason.startswith("no float polyline exists: every path passes between obstacle 2 and the right wall"), result.reason
    # a few ulps more room and the sliver holds the float wall: the path passes along it
    smaller = ro
    while Fraction(0.6) + Fraction(smaller) + Fraction(r) >= Fraction(xmax):
        smaller = math.nextafter(smaller, 0.0)
    wider = obstacles[:2] + [(0.6, 0.5, smaller)]
    planner = diskplan.CircularMobileRobotPathPlanning(r, X, Y, wider, algorithm="shortest")
    G, p = planner.plan((0.5, 0.15), (0.5, 0.85))
    assert planner.last_result.reason == "solved", planner.last_result.reason
    _assert_exactly_free(p, r, X, Y, wider, (0.5, 0.15), (0.5, 0.85))
    assert any(q[0] == xmax for q in p)


# ------------------------------------------------------------------- the random suite
def _free_near(q: tuple[float, float], r, X, Y, obstacles, direction: tuple[float, float]) -> tuple[float, float] | None:
    """q, or q moved along ``direction`` by a few ulps at a time until it is exactly free (and
    in the box); None when that takes more than 64 steps."""
    x, y = q
    for _ in range(64):
        if exact_point_free((x, y), r, X, Y, obstacles):
            return (x, y)
        x = math.nextafter(x, math.inf if direction[0] > 0 else -math.inf) if direction[0] else x
        y = math.nextafter(y, math.inf if direction[1] > 0 else -math.inf) if direction[1] else y
    return None


def _outside_a_disk(rng, world: DiskWorld, eps: float):
    """A free point about ``eps`` (relative to the world's size) outside one of the disks."""
    r, X, Y, obstacles = world.robot_radius, world.xmax, world.ymax, world.obstacles
    for _ in range(40):
        x, y, ro = obstacles[int(rng.integers(len(obstacles)))]
        a = float(rng.uniform(0, 2 * math.pi))
        u = (math.cos(a), math.sin(a))
        R = ro + r + eps * max(X, Y)
        q = (x + R * u[0], y + R * u[1])
        if not (r <= q[0] <= X - r and r <= q[1] <= Y - r):
            continue
        q = _free_near(q, r, X, Y, obstacles, u)
        if q is not None:
            return q
    return None


def _in_a_cusp(rng, world: DiskWorld, height: float):
    """A free point ``height`` (relative) from an exact contact of two disks along the cusp's
    axis, and the direction of that axis; None when the world has no such contact."""
    r, X, Y, obstacles = world.robot_radius, world.xmax, world.ymax, world.obstacles
    contacts = []
    for a in range(len(obstacles)):
        for b in range(a + 1, len(obstacles)):
            (xa, ya, ra), (xb, yb, rb) = obstacles[a], obstacles[b]
            Ra, Rb = Fraction(ra) + Fraction(r), Fraction(rb) + Fraction(r)
            if (Fraction(xa) - Fraction(xb)) ** 2 + (Fraction(ya) - Fraction(yb)) ** 2 == (Ra + Rb) ** 2:
                t = float(Ra / (Ra + Rb))
                contacts.append((xa + t * (xb - xa), ya + t * (yb - ya), xb - xa, yb - ya))
    rng.shuffle(contacts)
    for px, py, ex, ey in contacts:
        size = math.hypot(ex, ey)
        n = (-ey / size, ex / size) if rng.random() < 0.5 else (ey / size, -ex / size)
        q = (px + height * max(X, Y) * n[0], py + height * max(X, Y) * n[1])
        if not (r <= q[0] <= X - r and r <= q[1] <= Y - r):
            continue
        q = _free_near(q, r, X, Y, obstacles, n)
        if q is not None and math.dist(q, (px, py)) < 1e-3 * max(X, Y):
            return q, n
    return None


def _scaled(world: DiskWorld, k: int) -> DiskWorld:
    s = 2.0**k
    return DiskWorld(world.name + f" x 2^{k}", world.robot_radius * s, world.xmax * s, world.ymax * s,
                     [(x * s, y * s, ro * s) for x, y, ro in world.obstacles], (world.qI[0] * s, world.qI[1] * s), (world.qG[0] * s, world.qG[1] * s))


def _reference(world: DiskWorld, lift: tuple[tuple[float, float], tuple[float, float]] | None):
    """The oracle's optimum, and the absolute slack of the comparison. ``lift``: (point,
    axis) of a start in a cusp: the oracle is asked at a point H up the axis instead."""
    args = world.args()
    if lift is None:
        return brute_force_shortest_length(*args), 0.0
    (q, n), scale = lift, max(world.xmax, world.ymax)
    H = 1e-6 * scale
    up = (q[0] + H * n[0], q[1] + H * n[1])
    if not exact_segment_free(q, up, *args[:4]):
        return None, 0.0
    return brute_force_shortest_length(args[0], args[1], args[2], args[3], up, args[5]), math.dist(q, up) * (1 + 1e-12)


def _edge_case(seed: int):
    """One degenerate world of the suite (or None), with the cusp lift of its start."""
    rng = np.random.default_rng(seed)
    world = dyadic_world(seed, int(rng.integers(2, 7)), robot_zero=bool(rng.random() < 0.4), wall_points=bool(rng.random() < 0.25))
    if world is None:
        return None, None
    lift = None
    kind = int(rng.integers(4))
    if kind == 1:  # qI or qG just outside a disk
        q = _outside_a_disk(rng, world, 10.0 ** float(rng.uniform(-16, -6)))
        if q is not None:
            if rng.random() < 0.5:
                world.qI = q
            else:
                world.qG = q
    elif kind == 2:  # qI in a cusp next to an exact contact
        found = _in_a_cusp(rng, world, 10.0 ** float(rng.uniform(-16, -6)))
        if found is not None:
            world.qI, axis = found
            lift = (world.qI, axis)
    if rng.random() < 0.3:
        k = int(rng.integers(-30, 31))
        world = _scaled(world, k)
        if lift is not None:
            lift = (world.qI, lift[1])
    return world, lift


@pytest.mark.parametrize("block", range(12))
def test_random_degenerate_worlds(block):
    """Many cheap cases: each world planned by shortest_path directly (the decision of the
    course class is tested elsewhere), its answer checked by the oracles."""
    checked = 0
    for seed in range(block * 40, block * 40 + 40):
        world, lift = _edge_case(seed)
        if world is None or world.qI == world.qG:
            continue
        r, X, Y, obstacles, qI, qG = world.args()
        reference, slack = _reference(world, lift)
        if reference is None:
            continue
        G, p, result = shortest_path(World(r, X, Y, obstacles), qI, qG, clearance=1e-9 * max(X, Y), length_tolerance=TOLERANCE)
        if reference == math.inf:
            assert p == [] and not result.solved, world.describe()
            continue
        assert result.solved and result.reason == "solved", (world.describe(), result.reason)
        _assert_exactly_free(p, r, X, Y, obstacles, qI, qG)
        _assert_optimal(p, result.optimal_length, reference, absolute=slack)
        checked += 1
    assert checked >= 20
