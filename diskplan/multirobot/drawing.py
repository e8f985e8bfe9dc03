"""Pictures of two-robot plans, and the demo that ``main.py --two-robots`` runs.

The plans are those of :class:`multirobot.TwoRobotGridPlanning`: joint states
``(x1, y1, x2, y2)``. :func:`draw_two_robot_plan` draws both paths and the disks at a few
steps, :func:`draw_two_robot_snapshot` one step, :func:`two_robot_figure` the whole plan
above zoomed snapshots of where the robots pass closest, :func:`animate_two_robot_plan`
writes a GIF; :func:`run_demo` plans :data:`multirobot.COOPERATIVE_EXAMPLE` and shows or
saves its figure (:func:`add_cli_arguments` adds its options to main's parser).
matplotlib is imported only inside these functions.
"""

from __future__ import annotations

from typing import Any
from collections.abc import Callable, Sequence

import numpy as np

from diskplan.drawing.cspace import draw_circular_obstacles
from diskplan.multirobot.planner import TwoRobotGridPlanning

__all__ = ["draw_two_robot_plan", "draw_two_robot_snapshot", "two_robot_figure", "interaction_steps", "animate_two_robot_plan"]


_COLOURS = ("tab:blue", "tab:orange")


def _draw_world(ax: Any, planner: TwoRobotGridPlanning, show_grid: bool = True) -> None:
    """Workspace box, obstacles and (faint) the free grid points."""
    from matplotlib.patches import Rectangle


    ax.add_patch(Rectangle((0, 0), planner.Xmax, planner.Ymax, fill=False, edgecolor="k", linewidth=1.0, zorder=1))
    draw_circular_obstacles(ax, planner.obstacles)
    if show_grid:
        pts = planner.free_grid_points()
        if len(pts) <= 20_000:
            ax.plot(pts[:, 0], pts[:, 1], ".", color="0.8", markersize=2, zorder=1)
    ax.set_xlim(0, planner.Xmax)
    ax.set_ylim(0, planner.Ymax)
    ax.set_aspect("equal")


def draw_two_robot_plan(
    ax: Any, planner: TwoRobotGridPlanning, plan: Sequence[Sequence[float]], snapshots: int | Sequence[int] = 5, title: str = ""
) -> None:
    """Both robots' paths in two colours and their disks at a few time steps.

    Args:
        ax: a matplotlib axis.
        planner: the planner that made the plan (for the world and r).
        plan: joint states (x1, y1, x2, y2) as returned by ``plan`` (empty: world only).
        snapshots: how many time steps (evenly spaced, first and last included) show the
            disks, or the list of steps; each disk is labelled with its step.
        title: the axis title.
    """
    from matplotlib.patches import Circle

    _draw_world(ax, planner)
    if plan:
        states = np.asarray(plan, dtype=float)
        if isinstance(snapshots, (int, np.integer)):
            steps = sorted({int(round(k)) for k in np.linspace(0, len(states) - 1, max(2, int(snapshots)))})
        else:
            steps = sorted({int(k) for k in snapshots if 0 <= int(k) < len(states)})
        for robot, colour in enumerate(_COLOURS):
            xy = states[:, 2 * robot : 2 * robot + 2]
            # Robot 1 wide and solid, robot 2 narrow and dashed on top: shared stretches of
            # the two paths stay visible.
            style = dict(lw=4.0, alpha=0.7) if robot == 0 else dict(lw=1.8, linestyle="--")
            ax.plot(xy[:, 0], xy[:, 1], color=colour, zorder=3, label=f"robot {robot + 1}", **style)
            # Step labels above the disks for robot 1, below for robot 2, so they do not collide.
            offset = (0, 9) if robot == 0 else (0, -9)
            for rank, k in enumerate(steps):
                alpha = 0.15 + 0.45 * rank / max(1, len(steps) - 1)
                ax.add_patch(Circle(xy[k], planner.robot_radius, facecolor=colour, edgecolor=colour, alpha=alpha, zorder=4))
                ax.annotate(str(k), xy[k], xytext=offset, textcoords="offset points", ha="center", va="center",
                            fontsize=7, color=colour, zorder=5)
            ax.plot(*xy[0], "o", color=colour, markersize=4, zorder=5)
            ax.plot(*xy[-1], "*", color=colour, markersize=11, markeredgecolor="k", zorder=5)
        ax.legend(loc="upper right", fontsize=8)
    if title:
        ax.set_title(title)


def draw_two_robot_snapshot(ax: Any, planner: TwoRobotGridPlanning, plan: Sequence[Sequence[float]], step: int,
                            window: tuple[float, float, float, float] | None = None) -> None:
    """The world with both robots' disks at joint state ``step`` of ``plan`` (and the move
    to the next state as arrows); ``window = (xmin, xmax, ymin, ymax)`` zooms in."""
    from matplotlib.patches import Circle

    _draw_world(ax, planner)
    states = np.asarray(plan, dtype=float)
    for robot, colour in enumerate(_COLOURS):
        xy = states[step, 2 * robot : 2 * robot + 2]
        ax.add_patch(Circle(xy, planner.robot_radius, facecolor=colour, edgecolor="k", alpha=0.8, zorder=4))
        if step + 1 < len(states):
            nxt = states[step + 1, 2 * robot : 2 * robot + 2]
            if np.any(nxt != xy):
                ax.annotate("", xy=nxt, xytext=xy, arrowprops=dict(arrowstyle="->", color="k", lw=1.0), zorder=5)
    if window is not None:
        ax.set_xlim(window[0], window[1])
        ax.set_ylim(window[2], window[3])
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(f"step {step}", fontsize=8)


def two_robot_figure(planner: TwoRobotGridPlanning, plan: Sequence[Sequence[float]], title: str = "", panels: int = 8) -> Any:
    """A figure: the whole plan on top (:func:`draw_two_robot_plan`) and, below, ``panels``
    zoomed snapshots of the stretch where the robots are closest. Returns the figure."""
    import matplotlib.pyplot as plt

    if not plan:
        fig, ax = plt.subplots(figsize=(8, 8 * planner.Ymax / planner.Xmax + 0.5))
        draw_two_robot_plan(ax, planner, plan, title=title)
        return fig
    steps = interaction_steps(plan, panels)
    fig = plt.figure(figsize=(10, 9 * planner.Ymax / planner.Xmax + 1.6))
    grid = fig.add_gridspec(2, len(steps), height_ratios=(5.0, 1.0))
    draw_two_robot_plan(fig.add_subplot(grid[0, :]), planner, plan, snapshots=6, title=title)
    states = np.asarray(plan, dtype=float)[steps[0] : steps[-1] + 2]
    pad = planner.robot_radius + 1.5 * max(planner.dx, planner.dy)
    xs, ys = states[:, 0::2], states[:, 1::2]
    window = (xs.min() - pad, xs.max() + pad, ys.min() - pad, ys.max() + pad)
    for column, step in enumerate(steps):
        draw_two_robot_snapshot(fig.add_subplot(grid[1, column]), planner, plan, step, window)
    fig.tight_layout()
    return fig


def interaction_steps(plan: Sequence[Sequence[float]], count: int) -> list[int]:
    """``count`` steps spread over the stretch of ``plan`` where the robots are closest
    (within 1.5 times their smallest distance plus one grid unit of it)."""
    states = np.asarray(plan, dtype=float)
    gaps = np.hypot(states[:, 0] - states[:, 2], states[:, 1] - states[:, 3])
    near = np.flatnonzero(gaps <= 1.5 * gaps.min() + 1.0)
    first, last = int(near.min()), int(near.max())
    return sorted({int(round(k)) for k in np.linspace(first, last, count)})


def animate_two_robot_plan(
    planner: TwoRobotGridPlanning,
    plan: Sequence[Sequence[float]],
    filename: str,
    *,
    frames_per_step: int = 4,
    fps: int = 12,
    dpi: float = 80,
    progress: Callable[[int, int], None] | None = None,
) -> int:
    """Write a GIF of the two robots moving along ``plan`` (matplotlib's Pillow writer).

    Between joint states both robots move at constant speed, starting and ending together
    (the timing ``check="timed"`` verifies). Args: ``frames_per_step`` frames per joint
    step, ``fps`` frames per second, ``dpi`` the frames' resolution, ``progress(frame,
    total)`` called per frame (e.g. to report on stderr). Returns the number of frames
    written. ValueError for an empty plan or a file name not ending in ``.gif``.
    """
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter
    from matplotlib.patches import Circle

    if not plan:
        raise ValueError("plan is empty: nothing to animate")
    if not str(filename).lower().endswith(".gif"):
        raise ValueError(f"the two-robot animation is a GIF: {filename!r} must end in .gif")
    if frames_per_step < 1:
        raise ValueError(f"frames_per_step must be at least 1, got {frames_per_step!r}")
    states = np.asarray(plan, dtype=float)
    # Positions at every frame: linear interpolation between consecutive joint states.
    t = np.arange((len(states) - 1) * frames_per_step + 1) / frames_per_step
    k = np.minimum(t.astype(int), len(states) - 2) if len(states) > 1 else np.zeros(len(t), dtype=int)
    frac = (t - k)[:, None]
    positions = states[k] + frac * (states[np.minimum(k + 1, len(states) - 1)] - states[k])

    fig, ax = plt.subplots(figsize=(6, 6 * planner.Ymax / planner.Xmax + 0.4))
    _draw_world(ax, planner)
    for robot, colour in enumerate(_COLOURS):
        ax.plot(states[:, 2 * robot], states[:, 2 * robot + 1], "-", color=colour, lw=1.0, alpha=0.6, zorder=3)
    disks = [
        ax.add_patch(Circle(positions[0, 2 * n : 2 * n + 2], planner.robot_radius, facecolor=c, edgecolor="k", zorder=5))
        for n, c in enumerate(_COLOURS)
    ]
    label = ax.set_title("")

    def update(frame: int):
        for n, disk in enumerate(disks):
            disk.center = tuple(positions[frame, 2 * n : 2 * n + 2])
        label.set_text(f"step {t[frame]:.2f} of {len(states) - 1}")
        return (*disks, label)

    animation = FuncAnimation(fig, update, frames=len(positions), blit=False)
    animation.save(filename, writer=PillowWriter(fps=fps), dpi=dpi, progress_callback=progress)
    plt.close(fig)
    return len(positions)
