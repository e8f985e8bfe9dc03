"""The tangent graph (reduced visibility graph) of disks in a box, built lazily.

C-space: the closed disks D_i (centre c_i, radius R_i = r + r_i) in the closed box
B = [r, Xmax - r] x [r, Ymax - r]. The shortest free path (an infimum, attained in the
closure of the free space) is made of straight segments tangent to the circles and arcs of
the circles (B is convex, so it never bends at a wall). :class:`TangentGraph` holds:

- nodes: the start, the goal and tangent points on circles (``(x, y)`` floats, rounded to
  a few ulps of the coordinates: approximate constructions);
- segments: tangents start/goal-circle and circle-circle (2 outer ones, and 2 inner ones
  when the disks are apart), kept when free: no closer to any other disk than its radius
  minus a float slack (:data:`SLACK_ULPS`; grazing is a limit of free paths), ends in B,
  and meeting no junction segment of touching or overlapping disks or of a disk and a wall
  (:mod:`junctions`, exact: the slack never opens a closed contact);
- arcs between angularly consecutive nodes of a circle that meet no blocked interval of it
  (where another disk covers the circle or the circle leaves B; where the disks touch
  exactly - decided with :func:`geometry.within_reach` / :func:`geometry.exact_sum_sign` -
  the contact point blocks, and a node next to it lies on the side an exact test says).

Laziness: a circle is *opened* (its tangents to the not yet opened circles and to the
goal are made, then its arcs) only when the search first expands a node on it; every
segment between two circles is thus made once, by the first of them opened.

Visibility pruning when a circle is opened: the tangent rays leaving circle i form two
families (turning either way), each indexed by the angle alpha of the tangent point. A disk
k hides an interval of alpha (its rays hit D_k within distance F_k = |c_i - c_k| + R_k of
c_i); a candidate whose target lies farther than F_k (at least N_j = |c_i - c_j| - R_j) in a
hidden direction is dropped without a segment test. Disks are taken in order of F, in stages
of growing size (24, 72, 216, ...); a candidate is checked against the union of the last stage
wholly nearer than it, and once a stage's union (plus the walls' and circle i's own blocked
intervals) covers both families, every farther disk is hidden and the stages stop. The
remaining candidates are tested in one vectorised call (in large worlds through the grid of
:class:`obstacle.DiskObstacleSet`); the unions are :mod:`angle_intervals`'. Worlds of at most
:data:`SMALL_WORLD` disks skip the hiding: there one dense pass over all pairs
(:mod:`small_world_tangents`) builds everything when the start is expanded.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from diskplan.collision.disk_set import DiskObstacleSet
from diskplan.complete.angle_intervals import HIDE_MARGIN, TWO_PI, mod2pi, staged_hidden, staged_unions
from diskplan.complete.junctions import Junctions, blocked_table, junction_filter
from diskplan.complete.openings import CircleOpenings
from diskplan.complete.polyline_check import exact_segment_clear
from diskplan.complete.prepared_disks import SLACK_ULPS, prepare_disks, segment_slack
from diskplan.complete.small_world_tangents import DENSE_LIMIT, small_world_tables
from diskplan.geometry.index_arrays import expand_ranges
from diskplan.geometry.kernels import segment_offset_distance_sq
from diskplan.world.world import World

__all__ = ["SLACK_ULPS", "SMALL_WORLD", "prepare_disks", "segment_slack", "TangentGraph"]


#: up to this many disks, opening a circle tests every candidate (no hiding) and the
#: geometry of all pairs is computed once
SMALL_WORLD = 64
#: (segment, disk) pairs tested per set of array operations
PAIR_CHUNK = 8192
#: circles opened together in a large world (the one the search needs and those of the next
#: nodes it is likely to expand)
BATCH = 4
#: large worlds test segments through the grid when (segments x disks) exceeds this (the dense
#: pass measured slower on forest_300 even at 2^15 pairs)
DENSE_PAIRS = 0


def _wall_exit(px: float, py: float, D: float, shift: float, bounds: tuple[float, float, float, float]) -> tuple[list[float], list[float]]:
    """Angles psi - shift for which the point p + D (cos psi, sin psi) lies outside B (shrunk
    by HIDE_MARGIN at both ends)."""
    xmin, xmax, ymin, ymax = bounds
    lo, hi = [], []
    for dist, direction in ((px - xmin, math.pi), (xmax - px, 0.0), (py - ymin, -math.pi / 2), (ymax - py, math.pi / 2)):
        a = dist / D
        if a >= 1.0:
            continue
        w = math.pi if a <= -1.0 else math.acos(a)
        lo.append(direction - shift - w + HIDE_MARGIN)
        hi.append(direction - shift + w - HIDE_MARGIN)
    return lo, hi


class TangentGraph(CircleOpenings):
    """The lazily built tangent graph of one world and one query (see the module docs).

    Args:
        world: the robot, its box and the obstacles (:class:`diskplan.world.World`; its
            planning radius R is the robot's radius here).
        start, goal: free positions in B (may lie on a wall).
        gap_margin: gaps (between disks, or a disk and a wall) of at most this length count
            as closed (:func:`prepare_disks`); 0: only exact touching.
        closed: necks to close as well (:func:`prepare_disks`).
        contacts: the world's touching pairs and wall contacts when known already
            (:func:`prepare_disks`; from the contact graph).

    Node 0 is the start, node 1 the goal. ``adjacency[u]`` lists ``(v, length, sweep)``:
    ``sweep`` is None for a segment, else the signed angle (counter-clockwise positive) of
    the arc from u to v on their circle.
    """

    START, GOAL = 0, 1

    def __init__(self, world: World, start: tuple[float, float], goal: tuple[float, float], gap_margin: float = 0.0, closed: tuple | list = (), contacts: tuple | None = None):
        self.world = world
        self.r = world.radius
        self.gap_margin = float(gap_margin)
        self.closed = list(closed)
        (xmin, xmax), (ymin, ymax) = world.bounds
        self.bounds = (xmin, xmax, ymin, ymax)
        disks = prepare_disks(world, self.gap_margin, self.closed, contacts)
        self.disks = disks
        self.cx, self.cy, self.R = disks["cx"], disks["cy"], disks["R"]
        self.n = len(self.R)
        self.Rmax = float(self.R.max()) if self.n else 0.0
        self.goal = (float(goal[0]), float(goal[1]))
        # nodes: coordinates, circle (-1 for start/goal), angle on the circle, heuristic
        self.x: list[float] = []
        self.y: list[float] = []
        self.circle: list[int] = []
        self.angle: list[float] = []
        self.h: list[float] = []
        self.adjacency: list[list[tuple[int, float, float | None]]] = []
        self._add_nodes([start[0], goal[0]], [start[1], goal[1]], [-1, -1], [0.0, 0.0])
        self.opened = np.zeros(self.n, dtype=bool)
        self._open_flags = [False] * self.n  # the same, for cheap tests per expansion
        self._R_list = self.R.tolist()
        self.circle_nodes: dict[int, list[int]] = {}
        self.segments: list[tuple[int, int]] = []
        self.arcs: list[tuple[int, float, float]] = []  # (circle, start angle, sweep)
        self.start_expanded = False
        self.circles_opened = 0
        self.segment_tests = 0
        self.junctions = Junctions(disks, self.r, self.bounds, world.Xmax, world.Ymax)
        self.sigma, self._hit_sq, self._near_sq, self._tiny = segment_slack(self.cx, self.cy, self.R, self.bounds)
        for k, slack in self.junctions.forced_near.items():
            # a closed neck: every segment through it counts as near both sides
            self._near_sq[k] = (self.R[k] + self.sigma + slack) ** 2
        self._blocked = blocked_table(disks, self.junctions)
        starts, items = disks["nb_start"], disks["nb_item"]
        owner = np.repeat(np.arange(self.n), np.diff(starts))
        self._partner_keys = np.sort(owner * self.n + items)
        self._cgrid = None  # the grid of centres (large worlds, made on first use)
        # the grid of DiskObstacleSet finds the disks near each segment in large worlds
        self._grid_set = DiskObstacleSet(np.stack((self.cx, self.cy), 1), self.R, ((self.bounds[0], self.bounds[1]), (self.bounds[2], self.bounds[3]))) if self.n > SMALL_WORLD else None

    # ----------------------------------------------------------------- nodes
    def _add_nodes(self, xs, ys, circles, angles) -> int:
        first = len(self.x)
        gx, gy = self.goal
        self.x.extend(xs)
        self.y.extend(ys)
        self.circle.extend(circles)
        self.angle.extend(angles)
        self.h.extend(math.hypot(x - gx, y - gy) for x, y in zip(xs, ys))
        self.adjacency.extend([] for _ in xs)
        return first

    def __len__(self) -> int:
        return len(self.x)

    @staticmethod
    def small_world() -> int:
        """:data:`SMALL_WORLD` (read when called, so that tests may change it)."""
        return SMALL_WORLD

    # The graph interface of graph.Graph, for code that handles every planner's G alike.
    def num_vertices(self) -> int:
        """Nodes built: start, goal and tangent points."""
        return len(self.x)

    def num_edges(self) -> int:
        """Tangent segments and arcs built."""
        return len(self.segments) + len(self.arcs)

    @property
    def vertices(self) -> np.ndarray:
        """Node positions, shape (num_vertices(), 2) (a copy)."""
        return np.column_stack((self.x, self.y)) if self.x else np.empty((0, 2))

    def blocked_intervals(self, i: int) -> tuple[np.ndarray, np.ndarray]:
        """Closed angle intervals (lo, hi) of circle i covered by another disk or outside B
        (:func:`junctions.blocked_table`; a contact point is :data:`junctions.PINCH_HALF`
        wide). A circle inside another disk or wholly outside B gets one interval covering
        everything."""
        lo, hi, _, start = self._blocked
        return lo[start[i]:start[i + 1]], hi[start[i]:start[i + 1]]

    # -------------------------------------------------------------- expansion
    def expand(self, u: int, soon=None) -> None:
        """Make everything the search needs before relaxing node u's edges.

        ``soon``: when u's circle must be opened in a large world, a callable giving nodes the
        search is likely to expand next (best first); the unopened circles among them are
        opened in the same batch (up to :data:`BATCH` circles), since one opening costs
        mostly fixed overhead."""
        if u == self.START:
            if not self.start_expanded:
                self.start_expanded = True
                if self.n <= SMALL_WORLD:
                    self._build_small_world()
                else:
                    self._expand_start()
            return
        i = self.circle[u]
        if i >= 0 and not self._open_flags[i]:
            if self.n <= SMALL_WORLD:
                self._open_small(i)
                return
            batch = [i]
            if soon is not None and BATCH > 1:
                flags, circle = self._open_flags, self.circle
                for v in soon():
                    c = circle[v]
                    if c >= 0 and not flags[c] and c not in batch:
                        batch.append(c)
                        if len(batch) == BATCH:
                            break
            self._open_circles(batch)

    def _hider_order(self, px: float, py: float, exclude: int):
        """Offsets, distances, N = d - R, F = d + R from point p to every disk (inf for
        ``exclude``), and the disks in order of F."""
        dx, dy = self.cx - px, self.cy - py
        d = np.hypot(dx, dy)
        N, F = d - self.R, d + self.R
        if exclude >= 0:
            N[exclude] = np.inf
            F[exclude] = np.inf
        order = np.argsort(F, kind="stable")
        return dx, dy, d, N, F, order

    def _expand_start(self) -> None:
        """Tangents from the start to every visible circle, and the direct start-goal segment."""
        qx, qy = self.x[0], self.y[0]
        gx, gy = self.goal
        self._test_and_add_point_segments(qx, qy, np.array([gx]), np.array([gy]), np.array([-1]), np.array([0.0]))
        if self.n == 0:
            return
        dx, dy, d, N, F, order = self._hider_order(qx, qy, -1)
        beta = np.arctan2(dy, dx)
        half = np.arcsin(np.clip(self.R / np.maximum(d, 1e-300), 0.0, 1.0))

        def intervals(hiders, D):
            wl, wh = _wall_exit(qx, qy, D, 0.0, self.bounds)
            lo = np.concatenate((beta[hiders] - half[hiders] + HIDE_MARGIN, wl))
            hi = np.concatenate((beta[hiders] + half[hiders] - HIDE_MARGIN, wh))
            return [(lo, hi)]

        Ds, unions = staged_unions(order, F, self.n, intervals)
        D = Ds[-1] if Ds and unions[-1].covers else math.inf
        targets = np.flatnonzero(N <= D)
        if targets.size == 0:
            return
        # Tangent points on circle j: angle gamma +- acos(R_j / d_j), gamma = direction c_j -> q.
        gamma = np.arctan2(-dy[targets], -dx[targets])
        acos_t = np.arccos(np.clip(self.R[targets] / d[targets], -1.0, 1.0))
        j = np.concatenate((targets, targets))
        ang = np.concatenate((gamma + acos_t, gamma - acos_t))
        tx = self.cx[j] + self.R[j] * np.cos(ang)
        ty = self.cy[j] + self.R[j] * np.sin(ang)
        ray = np.arctan2(ty - qy, tx - qx)
        keep = ~staged_hidden(ray, N[j], np.zeros(len(j), dtype=np.int64), Ds, unions)
        self._test_and_add_point_segments(qx, qy, tx[keep], ty[keep], j[keep], ang[keep])

    def _free_segments(self, ax, ay, bx, by, own_a, own_b) -> np.ndarray:
        """(K,) bool: segment a-b is free of every disk but its own (-1: none), ends in B.

        Free (see :func:`segment_slack`): farther than R_k - slack from every other disk k
        (floats; tiny disks exactly), both ends in B within the slack, and meeting no junction
        segment (:func:`junctions.junction_filter`, exact). Small worlds test every disk in
        one dense pass; large ones the disks of the grid cells each segment crosses.
        """
        xmin, xmax, ymin, ymax = self.bounds
        sg = self.sigma
        ok = (xmin - sg <= bx) & (bx <= xmax + sg) & (ymin - sg <= by) & (by <= ymax + sg) & (xmin - sg <= ax) & (ax <= xmax + sg) & (ymin - sg <= ay) & (ay <= ymax + sg)
        self.segment_tests += len(ax)
        if self.n == 0 or not ok.any():
            return ok
        seg = disk = None
        if self.n > SMALL_WORLD and len(ax) * self.n > DENSE_PAIRS:
            rows = np.flatnonzero(ok)
            pairs = self._grid_set.near_segments(np.stack((ax[rows], ay[rows]), 1), np.stack((bx[rows], by[rows]), 1))
            if pairs is not None:
                seg, disk = pairs
                disk = self._grid_set.source_index[disk]
                seg = rows[seg]
        if seg is None:  # every disk against every segment, in chunks of at most DENSE_LIMIT pairs
            rows = np.flatnonzero(ok)
            step = max(1, DENSE_LIMIT // self.n)
            for s in range(step, len(rows), step):
                self._free_segments_rows(ok, rows[s:s + step], ax, ay, bx, by, own_a, own_b)
            rows = rows[:step]
            seg, disk = expand_ranges(np.zeros(len(rows), dtype=np.int64), np.full(len(rows), self.n))
            seg = rows[seg]
        return self._free_pairs(ok, seg, disk, ax, ay, bx, by, own_a, own_b)

    def _free_segments_rows(self, ok, rows, ax, ay, bx, by, own_a, own_b) -> None:
        """:meth:`_free_pairs` of the segments ``rows`` against every disk (in place on ok)."""
        seg, disk = expand_ranges(np.zeros(len(rows), dtype=np.int64), np.full(len(rows), self.n))
        self._free_pairs(ok, rows[seg], disk, ax, ay, bx, by, own_a, own_b)

    def _free_pairs(self, ok, seg, disk, ax, ay, bx, by, own_a, own_b) -> np.ndarray:
        """The float test of the pairs (segment, disk) with the slack, tiny disks exactly,
        then the junction tests (in place on ok, which is returned)."""
        sg = self.sigma
        mine = (disk != own_a[seg]) & (disk != own_b[seg])
        seg, disk = seg[mine], disk[mine]
        dx, dy = bx - ax, by - ay
        hit = np.empty(len(seg), dtype=bool)
        near = np.empty(len(seg), dtype=bool)
        # in chunks: temporaries past a few hundred kB cost page faults (fresh allocations)
        for c in range(0, len(seg), PAIR_CHUNK):
            cs, cd = seg[c:c + PAIR_CHUNK], disk[c:c + PAIR_CHUNK]
            D = segment_offset_distance_sq(ax[cs] - self.cx[cd], ay[cs] - self.cy[cd], dx[cs], dy[cs])
            h = D <= self._hit_sq[cd]
            hit[c:c + PAIR_CHUNK] = h
            near[c:c + PAIR_CHUNK] = ~h & (D <= self._near_sq[cd])
        if near.any():
            tiny = near & self._tiny[disk]
            for e in np.flatnonzero(tiny).tolist():
                s, k = int(seg[e]), int(disk[e])
                src = self.disks["source"][k]
                o = self.world.obstacles[src]
                if not exact_segment_clear(float(ax[s]), float(ay[s]), float(bx[s]), float(by[s]), float(o[0]), float(o[1]), float(o[2]), self.r):
                    hit[e] = True
            near &= ~hit
        ok[seg[hit]] = False
        junction_filter(ok, seg, disk, near, ax, ay, bx, by, own_a, own_b, self.junctions, sg)
        return ok

    def _off_contact(self, circles: np.ndarray, xs: np.ndarray, ys: np.ndarray, angles: np.ndarray) -> np.ndarray:
        """(K,) bool: False where a tangent point (x, y) on its circle lies exactly on a
        contact point of that circle (decided by :meth:`junctions.Junctions.snapped_angles`)."""
        ok = np.ones(len(circles), dtype=bool)
        pinched = self.junctions.pinched
        if not pinched:
            return ok
        for k in np.flatnonzero(np.isin(circles, pinched)).tolist():
            _, keep = self.junctions.snapped_angles(int(circles[k]), [float(angles[k])], [float(xs[k])], [float(ys[k])])
            ok[k] = keep[0]
        return ok

    def _test_and_add_point_segments(self, qx, qy, tx, ty, j, ang) -> None:
        """Segments start -> (tx, ty) on circles j (-1: the goal), tested, added when free."""
        if len(tx) == 0:
            return
        m = len(tx)
        ok = self._free_segments(np.full(m, qx), np.full(m, qy), tx, ty, np.full(m, -1), j)
        ok &= self._off_contact(j, tx, ty, ang)
        for k in np.flatnonzero(ok).tolist():
            jk = int(j[k])
            if jk < 0:
                v = self.GOAL
            else:
                v = self._add_nodes([float(tx[k])], [float(ty[k])], [jk], [float(ang[k])])
                self.circle_nodes.setdefault(jk, []).append(v)
            length = math.hypot(float(tx[k]) - qx, float(ty[k]) - qy)
            self.adjacency[self.START].append((v, length, None))
            self.segments.append((self.START, v))

    def _open_circle(self, i: int) -> None:
        """Tangents of circle i to the unopened circles and the goal, then its arcs."""
        self._open_circles([i])

    def _make_arcs(self, i: int, own_lo: np.ndarray, own_hi: np.ndarray) -> None:
        """Arcs between angularly consecutive nodes of circle i that meet no blocked interval."""
        nodes = self.circle_nodes.get(i, [])
        if len(nodes) < 2:
            return
        Ri = float(self.R[i])
        ang = np.mod(np.array([self.angle[u] for u in nodes]), TWO_PI)
        order = np.argsort(ang, kind="stable")
        ang = ang[order]
        start = ang
        end = np.append(ang[1:], ang[0] + TWO_PI)
        test, span = start, end - start
        if self.junctions.contacts(i):
            # nodes next to a contact point: on their exact side of it, for the arc tests
            ids = [nodes[k] for k in order.tolist()]
            snapped, _ = self.junctions.snapped_angles(i, start.tolist(), [self.x[u] for u in ids], [self.y[u] for u in ids])
            shift = (np.array(snapped) - start + math.pi) % TWO_PI - math.pi
            test, span = start + shift, span + np.append(shift[1:], shift[:1]) - shift
        if own_lo.size:
            width = own_hi - own_lo
            lo = mod2pi(own_lo)
            # An arc (s, e) meets [lo, hi] iff s lies in it or it starts inside (s, e] (mod 2 pi).
            s_in = mod2pi(test[:, None] - lo[None, :]) <= width[None, :]
            starts_inside = mod2pi(lo[None, :] - test[:, None]) <= span[:, None]
            free = ~(s_in | starts_inside).any(axis=1)
        else:
            free = np.ones(len(start), dtype=bool)
        ids = [nodes[k] for k in order.tolist()]
        for k in np.flatnonzero(free).tolist():
            u, v = ids[k], ids[(k + 1) % len(ids)]
            sweep = float(end[k] - start[k])
            self.adjacency[u].append((v, Ri * sweep, sweep))
            self.adjacency[v].append((u, Ri * sweep, -sweep))
            self.arcs.append((i, float(start[k]), sweep))

    # ------------------------------------------------------- small worlds
    def _build_small_world(self) -> None:
        """Worlds of at most SMALL_WORLD disks: every free segment and arc in one vectorised
        pass (:func:`small_world_tangents.small_world_tables`); tangent points become nodes
        2, 3, ... in order of (circle, angle), and opening a circle then only writes its
        nodes' adjacency lists from the tables."""
        tables = small_world_tables(self, (self.x[0], self.y[0]), self.goal)
        self.segment_tests += tables.segment_tests
        # in place: the search holds these lists
        self.x.extend(tables.x)
        self.y.extend(tables.y)
        self.circle.extend(tables.circle)
        self.angle.extend(tables.angle)
        self.h.extend(tables.h)
        self.adjacency.extend([None] * len(tables.x))
        self.adjacency[self.START] = [(v, w, None) for v, w in zip(tables.start_targets, tables.start_lengths)]
        self.segments.extend((self.START, v) for v in tables.start_targets)
        self._t_first = tables.first
        self._t_other = tables.other
        self._t_length = tables.length
        self._t_sweep = tables.sweep
        self._t_arc_free = tables.arc_free
        self._t_next = tables.next

    def _open_small(self, i: int) -> None:
        """Circle i of a small world: its nodes' segment edges and its arcs, from the tables."""
        self._open_flags[i] = True
        self.opened[i] = True
        self.circles_opened += 1
        lo, hi = self._t_first[i], self._t_first[i + 1]
        adj, other, length, circle, opened = self.adjacency, self._t_other, self._t_length, self.circle, self._open_flags
        segments = self.segments
        for k in range(lo, hi):
            v = other[k]
            if v < 0:
                adj[k + 2] = []
                continue
            adj[k + 2] = [(v, length[k], None)]
            if v == self.GOAL or not opened[circle[v]]:
                segments.append((k + 2, v))
        Ri = self._R_list[i]
        free, sweep, nxt, angle = self._t_arc_free, self._t_sweep, self._t_next, self.angle
        for k in range(lo, hi):
            if free[k]:
                sw = sweep[k]
                u, v = k + 2, nxt[k]
                adj[u].append((v, Ri * sw, sw))
                adj[v].append((u, Ri * sw, -sw))
                self.arcs.append((i, angle[u], sw))

    # ---------------------------------------------------------------- drawing
    def draw(self, ax: Any, color: str = "0.6", linewidth: float = 0.5, alpha: float = 1.0, zorder: float = 1.0, label: str | None = None, edge_color: str | None = None, **_: Any) -> None:
        """Draw the segments (one LineCollection), the arcs (another, dotted) and the nodes.

        Takes :meth:`graph.Graph.draw`'s keywords too (``edge_color`` for ``color``,
        ``label`` on the segments); others are ignored."""
        from matplotlib.collections import LineCollection

        color = edge_color or color
        if self.segments:
            seg = [((self.x[u], self.y[u]), (self.x[v], self.y[v])) for u, v in self.segments]
            ax.add_collection(LineCollection(seg, colors=color, linewidths=linewidth, alpha=alpha, zorder=zorder, label=label))
        if self.arcs:
            lines = []
            for i, a0, sweep in self.arcs:
                t = a0 + np.linspace(0.0, sweep, max(2, int(abs(sweep) * 16) + 2))
                lines.append(np.stack((self.cx[i] + self.R[i] * np.cos(t), self.cy[i] + self.R[i] * np.sin(t)), 1))
            ax.add_collection(LineCollection(lines, colors=color, linewidths=linewidth, alpha=alpha, zorder=zorder, linestyles="dotted"))
        ax.scatter(self.x, self.y, s=3, c=color, alpha=alpha, zorder=zorder, linewidths=0)
        ax.autoscale_view()
