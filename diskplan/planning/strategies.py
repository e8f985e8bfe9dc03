"""The strategy objects a planner is built from, in the manner of OMPL.

Edge creators and distance computators keep the course's interface (``make_edge``,
``get_distance``); a :class:`UniformSampler` draws states from a
``numpy.random.Generator``. Collision checking is :mod:`diskplan.collision.checker`.
"""

from __future__ import annotations

from typing import Any
from collections.abc import Sequence

import numpy as np
import numpy.random  # noqa: F401  (numpy imports it lazily: pay that at import, not in plan())

from diskplan.geometry.kernels import get_euclidean_distance
from diskplan.graphs.edge import EdgeStraight

__all__ = ["EdgeCreator", "StraightEdgeCreator", "DistanceComputator", "EuclideanDistanceComputator", "UniformSampler"]


# ----------------------------------------------------------------------------- edges
class EdgeCreator:
    """Makes the edge object between two states."""

    def make_edge(self, s1: Sequence[float], s2: Sequence[float]) -> Any:
        """Return an Edge from state s1 to state s2."""
        raise NotImplementedError


class StraightEdgeCreator(EdgeCreator):
    """Straight edges; ``step_size`` spaces the states drawn along them."""

    def __init__(self, step_size: float = 0.1):
        self.step_size = step_size

    def make_edge(self, s1: Sequence[float], s2: Sequence[float]) -> EdgeStraight:
        return EdgeStraight(s1, s2, self.step_size)


# -------------------------------------------------------------------------- distance
class DistanceComputator:
    """Distance between two states."""

    def get_distance(self, s1: Sequence[float], s2: Sequence[float]) -> float:
        raise NotImplementedError


class EuclideanDistanceComputator(DistanceComputator):
    """Euclidean distance between positions (the swath nearest query assumes it)."""

    def get_distance(self, s1: Sequence[float], s2: Sequence[float]) -> float:
        return get_euclidean_distance(s1[:2], s2[:2])


# --------------------------------------------------------------------------- sampling
class UniformSampler:
    """Uniform samples from a box, drawn from a ``numpy.random.Generator`` in blocks.

    Every sample comes with a uniform "coin" in [0, 1) that a planner may use for its own
    random choices (such as goal bias). The stream of (coin, sample) pairs is a pure
    function of the generator's state: however the caller groups its requests (one at a
    time or in batches), the i-th pair is always the same.

    Args:
        bounds: ``((xmin, xmax), (ymin, ymax))``.
        rng: the generator to draw from.
        block: how many pairs to draw per call to the generator.
    """

    def __init__(self, bounds: Sequence[Sequence[float]], rng: np.random.Generator, block: int = 1024):
        (xmin, xmax), (ymin, ymax) = bounds
        self.low = np.array([xmin, ymin], dtype=float)
        self.span = np.array([xmax - xmin, ymax - ymin], dtype=float)
        self.rng = rng
        self.block = int(block)
        self._buffer = np.empty((0, 3))
        self._next = 0

    def _fill(self, count: int) -> None:
        """Make sure at least ``count`` unread pairs are buffered."""
        while len(self._buffer) - self._next < count:
            draws = self.rng.random((self.block, 3))
            draws[:, 1:] = self.low + draws[:, 1:] * self.span
            self._buffer = np.concatenate((self._buffer[self._next :], draws))
            self._next = 0

    def draw(self, count: int) -> tuple[np.ndarray, np.ndarray]:
        """The next ``count`` pairs: coins of shape (count,) and samples of shape (count, 2)."""
        self._fill(count)
        rows = self._buffer[self._next : self._next + count]
        self._next += count
        return rows[:, 0], rows[:, 1:]

    def unread(self, count: int) -> None:
        """Give back the last ``count`` pairs drawn: the next draws return them again."""
        if not 0 <= count <= self._next:
            raise ValueError(f"cannot give back {count} pairs, only {self._next} are buffered")
        self._next -= count

    def sample_with_coin(self) -> tuple[float, float, float]:
        """The next pair as plain floats: (coin, x, y)."""
        self._fill(1)
        u, x, y = self._buffer[self._next].tolist()
        self._next += 1
        return u, x, y

    def sample(self) -> np.ndarray:
        """The next sample, shape (2,) (its coin is consumed too)."""
        _, x, y = self.sample_with_coin()
        return np.array([x, y])
