"""The grader's outputs: the summary table (stdout), JSON for machines, Gradescope's
``results.json``.

Gradescope's format (its autograder documentation, "Output format"): a JSON object with
``score`` (the total), ``tests`` (each with ``name``, ``score``, ``max_score``, ``output``)
and optionally ``output`` (text shown above the tests), ``execution_time`` and
``visibility``; the file is ``/autograder/results/results.json``.
"""

from __future__ import annotations

import json
import math
import statistics
from collections.abc import Sequence

from diskplan.grade.judge import STATUSES, WorldResult
from diskplan.grade.runner import SubmissionResult

__all__ = ["summary_table", "failures_text", "results_json", "gradescope_json", "exit_status", "EXIT_OK", "EXIT_WRONG", "EXIT_USAGE", "EXIT_BROKEN"]

#: every answer right
EXIT_OK = 0
#: some answer not right (any status but ok)
EXIT_WRONG = 1
#: the grader's own input is bad (a missing folder, a bad option): nothing graded
EXIT_USAGE = 2
#: a submission could not be loaded at all (no midterm.py, no class, its import failed)
EXIT_BROKEN = 3


#: G.draw(ax) outcomes that are not a problem
_DRAW_FINE = ("ok", "skipped", "not checked")


def exit_status(submissions: Sequence[SubmissionResult]) -> int:
    """:data:`EXIT_BROKEN` if a submission could not be loaded, else :data:`EXIT_WRONG` if
    any answer is not right, else :data:`EXIT_OK`."""
    if any(s.broken is not None for s in submissions):
        return EXIT_BROKEN
    return EXIT_OK if all(s.all_right for s in submissions) else EXIT_WRONG


def _ratio_text(results: Sequence[WorldResult]) -> str:
    ratios = [r.ratio for r in results if r.ratio is not None and r.status in ("ok", "too_long")]
    if not ratios:
        return "-"
    return f"{statistics.median(ratios):.3f} / {max(ratios):.3f}"


def _time_text(results: Sequence[WorldResult]) -> str:
    times = [r.seconds for r in results if r.seconds is not None]
    if not times:
        return "-"
    return f"{statistics.mean(times):.2f} / {max(times):.2f}"


def summary_table(submissions: Sequence[SubmissionResult], points_per_world: float = 1.0) -> str:
    """One row per submission: answers per status, draw failures, the length ratio to the
    optimum (median / max over valid paths), time per call (mean / max, s), the score."""
    shown = [s for s in STATUSES if any(s in sub.counts() for sub in submissions)] or ["ok"]
    header = ["submission", "worlds", *shown, "draw problems", "length/optimum", "seconds", "score"]
    rows = []
    for sub in submissions:
        counts = sub.counts()
        draws = sum(1 for r in sub.results if r.draw not in _DRAW_FINE)
        score = points_per_world * counts.get("ok", 0)
        rows.append([sub.name, str(len(sub.results)), *(str(counts.get(s, 0)) for s in shown), str(draws), _ratio_text(sub.results), _time_text(sub.results), f"{score:g} / {points_per_world * len(sub.results):g}"])
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(header)]
    lines = ["  ".join(h.ljust(w) for h, w in zip(header, widths)).rstrip(), "  ".join("-" * w for w in widths)]
    lines += ["  ".join(c.ljust(w) for c, w in zip(row, widths)).rstrip() for row in rows]
    return "\n".join(lines)


def failures_text(submissions: Sequence[SubmissionResult], limit: int = 50) -> str:
    """One line per answer that is not right (at most ``limit`` per submission)."""
    lines = []
    for sub in submissions:
        if sub.broken is not None:
            lines.append(f"{sub.name}: broken: {sub.broken}")
            continue
        bad = [r for r in sub.results if not r.right]
        for r in bad[:limit]:
            lines.append(f"{sub.name}: world {r.index} ({r.world.name}): {r.status}: {r.message}")
        if len(bad) > limit:
            lines.append(f"{sub.name}: ... and {len(bad) - limit} more")
        drawn = [r for r in sub.results if r.draw not in _DRAW_FINE]
        if drawn:
            worlds = ", ".join(str(r.index) for r in drawn[:10]) + (", ..." if len(drawn) > 10 else "")
            lines.append(f"{sub.name}: G.draw(ax) did not work on {len(drawn)} world{'s' if len(drawn) > 1 else ''} ({worlds}): {drawn[0].draw}")
    return "\n".join(lines)


def results_json(submissions: Sequence[SubmissionResult], run: dict) -> str:
    """Everything, for machines: the run's settings and every world's result."""
    data = {
        "run": run,
        "statuses": list(STATUSES),
        "submissions": [
            {
                "folder": s.folder, "name": s.name, "broken": s.broken, "notes": s.load_notes, "counts": s.counts(), "all_right": s.all_right,
                "results": [r.to_json() for r in s.results],
            }
            for s in submissions
        ],
        "exit_status": exit_status(submissions),
    }
    return json.dumps(_clean(data), indent=1, allow_nan=False, default=str)


def _clean(value):
    """``value`` with non-finite floats as strings ("inf", "nan"): strict JSON has none."""
    if isinstance(value, float):
        return value if math.isfinite(value) else repr(value)
    if isinstance(value, dict):
        return {k: _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    return value


def _world_title(r: WorldResult) -> str:
    answer = "a path exists" if r.world.solvable else "no path exists"
    kind = f"{r.world.kind}, " if r.world.kind else ""
    return f"world {r.index}: {r.world.name} ({kind}{answer})"


def gradescope_json(submission: SubmissionResult, points_per_world: float, run: dict, seconds: float) -> str:
    """Gradescope's ``results.json`` for one submission: a test per world (full points when
    the answer is right), the summary above them."""
    tests = []
    for r in submission.results:
        lines = [f"{r.status}: {r.message}"]
        if r.verdict is not None and not r.right and len(r.verdict.violations) > 1:
            lines += [f"- {v.message}" for v in r.verdict.violations[:10]]
        if r.notes:
            lines += [f"note: {n}" for n in r.notes]
        if r.draw not in _DRAW_FINE:
            lines.append(f"G.draw(ax): {r.draw}")
        if r.seconds is not None:
            lines.append(f"time: {r.seconds:.3f} s")
        if r.output_chars:
            shown = r.output[:1000]
            lines.append(f"printed {r.output_chars} characters" + (f":\n{shown}" if shown else ""))
        if r.exception and r.exception.get("traceback"):
            lines.append(r.exception["traceback"][-1500:])
        tests.append({"name": _world_title(r), "score": points_per_world if r.right else 0.0, "max_score": points_per_world, "output": "\n".join(lines)})
    score = sum(t["score"] for t in tests)
    source = f"worlds from {run['world_files']}" if run.get("world_files") else f"seed {run.get('seed')}"
    head = [f"{sum(1 for r in submission.results if r.right)} of {len(submission.results)} worlds right ({source}, time limit {run.get('time_limit')} s per call)"]
    if submission.broken:
        head.insert(0, f"The submission could not be graded: {submission.broken}")
    data = {"score": score, "output": "\n".join(head), "execution_time": round(seconds, 3), "visibility": "visible", "tests": tests}
    return json.dumps(_clean(data), indent=1, allow_nan=False, default=str)
