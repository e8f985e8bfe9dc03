"""The proof that no path exists: a closed barrier of touching C-space disks and walls.

With R_i = r + r_o,i, B = [r, Xmax - r] x [r, Ymax - r] (closed) and D_i the closed disk of
radius R_i around c_i, the free positions are F = B minus the D_i and the forbidden set is
E = (plane minus B) union the D_i. qI and qG lie in different components of F exactly when
a closed curve inside E winds around them differently, and such a curve can be taken from
the *skeleton* of E (design note, section 1): a node per C-space disk, one node OUT for
everything outside B, an edge i-j when D_i and D_j touch, an edge i-OUT for each wall D_i
reaches. :class:`ContactGraph` builds that graph once per world; its
:meth:`~ContactGraph.barrier` decides a query in one pass over a spanning forest and returns
the separating cycle as a :class:`barrier_certificate.BarrierCertificate` (the proof as an
object, in its own module; re-exported here). :func:`find_barrier` is the one-call form
with the planner's input checks. The swept angles and winding numbers are
:func:`geometry.swept_angle` and :func:`geometry.polygon_winding`.

Predicates (touching, reaching a wall, the side of a segment a point lies on) are exact:
float filters, Fraction arithmetic only near ties (:func:`geometry.within_reach`,
:func:`geometry.exact_sum_sign`). Angles are floats, but only their rounding to whole turns
is used, which the exact side test keeps correct.
"""

from __future__ import annotations

import math
from typing import Any
from collections.abc import Sequence

import numpy as np

from diskplan.complete.certificate import WALLS, BarrierCertificate, chain_polygon, far_point, wall_routes
from diskplan.geometry.grids import grid_index
from diskplan.geometry.index_arrays import expand_ranges, run_sizes, run_starts, sorted_unique
from diskplan.geometry.predicates import exact_sum_sign, polygon_winding, swept_angle, swept_angles, within_reach
from diskplan.world.validation import configuration
from diskplan.world.world import World

__all__ = ["ContactGraph", "find_barrier"]


_TWO_PI = 2.0 * math.pi
#: per wall of WALLS, the sign that turns "reaches" into ">= 0" (column, for broadcasting)
_WALL_SIDE = np.array([[-1.0], [1.0], [-1.0], [1.0]])
#: coordinates beyond this (after dropping disks that miss the box) could overflow differences
_LARGEST_COORDINATE = 1e300


# ------------------------------------------------------------------- the contact graph
class ContactGraph:
    """The graph of touching C-space disks of one world, with everything outside the box as
    one node OUT: the skeleton of the forbidden set, built once, queried per (qI, qG).

    Nodes: the C-space disks that meet the box B (a disk that misses it changes no free
    point and is left out) and OUT. Edges: i-j when |c_i - c_j| <= r_i + r_j + 2r; i-OUT
    once for each wall that D_i reaches (a disk reaching two walls has two parallel
    edges: together they close off a corner). Decided exactly (tangency touches).

    Built in expected O(n) time: all pairs for at most :attr:`ALL_PAIRS_LIMIT` disks, else
    a uniform grid over the box. Only the 2-core matters for cycles (a tree hanging off it
    closes none), so the breadth-first spanning forest, and every query, covers the 2-core
    only.

    Embedding (for the winding numbers): edge i-j is the segment c_i c_j; edge i-OUT via
    wall w is the straight piece from c_i perpendicular to w out to w's far line, then
    along the far lines (:attr:`far_box`) to one hub, the far bottom-left corner. The far
    lines lie outside B at distance M = max(Xmax, Ymax) from the walls; the piece from a
    centre to a far line is in E wherever the centre lies (inside D_i up to the wall,
    outside B beyond it; a centre beyond the far line goes back to it outside B).

    Args:
        world: the robot, its box and the obstacles (:class:`diskplan.world.World`); the
            contacts are those of the planning radius ``world.radius`` (r plus the margin).

    Raises:
        ValueError: the box or a disk that meets it has coordinates beyond 1e300 (the
            angle computations would overflow).

    Attributes:
        obstacle_index: (m,) int array, the caller's index of each node's disk.
        touching, wall_contacts: the contacts (properties, see there).
        far_box: ``(x_low, y_low, x_high, y_high)`` = (-M, -M, Xmax + M, Ymax + M).
    """

    #: at most this many disks: every pair is culled in one vectorised call (else a grid)
    ALL_PAIRS_LIMIT = 64
    #: at most this many obstacles: the box, pair (if all pairs) and wall tests run on
    #: plain floats, cheaper than numpy's per-call cost for so few
    SCALAR_LIMIT = 64
    #: more edges than this: the forest is built and queried with numpy arrays, else with
    #: plain lists and floats (cheaper for small graphs: bug_trap's 105 edges build and
    #: query in 0.34 ms plain, 0.41 ms with numpy)
    VECTOR_QUERY_LIMIT = 120

    def __init__(self, world: World):
        self.world = world
        # R (the planning radius) is the robot's radius in every predicate below.
        X, Y = world.Xmax, world.Ymax
        self.radius, self.Xmax, self.Ymax = world.radius, X, Y
        obstacles = world.obstacles
        self.obstacles = obstacles
        margin = max(X, Y)
        self.far_box = (-margin, -margin, X + margin, Y + margin)
        if not all(math.isfinite(v) and abs(v) <= _LARGEST_COORDINATE for v in self.far_box):
            raise ValueError(f"the barrier constructions need coordinates below {_LARGEST_COORDINATE:g} in magnitude")
        if len(obstacles) <= self.SCALAR_LIMIT:
            # Few disks: plain floats (numpy's per-call cost would dominate), exact
            # predicates only for the near-ties.
            rows = obstacles.tolist()
            index, largest, wall_disk, wall_code = self._scan_disks_scalar(rows)
            self.obstacle_index = np.array(index, dtype=np.int64)
            kept_rows = [rows[k] for k in index]
            kept = None  # the array only where numpy needs it
        else:
            kept_rows = None
            self.obstacle_index = self._disks_meeting_box(obstacles)
            kept = obstacles[self.obstacle_index]
            largest = float(np.abs(kept[:, :2]).max()) if len(kept) else 0.0
        if largest > _LARGEST_COORDINATE:
            raise ValueError(f"the barrier constructions need coordinates below {_LARGEST_COORDINATE:g} in magnitude")
        m = len(self.obstacle_index)
        if kept_rows is not None and m <= self.ALL_PAIRS_LIMIT:
            first, second = self._touching_pairs_scalar(kept_rows)
        else:
            kept = obstacles[self.obstacle_index]
            first, second = self._touching_pairs(kept)
        if kept_rows is None:
            wall_disk, wall_code = self._wall_contacts(kept)
        self._contacts = (first, second, wall_disk, wall_code)  # for the properties below
        # Edges u -> v (the direction of their embedding): the touching pairs, then one
        # edge disk -> OUT (node m) per wall contact; wall code -1 for a pair.
        edges = len(first) + len(wall_disk)
        if edges <= self.VECTOR_QUERY_LIMIT:
            first, second, wall_disk, wall_code = (list(a) if isinstance(a, list) else a.tolist() for a in (first, second, wall_disk, wall_code))
            self._vectorised = False
            self._build_lean(kept_rows if kept_rows is not None else kept.tolist(), first + wall_disk, second + [m] * len(wall_disk), [-1] * len(first) + wall_code)
            return
        first, second, wall_disk, wall_code = (np.asarray(a, dtype=np.int64) for a in (first, second, wall_disk, wall_code))
        edge_u = np.concatenate((first, wall_disk))
        edge_v = np.concatenate((second, np.full(len(wall_disk), m, dtype=np.int64)))
        edge_wall = np.concatenate((np.full(len(first), -1, dtype=np.int64), wall_code))
        self._vectorised = True
        self._build_forest(obstacles[self.obstacle_index], edge_u, edge_v, edge_wall)

    @property
    def touching(self) -> np.ndarray:
        """(k, 2) int array: the pairs (i, j), i < j, of caller's indices that touch."""
        first, second = (np.asarray(a, dtype=np.int64) for a in self._contacts[:2])
        return np.stack((self.obstacle_index[first], self.obstacle_index[second]), axis=1).reshape(-1, 2)

    @property
    def wall_contacts(self) -> list[tuple[int, str]]:
        """(caller's index, wall name) of every disk-wall contact."""
        disk, code = (np.asarray(a, dtype=np.int64) for a in self._contacts[2:])
        return [(int(self.obstacle_index[i]), WALLS[w]) for i, w in zip(disk.tolist(), code.tolist())]

    # ------------------------------------------------------------ construction
    def _disks_meeting_box(self, obstacles: np.ndarray) -> np.ndarray:
        """Indices of the disks that may meet B (kept when unsure: keeping one is harmless)."""
        r, X, Y = self.radius, self.Xmax, self.Ymax
        x, y, radius = obstacles[:, 0], obstacles[:, 1], obstacles[:, 2] + r
        with np.errstate(over="ignore", invalid="ignore"):
            # Distance from the centre to B (0 inside), against R with room for rounding.
            gap = np.hypot(np.maximum(np.abs(x - 0.5 * X) - (0.5 * X - r), 0.0), np.maximum(np.abs(y - 0.5 * Y) - (0.5 * Y - r), 0.0))
            misses = gap > radius + 1e-9 * (radius + np.abs(x) + np.abs(y) + (X + Y))
        return (~misses).nonzero()[0]

    def _touching_pairs(self, kept: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Local index pairs (i < j) of the kept disks that touch in C-space, exactly."""
        m = len(kept)
        if m < 2:
            empty = np.empty(0, dtype=np.int64)
            return empty, empty
        r = self.radius
        if m <= self.ALL_PAIRS_LIMIT:
            # Every pair at once, culled in floats with room for rounding (1e-9, far above
            # it): the exact test below sees only the pairs that may touch.
            x, y, radius = kept[:, 0], kept[:, 1], kept[:, 2] + r
            dx, dy, reach = x[:, None] - x, y[:, None] - y, radius[:, None] + radius
            with np.errstate(over="ignore", invalid="ignore"):
                d2, s2 = dx * dx + dy * dy, reach * reach
                near = d2 <= s2 * (1.0 + 1e-9) + 1e-300
                # Far inside the reach (the same margin): touching, whatever the rounding.
                deep = d2 < np.minimum(s2, 1e300) * (1.0 - 1e-9) - 1e-300
            first, second = near.nonzero()
            upper = first < second  # (np.triu costs more)
            first, second = first[upper], second[upper]
            unsure = (~deep[first, second]).nonzero()[0]
            if not len(unsure):
                return first.astype(np.int64), second.astype(np.int64)
            touch = np.ones(len(first), dtype=bool)
            a, b = first[unsure], second[unsure]
            terms = np.empty((len(unsure), 4))
            terms[:, 0] = kept[a, 2]
            terms[:, 1] = kept[b, 2]
            terms[:, 2:] = r
            touch[unsure] = within_reach(kept[a, :2], kept[b, :2], terms)
            return first[touch].astype(np.int64), second[touch].astype(np.int64)
        else:
            first, second = self._grid_candidates(kept)
        terms = np.empty((len(first), 4))
        terms[:, 0] = kept[first, 2]
        terms[:, 1] = kept[second, 2]
        terms[:, 2:] = r
        touch = within_reach(kept[first, :2], kept[second, :2], terms).nonzero()[0]
        return first[touch].astype(np.int64), second[touch].astype(np.int64)

    def _touching_pairs_scalar(self, kept_rows: list[list[float]]) -> tuple[list[int], list[int]]:
        """:meth:`_touching_pairs` for a few disks as plain floats: a sweep in x finds the
        pairs the all-pairs cull keeps (its own cut has far more room), the pairs far inside
        the reach (1e-9 relative, far above rounding) touch, and the rest go to the exact
        :func:`geometry.within_reach` in one call. Pairs (i < j) in increasing order."""
        r = self.radius
        count = len(kept_rows)
        if count < 2:
            return [], []
        ordered = sorted((x, y, radius + r, k) for k, (x, y, radius) in enumerate(kept_rows))  # by x
        widest = max(reach for _, _, reach, _ in ordered)
        pairs, unsure = [], []
        for position in range(count):
            xi, yi, ri, i = ordered[position]
            # Beyond this x, dx alone exceeds the largest reach: no later disk is near.
            end = xi + (ri + widest) * 1.000001 + 1e-150
            for later in range(position + 1, count):
                xj, yj, rj, j = ordered[later]
                if xj > end:
                    break
                dx, dy, reach = xi - xj, yi - yj, ri + rj
                d2, s2 = dx * dx + dy * dy, reach * reach
                if d2 <= s2 * (1.0 + 1e-9) + 1e-300:
                    pair = (i, j) if i < j else (j, i)
                    pairs.append(pair)
                    if not d2 < min(s2, 1e300) * (1.0 - 1e-9) - 1e-300:
                        unsure.append(pair)
        if unsure:
            a, b = [i for i, _ in unsure], [j for _, j in unsure]
            points = np.array(kept_rows, dtype=float).reshape(-1, 3)
            terms = np.empty((len(unsure), 4))
            terms[:, 0] = points[a, 2]
            terms[:, 1] = points[b, 2]
            terms[:, 2:] = r
            misses = {pair for pair, touch in zip(unsure, within_reach(points[a, :2], points[b, :2], terms).tolist()) if not touch}
            pairs = [pair for pair in pairs if pair not in misses]
        pairs.sort()
        return [i for i, _ in pairs], [j for _, j in pairs]

    def _scan_disks_scalar(self, rows: list[list[float]]) -> tuple[list[int], float, list[int], list[int]]:
        """:meth:`_disks_meeting_box` and :meth:`_wall_contacts` in one pass over rows
        (x, y, r_o) of plain floats: (kept indices, the largest |coordinate| of a kept
        centre outside B (those inside are bounded by the box), local disk index and wall
        code of each contact). Each wall sum is decided in floats where it is far (1e-9 of
        its terms' size, far above rounding) from 0, the rest by
        :func:`geometry.exact_sum_sign`."""
        r, X, Y = self.radius, self.Xmax, self.Ymax
        half_x, half_y, inner_x, inner_y, span = 0.5 * X, 0.5 * Y, 0.5 * X - r, 0.5 * Y - r, X + Y
        kept, largest, contacts, unsure = [], 0.0, [], []

        def near_or_beyond(k: int, code: int, total: float, scale: float, side: float, row: list[float]) -> None:
            # side * total >= 0 is "reaches"; called unless it surely does not.
            if side * total > 1e-9 * scale + 1e-300:
                contacts.append((k, code))
            elif side * total >= -1e-9 * scale - 1e-300:
                unsure.append((k, code, side, row))

        for index, (x, y, radius) in enumerate(rows):
            beyond_x, beyond_y = abs(x - half_x) - inner_x, abs(y - half_y) - inner_y
            if beyond_x > 0.0 or beyond_y > 0.0:  # the centre is outside B: maybe a miss
                gap = math.hypot(max(beyond_x, 0.0), max(beyond_y, 0.0))
                if gap > (radius + r) + 1e-9 * ((radius + r) + abs(x) + abs(y) + span):
                    continue
                largest = max(largest, abs(x), abs(y))
            k = len(kept)
            kept.append(index)
            reach = radius + 2.0 * r
            size_x, size_y = abs(x) + reach, abs(y) + reach
            # Cheap misses first (most disks reach no wall), with one margin for all four.
            if min(x - reach, X - x - reach, y - reach, Y - y - reach) > 1e-9 * (size_x + size_y + span) + 1e-300:
                continue
            near_or_beyond(k, 0, x - reach, size_x, -1.0, [x, -radius, -r, -r, 0.0])
            near_or_beyond(k, 1, x + reach - X, size_x + X, 1.0, [x, radius, r, r, -X])
            near_or_beyond(k, 2, y - reach, size_y, -1.0, [y, -radius, -r, -r, 0.0])
            near_or_beyond(k, 3, y + reach - Y, size_y + Y, 1.0, [y, radius, r, r, -Y])
        if unsure:
            signs = exact_sum_sign(np.array([row for *_, row in unsure])).tolist()
            contacts.extend((k, code) for (k, code, side, _), sign in zip(unsure, signs) if side * sign >= 0)
            contacts.sort()
        return kept, largest, [k for k, _ in contacts], [code for _, code in contacts]

    def _grid_candidates(self, kept: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pairs (i < j) whose C-space bounding boxes share a cell of a uniform grid over B:
        a superset of the touching pairs (touching disks have overlapping boxes, and
        clamping points beyond the grid into its border cells keeps the overlap)."""
        r, X, Y = self.radius, self.Xmax, self.Ymax
        m = len(kept)
        width, height = max(X - 2 * r, 1e-300), max(Y - 2 * r, 1e-300)
        radius = kept[:, 2] + r
        # About one disk per cell, cells no smaller than a typical disk, at most ~9 m cells.
        cell = max(math.sqrt(width * height / m), 2.0 * float(np.median(radius)), width / (4 * m), height / (4 * m))
        nx = max(1, min(4 * m, int(math.ceil(width / cell))))
        ny = max(1, min(4 * m, int(math.ceil(height / cell))))
        reach = radius * (1.0 + 1e-9) + 1e-7 * cell  # absorbs rounding of the cell arithmetic
        x, y = kept[:, 0], kept[:, 1]
        ix0 = grid_index(x - reach, r, cell, nx)
        ix1 = grid_index(x + reach, r, cell, nx)
        iy0 = grid_index(y - reach, r, cell, ny)
        iy1 = grid_index(y + reach, r, cell, ny)
        span_x = ix1 - ix0 + 1
        counts = span_x * (iy1 - iy0 + 1)
        owner, offset = expand_ranges(np.zeros(m, dtype=np.int64), counts)
        cell_id = (iy0[owner] + offset // span_x[owner]) * nx + ix0[owner] + offset % span_x[owner]
        order = np.argsort(cell_id, kind="stable")
        cell_id, owner = cell_id[order], owner[order]
        starts = run_starts(cell_id)
        sizes = run_sizes(starts, len(cell_id))
        run_end = np.repeat(starts + sizes, sizes)
        position = np.arange(len(cell_id))
        # Each registration pairs with the later ones of its cell.
        left, right = expand_ranges(position + 1, run_end - position - 1)
        a, b = owner[left], owner[right]
        keys = sorted_unique(np.minimum(a, b) * m + np.maximum(a, b))
        return keys // m, keys % m

    def _wall_contacts(self, kept: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(local disk index, wall code into WALLS) for every wall each kept disk reaches,
        exactly; sorted by disk, then wall."""
        m = len(kept)
        if m == 0:
            empty = np.empty(0, dtype=np.int64)
            return empty, empty
        r = self.radius
        # Rows left, right, bottom, top: x - r_o - r - r (<= 0 reaches), x + r_o + r + r -
        # Xmax (>= 0 reaches), and alike in y.
        side = _WALL_SIDE
        terms = np.empty((4, m, 5))
        terms[0:2, :, 0] = kept[:, 0]
        terms[2:4, :, 0] = kept[:, 1]
        terms[:, :, 1] = side * kept[:, 2]
        terms[:, :, 2] = terms[:, :, 3] = side * r
        terms[:, :, 4] = [[0.0], [-self.Xmax], [0.0], [-self.Ymax]]
        reaches = exact_sum_sign(terms.reshape(4 * m, 5)).reshape(4, m) * side >= 0
        disk, wall = np.nonzero(reaches.T)
        return disk, wall

    def _build_forest(self, kept: np.ndarray, edge_u: np.ndarray, edge_v: np.ndarray, edge_wall: np.ndarray) -> None:
        """The 2-core, a breadth-first spanning forest of it (rooted at OUT first) and the
        pieces of every core edge's embedding, ready for queries, in numpy arrays (for a
        graph of more than VECTOR_QUERY_LIMIT edges; :meth:`_build_lean` builds the same
        forest in plain lists).

        Sets: ``_core_ids`` (graph node of each forest node: kept disk k, or m for OUT),
        ``_out_local`` (OUT's forest node, -1 if not in the core), ``_edge_u``,
        ``_edge_v``, ``_edge_wall`` (wall name or None) per forest edge, ``_parent``,
        ``_parent_edge``, ``_depth`` per forest node, the non-tree edges and their
        depth sums, and the potentials' steps.
        """
        m = len(kept)
        removed = _peeled_trees(_adjacency(m + 1, edge_u, edge_v)[0])
        # The core, renumbered: nodes 0..count-1 (OUT, if in it, last), its edges u -> v.
        core = ~np.array(removed, dtype=bool)
        in_core = core[edge_u] & core[edge_v]
        local = np.cumsum(core) - 1
        u, v, wall = local[edge_u[in_core]], local[edge_v[in_core]], edge_wall[in_core]
        core_ids = core.nonzero()[0].tolist()
        count, edges = len(core_ids), len(u)
        self._core_ids = core_ids
        self._out_local = count - 1 if count and core_ids[-1] == m else -1
        self._edge_u, self._edge_v = u, v
        self._edge_wall = [WALLS[w] if w >= 0 else None for w in wall.tolist()]
        order = self._breadth_first(*_adjacency(count, u, v), [False] * count, self._out_local)
        # Potentials are set in BFS order: node = parent + sign * (the edge's weight), the
        # sign +1 where the edge runs parent -> node.
        self._step_node = order
        self._step_parent = [self._parent[x] for x in order]
        self._step_edge = np.array([self._parent_edge[x] for x in order], dtype=np.int64)
        self._step_sign = np.where(u[self._step_edge] == np.array(self._step_parent, dtype=np.int64), 1, -1)
        tree = np.zeros(edges, dtype=bool)
        tree[self._step_edge] = True
        self._non_tree = (~tree).nonzero()[0]
        depth = np.array(self._depth, dtype=np.int64)
        self._non_tree_length = depth[u[self._non_tree]] + depth[v[self._non_tree]]
        # Node positions (OUT at the hub) and the straight pieces of each edge's embedding.
        self._node_x = np.append(kept[:, 0], self.far_box[0])[core_ids]
        self._node_y = np.append(kept[:, 1], self.far_box[1])[core_ids]
        self._piece_edge, pieces = self._embedding_pieces(u, v, wall)
        self._piece_ax, self._piece_ay, self._piece_bx, self._piece_by = pieces

    def _build_lean(self, kept: list[list[float]], u: list[int], v: list[int], wall: list[int]) -> None:
        """:meth:`_build_forest` for a small graph in plain lists (``kept``: rows (x, y,
        r_o) of the kept disks); forest nodes are the graph's nodes (the peeled ones stay
        unused) and forest edges its edges."""
        m = len(kept)
        count = m + 1
        if not _has_cycle(count, u, v):
            self._non_tree = []  # barrier() answers None at once; nothing else is read
            return
        neighbours: list[list[int]] = [[] for _ in range(count)]
        incident: list[list[int]] = [[] for _ in range(count)]
        for e, a in enumerate(u):  # u-ends first, then v-ends: the order of _adjacency
            neighbours[a].append(v[e])
            incident[a].append(e)
        for e, b in enumerate(v):
            neighbours[b].append(u[e])
            incident[b].append(e)
        removed = _peeled_trees(neighbours)
        self._core_ids = list(range(count))
        self._out_local = -1 if removed[m] else m
        self._edge_u, self._edge_v = u, v
        self._edge_wall = [WALLS[w] if w >= 0 else None for w in wall]
        order = self._breadth_first(neighbours, incident, removed, self._out_local)
        parent, parent_edge, depth = self._parent, self._parent_edge, self._depth
        tree = [False] * len(u)
        for x in order:
            tree[parent_edge[x]] = True
        core_edges = [e for e in range(len(u)) if not removed[u[e]] and not removed[v[e]]]
        self._non_tree = [e for e in core_edges if not tree[e]]
        self._non_tree_length = [depth[u[e]] + depth[v[e]] for e in self._non_tree]
        self._lean_steps = [(x, parent[x], parent_edge[x], 1 if u[parent_edge[x]] == parent[x] else -1) for x in order]
        hub = (self.far_box[0], self.far_box[1])
        xy = [(x, y) for x, y, _ in kept] + [hub]
        self._lean_nodes = [(x,) + xy[x] for x in range(count) if not removed[x]]
        self._lean_edges = [(e, u[e], v[e], self._lean_embedding(xy[u[e]], xy[v[e]], wall[e])) for e in core_edges]

    def _breadth_first(self, neighbours: list[list[int]], incident: list[list[int]], skip: list[bool], out: int) -> list[int]:
        """Breadth-first forest over the nodes not in ``skip`` (adjacency lists as
        :func:`_adjacency` makes them), roots OUT (if >= 0) then in increasing order: sets
        ``_parent``, ``_parent_edge``, ``_depth``; returns the non-root nodes in visiting
        order."""
        count = len(neighbours)
        parent, parent_edge, depth = [-1] * count, [-1] * count, [0] * count
        seen = list(skip)
        order: list[int] = []
        for root in ([out] if out >= 0 else []) + list(range(count)):
            if seen[root]:
                continue
            seen[root] = True
            queue = [root]
            for x in queue:
                below = depth[x] + 1
                for w, e in zip(neighbours[x], incident[x]):
                    if not seen[w]:
                        seen[w] = True
                        parent[w], parent_edge[w], depth[w] = x, e, below
                        queue.append(w)
            order.extend(queue[1:])
        self._parent, self._parent_edge, self._depth = parent, parent_edge, depth
        return order

    def _lean_embedding(self, a: tuple[float, float], b: tuple[float, float], wall: int) -> list[tuple[float, float, float, float]]:
        """:meth:`_embedding_pieces` of one edge a -> b in plain floats (b is the hub for a
        wall edge), the pieces in the same order."""
        if wall < 0:
            return [a + b]
        x_low, y_low, x_high, y_high = self.far_box
        far = far_point(a[0], a[1], WALLS[wall], self.far_box)
        if wall in (0, 2):  # left, bottom: straight to the hub
            return [a + far, far + b]
        turn = (x_high, y_low) if wall == 1 else (x_low, y_high)
        return [a + far, far + turn, turn + b]

    def _embedding_pieces(self, u: np.ndarray, v: np.ndarray, wall: np.ndarray) -> tuple[np.ndarray, tuple[np.ndarray, ...]]:
        """The straight pieces a -> b of the core edges' embeddings: (edge of each piece,
        (ax, ay, bx, by)).

        A pair u -> v: the segment between the centres. A disk -> OUT via wall w: from the
        centre perpendicular to w to its far line, then along the far lines to the hub,
        the far bottom-left corner (left and bottom lead straight there; right turns at
        the far bottom-right corner, top at the far top-left one).
        """
        x_low, y_low, x_high, y_high = self.far_box
        nx, ny = self._node_x, self._node_y
        pair = (wall < 0).nonzero()[0]
        walled = (wall >= 0).nonzero()[0]
        code = wall[walled]
        cx, cy = nx[u[walled]], ny[u[walled]]
        fx = np.where(code == 0, x_low, np.where(code == 1, x_high, cx))
        fy = np.where(code == 2, y_low, np.where(code == 3, y_high, cy))
        turning = (code == 1) | (code == 3)
        tx = np.where(code == 1, x_high, x_low)  # where the route turns (the hub for left/bottom)
        ty = np.where(code == 3, y_high, y_low)
        turns = walled[turning]
        edge = np.concatenate((pair, walled, walled, turns))
        ax = np.concatenate((nx[u[pair]], cx, fx, tx[turning]))
        ay = np.concatenate((ny[u[pair]], cy, fy, ty[turning]))
        bx = np.concatenate((nx[v[pair]], fx, tx, np.full(len(turns), x_low)))
        by = np.concatenate((ny[v[pair]], fy, ty, np.full(len(turns), y_low)))
        return edge, (ax, ay, bx, by)

    # ------------------------------------------------------------------ queries
    def _wraps(self, px: float, py: float) -> np.ndarray:
        """Per core edge u -> v of the numpy forest: (swept angle of its embedding seen from
        p - (theta_v - theta_u)) / 2 pi, an integer; theta is each node's direction from p.
        The sum over a closed walk is its winding number about p (the thetas telescope)."""
        theta = np.arctan2(self._node_y - py, self._node_x - px)
        swept = swept_angles(self._piece_ax, self._piece_ay, self._piece_bx, self._piece_by, px, py)
        total = np.bincount(self._piece_edge, weights=swept, minlength=len(self._edge_u))
        return np.rint((total - theta[self._edge_v] + theta[self._edge_u]) / _TWO_PI).astype(np.int64)

    def _lean_weights(self, sx: float, sy: float, gx: float, gy: float) -> list[int]:
        """:meth:`_wraps` at the goal minus at the start, for the plain-list forest (one
        pass for both points)."""
        theta_s, theta_g = [0.0] * len(self._core_ids), [0.0] * len(self._core_ids)
        for node, x, y in self._lean_nodes:
            theta_s[node] = math.atan2(y - sy, x - sx)
            theta_g[node] = math.atan2(y - gy, x - gx)
        weights = [0] * len(self._edge_u)  # 0 on the edges outside the core: never read
        for e, u, v, pieces in self._lean_edges:
            total_s = total_g = 0.0
            for ax, ay, bx, by in pieces:
                total_s += swept_angle(ax, ay, bx, by, sx, sy)
                total_g += swept_angle(ax, ay, bx, by, gx, gy)
            weights[e] = round((total_g - theta_g[v] + theta_g[u]) / _TWO_PI) - round((total_s - theta_s[v] + theta_s[u]) / _TWO_PI)
        return weights

    def barrier(self, start: Sequence[float], goal: Sequence[float]) -> BarrierCertificate | None:
        """A closed barrier separating two free positions, or None when none exists (they
        are connected in the free space).

        Args:
            start, goal: (x, y) (further entries ignored), already checked: in the box and
                collision-free (:func:`validation.configuration`).

        Returns:
            A :class:`BarrierCertificate` whose chain is a simple cycle of the graph (a
            non-tree edge and the forest's paths: short, not necessarily shortest), or None.
        """
        if not len(self._non_tree):
            return None  # the graph has no cycle
        sx, sy, gx, gy = float(start[0]), float(start[1]), float(goal[0]), float(goal[1])
        if sx == gx and sy == gy:
            return None
        # The weight of each edge, winding about qG minus winding about qI, summed from the
        # roots along the forest into potentials: a non-tree edge closing a cycle of
        # non-zero weight separates.
        potential = [0] * len(self._core_ids)
        if self._vectorised:
            difference = self._wraps(gx, gy) - self._wraps(sx, sy)
            for node, parent, weight in zip(self._step_node, self._step_parent, (difference[self._step_edge] * self._step_sign).tolist()):
                potential[node] = potential[parent] + weight
            potential = np.array(potential, dtype=np.int64)
            nt = self._non_tree
            closing = (potential[self._edge_u[nt]] + difference[nt] != potential[self._edge_v[nt]]).nonzero()[0]
            if not len(closing):
                return None
            best = int(nt[closing[np.argmin(self._non_tree_length[closing])]])
        else:
            difference = self._lean_weights(sx, sy, gx, gy)
            for node, parent, edge, sign in self._lean_steps:
                potential[node] = potential[parent] + sign * difference[edge]
            best, shortest = -1, -1
            for k, length in zip(self._non_tree, self._non_tree_length):
                if potential[self._edge_u[k]] + difference[k] != potential[self._edge_v[k]] and (best < 0 or length < shortest):
                    best, shortest = k, length
            if best < 0:
                return None
        return self._certificate(best, (sx, sy), (gx, gy))

    def _cycle(self, k: int) -> tuple[list[int], list[int]]:
        """The cycle of non-tree edge k: (nodes, edges), edges[i] joining nodes[i] and
        nodes[i + 1] (cyclically); local core numbering."""
        u, v = int(self._edge_u[k]), int(self._edge_v[k])
        up_u, up_v = [u], [v]
        while self._depth[up_u[-1]] > self._depth[up_v[-1]]:
            up_u.append(self._parent[up_u[-1]])
        while self._depth[up_v[-1]] > self._depth[up_u[-1]]:
            up_v.append(self._parent[up_v[-1]])
        while up_u[-1] != up_v[-1]:
            up_u.append(self._parent[up_u[-1]])
            up_v.append(self._parent[up_v[-1]])
        # lca -> ... -> u (down the tree), edge k, v -> ... -> (child of lca) up the tree.
        nodes = up_u[::-1] + up_v[:-1]
        edges = [self._parent_edge[w] for w in up_u[-2::-1]] + [k] + [self._parent_edge[w] for w in up_v[:-1]]
        return nodes, edges

    def _certificate(self, k: int, start: tuple[float, float], goal: tuple[float, float]) -> BarrierCertificate:
        """The certificate of the separating cycle closed by non-tree edge k."""
        nodes, edges = self._cycle(k)
        items: list[Any] = []
        routes: list[list[str]] = [[]]
        for position, node in enumerate(nodes):
            if node != self._out_local:
                items.append(int(self.obstacle_index[self._core_ids[node]]))
                continue
            entering = self._edge_wall[edges[position - 1]]
            leaving = self._edge_wall[edges[position]]
            items.append(None)  # where the walls go
            routes = wall_routes(entering, leaving)
        best = None
        for route in routes:
            chain = []
            for item in items:
                chain.extend(route if item is None else [item])
            polygon = chain_polygon(chain, self.obstacles, self.far_box)
            winding = (polygon_winding(polygon, *start), polygon_winding(polygon, *goal))
            key = (abs(winding[0]) + abs(winding[1]), len(chain))
            if winding[0] != winding[1] and (best is None or key < best[0]):
                best = (key, chain, winding)
        if best is None:
            raise RuntimeError("barrier: the separating cycle's polygon winds alike around qI and qG (a bug)")
        _, chain, winding = best
        around = "qG" if abs(winding[1]) >= abs(winding[0]) else "qI"
        if winding[0 if around == "qI" else 1] < 0:
            chain = chain[::-1]
            winding = (-winding[0], -winding[1])
        # Walls last: start just after them (they form one run, OUT being visited once).
        walls = [i for i, item in enumerate(chain) if isinstance(item, str)]
        if walls:
            first = next(i for i in range(len(chain)) if isinstance(chain[i - 1], str) and not isinstance(chain[i], str))
        else:
            first = min(range(len(chain)), key=lambda i: chain[i])
        chain = chain[first:] + chain[:first]
        return BarrierCertificate(chain, around, winding, self.far_box, chain_polygon(chain, self.obstacles, self.far_box))


def _adjacency(count: int, u: np.ndarray, v: np.ndarray) -> tuple[list[list[int]], list[list[int]]]:
    """Adjacency lists of an undirected multigraph with edges u[e] - v[e]: for each node
    its neighbours and, in step, the edges to them; the edges where it is u first, each
    group in the order of e (as :meth:`ContactGraph._build_lean` builds them)."""
    ends = np.concatenate((u, v))
    order = np.argsort(ends, kind="stable")
    neighbour = np.concatenate((v, u))[order].tolist()
    incident = (order % max(len(u), 1)).tolist()
    start = np.searchsorted(ends[order], np.arange(count + 1)).tolist()
    return [neighbour[start[x] : start[x + 1]] for x in range(count)], [incident[start[x] : start[x + 1]] for x in range(count)]


def _has_cycle(count: int, u: list[int], v: list[int]) -> bool:
    """Whether the multigraph on nodes 0..count-1 with edges u[e] - v[e] has a cycle (a
    parallel edge counts): union-find, stopping at the first edge that closes one."""
    root = list(range(count))
    for a, b in zip(u, v):
        while root[a] != a:
            root[a] = a = root[root[a]]
        while root[b] != b:
            root[b] = b = root[root[b]]
        if a == b:
            return True
        root[a] = b
    return False


def _peeled_trees(neighbours: list[list[int]]) -> list[bool]:
    """Which nodes are not in the 2-core: peeled off as trees by repeatedly removing nodes of
    degree < 2 (parallel edges count twice). The 2-core holds every cycle."""
    count = len(neighbours)
    degree = [len(slots) for slots in neighbours]
    removed = [False] * count
    stack = [x for x in range(count) if degree[x] <= 1]
    while stack:
        x = stack.pop()
        if removed[x]:
            continue
        removed[x] = True
        for w in neighbours[x]:
            if not removed[w]:
                degree[w] -= 1
                if degree[w] == 1:
                    stack.append(w)
    return removed


# ------------------------------------------------------------------------ one call
def find_barrier(
    robot_radius: float,
    Xmax: float,
    Ymax: float,
    circular_obstacles: Sequence[Any],
    qI: Sequence[float],
    qG: Sequence[float],
    *,
    margin: float = 0.0,
) -> BarrierCertificate | None:
    """The proof that no path exists from qI to qG, or None when a path exists.

    Args:
        robot_radius, Xmax, Ymax: the disk robot's radius and the workspace [0, Xmax] x
            [0, Ymax], as for :class:`midterm.CircularMobileRobotPathPlanning`.
        circular_obstacles: ``(x, y, r)`` tuples or objects with ``.x .y .r``.
        qI, qG: ``(x, y)`` or ``(x, y, theta)``, in the box and collision-free.
        margin: the robot keeps more than this from obstacles (at least this from walls):
            the barrier is that of a robot of radius r + margin.

    Returns:
        A :class:`BarrierCertificate` (a closed chain of obstacles and walls that winds
        around one point differently than around the other) when qI and qG lie in
        different components of the free positions, else None.

    Raises:
        TypeError, ValueError: bad input, with the planner's messages (qI or qG in
            collision names the obstacle).
    """
    world = World(robot_radius, Xmax, Ymax, circular_obstacles, margin=margin)
    start = configuration(qI, "qI", world, world.colliding_obstacle)
    goal = configuration(qG, "qG", world, world.colliding_obstacle)
    return ContactGraph(world).barrier(start, goal)
