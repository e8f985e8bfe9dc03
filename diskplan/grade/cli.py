"""``python -m diskplan.grade SUBMISSION...``: grade submissions of the course's midterm.

Each SUBMISSION is a folder with a ``midterm.py`` (and its own ``queue.py``, ``graph.py``,
...). Every submission runs in child processes of its own (:mod:`diskplan.grade.runner`)
and is asked the course's way, ``CircularMobileRobotPathPlanning(robot_radius, Xmax, Ymax,
circular_obstacles).plan(qI, qG)``, on random worlds with known answers
(:func:`diskplan.random_worlds.world_series`) or on world files. docs/grading.md has the
commands, the outputs and the exit statuses (:mod:`diskplan.grade.output`).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Sequence

from diskplan.grade.judge import STATUSES, WorldResult
from diskplan.grade.output import EXIT_USAGE, exit_status, failures_text, gradescope_json, results_json, summary_table
from diskplan.grade.report import write_report
from diskplan.grade.runner import GradeOptions, grade_submissions
from diskplan.random_worlds import WORLD_KINDS, GeneratedWorld, world_series
from diskplan.world.scenario import load_world, save_world

__all__ = ["build_parser", "load_worlds", "main"]


class _Usage(Exception):
    """The grader's own input is bad: one line, exit status 2."""


def _positive_int(name: str):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a positive integer, got {text!r}") from None
        if value < 1:
            raise argparse.ArgumentTypeError(f"{name} must be a positive integer, got {text!r}")
        return value
    return parse


def _non_negative_int(name: str):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer >= 0, got {text!r}") from None
        if value < 0:
            raise argparse.ArgumentTypeError(f"{name} must be an integer >= 0, got {text!r}")
        return value
    return parse


def _positive_float(name: str):
    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a positive number, got {text!r}") from None
        if not value > 0 or value == float("inf"):
            raise argparse.ArgumentTypeError(f"{name} must be a positive finite number, got {text!r}")
        return value
    return parse


def _worlds(text: str):
    """--worlds: a positive count, or a folder of JSON world files."""
    if os.path.isdir(text):
        return text
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--worlds must be a positive number of worlds or a folder of world files, got {text!r} (no such folder)") from None
    if value < 1 or value >= 1_000_000:
        raise argparse.ArgumentTypeError(f"--worlds must be a number of worlds from 1 to 999999, got {text!r}")
    return value


def _kinds(text: str) -> tuple[str, ...]:
    kinds = tuple(k.strip() for k in text.split(",") if k.strip())
    unknown = [k for k in kinds if k not in WORLD_KINDS]
    if not kinds or unknown:
        raise argparse.ArgumentTypeError(f"--kinds must be a comma-separated choice of {', '.join(WORLD_KINDS)}; got {text!r}")
    return kinds


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m diskplan.grade",
        description="Grade submissions of the course's midterm (folders with a midterm.py) on random worlds with known answers: exact path checks, no-path proofs, optimum lengths.",
        epilog=f"statuses: {', '.join(STATUSES)}. Exit status: 0 every answer right, 1 some answer not right, 2 bad grader input (nothing graded), 3 a submission could not be loaded. See docs/grading.md.",
    )
    parser.add_argument("submissions", nargs="+", metavar="SUBMISSION", help="a folder holding midterm.py (and its queue.py, graph.py, ...)")
    parser.add_argument("--worlds", type=_worlds, default=20, metavar="N|DIR", help="how many random worlds (default 20), or a folder of JSON world files")
    parser.add_argument("--seed", type=_non_negative_int("--seed"), default=0, help="the worlds' seed (default 0): the same seed gives the same worlds on every platform")
    parser.add_argument("--kinds", type=_kinds, default=WORLD_KINDS, metavar="K1,K2", help=f"kinds of random world, cycled (default all: {','.join(WORLD_KINDS)})")
    parser.add_argument("--time-limit", type=_positive_float("--time-limit"), default=30.0, metavar="T", help="seconds per call, constructor and plan (default 30); a call over it is killed")
    parser.add_argument("--memory-limit", type=_non_negative_int("--memory-limit"), default=4096, metavar="MB", help="address-space cap of each child in MiB (default 4096; 0: none)")
    parser.add_argument("--jobs", type=_positive_int("--jobs"), default=os.cpu_count() or 1, metavar="N", help="child processes at once (default: the number of cores); results do not depend on it")
    parser.add_argument("--worlds-per-child", type=_positive_int("--worlds-per-child"), default=20, metavar="K", help="consecutive worlds one child process takes (default 20)")
    parser.add_argument("--obstacles", choices=("tuples", "objects"), default="tuples", help="pass obstacles as (x, y, r) tuples (default) or as objects with .x .y .r, as the course's main.py makes them")
    parser.add_argument("--no-draw", action="store_true", help="do not check G.draw(ax)")
    parser.add_argument("--max-ratio", type=_positive_float("--max-ratio"), default=None, metavar="R", help="a valid path longer than R times the optimum is graded too_long (default: any length)")
    parser.add_argument("--report", metavar="DIR", help="write DIR/report.md and a PNG per answer that is not right")
    parser.add_argument("--json", action="store_true", help="print the results as JSON on stdout instead of the table")
    parser.add_argument("--gradescope", metavar="FILE", help="write Gradescope's results.json (one SUBMISSION only)")
    parser.add_argument("--points-per-world", type=_positive_float("--points-per-world"), default=1.0, metavar="P", help="points of a right answer (default 1)")
    parser.add_argument("--save-worlds", metavar="DIR", help="also write the worlds as JSON world files (with their answers) to DIR")
    parser.add_argument("--quiet", action="store_true", help="no progress on stderr")
    return parser


def load_worlds(folder: str) -> list[GeneratedWorld]:
    """The JSON world files of ``folder`` (sorted by name) with their answers (read from the
    files' ``solvable`` and ``optimal_length`` where present, else computed)."""
    names = sorted(f for f in os.listdir(folder) if f.endswith(".json"))
    if not names:
        raise _Usage(f"--worlds {folder}: no .json world files in the folder")
    worlds = []
    for name in names:
        try:
            worlds.append(GeneratedWorld.from_scenario(load_world(os.path.join(folder, name))))
        except (TypeError, ValueError) as error:
            raise _Usage(f"--worlds {folder}: {error}") from None
    return worlds


def _check_submissions(paths: Sequence[str]) -> None:
    for path in paths:
        if not os.path.exists(path):
            raise _Usage(f"submission {path!r}: no such folder")
        if not os.path.isdir(path):
            raise _Usage(f"submission {path!r}: not a folder (give the folder that holds midterm.py)")


def _display_names(paths: Sequence[str]) -> list[str]:
    """The folders' own names where they are distinct, else their paths as given."""
    names = [os.path.basename(os.path.abspath(p)) for p in paths]
    if len(set(names)) == len(names):
        return names
    return [os.path.normpath(p) for p in paths]


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return _run(args)
    except _Usage as error:
        print(f"{parser.prog}: error: {error}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print(f"{parser.prog}: interrupted (every child process was ended)", file=sys.stderr)
        return 130


def _run(args: argparse.Namespace) -> int:
    began = time.perf_counter()
    _check_submissions(args.submissions)
    if args.gradescope and len(args.submissions) != 1:
        raise _Usage(f"--gradescope grades one SUBMISSION, got {len(args.submissions)}")
    say = (lambda text: None) if args.quiet else (lambda text: print(text, file=sys.stderr, flush=True))
    if isinstance(args.worlds, str):
        worlds = load_worlds(args.worlds)
        say(f"grade: {len(worlds)} worlds from {args.worlds}")
    else:
        say(f"grade: making {args.worlds} worlds (seed {args.seed}) with their answers")
        worlds = world_series(args.worlds, args.seed, args.kinds)
    if args.save_worlds:
        os.makedirs(args.save_worlds, exist_ok=True)
        for i, world in enumerate(worlds):
            save_world(world, os.path.join(args.save_worlds, f"{i:04d}-{world.name}.json"))
    options = GradeOptions(
        time_limit=args.time_limit, memory_mb=args.memory_limit, draw=not args.no_draw, obstacles_as=args.obstacles,
        worlds_per_child=args.worlds_per_child, max_ratio=args.max_ratio,
    )
    names = _display_names(args.submissions)
    step = max(1, (len(names) * len(worlds)) // 10)

    def progress(name: str, result: WorldResult, done: int, total: int) -> None:
        if not result.right and result.status != "broken":  # broken: said once, at the end
            say(f"grade: {name}: world {result.index} ({result.world.name}): {result.status}: {result.message}")
        if done % step == 0 or done == total:
            say(f"grade: [{done}/{total}] answers graded")

    say(f"grade: {len(names)} submission(s) x {len(worlds)} worlds, {args.jobs} at a time")
    submissions = grade_submissions(args.submissions, worlds, options, jobs=args.jobs, names=names, progress=progress)
    for sub in submissions:
        if sub.broken:
            say(f"grade: {sub.name}: could not be graded: {sub.broken}")
    run = {
        "seed": args.seed if not isinstance(args.worlds, str) else None, "worlds": len(worlds), "world_files": args.worlds if isinstance(args.worlds, str) else None,
        "kinds": list(args.kinds), "time_limit": args.time_limit, "memory_limit_mb": args.memory_limit, "obstacles": args.obstacles,
        "draw": not args.no_draw, "max_ratio": args.max_ratio, "points_per_world": args.points_per_world,
    }
    if args.json:
        print(results_json(submissions, run))
    else:
        print(summary_table(submissions, args.points_per_world))
        text = failures_text(submissions)
        if text:
            print()
            print(text)
    if args.report:
        path = write_report(args.report, submissions, run, args.points_per_world)
        say(f"grade: report written to {path}")
    if args.gradescope:
        folder = os.path.dirname(os.path.abspath(args.gradescope))
        os.makedirs(folder, exist_ok=True)
        with open(args.gradescope, "w", encoding="utf-8") as handle:
            handle.write(gradescope_json(submissions[0], args.points_per_world, run, time.perf_counter() - began))
        say(f"grade: Gradescope results written to {args.gradescope}")
    return exit_status(submissions)
