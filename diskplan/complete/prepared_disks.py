"""The C-space disks of a world that matter to the tangent graph, and which of them touch.

:func:`prepare_disks` keeps the disks that can meet the box of centres B, drops those
contained in others and those that touch a wall from outside (they meet B in one boundary
point at most), and finds the touching and overlapping pairs and the walls each disk
reaches (exactly); :func:`segment_slack` gives the float segment test's thresholds.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from diskplan.geometry.index_arrays import expand_ranges
from diskplan.geometry.predicates import exact_sum_sign, within_reach
from diskplan.world.world import World

__all__ = ["SLACK_ULPS", "WALL_NAMES", "prepare_disks", "segment_slack"]

#: the walls in the order of the ``walls`` columns (the contact graph's names)
WALL_NAMES = ("left", "right", "bottom", "top")


#: the float segment test's slack, in ulps of the world's largest coordinate: a segment may
#: graze a disk by this much (a limit of free paths; the junction tests keep contacts closed)
SLACK_ULPS = 64.0
def prepare_disks(world: World, gap_margin: float = 0.0, closed: tuple | list = (), contacts: tuple | None = None) -> dict[str, Any]:
    """The C-space disks of ``world`` that matter, and which of them touch or overlap.

    The robot's radius r below is the world's planning radius R (``world.radius``).

    ``gap_margin`` >= 0 (a length): pairs and walls whose gap is at most this count as
    touching (0: exact touching). ``closed``: necks to close as well, rows ("disks", a, b)
    or ("wall", a, w) of obstacle rows a, b and walls w (0 left, 1 right, 2 bottom, 3 top):
    gaps no float polyline was found through (see :mod:`shortest`). ``contacts``: the
    world's touching pairs and wall contacts, decided already (a
    :class:`contact_graph.ContactGraph`'s ``touching`` (k, 2) rows and ``wall_contacts``
    [(row, wall name)]): the same exact predicates, so they are reused instead of found
    again (only with no gap margin).

    Drops disks that cannot reach B, disks centred beyond a wall that touch it (or miss B)
    exactly (they meet B in one boundary point at most, so they do not change the infimum;
    the float test above keeps some of them), coincident copies and
    disks contained in others (they do not change the union). Returns a dict with arrays
    ``cx, cy, R, ro`` (kept disks), ``source`` (their rows in ``obstacles``), the CSR overlap
    lists ``nb_start, nb_item`` (pairs with |c_i - c_j| <= R_i + R_j, decided exactly) and
    ``walls`` ((n, 4) bool: the disk reaches the left, right, bottom, top wall, exactly),
    plus ``dropped`` (a count of the contained ones) and ``wall_contacts`` ((m, 4) floats
    (px, py, nx, ny): the point P of the wall nearest a wall-dropped disk, on the wall line
    of B's float bounds, and the wall's inward unit normal).
    """
    obstacles, r, xmax, ymax = world.obstacles, world.radius, world.Xmax, world.Ymax
    (xmin, xmax_b), (ymin, ymax_b) = world.bounds
    cx, cy, ro = obstacles[:, 0], obstacles[:, 1], obstacles[:, 2]
    R = world.grown_radii
    gx = np.maximum(np.maximum(xmin - cx, cx - xmax_b), 0.0)
    gy = np.maximum(np.maximum(ymin - cy, cy - ymax_b), 0.0)
    keep = gx * gx + gy * gy <= R * R * (1.0 + 1e-12)
    # Only disks whose float gap to B is within rounding of R can touch B from outside (gap
    # = R exactly); the slack is far above the few ulps of scale the gap's roundings lose.
    slack = 1e-12 * (np.abs(cx) + np.abs(cy) + abs(xmax) + abs(ymax))
    touching, wall_contacts = _outside_wall_contacts(cx, cy, ro, r, xmax, ymax, np.flatnonzero(keep & (gx + gy >= R - slack)))
    keep[touching] = False
    source = np.flatnonzero(keep)
    cx, cy, ro, R = cx[keep], cy[keep], ro[keep], R[keep]
    where_kept = None
    if contacts is not None and not gap_margin:
        where_kept = np.full(len(obstacles), -1, dtype=np.int64)
        where_kept[source] = np.arange(len(source))
        pairs = np.asarray(contacts[0], dtype=np.int64).reshape(-1, 2)
        a, b = where_kept[pairs[:, 0]], where_kept[pairs[:, 1]]
        both = (a >= 0) & (b >= 0)
        a, b = a[both], b[both]
    else:
        a, b = _overlap_pairs(cx, cy, ro, R, r, gap_margin)
    dropped = 0
    if len(a):
        # b inside a: |c_a - c_b| <= R_a - R_b = r_a - r_b, exactly (and the mirror case).
        # Only pairs that may nest (floats, with slack) go to the exact test.
        dx, dy = cx[a] - cx[b], cy[a] - cy[b]
        nest = np.flatnonzero(np.hypot(dx, dy) <= np.abs(R[a] - R[b]) + 1e-9 * (R[a] + R[b]))
        b_in_a = np.zeros(len(a), dtype=bool)
        a_in_b = np.zeros(len(a), dtype=bool)
        if nest.size:
            an, bn = a[nest], b[nest]
            pa, pb = np.stack((cx[an], cy[an]), 1), np.stack((cx[bn], cy[bn]), 1)
            b_in_a[nest] = within_reach(pa, pb, np.stack((ro[an], -ro[bn]), 1))
            a_in_b[nest] = within_reach(pa, pb, np.stack((ro[bn], -ro[an]), 1))
        same = b_in_a & a_in_b  # equal disks: keep the first
        gone = np.zeros(len(R), dtype=bool)
        gone[b[b_in_a & ~(same & (a > b))]] = True
        gone[a[a_in_b & ~(same & (b > a))]] = True
        if gone.any():
            dropped = int(gone.sum())
            alive = ~gone
            remap = np.cumsum(alive) - 1
            pair_ok = alive[a] & alive[b]
            a, b = remap[a[pair_ok]], remap[b[pair_ok]]
            cx, cy, ro, R, source = cx[alive], cy[alive], ro[alive], R[alive], source[alive]
    n = len(R)
    forced_walls = []
    if closed:
        where = {int(v): k for k, v in enumerate(source.tolist())}
        extra = [(where[p], where[q]) for kind, p, q in closed if kind == "disks" and p in where and q in where]
        forced_walls = [(where[p], int(w)) for kind, p, w in closed if kind == "wall" and p in where]
        if extra:
            a = np.concatenate((a, np.array([e[0] for e in extra], dtype=np.int64)))
            b = np.concatenate((b, np.array([e[1] for e in extra], dtype=np.int64)))
    both_a = np.concatenate((a, b))
    both_b = np.concatenate((b, a))
    order = np.argsort(both_a * max(n, 1) + both_b, kind="stable")  # canonical: by disk, then partner
    nb_item = both_b[order]
    nb_start = np.searchsorted(both_a[order], np.arange(n + 1))
    if where_kept is not None:
        walls = np.zeros((n, 4), dtype=bool)
        local = np.full(len(obstacles), -1, dtype=np.int64)
        local[source] = np.arange(n)
        for row, name in contacts[1]:
            k = local[row]
            if k >= 0:
                walls[k, WALL_NAMES.index(name)] = True
    else:
        walls = _wall_flags(cx, cy, ro, r, xmax, ymax, gap_margin)
    for k, w in forced_walls:
        walls[k, w] = True
    return dict(cx=cx, cy=cy, R=R, ro=ro, source=source, nb_start=nb_start, nb_item=nb_item, walls=walls, dropped=dropped, wall_contacts=wall_contacts, forced_walls=forced_walls)


def _wall_flags(cx, cy, ro, r, xmax, ymax, gap_margin) -> np.ndarray:
    """(n, 4) bool: the disk reaches the left, right, bottom, top wall line (gap at most
    gap_margin), exactly."""
    n = len(cx)
    rr, gm = np.full(n, r), np.full(n, float(gap_margin))
    walls = np.stack(
        (
            exact_sum_sign(np.stack((cx, -ro, -rr, -rr, -gm), 1).reshape(-1, 5)) <= 0,
            exact_sum_sign(np.stack((cx, ro, rr, rr, gm, np.full(n, -xmax)), 1).reshape(-1, 6)) >= 0,
            exact_sum_sign(np.stack((cy, -ro, -rr, -rr, -gm), 1).reshape(-1, 5)) <= 0,
            exact_sum_sign(np.stack((cy, ro, rr, rr, gm, np.full(n, -ymax)), 1).reshape(-1, 6)) >= 0,
        ),
        axis=1,
    ).reshape(n, 4)
    return walls


def _outside_wall_contacts(cx, cy, ro, r, xmax, ymax, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Of the disks ``rows``, those centred beyond a wall line of B = [r, xmax - r] x
    [r, ymax - r], level with the wall (r <= c_y <= ymax - r for the left one), that reach
    no farther than the wall line (decided exactly: for the left wall c_x + R <= r, i.e.
    x_o + r_o <= 0; equality: it touches the wall at P = (r, c_y)).

    Such a disk meets B at P at most: paths just inside the wall pass it, so the infimum
    does not see it, but a segment along the wall through P touches it (or, an ulp away,
    fails the float tests). Returns (indices into cx, (m, 4) rows (px, py, nx, ny): P and
    the wall's inward unit normal); P's coordinate across the wall is the wall's float
    bound (xmax - r may round, as in B's bounds).
    """
    if rows.size == 0:
        return rows, np.empty((0, 4))
    x, y, o = cx[rows], cy[rows], ro[rows]
    m = len(rows)
    rr, X, Y = np.full(m, r), np.full(m, xmax), np.full(m, ymax)
    # within the wall's extent: r <= c <= max - r (the lower bound r is exact in floats)
    in_y = (y >= r) & (exact_sum_sign(np.stack((y, rr, -Y), 1)) <= 0)
    in_x = (x >= r) & (exact_sum_sign(np.stack((x, rr, -X), 1)) <= 0)
    found, contacts = [], []
    for touch, extent, px, py, nx, ny in (
        (exact_sum_sign(np.stack((x, o, rr, -rr), 1)) <= 0, in_y, np.full(m, r), y, 1.0, 0.0),  # c_x + R <= r
        (exact_sum_sign(np.stack((x, -o, -rr, rr, -X), 1)) >= 0, in_y, np.full(m, xmax - r), y, -1.0, 0.0),  # c_x - R >= X - r
        (exact_sum_sign(np.stack((y, o, rr, -rr), 1)) <= 0, in_x, x, np.full(m, r), 0.0, 1.0),
        (exact_sum_sign(np.stack((y, -o, -rr, rr, -Y), 1)) >= 0, in_x, x, np.full(m, ymax - r), 0.0, -1.0),
    ):
        k = np.flatnonzero(touch & extent)
        found.append(rows[k])
        contacts.append(np.stack((px[k], py[k], np.full(k.size, nx), np.full(k.size, ny)), 1))
    return np.concatenate(found), np.concatenate(contacts).reshape(-1, 4)


def _overlap_pairs(cx, cy, ro, R, r, gap_margin: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Pairs (a, b), a != b, with |c_a - c_b| <= R_a + R_b + gap_margin exactly (each pair once)."""
    n = len(R)
    if n < 2:
        empty = np.empty(0, dtype=np.int64)
        return empty, empty
    order = np.argsort(cx, kind="stable")
    xs = cx[order]
    window = xs + R[order] + R.max() + gap_margin
    window = window + 1e-9 * (np.abs(window) + 1.0)
    hi = np.searchsorted(xs, window, side="right")
    lo = np.arange(1, n + 1)
    owner, index = expand_ranges(lo, np.maximum(hi - lo, 0))
    a, b = order[owner], order[index]
    dx, dy = cx[a] - cx[b], cy[a] - cy[b]
    reach = R[a] + R[b] + gap_margin
    near = dx * dx + dy * dy <= reach * reach * (1.0 + 1e-9)
    a, b = a[near], b[near]
    if len(a) == 0:
        return a, b
    rr = np.full(len(a), r)
    terms = (ro[a], ro[b], rr, rr, np.full(len(a), float(gap_margin))) if gap_margin else (ro[a], ro[b], rr, rr)
    touching = within_reach(np.stack((cx[a], cy[a]), 1), np.stack((cx[b], cy[b]), 1), np.stack(terms, 1))
    return a[touching], b[touching]


def segment_slack(cx: np.ndarray, cy: np.ndarray, R: np.ndarray, bounds: tuple[float, float, float, float]) -> tuple[float, np.ndarray, np.ndarray, np.ndarray]:
    """The float segment test's thresholds: (sigma, hit_sq, near_sq, tiny).

    sigma = :data:`SLACK_ULPS` ulps of the largest coordinate (of the box and the disks). A
    segment is refused by disk k when its squared distance to c_k is <= hit_sq[k] =
    (R_k - min(sigma, R_k / 2))^2, and passes *near* it when <= near_sq[k] = (R_k + sigma)^2
    (then the junction tests look at it); ``tiny`` (R_k < 4 sigma) marks disks whose near
    segments are decided exactly instead.
    """
    M = max(abs(b) for b in bounds)
    if len(R):
        M = max(M, float(np.max(np.maximum(np.abs(cx), np.abs(cy)) + R)))
    sigma = SLACK_ULPS * float(np.finfo(float).eps) * M
    return sigma, (R - np.minimum(sigma, 0.5 * R)) ** 2, (R + sigma) ** 2, R < 4.0 * sigma


