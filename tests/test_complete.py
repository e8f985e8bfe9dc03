"""Complete planning against its public contract: ``midterm.find_barrier`` decides whether a
path exists (with a checkable certificate when none does), every algorithm reports "no path
exists" at once, and ``algorithm="shortest"`` returns a near-optimal exact path.

Judged only by the independent oracles of tests/oracles.py (grid flood fill, brute-force
tangent graph, exact certificate check) and tests/exact_checker.py; worlds from
tests/worlds.py (solvable or not by construction) and tests/complete_worlds.py (random,
thin chains, exact tangencies on a dyadic grid). No timing assertions.
"""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from complete_worlds import DiskWorld, chain_world, dyadic_world, random_world
from exact_checker import path_type_problems, path_violations
from diskplan.registry import PLANNERS
from diskplan.complete.contact_graph import find_barrier
from diskplan.path_planning import CircularMobileRobotPathPlanning
from oracles import brute_force_shortest_length, certificate_problems, exact_segment_free, flood_fill_decision
from worlds import RADIUS_KINDS, ring_world, straight_line_world, wall_world

seeds = st.integers(0, 2**32 - 1)
radius_kinds = st.sampled_from(RADIUS_KINDS)
ALGORITHMS = tuple(PLANNERS)  # every registered planner meets these tests
#: the iteration limit of the sampling planners on solvable worlds (test_planner's)
SOLVE_ITERATIONS = 30_000
#: rounding of a length summed in floats, relative (the path is exact; its float sum is not)
SUM_ROUNDING = 1e-12


def _from_worlds_py(w) -> DiskWorld:
    return DiskWorld(w.name, w.robot_radius, w.xmax, w.ymax, list(w.obstacles), tuple(w.qI), tuple(w.qG))


def _length(p) -> float:
    return sum(math.dist(a, b) for a, b in zip(p, p[1:]))


def _planner(world: DiskWorld, algorithm: str, seed: int = 1, **options) -> CircularMobileRobotPathPlanning:
    return CircularMobileRobotPathPlanning(
        world.robot_radius, world.xmax, world.ymax, world.obstacles, seed=seed, algorithm=algorithm,
        max_iterations=SOLVE_ITERATIONS, time_limit=None, **options,
    )


# ----------------------------------------------------------------------- decision
def _check_decision(world: DiskWorld, brute: bool = True):
    """find_barrier against both oracles; any certificate must pass the exact check."""
    args = world.args()
    where = world.describe()
    cert = find_barrier(*args)
    decision = flood_fill_decision(*args)
    if cert is not None:
        problems = certificate_problems(cert, *args)
        assert problems == [], (where, list(cert.chain), problems)
    if decision is True:
        assert cert is None, (where, "a free path exists (flood fill), got a certificate", list(cert.chain))
    if decision is False:
        assert cert is not None, (where, "no path exists (flood fill), got None")
    length = None
    if brute:
        length = brute_force_shortest_length(*args)
        if math.isfinite(length):
            assert cert is None, (where, f"shortest length {length} (brute force), got a certificate", list(cert.chain))
        else:
            assert cert is not None, (where, "no path exists (brute force), got None")
    return cert, decision, length


@settings(deadline=None, max_examples=60)
@given(seed=seeds, n=st.sampled_from([2, 5, 10, 15, 25, 40]), kind=radius_kinds, density=st.sampled_from([1.0, 3.0, 6.0]))
def test_find_barrier_decides_random_worlds(seed, n, kind, density):
    world = random_world(seed, n, kind, density)
    if world is not None:
        _check_decision(world, brute=n <= 15)


@settings(deadline=None, max_examples=60)
@given(seed=seeds, n_clutter=st.sampled_from([0, 3, 8]), kind=radius_kinds)
def test_find_barrier_decides_chains_with_thin_gaps_and_overlaps(seed, n_clutter, kind):
    world = chain_world(seed, n_clutter, kind)
    if world is not None:
        _check_decision(world, brute=len(world.obstacles) <= 24)


@settings(deadline=None, max_examples=60)
@given(seed=seeds, n=st.sampled_from([3, 6, 10, 15]), robot_zero=st.booleans(), wall_points=st.booleans())
def test_find_barrier_decides_worlds_with_exact_tangencies(seed, n, robot_zero, wall_points):
    world = dyadic_world(seed, n, robot_zero, wall_points)
    if world is not None:
        _check_decision(world)


@settings(deadline=None, max_examples=30)
@given(seed=seeds, kind=radius_kinds, n_clutter=st.sampled_from([0, 10, 40]), enclose=st.sampled_from(["goal", "start"]), scale=st.sampled_from([1e-3, 1.0, 1000.0]))
def test_rings_get_certificates(seed, kind, n_clutter, enclose, scale):
    world = _from_worlds_py(ring_world(seed, kind, n_clutter, enclose, scale))
    cert, _, _ = _check_decision(world, brute=False)
    assert cert is not None


@settings(deadline=None, max_examples=30)
@given(seed=seeds, kind=radius_kinds, n_wall=st.sampled_from([8, 20, 60]), n_clutter=st.sampled_from([0, 20]), scale=st.sampled_from([1e-3, 1.0, 1000.0]))
def test_walls_get_certificates(seed, kind, n_wall, n_clutter, scale):
    world = _from_worlds_py(wall_world(seed, kind, n_wall, None, n_clutter, scale))
    cert, _, _ = _check_decision(world, brute=False)
    assert cert is not None


@settings(deadline=None, max_examples=30)
@given(seed=seeds, kind=radius_kinds, n=st.sampled_from([0, 5, 60, 200]), scale=st.sampled_from([1e-3, 1.0, 1000.0]))
def test_straight_line_worlds_get_none(seed, kind, n, scale):
    world = _from_worlds_py(straight_line_world(seed, kind, n, scale))
    assert find_barrier(*world.args()) is None, world.describe()


@settings(deadline=None, max_examples=30)
@given(seed=seeds, kind=radius_kinds, n_wall=st.sampled_from([20, 70]), gap=st.sampled_from([0.05, 0.1, 0.2]), n_clutter=st.sampled_from([0, 30]), scale=st.sampled_from([1e-3, 1.0, 1000.0]))
def test_walls_with_a_gap_get_none(seed, kind, n_wall, gap, n_clutter, scale):
    world = _from_worlds_py(wall_world(seed, kind, n_wall, gap, n_clutter, scale))
    assert find_barrier(*world.args()) is None, world.describe()


def test_certificate_reads_as_a_sentence():
    r = 1 / 16
    pair = [(0.25, 0.5, 0.25 - r), (0.75, 0.5, 0.25 - r)]
    cert = find_barrier(r, 1.0, 1.0, pair, (0.5, 0.2), (0.5, 0.8))
    assert cert is not None
    text = str(cert)
    assert isinstance(text, str) and ("qI" in text or "qG" in text), text
    for element in cert.chain:
        assert str(element) in text, (text, list(cert.chain))


# ------------------------------------------------------------- plan(): no path
def _unsolvable_worlds():
    worlds = [
        _from_worlds_py(ring_world(3, "normal", 10, "goal")),
        _from_worlds_py(ring_world(4, "zero", 0, "start")),
        _from_worlds_py(wall_world(5, "tiny", 20, None, 10)),
        DiskWorld("touching pair, r = 0", 0.0, 1.0, 1.0, [(0.25, 0.5, 0.25), (0.75, 0.5, 0.25)], (0.5, 0.1), (0.5, 0.9)),
        DiskWorld("column touching both walls", 0.125, 2.0, 1.25, [(1.0, 0.375, 0.125), (1.0, 0.875, 0.125)], (0.5, 0.6), (1.5, 0.6)),
        DiskWorld("corner pocket", 0.0, 1.0, 1.0, [(0.3, 0.3, 0.35)], (0.02, 0.02), (0.9, 0.9)),
    ]
    for seed in range(40):
        w = dyadic_world(seed, [6, 10, 15][seed % 3], seed % 2 == 0)
        if w is not None and brute_force_shortest_length(*w.args()) == math.inf:
            worlds.append(w)
        if len(worlds) >= 9:
            break
    return worlds


UNSOLVABLE = _unsolvable_worlds()


@pytest.mark.parametrize("algorithm", ALGORITHMS)
@pytest.mark.parametrize("world", UNSOLVABLE, ids=lambda w: w.name)
def test_every_algorithm_reports_no_path_with_a_certificate(world, algorithm):
    planner = _planner(world, algorithm)
    G, p = planner.plan(world.qI, world.qG)
    result = planner.last_result
    assert p == [] and type(p) is list, (world.describe(), algorithm, p[:3])
    assert G is not None
    assert result.solved is False
    assert result.reason.startswith("no path exists:"), (algorithm, result.reason)
    assert result.certificate is not None
    assert certificate_problems(result.certificate, *world.args()) == [], (world.describe(), list(result.certificate.chain))


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_solvable_worlds_have_no_certificate(algorithm):
    worlds = [
        _from_worlds_py(straight_line_world(6, "normal", 30)),
        _from_worlds_py(wall_world(7, "normal", 20, 0.1, 10)),
        DiskWorld("course", 0.5, 6.0, 5.0, [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)], (1.0, 1.0), (5.0, 3.0)),
    ]
    for world in worlds:
        planner = _planner(world, algorithm)
        G, p = planner.plan(world.qI, world.qG)
        result = planner.last_result
        assert result.certificate is None, (world.describe(), algorithm)
        assert not result.reason.startswith("no path exists"), (world.describe(), algorithm, result.reason)
        if p:
            assert path_violations(p, *world.args()) == [], (world.describe(), algorithm)
        if algorithm == "shortest":
            assert result.solved and p


# ------------------------------------------------------------------------ shortest
def _check_shortest(world: DiskWorld, expected: float | None = None, **options):
    """plan(algorithm="shortest") against the brute-force optimum (or ``expected``)."""
    args = world.args()
    where = world.describe()
    optimum = brute_force_shortest_length(*args) if expected is None else expected
    planner = _planner(world, "shortest", **options)
    G, p = planner.plan(world.qI, world.qG)
    result = planner.last_result
    if math.isinf(optimum):
        assert p == [] and not result.solved, where
        assert result.reason.startswith("no path exists:"), (where, result.reason)
        assert certificate_problems(result.certificate, *args) == [], where
        return planner, p
    assert result.solved and result.certificate is None, (where, result.reason)
    assert path_type_problems(p) == [], where
    assert p[0] == (float(world.qI[0]), float(world.qI[1])) and p[-1] == (float(world.qG[0]), float(world.qG[1])), where
    assert path_violations(p, *args) == [], (where, path_violations(p, *args)[:3])
    assert result.optimal_length == pytest.approx(optimum, rel=1e-9, abs=1e-300), (where, result.optimal_length, optimum)
    length = _length(p)
    tolerance = options.get("length_tolerance", 1e-3)
    # An exactly free path is never shorter than the infimum; its float sum may round.
    assert optimum * (1 - SUM_ROUNDING) <= length <= (1 + tolerance) * result.optimal_length * (1 + SUM_ROUNDING), (
        where, length, optimum, result.optimal_length,
    )
    if result.path_length:
        assert result.path_length == pytest.approx(length, rel=1e-9)
    return planner, p


@settings(deadline=None, max_examples=40)
@given(seed=seeds, n=st.sampled_from([1, 3, 6, 9, 12]), kind=radius_kinds, density=st.sampled_from([1.0, 3.0]))
def test_shortest_is_optimal_on_random_worlds(seed, n, kind, density):
    world = random_world(seed, n, kind, density)
    if world is not None:
        _check_shortest(world)


@settings(deadline=None, max_examples=40)
@given(seed=seeds, n=st.sampled_from([3, 6, 10]), robot_zero=st.booleans(), wall_points=st.booleans())
def test_shortest_is_optimal_among_exact_tangencies(seed, n, robot_zero, wall_points):
    # wall_points: qI and qG on walls, where disks touching a wall from outside touch them.
    world = dyadic_world(seed, n, robot_zero, wall_points)
    if world is not None:
        _check_shortest(world)


@settings(deadline=None, max_examples=20)
@given(seed=seeds, kind=radius_kinds)
def test_shortest_is_optimal_beside_thin_chains(seed, kind):
    world = chain_world(seed, 0, kind)
    if world is not None and len(world.obstacles) <= 16:
        _check_shortest(world)


@settings(deadline=None, max_examples=15)
@given(seed=seeds, n=st.sampled_from([3, 6, 9]), kind=radius_kinds)
def test_a_tighter_length_tolerance_is_met(seed, n, kind):
    world = random_world(seed, n, kind, 3.0)
    if world is not None:
        _check_shortest(world, length_tolerance=1e-5)


@settings(deadline=None, max_examples=15)
@given(seed=seeds, n=st.sampled_from([3, 6, 12]), kind=radius_kinds)
def test_shortest_is_never_longer_than_rrt(seed, n, kind):
    world = random_world(seed, n, kind, 3.0)
    if world is None:
        return
    shortest = _planner(world, "shortest")
    _, p_short = shortest.plan(world.qI, world.qG)
    rrt = _planner(world, "rrt", seed=seed % 1000)
    _, p_rrt = rrt.plan(world.qI, world.qG)
    if p_rrt:
        assert path_violations(p_rrt, *world.args()) == []
        assert p_short and path_violations(p_short, *world.args()) == [], world.describe()
        assert _length(p_short) <= _length(p_rrt) * (1 + SUM_ROUNDING), (world.describe(), _length(p_short), _length(p_rrt))


def test_shortest_on_the_course_example():
    world = DiskWorld("course", 0.5, 6.0, 5.0, [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)], (1.0, 1.0), (5.0, 3.0))
    _check_shortest(world)
    _check_shortest(world, length_tolerance=1e-5)


# ------------------------------------------------------------------ degenerate cases
def test_touching_pair_closes_the_gap_for_every_radius():
    for r in (0.0, 1 / 16, 1 / 8):
        pair = [(0.25, 0.5, 0.25 - r), (0.75, 0.5, 0.25 - r)]  # C-space radii 1/4: tangent at (0.5, 0.5)
        world = DiskWorld(f"touching pair, r = {r}", r, 1.0, 1.0, pair, (0.5, 0.2), (0.5, 0.8))
        cert, _, length = _check_decision(world)
        assert length == math.inf and cert is not None


_CHILD_PLAN = """
import json, resource, sys
limit = int(sys.argv[1]) * 2**20
resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
sys.path[:0] = sys.argv[2:4]
from midterm import CircularMobileRobotPathPlanning
w = json.loads(sys.stdin.read())
planner = CircularMobileRobotPathPlanning(w["r"], w["X"], w["Y"], w["obstacles"], **w["options"])
try:
    G, p = planner.plan(w["qI"], w["qG"])
except MemoryError:
    print(json.dumps({"error": "MemoryError"}))
else:
    res = planner.last_result
    print(json.dumps({"p": p, "reason": res.reason, "optimal_length": res.optimal_length, "certificate": None if res.certificate is None else list(res.certificate.chain)}))
"""


def _plan_with_memory_cap(world: DiskWorld, algorithm: str, megabytes: int = 2000, **options) -> dict:
    """plan() in a child process whose address space is capped, so that a planner that grows
    without bound fails this test with MemoryError instead of exhausting the shared machine.
    Floats cross as JSON (repr round-trips them exactly)."""
    import json
    import os
    import subprocess
    import sys

    tests = os.path.dirname(os.path.abspath(__file__))
    spec = dict(r=world.robot_radius, X=world.xmax, Y=world.ymax, obstacles=world.obstacles, qI=world.qI, qG=world.qG,
                options=dict(seed=1, algorithm=algorithm, max_iterations=SOLVE_ITERATIONS, time_limit=None, **options))
    done = subprocess.run([sys.executable, "-c", _CHILD_PLAN, str(megabytes), os.path.dirname(tests), tests],
                          input=json.dumps(spec), capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr[-2000:]
    out = json.loads(done.stdout.strip().splitlines()[-1])
    if "p" in out:
        out["p"] = [tuple(q) for q in out["p"]]
    return out


def test_pair_one_ulp_apart_leaves_a_path():
    # The same pair with the right disk one ulp (1.1e-16) further right: a path exists and
    # the infimum is the straight distance 0.8.
    pair = [(0.25, 0.5, 0.25), (math.nextafter(0.75, 1.0), 0.5, 0.25)]
    world = DiskWorld("pair one ulp apart, r = 0", 0.0, 1.0, 1.0, pair, (0.5, 0.1), (0.5, 0.9))
    assert find_barrier(*world.args()) is None
    # A polyline with float vertices through the gap is free in exact arithmetic, e.g.
    # [qI, (0.5 + 2**-53, 0.5 + 2**-20), qG]. Its clearance (~1e-22) is below what
    # exact_checker's float distances resolve, so here segments are checked in rationals.
    witness = [world.qI, (0.5 + 2**-53, 0.5 + 2**-20), world.qG]
    assert all(exact_segment_free(a, b, *world.args()[:4]) for a, b in zip(witness, witness[1:]))
    out = _plan_with_memory_cap(world, "shortest")
    assert "error" not in out, (world.describe(), out)
    assert out["certificate"] is None and not out["reason"].startswith("no path exists"), out["reason"]
    assert out["optimal_length"] == pytest.approx(0.8, rel=1e-9)
    p = out["p"]
    assert p and p[0] == world.qI and p[-1] == world.qG, (out["reason"], p)
    assert all(exact_segment_free(a, b, *world.args()[:4]) for a, b in zip(p, p[1:])), p
    assert _length(p) <= 1.001 * 0.8, p


def test_disks_touching_walls_exactly():
    r, X, Y = 0.125, 2.0, 1.25
    column = [(1.0, 0.375, 0.125), (1.0, 0.875, 0.125)]  # C-space radii 1/4: bottom wall, each other, top wall
    world = DiskWorld("column", r, X, Y, column, (0.5, 0.6), (1.5, 0.6))
    cert, _, _ = _check_decision(world)
    assert cert is not None
    # One ulp off the bottom wall (still touching its neighbour): a path along the wall.
    lifted = [(1.0, math.nextafter(0.375, 1.0), 0.125), (1.0, 0.875 + 2**-52, 0.125)]
    world = DiskWorld("column an ulp off the bottom wall", r, X, Y, lifted, (0.5, 0.6), (1.5, 0.6))
    assert find_barrier(*world.args()) is None


@pytest.mark.parametrize("wall", ["left", "right", "bottom", "top"])
def test_a_disk_touching_a_wall_from_outside_leaves_the_wall_free(wall):
    # The C-space disk (R = 3/8) is centred outside the box and touches the wall line at its
    # midpoint; qI and qG lie on that wall on either side. Free paths run just inside the
    # wall, so the infimum is the straight distance 0.5, though that segment touches the disk.
    r = 0.125
    q1, q2, disk = {
        "left": ((r, 0.25), (r, 0.75), (-0.25, 0.5, 0.25)),
        "right": ((1 - r, 0.25), (1 - r, 0.75), (1.25, 0.5, 0.25)),
        "bottom": ((0.25, r), (0.75, r), (0.5, -0.25, 0.25)),
        "top": ((0.25, 1 - r), (0.75, 1 - r), (0.5, 1.25, 0.25)),
    }[wall]
    world = DiskWorld(f"disk touching the {wall} wall from outside", r, 1.0, 1.0, [disk], q1, q2)
    assert find_barrier(*world.args()) is None
    assert brute_force_shortest_length(*world.args()) == pytest.approx(0.5, rel=1e-12)
    _check_shortest(world, expected=0.5)


@pytest.mark.parametrize("seed, n, robot_zero", [(25, 6, True), (423, 15, False), (504, 3, True), (518, 10, False)])
def test_shortest_along_walls_touched_from_outside(seed, n, robot_zero):
    # Worlds a soak run found (tests/complete_worlds.dyadic_world with qI, qG on walls): a disk
    # centred outside the box touches the wall between qI and qG.
    world = dyadic_world(seed, n, robot_zero, wall_points=True)
    _check_decision(world)
    _check_shortest(world)


@pytest.mark.parametrize("gap", [1e-6, 1e-4])
def test_a_gap_slightly_wider_than_the_robot_is_found(gap):
    # A column of two disks across the box with a C-space gap of ``gap`` between them: the only
    # way from left to right. The workspace gap is 2r + gap.
    r, X, Y = 0.05, 1.0, 1.0
    R = 0.3
    below = (0.5, 0.2, R - r)  # reaches the bottom wall
    gap_y = 0.2 + 2 * R + gap
    above = (0.5, gap_y, R - r)  # reaches the top wall
    world = DiskWorld(f"gap {gap}", r, X, Y, [below, above], (0.2, 0.3), (0.8, 0.7))
    assert find_barrier(*world.args()) is None
    _check_shortest(world)
    rrt = _planner(world, "rrt")
    _, p = rrt.plan(world.qI, world.qG)
    assert rrt.last_result.certificate is None
    if p:
        assert path_violations(p, *world.args()) == []
    # Overlapping by ``gap`` instead: closed.
    overlap = DiskWorld(f"overlap {gap}", r, X, Y, [below, (0.5, 0.2 + 2 * R - gap, R - r)], (0.2, 0.3), (0.8, 0.7))
    cert, _, _ = _check_decision(overlap)
    assert cert is not None


def test_coincident_obstacles():
    ring = ring_world(8, "normal", 0, "goal")
    doubled = _from_worlds_py(ring)
    doubled.obstacles = [o for o in ring.obstacles for _ in range(2)]
    cert, _, _ = _check_decision(doubled, brute=False)
    assert cert is not None
    world = random_world(11, 6, "normal", 3.0)
    world.obstacles = world.obstacles + world.obstacles[:3] + [world.obstacles[0]]
    _check_decision(world)
    _check_shortest(world)


def test_obstacles_outside_the_box():
    r = 0.02
    obstacles = [
        (-0.5, 0.5, 0.3),  # wholly outside, far from the wall
        (1.2, 0.5, 0.25),  # centre outside, reaching into the box across the right wall
        (0.5, -0.1, 0.3),  # centre below, reaching in up to y = 0.22
        (0.5, 1.3, 0.5),  # centre above, reaching down to y = 0.78
    ]
    world = DiskWorld("outside", r, 1.0, 1.0, obstacles, (0.1, 0.5), (0.9, 0.5))
    cert, decision, _ = _check_decision(world)
    assert cert is None and decision is True
    _check_shortest(world, expected=0.8)
    world = DiskWorld("outside, bent", r, 1.0, 1.0, obstacles, (0.1, 0.2), (0.9, 0.2))
    _check_decision(world)
    _check_shortest(world)
    # A disk in the middle overlapping the ones above and below: no path from left to right.
    closed = obstacles + [(0.5, 0.5, 0.27)]
    world = DiskWorld("outside, closed", r, 1.0, 1.0, closed, (0.1, 0.5), (0.9, 0.5))
    cert, decision, _ = _check_decision(world)
    assert cert is not None


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_start_equal_to_goal(algorithm):
    world = DiskWorld("qI = qG", 0.1, 1.0, 1.0, [(0.5, 0.5, 0.2)], (0.15, 0.15), (0.15, 0.15))
    assert find_barrier(*world.args()) is None
    planner = _planner(world, algorithm)
    G, p = planner.plan(world.qI, world.qG)
    assert p and p[0] == world.qI and p[-1] == world.qG and _length(p) == 0.0
    assert planner.last_result.solved and planner.last_result.certificate is None
    if algorithm == "shortest":
        assert planner.last_result.optimal_length == 0.0


def test_start_on_walls_and_in_corners():
    r = 0.0625
    obstacles = [(0.5, 0.5, 0.2), (0.3, 0.8, 0.08)]
    for qI, qG in [((r, 0.5), (1 - r, 0.5)), ((r, r), (1 - r, 1 - r)), ((0.5, r), (0.5, 1 - r)), ((r, 0.8), (0.5, 1 - r))]:
        world = DiskWorld("on the walls", r, 1.0, 1.0, obstacles, qI, qG)
        assert find_barrier(*world.args()) is None, qI
        _check_shortest(world)
