"""The proof that no path exists: a closed barrier of touching C-space disks and walls.

With R_i = r + r_o,i, B = [r, Xmax - r] x [r, Ymax - r] (closed) and D_i the closed disk of
radius R_i around c_i, the free positions are F = B minus the D_i and the forbidden set is
E = (plane minus B) union the D_i. qI and qG lie in different components of F exactly when
a closed curve inside E winds around them differently, and such a curve can be taken from
the *skeleton* of E (design note, section 1): a node per C-space disk, one node OUT for
everything outside B, an edge i-j when D_i and D_j touch, an edge i-OUT for each wall D_i
reaches. :class:`ContactGraph` builds that graph once per world; its
:meth:`~ContactGraph.barrier` decides a query in one pass over a spanning forest and returns
the separating cycle as a :class:`BarrierCertificate`. :func:`find_barrier` is the
one-call form with the planner's input checks.

Predicates (touching, reaching a wall, the side of a segment a point lies on) are exact:
float filters, Fraction arithmetic only near ties (:func:`geometry.within_reach`,
:func:`geometry.exact_sum_sign`). Angles are floats, but only their rounding to whole turns
is used, which the exact side test keeps correct.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Sequence

import numpy as np

from geometry import exact_sum_sign, grid_index, within_reach
from index_arrays import expand_ranges, run_sizes, run_starts, sorted_unique
from obstacle import DiskObstacleSet, parse_circular_obstacles
from validation import configuration, workspace

__all__ = ["WALLS", "BarrierCertificate", "ContactGraph", "chain_polygon", "find_barrier"]

#: the walls' names: x = 0, x = Xmax, y = 0, y = Ymax
WALLS = ("left", "right", "bottom", "top")
#: the walls counter-clockwise round the box: a route outside it passes them in this order
_CCW = ("bottom", "right", "top", "left")
_TWO_PI = 2.0 * math.pi
#: per wall of WALLS, the sign that turns "reaches" into ">= 0" (column, for broadcasting)
_WALL_SIDE = np.array([[-1.0], [1.0], [-1.0], [1.0]])
#: relative rounding bound of the float side test (a cross product of two differences)
_SIDE_FILTER = 1e-14
#: coordinates beyond this (after dropping disks that miss the box) could overflow differences
_LARGEST_COORDINATE = 1e300


# ---------------------------------------------------------------------- the certificate
@dataclass(frozen=True)
class BarrierCertificate:
    """A closed chain of obstacles and walls that separates qI from qG: the proof that no
    path exists.

    Attributes:
        chain: obstacle indices (positions in the caller's ``circular_obstacles``, plain
            ints) and wall names (``"left"`` x = 0, ``"right"`` x = Xmax, ``"bottom"``
            y = 0, ``"top"`` y = Ymax), read cyclically (the last item is followed by the
            first). Consecutive obstacles touch in C-space (|c_i - c_j| <= r_i + r_j + 2r);
            an obstacle next to a wall reaches it (left: x_i - r_i <= 2r, right:
            x_i + r_i >= Xmax - 2r, bottom: y_i - r_i <= 2r, top: y_i + r_i >= Ymax - 2r);
            consecutive walls are adjacent sides of the box, joined round the corner between
            them outside the workspace. Walls, if any, come last; no obstacle repeats.
        around: ``"qG"`` or ``"qI"``: the point the chain encloses, i.e. whose winding is
            non-zero. If both windings are non-zero (a chain that crosses itself), the one
            of larger absolute winding, and ``"qG"`` when they are equal and opposite.
        winding: (winding number about qI, winding number about qG) of :attr:`polygon`,
            ints; they differ, and the chain is oriented so that the winding about
            :attr:`around` is positive (counter-clockwise).
        far_box: ``(x_low, y_low, x_high, y_high)``, the far lines beyond the walls:
            x = x_low < 0 beyond the left wall, y = y_low < 0 beyond the bottom,
            x = x_high > Xmax, y = y_high > Ymax.
        polygon: the chain's polygon as a list of (x, y) vertices, closed implicitly
            (:func:`chain_polygon`): each obstacle gives its centre; each wall w gives the
            projection onto w's far line of the obstacle before it (if an obstacle comes
            before), then the far corner between w and the next wall (if a wall comes
            next) or the projection onto w's far line of the next obstacle. A
            construction: it copies centre coordinates and far-line coordinates, so no
            vertex rounds beyond the far lines themselves (``Xmax + M`` and ``Ymax + M``
            round to nearest, M = max(Xmax, Ymax)). It lies in the forbidden set: a
            segment between touching centres lies in the two disks, and the straight
            piece from a centre to its far line lies in the disk up to the wall and
            outside the box beyond it.

    ``str(certificate)`` says it in words, e.g. "obstacles 3, 7, 12 and the left wall form
    a closed barrier around qG".
    """

    chain: list
    around: str
    winding: tuple
    far_box: tuple
    polygon: list

    def __str__(self) -> str:
        obstacles = [str(item) for item in self.chain if not isinstance(item, str)]
        walls: list[str] = []
        for item in self.chain:
            if isinstance(item, str) and item not in walls:
                walls.append(item)
        if len(obstacles) == 1:
            subject = f"obstacle {obstacles[0]}"
        elif walls:
            subject = "obstacles " + ", ".join(obstacles)
        else:
            subject = "obstacles " + ", ".join(obstacles[:-1]) + " and " + obstacles[-1]
        if walls:
            names = walls[0] if len(walls) == 1 else ", ".join(walls[:-1]) + " and " + walls[-1]
            subject += f" and the {names} wall" + ("s" if len(walls) > 1 else "")
        return f"{subject} form a closed barrier around {self.around}"


def _far_point(x: float, y: float, wall: str, far_box: tuple) -> tuple[float, float]:
    """The projection of (x, y) onto the far line beyond ``wall``."""
    x_low, y_low, x_high, y_high = far_box
    if wall == "left":
        return (x_low, y)
    if wall == "right":
        return (x_high, y)
    if wall == "bottom":
        return (x, y_low)
    return (x, y_high)


def _far_corner(first: str, second: str, far_box: tuple) -> tuple[float, float]:
    """The far corner between two adjacent walls."""
    x_low, y_low, x_high, y_high = far_box
    pair = {first, second}
    if len(pair) != 2 or pair in ({"left", "right"}, {"bottom", "top"}):
        raise ValueError(f"walls {first!r} and {second!r} are not adjacent sides of the box")
    x = x_low if "left" in pair else x_high
    y = y_low if "bottom" in pair else y_high
    return (x, y)


def chain_polygon(chain: Sequence[Any], obstacles: np.ndarray, far_box: tuple) -> list[tuple[float, float]]:
    """The polygon of a barrier chain, as :class:`BarrierCertificate` defines it.

    Args:
        chain: obstacle indices and wall names, read cyclically.
        obstacles: (n, 3) array of (x, y, r_o) (:func:`obstacle.parse_circular_obstacles`).
        far_box: ``(x_low, y_low, x_high, y_high)``, the far lines.

    Returns:
        The vertices, a list of (x, y) tuples of floats (the last joins the first).
    """
    def centre(item):
        return float(obstacles[item][0]), float(obstacles[item][1])

    vertices = []
    count = len(chain)
    for k, item in enumerate(chain):
        if not isinstance(item, str):
            vertices.append(centre(item))
            continue
        before, after = chain[k - 1], chain[(k + 1) % count]
        if not isinstance(before, str):
            vertices.append(_far_point(*centre(before), item, far_box))
        if isinstance(after, str):
            vertices.append(_far_corner(item, after, far_box))
        else:
            vertices.append(_far_point(*centre(after), item, far_box))
    return vertices


# --------------------------------------------------------------------- swept angles
def _side_sign(ax: float, ay: float, bx: float, by: float, px: float, py: float) -> int:
    """Sign of (a - p) x (b - p), exactly (Fraction arithmetic)."""
    ux, uy = Fraction(ax) - Fraction(px), Fraction(ay) - Fraction(py)
    vx, vy = Fraction(bx) - Fraction(px), Fraction(by) - Fraction(py)
    cross = ux * vy - uy * vx
    return (cross > 0) - (cross < 0)


def _power_of_two_scaled(x: float, y: float) -> tuple[float, float]:
    """(x, y) times the power of two that brings its larger component into [0.5, 1)."""
    largest = max(abs(x), abs(y))
    if largest == 0.0:
        return x, y
    exponent = math.frexp(largest)[1]
    return math.ldexp(x, -exponent), math.ldexp(y, -exponent)


def _careful_swept_angle(ax: float, ay: float, bx: float, by: float, px: float, py: float) -> float:
    """:func:`_swept_angle` where the float side test is unsure: the two vectors rescaled
    (exactly) so that products neither overflow nor underflow, and for a point nearly on
    the segment, the side decided in Fraction arithmetic."""
    ux, uy = _power_of_two_scaled(ax - px, ay - py)
    vx, vy = _power_of_two_scaled(bx - px, by - py)
    cross = ux * vy - uy * vx
    dot = ux * vx + uy * vy
    angle = math.atan2(cross, dot)
    if abs(cross) > _SIDE_FILTER * (abs(ux * vy) + abs(uy * vx)) + 1e-300 or dot >= 0.0:
        return angle  # the side is sure, or the angle is about 0 whichever it is
    # About +-pi: the side decides which. Exactly on the segment (side 0) means p is not
    # free; any answer will do, pi is taken.
    side = _side_sign(ax, ay, bx, by, px, py)
    return -abs(angle) if side < 0 else abs(angle)


def _swept_angle(ax: float, ay: float, bx: float, by: float, px: float, py: float) -> float:
    """The angle in [-pi, pi] swept by the segment a -> b as seen from p (not on it)."""
    ux, uy, vx, vy = ax - px, ay - py, bx - px, by - py
    cross = ux * vy - uy * vx
    if abs(cross) > _SIDE_FILTER * (abs(ux * vy) + abs(uy * vx)) + 1e-300:
        return math.atan2(cross, ux * vx + uy * vy)
    return _careful_swept_angle(ax, ay, bx, by, px, py)


def _swept_angles(ax: np.ndarray, ay: np.ndarray, bx: np.ndarray, by: np.ndarray, px: float, py: float) -> np.ndarray:
    """:func:`_swept_angle` for arrays of segments (shape (P,)) and one point."""
    ux, uy, vx, vy = ax - px, ay - py, bx - px, by - py
    with np.errstate(over="ignore", invalid="ignore", under="ignore"):
        a, b = ux * vy, uy * vx
        cross = a - b
        angle = np.arctan2(cross, ux * vx + uy * vy)
        sure = np.abs(cross) > _SIDE_FILTER * (np.abs(a) + np.abs(b)) + 1e-300
    unsure = (~sure).nonzero()[0]
    for k in unsure.tolist():
        angle[k] = _careful_swept_angle(float(ax[k]), float(ay[k]), float(bx[k]), float(by[k]), px, py)
    return angle


def _polygon_winding(vertices: Sequence[tuple[float, float]], px: float, py: float) -> int:
    """Winding number of the closed polygon about p (not on it)."""
    total = 0.0
    previous = vertices[-1]
    for vertex in vertices:
        total += _swept_angle(previous[0], previous[1], vertex[0], vertex[1], px, py)
        previous = vertex
    return round(total / _TWO_PI)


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
        robot_radius, Xmax, Ymax: checked values (:func:`validation.workspace`).
        obstacles: (n, 3) float array of (x, y, r_o), r_o > 0 and finite
            (:func:`obstacle.parse_circular_obstacles`); not checked again.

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
    #: more edges than this: the forest is built and queried with numpy arrays, else with
    #: plain lists and floats (cheaper for small graphs)
    VECTOR_QUERY_LIMIT = 40

    def __init__(self, robot_radius: float, Xmax: float, Ymax: float, obstacles: np.ndarray):
        r, X, Y = float(robot_radius), float(Xmax), float(Ymax)
        self.robot_radius, self.Xmax, self.Ymax = r, X, Y
        obstacles = np.asarray(obstacles, dtype=float).reshape(-1, 3)
        self.obstacles = obstacles
        margin = max(X, Y)
        self.far_box = (-margin, -margin, X + margin, Y + margin)
        self.obstacle_index = self._disks_meeting_box(obstacles)
        kept = obstacles[self.obstacle_index]
        if not all(math.isfinite(v) and abs(v) <= _LARGEST_COORDINATE for v in self.far_box) or (
            len(kept) and float(np.abs(kept[:, :2]).max()) > _LARGEST_COORDINATE
        ):
            raise ValueError(f"the barrier constructions need coordinates below {_LARGEST_COORDINATE:g} in magnitude")
        m = len(kept)
        first, second = self._touching_pairs(kept)
        wall_disk, wall_code = self._wall_contacts(kept)
        self._contacts = (first, second, wall_disk, wall_code)  # for the properties below
        # Edges u -> v (the direction of their embedding): the touching pairs, then one
        # edge disk -> OUT (node m) per wall contact; wall code -1 for a pair.
        edge_u = np.concatenate((first, wall_disk))
        edge_v = np.concatenate((second, np.full(len(wall_disk), m, dtype=np.int64)))
        edge_wall = np.concatenate((np.full(len(first), -1, dtype=np.int64), wall_code))
        self._build_forest(kept, edge_u, edge_v, edge_wall)

    @property
    def touching(self) -> np.ndarray:
        """(k, 2) int array: the pairs (i, j), i < j, of caller's indices that touch."""
        first, second = self._contacts[:2]
        return np.stack((self.obstacle_index[first], self.obstacle_index[second]), axis=1).reshape(-1, 2)

    @property
    def wall_contacts(self) -> list[tuple[int, str]]:
        """(caller's index, wall name) of every disk-wall contact."""
        disk, code = self._contacts[2:]
        return [(int(self.obstacle_index[i]), WALLS[w]) for i, w in zip(disk.tolist(), code.tolist())]

    # ------------------------------------------------------------ construction
    def _disks_meeting_box(self, obstacles: np.ndarray) -> np.ndarray:
        """Indices of the disks that may meet B (kept when unsure: keeping one is harmless)."""
        r, X, Y = self.robot_radius, self.Xmax, self.Ymax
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
        r = self.robot_radius
        if m <= self.ALL_PAIRS_LIMIT:
            # Every pair at once, culled in floats with room for rounding (1e-9, far above
            # it): the exact test below sees only the pairs that may touch.
            x, y, radius = kept[:, 0], kept[:, 1], kept[:, 2] + r
            dx, dy, reach = x[:, None] - x, y[:, None] - y, radius[:, None] + radius
            with np.errstate(over="ignore", invalid="ignore"):
                near = dx * dx + dy * dy <= reach * reach * (1.0 + 1e-9) + 1e-300
            first, second = near.nonzero()
            upper = first < second  # (np.triu costs more)
            first, second = first[upper], second[upper]
        else:
            first, second = self._grid_candidates(kept)
        terms = np.empty((len(first), 4))
        terms[:, 0] = kept[first, 2]
        terms[:, 1] = kept[second, 2]
        terms[:, 2:] = r
        touch = within_reach(kept[first, :2], kept[second, :2], terms).nonzero()[0]
        return first[touch].astype(np.int64), second[touch].astype(np.int64)

    def _grid_candidates(self, kept: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pairs (i < j) whose C-space bounding boxes share a cell of a uniform grid over B:
        a superset of the touching pairs (touching disks have overlapping boxes, and
        clamping points beyond the grid into its border cells keeps the overlap)."""
        r, X, Y = self.robot_radius, self.Xmax, self.Ymax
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
        r = self.robot_radius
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
        pieces of every core edge's embedding, ready for queries: plain Python lists for a
        graph of at most VECTOR_QUERY_LIMIT edges, numpy arrays beyond (same forest).

        Sets: ``_core_ids`` (graph node of each forest node: kept disk k, or m for OUT),
        ``_out_local`` (OUT's forest node, -1 if not in the core), ``_edge_u``,
        ``_edge_v``, ``_edge_wall`` (wall name or None) per forest edge, ``_parent``,
        ``_parent_edge``, ``_depth`` per forest node, the non-tree edges and their
        depth sums, and the potentials' steps.
        """
        self._vectorised = len(edge_u) > self.VECTOR_QUERY_LIMIT
        if not self._vectorised:
            self._build_lean(kept, edge_u.tolist(), edge_v.tolist(), edge_wall.tolist())
            return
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

    def _build_lean(self, kept: np.ndarray, u: list[int], v: list[int], wall: list[int]) -> None:
        """:meth:`_build_forest` for a small graph in plain lists; forest nodes are the
        graph's nodes (the peeled ones stay unused) and forest edges its edges."""
        m = len(kept)
        count = m + 1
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
        self._lean_ends = list(zip(u, v))
        hub = (self.far_box[0], self.far_box[1])
        xy = [(float(x), float(y)) for x, y in kept[:, :2].tolist()] + [hub]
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
        far = _far_point(a[0], a[1], WALLS[wall], self.far_box)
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
    def _wraps(self, px: float, py: float) -> np.ndarray | list[int]:
        """Per core edge u -> v: (swept angle of its embedding seen from p - (theta_v -
        theta_u)) / 2 pi, an integer; theta is each node's direction from p. The sum over a
        closed walk is its winding number about p (the thetas telescope)."""
        if self._vectorised:
            theta = np.arctan2(self._node_y - py, self._node_x - px)
            swept = _swept_angles(self._piece_ax, self._piece_ay, self._piece_bx, self._piece_by, px, py)
            total = np.bincount(self._piece_edge, weights=swept, minlength=len(self._edge_u))
            return np.rint((total - theta[self._edge_v] + theta[self._edge_u]) / _TWO_PI).astype(np.int64)
        theta = [0.0] * len(self._core_ids)
        for node, x, y in self._lean_nodes:
            theta[node] = math.atan2(y - py, x - px)
        wraps = [0] * len(self._edge_u)  # 0 on the edges outside the core: never read
        for e, u, v, pieces in self._lean_edges:
            total = 0.0
            for ax, ay, bx, by in pieces:
                total += _swept_angle(ax, ay, bx, by, px, py)
            wraps[e] = round((total - theta[v] + theta[u]) / _TWO_PI)
        return wraps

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
            difference = [g - i for i, g in zip(self._wraps(sx, sy), self._wraps(gx, gy))]
            for node, parent, edge, sign in self._lean_steps:
                potential[node] = potential[parent] + sign * difference[edge]
            best, shortest = -1, -1
            for k, length in zip(self._non_tree, self._non_tree_length):
                u, v = self._lean_ends[k]
                if potential[u] + difference[k] != potential[v] and (best < 0 or length < shortest):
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
            routes = _wall_routes(entering, leaving)
        best = None
        for route in routes:
            chain = []
            for item in items:
                chain.extend(route if item is None else [item])
            polygon = chain_polygon(chain, self.obstacles, self.far_box)
            winding = (_polygon_winding(polygon, *start), _polygon_winding(polygon, *goal))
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


def _wall_routes(entering: str, leaving: str) -> list[list[str]]:
    """The routes round the outside of the box from wall ``entering`` to wall ``leaving``:
    counter-clockwise and clockwise (and straight along the far line for one wall)."""
    forward = list(_CCW)
    backward = forward[::-1]
    routes = []
    for order in (forward, backward):
        start = order.index(entering)
        walk = [entering]
        while True:
            walk.append(order[(start + len(walk)) % 4])
            if walk[-1] == leaving:
                break
        routes.append(walk)
    if entering == leaving:
        routes.insert(0, [entering])
    return routes


# ------------------------------------------------------------------------ one call
def find_barrier(
    robot_radius: float,
    Xmax: float,
    Ymax: float,
    circular_obstacles: Sequence[Any],
    qI: Sequence[float],
    qG: Sequence[float],
) -> BarrierCertificate | None:
    """The proof that no path exists from qI to qG, or None when a path exists.

    Args:
        robot_radius, Xmax, Ymax: the disk robot's radius and the workspace [0, Xmax] x
            [0, Ymax], as for :class:`midterm.CircularMobileRobotPathPlanning`.
        circular_obstacles: ``(x, y, r)`` tuples or objects with ``.x .y .r``.
        qI, qG: ``(x, y)`` or ``(x, y, theta)``, in the box and collision-free.

    Returns:
        A :class:`BarrierCertificate` (a closed chain of obstacles and walls that winds
        around one point differently than around the other) when qI and qG lie in
        different components of the free positions, else None.

    Raises:
        TypeError, ValueError: bad input, with the planner's messages (qI or qG in
            collision names the obstacle).
    """
    r, X, Y = workspace(robot_radius, Xmax, Ymax)
    obstacles = parse_circular_obstacles(circular_obstacles)
    collision = DiskObstacleSet.from_obstacles(obstacles, r, X, Y).colliding_obstacle
    start = configuration(qI, "qI", r, X, Y, obstacles, collision)
    goal = configuration(qG, "qG", r, X, Y, obstacles, collision)
    return ContactGraph(r, X, Y, obstacles).barrier(start, goal)
