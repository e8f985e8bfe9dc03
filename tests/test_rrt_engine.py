"""The batched RRT engine gives the one-at-a-time RRT's result.

rrt_engine.extend_batch claims the tree it builds has the vertex positions and parent
links of running the samples one by one (vertex ids may be numbered differently within a
batch), so the planner is the book's RRT whatever the batch size. Positions agree up to
rounding: one at a time, a point on an edge split earlier in the batch is computed on
the piece, in a batch on the whole edge, which is the same point but not always the same
last bit. These tests run both on the same random worlds and seeds and compare the
iteration counts, the trees as sorted (position, parent position) pairs to 1e-9, and
the paths; the paths are also checked by the independent exact checker.
"""

import math

import numpy as np
import pytest

from diskplan.sampling import single_tree as planning
from exact_checker import path_violations
from diskplan.path_planning import CircularMobileRobotPathPlanning


def _random_world(seed, count, size):
    rng = np.random.default_rng(seed)
    r = 0.3
    obstacles = []
    while len(obstacles) < count:
        x, y = rng.uniform(0, size, 2)
        rad = rng.uniform(0.2, 0.04 * size + 0.2)
        # keep the corners (start and goal) clear
        if math.hypot(x - 1, y - 1) > rad + r + 0.1 and math.hypot(x - size + 1, y - size + 1) > rad + r + 0.1:
            obstacles.append((float(x), float(y), float(rad)))
    return r, size, obstacles, (1.0, 1.0), (size - 1.0, size - 1.0)


def _edges(tree):
    """The tree as (child x, child y, parent x, parent y) rows, sorted."""
    xy = tree.vertices
    rows = np.array([xy[v].tolist() + xy[u].tolist() for u, v in tree.get_edges()]).reshape(-1, 4)
    return rows[np.lexsort(rows.T[::-1])]


def _same_tree(a, b):
    ea, eb = _edges(a), _edges(b)
    return ea.shape == eb.shape and np.allclose(ea, eb, rtol=0.0, atol=1e-9)


def _same_path(p, q):
    return len(p) == len(q) and (not p or (p[0] == q[0] and p[-1] == q[-1] and np.allclose(p, q, rtol=0.0, atol=1e-9)))


def _plan(monkeypatch, sequential_below, world, seed, iterations):
    monkeypatch.setattr(planning, "_SEQUENTIAL_BELOW", sequential_below)
    r, size, obstacles, qI, qG = world
    planner = CircularMobileRobotPathPlanning(r, size, size, obstacles, seed=seed, max_iterations=iterations, time_limit=None)
    G, p = planner.plan(qI, qG)
    return G, p, planner.last_result


def _grow(monkeypatch, sequential_below, world, seed, iterations):
    """planning.rrt alone, without the planner's exact decision first: on a world without
    a path the tree then grows to the iteration limit."""
    monkeypatch.setattr(planning, "_SEQUENTIAL_BELOW", sequential_below)
    r, size, obstacles, qI, qG = world
    planner = CircularMobileRobotPathPlanning(r, size, size, obstacles, seed=seed, max_iterations=iterations, time_limit=None)
    tree, root, goal, result = planning.rrt(
        planner.cspace, qI, qG, planner.edge_creator, planner.distance_computator, planner.collision_checker,
        pG=planner.pr, numIt=iterations, tol=planner.tol, rng=np.random.default_rng(seed), time_limit=None,
    )
    return tree, (tree.get_path(root, goal) if goal is not None else []), result


@pytest.mark.parametrize("world_seed, count, size", [(0, 10, 10.0), (1, 60, 20.0), (2, 150, 30.0), (3, 0, 8.0)])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_batches_build_the_sequential_tree(monkeypatch, world_seed, count, size, seed):
    world = _random_world(world_seed, count, size)
    iterations = 1500
    G_seq, p_seq, r_seq = _plan(monkeypatch, 10**9, world, seed, iterations)
    G_bat, p_bat, r_bat = _plan(monkeypatch, 0, world, seed, iterations)
    assert r_seq.iterations == r_bat.iterations and r_seq.solved == r_bat.solved
    assert G_seq.num_vertices() == G_bat.num_vertices()
    assert _same_tree(G_seq, G_bat)
    assert _same_path(p_seq, p_bat)
    r, size, obstacles, qI, qG = world
    if p_bat:
        assert not path_violations(p_bat, r, size, size, obstacles, qI, qG)


def test_large_trees_use_the_grid_index_and_still_agree(monkeypatch):
    # Enough iterations for thousands of edges: the swath index and its far-query search run.
    world = _random_world(4, 40, 25.0)
    r, size, obstacles, qI, _ = world
    unreachable_goal = (size - 1.0, size - 1.0)
    # Seal the goal in a ring of overlapping disks so the tree keeps growing.
    ring = [(unreachable_goal[0] + 1.2 * math.cos(a), unreachable_goal[1] + 1.2 * math.sin(a), 0.35) for a in np.linspace(0, 2 * math.pi, 16, endpoint=False)]
    world = (r, size, [o for o in obstacles if math.hypot(o[0] - unreachable_goal[0], o[1] - unreachable_goal[1]) > 2.5] + ring, qI, unreachable_goal)
    G_seq, p_seq, r_seq = _grow(monkeypatch, 10**9, world, 7, 3000)
    G_bat, p_bat, r_bat = _grow(monkeypatch, 0, world, 7, 3000)
    assert p_seq == p_bat == []
    assert G_bat.num_edges() > G_bat.SWATH_GRID_THRESHOLD
    assert _same_tree(G_seq, G_bat)
