"""Motion plans (issue 5): rotations and translations from a centre path, tau(s), pictures.

Every motion plan is checked with the tests' own simulation (complex numbers: the
heading is a unit complex number that rotations multiply and translations follow), not
with motion_plan.apply_motions; the example worlds with exact_checker.py.
"""

from __future__ import annotations

import cmath
import glob
import itertools
import json
import math
import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from barrier_checker import certificate_problems
from exact_checker import is_valid_path, path_violations
from diskplan.testing import random_layouts

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = os.path.join(ROOT, "examples")
#: positions agree to this (the worlds here are about 10 across; rounding is ~1e-14)
POS_TOL = 1e-11
ANG_TOL = 1e-12


# ------------------------------------------------------------ the tests' own tools
def simulate(q0, motions):
    """Independent simulation: the configuration after every motion, as (x, y, theta)."""
    z = complex(q0[0], q0[1])
    h = cmath.exp(1j * (q0[2] if len(q0) > 2 else 0.0))
    trace = []
    for kind, amount in motions:
        if kind == "R":
            h *= cmath.exp(1j * amount)
            h /= abs(h)
        elif kind == "T":
            z += amount * h
        else:
            raise AssertionError(f"unknown motion {kind!r}")
        trace.append((z.real, z.imag, cmath.phase(h)))
    return trace


def angle_gap(a, b):
    """|a - b| modulo 2 pi, in [0, pi]."""
    d = (a - b) % (2 * math.pi)
    return min(d, 2 * math.pi - d)


def wrap(a):
    """a into [-pi, pi] by the tests' own arithmetic."""
    return math.atan2(math.sin(a), math.cos(a))


def heading(q):
    return q[2] if len(q) > 2 else 0.0


def distinct_vertices(p):
    out = [tuple(p[0])]
    for point in p[1:]:
        if tuple(point) != out[-1]:
            out.append(tuple(point))
    return out


def check_plan(qI, qG, p, motions, *, reverse_allowed=False):
    """Everything the issue promises about a motion plan, checked independently."""
    vertices = distinct_vertices(p)
    trace = simulate(qI, motions)
    # alternation: no two rotations in a row, and no two translations one way (segments on
    # one heading are driven as one translation; only a reversal may follow a translation)
    translations = [i for i, (kind, _) in enumerate(motions) if kind == "T"]
    for a, b in zip(motions, motions[1:]):
        assert not (a[0] == "R" and b[0] == "R"), f"two rotations in a row: {motions}"
        assert not (a[0] == "T" and b[0] == "T" and (a[1] > 0) == (b[1] > 0)), f"two translations in a row, one way: {motions}"
    for kind, amount in motions:
        assert isinstance(amount, float)
        if kind == "R":
            assert -math.pi <= amount <= math.pi and amount != 0.0
        else:
            assert amount != 0.0
            assert reverse_allowed or amount > 0.0
    # every translation drives a run of segments on one heading (usually one segment): it
    # ends on the run's last vertex, with the run's length, and the run does not turn
    k = 0
    for i in translations:
        x, y, _ = trace[i]
        ends = [j for j in range(k + 1, len(vertices)) if math.hypot(x - vertices[j][0], y - vertices[j][1]) <= POS_TOL]
        assert ends, f"translation {i} ends at {(x, y)}, on no vertex after {vertices[k]}"
        j = ends[0]
        run = list(zip(vertices[k:j], vertices[k + 1 : j + 1]))
        assert abs(abs(motions[i][1]) - sum(math.hypot(bx - ax, by - ay) for (ax, ay), (bx, by) in run)) <= POS_TOL
        for ((ax, ay), (bx, by)), ((cx, cy), (dx, dy)) in zip(run, run[1:]):
            assert angle_gap(math.atan2(by - ay, bx - ax), math.atan2(dy - cy, dx - cx)) <= 1e-12, f"translation {i} turns at {(bx, by)}"
        k = j
    assert k == len(vertices) - 1, f"the translations end at vertex {k} of {len(vertices) - 1}"
    # the end is qG, heading included
    end = trace[-1] if trace else (qI[0], qI[1], heading(qI))
    assert math.hypot(end[0] - qG[0], end[1] - qG[1]) <= POS_TOL
    assert angle_gap(end[2], heading(qG)) <= ANG_TOL, (end, qG)
    # each rotation is the shortest turn to the heading the next move needs
    for i, (kind, amount) in enumerate(motions):
        if kind == "R":
            before = trace[i - 1][2] if i else heading(qI)
            after = trace[i][2]
            assert abs(abs(amount) - angle_gap(after, before)) <= ANG_TOL
    return trace


def rotation_total(motions):
    return sum(abs(a) for kind, a in motions if kind == "R")


def random_polyline(rng, n_points, scale=10.0, duplicates=False):
    pts = [tuple(map(float, rng.uniform(0, scale, 2))) for _ in range(n_points)]
    if duplicates and n_points > 1:
        k = int(rng.integers(0, n_points))
        pts.insert(k, pts[k])
    return pts


# --------------------------------------------------------------- the interface
def test_midterm_reexports_the_motion_functions():
    import midterm
    from diskplan.motion import motion_plan

    for name in ("motions_from_path", "apply_motions", "motion_parameterisation", "format_motions"):
        assert getattr(midterm, name) is getattr(motion_plan, name)
        assert name in midterm.__all__


def test_course_example_style_plan_and_format():
    from diskplan.motion.motion_plan import apply_motions, format_motions, motions_from_path

    qI, qG = (0.0, 0.0), (1.0, 1.0, math.pi / 2)
    motions = motions_from_path(qI, qG, [(0.0, 0.0), (1.0, 1.0)])
    assert [k for k, _ in motions] == ["R", "T", "R"]
    assert motions[0][1] == pytest.approx(math.pi / 4, abs=1e-15)
    assert motions[1][1] == pytest.approx(math.sqrt(2), abs=1e-15)
    assert motions[2][1] == pytest.approx(math.pi / 4, abs=1e-15)
    assert format_motions(motions) == "R(+0.785) T(1.414) R(+0.785)"
    assert format_motions([("T", -2.0), ("R", -1e-14)]) == "T(-2.000) R(-1.0e-14)"
    assert format_motions([]) == "(no motion)"
    x, y, theta = apply_motions(qI, motions)
    assert (x, y) == pytest.approx((1.0, 1.0), abs=1e-15) and theta == pytest.approx(math.pi / 2, abs=1e-15)


# ----------------------------------------------------- random polylines (hypothesis)
@settings(max_examples=300, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    n_points=st.integers(1, 9),
    theta_i=st.one_of(st.none(), st.floats(-10, 10)),
    theta_g=st.one_of(st.none(), st.floats(-10, 10)),
    duplicates=st.booleans(),
)
def test_plan_reaches_every_vertex_and_the_goal(seed, n_points, theta_i, theta_g, duplicates):
    from diskplan.motion.motion_plan import apply_motions, motions_from_path

    rng = np.random.default_rng(seed)
    p = random_polyline(rng, n_points, duplicates=duplicates)
    qI = p[0] if theta_i is None else (*p[0], theta_i)
    qG = p[-1] if theta_g is None else (*p[-1], theta_g)
    forward = motions_from_path(qI, qG, p)
    check_plan(qI, qG, p, forward)
    # apply_motions agrees with the independent simulation and ends at qG
    x, y, theta = apply_motions(qI, forward)
    assert math.hypot(x - qG[0], y - qG[1]) <= POS_TOL
    assert -math.pi < theta <= math.pi and angle_gap(theta, heading(qG)) <= ANG_TOL
    # backwards driving allowed: still exact, never more turning, optimal
    backward = motions_from_path(qI, qG, p, allow_reverse=True)
    check_plan(qI, qG, p, backward, reverse_allowed=True)
    assert rotation_total(backward) <= rotation_total(forward) + 1e-12
    vertices = distinct_vertices(p)
    directions = [math.atan2(b[1] - a[1], b[0] - a[0]) for a, b in zip(vertices, vertices[1:])]
    best = min(
        sum(abs(wrap(h1 - h0)) for h0, h1 in zip([heading(qI)] + headings, headings + [heading(qG)]))
        for flips in itertools.product((0.0, math.pi), repeat=len(directions))
        for headings in [[d + f for d, f in zip(directions, flips)]]
    )
    assert rotation_total(backward) <= best + 1e-9


def test_reverse_drives_backwards_instead_of_turning_around():
    from diskplan.motion.motion_plan import motions_from_path

    qI, qG, p = (5.0, 5.0, 0.0), (2.0, 5.0, 0.0), [(5.0, 5.0), (2.0, 5.0)]
    forward = motions_from_path(qI, qG, p)
    assert [k for k, _ in forward] == ["R", "T", "R"] and rotation_total(forward) == pytest.approx(2 * math.pi)
    assert motions_from_path(qI, qG, p, allow_reverse=True) == [("T", -3.0)]
    # no saving: forwards it stays
    assert motions_from_path((0.0, 0.0, 0.0), (3.0, 0.0, 0.0), [(0.0, 0.0), (3.0, 0.0)], allow_reverse=True) == [("T", 3.0)]


def test_two_and_three_entry_configurations():
    from diskplan.motion.motion_plan import apply_motions, motions_from_path

    p = [(1.0, 1.0), (1.0, 3.0), (4.0, 3.0)]
    m2 = motions_from_path((1.0, 1.0), (4.0, 3.0), p)
    # heading 0 at both ends: turn left to face up, right to face along +x, then nothing
    assert [k for k, _ in m2] == ["R", "T", "R", "T"]
    assert m2[0][1] == pytest.approx(math.pi / 2) and m2[2][1] == pytest.approx(-math.pi / 2)
    m3 = motions_from_path((1.0, 1.0, math.pi / 2), (4.0, 3.0, math.pi), p)
    assert [k for k, _ in m3] == ["T", "R", "T", "R"]
    assert m3[-1][1] == pytest.approx(math.pi)
    check_plan((1.0, 1.0, math.pi / 2), (4.0, 3.0, math.pi), p, m3)
    assert apply_motions((1.0, 1.0), []) == (1.0, 1.0, 0.0)
    # headings are normalised to (-pi, pi]
    assert apply_motions((0, 0, 3 * math.pi), [])[2] == pytest.approx(math.pi)
    assert apply_motions((0, 0, -math.pi), [])[2] == math.pi
    assert apply_motions((0, 0, 0.0), [("R", math.pi), ("R", math.pi)])[2] == 0.0


@pytest.mark.parametrize(
    "theta_i, theta_g, expected",
    [(0.3, 2.0, 1.7), (3.0, -3.0, 2 * math.pi - 6.0), (-3.0, 3.0, 6.0 - 2 * math.pi), (0.0, math.pi, math.pi)],
)
def test_one_point_path_is_a_single_rotation(theta_i, theta_g, expected):
    from diskplan.motion.motion_plan import apply_motions, motions_from_path

    motions = motions_from_path((2.0, 2.0, theta_i), (2.0, 2.0, theta_g), [(2.0, 2.0)])
    assert len(motions) == 1 and motions[0][0] == "R"
    assert motions[0][1] == pytest.approx(expected, abs=1e-12)
    assert angle_gap(apply_motions((2.0, 2.0, theta_i), motions)[2], theta_g) <= ANG_TOL
    assert motions_from_path((2.0, 2.0, 1.0), (2.0, 2.0, 1.0 + 2 * math.pi), [(2.0, 2.0)]) == []


# ---------------------------------------------------------- planner paths
@pytest.mark.parametrize("trial, world", list(enumerate(random_layouts(8, seed=5, kinds=("uniform", "forest"), solvable=True))), ids=lambda v: str(v))
def test_plans_of_planner_paths_on_random_worlds(trial, world):
    from diskplan.motion.motion_plan import apply_motions, motions_from_path
    from diskplan.path_planning import CircularMobileRobotPathPlanning

    r, X, Y, obstacles = world.planner_arguments()
    qI, qG = world.qI, world.qG  # with headings
    planner = CircularMobileRobotPathPlanning(r, X, Y, obstacles, seed=trial, max_iterations=20_000, time_limit=5.0)
    _, p = planner.plan(qI, qG)
    assert p, planner.last_result.reason  # a path exists (the layout's known answer)
    assert is_valid_path(p, r, X, Y, obstacles, qI, qG), path_violations(p, r, X, Y, obstacles, qI, qG)
    for reverse in (False, True):
        motions = motions_from_path(qI, qG, p, allow_reverse=reverse)
        check_plan(qI, qG, p, motions, reverse_allowed=reverse)
        end = apply_motions(qI, motions)
        assert math.hypot(end[0] - qG[0], end[1] - qG[1]) <= POS_TOL and angle_gap(end[2], qG[2]) <= ANG_TOL


# ---------------------------------------------------------- parameterisation
@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n_points=st.integers(1, 7), radius=st.floats(0.05, 2.0))
def test_tau_starts_at_qI_ends_at_qG_and_is_continuous(seed, n_points, radius):
    from diskplan.motion.motion_plan import apply_motions, motion_parameterisation, motions_from_path

    rng = np.random.default_rng(seed)
    p = random_polyline(rng, n_points)
    qI = (*p[0], float(rng.uniform(-4, 4)))
    qG = (*p[-1], float(rng.uniform(-4, 4)))
    motions = motions_from_path(qI, qG, p)
    tau = motion_parameterisation(qI, motions, rotation_radius=radius)
    x0, y0, t0 = tau(0.0)
    assert (x0, y0) == (qI[0], qI[1]) and angle_gap(t0, qI[2]) <= ANG_TOL
    assert tau(1.0) == apply_motions(qI, motions)
    assert math.hypot(tau(1.0)[0] - qG[0], tau(1.0)[1] - qG[1]) <= POS_TOL and angle_gap(tau(1.0)[2], qG[2]) <= ANG_TOL
    # continuity: rim speed bounded by the total length (rotations weighted by radius)
    length = sum(abs(d) for k, d in motions if k == "T") + radius * rotation_total(motions)
    s = np.linspace(0.0, 1.0, 2001)
    q = tau(s)
    assert q.shape == (2001, 3)
    ds = s[1] - s[0]
    steps = np.hypot(np.diff(q[:, 0]), np.diff(q[:, 1]))
    turns = np.array([angle_gap(a, b) for a, b in zip(q[1:, 2], q[:-1, 2])])
    assert np.all(steps <= length * ds * (1 + 1e-9) + 1e-12)
    assert np.all(turns <= length * ds / radius * (1 + 1e-9) + 1e-12)
    assert np.all(q[:, 2] > -math.pi) and np.all(q[:, 2] <= math.pi)
    # the vectorised call is the scalar call, and the breakpoints are the simulated waypoints
    for k in (0, 333, 1000, 2000):
        assert tuple(q[k]) == pytest.approx(tau(float(s[k])), abs=1e-12)
    trace = simulate(qI, motions)
    for b, expected in zip(tau.breakpoints[1:], trace):
        got = tau(float(min(b, 1.0)))
        assert math.hypot(got[0] - expected[0], got[1] - expected[1]) <= POS_TOL and angle_gap(got[2], expected[2]) <= ANG_TOL


def test_tau_time_split_between_rotation_and_translation():
    from diskplan.motion.motion_plan import motion_parameterisation

    # R(pi/2) with radius 2 takes pi of length, T(pi) takes pi: the turn ends at s = 0.5
    tau = motion_parameterisation((0.0, 0.0, 0.0), [("R", math.pi / 2), ("T", math.pi)], rotation_radius=2.0)
    assert tau(0.25) == pytest.approx((0.0, 0.0, math.pi / 4))
    assert tau(0.5) == pytest.approx((0.0, 0.0, math.pi / 2))
    assert tau(0.75) == pytest.approx((0.0, math.pi / 2, math.pi / 2))
    still = motion_parameterisation((1.0, 2.0, 0.5), [])
    assert still(0.0) == still(0.7) == (1.0, 2.0, 0.5)


# ---------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    "args, kwargs, error, words",
    [
        (((0, 0), (1, 1), []), {}, ValueError, "no path"),
        (((0, 0), (1, 1), None), {}, ValueError, "no path"),
        (((0, 0), (1, 1), [(0.5, 0), (1, 1)]), {}, ValueError, "p must start at qI"),
        (((0, 0), (1, 1), [(0, 0), (1, 1.5)]), {}, ValueError, "p must end at qG"),
        (((0, 0, 0, 0), (1, 1), [(0, 0), (1, 1)]), {}, ValueError, "qI must have 2 entries"),
        (((0, 0), (1,), [(0, 0), (1, 1)]), {}, ValueError, "qG must have 2 entries"),
        (((0, "a"), (1, 1), [(0, 0), (1, 1)]), {}, TypeError, "qI[1]"),
        (((0, 0), (1, 1, math.nan), [(0, 0), (1, 1)]), {}, ValueError, "qG[2]"),
        (((0, 0), (1, 1), [(0, 0), (0.5, 0.5, 0.0), (1, 1)]), {}, ValueError, "p[1]"),
        (((0, 0), (1, 1), [(0, 0), (0.5, math.inf), (1, 1)]), {}, ValueError, "p[1][1]"),
        (((0, 0), (1, 1), "path"), {}, TypeError, "p must be"),
        ((5, (1, 1), [(0, 0), (1, 1)]), {}, TypeError, "qI"),
        (((0, 0), (1, 1), [(0, 0), (1, 1)]), {"allow_reverse": "yes"}, TypeError, "allow_reverse"),
    ],
)
def test_motions_from_path_rejects_bad_input(args, kwargs, error, words):
    from diskplan.motion.motion_plan import motions_from_path

    with pytest.raises(error) as caught:
        motions_from_path(*args, **kwargs)
    assert words in str(caught.value)


def test_apply_motions_and_tau_reject_bad_input():
    from diskplan.motion.motion_plan import apply_motions, motion_parameterisation

    with pytest.raises(ValueError, match="'R' \\(rotate\\) or 'T'"):
        apply_motions((0, 0), [("X", 1.0)])
    with pytest.raises(TypeError, match="motion 1"):
        apply_motions((0, 0), [("T", 1.0), ("R",)])
    with pytest.raises(ValueError, match="motion 0 \\(T\\) amount must be finite"):
        apply_motions((0, 0), [("T", math.nan)])
    with pytest.raises(TypeError, match="motions must be"):
        apply_motions((0, 0), 3)
    tau = motion_parameterisation((0, 0), [("T", 1.0)])
    for bad in (-0.1, 1.5):
        with pytest.raises(ValueError, match="s must lie in"):
            tau(bad)
    with pytest.raises(ValueError, match="s must be finite"):
        tau(math.nan)
    with pytest.raises(ValueError, match="s must lie in"):
        tau(np.array([0.0, 2.0]))
    with pytest.raises(TypeError):
        tau("0.5")
    with pytest.raises(ValueError, match="rotation_radius"):
        motion_parameterisation((0, 0), [], rotation_radius=0.0)


# ---------------------------------------------------------------- example worlds
REQUIRED_EXAMPLES = {"course_example", "forest", "narrow_gap", "bug_trap", "unsolvable", "barrier", "needle_gap"}


def _examples():
    return sorted(glob.glob(os.path.join(EXAMPLES, "*.json")))


def test_the_example_folder_has_the_five_worlds():
    names = {os.path.splitext(os.path.basename(f))[0] for f in _examples()}
    assert REQUIRED_EXAMPLES <= names


@pytest.mark.parametrize("path", _examples(), ids=lambda f: os.path.basename(f))
def test_example_world_loads_and_solvable_ones_are_solved(path):
    from diskplan.path_planning import CircularMobileRobotPathPlanning
    from diskplan.world.scenario import load_world

    world = load_world(path)
    with open(path, encoding="utf-8") as handle:
        raw = json.load(handle)
    assert isinstance(raw["solvable"], bool) and raw["name"] == os.path.splitext(os.path.basename(path))[0]
    r = world.robot_radius
    for q in (world.qI, world.qG):
        assert len(q) == 3
        assert r <= q[0] <= world.Xmax - r and r <= q[1] <= world.Ymax - r
        assert all(math.hypot(q[0] - x, q[1] - y) > r + ro for x, y, ro in world.obstacles)
    if world.solvable:
        planner = CircularMobileRobotPathPlanning(r, world.Xmax, world.Ymax, world.obstacles, seed=0)  # main.py's default seed
        _, p = planner.plan(world.qI, world.qG)
        assert p, planner.last_result
        assert is_valid_path(p, r, world.Xmax, world.Ymax, world.obstacles, world.qI, world.qG), path_violations(p, r, world.Xmax, world.Ymax, world.obstacles, world.qI, world.qG)
        shortest = CircularMobileRobotPathPlanning(r, world.Xmax, world.Ymax, world.obstacles, algorithm="shortest")
        _, q = shortest.plan(world.qI, world.qG)
        assert path_violations(q, r, world.Xmax, world.Ymax, world.obstacles, world.qI, world.qG) == []
        assert shortest.last_result.optimal_length <= shortest.last_result.path_length <= min(planner.last_result.path_length, 1.001 * shortest.last_result.optimal_length)
    else:
        for algorithm in ("rrt", "shortest"):
            planner = CircularMobileRobotPathPlanning(r, world.Xmax, world.Ymax, world.obstacles, seed=0, algorithm=algorithm)
            _, p = planner.plan(world.qI, world.qG)
            certificate = planner.last_result.certificate
            assert p == [] and planner.last_result.reason.startswith("no path exists: ")
            assert certificate_problems(certificate, r, world.Xmax, world.Ymax, world.obstacles, world.qI, world.qG) == []
    if world.name == "unsolvable":
        # certificate: a chain of pairwise-overlapping C-space disks from below the
        # lowest to above the highest centre position, with qI left and qG right of it
        disks = sorted(world.obstacles, key=lambda o: o[1])
        grown = [(x, y, ro + r) for x, y, ro in disks]
        assert grown[0][1] - grown[0][2] < r and grown[-1][1] + grown[-1][2] > world.Ymax - r
        for (x1, y1, g1), (x2, y2, g2) in zip(grown, grown[1:]):
            assert math.hypot(x2 - x1, y2 - y1) < g1 + g2
        assert world.qI[0] < min(x - g for x, _, g in grown) and world.qG[0] > max(x + g for x, _, g in grown)


# ---------------------------------------------------------------- animation
def test_tree_replay_follows_insertion_order_with_splits():
    from diskplan.drawing.animation import tree_replay
    from diskplan.graphs.tree import Tree

    tree = Tree()
    tree.add_vertex((0.0, 0.0))
    tree.add_vertex((4.0, 0.0))
    tree.add_edge(0, 1)
    w = tree.split_edge(0, 1, 0.25)  # vertex 2 at (1, 0), inside the first edge
    tree.add_vertex((1.0, 3.0))
    tree.add_edge(w, 3)
    replay = tree_replay(tree)
    # with 2 vertices the whole first edge (now two pieces) is there; the branch only at 4
    pieces = replay.segments_at(2)
    assert len(pieces) == 2 and sum(math.dist(a, b) for a, b in pieces) == pytest.approx(4.0)
    assert len(replay.segments_at(3)) == 2 and len(replay.segments_at(4)) == 3
    assert len(replay.segments_at(1)) == 0


def test_animation_ends_with_the_robot_at_the_goal():
    from diskplan.drawing.animation import animate_plan
    from diskplan.graphs.tree import Tree
    from diskplan.motion.motion_plan import motions_from_path

    tree = Tree()
    for q in [(1.0, 1.0), (3.0, 1.0), (3.0, 4.0)]:
        tree.add_vertex(q)
    tree.add_edge(0, 1)
    tree.add_edge(1, 2)
    qI, qG = (1.0, 1.0, 2.0), (3.0, 4.0, -1.0)
    p = [(1.0, 1.0), (3.0, 1.0), (3.0, 4.0)]
    motions = motions_from_path(qI, qG, p)
    anim = animate_plan(0.5, 6.0, 5.0, [(2.0, 3.0, 0.5)], qI, qG, tree, p, motions, tree_frames=2, motion_frames=7, hold_frames=1)
    try:
        assert len(anim) == 2 + 2 + 7 + 1
        anim.draw_frame(0)
        artists = anim.draw_frame(len(anim) - 1)
        robot, heading_line = artists[4], artists[5]
        assert robot.center == pytest.approx((3.0, 4.0), abs=1e-12)
        xs, ys = heading_line.get_data()
        assert angle_gap(math.atan2(ys[1] - ys[0], xs[1] - xs[0]), -1.0) <= 1e-9
        assert tuple(anim.configurations[0]) == pytest.approx((1.0, 1.0, 2.0))
    finally:
        anim.close()


def test_main_animate_writes_a_gif(tmp_path, capsys):
    from PIL import Image

    import main

    target = tmp_path / "run.gif"
    code = main.main(["--world", os.path.join(EXAMPLES, "course_example.json"), "--animate", str(target)])
    assert code == 0
    out = capsys.readouterr()
    assert "motion plan (" in out.out and "R(" in out.out and "T(" in out.out and "animation: frame" in out.err
    with Image.open(target) as gif:
        assert gif.format == "GIF" and gif.n_frames > 20
        gif.seek(0)
        first = np.asarray(gif.convert("RGB")).copy()
        gif.seek(gif.n_frames - 1)
        last = np.asarray(gif.convert("RGB")).copy()
    assert first.shape == last.shape and not np.array_equal(first, last)


def test_main_animate_refuses_formats_it_cannot_write(tmp_path, capsys):
    import matplotlib.animation

    import main

    with pytest.raises(SystemExit) as caught:
        main.main(["--animate", str(tmp_path / "run.avi")])
    assert caught.value.code == 2 and ".gif" in capsys.readouterr().err
    if not matplotlib.animation.writers.is_available("ffmpeg"):
        with pytest.raises(SystemExit) as caught:
            main.main(["--animate", str(tmp_path / "run.mp4")])
        assert caught.value.code == 2 and "ffmpeg" in capsys.readouterr().err
    else:
        from diskplan.drawing.animation import check_animation_target

        assert check_animation_target("run.mp4") == "ffmpeg"


def test_static_figure_has_everything_the_issue_asks_for():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from diskplan.drawing.cspace import draw_plan
    from diskplan.path_planning import CircularMobileRobotPathPlanning

    obstacles = [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)]
    planner = CircularMobileRobotPathPlanning(0.5, 6.0, 5.0, obstacles, seed=0)
    G, p = planner.plan((1.0, 1.0), (5.0, 3.0, 1.0))
    fig, ax = plt.subplots()
    try:
        draw_plan(ax, 0.5, 6.0, 5.0, obstacles, (1.0, 1.0), (5.0, 3.0, 1.0), G, p, title="t")
        labels = [text.get_text() for text in ax.get_legend().get_texts()]
        for word in ("obstacles", "C-space", "RRT tree", "path", "start", "goal"):
            assert any(word in label for label in labels), (word, labels)
        assert ax.get_xlabel() == "x" and ax.get_ylabel() == "y" and ax.get_aspect() == 1.0
        # the C-space outlines are dashed circles of radius r + r_o
        grown = [c for c in ax.collections if "C-space" in str(c.get_label())]
        assert len(grown) == 1
        assert all(dashes is not None for _, dashes in grown[0].get_linestyle())  # dashed, not solid
        radii = sorted(path.get_extents().width / 2 for path in grown[0].get_paths())
        assert radii == pytest.approx([0.5 + 0.5, 0.5 + 1.12], rel=1e-6)
        # two heading arrows; the goal's points along theta = 1
        arrows = [a for a in ax.texts if getattr(a, "arrow_patch", None) is not None]
        assert len(arrows) == 2
        (gx, gy), (tx, ty) = arrows[1].xy, arrows[1].xyann
        assert angle_gap(math.atan2(gy - ty, gx - tx), 1.0) <= 1e-9
    finally:
        plt.close(fig)


def test_a_straight_leg_split_by_the_planner_is_one_translation():
    from diskplan.motion.motion_plan import apply_motions, motions_from_path

    # (1, 0) and (3, 0) split one straight leg; (3, 2) turns a right angle.
    p = [(0.0, 0.0), (1.0, 0.0), (3.0, 0.0), (3.0, 2.0)]
    motions = motions_from_path((0.0, 0.0, 0.0), (3.0, 2.0, math.pi / 2), p)
    assert motions == [("T", 3.0), ("R", math.pi / 2), ("T", 2.0)]
    assert apply_motions((0.0, 0.0, 0.0), motions) == pytest.approx((3.0, 2.0, math.pi / 2), abs=1e-15)
    # Driven backwards and then forwards on one line: two translations, no rotation between.
    back = motions_from_path((1.0, 0.0, 0.0), (3.0, 0.0, 0.0), [(1.0, 0.0), (0.0, 0.0), (3.0, 0.0)], allow_reverse=True)
    assert back == [("T", -1.0), ("T", 3.0)]

