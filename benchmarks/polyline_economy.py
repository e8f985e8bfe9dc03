#!/usr/bin/env python3
"""Polyline economy of ``algorithm="shortest"`` (issue 15, goal 4): how many vertices and
motions its path costs, and how much of the length tolerance it uses.

    python benchmarks/polyline_economy.py                                  # examples/*.json
    python benchmarks/polyline_economy.py ../shared/scenarios/*.json --forests 150 1500 --markdown

For each solvable world (unsolvable ones are listed as such): one ``plan()`` with
``algorithm="shortest"`` (deterministic: no seed matters) and

- ``vertices``: ``len(p)``;
- ``motions``: ``len(motions_from_path(qI, qG, p))`` (:mod:`diskplan.motion`: a rotation
  to face each segment, the translation along it, the final rotation to qG's heading;
  zero rotations are left out);
- ``tolerance used``: (length / optimum - 1) / length_tolerance, with the length of p
  summed here (``math.fsum`` of the segment lengths) and the optimum
  ``last_result.optimal_length``: 100 % means the path uses all of its budget.

``compare_ompl.py`` prints the same table from its untimed optimum runs (seed 0).
No timing here.
"""

from __future__ import annotations

import argparse
import glob
import json
import math
import os
import sys
from typing import Any
from collections.abc import Sequence

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
for _path in (HERE, ROOT):
    if _path not in sys.path:
        sys.path.insert(0, _path)

from exact_check import path_violations  # noqa: E402
from diskplan.motion import motions_from_path  # noqa: E402
from diskplan.path_planning import CircularMobileRobotPathPlanning  # noqa: E402
from diskplan.world.scenario import Scenario, load_world  # noqa: E402

__all__ = ["economy_row", "economy_headers", "economy_cells", "measure"]


def _length(path: Sequence[Sequence[float]]) -> float:
    return math.fsum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(path, path[1:]))


def economy_row(world: Scenario, path: Sequence[Sequence[float]], optimal_length: float | None,
                length_tolerance: float) -> dict[str, Any]:
    """The economy of one returned path (``path`` empty: no path)."""
    row: dict[str, Any] = {"world": world.name, "obstacles": len(world.obstacles), "solved": bool(path),
                           "optimum": optimal_length, "length": None, "vertices": len(path), "motions": None,
                           "tolerance_used": None, "length_tolerance": length_tolerance}
    if path:
        length = _length(path)
        row["length"] = length
        row["motions"] = len(motions_from_path(world.qI, world.qG, path))
        if optimal_length:
            row["tolerance_used"] = (length / optimal_length - 1.0) / length_tolerance
    return row


def economy_headers() -> list[str]:
    return ["world", "obstacles", "optimum", "path length", "vertices", "motions", "tolerance used"]


def economy_cells(row: dict[str, Any]) -> list[str]:
    if not row["solved"]:
        return [row["world"], str(row["obstacles"]), "-", "no path", "-", "-", "-"]
    used = row["tolerance_used"]
    return [row["world"], str(row["obstacles"]), f"{row['optimum']:.9g}" if row["optimum"] else "-",
            f"{row['length']:.9g}", str(row["vertices"]), str(row["motions"]),
            "-" if used is None else f"{100 * used:.1f} % of {row['length_tolerance']:g}"]


def measure(world: Scenario, length_tolerance: float, time_limit: float | None) -> dict[str, Any]:
    """Plan once with ``algorithm="shortest"`` and return :func:`economy_row` (plus violations)."""
    planner = CircularMobileRobotPathPlanning(world.robot_radius, world.Xmax, world.Ymax, world.obstacles,
                                              algorithm="shortest", length_tolerance=length_tolerance,
                                              time_limit=time_limit, seed=0)
    _, path = planner.plan(world.qI, world.qG)
    row = economy_row(world, path, planner.last_result.optimal_length, length_tolerance)
    row["violations"] = len(path_violations(path, world.robot_radius, world.Xmax, world.Ymax, world.obstacles,
                                            world.qI, world.qG)) if path else 0
    row["reason"] = planner.last_result.reason
    return row


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Vertices, motions and tolerance used by algorithm='shortest'.")
    parser.add_argument("worlds", nargs="*", metavar="WORLD.json", help="world files (default: examples/*.json)")
    parser.add_argument("--forests", type=int, nargs="*", default=[], metavar="N",
                        help="also random forests of N obstacles (benchmarks/forests.py), e.g. --forests 150 1500")
    parser.add_argument("--forest-seed", type=int, default=0, help="seed of the random forests (default 0)")
    parser.add_argument("--length-tolerance", type=float, default=1e-3, help="the planner's length_tolerance (default 1e-3)")
    parser.add_argument("--time-limit", type=float, default=600.0, help="seconds per plan() (default 600)")
    parser.add_argument("--markdown", action="store_true", help="print the table as Markdown")
    parser.add_argument("--json", metavar="FILE", help="also write the rows as JSON there")
    args = parser.parse_args(argv)
    from tables import render

    files = list(args.worlds) or sorted(glob.glob(os.path.join(ROOT, "examples", "*.json")))
    try:
        worlds = [load_world(path) for path in files]
    except ValueError as error:
        raise SystemExit(f"error: {error}") from None
    names = [w.name for w in worlds]
    for world, path in zip(worlds, files):  # the same name from two folders: say which folder
        if names.count(world.name) > 1:
            world.name += f" ({os.path.basename(os.path.dirname(os.path.abspath(path)))})"
    if args.forests:
        from forests import dense_forest

        worlds += [dense_forest(n, args.forest_seed) for n in args.forests]
    rows = []
    for world in worlds:
        row = measure(world, args.length_tolerance, args.time_limit)
        rows.append(row)
        reason = row["reason"] if len(row["reason"]) < 100 else row["reason"][:60] + " ... " + row["reason"][-35:]
        print(f"{world.name}: {reason}" + (f", {row['violations']} VIOLATION(S)" if row["violations"] else ""),
              file=sys.stderr, flush=True)
    print(render(economy_headers(), [economy_cells(r) for r in rows], args.markdown))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as handle:
            json.dump({"args": vars(args), "rows": rows}, handle, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
