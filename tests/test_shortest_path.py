"""shortest_path(): the exact shortest path among disks, returned as a strictly free polyline.

Paths are verified with tests/exact_checker.py (independent of the package); optimal lengths
against closed forms where a world has one (one circle: two tangents and an arc).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from diskplan.complete import tangent_graph
from exact_checker import path_type_problems, path_violations
from oracles import exact_segment_free
from diskplan.planning.termination import TerminationCondition
from diskplan.complete.shortest import shortest_path
from diskplan.world.world import World


def _solve(r, X, Y, obstacles, start, goal, **options):
    options.setdefault("clearance", 1e-9 * max(X, Y))
    return shortest_path(World(r, X, Y, obstacles), start, goal, **options)


def _assert_good(r, X, Y, obstacles, start, goal, p, result, tolerance=1e-3):
    assert result.solved, result.reason
    assert result.algorithm == "shortest"
    assert not path_type_problems(p)
    assert p[0] == start and p[-1] == goal
    problems = path_violations(p, r, X, Y, obstacles, start, goal)
    assert not problems, problems[:3]
    length = sum(math.dist(a, b) for a, b in zip(p, p[1:]))
    assert result.optimal_length is not None
    assert length >= result.optimal_length * (1 - 1e-12)
    assert length <= (1 + tolerance) * result.optimal_length
    assert result.path_length == pytest.approx(length, rel=1e-12)
    assert result.optimal_length >= math.dist(start, goal) * (1 - 1e-15)


def _assert_good_exact(r, X, Y, obstacles, start, goal, p, result, tolerance=1e-3):
    """As :func:`_assert_good`, the segments checked in rationals (oracles.exact_segment_free):
    a path through a gap narrower than float distances resolve keeps less clearance than the
    float checker can confirm."""
    assert result.solved and result.reason == "solved", result.reason
    assert not path_type_problems(p)
    assert p[0] == start and p[-1] == goal
    assert all(exact_segment_free(a, b, r, X, Y, obstacles) for a, b in zip(p, p[1:]))
    length = sum(math.dist(a, b) for a, b in zip(p, p[1:]))
    assert result.optimal_length * (1 - 1e-12) <= length <= (1 + tolerance) * result.optimal_length


def _one_circle_length(c, R, s, g):
    """Two tangents and the arc between them around one circle (the arc on the short side)."""
    ds, dg = math.dist(s, c), math.dist(g, c)
    angle = abs(math.atan2(s[1] - c[1], s[0] - c[0]) - math.atan2(g[1] - c[1], g[0] - c[0]))
    angle = min(angle, 2 * math.pi - angle)
    arc = angle - math.acos(R / ds) - math.acos(R / dg)
    assert arc > 0  # else the straight segment is free: not a one-circle world
    return math.sqrt(ds * ds - R * R) + math.sqrt(dg * dg - R * R) + R * arc


def _random_world(seed, n, size=20.0, r=0.3):
    rng = np.random.default_rng(seed)
    obstacles = [(float(x), float(y), float(rr)) for x, y, rr in zip(rng.uniform(-1, size + 1, n), rng.uniform(-1, size + 1, n), rng.uniform(0.2, 1.0, n))]
    points = []
    while len(points) < 2:
        q = (float(rng.uniform(r, size - r)), float(rng.uniform(r, size - r)))
        if all(math.dist(q, o[:2]) > o[2] + r + 1e-6 for o in obstacles):
            points.append(q)
    return r, size, size, obstacles, points[0], points[1]


def test_straight_line_when_visible():
    obstacles = [(5.0, 8.0, 1.0), (5.0, 2.0, 1.0)]
    G, p, result = _solve(0.5, 10.0, 10.0, obstacles, (1.0, 5.0), (9.0, 5.0))
    assert p == [(1.0, 5.0), (9.0, 5.0)]
    assert result.optimal_length == 8.0
    _assert_good(0.5, 10.0, 10.0, obstacles, (1.0, 5.0), (9.0, 5.0), p, result)


@pytest.mark.parametrize("r", [0.0, 0.5])
def test_one_circle_is_two_tangents_and_an_arc(r):
    obstacles = [(5.0, 5.0, 1.5 - r)]
    start, goal = (1.0, 4.0), (9.0, 5.5)
    G, p, result = _solve(r, 10.0, 10.0, obstacles, start, goal)
    assert result.optimal_length == pytest.approx(_one_circle_length((5.0, 5.0), 1.5, start, goal), rel=1e-12)
    _assert_good(r, 10.0, 10.0, obstacles, start, goal, p, result)


@pytest.mark.parametrize("tolerance", [1e-2, 1e-3, 1e-5])
def test_length_tolerance_is_met(tolerance):
    obstacles = [(5.0, 5.0, 2.0)]
    start, goal = (1.0, 5.0), (9.0, 5.0)
    G, p, result = _solve(0.5, 10.0, 10.0, obstacles, start, goal, length_tolerance=tolerance)
    _assert_good(0.5, 10.0, 10.0, obstacles, start, goal, p, result, tolerance)


def _wall_with_gap(gap):
    """A column of C-space disks (R = 1) at x = 5 from below the box to above it, with one
    C-space gap of ``gap`` (workspace gap 2r + gap) between y = 4.5 and 4.5 + gap."""
    r = 0.5
    lower = [(5.0, y, 0.5) for y in (-0.5, 0.5, 1.5, 2.5, 3.5)]
    upper = [(5.0, 5.5 + gap + k, 0.5) for k in range(6)]
    return r, 10.0, 10.0, lower + upper, (2.0, 5.0), (8.0, 5.0)


@pytest.mark.parametrize("gap", [1e-6, 1e-5])
def test_a_gap_just_wider_than_the_robot_passes(gap):
    r, X, Y, obstacles, start, goal = _wall_with_gap(gap)
    G, p, result = _solve(r, X, Y, obstacles, start, goal)
    _assert_good(r, X, Y, obstacles, start, goal, p, result)
    # through the gap: about start -> (5, 4.5) -> goal, around the top of the lower column
    assert result.optimal_length == pytest.approx(2 * math.hypot(3.0, 0.5), rel=1e-2)


def test_exactly_touching_disks_block():
    r, X, Y, obstacles, start, goal = _wall_with_gap(0.0)
    G, p, result = _solve(r, X, Y, obstacles, start, goal)
    assert p == [] and not result.solved
    assert result.reason.startswith("search exhausted")
    assert result.optimal_length is None


def test_touching_pair_between_walls_blocks_and_a_tiny_gap_opens_it():
    # r = 0: two disks touching each other at (5, 5) and the walls y = 0 and y = 10 exactly.
    obstacles = [(5.0, 2.5, 2.5), (5.0, 7.5, 2.5)]
    G, p, result = _solve(0.0, 10.0, 10.0, obstacles, (1.0, 5.0), (9.0, 5.0))
    assert p == [] and result.reason.startswith("search exhausted")
    # one disk shrunk by 1e-6: a gap at the wall y = 0 (and one between the disks)
    opened = [(5.0, 2.5, 2.5 - 1e-6), (5.0, 7.5, 2.5)]
    G, p, result = _solve(0.0, 10.0, 10.0, opened, (1.0, 5.0), (9.0, 5.0))
    _assert_good(0.0, 10.0, 10.0, opened, (1.0, 5.0), (9.0, 5.0), p, result)


def test_disk_touching_both_walls_blocks():
    obstacles = [(5.0, 5.0, 5.0)]
    G, p, result = _solve(0.0, 10.0, 10.0, obstacles, (1.0, 5.0), (9.0, 5.0))
    assert p == [] and result.reason.startswith("search exhausted")


def test_obstacle_partly_outside_the_box_and_start_and_goal_on_the_wall():
    r = 0.5
    obstacles = [(5.0, -1.0, 1.5), (5.0, 30.0, 3.0)]  # the second lies wholly outside
    start, goal = (1.0, 0.5), (9.0, 0.5)  # on the wall y = r
    G, p, result = _solve(r, 10.0, 10.0, obstacles, start, goal)
    assert result.optimal_length == pytest.approx(_one_circle_length((5.0, -1.0), 2.0, start, goal), rel=1e-12)
    _assert_good(r, 10.0, 10.0, obstacles, start, goal, p, result)


def test_a_disk_touching_a_wall_from_outside_or_inside():
    # C-space disks of radius 1/4 touching the left wall x = r = 1/8 at P = (1/8, 1/2); qI, qG
    # on that wall on either side of P.
    r, start, goal = 0.125, (0.125, 0.25), (0.125, 0.75)
    # From outside (centre (-1/8, 1/2)): it meets B only at P, the optimum runs along the wall
    # (the graph leaves the disk out) and the polyline bends inward at P.
    outside = [(-0.125, 0.5, 0.125)]
    G, p, result = _solve(r, 1.0, 1.0, outside, start, goal)
    assert result.optimal_length == 0.5 and G.disks["wall_contacts"].tolist() == [[0.125, 0.5, 1.0, 0.0]]
    _assert_good(r, 1.0, 1.0, outside, start, goal, p, result)
    # The same with a second disk 1e-7 inside the wall at P and a large clearance: the bend
    # shrinks until it fits the gap.
    gap = [outside[0], (0.125 + 1e-7 + 0.1875, 0.5, 0.0625)]
    G, p, result = _solve(r, 1.0, 1.0, gap, start, goal, clearance=0.01)
    assert result.optimal_length == 0.5
    _assert_good(r, 1.0, 1.0, gap, start, goal, p, result)
    # An ulp farther out it misses B, and the wall segment misses it by less than the float
    # tests can tell: left out and bent around all the same.
    farther = [(math.nextafter(-0.125, -1.0), 0.5, 0.125)]
    G, p, result = _solve(r, 1.0, 1.0, farther, start, goal)
    assert result.optimal_length == 0.5 and len(G.disks["wall_contacts"]) == 1
    _assert_good(r, 1.0, 1.0, farther, start, goal, p, result)
    # From inside (centre (3/8, 1/2)): P is a zero-width gap between disk and wall, it blocks.
    # The tangents from qI and qG meet at P; around the far side: two tangents of length 1/4
    # and a half circle.
    inside = [(0.375, 0.5, 0.125)]
    G, p, result = _solve(r, 1.0, 1.0, inside, start, goal)
    assert result.optimal_length == pytest.approx(0.5 + 0.25 * math.pi, rel=1e-12)
    _assert_good(r, 1.0, 1.0, inside, start, goal, p, result)


def test_same_start_and_goal_is_one_point():
    G, p, result = _solve(0.5, 10.0, 10.0, [(5.0, 5.0, 1.0)], (2.0, 2.0), (2.0, 2.0))
    assert p == [(2.0, 2.0)]
    assert result.solved and result.optimal_length == 0.0 and result.path_length == 0.0


def test_coincident_and_contained_obstacles_change_nothing():
    start, goal = (1.0, 4.0), (9.0, 5.5)
    single = _solve(0.3, 10.0, 10.0, [(5.0, 5.0, 1.2)], start, goal)[2]
    crowded = [(5.0, 5.0, 1.2), (5.0, 5.0, 1.2), (5.2, 5.1, 0.5), (5.0, 5.0, 1.2), (5.0, 5.0, 1.0)]
    G, p, result = _solve(0.3, 10.0, 10.0, crowded, start, goal)
    assert result.details["disks_dropped"] == 4
    assert result.optimal_length == single.optimal_length
    _assert_good(0.3, 10.0, 10.0, crowded, start, goal, p, result)


@pytest.mark.parametrize("seed", range(8))
def test_random_small_worlds_are_exact(seed):
    r, X, Y, obstacles, start, goal = _random_world(seed, 25, size=12.0)
    G, p, result = _solve(r, X, Y, obstacles, start, goal)
    if p:
        _assert_good(r, X, Y, obstacles, start, goal, p, result)
    else:
        assert result.reason.startswith("search exhausted")


@pytest.mark.parametrize("seed", range(3))
def test_hiding_in_large_worlds_keeps_the_optimum(seed, monkeypatch):
    """The lazy search with hidden-interval pruning (n > SMALL_WORLD) finds the same optimum
    as testing every candidate tangent."""
    r, X, Y, obstacles, start, goal = _random_world(100 + seed, 160, size=25.0)
    G, p, pruned = _solve(r, X, Y, obstacles, start, goal)
    if p:
        _assert_good(r, X, Y, obstacles, start, goal, p, pruned)
    monkeypatch.setattr(tangent_graph, "SMALL_WORLD", 10**9)
    full = _solve(r, X, Y, obstacles, start, goal)[2]
    assert pruned.solved == full.solved
    if full.solved:
        assert pruned.optimal_length == pytest.approx(full.optimal_length, rel=1e-12)
        assert pruned.details["segment_tests"] < full.details["segment_tests"]


def test_the_same_input_gives_the_same_path():
    r, X, Y, obstacles, start, goal = _random_world(3, 80, size=20.0)
    first = _solve(r, X, Y, obstacles, start, goal)
    second = _solve(r, X, Y, obstacles, start, goal)
    assert first[1] == second[1]
    assert first[2].optimal_length == second[2].optimal_length


def _ring_world():
    """A closed ring of 40 overlapping C-space disks around the goal: no path."""
    obstacles = [(10.0 + 5.0 * math.cos(t), 10.0 + 5.0 * math.sin(t), 0.5) for t in np.linspace(0, 2 * math.pi, 40, endpoint=False)]
    return 0.3, 20.0, 20.0, obstacles, (1.0, 1.0), (10.0, 10.0)


def test_no_path_exhausts_the_search_and_a_limit_stops_it():
    r, X, Y, obstacles, start, goal = _ring_world()
    G, p, result = _solve(r, X, Y, obstacles, start, goal)
    assert p == [] and not result.solved and result.reason.startswith("search exhausted")
    G, p, result = _solve(r, X, Y, obstacles, start, goal, termination=TerminationCondition(max_iterations=1))
    assert p == [] and result.reason.startswith("iteration limit")


def test_graph_is_drawn():
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    G, p, result = _solve(0.5, 10.0, 10.0, [(5.0, 5.0, 1.0), (3.0, 6.0, 0.8)], (1.0, 4.0), (9.0, 6.0))
    fig, ax = plt.subplots()
    G.draw(ax)
    assert len(ax.collections) >= 2
    plt.close(fig)
    assert result.tree_size == len(G) and result.details["circles_opened"] >= 1


@pytest.mark.parametrize("seed", range(6))
def test_small_world_tables_match_the_lazy_search(seed, monkeypatch):
    """Small worlds build every segment and arc in one pass; the lazy per-circle build
    (with hiding) must give the same optimum, also where disks overlap."""
    r, X, Y, obstacles, start, goal = _random_world(200 + seed, 40, size=12.0)
    tables = _solve(r, X, Y, obstacles, start, goal)[2]
    monkeypatch.setattr(tangent_graph, "SMALL_WORLD", 0)
    lazy = _solve(r, X, Y, obstacles, start, goal)[2]
    assert tables.solved == lazy.solved
    if lazy.solved:
        assert tables.optimal_length == pytest.approx(lazy.optimal_length, rel=1e-12)


def _near_touching(world, gap, side):
    """``world`` plus a disk whose C-space gap to the circle at the path's sharpest turn is
    ``gap``: on the turn's side ("arc": the path passes the gap or goes round) or opposite
    it ("back"). None when the new disk would cover start or goal."""
    r, X, Y, obstacles, start, goal = world
    p = _solve(*world)[1]
    turns = []
    for a, b, c in zip(p, p[1:], p[2:]):
        u, v = (b[0] - a[0], b[1] - a[1]), (c[0] - b[0], c[1] - b[1])
        turns.append((abs(math.atan2(u[0] * v[1] - u[1] * v[0], u[0] * v[0] + u[1] * v[1])), b))
    b = max(turns)[1]
    ox, oy, ro = min(obstacles, key=lambda o: math.dist(b, o[:2]) - o[2])
    angle = math.atan2(b[1] - oy, b[0] - ox) + (math.pi if side == "back" else 0.0)
    rk = 0.4
    dist = ro + r + rk + r + gap
    new = (ox + dist * math.cos(angle), oy + dist * math.sin(angle), rk)
    if any(math.dist(q, new[:2]) <= rk + r + 1e-6 for q in (start, goal)):
        return None
    return r, X, Y, obstacles + [new], start, goal


@pytest.mark.parametrize("gap", [1e-12, 1e-13, 1e-15])
@pytest.mark.parametrize("side", ["arc", "back"])
@pytest.mark.parametrize("seed", range(3))
def test_near_touching_disks_give_few_chords(seed, side, gap):
    """A disk within ~1e-13 of touching a circle the path turns on: the chord angle is
    local to that disk's window, so the polyline stays small (it took 440 000 vertices at
    1e-12 and ran out of memory at 1e-13 when the chord angle came from the smallest gap).
    Bound: ~82 chords per full turn at tolerance 1e-3 plus ~40 halvings per tight gap.

    A gap of ~1e-15 on the arc is narrower than float distances resolve: the path threads
    it through a gate (it used to go round, above the tolerance), checked in rationals."""
    world = _near_touching(_random_world(seed, 68, size=20.0, r=0.2), gap, side)
    assert world is not None
    r, X, Y, obstacles, start, goal = world
    G, p, result = _solve(r, X, Y, obstacles, start, goal)
    assert len(p) < 150
    if side == "arc" and gap < 1e-14:
        _assert_good_exact(r, X, Y, obstacles, start, goal, p, result)
        reference = _solve(*_near_touching(_random_world(seed, 68, size=20.0, r=0.2), 1e-12, side))[2]
        assert result.optimal_length == pytest.approx(reference.optimal_length, rel=1e-9)
        return
    _assert_good(r, X, Y, obstacles, start, goal, p, result)


def test_pair_a_sub_ulp_gap_apart_is_passed():
    """large_worlds seed 91 cut to two disks: (18, 17.5, 1) and (18, 19.35, 0.25), r = 0.3,
    are 1.44e-15 apart in exact arithmetic (19.35 rounds up). The infimum runs through the
    gap, and so does the path (a gate threads it; it used to go round, 12 % longer, and say
    so), within the tolerance of the infimum, checked in rationals."""
    from fractions import Fraction

    r, X, Y = 0.3, 30.0, 30.0
    obstacles = [(18.0, 17.5, 1.0), (18.0, 19.35, 0.25)]
    start, goal = (16.5, 18.3), (19.5, 19.3)
    d2 = (Fraction(19.35) - Fraction(17.5)) ** 2
    reach = Fraction(1.0) + Fraction(0.25) + 2 * Fraction(r)
    assert 0 < d2 - reach * reach < Fraction(1, 10**13)  # apart, by less than float distances resolve
    G, p, result = _solve(r, X, Y, obstacles, start, goal)
    _assert_good_exact(r, X, Y, obstacles, start, goal, p, result)
    # the infimum: the same pair opened to a 1e-9 gap (continuous in the gap)
    opened = [obstacles[0], (18.0, 19.35 + 1e-9, 0.25)]
    G2, p2, wide = _solve(r, X, Y, opened, start, goal)
    _assert_good(r, X, Y, opened, start, goal, p2, wide)
    assert result.optimal_length == pytest.approx(wide.optimal_length, rel=1e-8)
    # going round (the pair closed, overlapping by 1e-9) is more than 10 % longer
    closed = [obstacles[0], (18.0, 19.35 - 1e-9, 0.25)]
    G3, p3, shut = _solve(r, X, Y, closed, start, goal)
    _assert_good(r, X, Y, closed, start, goal, p3, shut)
    assert shut.optimal_length > 1.1 * result.optimal_length


def test_one_circle_with_a_near_touching_neighbour_on_the_arc():
    obstacles = [(5.0, 5.0, 1.0)]
    start, goal = (1.0, 4.0), (9.0, 5.5)
    optima = []
    for gap in (1e-9, 1e-12, 1e-14):
        world = _near_touching((0.5, 10.0, 10.0, obstacles, start, goal), gap, "arc")
        G, p, result = _solve(*world)
        assert len(p) < 100
        optima.append(result.optimal_length)
        if gap < 4e-14:  # narrower than float distances resolve next to the path: a gate
            _assert_good_exact(*world, p, result)
            assert optima[-1] == pytest.approx(optima[0], rel=1e-7)
        else:
            _assert_good(*world, p, result)


def _needle_gap_world():
    """examples/needle_gap.json: a wall of disks with one C-space gap 1e-6 wide."""
    import json
    import pathlib

    data = json.loads((pathlib.Path(__file__).resolve().parent.parent / "examples" / "needle_gap.json").read_text())
    obstacles = [tuple(o) for o in data["obstacles"]]
    return data["robot_radius"], data["Xmax"], data["Ymax"], obstacles, tuple(data["qI"][:2]), tuple(data["qG"][:2])


@pytest.mark.parametrize("tolerance", [1e-3, 1e-5])
def test_needle_gap_has_few_vertices(tolerance):
    """Tiny chords only near the gap point: at 1e-3 the path turns about 3 rad in all
    (~40 chords of sqrt(6e-3) rad) plus ~20 halvings at the gap; it had 1040 vertices when
    the gap set the chord angle along the whole arc. The bound scales as 1 / sqrt(tolerance)."""
    r, X, Y, obstacles, start, goal = _needle_gap_world()
    G, p, result = _solve(r, X, Y, obstacles, start, goal, length_tolerance=tolerance)
    _assert_good(r, X, Y, obstacles, start, goal, p, result, tolerance)
    assert len(p) < 100 * math.sqrt(1e-3 / tolerance)


def test_a_tolerance_needing_too_many_chords_stops():
    """A length tolerance of 1e-14 would need millions of chords: refused, not a hang."""
    G, p, result = _solve(0.5, 10.0, 10.0, [(5.0, 5.0, 2.0)], (1.0, 5.0), (9.0, 5.0), length_tolerance=1e-14)
    assert p == [] and not result.solved
    assert "chords" in result.reason and result.optimal_length is None


def test_gap_wall_has_few_vertices():
    r, X, Y, obstacles, start, goal = _wall_with_gap(1e-6)
    G, p, result = _solve(r, X, Y, obstacles, start, goal)
    _assert_good(r, X, Y, obstacles, start, goal, p, result)
    assert len(p) < 100


@pytest.mark.parametrize("seed", range(40))
def test_the_contact_graphs_contacts_give_the_same_disks(seed):
    """The planner reuses the contact graph's touching pairs and wall contacts (the same
    exact predicates) instead of finding them again: the prepared disks are identical,
    on random worlds and on dyadic ones with exact tangencies and wall contacts."""
    from complete_worlds import chain_world, dyadic_world, random_world

    from diskplan.complete.contact_graph import ContactGraph
    from diskplan.complete.prepared_disks import prepare_disks

    world = [dyadic_world(seed, 3 + seed % 12, wall_points=seed % 4 == 0), random_world(seed, 5 + seed % 30), chain_world(seed, 3)][seed % 3]
    if world is None:
        return
    w = World(world.robot_radius, world.xmax, world.ymax, world.obstacles)
    cg = ContactGraph(w)
    found, reused = prepare_disks(w), prepare_disks(w, contacts=(cg.touching, cg.wall_contacts))
    for key in ("cx", "cy", "R", "ro", "source", "nb_start", "nb_item", "walls", "wall_contacts"):
        assert np.array_equal(found[key], reused[key]), key


def _corner_forest(seed, n):
    """n disks (radii 0.5-1.5) covering about a quarter of a square box, the robot (0.3)
    from one corner to the opposite one: paths that turn about many disks."""
    rng = np.random.default_rng(seed)
    side = math.sqrt(n * math.pi * (1.0 / 12.0 + 1.0) / 0.25)
    start, goal = (1.0, 1.0), (side - 1.0, side - 1.0)
    obstacles = []
    while len(obstacles) < n:
        x, y, ro = float(rng.uniform(0, side)), float(rng.uniform(0, side)), float(rng.uniform(0.5, 1.5))
        if min(math.dist((x, y), start), math.dist((x, y), goal)) > ro + 0.4:
            obstacles.append((x, y, ro))
    return 0.3, side, side, obstacles, start, goal


def _configurations():
    """The planner's crossovers, each forced to one side: small-world tables or the lazy
    openings, dense or grid stages, one circle per opening or batches, plain-float or array
    helpers in the polyline and its exact check."""
    from diskplan.complete import openings, polyline_check, polyline_parts

    yield "default", []
    yield "lazy, dense stages, batches", [(tangent_graph, "SMALL_WORLD", 0), (openings, "DENSE_STAGES", 10**9)]
    yield "lazy, grid stages, one circle at a time", [(tangent_graph, "SMALL_WORLD", 0), (openings, "DENSE_STAGES", 0), (tangent_graph, "BATCH", 1)]
    yield "tables, array helpers", [(tangent_graph, "SMALL_WORLD", 10**9), (polyline_check, "SCALAR_PAIRS", 0), (polyline_parts, "SCALAR_PIECES", 0), (polyline_parts, "DENSE_PIECES", 0)]
    yield "plain-float helpers", [(polyline_check, "SCALAR_PAIRS", 10**9), (polyline_parts, "SCALAR_PIECES", 10**9)]


@pytest.mark.parametrize("seed", range(10))
def test_every_side_of_every_crossover_gives_the_same_answer(seed, monkeypatch):
    """Issue 15: the fast paths chosen by size (plain floats for few disks, the all-pairs
    tables up to SMALL_WORLD disks, the lazy batched openings beyond, dense or grid stages)
    give identical optima and routes, and exactly free paths (checked in rationals), on
    random worlds and dyadic ones with exact tangencies, forced to each side in turn."""
    from complete_worlds import dyadic_world

    if seed % 3 == 2:
        world = dyadic_world(seed, 8 + 3 * seed, robot_zero=seed % 4 == 1, wall_points=True)
        if world is None:
            return
        r, X, Y, obstacles, start, goal = world.args()
    else:
        r, X, Y, obstacles, start, goal = _corner_forest(seed, (12, 40, 90, 160)[seed % 4])
    answers = []
    for name, patches in _configurations():
        with monkeypatch.context() as m:
            for module, attribute, value in patches:
                m.setattr(module, attribute, value)
            G, p, result = _solve(r, X, Y, obstacles, start, goal)
            certificate = None
            if not result.solved:  # through the course class: the proof that no path exists
                import diskplan

                planner = diskplan.CircularMobileRobotPathPlanning(r, X, Y, obstacles, algorithm="shortest")
                planner.plan(start, goal)
                certificate = tuple(planner.last_result.certificate.chain)
        if result.solved:
            assert all(exact_segment_free(a, b, r, X, Y, obstacles) for a, b in zip(p, p[1:])), name
        answers.append((name, result.solved, result.optimal_length, result.details.get("route"), certificate))
    first = answers[0]
    for name, solved, optimum, route, certificate in answers[1:]:
        assert solved == first[1], (name, first)
        assert certificate == first[4], name
        if solved:
            assert optimum == pytest.approx(first[2], rel=1e-12), (name, optimum, first[2])
            assert route == first[3], (name, route, first[3])
