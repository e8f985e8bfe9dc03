"""barrier.py: the proof that no path exists.

Every certificate returned here is checked by tests/barrier_checker.py (Fraction
arithmetic, its own polygon and crossing-rule winding numbers); worlds solvable by
construction (a checked witness path) must give None.
"""

from __future__ import annotations

import math
import re
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from diskplan.complete import contact_graph as barrier
import geometry
import midterm
from diskplan.complete.certificate import BarrierCertificate
from diskplan.complete.contact_graph import ContactGraph, find_barrier
from barrier_checker import certificate_problems, touch
from exact_checker import path_violations
from diskplan.path_planning import CircularMobileRobotPathPlanning
from diskplan.world.obstacles import CircularObstacle, parse_circular_obstacles
from diskplan.world.world import World
from worlds import RADIUS_KINDS, ring_world, straight_line_world, wall_world

FAST = settings(deadline=None, max_examples=40)
nextafter = math.nextafter


def _check(certificate, r, X, Y, obstacles, qI, qG):
    assert certificate is not None, "no barrier found"
    problems = certificate_problems(certificate, r, X, Y, obstacles, qI, qG)
    assert not problems, (problems, certificate)
    return certificate


def _world_barrier(world):
    return find_barrier(world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qI, world.qG)


# ------------------------------------------------------------------ worlds by construction
@FAST
@given(st.integers(0, 10**6), st.sampled_from(RADIUS_KINDS), st.integers(0, 40), st.sampled_from(["goal", "start"]), st.sampled_from([1.0, 1e-4, 1e5, 1e-150, 1e150]))
def test_ring_world_is_certified(seed, radius_kind, n_clutter, enclose, scale):
    world = ring_world(seed, radius_kind, n_clutter, enclose, scale)
    certificate = _check(_world_barrier(world), world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qI, world.qG)
    assert certificate.around == ("qG" if enclose == "goal" else "qI")


@FAST
@given(st.integers(0, 10**6), st.sampled_from(RADIUS_KINDS), st.integers(8, 40), st.integers(0, 30))
def test_unbroken_wall_is_certified(seed, radius_kind, n_wall, n_clutter):
    world = wall_world(seed, radius_kind, n_wall, None, n_clutter)
    _check(_world_barrier(world), world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qI, world.qG)


@FAST
@given(st.integers(0, 10**6), st.sampled_from(RADIUS_KINDS), st.integers(8, 40), st.floats(0.01, 0.2), st.integers(0, 30))
def test_wall_with_gap_has_no_barrier(seed, radius_kind, n_wall, gap, n_clutter):
    world = wall_world(seed, radius_kind, n_wall, gap, n_clutter)
    assert _world_barrier(world) is None, world.describe()


@FAST
@given(st.integers(0, 10**6), st.sampled_from(RADIUS_KINDS), st.integers(0, 120), st.sampled_from([1.0, 1e-4, 1e5, 1e-150, 1e150]))
def test_straight_line_world_has_no_barrier(seed, radius_kind, n_obstacles, scale):
    world = straight_line_world(seed, radius_kind, n_obstacles, scale)
    assert _world_barrier(world) is None, world.describe()


def _world_of_kind(seed, radius_kind, n_clutter, kind):
    """A world of tests/worlds.py by name: "wall" (closed), "straight line", or "ring around goal/start"."""
    if kind == "wall":
        return wall_world(seed, radius_kind, 8 + seed % 30, None, n_clutter)
    if kind == "straight line":
        return straight_line_world(seed, radius_kind, n_clutter)
    return ring_world(seed, radius_kind, n_clutter, kind.split()[-1])


@settings(deadline=None, max_examples=30)
@given(st.integers(0, 10**6), st.sampled_from(RADIUS_KINDS), st.integers(0, 200), st.sampled_from(["ring around goal", "ring around start", "wall", "straight line"]))
def test_the_lean_and_the_vectorised_paths_agree(seed, radius_kind, n_clutter, kind):
    # Small worlds take plain-Python paths, large ones numpy and a grid; force each both ways.
    world = _world_of_kind(seed, radius_kind, n_clutter, kind)
    obstacles = parse_circular_obstacles(world.obstacles)
    answers = []
    for all_pairs, vector in ((10**9, 10**9), (0, 0), (10**9, -1), (1, 10**9)):
        graph = ContactGraph.__new__(ContactGraph)
        graph.ALL_PAIRS_LIMIT, graph.VECTOR_QUERY_LIMIT = all_pairs, vector
        graph.__init__(World(world.robot_radius, world.xmax, world.ymax, obstacles))
        certificate = graph.barrier(world.qI, world.qG)
        if world.solvable:
            assert certificate is None, world.describe()
        else:
            _check(certificate, world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qI, world.qG)
        answers.append((sorted(map(tuple, graph.touching.tolist())), sorted(graph.wall_contacts), certificate))
    assert all(answer == answers[0] for answer in answers[1:])


@settings(deadline=None, max_examples=12)
@given(st.integers(0, 10**6), st.integers(65, 220), st.sampled_from([0.0, 0.01, 0.05]))
def test_touching_pairs_and_wall_contacts_are_exact(seed, n, r):
    # Against a brute-force Fraction test over all pairs (the grid path for n > 64),
    # with tangent pairs planted: some centres exactly r_i + r_j + 2r apart.
    rng = np.random.default_rng(seed)
    X, Y = 10.0, 8.0
    obstacles = []
    for k in range(n):
        if k and rng.random() < 0.3:
            x, y, ro = obstacles[int(rng.integers(len(obstacles)))]
            radius = float(rng.choice([0.25, 0.5, 0.125]))
            step = ro + radius + 2 * r  # along an axis: the sum is exact for these radii
            obstacles.append((x + step, y, radius) if rng.random() < 0.5 else (x, y - step, radius))
        else:
            obstacles.append((float(rng.uniform(-1, X + 1)), float(rng.uniform(-1, Y + 1)), float(rng.uniform(0.05, 0.6))))
    graph = ContactGraph(World(r, X, Y, obstacles))
    kept = set(graph.obstacle_index.tolist())
    expected = {(i, j) for i in kept for j in kept if i < j and touch(obstacles[i], obstacles[j], r)}
    assert set(map(tuple, graph.touching.tolist())) == expected
    from barrier_checker import reaches

    walls = {(i, w) for i in kept for w in ("left", "right", "bottom", "top") if reaches(obstacles[i], w, r, X, Y)}
    assert set(graph.wall_contacts) == walls
    # Dropped disks miss the box.
    for i in set(range(n)) - kept:
        x, y, ro = obstacles[i]
        gx = max(r - x, x - (X - r), 0.0)
        gy = max(r - y, y - (Y - r), 0.0)
        assert math.hypot(gx, gy) > ro + r


@settings(deadline=None, max_examples=40)
@given(st.integers(0, 10**6), st.integers(2, 64), st.sampled_from([0.0, 0.01, 0.05]), st.booleans())
def test_few_disks_touch_and_reach_walls_exactly(seed, n, r, scalar):
    # The plain-float path (at most SCALAR_LIMIT obstacles) against brute-force Fractions,
    # with planted ties: tangent pairs and disks exactly touching a wall in C-space, and
    # ones a float step short of it.
    rng = np.random.default_rng(seed)
    X, Y = 10.0, 8.0
    obstacles = []
    for k in range(n):
        radius = float(rng.choice([0.25, 0.5, 0.125]))
        roll = rng.random()
        if k and roll < 0.3:
            x, y, ro = obstacles[int(rng.integers(len(obstacles)))]
            step = ro + radius + 2 * r  # along an axis: the sum is exact for these radii
            away = rng.random() < 0.5  # one float step too far: just not touching
            if rng.random() < 0.5:
                obstacles.append((nextafter(x + step, math.inf) if away else x + step, y, radius))
            else:
                obstacles.append((x, nextafter(y - step, -math.inf) if away else y - step, radius))
        elif roll < 0.5:
            wall = int(rng.integers(4))
            along = float(rng.uniform(0, Y if wall < 2 else X))
            gap = radius + 2 * r
            position = (gap, X - gap, gap, Y - gap)[wall]
            if rng.random() < 0.5:  # one float step inside: just not reaching
                position = nextafter(position, X / 2 if wall < 2 else Y / 2)
            obstacles.append((position, along, radius) if wall < 2 else (along, position, radius))
        else:
            obstacles.append((float(rng.uniform(-1, X + 1)), float(rng.uniform(-1, Y + 1)), float(rng.uniform(0.05, 0.6))))
    graph = ContactGraph.__new__(ContactGraph)
    if not scalar:
        graph.SCALAR_LIMIT = -1  # the numpy path, for comparison
    graph.__init__(World(r, X, Y, obstacles))
    kept = set(graph.obstacle_index.tolist())
    expected = {(i, j) for i in kept for j in kept if i < j and touch(obstacles[i], obstacles[j], r)}
    assert set(map(tuple, graph.touching.tolist())) == expected
    assert graph.touching.tolist() == sorted(graph.touching.tolist())
    from barrier_checker import reaches

    walls = {(i, w) for i in kept for w in ("left", "right", "bottom", "top") if reaches(obstacles[i], w, r, X, Y)}
    assert set(graph.wall_contacts) == walls
    for i in set(range(n)) - kept:
        x, y, ro = obstacles[i]
        assert math.hypot(max(r - x, x - (X - r), 0.0), max(r - y, y - (Y - r), 0.0)) > ro + r


@settings(deadline=None, max_examples=30)
@given(st.integers(0, 10**6), st.sampled_from(RADIUS_KINDS), st.integers(0, 60), st.sampled_from(["ring around goal", "ring around start", "wall", "straight line"]))
def test_the_plain_float_and_numpy_constructions_agree(seed, radius_kind, n_clutter, kind):
    world = _world_of_kind(seed, radius_kind, n_clutter, kind)
    obstacles = parse_circular_obstacles(world.obstacles)
    answers = []
    for scalar_limit in (10**9, -1):
        graph = ContactGraph.__new__(ContactGraph)
        graph.SCALAR_LIMIT = scalar_limit
        graph.__init__(World(world.robot_radius, world.xmax, world.ymax, obstacles))
        certificate = graph.barrier(world.qI, world.qG)
        answers.append((graph.obstacle_index.tolist(), graph.touching.tolist(), graph.wall_contacts, certificate))
    assert answers[0] == answers[1]


def test_one_graph_answers_many_queries():
    world = ring_world(3, "normal", 20, "goal")
    graph = ContactGraph(World(world.robot_radius, world.xmax, world.ymax, world.obstacles))
    _check(graph.barrier(world.qI, world.qG), world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qI, world.qG)
    reverse = _check(graph.barrier(world.qG, world.qI), world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qG, world.qI)
    assert reverse.around == "qI"
    assert graph.barrier(world.qG, world.qG) is None
    assert graph.barrier(world.qI, world.qI) is None


# ------------------------------------------------------------------ the side of a segment
def _exact_side(a, b, p):
    ax, ay, bx, by, px, py = (Fraction(v) for v in (*a, *b, *p))
    cross = (ax - px) * (by - py) - (ay - py) * (bx - px)
    return (cross > 0) - (cross < 0)


coordinates = st.floats(-10.0, 10.0, allow_nan=False)


@settings(deadline=None, max_examples=300)
@given(coordinates, coordinates, coordinates, coordinates, st.floats(0.05, 0.95), st.integers(-4, 4), st.sampled_from([0, 600, -600]))
def test_swept_angle_of_a_point_a_few_ulps_off_the_segment(ax, ay, bx, by, t, ulps, exponent):
    # p on the segment up to rounding, nudged by a few ulps: the swept angle is about +-pi
    # and its sign is the exact side of p. Scaling everything by 2^exponent (exact) changes
    # nothing, though products would overflow or underflow.
    px, py = ax + t * (bx - ax), ay + t * (by - ay)
    for _ in range(abs(ulps)):
        py = nextafter(py, math.copysign(math.inf, ulps))
    scaled = [math.ldexp(v, exponent) for v in (ax, ay, bx, by, px, py)]
    if any(math.ldexp(s, -exponent) != v for s, v in zip(scaled, (ax, ay, bx, by, px, py))):
        return  # an underflow: the scaled points are not the same configuration
    side = _exact_side(scaled[:2], scaled[2:4], scaled[4:])
    on_segment_line = side == 0
    angle = geometry.swept_angle(*scaled)
    vector = geometry.swept_angles(*(np.array([v]) for v in scaled[:4]), *scaled[4:])
    assert vector[0] == angle
    if on_segment_line or math.hypot(bx - ax, by - ay) < 1e-3:
        return
    assert abs(angle) > 3.0, (angle, side)
    assert (angle > 0) == (side > 0), (angle, side)
    assert angle == geometry.swept_angle(ax, ay, bx, by, px, py)


def test_swept_angle_far_from_the_segment():
    assert geometry.swept_angle(1.0, 0.0, 0.0, 1.0, 0.0, 0.0) == pytest.approx(math.pi / 2)
    assert geometry.swept_angle(0.0, 1.0, 1.0, 0.0, 0.0, 0.0) == pytest.approx(-math.pi / 2)
    assert geometry.swept_angle(1.0, 0.0, 2.0, 0.0, 0.0, 0.0) == 0.0  # on the line, outside
    assert geometry.swept_angle(1.0, 1.0, 1.0, 1.0, 0.0, 0.0) == 0.0  # a point
    # Products underflow: the side is decided in rationals ((a - p) x (b - p) > 0 here).
    assert geometry.swept_angle(1e-300, 0.0, -1e-300, 1e-310, 0.0, 1e-320) == pytest.approx(math.pi - 1e-10, abs=1e-12)
    assert geometry.swept_angle(1e-300, 0.0, -1e-300, -1e-310, 0.0, -1e-320) == pytest.approx(-math.pi + 1e-10, abs=1e-12)


# ----------------------------------------------------------------------- degenerate cases
def _corner_pocket_world():
    # One disk reaching the left and the bottom walls closes off the corner (r = 0).
    return 0.0, 10.0, 10.0, [(2.0, 2.0, 2.2)]


def test_lone_obstacle_closing_a_corner():
    r, X, Y, obstacles = _corner_pocket_world()
    qI, qG = (0.1, 0.1), (9.0, 9.0)
    certificate = _check(find_barrier(r, X, Y, obstacles, qI, qG), r, X, Y, obstacles, qI, qG)
    assert certificate.around == "qI"
    assert sorted(map(str, certificate.chain)) == ["0", "bottom", "left"]
    assert str(certificate) in ("obstacle 0 and the left and bottom walls form a closed barrier around qI", "obstacle 0 and the bottom and left walls form a closed barrier around qI")
    # Start on a wall and at the corner itself (both legal) inside the pocket.
    for q in ((0.0, 0.1), (0.1, 0.0), (0.0, 0.0)):
        _check(find_barrier(r, X, Y, obstacles, q, qG), r, X, Y, obstacles, q, qG)
    assert find_barrier(r, X, Y, obstacles, (0.0, 0.1), (0.1, 0.0)) is None  # same pocket


def test_one_huge_obstacle_leaves_four_corner_pockets():
    r, X, Y, obstacles = 0.5, 10.0, 10.0, [(5.0, 5.0, 4.6)]
    corners = [(0.5, 0.5), (9.5, 0.5), (9.5, 9.5), (0.5, 9.5)]
    for a in corners:
        for b in corners:
            certificate = find_barrier(r, X, Y, obstacles, a, b)
            if a == b:
                assert certificate is None
            else:
                _check(certificate, r, X, Y, obstacles, a, b)
    assert find_barrier(r, X, Y, obstacles, (0.5, 0.5), (0.6, 0.5)) is None


def test_huge_obstacle_centred_beyond_the_far_wall():
    # Centred beyond the right wall, it reaches the left one: the top-left and bottom-left
    # pockets are apart. Its piece to the left far line crosses the box inside the disk.
    r, X, Y, obstacles = 0.0, 10.0, 10.0, [(15.0, 5.0, 15.2)]
    qI, qG = (0.1, 9.9), (0.1, 0.1)
    _check(find_barrier(r, X, Y, obstacles, qI, qG), r, X, Y, obstacles, qI, qG)


def test_centre_beyond_a_wall_does_not_fake_a_barrier():
    # Centred above the top wall, reaching the left and right wall LINES only above the box:
    # the top corners stay connected to the rest. The piece from the centre to the left far
    # line stays above the box; a piece to the wall's nearest point inside the box would
    # cross free space.
    r, X, Y, obstacles = 0.0, 10.0, 10.0, [(5.0, 15.0, 7.0)]
    assert find_barrier(r, X, Y, obstacles, (0.5, 9.5), (5.0, 1.0)) is None
    assert find_barrier(r, X, Y, obstacles, (0.5, 9.5), (9.5, 9.5)) is None
    # The same with the disks centred beyond the top-left corner.
    obstacles = [(-3.0, 13.0, 4.5), (13.0, 13.0, 4.5)]
    assert find_barrier(r, X, Y, obstacles, (0.5, 9.5), (9.5, 9.5)) is None


def test_obstacles_wholly_outside_the_box_are_ignored():
    r, X, Y = 0.25, 10.0, 10.0
    ring = ring_world(5, "normal", 0, "goal")
    assert find_barrier(r, X, Y, [(-50.0, 5.0, 1.0), (5.0, 60.0, 3.0), (-1.0, -1.0, 1.0)], (1.0, 1.0), (9.0, 9.0)) is None
    # Far-away disks around a real barrier change nothing.
    outside = [(-1e6, -1e6, 1.0), (ring.xmax + 1e3, 0.5, 2.0)]
    obstacles = outside + ring.obstacles
    certificate = _check(find_barrier(ring.robot_radius, ring.xmax, ring.ymax, obstacles, ring.qI, ring.qG), ring.robot_radius, ring.xmax, ring.ymax, obstacles, ring.qI, ring.qG)
    assert 0 not in certificate.chain and 1 not in certificate.chain


def test_coincident_obstacles():
    world = ring_world(11, "tiny", 5, "goal")
    doubled = [o for o in world.obstacles for _ in range(2)]
    certificate = _check(find_barrier(world.robot_radius, world.xmax, world.ymax, doubled, world.qI, world.qG), world.robot_radius, world.xmax, world.ymax, doubled, world.qI, world.qG)
    indices = [item for item in certificate.chain if type(item) is int]
    assert len(set(indices)) == len(indices)
    # A lone disk and its copy close nothing.
    assert find_barrier(0.0, 10.0, 10.0, [(5.0, 5.0, 1.0)] * 3, (1.0, 1.0), (9.0, 9.0)) is None


def test_no_obstacles_and_the_same_point():
    assert find_barrier(0.5, 6.0, 5.0, [], (1.0, 1.0), (5.0, 3.0)) is None
    assert find_barrier(0.0, 6.0, 5.0, [], (0.0, 0.0), (6.0, 5.0)) is None
    world = ring_world(2, "normal", 0, "goal")
    assert find_barrier(world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qG, world.qG) is None
    assert find_barrier(world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qG + (1.0,), world.qG + (2.0,)) is None


def test_course_world_has_no_barrier():
    obstacles = [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)]
    assert find_barrier(0.5, 6, 5, obstacles, (1, 1), (5, 3)) is None
    assert find_barrier(0.5, 6, 5, [CircularObstacle(*o) for o in obstacles], (1, 1, 0.0), (5, 3, 1.0)) is None


# ---------------------------------------------------------------------------- tangency
def _tangent_curtain(r, shift_top=0.0, shift_bottom=0.0, bottom_radius=None):
    """A vertical curtain at x = 5 in a 10 x 10 box: three disks, each tangent to the next,
    the lowest tangent to the bottom wall and the highest to the top wall (exactly, for
    r = 0.5 and r = 0): qI on the left, qG on the right are apart."""
    if r == 0.5:
        ro, ys = 1.0, [2.0, 5.0, 8.0]  # 2 - 1 = 2r, 3 apart = 1 + 1 + 2r, 8 + 1 = 10 - 2r
    else:
        ro, ys = 1.25, [1.25, 3.75, 6.25, 8.75]  # 1.25 - 1.25 = 0, 2.5 apart, 8.75 + 1.25 = 10
    ys[-1] = ys[-1] + shift_top
    ys[0] = ys[0] + shift_bottom
    radii = [ro] * len(ys)
    if bottom_radius is not None:
        radii[0] = bottom_radius
    return [(5.0, y, radius) for y, radius in zip(ys, radii)]


@pytest.mark.parametrize("r", [0.5, 0.0])
def test_exact_tangency_blocks(r):
    obstacles = _tangent_curtain(r)
    qI, qG = (2.0, 5.0), (8.0, 5.0)
    certificate = _check(find_barrier(r, 10.0, 10.0, obstacles, qI, qG), r, 10.0, 10.0, obstacles, qI, qG)
    assert set(certificate.chain) >= set(range(len(obstacles)))


@pytest.mark.parametrize("r", [0.5, 0.0])
def test_one_ulp_between_two_disks_lets_through(r):
    top = _tangent_curtain(r)[-1][1]
    obstacles = _tangent_curtain(r, shift_top=nextafter(top, 20.0) - top)
    # Still reaching the top wall, now an ulp from its neighbour: there is a gap.
    assert obstacles[-1][1] + obstacles[-1][2] >= 10.0 - 2 * r
    assert not touch(obstacles[-1], obstacles[-2], r)
    assert find_barrier(r, 10.0, 10.0, obstacles, (2.0, 5.0), (8.0, 5.0)) is None


def test_one_ulp_from_the_wall_lets_through():
    # The lowest disk moved up by an ulp: it overlaps its neighbour more but no longer
    # touches the bottom wall (y - r_o = 2r + ulp).
    obstacles = _tangent_curtain(0.5, shift_bottom=nextafter(2.0, 3.0) - 2.0)
    assert Fraction(obstacles[0][1]) - Fraction(obstacles[0][2]) > 1
    assert find_barrier(0.5, 10.0, 10.0, obstacles, (2.0, 5.0), (8.0, 5.0)) is None
    # And a radius an ulp short.
    obstacles = _tangent_curtain(0.5, bottom_radius=nextafter(1.0, 0.0))
    assert find_barrier(0.5, 10.0, 10.0, obstacles, (2.0, 5.0), (8.0, 5.0)) is None


def test_tangency_decided_in_rationals_not_floats():
    # Radii 0.1 and 0.2 (r = 0): their exact sum 0.30000000000000001665... lies strictly
    # between the floats 0.3 and d = nextafter(0.3, 1), while the float sum 0.1 + 0.2 is d.
    # Centres 0.3 apart touch; centres d apart do not, though a float test says they do.
    d = nextafter(0.3, 1.0)
    assert Fraction(0.3) < Fraction(0.1) + Fraction(0.2) < Fraction(d) == Fraction(0.1 + 0.2)
    qI, qG = (0.5, 0.4), (0.5, 1.9)
    for gap, blocks in ((0.3, True), (d, False)):
        # A chain across the box at height 1, from the left wall to the right one.
        obstacles = [(0.0, 1.0, 0.1), (gap, 1.0, 0.2), (gap + 0.5, 1.0, 0.5), (gap + 1.2, 1.0, 0.5)]
        X = obstacles[-1][0]  # the last centre on the right wall
        assert touch(obstacles[0], obstacles[1], 0.0) == blocks
        certificate = find_barrier(0.0, X, 2.0, obstacles, qI, qG)
        if blocks:
            _check(certificate, 0.0, X, 2.0, obstacles, qI, qG)
        else:
            assert certificate is None


def test_start_near_the_contact_of_two_tangent_disks():
    # A free start a hair above the contact point of two tangent disks (r = 0): the
    # segment between the centres passes just below it.
    obstacles = [(0.0, 5.0, 1.0), (2.0, 5.0, 1.0), (4.0, 5.0, 1.0), (6.0, 5.0, 1.0), (8.0, 5.0, 1.0), (10.0, 5.0, 1.0)]
    for h in (1e-7, 1e-3):
        qI, qG = (1.0, 5.0 + h), (1.0, 5.0 - h)
        assert path_violations([qI], 0.0, 10.0, 10.0, obstacles) == []
        _check(find_barrier(0.0, 10.0, 10.0, obstacles, qI, qG), 0.0, 10.0, 10.0, obstacles, qI, qG)
        assert find_barrier(0.0, 10.0, 10.0, obstacles, qI, (5.0, 9.0)) is None


# ------------------------------------------------------------------------------ bad input
def _message(call):
    try:
        call()
    except (TypeError, ValueError) as error:
        return type(error), str(error)
    raise AssertionError("no error raised")


@pytest.mark.parametrize(
    "q",
    [(1.0,), (1.0, 1.0, 0.0, 9.0), "ab", None, 5.0, (math.nan, 1.0), (1.0, math.inf), ("1", 1.0), (0.4, 1.0), (1.0, 4.6), (3.0, 1.5), (2.5, 4.0)],
)
@pytest.mark.parametrize("which", ["qI", "qG"])
def test_bad_start_or_goal_as_the_planner_says(q, which):
    obstacles = [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)]
    good = (5.0, 3.0)
    args = (q, good) if which == "qI" else (good, q)
    planner = CircularMobileRobotPathPlanning(0.5, 6.0, 5.0, obstacles, max_iterations=10)
    expected = _message(lambda: planner.plan(*args))
    assert _message(lambda: find_barrier(0.5, 6.0, 5.0, obstacles, *args)) == expected
    assert which in expected[1]


def test_collision_names_the_obstacle():
    obstacles = [(100.0, 100.0, 1.0), (-50.0, 2.0, 3.0), (3.0, 3.0, 1.0)]
    with pytest.raises(ValueError, match=r"qG = \(3\.5, 3\.5\) is in collision with obstacle 2 \(x=3, y=3, r=1\)"):
        find_barrier(0.5, 6.0, 5.0, obstacles, (1.0, 1.0), (3.5, 3.5))
    with pytest.raises(ValueError, match=r"qI .* collision with obstacle 0"):
        find_barrier(0.0, 10.0, 10.0, [(5.0, 5.0, 4.0)], (5.0, 1.0), (1.0, 1.0))  # exactly on the circle


@pytest.mark.parametrize(
    "args, error, pattern",
    [
        ((-0.1, 6.0, 5.0, []), ValueError, r"robot_radius must be >= 0"),
        ((0.5, 1.0, 5.0, []), ValueError, r"Xmax = 1 must be larger than the robot's diameter"),
        ((0.5, 6.0, math.nan, []), ValueError, r"Ymax must be finite"),
        (("0.5", 6.0, 5.0, []), TypeError, r"robot_radius must be a real number"),
        ((0.5, 6.0, 5.0, [(1.0, 2.0)]), TypeError, r"obstacle 0 must have 3 numbers"),
        ((0.5, 6.0, 5.0, [(1.0, 2.0, 0.0)]), ValueError, r"obstacle 0: radius must be positive"),
        ((0.5, 6.0, 5.0, None), TypeError, r"circular_obstacles must be a list"),
    ],
)
def test_bad_world(args, error, pattern):
    with pytest.raises(error, match=pattern):
        find_barrier(*args, (1.0, 1.0), (5.0, 3.0))


# ---------------------------------------------------------------------------- wording
@pytest.mark.parametrize(
    "chain, around, text",
    [
        ([3, 7, 12, "left"], "qG", "obstacles 3, 7, 12 and the left wall form a closed barrier around qG"),
        ([3, 7, 12], "qI", "obstacles 3, 7 and 12 form a closed barrier around qI"),
        ([4, "left", "bottom"], "qI", "obstacle 4 and the left and bottom walls form a closed barrier around qI"),
        ([1, 2, "top", "left", "bottom"], "qG", "obstacles 1, 2 and the top, left and bottom walls form a closed barrier around qG"),
        ([5, 6, "left", "bottom", "right", "top", "left"], "qG", "obstacles 5, 6 and the left, bottom, right and top walls form a closed barrier around qG"),
        ([0, 9, "right"], "qI", "obstacles 0, 9 and the right wall form a closed barrier around qI"),
    ],
)
def test_wording(chain, around, text):
    certificate = BarrierCertificate(chain, around, (0, 1) if around == "qG" else (1, 0), (-1.0, -1.0, 2.0, 2.0), [])
    assert str(certificate) == text


def test_wording_of_found_barriers():
    world = ring_world(7, "normal", 0, "goal")
    text = str(_world_barrier(world))
    assert re.fullmatch(r"obstacles (\d+, )+\d+ and \d+ form a closed barrier around qG", text), text
    world = wall_world(7, "normal", 12, None)
    text = str(_world_barrier(world))
    assert re.fullmatch(r"obstacles (\d+, )+\d+ and the (bottom|top), (left|right) and (bottom|top) walls form a closed barrier around q[IG]", text), text


def test_certificate_is_frozen_and_plain():
    world = ring_world(1, "zero", 0, "start")
    certificate = _world_barrier(world)
    with pytest.raises(AttributeError):
        certificate.around = "qG"
    assert type(certificate.chain) is list and all(type(i) is int or i in barrier.WALLS for i in certificate.chain)
    assert all(type(v) is float for vertex in certificate.polygon for v in vertex)
    assert certificate.polygon == barrier.chain_polygon(certificate.chain, parse_circular_obstacles(world.obstacles), certificate.far_box)


def test_midterm_reexports():
    assert midterm.find_barrier is find_barrier and midterm.BarrierCertificate is BarrierCertificate
    assert {"find_barrier", "BarrierCertificate"} <= set(midterm.__all__)
