#!/usr/bin/env python3
"""This package's planners against OMPL's, side by side, on world files.

    python benchmarks/compare_ompl.py                        # examples/*.json
    python benchmarks/compare_ompl.py ../shared/scenarios/*.json --seeds 5
    python benchmarks/compare_ompl.py W.json --planners rrt shortcut --markdown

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
  (timed together); compare the path lengths and their excess over |qG - qI|.

Timing: ours times only ``plan()`` (the constructor is set-up); OMPL times only
``ss.solve()`` (plus ``simplifySolution()`` for the shortcut pair; ``ss.setup()`` is
set-up). OMPL is used as a Python user would: ``RealVectorStateSpace(2)`` with bounds
[r, X - r] x [r, Y - r], a numpy state-validity function over the obstacle arrays, its
default (sampled) motion validator, start/goal threshold 1e-9, ``ou.RNG.setSeed(seed +
1)`` before each run, logging off. ``gc.collect()`` runs before each timed call.

Every returned path, both sides, goes through :mod:`exact_check` (the benchmark's own
exact checker): vertices in the box, every segment farther than r + r_o from every
obstacle centre, endpoints equal to qI/qG (exactly for ours, within 1e-9 for OMPL).

Output: a table (stdout; ``--markdown`` for the README) with, per world and planner,
solved/runs, median seconds (over all runs), median path length (solved runs), that
length over the straight-line bound |qG - qI|, runs whose path has exact violations,
and the ratios of medians ours / OMPL; a PNG bar chart of the time ratios (log scale,
line at 1.0) at ``--plot``; progress on stderr. Worlds marked ``"solvable": false`` are
run with the ``rrt`` pair only (``--unsolvable-all`` for every pair) and report the time
to return ``(G, [])`` against the time limit. Without ``ompl`` installed, the package is
still timed and the script says so.
"""

from __future__ import annotations

import argparse
import gc
import glob
import json
import os
import sys
import time
from dataclasses import asdict, dataclass, field
from typing import Any, Callable, Sequence

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
for _path in (HERE, ROOT):
    if _path not in sys.path:
        sys.path.insert(0, _path)

import numpy as np  # noqa: E402

import ompl_side  # noqa: E402
from exact_check import path_violations  # noqa: E402
from midterm import CircularMobileRobotPathPlanning  # noqa: E402
from tables import format_table, plot_ratios, summarize  # noqa: E402
from world_files import COURSE_EXAMPLE, World, load_world  # noqa: E402

#: pair name -> (keywords for our planner, OMPL planner, our row label, OMPL row label)
PAIRS: dict[str, tuple[dict[str, Any], str, str, str]] = {
    "rrt": ({}, "RRT", "rrt", "OMPL RRT"),
    "rrt_connect": ({"algorithm": "rrt_connect"}, "RRTConnect", "rrt_connect", "OMPL RRTConnect"),
    "prm": ({"algorithm": "prm"}, "PRM", "prm", "OMPL PRM"),
    "shortcut": ({"shortcut": True}, "RRT", "rrt + shortcut", "OMPL RRT + simplify"),
}
#: how far OMPL's path ends may be from qI / qG (it copies states; ours must be exact)
OMPL_ENDPOINT_TOLERANCE = ompl_side.START_GOAL_THRESHOLD


@dataclass
class Record:
    """One timed planning call. ``seconds`` is wall-clock; ``length`` is 0.0 when unsolved."""

    world: str
    solvable: bool
    row: str  # pair name, or "prm query" for PRM's second query
    side: str  # "ours" or "ompl"
    seed: int
    solved: bool
    seconds: float
    length: float = 0.0
    vertices: int = 0
    violations: list[str] = field(default_factory=list)
    note: str = ""


# --------------------------------------------------------------------------- worlds
def default_world_files() -> list[str]:
    """examples/*.json of the repository (sorted), or [] when there are none."""
    return sorted(glob.glob(os.path.join(ROOT, "examples", "*.json")))


def load_worlds(paths: Sequence[str]) -> list[World]:
    """The worlds to benchmark: the files given, else examples/*.json, else the course's example."""
    files = list(paths) or default_world_files()
    if not files:
        print("no world files given and no examples/*.json: using the course's example", file=sys.stderr)
        return [COURSE_EXAMPLE]
    return [load_world(path) for path in files]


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


def run_ours(world: World, pair: str, seed: int, args: argparse.Namespace) -> list[Record]:
    """Time this package's ``plan()`` once (twice for PRM: first and second query)."""
    keywords = dict(PAIRS[pair][0])
    planner = CircularMobileRobotPathPlanning(
        world.robot_radius, world.Xmax, world.Ymax, world.obstacles,
        pr=args.pr, seed=seed, time_limit=args.time_limit,
        max_iterations=args.max_iterations if args.max_iterations else None,
        **keywords,
    )
    queries = [(pair, world.qI, world.qG)]
    if pair == "prm":
        queries.append(("prm query", world.qG, world.qI))
    records = []
    for row, start, goal in queries:
        gc.collect()
        began = time.perf_counter()
        _, path = planner.plan(start, goal)
        seconds = time.perf_counter() - began
        solved = bool(path)
        violations = []
        if solved:
            violations = path_violations(path, world.robot_radius, world.Xmax, world.Ymax, world.obstacles, start, goal)
        result = getattr(planner, "last_result", None)
        records.append(Record(
            world.name, world.solvable is not False, row, "ours", seed, solved, seconds,
            polyline_length(path) if solved else 0.0, len(path), violations,
            getattr(result, "reason", "") if result is not None else "",
        ))
    return records


# --------------------------------------------------------------------------- OMPL
def run_ompl(modules, world: World, pair: str, seed: int, is_valid: Callable[[Any], bool], args: argparse.Namespace) -> list[Record]:
    """Time OMPL's ``ss.solve()`` once (twice for PRM); every path goes through the exact check."""
    queries = [(pair, world.qI, world.qG)]
    if pair == "prm":
        queries.append(("prm query", world.qG, world.qI))
    solves = ompl_side.solve(
        modules, PAIRS[pair][1], world.robot_radius, world.Xmax, world.Ymax, world.obstacles,
        [(start, goal) for _, start, goal in queries], seed, args.time_limit,
        is_valid=is_valid, goal_bias=args.pr, simplify=pair == "shortcut",
    )
    records = []
    for (row, q_start, q_goal), run in zip(queries, solves):
        violations = []
        if run.path:
            violations = path_violations(run.path, world.robot_radius, world.Xmax, world.Ymax, world.obstacles,
                                         q_start, q_goal, endpoint_tolerance=OMPL_ENDPOINT_TOLERANCE)
        records.append(Record(
            world.name, world.solvable is not False, row, "ompl", seed, bool(run.path), run.seconds,
            polyline_length(run.path), len(run.path), violations, run.status,
        ))
    return records


def row_label(row: str, side: str) -> str:
    """The planner's name in the tables for a row and side."""
    if row == "prm query":
        return "prm, 2nd query" if side == "ours" else "OMPL PRM, 2nd query"
    return PAIRS[row][2] if side == "ours" else PAIRS[row][3]


# --------------------------------------------------------------------------- main
def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description="Benchmark this package's planners against OMPL's on world files.")
    parser.add_argument("worlds", nargs="*", metavar="WORLD.json", help="world files (default: examples/*.json)")
    parser.add_argument("--seeds", type=int, default=5, help="seeds per world and planner (default 5)")
    parser.add_argument("--time-limit", type=float, default=10.0, help="seconds per planning call, both sides (default 10)")
    parser.add_argument("--max-iterations", type=int, default=None,
                        help="our planner's iteration limit (default: the planner's own; 0: none)")
    parser.add_argument("--pr", type=float, default=0.1, help="goal bias, both sides (default 0.1)")
    parser.add_argument("--planners", nargs="+", choices=list(PAIRS), default=list(PAIRS),
                        help="planner pairs to run (default: all the package supports)")
    parser.add_argument("--unsolvable-all", action="store_true",
                        help="run every pair on unsolvable worlds too (default: the rrt pair only)")
    parser.add_argument("--no-ompl", action="store_true", help="time this package only")
    parser.add_argument("--plot", default=os.path.join(ROOT, "docs", "benchmark_ratios.png"),
                        help="PNG bar chart of the time ratios (default docs/benchmark_ratios.png; '' for none)")
    parser.add_argument("--markdown", action="store_true", help="print the table as Markdown")
    parser.add_argument("--json", metavar="FILE", help="also write every run as JSON there")
    parser.add_argument("--from-json", metavar="FILE",
                        help="run nothing: print the table and draw the chart from a file written by --json")
    return parser


def replay(args: argparse.Namespace) -> int:
    """The table and chart of an earlier run, from its --json file (its world files must still exist)."""
    with open(args.from_json, encoding="utf-8") as handle:
        saved = json.load(handle)
    old = saved["args"]
    records = [Record(**r) for r in saved["runs"]]
    try:
        worlds = load_worlds(saved.get("world_files", old["worlds"]))
    except ValueError as error:
        raise SystemExit(f"error: {error}")
    rows = list(dict.fromkeys(r.row for r in records))
    table = summarize(records, worlds, rows, float(old["time_limit"]), row_label)
    print(format_table(table, args.markdown))
    if args.plot and any(r.side == "ompl" for r in records) and plot_ratios(table, args.plot, int(old["seeds"])):
        print(f"ratio chart saved to {args.plot}", file=sys.stderr)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.from_json:
        return replay(args)
    if args.seeds < 1:
        raise SystemExit("error: --seeds must be at least 1")
    if not args.time_limit > 0:
        raise SystemExit("error: --time-limit must be positive")
    if args.max_iterations is None:
        args.max_iterations = getattr(sys.modules["midterm"], "DEFAULT_MAX_ITERATIONS", 200_000)
    try:
        worlds = load_worlds(args.worlds)
    except ValueError as error:
        raise SystemExit(f"error: {error}")
    pairs, missing = supported_pairs(args.planners)
    for name, why in missing.items():
        print(f"note: skipping pair {name!r}: the package does not support {PAIRS[name][0]} ({why})", file=sys.stderr)
    if not pairs:
        raise SystemExit("error: none of the requested planner pairs is supported")
    modules = None if args.no_ompl else ompl_side.import_ompl()
    if modules is None:
        print("note: OMPL is not " + ("used (--no-ompl)" if args.no_ompl else
              "installed (pip install -r requirements-bench.txt)") + ": timing this package only", file=sys.stderr)

    plan_list = []  # (world, pair) in run order
    for world in worlds:
        for pair in pairs:
            if world.solvable is False and pair != "rrt" and not args.unsolvable_all:
                continue
            plan_list.append((world, pair))
    sides = 2 if modules else 1
    total = len(plan_list) * args.seeds * sides
    print(f"{len(worlds)} world(s), pairs {', '.join(pairs)}, {args.seeds} seed(s), time limit {args.time_limit:g} s: "
          f"{total} planning runs", file=sys.stderr)
    records: list[Record] = []
    done = 0
    validity = {}
    began = time.perf_counter()
    for seed in range(args.seeds):
        for world, pair in plan_list:
            order = ["ours", "ompl"] if seed % 2 == 0 else ["ompl", "ours"]
            for side in order:
                if side == "ompl" and modules is None:
                    continue
                if side == "ours":
                    new = run_ours(world, pair, seed, args)
                else:
                    if world.name not in validity:
                        validity[world.name] = ompl_side.validity_function(world.robot_radius, world.obstacles)
                    new = run_ompl(modules, world, pair, seed, validity[world.name], args)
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
    table = summarize(records, worlds, rows, args.time_limit, row_label)
    print(format_table(table, args.markdown))
    if modules is None:
        print("\n(OMPL not installed: no ratios)")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as handle:
            json.dump({"args": vars(args), "world_files": [os.path.abspath(p) for p in (args.worlds or default_world_files())],
                       "runs": [asdict(r) for r in records], "table": table},
                      handle, indent=1, default=str)
        print(f"runs written to {args.json}", file=sys.stderr)
    if args.plot and modules is not None:
        if plot_ratios(table, args.plot, args.seeds):
            print(f"ratio chart saved to {args.plot}", file=sys.stderr)
    print(f"total {time.perf_counter() - began:.1f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    # Every OMPL object is freed at the end of run_ompl, so nanobind finds no leaked
    # instances at interpreter exit and prints no leak report; nothing is suppressed.
    sys.exit(main())
