"""The one planner interface: a :class:`Planner` is built once per world and answers queries.

Every planner of the registry (:mod:`diskplan.registry`) is a subclass that names itself
and says what its graph is, and implements :meth:`Planner.solve`. The course's class
(:class:`diskplan.CircularMobileRobotPathPlanning`) checks the input, decides first whether
a path exists, and asks the planner only when one does; so :meth:`Planner.solve` may
assume that qI and qG are free and connected.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from diskplan.collision.checker import CollisionChecker
from diskplan.graphs.tree import Tree
from diskplan.planning.result import PlannerResult
from diskplan.planning.strategies import DistanceComputator, EdgeCreator
from diskplan.planning.termination import TerminationCondition
from diskplan.world.world import World

__all__ = ["PlannerSetup", "Planner"]


@dataclass
class PlannerSetup:
    """What every planner is built from: the world, the strategy objects and the options.

    Attributes:
        world: the robot, its box and the obstacles (:class:`diskplan.world.World`).
        collision_checker: state and motion validity (exact).
        edge_creator, distance_computator: the course's strategy objects.
        contact_graph: the world's :class:`diskplan.complete.ContactGraph` (touching disks
            and wall contacts, exact), built before any planner.
        pr: goal-sampling probability in [0, 1] (samplers that use one).
        tol: a length: nearest points closer than this to a vertex use the vertex.
        clearance: a length kept from obstacles at stopping configurations.
        length_tolerance: the relative excess over the optimum allowed (``"shortest"``).
        seed: the int seed, or None (a planner that draws samples makes its generators
            from it: the same seed gives the same answers).
    """

    world: World
    collision_checker: CollisionChecker
    edge_creator: EdgeCreator
    distance_computator: DistanceComputator
    contact_graph: Any
    pr: float = 0.1
    tol: float = 0.0
    clearance: float = 0.0
    length_tolerance: float = 1e-3
    seed: int | None = None

    @property
    def cspace(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """``((xmin, xmax), (ymin, ymax))``: the box of centres, where samples are drawn."""
        return self.world.bounds


class Planner:
    """One planner for one world, asked any number of queries.

    Subclasses set the class attributes and implement :meth:`solve`; they may keep state
    between queries (PRM keeps its roadmap).

    Attributes:
        name: the registry's key and ``algorithm=`` value, e.g. ``"rrt"``.
        label: a short human name for titles, e.g. ``"RRT"``.
        graph_label: what its graph G is, for legends, e.g. ``"RRT tree"``.
        summary: one line for ``--help`` and the docs.
        samples: whether it draws random samples (then ``seed`` and its generator matter).
        options: the constructor options it reads besides the limits (e.g. ``("pr",
            "seed")``), for titles and the docs.
    """

    name: ClassVar[str] = ""
    label: ClassVar[str] = ""
    graph_label: ClassVar[str] = "graph"
    summary: ClassVar[str] = ""
    samples: ClassVar[bool] = True
    options: ClassVar[tuple[str, ...]] = ()

    def __init__(self, setup: PlannerSetup):
        self.setup = setup

    def solve(self, start: Sequence[float], goal: Sequence[float], termination: TerminationCondition, rng: np.random.Generator) -> tuple[Any, list[tuple[float, float]], PlannerResult]:
        """Plan from ``start`` to ``goal`` ((x, y), free and connected).

        Args:
            termination: the limits, not started yet (the planner starts it).
            rng: the query's generator (from the seed), for planners that sample.

        Returns:
            ``(G, path, result)``: what the planner built (``G.draw(ax)``,
            ``G.num_vertices()``); the path as ``(x, y)`` float tuples from start to goal,
            every segment free under an exact check, or ``[]`` when a limit stopped the
            search; the :class:`PlannerResult` (``result.tree_size == G.num_vertices()``).
        """
        raise NotImplementedError

    def no_path_graph(self, start: Sequence[float], goal: Sequence[float]) -> Any:
        """The graph returned when no path exists (decided before any search): by
        default a tree holding the start only."""
        tree = Tree()
        tree.add_vertex((float(start[0]), float(start[1])))
        return tree
