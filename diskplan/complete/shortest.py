"""The exact shortest path among disks (``algorithm="shortest"``) and a strictly free polyline of it.

:func:`shortest_path` searches the lazily built :class:`tangent_graph.TangentGraph` with A*
(Euclidean distance to the goal, consistent), so only the circles the search reaches are
opened. The optimum (a taut string of tangent segments and arcs, touching the circles) is
the infimum of the lengths of free paths; :func:`polyline.realize` turns it into a polyline
that is free under the exact check and within the length tolerance of it (gates through
gaps down to an ulp, escapes from cusps, visits about grazed disks).

When no polyline can be built near the optimum, the search runs again: with the necks no
gate could cross closed (a passage between a disk and a wall that lies beyond the last float
inside the box is closed for every float polyline: then "no float polyline exists" is
decided), or with the graph edges next to the failures banned. A polyline that does not pass
the exact check is never returned; ``optimal_length`` stays the first search's (the infimum)
and a path above the tolerance says why (``details['tolerance_note']``).
"""

from __future__ import annotations

import heapq
import math
import time
from typing import Any

from diskplan.complete.polyline import optimum_elements, realize
from diskplan.complete.polyline_parts import Visit
from diskplan.complete.polyline_check import ExactPolylineChecker
from diskplan.complete.tangent_graph import TangentGraph
from diskplan.world.world import World
from diskplan.planning.planner import Planner
from diskplan.planning.result import PlannerResult, path_length
from diskplan.planning.termination import TerminationCondition

__all__ = ["CHECK_EVERY", "shortest_path", "ShortestPathPlanner"]


#: the termination condition is asked every this many expansions
CHECK_EVERY = 64
#: entries of the A* heap looked at for circles to open together with the one needed
SOON = 255
#: searches (the first and those after closing necks or banning edges) before giving up
MAX_SEARCHES = 6


def shortest_path(
    world: World,
    start: tuple[float, float],
    goal: tuple[float, float],
    *,
    clearance: float,
    length_tolerance: float = 1e-3,
    termination: TerminationCondition | None = None,
    contacts: tuple | None = None,
) -> tuple[TangentGraph, list[tuple[float, float]], PlannerResult]:
    """The shortest free path from start to goal, as a strictly free polyline.

    Args:
        world: the robot, its box and the obstacles (:class:`diskplan.world.World`); the
            optimum is that of a robot of the planning radius R (r plus the margin).
        start, goal: validated free (x, y) positions in [R, X - R] x [R, Y - R] (walls allowed).
        clearance: a length; the polyline keeps at most this much margin from the circles
            it turns on (less where gaps are tighter or the length tolerance asks for it).
        length_tolerance: len(p) <= (1 + length_tolerance) * optimal_length.
        termination: asked every :data:`CHECK_EVERY` expansions (None: no limit); started
            here if it was not.
        contacts: the world's touching pairs and wall contacts when known already (a
            :class:`contact_graph.ContactGraph`'s ``(touching, wall_contacts)``): reused.

    Returns:
        ``(G, p, result)``: the part of the tangent graph built (``G.draw(ax)``); the path as
        (x, y) float tuples with p[0] == start and p[-1] == goal exactly, every segment
        strictly free (exact test) - or [] when the search exhausts the graph (reason
        "search exhausted: ...", or "no float polyline exists: ..." when every path passes
        where no float point lies) or a limit stops it (reason as the limit says);
        ``result.optimal_length`` is the optimum's length (the infimum over free paths;
        None when unsolved).
    """
    began = time.perf_counter()
    if termination is not None and termination.started == 0.0:
        termination.start()
    start = (float(start[0]), float(start[1]))
    goal = (float(goal[0]), float(goal[1]))
    tolerance = float(length_tolerance)
    if not tolerance > 0.0:
        raise ValueError(f"length_tolerance must be positive, got {length_tolerance!r}")
    graph = TangentGraph(world, start, goal, contacts=contacts)
    details: dict[str, Any] = {}

    def result(solved: bool, reason: str, expansions: int, path: list, optimum: float | None) -> PlannerResult:
        details.update(circles_opened=graph.circles_opened, segments=len(graph.segments), arcs=len(graph.arcs), segment_tests=graph.segment_tests, disks_dropped=graph.disks["dropped"])
        return PlannerResult(solved, reason, expansions, time.perf_counter() - began, len(graph), path_length(path), "shortest", details, optimal_length=optimum)

    if start == goal:
        return graph, [start], result(True, "solved", 0, [start], 0.0)
    banned: set[tuple[int, int]] = set()
    closed: list[tuple] = []
    expansions = 0
    checker = ExactPolylineChecker(world)
    infimum = None  # the first search's optimum: the infimum over free paths
    for search in range(MAX_SEARCHES):
        nodes, sweeps, optimum, spent, stop = _astar(graph, banned, termination, expansions)
        expansions = spent
        if nodes is None:
            if infimum is not None:
                details["optimal_length_unrealised"] = infimum
                stop = _closed_reason(graph, closed, stop)
            return graph, [], result(False, stop, expansions, [], None)
        if infimum is None:
            infimum = optimum
            src = graph.disks["source"]
            # the optimum's route: the obstacle rows it turns about, with the sense (+1 ccw)
            details["route"] = [(int(src[el.i]), el.side) for el in optimum_elements(graph, nodes, sweeps)[0] if isinstance(el, Visit)]
        real = realize(graph, nodes, sweeps, optimum, clearance, tolerance, checker, start, goal, termination, expansions)
        details.update(real.details, searches=search + 1, searched_length=optimum, exact_tests=checker.exact_tests)
        if real.path is not None:
            path = real.path
            reason = "solved"
            length = path_length(path)
            if length > (1.0 + tolerance) * infimum:
                why = _why_longer(graph, closed, banned)
                details.update(tolerance_met=False, tolerance_note=f"path {length:.9g} > (1 + {tolerance:g}) * optimum {infimum:.9g}: {why}")
                reason = f"solved; the length tolerance {tolerance:g} is not met (details['tolerance_note'] says why)"
            return graph, path, result(True, reason, expansions, path, infimum)
        if real.stop is not None:
            details["optimal_length_unrealised"] = infimum
            return graph, [], result(False, real.stop, expansions, [], None)
        if real.close:
            # necks no gate crossed: search again with them closed (named by obstacle rows)
            src = graph.disks["source"]
            for kind, k, m in real.close:
                row = ("disks", int(src[k]), int(src[m])) if kind == "disks" else ("wall", int(src[k]), int(m))
                if row not in closed:
                    closed.append(row)
            details["closed_necks"] = list(closed)
            graph = TangentGraph(world, start, goal, closed=closed, contacts=contacts)
            banned = set()
            continue
        banned.update(real.ban)
    details["optimal_length_unrealised"] = infimum
    return graph, [], result(False, "no strictly free polyline found near the optimum (degenerate tangencies)", expansions, [], None)


_WALL_NAMES = ("left", "right", "bottom", "top")


def _neck_words(closed: list[tuple]) -> str:
    words = []
    for kind, a, b in closed:
        words.append(f"between obstacles {a} and {b}" if kind == "disks" else f"between obstacle {a} and the {_WALL_NAMES[b]} wall")
    return ", ".join(words)


def _closed_reason(graph: TangentGraph, closed: list[tuple], stop: str) -> str:
    """The reason of a search exhausted after necks were closed."""
    if not closed:
        return stop
    walls = [row for row in closed if row[0] == "wall"]
    if len(walls) == len(closed):
        return f"no float polyline exists: every path passes {_neck_words(closed)}, where the free gap lies beyond the last float inside the box"
    return f"{stop}; every path passes a gap no float polyline was found through ({_neck_words(closed)})"


def _why_longer(graph: TangentGraph, closed: list[tuple], banned: set) -> str:
    if closed:
        return f"the optimum passes {_neck_words(closed)}, where no float polyline was found (closed for the path)"
    return "the polyline could not be built near the optimum (edges next to its failures were banned)"


def _astar(graph: TangentGraph, banned: set, termination: TerminationCondition | None, expansions: int):
    """A* from START to GOAL; returns (nodes, sweeps, length, expansions, reason).

    ``sweeps[k]`` is the signed arc angle from nodes[k] to nodes[k + 1] (None for a segment).
    nodes is None when the search stops without the goal (reason says why).
    """
    inf = math.inf
    g: dict[int, float] = {TangentGraph.START: 0.0}
    parent: dict[int, tuple[int, float | None]] = {}
    closed: set[int] = set()
    h = graph.h
    heap = [(h[TangentGraph.START], 0.0, TangentGraph.START)]
    adjacency = graph.adjacency

    def soon():
        # the heap's first levels hold its smallest keys (not in order): a cheap guess at
        # what comes next, best first
        return [v for _, _, v in sorted(heap[:SOON])]

    while heap:
        _, gu, u = heapq.heappop(heap)
        if u in closed:
            continue
        closed.add(u)
        if u == TangentGraph.GOAL:
            nodes, sweeps = [u], []
            while u != TangentGraph.START:
                u, sweep = parent[u]
                nodes.append(u)
                sweeps.append(sweep)
            return nodes[::-1], sweeps[::-1], gu, expansions, "solved"
        expansions += 1
        if termination is not None and expansions % CHECK_EVERY == 0:
            stop = termination.reason(expansions)
            if stop is not None:
                return None, None, None, expansions, stop
        graph.expand(u, soon)
        for v, w, sweep in adjacency[u]:
            if v in closed or (banned and ((u, v) in banned or (v, u) in banned)):
                continue
            gv = gu + w
            if gv < g.get(v, inf):
                g[v] = gv
                parent[v] = (u, sweep)
                heapq.heappush(heap, (gv + h[v], gv, v))
    return None, None, None, expansions, f"search exhausted: the tangent graph has no path from qI to qG ({graph.circles_opened} circles opened)"


class ShortestPathPlanner(Planner):
    """:func:`shortest_path` behind the one planner interface (its G is the part of the
    tangent graph that was built). Draws no samples: ``seed`` and ``pr`` do not change it;
    ``max_iterations`` counts A* expansions."""

    name = "shortest"
    label = "shortest path"
    graph_label = "tangent graph built"
    summary = "exact shortest path on the tangent graph; complete: proves no path exists"
    samples = False
    options = ("length_tolerance", "clearance")

    def solve(self, start, goal, termination, rng):
        s = self.setup
        cg = s.contact_graph
        contacts = (cg.touching, cg.wall_contacts) if cg is not None else None
        return shortest_path(s.world, start[:2], goal[:2], clearance=s.clearance, length_tolerance=s.length_tolerance, termination=termination, contacts=contacts)
