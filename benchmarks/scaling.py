#!/usr/bin/env python3
"""How this package scales: the RRT (tree size, obstacle count, drawing, memory) and the
exact shortest path (obstacle count).

    python benchmarks/scaling.py                       # the four RRT parts, default sizes
    python benchmarks/scaling.py --parts tree draw     # some parts
    python benchmarks/scaling.py --max-tree 20000 --obstacle-counts 30 300 3000
    python benchmarks/scaling.py --parts shortest      # algorithm="shortest", 100 ... 30 000 obstacles
    python benchmarks/scaling.py --parts shortest --shortest-counts 100 1000 --shortest-seeds 1

Parts (``--parts``, default tree obstacles draw memory; ``shortest`` only when named,
it takes about 4 minutes at the default sizes on the 2-core development machine):

- ``tree``: per-iteration cost against tree size. The planner explores a 100 x 100
  world whose goal is enclosed by a ring of overlapping obstacles (unreachable, so the
  tree only grows), run with ``max_iterations`` = 100, 200, 500, 1000, ... (same seed,
  no time limit) until the tree has ``--max-tree`` vertices (default 10^5). The planner
  offers no progress hook, so runs of increasing length are timed (``plan()`` only) and
  differenced: the cost per iteration between two checkpoints is
  (T_k - T_{k-1}) / (iterations_k - iterations_{k-1}). The last limit is cut to where the
  tree should just reach --max-tree; a warm-up run comes first; runs shorter than a
  second are repeated (median of up to 3). Table and log-log plot (docs/scaling_tree.png).
- ``obstacles``: plan time against obstacle count: random forests of 30, 300, 3000 and
  30000 obstacles at constant density (0.08 obstacles per unit area, radii uniform in
  [0.2, 0.8], robot radius 0.5) in square worlds of matching size, start (1, 1) and goal
  (L - 1, L - 1). Each forest is drawn deterministically from ``--world-seed`` (less the
  obstacles covering start or goal) and redrawn until a conservative grid flood fill of
  this script's own proves it solvable (after 10 failed draws, the obstacles cutting a
  zig-zag corridor are removed instead; the note of the world says which). Median over
  ``--seeds`` planner seeds; unsolved runs count with their time and are flagged. Every
  path is checked exactly. Table and plot of plan time and of time per iteration
  (docs/scaling_obstacles.png).
- ``draw``: ``G.draw(ax)`` and ``fig.canvas.draw()`` on an Agg figure for the tree part's
  largest tree (or one grown here to ``--max-tree`` vertices).
- ``memory``: ``tracemalloc`` peak of one ``plan()`` call against tree size (runs of
  1/100, 1/10 and all of the tree part's largest iteration count); bytes per vertex
  should stay flat if memory grows linearly.
- ``shortest``: ``algorithm="shortest"`` against obstacle count (issue 15): the random
  forests of :mod:`forests` (radii uniform in [0.5, 1.5], nominal coverage 25 %, robot
  radius 0.3, qI = (1, 1), qG = (L - 1, L - 1)), n = ``--shortest-counts`` (default 100,
  300, 1 000, 3 000, 10 000, 30 000), world seeds 0 .. ``--shortest-seeds`` - 1 (default
  5). Each (n, seed) runs in a child process of its own (``sys.executable`` on this
  script): one untimed warm-up on the course's example, then the constructor, ``plan()``
  (time limit ``--shortest-time-limit``, default 600 s) and ``find_barrier`` (median of
  ``--barrier-repeats``, default 3) are timed with ``gc.collect()`` before each; circles
  opened and segment tests come from ``last_result.details``; memory is the child's
  peak resident set, ``resource.getrusage(RUSAGE_SELF).ru_maxrss`` read in the child
  (the number RUSAGE_CHILDREN would give the parent for that child alone) just after
  ``plan()``, beside the same reading just before the constructor (the interpreter, the
  imports, the warm-up and the world). The path is checked exactly afterwards. Per n:
  medians over the seeds; the growth exponents from ``--fit-from`` (default 1 000) up
  are least-squares slopes on log-log of the medians. Table and log-log plot
  (docs/scaling_shortest.png).

Everything is deterministic given the seeds (the timings, of course, are not).
"""

from __future__ import annotations

import argparse
import gc
import json
import math
import os
import resource
import statistics
import subprocess
import sys
import time
import tracemalloc
from typing import Any
from collections.abc import Sequence

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
for _path in (HERE, ROOT):
    if _path not in sys.path:
        sys.path.insert(0, _path)

import numpy as np  # noqa: E402

from exact_check import path_violations, segment_collisions  # noqa: E402
from diskplan.path_planning import CircularMobileRobotPathPlanning  # noqa: E402
from diskplan.world.scenario import Scenario, save_world  # noqa: E402

PARTS = ("tree", "obstacles", "draw", "memory", "shortest")
#: the parts run when --parts is not given (shortest takes about 10 minutes)
DEFAULT_PARTS = ("tree", "obstacles", "draw", "memory")
#: obstacle counts of the shortest part
SHORTEST_COUNTS = (100, 300, 1000, 3000, 10000, 30000)
#: obstacles per unit area of the random forests
FOREST_DENSITY = 0.08
FOREST_RADII = (0.2, 0.8)
FOREST_ROBOT_RADIUS = 0.5
#: obstacles closer than this (beyond r + r_o) to the start, goal or fallback corridor are removed
CORRIDOR_MARGIN = 0.05


# ------------------------------------------------------------------------ worlds
def ring_world(seed: int = 0) -> Scenario:
    """A 100 x 100 world whose goal (75, 75) is enclosed by a ring of overlapping obstacles.

    12 obstacles of radius 0.5 at distance 3 from the goal; with the robot's radius 0.5
    their grown disks (radius 1.0) have centres 1.55 apart, so consecutive grown disks
    overlap and the goal is unreachable. 30 more obstacles are scattered away from the
    start and the ring so the tree meets some obstacles while it fills the world.
    """
    r, size = 0.5, 100.0
    goal = np.array([75.0, 75.0])
    count, ring_radius, obstacle_radius = 12, 3.0, 0.5
    angles = 2 * math.pi * np.arange(count) / count
    ring = np.column_stack([goal[0] + ring_radius * np.cos(angles), goal[1] + ring_radius * np.sin(angles),
                            np.full(count, obstacle_radius)])
    spacing = 2 * ring_radius * math.sin(math.pi / count)
    assert spacing < 2 * (r + obstacle_radius) - 0.1, "the ring must be closed"
    assert ring_radius > r + obstacle_radius, "the goal must be free"
    rng = np.random.default_rng(seed)
    scattered = []
    while len(scattered) < 30:
        x, y = rng.uniform(5, 95, 2)
        radius = rng.uniform(0.5, 2.0)
        if math.hypot(x - goal[0], y - goal[1]) > 8 + radius and math.hypot(x - 5, y - 5) > 3 + radius:
            scattered.append((float(x), float(y), float(radius)))
    obstacles = [tuple(map(float, o)) for o in ring] + scattered
    return Scenario("ring_100", r, size, size, obstacles, (5.0, 5.0), (float(goal[0]), float(goal[1])), solvable=False)


def certified_connected(world: Scenario, cell: float) -> bool:
    """Whether a conservative grid flood fill proves a free path from qI to qG exists.

    The box [r, X - r] x [r, Y - r] is cut into squares of side ``cell``. A square is
    surely free when its centre is farther than r + r_o + cell * sqrt(2) / 2 from every
    obstacle centre (then every point of the square is free). The segment between the
    centres of two edge-adjacent surely-free squares lies in their union, and the segment
    from qI (qG) to the centre of its own square lies in that square, so 4-connected
    surely-free squares from qI's square to qG's prove that the world is solvable. False
    means "not proven", not "unsolvable". Vectorised: a stencil per obstacle chunk, then
    a breadth-first search over index arrays.
    """
    r = world.robot_radius
    nx, ny = int((world.Xmax - 2 * r) // cell), int((world.Ymax - 2 * r) // cell)
    if nx < 1 or ny < 1:
        return False
    blocked = np.zeros((ny, nx), dtype=bool)
    obstacles = np.asarray(world.obstacles, dtype=float).reshape(-1, 3)
    if len(obstacles):
        # a hair more than the margin, so that rounding can only make the test stricter
        reach = (r + obstacles[:, 2] + cell * math.sqrt(0.5)) * (1 + 1e-9) + 1e-12
        span = int(math.ceil(reach.max() / cell)) + 1
        offsets = np.arange(-span, span + 1)
        for begin in range(0, len(obstacles), 4096):
            o, rr = obstacles[begin:begin + 4096], reach[begin:begin + 4096]
            ci = np.floor((o[:, 0] - r) / cell).astype(np.int64)  # the obstacle centre's column
            cj = np.floor((o[:, 1] - r) / cell).astype(np.int64)
            ii = ci[:, None, None] + offsets[None, None, :]  # (k, 1, s) columns
            jj = cj[:, None, None] + offsets[None, :, None]  # (k, s, 1) rows
            dx = r + (ii + 0.5) * cell - o[:, 0, None, None]
            dy = r + (jj + 0.5) * cell - o[:, 1, None, None]
            hit = (dx * dx + dy * dy <= (rr * rr)[:, None, None]) & (ii >= 0) & (ii < nx) & (jj >= 0) & (jj < ny)
            k, a, b = np.nonzero(hit)
            blocked[jj[k, a, 0], ii[k, 0, b]] = True

    def square(q: Sequence[float]) -> int:
        i = min(nx - 1, max(0, int((q[0] - r) // cell)))
        j = min(ny - 1, max(0, int((q[1] - r) // cell)))
        # q must lie in that square (it may not, at the far walls beyond the last full square)
        if not (r + i * cell <= q[0] <= r + (i + 1) * cell and r + j * cell <= q[1] <= r + (j + 1) * cell):
            return -1
        return j * nx + i

    source, target = square(world.qI), square(world.qG)
    free = ~blocked.ravel()
    if source < 0 or target < 0 or not free[source] or not free[target]:
        return False
    seen = np.zeros(nx * ny, dtype=bool)
    seen[source] = True
    frontier = np.array([source])
    while len(frontier):
        column = frontier % nx
        steps = [frontier[column > 0] - 1, frontier[column < nx - 1] + 1, frontier[frontier >= nx] - nx,
                 frontier[frontier < nx * (ny - 1)] + nx]
        candidates = np.unique(np.concatenate(steps))
        candidates = candidates[free[candidates] & ~seen[candidates]]
        seen[candidates] = True
        if seen[target]:
            return True
        frontier = candidates
    return False


def forest_world(count: int, seed: int = 0, attempts: int = 10) -> Scenario:
    """``count`` random obstacles at constant density in a square, proven solvable.

    The side is L = sqrt(count / FOREST_DENSITY); start (1, 1), goal (L - 1, L - 1);
    obstacles are uniform in [0, L]^2 with radii uniform in FOREST_RADII, less those that
    cover the start or the goal. Draws are repeated (generator seeded by ``[seed, count,
    attempt]``) until :func:`certified_connected` proves the world solvable; after
    ``attempts`` failures the last draw is made solvable by removing the obstacles that
    come within CORRIDOR_MARGIN of a zig-zag corridor (checked with the exact checker).
    The same (count, seed) always gives the same world; ``note`` says how it was made.
    """
    r = FOREST_ROBOT_RADIUS
    side = math.sqrt(count / FOREST_DENSITY)
    start, goal = (1.0, 1.0), (side - 1.0, side - 1.0)
    cell = max(0.2, side / 2000)
    for attempt in range(attempts):
        rng = np.random.default_rng([seed, count, attempt])
        obstacles = np.column_stack([rng.uniform(0.0, side, (count, 2)), rng.uniform(*FOREST_RADII, count)])
        keep = np.ones(count, dtype=bool)
        for q in (start, goal):
            keep &= np.hypot(obstacles[:, 0] - q[0], obstacles[:, 1] - q[1]) > r + obstacles[:, 2] + CORRIDOR_MARGIN
        kept = obstacles[keep]
        world = Scenario(f"forest_{count}", r, side, side, [tuple(map(float, o)) for o in kept], start, goal, solvable=True)
        world.note = (f"random forest, density {FOREST_DENSITY}, seed [{seed}, {count}, {attempt}], "
                      f"{len(kept)} of {count} obstacles kept")
        if certified_connected(world, cell):
            world.note += ", solvable by a grid flood fill"
            return world
    corridor = [start, (0.65 * side, 0.2 * side), (0.35 * side, 0.5 * side), (0.8 * side, 0.65 * side), goal]
    blocked = {k for _, k, _ in segment_collisions(corridor, r + CORRIDOR_MARGIN, kept)}
    kept = kept[[k not in blocked for k in range(len(kept))]]
    assert not path_violations(corridor, r, side, side, kept), "the corridor must be free"
    world.obstacles = [tuple(map(float, o)) for o in kept]
    world.note += f", then {len(blocked)} removed to clear a corridor"
    return world


def make_planner(world: Scenario, seed: int, max_iterations: int | None, time_limit: float | None) -> CircularMobileRobotPathPlanning:
    return CircularMobileRobotPathPlanning(world.robot_radius, world.Xmax, world.Ymax, world.obstacles, seed=seed,
                                           max_iterations=max_iterations, time_limit=time_limit)


def timed_plan(world: Scenario, seed: int, max_iterations: int | None, time_limit: float | None):
    """(seconds of plan() alone, G, path, last_result)."""
    planner = make_planner(world, seed, max_iterations, time_limit)
    gc.collect()
    began = time.perf_counter()
    G, path = planner.plan(world.qI, world.qG)
    seconds = time.perf_counter() - began
    return seconds, G, path, planner.last_result


def checkpoints():
    """100, 200, 500, 1000, 2000, 5000, ... (iteration limits of the tree part), without end."""
    decade = 100
    while True:
        for step in (1, 2, 5):
            yield step * decade
        decade *= 10


def log(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def markdown_table(headers: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    return "\n".join(["| " + " | ".join(headers) + " |", "|" + "|".join(" --- " for _ in headers) + "|"]
                     + ["| " + " | ".join(row) + " |" for row in rows])


def plain_table(headers: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(headers)]
    lines = ["  ".join(h.rjust(w) for h, w in zip(headers, widths)), "  ".join("-" * w for w in widths)]
    lines += ["  ".join(c.rjust(w) for c, w in zip(row, widths)) for row in rows]
    return "\n".join(lines)


def print_table(title: str, headers: Sequence[str], rows: Sequence[Sequence[str]], markdown: bool) -> None:
    print(f"\n{title}\n")
    print(markdown_table(headers, rows) if markdown else plain_table(headers, rows))


def _figure():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


# -------------------------------------------------------------------------- parts
def part_tree(args: argparse.Namespace, results: dict[str, Any]) -> Any:
    """Per-iteration cost against tree size; returns the largest tree (for the draw part)."""
    world = ring_world(args.world_seed)
    timed_plan(world, args.seed, 200, None)  # warm-up: imports, caches, first allocations
    rows, biggest = [], None
    previous_seconds, previous_iterations = 0.0, 0
    limits = checkpoints()
    limit = next(limits)
    while True:
        times, result, G = [], None, None
        while True:
            seconds, G, path, result = timed_plan(world, args.seed, limit, None)
            times.append(seconds)
            if path:
                raise SystemExit(f"error: the ring world was solved after {result.iterations} iterations: it must not be")
            if len(times) >= 3 or sum(times) >= 1.0:
                break
        seconds = statistics.median(times)
        iterations, size = result.iterations, result.tree_size
        marginal = (seconds - previous_seconds) / (iterations - previous_iterations) if iterations > previous_iterations else math.nan
        rows.append({"max_iterations": limit, "iterations": iterations, "tree_size": size, "seconds": seconds,
                     "us_per_iteration_cumulative": 1e6 * seconds / iterations,
                     "us_per_iteration_marginal": 1e6 * marginal, "repeats": len(times)})
        log(f"tree: {iterations} iterations, {size} vertices, {seconds:.3f} s ({1e6 * marginal:.1f} us/iteration since the last checkpoint)")
        previous_seconds, previous_iterations = seconds, iterations
        biggest = G
        if size >= args.max_tree:
            results["iterations_for_max_tree"] = limit
            break
        # the next checkpoint, or fewer iterations if those should already reach --max-tree
        limit = next(limits)
        estimate = int(math.ceil(args.max_tree * iterations / max(1, size) * 1.02))
        if estimate < limit:
            limit = max(estimate, iterations + 1)
    results["tree"] = rows
    print_table(f"Per-iteration cost against tree size (world {world.name}: goal enclosed, seed {args.seed}; "
                "marginal = between this checkpoint and the previous one)",
                ["iterations", "tree size", "plan() s", "us/iteration (cumulative)", "us/iteration (marginal)"],
                [[str(r["iterations"]), str(r["tree_size"]), f"{r['seconds']:.3f}", f"{r['us_per_iteration_cumulative']:.1f}",
                  f"{r['us_per_iteration_marginal']:.1f}"] for r in rows], args.markdown)
    if args.plot_dir:
        plt = _figure()
        fig, ax = plt.subplots(figsize=(6, 4.2))
        sizes = [r["tree_size"] for r in rows]
        ax.loglog(sizes, [r["us_per_iteration_marginal"] for r in rows], "o-", label="marginal (between checkpoints)")
        ax.loglog(sizes, [r["us_per_iteration_cumulative"] for r in rows], "s--", label="cumulative (total / iterations)")
        base = rows[0]["us_per_iteration_marginal"]
        ax.loglog(sizes, [base * s / sizes[0] for s in sizes], ":", color="gray", label="linear growth, for reference")
        ax.set_ylim(min(r["us_per_iteration_cumulative"] for r in rows) / 3, max(r["us_per_iteration_marginal"] for r in rows) * 5)
        ax.set_xlabel("tree size (vertices)")
        ax.set_ylabel("microseconds per RRT iteration")
        ax.set_title("RRT cost per iteration vs tree size (unreachable goal)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        target = os.path.join(args.plot_dir, "scaling_tree.png")
        fig.savefig(target, dpi=110)
        plt.close(fig)
        log(f"saved {target}")
    return biggest


def part_obstacles(args: argparse.Namespace, results: dict[str, Any]) -> None:
    rows = []
    for count in args.obstacle_counts:
        world = forest_world(count, args.world_seed)
        if args.save_worlds:
            os.makedirs(args.save_worlds, exist_ok=True)
            save_world(world, os.path.join(args.save_worlds, f"{world.name}.json"))
        runs = []
        for seed in range(args.seeds):
            seconds, G, path, result = timed_plan(world, seed, None, args.time_limit)
            violations = path_violations(path, world.robot_radius, world.Xmax, world.Ymax, world.obstacles, world.qI, world.qG) if path else []
            runs.append({"seed": seed, "seconds": seconds, "solved": bool(path), "iterations": result.iterations,
                         "tree_size": result.tree_size, "violations": len(violations)})
            log(f"obstacles: {world.name} ({len(world.obstacles)} obstacles, side {world.Xmax:.0f}) seed {seed}: "
                f"{'solved' if path else 'no path'} in {seconds:.3f} s, {result.iterations} iterations"
                + (f", VIOLATIONS: {violations[0]}" if violations else ""))
        rows.append({"requested": count, "obstacles": len(world.obstacles), "side": world.Xmax,
                     "median_seconds": statistics.median(r["seconds"] for r in runs),
                     "median_iterations": statistics.median(r["iterations"] for r in runs),
                     "solved": sum(r["solved"] for r in runs), "runs": len(runs),
                     "violations": sum(1 for r in runs if r["violations"]), "per_run": runs})
    results["obstacles"] = rows
    print_table(f"Plan time against obstacle count (constant density {FOREST_DENSITY}/unit^2, robot r {FOREST_ROBOT_RADIUS}, "
                f"time limit {args.time_limit:g} s, median of {args.seeds} seeds)",
                ["obstacles", "world side", "solved/runs", "median plan() s", "median iterations", "us/iteration", "runs w/ violations"],
                [[str(r["obstacles"]), f"{r['side']:.1f}", f"{r['solved']}/{r['runs']}", f"{r['median_seconds']:.3f}",
                  f"{r['median_iterations']:.0f}", f"{1e6 * r['median_seconds'] / max(1, r['median_iterations']):.0f}",
                  str(r["violations"])] for r in rows], args.markdown)
    if args.plot_dir:
        plt = _figure()
        fig, (ax, ax_iter) = plt.subplots(1, 2, figsize=(10, 4.2))
        counts = [r["obstacles"] for r in rows]
        ax.loglog(counts, [r["median_seconds"] for r in rows], "o-", label="median plan() time")
        for r in rows:
            if r["solved"] < r["runs"]:
                ax.annotate(f"{r['solved']}/{r['runs']} solved\n(time limit)", (r["obstacles"], r["median_seconds"]), fontsize=8,
                            textcoords="offset points", xytext=(-20, -24))
        ax.set_xlabel("obstacles (world side grows as sqrt(count))")
        ax.set_ylabel("seconds")
        ax.set_title("plan time vs obstacle count, constant density")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        ax_iter.loglog(counts, [1e6 * r["median_seconds"] / max(1, r["median_iterations"]) for r in rows], "s-", color="tab:green")
        ax_iter.set_xlabel("obstacles")
        ax_iter.set_ylabel("microseconds per iteration (median run)")
        ax_iter.set_title("cost per RRT iteration vs obstacle count")
        ax_iter.grid(True, which="both", alpha=0.3)
        fig.tight_layout()
        target = os.path.join(args.plot_dir, "scaling_obstacles.png")
        fig.savefig(target, dpi=110)
        plt.close(fig)
        log(f"saved {target}")


def _iterations_for_max_tree(args: argparse.Namespace, results: dict[str, Any]) -> int:
    """An iteration limit whose tree (ring world, --seed) has at least --max-tree vertices."""
    if "iterations_for_max_tree" not in results:
        world = ring_world(args.world_seed)
        limit = args.max_tree
        while True:
            _, _, _, result = timed_plan(world, args.seed, limit, None)
            if result.tree_size >= args.max_tree:
                break
            limit = int(limit * 1.05 * args.max_tree / max(1, result.tree_size)) + 1
        results["iterations_for_max_tree"] = limit
    return results["iterations_for_max_tree"]


def part_draw(args: argparse.Namespace, results: dict[str, Any], tree: Any) -> None:
    if tree is None or tree.num_vertices() < args.max_tree:
        log(f"draw: growing a tree of {args.max_tree} vertices")
        limit = _iterations_for_max_tree(args, results)
        _, tree, _, _ = timed_plan(ring_world(args.world_seed), args.seed, limit, None)
    plt = _figure()
    fig, ax = plt.subplots(figsize=(8, 8))
    began = time.perf_counter()
    tree.draw(ax)
    drawn = time.perf_counter()
    fig.canvas.draw()
    rendered = time.perf_counter()
    plt.close(fig)
    edges = tree.num_edges() if hasattr(tree, "num_edges") else math.nan
    row = {"vertices": tree.num_vertices(), "edges": edges, "draw_seconds": drawn - began,
           "canvas_seconds": rendered - drawn, "total_seconds": rendered - began}
    results["draw"] = row
    print_table("G.draw(ax) on an 8 x 8 inch Agg figure",
                ["vertices", "edges", "G.draw(ax) s", "fig.canvas.draw() s", "total s"],
                [[str(row["vertices"]), str(row["edges"]), f"{row['draw_seconds']:.3f}", f"{row['canvas_seconds']:.3f}",
                  f"{row['total_seconds']:.3f}"]], args.markdown)


def part_memory(args: argparse.Namespace, results: dict[str, Any]) -> None:
    world = ring_world(args.world_seed)
    largest = _iterations_for_max_tree(args, results)
    rows = []
    for limit in sorted({max(100, largest // 100), max(100, largest // 10), largest}):
        planner = make_planner(world, args.seed, limit, None)
        gc.collect()
        tracemalloc.start()
        tracemalloc.reset_peak()
        G, _ = planner.plan(world.qI, world.qG)
        current, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        size = planner.last_result.tree_size
        rows.append({"iterations": planner.last_result.iterations, "tree_size": size, "peak_bytes": peak,
                     "retained_bytes": current, "peak_bytes_per_vertex": peak / size})
        log(f"memory: {size} vertices, peak {peak / 2**20:.2f} MiB")
        del G, planner
    results["memory"] = rows
    print_table("tracemalloc peak during one plan() call (ring world)",
                ["iterations", "tree size", "peak MiB", "held after plan() MiB", "peak bytes/vertex"],
                [[str(r["iterations"]), str(r["tree_size"]), f"{r['peak_bytes'] / 2**20:.2f}",
                  f"{r['retained_bytes'] / 2**20:.2f}", f"{r['peak_bytes_per_vertex']:.0f}"] for r in rows], args.markdown)


# ----------------------------------------------------------------- the shortest part
def _max_rss_mib() -> float:
    """This process's peak resident set so far (ru_maxrss: KiB on Linux, bytes on macOS)."""
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / (2 ** 20 if sys.platform == "darwin" else 2 ** 10)


def shortest_child(n: int, seed: int, attempt: int, time_limit: float, repeats: int) -> dict[str, Any]:
    """One measurement of the shortest part, in the child process (see the module's docstring)."""
    from diskplan.complete.contact_graph import find_barrier
    from diskplan.world.scenario import COURSE_EXAMPLE
    from forests import dense_forest

    w = COURSE_EXAMPLE  # warm-up: first calls pay one-off costs
    CircularMobileRobotPathPlanning(w.robot_radius, w.Xmax, w.Ymax, w.obstacles, algorithm="shortest").plan(w.qI, w.qG)
    find_barrier(w.robot_radius, w.Xmax, w.Ymax, w.obstacles, w.qI, w.qG)
    world = dense_forest(n, seed, attempt=attempt)
    gc.collect()
    rss_before = _max_rss_mib()
    began = time.perf_counter()
    planner = CircularMobileRobotPathPlanning(world.robot_radius, world.Xmax, world.Ymax, world.obstacles,
                                              algorithm="shortest", time_limit=time_limit, seed=0)
    constructed = time.perf_counter()
    _, path = planner.plan(world.qI, world.qG)
    planned = time.perf_counter()
    rss_plan = _max_rss_mib()
    result = planner.last_result
    details = result.details
    del planner, _
    barrier = []
    for _ in range(repeats):
        gc.collect()
        start = time.perf_counter()
        certificate = find_barrier(world.robot_radius, world.Xmax, world.Ymax, world.obstacles, world.qI, world.qG)
        barrier.append(time.perf_counter() - start)
    violations = path_violations(path, world.robot_radius, world.Xmax, world.Ymax, world.obstacles, world.qI, world.qG) if path else []
    return {"n": n, "seed": seed, "attempt": attempt, "side": world.Xmax, "solved": bool(path), "reason": result.reason,
            "constructor_seconds": constructed - began, "plan_seconds": planned - constructed,
            "find_barrier_seconds": statistics.median(barrier), "find_barrier_all": barrier,
            "barrier_found": certificate is not None,
            "circles_opened": details.get("circles_opened"), "segment_tests": details.get("segment_tests"),
            "segments": details.get("segments"), "arcs": details.get("arcs"), "expansions": result.iterations,
            "optimal_length": result.optimal_length, "path_length": result.path_length, "vertices": len(path),
            "violations": len(violations), "rss_before_mib": rss_before, "peak_rss_mib": rss_plan,
            "peak_rss_end_mib": _max_rss_mib()}


def growth_exponent(xs: Sequence[float], ys: Sequence[float]) -> float:
    """The least-squares slope of log(y) on log(x) (NaN for fewer than two points)."""
    points = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x > 0 and y and y > 0]
    if len(points) < 2:
        return math.nan
    lx, ly = np.array(points).T
    return float(np.polyfit(lx, ly, 1)[0])


def part_shortest(args: argparse.Namespace, results: dict[str, Any]) -> None:
    from forests import dense_forest, dense_forest_side

    rows = []
    for n in args.shortest_counts:
        runs = []
        for seed in range(args.shortest_seeds):
            attempt = dense_forest(n, seed).extra["attempt"]  # the decision runs here, not in the measured child
            command = [sys.executable, os.path.abspath(__file__), "--shortest-child", str(n), str(seed), str(attempt),
                       repr(args.shortest_time_limit), str(args.barrier_repeats)]
            done = subprocess.run(command, capture_output=True, text=True, check=False)
            if done.returncode != 0:
                raise SystemExit(f"error: the child for n={n}, seed={seed} failed:\n{done.stderr}")
            run = json.loads(done.stdout.strip().splitlines()[-1])
            runs.append(run)
            log(f"shortest: n={n} seed {seed} (draw {attempt}): {'solved' if run['solved'] else run['reason']}, constructor "
                f"{run['constructor_seconds']:.3f} s, plan {run['plan_seconds']:.3f} s, find_barrier {run['find_barrier_seconds']:.3f} s, "
                f"{run['circles_opened']} circles opened, peak RSS {run['peak_rss_mib']:.0f} MiB"
                + (f", {run['violations']} VIOLATION(S)" if run["violations"] else ""))

        def med(key: str, group: list = runs) -> float:
            values = [r[key] for r in group if r[key] is not None]
            return statistics.median(values) if values else math.nan

        rows.append({"n": n, "side": dense_forest_side(n), "runs": len(runs), "solved": sum(r["solved"] for r in runs),
                     "violations": sum(1 for r in runs if r["violations"]),
                     "constructor_seconds": med("constructor_seconds"), "plan_seconds": med("plan_seconds"),
                     "find_barrier_seconds": med("find_barrier_seconds"), "circles_opened": med("circles_opened"),
                     "segment_tests": med("segment_tests"), "peak_rss_mib": med("peak_rss_mib"),
                     "max_peak_rss_mib": max(r["peak_rss_mib"] for r in runs), "rss_before_mib": med("rss_before_mib"),
                     "ms_per_circle": statistics.median(1e3 * r["plan_seconds"] / r["circles_opened"] for r in runs
                                                        if r["circles_opened"]) if any(r["circles_opened"] for r in runs) else math.nan,
                     "per_run": runs})
    fit = [r for r in rows if r["n"] >= args.fit_from]
    exponents = {key: growth_exponent([r["n"] for r in fit], [r[key] for r in fit])
                 for key in ("plan_seconds", "constructor_seconds", "find_barrier_seconds", "circles_opened", "ms_per_circle",
                             "peak_rss_mib")}
    results["shortest"] = {"rows": rows, "fit_from": args.fit_from, "fit_points": [r["n"] for r in fit], "exponents": exponents}
    print_table(f"algorithm='shortest' against obstacle count (random forests: radii 0.5-1.5, nominal coverage 25 %, robot r 0.3, "
                f"corners to corners; median of {args.shortest_seeds} world seed(s); each run in a child process)",
                ["obstacles", "box side", "solved/runs", "constructor s", "plan s", "find_barrier s", "circles opened",
                 "plan ms / circle", "segment tests", "peak RSS MiB", "RSS before constructor MiB", "runs w/ violations"],
                [[str(r["n"]), f"{r['side']:.1f}", f"{r['solved']}/{r['runs']}", f"{r['constructor_seconds']:.3g}",
                  f"{r['plan_seconds']:.3g}", f"{r['find_barrier_seconds']:.3g}", f"{r['circles_opened']:.0f}",
                  f"{r['ms_per_circle']:.3g}", f"{r['segment_tests']:.0f}", f"{r['peak_rss_mib']:.0f}",
                  f"{r['rss_before_mib']:.0f}", str(r["violations"])] for r in rows], args.markdown)
    names = {"plan_seconds": "plan()", "constructor_seconds": "constructor", "find_barrier_seconds": "find_barrier",
             "circles_opened": "circles opened", "ms_per_circle": "plan time per circle opened", "peak_rss_mib": "peak RSS"}
    where = f"n = {', '.join(str(n) for n in results['shortest']['fit_points'])}"
    print(f"\ngrowth exponents (least squares on log-log of the medians, {where}):")
    for key, value in exponents.items():
        print(f"  {names[key]}: " + (f"n^{value:.2f}" if not math.isnan(value) else "- (fewer than two counts from --fit-from up)"))
    if args.plot_dir and rows:
        plt = _figure()
        fig, (ax, ax_right) = plt.subplots(1, 2, figsize=(11, 4.4))
        counts = [r["n"] for r in rows]
        for key, style in (("plan_seconds", "o-"), ("constructor_seconds", "s--"), ("find_barrier_seconds", "^:")):
            ax.loglog(counts, [r[key] for r in rows], style, label=names[key])
        if len(fit) >= 2:
            lx = np.log([r["n"] for r in fit])
            slope, intercept = np.polyfit(lx, np.log([r["plan_seconds"] for r in fit]), 1)
            xs = np.array([fit[0]["n"], fit[-1]["n"]], dtype=float)
            ax.loglog(xs, np.exp(intercept) * xs ** slope, "-", color="gray", alpha=0.6, linewidth=4,
                      label=f"plan() fit from {args.fit_from}: n^{slope:.2f}")
        if counts[0] <= 30000 <= counts[-1]:
            ax.loglog([30000], [5.0], "*", color="k", markersize=10, label="issue 15 goal: plan() <= 5 s at 30 000")
        ax.set_xlabel("obstacles (box side grows as sqrt(n))")
        ax.set_ylabel("seconds (median over world seeds)")
        ax.set_title("algorithm='shortest': time vs obstacle count")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        ax_right.loglog(counts, [r["circles_opened"] for r in rows], "o-", color="tab:green", label="circles opened")
        ax_right.loglog(counts, [r["peak_rss_mib"] for r in rows], "s-", color="tab:purple", label="peak RSS (MiB)")
        ax_right.loglog(counts, [r["ms_per_circle"] for r in rows], "^-", color="tab:red", label="plan ms per circle opened")
        ax_right.set_xlabel("obstacles")
        ax_right.set_title("work, memory and cost per opening")
        ax_right.grid(True, which="both", alpha=0.3)
        ax_right.legend(fontsize=8)
        fig.tight_layout()
        target = os.path.join(args.plot_dir, "scaling_shortest.png")
        fig.savefig(target, dpi=110)
        plt.close(fig)
        log(f"saved {target}")


# --------------------------------------------------------------------------- main
def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description="Scaling measurements of this package's RRT.")
    parser.add_argument("--parts", nargs="+", choices=PARTS, default=list(DEFAULT_PARTS),
                        help="which parts to run (default: tree obstacles draw memory; shortest only when named)")
    parser.add_argument("--max-tree", type=int, default=100_000, help="largest tree size for tree/draw/memory (default 1e5)")
    parser.add_argument("--obstacle-counts", type=int, nargs="+", default=[30, 300, 3000, 30000],
                        help="obstacle counts of the random forests (default 30 300 3000 30000)")
    parser.add_argument("--seeds", type=int, default=3, help="planner seeds per forest (default 3)")
    parser.add_argument("--time-limit", type=float, default=30.0, help="seconds per plan() in the obstacles part (default 30)")
    parser.add_argument("--seed", type=int, default=0, help="planner seed of the tree/draw/memory parts (default 0)")
    parser.add_argument("--world-seed", type=int, default=0, help="seed of the generated worlds (default 0)")
    parser.add_argument("--plot-dir", default=os.path.join(ROOT, "docs"), help="where the PNGs go (default docs/; '' for none)")
    parser.add_argument("--save-worlds", metavar="DIR", help="also write the generated forests as world JSON files there")
    parser.add_argument("--shortest-counts", type=int, nargs="+", default=list(SHORTEST_COUNTS),
                        help="obstacle counts of the shortest part (default 100 300 1000 3000 10000 30000)")
    parser.add_argument("--shortest-seeds", type=int, default=5, help="world seeds per count in the shortest part (default 5)")
    parser.add_argument("--shortest-time-limit", type=float, default=600.0,
                        help="the planner's time_limit in the shortest part (default 600 s)")
    parser.add_argument("--barrier-repeats", type=int, default=3, help="timed find_barrier calls per run, median (default 3)")
    parser.add_argument("--fit-from", type=int, default=1000,
                        help="the growth exponents use the counts from this one up (default 1000)")
    parser.add_argument("--markdown", action="store_true", help="print the tables as Markdown")
    parser.add_argument("--json", metavar="FILE", help="also write every measurement as JSON there")
    parser.add_argument("--shortest-child", nargs=5, metavar=("N", "SEED", "ATTEMPT", "TIME_LIMIT", "REPEATS"),
                        help=argparse.SUPPRESS)  # internal: one measurement of the shortest part, JSON on stdout
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.shortest_child:
        n, seed, attempt, limit, repeats = args.shortest_child
        print(json.dumps(shortest_child(int(n), int(seed), int(attempt), float(limit), int(repeats))))
        return 0
    if args.max_tree < 100:
        raise SystemExit("error: --max-tree must be at least 100")
    if args.seeds < 1 or any(c < 1 for c in args.obstacle_counts):
        raise SystemExit("error: --seeds and --obstacle-counts must be positive")
    if args.shortest_seeds < 1 or args.barrier_repeats < 1 or any(c < 1 for c in args.shortest_counts):
        raise SystemExit("error: --shortest-seeds, --barrier-repeats and --shortest-counts must be positive")
    if args.plot_dir:
        os.makedirs(args.plot_dir, exist_ok=True)
    results: dict[str, Any] = {}
    began = time.perf_counter()
    tree = None
    if "tree" in args.parts:
        tree = part_tree(args, results)
    if "obstacles" in args.parts:
        part_obstacles(args, results)
    if "draw" in args.parts:
        part_draw(args, results, tree)
    del tree
    if "memory" in args.parts:
        part_memory(args, results)
    if "shortest" in args.parts:
        part_shortest(args, results)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as handle:
            json.dump({"args": vars(args), "results": results}, handle, indent=1, default=str)
    log(f"total {time.perf_counter() - began:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
