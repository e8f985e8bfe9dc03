"""Graphs and trees of planar configurations with straight edges.

Vertices and edges live in preallocated numpy arrays that double when full, so a tree
of 10^5 vertices costs a few arrays rather than 10^5 Python objects, and the questions a
planner asks every iteration (nearest vertex, nearest point of the swath) are one
vectorised pass, or a grid lookup when the graph is large. ``Edge`` objects are built
only on request (:meth:`Graph.get_edge`), for users and for drawing.
"""

from __future__ import annotations

import importlib.util
import itertools
import math
import os
import sys
from typing import Any, Iterator, Sequence

import numpy as np

from edge import EdgeStraight
from geometry import grid_cells_on_segment

__all__ = ["Graph", "Tree", "GraphCC", "SwathNearest", "frontiers"]


def _load_frontiers():
    """This project's ``queue.py``, even when the standard library's ``queue`` came first.

    With the project root first on ``sys.path``, ``import queue`` finds the project's file
    and that module is used as is. If the standard module was imported earlier (IPython,
    Jupyter, threads), ``sys.modules["queue"]`` is the standard one, so the project's file
    is loaded by path under a private name instead.
    """
    loaded = sys.modules.get("queue")
    if loaded is not None and hasattr(loaded, "QueueAstar"):
        return loaded
    cached = sys.modules.get("_motion_planning_queue")
    if cached is not None:
        return cached
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "queue.py")
    spec = importlib.util.spec_from_file_location("_motion_planning_queue", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules["_motion_planning_queue"] = module
    spec.loader.exec_module(module)
    return module


#: the project's search frontiers (``QueueBFS``, ``QueueDFS``, ``QueueAstar``)
frontiers = _load_frontiers()


class SwathNearest:
    """Where the nearest point of a graph's swath is.

    Attributes:
        point: (2,) array, the nearest point.
        distance: its distance to the query point.
        vertex: the vertex id if the nearest point is a vertex, else -1.
        edge: ``(u, v)`` of the edge whose interior holds the point, else None.
        t: the point's parameter on that edge, from u (t = 0) to v (t = 1).
    """

    __slots__ = ("point", "distance", "vertex", "edge", "t")

    def __init__(self, point: np.ndarray, distance: float, vertex: int, edge: tuple[int, int] | None, t: float):
        self.point = point
        self.distance = distance
        self.vertex = vertex
        self.edge = edge
        self.t = t

    def __repr__(self) -> str:
        return f"SwathNearest(point={self.point.tolist()}, distance={self.distance}, vertex={self.vertex}, edge={self.edge}, t={self.t})"


class Graph:
    """An undirected graph whose vertices are points in the plane and whose edges are straight.

    Args:
        edge_creator: makes the ``Edge`` objects that :meth:`get_edge` returns; any object
            with ``make_edge(s1, s2)``. Defaults to straight edges.
        bounds: ``((xmin, xmax), (ymin, ymax))`` holding every vertex, if known. It lets a
            large graph answer swath queries from a grid instead of a full scan.
        capacity: initial number of vertex and edge slots (they grow by doubling).

    Vertex ids are 0, 1, 2, ... in insertion order. Edge geometry is kept per edge slot
    in arrays (``origin``, ``destination``), so every swath query is vectorised.
    """

    #: below this many edges, swath queries scan all edges (a numpy pass is cheap then)
    SWATH_GRID_THRESHOLD = 2048

    def __init__(self, edge_creator: Any = None, bounds: Sequence[Sequence[float]] | None = None, capacity: int = 64):
        capacity = max(int(capacity), 4)
        self.edge_creator = edge_creator
        self.bounds = None if bounds is None else ((float(bounds[0][0]), float(bounds[0][1])), (float(bounds[1][0]), float(bounds[1][1])))
        self._xy = np.empty((capacity, 2))
        self._n = 0
        self._eu = np.empty(capacity, dtype=np.int64)
        self._ev = np.empty(capacity, dtype=np.int64)
        self._ea = np.empty((capacity, 2))
        self._eb = np.empty((capacity, 2))
        self._m = 0
        self._swath_grid: _SwathGrid | None = None
        self._adj: list[dict[int, int]] = []  # vertex -> {neighbour: edge slot}

    # --------------------------------------------------------------- vertices
    @property
    def vertices(self) -> np.ndarray:
        """(n, 2) array of vertex positions (a view: do not modify)."""
        return self._xy[: self._n]

    def __len__(self) -> int:
        return self._n

    def num_vertices(self) -> int:
        """Number of vertices."""
        return self._n

    def num_edges(self) -> int:
        """Number of edges."""
        return self._m

    def get_vertex(self, vid: int) -> tuple[float, float]:
        """Position of vertex ``vid`` as a tuple of floats."""
        if not 0 <= vid < self._n:
            raise KeyError(f"no vertex {vid}")
        return (float(self._xy[vid, 0]), float(self._xy[vid, 1]))

    def add_vertex(self, state: Sequence[float]) -> int:
        """Add a vertex at ``state`` (its first two entries); return its id."""
        if self._n == len(self._xy):
            self._xy = _grown(self._xy)
            self._grow_vertex_arrays()
        vid = self._n
        self._xy[vid, 0] = state[0]
        self._xy[vid, 1] = state[1]
        self._n += 1
        self._on_vertex_added(vid)
        return vid

    def _grow_vertex_arrays(self) -> None:
        """Hook: subclasses grow their own per-vertex arrays with ``_xy``."""

    def _on_vertex_added(self, vid: int) -> None:
        self._adj.append({})

    # ------------------------------------------------------------------ edges
    @property
    def edge_origins(self) -> np.ndarray:
        """(m, 2) array: first endpoint of every edge (a view)."""
        return self._ea[: self._m]

    @property
    def edge_destinations(self) -> np.ndarray:
        """(m, 2) array: second endpoint of every edge (a view)."""
        return self._eb[: self._m]

    def get_edges(self) -> list[tuple[int, int]]:
        """Every edge as ``(u, v)``, in slot order."""
        return list(zip(self._eu[: self._m].tolist(), self._ev[: self._m].tolist()))

    @property
    def edges(self) -> dict[tuple[int, int], Any]:
        """``{(u, v): Edge}`` for every edge (built on each access; for users, not loops)."""
        return {(u, v): self.get_edge(u, v) for u, v in self.get_edges()}

    def get_edge(self, u: int, v: int) -> Any:
        """The ``Edge`` object from vertex u to vertex v (made by the edge creator)."""
        self._slot(u, v)
        s1, s2 = self._xy[u].copy(), self._xy[v].copy()
        if self.edge_creator is not None:
            return self.edge_creator.make_edge(s1, s2)
        return EdgeStraight(s1, s2)

    def get_edge_cost(self, u: int, v: int) -> float:
        """Length of the edge between u and v."""
        self._slot(u, v)
        return float(math.dist(self._xy[u], self._xy[v]))

    def has_edge(self, u: int, v: int) -> bool:
        """Whether an edge joins u and v."""
        try:
            self._slot(u, v)
        except KeyError:
            return False
        return True

    def add_edge(self, u: int, v: int, edge: Any = None) -> None:
        """Join vertices u and v by a straight edge.

        ``edge`` is accepted for compatibility with the course's graphs and is not
        stored: the geometry is the straight segment between the two vertices.
        """
        self._check_vertex(u)
        self._check_vertex(v)
        if u == v:
            raise ValueError(f"an edge needs two different vertices, got {u} twice")
        if v in self._adj[u]:
            raise ValueError(f"vertices {u} and {v} are already joined")
        slot = self._append_edge_slot(u, v)
        self._adj[u][v] = slot
        self._adj[v][u] = slot

    def _check_vertex(self, vid: int) -> None:
        if not 0 <= vid < self._n:
            raise KeyError(f"no vertex {vid}")

    def _append_edge_slot(self, u: int, v: int) -> int:
        if self._m == len(self._eu):
            self._eu = _grown(self._eu)
            self._ev = _grown(self._ev)
            self._ea = _grown(self._ea)
            self._eb = _grown(self._eb)
        slot = self._m
        self._eu[slot] = u
        self._ev[slot] = v
        self._ea[slot] = self._xy[u]
        self._eb[slot] = self._xy[v]
        self._m += 1
        if self._swath_grid is not None:
            self._swath_grid.insert(slot, self._ea[slot], self._eb[slot])
        return slot

    def _slot(self, u: int, v: int) -> int:
        """Slot of the edge joining u and v; KeyError if there is none."""
        try:
            return self._adj[u][v]
        except (IndexError, KeyError):
            raise KeyError(f"no edge between {u} and {v}") from None

    def remove_edge(self, u: int, v: int) -> None:
        """Remove the edge between u and v (KeyError if absent)."""
        slot = self._slot(u, v)
        del self._adj[u][v]
        del self._adj[v][u]
        moved = self._remove_edge_slot(slot)
        if moved is not None:
            a, b = moved
            self._adj[a][b] = slot
            self._adj[b][a] = slot

    def _remove_edge_slot(self, slot: int) -> tuple[int, int] | None:
        """Free ``slot`` by moving the last edge into it; return that edge's (u, v), if moved."""
        last = self._m - 1
        moved = None
        if slot != last:
            self._eu[slot] = self._eu[last]
            self._ev[slot] = self._ev[last]
            self._ea[slot] = self._ea[last]
            self._eb[slot] = self._eb[last]
            moved = (int(self._eu[slot]), int(self._ev[slot]))
        self._m -= 1
        self._swath_grid = None  # slots moved: the grid is rebuilt on demand
        return moved

    def split_edge(self, u: int, v: int, t: float) -> int:
        """Insert a vertex at parameter t in (0, 1) of edge u-v (t = 0 at u); return its id.

        The edge u-v is replaced by u-w and w-v.
        """
        slot = self._slot(u, v)
        w = self._split_slot(slot, u, t)
        del self._adj[u][v]
        del self._adj[v][u]
        self._adj[v][w] = slot
        self._adj[w][v] = slot
        new_slot = self._m - 1
        self._adj[u][w] = new_slot
        self._adj[w][u] = new_slot
        return w

    def _split_slot(self, slot: int, u: int, t: float) -> int:
        """Cut the edge in ``slot`` at parameter t measured from its end ``u``.

        The slot keeps the part away from u (so a tree's child keeps its slot) and a new
        slot holds the part from u to the new vertex w. Returns w.
        """
        if not 0.0 < t < 1.0:
            raise ValueError(f"split parameter must lie in (0, 1), got {t!r}")
        a, b = int(self._eu[slot]), int(self._ev[slot])
        other = b if u == a else a
        point = self._xy[u] + t * (self._xy[other] - self._xy[u])
        w = self.add_vertex(point)
        # The slot becomes w-other (its grid cells still cover it: a sub-segment).
        if u == a:
            self._eu[slot] = w
            self._ea[slot] = point
        else:
            self._ev[slot] = w
            self._eb[slot] = point
        self._append_edge_slot(u, w)
        return w

    def neighbors(self, vid: int) -> list[int]:
        """Ids of the vertices joined to ``vid``."""
        self._check_vertex(vid)
        return list(self._adj[vid])

    # ---------------------------------------------------------------- nearest
    def nearest_vertex(self, q: Sequence[float]) -> tuple[int, float]:
        """Id of the vertex nearest to q (Euclidean) and its distance; (-1, inf) if empty."""
        if self._n == 0:
            return -1, math.inf
        diff = self._xy[: self._n] - np.asarray(q, dtype=float)[:2]
        dist_sq = np.einsum("ij,ij->i", diff, diff)
        vid = int(np.argmin(dist_sq))
        return vid, math.sqrt(float(dist_sq[vid]))

    def k_nearest_vertices(self, q: Sequence[float], k: int) -> np.ndarray:
        """Ids of the (at most) k vertices nearest to q, nearest first."""
        if self._n == 0 or k <= 0:
            return np.empty(0, dtype=np.int64)
        diff = self._xy[: self._n] - np.asarray(q, dtype=float)[:2]
        dist_sq = np.einsum("ij,ij->i", diff, diff)
        k = min(k, self._n)
        idx = np.argpartition(dist_sq, k - 1)[:k] if k < self._n else np.arange(self._n)
        return idx[np.lexsort((idx, dist_sq[idx]))]

    def nearest_in_swath(self, q: Sequence[float], tol: float = 0.0) -> SwathNearest:
        """The nearest point to q of the swath: every vertex and every point of every edge.

        A nearest point within ``tol`` (a length) of an edge's endpoint is reported as that
        endpoint, so splitting never makes edges shorter than ``tol``. Exact: edges are
        scanned in one vectorised pass, or, for large graphs with known bounds, only those
        in grid cells near q (with an exact stopping rule).

        Returns a :class:`SwathNearest`; on an empty graph its vertex is -1 and distance inf.
        """
        qx, qy = float(q[0]), float(q[1])
        if self._m == 0:
            vid, dist = self.nearest_vertex((qx, qy))
            point = self._xy[vid].copy() if vid >= 0 else np.array([qx, qy])
            return SwathNearest(point, dist, vid, None, 0.0)
        slot, t, dist_sq = self._nearest_slot(qx, qy)
        a = self._ea[slot]
        b = self._eb[slot]
        length = math.hypot(b[0] - a[0], b[1] - a[1])
        if t * length <= tol:
            return SwathNearest(a.copy(), math.sqrt(dist_sq), int(self._eu[slot]), None, 0.0)
        if (1.0 - t) * length <= tol:
            return SwathNearest(b.copy(), math.sqrt(dist_sq), int(self._ev[slot]), None, 1.0)
        point = a + t * (b - a)
        return SwathNearest(point, math.sqrt(dist_sq), -1, (int(self._eu[slot]), int(self._ev[slot])), t)

    def _nearest_slot(self, qx: float, qy: float) -> tuple[int, float, float]:
        """(slot, t, squared distance) of the edge nearest to (qx, qy); edges must exist."""
        if self._m >= self.SWATH_GRID_THRESHOLD and self.bounds is not None:
            grid = self._swath_grid
            if grid is None or self._m > 2 * grid.built_for:
                grid = self._swath_grid = _SwathGrid(self)
            found = grid.nearest(qx, qy)
            if found is not None:
                return found
        return _nearest_among(self._ea[: self._m], self._eb[: self._m], qx, qy, None)

    def get_nearest(self, state: Sequence[float], distance_computator: Any = None, tol: float = 1e-3) -> int:
        """Course interface: the vertex at the nearest point of the swath to ``state``.

        If that point lies inside an edge (farther than ``tol`` from its ends), the edge
        is split there and the new vertex's id is returned. The swath is Euclidean;
        ``distance_computator`` is accepted for compatibility and not used.
        """
        nearest = self.nearest_in_swath(state, tol)
        if nearest.edge is None:
            return nearest.vertex
        u, v = nearest.edge
        return self.split_edge(u, v, nearest.t)

    # ------------------------------------------------------------------ paths
    def get_vertex_path(self, root: int, goal: int, frontier: str = "astar") -> list[int]:
        """Vertex ids of a path from root to goal; [] if they are not connected.

        ``frontier`` names the search of :mod:`queue`: ``"astar"`` (shortest by edge
        length, Euclidean heuristic), ``"bfs"`` (fewest edges) or ``"dfs"``.
        """
        self._check_vertex(root)
        self._check_vertex(goal)
        goal_xy = self._xy[goal]
        xy = self._xy

        def heuristic(vid: int) -> float:
            return math.hypot(xy[vid, 0] - goal_xy[0], xy[vid, 1] - goal_xy[1])

        queue = frontiers.get_frontier(frontier, heuristic)
        queue.insert(root, None, 0.0)
        while not queue.is_empty():
            vid = queue.pop()
            if vid == goal:
                return queue.get_path(goal)
            base = queue.costs[vid]
            for nbr in self._adj[vid]:
                step = math.hypot(xy[nbr, 0] - xy[vid, 0], xy[nbr, 1] - xy[vid, 1])
                queue.insert(nbr, vid, base + step)
        return []

    def get_path(self, root: int, goal: int) -> list[tuple[float, float]]:
        """Positions along a shortest path from root to goal (vertex sequence); [] if none."""
        return [self.get_vertex(vid) for vid in self.get_vertex_path(root, goal)]

    # ---------------------------------------------------------------- drawing
    def draw(self, ax: Any, vertex_color: str = "k", edge_color: str = "k", vertex_size: float = 4.0, linewidth: float = 0.6, alpha: float = 1.0, label: str | None = None, zorder: float = 1.0) -> None:
        """Draw every edge and vertex on a matplotlib axis: one collection for the edges.

        One ``LineCollection`` and one scatter, however large the graph, so drawing 10^5
        edges takes well under a second or two.
        """
        from matplotlib.collections import LineCollection

        if self._m:
            segments = np.stack((self._ea[: self._m], self._eb[: self._m]), axis=1)
            ax.add_collection(LineCollection(segments, colors=edge_color, linewidths=linewidth, alpha=alpha, zorder=zorder, label=label))
            label = None
        if self._n and vertex_size > 0:
            xy = self._xy[: self._n]
            ax.scatter(xy[:, 0], xy[:, 1], s=vertex_size, c=vertex_color, alpha=alpha, zorder=zorder, label=label, linewidths=0)
        ax.autoscale_view()


class Tree(Graph):
    """A graph in which every vertex but the root has exactly one parent.

    Edges point from parent to child; the path from the root to any vertex follows
    parents back, without a search. The hot loop of a planner touches only arrays here.
    """

    def __init__(self, edge_creator: Any = None, bounds: Sequence[Sequence[float]] | None = None, capacity: int = 64):
        super().__init__(edge_creator, bounds, capacity)
        self._parent = np.full(len(self._xy), -1, dtype=np.int64)
        self._child_slot = np.full(len(self._xy), -1, dtype=np.int64)

    def _grow_vertex_arrays(self) -> None:
        self._parent = _grown(self._parent, fill=-1)
        self._child_slot = _grown(self._child_slot, fill=-1)

    def _on_vertex_added(self, vid: int) -> None:
        self._parent[vid] = -1
        self._child_slot[vid] = -1

    def get_parent(self, vid: int) -> int:
        """The parent's id, or -1 for a root."""
        self._check_vertex(vid)
        return int(self._parent[vid])

    def _slot(self, u: int, v: int) -> int:
        if 0 <= v < self._n and self._parent[v] == u:
            return int(self._child_slot[v])
        if 0 <= u < self._n and self._parent[u] == v:
            return int(self._child_slot[u])
        raise KeyError(f"no edge between {u} and {v}")

    def add_edge(self, u: int, v: int, edge: Any = None) -> None:
        """Make u the parent of v (v must have no parent yet)."""
        self._check_vertex(u)
        self._check_vertex(v)
        if self._parent[v] != -1:
            raise ValueError(f"vertex {v} already has parent {int(self._parent[v])}")
        if u == v:
            raise ValueError(f"a vertex cannot be its own parent ({u})")
        self._parent[v] = u
        self._child_slot[v] = self._append_edge_slot(u, v)

    def add_child(self, parent: int, state: Sequence[float]) -> int:
        """Add a vertex at ``state`` with the given parent; return its id."""
        vid = self.add_vertex(state)
        self.add_edge(parent, vid)
        return vid

    def remove_edge(self, u: int, v: int) -> None:
        slot = self._slot(u, v)
        child = int(self._ev[slot])
        self._parent[child] = -1
        self._child_slot[child] = -1
        moved = self._remove_edge_slot(slot)
        if moved is not None:
            self._child_slot[moved[1]] = slot

    def split_edge(self, u: int, v: int, t: float) -> int:
        """Insert a vertex w at parameter t of edge u-v (from u); parent links become u-w-v."""
        slot = self._slot(u, v)
        parent, child = int(self._eu[slot]), int(self._ev[slot])
        # Slots are stored parent -> child; measure t from the parent.
        w = self._split_slot(slot, parent, t if parent == u else 1.0 - t)
        self._parent[w] = parent
        self._child_slot[w] = self._m - 1
        self._parent[child] = w
        return w

    def neighbors(self, vid: int) -> list[int]:
        self._check_vertex(vid)
        children = np.flatnonzero(self._parent[: self._n] == vid).tolist()
        parent = int(self._parent[vid])
        return ([parent] if parent >= 0 else []) + children

    def get_vertex_path(self, root: int, goal: int, frontier: str = "astar") -> list[int]:
        """Vertex ids from root to goal following parents; [] if root is not an ancestor."""
        self._check_vertex(root)
        self._check_vertex(goal)
        path = [goal]
        vid = goal
        while vid != root:
            vid = int(self._parent[vid])
            if vid < 0:
                return []
            path.append(vid)
        path.reverse()
        return path


class GraphCC(Graph):
    """A graph that keeps track of its connected components (for roadmaps such as PRM).

    Components are kept with union-find while edges are only added; removing an edge
    marks them stale and they are recomputed by a search on the next question.
    """

    def __init__(self, edge_creator: Any = None, bounds: Sequence[Sequence[float]] | None = None, capacity: int = 64):
        super().__init__(edge_creator, bounds, capacity)
        self._uf = np.arange(len(self._xy), dtype=np.int64)
        self._stale = False

    def _grow_vertex_arrays(self) -> None:
        old = len(self._uf)
        self._uf = _grown(self._uf)
        self._uf[old:] = np.arange(old, len(self._uf))

    def _on_vertex_added(self, vid: int) -> None:
        super()._on_vertex_added(vid)
        self._uf[vid] = vid

    def _find(self, vid: int) -> int:
        uf = self._uf
        root = vid
        while uf[root] != root:
            root = uf[root]
        while uf[vid] != root:  # path compression
            uf[vid], vid = root, uf[vid]
        return int(root)

    def _refresh(self) -> None:
        if not self._stale:
            return
        self._uf[: self._n] = np.arange(self._n)
        for u, v in zip(self._eu[: self._m].tolist(), self._ev[: self._m].tolist()):
            self._union(u, v)
        self._stale = False

    def _union(self, u: int, v: int) -> None:
        ru, rv = self._find(u), self._find(v)
        if ru != rv:
            self._uf[max(ru, rv)] = min(ru, rv)

    def add_edge(self, u: int, v: int, edge: Any = None) -> None:
        super().add_edge(u, v, edge)
        if not self._stale:
            self._union(u, v)

    def remove_edge(self, u: int, v: int) -> None:
        super().remove_edge(u, v)
        self._stale = True

    def split_edge(self, u: int, v: int, t: float) -> int:
        w = super().split_edge(u, v, t)
        if not self._stale:
            self._union(u, w)
        return w

    def get_component(self, vid: int) -> int:
        """A representative id of vid's component (the smallest id in it)."""
        self._check_vertex(vid)
        self._refresh()
        return self._find(vid)

    def is_same_component(self, u: int, v: int) -> bool:
        """Whether u and v are connected."""
        return self.get_component(u) == self.get_component(v)

    def components(self) -> np.ndarray:
        """(n,) array: the component representative of every vertex."""
        self._refresh()
        return np.array([self._find(v) for v in range(self._n)], dtype=np.int64)

    def num_components(self) -> int:
        """Number of connected components."""
        return len(np.unique(self.components())) if self._n else 0


# ----------------------------------------------------------------------------
def _grown(array: np.ndarray, fill: float | int | None = None) -> np.ndarray:
    """A copy of ``array`` with twice as many rows (amortised O(1) appends)."""
    bigger = np.empty((2 * len(array),) + array.shape[1:], dtype=array.dtype)
    bigger[: len(array)] = array
    if fill is not None:
        bigger[len(array) :] = fill
    return bigger


def _nearest_among(ea: np.ndarray, eb: np.ndarray, qx: float, qy: float, slots: np.ndarray | None) -> tuple[int, float, float]:
    """Nearest of the segments ea[i]-eb[i] to (qx, qy): (index or slots[index], t, dist^2)."""
    ax = ea[:, 0]
    ay = ea[:, 1]
    dx = eb[:, 0] - ax
    dy = eb[:, 1] - ay
    wx = qx - ax
    wy = qy - ay
    len_sq = dx * dx + dy * dy
    # Zero-length edges do not occur (the planner never adds them); guard anyway.
    t = (wx * dx + wy * dy) / np.maximum(len_sq, 1e-300)
    np.clip(t, 0.0, 1.0, out=t)
    wx -= t * dx
    wy -= t * dy
    dist_sq = wx * wx + wy * wy
    i = int(np.argmin(dist_sq))
    return (i if slots is None else int(slots[i])), float(t[i]), float(dist_sq[i])


class _SwathGrid:
    """A uniform grid over a graph's bounds; each cell lists the edges that cross it.

    Queries look at rings of cells around the query point, nearest first, and stop as
    soon as the best distance found cannot be beaten by anything outside the rings seen,
    so the answer is exact. Built when the graph is large, rebuilt when its edge count
    doubles (so cells stay small as the graph fills in); edges split later keep their old
    cells, which still cover them.
    """

    MAX_RINGS = 6

    def __init__(self, graph: Graph):
        (xmin, xmax), (ymin, ymax) = graph.bounds
        m = graph._m
        width = max(xmax - xmin, 1e-12)
        height = max(ymax - ymin, 1e-12)
        self.cell = max(math.sqrt(width * height / m), 1e-9 * max(width, height))
        self.origin = (xmin, ymin)
        self.nx = max(1, int(math.ceil(width / self.cell)))
        self.ny = max(1, int(math.ceil(height / self.cell)))
        self.cells: list[list[int]] = [[] for _ in range(self.nx * self.ny)]
        self.graph = graph
        self.built_for = m
        for slot in range(m):
            self.insert(slot, graph._ea[slot], graph._eb[slot])

    def insert(self, slot: int, a: np.ndarray, b: np.ndarray) -> None:
        """Register edge ``slot`` (segment a-b) in every cell it crosses."""
        cells = self.cells
        for c in grid_cells_on_segment(a, b, self.origin, self.cell, (self.nx, self.ny)).tolist():
            cells[c].append(slot)

    def nearest(self, qx: float, qy: float) -> tuple[int, float, float] | None:
        """(slot, t, dist^2) of the nearest edge, or None to ask for a full scan."""
        x0, y0 = self.origin
        h = self.cell
        ci = min(max(int((qx - x0) / h), 0), self.nx - 1)
        cj = min(max(int((qy - y0) / h), 0), self.ny - 1)
        best: tuple[int, float, float] | None = None
        ea, eb = self.graph._ea, self.graph._eb
        for k in range(self.MAX_RINGS + 1):
            slots = self._ring(ci, cj, k)
            if slots:
                idx = np.unique(np.fromiter(slots, dtype=np.int64))
                found = _nearest_among(ea[idx], eb[idx], qx, qy, idx)
                if best is None or found[2] < best[2]:
                    best = found
            if best is not None:
                # Anything not yet seen lies outside the (2k+1)^2 block around (ci, cj).
                bound = math.inf
                if ci - k > 0:
                    bound = min(bound, qx - (x0 + (ci - k) * h))
                if ci + k + 1 < self.nx:
                    bound = min(bound, x0 + (ci + k + 1) * h - qx)
                if cj - k > 0:
                    bound = min(bound, qy - (y0 + (cj - k) * h))
                if cj + k + 1 < self.ny:
                    bound = min(bound, y0 + (cj + k + 1) * h - qy)
                if bound == math.inf or (bound > 0 and best[2] <= bound * bound):
                    return best
        return None

    def _ring(self, ci: int, cj: int, k: int) -> list[int]:
        """Edge slots listed in the cells at Chebyshev distance exactly k from (ci, cj)."""
        cells, nx, ny = self.cells, self.nx, self.ny
        if k == 0:
            return cells[cj * nx + ci]
        out: list[int] = []
        i0, i1 = max(ci - k, 0), min(ci + k, nx - 1)
        for j in (cj - k, cj + k):
            if 0 <= j < ny:
                row = j * nx
                for i in range(i0, i1 + 1):
                    out.extend(cells[row + i])
        for i in (ci - k, ci + k):
            if 0 <= i < nx:
                for j in range(max(cj - k + 1, 0), min(cj + k - 1, ny - 1) + 1):
                    out.extend(cells[j * nx + i])
        return out
