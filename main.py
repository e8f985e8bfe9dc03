"""Command line: plan a world with the RRT and show or save the figure.

    python main.py                          # the course's example, figure on screen
    python main.py --save out.png           # ... saved instead
    python main.py --world examples/forest.json --seed 3 --pr 0.05
    python main.py --world examples/narrow_gap.json --algorithm rrt_connect --shortcut
    python main.py --two-robots --animate swap.gif   # two robots on a grid (multirobot.py, draw_two_robots.py)
    python main.py --world examples/bug_trap.json --animate run.gif   # tree growing, then the robot

Without a display the figure is saved (default ``rrt_plan.png``) and the file named.
A bad world file or bad planner input prints one line and exits with status 2.
"""

from __future__ import annotations

import argparse
import os
import sys
from typing import NoReturn, Sequence

from world_files import COURSE_EXAMPLE, World, load_world

DEFAULT_FIGURE = "rrt_plan.png"
NON_INTERACTIVE_BACKENDS = {"agg", "pdf", "ps", "svg", "cairo", "template", "pgf"}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description="Plan a path for a disk robot among disk obstacles with an exact RRT.")
    parser.add_argument("--world", metavar="FILE.json", help="world file (format of ../shared/scenarios); default: the course's example")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0; the same seed gives the same tree and path)")
    parser.add_argument("--pr", type=float, default=0.1, help="goal-sampling probability in [0, 1] (default 0.1)")
    parser.add_argument("--max-iterations", type=int, default=None, help="iteration limit (default: the planner's)")
    parser.add_argument("--time-limit", type=float, default=None, help="time limit in seconds (default: the planner's)")
    parser.add_argument("--algorithm", metavar="NAME", default="rrt", help="planner: rrt (default), rrt_connect or prm")
    parser.add_argument("--shortcut", action="store_true", help="shorten the path found by exact shortcutting")
    parser.add_argument("--save", metavar="FILE.png", help="save the figure there instead of showing it")
    parser.add_argument("--two-robots", action="store_true", help="plan the two-robot grid example instead (see README)")
    parser.add_argument("--animate", metavar="FILE.gif", help="also write an animation (with --two-robots: of the two robots)")
    from draw_two_robots import add_cli_arguments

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


def _planner_label(args: argparse.Namespace) -> str:
    """The planner's name for figure titles, e.g. "RRT, pr 0.1" or "PRM + shortcut"."""
    name = {"rrt": f"RRT, pr {args.pr:g}", "rrt_connect": "RRT-Connect", "prm": "PRM"}.get(args.algorithm, args.algorithm)
    return name + (" + shortcut" if args.shortcut else "")


def plan_world(world: World, args: argparse.Namespace):
    """Build the planner for ``world`` from the options and run it; returns (planner, G, p)."""
    from midterm import CircularMobileRobotPathPlanning

    options = {"pr": args.pr, "seed": args.seed, "algorithm": args.algorithm, "shortcut": args.shortcut}
    if args.max_iterations is not None:
        options["max_iterations"] = args.max_iterations
    if args.time_limit is not None:
        options["time_limit"] = args.time_limit
    planner = CircularMobileRobotPathPlanning(world.robot_radius, world.Xmax, world.Ymax, world.obstacles, **options)
    G, p = planner.plan(world.qI, world.qG)
    return planner, G, p


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.two_robots:
        from draw_two_robots import run_demo

        return run_demo(args, show=args.save is None and _has_display())
    try:
        if args.animate:
            from animation import check_animation_target

            check_animation_target(args.animate)  # before planning: a .mp4 without ffmpeg fails at once
        world = load_world(args.world) if args.world else COURSE_EXAMPLE
        planner, G, p = plan_world(world, args)
    except (ValueError, TypeError) as error:
        _fail(str(error))
    result = planner.last_result
    print(f"world {world.name}: {result.reason} after {result.iterations} iterations, {result.seconds:.3f} s, tree of {result.tree_size} vertices")
    if p:
        print(f"path ({len(p)} vertices, length {result.path_length:.4f}):")
        print(format_path(p))
    else:
        print("no path")
    motions = None
    if p:
        from motion_plan import format_motions, motions_from_path, total_rotation

        motions = motions_from_path(world.qI, world.qG, p)
        print(f"motion plan ({len(motions)} motions, total rotation {total_rotation(motions):.3f} rad):")
        print(format_motions(motions))

    import matplotlib

    if args.animate:
        # the animation is written, not shown; the static figure only with --save
        matplotlib.use("Agg")
        from animation import write_plan_animation

        title = f"{world.name}: {_planner_label(args)}, seed {args.seed}"
        write_plan_animation(args.animate, world.robot_radius, world.Xmax, world.Ymax, world.obstacles, world.qI, world.qG, G, p, motions, title=title, progress=sys.stderr)
        print(f"animation saved to {args.animate}")
        if args.save is None:
            return 0

    show = args.save is None and _has_display()
    if not show:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from draw_cspace import draw_plan

    fig, ax = plt.subplots(figsize=(8, 8 * world.Ymax / world.Xmax + 0.5))
    title = f"{world.name}: {_planner_label(args)}, seed {args.seed}" + ("" if p else " (no path)")
    draw_plan(ax, world.robot_radius, world.Xmax, world.Ymax, world.obstacles, world.qI, world.qG, G, p, title=title)
    fig.tight_layout()
    if show:
        plt.show()
    else:
        target = args.save or DEFAULT_FIGURE
        fig.savefig(target, dpi=120)
        print(f"figure saved to {target}" + ("" if args.save else " (no display)"))
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
