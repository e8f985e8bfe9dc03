"""More planners on the exact core (issue 6): rrt_connect, PRM with A*, exact shortcutting.

Worlds come from tests/worlds.py (solvability known by construction) and from the small
generators below; every returned path is checked by tests/exact_checker.py, which shares
no code with the package. Limits are iteration counts without a time limit, so results
do not depend on the machine's speed; nothing here asserts a duration.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib.figure import Figure

from exact_checker import path_type_problems, path_violations
from diskplan.graphs.components import GraphCC
from diskplan.graphs.tree import TreePair
from diskplan.path_planning import CircularMobileRobotPathPlanning
from diskplan.registry import ALGORITHMS
from diskplan.collision.checker import CollisionChecker, DiskCollisionChecker
from diskplan.planning.strategies import EuclideanDistanceComputator, StraightEdgeCreator
from diskplan.planning.termination import TerminationCondition
from diskplan.sampling.bidirectional import rrt_connect
from diskplan.sampling.roadmap import ProbabilisticRoadmap, prm
from diskplan.sampling.shortcut import shortcut_path
from diskplan.world.world import World
from barrier_checker import certificate_problems
from worlds import RADIUS_KINDS, straight_line_world, wall_world
from diskplan.testing import random_layouts

COURSE = dict(robot_radius=0.5, xmax=6.0, ymax=5.0, obstacles=[(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)], qI=(1.0, 1.0), qG=(5.0, 3.0))
#: every world below is solved by every planner well within this (a miss means a bug)
ITERATIONS = 20_000
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class _World:
    """A plain world record (what tests/worlds.py's RandomWorld also provides)."""

    def __init__(self, name, robot_radius, xmax, ymax, obstacles, qI, qG):
        self.name, self.robot_radius, self.xmax, self.ymax = name, robot_radius, xmax, ymax
        self.obstacles, self.qI, self.qG = obstacles, qI, qG

    def describe(self):
        return f"{self.name}: r={self.robot_radius} {self.xmax}x{self.ymax} {len(self.obstacles)} obstacles qI={self.qI} qG={self.qG}"

    @classmethod
    def from_layout(cls, layout):
        """A layout of diskplan.testing.random_layouts (its answer known) as this record."""
        world = cls(layout.name, layout.robot_radius, layout.Xmax, layout.Ymax, list(layout.obstacles), layout.qI, layout.qG)
        world.solvable = layout.solvable
        return world


def course_world():
    return _World("course", **COURSE)


def forest_world(seed, n=60, size=20.0, r=0.3):
    """Random disks in a size x size box, qI and qG in opposite corners kept clear.

    Solvability is not known by construction; the tests that use these compare planners
    on the same worlds or only check what is returned.
    """
    rng = np.random.default_rng(seed)
    qI, qG = (1.0, 1.0), (size - 1.0, size - 1.0)
    obstacles = []
    while len(obstacles) < n:
        x, y = rng.uniform(0, size, 2)
        ro = float(rng.uniform(0.2, 1.2))
        if all(math.hypot(x - q[0], y - q[1]) > ro + r + 0.3 for q in (qI, qG)):
            obstacles.append((float(x), float(y), ro))
    return _World(f"forest(seed={seed})", r, size, size, obstacles, qI, qG)


def _planner(world, algorithm, seed=0, max_iterations=ITERATIONS, **options):
    return CircularMobileRobotPathPlanning(
        world.robot_radius, world.xmax, world.ymax, world.obstacles, seed=seed, max_iterations=max_iterations, time_limit=None, algorithm=algorithm, **options
    )


def _assert_exact(world, planner, p):
    """The returned path's contract: types, exact ends, no violation, the reported length."""
    result = planner.last_result
    where = f"{planner.algorithm}: {world.describe()}"
    assert result.solved and result.reason == "solved", (result.reason, where)
    assert result.algorithm == planner.algorithm
    assert path_type_problems(p) == [], where
    assert p[0] == (float(world.qI[0]), float(world.qI[1])) and p[-1] == (float(world.qG[0]), float(world.qG[1])), where
    assert path_violations(p, world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qI, world.qG) == [], where
    assert math.isclose(result.path_length, sum(math.dist(a, b) for a, b in zip(p, p[1:])), rel_tol=1e-9, abs_tol=1e-12 * world.xmax)


# ------------------------------------------------------------- every algorithm
@pytest.mark.parametrize("algorithm", ["rrt_connect", "prm"])
@pytest.mark.parametrize("shortcut", [False, True])
def test_course_example_is_solved_exactly(algorithm, shortcut):
    world = course_world()
    planner = _planner(world, algorithm, seed=3, shortcut=shortcut)
    G, p = planner.plan(world.qI, world.qG)
    _assert_exact(world, planner, p)
    assert isinstance(G, TreePair if algorithm == "rrt_connect" else GraphCC)
    assert planner.last_result.tree_size == G.num_vertices()


@settings(deadline=None, max_examples=25)
@given(
    seed=st.integers(0, 2**32 - 1),
    radius_kind=st.sampled_from(RADIUS_KINDS),
    gap=st.sampled_from([0.03, 0.08, 0.2]),
    n_clutter=st.sampled_from([0, 10, 40]),
    scale=st.sampled_from([1e-3, 1.0, 1000.0]),
    algorithm=st.sampled_from(["rrt_connect", "prm"]),
    shortcut=st.booleans(),
)
def test_walls_with_a_gap_are_solved_exactly(seed, radius_kind, gap, n_clutter, scale, algorithm, shortcut):
    world = wall_world(seed % 10_000, radius_kind, 30, gap, n_clutter, scale)
    planner = _planner(world, algorithm, seed=seed, shortcut=shortcut)
    _, p = planner.plan(world.qI, world.qG)
    _assert_exact(world, planner, p)


@settings(deadline=None, max_examples=20)
@given(
    seed=st.integers(0, 2**32 - 1),
    radius_kind=st.sampled_from(RADIUS_KINDS),
    n_obstacles=st.sampled_from([0, 5, 60]),
    scale=st.sampled_from([1e-3, 1.0, 1000.0]),
    algorithm=st.sampled_from(["rrt_connect", "prm"]),
)
def test_straight_line_worlds_are_solved_exactly(seed, radius_kind, n_obstacles, scale, algorithm):
    world = straight_line_world(seed % 10_000, radius_kind, n_obstacles, scale)
    planner = _planner(world, algorithm, seed=seed)
    _, p = planner.plan(world.qI, world.qG)
    _assert_exact(world, planner, p)
    if algorithm == "rrt_connect":
        assert p == [world.qI, world.qG] or len(p) == 2  # the first sample is qG: the free straight line


def test_success_rates_at_least_rrts_on_the_same_worlds():
    """Random forests with a small budget: each new planner solves at least what rrt solves."""
    worlds = [forest_world(seed) for seed in range(8)]
    solved, proven = {}, {}
    for algorithm in ALGORITHMS:
        count = without_path = 0
        for i, world in enumerate(worlds):
            planner = _planner(world, algorithm, seed=i, max_iterations=1500)
            _, p = planner.plan(world.qI, world.qG)
            result = planner.last_result
            if p:
                _assert_exact(world, planner, p)
                count += 1
            elif result.certificate is not None:
                assert result.reason.startswith("no path exists: "), result.reason
                assert certificate_problems(result.certificate, world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qI, world.qG) == []
                without_path += 1
            else:
                assert result.reason.startswith("iteration limit") and result.reason.endswith("; a path exists"), result.reason
        solved[algorithm], proven[algorithm] = count, without_path
    assert len(set(proven.values())) == 1, proven  # the decision comes first, whatever the planner
    assert solved["rrt_connect"] >= solved["rrt"] and solved["prm"] >= solved["rrt"], solved
    assert solved["shortest"] + proven["shortest"] == len(worlds), (solved, proven)  # complete
    assert solved["rrt_connect"] >= 1, solved  # the comparison is not vacuous


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_same_start_and_goal_give_one_point(algorithm):
    world = course_world()
    planner = _planner(world, algorithm, shortcut=True)
    _, p = planner.plan((1.0, 1.0, 0.5), (1.0, 1.0))
    assert p == [(1.0, 1.0)] and planner.last_result.solved


# ------------------------------------------------------------------ determinism
@pytest.mark.parametrize("algorithm", ALGORITHMS)
@pytest.mark.parametrize("shortcut", [False, True])
def test_the_same_seed_gives_the_same_path(algorithm, shortcut):
    world = forest_world(5, n=40)
    results = []
    for _ in range(2):
        planner = _planner(world, algorithm, seed=11, shortcut=shortcut)
        G, p = planner.plan(world.qI, world.qG)
        results.append((p, G.num_vertices(), G.num_edges(), planner.last_result.iterations))
    assert results[0] == results[1]
    assert results[0][0], "solved"
    if algorithm != "shortest":  # the exact planner draws no samples: the seed does not matter
        other = _planner(world, algorithm, seed=12, shortcut=shortcut)
        G, p = other.plan(world.qI, world.qG)
        assert (p, G.num_vertices()) != results[0][:2]  # the seed matters


# ------------------------------------------------------------------------ rrt_connect
def test_rrt_connect_trees_are_exact_and_drawn():
    world = forest_world(2)
    checker = DiskCollisionChecker(World(world.robot_radius, world.xmax, world.ymax, world.obstacles))
    r = world.robot_radius
    cspace = ((r, world.xmax - r), (r, world.ymax - r))
    trees, p, result = rrt_connect(cspace, world.qI, world.qG, StraightEdgeCreator(), EuclideanDistanceComputator(), checker, ITERATIONS, 1e-7, rng=np.random.default_rng(4))
    assert result.solved and result.algorithm == "rrt_connect" and trees.connection is not None
    assert result.tree_size == trees.num_vertices() == trees.start_tree.num_vertices() + trees.goal_tree.num_vertices()
    assert result.details["start_tree_size"] >= 1 and result.details["goal_tree_size"] >= 1
    assert path_violations(p, r, world.xmax, world.ymax, world.obstacles, world.qI, world.qG) == []
    # Every edge of both trees is exactly free, and each tree hangs from its own root.
    for tree, root in ((trees.start_tree, world.qI), (trees.goal_tree, world.qG)):
        assert tree.get_vertex(0) == root
        V = tree.vertices.tolist()
        for u, v in tree.get_edges():
            assert path_violations([tuple(V[u]), tuple(V[v])], r, world.xmax, world.ymax, world.obstacles) == []
    assert len(trees.get_edges()) == trees.num_edges() and len(trees.vertices) == trees.num_vertices()
    fig = Figure()
    ax = fig.add_subplot()
    trees.draw(ax, vertex_color="k", edge_color="k", label="ignored")  # the keywords of Graph.draw are accepted
    assert len(ax.collections) >= 2


def test_rrt_connect_without_the_disk_checkers_extras():
    """A checker with only the basic interface (no batched calls, no disks): still exact."""

    class Plain(CollisionChecker):
        def __init__(self, inner):
            self.inner = inner

        def is_in_collision(self, state):
            return self.inner.is_in_collision(state)

        def is_segment_free(self, a, b):
            return self.inner.is_segment_free(a, b)

        def stopping_parameter(self, a, b):
            return self.inner.stopping_parameter(a, b)

    world = forest_world(3, n=30)
    r = world.robot_radius
    checker = Plain(DiskCollisionChecker(World(r, world.xmax, world.ymax, world.obstacles)))
    cspace = ((r, world.xmax - r), (r, world.ymax - r))
    _, p, result = rrt_connect(cspace, world.qI, world.qG, StraightEdgeCreator(), EuclideanDistanceComputator(), checker, ITERATIONS, 1e-7, rng=np.random.default_rng(0))
    assert result.solved
    assert path_violations(p, r, world.xmax, world.ymax, world.obstacles, world.qI, world.qG) == []
    graph, p, result = prm(cspace, world.qI, world.qG, StraightEdgeCreator(), EuclideanDistanceComputator(), checker, numIt=ITERATIONS, rng=np.random.default_rng(0))
    assert result.solved
    assert path_violations(p, r, world.xmax, world.ymax, world.obstacles, world.qI, world.qG) == []


def test_rrt_connect_stops_at_the_iteration_limit_on_a_wall():
    # A wall with a gap of 1e-7 of the box: two iterations cannot cross it.
    world = wall_world(5, "normal", 30, 1e-7, n_clutter=10)
    planner = _planner(world, "rrt_connect", max_iterations=2)
    G, p = planner.plan(world.qI, world.qG)
    assert p == [] and isinstance(G, TreePair) and G.connection is None
    assert planner.last_result.reason == "iteration limit: no path after 2 iterations; a path exists" and planner.last_result.iterations == 2


def test_rrt_connect_on_a_closed_wall_returns_both_roots_and_the_proof():
    world = wall_world(3, "normal", 30, None)
    planner = _planner(world, "rrt_connect", max_iterations=800)
    G, p = planner.plan(world.qI, world.qG)
    result = planner.last_result
    assert p == [] and isinstance(G, TreePair) and G.connection is None and result.iterations == 0
    assert G.start_tree.get_vertex(0) == tuple(world.qI[:2]) and G.goal_tree.get_vertex(0) == tuple(world.qG[:2]) and G.num_vertices() == 2
    assert result.reason.startswith("no path exists: ") and certificate_problems(result.certificate, world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qI, world.qG) == []


# ------------------------------------------------------------------------------ PRM
def test_prm_query_across_components_says_so():
    """A wall with a gap of 1e-7 of the box: a roadmap of three samples keeps qI and qG
    apart, and the reason says so (and that a path exists)."""
    world = wall_world(5, "normal", 30, 1e-7, n_clutter=10)
    planner = _planner(world, "prm", max_iterations=3)
    G, p = planner.plan(world.qI, world.qG)
    assert p == [] and isinstance(G, GraphCC)
    reason = planner.last_result.reason
    assert "different components" in reason and reason.startswith("iteration limit") and reason.endswith("; a path exists"), reason
    assert planner.last_result.iterations <= 3
    assert not G.is_same_component(planner.roadmap.add_configuration(world.qI), planner.roadmap.add_configuration(world.qG))
    # A query on one side of the wall is answered by the same roadmap.
    left = (world.qI[0], world.ymax / 2)
    if planner.collision_checker.is_in_collision(left):
        left = world.qI
    _, p = planner.plan(world.qI, left)
    assert path_violations(p, world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qI, left) == []


def test_prm_roadmap_is_built_once_and_answers_many_queries():
    world = forest_world(1, n=30)
    planner = _planner(world, "prm", seed=2)
    _, p = planner.plan(world.qI, world.qG)
    _assert_exact(world, planner, p)
    roadmap = planner.roadmap
    builds = roadmap.builds
    assert builds >= 1 and planner.last_result.details["roadmap_reused"] is False
    assert planner.last_result.details["roadmap"] is roadmap
    queries = [(world.qG, world.qI), (world.qI, world.qG)] + [((1.0, 1.0), (x, x)) for x in (5.0, 10.0, 15.0)]
    for qI, qG in queries:
        if planner.collision_checker.is_in_collision(qG):
            continue
        size = roadmap.graph.num_vertices()
        _, p = planner.plan(qI, qG)
        assert planner.roadmap is roadmap and planner.last_result.details["roadmap_reused"] is True
        assert path_violations(p, world.robot_radius, world.xmax, world.ymax, world.obstacles, qI, qG) == []
        # Nothing was sampled for these queries: the roadmap answered them as it was.
        assert roadmap.builds == builds and planner.last_result.iterations == 0
        assert roadmap.graph.num_vertices() <= size + 2
    # The same query twice on the same roadmap: the same path.
    assert planner.plan(world.qI, world.qG)[1] == planner.plan(world.qI, world.qG)[1]


def test_roadmap_class_multi_query_and_growth():
    world = course_world()
    r = world.robot_radius
    checker = DiskCollisionChecker(World(r, world.xmax, world.ymax, world.obstacles))
    cspace = ((r, world.xmax - r), (r, world.ymax - r))
    roadmap = ProbabilisticRoadmap(cspace, checker, rng=np.random.default_rng(0), k=6)
    assert roadmap.build(30) == 30 and roadmap.builds == 1
    graph = roadmap.graph
    # A forest: every edge joined two components; each edge is exactly free.
    assert graph.num_edges() == graph.num_vertices() - roadmap.num_components() == graph.num_vertices() - graph.num_components()
    V = graph.vertices.tolist()
    for u, v in graph.get_edges():
        assert path_violations([tuple(V[u]), tuple(V[v])], r, world.xmax, world.ymax, world.obstacles) == []
    # Without growth allowed, a query answers from the roadmap as it is, or says it cannot.
    path, reason = roadmap.query(world.qI, world.qG)
    assert roadmap.builds == 1
    assert (path and reason == "solved") or (path == [] and "different components" in reason)
    # With growth, it grows until joined.
    termination = TerminationCondition(20_000, None)
    termination.start()
    path, reason = roadmap.query(world.qI, world.qG, termination, grow=50)
    assert reason == "solved"
    assert path_violations(path, r, world.xmax, world.ymax, world.obstacles, world.qI, world.qG) == []
    with pytest.raises(ValueError, match="k"):
        ProbabilisticRoadmap(cspace, checker, k=0)
    with pytest.raises(ValueError, match="num_samples"):
        roadmap.build(-1)


# ------------------------------------------------------------------------ shortcut
@settings(deadline=None, max_examples=30)
@given(
    seed=st.integers(0, 2**32 - 1),
    radius_kind=st.sampled_from(RADIUS_KINDS),
    gap=st.sampled_from([0.05, 0.2]),
    n_clutter=st.sampled_from([0, 20]),
    scale=st.sampled_from([1e-3, 1.0, 1000.0]),
)
def test_shortcut_of_a_witness_is_exact_and_never_longer(seed, radius_kind, gap, n_clutter, scale):
    """The witness of a wall world, refined into many collinear and zigzag points, shortcut."""
    world = wall_world(seed % 10_000, radius_kind, 30, gap, n_clutter, scale)
    checker = DiskCollisionChecker(World(world.robot_radius, world.xmax, world.ymax, world.obstacles))
    rng = np.random.default_rng(seed)
    path = [tuple(map(float, world.witness[0]))]
    for a, b in zip(world.witness, world.witness[1:]):
        for t in np.linspace(0.0, 1.0, 6)[1:]:
            path.append((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
    path[-1] = tuple(map(float, world.witness[-1]))
    before = sum(math.dist(a, b) for a, b in zip(path, path[1:]))
    short = shortcut_path(path, checker, rng=rng)
    assert path_type_problems(short) == []
    assert short[0] == path[0] and short[-1] == path[-1]
    assert path_violations(short, world.robot_radius, world.xmax, world.ymax, world.obstacles, world.qI, world.qG) == []
    assert sum(math.dist(a, b) for a, b in zip(short, short[1:])) <= before
    # Collinear vertices were dropped: no interior vertex lies on the line of its neighbours.
    for a, b, c in zip(short, short[1:], short[2:]):
        cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
        assert abs(cross) > 1e-13 * math.dist(a, b) * math.dist(b, c), (a, b, c)


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_shortcut_in_the_planner_reports_both_lengths(algorithm):
    for seed, layout in enumerate(random_layouts(4, seed=10, kinds="forest", solvable=None)):
        world = _World.from_layout(layout)
        plain = _planner(world, algorithm, seed=seed)
        _, p_plain = plain.plan(world.qI, world.qG)
        short = _planner(world, algorithm, seed=seed, shortcut=True)
        _, p = short.plan(world.qI, world.qG)
        if not p_plain:
            assert p == [] and (not world.solvable or algorithm != "shortest")
            continue
        _assert_exact(world, short, p)
        details = short.last_result.details
        assert details["length_before_shortcut"] == plain.last_result.path_length
        assert details["length_after_shortcut"] == short.last_result.path_length <= details["length_before_shortcut"]
        assert short.last_result.path_length >= math.dist(world.qI, world.qG) * (1 - 1e-12)


def test_shortcut_keeps_short_paths_and_a_straight_line():
    world = course_world()
    checker = DiskCollisionChecker(World(world.robot_radius, world.xmax, world.ymax, world.obstacles))
    assert shortcut_path([(1.0, 1.0)], checker) == [(1.0, 1.0)]
    assert shortcut_path([(1.0, 1.0), (2.0, 1.0)], checker) == [(1.0, 1.0), (2.0, 1.0)]
    # Collinear points along a free line collapse to its two ends.
    line = [(1.0, 4.2), (2.0, 4.2), (3.0, 4.2), (5.0, 4.2)]
    assert shortcut_path(line, checker, rng=np.random.default_rng(0)) == [(1.0, 4.2), (5.0, 4.2)]


# ------------------------------------------------------------------------ bad input
@pytest.mark.parametrize("name", ["RRT", "rrtconnect", "astar", "", "prm "])
def test_unknown_algorithm_names_are_refused(name):
    with pytest.raises(ValueError, match="algorithm") as error:
        CircularMobileRobotPathPlanning(0.5, 6, 5, COURSE["obstacles"], algorithm=name)
    assert repr(name) in str(error.value) and "rrt_connect" in str(error.value)


@pytest.mark.parametrize("value", [None, 3, ("rrt",), b"rrt"])
def test_algorithm_must_be_a_string(value):
    with pytest.raises(TypeError, match="algorithm"):
        CircularMobileRobotPathPlanning(0.5, 6, 5, COURSE["obstacles"], algorithm=value)


@pytest.mark.parametrize("value", [None, 1, "yes", 0.0])
def test_shortcut_must_be_a_bool(value):
    with pytest.raises(TypeError, match="shortcut"):
        CircularMobileRobotPathPlanning(0.5, 6, 5, COURSE["obstacles"], shortcut=value)


def test_rrt_connect_refuses_a_bad_domain_radius():
    world = course_world()
    checker = DiskCollisionChecker(World(0.5, 6, 5, world.obstacles))
    with pytest.raises(ValueError, match="domain_radius"):
        rrt_connect(((0.5, 5.5), (0.5, 4.5)), world.qI, world.qG, StraightEdgeCreator(), EuclideanDistanceComputator(), checker, 100, 1e-7, domain_radius=-1.0)


# ----------------------------------------------------------------------- command line
def test_main_runs_each_algorithm_with_shortcut(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "PYTHONPATH")}
    env["MPLBACKEND"] = "Agg"
    for algorithm in ("rrt_connect", "prm"):
        target = tmp_path / f"{algorithm}.png"
        run = subprocess.run([sys.executable, "main.py", "--algorithm", algorithm, "--shortcut", "--save", str(target)], cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
        assert run.returncode == 0, run.stderr
        assert "solved" in run.stdout and target.read_bytes().startswith(b"\x89PNG")
    run = subprocess.run([sys.executable, "main.py", "--algorithm", "bogus"], cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
    assert run.returncode == 2 and "unknown algorithm 'bogus'" in run.stderr
