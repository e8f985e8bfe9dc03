#!/usr/bin/env python3
"""Two robots on a grid: A* against BFS, segments against timed, with and without waiting.

    python benchmarks/two_robots.py                  # every world, every variant, median of 3
    python benchmarks/two_robots.py --worlds corridor --repeats 5
    python benchmarks/two_robots.py --json /tmp/two_robots.json

Worlds (``--worlds``, default all):

- ``corridor``: the cooperative example of ``multirobot.COOPERATIVE_EXAMPLE`` (30 x 30 free
  grid region, dx = dy = 1, 48 obstacles): the robots swap ends of a one-point-wide
  corridor with a pocket in its middle.
- ``corridor_fine``: the same world on a grid of dx = dy = 0.5 (four times the points).
- ``forest_30``, ``bug_trap``, ``narrow_gap``: the worlds of ../shared/scenarios with
  dx = dy = 1; robot 1 goes qI -> qG and robot 2 qG -> qI (a swap). On this grid the
  narrow gap is closed, so that swap has no plan: the whole reachable joint space is
  searched, the worst case.

For each world and variant (check x allow_wait x search) the table gives the plan's
joint steps, the expanded and generated joint states, the median wall-clock time of
``plan()`` over ``--repeats`` runs (each on a fresh planner) and the median time of the
constructor (per-robot tables). Every plan is checked by an exact checker written here
(its own distance formulas, not geometry.py): states in X, steps in U(x).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from diskplan.multirobot.planner import COOPERATIVE_EXAMPLE, TwoRobotGridPlanning  # noqa: E402

SCENARIOS = os.path.join(os.path.dirname(ROOT), "shared", "scenarios")
VARIANTS = [
    (check, wait, search)
    for check in ("segments", "timed")
    for wait in (False, True)
    for search in ("astar", "bfs")
]


# ----------------------------------------------------------------- exact checker
def _seg_point_sq(ax, ay, bx, by, px, py):
    dx, dy = bx - ax, by - ay
    length_sq = dx * dx + dy * dy
    t = 0.0 if length_sq == 0 else min(max(((px - ax) * dx + (py - ay) * dy) / length_sq, 0.0), 1.0)
    ex, ey = ax + t * dx - px, ay + t * dy - py
    return ex * ex + ey * ey


def _orient(ax, ay, bx, by, cx, cy):
    v = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    return (v > 0) - (v < 0)


def _seg_seg_sq(a1, b1, a2, b2):
    if _orient(*a2, *b2, *a1) * _orient(*a2, *b2, *b1) < 0 and _orient(*a1, *b1, *a2) * _orient(*a1, *b1, *b2) < 0:
        return 0.0
    return min(_seg_point_sq(*a2, *b2, *a1), _seg_point_sq(*a2, *b2, *b1), _seg_point_sq(*a1, *b1, *a2), _seg_point_sq(*a1, *b1, *b2))


def plan_violations(plan, r, xmax, ymax, obstacles, dx, dy, check, allow_wait):
    """Sentences, one per violation; empty when every state is in X and every step in U(x)."""
    problems = []
    singles = {(0, 1), (0, -1), (-1, 0), (1, 0)} | ({(0, 0)} if allow_wait else set())
    for k, (x1, y1, x2, y2) in enumerate(plan):
        for x, y in ((x1, y1), (x2, y2)):
            if not (r <= x <= xmax - r and r <= y <= ymax - r):
                problems.append(f"state {k} outside the box")
            if any((x - ox) ** 2 + (y - oy) ** 2 <= (r + ro) ** 2 for ox, oy, ro in obstacles):
                problems.append(f"state {k} in collision")
        if (x1 - x2) ** 2 + (y1 - y2) ** 2 <= 4 * r * r:
            problems.append(f"state {k}: robots overlap")
    for k in range(len(plan) - 1):
        s, t = plan[k], plan[k + 1]
        moves = [(round((t[0] - s[0]) / dx), round((t[1] - s[1]) / dy)), (round((t[2] - s[2]) / dx), round((t[3] - s[3]) / dy))]
        if moves[0] not in singles or moves[1] not in singles or moves == [(0, 0), (0, 0)]:
            problems.append(f"step {k} is not a joint action")
        a1, b1, a2, b2 = (s[0], s[1]), (t[0], t[1]), (s[2], s[3]), (t[2], t[3])
        for a, b in ((a1, b1), (a2, b2)):
            if any(_seg_point_sq(*a, *b, ox, oy) <= (r + ro) ** 2 for ox, oy, ro in obstacles):
                problems.append(f"step {k}: a segment touches an obstacle")
        if check == "segments":
            gap_sq = _seg_seg_sq(a1, b1, a2, b2)
        else:
            gap_sq = _seg_point_sq(a1[0] - a2[0], a1[1] - a2[1], b1[0] - b2[0], b1[1] - b2[1], 0.0, 0.0)
        if gap_sq <= 4 * r * r:
            problems.append(f"step {k}: the robots come within 2r ({check})")
    return problems


# ------------------------------------------------------------------------ worlds
def _snap(q, dx, dy):
    return (round(q[0] / dx) * dx, round(q[1] / dy) * dy)


def load_worlds(names):
    """(name, r, Xmax, Ymax, obstacles, dx, dy, start_1, goal_1, start_2, goal_2) per world."""
    e = COOPERATIVE_EXAMPLE
    obstacles = [tuple(o) for o in e.obstacles]
    worlds = []
    for name in names:
        if name == "corridor":
            worlds.append((name, e.robot_radius, e.Xmax, e.Ymax, obstacles, 1.0, 1.0, e.start_1, e.goal_1, e.start_2, e.goal_2))
        elif name == "corridor_fine":
            worlds.append((name, e.robot_radius, e.Xmax, e.Ymax, obstacles, 0.5, 0.5, e.start_1, e.goal_1, e.start_2, e.goal_2))
        else:
            with open(os.path.join(SCENARIOS, name + ".json")) as handle:
                data = json.load(handle)
            qI, qG = _snap(data["qI"], 1.0, 1.0), _snap(data["qG"], 1.0, 1.0)
            worlds.append((name, data["robot_radius"], data["Xmax"], data["Ymax"], [tuple(o) for o in data["obstacles"]], 1.0, 1.0, qI, qG, qG, qI))
    return worlds


# --------------------------------------------------------------------------- run
def run(worlds, repeats):
    rows = []
    for name, r, xmax, ymax, obstacles, dx, dy, s1, g1, s2, g2 in worlds:
        for check, wait, search in VARIANTS:
            setups, seconds = [], []
            for _ in range(repeats):
                began = time.perf_counter()
                planner = TwoRobotGridPlanning(r, xmax, ymax, obstacles, dx, dy, check=check, allow_wait=wait, search=search)
                setups.append(time.perf_counter() - began)
                plan = planner.plan(s1, g1, s2, g2)
                seconds.append(planner.last_result.seconds)
            result = planner.last_result
            problems = plan_violations(plan, r, xmax, ymax, obstacles, dx, dy, check, wait) if plan else []
            if problems:
                raise SystemExit(f"{name} {check} wait={wait} {search}: invalid plan: {problems[:3]}")
            row = dict(
                world=name, free_points=int(planner.free.sum()), check=check, wait=wait, search=search,
                steps=result.steps, expanded=result.expanded, generated=result.generated,
                plan_seconds=statistics.median(seconds), setup_seconds=statistics.median(setups),
            )
            rows.append(row)
            print(
                f"| {name} | {row['free_points']} | {check} | {'yes' if wait else 'no'} | {search} | "
                f"{'-' if row['steps'] is None else row['steps']} | {row['expanded']} | {row['generated']} | "
                f"{row['plan_seconds']:.3f} | {row['setup_seconds']:.3f} |",
                flush=True,
            )
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--worlds", nargs="+", default=["corridor", "corridor_fine", "forest_30", "bug_trap", "narrow_gap"])
    parser.add_argument("--repeats", type=int, default=3, help="runs per variant, median reported (default 3)")
    parser.add_argument("--json", metavar="FILE", help="also write the rows as JSON")
    args = parser.parse_args(argv)
    print("| world | free points | check | wait | search | steps | expanded | generated | plan s | setup s |")
    print("| --- | ---: | --- | --- | --- | ---: | ---: | ---: | ---: | ---: |")
    rows = run(load_worlds(args.worlds), max(1, args.repeats))
    if args.json:
        with open(args.json, "w") as handle:
            json.dump(rows, handle, indent=1)
        print(f"rows written to {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
