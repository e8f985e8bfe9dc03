"""The vectorised engine behind :func:`planning.rrt`: many RRT iterations per numpy pass.

One RRT iteration is a nearest-point query, a stopping-configuration query and an
insertion; done one at a time, each costs dozens of small numpy calls. Here a batch of K
samples is resolved together, with the result the one-at-a-time loop gives:

1. every sample's nearest point of the swath and its stopping configuration are
   computed at once against the tree as it was before the batch (T0);
2. the batch's motions may themselves be nearer to a later sample than T0 is. Sample k's
   true nearest point is the nearest of T0's and of the motions of samples before k, so
   the outcomes are the fixed point of "recompute every sample from the motions of the
   samples before it". Sweeps that recompute only what changed reach it: after a sweep,
   every sample before the first one that changed is final (its inputs are), so at
   most K sweeps are needed and in practice a handful;
3. the motions are inserted by generation: those that start on T0 in one vectorised
   step (:meth:`graph.Tree.add_children`), then those that start on a motion of the
   previous generation, and so on.

The tree has the vertex positions and parent links of the one-at-a-time loop, up to
rounding (a point on an edge split earlier in the batch is computed on the whole edge
rather than on the piece: the same point, not always the same last bit); vertex ids may
be numbered differently within a batch. tests/test_rrt_engine.py compares the two.

Two samples of a batch whose nearest points fall within ``tol`` of each other on the
same edge would, one at a time, share a vertex. That coincidence is rare (tol is tiny)
and the batch is then run one sample at a time instead.
"""

from __future__ import annotations

import math

import numpy as np

from diskplan.geometry.kernels import segment_offset_distance_sq, segment_offset_projection
from diskplan.graphs.tree import Tree

__all__ = ["extend_batch", "extend_one_by_one"]


def _outcomes(start: np.ndarray, alpha: np.ndarray, stop: np.ndarray, distance: np.ndarray, to_goal: np.ndarray, tol: float):
    """Ends of the motions, whether each adds something, and whether it reached alpha."""
    reached = stop >= 1.0
    end = np.where(reached[:, None], alpha, start + stop[:, None] * (alpha - start))
    # Samples on the tree, and motions blocked at once, add nothing.
    adds = ~((distance <= tol) & ~to_goal) & (reached | (stop * distance >= tol))
    return end, adds, reached


def extend_batch(tree: Tree, alpha: np.ndarray, to_goal: np.ndarray, collision_checker, tol: float) -> tuple[int, int | None]:
    """Run the RRT iterations of the samples ``alpha`` (K, 2) on ``tree``, in order.

    Args:
        tree: the tree, changed in place.
        alpha: the samples (the goal where ``to_goal``).
        to_goal: (K,) which samples are the goal.
        collision_checker: provides ``stopping_parameters``.
        tol: the planner's tolerance (see :func:`planning.rrt`).

    Returns:
        ``(done, goal)``: how many samples were used and the goal's vertex id, or None.
        The samples used are a prefix: all of them, or up to a goal sample (the batch is
        cut after the first goal sample that reaches the goal against T0, since the
        samples after it are not needed if it still does once resolved).
    """
    count = len(alpha)
    # ---- 1. against T0
    # Nearest points within tol of an edge's end use that end's vertex.
    base_start, attach, slot, t, base_sq = tree.nearest_points(alpha, tol)
    if tree.num_edges():
        step = tree.edge_destinations[slot] - tree.edge_origins[slot]
        edge_len = np.hypot(step[:, 0], step[:, 1])
    else:
        edge_len = np.zeros(count)  # everyone's nearest point is the root
    stop = collision_checker.stopping_parameters(base_start, alpha)
    end, adds, reached = _outcomes(base_start, alpha, stop, np.sqrt(base_sq), to_goal, tol)
    hits = (adds & to_goal & reached).nonzero()[0]
    if hits.size and hits[0] + 1 < count:
        count = int(hits[0]) + 1
        alpha, to_goal, base_start, attach, slot, t, edge_len, base_sq = (
            v[:count] for v in (alpha, to_goal, base_start, attach, slot, t, edge_len, base_sq)
        )
        end, adds, reached = end[:count], adds[:count], reached[:count]

    # ---- 2. sweeps to the fixed point
    start = base_start.copy()
    source = np.full(count, -1, dtype=np.int64)  # -1: T0; i: the motion of sample i
    tau = np.zeros(count)  # parameter on that motion
    snapped = np.zeros(count, dtype=np.int8)  # on that motion: 0 interior, 1 its start, 2 its end
    # motion_sq[i, k]: squared distance from alpha(k) to sample i's motion if i < k moves,
    # else inf (one row per motion, so that a changed motion rewrites one row).
    motion_sq = np.full((count, count), np.inf)
    _set_rows(motion_sq, alpha, start, end, adds, adds.nonzero()[0])
    first_open = 0
    while True:
        block = slice(first_open, count)
        nearest = np.argmin(motion_sq[:, block], axis=0)
        nearest_sq = motion_sq[nearest, np.arange(first_open, count)]
        use_motion = nearest_sq < base_sq[block]
        new_source = np.where(use_motion, nearest, -1)
        new_tau = np.where(use_motion, _parameter_on(start, end, new_source, alpha[block]), 0.0)
        motion_len = _lengths(start, end, new_source)
        new_snap = np.where(use_motion, np.where(new_tau * motion_len <= tol, 1, np.where((1.0 - new_tau) * motion_len <= tol, 2, 0)), 0).astype(np.int8)
        new_start = _start_points(base_start[block], start, end, new_source, new_tau, new_snap)
        changed = (new_source != source[block]) | (new_start[:, 0] != start[block, 0]) | (new_start[:, 1] != start[block, 1])
        if not np.count_nonzero(changed):
            break
        idx = first_open + changed.nonzero()[0]
        source[idx] = new_source[changed]
        tau[idx] = new_tau[changed]
        snapped[idx] = new_snap[changed]
        start[idx] = new_start[changed]
        distance = np.sqrt(np.where(source[idx] >= 0, nearest_sq[changed], base_sq[idx]))
        stop_idx = collision_checker.stopping_parameters(start[idx], alpha[idx])
        end[idx], adds[idx], reached[idx] = _outcomes(start[idx], alpha[idx], stop_idx, distance, to_goal[idx], tol)
        _set_rows(motion_sq, alpha, start, end, adds, idx)
        first_open = int(idx[0]) + 1

    goal_hits = (adds & to_goal & reached).nonzero()[0]
    done = int(goal_hits[0]) + 1 if goal_hits.size else count
    if _coincident_splits(source[:done], slot[:done], t[:done], tau[:done], attach[:done], snapped[:done], adds[:done], edge_len[:done], _lengths(start, end, source)[:done], tol):
        return extend_one_by_one(tree, alpha[:done], to_goal[:done], collision_checker, tol)

    # ---- 3. insertion by generation
    child = _insert(tree, done, source, snapped, tau, attach, slot, t, start, end, adds)
    goal = int(child[done - 1]) if goal_hits.size else None
    return done, goal


def _set_rows(motion_sq, alpha, start, end, adds, motions) -> None:
    """Recompute the rows of ``motion_sq`` for the samples ``motions`` (their motions changed).

    Only samples after a motion can see it, so each row is computed from its first later
    sample on.
    """
    if motions.size == 0:
        return
    first = int(motions[0]) + 1
    step = end[motions] - start[motions]
    fx = start[motions, 0][:, None] - alpha[None, first:, 0]
    fy = start[motions, 1][:, None] - alpha[None, first:, 1]
    value = segment_offset_distance_sq(fx, fy, step[:, 0, None], step[:, 1, None])
    later = np.arange(first, len(alpha))[None, :] > motions[:, None]
    motion_sq[motions, first:] = np.where(later & adds[motions][:, None], value, np.inf)


def _parameter_on(start, end, source, points) -> np.ndarray:
    """Parameter of the nearest point to each point on the motion ``source`` names."""
    s = np.maximum(source, 0)
    step = end[s] - start[s]
    return segment_offset_projection(start[s, 0] - points[:, 0], start[s, 1] - points[:, 1], step[:, 0], step[:, 1])[0]


def _lengths(start: np.ndarray, end: np.ndarray, source: np.ndarray) -> np.ndarray:
    """Length of the motion each entry of ``source`` names (0 where -1)."""
    s = np.maximum(source, 0)
    step = end[s] - start[s]
    return np.where(source >= 0, np.hypot(step[:, 0], step[:, 1]), 0.0)


def _start_points(base_start, start, end, source, tau, snap) -> np.ndarray:
    """Where each motion starts: T0's point, or a point of an earlier sample's motion."""
    s = np.maximum(source, 0)
    along = np.where(snap == 1, 0.0, np.where(snap == 2, 1.0, tau))
    on_motion = start[s] + along[:, None] * (end[s] - start[s])
    return np.where((source >= 0)[:, None], on_motion, base_start)


def _coincident_splits(source, slot, t, tau, attach, snapped, adds, edge_len, motion_len, tol) -> bool:
    """Whether two moving samples split the same edge within tol of each other."""
    on_t0 = (source < 0) & (attach < 0) & adds
    on_motion = (source >= 0) & (snapped == 0) & adds
    key = np.concatenate((slot[on_t0], -1 - source[on_motion]))
    where = np.concatenate((t[on_t0] * edge_len[on_t0], tau[on_motion] * motion_len[on_motion]))
    if key.size < 2:
        return False
    order = np.lexsort((where, key))
    key, where = key[order], where[order]
    return bool(np.count_nonzero((key[1:] == key[:-1]) & (where[1:] - where[:-1] <= tol)))


def _insert(tree: Tree, done, source, snapped, tau, attach, slot, t, start, end, adds) -> np.ndarray:
    """Insert the motions of the first ``done`` samples, generation by generation.

    Returns the child vertex id of every sample (-1 for those that add nothing).
    """
    source = source[:done]
    generation = np.zeros(done, dtype=np.int64)
    on_motion = source >= 0
    while True:
        new = np.where(on_motion, generation[np.maximum(source, 0)] + 1, 0)
        if np.array_equal(new, generation):
            break
        generation = new
    child = np.full(done, -1, dtype=np.int64)
    origin = np.full(done, -1, dtype=np.int64)
    movers = adds[:done]
    for g in range(int(generation.max()) + 1 if done else 0):
        these = (movers & (generation == g)).nonzero()[0]
        if these.size == 0:
            continue
        src = source[these]
        from_t0 = src < 0
        s = np.maximum(src, 0)
        # Attach to a vertex (T0's, or a motion's start or end), or split an edge.
        vertex = np.where(from_t0, attach[these], np.where(snapped[these] == 1, origin[s], np.where(snapped[these] == 2, child[s], -1)))
        split_slot = np.where(from_t0, slot[these], tree.child_slots[np.maximum(child[s], 0)])
        split_t = np.where(from_t0, t[these], tau[these])
        ids = tree.add_children(vertex, split_slot, split_t, start[these], end[these])
        child[these] = ids
        origin[these] = tree.parents[ids]
    return child


def extend_one_by_one(tree: Tree, alpha: np.ndarray, to_goal: np.ndarray, collision_checker, tol: float) -> tuple[int, int | None]:
    """The same iterations as :func:`extend_batch`, one sample at a time.

    Faster than a batch while the tree is small (then nearly every motion changes the
    nearest points of the samples after it), and the reference the batch is checked
    against.
    """
    for k in range(len(alpha)):
        qx, qy = float(alpha[k, 0]), float(alpha[k, 1])
        xy = tree.vertices  # re-read: the arrays are replaced when they grow
        split = None
        if tree.num_edges() == 0:
            vertex = 0
            px, py = float(xy[0, 0]), float(xy[0, 1])
            distance = math.hypot(qx - px, qy - py)
        else:
            slot, t, dist_sq = tree.nearest_edge(qx, qy)
            distance = math.sqrt(dist_sq)
            u, v = tree.edge_vertices(slot)
            ax, ay = float(xy[u, 0]), float(xy[u, 1])
            dx, dy = float(xy[v, 0]) - ax, float(xy[v, 1]) - ay
            length = math.hypot(dx, dy)
            # Nearest points within tol of an edge's end use that end's vertex.
            if t * length <= tol:
                vertex, px, py = u, ax, ay
            elif (1.0 - t) * length <= tol:
                vertex, px, py = v, float(xy[v, 0]), float(xy[v, 1])
            else:
                vertex, px, py, split = -1, ax + t * dx, ay + t * dy, (u, v, t)
        if distance <= tol and not to_goal[k]:
            continue  # a sample on the tree adds nothing
        stop = collision_checker.stopping_parameter((px, py), (qx, qy))
        if stop >= 1.0:
            end = (qx, qy)
        elif stop * distance < tol:
            continue  # blocked at once
        else:
            end = (px + stop * (qx - px), py + stop * (qy - py))
        if split is not None:
            vertex = tree.split_edge(*split)
        new = tree.add_child(vertex, end)
        if to_goal[k] and stop >= 1.0:
            return k + 1, new
    return len(alpha), None
