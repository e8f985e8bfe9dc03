"""A graph that keeps its connected components (PRM's roadmap), by union-find.
"""

from __future__ import annotations

from typing import Any
from collections.abc import Sequence

import numpy as np

from diskplan.graphs.graph import Graph, grown_array

__all__ = ["GraphCC"]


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
        self._uf = grown_array(self._uf)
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
