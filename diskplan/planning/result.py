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
    """What a planning call did: the same fields, with the same meaning, for every planner.

    Attributes:
        solved: whether a path was found.
        reason: a sentence: ``"solved"``; ``"no path exists: <the barrier in words>"``
            (then ``certificate`` is the proof); or the limit that stopped the search
            (``"iteration limit: ..."``, ``"time limit: ..."``, ending ``"; a path exists"``
            when the course's class proved that one does).
        iterations: the planner's iterations used: samples drawn for the sampling
            planners (rrt, rrt_connect, prm), A* expansions for ``"shortest"``; 0 when the
            decision alone answered (no path exists).
        seconds: wall-clock seconds of the call (the decision included).
        tree_size: the number of vertices of the returned graph G, always
            ``G.num_vertices()`` (the tree, both trees, the roadmap, or the part of the
            tangent graph that was built).
        path_length: the returned path's length (0.0 if none).
        algorithm: the registered planner's name.
        details: planner-specific extras (e.g. shortcut lengths, ``decision_seconds``).
        certificate: when no path exists, the proof (a
            :class:`diskplan.complete.BarrierCertificate`: a closed chain of touching C-space
            obstacles and walls between qI and qG); else None.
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
