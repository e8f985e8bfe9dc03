"""Search frontiers for graph search: breadth-first, depth-first and A*.

The course's ``queue.py`` names (``QueueBFS``, ``QueueDFS``, ``QueueAstar``); the
top-level ``queue.py`` re-exports them beside the standard library's ``queue``.
"""

from __future__ import annotations

import heapq
import itertools
from collections import deque
from collections.abc import Callable, Hashable

__all__ = ["Frontier", "QueueBFS", "QueueDFS", "QueueAstar", "get_frontier"]


class Frontier:
    """The open set of a graph search, remembering each element's parent and path cost.

    ``insert(x, parent, cost)`` adds ``x`` if it was never seen (or, in A*, was seen with
    a higher cost); ``pop()`` removes the next element to expand; ``get_path(x)`` follows
    parents back to the element that was inserted with ``parent=None``.
    """

    def __init__(self) -> None:
        self.parents: dict[Hashable, Hashable | None] = {}
        self.costs: dict[Hashable, float] = {}

    def insert(self, x: Hashable, parent: Hashable | None, cost: float = 0.0) -> bool:
        """Add ``x`` reached from ``parent`` at path cost ``cost``; return whether it was added."""
        raise NotImplementedError

    def pop(self) -> Hashable:
        """Remove and return the next element; raises IndexError when empty."""
        raise NotImplementedError

    def is_empty(self) -> bool:
        """Whether nothing is left to pop."""
        return len(self) == 0

    def __len__(self) -> int:
        raise NotImplementedError

    def get_path(self, x: Hashable) -> list[Hashable]:
        """Elements from the root to ``x`` (inclusive), following parents."""
        path = [x]
        parent = self.parents[x]
        while parent is not None:
            path.append(parent)
            parent = self.parents[parent]
        path.reverse()
        return path

    def _record(self, x: Hashable, parent: Hashable | None, cost: float) -> bool:
        if x in self.parents:
            return False
        self.parents[x] = parent
        self.costs[x] = cost
        return True


class QueueBFS(Frontier):
    """First in, first out: breadth-first search (fewest edges first)."""

    def __init__(self) -> None:
        super().__init__()
        self._items: deque = deque()

    def insert(self, x: Hashable, parent: Hashable | None, cost: float = 0.0) -> bool:
        if self._record(x, parent, cost):
            self._items.append(x)
            return True
        return False

    def pop(self) -> Hashable:
        return self._items.popleft()

    def __len__(self) -> int:
        return len(self._items)


class QueueDFS(QueueBFS):
    """Last in, first out: depth-first search."""

    def pop(self) -> Hashable:
        return self._items.pop()


_INFINITY = float("inf")


class QueueAstar(Frontier):
    """A*: pops the element with the smallest cost + heuristic.

    Args:
        heuristic: estimate of the remaining cost from an element to the goal; admissible
            (never above the true cost) for A* to return optimal paths. Defaults to 0
            (uniform-cost search, Dijkstra).

    An element may be inserted again with a lower cost, even after it was popped (so an
    admissible but inconsistent heuristic still gives optimal paths); its parent and cost
    are then replaced and the stale heap entry is skipped when popped. Ties pop in
    insertion order, so the search is deterministic.
    """

    def __init__(self, heuristic: Callable[[Hashable], float] | None = None) -> None:
        super().__init__()
        self.heuristic = heuristic if heuristic is not None else (lambda x: 0.0)
        self._heap: list[tuple[float, int, float, Hashable]] = []
        self._counter = itertools.count()
        self._closed: set = set()

    def insert(self, x: Hashable, parent: Hashable | None, cost: float = 0.0) -> bool:
        costs = self.costs
        if cost >= costs.get(x, _INFINITY):
            return False
        self._closed.discard(x)  # a cheaper way to a popped element: expand it again
        self.parents[x] = parent
        costs[x] = cost
        heapq.heappush(self._heap, (cost + self.heuristic(x), next(self._counter), cost, x))
        return True

    def pop(self) -> Hashable:
        while self._heap:
            _, _, cost, x = heapq.heappop(self._heap)
            if x not in self._closed and cost == self.costs[x]:
                self._closed.add(x)
                return x
        raise IndexError("pop from an empty frontier")

    def __len__(self) -> int:
        """The number of elements waiting to be expanded (stale heap entries not counted)."""
        return sum(1 for _, _, cost, x in self._heap if x not in self._closed and cost == self.costs[x])

    def is_empty(self) -> bool:
        # Stale entries are dropped from the top until a live one shows (or none is left).
        while self._heap and (self._heap[0][3] in self._closed or self._heap[0][2] != self.costs[self._heap[0][3]]):
            heapq.heappop(self._heap)
        return not self._heap


def get_frontier(name: str, heuristic: Callable[[Hashable], float] | None = None) -> Frontier:
    """A new frontier by name: ``"bfs"``, ``"dfs"`` or ``"astar"``."""
    name = name.lower()
    if name == "bfs":
        return QueueBFS()
    if name == "dfs":
        return QueueDFS()
    if name in ("astar", "a*"):
        return QueueAstar(heuristic)
    raise ValueError(f"unknown frontier {name!r}: expected 'bfs', 'dfs' or 'astar'")
