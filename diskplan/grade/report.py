"""``--report DIR``: a markdown report and one picture per answer that is not right.

Each picture has two panels: the world with the submission's path, its violations marked
(the colliding segment red, the obstacle it hits filled red and the nearest point crossed,
vertices outside the box and wrong endpoints ringed); beside it the known answer: the
proof that no path exists (:func:`diskplan.drawing.draw_barrier`) or the shortest path.
Drawn with matplotlib's Agg canvas (no display needed, no pyplot state).
"""

from __future__ import annotations

import os
import re
import textwrap
from collections.abc import Sequence

from diskplan.complete.shortest import shortest_path
from diskplan.drawing.cspace import draw_plan
from diskplan.grade.judge import WorldResult, answer_text
from diskplan.grade.output import failures_text, summary_table
from diskplan.grade.runner import SubmissionResult
from diskplan.random_worlds import GeneratedWorld

__all__ = ["write_report", "draw_result"]


def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text).strip("_.") or "submission"


def _optimum_path(world: GeneratedWorld, cache: dict) -> list:
    key = (world.name, world.extra.get("attempt"))
    if key not in cache:
        w = world.world()
        _, path, _ = shortest_path(w, world.qI[:2], world.qG[:2], clearance=1e-9 * w.scale)
        cache[key] = path
    return cache[key]


def _mark_violations(ax, result: WorldResult) -> None:
    from matplotlib.patches import Circle

    world, verdict = result.world, result.verdict
    if verdict is None or verdict.points is None:
        return
    points = verdict.points
    labelled = set()

    def label(text):
        if text in labelled:
            return None
        labelled.add(text)
        return text

    for v in verdict.violations:
        if v.kind == "collision":
            if v.segment is not None:
                a, b = points[v.segment], points[v.segment + 1]
                ax.plot([a[0], b[0]], [a[1], b[1]], "-", color="red", lw=3.5, zorder=6, label=label("colliding segment"))
            x, y, ro = world.obstacles[v.obstacle]
            ax.add_patch(Circle((x, y), ro, facecolor="red", alpha=0.55, edgecolor="darkred", zorder=5, label=label("obstacle hit")))
            if v.point is not None:
                ax.plot(*v.point, "x", color="darkred", markersize=11, mew=2.5, zorder=7, label=label("nearest point"))
        elif v.kind in ("box", "start", "goal") and v.point is not None:
            ax.plot(*v.point, "o", markersize=13, markerfacecolor="none", markeredgecolor="red", mew=2.5, zorder=7, label=label({"box": "outside the box", "start": "wrong start", "goal": "wrong end"}[v.kind]))


def draw_result(result: WorldResult, submission_name: str, path: str, cache: dict | None = None) -> None:
    """Save the two-panel picture of one answer to ``path`` (PNG)."""
    from matplotlib.figure import Figure

    cache = {} if cache is None else cache
    world = result.world
    figure = Figure(figsize=(13, 6.4))
    left, right = figure.add_subplot(1, 2, 1), figure.add_subplot(1, 2, 2)
    points = result.points.tolist() if result.points is not None else []
    args = (world.robot_radius, world.Xmax, world.Ymax, world.obstacles, world.qI, world.qG, None)
    draw_plan(left, *args, points, title=f"{submission_name}: {result.status}", legend="none")
    _mark_violations(left, result)
    left.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=3, fontsize="small", frameon=False)
    if world.solvable:
        optimum = _optimum_path(world, cache)
        title = f"a path exists: the shortest is {world.optimal_length:.5g} long" if world.optimal_length is not None else "a path exists: the shortest"
        draw_plan(right, *args, optimum, title=title, legend="outside", graph_label="tangent graph")
    else:
        draw_plan(right, *args, [], title="no path exists: the proof", legend="outside", certificate=world.certificate)
    message = "\n".join(textwrap.wrap(result.message, 140, max_lines=3, placeholder=" ..."))
    figure.suptitle(f"world {result.index}: {world.name}\n{message}", fontsize=9.5)
    figure.subplots_adjust(left=0.05, right=0.98, top=0.86, bottom=0.2, wspace=0.15)
    figure.savefig(path, dpi=90)


def write_report(folder: str, submissions: Sequence[SubmissionResult], run: dict, points_per_world: float = 1.0, *, max_pictures: int = 200) -> str:
    """Write ``folder/report.md`` and a PNG per answer that is not right (at most
    ``max_pictures`` per submission); returns the report's path."""
    os.makedirs(folder, exist_ok=True)
    cache: dict = {}
    lines = [
        "# Grading report",
        "",
        f"{len(submissions)} submission(s) x {run.get('worlds')} worlds "
        + (f"from {run['world_files']}" if run.get("world_files") else f"(seed {run.get('seed')}, kinds {', '.join(run.get('kinds', []))})")
        + f"; time limit {run.get('time_limit')} s per call; obstacles as {run.get('obstacles')}.",
        "",
        "```",
        summary_table(submissions, points_per_world),
        "```",
        "",
    ]
    for sub in submissions:
        lines += [f"## {sub.name}", ""]
        if sub.broken:
            lines += [f"**Could not be graded:** {sub.broken}", ""]
            continue
        bad = [r for r in sub.results if not r.right]
        if not bad:
            lines += ["Every answer right.", ""]
        else:
            lines += ["| world | answer | status | what | time (s) |", "| --- | --- | --- | --- | --- |"]
            for r in bad:
                answer = "path" if r.world.solvable else "no path"
                seconds = f"{r.seconds:.3f}" if r.seconds is not None else "-"
                lines.append(f"| [{r.index}: {r.world.name}](#{_slug(sub.name)}-world-{r.index}) | {answer} | {r.status} | {r.message.replace('|', '/')} | {seconds} |")
            lines.append("")
        for count, r in enumerate(bad):
            answer = answer_text(r.world)
            lines += [f'<a id="{_slug(sub.name)}-world-{r.index}"></a>', f"### world {r.index}: {r.world.name} ({r.status})", ""]
            lines += [f"{r.world.note}. The answer: {answer}." if r.world.note else f"The answer: {answer}.", "", f"**{r.status}**: {r.message}", ""]
            if r.verdict is not None and r.verdict.violations:
                hidden = r.verdict.omitted + max(0, len(r.verdict.violations) - 10)
                lines += ["Violations:", ""] + [f"- {v.message}" for v in r.verdict.violations[:10]] + ([f"- ... and {hidden} more"] if hidden else []) + [""]
            if r.notes:
                lines += [f"Note: {n}" for n in r.notes] + [""]
            if r.exception and r.exception.get("traceback"):
                lines += ["", "```", r.exception["traceback"][-1500:].rstrip(), "```"]
            if r.output_chars:
                lines += ["", f"It printed {r.output_chars} characters" + (", the first ones:" if r.output else "."), ""]
                if r.output:
                    lines += ["```", r.output[:1500].rstrip(), "```"]
            if count < max_pictures:
                name = f"{_slug(sub.name)}-world{r.index:03d}.png"
                draw_result(r, sub.name, os.path.join(folder, name), cache)
                lines += ["", f"![world {r.index}]({name})"]
            lines.append("")
        draws = [r for r in sub.results if r.draw not in ("ok", "skipped", "not checked")]  # as output._DRAW_FINE
        if draws:
            lines += ["G.draw(ax) problems:", ""] + [f"- world {r.index}: {r.draw}" for r in draws[:20]] + [""]
    text = failures_text(submissions)
    if text:
        lines += ["## Every answer that is not right, one line each", "", "```", text, "```", ""]
    path = os.path.join(folder, "report.md")
    with open(path, "w", encoding="utf-8") as handle:
        handle.write("\n".join(lines))
    return path
