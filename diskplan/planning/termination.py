"""When a planner stops: an explicit condition that says why.
"""

from __future__ import annotations

import math
import time

import numpy.random  # noqa: F401  (numpy imports it lazily: pay that at import, not in plan())

__all__ = ["TerminationCondition"]


# ------------------------------------------------------------------------ termination
class TerminationCondition:
    """Stop after ``max_iterations`` iterations or ``time_limit`` seconds (None: no limit).

    Call :meth:`start` when planning starts, then :meth:`reason` with the number of
    iterations done so far: it returns None to go on, else the sentence saying why to stop.
    """

    def __init__(self, max_iterations: int | None = None, time_limit: float | None = None):
        self.max_iterations = max_iterations
        self.time_limit = time_limit
        self._deadline = math.inf
        self.started = 0.0

    def start(self) -> None:
        self.started = time.perf_counter()
        self._deadline = self.started + self.time_limit if self.time_limit is not None else math.inf

    def elapsed(self) -> float:
        """Seconds since :meth:`start`."""
        return time.perf_counter() - self.started

    def reason(self, iterations: int) -> str | None:
        if self.max_iterations is not None and iterations >= self.max_iterations:
            return f"iteration limit: no path after {iterations} iterations"
        if time.perf_counter() >= self._deadline:
            return f"time limit: no path after {self.time_limit:g} s"
        return None
