"""Edges between configurations.

An edge is a path from its origin to its destination. Only straight edges exist for the
disk robot (it translates along straight lines); their discretisation into states exists
for drawing and for users who want points along an edge. Collision checking never uses
it: the planners test whole segments analytically (see :mod:`obstacle`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from diskplan.geometry.kernels import nearest_point_on_segment

__all__ = ["Edge", "EdgeStraight"]


class Edge:
    """Interface of an edge from state ``s1`` to state ``s2``."""

    def __init__(self, s1: Sequence[float], s2: Sequence[float], step_size: float = 0.1):
        if not step_size > 0:
            raise ValueError(f"step_size must be positive, got {step_size!r}")
        self.s1 = np.array(s1, dtype=float)
        self.s2 = np.array(s2, dtype=float)
        self.step_size = float(step_size)

    def get_origin(self) -> np.ndarray:
        """The state the edge starts at, shape (2,)."""
        return self.s1

    def get_destination(self) -> np.ndarray:
        """The state the edge ends at, shape (2,)."""
        return self.s2

    def get_length(self) -> float:
        """The edge's length (same unit as the states)."""
        raise NotImplementedError

    def get_cost(self) -> float:
        """The cost of traversing the edge; its length unless a subclass says otherwise."""
        return self.get_length()

    def get_path(self) -> list[np.ndarray]:
        """States along the edge, origin and destination included, for drawing."""
        return [self.get_discretized_state(i) for i in range(self.get_num_discretized_states())]

    def get_num_discretized_states(self) -> int:
        """Number of states of :meth:`get_path`: one per ``step_size``, ends included."""
        return int(math.ceil(self.get_length() / self.step_size)) + 1

    def get_discretized_state(self, i: int) -> np.ndarray | None:
        """The i-th state along the edge (0 is the origin, the last is the destination).

        Returns None for i outside [0, get_num_discretized_states()).
        """
        raise NotImplementedError

    def get_nearest_point(self, state: Sequence[float]) -> tuple[np.ndarray, float]:
        """The point of the edge nearest to ``state`` and its parameter t in [0, 1]."""
        raise NotImplementedError

    def split(self, t: float) -> tuple[Edge, Edge]:
        """Two edges, origin to the point at t and that point to the destination."""
        raise NotImplementedError

    def reverse(self) -> None:
        """Swap origin and destination in place."""
        self.s1, self.s2 = self.s2, self.s1


class EdgeStraight(Edge):
    """The straight segment from ``s1`` to ``s2``; ``step_size`` spaces its drawn states."""

    def get_length(self) -> float:
        return float(math.hypot(*(self.s2[:2] - self.s1[:2])))

    def get_discretized_state(self, i: int) -> np.ndarray | None:
        n = self.get_num_discretized_states()
        if not 0 <= i < n:
            return None
        if i == n - 1:
            return self.s2.copy()
        return self.s1 + (i / (n - 1)) * (self.s2 - self.s1)

    def get_nearest_point(self, state: Sequence[float]) -> tuple[np.ndarray, float]:
        point, t = nearest_point_on_segment(np.asarray(state, dtype=float)[:2], self.s1[:2], self.s2[:2])
        return point, float(t)

    def point_at(self, t: float) -> np.ndarray:
        """The state at parameter t in [0, 1]: s1 + t (s2 - s1)."""
        return self.s1 + t * (self.s2 - self.s1)

    def split(self, t: float) -> tuple[EdgeStraight, EdgeStraight]:
        middle = self.point_at(t)
        return EdgeStraight(self.s1, middle, self.step_size), EdgeStraight(middle, self.s2, self.step_size)

    def __repr__(self) -> str:
        return f"EdgeStraight({self.s1.tolist()}, {self.s2.tolist()})"
