"""Trees of planar configurations (the RRT's) and pairs of trees (RRT-Connect's).

:class:`Tree` keeps :class:`diskplan.graphs.graph.Graph`'s array layout and adds each
vertex's parent and the slot of the edge to it, so paths are followed without a search.
"""

from __future__ import annotations

from typing import Any
from collections.abc import Sequence

import numpy as np

from diskplan.geometry.index_arrays import run_starts
from diskplan.graphs.graph import Graph, grown_array

__all__ = ["Tree", "TreePair"]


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
        self._parent = grown_array(self._parent, fill=-1)
        self._child_slot = grown_array(self._child_slot, fill=-1)

    def _on_vertex_added(self, vid: int) -> None:
        self._parent[vid] = -1
        self._child_slot[vid] = -1

    def get_parent(self, vid: int) -> int:
        """The parent's id, or -1 for a root."""
        self._check_vertex(vid)
        return int(self._parent[vid])

    @property
    def parents(self) -> np.ndarray:
        """(n,) int64 array: every vertex's parent id, -1 for a root (a view: do not modify)."""
        return self._parent[: self._n]

    @property
    def child_slots(self) -> np.ndarray:
        """(n,) int64 array: the edge slot from each vertex's parent to it, -1 for a root
        (a view: do not modify)."""
        return self._child_slot[: self._n]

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

    def nearest_points(self, queries: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`nearest_in_swath` for many queries at once, as arrays.

        Args:
            queries: (K, 2) points.
            tol: a nearest point within this length of an edge's end is that end's vertex.

        Returns:
            ``(points, vertex, slot, t, dist_sq)``: the nearest points (K, 2); the vertex id
            where a point is a vertex, else -1; the edge slot holding the point (-1 when
            the tree is only its root) and the point's parameter on it from the slot's
            origin, the parent (0 or 1 at a vertex); and the squared distance from each
            query to its true nearest point (before snapping to a vertex).
        """
        count = len(queries)
        if self._m == 0:
            points = np.repeat(self._xy[:1], count, axis=0)
            offset = queries - points
            return points, np.zeros(count, dtype=np.int64), np.full(count, -1, dtype=np.int64), np.zeros(count), np.einsum("ij,ij->i", offset, offset)
        slot, t, dist_sq = self.nearest_edges(queries)
        origin = self._ea[slot]
        step = self._eb[slot] - origin
        length = np.hypot(step[:, 0], step[:, 1])
        at_origin = t * length <= tol
        at_end = ~at_origin & ((1.0 - t) * length <= tol)
        vertex = np.where(at_origin, self._eu[slot], np.where(at_end, self._ev[slot], -1))
        t = np.where(at_origin, 0.0, np.where(at_end, 1.0, t))
        return origin + t[:, None] * step, vertex, slot, t, dist_sq

    def edge_vertices(self, slot: int) -> tuple[int, int]:
        """(parent, child) ids of the edge in ``slot``."""
        return int(self._eu[slot]), int(self._ev[slot])

    def add_children(
        self,
        attach: np.ndarray,
        split_slot: np.ndarray,
        split_t: np.ndarray,
        split_xy: np.ndarray,
        child_xy: np.ndarray,
    ) -> np.ndarray:
        """Add many children at once, each to a vertex or to a new vertex that splits an edge.

        The result is the tree that adding them one by one, in order, would give (with
        ``split_edge`` then ``add_child``), in a handful of vectorised steps. Several
        children may split the same edge: its pieces are chained in order of t.

        Args:
            attach: (a,) the parent vertex of each child, or -1 to split an edge.
            split_slot: (a,) where attach is -1, the edge slot to split (its geometry is
                ``edge_origins[slot]`` -> ``edge_destinations[slot]``, parent to child).
            split_t: (a,) the split parameter on that slot, in (0, 1), from its origin.
            split_xy: (a, 2) the split points (``origin + t (destination - origin)``).
            child_xy: (a, 2) the children's positions.

        Returns:
            (a,) the children's vertex ids.
        """
        count = len(attach)
        splits = attach < 0
        inc = 1 + splits
        n0, m0 = self._n, self._m
        added = count + int(np.count_nonzero(splits))
        self._reserve(n0 + added, m0 + added)
        offset = n0 + np.cumsum(inc) - inc
        split_id = offset  # meaningful where splits
        child_id = offset + splits
        xy = self._xy
        xy[split_id[splits]] = split_xy[splits]
        xy[child_id] = child_xy
        parent = self._parent
        parent[child_id] = np.where(splits, split_id, attach)
        if added > count:
            slot = split_slot[splits]
            w = split_id[splits]
            order = np.lexsort((split_t[splits], slot))
            slot, w = slot[order], w[order]
            first = np.zeros(len(slot), dtype=bool)
            first[run_starts(slot)] = True
            last = np.roll(first, -1)
            # Chain the pieces of each split edge: origin -> w_1 -> ... -> w_k -> destination.
            parent[w] = np.where(first, self._eu[slot], np.roll(w, 1))
            old_child = self._ev[slot[last]]
            parent[old_child] = w[last]
            self._eu[slot[last]] = w[last]
            self._ea[slot[last]] = xy[w[last]]
        # Every new vertex gets a new slot for the edge from its parent, in id order.
        new = np.arange(n0, n0 + added)
        slots = m0 + (new - n0)
        self._child_slot[new] = slots
        self._eu[slots] = parent[new]
        self._ev[slots] = new
        self._ea[slots] = xy[parent[new]]
        self._eb[slots] = xy[new]
        self._n = n0 + added
        self._m = m0 + added
        return child_id

    def _reserve(self, vertices: int, edges: int) -> None:
        """Grow the arrays so that they hold at least this many vertices and edges."""
        while len(self._xy) < vertices:
            self._xy = grown_array(self._xy)
            self._grow_vertex_arrays()
        while len(self._eu) < edges:
            self._eu = grown_array(self._eu)
            self._ev = grown_array(self._ev)
            self._ea = grown_array(self._ea)
            self._eb = grown_array(self._eb)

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


# ------------------------------------------------------------------- two trees
class TreePair:
    """The two trees of a bidirectional planner (``rrt_connect.rrt_connect``), drawn and counted as one.

    Args:
        start_tree: the tree rooted at q_I (root id ``start_root``).
        goal_tree: the tree rooted at q_G (root id ``goal_root``).

    Attributes:
        connection: ``(start_vertex, goal_vertex)`` once the trees meet: the ids, one per
            tree, of the two ends of the joining segment (the same point when the goal
            tree reached the start tree's vertex exactly); None while they are apart.
    """

    def __init__(self, start_tree: Tree, goal_tree: Tree, start_root: int = 0, goal_root: int = 0):
        self.start_tree = start_tree
        self.goal_tree = goal_tree
        self.start_root = int(start_root)
        self.goal_root = int(goal_root)
        self.connection: tuple[int, int] | None = None

    def __len__(self) -> int:
        return self.num_vertices()

    def num_vertices(self) -> int:
        """Vertices in both trees together."""
        return self.start_tree.num_vertices() + self.goal_tree.num_vertices()

    def num_edges(self) -> int:
        """Edges in both trees together (the joining segment is not an edge of either)."""
        return self.start_tree.num_edges() + self.goal_tree.num_edges()

    @property
    def vertices(self) -> np.ndarray:
        """(n, 2) array: the start tree's vertices, then the goal tree's (a copy)."""
        return np.concatenate((self.start_tree.vertices, self.goal_tree.vertices))

    def get_edges(self) -> list[tuple[int, int]]:
        """Every edge of both trees as ``(u, v)`` ids into :attr:`vertices` (the goal tree's
        ids shifted by the start tree's size)."""
        shift = self.start_tree.num_vertices()
        return self.start_tree.get_edges() + [(u + shift, v + shift) for u, v in self.goal_tree.get_edges()]

    def get_path(self) -> list[tuple[float, float]]:
        """q_I ... meeting point ... q_G as (x, y) tuples of floats; [] if the trees have not met."""
        if self.connection is None:
            return []
        start_vertex, goal_vertex = self.connection
        head = self.start_tree.get_path(self.start_root, start_vertex)
        tail = self.goal_tree.get_path(self.goal_root, goal_vertex)[::-1]
        if head and tail and head[-1] == tail[0]:
            tail = tail[1:]
        return head + tail

    def draw(self, ax: Any, start_color: str = "tab:blue", goal_color: str = "tab:orange", vertex_size: float = 4.0, linewidth: float = 0.6, alpha: float = 1.0, zorder: float = 1.0, label: str | None = None, **_: Any) -> None:
        """Draw both trees on a matplotlib axis (one ``LineCollection`` each), in two colours.

        ``label`` names the pair in the legend (its first tree's entry: "<label>: from qI",
        the second's "from qG"). Extra keywords meant for :meth:`Graph.draw`
        (``vertex_color``, ``edge_color``) are accepted and ignored, so code that draws a
        single tree also draws a pair.
        """
        first, second = (f"{label}: from qI", "from qG") if label else ("tree from qI", "tree from qG")
        self.start_tree.draw(ax, vertex_color=start_color, edge_color=start_color, vertex_size=vertex_size, linewidth=linewidth, alpha=alpha, label=first, zorder=zorder)
        self.goal_tree.draw(ax, vertex_color=goal_color, edge_color=goal_color, vertex_size=vertex_size, linewidth=linewidth, alpha=alpha, label=second, zorder=zorder)
        if self.connection is not None:
            a = self.start_tree.get_vertex(self.connection[0])
            b = self.goal_tree.get_vertex(self.connection[1])
            ax.plot([a[0], b[0]], [a[1], b[1]], color=goal_color, linewidth=linewidth, alpha=alpha, zorder=zorder)
