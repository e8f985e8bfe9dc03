"""The tangent graph of a small world (at most :data:`tangent_graph.SMALL_WORLD` disks), all at once.

In a small world one dense pass over all pairs of circles (start and goal as radius-0
circles) is cheaper than the lazy per-circle build with visibility pruning.
:func:`small_world_tables` returns every free tangent segment and every free arc as flat
per-node tables (:class:`SmallWorldTables`); :class:`tangent_graph.TangentGraph` copies the
nodes in and, when the search opens a circle, only writes its nodes' adjacency lists.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from diskplan.complete.angle_intervals import TWO_PI, AngleUnion, mod2pi
from diskplan.complete.junctions import PINCH_HALF, junction_filter
from diskplan.complete.polyline_check import exact_segment_clear
from diskplan.geometry.index_arrays import expand_ranges
from diskplan.geometry.kernels import segment_offset_distance_sq

__all__ = ["DENSE_LIMIT", "SmallWorldTables", "pairs", "small_world_tables"]


#: largest (rows x columns) of one dense test; bigger tests are split into row chunks
DENSE_LIMIT = 1 << 14
#: node numbers of the start and the goal (tangent points follow from 2)
START, GOAL = 0, 1


@dataclass
class SmallWorldTables:
    """The free tangent graph of a small world as lists (nodes 2, 3, ... in order of
    (circle, angle); entry k of each per-node list is node k + 2).

    ``x, y, circle, angle, h``: the nodes' coordinates, circle, angle on it (radians,
    [0, 2 pi)) and distance to the goal; ``start_targets, start_lengths``: the segments from
    the start (the goal is node 1); per node: ``other`` the node its one segment leads to (-1:
    back to the start, not an edge) and its ``length``; ``sweep`` (radians, > 0) and
    ``arc_free`` of the arc to the next node of the circle counter-clockwise (node
    ``next``); ``first[i] .. first[i + 1]`` the entries of circle i; ``segment_tests``:
    candidates tested.
    """

    x: list[float]
    y: list[float]
    circle: list[int]
    angle: list[float]
    h: list[float]
    start_targets: list[int]
    start_lengths: list[float]
    first: list[int]
    other: list[int]
    length: list[float]
    sweep: list[float]
    arc_free: list[bool]
    next: list[int]
    segment_tests: int


_PAIR_CACHE: dict[int, tuple[np.ndarray, np.ndarray]] = {}


def pairs(m: int) -> tuple[np.ndarray, np.ndarray]:
    """(I, J): all pairs 0 <= I < J < m, row by row (np.triu_indices(m, 1), cached)."""
    if m not in _PAIR_CACHE:
        _PAIR_CACHE[m] = np.triu_indices(m, 1)
    return _PAIR_CACHE[m]


def small_world_tables(graph: Any, start: tuple[float, float], goal: tuple[float, float]) -> SmallWorldTables:
    """Every free tangent segment and arc of a small world, in one vectorised pass.

    Args:
        graph: the :class:`tangent_graph.TangentGraph` (its prepared disks ``cx, cy, R``,
            ``bounds``, ``disks``, ``junctions``, blocked intervals and segment thresholds);
        start, goal: free points in B.

    Start and goal join the circles as radius-0 circles n and n + 1; each pair i < j has
    up to 4 candidate tangents (outer +-, inner +- when the disks are apart). A candidate is
    kept when both ends are in B (within the slack), not inside a blocked interval of their
    circles (where many disks overlap, as a cheap first cut) nor exactly on a contact point,
    and it is free by the test of :meth:`tangent_graph.TangentGraph._free_segments` (the
    float slack, tiny disks exactly, the junction tests), run only against the disks whose
    capsule around the centre segment c_i c_j - radius R_k + max(R_i, R_j) - contains c_k:
    every tangent of the pair lies in the hull of D_i and D_j. Tangent points become nodes
    2, 3, ... in order of (circle, angle) (0 and 1: start and goal).
    """
    dcx, dcy, dR = graph.cx, graph.cy, graph.R
    bounds, disks, junctions = graph.bounds, graph.disks, graph.junctions
    hit_sq, near_sq, tiny, sigma = graph._hit_sq, graph._near_sq, graph._tiny, graph.sigma
    n = len(dR)
    (sx, sy), (gx, gy) = start, goal
    rmax = float(dR.max()) if n else 0.0
    cx, cy, R = np.append(dcx, (sx, gx)), np.append(dcy, (sy, gy)), np.append(dR, (0.0, 0.0))
    I, J = pairs(n + 2)
    P = len(I)
    dx, dy = cx[J] - cx[I], cy[J] - cy[I]
    d = np.hypot(dx, dy)
    safe = np.maximum(d, 1e-300)
    beta = np.arctan2(dy, dx)
    Ri, Rj = R[I], R[J]
    a_out = np.arccos(np.clip((Ri - Rj) / safe, -1.0, 1.0))
    a_in = np.arccos(np.clip((Ri + Rj) / safe, -1.0, 1.0))
    # Blocked intervals of every circle (for the arcs, and circles with no free point).
    blo, bhi, bfam, _ = graph._blocked
    full = np.zeros(n, dtype=bool)
    full[bfam[bhi - blo >= TWO_PI]] = True
    point_union = None
    if n and len(disks["nb_item"]) >= n:
        # Where many disks overlap, a tangent point inside a blocked interval lies in another
        # disk: dropping those first is cheaper than testing their segments. Contact points
        # (pinch-wide intervals) are left to the exact side tests.
        wide = (bhi - blo) > 4.0 * PINCH_HALF
        point_union = AngleUnion(flat=(blo[wide], bhi[wide], bfam[wide], n))
    # valid candidates (flat index 4 p + t)
    overlap = np.zeros((n + 2, n + 2), dtype=bool)
    starts = disks["nb_start"]
    overlap[np.repeat(np.arange(n), np.diff(starts)), disks["nb_item"]] = True
    dead = np.append(full, (False, False))
    pair_ok = ~(dead[I] | dead[J]) & (d > 0.0)
    valid = np.empty((P, 4), dtype=bool)
    valid[:, 0] = pair_ok
    valid[:, 1] = pair_ok & (I < n)  # start-goal: one segment
    valid[:, 2] = pair_ok & (J < n) & ~overlap[I, J]
    valid[:, 3] = valid[:, 2]
    cand = np.flatnonzero(valid.ravel())
    tests = len(cand)
    p, t = cand >> 2, cand & 3
    i, j = I[p], J[p]
    alpha = beta[p] + np.where(t & 1, 1.0, -1.0) * np.where(t < 2, a_out[p], a_in[p])
    ux, uy = np.cos(alpha), np.sin(alpha)
    side = np.where(t < 2, 1.0, -1.0)
    ax, ay = cx[i] + R[i] * ux, cy[i] + R[i] * uy
    bx, by = cx[j] + side * R[j] * ux, cy[j] + side * R[j] * uy
    angle_j = np.arctan2(by - cy[j], bx - cx[j])
    xmin, xmax, ymin, ymax = bounds
    sg = sigma
    ok = (xmin - sg <= bx) & (bx <= xmax + sg) & (ymin - sg <= by) & (by <= ymax + sg) & (xmin - sg <= ax) & (ax <= xmax + sg) & (ymin - sg <= ay) & (ay <= ymax + sg)
    circle_i, circle_j = i < n, j < n
    if point_union is not None:
        ok &= ~(circle_i & point_union.contains(alpha, np.where(circle_i, i, 0)))
        ok &= ~(circle_j & point_union.contains(angle_j, np.where(circle_j, j, 0)))
    if junctions.pinched:
        pinched = np.zeros(n + 2, dtype=bool)
        pinched[junctions.pinched] = True
        for e in np.flatnonzero(ok & (pinched[i] | pinched[j])).tolist():
            for c, a_, x_, y_ in ((int(i[e]), float(alpha[e]), float(ax[e]), float(ay[e])), (int(j[e]), float(angle_j[e]), float(bx[e]), float(by[e]))):
                if c < n and pinched[c] and not junctions.snapped_angles(c, [a_], [x_], [y_])[1][0]:
                    ok[e] = False
    # the segment test against the disks in each pair's capsule
    if n:
        own_a, own_b = np.where(circle_i, i, -1), np.where(circle_j, j, -1)
        reach_p = np.maximum(Ri, Rj) + 1e-9 * (1.0 + max(bounds[1], bounds[3], rmax))
        ex_p, ey_p = dx / safe, dy / safe
        hit = np.zeros(len(cand), dtype=bool)
        live = np.flatnonzero(ok)  # candidates still in, grouped by pair
        cand_of_pair = np.searchsorted(p[live], np.arange(P + 1))
        own_i = np.flatnonzero(I < n)
        rows = max(1, DENSE_LIMIT // n)
        near_seg, near_disk = [], []
        for s in range(0, P, rows):
            e = min(P, s + rows)
            fx = dcx[None, :] - cx[I[s:e], None]
            fy = dcy[None, :] - cy[I[s:e], None]
            along = fx * ex_p[s:e, None] + fy * ey_p[s:e, None]
            across = fx * ey_p[s:e, None] - fy * ex_p[s:e, None]
            reach = dR[None, :] + reach_p[s:e, None]
            near = (np.abs(across) <= reach) & (along >= -reach) & (along <= d[s:e, None] + reach)
            # not against the pair's own disks (J >= n for a point, I >= n for start-goal)
            rows_i = own_i[(own_i >= s) & (own_i < e)]
            near[rows_i - s, I[rows_i]] = False
            rows_j = rows_i[J[rows_i] < n]
            near[rows_j - s, J[rows_j]] = False
            flat = near.ravel().nonzero()[0]
            pp = flat // n
            kk = flat - pp * n
            pp += s
            owner, seg = expand_ranges(cand_of_pair[pp], cand_of_pair[pp + 1] - cand_of_pair[pp])
            k = kk[owner]
            seg = live[seg]
            fx, fy = ax[seg] - dcx[k], ay[seg] - dcy[k]
            ddx, ddy = bx[seg] - ax[seg], by[seg] - ay[seg]
            D = segment_offset_distance_sq(fx, fy, ddx, ddy)
            refused = D <= hit_sq[k]
            close = ~refused & (D <= near_sq[k])
            if close.any():
                for q in np.flatnonzero(close & tiny[k]).tolist():
                    src = disks["source"][k[q]]
                    o = graph.world.obstacles[src]
                    if not exact_segment_clear(float(ax[seg[q]]), float(ay[seg[q]]), float(bx[seg[q]]), float(by[seg[q]]), float(o[0]), float(o[1]), float(o[2]), graph.r):
                        refused[q] = True
                close &= ~refused
                near_seg.append(seg[close])
                near_disk.append(k[close])
            hit[seg[refused]] = True
        ok &= ~hit
        if near_seg:
            ns, nd = np.concatenate(near_seg), np.concatenate(near_disk)
            junction_filter(ok, ns, nd, np.ones(len(ns), dtype=bool), ax, ay, bx, by, own_a, own_b, junctions, sg)
        elif junctions.has_spoke.any():
            empty = np.empty(0, dtype=np.int64)
            junction_filter(ok, empty, empty, np.empty(0, dtype=bool), ax, ay, bx, by, own_a, own_b, junctions, sg)
    return _tables(n, goal, tests, i[ok], j[ok], alpha[ok], angle_j[ok], ax[ok], ay[ok], bx[ok], by[ok], blo, bhi, bfam, junctions)


def _tables(n, goal, tests, i, j, alpha, angle_j, ax, ay, bx, by, blo, bhi, bfam, junctions) -> SmallWorldTables:
    """Nodes, per-node segment ends and per-circle arcs of the free segments (i, j)."""
    a_end, b_end = np.flatnonzero(i < n), np.flatnonzero(j < n)
    na = len(a_end)
    end_circle = np.concatenate((i[a_end], j[b_end]))
    end_angle = mod2pi(np.concatenate((alpha[a_end], angle_j[b_end])))
    by_angle = np.argsort(end_angle, kind="stable")
    order = by_angle[np.argsort(end_circle[by_angle], kind="stable")]
    pos = np.empty(len(order), dtype=np.int64)
    pos[order] = np.arange(2, len(order) + 2)
    node_a = np.zeros(len(i), dtype=np.int64)  # the start-goal segment starts at START
    node_a[a_end] = pos[:na]
    node_b = np.where(j == n, START, GOAL)
    node_b[b_end] = pos[na:]
    length = np.hypot(bx - ax, by - ay)
    end_seg = np.concatenate((a_end, b_end))
    other = np.concatenate((node_b[a_end], node_a[b_end]))
    other = np.where(other == START, -1, other)  # no edges back to the start
    circle = end_circle[order]
    ang = end_angle[order]
    # arcs between angularly consecutive nodes of each circle (those with >= 2 nodes)
    first = np.searchsorted(circle, np.arange(n + 1))
    E = len(order)
    k = np.arange(E)
    last = first[circle + 1] - 1
    wrap = k == last
    nxt = np.where(wrap, first[circle], k + 1)
    sweep = ang[nxt] - ang + np.where(wrap, TWO_PI, 0.0)
    arc_free = first[circle + 1] - first[circle] >= 2
    xs, ys = np.concatenate((ax[a_end], bx[b_end]))[order], np.concatenate((ay[a_end], by[b_end]))[order]
    test_ang, test_sweep = ang, sweep
    if junctions.pinched and E:
        # nodes next to a contact point: on their exact side of it, for the arc tests
        shift = np.zeros(E)
        for c in junctions.pinched:
            lo_c, hi_c = int(first[c]), int(first[c + 1])
            if hi_c > lo_c:
                snapped, _ = junctions.snapped_angles(c, ang[lo_c:hi_c].tolist(), xs[lo_c:hi_c].tolist(), ys[lo_c:hi_c].tolist())
                shift[lo_c:hi_c] = (np.array(snapped) - ang[lo_c:hi_c] + math.pi) % TWO_PI - math.pi
        test_ang, test_sweep = ang + shift, sweep + shift[nxt] - shift
    if len(blo) and E:
        by_circle = np.argsort(bfam, kind="stable")
        ilo, iw = mod2pi(blo[by_circle]), (bhi - blo)[by_circle]
        istart = np.searchsorted(bfam[by_circle], np.arange(n + 1))
        owner, q = expand_ranges(istart[circle], istart[circle + 1] - istart[circle])
        s = test_ang[owner]
        meets = (mod2pi(s - ilo[q]) <= iw[q]) | (mod2pi(ilo[q] - s) <= test_sweep[owner])
        arc_free[owner[meets]] = False
    gx, gy = goal
    from_start = np.flatnonzero((j == n) | (i == n))
    targets = np.where(i[from_start] == n, GOAL, node_a[from_start])
    return SmallWorldTables(
        x=xs.tolist(), y=ys.tolist(), circle=circle.tolist(), angle=ang.tolist(), h=np.hypot(xs - gx, ys - gy).tolist(),
        start_targets=targets.tolist(), start_lengths=length[from_start].tolist(),
        first=first.tolist(), other=other[order].tolist(), length=length[end_seg][order].tolist(),
        sweep=sweep.tolist(), arc_free=arc_free.tolist(), next=(nxt + 2).tolist(), segment_tests=tests,
    )
