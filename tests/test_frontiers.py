"""The project's search frontiers (queue.py, reached as graph.frontiers) and Graph.get_vertex_path.

Orders and costs are compared with searches written here: a BFS, a stack search with
the same "mark when inserted" rule, and Dijkstra.
"""

from __future__ import annotations

import heapq
import math
import os
from collections import deque

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from diskplan.graphs import frontiers
from diskplan.graphs.graph import Graph

seeds = st.integers(0, 2**32 - 1)


def _random_graph(rng, n, p):
    """Undirected adjacency lists (neighbours in increasing order) and positive weights."""
    adjacency = {v: [] for v in range(n)}
    weights = {}
    for u in range(n):
        for v in range(u + 1, n):
            if rng.random() < p:
                adjacency[u].append(v)
                adjacency[v].append(u)
                weights[(u, v)] = weights[(v, u)] = float(rng.integers(1, 20)) / 4
    for v in adjacency:
        adjacency[v].sort()
    return adjacency, weights


def _pop_order(frontier, adjacency, start):
    """Pop everything, inserting each popped element's neighbours in order."""
    frontier.insert(start, None, 0.0)
    order = []
    while not frontier.is_empty():
        x = frontier.pop()
        order.append(x)
        for y in adjacency[x]:
            frontier.insert(y, x, 0.0)
    return order


def _own_order(adjacency, start, last_in_first_out):
    """The order a plain queue (FIFO) or stack (LIFO) search visits the graph in."""
    seen, order, todo = {start}, [], deque([start])
    while todo:
        x = todo.pop() if last_in_first_out else todo.popleft()
        order.append(x)
        for y in adjacency[x]:
            if y not in seen:
                seen.add(y)
                todo.append(y)
    return order


def _own_bfs_order(adjacency, start):
    return _own_order(adjacency, start, last_in_first_out=False)


def _own_stack_order(adjacency, start):
    return _own_order(adjacency, start, last_in_first_out=True)


def _dijkstra(adjacency, weights, start):
    dist = {start: 0.0}
    heap = [(0.0, start)]
    done = set()
    while heap:
        d, x = heapq.heappop(heap)
        if x in done:
            continue
        done.add(x)
        for y in adjacency[x]:
            nd = d + weights[(x, y)]
            if nd < dist.get(y, math.inf):
                dist[y] = nd
                heapq.heappush(heap, (nd, y))
    return dist


def test_bfs_order_hand_case():
    #   0 - 1 - 3
    #   |   |
    #   2 - 4 - 5
    adjacency = {0: [1, 2], 1: [0, 3, 4], 2: [0, 4], 3: [1], 4: [1, 2, 5], 5: [4]}
    q = frontiers.QueueBFS()
    assert _pop_order(q, adjacency, 0) == [0, 1, 2, 3, 4, 5]
    assert q.get_path(5) == [0, 1, 4, 5]
    assert q.get_path(0) == [0]


def test_dfs_order_hand_case():
    adjacency = {0: [1, 2], 1: [0, 3, 4], 2: [0, 4], 3: [1], 4: [1, 2, 5], 5: [4]}
    q = frontiers.QueueDFS()
    # Last in, first out; an element is recorded when first inserted.
    assert _pop_order(q, adjacency, 0) == [0, 2, 4, 5, 1, 3]
    assert q.get_path(5) == [0, 2, 4, 5]


@settings(deadline=None, max_examples=60)
@given(seed=seeds, n=st.integers(1, 25), p=st.floats(0.0, 0.6))
def test_bfs_and_dfs_orders_match_own_searches(seed, n, p):
    adjacency, _ = _random_graph(np.random.default_rng(seed), n, p)
    bfs = frontiers.QueueBFS()
    assert _pop_order(bfs, adjacency, 0) == _own_bfs_order(adjacency, 0)
    dfs = frontiers.QueueDFS()
    assert _pop_order(dfs, adjacency, 0) == _own_stack_order(adjacency, 0)
    # BFS parents give paths with the fewest edges.
    levels = {0: 0}
    for x in _own_bfs_order(adjacency, 0):
        for y in adjacency[x]:
            levels.setdefault(y, levels[x] + 1)
    for x, level in levels.items():
        path = bfs.get_path(x)
        assert len(path) - 1 == level and path[0] == 0 and path[-1] == x
        assert all(b in adjacency[a] for a, b in zip(path, path[1:]))


def _astar(adjacency, weights, start, goal, heuristic):
    q = frontiers.QueueAstar(heuristic)
    q.insert(start, None, 0.0)
    while not q.is_empty():
        x = q.pop()
        if x == goal:
            return q.costs[goal], q.get_path(goal)
        for y in adjacency[x]:
            q.insert(y, x, q.costs[x] + weights[(x, y)])
    return math.inf, []


@settings(deadline=None, max_examples=80)
@given(seed=seeds, n=st.integers(2, 25), p=st.floats(0.05, 0.6), factor=st.sampled_from([0.0, 0.5, 1.0]))
def test_astar_is_optimal_against_dijkstra(seed, n, p, factor):
    rng = np.random.default_rng(seed)
    adjacency, weights = _random_graph(rng, n, p)
    goal = int(rng.integers(n))
    to_goal = _dijkstra(adjacency, weights, goal)
    # factor * (true cost to go) is a consistent heuristic for factor in [0, 1].
    heuristic = lambda x: factor * to_goal.get(x, 0.0)  # noqa: E731
    cost, path = _astar(adjacency, weights, 0, goal, heuristic)
    best = _dijkstra(adjacency, weights, 0).get(goal, math.inf)
    if math.isinf(best):
        assert path == [] and math.isinf(cost)
        return
    assert math.isclose(cost, best, rel_tol=1e-12)
    assert path[0] == 0 and path[-1] == goal
    assert math.isclose(sum(weights[(a, b)] for a, b in zip(path, path[1:])), best, rel_tol=1e-12)


def test_astar_with_an_admissible_heuristic_is_optimal():
    # QueueAstar's docstring: an admissible heuristic (never above the true cost) makes A*
    # return optimal paths. This one is admissible but not consistent.
    #   S -4- A -5- G,   S -1- B -1- A;   true costs to G: S 7, A 5, B 6.
    adjacency = {"S": ["A", "B"], "A": ["S", "B", "G"], "B": ["S", "A"], "G": ["A"]}
    w = {("S", "A"): 4.0, ("S", "B"): 1.0, ("B", "A"): 1.0, ("A", "G"): 5.0}
    weights = {**w, **{(b, a): c for (a, b), c in w.items()}}
    h = {"S": 0.0, "A": 0.0, "B": 5.0, "G": 0.0}
    assert all(h[x] <= _dijkstra(adjacency, weights, "G")[x] for x in h)
    cost, path = _astar(adjacency, weights, "S", "G", h.__getitem__)
    assert cost == 7.0 and path == ["S", "B", "A", "G"]


def test_astar_reinsertion_with_lower_cost():
    q = frontiers.QueueAstar()
    assert q.insert("s", None, 0.0)
    assert q.insert("x", "s", 5.0)
    assert not q.insert("x", "s", 6.0)  # higher: ignored
    assert q.insert("x", "y", 3.0)  # lower: replaces parent and cost
    assert q.parents["x"] == "y" and q.costs["x"] == 3.0
    assert q.pop() == "s"
    assert not q.is_empty()
    assert q.pop() == "x"  # once, at its lower cost; the stale entry at cost 5 is skipped
    assert q.is_empty() and len(q) == 0
    assert not q.insert("x", "s", 3.0)  # expanded, and not cheaper: ignored
    assert q.is_empty()
    assert q.insert("x", "s", 1.0)  # expanded, but cheaper now: reopened
    assert q.parents["x"] == "s" and q.costs["x"] == 1.0
    assert q.pop() == "x" and q.is_empty()
    with pytest.raises(IndexError):
        q.pop()


def test_astar_ties_pop_in_insertion_order():
    q = frontiers.QueueAstar()
    for name in "dcab":
        q.insert(name, None, 1.0)
    assert [q.pop() for _ in range(4)] == list("dcab")


def test_bfs_dfs_insert_once_and_empty_pop():
    for cls in (frontiers.QueueBFS, frontiers.QueueDFS):
        q = cls()
        assert q.is_empty()
        assert q.insert(1, None) and not q.insert(1, None)
        assert len(q) == 1
        q.pop()
        with pytest.raises(IndexError):
            q.pop()


def test_get_frontier_by_name():
    assert isinstance(frontiers.get_frontier("bfs"), frontiers.QueueBFS)
    assert isinstance(frontiers.get_frontier("DFS"), frontiers.QueueDFS)
    assert isinstance(frontiers.get_frontier("astar", lambda x: 0.0), frontiers.QueueAstar)
    assert isinstance(frontiers.get_frontier("A*"), frontiers.QueueAstar)
    with pytest.raises(ValueError, match="unknown frontier 'greedy'"):
        frontiers.get_frontier("greedy")


def _random_geometric_graph(rng, n, radius):
    G = Graph()
    points = rng.uniform(0, 10, size=(n, 2))
    for p in points:
        G.add_vertex(p)
    for u in range(n):
        for v in range(u + 1, n):
            if math.dist(points[u], points[v]) < radius:
                G.add_edge(u, v)
    return G, points


@settings(deadline=None, max_examples=40)
@given(seed=seeds, n=st.integers(2, 40), radius=st.floats(1.0, 5.0))
def test_graph_get_vertex_path_against_own_searches(seed, n, radius):
    rng = np.random.default_rng(seed)
    G, points = _random_geometric_graph(rng, n, radius)
    adjacency = {v: sorted(G.neighbors(v)) for v in range(n)}
    weights = {(u, v): math.dist(points[u], points[v]) for u in adjacency for v in adjacency[u]}
    goal = int(rng.integers(n))
    best = _dijkstra(adjacency, weights, 0).get(goal, math.inf)
    for frontier in ("astar", "bfs", "dfs"):
        path = G.get_vertex_path(0, goal, frontier)
        if math.isinf(best):
            assert path == [] and G.get_path(0, goal) == []
            continue
        assert path[0] == 0 and path[-1] == goal
        assert all(b in adjacency[a] for a, b in zip(path, path[1:]))
        if frontier == "astar":
            assert math.isclose(sum(weights[(a, b)] for a, b in zip(path, path[1:])), best, rel_tol=1e-9)
            assert G.get_path(0, goal) == [G.get_vertex(v) for v in path]
        if frontier == "bfs":
            levels = {0: 0}
            for x in _own_bfs_order(adjacency, 0):
                for y in adjacency[x]:
                    levels.setdefault(y, levels[x] + 1)
            assert len(path) - 1 == levels[goal]


def test_the_course_queue_offers_the_packages_frontiers():
    import queue

    for name in ("Frontier", "QueueBFS", "QueueDFS", "QueueAstar", "get_frontier"):
        assert getattr(queue, name) is getattr(frontiers, name)
    assert hasattr(queue, "Queue") and frontiers.__file__.endswith(os.path.join("graphs", "frontiers.py"))
