"""Two disk robots on a grid: coordinated planning with continuous collision checks.

Two disk robots b_1 and b_2 of radius r share the workspace [0, Xmax] x [0, Ymax]
among disk obstacles (x_o, y_o, r_o). They must reach their goals without touching an
obstacle, the walls or each other at any moment of the motion, not only at grid points.

- C_2 = R^2 x R^2, a joint configuration (x_1, y_1, x_2, y_2).
- C_free,2: both positions in [r, Xmax - r] x [r, Ymax - r], each more than r + r_o from
  every obstacle centre, and (x_1 - x_2)^2 + (y_1 - y_2)^2 > 4 r^2.
- Grid W = {(i dx, j dy)} inside the workspace; the state space X is the joint grid
  states in C_free,2. Each robot moves by one of U = {(0, dy), (0, -dy), (-dx, 0),
  (dx, 0)} (and (0, 0) with ``allow_wait=True``, but not both robots at once), so a
  joint action is one move per robot: 16 joint actions, 24 with waiting. f adds the
  moves; U(x) keeps the joint actions whose result is in X and whose motion is free:
  each robot's segment is farther than r + r_o from every obstacle centre (D_pls), and
  the two robots stay apart: ``check="segments"`` demands that the two segments are
  farther than 2r apart (D_lsls > 2r, sufficient whatever the timing), ``check="timed"``
  that min over t in [0, 1] of |p_1(t) - p_2(t)| > 2r for simultaneous constant-speed
  moves (exact for that timing; admits more plans). The box is convex, so the walls
  need only the endpoints.

Example::

    from multirobot import TwoRobotGridPlanning
    planner = TwoRobotGridPlanning(0.4, 6, 4, [(3.0, 2.0, 0.5)], 1.0, 1.0)
    plan = planner.plan((1, 1), (5, 3), (5, 3), (1, 1))   # swap the two robots
    # plan[k] = (x1, y1, x2, y2) floats; planner.last_result.expanded, .seconds, ...

Geometry comes from :mod:`geometry` (``point_segment_distance``,
``segment_segment_distance``, ``timed_min_distance``), the search frontier from the
project's ``queue.py`` through ``graph.frontiers``. Pictures of a plan (figures, the
GIF) and ``main.py --two-robots`` are in :mod:`draw_two_robots`; their names are
importable from here too, loaded on first use.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from decimal import Decimal
from typing import Any
from collections.abc import Sequence

import numpy as np

from diskplan.geometry.kernels import point_segment_distance, segment_segment_distance, timed_min_distance
from diskplan.graphs.frontiers import QueueAstar, QueueBFS
from diskplan.world.obstacles import parse_circular_obstacles
from diskplan.world.validation import finite_number, workspace

__all__ = ["MAX_GRID_POINTS", "CHECKS", "SEARCHES", "TwoRobotResult", "TwoRobotGridPlanning", "format_joint_plan", "TwoRobotExample", "cooperative_example_obstacles", "COOPERATIVE_EXAMPLE"]


#: the single-robot moves U in the issue's order, then the wait; as grid steps (di, dj)
_MOVE_STEPS = ((0, 1), (0, -1), (-1, 0), (1, 0), (0, 0))
_WAIT = 4
#: codes of the robot-robot table: the joint action is allowed, forbidden, or too close
#: to the threshold 2r to decide from grid offsets (then decided on the real coordinates)
_FREE, _CONFLICT, _BORDERLINE = 0, 1, 2
#: largest grid (points per robot) a planner accepts; the joint space is its square
MAX_GRID_POINTS = 1_000_000
#: windows of at most this many grid offsets are tabulated up front, larger ones lazily
_TABULATE_LIMIT = 20_000
#: the robot-robot checks (``check=``) and the searches (``search=``) a planner offers
CHECKS = ("segments", "timed")
SEARCHES = ("astar", "bfs")


def _grid_coordinates(step: float, count: int) -> list[float]:
    """Coordinates k * step for k < count, computed in decimal from step's shortest repr,
    so that a 0.1 grid has the coordinate 0.7 (what users type), not 0.7000000000000001."""
    decimal_step = Decimal(repr(step))
    return [float(decimal_step * k) for k in range(count)]


@dataclass
class TwoRobotResult:
    """What one :meth:`TwoRobotGridPlanning.plan` call did.

    Attributes:
        solved: whether a plan was found.
        reason: a sentence: how many steps, or why there is no plan.
        expanded: joint states taken off the frontier and expanded (the goal is not counted).
        generated: joint states inserted into the frontier (the start included).
        seconds: wall-clock time of the call (the search; precomputation happens in __init__).
        steps: joint actions in the plan (None when unsolved).
        search: ``"astar"`` or ``"bfs"``.
        check: ``"segments"`` or ``"timed"``.
        allow_wait: whether a robot could stay put.
    """

    solved: bool
    reason: str
    expanded: int
    generated: int
    seconds: float
    steps: int | None
    search: str
    check: str
    allow_wait: bool


class TwoRobotGridPlanning:
    """Fewest-step joint plans for two disk robots of radius r on a grid.

    Args:
        robot_radius: r >= 0, both robots' radius (a length).
        Xmax, Ymax: the workspace [0, Xmax] x [0, Ymax]; each must exceed 2r.
        circular_obstacles: ``(x, y, r_o)`` tuples/lists or objects with ``.x .y .r``.
        dx, dy: grid spacing (> 0); the grid points are (i dx, j dy) in the workspace.
        allow_wait: whether one robot may stay put, (0, 0), while the other moves.
        check: ``"segments"`` (D_lsls > 2r, the default) or ``"timed"`` (min over t of
            |p_1(t) - p_2(t)| > 2r for simultaneous constant-speed moves).
        search: ``"astar"`` (the default; heuristic: the larger of the two robots' grid
            distances |di| + |dj| to their goals, admissible and consistent also with
            waiting) or ``"bfs"``. Both return fewest-step plans.
        max_expansions: stop a search after this many expansions (None: no limit; the
            joint space is finite, so the search always ends).

    Raises:
        TypeError, ValueError: for bad input, naming what is wrong.

    What depends on one robot only (free grid points, obstacle-free single moves) is
    computed once here, vectorised over the obstacles, and so are the robot-robot verdicts
    of every pair of moves at every grid offset where the robots can come within 2r (for
    a robot wide against the grid, offset by offset when the search first meets it). A
    search step then only looks up tables; joint states are integers c1 * cells + c2.

    Attributes:
        nx, ny: grid points along x and y; xs, ys: their coordinates (lists of floats).
        free: (nx * ny,) bool, where one robot alone is collision-free (index i * ny + j).
        joint_actions: the 16 (or 24) joint actions. last_result: see :meth:`plan`.
    """

    def __init__(
        self,
        robot_radius: float,
        Xmax: float,
        Ymax: float,
        circular_obstacles: Sequence[Any],
        dx: float,
        dy: float,
        *,
        allow_wait: bool = False,
        check: str = "segments",
        search: str = "astar",
        max_expansions: int | None = None,
    ):
        self.robot_radius, self.Xmax, self.Ymax = workspace(robot_radius, Xmax, Ymax)
        self.obstacles = parse_circular_obstacles(circular_obstacles)
        self.dx = finite_number(dx, "dx")
        self.dy = finite_number(dy, "dy")
        for name, value in (("dx", self.dx), ("dy", self.dy)):
            if value <= 0:
                raise ValueError(f"{name} must be positive, got {value!r}")
        if not isinstance(allow_wait, (bool, np.bool_)):
            raise TypeError(f"allow_wait must be True or False, got {allow_wait!r}")
        self.allow_wait = bool(allow_wait)
        if not isinstance(check, str) or check not in CHECKS:
            raise ValueError(f"check must be 'segments' or 'timed', got {check!r}")
        self.check = check
        if not isinstance(search, str) or search.lower() not in SEARCHES:
            raise ValueError(f"search must be 'astar' or 'bfs', got {search!r}")
        self.search = search.lower()
        if max_expansions is not None:
            if isinstance(max_expansions, bool) or not isinstance(max_expansions, (int, np.integer)):
                raise TypeError(f"max_expansions must be an int or None, got {max_expansions!r}")
            if max_expansions < 1:
                raise ValueError(f"max_expansions must be at least 1, got {max_expansions!r}")
            max_expansions = int(max_expansions)
        self.max_expansions = max_expansions

        # Grid points (i dx, j dy) with 0 <= i dx <= Xmax; the small slack admits Xmax itself
        # when Xmax / dx rounds just below an integer.
        self.nx = int(math.floor(self.Xmax / self.dx * (1 + 1e-12))) + 1
        self.ny = int(math.floor(self.Ymax / self.dy * (1 + 1e-12))) + 1
        if self.nx * self.ny > MAX_GRID_POINTS:
            raise ValueError(
                f"dx = {self.dx:g}, dy = {self.dy:g} give a grid of {self.nx} x {self.ny} = {self.nx * self.ny} points, "
                f"more than {MAX_GRID_POINTS}: choose a coarser grid"
            )
        self.xs = _grid_coordinates(self.dx, self.nx)
        self.ys = _grid_coordinates(self.dy, self.ny)
        while self.xs and self.xs[-1] > self.Xmax:
            self.xs.pop()
        while self.ys and self.ys[-1] > self.Ymax:
            self.ys.pop()
        self.nx, self.ny = len(self.xs), len(self.ys)
        self.last_result: TwoRobotResult | None = None
        self._precompute_single_robot()
        self._precompute_robot_robot()

    # ------------------------------------------------------------ precomputation
    def _cell(self, i: int, j: int) -> int:
        """Integer id of grid point (i, j)."""
        return i * self.ny + j

    def _precompute_single_robot(self) -> None:
        """Free grid points and obstacle-free single moves, vectorised.

        Each obstacle is tested only against the grid points and moves in the box around it
        that can come within r + r_o, a slice of the (nx, ny) arrays, so the cost grows with
        the obstacles' areas, not with obstacles times grid points.
        """
        r = self.robot_radius
        nx, ny = self.nx, self.ny
        xs = np.asarray(self.xs)[:, None]  # (nx, 1)
        ys = np.asarray(self.ys)[None, :]  # (1, ny)
        free = ((xs >= r) & (xs <= self.Xmax - r)) & ((ys >= r) & (ys <= self.Ymax - r))  # (nx, ny)
        boxes = []
        for ox, oy, orad in self.obstacles.tolist():
            reach = r + orad  # the C-space obstacle's radius
            # Index ranges with a grid unit of slack each side (rounding never matters).
            i0, i1 = max(0, math.floor((ox - reach) / self.dx) - 1), min(nx, math.floor((ox + reach) / self.dx) + 2)
            j0, j1 = max(0, math.floor((oy - reach) / self.dy) - 1), min(ny, math.floor((oy + reach) / self.dy) + 2)
            if i0 >= i1 or j0 >= j1:
                continue
            boxes.append((ox, oy, reach, i0, i1, j0, j1))
            free[i0:i1, j0:j1] &= (xs[i0:i1] - ox) ** 2 + (ys[:, j0:j1] - oy) ** 2 > reach**2
        # Moves up, (i, j) -> (i, j + 1), and right, (i, j) -> (i + 1, j), between free points;
        # down and left are the same segments walked backwards. A move near an obstacle must
        # keep D_pls > r + r_o; its source lies in the obstacle's box widened by one unit.
        up = free[:, :-1] & free[:, 1:]  # (nx, ny - 1)
        right = free[:-1, :] & free[1:, :]  # (nx - 1, ny)
        for ox, oy, reach, i0, i1, j0, j1 in boxes:
            centre = np.array([ox, oy])
            ju0, iu1 = max(0, j0 - 1), min(nx - 1, i1)
            for ok, (p0, p1, q0, q1), (di, dj) in (
                (up, (i0, i1, ju0, min(ny - 1, j1)), (0, 1)),
                (right, (max(0, i0 - 1), iu1, j0, j1), (1, 0)),
            ):
                if p0 >= p1 or q0 >= q1 or not ok[p0:p1, q0:q1].any():
                    continue
                a = np.stack(np.broadcast_arrays(xs[p0:p1], ys[:, q0:q1]), axis=-1)
                b = np.stack(np.broadcast_arrays(xs[p0 + di : p1 + di], ys[:, q0 + dj : q1 + dj]), axis=-1)
                ok[p0:p1, q0:q1] &= point_segment_distance(centre, a, b) > reach
        cells = np.arange(nx * ny).reshape(nx, ny)  # cell c = i * ny + j
        targets = np.full((nx, ny, 5), -1, dtype=np.int64)  # the cell reached by each move, or -1
        targets[:, :-1, 0] = np.where(up, cells[:, :-1] + 1, -1)
        targets[:, 1:, 1] = np.where(up, cells[:, 1:] - 1, -1)
        targets[1:, :, 2] = np.where(right, cells[1:, :] - ny, -1)
        targets[:-1, :, 3] = np.where(right, cells[:-1, :] + ny, -1)
        if self.allow_wait:
            targets[:, :, _WAIT] = np.where(free, cells, -1)
        self.free = free.ravel()  # (cells,) bool
        self._targets = targets.reshape(nx * ny, 5)
        xx, yy = np.broadcast_arrays(xs, ys)
        self._points = np.column_stack((xx.ravel(), yy.ravel()))  # (cells, 2)
        # Per cell, the allowed (action, target) pairs as Python tuples for the search loop,
        # built when the search first meets the cell (most cells of a big grid never are).
        self._moves: list[tuple[tuple[int, int], ...] | None] = [None] * (nx * ny)
        self._moves_no_wait: list[tuple[tuple[int, int], ...] | None] = [None] * (nx * ny)

    def _cell_moves(self, c: int) -> tuple[tuple[int, int], ...]:
        """The allowed (action, target) pairs of one robot at cell c (and, without the wait, stored too)."""
        row = self._targets[c].tolist()
        moves = tuple((a, t) for a, t in enumerate(row) if t >= 0)
        self._moves[c] = moves
        self._moves_no_wait[c] = tuple((a, t) for a, t in moves if a != _WAIT)
        return moves

    def _precompute_robot_robot(self) -> None:
        """Robot-robot verdicts of every pair of moves at every grid offset that can matter.

        During a step each robot's x stays within dx of where it started, so two robots
        whose x differ by more than 2r + 2 dx at the start (or whose y differ by more than
        2r + 2 dy) stay more than 2r apart: only offsets (di, dj) in a window need a
        verdict. Small windows are tabulated here, large ones (a robot wide against the
        grid) offset by offset when first met; see :meth:`_offset_codes`.
        """
        r2 = 2.0 * self.robot_radius
        # One extra grid unit beyond the bound, so rounding can never matter at the border.
        self._window_i = min(self.nx - 1, int(r2 / self.dx) + 3)
        self._window_j = min(self.ny - 1, int(r2 / self.dy) + 3)
        self._margin = 1e-9 * max(self.Xmax, self.Ymax, self.dx, self.dy)
        self._steps = np.array(_MOVE_STEPS, dtype=float) * (self.dx, self.dy)  # (5, 2)
        self._conflicts: dict[tuple[int, int], tuple[int, ...]] = {}
        self._exact_cache: dict[tuple[int, int, int, int], bool] = {}
        if (2 * self._window_i + 1) * (2 * self._window_j + 1) <= _TABULATE_LIMIT:
            di, dj = np.meshgrid(
                np.arange(-self._window_i, self._window_i + 1), np.arange(-self._window_j, self._window_j + 1), indexing="ij"
            )
            self._tabulate(di.ravel(), dj.ravel())

    def _tabulate(self, di: np.ndarray, dj: np.ndarray) -> None:
        """Verdicts for the 25 move pairs at grid offsets (di, dj), shape (m,), into the table.

        Each verdict is decided on the offsets (di dx, dj dy); where the distance lies
        within a tiny margin of 2r (rounding could then differ from the real coordinates)
        it is marked borderline and decided in the search on the real coordinates
        (:meth:`_robots_apart`), so the verdict is always that of the real floats.
        """
        r2 = 2.0 * self.robot_radius
        steps = self._steps
        # Broadcast shape (offsets, move of robot 1, move of robot 2, 2); robot 1 starts at 0.
        a1 = np.zeros((1, 1, 1, 2))
        b1 = steps[None, :, None, :]
        a2 = np.stack((di * self.dx, dj * self.dy), axis=-1)[:, None, None, :].astype(float)
        b2 = a2 + steps[None, None, :, :]
        end_gap = np.hypot(b1[..., 0] - b2[..., 0], b1[..., 1] - b2[..., 1])
        if self.check == "segments":
            motion_gap = segment_segment_distance(a1, b1, a2, b2)
        else:
            motion_gap = timed_min_distance(a1, b1, a2, b2)
        gap = np.minimum(end_gap, motion_gap)
        codes = np.where(gap > r2 + self._margin, _FREE, np.where(gap < r2 - self._margin, _CONFLICT, _BORDERLINE))
        codes[:, _WAIT, _WAIT] = _CONFLICT  # both robots never wait at once
        for p, q, row in zip(di.tolist(), dj.tolist(), codes.reshape(len(di), 25).tolist()):
            self._conflicts[(p, q)] = tuple(row)

    def _offset_codes(self, di: int, dj: int) -> tuple[int, ...]:
        """The 25 verdicts (index 5 a1 + a2) at grid offset (di, dj) inside the window, cached."""
        codes = self._conflicts.get((di, dj))
        if codes is None:
            self._tabulate(np.array([di]), np.array([dj]))
            codes = self._conflicts[(di, dj)]
        return codes

    def _robots_apart(self, c1: int, a1: int, c2: int, a2: int) -> bool:
        """Robot-robot condition of one joint action on the real coordinates (borderline cases)."""
        key = (c1, a1, c2, a2)
        cached = self._exact_cache.get(key)
        if cached is not None:
            return cached
        p1a, p1b = self._points[c1], self._points[self._targets[c1, a1]]
        p2a, p2b = self._points[c2], self._points[self._targets[c2, a2]]
        r2 = 2.0 * self.robot_radius
        end = p1b - p2b
        ok = bool(end[0] ** 2 + end[1] ** 2 > r2 * r2)
        if ok:
            if self.check == "segments":
                ok = bool(segment_segment_distance(p1a, p1b, p2a, p2b) > r2)
            else:
                ok = bool(timed_min_distance(p1a, p1b, p2a, p2b) > r2)
        self._exact_cache[key] = ok
        return ok

    # ------------------------------------------------------------------ queries
    @property
    def joint_actions(self) -> list[tuple[tuple[float, float], tuple[float, float]]]:
        """The joint actions ((ux1, uy1), (ux2, uy2)): 16, or 24 with waiting."""
        count = 5 if self.allow_wait else 4
        singles = [(float(si * self.dx), float(sj * self.dy)) for si, sj in _MOVE_STEPS[:count]]
        return [(u1, u2) for u1 in singles for u2 in singles if not (u1 == (0.0, 0.0) and u2 == (0.0, 0.0))]

    def free_grid_points(self) -> np.ndarray:
        """The grid points where one robot alone is collision-free, shape (k, 2)."""
        return self._points[self.free].copy()

    def _grid_point(self, q: Any, name: str) -> int:
        """Validate one start/goal (x, y): in the box, on the grid, clear of obstacles; its cell id."""
        if isinstance(q, (str, bytes)) or not hasattr(q, "__len__"):
            raise TypeError(f"{name} must be an (x, y) grid point, got {q!r}")
        if len(q) not in (2, 3):
            raise ValueError(f"{name} must be (x, y) (or (x, y, theta), theta ignored), got {len(q)} entries: {q!r}")
        x, y = (finite_number(v, f"{name}[{k}]") for k, v in enumerate(q[:2]))
        r = self.robot_radius
        indices = []
        for axis, value, size, step, coords in (("x", x, self.Xmax, self.dx, self.xs), ("y", y, self.Ymax, self.dy, self.ys)):
            if not r <= value <= size - r:
                raise ValueError(
                    f"{name} {axis} = {value:g} is outside [{r:g}, {size - r:g}]: a robot of radius {r:g} "
                    f"centred there would leave the workspace [0, {size:g}]"
                )
            k = int(round(value / step))
            if not (0 <= k < len(coords)) or abs(value - coords[k]) > 1e-9 * step:
                raise ValueError(f"{name} {axis} = {value!r} is off the grid: not a multiple of d{axis} = {step:g}")
            if not r <= coords[k] <= size - r:  # the grid point itself, a rounding away
                raise ValueError(f"{name} {axis}: the grid point {coords[k]!r} is outside [{r!r}, {size - r!r}]")
            indices.append(k)
        cell = self._cell(*indices)
        if not self.free[cell]:
            px, py = self._points[cell]
            offsets_sq = (px - self.obstacles[:, 0]) ** 2 + (py - self.obstacles[:, 1]) ** 2
            k = int(np.argmax(offsets_sq <= (r + self.obstacles[:, 2]) ** 2))  # the rule of self.free
            distances = np.sqrt(offsets_sq)
            ox, oy, orad = self.obstacles[k]
            raise ValueError(
                f"{name} = ({px:g}, {py:g}) is in collision with obstacle {k} (x={ox:g}, y={oy:g}, r={orad:g}): "
                f"the centre is {distances[k]:g} from it, not more than r + r_o = {r + orad:g}"
            )
        return cell

    def _check_apart(self, c1: int, c2: int, name_1: str, name_2: str) -> None:
        """ValueError if the two robots at cells c1, c2 touch or overlap."""
        (x1, y1), (x2, y2) = self._points[c1], self._points[c2]
        r2 = 2.0 * self.robot_radius
        if not (x1 - x2) ** 2 + (y1 - y2) ** 2 > r2 * r2:
            raise ValueError(
                f"{name_1} = ({x1:g}, {y1:g}) and {name_2} = ({x2:g}, {y2:g}) put the robots "
                f"{math.hypot(x1 - x2, y1 - y2):g} apart, not more than 2r = {r2:g}: they overlap or touch"
            )

    # ----------------------------------------------------------------- planning
    def plan(
        self, start_1: Sequence[float], goal_1: Sequence[float], start_2: Sequence[float], goal_2: Sequence[float]
    ) -> list[tuple[float, float, float, float]]:
        """A fewest-step joint plan from (start_1, start_2) to (goal_1, goal_2).

        Args:
            start_1, goal_1, start_2, goal_2: grid points ``(x, y)`` of robot 1 and robot 2
                (a point within 1e-9 dx of a grid point is that grid point).

        Returns:
            The joint states ``(x1, y1, x2, y2)`` (plain floats, the grid's coordinates)
            from the start to the goal, consecutive states one allowed joint action apart;
            a single state if the starts are the goals. No plan: ``[]``. Either way
            ``last_result`` (a :class:`TwoRobotResult`) says what happened.

        Raises:
            TypeError, ValueError: a start or goal malformed, outside the box, off the grid,
                in collision (the obstacle is named), or the robots overlapping.
        """
        s1 = self._grid_point(start_1, "start_1")
        g1 = self._grid_point(goal_1, "goal_1")
        s2 = self._grid_point(start_2, "start_2")
        g2 = self._grid_point(goal_2, "goal_2")
        self._check_apart(s1, s2, "start_1", "start_2")
        self._check_apart(g1, g2, "goal_1", "goal_2")
        began = time.perf_counter()
        cells = self.nx * self.ny
        start, goal = s1 * cells + s2, g1 * cells + g2

        def finish(solved: bool, reason: str, expanded: int, generated: int, steps: int | None) -> None:
            self.last_result = TwoRobotResult(
                solved, reason, expanded, generated, time.perf_counter() - began, steps, self.search, self.check, self.allow_wait
            )

        (i1, j1), (k1, l1) = divmod(s1, self.ny), divmod(g1, self.ny)
        (i2, j2), (k2, l2) = divmod(s2, self.ny), divmod(g2, self.ny)
        if not self.allow_wait and (i1 + j1 + i2 + j2 - k1 - l1 - k2 - l2) % 2:
            # Every joint step changes i1 + j1 and i2 + j2 by one each, so the parity of
            # their sum never changes: no plan, proved without searching.
            finish(False, "no plan: without waiting the parity of i1 + j1 + i2 + j2 never changes, and start and goal differ in it", 0, 0, None)
            return []
        outcome, expanded, frontier = self._search(start, goal, g1, g2)
        if outcome != "found":
            reason = (
                f"expansion limit: no plan after {expanded} expanded states"
                if outcome == "limit"
                else f"no plan: all {len(frontier.parents)} joint states reachable from the start were searched"
            )
            finish(False, reason, expanded, len(frontier.parents), None)
            return []
        states = frontier.get_path(goal)
        xs, ys = self.xs, self.ys
        plan = []
        for s in states:
            c1, c2 = divmod(s, cells)
            (p, q), (u, v) = divmod(c1, self.ny), divmod(c2, self.ny)
            plan.append((xs[p], ys[q], xs[u], ys[v]))
        finish(True, f"solved: {len(plan) - 1} joint steps", expanded, len(frontier.parents), len(plan) - 1)
        return plan

    def _search(self, start: int, goal: int, g1: int, g2: int):
        """BFS or A* over joint states s = c1 * cells + c2.

        Returns ``(outcome, expanded, frontier)``, outcome ``"found"``, ``"exhausted"`` (every
        reachable joint state searched) or ``"limit"`` (``max_expansions`` reached)."""
        ny = self.ny
        cells = self.nx * ny
        if self.search == "astar":
            # Each robot's grid distance |di| + |dj| to its goal, per cell, as Python ints.
            i, j = np.divmod(np.arange(cells), ny)
            (gi1, gj1), (gi2, gj2) = divmod(g1, ny), divmod(g2, ny)
            h1 = (np.abs(i - gi1) + np.abs(j - gj1)).tolist()
            h2 = (np.abs(i - gi2) + np.abs(j - gj2)).tolist()
            frontier = QueueAstar(lambda s: max(h1[s // cells], h2[s % cells]))
        else:
            frontier = QueueBFS()
        frontier.insert(start, None, 0)
        moves, moves_no_wait, cell_moves = self._moves, self._moves_no_wait, self._cell_moves
        conflicts, offset_codes = self._conflicts, self._offset_codes
        window_i, window_j = self._window_i, self._window_j
        robots_apart = self._robots_apart
        costs = frontier.costs
        insert, pop = frontier.insert, frontier.pop
        limit = self.max_expansions if self.max_expansions is not None else -1
        expanded = 0
        while True:
            try:
                s = pop()
            except IndexError:
                return "exhausted", expanded, frontier
            if s == goal:
                return "found", expanded, frontier
            if expanded == limit:
                return "limit", expanded, frontier
            expanded += 1
            cost = costs[s] + 1
            c1, c2 = divmod(s, cells)
            first = moves[c1] or cell_moves(c1)
            second_all = moves[c2] or cell_moves(c2)
            second_no_wait = moves_no_wait[c2]
            i1, j1 = divmod(c1, ny)
            i2, j2 = divmod(c2, ny)
            di, dj = i2 - i1, j2 - j1
            if -window_i <= di <= window_i and -window_j <= dj <= window_j:
                codes = conflicts.get((di, dj)) or offset_codes(di, dj)
            else:
                codes = None  # far apart: every pair of moves keeps the robots apart
            for a1, t1 in first:
                base = t1 * cells
                second = second_no_wait if a1 == _WAIT else second_all
                if codes is None:
                    for _a2, t2 in second:
                        insert(base + t2, s, cost)
                    continue
                row = a1 * 5
                for a2, t2 in second:
                    code = codes[row + a2]
                    if code == _FREE or (code == _BORDERLINE and robots_apart(c1, a1, c2, a2)):
                        insert(base + t2, s, cost)


def format_joint_plan(plan: Sequence[Sequence[float]]) -> str:
    """One line per joint state: ``k: (x1, y1) (x2, y2)``, floats in round-trip precision."""
    return "\n".join(f"{k:3d}: ({x1!r}, {y1!r}) ({x2!r}, {y2!r})" for k, (x1, y1, x2, y2) in enumerate(plan))


# ---------------------------------------------------------------- the example
@dataclass(frozen=True)
class TwoRobotExample:
    """A two-robot problem: workspace, obstacles, grid, starts and goals."""

    name: str
    robot_radius: float
    Xmax: float
    Ymax: float
    obstacles: tuple[tuple[float, float, float], ...]
    dx: float
    dy: float
    start_1: tuple[float, float]
    goal_1: tuple[float, float]
    start_2: tuple[float, float]
    goal_2: tuple[float, float]

    def planner(self, **options: Any) -> TwoRobotGridPlanning:
        """A :class:`TwoRobotGridPlanning` for this example (options: allow_wait, check, search, ...)."""
        return TwoRobotGridPlanning(self.robot_radius, self.Xmax, self.Ymax, list(self.obstacles), self.dx, self.dy, **options)


def cooperative_example_obstacles() -> list[tuple[float, float, float]]:
    """Obstacles of the cooperative example on the 30 x 30 grid of points 1..30 (dx = dy = 1).

    A band x in [10, 21] is solid except a one-point-wide corridor at y = 15 and a side
    pocket two points deep at x = 15, y = 16..17; a few disks stand in the two rooms.
    """
    obstacles: list[tuple[float, float, float]] = []
    # Walls of the corridor: overlapping disks centred between grid rows, so the corridor
    # row stays free and the rows next to it are blocked.
    for x in range(10, 22):
        obstacles.append((x + 0.0, 13.8, 0.6))
        if x not in (14, 15, 16):
            obstacles.append((x + 0.0, 16.2, 0.6))
    # The pocket's walls and end.
    for y in (16.6, 17.6):
        obstacles.append((13.8, y, 0.6))
        obstacles.append((16.2, y, 0.6))
    obstacles.append((15.0, 18.6, 0.55))
    # Solid masses filling the band above and below the corridor (the upper ones leave
    # room for the pocket).
    for cx, cy, rad in ((12.0, 9.4, 4.4), (19.5, 9.4, 4.4), (15.75, 6.5, 4.0), (12.0, 3.0, 3.3), (19.5, 3.0, 3.3),
                        (15.75, 1.5, 2.5), (11.6, 21.2, 4.4), (19.9, 21.2, 4.4), (15.75, 23.4, 4.0),
                        (12.0, 27.0, 3.3), (19.5, 27.0, 3.3), (15.75, 28.5, 2.5)):
        obstacles.append((cx, cy, rad))
    # Scattered obstacles in the rooms.
    for cx, cy, rad in ((4.0, 5.0, 1.2), (6.5, 22.0, 1.0), (3.0, 12.5, 0.8), (7.0, 9.5, 0.7), (3.5, 26.0, 1.1),
                        (25.0, 6.0, 1.1), (27.5, 12.0, 0.9), (24.5, 24.5, 1.3), (28.0, 19.0, 0.7), (25.5, 16.5, 0.6)):
        obstacles.append((cx, cy, rad))
    return obstacles


#: robots on opposite sides of a one-point-wide corridor swap sides; one must step into
#: the pocket in the corridor's middle to let the other pass
COOPERATIVE_EXAMPLE = TwoRobotExample(
    name="corridor swap",
    robot_radius=0.4,
    Xmax=31.0,
    Ymax=31.0,
    obstacles=tuple(cooperative_example_obstacles()),
    dx=1.0,
    dy=1.0,
    start_1=(5.0, 15.0),
    goal_1=(26.0, 15.0),
    start_2=(26.0, 15.0),
    goal_2=(5.0, 15.0),
)
