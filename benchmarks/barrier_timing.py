#!/usr/bin/env python3
"""What deciding "no path" costs: ContactGraph construction and one barrier() query.

    python benchmarks/barrier_timing.py                       # ../shared/scenarios/*.json
    python benchmarks/barrier_timing.py W.json ... --random 300 1500

For each world file (keys robot_radius, Xmax, Ymax, obstacles, qI, qG, solvable): the best
of several runs (timeit) of building the graph, of one query on the built graph, and of
the two together, in milliseconds; whether a barrier was found and whether that matches
the file's "solvable". ``--random N ...`` adds the benchmark's held-out unsolvable worlds
(:func:`unsolvable_worlds.held_out_world`: a random forest with a ring round the goal or a
wall across the box) with N obstacles each, two seeds. No assertion on times.
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import sys
import timeit

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [ROOT, HERE]

from diskplan.complete.contact_graph import ContactGraph  # noqa: E402
from diskplan.world.obstacles import parse_circular_obstacles  # noqa: E402
from diskplan.world.world import World
from unsolvable_worlds import held_out_world  # noqa: E402


def best_ms(call, budget=0.3):
    """Best time of one call in ms, repeated for about ``budget`` seconds."""
    once = timeit.timeit(call, number=1)
    number = max(1, int(budget / 5 / max(once, 1e-7)))
    return 1e3 * min(timeit.repeat(call, number=number, repeat=5)) / number


def measure(name, r, X, Y, obstacles, qI, qG, solvable):
    obstacles = parse_circular_obstacles(obstacles)
    graph = ContactGraph(World.from_checked(r, X, Y, obstacles))
    certificate = graph.barrier(qI, qG)
    build = best_ms(lambda: ContactGraph(World.from_checked(r, X, Y, obstacles)))
    query = best_ms(lambda: graph.barrier(qI, qG))
    both = best_ms(lambda: ContactGraph(World.from_checked(r, X, Y, obstacles)).barrier(qI, qG))
    found = certificate is not None
    matches = "" if solvable is None else ("yes" if found == (not solvable) else "NO")
    return f"| {name} | {len(obstacles)} | {build:.3f} | {query:.3f} | {both:.3f} | {'barrier' if found else 'None'} | {matches} |"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("worlds", nargs="*", default=sorted(glob.glob(os.path.join(ROOT, "..", "shared", "scenarios", "*.json"))))
    parser.add_argument("--random", nargs="*", type=int, default=[], help="obstacle counts of random unsolvable worlds")
    args = parser.parse_args()
    print("| world | n | graph ms | barrier() ms | both ms | answer | matches solvable |")
    print("|---|---:|---:|---:|---:|---|---|")
    for path in args.worlds:
        with open(path) as f:
            world = json.load(f)
        name = world.get("name", os.path.basename(path))
        print(measure(name, world["robot_radius"], world["Xmax"], world["Ymax"], world["obstacles"], world["qI"][:2], world["qG"][:2], world.get("solvable")), flush=True)
    for n in args.random:
        for seed in range(2):
            world = held_out_world(n, seed)
            print(measure(world.name, world.robot_radius, world.Xmax, world.Ymax, world.obstacles, world.qI[:2], world.qG[:2], False), flush=True)

if __name__ == "__main__":
    main()
