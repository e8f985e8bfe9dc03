"""Plotting of configuration spaces, obstacles, trees and paths (matplotlib).

:func:`draw` keeps the course's signature. The other functions draw straight from the
problem's data: obstacles as ``(x, y, r)``, the robot's disk at configurations, and
the complete figure of a planning result (:func:`draw_plan`).
"""

from __future__ import annotations

import math
from typing import Any
from collections.abc import Sequence

import numpy as np

from diskplan.world.obstacles import parse_circular_obstacles

__all__ = ["draw_configuration", "draw", "draw_circular_obstacles", "draw_cspace_obstacles", "draw_robot", "draw_path", "draw_cspace_boundary", "draw_barrier", "draw_plan", "graph_legend"]


def _heading_arrow(ax: Any, q: Sequence[float], length: float, color: str, zorder: float = 5) -> None:
    """An arrow from (q[0], q[1]) along heading q[2] (radians)."""
    ax.annotate(
        "",
        xy=(q[0] + length * math.cos(q[2]), q[1] + length * math.sin(q[2])),
        xytext=(q[0], q[1]),
        arrowprops=dict(arrowstyle="-|>", color=color, lw=1.5),
        zorder=zorder,
    )


def draw_configuration(ax: Any, q: Sequence[float], color: str, label: str | None = None, marker_size: float = 8.0, arrow_length: float | None = None) -> None:
    """A configuration: a dot at (x, y), and for 3 entries an arrow along theta."""
    ax.plot(q[0], q[1], "o", color=color, markersize=marker_size, label=label, zorder=5)
    if len(q) >= 3:
        if arrow_length is None:
            x0, x1 = ax.get_xlim()
            arrow_length = 0.06 * abs(x1 - x0)
        _heading_arrow(ax, q, arrow_length, color)


def draw(ax: Any, cspace: Sequence[Sequence[float]], obstacles: Sequence[Sequence[Sequence[float]]], qI: Sequence[float] | None, qG: Sequence[float] | None, G: Any, path: Sequence[Sequence[float]], title: str = "") -> None:
    """The course's plot: C-space box, obstacles, graph, path, start and goal.

    Args:
        ax: a matplotlib axis.
        cspace: ``[(xmin, xmax), (ymin, ymax)]``, the plotted region.
        obstacles: each obstacle as a list of boundary points ``[(x, y), ...]``
            (e.g. ``CircularObstacle.get_boundary()``), drawn filled.
        qI, qG: start and goal, ``(x, y)`` or ``(x, y, theta)`` (a heading is drawn as
            an arrow); None to leave one out.
        G: a graph with ``draw(ax)``, or None.
        path: a list of ``(x, y)`` (empty: no path drawn).
        title: the axis title.
    """
    from matplotlib.patches import Polygon

    for boundary in obstacles:
        pts = np.asarray(boundary, dtype=float)
        if len(pts):
            ax.add_patch(Polygon(pts[:, :2], closed=True, facecolor="0.35", edgecolor="k", zorder=2))
    if G is not None:
        G.draw(ax, vertex_color="0.45", edge_color="0.55", vertex_size=3, linewidth=0.5)
    if path is not None and len(path):
        draw_path(ax, path)
    ax.set_xlim(cspace[0][0], cspace[0][1])
    ax.set_ylim(cspace[1][0], cspace[1][1])
    if qI is not None:
        draw_configuration(ax, qI, "tab:blue")
    if qG is not None:
        draw_configuration(ax, qG, "tab:red")
    ax.set_aspect("equal")
    if title:
        ax.set_title(title)


def draw_circular_obstacles(ax: Any, obstacles: Any, color: str = "0.35", label: str | None = "obstacles") -> None:
    """Filled disks for obstacles given as ``(x, y, r)`` or objects with ``.x .y .r``."""
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle


    circles = [Circle((x, y), r) for x, y, r in parse_circular_obstacles(obstacles).tolist()]
    if circles:
        ax.add_collection(PatchCollection(circles, facecolor=color, edgecolor="k", linewidth=0.5, zorder=2, label=label))


def draw_cspace_obstacles(ax: Any, obstacles: Any, robot_radius: float, label: str | None = "C-space obstacles") -> None:
    """Dashed outlines of the obstacles grown by the robot's radius (where the centre may not go)."""
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle


    circles = [Circle((x, y), r + robot_radius) for x, y, r in parse_circular_obstacles(obstacles).tolist()]
    if circles:
        ax.add_collection(PatchCollection(circles, facecolor="none", edgecolor="tab:red", linestyle="--", linewidth=0.8, zorder=2, label=label))


def draw_robot(ax: Any, q: Sequence[float], robot_radius: float, color: str = "tab:blue", alpha: float = 0.35, label: str | None = None) -> None:
    """The robot's disk at configuration q, with a heading line for 3 entries."""
    from matplotlib.patches import Circle

    ax.add_patch(Circle((q[0], q[1]), robot_radius, facecolor=color, edgecolor=color, alpha=alpha, zorder=4, label=label))
    if len(q) >= 3:
        ax.plot([q[0], q[0] + robot_radius * math.cos(q[2])], [q[1], q[1] + robot_radius * math.sin(q[2])], color=color, lw=1.5, zorder=4)


def draw_path(ax: Any, path: Sequence[Sequence[float]], color: str = "tab:green", label: str | None = "path", robot_radius: float | None = None, vertex_markers: bool = False) -> None:
    """The path as a bold polyline; with ``robot_radius``, the robot's disk at each vertex;
    with ``vertex_markers``, a dot at each vertex (where the robot turns in place)."""
    pts = np.asarray(path, dtype=float).reshape(-1, 2)
    ax.plot(pts[:, 0], pts[:, 1], "-", color=color, lw=2.5, label=label, zorder=3, solid_capstyle="round")
    if vertex_markers and len(pts):
        ax.plot(pts[:, 0], pts[:, 1], "o", color=color, markersize=3.5, markeredgecolor="k", markeredgewidth=0.4, zorder=3.5)
    if robot_radius is not None:
        for q in pts:
            draw_robot(ax, q, robot_radius, color=color, alpha=0.15)


def draw_cspace_boundary(ax: Any, robot_radius: float, Xmax: float, Ymax: float, label: str | None = None) -> None:
    """Dashed outline of [r, Xmax - r] x [r, Ymax - r]: the walls grown by r (where the centre may go)."""
    from matplotlib.patches import Rectangle

    r = float(robot_radius)
    if r > 0:
        ax.add_patch(Rectangle((r, r), Xmax - 2 * r, Ymax - 2 * r, fill=False, edgecolor="tab:red", linestyle="--", linewidth=0.8, zorder=2, label=label))


def draw_barrier(ax: Any, certificate: Any, robot_radius: float, obstacles: Any, label: str | None = "barrier: no path exists") -> None:
    """A proof that no path exists (a :class:`barrier.BarrierCertificate`): the chain's
    obstacles filled in orange with their C-space disks outlined, and the chain's polygon
    (through the centres; through the walls it runs outside the box, so the axis clips it)
    as a bold purple line."""
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle, Polygon


    disks = parse_circular_obstacles(obstacles)
    members = [item for item in certificate.chain if not isinstance(item, str)]
    ax.add_collection(PatchCollection([Circle((disks[i, 0], disks[i, 1]), disks[i, 2]) for i in members], facecolor="tab:orange", edgecolor="none", zorder=2.2))
    ax.add_collection(PatchCollection([Circle((disks[i, 0], disks[i, 1]), disks[i, 2] + robot_radius) for i in members], facecolor="none", edgecolor="tab:orange", linewidth=1.2, zorder=2.2))
    ax.add_patch(Polygon(certificate.polygon, closed=True, fill=False, edgecolor="tab:purple", linewidth=2.0, zorder=3, label=label))


def graph_legend(graph_label: str, G: Any) -> str:
    """The legend entry of a planner's graph: its label and vertex count, e.g. "roadmap
    (1 vertex)" or "RRT tree (13 vertices)"."""
    count = G.num_vertices() if hasattr(G, "num_vertices") else len(G) if hasattr(G, "__len__") else None
    if count is None:
        return graph_label
    return f"{graph_label} ({count} {'vertex' if count == 1 else 'vertices'})"


def draw_plan(ax: Any, robot_radius: float, Xmax: float, Ymax: float, obstacles: Any, qI: Sequence[float], qG: Sequence[float], G: Any, path: Sequence[Sequence[float]], title: str = "", legend: str = "outside", certificate: Any = None, graph_label: str = "RRT tree", margin: float = 0.0) -> None:
    """The full figure of one planning call.

    Draws the workspace [0, Xmax] x [0, Ymax], the obstacles filled, their C-space
    obstacles (grown by the robot's radius r) and the walls moved in by r as dashed red
    outlines (the centre must stay outside / inside them), the tree thin and grey, the
    path bold with a dot at every vertex, and the robot's disk at start (blue) and goal
    (red) with heading arrows (a 2-entry configuration has heading 0, as in the motion
    plan); axis labels, equal aspect and a legend.

    Args:
        ax: a matplotlib axis.
        robot_radius, Xmax, Ymax, obstacles: the world (obstacles as ``(x, y, r)`` or
            objects with ``.x .y .r``).
        qI, qG: ``(x, y)`` or ``(x, y, theta)``.
        G: the tree (anything with ``draw(ax, ...)``), or None.
        path: list of ``(x, y)``; empty for no path.
        title: the axis title.
        legend: ``"outside"`` (below the axis, so it hides nothing; the default),
            ``"inside"`` (upper left corner) or ``"none"``.
        certificate: a proof that no path exists (``last_result.certificate``), drawn
            with :func:`draw_barrier`; None draws none.
        graph_label: what G is, for the legend (e.g. "tangent graph").
        margin: the safety margin the plan keeps (a length): the C-space obstacles and
            walls are grown by r + margin, and the margin is drawn as a dotted ring
            around the robot (which is drawn with its real radius r).
    """
    from matplotlib.patches import Rectangle

    if legend not in ("outside", "inside", "none"):
        raise ValueError(f"legend must be 'outside', 'inside' or 'none', got {legend!r}")
    ax.add_patch(Rectangle((0, 0), Xmax, Ymax, fill=False, edgecolor="k", linewidth=1.0, zorder=1))
    ax.set_xlim(0, Xmax)
    ax.set_ylim(0, Ymax)
    draw_circular_obstacles(ax, obstacles)
    grown = robot_radius + margin
    grown_by = f"r + margin = {grown:g}" if margin else f"r = {robot_radius:g}"
    draw_cspace_obstacles(ax, obstacles, grown, label=f"C-space obstacles and walls (grown by {grown_by})")
    draw_cspace_boundary(ax, grown, Xmax, Ymax)
    if G is not None:
        G.draw(ax, vertex_color="0.55", edge_color="0.65", vertex_size=2, linewidth=0.5, label=graph_legend(graph_label, G), zorder=1)
    if certificate is not None:
        draw_barrier(ax, certificate, grown, obstacles)
    if path is not None and len(path):
        draw_path(ax, path, label=f"path ({len(path)} vertices)", vertex_markers=True)
    arrow = max(0.05 * max(Xmax, Ymax), robot_radius * 1.5)
    start = tuple(qI) if len(qI) >= 3 else (qI[0], qI[1], 0.0)
    goal = tuple(qG) if len(qG) >= 3 else (qG[0], qG[1], 0.0)
    draw_robot(ax, start, robot_radius, color="tab:blue", label="robot at start")
    draw_robot(ax, goal, robot_radius, color="tab:red", label="robot at goal")
    if margin:
        from matplotlib.patches import Circle

        for q, color, label in ((start, "tab:blue", f"margin {margin:g}"), (goal, "tab:red", None)):
            ax.add_patch(Circle((q[0], q[1]), grown, fill=False, edgecolor=color, linestyle=":", linewidth=1.0, zorder=4, label=label))
    _heading_arrow(ax, start, arrow, "tab:blue")
    _heading_arrow(ax, goal, arrow, "tab:red")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_aspect("equal")
    if legend == "outside":
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=3, fontsize="small", frameon=False)
    elif legend == "inside":
        ax.legend(loc="upper left", fontsize="small", framealpha=0.85)
    if title:
        ax.set_title(title)
