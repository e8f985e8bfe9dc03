#!/usr/bin/env python3
"""What deciding "no path" costs: ContactGraph construction and one barrier() query.

    python benchmarks/barrier_timing.py                       # ../shared/scenarios/*.json
    python benchmarks/barrier_timing.py W.json ... --random 300 1500

For each world file (keys robot_radius, Xmax, Ymax, obstacles, qI, qG, solvable): the best
of several runs (timeit) of building the graph, of one query on the built graph, and of
the two together, in milliseconds; whether a barrier was found and whether that matches
the file's "solvable". ``--random N ...`` adds unsolvable worlds of tests/worlds.py (a ring
round the goal, an unbroken wall) with about N obstacles each. No assertion on times.
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import sys
import timeit

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path[:0] = [ROOT, os.path.join(ROOT, "tests")]

from barrier import ContactGraph  # noqa: E402
from obstacle import parse_circular_obstacles  # noqa: E402


def best_ms(call, budget=0.3):
    """Best time of one call in ms, repeated for about ``budget`` seconds."""
    once = timeit.timeit(call, number=1)
    number = max(1, int(budget / 5 / max(once, 1e-7)))
    return 1e3 * min(timeit.repeat(call, number=number, repeat=5)) / number


def measure(name, r, X, Y, obstacles, qI, qG, solvable):
    obstacles = parse_circular_obstacles(obstacles)
    graph = ContactGraph(r, X, Y, obstacles)
    certificate = graph.barrier(qI, qG)
    build = best_ms(lambda: ContactGraph(r, X, Y, obstacles))
    query = best_ms(lambda: graph.barrier(qI, qG))
    both = best_ms(lambda: ContactGraph(r, X, Y, obstacles).barrier(qI, qG))
    found = certificate is not None
    matches = "" if solvable is None else ("yes" if found == (not solvable) else "NO")
    return f"| {name} | {len(obstacles)} | {build:.3f} | {query:.3f} | {both:.3f} | {'barrier' if found else 'None'} | {matches} |"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("worlds", nargs="*", default=sorted(glob.glob(os.path.join(ROOT, "..", "..", "shared", "scenarios", "*.json"))) or sorted(glob.glob("/work/shared/scenarios/*.json")))
    parser.add_argument("--random", nargs="*", type=int, default=[], help="obstacle counts of random unsolvable worlds")
    args = parser.parse_args()
    print("| world | n | graph ms | barrier() ms | both ms | answer | matches solvable |")
    print("|---|---:|---:|---:|---:|---|---|")
    for path in args.worlds:
        with open(path) as f:
            world = json.load(f)
        name = world.get("name", os.path.basename(path))
        print(measure(name, world["robot_radius"], world["Xmax"], world["Ymax"], world["obstacles"], world["qI"][:2], world["qG"][:2], world.get("solvable")), flush=True)
    if args.random:
        from worlds import ring_world, wall_world

        for n in args.random:
            for seed in range(2):
                ring = ring_world(seed, "normal", n, "goal")
                print(measure(f"ring_world(seed={seed}, clutter={n})", ring.robot_radius, ring.xmax, ring.ymax, ring.obstacles, ring.qI, ring.qG, False), flush=True)
                wall = wall_world(seed, "normal", max(8, n // 10), None, n - max(8, n // 10))
                print(measure(f"wall_world(seed={seed}, {len(wall.obstacles)})", wall.robot_radius, wall.xmax, wall.ymax, wall.obstacles, wall.qI, wall.qG, False), flush=True)


if __name__ == "__main__":
    main()
