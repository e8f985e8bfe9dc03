"""Graphs and trees of planar configurations with straight edges.

Vertices and edges live in preallocated numpy arrays that double when full, so a tree
of 10^5 vertices costs a few arrays rather than 10^5 Python objects, and the questions a
planner asks every iteration (nearest vertex, nearest point of the swath) are one
vectorised pass, or a grid lookup (:mod:`swath_index`) when the graph is large.
``Edge`` objects are built only on request (:meth:`Graph.get_edge`), for users and for
drawing.

The module is a little over 800 lines on purpose: the four graph classes (``Graph``,
``Tree``, ``GraphCC``, ``TreePair``) share one array layout and its growth rules, which
one file keeps in one place; the nearest-edge index, a job of its own, is in
:mod:`swath_index`.
"""

from __future__ import annotations

import math
from typing import Any
from collections.abc import Sequence

import numpy as np

from diskplan.graphs.edge import EdgeStraight
from diskplan.graphs.frontiers import get_frontier
from diskplan.geometry.kernels import segment_offset_projection
from diskplan.graphs.swath_index import SwathIndex, nearest_segments

__all__ = ["SwathNearest", "Graph"]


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
    SWATH_GRID_THRESHOLD = 384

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
        self._swath_index: SwathIndex | None = None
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
            self._xy = grown_array(self._xy)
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
            self._eu = grown_array(self._eu)
            self._ev = grown_array(self._ev)
            self._ea = grown_array(self._ea)
            self._eb = grown_array(self._eb)
        slot = self._m
        self._eu[slot] = u
        self._ev[slot] = v
        self._ea[slot] = self._xy[u]
        self._eb[slot] = self._xy[v]
        self._m += 1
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
        self._swath_index = None  # slots moved: the index is rebuilt on demand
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
        vid, vertex_dist = self.nearest_vertex((qx, qy))
        if self._m == 0 or vertex_dist == 0.0:
            point = self._xy[vid].copy() if vid >= 0 else np.array([qx, qy])
            return SwathNearest(point, vertex_dist, vid, None, 0.0)
        slots, ts, dist_sq = self.nearest_edges(np.array([[qx, qy]]))
        slot, t, dist = int(slots[0]), float(ts[0]), math.sqrt(float(dist_sq[0]))
        if vertex_dist < dist:  # a vertex on no edge
            return SwathNearest(self._xy[vid].copy(), vertex_dist, vid, None, 0.0)
        a = self._ea[slot]
        b = self._eb[slot]
        length = math.hypot(b[0] - a[0], b[1] - a[1])
        if t * length <= tol:
            return SwathNearest(a.copy(), dist, int(self._eu[slot]), None, 0.0)
        if (1.0 - t) * length <= tol:
            return SwathNearest(b.copy(), dist, int(self._ev[slot]), None, 1.0)
        point = a + t * (b - a)
        return SwathNearest(point, dist, -1, (int(self._eu[slot]), int(self._ev[slot])), t)

    def nearest_edge(self, qx: float, qy: float) -> tuple[int, float, float]:
        """The single-query form of :meth:`nearest_edges`: (slot, t, dist_sq) as Python numbers."""
        m = self._m
        if m >= self.SWATH_GRID_THRESHOLD and self.bounds is not None:
            slot, t, dist_sq = self.nearest_edges(np.array([[qx, qy]]))
            return int(slot[0]), float(t[0]), float(dist_sq[0])
        ea = self._ea[:m]
        eb = self._eb[:m]
        t, d = segment_offset_projection(ea[:, 0] - qx, ea[:, 1] - qy, eb[:, 0] - ea[:, 0], eb[:, 1] - ea[:, 1])
        i = int(d.argmin())
        return i, float(t[i]), float(d[i])

    def nearest_edges(self, queries: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The nearest edge to each query point, exactly.

        Args:
            queries: (K, 2) array; the graph must have at least one edge.

        Returns:
            ``(slot, t, dist_sq)``, each of shape (K,): the nearest edge's slot (its ends
            are ``edge_origins[slot]`` and ``edge_destinations[slot]``), the parameter of
            the nearest point on it (0 at the origin), and the squared distance.

        Small graphs (or graphs without bounds) scan every edge in one vectorised pass;
        large ones ask a grid index for the edges near each query and scan only those,
        falling back to the full scan for the queries the grid cannot certify.
        """
        m = self._m
        if m < self.SWATH_GRID_THRESHOLD or self.bounds is None:
            return nearest_segments(self._ea[:m], self._eb[:m], queries)
        index = self._swath_index
        if index is None or index.needs_rebuild(m):
            index = self._swath_index = SwathIndex(self.bounds, m)
        index.sync(self._ea[:m], self._eb[:m])
        return index.nearest(self._ea[:m], self._eb[:m], queries)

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
        # Plain floats: indexing numpy arrays element by element costs more than the search.
        xs = self._xy[: self._n, 0].tolist()
        ys = self._xy[: self._n, 1].tolist()
        gx, gy = xs[goal], ys[goal]
        hypot = math.hypot

        def heuristic(vid: int) -> float:
            return hypot(xs[vid] - gx, ys[vid] - gy)

        queue = get_frontier(frontier, heuristic)
        queue.insert(root, None, 0.0)
        adjacency, costs, insert, pop = self._adj, queue.costs, queue.insert, queue.pop
        while not queue.is_empty():
            vid = pop()
            if vid == goal:
                return queue.get_path(goal)
            base, x, y = costs[vid], xs[vid], ys[vid]
            for nbr in adjacency[vid]:
                insert(nbr, vid, base + hypot(xs[nbr] - x, ys[nbr] - y))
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


# ----------------------------------------------------------------------------
def grown_array(array: np.ndarray, fill: float | int | None = None) -> np.ndarray:
    """A copy of ``array`` with twice as many rows (amortised O(1) appends)."""
    bigger = np.empty((2 * len(array),) + array.shape[1:], dtype=array.dtype)
    bigger[: len(array)] = array
    if fill is not None:
        bigger[len(array) :] = fill
    return bigger
