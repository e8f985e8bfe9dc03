#!/usr/bin/env python3
"""This package's planners against OMPL's, side by side, on world files.

    python benchmarks/compare_ompl.py                        # examples/*.json
    python benchmarks/compare_ompl.py ../shared/scenarios/*.json --seeds 5
    python benchmarks/compare_ompl.py W.json --planners rrt shortest --markdown
    python benchmarks/compare_ompl.py ../shared/scenarios/*.json --forests 150 1500 \
        --planners rrt rrt_connect shortest --with-constructor    # issue 15's baseline

For each world and each seed 0 .. N-1, every planner pair runs once per side, the two
sides ALTERNATING (ours first on even seeds, OMPL first on odd ones) so that drift of the
machine hits both alike. Pairs (``--planners``; a pair the package does not support yet
is skipped with a note):

- ``rrt``: ``CircularMobileRobotPathPlanning(..., pr, seed)`` vs OMPL ``RRT`` with goal
  bias ``pr`` and its default range;
- ``rrt_connect``: ``algorithm="rrt_connect"`` vs ``RRTConnect``;
- ``prm``: ``algorithm="prm"`` vs ``PRM``: the first query, and (row ``prm query``) a
  second query qG -> qI on the same planner object, after the roadmap exists;
- ``shortcut``: ``shortcut=True`` vs ``RRT`` followed by ``ss.simplifySolution()``
  (timed together); compare the path lengths and their excess over |qG - qI|;
- ``shortest``: ``algorithm="shortest"`` (the exact optimum), constructor + ``plan()``,
  vs ``RRT``'s time to its first, non-optimal path (``solve()`` only).

OMPL-only rows (``--planners`` names ``rrtstar``, ``bitstar``; solvable worlds; after the
pairs of each seed): ``RRTstar`` and ``BITstar`` for ``--anchor-time`` seconds (default 1)
with an EXACT motion validator (:func:`ompl_side.exact_motion_validator`, a Python
``ob.MotionValidator`` subclass: analytic segment-to-disk distances, rational arithmetic
when borderline) and ``PathLengthOptimizationObjective``; they refine until the time is
up. They anchor the optimal-planning table.

Timing: ours times what a user pays for the ``shortest`` pair, the constructor
``CircularMobileRobotPathPlanning(..., algorithm="shortest")`` plus ``plan()``, and only
``plan()`` for the other pairs (the constructor is set-up there), unless
``--with-constructor``: then constructor + ``plan()`` for every planner of ours (PRM's
second query is ``plan()`` alone either way: its planner exists already). The
constructor's and plan()'s seconds are recorded apart in every run, so the table
"constructor + plan" gives both ratios from one run. OMPL times only ``ss.solve()``
(plus ``simplifySolution()`` for the shortcut pair; ``ss.setup()`` is set-up). OMPL is
used as a Python user would: ``RealVectorStateSpace(2)`` with bounds [r, X - r] x
[r, Y - r], a numpy state-validity function over the obstacle arrays, its
default (sampled) motion validator except in the anchor rows, start/goal threshold 1e-9,
``ou.RNG.setSeed(seed + 1)`` before each run, logging off. ``gc.collect()`` runs before
each timed call (before the constructor when it is timed, and not between it and
``plan()``).

Worlds: the files given (default examples/*.json, or none when forests are asked for)
and, with ``--forests N ...``, random forests of N obstacles generated here
(:mod:`forests`: radii uniform in [0.5, 1.5], nominal coverage 25 %, robot radius 0.3,
qI and qG near opposite corners; seed ``--forest-seed``, default 0), named
``random_forest_N``. Seeds: ``--seeds`` (default 7).

Every returned path, both sides, goes through :mod:`exact_check` (the benchmark's own
exact checker): vertices in the box, every segment farther than r + r_o from every
obstacle centre, endpoints equal to qI/qG (exactly for ours, within 1e-9 for OMPL).
Every "no path exists" certificate (``find_barrier``'s, and ``last_result.certificate``
of ours) goes through :mod:`certificate_check` (links touch, exactly; the chain's
polygon winds differently around qI and qG).

Before the planner runs:

- the optimum of every solvable world: ``last_result.optimal_length`` of one untimed
  ``algorithm="shortest"`` run (seed 0);
- ``find_barrier(r, X, Y, obstacles, qI, qG)`` timed ``--barrier-repeats`` times
  (median reported; ``gc.collect()`` before each call, as for the planners; one untimed
  call on the course's example first) on every world, and on ``--held-out N`` random
  worlds per size of 100, 500 and 1500 obstacles that are unsolvable by construction
  (:mod:`unsolvable_worlds`: a forest plus a closed ring of disks around qG or a wall
  of disks across the box).

Output (stdout; ``--markdown`` for the README), the tables:

1. planner pairs: per world and planner, solved/runs, median seconds (over all runs),
   median path length (solved runs), that length over |qG - qI|, runs whose path has
   exact violations, the ratios of medians ours / OMPL; on unsolvable worlds the time
   to return ``(G, [])`` against the time limit and how many runs were certified;
2. path length / optimum: per solvable world, the optimum and every planner row's
   median length / optimum;
3. constructor + plan (rows of ours timed so, solvable worlds): the medians of the
   constructor, of plan() and of their sum against OMPL's solve(), and both ratios;
4. polyline economy of ``shortest`` (its untimed seed-0 run, :mod:`polyline_economy`):
   vertices, motions of ``motions_from_path``, share of the length tolerance used;
5. optimal planning: ours ``shortest`` vs RRT* and BIT* (exact motion validator):
   lengths / optimum (median and best), exact violations (0 expected), motion checks;
6. certificates on the worlds marked ``"solvable": false``: find_barrier ms, chain
   length, check, ``str(cert)``, and what our rrt and OMPL's RRT did there; and the
   held-out worlds per size (target: < 50 ms each);
7. cost of deciding on solvable worlds: find_barrier ms / our rrt's median plan() ms
   (plan() runs the decision itself; target <= 5 %).

A table without data (a feature the package lacks, OMPL missing) says why. Also a PNG
bar chart of the time ratios (log scale, line at 1.0) at ``--plot`` (rows
``--plot-rows``, default all); progress on stderr. Worlds marked ``"solvable": false``
are run with the ``rrt`` pair only (``--unsolvable-all`` for every pair). ``--json
FILE`` keeps every run, optimum and decision; ``--from-json FILE`` prints all tables
and the chart again from it. Without ``ompl`` installed, the package is still timed and
the script says so.
"""

from __future__ import annotations

import argparse
import gc
import glob
import json
import os
import statistics
import sys
import time
from dataclasses import asdict, dataclass, field
from typing import Any
from collections.abc import Callable, Sequence

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
for _path in (HERE, ROOT):
    if _path not in sys.path:
        sys.path.insert(0, _path)

import numpy as np  # noqa: E402

import ompl_side  # noqa: E402
from certificate_check import certificate_problems  # noqa: E402
from exact_check import path_violations  # noqa: E402
from forests import dense_forest  # noqa: E402
from polyline_economy import economy_row  # noqa: E402
from diskplan.path_planning import CircularMobileRobotPathPlanning  # noqa: E402
from tables import (  # noqa: E402
    anchor_table, certificate_table, constructor_table, decision_cost_table, economy_table, format_table, held_out_table,
    length_table, plot_ratios, render, summarize,
)
from unsolvable_worlds import held_out_worlds  # noqa: E402
from diskplan.world.scenario import COURSE_EXAMPLE, Scenario, load_world  # noqa: E402

try:  # the complete planner's decision (issue 9); the certificate tables are skipped without it
    from diskplan.complete.contact_graph import find_barrier  # noqa: E402
except ImportError as _error:
    find_barrier = None
    FIND_BARRIER_MISSING = str(_error)
else:
    FIND_BARRIER_MISSING = ""

#: pair name -> (keywords for our planner, OMPL planner, our row label, OMPL row label)
PAIRS: dict[str, tuple[dict[str, Any], str, str, str]] = {
    "rrt": ({}, "RRT", "rrt", "OMPL RRT"),
    "rrt_connect": ({"algorithm": "rrt_connect"}, "RRTConnect", "rrt_connect", "OMPL RRTConnect"),
    "prm": ({"algorithm": "prm"}, "PRM", "prm", "OMPL PRM"),
    "shortcut": ({"shortcut": True}, "RRT", "rrt + shortcut", "OMPL RRT + simplify"),
    "shortest": ({"algorithm": "shortest"}, "RRT", "shortest", "OMPL RRT, first path"),
}
#: OMPL-only rows, solvable worlds only: name -> (OMPL planner, row label); run for
#: --anchor-time with the exact motion validator and the path-length objective
ANCHORS: dict[str, tuple[str, str]] = {
    "rrtstar": ("RRTstar", "OMPL RRT* (exact MV)"),
    "bitstar": ("BITstar", "OMPL BIT* (exact MV)"),
}
#: how far OMPL's path ends may be from qI / qG (it copies states; ours must be exact)
OMPL_ENDPOINT_TOLERANCE = ompl_side.START_GOAL_THRESHOLD


@dataclass
class Record:
    """One timed planning call. ``seconds`` is wall-clock; ``length`` is 0.0 when unsolved."""

    world: str
    solvable: bool
    row: str  # pair or anchor name, or "prm query" for PRM's second query
    side: str  # "ours" or "ompl"
    seed: int
    solved: bool
    seconds: float
    length: float = 0.0
    vertices: int = 0
    violations: list[str] = field(default_factory=list)
    note: str = ""
    optimal_length: float | None = None  # ours: last_result.optimal_length
    certificate: str = ""  # ours: str(last_result.certificate) when it proved that no path exists
    certificate_problems: list[str] = field(default_factory=list)  # from certificate_check
    motion_checks: int = 0  # OMPL with the exact motion validator: checkMotion calls
    decision_seconds: float | None = None  # ours: the exact "is there a path?" inside plan()
    timed: str = "plan"  # ours: what ``seconds`` is, "plan" or "constructor + plan"; OMPL: "solve"
    constructor_seconds: float | None = None  # ours: the constructor (measured in every run, timed or not)
    plan_seconds: float | None = None  # ours: plan() alone
    motions: int | None = None  # ours, shortest: len(motions_from_path(qI, qG, p))


@dataclass
class Decision:
    """``find_barrier`` on one world, timed ``len(seconds)`` times (it is deterministic)."""

    world: str
    solvable: bool | None  # as the world file says (held-out worlds: False by construction)
    obstacles: int
    held_out: bool
    seconds: list[float]
    found: bool  # a certificate was returned
    chain_length: int = 0
    certificate: str = ""  # str(cert)
    chain: list[Any] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)  # from certificate_check; empty: accepted


# --------------------------------------------------------------------------- worlds
def default_world_files() -> list[str]:
    """examples/*.json of the repository (sorted), or [] when there are none."""
    return sorted(glob.glob(os.path.join(ROOT, "examples", "*.json")))


def load_worlds(paths: Sequence[str], forests: Sequence[int] = (), forest_seed: int = 0) -> list[Scenario]:
    """The worlds to benchmark: the files given (none given: examples/*.json, unless there
    are forests; else the course's example), then the random forests of ``forests``
    obstacles (:func:`forests.dense_forest`)."""
    files = list(paths) or ([] if forests else default_world_files())
    if not files and not forests:
        print("no world files given and no examples/*.json: using the course's example", file=sys.stderr)
        worlds = [COURSE_EXAMPLE]
    else:
        worlds = [load_world(path) for path in files]
    for n in forests:
        world = dense_forest(n, forest_seed)
        print(f"generated {world.name}: {world.note}", file=sys.stderr)
        worlds.append(world)
    return worlds


def polyline_length(path: Sequence[Sequence[float]]) -> float:
    """Euclidean length of a list of (x, y); 0.0 for fewer than two points."""
    if len(path) < 2:
        return 0.0
    xy = np.asarray(path, dtype=float)[:, :2]
    return float(np.sum(np.hypot(*np.diff(xy, axis=0).T)))


# ------------------------------------------------------------------- our planners
def supported_pairs(requested: Sequence[str]) -> tuple[list[str], dict[str, str]]:
    """Which requested pairs the package supports, by constructing a planner with the keywords.

    Returns (supported names in request order, {unsupported name: why}).
    """
    ok, missing = [], {}
    w = COURSE_EXAMPLE
    for name in requested:
        keywords = PAIRS[name][0]
        try:
            CircularMobileRobotPathPlanning(w.robot_radius, w.Xmax, w.Ymax, w.obstacles, seed=0, **keywords)
        except (TypeError, ValueError) as error:
            missing[name] = f"{type(error).__name__}: {error}"
        else:
            ok.append(name)
    return ok, missing


def certificate_chain(certificate: Any) -> list[Any]:
    """A certificate's ``.chain`` as plain ints and strings (JSON-ready)."""
    return [int(e) if isinstance(e, (int, np.integer)) and not isinstance(e, bool) else e
            for e in getattr(certificate, "chain", [])]


def times_constructor(pair: str, args: argparse.Namespace) -> bool:
    """Whether ``seconds`` of our first query is constructor + plan() (else plan() alone)."""
    return pair == "shortest" or bool(getattr(args, "with_constructor", False))


def run_ours(world: Scenario, pair: str, seed: int, args: argparse.Namespace) -> list[Record]:
    """Time this package's constructor and ``plan()`` once (PRM: and a second query).

    ``seconds`` is constructor + plan() when :func:`times_constructor` says so (the
    constructor right after ``gc.collect()``, then plan() at once), else plan() alone
    (``gc.collect()`` between them); both parts are recorded either way. Paths go through
    :mod:`exact_check`, certificates (``last_result.certificate``) through
    :mod:`certificate_check`.
    """
    keywords = dict(PAIRS[pair][0])
    with_constructor = times_constructor(pair, args)
    gc.collect()
    began = time.perf_counter()
    planner = CircularMobileRobotPathPlanning(
        world.robot_radius, world.Xmax, world.Ymax, world.obstacles,
        pr=args.pr, seed=seed, time_limit=args.time_limit,
        max_iterations=args.max_iterations if args.max_iterations else None,
        **keywords,
    )
    constructor_seconds = time.perf_counter() - began
    queries = [(pair, world.qI, world.qG)]
    if pair == "prm":
        queries.append(("prm query", world.qG, world.qI))
    records = []
    for number, (row, start, goal) in enumerate(queries):
        first_with_constructor = with_constructor and number == 0
        if not first_with_constructor:
            gc.collect()
        began = time.perf_counter()
        _, path = planner.plan(start, goal)
        plan_seconds = time.perf_counter() - began
        seconds = constructor_seconds + plan_seconds if first_with_constructor else plan_seconds
        solved = bool(path)
        violations = []
        if solved:
            violations = path_violations(path, world.robot_radius, world.Xmax, world.Ymax, world.obstacles, start, goal)
        result = getattr(planner, "last_result", None)
        certificate = getattr(result, "certificate", None)
        problems = []
        if certificate is not None:
            problems = certificate_problems(certificate_chain(certificate), world.robot_radius, world.Xmax, world.Ymax,
                                            world.obstacles, start, goal)
        records.append(Record(
            world.name, world.solvable is not False, row, "ours", seed, solved, seconds,
            polyline_length(path) if solved else 0.0, len(path), violations,
            getattr(result, "reason", "") if result is not None else "",
            getattr(result, "optimal_length", None), "" if certificate is None else str(certificate), problems,
            decision_seconds=getattr(result, "details", {}).get("decision_seconds"),
            timed="constructor + plan" if first_with_constructor else "plan",
            constructor_seconds=constructor_seconds if number == 0 else None, plan_seconds=plan_seconds,
            motions=economy_row(world, path, None, 1.0)["motions"] if pair == "shortest" and solved else None,
        ))
    return records


def find_optima(worlds: Sequence[Scenario], args: argparse.Namespace) -> dict[str, dict[str, Any]]:
    """The exact optimum of every solvable world: ``optimal_length`` of one untimed
    ``algorithm="shortest"`` run (seed 0), with that run's path length, time, violations
    and polyline economy (vertices, motions, tolerance used)."""
    optima = {}
    tolerance = getattr(sys.modules["diskplan.path_planning"], "DEFAULT_LENGTH_TOLERANCE", 1e-3)
    for world in worlds:
        if world.solvable is False:
            continue
        run = run_ours(world, "shortest", 0, args)[0]
        used = None
        if run.solved and run.optimal_length:
            used = (run.length / run.optimal_length - 1.0) / tolerance
        optima[world.name] = {"optimal_length": run.optimal_length, "path_length": run.length,
                              "seconds": run.seconds, "violations": run.violations, "reason": run.note,
                              "obstacles": len(world.obstacles), "solved": run.solved, "vertices": run.vertices,
                              "motions": run.motions, "tolerance_used": used, "length_tolerance": tolerance}
        print(f"optimum {world.name}: {run.optimal_length} ({run.seconds:.3f} s"
              + (f", {len(run.violations)} VIOLATION(S)" if run.violations else "") + ")", file=sys.stderr, flush=True)
    return optima


def time_decision(world: Scenario, repeats: int, held_out: bool = False) -> Decision:
    """Time ``find_barrier`` ``repeats`` times on ``world`` and check its certificate, if any."""
    seconds, certificate = [], None
    for _ in range(repeats):
        gc.collect()
        began = time.perf_counter()
        certificate = find_barrier(world.robot_radius, world.Xmax, world.Ymax, world.obstacles, world.qI, world.qG)
        seconds.append(time.perf_counter() - began)
    decision = Decision(world.name, world.solvable, len(world.obstacles), held_out, seconds, certificate is not None)
    if certificate is not None:
        decision.chain = certificate_chain(certificate)
        decision.chain_length = len(decision.chain)
        decision.certificate = str(certificate)
        decision.problems = certificate_problems(decision.chain, world.robot_radius, world.Xmax, world.Ymax,
                                                 world.obstacles, world.qI, world.qG)
    return decision


# --------------------------------------------------------------------------- OMPL
def ompl_records(world: Scenario, row: str, seed: int, queries: Sequence[tuple[str, Any, Any]],
                 solves: Sequence[ompl_side.OmplSolve]) -> list[Record]:
    """Records of OMPL's solves, every path through the exact check (endpoints within the goal threshold)."""
    records = []
    for (name, q_start, q_goal), run in zip(queries, solves):
        violations = []
        if run.path:
            violations = path_violations(run.path, world.robot_radius, world.Xmax, world.Ymax, world.obstacles,
                                         q_start, q_goal, endpoint_tolerance=OMPL_ENDPOINT_TOLERANCE)
        records.append(Record(
            world.name, world.solvable is not False, name, "ompl", seed, bool(run.path), run.seconds,
            polyline_length(run.path), len(run.path), violations, run.status, motion_checks=run.motion_checks,
        ))
    return records


def run_ompl(modules, world: Scenario, pair: str, seed: int, is_valid: Callable[[Any], bool], args: argparse.Namespace) -> list[Record]:
    """Time OMPL's ``ss.solve()`` once (twice for PRM) with its default sampled motion validator."""
    queries = [(pair, world.qI, world.qG)]
    if pair == "prm":
        queries.append(("prm query", world.qG, world.qI))
    solves = ompl_side.solve(
        modules, PAIRS[pair][1], world.robot_radius, world.Xmax, world.Ymax, world.obstacles,
        [(start, goal) for _, start, goal in queries], seed, args.time_limit,
        is_valid=is_valid, goal_bias=args.pr, simplify=pair == "shortcut",
    )
    return ompl_records(world, pair, seed, queries, solves)


def run_anchor(modules, world: Scenario, anchor: str, seed: int, is_valid: Callable[[Any], bool], args: argparse.Namespace) -> list[Record]:
    """Run OMPL's optimising planner for --anchor-time with the exact motion validator and the length objective."""
    queries = [(anchor, world.qI, world.qG)]
    solves = ompl_side.solve(
        modules, ANCHORS[anchor][0], world.robot_radius, world.Xmax, world.Ymax, world.obstacles,
        [(world.qI, world.qG)], seed, args.anchor_time, is_valid=is_valid, exact_motions=True, optimize_length=True,
    )
    return ompl_records(world, anchor, seed, queries, solves)


def row_label(row: str, side: str) -> str:
    """The planner's name in the tables for a row and side."""
    if row == "prm query":
        return "prm, 2nd query" if side == "ours" else "OMPL PRM, 2nd query"
    if row in ANCHORS:
        return ANCHORS[row][1]
    return PAIRS[row][2] if side == "ours" else PAIRS[row][3]


def labeller(records: Sequence[Record]) -> Callable[[str, str], str]:
    """:func:`row_label`, with " (ctor + plan)" after our rows whose runs timed constructor + plan()."""
    timed = {r.row for r in records if r.side == "ours" and r.timed == "constructor + plan"}

    def label(row: str, side: str) -> str:
        return row_label(row, side) + (" (ctor + plan)" if side == "ours" and row in timed else "")

    return label


# ------------------------------------------------------------------------ report
def report(records: Sequence[Record], worlds: Sequence[Scenario], rows: Sequence[str], optima: dict[str, dict],
           decisions: Sequence[Decision], time_limit: float, anchor_time: float, notes: dict[str, str],
           markdown: bool) -> list[dict[str, Any]]:
    """Print every table (those without data are left out, with a line saying why); return the main table's lines."""
    row_label = labeller(records)
    table = summarize(records, worlds, rows, time_limit, row_label)

    def section(title: str, headers_rows: tuple[list[str], list[list[str]]] | None, why_not: str = "") -> None:
        print(("\n#### " if markdown else "\n== ") + title + ("" if markdown else " ==") + "\n")
        if headers_rows is not None and headers_rows[1]:
            print(render(*headers_rows, markdown))
        else:
            print(f"(none: {why_not})" if why_not else "(none)")

    print(("#### " if markdown else "== ") + "planner pairs, ours vs OMPL" + ("" if markdown else " =="), end="\n\n")
    print(format_table(table, markdown))
    section("path length / optimum", length_table(records, worlds, optima, rows, row_label) if optima else None,
            notes.get("optimum", "no optimum: no shortest run"))
    section("constructor + plan against OMPL's solve() (medians in ms; both ratios from the same runs)",
            constructor_table(records, worlds, row_label) if any(r.side == "ompl" for r in records) else None,
            "no OMPL runs" if not any(r.side == "ompl" for r in records) else "")
    section("polyline economy of shortest (its untimed seed-0 run)",
            economy_table(optima, worlds) if optima else None, notes.get("optimum", "no optimum: no shortest run"))
    anchor_rows = [row for row in rows if row in ANCHORS]
    section(f"optimal planning: ours shortest vs OMPL RRT* / BIT* for {anchor_time:g} s, exact motion validator",
            anchor_table(records, worlds, optima, anchor_rows, anchor_time, row_label)
            if anchor_rows or any(r.row == "shortest" for r in records) else None,
            notes.get("anchors", "neither shortest nor rrtstar / bitstar ran"))
    why = notes.get("find_barrier", "")
    section("no path exists: find_barrier certificates on the unsolvable worlds",
            certificate_table(decisions, records, time_limit) if decisions else None, why or "no world marked unsolvable")
    section("held-out unsolvable worlds: find_barrier per size (median over repeats per world)",
            held_out_table(decisions) if decisions else None, why or "--held-out 0")
    section("cost of deciding on the solvable worlds: find_barrier vs our rrt's plan()",
            decision_cost_table(decisions, records) if decisions else None, why or "no solvable world")
    return table


# --------------------------------------------------------------------------- main
def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description="Benchmark this package's planners against OMPL's on world files.")
    parser.add_argument("worlds", nargs="*", metavar="WORLD.json", help="world files (default: examples/*.json)")
    parser.add_argument("--seeds", type=int, default=7, help="seeds per world and planner (default 7)")
    parser.add_argument("--forests", type=int, nargs="*", default=[], metavar="N",
                        help="also random forests of N obstacles, generated here (e.g. --forests 150 1500; see forests.py)")
    parser.add_argument("--forest-seed", type=int, default=0, help="seed of the random forests (default 0)")
    parser.add_argument("--with-constructor", action="store_true",
                        help="time constructor + plan() for every planner of ours (default: for shortest only)")
    parser.add_argument("--time-limit", type=float, default=10.0, help="seconds per planning call, both sides (default 10)")
    parser.add_argument("--max-iterations", type=int, default=None,
                        help="our planner's iteration limit (default: the planner's own; 0: none)")
    parser.add_argument("--pr", type=float, default=0.1, help="goal bias, both sides (default 0.1)")
    choices = list(PAIRS) + list(ANCHORS)
    parser.add_argument("--planners", nargs="+", choices=choices, default=choices,
                        help="planner pairs and OMPL anchors to run (default: all the package supports)")
    parser.add_argument("--anchor-time", type=float, default=1.0,
                        help="seconds of OMPL RRT* / BIT* per run (rows rrtstar, bitstar; default 1)")
    parser.add_argument("--held-out", type=int, default=3, metavar="N",
                        help="random unsolvable worlds per size (100, 500, 1500 obstacles) for find_barrier (default 3; 0: none)")
    parser.add_argument("--barrier-repeats", type=int, default=7,
                        help="timed find_barrier calls per world (default 7; the median is reported)")
    parser.add_argument("--unsolvable-all", action="store_true",
                        help="run every pair on unsolvable worlds too (default: the rrt pair only)")
    parser.add_argument("--no-ompl", action="store_true", help="time this package only")
    parser.add_argument("--plot", default=os.path.join(ROOT, "docs", "benchmark_ratios.png"),
                        help="PNG bar chart of the time ratios (default docs/benchmark_ratios.png; '' for none)")
    parser.add_argument("--plot-rows", nargs="+", metavar="ROW", default=None,
                        help="chart only these rows (pair names, e.g. shortest, or 'prm query'; default: all)")
    parser.add_argument("--markdown", action="store_true", help="print the tables as Markdown")
    parser.add_argument("--json", metavar="FILE", help="also write every run as JSON there")
    parser.add_argument("--from-json", metavar="FILE",
                        help="run nothing: print the tables and draw the chart from a file written by --json")
    return parser


def replay(args: argparse.Namespace) -> int:
    """The tables and chart of an earlier run, from its --json file (its world files must still exist)."""
    with open(args.from_json, encoding="utf-8") as handle:
        saved = json.load(handle)
    old = saved["args"]
    records = [Record(**r) for r in saved["runs"]]
    decisions = [Decision(**d) for d in saved.get("decisions", [])]
    try:
        worlds = load_worlds(saved.get("world_files", old["worlds"]), old.get("forests") or [], int(old.get("forest_seed", 0)))
    except ValueError as error:
        raise SystemExit(f"error: {error}") from None
    rows = list(dict.fromkeys(r.row for r in records))
    table = report(records, worlds, rows, saved.get("optima", {}), decisions, float(old["time_limit"]),
                   float(old.get("anchor_time", 1.0)), saved.get("notes", {}), args.markdown)
    if args.plot and any(r.side == "ompl" for r in records) and plot_ratios(table, args.plot, int(old["seeds"]), args.plot_rows):
        print(f"ratio chart saved to {args.plot}", file=sys.stderr)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.from_json:
        return replay(args)
    if args.seeds < 1:
        raise SystemExit("error: --seeds must be at least 1")
    if not args.time_limit > 0 or not args.anchor_time > 0:
        raise SystemExit("error: --time-limit and --anchor-time must be positive")
    if args.held_out < 0 or args.barrier_repeats < 1:
        raise SystemExit("error: --held-out must be >= 0 and --barrier-repeats >= 1")
    if args.max_iterations is None:
        args.max_iterations = getattr(sys.modules["diskplan.path_planning"], "DEFAULT_MAX_ITERATIONS", 200_000)
    if any(n < 1 for n in args.forests):
        raise SystemExit("error: --forests takes positive obstacle counts")
    try:
        worlds = load_worlds(args.worlds, args.forests, args.forest_seed)
    except ValueError as error:
        raise SystemExit(f"error: {error}") from None
    notes: dict[str, str] = {}
    pairs, missing = supported_pairs([p for p in args.planners if p in PAIRS])
    for name, why in missing.items():
        print(f"note: skipping pair {name!r}: the package does not support {PAIRS[name][0]} ({why})", file=sys.stderr)
    modules = None if args.no_ompl else ompl_side.import_ompl()
    if modules is None:
        print("note: OMPL is not " + ("used (--no-ompl)" if args.no_ompl else
              "installed (pip install -r requirements-bench.txt)") + ": timing this package only", file=sys.stderr)
    anchors = [a for a in args.planners if a in ANCHORS] if modules else []
    if modules is None and any(a in ANCHORS for a in args.planners):
        notes["anchors"] = "OMPL not available: no RRT* / BIT* anchor"
    if not pairs and not anchors:
        raise SystemExit("error: none of the requested planner pairs is supported")
    began = time.perf_counter()

    optima: dict[str, dict[str, Any]] = {}
    shortest_ok, shortest_missing = supported_pairs(["shortest"])
    if shortest_ok:
        optima = find_optima(worlds, args)
    else:
        notes["optimum"] = f"the package has no algorithm='shortest' ({shortest_missing['shortest']})"
        print(f"note: no optima: {notes['optimum']}", file=sys.stderr)

    decisions: list[Decision] = []
    held_out = held_out_worlds(args.held_out) if args.held_out else []
    if find_barrier is None:
        notes["find_barrier"] = f"the package has no find_barrier ({FIND_BARRIER_MISSING})"
        print(f"note: skipping the certificate tables: {notes['find_barrier']}", file=sys.stderr)
    else:
        # one untimed call first: the process's first call pays one-off costs (~20 ms measured)
        find_barrier(COURSE_EXAMPLE.robot_radius, COURSE_EXAMPLE.Xmax, COURSE_EXAMPLE.Ymax, COURSE_EXAMPLE.obstacles,
                     COURSE_EXAMPLE.qI, COURSE_EXAMPLE.qG)
        for world, is_held_out in [(w, False) for w in worlds] + [(w, True) for w in held_out]:
            decision = time_decision(world, args.barrier_repeats, held_out=is_held_out)
            decisions.append(decision)
            verdict = (f"certificate, chain of {decision.chain_length}" + (f", CHECK FAILS: {decision.problems[0]}"
                       if decision.problems else ", checked") if decision.found else "no certificate")
            print(f"find_barrier {world.name} ({len(world.obstacles)} obstacles): {verdict}, "
                  f"median {1000 * statistics.median(decision.seconds):.3g} ms", file=sys.stderr, flush=True)

    plan_list = []  # (world, name, kind) in run order; kind "pair" (both sides) or "anchor" (OMPL only)
    for world in worlds:
        for pair in pairs:
            if world.solvable is False and pair != "rrt" and not args.unsolvable_all:
                continue
            plan_list.append((world, pair, "pair"))
        if world.solvable is not False:
            plan_list += [(world, anchor, "anchor") for anchor in anchors]
    sides = 2 if modules else 1
    total = args.seeds * sum(sides if kind == "pair" else 1 for _, _, kind in plan_list)
    print(f"{len(worlds)} world(s), pairs {', '.join(pairs) or '-'}, anchors {', '.join(anchors) or '-'}, "
          f"{args.seeds} seed(s), time limit {args.time_limit:g} s: {total} planning runs", file=sys.stderr)
    records: list[Record] = []
    done = 0
    validity = {}
    for seed in range(args.seeds):
        for world, name, kind in plan_list:
            order = ["ours", "ompl"] if seed % 2 == 0 else ["ompl", "ours"]
            for side in order if kind == "pair" else ["ompl"]:
                if side == "ompl" and modules is None:
                    continue
                if side == "ours":
                    new = run_ours(world, name, seed, args)
                else:
                    if world.name not in validity:
                        validity[world.name] = ompl_side.validity_function(world.robot_radius, world.obstacles)
                    run = run_ompl if kind == "pair" else run_anchor
                    new = run(modules, world, name, seed, validity[world.name], args)
                records += new
                done += 1
                summary = "; ".join(f"{r.row}: {'solved' if r.solved else 'no path'} {r.seconds:.4f} s"
                                    + (f", {len(r.violations)} VIOLATION(S): {r.violations[0]}" if r.violations else "")
                                    for r in new)
                print(f"[{done}/{total} {time.perf_counter() - began:.0f}s] {world.name} seed {seed} {side}: {summary}",
                      file=sys.stderr, flush=True)
    rows = []
    for pair in pairs:
        rows.append(pair)
        if pair == "prm":
            rows.append("prm query")
    rows += anchors
    table = report(records, worlds, rows, optima, decisions, args.time_limit, args.anchor_time, notes, args.markdown)
    if modules is None:
        print("\n(OMPL not installed: no ratios)")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as handle:
            json.dump({"args": vars(args), "world_files": [os.path.abspath(p) for p in (args.worlds or ([] if args.forests else default_world_files()))],
                       "runs": [asdict(r) for r in records], "optima": optima,
                       "decisions": [asdict(d) for d in decisions],
                       "held_out": [w.extra["held_out"] for w in held_out], "notes": notes, "table": table},
                      handle, indent=1, default=str)
        print(f"runs written to {args.json}", file=sys.stderr)
    if args.plot and modules is not None:
        if plot_ratios(table, args.plot, args.seeds, args.plot_rows):
            print(f"ratio chart saved to {args.plot}", file=sys.stderr)
    print(f"total {time.perf_counter() - began:.1f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    # Every OMPL object is freed at the end of ompl_side.solve, so nanobind finds no leaked
    # instances at interpreter exit and prints no leak report; nothing is suppressed.
    sys.exit(main())
