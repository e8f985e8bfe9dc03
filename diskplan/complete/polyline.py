"""Realise an optimum of the tangent graph as a polyline that is free under the exact check.

:func:`realize` keeps the optimum's combinatorial structure - its circles in order, with their
turning sides (:mod:`polyline_parts`' elements) - and rebuilds it on circles grown by offsets:

1. necks the optimum passes (gaps below :data:`polyline_parts.NECK_ULPS` ulps) become gates,
   disks its segments graze become visits of their own, and a start or goal in a cusp first
   escapes along the cusp's axis;
2. each visit gets an offset ``delta`` (at most the clearance, a quarter of the gaps beside its
   arc, and its share of the length tolerance) and a chord angle: the tolerance is spent over
   the whole path (the polygons' excess, about rho * sweep * theta^2 / 12 each, sums to half of
   it, the offsets' growth to a quarter), so long straight stretches buy coarse polygons;
3. consecutive elements are joined by their common tangent and each visit by the polygon
   circumscribed about its grown circle; the polyline is checked exactly
   (:class:`polyline_check.ExactPolylineChecker`), and where it fails the elements there are
   refined (a disk hit becomes a visit, a polygon near a neighbour gets finer chords and a
   smaller offset) and the polyline is built again.

A polyline that does not pass is never returned.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from diskplan.complete.polyline_check import ExactPolylineChecker, exact_segment_clear
from diskplan.complete.polyline_parts import (
    NECK_ULPS, Fixed, Visit, arc_angle, arc_distance, common_tangent, disk_gate, escape_point, find_necks, grazed_disks,
    neighbours, neighbours_many, piece_distances, tangent_angles, ulp_of, wall_gate, window,
)

__all__ = ["MAX_CHORDS", "REFINE_ROUNDS", "Realization", "optimum_elements", "realize"]


#: rounds of (build, exact check, refine) before giving up on a polyline near the optimum
REFINE_ROUNDS = 32
#: chords in one polyline at most; the length tolerance may not ask for more
MAX_CHORDS = 50_000
#: chords one arc may add to its tolerance-driven count by halving chords near tight gaps
LOCAL_CHORDS = 256
#: the largest chord angle (radians), whatever the length tolerance
MAX_CHORD_ANGLE = 1.0
#: an offset keeps at least this many ulps of its circle's coordinates (when the gaps allow)
FLOOR_ULPS = 16.0
#: offsets of polygons that join a gate are at most this many floors
GATE_FLOORS = 64.0
#: an arc widened by this (radians) on each side decides which neighbours limit its offset
NEAR_ARC = 0.05


class Realization:
    """What :func:`realize` found: ``path`` (float tuples) or None; ``ban``: graph edges next
    to the failures (when None); ``close``: necks no gate could cross, as ("disks", a, b) or
    ("wall", k, w) of prepared disks (search again with them closed); ``stop``: a reason that
    ends every search (a limit, too many chords); ``details``."""

    __slots__ = ("path", "ban", "close", "stop", "details")

    def __init__(self, path=None, ban=(), close=(), stop=None, details=None):
        self.path, self.ban, self.close, self.stop = path, set(ban), list(close), stop
        self.details = details or {}


def optimum_elements(graph, nodes: list[int], sweeps: list) -> tuple[list, list, list]:
    """The optimum as elements (:class:`Fixed` start and goal, a :class:`Visit` per run of arcs
    on one circle), its pieces (("seg", ax, ay, bx, by, own_a, own_b) between consecutive
    elements, ("arc", i, a_in, signed sweep) per visit, in path order) with the element each
    piece follows, and the graph edge arriving at each element (None for the start)."""
    elements, edges, ends = [], [], []
    k = 0
    while k < len(nodes):
        u = nodes[k]
        edges.append((nodes[k - 1], u) if k else None)
        i = graph.circle[u]
        if i < 0:
            elements.append(Fixed(graph.x[u], graph.y[u], "start" if k == 0 else "goal", len(elements)))
            ends.append((u, u))
            k += 1
            continue
        total = 0.0
        while k < len(sweeps) and sweeps[k] is not None:
            total += sweeps[k]
            k += 1
        v = nodes[k]
        if total != 0.0:
            side = 1 if total > 0.0 else -1
        else:  # the circle lies on the side of the incoming segment its centre is on
            p = nodes[k - 1] if k else u
            ax, ay = graph.x[p], graph.y[p]
            cross = (graph.x[u] - ax) * (float(graph.cy[i]) - ay) - (graph.y[u] - ay) * (float(graph.cx[i]) - ax)
            side = 1 if cross > 0.0 else -1
        elements.append(Visit(i, side, abs(total), graph.angle[u], len(elements)))
        ends.append((u, v))
        k += 1
    pieces, after = [], []
    for e, el in enumerate(elements):
        if isinstance(el, Visit) and el.sweep > 0.0:
            pieces.append(("arc", el.i, el.a_in, el.side * el.sweep))
            after.append(e)
        if e + 1 < len(elements):
            a, b = ends[e][1], ends[e + 1][0]
            own_a = el.i if isinstance(el, Visit) else -1
            nxt = elements[e + 1]
            own_b = nxt.i if isinstance(nxt, Visit) else -1
            pieces.append(("seg", graph.x[a], graph.y[a], graph.x[b], graph.y[b], own_a, own_b))
            after.append(e)
    return elements, list(zip(pieces, after)), edges


def _piece_length(piece, graph) -> float:
    if piece[0] == "seg":
        return math.hypot(piece[3] - piece[1], piece[4] - piece[2])
    return float(graph.R[piece[1]]) * abs(piece[3])


def _events(graph, pieces: list[tuple], neck_gap: float, graze_cut: float) -> tuple[list[tuple], list[tuple]]:
    """Necks and grazed disks along the optimum: (piece, t, kind, ...) rows sorted by position."""
    plain = [p for p, _ in pieces]
    dists = piece_distances(graph, plain, max(2.0 * neck_gap, graze_cut))
    necks = []
    seen = set()
    for row in sorted(find_necks(graph, plain, neck_gap, dists), key=lambda row: (row[0], row[1])):
        # a shortest path passes a neck once: where it touches both pieces at the neck point
        # (the end of a segment, a zero arc, the start of the next) it is one gate
        key = (row[2], min(row[3], row[4]), max(row[3], row[4])) if row[2] == "disks" else (row[2], row[3], row[4])
        if key not in seen:
            seen.add(key)
            necks.append(row)
    # the sides of a neck are the gate's business on the pieces around it
    skip = {(p + d, k) for p, _, kind, k, m, _ in necks for d in range(-2, 3)}
    skip |= {(p + d, m) for p, _, kind, k, m, _ in necks if kind == "disks" for d in range(-2, 3)}
    grazes = grazed_disks(graph, plain, graze_cut, skip, dists)
    return necks, grazes


def _with_events(graph, elements: list, pieces: list[tuple], necks: list[tuple], grazes: list[tuple], gate_delta: float) -> tuple[list, list]:
    """The element list with gates inserted at the necks (visits split there) and grazed
    disks inserted as visits; returns (elements, necks that no gate could cross)."""
    lengths = [_piece_length(p, graph) for p, _ in pieces]
    at = np.concatenate(([0.0], np.cumsum(lengths)))
    spots = [at[p] + t * lengths[p] for p, t, *_ in necks]
    inserted: dict[int, list[tuple[float, list]]] = {}  # element index -> [(t, new elements after it)]
    splits: dict[int, list[tuple[float, list]]] = {}  # visit index -> [(fraction of its sweep, gate)]
    failed = []
    gates = []
    for q, (p, t, kind, k, m, travel) in enumerate(necks):
        s = spots[q]
        before = s - (spots[q - 1] if q else 0.0)
        after_ = (spots[q + 1] if q + 1 < len(necks) else at[-1]) - s
        room = (0.45 * before, 0.45 * after_)
        deltas = (gate_delta, gate_delta)
        gate = disk_gate(graph, k, m, travel, room, deltas) if kind == "disks" else wall_gate(graph, k, m, travel, room, deltas)
        if gate is None:
            failed.append((kind, k, m))
            continue
        piece, e = pieces[p]
        points = [Fixed(gate[0][0], gate[0][1], "gate", elements[e].origin), Fixed(gate[1][0], gate[1][1], "gate", elements[e].origin)]
        gates.append((points, {k, m} if kind == "disks" else {k}))
        sides = {k: (m if kind == "disks" else -1 - m)}
        if kind == "disks":
            sides[m] = k
        for f in (e, e + 1):  # the visits next to the gate: the neck's other side is the gate's
            if f < len(elements) and isinstance(elements[f], Visit) and elements[f].i in sides:
                elements[f].ignore.add(sides[elements[f].i])
        if piece[0] == "arc":
            splits.setdefault(e, []).append((t, points))
        else:
            inserted.setdefault(e, []).append((t, points))
    for p, t, k, side in grazes:
        piece, e = pieces[p]
        inserted.setdefault(e, []).append((t, [Visit(k, side, 0.0, float("nan"), elements[e].origin)]))
    out = []
    for e, el in enumerate(elements):
        if isinstance(el, Visit) and e in splits:
            done = 0.0
            for t, gate in sorted(splits[e], key=lambda row: row[0]):
                part = Visit(el.i, el.side, el.sweep * (t - done), el.a_in + el.side * el.sweep * done, el.origin)
                part.ignore = set(el.ignore)
                out.append(part)
                out.extend(gate)
                done = t
            last = Visit(el.i, el.side, el.sweep * (1.0 - done), el.a_in + el.side * el.sweep * done, el.origin)
            last.ignore = set(el.ignore)
            out.append(last)
        else:
            out.append(el)
        for _, new in sorted(inserted.get(e, []), key=lambda row: row[0]):
            out.extend(new)
    # Turns about a neck's own disks that the gate spans (the rest of an arc split at the
    # neck, a zero turn at the neck point) are the gate's: drop them.
    for points, sides in gates:
        span = 0.5 * math.dist((points[0].x, points[0].y), (points[1].x, points[1].y))
        for step in (-1, 1):
            at = out.index(points[0] if step < 0 else points[1]) + step
            while 0 <= at < len(out) and isinstance(out[at], Visit) and out[at].i in sides and out[at].sweep * float(graph.R[out[at].i]) <= span:
                del out[at]
                if step < 0:
                    at -= 1
    return out, failed


class _Builder:
    """Builds the polyline of an element list for the current offsets and chord angles."""

    def __init__(self, graph, checker: ExactPolylineChecker):
        self.graph = graph
        self.checker = checker

    def circle(self, v: Visit) -> tuple[float, float, float, int]:
        g = self.graph
        return float(g.cx[v.i]), float(g.cy[v.i]), float(g.R[v.i]) + v.delta, v.side

    def build(self, elements: list) -> tuple[list | None, list, Any]:
        """(points, owner element of each point, None) or (None, [], why) when a grown tangent
        does not exist ("tangent", element) or the chords are too many ("too many")."""
        conn: list[tuple[Any, Any]] = []
        for e in range(len(elements) - 1):
            a, b = elements[e], elements[e + 1]
            if isinstance(a, Fixed) and isinstance(b, Fixed):
                conn.append((None, None))
                continue
            ca = (a.x, a.y, 0.0, 1) if isinstance(a, Fixed) else self.circle(a)
            cb = (b.x, b.y, 0.0, 1) if isinstance(b, Fixed) else self.circle(b)
            # a fixed point inside the grown circle joins it at its own angle (no tangent)
            if isinstance(a, Fixed) and math.hypot(a.x - cb[0], a.y - cb[1]) <= cb[2]:
                conn.append((None, "inside"))
                continue
            if isinstance(b, Fixed) and math.hypot(b.x - ca[0], b.y - ca[1]) <= ca[2]:
                conn.append(("inside", None))
                continue
            t = common_tangent(ca, cb)
            if t is None:
                return None, [], ("tangent", e)
            conn.append(t)
        points: list[tuple[float, float]] = []
        owner: list[int] = []
        budget = MAX_CHORDS
        for e, el in enumerate(elements):
            if isinstance(el, Fixed):
                points.append((el.x, el.y))
                owner.append(e)
                continue
            cx, cy, rho, side = self.circle(el)
            if e == 0 or e == len(elements) - 1:
                return None, [], ("tangent", e)
            entry = conn[e - 1][1]
            exit_ = conn[e][0]
            if entry == "inside":
                prev = elements[e - 1]
                entry = (prev.x, prev.y)
            if exit_ == "inside":
                nxt = elements[e + 1]
                exit_ = (nxt.x, nxt.y)
            a_in = math.atan2(entry[1] - cy, entry[0] - cx)
            a_out = math.atan2(exit_[1] - cy, exit_[0] - cx)
            turn = (side * (a_out - a_in)) % (2.0 * math.pi)
            sweep = el.sweep + ((turn - el.sweep + math.pi) % (2.0 * math.pi) - math.pi)
            if sweep <= 0.0:
                if sweep <= -0.5 * math.pi:
                    return None, [], ("tangent", e)
                ts = [0.0, sweep]
            else:
                base = math.ceil(sweep / el.theta)
                if base > budget:
                    return None, [], ("too many", e)
                nbs, u_of = [], []
                bulge = 2.0 * rho * (1.0 / math.cos(0.5 * min(el.theta, sweep)) - 1.0)
                for nb in el.near:
                    u = arc_angle(nb[1], a_in, side)
                    if arc_distance(u, sweep) <= window(nb, rho, bulge):
                        nbs.append(nb)
                        u_of.append(u)
                ts = tangent_angles(sweep, el.theta, rho, nbs, u_of, min(base + LOCAL_CHORDS, budget), [h for h in el.halve if 0.0 <= h <= sweep])
            budget -= len(ts) - 1
            for m in range(len(ts) - 1):
                half = 0.5 * (ts[m + 1] - ts[m])
                ang = a_in + side * (ts[m] + half)
                radius = rho / math.cos(half)
                points.append((cx + radius * math.cos(ang), cy + radius * math.sin(ang)))
                owner.append(e)
        return points, owner, None


def _room(graph, v: Visit, reach: float) -> float:
    """The least gap between circle v.i and a neighbour (disk or wall) facing its arc (widened
    by NEAR_ARC), positive gaps only; inf when none."""
    R = float(graph.R[v.i])
    best = math.inf
    for nb in v.near:
        gap = nb[2] - nb[3] - R if nb[0] == "disk" else nb[2] - R
        if gap <= 0.0 or (nb[4] if nb[0] == "disk" else -1 - nb[3]) in v.ignore:
            continue
        if math.isnan(v.a_in) or arc_distance(arc_angle(nb[1], v.a_in, v.side), v.sweep) <= window(nb, reach) + NEAR_ARC:
            best = min(best, gap)
    return best


def realize(graph, nodes: list[int], sweeps: list, optimum: float, clearance: float, tolerance: float, checker: ExactPolylineChecker,
            start: tuple[float, float], goal: tuple[float, float], termination=None, expansions: int = 0) -> Realization:
    """A strictly free polyline within (1 + tolerance) of ``optimum`` that follows the optimum
    ``nodes``/``sweeps`` of ``graph`` (see the module docs), or why there is none."""
    elements, pieces, edges = optimum_elements(graph, nodes, sweeps)
    details: dict[str, Any] = {}
    close_to = _CloseTo(checker)
    if len(elements) == 2:
        pts = np.array([start, goal])
        fragile: dict[int, list[int]] = {}
        bad_vertices, hits = checker.failures(pts, fragile)
        if bad_vertices.size == 0 and not hits and not _unexcused(fragile, [elements[0], elements[1]], [0, 1], close_to):
            return Realization([start, goal], details=dict(delta=0.0, chords=1, refine_rounds=0))
    scale = max(abs(b) for b in graph.bounds) or 1.0
    eps = float(np.finfo(float).eps)
    budget = tolerance * optimum
    total_sweep = sum(v.sweep for v in elements if isinstance(v, Visit))
    delta0 = clearance if clearance > 0.0 else 1e-10 * scale
    if total_sweep > 0.0:
        delta0 = min(delta0, 0.25 * budget / total_sweep)
    gate_floor = GATE_FLOORS * FLOOR_ULPS * eps * scale
    builder = _Builder(graph, checker)
    # First the plain construction: where the optimum passes no neck and grazes no disk (the
    # usual case) it passes the check at once, and looking for those costs more than it.
    plain = list(elements)
    _escapes(graph, plain, delta0, eps, scale)
    _offsets(graph, plain, delta0, budget, 1.0, eps, gate_floor)
    points, owner, why = builder.build(plain)
    if points is not None:
        if len(graph.disks["wall_contacts"]):
            points, owner = _bend_at_wall_contacts(points, owner, graph.disks["wall_contacts"], delta0, tolerance)
        arr = np.array(points)
        fragile: dict[int, list[int]] = {}
        bad_vertices, hits = checker.failures(arr, fragile)
        if bad_vertices.size == 0 and not hits and not _unexcused(fragile, plain, owner, close_to):
            if float(np.hypot(*(arr[1:] - arr[:-1]).T).sum()) <= (1.0 + tolerance) * optimum:
                return Realization([(float(q[0]), float(q[1])) for q in points], details=dict(delta=delta0, chords=len(points) - 1, refine_rounds=1, necks=0, grazed=0))
    elements, pieces, edges = optimum_elements(graph, nodes, sweeps)
    necks, grazes = _events(graph, pieces, NECK_ULPS * eps * scale, 2.0 * delta0 + 4.0 * FLOOR_ULPS * eps * scale)
    elements, failed = _with_events(graph, elements, pieces, necks, grazes, min(delta0, gate_floor))
    if failed:
        return Realization(close=failed, details=dict(necks=len(necks), gates_failed=failed))
    details.update(necks=len(necks), grazed=len(grazes))
    _escapes(graph, elements, delta0, eps, scale)
    theta_scale = 1.0
    refine_rounds = 0
    last_bad: set[int] = set()
    fallback = None  # an exactly free polyline that a float check might doubt
    for _round in range(REFINE_ROUNDS):
        refine_rounds = _round + 1
        if termination is not None and _round:
            stop = termination.reason(expansions - expansions % 64)
            if stop is not None:
                return Realization(stop=stop, details=details)
        _offsets(graph, elements, delta0, budget, theta_scale, eps, gate_floor)
        points, owner, why = builder.build(elements)
        if points is None:
            kind, e = why
            if kind == "too many":
                if last_bad:
                    break
                return Realization(stop=f"the length tolerance {tolerance:g} needs more than {MAX_CHORDS} chords", details=details)
            # no grown tangent: smaller offsets at the elements concerned
            for el in elements[max(e - 1, 0): e + 2]:
                if isinstance(el, Visit):
                    el.shrink += 1
            last_bad = {max(e - 1, 0), e, min(e + 1, len(elements) - 1)}
            continue
        if len(graph.disks["wall_contacts"]):
            points, owner = _bend_at_wall_contacts(points, owner, graph.disks["wall_contacts"], delta0, tolerance)
        arr = np.array(points)
        fragile = {}
        bad_vertices, hits = checker.failures(arr, fragile)
        if bad_vertices.size == 0 and not hits:
            length = float(np.hypot(*(arr[1:] - arr[:-1]).T).sum())
            if length <= (1.0 + tolerance) * optimum:
                doubtful = _unexcused(fragile, elements, owner, close_to)
                path = [(float(q[0]), float(q[1])) for q in points]
                if not doubtful:
                    details.update(delta=delta0, chords=len(points) - 1, refine_rounds=refine_rounds)
                    return Realization(path, details=details)
                # free, but only by less than float rounding resolves where it need not be:
                # keep it, and try for a polyline a float check agrees with
                if fallback is None:
                    fallback = (path, dict(delta=delta0, chords=len(points) - 1, refine_rounds=refine_rounds, float_doubtful=len(doubtful)))
                hits = doubtful
            else:
                theta_scale *= 0.5
                delta0 *= 0.5
                continue
        last_bad = _refine(graph, elements, owner, arr, bad_vertices, hits)
        if not last_bad:
            break
    if fallback is not None:
        details.update(fallback[1])
        return Realization(fallback[0], details=details)
    ban = set()
    for e in sorted(last_bad):
        origin = elements[e].origin if e < len(elements) else None
        if origin is None:
            continue
        for k in (origin, origin + 1):
            if k < len(edges) and edges[k] is not None:
                ban.add(edges[k])
    details.update(delta=delta0, refine_rounds=refine_rounds)
    return Realization(ban=ban, details=details)


class _CloseTo:
    """close_to[q]: the obstacle rows the point q is free of only by less than float rounding
    resolves (made on first use)."""

    def __init__(self, checker: ExactPolylineChecker):
        self.checker, self.cache = checker, {}

    def get(self, q: tuple[float, float], default=()) -> set[int]:
        found = self.cache.get(q)
        if found is None:
            fragile: dict[int, list[int]] = {}
            self.checker.failures(np.array([q, q]), fragile)
            found = self.cache[q] = set(fragile.get(0, ()))
        return found


def _unexcused(fragile: dict[int, list[int]], elements: list, owner: list[int], close_to: _CloseTo) -> dict[int, list[int]]:
    """The pairs of ``fragile`` that a better polyline could avoid: not at a gate or an
    escape (free by a sub-ulp margin on purpose), nor at a start or goal that is itself that
    close to the disk."""
    out = {}
    for s, rows in fragile.items():
        keep = []
        for row in rows:
            excused = False
            for e in (owner[s], owner[s + 1]):
                el = elements[e]
                if isinstance(el, Fixed) and (el.kind in ("gate", "escape") or row in close_to.get((el.x, el.y))):
                    excused = True
            if not excused:
                keep.append(row)
        if keep:
            out[s] = keep
    return out


def _escapes(graph, elements: list, delta0: float, eps: float, scale: float) -> None:
    """A start or goal in a cusp (within reach of two disks, or a disk and a wall): insert the
    end of an escape along the cusp's axis after it (before it, for the goal)."""
    reach = 2.0 * delta0 + 4.0 * FLOOR_ULPS * eps * scale
    xmin, xmax, ymin, ymax = graph.bounds
    for end in (0, -1):
        P = elements[end]
        if not isinstance(P, Fixed) or graph.n == 0:
            continue
        d = np.hypot(graph.cx - P.x, graph.cy - P.y) - graph.R
        near = sorted(np.flatnonzero(d <= reach).tolist(), key=lambda k: d[k])
        walls = [w for w, dist in enumerate((P.x - xmin, xmax - P.x, P.y - ymin, ymax - P.y)) if dist <= reach]
        if len(near) + len(walls) < 2 or not near:
            continue
        nxt = elements[1] if end == 0 else elements[-2]
        target = (float(graph.cx[nxt.i]), float(graph.cy[nxt.i])) if isinstance(nxt, Visit) else (nxt.x, nxt.y)
        room = math.hypot(target[0] - P.x, target[1] - P.y)
        E = escape_point(graph, (P.x, P.y), near, walls, 2.0 * delta0 + 8.0 * FLOOR_ULPS * ulp_of(P.x, P.y), 0.25 * room + 1e-300)
        if E is None:
            continue
        point = Fixed(E[0], E[1], "escape", P.origin)
        if end == 0:
            elements.insert(1, point)
        else:
            elements.insert(len(elements) - 1, point)


def _offsets(graph, elements: list, delta0: float, budget: float, theta_scale: float, eps: float, gate_floor: float) -> None:
    """Offsets and chord angles of every visit (see the module docs)."""
    visits = [v for v in elements if isinstance(v, Visit)]
    if not visits:
        return
    weight = sum(v.sweep * (float(graph.R[v.i]) ** (1.0 / 3.0)) for v in visits)
    C = math.sqrt(12.0 * 0.5 * budget / weight) if weight > 0.0 else MAX_CHORD_ANGLE
    fresh = [v for v in visits if v.reach < 0.0]
    if fresh:
        # the first round: every visit's neighbours in one pass, within the largest reach
        # (its offsets and chord angles only shrink in later rounds)
        big = 0.0
        for v in fresh:
            R = float(graph.R[v.i])
            theta = min(MAX_CHORD_ANGLE, C * R ** (-1.0 / 3.0) * theta_scale)
            big = max(big, delta0 + (R + delta0) * (1.0 / math.cos(0.5 * theta) - 1.0))
        for v, found in zip(fresh, neighbours_many(graph, [v.i for v in fresh], big)):
            v.near, v.reach = found, big
    for idx, v in enumerate(elements):
        if not isinstance(v, Visit):
            continue
        R = float(graph.R[v.i])
        floor = FLOOR_ULPS * ulp_of(float(graph.cx[v.i]), float(graph.cy[v.i]), R) * 2.0 ** v.grow
        v.theta = min(MAX_CHORD_ANGLE, C * R ** (-1.0 / 3.0) * theta_scale)
        delta = delta0 * 0.25 ** v.shrink
        beside = [elements[idx - 1] if idx else None, elements[idx + 1] if idx + 1 < len(elements) else None]
        if any(isinstance(b, Fixed) and b.kind == "gate" for b in beside):
            delta = min(delta, gate_floor)
        reach = delta + (R + delta) * (1.0 / math.cos(0.5 * v.theta) - 1.0)
        if reach > v.reach:
            v.near = neighbours(graph, v.i, reach)
            v.reach = reach
        room = _room(graph, v, R + reach)
        if room < math.inf:
            delta = min(delta, 0.25 * room)
        for b in beside:
            if isinstance(b, Visit) and b.i != v.i and b.side != v.side:
                gap = math.hypot(float(graph.cx[v.i] - graph.cx[b.i]), float(graph.cy[v.i] - graph.cy[b.i])) - R - float(graph.R[b.i])
                if gap > 0.0:
                    delta = min(delta, 0.25 * gap)
        if room >= 4.0 * floor:
            delta = max(delta, min(floor, 0.25 * room))
        v.delta = max(delta, 0.0)


def _refine(graph, elements: list, owner: list[int], points: np.ndarray, bad_vertices: np.ndarray, hits: dict[int, list[int]]) -> set[int]:
    """Change the elements where the check failed; returns the elements concerned (empty when
    nothing could be changed)."""
    source = graph.disks["source"]
    prepared = {int(s): k for k, s in enumerate(source.tolist())}
    touched: set[int] = set()
    inserts: list[tuple[int, Visit]] = []
    for v in bad_vertices.tolist():
        e = owner[v]
        el = elements[e]
        touched.add(e)
        if isinstance(el, Visit):
            el.shrink += 1
            el.halve.append(_param(graph, el, points[v], points[v]))
    for s, rows in sorted(hits.items()):
        e1, e2 = owner[s], owner[s + 1]
        touched.update((e1, e2))
        for row in rows:
            k = prepared.get(row)
            if k is None:
                continue
            if e1 == e2:
                v = elements[e1]
                if isinstance(v, Visit):
                    if k == v.i:
                        v.grow += 1  # its own circle: rounding beat the offset
                    else:
                        v.halve.append(_param(graph, v, points[s], points[s + 1]))
                        v.shrink += 1
                continue
            ends = [elements[e] for e in range(e1, e2 + 1)]
            if any(isinstance(el, Visit) and el.i == k for el in ends):
                for el in ends:
                    if isinstance(el, Visit):
                        if el.i == k:
                            el.grow += 1
                        else:
                            el.shrink += 1
                continue
            ax, ay = points[s]
            bx, by = points[s + 1]
            cross = (bx - ax) * (float(graph.cy[k]) - ay) - (by - ay) * (float(graph.cx[k]) - ax)
            origin = elements[e1].origin
            inserts.append((e2, Visit(k, 1 if cross > 0.0 else -1, 0.0, float("nan"), origin)))
    for e2, v in sorted(inserts, key=lambda row: -row[0]):
        if not any(isinstance(el, Visit) and el.i == v.i for el in elements[max(e2 - 2, 0): e2 + 2]):
            elements.insert(e2, v)
    return touched


def _param(graph, v: Visit, a: np.ndarray, b: np.ndarray) -> float:
    """The arc parameter of the midpoint of chord a-b on visit v (for finer chords there)."""
    mx, my = 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])
    direction = math.atan2(my - float(graph.cy[v.i]), mx - float(graph.cx[v.i]))
    return arc_angle(direction, v.a_in, v.side) if not math.isnan(v.a_in) else 0.0


def _bend_at_wall_contacts(points, owner, contacts, delta, tolerance):
    """Bend every segment that runs along a wall through a point P where a disk touches the
    wall from outside (``contacts`` rows (px, py, nx, ny), from :func:`prepared_disks.prepare_disks`;
    the graph leaves those disks out): a vertex at P + offset * (nx, ny), the inward normal.

    That disk lies beyond the wall line and meets it only at P; the two new segments meet
    the wall line only at their old ends (not P), so they miss the disk whatever the offset.
    The offset is delta, at most tolerance / 2 times the distance from P to the nearer end
    (the detour, about offset^2 / (2 distance) per side, stays far below the tolerance);
    whether the bend clears the other disks the exact check of the polyline decides.
    Returns (points, owner) with the new vertices (owned as the point before them).
    """
    out, out_owner = [points[0]], [owner[0]]
    for s in range(len(points) - 1):
        a, b = points[s], points[s + 1]
        bends = []
        for px, py, nx, ny in contacts.tolist():
            # along = the coordinate along the wall; across must equal the wall's on both ends
            if nx:
                on_wall, along, lo, hi = a[0] == px == b[0], py, a[1], b[1]
            else:
                on_wall, along, lo, hi = a[1] == py == b[1], px, a[0], b[0]
            if on_wall and min(lo, hi) < along < max(lo, hi):
                offset = min(delta, 0.5 * tolerance * min(abs(along - lo), abs(hi - along)))
                bends.append((abs(along - lo), (px + offset * nx, py + offset * ny)))
        for _, vertex in sorted(bends):
            out.append(vertex)
            out_owner.append(owner[s])
        out.append(b)
        out_owner.append(owner[s + 1])
    return out, out_owner


def exact_free_segment(graph, a: tuple[float, float], b: tuple[float, float]) -> bool:
    """Whether a-b is free of every obstacle of the world (exact), for callers without a checker."""
    obstacles = graph.world.obstacles
    return all(exact_segment_clear(a[0], a[1], b[0], b[1], float(o[0]), float(o[1]), float(o[2]), graph.r) for o in obstacles)
