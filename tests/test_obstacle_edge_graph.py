"""obstacle.py, edge.py and graph.py: shapes, the C-space obstacle set, edges and graphs.

Every answer is compared with brute force written here (plain projections, BFS over an
edge list) or with tests/exact_checker.py, never with other package code.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib.collections import LineCollection, PathCollection
from matplotlib.figure import Figure

from diskplan.graphs.edge import EdgeStraight
from exact_checker import point_clearance, segment_clearance
from diskplan.graphs.components import GraphCC
from diskplan.graphs.graph import Graph, SwathNearest
from diskplan.graphs.tree import Tree
from diskplan.collision.disk_set import DiskObstacleSet
from diskplan.world.obstacles import CircularObstacle, WorldBoundary2D, construct_cspace_obstacle
from diskplan.world.world import World

seeds = st.integers(0, 2**32 - 1)


def _own_nearest_on_segments(q, ea, eb):
    """(distances (m,), nearest points (m, 2)) from q to each segment ea[i]-eb[i]: own projection."""
    q = np.asarray(q, dtype=float)
    d = eb - ea
    len_sq = np.einsum("ij,ij->i", d, d)
    t = np.where(len_sq > 0, np.einsum("ij,ij->i", q - ea, d) / np.where(len_sq > 0, len_sq, 1.0), 0.0)
    t = np.clip(t, 0.0, 1.0)
    points = ea + t[:, None] * d
    return np.hypot(points[:, 0] - q[0], points[:, 1] - q[1]), points


# ------------------------------------------------------------------------ shapes
def test_circular_obstacle_is_closed():
    o = CircularObstacle(1, 2, 0.5)
    assert (o.x, o.y, o.r) == (1.0, 2.0, 0.5)
    assert o.contain((1.0, 2.0)) and o.contain((1.5, 2.0)) and o.contain((1.0, 1.5, 0.3))
    assert not o.contain((1.5000001, 2.0))


def test_circular_obstacle_boundary_points_lie_on_the_circle():
    o = CircularObstacle(-3.0, 4.0, 2.0)
    boundary = o.get_boundary()
    assert len(boundary) == 65 and boundary[0] == boundary[-1]
    for x, y in boundary:
        assert math.isclose(math.hypot(x + 3.0, y - 4.0), 2.0, rel_tol=1e-12)
    assert len(o.get_boundary(8)) == 9


def test_cspace_obstacle_grows_by_the_robot_radius():
    grown = construct_cspace_obstacle(CircularObstacle(1, 1, 0.5), 0.25)
    assert (grown.x, grown.y, grown.r) == (1.0, 1.0, 0.75)


def test_world_boundary_contains_the_outside_only():
    wall = WorldBoundary2D((0.5, 5.5), (0.5, 4.5))
    assert not wall.contain((0.5, 0.5)) and not wall.contain((5.5, 4.5)) and not wall.contain((3, 3))
    assert wall.contain((0.4999, 3)) and wall.contain((3, 4.5001))
    assert wall.get_boundary()[0] == wall.get_boundary()[-1]


# ------------------------------------------------------------- DiskObstacleSet
def _random_disks(rng, n, box=10.0):
    """n disks, centres up to 20 % beyond [0, box]^2, radii 0.05..1."""
    xy = rng.uniform(-0.2 * box, 1.2 * box, size=(n, 2))
    radii = np.exp(rng.uniform(math.log(0.05), math.log(1.0), size=n))
    return [(float(x), float(y), float(r)) for (x, y), r in zip(xy, radii)]


def _free_point(rng, r, obstacles, box=10.0, margin=1e-6):
    for _ in range(10_000):
        q = (float(rng.uniform(r, box - r)), float(rng.uniform(r, box - r)))
        if point_clearance(q, r, obstacles) > margin:
            return q
    return None


def _obstacle_set(obstacles, r, padding=0.0, box=10.0):
    return DiskObstacleSet.from_world(World(r, box, box, np.array(obstacles, dtype=float).reshape(-1, 3)), padding)


@settings(deadline=None, max_examples=40)
@given(seed=seeds, n=st.sampled_from([0, 1, 5, 30, 48, 49, 120, 200]), r=st.sampled_from([0.0, 1e-9, 0.2]))
def test_segment_free_matches_the_exact_checker(seed, n, r):
    rng = np.random.default_rng(seed)
    obstacles = _random_disks(rng, n)
    ds = _obstacle_set(obstacles, r)
    for _ in range(60):
        a = tuple(rng.uniform(r, 10 - r, 2).tolist())
        # Short, long and axis-parallel segments.
        kind = rng.integers(3)
        b = tuple(rng.uniform(r, 10 - r, 2).tolist()) if kind == 0 else (
            (a[0] + float(rng.normal(0, 0.5)), a[1]) if kind == 1 else (a[0] + float(rng.normal(0, 0.3)), a[1] + float(rng.normal(0, 0.3)))
        )
        # Segment queries are for segments in the C-space box (the set's documented domain).
        b = (min(max(b[0], r), 10 - r), min(max(b[1], r), 10 - r))
        clearance = segment_clearance(a, b, r, obstacles)
        if abs(clearance) < 1e-9:
            continue  # a numerical tie between two exact formulas: either answer is right
        assert ds.segment_free(a, b) == (clearance > 0), (a, b, clearance)


@pytest.mark.parametrize("extra", [0, 100])  # 100 far-away small disks: the grid is in use
def test_segment_free_exact_ties_count_as_collisions(extra):
    # Obstacles are closed: a segment tangent to a C-space circle, or ending on it, collides.
    far = [(0.5 + 0.09 * k, 9.5, 0.01) for k in range(extra)]
    ds = _obstacle_set([(5.0, 5.0, 1.0)] + far, 0.5)
    assert len(ds) > DiskObstacleSet.GRID_THRESHOLD or extra == 0
    assert not ds.segment_free((3.0, 6.5), (7.0, 6.5))  # tangent at (5, 6.5)
    assert not ds.segment_free((6.5, 9.0), (6.5, 5.0))  # ends on the circle at (6.5, 5)
    assert not ds.segment_free((8.0, 5.0), (6.5, 5.0))
    assert ds.segment_free((3.0, 6.5 + 1e-9), (7.0, 6.5 + 1e-9))
    assert ds.segment_free((8.0, 5.0), (6.5 + 1e-12, 5.0))
    assert ds.first_contact((3.0, 6.5), (7.0, 6.5)) == 0.5
    assert ds.first_contact((8.0, 5.0), (6.5, 5.0)) == 1.0
    assert ds.first_contact((8.0, 5.0), (6.5 + 1e-12, 5.0)) is None


@settings(deadline=None, max_examples=40)
@given(seed=seeds, n=st.sampled_from([0, 3, 30, 60, 200]), r=st.sampled_from([0.0, 0.15]))
def test_first_contact_of_the_set_is_the_first_entry_into_any_disk(seed, n, r):
    rng = np.random.default_rng(seed)
    obstacles = _random_disks(rng, n)
    ds = _obstacle_set(obstacles, r)
    for _ in range(40):
        a = _free_point(rng, r, obstacles)
        if a is None:
            return
        b = tuple(rng.uniform(r, 10 - r, 2).tolist())
        t = ds.first_contact(a, b)
        clearance = segment_clearance(a, b, r, obstacles)
        if abs(clearance) < 1e-9:
            continue
        if clearance > 0:
            assert t is None, (a, b, t)
            continue
        assert t is not None and 0.0 <= t <= 1.0, (a, b, t)
        q = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
        # The contact point is on some C-space circle, and everything before it is free.
        assert abs(point_clearance(q, r, obstacles)) <= 1e-9
        back = max(t - 1e-7, 0.0)
        q_before = (a[0] + back * (b[0] - a[0]), a[1] + back * (b[1] - a[1]))
        assert segment_clearance(a, q_before, r, obstacles) > -1e-12


@settings(deadline=None, max_examples=40)
@given(seed=seeds, n=st.sampled_from([1, 10, 60, 200]), r=st.sampled_from([0.0, 0.1]), padding=st.sampled_from([1e-9, 1e-4, 0.05]))
def test_stopping_parameter_keeps_the_clearance(seed, n, r, padding):
    rng = np.random.default_rng(seed)
    obstacles = _random_disks(rng, n)
    ds = _obstacle_set(obstacles, r, padding)
    for _ in range(40):
        a = _free_point(rng, r, obstacles, margin=2 * padding)
        if a is None:
            return
        b = np.array(rng.uniform(r, 10 - r, 2))
        t = ds.stopping_parameter(np.array(a), b)
        assert 0.0 <= t <= 1.0
        full = segment_clearance(a, tuple(b), r, obstacles)
        if t == 1.0:
            assert full > 0, "the whole segment was allowed but it collides"
            continue
        q_s = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
        # Stopped where the padded disk is entered: the stop keeps about `padding` clearance.
        assert segment_clearance(a, q_s, r, obstacles) > 0
        assert point_clearance(q_s, r, obstacles) >= padding * (1 - 1e-6) - 1e-12
        # ... and only if the motion really comes within `padding` of an obstacle.
        assert full <= padding * (1 + 1e-6) + 1e-12


def test_stopping_parameter_lets_a_goal_inside_the_padding_be_reached():
    ds = _obstacle_set([(5.0, 5.0, 1.0)], 0.5, padding=1e-3)
    goal = np.array([5.0 + 1.5 + 1e-4, 5.0])  # free, but within the padding
    assert ds.stopping_parameter(np.array([9.0, 5.0]), goal) == 1.0
    # Passing through the padding towards a point beyond is stopped at the padded circle.
    t = ds.stopping_parameter(np.array([9.0, 5.0]), np.array([9.0 - 8.0, 5.0 + 1.5 + 2e-4]))
    assert t < 1.0


def test_obstacle_set_drops_only_disks_that_cannot_reach_the_box():
    r, padding = 0.25, 1e-3
    obstacles = [
        (5.0, 5.0, 1.0),  # inside
        (-1.0, 5.0, 1.0),  # reaches x = r (distance 1.25 = 1.0 + r)
        (-1.2, 5.0, 1.0),  # 1.45 > 1.25 + padding from the box: dropped
        (30.0, 30.0, 2.0),  # far away: dropped
        (10.9, 10.9, 1.0),  # near the corner (9.75, 9.75): distance 1.626 > 1.251: dropped
        (10.5, 10.5, 1.0),  # distance 1.06 < 1.25: kept
    ]
    ds = _obstacle_set(obstacles, r, padding)
    assert sorted(ds.source_index.tolist()) == [0, 1, 5]
    assert len(ds) == 3
    for k, i in enumerate(ds.source_index.tolist()):
        assert tuple(ds.centres[k]) == obstacles[i][:2]
        assert math.isclose(ds.radii[k], obstacles[i][2] + r)


@settings(deadline=None, max_examples=25)
@given(seed=seeds, n=st.sampled_from([5, 80, 200]))
def test_point_queries_match_the_checker_and_name_the_callers_index(seed, n):
    rng = np.random.default_rng(seed)
    r = 0.1
    obstacles = [(100.0, 100.0, 1.0)] + _random_disks(rng, n)  # index 0 is dropped
    ds = _obstacle_set(obstacles, r)
    points = rng.uniform(r, 10 - r, size=(300, 2))
    hit = ds.points_in_collision(points)
    assert hit.shape == (300,)
    for q, h in zip(points.tolist(), hit.tolist()):
        assert h == (point_clearance(q, r, obstacles) <= 0)
        k = ds.colliding_obstacle(q)
        if h:
            x, y, ro = obstacles[k]
            assert math.hypot(q[0] - x, q[1] - y) <= ro + r
        else:
            assert k is None


def test_grid_threshold_is_exercised_by_these_tests():
    # The tests above use up to 200 disks in the box; make sure that is beyond the grid threshold.
    ds = _obstacle_set(_random_disks(np.random.default_rng(0), 200), 0.1)
    assert len(ds) > DiskObstacleSet.GRID_THRESHOLD


# ----------------------------------------------------------------------- edges
def test_edge_straight_geometry_and_discretisation():
    e = EdgeStraight((0.0, 0.0), (3.0, 4.0), step_size=0.7)
    assert e.get_length() == 5.0 and e.get_cost() == 5.0
    n = e.get_num_discretized_states()
    assert n == math.ceil(5.0 / 0.7) + 1
    states = e.get_path()
    assert len(states) == n
    assert np.array_equal(states[0], [0.0, 0.0]) and np.array_equal(states[-1], [3.0, 4.0])
    gaps = [math.dist(p, q) for p, q in zip(states, states[1:])]
    assert max(gaps) <= 0.7 + 1e-12
    assert e.get_discretized_state(-1) is None and e.get_discretized_state(n) is None
    point, t = e.get_nearest_point((3.0, 0.0))
    assert math.isclose(t, 9.0 / 25.0) and np.allclose(point, [1.08, 1.44])
    first, second = e.split(0.25)
    assert np.allclose(first.get_destination(), [0.75, 1.0]) and np.allclose(second.get_origin(), [0.75, 1.0])
    assert math.isclose(first.get_length() + second.get_length(), 5.0)
    e.reverse()
    assert np.array_equal(e.get_origin(), [3.0, 4.0]) and np.array_equal(e.get_destination(), [0.0, 0.0])
    with pytest.raises(ValueError, match="step_size"):
        EdgeStraight((0, 0), (1, 1), step_size=0)
    point_edge = EdgeStraight((1.0, 1.0), (1.0, 1.0))
    assert point_edge.get_length() == 0.0 and len(point_edge.get_path()) == 1


# ----------------------------------------------------------------------- graphs
def _check_graph_consistency(G, expected_edges):
    """Slot arrays, adjacency and edge list agree with ``expected_edges`` (a set of frozensets)."""
    edges = G.get_edges()
    assert len(edges) == G.num_edges() == len(expected_edges)
    assert {frozenset(e) for e in edges} == expected_edges
    V = G.vertices
    assert np.array_equal(G.edge_origins, V[[u for u, _ in edges]].reshape(-1, 2))
    assert np.array_equal(G.edge_destinations, V[[v for _, v in edges]].reshape(-1, 2))
    for vid in range(G.num_vertices()):
        expected = {next(iter(e - {vid})) for e in expected_edges if vid in e}
        assert set(G.neighbors(vid)) == expected
    for u, v in edges:
        assert G.has_edge(u, v) and G.has_edge(v, u)


def test_graph_vertices_and_edges():
    G = Graph()
    ids = [G.add_vertex(p) for p in [(0, 0), (1, 0), (1, 1), (0, 1, 2.0)]]
    assert ids == [0, 1, 2, 3] and len(G) == 4 and G.num_vertices() == 4
    assert G.get_vertex(3) == (0.0, 1.0) and all(type(c) is float for c in G.get_vertex(3))
    G.add_edge(0, 1)
    G.add_edge(1, 2)
    G.add_edge(2, 3)
    G.add_edge(3, 0)
    _check_graph_consistency(G, {frozenset(e) for e in [(0, 1), (1, 2), (2, 3), (3, 0)]})
    assert G.get_edge_cost(0, 1) == 1.0
    edge = G.get_edge(2, 3)
    assert np.array_equal(edge.get_origin(), [1.0, 1.0]) and np.array_equal(edge.get_destination(), [0.0, 1.0])
    assert set(G.edges) == set(G.get_edges())
    with pytest.raises(ValueError):
        G.add_edge(1, 1)
    with pytest.raises(ValueError):
        G.add_edge(1, 0)
    with pytest.raises(KeyError):
        G.add_edge(0, 9)
    with pytest.raises(KeyError):
        G.get_vertex(4)
    with pytest.raises(KeyError):
        G.remove_edge(0, 2)
    G.remove_edge(0, 1)  # slot 0: the last edge moves into it
    _check_graph_consistency(G, {frozenset(e) for e in [(1, 2), (2, 3), (3, 0)]})
    w = G.split_edge(3, 0, 0.25)
    assert G.get_vertex(w) == (0.0, 0.75)
    _check_graph_consistency(G, {frozenset(e) for e in [(1, 2), (2, 3), (3, w), (w, 0)]})
    with pytest.raises(ValueError):
        G.split_edge(1, 2, 1.0)


@settings(deadline=None, max_examples=30)
@given(seed=seeds, n=st.integers(1, 300), k=st.integers(0, 12))
def test_nearest_and_k_nearest_vertices_match_brute_force(seed, n, k):
    rng = np.random.default_rng(seed)
    G = Graph()
    points = rng.uniform(0, 10, size=(n, 2)).round(1)  # rounding makes ties
    for p in points:
        G.add_vertex(p)
    for q in rng.uniform(-1, 11, size=(10, 2)):
        d = np.hypot(*(points - q).T)
        vid, dist = G.nearest_vertex(q)
        assert math.isclose(dist, d.min(), rel_tol=1e-12) and math.isclose(d[vid], d.min(), rel_tol=1e-12)
        got = G.k_nearest_vertices(q, k).tolist()
        assert len(got) == min(k, n) and len(set(got)) == len(got)
        if got:
            kth = np.sort(d)[len(got) - 1]
            assert all(d[i] <= kth * (1 + 1e-12) for i in got)
            assert all(d[a] <= d[b] * (1 + 1e-12) for a, b in zip(got, got[1:]))
    assert Graph().nearest_vertex((0, 0)) == (-1, math.inf)


def _random_tree(rng, n, box=10.0, local=0.6):
    """A tree of n vertices in [0, box]^2: most edges short (RRT-like), some long."""
    T = Tree(bounds=((0.0, box), (0.0, box)))
    T.add_vertex(tuple(rng.uniform(0, box, 2)))
    for i in range(1, n):
        parent = int(rng.integers(i))
        if rng.random() < local:
            p = np.clip(T.vertices[parent] + rng.normal(0, 0.05 * box, 2), 0, box)
        else:
            p = rng.uniform(0, box, 2)
        if np.array_equal(p, T.vertices[parent]):
            p = np.clip(p + 1e-3, 0, box)
        T.add_child(parent, p)
    return T


def _check_swath_answer(G, q, answer, tol=0.0):
    """``answer`` (a SwathNearest) is the nearest point of G's swath to q (brute force)."""
    ea, eb = G.edge_origins.copy(), G.edge_destinations.copy()
    if G.num_edges():
        dists, _points = _own_nearest_on_segments(q, ea, eb)
    else:
        dists, _points = np.empty(0), np.empty((0, 2))
    V = G.vertices
    vd = np.hypot(*(V - np.asarray(q, dtype=float)).T)
    best = min(dists.min() if len(dists) else math.inf, vd.min() if len(vd) else math.inf)
    assert isinstance(answer, SwathNearest)
    assert math.isclose(answer.distance, best, rel_tol=1e-9, abs_tol=1e-12), (q, answer, best)
    if answer.edge is None:
        assert np.array_equal(answer.point, V[answer.vertex])
        if tol == 0.0:
            assert math.isclose(math.dist(answer.point, q), best, rel_tol=1e-9, abs_tol=1e-12)
        else:
            assert math.dist(answer.point, q) <= best + tol * (1 + 1e-9)
    else:
        u, v = answer.edge
        assert G.has_edge(u, v) and 0.0 < answer.t < 1.0
        on_edge = V[u] + answer.t * (V[v] - V[u])
        assert np.allclose(answer.point, on_edge, rtol=0, atol=1e-9)
        assert math.isclose(math.dist(answer.point, q), best, rel_tol=1e-9, abs_tol=1e-12)
        # Farther than tol from both ends of its edge.
        length = math.dist(V[u], V[v])
        assert answer.t * length > tol and (1 - answer.t) * length > tol


@settings(deadline=None, max_examples=25)
@given(seed=seeds, n=st.integers(1, 400), tol=st.sampled_from([0.0, 1e-6, 0.05]))
def test_nearest_in_swath_small_trees(seed, n, tol):
    rng = np.random.default_rng(seed)
    T = _random_tree(rng, n)
    for q in rng.uniform(-1, 11, size=(25, 2)):
        _check_swath_answer(T, q, T.nearest_in_swath(q, tol), tol)


def test_nearest_in_swath_includes_isolated_vertices():
    # The swath is every vertex and every point of every edge: a vertex on no edge counts.
    G = Graph()
    G.add_vertex((0.0, 0.0))
    G.add_vertex((1.0, 0.0))
    lonely = G.add_vertex((5.0, 5.0))
    G.add_edge(0, 1)
    answer = G.nearest_in_swath((5.0, 4.9))
    _check_swath_answer(G, (5.0, 4.9), answer)
    assert answer.vertex == lonely


@pytest.mark.parametrize("seed", [0, 1])
def test_nearest_in_swath_large_tree_uses_the_grid_exactly(seed):
    rng = np.random.default_rng(seed)
    n = Graph.SWATH_GRID_THRESHOLD + 700
    T = _random_tree(rng, n)
    assert T.num_edges() >= Graph.SWATH_GRID_THRESHOLD and T.bounds is not None
    queries = np.vstack([rng.uniform(0, 10, size=(150, 2)), rng.uniform(-3, 13, size=(30, 2)), T.vertices[:10] + 1e-9])
    for q in queries:
        _check_swath_answer(T, q, T.nearest_in_swath(q))
    # Splits (edges keep their old cells), then more children (the grid grows), then removals
    # (slots move: the grid must be rebuilt): the answers stay exact.
    for _ in range(200):
        u, v = T.get_edges()[int(rng.integers(T.num_edges()))]
        T.split_edge(u, v, float(rng.uniform(0.05, 0.95)))
    for _ in range(300):
        T.add_child(int(rng.integers(T.num_vertices())), tuple(rng.uniform(0, 10, 2)))
    for q in queries[:80]:
        _check_swath_answer(T, q, T.nearest_in_swath(q, 1e-6), 1e-6)
    for _ in range(50):
        u, v = T.get_edges()[int(rng.integers(T.num_edges()))]
        T.remove_edge(u, v)
    for q in queries[:80]:
        _check_swath_answer(T, q, T.nearest_in_swath(q))


def _swath_distances(G, queries):
    return np.array([G.nearest_in_swath(q).distance for q in queries])


@settings(deadline=None, max_examples=20)
@given(seed=seeds, n=st.integers(2, 200), splits=st.integers(1, 30), big=st.booleans())
def test_tree_split_edge_keeps_parents_and_swath(seed, n, splits, big):
    rng = np.random.default_rng(seed)
    if big:
        n = Graph.SWATH_GRID_THRESHOLD + 50  # the swath grid is in use
    T = _random_tree(rng, n)
    queries = rng.uniform(-1, 11, size=(40, 2))
    before = _swath_distances(T, queries)
    total_length = float(np.hypot(*(T.edge_destinations - T.edge_origins).T).sum())
    for _ in range(splits):
        parents = np.array([T.get_parent(v) for v in range(T.num_vertices())])
        u, v = T.get_edges()[int(rng.integers(T.num_edges()))]  # stored parent -> child
        assert parents[v] == u
        t = float(rng.uniform(0.01, 0.99))
        reverse = bool(rng.integers(2))
        a, b = (v, u) if reverse else (u, v)  # t is measured from the first argument
        w = T.split_edge(a, b, t)
        assert w == T.num_vertices() - 1
        assert np.allclose(T.vertices[w], T.vertices[a] + t * (T.vertices[b] - T.vertices[a]), rtol=0, atol=1e-12)
        assert T.get_parent(w) == u and T.get_parent(v) == w
        after = np.array([T.get_parent(x) for x in range(T.num_vertices() - 1)])
        changed = np.flatnonzero(after != parents)
        assert changed.tolist() == [v]
        path = T.get_vertex_path(0, v)
        assert path[-2:] == [w, v] and path[0] == 0
    # Every edge is stored parent -> child with the right geometry; still a tree on n vertices.
    edges = T.get_edges()
    assert len(edges) == T.num_vertices() - 1
    for u, v in edges:
        assert T.get_parent(v) == u
    assert np.array_equal(T.edge_origins, T.vertices[[u for u, _ in edges]])
    assert np.array_equal(T.edge_destinations, T.vertices[[v for _, v in edges]])
    assert math.isclose(float(np.hypot(*(T.edge_destinations - T.edge_origins).T).sum()), total_length, rel_tol=1e-9)
    assert np.allclose(_swath_distances(T, queries), before, rtol=1e-9, atol=1e-12)


def test_tree_parents_paths_and_removal():
    T = Tree()
    root = T.add_vertex((0.0, 0.0))
    a = T.add_child(root, (1.0, 0.0))
    b = T.add_child(a, (2.0, 0.0))
    c = T.add_child(root, (0.0, 1.0))
    assert [T.get_parent(v) for v in (root, a, b, c)] == [-1, root, a, root]
    assert T.get_vertex_path(root, b) == [root, a, b]
    assert T.get_path(root, b) == [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)]
    assert T.get_vertex_path(c, b) == []  # c is not an ancestor of b
    assert sorted(T.neighbors(a)) == [root, b]
    with pytest.raises(ValueError):
        T.add_edge(c, b)  # b already has a parent
    T.remove_edge(root, a)
    assert T.get_parent(a) == -1 and T.get_vertex_path(root, b) == []
    assert {frozenset(e) for e in T.get_edges()} == {frozenset((a, b)), frozenset((root, c))}
    assert np.array_equal(T.edge_origins, T.vertices[[u for u, _ in T.get_edges()]])


def test_get_nearest_splits_the_edge_at_the_nearest_point():
    T = Tree()
    T.add_vertex((0.0, 0.0))
    T.add_child(0, (4.0, 0.0))
    w = T.get_nearest((1.0, 3.0), tol=1e-3)
    assert w == 2 and T.get_vertex(w) == (1.0, 0.0)
    assert T.get_parent(w) == 0 and T.get_parent(1) == w
    assert T.get_nearest((-5.0, 0.0)) == 0  # an end: no split
    assert T.get_nearest((1.0005, 1.0), tol=1e-3) == w  # within tol of a vertex: that vertex
    assert T.num_vertices() == 3


def _bfs_components(n, edges):
    adjacency = [[] for _ in range(n)]
    for u, v in edges:
        adjacency[u].append(v)
        adjacency[v].append(u)
    label = [-1] * n
    for s in range(n):
        if label[s] >= 0:
            continue
        label[s] = s  # s is the smallest id of its component (scanned in order)
        todo = deque([s])
        while todo:
            x = todo.popleft()
            for y in adjacency[x]:
                if label[y] < 0:
                    label[y] = s
                    todo.append(y)
    return label


@settings(deadline=None, max_examples=30)
@given(seed=seeds, steps=st.integers(1, 120))
def test_graphcc_components_match_bfs(seed, steps):
    rng = np.random.default_rng(seed)
    G = GraphCC()
    for _ in range(3):
        G.add_vertex(tuple(rng.uniform(0, 10, 2)))
    for _ in range(steps):
        op = rng.choice(["vertex", "edge", "edge", "remove", "split"])
        n = G.num_vertices()
        if op == "vertex":
            G.add_vertex(tuple(rng.uniform(0, 10, 2)))
        elif op == "edge":
            u, v = (int(x) for x in rng.integers(n, size=2))
            if u != v and not G.has_edge(u, v):
                G.add_edge(u, v)
        elif op == "remove" and G.num_edges():
            G.remove_edge(*G.get_edges()[int(rng.integers(G.num_edges()))])
        elif op == "split" and G.num_edges():
            G.split_edge(*G.get_edges()[int(rng.integers(G.num_edges()))], float(rng.uniform(0.1, 0.9)))
        if rng.random() < 0.5:  # ask sometimes, so that staleness builds up in between
            label = _bfs_components(G.num_vertices(), G.get_edges())
            assert G.components().tolist() == label
            assert G.num_components() == len(set(label))
            u, v = (int(x) for x in rng.integers(G.num_vertices(), size=2))
            assert G.is_same_component(u, v) == (label[u] == label[v])
            assert G.get_component(u) == label[u]
    label = _bfs_components(G.num_vertices(), G.get_edges())
    assert G.components().tolist() == label


def test_graph_draw_uses_one_line_collection():
    T = _random_tree(np.random.default_rng(3), 500)
    fig = Figure()
    ax = fig.subplots()
    T.draw(ax)
    lines = [c for c in ax.collections if isinstance(c, LineCollection)]
    assert len(lines) == 1 and len(lines[0].get_segments()) == T.num_edges()
    dots = [c for c in ax.collections if isinstance(c, PathCollection)]
    assert len(dots) == 1 and len(dots[0].get_offsets()) == T.num_vertices()
    Graph().draw(fig.subplots())  # an empty graph draws nothing, without error
    import io

    fig.savefig(io.BytesIO(), format="png")
