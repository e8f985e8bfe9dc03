"""What a planning call did (:class:`PlannerResult`), and the length of a path.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any
from collections.abc import Sequence

import numpy as np
import numpy.random  # noqa: F401  (numpy imports it lazily: pay that at import, not in plan())

__all__ = ["path_length", "PlannerResult"]


def path_length(path: Sequence[Sequence[float]]) -> float:
    """Total Euclidean length of a polyline given as a sequence of (x, y); 0 for < 2 points."""
    if len(path) < 2:
        return 0.0
    xy = np.asarray(path, dtype=float)[:, :2]
    return float(np.sum(np.hypot(*np.diff(xy, axis=0).T)))


@dataclass
class PlannerResult:
    """What a planning call did.

    Attributes:
        solved: whether a path was found.
        reason: a sentence: "solved", or which limit stopped the search.
        iterations: planner iterations (samples) used.
        seconds: wall-clock time of the call.
        tree_size: vertices in the tree (or trees, or roadmap).
        path_length: length of the returned path (0.0 if none).
        algorithm: the planner's name.
        details: anything planner-specific (e.g. shortcut lengths).
        certificate: when no path exists, the proof (a :class:`barrier.BarrierCertificate`:
            a closed chain of touching C-space obstacles between qI and qG); else None.
        optimal_length: the length of the shortest path (the infimum over free paths),
            where the planner knows it (``algorithm="shortest"``); else None.
    """

    solved: bool
    reason: str
    iterations: int
    seconds: float
    tree_size: int
    path_length: float = 0.0
    algorithm: str = "rrt"
    details: dict = field(default_factory=dict)
    certificate: Any = None
    optimal_length: float | None = None
