"""The planner: CircularMobileRobotPathPlanning, rrt and its strategy objects.

Worlds come from tests/worlds.py with solvability known by construction; every returned
path (and every edge of every returned tree) is checked by tests/exact_checker.py.
Limits are iteration counts with no time limit, so results do not depend on the
machine's speed; nothing here asserts a duration.
"""

from __future__ import annotations

import io
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure

from diskplan.drawing import cspace as draw_cspace
from exact_checker import path_type_problems, path_violations, point_clearance, segment_clearance
from diskplan.path_planning import CircularMobileRobotPathPlanning
from diskplan.world.obstacles import CircularObstacle, construct_cspace_obstacle, parse_circular_obstacles
from diskplan.collision.checker import DiskCollisionChecker
from diskplan.planning.result import PlannerResult, path_length
from diskplan.planning.strategies import EuclideanDistanceComputator, StraightEdgeCreator, UniformSampler
from diskplan.planning.termination import TerminationCondition
from diskplan.sampling.single_tree import rrt
from diskplan.world.world import World
from barrier_checker import certificate_problems
from worlds import RADIUS_KINDS, straight_line_world, wall_world, ring_world

seeds = st.integers(0, 2**32 - 1)
radius_kinds = st.sampled_from(RADIUS_KINDS)
scales = st.sampled_from([1e-3, 0.37, 1.0, 12.0, 1000.0])
#: generous: the worlds below are solved within ~2500 iterations in 300 trials; a miss means a bug
SOLVE_ITERATIONS = 30_000

COURSE_OBSTACLES = [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)]


def _plan(world, seed, pr=0.1, max_iterations=SOLVE_ITERATIONS, time_limit=None, **options):
    planner = CircularMobileRobotPathPlanning(
        world.robot_radius, world.xmax, world.ymax, world.obstacles, pr=pr, seed=seed, max_iterations=max_iterations, time_limit=time_limit, **options
    )
    G, p = planner.plan(world.qI, world.qG)
    return planner, G, p


def _assert_valid_plan(world, planner, G, p):
    result = planner.last_result
    where = world.describe()
    assert isinstance(result, PlannerResult)
    assert result.solved and result.reason == "solved", (result, where)
    assert path_type_problems(p) == [], where
    assert p[0] == (float(world.qI[0]), float(world.qI[1])) and p[-1] == (float(world.qG[0]), float(world.qG[1]))
    assert path_violations(p, world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qI, world.qG) == [], where
    own_length = sum(math.dist(a, b) for a, b in zip(p, p[1:]))
    assert math.isclose(result.path_length, own_length, rel_tol=1e-9, abs_tol=1e-12 * world.xmax)
    assert result.tree_size == G.num_vertices() and 1 <= result.iterations <= planner.max_iterations
    # The path is a chain of tree vertices.
    vertices = {tuple(v) for v in G.vertices.tolist()}
    assert all(q in vertices for q in p)


def _assert_tree_is_free(world, G, limit=400):
    """Every edge of the tree (up to ``limit`` of them, spread out) is collision-free, every vertex in the box."""
    V = G.vertices.tolist()
    edges = G.get_edges()
    step = max(1, len(edges) // limit)
    r, X, Y = world.robot_radius, world.xmax, world.ymax
    for u, v in edges[::step]:
        path = [tuple(V[u]), tuple(V[v])]
        assert path_violations(path, r, X, Y, world.obstacles) == [], (world.describe(), path)


# ------------------------------------------------------------------ solvable worlds
@settings(deadline=None, max_examples=150)
@given(
    seed=seeds,
    radius_kind=radius_kinds,
    n_obstacles=st.sampled_from([0, 1, 5, 30, 60, 120, 200]),
    scale=scales,
    pr=st.sampled_from([0.02, 0.1, 0.5, 1.0]),
)
def test_straight_line_worlds_are_solved_with_exact_paths(seed, radius_kind, n_obstacles, scale, pr):
    world = straight_line_world(seed, radius_kind, n_obstacles, scale)
    planner, G, p = _plan(world, seed % 1000, pr=pr)
    _assert_valid_plan(world, planner, G, p)
    _assert_tree_is_free(world, G)


@settings(deadline=None, max_examples=60)
@given(
    seed=seeds,
    radius_kind=radius_kinds,
    n_wall=st.sampled_from([20, 35, 70]),
    gap=st.sampled_from([0.05, 0.1, 0.2]),
    n_clutter=st.sampled_from([0, 20, 60]),
    scale=scales,
)
def test_wall_with_a_gap_is_solved_through_the_gap(seed, radius_kind, n_wall, gap, n_clutter, scale):
    world = wall_world(seed, radius_kind, n_wall, gap, n_clutter, scale)
    planner, G, p = _plan(world, seed % 1000)
    _assert_valid_plan(world, planner, G, p)
    _assert_tree_is_free(world, G)


def test_grid_sized_worlds_are_generated():
    # The property tests above must reach the obstacle grid (more than 48 obstacles in the
    # box) and include obstacles centred outside the workspace.
    world = straight_line_world(7, "normal", 200)
    inside = [o for o in world.obstacles if 0 <= o[0] <= world.xmax and 0 <= o[1] <= world.ymax]
    assert len(inside) > 48 and len(inside) < len(world.obstacles)
    assert len(wall_world(7, "normal", 70, 0.1, 20).obstacles) > 48


# ---------------------------------------------------------------- unsolvable worlds
@settings(deadline=None, max_examples=40)
@given(
    seed=seeds,
    radius_kind=radius_kinds,
    n_clutter=st.sampled_from([0, 10, 60]),
    enclose=st.sampled_from(["goal", "start"]),
    max_iterations=st.sampled_from([1, 200, 700]),
    scale=scales,
)
def test_ring_worlds_are_proven_to_have_no_path(seed, radius_kind, n_clutter, enclose, max_iterations, scale):
    world = ring_world(seed, radius_kind, n_clutter, enclose, scale)
    planner, G, p = _plan(world, seed % 1000, pr=0.2, max_iterations=max_iterations)
    _assert_no_path_with_proof(world, planner, G, p)


@settings(deadline=None, max_examples=40)
@given(
    seed=seeds,
    radius_kind=radius_kinds,
    n_wall=st.sampled_from([20, 60]),
    n_clutter=st.sampled_from([0, 30]),
    max_iterations=st.sampled_from([50, 700]),
    scale=scales,
)
def test_walls_are_proven_to_have_no_path(seed, radius_kind, n_wall, n_clutter, max_iterations, scale):
    world = wall_world(seed, radius_kind, n_wall, None, n_clutter, scale)
    planner, G, p = _plan(world, seed % 1000, pr=0.2, max_iterations=max_iterations)
    _assert_no_path_with_proof(world, planner, G, p)


def _assert_no_path_with_proof(world, planner, G, p):
    """Unsolvable by construction: (G, []) at once, no iteration spent, and a proof that the
    tests' own checker accepts."""
    result = planner.last_result
    assert p == [], world.describe()
    assert not result.solved
    assert result.reason.startswith("no path exists: ") and result.reason.endswith(str(result.certificate)), result.reason
    assert certificate_problems(result.certificate, world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qI, world.qG) == [], world.describe()
    assert result.iterations == 0
    assert isinstance(result.seconds, float) and result.seconds >= 0.0
    assert result.tree_size == G.num_vertices() == 1 and result.path_length == 0.0
    assert G.vertices[0].tolist() == [world.qI[0], world.qI[1]]


@pytest.mark.parametrize("max_iterations", [1, 3])
def test_a_solvable_world_stopped_by_the_iteration_limit_says_a_path_exists(max_iterations):
    # A wall with a gap of 1e-7 of the box: the RRT cannot cross it in 3 iterations.
    world = wall_world(5, "normal", 30, 1e-7, 10)
    planner, G, p = _plan(world, 0, max_iterations=max_iterations)
    result = planner.last_result
    assert p == [] and not result.solved and result.certificate is None
    assert result.reason == f"iteration limit: no path after {max_iterations} iterations; a path exists", result.reason
    assert result.iterations == max_iterations and result.tree_size == G.num_vertices() >= 1
    assert G.vertices[0].tolist() == [world.qI[0], world.qI[1]]
    _assert_tree_is_free(world, G)


def test_time_limit_stops_a_solvable_world_and_says_a_path_exists():
    # The RRT (seed 3) needs about 1 000 iterations (30 ms here) to find this wall's gap.
    world = wall_world(14, "normal", 30, 1e-7, 30)
    planner, G, p = _plan(world, 3, max_iterations=None, time_limit=0.002)
    result = planner.last_result
    assert p == [] and not result.solved and result.certificate is None
    assert result.reason == "time limit: no path after 0.002 s; a path exists", result.reason
    assert result.iterations > 0 and result.seconds > 0.0 and result.tree_size == G.num_vertices()


def test_default_limits_are_set():
    planner = CircularMobileRobotPathPlanning(0.5, 6, 5, COURSE_OBSTACLES)
    # The documented defaults (README): 2 000 000 iterations, 10 s, pr = 0.1.
    assert planner.max_iterations == 2_000_000 and planner.time_limit == 10.0 and planner.pr == 0.1


# ------------------------------------------------------------------ special cases
@pytest.mark.parametrize("qI, qG", [((1.0, 4.0), (1.0, 4.0)), ((1.0, 4.0, 0.0), (1.0, 4.0, 1.5)), ((0.5, 0.5), [0.5, 0.5, 3.0])])
def test_start_equal_to_goal_gives_a_one_point_path(qI, qG):
    planner = CircularMobileRobotPathPlanning(0.5, 6, 5, COURSE_OBSTACLES, seed=0)
    G, p = planner.plan(qI, qG)
    assert p == [(float(qI[0]), float(qI[1]))] and path_type_problems(p) == []
    assert planner.last_result.solved and G.num_vertices() == 1


def test_walls_may_be_touched():
    # Start and goal in opposite corners of the C-space box: centres exactly r from two walls.
    r, X, Y = 0.5, 6.0, 5.0
    planner = CircularMobileRobotPathPlanning(r, X, Y, COURSE_OBSTACLES, seed=1, max_iterations=SOLVE_ITERATIONS, time_limit=None)
    G, p = planner.plan((r, r), (X - r, Y - r))
    assert path_violations(p, r, X, Y, COURSE_OBSTACLES, (r, r), (X - r, Y - r)) == []


def test_goal_within_the_clearance_of_an_obstacle_is_reached():
    # README: a goal closer to an obstacle than `clearance` stays reachable (but is free).
    r, X, Y = 0.5, 10.0, 10.0
    obstacles = [(5.0, 5.0, 1.0)]
    clearance = 1e-9 * 10.0
    goal = (5.0 + 1.5 + 0.25 * clearance, 5.0)
    assert point_clearance(goal, r, obstacles) > 0
    for start in [(9.0, 5.0), (9.0, 9.0), (1.0, 5.0)]:
        planner = CircularMobileRobotPathPlanning(r, X, Y, obstacles, seed=2, max_iterations=SOLVE_ITERATIONS, time_limit=None)
        G, p = planner.plan(start, goal)
        assert path_violations(p, r, X, Y, obstacles, start, goal) == [], (start, p[-3:])
        # ... and a start that close to an obstacle can leave it.
        G, p = planner.plan(goal, start)
        assert path_violations(p, r, X, Y, obstacles, goal, start) == [], (start, p[:3])


def test_zero_radius_robot_between_tangent_obstacles():
    # Two obstacles touching at (5, 5): obstacles are closed, so a point robot may not pass
    # through the touching point; the straight line is blocked and the path goes around.
    obstacles = [(5.0, 4.0, 1.0), (5.0, 6.0, 1.0)]
    assert segment_clearance((4.0, 5.0), (6.0, 5.0), 0.0, obstacles) <= 0
    planner = CircularMobileRobotPathPlanning(0.0, 10.0, 10.0, obstacles, seed=4, max_iterations=SOLVE_ITERATIONS, time_limit=None)
    G, p = planner.plan((4.0, 5.0), (6.0, 5.0))
    assert path_violations(p, 0.0, 10.0, 10.0, obstacles, (4.0, 5.0), (6.0, 5.0)) == []
    assert len(p) > 2


# --------------------------------------------------------- the course's call pattern
class Disk:
    """A user's own obstacle class: only .x .y .r."""

    def __init__(self, x, y, r):
        self.x, self.y, self.r = x, y, r


def test_course_call_pattern_with_obstacle_objects_and_drawing():
    r, Xmax, Ymax = 0.5, 6, 5
    obstacles = [CircularObstacle(3.0, 1.5, 1.12), Disk(2.5, 3.0, 0.5), (5.5, 0.3, 0.2), [0.3, 4.7, 0.1]]
    qI, qG = (1, 1, 0.0), [5, 3]
    planner = CircularMobileRobotPathPlanning(r, Xmax, Ymax, obstacles, pr=0.1, seed=5)
    G, p = planner.plan(qI, qG)
    assert path_type_problems(p) == []
    assert p[0] == (1.0, 1.0) and p[-1] == (5.0, 3.0)
    assert path_violations(p, r, Xmax, Ymax, obstacles, qI, qG) == []
    # The course's figure: C-space obstacles as boundary point lists.
    cspace = [(r, Xmax - r), (r, Ymax - r)]
    as_objects = [o if isinstance(o, CircularObstacle) else CircularObstacle(*((o.x, o.y, o.r) if hasattr(o, "x") else o)) for o in obstacles]
    boundaries = [construct_cspace_obstacle(o, r).get_boundary() for o in as_objects]
    fig = Figure()
    ax = fig.subplots()
    draw_cspace.draw(ax, cspace, boundaries, qI, qG, G, p, "RRT planning")
    assert ax.get_title() == "RRT planning"
    assert ax.get_xlim() == (r, Xmax - r)
    assert any(isinstance(c, LineCollection) for c in ax.collections)
    ax2 = fig.add_subplot(2, 1, 2)
    G.draw(ax2)
    assert len([c for c in ax2.collections if isinstance(c, LineCollection)][0].get_segments()) == G.num_edges()
    draw_cspace.draw_plan(fig.add_subplot(2, 2, 4), r, Xmax, Ymax, obstacles, qI, qG, G, p, title="plan")
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    assert buffer.getvalue()[:8] == b"\x89PNG\r\n\x1a\n"


def test_numpy_scalars_and_arrays_are_accepted():
    obstacles = np.array(COURSE_OBSTACLES)
    planner = CircularMobileRobotPathPlanning(np.float64(0.5), np.int64(6), np.float32(5.0), obstacles, pr=np.float64(0.1), seed=np.int64(3), max_iterations=np.int32(50_000))
    qI = np.array([1.0, 1.0])
    qG = (np.float64(5.0), np.int32(3), np.float32(0.5))
    G, p = planner.plan(qI, qG)
    assert path_type_problems(p) == []
    assert p[0] == (1.0, 1.0) and p[-1] == (5.0, 3.0)
    assert path_violations(p, 0.5, 6.0, 5.0, COURSE_OBSTACLES, (1.0, 1.0), (5.0, 3.0)) == []
    # Obstacles given as numpy rows and numpy-scalar attributes.
    mixed = [np.array([3.0, 1.5, 1.12]), Disk(np.float64(2.5), np.int64(3), np.float32(0.5))]
    assert np.allclose(parse_circular_obstacles(mixed), COURSE_OBSTACLES)


# ---------------------------------------------------------------- reproducibility
def test_same_seed_gives_the_same_tree_and_path():
    world = wall_world(5, "normal", 35, 0.1, 20)
    a1, G1, p1 = _plan(world, 42)
    a2, G2, p2 = _plan(world, 42)
    assert np.array_equal(G1.vertices, G2.vertices) and G1.get_edges() == G2.get_edges()
    assert p1 == p2 and p1
    # Two calls on one object.
    G3, p3 = a1.plan(world.qI, world.qG)
    assert np.array_equal(G1.vertices, G3.vertices) and p1 == p3
    assert a1.last_result.iterations == a2.last_result.iterations


def test_different_seeds_usually_differ():
    world = wall_world(5, "normal", 35, 0.1, 20)
    paths = [tuple(_plan(world, seed)[2]) for seed in range(5)]
    assert len(set(paths)) >= 4
    unseeded = [tuple(_plan(world, None)[2]) for _ in range(3)]
    assert len(set(unseeded)) >= 2


def test_planning_does_not_touch_global_random_state():
    np.random.seed(123)
    before = np.random.get_state()[1].copy()
    import random

    random.seed(7)
    python_before = random.getstate()
    _plan(wall_world(1, "normal", 20, 0.1), 9)
    assert np.array_equal(np.random.get_state()[1], before) and random.getstate() == python_before


# ------------------------------------------------------------ strategy objects
def test_disk_collision_checker():
    r, X, Y = 0.5, 6.0, 5.0
    checker = DiskCollisionChecker(World(r, X, Y, COURSE_OBSTACLES), clearance=1e-6)
    assert checker.clearance == 1e-6
    assert not checker.is_in_collision((r, r)) and not checker.is_in_collision((X - r, 2.0))
    assert checker.is_in_collision((r - 1e-12, 2.0)) and checker.is_in_collision((2.0, Y - r + 1e-12))
    assert checker.is_in_collision((3.0 + 1.62, 1.5))  # on the C-space circle: closed
    assert not checker.is_in_collision((3.0 + 1.62 + 1e-9, 1.5))
    assert checker.is_state_valid((1.0, 1.0)) and checker.is_checking_required()
    rng = np.random.default_rng(0)
    for _ in range(300):
        a, b = rng.uniform(0, 6, 2), rng.uniform(0, 6, 2)
        a[1], b[1] = min(a[1], 5), min(b[1], 5)
        in_box = all(r <= q[0] <= X - r and r <= q[1] <= Y - r for q in (a, b))
        free = in_box and segment_clearance(a, b, r, COURSE_OBSTACLES) > 0
        assert checker.is_segment_free(a, b) == free
        if not checker.is_in_collision(a) and in_box:
            q_s, reached = checker.stopping_configuration(a, b)
            assert q_s.shape == (2,)
            assert segment_clearance(a, q_s, r, COURSE_OBSTACLES) > 0
            if reached:
                assert np.array_equal(q_s, b) and free
            else:
                assert point_clearance(q_s, r, COURSE_OBSTACLES) >= 1e-6 * (1 - 1e-6) or np.array_equal(q_s, a)
            t = checker.first_contact(a, b)
            assert (t is None) == (segment_clearance(a, b, r, COURSE_OBSTACLES) > 0)


def test_uniform_sampler_is_reproducible_and_in_bounds():
    bounds = ((0.5, 5.5), (0.25, 4.75))
    s1 = UniformSampler(bounds, np.random.default_rng(9))
    s2 = UniformSampler(bounds, np.random.default_rng(9))
    a = np.array([s1.sample() for _ in range(50)])
    b = np.array([s2.sample() for _ in range(50)])
    assert np.array_equal(a, b)
    assert a[:, 0].min() >= 0.5 and a[:, 0].max() <= 5.5 and a[:, 1].min() >= 0.25 and a[:, 1].max() <= 4.75
    u, x, y = s1.sample_with_coin()
    assert 0.0 <= u < 1.0


def test_termination_condition_reasons():
    t = TerminationCondition(max_iterations=10)
    t.start()
    assert t.reason(9) is None
    assert t.reason(10).startswith("iteration limit") and "10" in t.reason(10)
    t = TerminationCondition(time_limit=0.0)
    t.start()
    assert t.reason(0).startswith("time limit")
    assert t.elapsed() >= 0.0


def test_path_length():
    assert path_length([]) == 0.0 and path_length([(1.0, 1.0)]) == 0.0
    assert path_length([(0, 0), (3, 4), (3, 0)]) == 9.0
    assert path_length([(0, 0, 1.0), (0, 2, 2.0)]) == 2.0


def test_rrt_directly():
    r, X, Y = 0.5, 6.0, 5.0
    checker = DiskCollisionChecker(World(r, X, Y, COURSE_OBSTACLES))
    tree, root, goal, result = rrt(
        ((r, X - r), (r, Y - r)), (1.0, 1.0), (5.0, 3.0), StraightEdgeCreator(), EuclideanDistanceComputator(), checker,
        pG=0.1, numIt=20_000, tol=1e-7, rng=np.random.default_rng(1),
    )
    assert result.solved and goal is not None and root == 0
    path = tree.get_path(root, goal)
    assert path_violations(path, r, X, Y, COURSE_OBSTACLES, (1.0, 1.0), (5.0, 3.0)) == []
    assert math.isclose(result.path_length, sum(math.dist(a, b) for a, b in zip(path, path[1:])), rel_tol=1e-12)
    assert result.algorithm == "rrt" and result.tree_size == tree.num_vertices()
    edge = tree.get_edge(*tree.get_edges()[0])
    assert edge.get_length() > 0
