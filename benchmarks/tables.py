"""The benchmark's tables and chart, from its run records (see :mod:`compare_ompl`).

Every function here reads records (objects with the attributes of
``compare_ompl.Record``) and computes nothing by running planners, so ``--from-json``
reproduces every table from a saved run. ``label(row, side)`` names a table row's planner.
"""

from __future__ import annotations

import math
import os
import statistics
from typing import Any
from collections.abc import Callable, Sequence

__all__ = [
    "summarize", "format_table", "render", "plot_ratios", "LIMIT_SLACK",
    "length_table", "anchor_table", "certificate_table", "held_out_table", "decision_cost_table",
    "constructor_table", "economy_table",
]

#: an unsolvable world must return within the time limit plus this fraction
LIMIT_SLACK = 0.10
#: a path shorter than the optimum by more than this fraction contradicts the optimum
BELOW_OPTIMUM = 1e-9
#: target: find_barrier on a held-out world (ms)
HELD_OUT_TARGET_MS = 50.0
#: target: find_barrier over our rrt's plan time on a solvable world
DECISION_SHARE_TARGET = 0.05

Label = Callable[[str, str], str]


def median(values: Sequence[float]) -> float:
    """The median, NaN for no values."""
    return statistics.median(values) if values else math.nan


def fmt(value: float | None, digits: int = 4) -> str:
    """A number for a table cell: '-' for None/NaN, 1 decimal from 100 on, else ``digits`` significant."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    if value == 0:
        return "0"
    if abs(value) >= 100:
        return f"{value:.1f}"
    return f"{value:.{digits}g}"


def render(headers: Sequence[str], rows: Sequence[Sequence[str]], markdown: bool) -> str:
    """A table as Markdown, or as plain text with padded columns."""
    if markdown:
        out = ["| " + " | ".join(headers) + " |", "|" + "|".join(" --- " for _ in headers) + "|"]
        out += ["| " + " | ".join(c.replace("|", "\\|") for c in row) + " |" for row in rows]
        return "\n".join(out)
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(headers)]
    out = ["  ".join(h.ljust(w) for h, w in zip(headers, widths)).rstrip()]
    out.append("  ".join("-" * w for w in widths))
    out += ["  ".join(c.ljust(w) for c, w in zip(row, widths)).rstrip() for row in rows]
    return "\n".join(out)


# ------------------------------------------------------------------ the main table
def summarize(records: Sequence[Any], worlds: Sequence[Any], rows: Sequence[str], time_limit: float,
              label: Label) -> list[dict[str, Any]]:
    """One dict per (world, row, side) with the table's columns; ratios on the 'ours' line."""
    table = []
    for world in worlds:
        lower_bound = math.hypot(world.qG[0] - world.qI[0], world.qG[1] - world.qI[1])
        for row in rows:
            stats = {}
            for side in ("ours", "ompl"):
                runs = [r for r in records if r.world == world.name and r.row == row and r.side == side]
                if not runs:
                    continue
                solved = [r for r in runs if r.solved]
                stats[side] = {
                    "world": world.name,
                    "solvable": world.solvable is not False,
                    "row": row,
                    "side": side,
                    "planner": label(row, side),
                    "runs": len(runs),
                    "solved": len(solved),
                    "median_seconds": median([r.seconds for r in runs]),
                    "median_length": median([r.length for r in solved]),
                    "length_over_bound": median([r.length for r in solved]) / lower_bound if solved and lower_bound > 0 else math.nan,
                    "violations": sum(1 for r in runs if r.violations),
                    "time_ratio": math.nan,
                    "length_ratio": math.nan,
                    "note": "",
                }
            if "ours" in stats and "ompl" in stats and world.solvable is not False:
                ours, ompl = stats["ours"], stats["ompl"]
                if ompl["median_seconds"] > 0:
                    ours["time_ratio"] = ours["median_seconds"] / ompl["median_seconds"]
                if ompl["solved"] and ours["solved"]:
                    ours["length_ratio"] = ours["median_length"] / ompl["median_length"]
            for side, line in stats.items():
                runs = [r for r in records if r.world == world.name and r.row == row and r.side == side]
                notes = []
                if not line["solvable"]:
                    in_time = sum(1 for r in runs if r.seconds <= time_limit * (1 + LIMIT_SLACK))
                    notes.append(f"unsolvable: returned within limit+10% in {in_time}/{len(runs)}, "
                                 f"median {line['median_seconds'] / time_limit:.2f} x limit")
                    if line["solved"]:
                        notes.append(f"{line['solved']} 'solutions' (see violations)")
                    certified = [r for r in runs if getattr(r, "certificate", "")]
                    if certified:
                        bad = sum(1 for r in certified if getattr(r, "certificate_problems", []))
                        notes.append(f"'no path exists' certified in {len(certified)}/{len(runs)}"
                                     + (f", {bad} certificate(s) FAIL the check" if bad else ""))
                else:
                    if any(getattr(r, "certificate", "") for r in runs):
                        notes.append("WRONG: 'no path exists' on a world marked solvable")
                    late = sum(1 for r in runs if not r.solved and r.seconds > time_limit * (1 + LIMIT_SLACK))
                    if late:
                        notes.append(f"{late} unsolved run(s) took more than the time limit + 10%")
                    if line["solved"] < line["runs"]:
                        note = f"{line['runs'] - line['solved']} run(s) unsolved"
                        if side == "ours" and not math.isnan(line["time_ratio"]):
                            note += " (counted at their time, so the time ratio is a lower bound)"
                        elif side == "ompl" and "ours" in stats and not math.isnan(stats["ours"]["time_ratio"]):
                            note += " (counted at their time, so the time ratio is an upper bound)"
                        notes.append(note)
                line["note"] = "; ".join(notes)
                table.append(line)
    return table


COLUMNS = [
    ("world", "world"), ("planner", "planner"), ("solved", "solved/runs"), ("median_seconds", "median s"),
    ("median_length", "median length"), ("length_over_bound", "length / straight line"), ("violations", "runs w/ violations"),
    ("time_ratio", "time ours/OMPL"), ("length_ratio", "length ours/OMPL"), ("note", "note"),
]


def table_cells(line: dict[str, Any]) -> list[str]:
    cells = []
    for key, _ in COLUMNS:
        value = line[key]
        if key == "solved":
            cells.append(f"{line['solved']}/{line['runs']}")
        elif key in ("median_seconds",):
            cells.append(fmt(value, 3))
        elif key in ("median_length", "length_over_bound", "time_ratio", "length_ratio"):
            cells.append(fmt(value, 3 if key != "median_length" else 4))
        else:
            cells.append(str(value))
    return cells


def format_table(table: Sequence[dict[str, Any]], markdown: bool) -> str:
    """The main table (one line per world, planner and side)."""
    return render([title for _, title in COLUMNS], [table_cells(line) for line in table], markdown)


# ------------------------------------------------------------- path length / optimum
def _solvable(world: Any) -> bool:
    return world.solvable is not False


def _sides_present(records: Sequence[Any], rows: Sequence[str]) -> list[tuple[str, str]]:
    present = {(r.row, r.side) for r in records}
    return [(row, side) for row in rows for side in ("ours", "ompl") if (row, side) in present]


def length_table(records: Sequence[Any], worlds: Sequence[Any], optima: dict[str, dict], rows: Sequence[str],
                 label: Label) -> tuple[list[str], list[list[str]]]:
    """Per solvable world with an optimum: the optimum and each planner's median length / optimum.

    A cell is the median over solved runs (``(k/n)`` when k of n runs solved, ``-`` when
    none); the note names any violation-free path shorter than the optimum (which would
    contradict it).
    """
    columns = _sides_present(records, rows)
    headers = ["world", "optimum"] + [label(row, side) for row, side in columns] + ["note"]
    out = []
    for world in worlds:
        if not _solvable(world) or world.name not in optima:
            continue
        optimum = optima[world.name].get("optimal_length")
        if not optimum:
            out.append([world.name, "-"] + [""] * len(columns)
                       + [f"no optimum from the shortest run: {optima[world.name].get('reason', '')}"])
            continue
        cells, notes = [world.name, fmt(optimum, 6)], []
        for row, side in columns:
            runs = [r for r in records if r.world == world.name and r.row == row and r.side == side]
            solved = [r for r in runs if r.solved]
            cell = fmt(median([r.length for r in solved]) / optimum, 6) if solved else "-"
            if runs and len(solved) < len(runs):
                cell += f" ({len(solved)}/{len(runs)})"
            cells.append(cell if runs else "")
            below = [r.length for r in solved if not r.violations and r.length < optimum * (1 - BELOW_OPTIMUM)]
            if below:
                notes.append(f"{label(row, side)}: a free path of length {min(below):.12g} < optimum")
        out.append(cells + ["; ".join(notes)])
    return headers, out


def anchor_table(records: Sequence[Any], worlds: Sequence[Any], optima: dict[str, dict], anchor_rows: Sequence[str],
                 anchor_seconds: float, label: Label) -> tuple[list[str], list[list[str]]]:
    """Our exact optimum and ``shortest`` next to OMPL's optimising planners (exact motion validator)."""
    headers = ["world", "planner", "solved/runs", "median s", "median length", "median length / optimum",
               "best length / optimum", "runs w/ violations", "median motion checks", "note"]
    out = []
    for world in worlds:
        if not _solvable(world):
            continue
        optimum = (optima.get(world.name) or {}).get("optimal_length")
        lines = [("shortest", "ours")] + [(row, "ompl") for row in anchor_rows]
        for row, side in lines:
            runs = [r for r in records if r.world == world.name and r.row == row and r.side == side]
            if not runs:
                continue
            solved = [r for r in runs if r.solved]
            lengths = [r.length for r in solved]
            notes = []
            if side == "ompl":
                early = sum(1 for r in runs if r.seconds < 0.9 * anchor_seconds)
                if early:
                    notes.append(f"{early} run(s) stopped before {anchor_seconds:g} s")
            out.append([
                world.name, label(row, side), f"{len(solved)}/{len(runs)}", fmt(median([r.seconds for r in runs]), 3),
                fmt(median(lengths), 6),
                fmt(median(lengths) / optimum, 6) if lengths and optimum else "-",
                fmt(min(lengths) / optimum, 6) if lengths and optimum else "-",
                str(sum(1 for r in runs if r.violations)),
                f"{median([r.motion_checks for r in runs]):.0f}" if side == "ompl" else "",
                "; ".join(notes),
            ])
    return headers, out


# ------------------------------------------------------- constructor + plan, economy
def constructor_table(records: Sequence[Any], worlds: Sequence[Any], label: Label) -> tuple[list[str], list[list[str]]]:
    """Per solvable world and pair whose runs of ours timed constructor + plan(): the medians
    (ms) of our constructor, of plan() and of their sum (each median over the same runs),
    OMPL's median solve(), and the ratios (constructor + plan) / OMPL and plan / OMPL.
    Unsolved runs count with their time (as in the main table)."""
    headers = ["world", "obstacles", "ours", "OMPL", "solved ours / OMPL", "ctor ms", "plan ms", "ctor + plan ms",
               "OMPL solve ms", "(ctor + plan) / OMPL", "plan / OMPL", "(ctor + plan) / OMPL <= 1"]
    out = []
    for world in worlds:
        if not _solvable(world):
            continue
        for row in dict.fromkeys(r.row for r in records):
            ours = [r for r in records if r.world == world.name and r.row == row and r.side == "ours"
                    and getattr(r, "timed", "plan") == "constructor + plan"]
            ompl = [r for r in records if r.world == world.name and r.row == row and r.side == "ompl"]
            if not ours or not ompl:
                continue
            ctor = _ms([r.constructor_seconds for r in ours])
            plan = _ms([r.plan_seconds for r in ours])
            total = _ms([r.seconds for r in ours])
            theirs = _ms([r.seconds for r in ompl])
            ratio = total / theirs if theirs > 0 else math.nan
            out.append([
                world.name, str(len(world.obstacles)), label(row, "ours"), label(row, "ompl"),
                f"{sum(r.solved for r in ours)}/{len(ours)} / {sum(r.solved for r in ompl)}/{len(ompl)}",
                fmt(ctor, 3), fmt(plan, 3), fmt(total, 3), fmt(theirs, 3), fmt(ratio, 3),
                fmt(plan / theirs if theirs > 0 else math.nan, 3), "" if math.isnan(ratio) else ("yes" if ratio <= 1 else "NO"),
            ])
    return headers, out


def economy_table(optima: dict[str, dict], worlds: Sequence[Any]) -> tuple[list[str], list[list[str]]]:
    """Polyline economy of shortest's optimum run per solvable world: vertices, motions of
    ``motions_from_path``, and (length / optimum - 1) / length_tolerance."""
    headers = ["world", "obstacles", "optimum", "path length", "vertices", "motions", "tolerance used"]
    out = []
    for world in worlds:
        o = optima.get(world.name)
        if not o or "vertices" not in o:
            continue
        if not o.get("solved"):
            out.append([world.name, str(len(world.obstacles)), "-", "no path", "-", "-", "-"])
            continue
        used = o.get("tolerance_used")
        out.append([world.name, str(len(world.obstacles)), f"{o['optimal_length']:.9g}", f"{o['path_length']:.9g}",
                    str(o["vertices"]), str(o["motions"]),
                    "-" if used is None else f"{100 * used:.1f} % of {o['length_tolerance']:g}"])
    return headers, out


# ------------------------------------------------------------- deciding "no path"
def _ms(seconds: Sequence[float]) -> float:
    return 1000.0 * median(seconds)


def _shorten(text: str, limit: int = 160) -> str:
    """``text`` cut in the middle to about ``limit`` characters (a 170-disk chain is a page)."""
    if len(text) <= limit:
        return text
    return text[: limit - 70] + " ... " + text[-65:]


def _check_cell(decision: Any) -> str:
    if not decision.found:
        return ""
    if not decision.problems:
        return "ok"
    more = f" (+{len(decision.problems) - 1} more)" if len(decision.problems) > 1 else ""
    return "FAILS: " + decision.problems[0] + more


def certificate_table(decisions: Sequence[Any], records: Sequence[Any], time_limit: float) -> tuple[list[str], list[list[str]]]:
    """Per world file marked unsolvable: find_barrier's time and certificate (its sentence shortened
    past 160 characters; the whole of it and the chain are in the --json file), and what our rrt
    and OMPL's RRT did there."""
    headers = ["world", "obstacles", "find_barrier ms", "chain length", "certificate check", "our rrt",
               "OMPL RRT", "certificate"]
    out = []
    for d in decisions:
        if d.held_out or d.solvable is not False:
            continue
        ours = [r for r in records if r.world == d.world and r.row == "rrt" and r.side == "ours"]
        ompl = [r for r in records if r.world == d.world and r.row == "rrt" and r.side == "ompl"]
        ours_cell = ""
        if ours:
            certified = sum(1 for r in ours if r.certificate and not r.certificate_problems)
            ours_cell = f"{fmt(_ms([r.seconds for r in ours]), 3)} ms, certified {certified}/{len(ours)}"
            if any(r.solved for r in ours):
                ours_cell += f", {sum(1 for r in ours if r.solved)} 'paths'"
        ompl_cell = ""
        if ompl:
            solved = [r for r in ompl if r.solved]
            ompl_cell = (f"no path in {len(ompl) - len(solved)}/{len(ompl)}, median {median([r.seconds for r in ompl]):.3g} s "
                         f"(limit {time_limit:g} s)")
            if solved:
                bad = sum(1 for r in solved if r.violations)
                ompl_cell += f"; {len(solved)} 'paths', {bad} with exact violations"
        out.append([
            d.world, str(d.obstacles), fmt(_ms(d.seconds), 3), str(d.chain_length) if d.found else "-",
            _check_cell(d) if d.found else "NO CERTIFICATE (world marked unsolvable)", ours_cell, ompl_cell,
            _shorten(d.certificate),
        ])
    return headers, out


def held_out_table(decisions: Sequence[Any]) -> tuple[list[str], list[list[str]]]:
    """Per size of held-out world: certificates found and checked, and find_barrier's time (median per world)."""
    headers = ["obstacles", "worlds", "certified", "certificate check ok", "median ms", "max ms", "median chain length",
               f"< {HELD_OUT_TARGET_MS:g} ms"]
    out = []
    sizes = sorted({d.obstacles for d in decisions if d.held_out})
    for n in sizes:
        group = [d for d in decisions if d.held_out and d.obstacles == n]
        per_world = [_ms(d.seconds) for d in group]
        found = [d for d in group if d.found]
        out.append([
            str(n), str(len(group)), f"{len(found)}/{len(group)}", f"{sum(1 for d in found if not d.problems)}/{len(group)}",
            fmt(median(per_world), 3), fmt(max(per_world), 3),
            fmt(median([d.chain_length for d in found]), 4) if found else "-",
            "yes" if max(per_world) < HELD_OUT_TARGET_MS else "NO",
        ])
    return headers, out


def decision_cost_table(decisions: Sequence[Any], records: Sequence[Any]) -> tuple[list[str], list[list[str]]]:
    """Per solvable world file: the decision's time against our rrt's median plan time (which
    includes it). The share is that of the decision as plan() makes it (the contact graph and
    the barrier test, ``last_result.details["decision_seconds"]``, median over the rrt runs);
    find_barrier, the one-call form with its own input checks, is shown beside it."""
    headers = ["world", "obstacles", "find_barrier ms", "answer", "decision in plan() ms", "our rrt median plan ms",
               "decision / plan", f"<= {100 * DECISION_SHARE_TARGET:g} %"]
    out = []
    for d in decisions:
        if d.held_out or d.solvable is False:
            continue
        runs = [r for r in records if r.world == d.world and r.row == "rrt" and r.side == "ours"]
        ours = [r.plan_seconds if getattr(r, "plan_seconds", None) is not None else r.seconds for r in runs]
        inside = [r.decision_seconds for r in runs if getattr(r, "decision_seconds", None) is not None]
        decision_ms, plan_ms = _ms(inside if inside else d.seconds), _ms(ours)
        share = decision_ms / plan_ms if ours and plan_ms > 0 else math.nan
        out.append([
            d.world, str(d.obstacles), fmt(_ms(d.seconds), 3),
            "WRONG: a certificate on a solvable world" if d.found else "path exists (None)",
            fmt(decision_ms, 3) if inside else "-",
            fmt(plan_ms, 3) if ours else "-", f"{100 * share:.2g} %" if not math.isnan(share) else "-",
            ("yes" if share <= DECISION_SHARE_TARGET else "NO") if not math.isnan(share) else "",
        ])
    return headers, out


# --------------------------------------------------------------------------- plot
def plot_ratios(table: Sequence[dict[str, Any]], target: str, seeds: int, rows: Sequence[str] | None = None) -> bool:
    """Bar chart of time ratios ours / OMPL per world and row (log scale, line at 1.0);
    ``rows``: only these rows (pair names, e.g. ["shortest"]; None: all)."""
    lines = [l for l in table if l["side"] == "ours" and l["solvable"] and not math.isnan(l["time_ratio"])
             and (not rows or l["row"] in rows)]
    if not lines:
        return False
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    worlds = list(dict.fromkeys(l["world"] for l in lines))
    rows = list(dict.fromkeys(l["row"] for l in lines))
    width = 0.8 / len(rows)
    fig, ax = plt.subplots(figsize=(max(6.0, 1.3 * len(worlds) * max(1, len(rows)) ** 0.5 + 2), 4.5))
    for j, row in enumerate(rows):
        xs, ys, picked = [], [], []
        for i, world in enumerate(worlds):
            for l in lines:
                if l["world"] == world and l["row"] == row:
                    xs.append(i + (j - (len(rows) - 1) / 2) * width)
                    ys.append(l["time_ratio"])
                    picked.append(l)
        bars = ax.bar(xs, ys, width=width * 0.9, label=picked[0]["planner"])
        for bar, y, l in zip(bars, ys, picked):
            text = f"{y:.3g}" if y >= 10 else f"{y:.2g}"
            if l["solved"] < l["runs"]:  # ours timed out in some runs: hatch the bar, say how many solved
                bar.set_hatch("//")
                text += f"\n({l['solved']}/{l['runs']} solved)"
            ax.annotate(text, (bar.get_x() + bar.get_width() / 2, y), ha="center",
                        va="bottom" if y >= 1 else "top", fontsize=7)
    ax.set_yscale("log")
    every = [l["time_ratio"] for l in lines] + [1.0]
    ax.set_ylim(min(every) / 2.5, max(every) * 3.0)  # room for the labels
    ax.axhline(1.0, color="k", linewidth=1)
    ax.set_xticks(range(len(worlds)))
    ax.set_xticklabels(worlds, rotation=20, ha="right")
    ax.set_ylabel("median time, ours / OMPL (log)\nours: plan(), or constructor + plan\nwhere the legend says so", fontsize=8)
    ax.set_title(f"Below 1: this package is faster (median of {seeds} seeds per side)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(target)), exist_ok=True)
    fig.savefig(target, dpi=110)
    plt.close(fig)
    return True
