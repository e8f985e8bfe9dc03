"""Pieces of the polyline that realises an optimum: elements, tangents, necks, gates, escapes.

The optimum (a taut string of tangent segments and arcs) is realised as a polyline through a
sequence of *elements* (:mod:`polyline` builds and checks it):

- :class:`Fixed`: a float point the polyline passes (the start, the goal, the two points of a
  gate, the end of an escape);
- :class:`Visit`: a turn about circle i on one side (counter-clockwise +1 or clockwise -1):
  the polygon circumscribed about the circle grown by an offset ``delta``.

Consecutive elements are joined by their common tangent (:func:`common_tangent`): unique for
given sides. A fixed point inside a visit's grown circle joins it at its own angle instead:
the first chord then heads away from the centre (its nearest point to the centre is the fixed
point, which is free), whatever the offset.

Where the regular construction cannot keep float-resolvable room, three special pieces:

- a *neck* (:func:`find_necks`): the optimum passes between two disks, or a disk and a wall,
  whose gap is below :data:`NECK_ULPS` ulps. It is crossed by a *gate* (:func:`disk_gate`,
  :func:`wall_gate`): one straight segment through the gap, nearly along the neck's axis, from
  a point close to the gap to a point far from it (the far point is placed on the line from
  the rounded near point through an interior point of the gap, computed in rationals: the
  ratio of the distances shrinks the far point's rounding below the gap);
- a *grazed* disk (:func:`grazed_disks`): a disk the optimum's segment touches or passes within
  the offsets (a triple tangency): it becomes a visit of its own, with no sweep;
- an *escape* (:func:`escape_point`): from a start or goal in a cusp (close to two disks, or a
  disk and a wall) the polyline first leaves along the cusp's axis, where every direction
  moves away from both.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from diskplan.complete.junctions import orientation
from diskplan.complete.polyline_check import exact_segment_clear
from diskplan.geometry.index_arrays import expand_ranges

__all__ = ["NECK_ULPS", "Fixed", "Visit", "common_tangent", "neighbours", "neighbours_many", "piece_distances", "arc_angle", "arc_distance", "window", "clearance_to", "tangent_angles", "find_necks", "disk_gate", "wall_gate", "grazed_disks", "escape_point", "ulp_of"]


#: gaps narrower than this many ulps of the coordinates are necks (crossed by a gate)
NECK_ULPS = 1024.0
#: a chord narrower than this (radians) is not halved further near a neighbour
MIN_CHORD_ANGLE = 1e-10
#: up to this many (piece or circle, disk) pairs the distances are plain floats
SCALAR_PIECES = 48
#: beyond this many disks, only those near the optimum's pieces are measured
DENSE_PIECES = 2000
_EPS = float(np.finfo(float).eps)
_WALL_DIRECTIONS = (math.pi, 0.0, -0.5 * math.pi, 0.5 * math.pi)


def ulp_of(*values: float) -> float:
    """The spacing of floats at the largest magnitude among ``values``."""
    return math.ulp(max(abs(v) for v in values))


class Fixed:
    """A float point of the polyline. ``kind``: "start", "goal", "gate", "escape"."""

    __slots__ = ("x", "y", "kind", "origin")

    def __init__(self, x: float, y: float, kind: str, origin: int):
        self.x, self.y, self.kind, self.origin = float(x), float(y), kind, origin

    def __repr__(self) -> str:
        return f"Fixed({self.x!r}, {self.y!r}, {self.kind!r})"


class Visit:
    """A turn about circle ``i`` (prepared disk) on ``side`` (+1 ccw, -1 cw).

    ``sweep``: the optimum's turning angle there (>= 0, radians; 0 for an inserted visit),
    ``a_in``: the optimum's entry angle (its exit is a_in + side * sweep); ``delta`` the
    offset and ``theta`` the largest chord angle (set by :mod:`polyline`), ``halve``: arc
    parameters where the polygon must be finer (from failed checks), ``shrink`` / ``grow``:
    how often its offset was to be quartered / its floor doubled after failed checks,
    ``near``: its neighbours (:func:`neighbours`, within ``reach``), ``origin``: the element of
    the optimum it came from (for banning graph edges), ``ignore``: the other sides of necks
    that gates next to it cross (they do not limit its offset). ``a_in`` is nan for an
    inserted visit."""

    __slots__ = ("i", "side", "sweep", "a_in", "delta", "theta", "halve", "shrink", "grow", "origin", "near", "reach", "ignore")

    def __init__(self, i: int, side: int, sweep: float, a_in: float, origin: int):
        self.i, self.side, self.sweep, self.a_in, self.origin = int(i), 1 if side >= 0 else -1, float(sweep), float(a_in), origin
        self.delta = 0.0
        self.theta = 1.0
        self.halve: list[float] = []
        self.shrink = 0
        self.grow = 0
        self.near: list[tuple] = []
        self.reach = -1.0
        self.ignore: set[int] = set()  # neighbours of a neck a gate crosses (disk k, or -1 - wall)

    def __repr__(self) -> str:
        return f"Visit({self.i}, side={self.side}, sweep={self.sweep:.3g}, delta={self.delta:.3g})"


# --------------------------------------------------------------------------- tangents
def common_tangent(ca: tuple[float, float, float, int], cb: tuple[float, float, float, int]) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """The line leaving element a and reaching element b, each (x, y, rho, side) with rho the
    grown radius (0 for a point) and side +1 when the circle lies left of the travel
    direction: its tangent points (on a, on b), or None when there is none.

    The left normal nu of the direction satisfies (c_b - c_a) . nu = s_b rho_b - s_a rho_a,
    nu = u(beta + acos(k / d)) (the + root makes the direction point from a to b); the
    tangent points are c - s rho nu.
    """
    ax, ay, ra, sa = ca
    bx, by, rb, sb = cb
    wx, wy = bx - ax, by - ay
    d = math.hypot(wx, wy)
    k = sb * rb - sa * ra
    if d == 0.0 or abs(k) >= d:
        return None
    angle = math.atan2(wy, wx) + math.acos(k / d)
    nx, ny = math.cos(angle), math.sin(angle)
    return (ax - sa * ra * nx, ay - sa * ra * ny), (bx - sb * rb * nx, by - sb * rb * ny)


# -------------------------------------------------------------- neighbours of an arc
def neighbours(graph, i: int, reach: float) -> list[tuple]:
    """What circle i's grown polygon could meet: ("disk", direction, distance d, R_k, k) for
    the other disks with d - R_k - R_i < reach (overlapping ones too), ("wall", outward
    normal direction, distance from c_i to the wall line, w) for walls closer than R_i + reach."""
    if graph.n <= SCALAR_PIECES:
        return neighbours_scalar(graph, i, reach)
    cx, cy, R = float(graph.cx[i]), float(graph.cy[i]), float(graph.R[i])
    found = []
    if graph.n > 1:
        dx, dy = graph.cx - cx, graph.cy - cy
        d = np.hypot(dx, dy)
        for k in np.flatnonzero(d - graph.R - R < reach).tolist():
            if k != i and d[k] > 0.0:
                found.append(("disk", math.atan2(float(dy[k]), float(dx[k])), float(d[k]), float(graph.R[k]), k))
    xmin, xmax, ymin, ymax = graph.bounds
    for w, dist in enumerate((cx - xmin, xmax - cx, cy - ymin, ymax - cy)):
        if dist - R < reach:
            found.append(("wall", _WALL_DIRECTIONS[w], dist, w))
    return found


def neighbours_many(graph, circles: list[int], reach: float) -> list[list[tuple]]:
    """:func:`neighbours` of several circles at once (one reach for all, an upper bound)."""
    if not circles:
        return []
    if len(circles) * graph.n <= SCALAR_PIECES:
        return [neighbours_scalar(graph, i, reach) for i in circles]
    idx = np.array(circles)
    cols = _disks_near_pieces(graph, [("arc", i, 0.0, 0.0) for i in circles], graph.Rmax + reach) if graph.n > DENSE_PIECES else np.arange(graph.n)
    cx, cy, R = graph.cx, graph.cy, graph.R
    dx, dy = cx[cols][None, :] - cx[idx, None], cy[cols][None, :] - cy[idx, None]
    d = np.hypot(dx, dy)
    close = (d - R[cols][None, :] - R[idx, None] < reach) & (cols[None, :] != idx[:, None]) & (d > 0.0)
    xmin, xmax, ymin, ymax = graph.bounds
    out = []
    for row, i in enumerate(circles):
        found = []
        for c in np.flatnonzero(close[row]).tolist():
            k = int(cols[c])
            found.append(("disk", math.atan2(float(dy[row, c]), float(dx[row, c])), float(d[row, c]), float(R[k]), k))
        ci_x, ci_y, Ri = float(cx[i]), float(cy[i]), float(R[i])
        for w, dist in enumerate((ci_x - xmin, xmax - ci_x, ci_y - ymin, ymax - ci_y)):
            if dist - Ri < reach:
                found.append(("wall", _WALL_DIRECTIONS[w], dist, w))
        out.append(found)
    return out


def neighbours_scalar(graph, i: int, reach: float) -> list[tuple]:
    """:func:`neighbours` in plain floats (a few disks)."""
    cx, cy, R = graph.cx, graph.cy, graph.R
    ci_x, ci_y, Ri = float(cx[i]), float(cy[i]), float(R[i])
    found = []
    for k in range(graph.n):
        dx, dy = float(cx[k]) - ci_x, float(cy[k]) - ci_y
        d = math.hypot(dx, dy)
        if k != i and d > 0.0 and d - float(R[k]) - Ri < reach:
            found.append(("disk", math.atan2(dy, dx), d, float(R[k]), k))
    xmin, xmax, ymin, ymax = graph.bounds
    for w, dist in enumerate((ci_x - xmin, xmax - ci_x, ci_y - ymin, ymax - ci_y)):
        if dist - Ri < reach:
            found.append(("wall", _WALL_DIRECTIONS[w], dist, w))
    return found


def arc_angle(direction: float, a_in: float, side: int) -> float:
    """``direction`` as an arc parameter: the angle from a_in in the sense of side, in [0, 2 pi)."""
    u = (direction - a_in) if side >= 0 else (a_in - direction)
    return u % (2.0 * math.pi)


def arc_distance(u: float, lo: float, hi: float | None = None) -> float:
    """Angular distance (radians, at most pi) from the arc parameter u to [lo, hi]; with one
    bound given, to [0, lo]."""
    if hi is None:
        lo, hi = 0.0, lo
    two_pi = 2.0 * math.pi
    a = (u - lo) % two_pi
    if a <= hi - lo:
        return 0.0
    return min(a - (hi - lo), (lo - u) % two_pi)


def window(nb: tuple, reach: float, grow: float = 0.0) -> float:
    """Half-width (radians) of the directions from c_i in which the circle of radius ``reach``
    about c_i comes within ``grow`` of neighbour ``nb`` (pi: all of them; -1: none)."""
    if nb[0] == "wall":
        c = (nb[2] - grow) / reach
        return -1.0 if c > 1.0 and grow > 0.0 else math.acos(max(-1.0, min(1.0, c)))
    d, Rk = nb[2], nb[3]
    if grow > 0.0:
        c = (reach * reach + d * d - (Rk + grow) ** 2) / (2.0 * reach * d)
        return -1.0 if c > 1.0 else math.acos(max(-1.0, c))
    if Rk >= d:
        return math.pi
    if d * d - Rk * Rk <= reach * reach:
        return math.asin(Rk / d)
    return math.acos(max(-1.0, min(1.0, (reach * reach + d * d - Rk * Rk) / (2.0 * reach * d))))


def clearance_to(nb: tuple, off: float, rho: float, rho_out: float) -> float:
    """Least distance from neighbour nb to the annular sector of radii [rho, rho_out] about c_i
    whose directions lie within ``off`` radians of nb's direction (negative: they meet)."""
    if nb[0] == "wall":
        return nb[2] - rho_out * math.cos(off) if off < 0.5 * math.pi else nb[2]
    d, Rk = nb[2], nb[3]
    p = d * math.cos(off) if off > 0.0 else d
    q = min(max(p, rho), rho_out)
    s = math.sin(0.5 * off)
    # |c_k - q u|^2 = (d - q)^2 + 4 d q sin^2(off / 2), without cancellation
    return math.sqrt((d - q) ** 2 + 4.0 * d * q * s * s) - Rk


def tangent_angles(sweep: float, step_cap: float, rho: float, nbs: list, u_of: list, limit: int, halve: list[float]) -> list[float]:
    """Tangent-point parameters 0 = t_0 < ... < t_m = sweep (> 0) of the circumscribed polygon.

    Uniform chords of at most ``step_cap`` radians, split at the direction of every neighbour
    inside the arc (there a chord, not a vertex, faces the neighbour), then each chord halved
    while its tent (the annular sector [t_j, t_j+1] x [rho, rho / cos(half)]) comes closer to
    a neighbour than half the room the grown circle has there, or contains a parameter of
    ``halve`` (where a check failed) and is wider than the chords beside it need. The halving
    stops at :data:`MIN_CHORD_ANGLE` or ``limit`` chords in all.
    """
    cuts = sorted({u for u in u_of if 0.0 < u < sweep})
    bounds = [0.0] + cuts + [sweep]
    ts = [0.0]
    for lo, hi in zip(bounds, bounds[1:]):
        count = max(1, math.ceil((hi - lo) / step_cap))
        step = (hi - lo) / count
        ts.extend(lo + m * step for m in range(1, count))
        ts.append(hi)
    if not nbs and not halve:
        return ts
    out = [0.0]
    stack = [(b, a, 0) for a, b in zip(ts, ts[1:])][::-1]  # (hi, lo, depth), next interval on top
    chords = len(ts) - 1
    while stack:
        hi, lo, depth = stack.pop()
        if chords < limit and hi - lo > MIN_CHORD_ANGLE:
            tight = any(lo <= h <= hi for h, count in _counts(halve) if depth < count)
            if not tight:
                rho_out = rho / math.cos(0.5 * (hi - lo))
                for nb, u in zip(nbs, u_of):
                    off = arc_distance(u, lo, hi)
                    room = clearance_to(nb, off, rho, rho)
                    # room <= 0: the grown arc itself meets nb there; shorter chords cannot help
                    if room > 0.0 and clearance_to(nb, off, rho, rho_out) < 0.5 * room:
                        tight = True
                        break
            if tight:
                mid = 0.5 * (lo + hi)
                stack.append((hi, mid, depth + 1))
                stack.append((mid, lo, depth + 1))
                chords += 1
                continue
        out.append(hi)
    return out


def _counts(halve: list[float]) -> list[tuple[float, int]]:
    """Parameters of ``halve`` with how often each was asked for (rounded to 1e-12 rad)."""
    counts: dict[float, int] = {}
    for h in halve:
        key = round(h, 12)
        counts[key] = counts.get(key, 0) + 1
    return [(h, 2 * c) for h, c in counts.items()]


# ------------------------------------------------------------------------ geometry helpers
def _segment_point_distance(ax: float, ay: float, bx: float, by: float, px: np.ndarray, py: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(distance, parameter t) from points p to the segment a-b (floats)."""
    dx, dy = bx - ax, by - ay
    length_sq = dx * dx + dy * dy
    t = ((px - ax) * dx + (py - ay) * dy) / length_sq if length_sq > 0.0 else np.zeros_like(px)
    t = np.clip(t, 0.0, 1.0)
    return np.hypot(px - (ax + t * dx), py - (ay + t * dy)), t


def _arc_point_distance(cx: float, cy: float, R: float, a_in: float, sweep_signed: float, px: np.ndarray, py: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(distance, parameter in [0, 1]) from points p to the arc of circle (c, R) from angle
    a_in over the signed sweep."""
    side = 1 if sweep_signed >= 0.0 else -1
    span = abs(sweep_signed)
    dx, dy = px - cx, py - cy
    d = np.hypot(dx, dy)
    u = np.mod(side * (np.arctan2(dy, dx) - a_in), 2.0 * math.pi)
    inside = u <= span
    ends = []
    for a in (a_in, a_in + sweep_signed):
        ends.append(np.hypot(px - (cx + R * math.cos(a)), py - (cy + R * math.sin(a))))
    dist = np.where(inside, np.abs(d - R), np.minimum(ends[0], ends[1]))
    t = np.where(inside, u / span if span > 0.0 else 0.0, np.where(ends[0] <= ends[1], 0.0, 1.0))
    return dist, t


def piece_distances(graph, pieces: list[tuple], margin: float) -> tuple[np.ndarray, np.ndarray]:
    """(cols, D): D[p, c] the distance from the centre of prepared disk cols[c] to piece p of
    the optimum (segments and arcs), for the disks that can come within ``margin`` (beyond
    their radius) of some piece (a superset: their centres lie in the pieces' boxes grown by
    the largest radius and the margin); in plain floats for a few disks."""
    n = graph.n
    if len(pieces) * n <= SCALAR_PIECES:
        return np.arange(n), np.array([[_piece_distance(graph, piece, k) for k in range(n)] for piece in pieces]).reshape(len(pieces), n)
    cols = _disks_near_pieces(graph, pieces, graph.Rmax + margin) if n > DENSE_PIECES else np.arange(n)
    cx, cy = graph.cx[cols], graph.cy[cols]
    out = np.empty((len(pieces), len(cols)))
    segs = [p for p, piece in enumerate(pieces) if piece[0] == "seg"]
    if segs:
        arr = np.array([pieces[p][1:5] for p in segs])
        ax, ay, bx, by = (arr[:, j, None] for j in range(4))
        dx, dy = bx - ax, by - ay
        length_sq = dx * dx + dy * dy
        t = np.clip(((cx[None, :] - ax) * dx + (cy[None, :] - ay) * dy) / np.where(length_sq > 0.0, length_sq, 1.0), 0.0, 1.0)
        out[segs] = np.hypot(cx[None, :] - (ax + t * dx), cy[None, :] - (ay + t * dy))
    arcs = [p for p, piece in enumerate(pieces) if piece[0] == "arc"]
    if arcs:
        i = np.array([pieces[p][1] for p in arcs])
        a_in = np.array([pieces[p][2] for p in arcs])[:, None]
        sw = np.array([pieces[p][3] for p in arcs])[:, None]
        ci_x, ci_y, Ri = graph.cx[i][:, None], graph.cy[i][:, None], graph.R[i][:, None]
        side = np.where(sw >= 0.0, 1.0, -1.0)
        dx, dy = cx[None, :] - ci_x, cy[None, :] - ci_y
        u = np.mod(side * (np.arctan2(dy, dx) - a_in), 2.0 * math.pi)
        end_a = np.hypot(cx[None, :] - (ci_x + Ri * np.cos(a_in)), cy[None, :] - (ci_y + Ri * np.sin(a_in)))
        a_out = a_in + sw
        end_b = np.hypot(cx[None, :] - (ci_x + Ri * np.cos(a_out)), cy[None, :] - (ci_y + Ri * np.sin(a_out)))
        out[arcs] = np.where(u <= np.abs(sw), np.abs(np.hypot(dx, dy) - Ri), np.minimum(end_a, end_b))
    return cols, out


def _disks_near_pieces(graph, pieces: list[tuple], grow: float) -> np.ndarray:
    """The prepared disks whose centres lie in the bounding box of some piece (an arc: its
    whole circle) grown by ``grow`` (sorted, distinct)."""
    order = getattr(graph, "_x_order", None)
    if order is None:
        order = graph._x_order = np.argsort(graph.cx, kind="stable")
        graph._x_sorted = graph.cx[order]
    boxes = []
    for piece in pieces:
        if piece[0] == "seg":
            _, ax, ay, bx, by, _, _ = piece
            boxes.append((min(ax, bx), max(ax, bx), min(ay, by), max(ay, by)))
        else:
            i = piece[1]
            x, y, Ri = float(graph.cx[i]), float(graph.cy[i]), float(graph.R[i])
            boxes.append((x - Ri, x + Ri, y - Ri, y + Ri))
    box = np.array(boxes).reshape(-1, 4)
    lo = np.searchsorted(graph._x_sorted, box[:, 0] - grow, side="left")
    hi = np.searchsorted(graph._x_sorted, box[:, 1] + grow, side="right")
    owner, pos = expand_ranges(lo, hi - lo)
    disk = order[pos]
    y = graph.cy[disk]
    keep = (y >= box[owner, 2] - grow) & (y <= box[owner, 3] + grow)
    return np.unique(disk[keep])


def _piece_distance(graph, piece: tuple, k: int) -> float:
    """Distance from the centre of prepared disk k to one piece of the optimum (floats)."""
    px, py = float(graph.cx[k]), float(graph.cy[k])
    if piece[0] == "seg":
        _, ax, ay, bx, by, _, _ = piece
        dx, dy = bx - ax, by - ay
        length_sq = dx * dx + dy * dy
        t = ((px - ax) * dx + (py - ay) * dy) / length_sq if length_sq > 0.0 else 0.0
        t = 0.0 if t < 0.0 else 1.0 if t > 1.0 else t
        return math.hypot(px - (ax + t * dx), py - (ay + t * dy))
    _, i, a_in, sw = piece
    ci_x, ci_y, Ri = float(graph.cx[i]), float(graph.cy[i]), float(graph.R[i])
    side = 1.0 if sw >= 0.0 else -1.0
    u = (side * (math.atan2(py - ci_y, px - ci_x) - a_in)) % (2.0 * math.pi)
    if u <= abs(sw):
        return abs(math.hypot(px - ci_x, py - ci_y) - Ri)
    a_out = a_in + sw
    return min(math.hypot(px - ci_x - Ri * math.cos(a_in), py - ci_y - Ri * math.sin(a_in)), math.hypot(px - ci_x - Ri * math.cos(a_out), py - ci_y - Ri * math.sin(a_out)))


# --------------------------------------------------------------------------------- necks
def find_necks(graph, pieces: list[tuple], neck_gap: float, near: tuple[np.ndarray, np.ndarray]) -> list[tuple]:
    """Where the optimum passes a gap narrower than ``neck_gap``.

    ``pieces``: the optimum as ("seg", ax, ay, bx, by, own_a, own_b) and ("arc", i, a_in,
    signed sweep). A piece passes the neck of disks k, m (apart by less than neck_gap) when
    it comes within 2 neck_gap of the middle X of their gap: a shortest path that close to X
    runs between them (the line tangent to either disk there is the neck's axis). Likewise
    for a disk and a wall it does not reach. Returns rows (piece index, parameter in [0, 1],
    kind "disks" or "wall", k, m or the wall, travel direction there). ``near``: the
    (cols, distances) of :func:`piece_distances`.
    """
    if graph.n == 0:
        return []
    cx, cy, R = graph.cx, graph.cy, graph.R
    partners = graph.junctions.partners
    xmin, xmax, ymin, ymax = graph.bounds
    cols, dists = near
    cc = cols
    wall_gap = np.stack((cx[cc] - R[cc] - xmin, xmax - cx[cc] - R[cc], cy[cc] - R[cc] - ymin, ymax - cy[cc] - R[cc]), 1)
    near_wall = (wall_gap <= neck_gap) & ~graph.disks["walls"][cc]
    close_all = dists - R[cc][None, :] <= 2.0 * neck_gap
    # a neck needs two close disks, or a close disk near a wall
    candidates = np.flatnonzero((close_all.sum(axis=1) >= 2) | (close_all & near_wall.any(axis=1)[None, :]).any(axis=1))
    found = []
    if candidates.size == 0:
        return found
    wall_rows = {int(cc[c]): [(w, float(wall_gap[c, w])) for w in range(4) if near_wall[c, w]] for c in np.flatnonzero(near_wall.any(axis=1)).tolist()}
    for p in candidates.tolist():
        piece = pieces[p]
        close = cc[np.flatnonzero(close_all[p])].tolist()
        if piece[0] == "arc" and piece[1] not in close:
            close.append(piece[1])
        for pos, k in enumerate(close):
            ck, Rk = (float(cx[k]), float(cy[k])), float(R[k])
            pk = partners[k]
            for m in close[pos + 1:]:
                if m in pk:
                    continue
                ex, ey = float(cx[m]) - ck[0], float(cy[m]) - ck[1]
                d = math.hypot(ex, ey)
                gap = d - Rk - float(R[m])
                if gap > neck_gap or d == 0.0:
                    continue
                reach = Rk + 0.5 * max(gap, 0.0)
                hit = _near_point(piece, ck[0] + reach * ex / d, ck[1] + reach * ey / d, 2.0 * neck_gap + 8.0 * ulp_of(*ck, d), graph)
                if hit is not None:
                    found.append((p, hit[0], "disks", k, m, hit[1]))
            for w, wg in wall_rows.get(k, ()):
                g = 0.5 * wg
                X = ((ck[0] - Rk - g, ck[1]), (ck[0] + Rk + g, ck[1]), (ck[0], ck[1] - Rk - g), (ck[0], ck[1] + Rk + g))[w]
                hit = _near_point(piece, X[0], X[1], 2.0 * neck_gap + 8.0 * ulp_of(*ck, Rk), graph)
                if hit is not None:
                    found.append((p, hit[0], "wall", k, w, hit[1]))
    return found


def _near_point(piece, x: float, y: float, within: float, graph) -> tuple[float, tuple[float, float]] | None:
    """(parameter, travel direction) of the point of ``piece`` nearest (x, y) when it is
    within ``within``, else None."""
    px, py = np.array([x]), np.array([y])
    if piece[0] == "seg":
        _, ax, ay, bx, by, _, _ = piece
        dist, t = _segment_point_distance(ax, ay, bx, by, px, py)
        if dist[0] > within:
            return None
        return float(t[0]), (bx - ax, by - ay)
    _, i, a_in, sw = piece
    ci = (float(graph.cx[i]), float(graph.cy[i]))
    dist, t = _arc_point_distance(ci[0], ci[1], float(graph.R[i]), a_in, sw, px, py)
    if dist[0] > within:
        return None
    direction = a_in + sw * float(t[0])
    side = 1 if sw >= 0.0 else -1
    return float(t[0]), (-side * math.sin(direction), side * math.cos(direction))


def _fsqrt(q: Fraction, bits: int = 120) -> Fraction:
    """sqrt(q) to about ``bits`` bits (q >= 0, rounded down)."""
    if q <= 0:
        return Fraction(0)
    shift = 2 * bits
    return Fraction(math.isqrt((q.numerator << shift) // q.denominator), 1 << bits)


def _point_free(x: float, y: float, disks: list[tuple[float, float, float]], r: float) -> bool:
    return all(exact_segment_clear(x, y, x, y, cx, cy, ro, r) for cx, cy, ro in disks)


def disk_gate(graph, k: int, m: int, travel: tuple[float, float], room: tuple[float, float], deltas: tuple[float, float]) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """A gate through the gap between prepared disks k and m: two float points (before,
    after) in travel order whose segment crosses the gap and is free of k and m (exact), or
    None. ``room``: how far along the path the points may lie before and after the gap;
    ``deltas``: the offsets of the polygons that join them there (0: none).

    Near point N at height h_near from an interior point X of the gap (on its axis), far point
    F on the line from the rounded N through X, at height h_far: N's rounding tilts the line
    by ulp / h_near (below the neck's slope limit ~ sqrt(gap / R)), F's rounding moves the
    crossing by ulp * h_near / h_far (below the gap).
    """
    src = graph.disks["source"]
    ok_, om = graph.world.obstacles[src[k]], graph.world.obstacles[src[m]]
    r = graph.r
    ck = (Fraction(float(ok_[0])), Fraction(float(ok_[1])))
    cm = (Fraction(float(om[0])), Fraction(float(om[1])))
    Rk, Rm = Fraction(float(ok_[2])) + Fraction(r), Fraction(float(om[2])) + Fraction(r)
    D = (cm[0] - ck[0]) ** 2 + (cm[1] - ck[1]) ** 2
    d = _fsqrt(D)
    g = d - Rk - Rm
    if g <= 0:
        return None
    ex, ey = (cm[0] - ck[0]) / d, (cm[1] - ck[1]) / d
    nx, ny = -float(ey), float(ex)
    if nx * travel[0] + ny * travel[1] < 0.0:
        nx, ny = -nx, -ny
    gf, Rkf, Rmf = float(g), float(Rk), float(Rm)
    kappa = 0.5 / Rkf + 0.5 / Rmf
    ulp = ulp_of(float(ck[0]), float(ck[1]), float(cm[0]), float(cm[1]), Rkf, Rmf)
    slope = 0.5 * math.sqrt(gf / (2.0 * max(Rkf, Rmf)))
    disks = [(float(ok_[0]), float(ok_[1]), float(ok_[2])), (float(om[0]), float(om[1]), float(om[2]))]
    for near_first in (True, False):
        d_near, d_far = (deltas[0], deltas[1]) if near_first else (deltas[1], deltas[0])
        room_near, room_far = (room[0], room[1]) if near_first else (room[1], room[0])
        h_near = max(8.0 * ulp / slope, 2.0 * math.sqrt(max(d_near, 0.0) / kappa), 64.0 * ulp)
        h_far = max(8.0 * (ulp / gf) * h_near, 2.0 * math.sqrt(max(d_far, 0.0) / kappa), h_near)
        if h_near > room_near or h_far > room_far:
            continue
        for grow in (1.0, 2.0, 4.0, 8.0):
            for share in ("1/2", "1/3", "2/3"):
                t = Fraction(share)
                X = (ck[0] + (Rk + g * t) * ex, ck[1] + (Rk + g * t) * ey)
                sign = -1.0 if near_first else 1.0
                N = (float(X[0] + Fraction(sign * h_near * nx)), float(X[1] + Fraction(sign * h_near * ny)))
                ratio = Fraction(h_far * grow) / Fraction(h_near)
                F = (float(X[0] + (X[0] - Fraction(N[0])) * ratio), float(X[1] + (X[1] - Fraction(N[1])) * ratio))
                if not (_point_free(*N, disks, r) and _point_free(*F, disks, r)):
                    continue
                if all(exact_segment_clear(N[0], N[1], F[0], F[1], cx, cy, ro, r) for cx, cy, ro in disks):
                    return (N, F) if near_first else (F, N)
    return None


def wall_gate(graph, k: int, w: int, travel: tuple[float, float], room: tuple[float, float], deltas: tuple[float, float]) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """A gate between prepared disk k and wall w (0 left, 1 right, 2 bottom, 3 top): two float
    points on the float wall line, before and after disk k's nearest point in travel order,
    whose segment is free of k (exact), or None when the disk reaches the float wall (then no
    float polyline passes there: floats in the box lie inside the float wall)."""
    src = graph.disks["source"]
    o = graph.world.obstacles[src[k]]
    x, y, ro, r = float(o[0]), float(o[1]), float(o[2]), graph.r
    xmin, xmax, ymin, ymax = graph.bounds
    Rk = ro + r
    kappa = 0.5 / Rk
    along = (0.0, 1.0) if w < 2 else (1.0, 0.0)
    sign = 1.0 if along[0] * travel[0] + along[1] * travel[1] >= 0.0 else -1.0
    ulp = ulp_of(x, y, xmax, ymax, Rk)
    h0 = max(2.0 * math.sqrt(max(deltas[0], 0.0) / kappa), 64.0 * ulp)
    h1 = max(2.0 * math.sqrt(max(deltas[1], 0.0) / kappa), 64.0 * ulp)
    if h0 > room[0] or h1 > room[1]:
        return None
    line = (xmin, xmax, ymin, ymax)[w]
    if w < 2:
        a, b = (line, y - sign * h0), (line, y + sign * h1)
    else:
        a, b = (x - sign * h0, line), (x + sign * h1, line)
    if not (xmin <= a[0] <= xmax and ymin <= a[1] <= ymax and xmin <= b[0] <= xmax and ymin <= b[1] <= ymax):
        return None
    if exact_segment_clear(a[0], a[1], b[0], b[1], x, y, ro, r):
        return a, b
    return None


# ----------------------------------------------------------------------------- grazed
def grazed_disks(graph, pieces: list[tuple], cut: float, skip: set[tuple[int, int]], near: tuple[np.ndarray, np.ndarray]) -> list[tuple[int, float, int, int]]:
    """Disks the optimum's segments pass within ``cut`` of (beyond their radius), other than the
    segments' own circles, those nearest at a point end and the pairs (piece, disk) in
    ``skip``: rows (piece, parameter t,
    disk, side), side +1 when the disk's centre lies left of the segment (the polyline turns
    about it counter-clockwise)."""
    if graph.n == 0:
        return []
    found = []
    cols, dists = near
    close_all = dists - graph.R[cols][None, :] <= cut
    partners = graph.junctions.partners
    own = np.array([len({piece[5], piece[6]} - {-1}) if piece[0] == "seg" else graph.n + 1 for piece in pieces], dtype=np.int64)
    for p in np.flatnonzero(close_all.sum(axis=1) > own).tolist():
        piece = pieces[p]
        if piece[0] != "seg":
            continue
        _, ax, ay, bx, by, own_a, own_b = piece
        if math.hypot(bx - ax, by - ay) <= cut:
            continue  # a point on its circle within rounding: its cusp is an escape's
        ks = cols[np.flatnonzero(close_all[p])]
        dist, t = _segment_point_distance(ax, ay, bx, by, graph.cx[ks], graph.cy[ks])
        t = dict(zip(ks.tolist(), t.tolist()))
        for k in ks.tolist():
            if k in (own_a, own_b) or (p, k) in skip:
                continue
            if (own_a >= 0 and k in partners[own_a]) or (own_b >= 0 and k in partners[own_b]):
                continue  # touches its own circle: the segment leaves from their corner
            if (t[k] <= 0.0 and own_a < 0) or (t[k] >= 1.0 and own_b < 0):
                continue  # nearest at a fixed end, which is free: the segment clears the disk
            cross = (bx - ax) * (float(graph.cy[k]) - ay) - (by - ay) * (float(graph.cx[k]) - ax)
            found.append((p, float(t[k]), k, 1 if cross > 0.0 else -1))
    return found


# ----------------------------------------------------------------------------- escapes
def escape_point(graph, P: tuple[float, float], near_disks: list[int], near_walls: list[int], target: float, limit: float) -> tuple[float, float] | None:
    """A float point E from P along the axis of the cusp P sits in, such that the segment P-E
    is free of the disks ``near_disks`` and in the box (exact) and E keeps at least
    ``target`` from them (floats); None when there is none within ``limit``.

    The cusp is that of the two nearest obstacles among ``near_disks`` (prepared disks, by
    distance) and ``near_walls``: for two disks the axis is perpendicular to their centre
    line, on P's side of it (an exact orientation), for a disk and a wall it runs along the
    wall, away from the disk. It comes from the centres, not from P's normals (whose
    difference has cancelled to nothing in a cusp an ulp wide). E is moved out along it
    (doubling) until its rounding no longer tilts P-E out of the cusp.
    """
    px, py = P
    cx, cy = graph.cx, graph.cy
    if not near_disks:
        return None
    k = near_disks[0]
    ck = (float(cx[k]), float(cy[k]))
    if len(near_disks) >= 2:
        m = near_disks[1]
        ex, ey = float(cx[m]) - ck[0], float(cy[m]) - ck[1]
        ax, ay = -ey, ex
        side = orientation(ck[0], ck[1], float(cx[m]), float(cy[m]), px, py)
        if side == 0:
            return None
        ax, ay = (ax, ay) if side > 0 else (-ax, -ay)
    elif near_walls:
        w = near_walls[0]
        if w < 2:
            ax, ay = 0.0, (1.0 if py > ck[1] else -1.0 if py < ck[1] else 0.0)
        else:
            ax, ay = (1.0 if px > ck[0] else -1.0 if px < ck[0] else 0.0), 0.0
        if ax == 0.0 and ay == 0.0:
            return None
    else:
        return None
    size = math.hypot(ax, ay)
    ax, ay = ax / size, ay / size
    src = graph.disks["source"]
    obstacles = [graph.world.obstacles[src[j]] for j in near_disks]
    xmin, xmax, ymin, ymax = graph.bounds
    L = max(math.sqrt(max(target, 0.0) * float(min(graph.R[j] for j in near_disks))), 16.0 * ulp_of(px, py))
    while L <= limit:
        E = (px + L * ax, py + L * ay)
        for w in near_walls:  # stay on a wall P lies on
            if w < 2 and px == (xmin, xmax)[w]:
                E = (px, E[1])
            if w >= 2 and py == (ymin, ymax)[w - 2]:
                E = (E[0], py)
        inside = xmin <= E[0] <= xmax and ymin <= E[1] <= ymax
        if inside and all(math.hypot(E[0] - float(o[0]), E[1] - float(o[1])) - float(o[2]) - graph.r >= target for o in obstacles):
            if all(exact_segment_clear(px, py, E[0], E[1], float(o[0]), float(o[1]), float(o[2]), graph.r) for o in obstacles):
                return E
        L *= 2.0
    return None
