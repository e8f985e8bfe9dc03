"""Search frontiers for graph search (BFS, DFS, A*), plus the standard library's ``queue``.

This file shares its name with the standard library's ``queue`` module and shadows it
whenever the project root comes first on ``sys.path`` (``python main.py``, pytest from
the root). So that ``concurrent.futures``, ``multiprocessing`` and ``logging.handlers``
keep working then, it loads the real standard module and re-exports everything it
provides (``Queue``, ``SimpleQueue``, ``LifoQueue``, ``PriorityQueue``, ``Empty``,
``Full``, ...): the very same objects, so exceptions raised by one import are caught
by the other. The project's own modules import this file by path (see
``graph.frontiers``), so they work even when the standard ``queue`` was imported first.
"""

from __future__ import annotations

import heapq
import importlib.util
import itertools
import os
import sys
from collections import deque
from typing import Callable, Hashable


def _standard_queue_module():
    """The standard library's ``queue`` module: the one already imported, else loaded by path."""
    existing = sys.modules.get("queue")
    if existing is not None and existing is not sys.modules.get(__name__) and not hasattr(existing, "QueueAstar"):
        return existing
    cached = sys.modules.get("_standard_library_queue")
    if cached is not None:
        return cached
    # os.py lives in the standard library's directory, whatever the installation.
    path = os.path.join(os.path.dirname(os.__file__), "queue.py")
    spec = importlib.util.spec_from_file_location("_standard_library_queue", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules["_standard_library_queue"] = module
    spec.loader.exec_module(module)
    return module


_standard = _standard_queue_module()
for _name in dir(_standard):
    if not _name.startswith("__"):
        globals()[_name] = getattr(_standard, _name)
_STANDARD_NAMES = list(getattr(_standard, "__all__", [n for n in dir(_standard) if not n.startswith("_")]))
del _name

__all__ = _STANDARD_NAMES + ["Frontier", "QueueBFS", "QueueDFS", "QueueAstar", "get_frontier"]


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
