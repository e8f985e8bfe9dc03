"""Animations of a planning run: the tree growing, then the robot driving the motion plan.

    from animation import write_plan_animation
    write_plan_animation("run.gif", r, Xmax, Ymax, obstacles, qI, qG, G, p, motions)

The first part replays the tree in the order its vertices were inserted (vertex ids are
insertion order; an edge split inserts a vertex inside an existing edge, so a segment
is shown from the moment the edge that contains it was added). The second part moves
the robot, a disk with a heading line, along tau(s) of :mod:`motion_plan`: rotations in
place, then translations, ending at the goal's configuration. Frame counts are bounded
(big trees are subsampled), so the file size does not grow with the tree.

GIFs are written with matplotlib's Pillow writer (no dependency beyond matplotlib);
``.mp4`` needs ffmpeg, and :func:`check_animation_target` says so when it is missing.
"""

from __future__ import annotations

import math
import os
from collections import deque
from dataclasses import dataclass
from typing import Any, TextIO
from collections.abc import Callable, Sequence

import numpy as np

from diskplan.drawing.cspace import draw_circular_obstacles, draw_cspace_boundary, draw_cspace_obstacles, draw_robot
from diskplan.motion.motion_plan import Motion, motion_parameterisation, motions_from_path

__all__ = ["ANIMATION_FORMATS", "TreeReplay", "tree_replay", "check_animation_target", "PlanAnimation", "animate_plan", "write_plan_animation"]


#: file extensions that can be written, and the matplotlib writer for each
ANIMATION_FORMATS = {".gif": "pillow", ".mp4": "ffmpeg"}


# ------------------------------------------------------------------ the tree
@dataclass
class TreeReplay:
    """The tree's segments in the order they appeared.

    Attributes:
        vertices: (n, 2) array of vertex positions in insertion order.
        segments: (m, 2, 2) array of edge segments, sorted by ``appears_at``.
        appears_at: (m,) int array: a segment is on screen once the tree has at least
            this many vertices.
    """

    vertices: np.ndarray
    segments: np.ndarray
    appears_at: np.ndarray

    def segments_at(self, count: int) -> np.ndarray:
        """(k, 2, 2): the segments on screen when the tree had ``count`` vertices."""
        return self.segments[: int(np.searchsorted(self.appears_at, count, side="right"))]


def tree_replay(G: Any, root: int = 0) -> TreeReplay:
    """Reconstruct how the tree ``G`` grew from its final state.

    Vertex ids are insertion order. An RRT edge split inserts vertex w inside the edge
    parent -> child, so the final edge (u, c) is part of an edge that existed as soon as
    any vertex of the subtree below c existed: it appears when the tree has
    ``1 + min(ids in the subtree of c)`` vertices. Edges not reachable from ``root`` (a
    general graph) appear with their later endpoint.

    Args:
        G: a graph with ``vertices`` ((n, 2) array) and ``get_edges()`` (pairs of ids).
        root: the tree's root id (the planner's root is vertex 0).

    Returns:
        A :class:`TreeReplay`; for an empty graph, empty arrays.
    """
    vertices = np.asarray(G.vertices, dtype=float).reshape(-1, 2).copy()
    n = len(vertices)
    edges = np.asarray(G.get_edges(), dtype=np.int64).reshape(-1, 2)
    if n == 0 or len(edges) == 0:
        return TreeReplay(vertices, np.empty((0, 2, 2)), np.empty(0, dtype=np.int64))
    neighbours: list[list[int]] = [[] for _ in range(n)]
    for u, v in edges.tolist():
        neighbours[u].append(v)
        neighbours[v].append(u)
    parent = np.full(n, -1, dtype=np.int64)
    seen = np.zeros(n, dtype=bool)
    order = []
    if 0 <= root < n:
        seen[root] = True
        queue = deque([root])
        while queue:
            vid = queue.popleft()
            order.append(vid)
            for other in neighbours[vid]:
                if not seen[other]:
                    seen[other] = True
                    parent[other] = vid
                    queue.append(other)
    subtree_min = np.arange(n, dtype=np.int64)
    for vid in reversed(order):  # children before parents
        up = parent[vid]
        if up >= 0 and subtree_min[vid] < subtree_min[up]:
            subtree_min[up] = subtree_min[vid]
    appears = np.empty(len(edges), dtype=np.int64)
    for slot, (u, v) in enumerate(edges.tolist()):
        if parent[v] == u:
            appears[slot] = subtree_min[v] + 1
        elif parent[u] == v:
            appears[slot] = subtree_min[u] + 1
        else:
            appears[slot] = max(u, v) + 1
    order_by_time = np.argsort(appears, kind="stable")
    segments = np.stack((vertices[edges[:, 0]], vertices[edges[:, 1]]), axis=1)[order_by_time]
    return TreeReplay(vertices, segments, appears[order_by_time])


# ------------------------------------------------------------------ writing
def check_animation_target(filename: str) -> str:
    """The matplotlib writer name for ``filename``; ValueError when it cannot be written.

    ``.gif`` always works (Pillow ships with matplotlib); ``.mp4`` needs ffmpeg on the
    PATH. Any other extension is refused.
    """
    import matplotlib.animation as mpl_animation

    extension = os.path.splitext(str(filename))[1].lower()
    if extension not in ANIMATION_FORMATS:
        raise ValueError(f"cannot write an animation to {filename!r}: use a .gif (or .mp4 where ffmpeg is installed)")
    writer = ANIMATION_FORMATS[extension]
    if not mpl_animation.writers.is_available(writer):
        raise ValueError(f"cannot write {filename!r}: .mp4 needs ffmpeg, which is not installed here; write a .gif instead")
    return writer


def _frame_counts(n_vertices: int, frames: int) -> np.ndarray:
    """Vertex counts to show: every count for small trees, else ``frames`` evenly spread."""
    if n_vertices <= 0 or frames <= 0:
        return np.zeros(0, dtype=np.int64)
    if n_vertices <= frames:
        return np.arange(1, n_vertices + 1)
    return np.unique(np.round(np.linspace(1, n_vertices, frames)).astype(np.int64))


def _shared_palette_gif_writer(fps: int) -> Any:
    """matplotlib's Pillow writer, with one palette for all frames and no dithering.

    The stock ``PillowWriter`` lets Pillow pick a palette per frame, so unchanged pixels
    change colour from frame to frame and the GIF cannot store only the differences (a
    170-frame run came to ~5 MB). With one palette (fitted to a sample of the frames)
    and ``optimize``, Pillow stores each frame as the changed rectangle with unchanged
    pixels transparent (the same run: ~0.3 MB). ``grab_frame`` takes the canvas as it
    is, because :meth:`PlanAnimation.save` has just drawn it, so nothing is drawn twice.

    The class is made on first use, so importing this module never imports matplotlib.
    """
    from matplotlib.animation import PillowWriter
    from PIL import Image

    class SharedPaletteGifWriter(PillowWriter):
        def grab_frame(self, **savefig_kwargs: Any) -> None:
            canvas = self.fig.canvas
            width, height = canvas.get_width_height(physical=True)
            rgba = np.asarray(canvas.buffer_rgba()).reshape(height, width, 4)
            self._frames.append(Image.fromarray(np.ascontiguousarray(rgba[:, :, :3])))

        def finish(self) -> None:
            if not self._frames:
                return
            sample = self._frames[:: max(1, len(self._frames) // 8)] + [self._frames[-1]]
            width, height = self._frames[0].size
            montage = Image.new("RGB", (width, height * len(sample)))
            for k, frame in enumerate(sample):
                montage.paste(frame, (0, k * height))
            palette = montage.quantize(colors=255, method=Image.Quantize.MEDIANCUT)
            frames = [frame.quantize(palette=palette, dither=Image.Dither.NONE) for frame in self._frames]
            frames[0].save(self.outfile, save_all=True, append_images=frames[1:], duration=int(1000 / self.fps), loop=0, optimize=True)

    return SharedPaletteGifWriter(fps=fps)


class PlanAnimation:
    """The frames of one planning run: tree growth, then the robot executing the plan.

    Built by :func:`animate_plan`. ``len(anim)`` frames; :meth:`save` writes a .gif
    (or .mp4 with ffmpeg); :meth:`func_animation` gives a matplotlib ``FuncAnimation``
    for showing it on screen or in a notebook; :meth:`close` closes the figure.

    Attributes:
        fig: the matplotlib figure.
        frames: the schedule, a list of ``(kind, value)``: ``("tree", count)`` shows the
            tree with ``count`` vertices, ``("tree-done", count)`` the finished tree (and
            the path), ``("robot", i)`` the robot at ``configurations[i]``.
        configurations: (k, 3) array of the robot's configurations tau(s) in the robot part.
    """

    def __init__(self, fig: Any, frames: list[tuple[str, int]], configurations: np.ndarray, update: Callable[..., tuple], artists: tuple, replay: TreeReplay | None):
        self.fig = fig
        self.frames = frames
        self.configurations = configurations
        self._update = update
        self._artists = artists  # (tree lines, tree vertices, then the overlays)
        self._replay = replay

    def __len__(self) -> int:
        return len(self.frames)

    def draw_frame(self, index: int) -> tuple:
        """Set the moving artists to frame ``index``; returns them (nothing is drawn)."""
        return self._update(self.frames[index])

    def func_animation(self, interval_ms: float = 66.0):
        """A ``matplotlib.animation.FuncAnimation`` over the frames (blitted)."""
        from matplotlib.animation import FuncAnimation

        return FuncAnimation(self.fig, self._update, frames=self.frames, interval=interval_ms, blit=True, repeat=False, cache_frame_data=False, init_func=lambda: self._artists)

    def save(self, filename: str, *, fps: int = 15, progress: TextIO | None = None) -> str:
        """Write the frames to ``filename`` at the figure's dpi; returns the name.

        A .gif is drawn with blitting (the static background once, then only the moving
        artists per frame) and written by matplotlib's Pillow writer with one shared
        palette; an .mp4 goes through ``FuncAnimation.save`` with ffmpeg.

        Args:
            fps: frames per second.
            progress: a text stream (e.g. ``sys.stderr``) for a line every ~10 % of frames.

        Raises:
            ValueError: the format cannot be written here (see :func:`check_animation_target`).
        """
        writer_name = check_animation_target(filename)
        if isinstance(fps, bool) or not isinstance(fps, (int, np.integer)) or fps < 1:
            raise ValueError(f"fps must be a positive int, got {fps!r}")
        total = len(self.frames)
        reported = [-1]

        def report(i: int, n: int) -> None:
            step = (10 * (i + 1)) // max(n, 1)
            if progress is not None and step != reported[0]:
                reported[0] = step
                print(f"animation: frame {i + 1} of {n}", file=progress, flush=True)

        if writer_name != "pillow":
            from matplotlib.animation import FFMpegWriter

            self.func_animation().save(filename, writer=FFMpegWriter(fps=fps), dpi=self.fig.dpi, progress_callback=report)
            return filename
        canvas = self.fig.canvas
        for artist in self._artists:
            artist.set_animated(True)  # left out of the background
        canvas.draw()
        # The tree only grows, so it is drawn incrementally into the background: each
        # frame adds the segments and vertices that are new since the last one. A tree
        # of 50 000 vertices would otherwise be redrawn in full for every frame.
        background = canvas.copy_from_bbox(self.fig.bbox)
        tree_lines, tree_points = self._artists[:2]
        replay = self._replay
        n_vertices = len(replay.vertices) if replay is not None else 0
        drawn_segments = drawn_vertices = 0
        writer = _shared_palette_gif_writer(fps)
        try:
            with writer.saving(self.fig, filename, self.fig.dpi):
                for i, frame in enumerate(self.frames):
                    overlays = self._update(frame, False)[2:]
                    canvas.restore_region(background)
                    count = frame[1] if frame[0] != "robot" else n_vertices
                    if replay is not None and count > drawn_vertices:
                        upto = int(np.searchsorted(replay.appears_at, count, side="right"))
                        tree_lines.set_segments(replay.segments[drawn_segments:upto])
                        tree_points.set_offsets(replay.vertices[drawn_vertices:count])
                        self.fig.draw_artist(tree_lines)
                        self.fig.draw_artist(tree_points)
                        background = canvas.copy_from_bbox(self.fig.bbox)
                        drawn_segments, drawn_vertices = upto, count
                    for artist in overlays:
                        if artist.get_visible():
                            self.fig.draw_artist(artist)
                    writer.grab_frame()
                    report(i, total)
        finally:
            for artist in self._artists:
                artist.set_animated(False)
            if self.frames:
                self._update(self.frames[-1])  # the tree artists hold the whole tree again
        return filename

    def close(self) -> None:
        """Close the figure."""
        import matplotlib.pyplot as plt

        plt.close(self.fig)


def animate_plan(
    robot_radius: float,
    Xmax: float,
    Ymax: float,
    obstacles: Any,
    qI: Sequence[float],
    qG: Sequence[float],
    G: Any,
    path: Sequence[Sequence[float]],
    motions: Sequence[Motion] | None = None,
    *,
    tree_frames: int = 60,
    motion_frames: int = 90,
    hold_frames: int = 8,
    title: str = "",
    width_inches: float = 6.4,
    dpi: float = 80,
) -> PlanAnimation:
    """Build the animation of one planning run (nothing is written yet).

    Args:
        robot_radius, Xmax, Ymax, obstacles: the world (obstacles as ``(x, y, r)``).
        qI, qG: start and goal, ``(x, y)`` or ``(x, y, theta)``.
        G: the planner's tree (``vertices``, ``get_edges()``), or None.
        path: the centre path (empty: the tree only, then "no path").
        motions: the motion plan; None: ``motions_from_path(qI, qG, path)``.
        tree_frames: at most this many frames of tree growth (big trees are subsampled
            evenly in insertion order; a tree this small gets one frame per vertex).
        motion_frames: frames of the robot driving the plan (s evenly spaced in [0, 1]).
        hold_frames: frames that hold the end of each part.
        title: shown above the axis.
        width_inches, dpi: figure width and resolution (6.4 in at 80 dpi: 512 pixels).

    Returns:
        A :class:`PlanAnimation` with at most tree_frames + motion_frames +
        2 hold_frames + 1 frames.

    The robot's rotations are timed as arcs of its rim (robot_radius * |angle|; for a
    point robot 2 % of the world's size per radian), translations by their length, so
    the rim moves at one speed throughout.
    """
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    from matplotlib.patches import Circle, Rectangle


    for name, value in (("tree_frames", tree_frames), ("motion_frames", motion_frames), ("hold_frames", hold_frames)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
            raise ValueError(f"{name} must be a non-negative int, got {value!r}")
    r = float(robot_radius)
    start = (float(qI[0]), float(qI[1]), float(qI[2]) if len(qI) >= 3 else 0.0)
    goal = (float(qG[0]), float(qG[1]), float(qG[2]) if len(qG) >= 3 else 0.0)
    has_path = path is not None and len(path) > 0
    if has_path and motions is None:
        motions = motions_from_path(qI, qG, path)
    replay = tree_replay(G) if G is not None else None
    counts = _frame_counts(len(replay.vertices), tree_frames) if replay is not None else np.zeros(0, dtype=np.int64)

    # the axis is about 0.8 in narrower than the figure (tick labels); title, x label and
    # the status line need about 1.1 in of height
    fig, ax = plt.subplots(figsize=(width_inches, max(width_inches - 0.8, 1.0) * Ymax / Xmax + 1.1), dpi=dpi)
    ax.add_patch(Rectangle((0, 0), Xmax, Ymax, fill=False, edgecolor="k", linewidth=1.0, zorder=1))
    ax.set_xlim(0, Xmax)
    ax.set_ylim(0, Ymax)
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    draw_circular_obstacles(ax, obstacles)
    draw_cspace_obstacles(ax, obstacles, r)
    draw_cspace_boundary(ax, r, Xmax, Ymax)
    draw_robot(ax, start, r, color="tab:blue", alpha=0.25)
    draw_robot(ax, goal, r, color="tab:red", alpha=0.25)
    if title:
        ax.set_title(title, fontsize="medium")
    fig.tight_layout(rect=(0, 0.2 / (fig.get_figheight()), 1, 1))  # room below for the status line

    tree_lines = LineCollection([], colors="0.6", linewidths=0.5, zorder=1.5)
    ax.add_collection(tree_lines)
    # vertex dots shrink for big trees, or they hide the edges under a grey blanket
    dot = 2.0 if replay is None or len(replay.vertices) <= 3000 else 0.4
    tree_points = ax.scatter(np.empty(0), np.empty(0), s=dot, c="0.5", linewidths=0, zorder=1.6)
    newest = ax.scatter(np.empty(0), np.empty(0), s=16, c="tab:orange", linewidths=0, zorder=1.7)
    (path_line,) = ax.plot([], [], "-", color="tab:green", lw=2.2, zorder=3)
    robot = Circle((start[0], start[1]), max(r, 0.01 * max(Xmax, Ymax)), facecolor="tab:blue", edgecolor="k", alpha=0.85, zorder=5, visible=False)
    ax.add_patch(robot)
    (heading,) = ax.plot([], [], "-", color="k", lw=1.8, zorder=6, solid_capstyle="round")
    status = fig.text(0.02, 0.04 / fig.get_figheight(), "", fontsize="small", va="bottom", family="monospace")
    artists = (tree_lines, tree_points, newest, path_line, robot, heading, status)

    heading_length = r if r > 0 else 0.03 * max(Xmax, Ymax)
    configurations = np.zeros((0, 3))
    if has_path:
        tau = motion_parameterisation(qI, motions, rotation_radius=r if r > 0 else 0.02 * max(Xmax, Ymax))
        s_values = np.linspace(0.0, 1.0, max(int(motion_frames), 2))
        configurations = tau(s_values)
        path_xy = np.asarray(path, dtype=float).reshape(-1, 2)
        # the motion in progress at each s: the last breakpoint not after it
        current = np.clip(np.searchsorted(tau.breakpoints, s_values, side="right") - 1, 0, max(len(motions) - 1, 0))

    frames: list[tuple[str, int]] = [("tree", int(c)) for c in counts]
    final_count = int(counts[-1]) if len(counts) else 0
    frames += [("tree-done", final_count)] * (hold_frames + 1)
    if has_path:
        frames += [("robot", i) for i in range(len(configurations))]
        frames += [("robot", len(configurations) - 1)] * hold_frames
    n_total = len(replay.vertices) if replay is not None else 0

    def show_robot(q: Sequence[float]) -> None:
        robot.set_center((q[0], q[1]))
        robot.set_visible(True)
        heading.set_data([q[0], q[0] + heading_length * math.cos(q[2])], [q[1], q[1] + heading_length * math.sin(q[2])])

    def update(frame: tuple[str, int], set_tree: bool = True) -> tuple:
        # set_tree=False leaves the tree artists alone (PlanAnimation.save draws the tree
        # incrementally; setting 10^4 segments per frame would dominate the run time)
        kind, value = frame
        if kind in ("tree", "tree-done"):
            if replay is not None and set_tree:
                tree_lines.set_segments(replay.segments_at(value))
                tree_points.set_offsets(replay.vertices[:value])
            newest.set_offsets(replay.vertices[value - 1 : value] if kind == "tree" and value else np.empty((0, 2)))
            path_line.set_data([], [])
            robot.set_visible(False)
            heading.set_data([], [])
            status.set_text(f"RRT tree: {value} of {n_total} vertices")
            if kind == "tree-done":
                if has_path:
                    path_line.set_data(path_xy[:, 0], path_xy[:, 1])
                    status.set_text(f"RRT tree: {value} vertices; path of {len(path_xy)} vertices")
                    show_robot(start)
                else:
                    status.set_text(f"RRT tree: {value} vertices; no path found")
        else:
            if replay is not None and set_tree:
                tree_lines.set_segments(replay.segments)
                tree_points.set_offsets(replay.vertices)
            newest.set_offsets(np.empty((0, 2)))
            path_line.set_data(path_xy[:, 0], path_xy[:, 1])
            q = configurations[value]
            show_robot(q)
            if not motions:
                status.set_text("already at the goal: no motion")
            elif value == len(configurations) - 1:
                status.set_text(f"at the goal ({q[0]:.2f}, {q[1]:.2f}, {q[2]:+.2f}) after {len(motions)} motions")
            else:
                kind_m, amount = motions[int(current[value])]
                text = f"R({amount:+.3f})" if kind_m == "R" else f"T({amount:.3f})"
                status.set_text(f"motion {int(current[value]) + 1} of {len(motions)}: {text}  at ({q[0]:.2f}, {q[1]:.2f}, {q[2]:+.2f})")
        return artists

    return PlanAnimation(fig, frames, configurations, update, artists, replay)


def write_plan_animation(
    filename: str,
    robot_radius: float,
    Xmax: float,
    Ymax: float,
    obstacles: Any,
    qI: Sequence[float],
    qG: Sequence[float],
    G: Any,
    path: Sequence[Sequence[float]],
    motions: Sequence[Motion] | None = None,
    *,
    fps: int = 15,
    progress: TextIO | None = None,
    **options: Any,
) -> str:
    """:func:`animate_plan`, :meth:`PlanAnimation.save`, and close the figure.

    ``options`` go to :func:`animate_plan` (``tree_frames``, ``motion_frames``,
    ``hold_frames``, ``title``, ``width_inches``, ``dpi``). Returns ``filename``.

    Raises:
        ValueError: the format cannot be written here, or a frame option is bad.
    """
    check_animation_target(filename)
    animation = animate_plan(robot_radius, Xmax, Ymax, obstacles, qI, qG, G, path, motions, **options)
    try:
        animation.save(filename, fps=fps, progress=progress)
    finally:
        animation.close()
    return filename
