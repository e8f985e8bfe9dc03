"""Self-tests of the complete-planning oracles (tests/oracles.py): closed forms, the worlds of
tests/worlds.py (solvable or not by construction), the oracles against each other, and
exact hand-built tangencies. Nothing here imports package code."""

from __future__ import annotations

import math
from collections import deque
from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from complete_worlds import chain_world, dyadic_world, random_world
from oracles import (
    _Components,
    brute_force_shortest_length,
    certificate_problems,
    exact_point_free,
    exact_segment_free,
    flood_fill_decision,
)
from worlds import RADIUS_KINDS, ring_world, straight_line_world, wall_world

seeds = st.integers(0, 2**32 - 1)
FAST = settings(deadline=None, max_examples=40)


def _cert(*chain):
    return SimpleNamespace(chain=list(chain))


# ------------------------------------------------------------------------ closed forms
@FAST
@given(
    X=st.floats(1.0, 20.0),
    Y=st.floats(1.0, 20.0),
    fx=st.floats(0.0, 1.0),
    fy=st.floats(0.0, 1.0),
    gx=st.floats(0.0, 1.0),
    gy=st.floats(0.0, 1.0),
    r=st.sampled_from([0.0, 1e-9, 0.01, 0.2]),
)
def test_no_obstacles_gives_the_straight_line(X, Y, fx, fy, gx, gy, r):
    if X <= 2 * r or Y <= 2 * r:
        return
    qI = (r + fx * (X - 2 * r), r + fy * (Y - 2 * r))
    qG = (r + gx * (X - 2 * r), r + gy * (Y - 2 * r))
    if not (exact_segment_free(qI, qI, r, X, Y, []) and exact_segment_free(qG, qG, r, X, Y, [])):
        return  # rounded past the far wall X - r (the box is exact)
    assert brute_force_shortest_length(r, X, Y, [], qI, qG) == math.dist(qI, qG)
    assert flood_fill_decision(r, X, Y, [], qI, qG) is True


def _one_disk_length(c, R, qI, qG):
    """Tangent, arc, tangent around one disk (the segment qI-qG blocked by it)."""
    a = math.dist(qI, c)
    b = math.dist(qG, c)
    ui = ((qI[0] - c[0]) / a, (qI[1] - c[1]) / a)
    ug = ((qG[0] - c[0]) / b, (qG[1] - c[1]) / b)
    theta = math.atan2(abs(ui[0] * ug[1] - ui[1] * ug[0]), ui[0] * ug[0] + ui[1] * ug[1])
    return math.sqrt(a * a - R * R) + math.sqrt(b * b - R * R) + R * (theta - math.acos(R / a) - math.acos(R / b))


@settings(deadline=None, max_examples=150)
@given(
    ro=st.floats(0.05, 2.0),
    r=st.sampled_from([0.0, 1e-9, 0.05, 0.3]),
    a=st.floats(1.01, 4.0),
    b=st.floats(1.01, 4.0),
    phi=st.floats(0.0, 2 * math.pi),
    turn=st.floats(-0.6, 0.6),
)
def test_one_disk_matches_the_closed_form(ro, r, a, b, phi, turn):
    # qI and qG at distances a R and b R from the centre, nearly opposite: the segment is
    # blocked; the box is large enough that no wall comes near.
    R = r + ro
    c = (50.0, 50.0)
    qI = (c[0] + a * R * math.cos(phi), c[1] + a * R * math.sin(phi))
    psi = phi + math.pi + turn
    qG = (c[0] + b * R * math.cos(psi), c[1] + b * R * math.sin(psi))
    obstacles = [(c[0], c[1], ro)]
    length = brute_force_shortest_length(r, 100.0, 100.0, obstacles, qI, qG)
    if exact_segment_free(qI, qG, r, 100.0, 100.0, obstacles):
        assert length == math.dist(qI, qG)
    else:
        assert math.isclose(length, _one_disk_length(c, R, qI, qG), rel_tol=1e-12)
    assert flood_fill_decision(r, 100.0, 100.0, obstacles, qI, qG) is True


def test_a_start_within_rounding_of_a_disk():
    # qI 4.5e-12 above the rightmost point of the circle: 4e-24 outside it, so its float
    # distance rounds onto the circle and no tangent angle exists. Its tangent points are
    # within rounding of it: the length is the limit of the closed form (qI on the circle:
    # the arc from qI's direction to the tangent point of qG, and that tangent).
    c, R = (16.0, 12.0), 2.5
    qI, qG = (18.5, 12.0 + 5 * 2.0**-40), (10.0, 20.0)
    assert math.hypot(qI[0] - c[0], qI[1] - c[1]) == R and exact_point_free(qI, 0.0, 40.0, 40.0, [(c[0], c[1], R)])
    length = brute_force_shortest_length(0.0, 40.0, 40.0, [(c[0], c[1], R)], qI, qG)
    b = math.dist(qG, c)
    to_goal = math.atan2(qG[1] - c[1], qG[0] - c[0]) - math.acos(R / b)  # the tangent point of qG, ccw from qI
    limit = R * (to_goal - math.atan2(qI[1] - c[1], qI[0] - c[0])) + math.sqrt(b * b - R * R)
    assert math.isclose(length, limit, rel_tol=1e-9), (length, limit)


def test_one_disk_against_a_wall_forces_the_other_side():
    # The disk reaches the bottom wall: the way round goes over the top.
    r, ro = 0.1, 1.0
    R = r + ro
    c = (5.0, 1.0)  # y - R = -0.1 < r: blocked below
    qI, qG = (2.0, 1.0), (8.0, 1.0)
    length = brute_force_shortest_length(r, 10.0, 10.0, [(c[0], c[1], ro)], qI, qG)
    assert math.isclose(length, _one_disk_length(c, R, qI, qG), rel_tol=1e-12)
    # Lifted so that the arc over the top is cut by the top wall: no way round.
    assert brute_force_shortest_length(r, 10.0, 2.0, [(c[0], c[1], ro)], qI, qG) == math.inf
    assert flood_fill_decision(r, 10.0, 2.0, [(c[0], c[1], ro)], qI, qG) is False


# ------------------------------------------------------------- metamorphic properties
@settings(deadline=None, max_examples=30)
@given(seed=seeds, n=st.sampled_from([3, 6, 10]), kind=st.sampled_from(RADIUS_KINDS))
def test_brute_force_is_invariant_under_exact_symmetries(seed, n, kind):
    world = random_world(seed, n, kind, density=3.0)
    if world is None:
        return
    r, X, Y, obs, qI, qG = world.args()
    base = brute_force_shortest_length(r, X, Y, obs, qI, qG)
    assert base >= math.dist(qI, qG)

    def same(value):
        if math.isinf(base):
            return value == math.inf
        return math.isclose(value, base, rel_tol=1e-12)

    assert same(brute_force_shortest_length(r, X, Y, obs, qG, qI))
    # Mirror x -> X - x is exact in floats only up to rounding; scaling by 2 is exact.
    assert brute_force_shortest_length(2 * r, 2 * X, 2 * Y, [(2 * x, 2 * y, 2 * ro) for x, y, ro in obs], (2 * qI[0], 2 * qI[1]), (2 * qG[0], 2 * qG[1])) == (
        2 * base if math.isinf(base) else pytest.approx(2 * base, rel=1e-12)
    )
    # Swapping the axes.
    assert same(brute_force_shortest_length(r, Y, X, [(y, x, ro) for x, y, ro in obs], qI[::-1], qG[::-1]))
    # Duplicates, a disk inside another and a far disk change nothing.
    x0, y0, ro0 = obs[0]
    extra = obs + [obs[0], (x0, y0, 0.5 * ro0), (-10.0 * X, -10.0 * Y, 1.0)]
    assert same(brute_force_shortest_length(r, X, Y, extra, qI, qG))


@settings(deadline=None, max_examples=30)
@given(seed=seeds, n=st.sampled_from([2, 5, 9]))
def test_adding_an_obstacle_never_shortens(seed, n):
    world = random_world(seed, n + 1, "normal", density=2.0)
    if world is None:
        return
    r, X, Y, obs, qI, qG = world.args()
    # The same optimum, summed along another Dijkstra order, may differ in its last bits.
    fewer, more = brute_force_shortest_length(r, X, Y, obs[:-1], qI, qG), brute_force_shortest_length(r, X, Y, obs, qI, qG)
    assert fewer <= more * (1.0 + 1e-12), (fewer, more)


# ------------------------------------------------------------------ worlds.py worlds
@settings(deadline=None, max_examples=25)
@given(seed=seeds, kind=st.sampled_from(RADIUS_KINDS), n=st.sampled_from([0, 3, 12]), scale=st.sampled_from([1e-3, 1.0, 1000.0]))
def test_straight_line_worlds(seed, kind, n, scale):
    w = straight_line_world(seed, kind, n, scale)
    args = (w.robot_radius, w.xmax, w.ymax, w.obstacles, w.qI, w.qG)
    assert brute_force_shortest_length(*args) == math.dist(w.qI, w.qG)
    assert flood_fill_decision(*args) is True


@settings(deadline=None, max_examples=25)
@given(seed=seeds, kind=st.sampled_from(RADIUS_KINDS), gap=st.sampled_from([0.05, 0.1, 0.2]), n_clutter=st.sampled_from([0, 4]), scale=st.sampled_from([1e-3, 1.0, 1000.0]))
def test_walls_with_a_gap(seed, kind, gap, n_clutter, scale):
    w = wall_world(seed, kind, 12, gap, n_clutter, scale)
    args = (w.robot_radius, w.xmax, w.ymax, w.obstacles, w.qI, w.qG)
    length = brute_force_shortest_length(*args)
    witness = sum(math.dist(a, b) for a, b in zip(w.witness, w.witness[1:]))
    assert math.dist(w.qI, w.qG) <= length <= witness * (1 + 1e-12)
    assert flood_fill_decision(*args) is True


@settings(deadline=None, max_examples=25)
@given(seed=seeds, kind=st.sampled_from(RADIUS_KINDS), n_clutter=st.sampled_from([0, 4]), scale=st.sampled_from([1e-3, 1.0, 1000.0]))
def test_unbroken_walls(seed, kind, n_clutter, scale):
    w = wall_world(seed, kind, 12, None, n_clutter, scale)
    args = (w.robot_radius, w.xmax, w.ymax, w.obstacles, w.qI, w.qG)
    assert brute_force_shortest_length(*args) == math.inf
    assert flood_fill_decision(*args) is False
    # The wall's chain, closed round the left side of the box, is a certificate.
    wall = sorted(range(12), key=lambda k: w.obstacles[k][1])
    assert certificate_problems(_cert(*wall, "top", "left", "bottom"), *args) == []
    assert certificate_problems(_cert("bottom", *wall, "top", "right"), *args) == []
    problems = certificate_problems(_cert(*wall, "top", "bottom"), *args)
    assert problems and "not adjacent" in problems[0]


@settings(deadline=None, max_examples=25)
@given(seed=seeds, kind=st.sampled_from(RADIUS_KINDS), enclose=st.sampled_from(["goal", "start"]), scale=st.sampled_from([1e-3, 1.0, 1000.0]))
def test_rings(seed, kind, enclose, scale):
    w = ring_world(seed, kind, 0, enclose, scale)
    args = (w.robot_radius, w.xmax, w.ymax, w.obstacles, w.qI, w.qG)
    if len(w.obstacles) <= 40:
        assert brute_force_shortest_length(*args) == math.inf
    # Consecutive disks may overlap by less than a cell: not always decided.
    assert flood_fill_decision(*args) is not True
    n = len(w.obstacles)
    assert certificate_problems(_cert(*range(n)), *args) == []
    assert certificate_problems(_cert(*reversed(range(n))), *args) == []
    # Leaving one out breaks a link; the ring around neither point separates nothing.
    assert "do not touch" in certificate_problems(_cert(*range(1, n - 1)), *args)[0] or n <= 3
    inside = w.qG if enclose == "goal" else w.qI
    assert "separates nothing" in certificate_problems(_cert(*range(n)), w.robot_radius, w.xmax, w.ymax, w.obstacles, inside, inside)[0]


def test_the_flood_fill_proves_most_rings_and_walls_separated():
    decided = 0
    for seed in range(30):
        for w in (ring_world(seed, RADIUS_KINDS[seed % 3], 3 * (seed % 2), "goal" if seed % 4 < 2 else "start"), wall_world(seed, RADIUS_KINDS[seed % 3], 12, None, 3 * (seed % 2))):
            decided += flood_fill_decision(w.robot_radius, w.xmax, w.ymax, w.obstacles, w.qI, w.qG) is False
    assert decided >= 0.8 * 60, decided


# ------------------------------------------------------------- the oracles agree
def _agree(world, counts):
    args = world.args()
    decision = flood_fill_decision(*args)
    length = brute_force_shortest_length(*args)
    counts[decision] = counts.get(decision, 0) + 1
    if decision is True:
        assert math.isfinite(length), world.describe()
    if decision is False:
        assert length == math.inf, world.describe()
    return decision, length


def test_oracles_agree_and_the_flood_fill_decides_most_random_worlds():
    counts = {}
    for seed in range(120):
        world = random_world(seed, [3, 6, 10, 15][seed % 4], RADIUS_KINDS[seed % 3], density=3.0)
        if world is not None:
            _agree(world, counts)
    decided = (counts.get(True, 0) + counts.get(False, 0)) / sum(counts.values())
    assert decided >= 0.95 and counts.get(False, 0) >= 10, counts


def test_oracles_agree_on_chains_with_thin_gaps_and_overlaps():
    counts = {}
    lengths = []
    for seed in range(80):
        world = chain_world(seed, [0, 3, 8][seed % 3], RADIUS_KINDS[seed % 3])
        if world is not None:
            lengths.append(_agree(world, counts)[1])
    decided = (counts.get(True, 0) + counts.get(False, 0)) / sum(counts.values())
    separated = sum(1 for v in lengths if v == math.inf)
    assert decided >= 0.6 and 0.25 * len(lengths) <= separated <= 0.75 * len(lengths), (counts, separated)


def test_oracles_agree_on_worlds_with_exact_tangencies():
    counts = {}
    separated = 0
    for seed in range(80):
        world = dyadic_world(seed, [3, 6, 10, 15][seed % 4], seed % 2 == 0)
        if world is not None:
            separated += _agree(world, counts)[1] == math.inf
    assert separated >= 3 and counts.get(None, 0) >= 3, counts


# ------------------------------------------------------------- exact tangencies
def test_touching_pair_closes_a_gap_exactly():
    # r = 0: the disks touch each other at (0.5, 0.5) and the side walls at (0, 0.5), (1, 0.5);
    # qI and qG lie on the pair's common tangent x = 0.5.
    pair = [(0.25, 0.5, 0.25), (0.75, 0.5, 0.25)]
    qI, qG = (0.5, 0.1), (0.5, 0.9)
    assert brute_force_shortest_length(0.0, 1.0, 1.0, pair, qI, qG) == math.inf
    assert flood_fill_decision(0.0, 1.0, 1.0, pair, qI, qG) is not True
    for chain in (("left", 0, 1, "right", "top"), ("left", 0, 1, "right", "bottom"), (1, 0, "left", "top", "right")):
        assert certificate_problems(_cert(*chain), 0.0, 1.0, 1.0, pair, qI, qG) == [], chain
    # One ulp apart: a gap of 1e-16, a path exists (0.8 is the infimum).
    apart = [(0.25, 0.5, 0.25), (math.nextafter(0.75, 1.0), 0.5, 0.25)]
    assert brute_force_shortest_length(0.0, 1.0, 1.0, apart, qI, qG) == pytest.approx(0.8, rel=1e-12)
    assert "do not touch" in certificate_problems(_cert("left", 0, 1, "right", "top"), 0.0, 1.0, 1.0, apart, qI, qG)[0]
    # One ulp off the left wall: a path along the wall.
    off_wall = [(math.nextafter(0.25, 1.0), 0.5, 0.25), (0.75 + 2**-54, 0.5, 0.25)]
    assert math.isfinite(brute_force_shortest_length(0.0, 1.0, 1.0, off_wall, qI, qG))
    assert "does not reach the left wall" in certificate_problems(_cert("left", 0, 1, "right", "top"), 0.0, 1.0, 1.0, off_wall, qI, qG)[0]


def test_touching_pair_with_a_robot_radius():
    # r = 1/16, C-space radii 1/4 each: tangent at (0.5, 0.5); the walls are overlapped.
    r = 1 / 16
    pair = [(0.25, 0.5, 0.25 - r), (0.75, 0.5, 0.25 - r)]
    qI, qG = (0.5, 0.2), (0.5, 0.8)
    assert brute_force_shortest_length(r, 1.0, 1.0, pair, qI, qG) == math.inf
    assert certificate_problems(_cert(0, 1, "right", "top", "left"), r, 1.0, 1.0, pair, qI, qG) == []


def test_disks_touching_walls_exactly():
    # C-space radii 1/4: the lower disk touches the bottom wall y = r exactly, the upper one
    # the top wall y = Y - r, and each other: a closed wall between qI (left) and qG (right).
    r, X, Y = 0.125, 2.0, 1.25
    column = [(1.0, 0.375, 0.125), (1.0, 0.875, 0.125)]
    qI, qG = (0.5, 0.6), (1.5, 0.6)
    assert brute_force_shortest_length(r, X, Y, column, qI, qG) == math.inf
    assert certificate_problems(_cert("bottom", 0, 1, "top", "left"), r, X, Y, column, qI, qG) == []
    # The lower disk an ulp up: the robot slides along the bottom wall.
    lifted = [(1.0, math.nextafter(0.375, 1.0), 0.125), (1.0, 0.875 + 2**-52, 0.125)]
    length = brute_force_shortest_length(r, X, Y, lifted, qI, qG)
    assert math.isfinite(length) and length > 1.0
    assert "does not reach the bottom wall" in certificate_problems(_cert("bottom", 0, 1, "top", "left"), r, X, Y, lifted, qI, qG)[0]


def test_disk_touching_a_wall_from_outside_leaves_the_wall_free():
    # C-space disk centred left of the box touching x = r from outside: qI and qG on the wall.
    r = 0.125
    disk = [(-0.25, 0.5, 0.25)]  # R = 0.375, rightmost point x = 0.125 = r
    qI, qG = (r, 0.25), (r, 0.75)
    assert not exact_segment_free(qI, qG, r, 1.0, 1.0, disk)
    length = brute_force_shortest_length(r, 1.0, 1.0, disk, qI, qG)
    assert length == pytest.approx(0.5, rel=1e-12)


def test_corner_pocket_certificate():
    # One disk reaching both the left and the bottom wall closes off the corner.
    r = 0.0
    disk = [(0.3, 0.3, 0.35)]
    qI, qG = (0.02, 0.02), (0.9, 0.9)
    assert brute_force_shortest_length(r, 1.0, 1.0, disk, qI, qG) == math.inf
    assert flood_fill_decision(r, 1.0, 1.0, disk, qI, qG) is False
    assert certificate_problems(_cert(0, "left", "bottom"), r, 1.0, 1.0, disk, qI, qG) == []
    assert certificate_problems(_cert("bottom", "left", 0), r, 1.0, 1.0, disk, qI, qG) == []
    # Round the other three corners instead: the same pocket, the complementary polygon.
    assert certificate_problems(_cert(0, "bottom", "right", "top", "left"), r, 1.0, 1.0, disk, qI, qG) == []
    assert "separates nothing" in certificate_problems(_cert(0, "left", "bottom"), r, 1.0, 1.0, disk, (0.5, 0.9), qG)[0]


def test_malformed_certificates_are_reported():
    disk = [(0.3, 0.3, 0.35)]
    args = (0.0, 1.0, 1.0, disk, (0.02, 0.02), (0.9, 0.9))
    assert certificate_problems(SimpleNamespace(), *args)
    assert certificate_problems(_cert(), *args)
    assert "not a wall name" in certificate_problems(_cert(0, "Left", "bottom"), *args)[0]
    assert "there are 1 obstacles" in certificate_problems(_cert(1, "left", "bottom"), *args)[0]
    assert "neither" in certificate_problems(_cert(0.0, "left", "bottom"), *args)[0]
    assert "neither" in certificate_problems(_cert(True, "left", "bottom"), *args)[0]
    assert "only walls" in certificate_problems(_cert("left", "bottom", "right", "top"), *args)[0]
    assert certificate_problems(_cert(np.int64(0), "left", "bottom"), *args) == []


# ------------------------------------------------------------- grid components
@settings(deadline=None, max_examples=60)
@given(seed=seeds, nx=st.integers(1, 30), ny=st.integers(1, 30), p=st.floats(0.2, 0.8))
def test_grid_components_match_a_breadth_first_search(seed, nx, ny, p):
    allowed = np.random.default_rng(seed).random((nx, ny)) < p
    parts = _Components(allowed)
    seen = {}
    for start in zip(*np.nonzero(allowed)):
        if start in seen:
            continue
        queue = deque([start])
        seen[start] = start
        while queue:
            i, j = queue.popleft()
            for di in (-1, 0, 1):
                for dj in (-1, 0, 1):
                    k = (i + di, j + dj)
                    if 0 <= k[0] < nx and 0 <= k[1] < ny and allowed[k] and k not in seen:
                        seen[k] = start
                        queue.append(k)
    for i in range(nx):
        for j in range(ny):
            assert (parts.label(i, j) is None) == (not allowed[i, j])
    cells = list(seen)
    for a in cells[:40]:
        for b in cells[:40]:
            assert (parts.label(*a) == parts.label(*b)) == (seen[a] == seen[b])


def test_qI_on_a_wall_and_in_a_corner():
    r = 0.05
    obstacles = [(0.5, 0.5, 0.2)]
    for qI in [(r, 0.5), (r, r), (1.0 - r, 1.0 - r)]:
        qG = (1.0 - qI[0], 1.0 - qI[1])
        length = brute_force_shortest_length(r, 1.0, 1.0, obstacles, qI, qG)
        assert math.isfinite(length) and length > math.dist(qI, qG)
        assert flood_fill_decision(r, 1.0, 1.0, obstacles, qI, qG) is True


def test_start_equal_to_goal():
    assert brute_force_shortest_length(0.1, 1.0, 1.0, [(0.5, 0.5, 0.2)], (0.1, 0.1), (0.1, 0.1)) == 0.0
    assert flood_fill_decision(0.1, 1.0, 1.0, [(0.5, 0.5, 0.2)], (0.1, 0.1), (0.1, 0.1)) is True


def test_oracles_reject_a_query_in_collision():
    with pytest.raises(ValueError, match="qG"):
        brute_force_shortest_length(0.1, 1.0, 1.0, [(0.5, 0.5, 0.2)], (0.1, 0.1), (0.5, 0.5))
    with pytest.raises(ValueError, match="qI"):
        flood_fill_decision(0.1, 1.0, 1.0, [], (0.05, 0.5), (0.5, 0.5))
