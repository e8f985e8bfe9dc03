#!/usr/bin/env python3
"""Behaviour fingerprint: every planner on the course example and examples/*.json.

    python benchmarks/fingerprint.py > before.json     # on the old code
    python benchmarks/fingerprint.py > after.json      # on the new
    diff before.json after.json                        # nothing: behaviour unchanged

For each world, planner, shortcut on/off and seed 0, 1: the reason, iterations, tree
size, path length, G's vertex count, a hash of the path's floats (repr), and the
certificate's chain. PRM also answers a second query (qG -> qI) on the same object.
Timings are left out (they vary run to run).
"""
import glob, hashlib, json, os, sys
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
from midterm import CircularMobileRobotPathPlanning  # noqa: E402
try:  # the package's layout, else the flat one it came from (to compare before and after)
    from diskplan.world.scenario import COURSE_EXAMPLE, load_world
except ImportError:
    from world_files import COURSE_EXAMPLE, load_world  # noqa: E402

def row(planner, G, p):
    r = planner.last_result
    return {
        "reason": r.reason, "iterations": r.iterations, "tree_size": r.tree_size,
        "path_length": repr(r.path_length), "G_vertices": G.num_vertices(),
        "path_vertices": len(p), "path_hash": hashlib.sha1(repr([tuple(map(float, q)) for q in p]).encode()).hexdigest()[:16],
        "chain": None if r.certificate is None else [str(c) for c in r.certificate.chain],
        "optimal_length": None if r.optimal_length is None else repr(r.optimal_length),
    }

def main():
    worlds = [COURSE_EXAMPLE] + [load_world(f) for f in sorted(glob.glob(os.path.join(ROOT, "examples", "*.json")))]
    out = {}
    for w in worlds:
        for algorithm in ("rrt", "rrt_connect", "prm", "shortest"):
            for shortcut in (False, True):
                for seed in (0, 1):
                    P = CircularMobileRobotPathPlanning(w.robot_radius, w.Xmax, w.Ymax, w.obstacles, seed=seed, algorithm=algorithm, shortcut=shortcut, max_iterations=20000, time_limit=None)
                    G, p = P.plan(w.qI, w.qG)
                    key = f"{w.name}/{algorithm}/shortcut={shortcut}/seed={seed}"
                    out[key] = row(P, G, p)
                    if algorithm == "prm":
                        G, p = P.plan(w.qG, w.qI)
                        out[key + "/second"] = row(P, G, p)
    json.dump(out, sys.stdout, indent=1, sort_keys=True)
    print()

if __name__ == "__main__":
    main()
