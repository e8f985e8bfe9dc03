"""The command line's ``--two-robots`` demo: plan the cooperative example, print, draw.
"""

from __future__ import annotations

import sys
from typing import Any

from diskplan.multirobot.drawing import animate_two_robot_plan, two_robot_figure
from diskplan.multirobot.planner import CHECKS, COOPERATIVE_EXAMPLE, SEARCHES, format_joint_plan

__all__ = ["add_cli_arguments", "DEFAULT_FIGURE", "run_demo"]


# -------------------------------------------------------------- command line
def add_cli_arguments(parser: Any) -> None:
    """The two-robot options of ``main.py`` (``--two-robots`` itself and ``--animate`` are main's)."""
    group = parser.add_argument_group("two robots (with --two-robots)")
    group.add_argument("--check", choices=CHECKS, default="segments", help="robot-robot check (default segments)")
    group.add_argument("--allow-wait", action="store_true", help="let one robot stay put while the other moves")
    group.add_argument("--search", choices=SEARCHES, default="astar", help="search frontier (default astar)")


def _stderr_progress(frame: int, total: int) -> None:
    """Report every tenth of the frames on stderr."""
    step = max(1, total // 10)
    if frame % step == 0 or frame == total - 1:
        print(f"animation: frame {frame + 1} of {total}", file=sys.stderr, flush=True)


DEFAULT_FIGURE = "two_robots.png"


def run_demo(args: Any, show: bool = False) -> int:
    """Plan the cooperative example, print the plan, draw it (and animate it); exit status.

    ``args`` may carry ``check``, ``allow_wait``, ``search``, ``save`` (figure file) and
    ``animate`` (GIF file); missing ones take their defaults. ``show``: open a window
    instead of saving (only when there is a display and no ``save``).
    """
    example = COOPERATIVE_EXAMPLE
    check = getattr(args, "check", "segments")
    allow_wait = bool(getattr(args, "allow_wait", False))
    search = getattr(args, "search", "astar")
    save = getattr(args, "save", None)
    animate = getattr(args, "animate", None)
    if animate and not str(animate).lower().endswith(".gif"):
        # Checked before planning so that a wrong name fails at once.
        print(f"error: --animate with --two-robots writes a GIF: {animate!r} must end in .gif", file=sys.stderr)
        return 2
    planner = example.planner(check=check, allow_wait=allow_wait, search=search)
    plan = planner.plan(example.start_1, example.goal_1, example.start_2, example.goal_2)
    result = planner.last_result
    print(
        f"two robots, {example.name} ({int(planner.free.sum())} free grid points, {len(example.obstacles)} obstacles, "
        f"check {check}, {'waiting allowed' if allow_wait else 'no waiting'}, {search}): {result.reason}, "
        f"{result.expanded} expanded states, {result.seconds:.3f} s"
    )
    if plan:
        print("joint plan (step: robot 1, robot 2):")
        print(format_joint_plan(plan))

    import matplotlib

    if not show:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    title = f"two robots, {example.name}: {result.reason}" + (f" ({check})" if plan else "")
    fig = two_robot_figure(planner, plan, title=title)
    fig.tight_layout()
    if show:
        plt.show()
    else:
        target = save or DEFAULT_FIGURE
        fig.savefig(target, dpi=120)
        print(f"figure saved to {target}" + ("" if save else " (no display)"))
    plt.close(fig)
    if animate:
        if not plan:
            print("no plan: nothing to animate", file=sys.stderr)
            return 1
        frames = animate_two_robot_plan(planner, plan, animate, progress=_stderr_progress)
        print(f"animation ({frames} frames) saved to {animate}")
    return 0
