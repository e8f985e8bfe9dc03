"""The registry of planners: the only list of them.

``PLANNERS`` maps each ``algorithm=`` name to its :class:`diskplan.planning.Planner`
subclass, which carries its label and what its graph is. The course's class dispatches
through it, the command line takes its choices, labels and ``--help`` from it, and the
tests iterate it: a planner added here meets the completeness, certificate and bad-input
tests without editing them (CONTRIBUTING.md, "Adding a planner").
"""

from __future__ import annotations

from diskplan.complete.shortest import ShortestPathPlanner
from diskplan.planning.planner import Planner
from diskplan.sampling.bidirectional import RRTConnectPlanner
from diskplan.sampling.roadmap import PRMPlanner
from diskplan.sampling.single_tree import RRTPlanner

__all__ = ["PLANNERS", "ALGORITHMS", "get_planner"]

#: name -> planner class, in the order the docs list them
PLANNERS: dict[str, type[Planner]] = {cls.name: cls for cls in (RRTPlanner, RRTConnectPlanner, PRMPlanner, ShortestPathPlanner)}
#: the names, as ``algorithm=`` takes them
ALGORITHMS: tuple[str, ...] = tuple(PLANNERS)


def get_planner(name: object) -> type[Planner]:
    """The planner class registered as ``name``.

    Raises:
        TypeError: ``name`` is not a str. ValueError: no planner has that name.
    """
    choices = ", ".join(map(repr, ALGORITHMS))
    if not isinstance(name, str):
        raise TypeError(f"algorithm must be a str, one of {choices}; got {name!r}")
    try:
        return PLANNERS[name]
    except KeyError:
        raise ValueError(f"unknown algorithm {name!r}: choose one of {choices}") from None
