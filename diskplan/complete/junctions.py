"""Where the C-space obstacles meet: the exact tests that keep the tangent graph honest at contacts.

The tangent graph tests its segments in floats with a small *permissive* slack (a segment may
graze a disk by a rounding error: grazing is a limit of free paths, so the infimum does not
change). That slack must never open a passage that does not exist. A passage can only close
where two obstacles meet: two C-space disks D_k, D_m with |c_k - c_m| <= R_k + R_m (they touch
or overlap), or a disk and a wall it reaches. There the closed *junction segment* lies in the
obstacles - the centre segment [c_k, c_m] in D_k u D_m, the *spoke* [c_k, P] (P the point of
the wall line nearest c_k, clamped to the box) in D_k - so a path segment that meets it is not
free, and one that passes within the slack of both obstacles without meeting it can be pushed
off them. :class:`Junctions` decides "meets" exactly (orientations of float points, a float
filter first and ``Fraction`` arithmetic at near-ties).

It also holds what the arcs need at contacts: the directions in which a circle touches
another disk or a wall exactly (a blocked "interval" of one point, :data:`PINCH_HALF` wide,
with the side of a nearby node decided exactly by :meth:`Junctions.side_of_contact`), and
accurate half-widths of the blocked intervals of nearly tangent pairs (the law of cosines
loses half the digits there; the overlap is computed from an exact numerator instead).
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any

import numpy as np

__all__ = ["PINCH_HALF", "SNAP_WINDOW", "orientation", "on_closed_segment", "segments_meet", "exact_reach_excess", "Junctions", "junction_filter"]


#: half-width (radians) of the blocked "interval" at a point where a circle touches a disk or a wall
PINCH_HALF = 1e-13
#: nodes within this angle (radians) of such a contact get their side from an exact test
SNAP_WINDOW = 1e-11
#: relative error bound of the float orientation (a 2 x 2 determinant of differences): ~4.5 eps
_ORIENT_FILTER = 1e-15
#: pairs whose blocked half-width is below this (radians) get the accurate formula
_SMALL_HALF = 1e-3


def orientation(ax: float, ay: float, bx: float, by: float, cx: float, cy: float) -> int:
    """Sign of (b - a) x (c - a) for float points, exactly: +1 when c lies left of a -> b."""
    ux, uy, vx, vy = bx - ax, by - ay, cx - ax, cy - ay
    left, right = ux * vy, uy * vx
    det = left - right
    if abs(det) > _ORIENT_FILTER * (abs(left) + abs(right)) + 1e-300 and math.isfinite(det):
        return 1 if det > 0.0 else -1
    fa, fb = Fraction(ax), Fraction(ay)
    exact = (Fraction(bx) - fa) * (Fraction(cy) - fb) - (Fraction(by) - fb) * (Fraction(cx) - fa)
    return (exact > 0) - (exact < 0)


def on_closed_segment(ax: float, ay: float, bx: float, by: float, px: float, py: float) -> bool:
    """For p collinear with a, b (exactly): whether p lies on the closed segment a-b."""
    return min(ax, bx) <= px <= max(ax, bx) and min(ay, by) <= py <= max(ay, by)


def segments_meet(a: tuple[float, float], b: tuple[float, float], p: tuple[float, float], q: tuple[float, float]) -> bool:
    """Whether the closed segments a-b and p-q share a point, exactly (float end points)."""
    o1 = orientation(a[0], a[1], b[0], b[1], p[0], p[1])
    o2 = orientation(a[0], a[1], b[0], b[1], q[0], q[1])
    if o1 * o2 > 0:
        return False
    o3 = orientation(p[0], p[1], q[0], q[1], a[0], a[1])
    o4 = orientation(p[0], p[1], q[0], q[1], b[0], b[1])
    if o3 * o4 > 0:
        return False
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return bool(
        (o1 == 0 and on_closed_segment(a[0], a[1], b[0], b[1], p[0], p[1]))
        or (o2 == 0 and on_closed_segment(a[0], a[1], b[0], b[1], q[0], q[1]))
        or (o3 == 0 and on_closed_segment(p[0], p[1], q[0], q[1], a[0], a[1]))
        or (o4 == 0 and on_closed_segment(p[0], p[1], q[0], q[1], b[0], b[1]))
    )


def exact_reach_excess(px: float, py: float, qx: float, qy: float, terms: tuple[float, ...]) -> Fraction:
    """(sum of terms)^2 - |p - q|^2 in exact arithmetic (positive: q within the reach of p)."""
    reach = sum(map(Fraction, terms), Fraction(0))
    dx, dy = Fraction(px) - Fraction(qx), Fraction(py) - Fraction(qy)
    return reach * reach - dx * dx - dy * dy


def _accurate_half(Ri: float, Rk: float, d: float, excess: float) -> float:
    """Half-width of the arc of circle i (radius Ri) inside disk k at distance d, from the
    overlap numerator ``excess`` = (R_i + R_k)^2 - d^2 (exact, rounded once):
    sin^2(h / 2) = (R_i + R_k - d)(R_k + d - R_i) / (4 R_i d)."""
    overlap = excess / (Ri + Rk + d)
    s2 = overlap * (Rk + d - Ri) / (4.0 * Ri * d)
    return 2.0 * math.asin(math.sqrt(min(1.0, max(0.0, s2))))


class _Partners:
    """partners[k]: the set of disks that touch or overlap disk k (from the CSR overlap
    lists, made on first use)."""

    __slots__ = ("starts", "items", "cache")

    def __init__(self, starts: np.ndarray, items: np.ndarray):
        self.starts, self.items, self.cache = starts, items, {}

    def __getitem__(self, k: int) -> frozenset:
        found = self.cache.get(k)
        if found is None:
            found = self.cache[k] = frozenset(self.items[self.starts[k]:self.starts[k + 1]].tolist())
        return found


class Junctions:
    """Junction segments and contact points of the prepared disks of one tangent graph.

    Args:
        disks: :func:`prepared_disks.prepare_disks`' dict (``cx, cy, R, ro``, the CSR overlap
            lists ``nb_start, nb_item``, ``walls``).
        r: the planning radius; bounds: (xmin, xmax, ymin, ymax) of the float box of centres;
        X, Y: the workspace's size (the box of centres is [r, X - r] x [r, Y - r] exactly).

    Attributes (sparse: only disks that have them are keys):
        partners: partners[k] is the set of disks k touches or overlaps (exact).
        touching: {disk: {other disk: direction}} for exact tangency (a single contact point).
        wall_touch: {disk: {wall: direction}} where it touches a wall line exactly from inside.
        spokes: {disk: [(wall, (px, py))]}: the junction point on each wall it reaches (the
            foot of c_k on the wall line, clamped to the box, in D_k exactly).
        half_fix: {row e of the overlap lists (owner i, item k): accurate half-width of the
            arc of circle i inside disk k} for nearly tangent pairs (0 where they touch).
        wall_half: {(i, wall): half-width of the arc of circle i beyond that wall line} (exact
            excess, one rounding; 2 pi: the circle lies wholly beyond it).
    """

    def __init__(self, disks: dict[str, Any], r: float, bounds: tuple[float, float, float, float], X: float, Y: float):
        cx, cy, R, ro = disks["cx"], disks["cy"], disks["R"], disks["ro"]
        n = len(R)
        self.cx, self.cy, self.R = cx, cy, R
        self.bounds = bounds
        starts, items = disks["nb_start"], disks["nb_item"]
        #: the overlap lists again (CSR): the partners of disk i are partner_item[partner_start[i]:partner_start[i + 1]]
        self.partner_start, self.partner_item = starts, items
        self.partners = _Partners(starts, items)
        self.touching: dict[int, dict[int, float]] = {}
        self.wall_touch: dict[int, dict[int, float]] = {}
        self.spokes: dict[int, list[tuple[int, tuple[float, float]]]] = {}
        self.half_fix: dict[int, float] = {}
        self.wall_half: dict[tuple[int, int], float] = {}
        self.forced_near: dict[int, float] = {}
        self.wall_slack = 0.0
        eps = _ORIENT_FILTER * 10.0  # relative bound of the float excesses below (~45 eps)
        if len(items):
            owner = np.repeat(np.arange(n), np.diff(starts))
            dx, dy = cx[items] - cx[owner], cy[items] - cy[owner]
            d2 = dx * dx + dy * dy
            S = ro[owner] + ro[items] + 2.0 * r
            # nearly tangent (from outside): the float law of cosines is unreliable there
            near = np.flatnonzero(d2 >= (S * (1.0 - 1e-6)) ** 2)
            if near.size:
                excess = S[near] ** 2 - d2[near]
                unsure = np.abs(excess) <= eps * (S[near] ** 2 + d2[near]) + 1e-300
                d = np.sqrt(d2[near])
                Ro, Rk = R[owner[near]], R[items[near]]
                for q, e in enumerate(near.tolist()):
                    o, k = int(owner[e]), int(items[e])
                    value = float(excess[q])
                    if unsure[q]:
                        exact = exact_reach_excess(float(cx[o]), float(cy[o]), float(cx[k]), float(cy[k]), (float(ro[o]), float(ro[k]), r, r))
                        if exact == 0:
                            self.touching.setdefault(o, {})[k] = math.atan2(float(dy[e]), float(dx[e]))
                            self.half_fix[e] = 0.0
                            continue
                        value = float(exact)
                    self.half_fix[e] = _accurate_half(float(Ro[q]), float(Rk[q]), float(d[q]), value)
                    if value < 0.0:  # apart: a neck the caller closed
                        gap = -value / (float(S[e]) + float(d[q]))
                        self.forced_near[o] = max(self.forced_near.get(o, 0.0), 2.0 * gap)
        xmin, xmax, ymin, ymax = bounds
        walls = disks["walls"]
        for i in np.flatnonzero(walls.any(axis=1)).tolist():
            x, y, rr = float(cx[i]), float(cy[i]), float(ro[i])
            for w in np.flatnonzero(walls[i]).tolist():
                # how far the disk reaches past the wall line (0: tangent from inside)
                terms = ((rr, r, r, -x), (x, rr, r, r, -X), (rr, r, r, -y), (y, rr, r, r, -Y))[w]
                value = sum(terms)
                if abs(value) <= eps * sum(abs(t) for t in terms) + 1e-300:
                    value = sum(map(Fraction, terms), Fraction(0))
                    if value == 0:
                        self.wall_touch.setdefault(i, {})[w] = (math.pi, 0.0, -0.5 * math.pi, 0.5 * math.pi)[w]
                    value = float(value)
                # half-width of the arc beyond the wall: cos h = (R - excess) / R, accurately
                share = value / (2.0 * float(R[i]))
                self.wall_half[(i, w)] = 2.0 * math.pi if share >= 1.0 else 2.0 * math.asin(math.sqrt(max(share, 0.0)))
                foot = ((xmin, min(max(y, ymin), ymax)), (xmax, min(max(y, ymin), ymax)), (min(max(x, xmin), xmax), ymin), (min(max(x, xmin), xmax), ymax))[w]
                reach, dist2 = rr + r, (x - foot[0]) ** 2 + (y - foot[1]) ** 2
                inside = reach * reach - dist2
                if abs(inside) <= eps * (reach * reach + dist2) + 1e-300:
                    inside = exact_reach_excess(x, y, foot[0], foot[1], (rr, r))
                if inside >= 0:
                    self.spokes.setdefault(i, []).append((w, foot))
                elif (i, w) in disks.get("forced_walls", ()):
                    # a neck the caller closed: the spoke closes it
                    self.spokes.setdefault(i, []).append((w, foot))
                    gap = math.sqrt(dist2) - reach
                    self.forced_near[i] = max(self.forced_near.get(i, 0.0), 2.0 * max(gap, 0.0))
                    self.wall_slack = max(self.wall_slack, 2.0 * max(gap, 0.0))
        self.pinched = sorted(set(self.touching) | set(self.wall_touch))
        #: (n,) bool: the disk reaches a wall (has a spoke)
        self.has_spoke = np.zeros(n, dtype=bool)
        self.has_spoke[list(self.spokes)] = True

    def contacts(self, i: int) -> bool:
        """Whether circle i touches a disk or a wall exactly (a contact point)."""
        return i in self.touching or i in self.wall_touch

    # ------------------------------------------------------------------ segments
    def blocks(self, ax: float, ay: float, bx: float, by: float, near: list[int], sigma: float) -> bool:
        """Whether the closed segment a-b meets a junction segment of the disks ``near``
        (those the segment passes within the float slack of, its own circles included):
        the centre segment of a touching or overlapping pair of them, or the spoke of one of
        them on a wall the segment comes within ``sigma`` of. Exact.

        A junction segment whose two ends lie strictly on one side of the segment's line
        (a float side test with its rounding bound) cannot meet it: only pairs with ends on
        both sides, or too close to tell, are decided exactly. (A segment grazing a row of
        equal disks on one side is near all of them and meets none of their junctions.)
        """
        a, b = (ax, ay), (bx, by)
        cx, cy = self.cx, self.cy
        ux, uy = bx - ax, by - ay

        def side(px: float, py: float) -> int:
            left, right = ux * (py - ay), uy * (px - ax)
            det = left - right
            if abs(det) > _ORIENT_FILTER * (abs(left) + abs(right)) + 1e-300:
                return 1 if det > 0.0 else -1
            return 0

        sides = {k: side(float(cx[k]), float(cy[k])) for k in near}
        for pos, k in enumerate(near):
            pk = self.partners[k]
            sk = sides[k]
            if pk:
                for m in near[pos + 1:]:
                    if m in pk and sk * sides[m] <= 0 and segments_meet(a, b, (float(cx[k]), float(cy[k])), (float(cx[m]), float(cy[m]))):
                        return True
            if k in self.spokes:
                xmin, xmax, ymin, ymax = self.bounds
                for w, foot in self.spokes[k]:
                    close = (min(ax, bx) - xmin, xmax - max(ax, bx), min(ay, by) - ymin, ymax - max(ay, by))[w]
                    if close <= sigma + self.wall_slack and sk * side(foot[0], foot[1]) <= 0 and segments_meet(a, b, (float(cx[k]), float(cy[k])), foot):
                        return True
        return False

    # ------------------------------------------------------------------ contacts
    def contact_directions(self, i: int) -> list[tuple[float, tuple[float, float, float, float]]]:
        """(direction, line) of every exact contact point of circle i: the line (px, py, qx, qy)
        through c_i and the other centre (or along the wall's normal), for the side test."""
        out = []
        ci = (float(self.cx[i]), float(self.cy[i]))
        for k, direction in self.touching.get(i, {}).items():
            out.append((direction, (ci[0], ci[1], float(self.cx[k]), float(self.cy[k]))))
        for w, direction in self.wall_touch.get(i, {}).items():
            step = ((-1.0, 0.0), (1.0, 0.0), (0.0, -1.0), (0.0, 1.0))[w]
            out.append((direction, (ci[0], ci[1], ci[0] + step[0], ci[1] + step[1])))
        return out

    @staticmethod
    def side_of_contact(line: tuple[float, float, float, float], x: float, y: float) -> int:
        """+1 when the point (x, y) lies counter-clockwise of the contact direction (left of
        the line from the centre through the contact), -1 clockwise, 0 on it. Exact."""
        return orientation(line[0], line[1], line[2], line[3], x, y)

    def snapped_angles(self, i: int, angles: list[float], xs: list[float], ys: list[float]) -> tuple[list[float], list[bool]]:
        """The angles of nodes (x, y) of circle i for the arc tests: a node within
        :data:`SNAP_WINDOW` of a contact direction is moved just outside that contact's
        pinch interval on its exact side; a node exactly on a contact is flagged (False: no
        node). Returns (angles, keep)."""
        contacts = self.contact_directions(i)
        out, keep = list(angles), [True] * len(angles)
        if not contacts:
            return out, keep
        for k, a in enumerate(angles):
            for direction, line in contacts:
                off = (a - direction + math.pi) % (2.0 * math.pi) - math.pi
                if abs(off) <= SNAP_WINDOW:
                    side = self.side_of_contact(line, xs[k], ys[k])
                    if side == 0:
                        keep[k] = False
                    else:
                        out[k] = direction + side * 4.0 * PINCH_HALF
        return out, keep


def junction_filter(ok: np.ndarray, seg: np.ndarray, disk: np.ndarray, near: np.ndarray, ax: np.ndarray, ay: np.ndarray, bx: np.ndarray, by: np.ndarray,
                    own_a: np.ndarray, own_b: np.ndarray, junctions: Junctions, sigma: float) -> None:
    """Refuse (``ok[s] = False``, in place) the candidate segments s that meet a junction
    segment (:meth:`Junctions.blocks`).

    ``seg, disk, near``: the (segment, disk) pairs the float test looked at and whether the
    segment passed within the slack of that disk (not its own circles, not refused);
    ``ax .. by`` (K,) the segments, ``own_a, own_b`` (K,) their circles (-1: a point). Only
    segments with a near disk, or with an own circle that reaches a wall they come within
    ``sigma`` of, can meet a junction unnoticed; of those, only the ones where a touching or
    overlapping pair of their near disks (own circles included) has centres on both sides of
    the segment's line, or too close to it to tell (a float side test with its rounding
    bound, in one vectorised pass), or a spoke on a wall nearby, are decided exactly.
    """
    xmin, xmax, ymin, ymax = junctions.bounds
    sigma = sigma + junctions.wall_slack
    spoked = junctions.has_spoke
    ns, nd = seg[near], disk[near]
    spoke_segs = np.empty(0, dtype=np.int64)
    if spoked.any():
        near_wall = (np.minimum(ax, bx) - xmin <= sigma) | (xmax - np.maximum(ax, bx) <= sigma) | (np.minimum(ay, by) - ymin <= sigma) | (ymax - np.maximum(ay, by) <= sigma)
        if near_wall.any():
            own_spoke = ((own_a >= 0) & spoked[np.maximum(own_a, 0)]) | ((own_b >= 0) & spoked[np.maximum(own_b, 0)])
            mark = near_wall & own_spoke & ok
            if len(nd):
                mark[ns[spoked[nd] & near_wall[ns]]] = True
            spoke_segs = np.flatnonzero(mark)
    if len(ns) == 0 and len(spoke_segs) == 0:
        return
    n = len(spoked)
    # members of every segment with a near disk: its near disks and its own circles
    mark = np.zeros(len(ok), dtype=bool)
    mark[ns] = True
    segs = np.flatnonzero(mark & ok)
    exact: set[int] = set(spoke_segs.tolist())
    if len(segs):
        oa, ob = own_a[segs], own_b[segs]
        ms = np.concatenate((ns, segs[oa >= 0], segs[(ob >= 0) & (ob != oa)]))
        md = np.concatenate((nd, oa[oa >= 0], ob[(ob >= 0) & (ob != oa)]))
        keep = ok[ms]
        ms, md = ms[keep], md[keep]
        ux, uy = bx[ms] - ax[ms], by[ms] - ay[ms]
        left, right = ux * (junctions.cy[md] - ay[ms]), uy * (junctions.cx[md] - ax[ms])
        det = left - right
        side = np.where(np.abs(det) > _ORIENT_FILTER * (np.abs(left) + np.abs(right)) + 1e-300, np.sign(det), 0.0)
        # only segments with members on both sides of their line (or on it) can meet a junction
        order = np.argsort(ms, kind="stable")
        ms, md, side = ms[order], md[order], side[order]
        first = np.flatnonzero(np.concatenate(([True], ms[1:] != ms[:-1])))
        mixed = np.minimum.reduceat(side, first) * np.maximum.reduceat(side, first) <= 0.0
        if not mixed.all():
            take = np.repeat(mixed, np.diff(np.append(first, len(ms))))
            ms, md, side = ms[take], md[take], side[take]
        # partner pairs (k, m) of one segment with side(k) * side(m) <= 0
        starts = junctions.partner_start
        counts = starts[md + 1] - starts[md]
        if len(ms) and counts.any():
            owner = np.repeat(np.arange(len(ms)), counts)
            offsets = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
            other = junctions.partner_item[starts[md][owner] + offsets]
            key = ms * n + md
            order = np.argsort(key, kind="stable")
            sorted_key = key[order]
            want = ms[owner] * n + other
            pos = np.searchsorted(sorted_key, want)
            pos = np.minimum(pos, len(sorted_key) - 1)
            found = sorted_key[pos] == want
            both = found & (side[owner] * side[order[pos]] <= 0.0)
            exact.update(ms[owner[both]].tolist())
    for s in sorted(exact):
        if not ok[s]:
            continue
        members = [int(v) for v in (own_a[s], own_b[s]) if v >= 0]
        members.extend(int(k) for k in nd[ns == s] if k not in members)
        if junctions.blocks(float(ax[s]), float(ay[s]), float(bx[s]), float(by[s]), members, sigma - junctions.wall_slack):
            ok[s] = False


def blocked_table(disks: dict[str, Any], junctions: Junctions) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Every circle's blocked intervals: (lo, hi, circle, start) with the intervals of circle
    i at rows start[i] .. start[i + 1] (closed, radians, hi - lo >= 2 pi: all of it).

    Another disk blocks the directions where it covers the circle (law of cosines; the
    accurate half-width of :class:`Junctions` for nearly tangent pairs), a wall the
    directions beyond its line; where a circle touches a disk or a wall exactly, the blocked
    set is the contact point, widened to :data:`PINCH_HALF`.
    """
    cx, cy, R = disks["cx"], disks["cy"], disks["R"]
    n = len(R)
    starts, items = disks["nb_start"], disks["nb_item"]
    owner = np.repeat(np.arange(n), np.diff(starts))
    Ro, Rk = R[owner], R[items]
    dx, dy = cx[items] - cx[owner], cy[items] - cy[owner]
    d = np.hypot(dx, dy)
    cos_h = (Ro * Ro + d * d - Rk * Rk) / (2.0 * Ro * np.maximum(d, 1e-300))
    centre = [np.arctan2(dy, dx)]
    half = np.arccos(np.clip(cos_h, -1.0, 1.0)) + np.where(cos_h <= -1.0, math.pi, 0.0)
    if junctions.half_fix:
        rows = np.fromiter(junctions.half_fix.keys(), dtype=np.int64, count=len(junctions.half_fix))
        half[rows] = np.fromiter(junctions.half_fix.values(), dtype=float, count=len(rows))
    halves = [half]
    fam = [owner]
    if junctions.wall_half:
        keys = sorted(junctions.wall_half)
        centre.append(np.array([(math.pi, 0.0, -0.5 * math.pi, 0.5 * math.pi)[w] for _, w in keys]))
        halves.append(np.array([junctions.wall_half[key] for key in keys]))
        fam.append(np.array([i for i, _ in keys], dtype=np.int64))
    centre_a, half_a = np.concatenate(centre), np.maximum(np.concatenate(halves), PINCH_HALF)
    circle = np.concatenate(fam)
    order = np.argsort(circle, kind="stable")
    lo, hi, circle = (centre_a - half_a)[order], (centre_a + half_a)[order], circle[order]
    return lo, hi, circle, np.searchsorted(circle, np.arange(n + 1))
