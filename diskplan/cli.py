"""Command line: plan a world with any registered planner, print the path and the motion
plan, and show or save the figure (``python main.py`` or ``python -m diskplan``).

    python main.py                          # the course's example, figure on screen
    python main.py --save out.png           # ... saved instead
    python main.py --world examples/forest.json --seed 3 --pr 0.05
    python main.py --world examples/narrow_gap.json --algorithm rrt_connect --shortcut
    python main.py --world examples/needle_gap.json --algorithm shortest   # the exact optimum
    python main.py --world examples/barrier.json   # no path: the proof, drawn
    python main.py --world examples/forest.json --beside shortest   # RRT and the optimum side by side
    python main.py --two-robots --animate swap.gif   # two robots on a grid (diskplan.multirobot)
    python main.py --world examples/bug_trap.json --animate run.gif   # tree growing, then the robot

Without a display the figure is saved (default ``rrt_plan.png``) and the file named.
A bad world file or bad planner input prints one line and exits with status 2.
"""

from __future__ import annotations

import argparse
import os
import sys
from typing import Any, NoReturn
from collections.abc import Sequence

from diskplan.drawing.animation import check_animation_target, write_plan_animation
from diskplan.drawing.cspace import draw_plan
from diskplan.motion.motion_plan import format_motions, motions_from_path, total_rotation
from diskplan.multirobot.demo import add_cli_arguments, run_demo
from diskplan.path_planning import CircularMobileRobotPathPlanning
from diskplan.registry import PLANNERS, get_planner
from diskplan.world.scenario import COURSE_EXAMPLE, Scenario, load_world

__all__ = ["DEFAULT_FIGURE", "NON_INTERACTIVE_BACKENDS", "build_parser", "format_path", "plan_world", "main"]


DEFAULT_FIGURE = "rrt_plan.png"
NON_INTERACTIVE_BACKENDS = {"agg", "pdf", "ps", "svg", "cairo", "template", "pgf"}


def build_parser() -> argparse.ArgumentParser:
    planners = "; ".join(f"{name}: {cls.summary}" for name, cls in PLANNERS.items())
    parser = argparse.ArgumentParser(
        description="Plan a path for a disk robot among disk obstacles with an exact planner, print the path and the motion plan, and show or save the figure.",
        epilog=f"planners (--algorithm, --beside): {planners}. World files: JSON, the format of docs/worlds.md; examples in examples/.",
    )
    parser.add_argument("--world", metavar="FILE.json", help="world file (JSON, see docs/worlds.md; examples in examples/); default: the course's example")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0; the same seed gives the same tree and path)")
    parser.add_argument("--pr", type=float, default=0.1, help="goal-sampling probability in [0, 1] (default 0.1)")
    parser.add_argument("--max-iterations", type=int, default=None, help="iteration limit (default: the planner's)")
    parser.add_argument("--time-limit", type=float, default=None, help="time limit in seconds (default: the planner's)")
    parser.add_argument("--algorithm", metavar="NAME", default="rrt", help=f"planner: {', '.join(PLANNERS)} (default rrt; see below)")
    parser.add_argument("--margin", type=float, default=0.0, metavar="M", help="the robot keeps at least M from obstacles and walls (default 0)")
    parser.add_argument("--length-tolerance", type=float, default=None, metavar="EPS", help="shortest: the path is at most (1 + EPS) times the optimum (default 1e-3)")
    parser.add_argument("--shortcut", action="store_true", help="shorten the path found by exact shortcutting")
    parser.add_argument("--beside", metavar="NAME", help="also plan with this algorithm and draw it in a second panel (e.g. shortest)")
    parser.add_argument("--save", metavar="FILE.png", help="save the figure there instead of showing it")
    parser.add_argument("--two-robots", action="store_true", help="plan the two-robot grid example instead (see README)")
    parser.add_argument("--animate", metavar="FILE.gif", help="also write an animation (with --two-robots: of the two robots)")

    add_cli_arguments(parser)
    return parser


def _fail(message: str) -> NoReturn:
    print(f"error: {message}", file=sys.stderr)
    raise SystemExit(2)


def _has_display() -> bool:
    """Whether a figure window can be shown (a GUI backend and, on Linux, a display)."""
    import matplotlib

    backend = matplotlib.get_backend().lower()
    if backend in NON_INTERACTIVE_BACKENDS or backend.startswith("module://matplotlib_inline"):
        return False
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        return False
    return True


def format_path(path: Sequence[Sequence[float]]) -> str:
    """The path as ``(x, y) -> (x, y) ...`` with every float in full (round-trip) precision."""
    return " -> ".join(f"({x!r}, {y!r})" for x, y in path)


def _planner_label(args: argparse.Namespace, algorithm: str) -> str:
    """The planner's name for figure titles, e.g. "RRT, pr 0.1, seed 0" or "PRM + shortcut, seed 3"."""
    planner = get_planner(algorithm)
    name = planner.label + (f", pr {args.pr:g}" if "pr" in planner.options else "")
    return name + (" + shortcut" if args.shortcut else "") + (f", seed {args.seed}" if planner.samples or args.shortcut else "") + (f", margin {args.margin:g}" if args.margin else "")


def _summary(world: Scenario, result: Any) -> str:
    """One line on a planning call: the proof's time, or the reason and the effort."""
    if result.certificate is not None:
        return f"world {world.name}: no path exists, proved in {1000 * result.seconds:.2f} ms"
    return f"world {world.name}: {result.reason} after {result.iterations} iterations, {result.seconds:.3f} s, tree of {result.tree_size} vertices"


def _panel(ax: Any, world: Scenario, args: argparse.Namespace, algorithm: str, planner: Any, G: Any, p: list) -> None:
    """One planning call's figure on ``ax``."""

    result = planner.last_result
    title = f"{world.name}: {_planner_label(args, algorithm)}" + ("" if p else " (no path exists)" if result.certificate is not None else " (no path)")
    if p:
        title += f"\nlength {result.path_length:.4f}" + ("" if result.optimal_length is None else f" (optimum {result.optimal_length:.4f})")
    draw_plan(ax, world.robot_radius, world.Xmax, world.Ymax, world.obstacles, world.qI, world.qG, G, p, title=title, certificate=result.certificate, graph_label=get_planner(algorithm).graph_label, margin=args.margin)


def plan_world(world: Scenario, args: argparse.Namespace, algorithm: str | None = None):
    """Build the planner for ``world`` from the options (``algorithm`` overrides
    ``--algorithm``) and run it; returns (planner, G, p)."""

    options = {"pr": args.pr, "seed": args.seed, "algorithm": algorithm or args.algorithm, "shortcut": args.shortcut, "margin": args.margin}
    if args.max_iterations is not None:
        options["max_iterations"] = args.max_iterations
    if args.time_limit is not None:
        options["time_limit"] = args.time_limit
    if args.length_tolerance is not None:
        options["length_tolerance"] = args.length_tolerance
    planner = CircularMobileRobotPathPlanning(world.robot_radius, world.Xmax, world.Ymax, world.obstacles, **options)
    G, p = planner.plan(world.qI, world.qG)
    return planner, G, p


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.two_robots:
        return run_demo(args, show=args.save is None and _has_display())
    try:
        if args.animate:
            check_animation_target(args.animate)  # before planning: a .mp4 without ffmpeg fails at once
        world = load_world(args.world) if args.world else COURSE_EXAMPLE
        planner, G, p = plan_world(world, args)
        beside = plan_world(world, args, args.beside) if args.beside else None
    except (ValueError, TypeError) as error:
        _fail(str(error))
    result = planner.last_result
    print(_summary(world, result))
    if p:
        optimum = "" if result.optimal_length is None else f", optimum {result.optimal_length:.6f}"
        print(f"path ({len(p)} vertices, length {result.path_length:.4f}{optimum}):")
        print(format_path(p))
    elif result.certificate is not None:
        sentence = str(result.certificate)
        print(f"{sentence[0].upper()}{sentence[1:]}: every path from qI to qG would cross it.")
    else:
        print("no path")
    motions = None
    if p:
        motions = motions_from_path(world.qI, world.qG, p)
        print(f"motion plan ({len(motions)} motions, total rotation {total_rotation(motions):.3f} rad):")
        print(format_motions(motions))

    import matplotlib

    if args.animate:
        # the animation is written, not shown; the static figure only with --save
        matplotlib.use("Agg")

        title = f"{world.name}: {_planner_label(args, args.algorithm)}"
        write_plan_animation(args.animate, world.robot_radius, world.Xmax, world.Ymax, world.obstacles, world.qI, world.qG, G, p, motions, title=title, progress=sys.stderr)
        print(f"animation saved to {args.animate}")
        if args.save is None:
            return 0

    show = args.save is None and _has_display()
    if not show:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = 1 if beside is None else 2
    fig, axes = plt.subplots(1, panels, figsize=(8 * panels, 8 * world.Ymax / world.Xmax + 0.5), squeeze=False)
    _panel(axes[0, 0], world, args, args.algorithm, planner, G, p)
    if beside is not None:
        print(f"beside it, {args.beside}: " + _summary(world, beside[0].last_result) + (f", path length {beside[0].last_result.path_length:.4f}" if beside[2] else ""))
        _panel(axes[0, 1], world, args, args.beside, *beside)
    fig.tight_layout()
    if show:
        plt.show()
    else:
        target = args.save or DEFAULT_FIGURE
        fig.savefig(target, dpi=120)
        print(f"figure saved to {target}" + ("" if args.save else " (no display)"))
    plt.close(fig)
    return 0
