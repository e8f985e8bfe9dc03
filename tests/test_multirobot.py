"""Tests of multirobot.TwoRobotGridPlanning against an independent checker and a brute-force BFS.

Everything that judges a plan is written here and shares nothing with geometry.py: the
checker below computes its own squared distances, in exact rational arithmetic
(``fractions.Fraction`` of the floats), so a verdict on a tangency is exact; the
brute-force search enumerates the joint grid states and actions itself, with the same
formulas in floats (its random worlds have no tangencies).
"""

from __future__ import annotations

import itertools
from collections import deque
from fractions import Fraction

import numpy as np
import pytest

from diskplan.multirobot.planner import COOPERATIVE_EXAMPLE, TwoRobotGridPlanning

# --------------------------------------------------------------------------------------
# The independent checker (works on Fractions or floats)


def seg_point_sq(ax, ay, bx, by, px, py):
    """Squared distance from point p to the closed segment a-b."""
    dx, dy = bx - ax, by - ay
    length_sq = dx * dx + dy * dy
    t = 0 if length_sq == 0 else ((px - ax) * dx + (py - ay) * dy) / length_sq
    t = min(max(t, 0), 1)
    ex, ey = ax + t * dx - px, ay + t * dy - py
    return ex * ex + ey * ey


def _cross(ox, oy, ax, ay, bx, by):
    return (ax - ox) * (by - oy) - (ay - oy) * (bx - ox)


def seg_seg_sq(a1, b1, a2, b2):
    """Squared minimum distance between closed segments a1-b1 and a2-b2 (0 if they cross)."""
    d1 = _cross(*a2, *b2, *a1)
    d2 = _cross(*a2, *b2, *b1)
    d3 = _cross(*a1, *b1, *a2)
    d4 = _cross(*a1, *b1, *b2)
    if ((d1 > 0 and d2 < 0) or (d1 < 0 and d2 > 0)) and ((d3 > 0 and d4 < 0) or (d3 < 0 and d4 > 0)):
        return 0
    return min(
        seg_point_sq(*a2, *b2, *a1),
        seg_point_sq(*a2, *b2, *b1),
        seg_point_sq(*a1, *b1, *a2),
        seg_point_sq(*a1, *b1, *b2),
    )


def timed_sq(a1, b1, a2, b2):
    """Squared min over t in [0, 1] of |p1(t) - p2(t)|: the relative motion's distance to 0."""
    return seg_point_sq(a1[0] - a2[0], a1[1] - a2[1], b1[0] - b2[0], b1[1] - b2[1], 0, 0)


class World:
    """A two-robot grid problem as the checker sees it (numbers of one type: Fraction or float)."""

    def __init__(self, r, xmax, ymax, obstacles, dx, dy, exact=True):
        num = Fraction if exact else float
        self.r, self.xmax, self.ymax, self.dx, self.dy = (num(v) for v in (r, xmax, ymax, dx, dy))
        self.obstacles = [tuple(num(v) for v in o) for o in obstacles]
        self.num = num

    def point_ok(self, x, y):
        r = self.r
        if not (r <= x <= self.xmax - r and r <= y <= self.ymax - r):
            return False
        return all((x - ox) ** 2 + (y - oy) ** 2 > (r + orad) ** 2 for ox, oy, orad in self.obstacles)

    def move_ok(self, a, b):
        return all(seg_point_sq(*a, *b, ox, oy) > (self.r + orad) ** 2 for ox, oy, orad in self.obstacles)

    def apart(self, p1, p2):
        return (p1[0] - p2[0]) ** 2 + (p1[1] - p2[1]) ** 2 > 4 * self.r**2

    def robots_ok(self, a1, b1, a2, b2, check):
        gap_sq = seg_seg_sq(a1, b1, a2, b2) if check == "segments" else timed_sq(a1, b1, a2, b2)
        return gap_sq > 4 * self.r**2


def grid_index(value, step):
    """The integer k with value == k * step (up to 1e-9 step), else None."""
    k = round(float(value) / float(step))
    return k if abs(float(value) - k * float(step)) <= 1e-9 * float(step) else None


def plan_violations(plan, r, xmax, ymax, obstacles, dx, dy, check, allow_wait, starts=None, goals=None):
    """Sentences, one per violation of 'states in X, steps in U(x)'; empty when valid."""
    world = World(r, xmax, ymax, obstacles, dx, dy, exact=True)
    problems = []
    if not plan:
        return ["empty plan"]
    for k, state in enumerate(plan):
        if len(state) != 4 or not all(type(v) is float for v in state):
            problems.append(f"state {k} {state!r} is not four plain floats")
            continue
        indices = [grid_index(state[0], dx), grid_index(state[1], dy), grid_index(state[2], dx), grid_index(state[3], dy)]
        if None in indices:
            problems.append(f"state {k} {state} is off the grid")
        p1 = (Fraction(state[0]), Fraction(state[1]))
        p2 = (Fraction(state[2]), Fraction(state[3]))
        for name, p in (("robot 1", p1), ("robot 2", p2)):
            if not world.point_ok(*p):
                problems.append(f"state {k}: {name} at {tuple(map(float, p))} is outside the box or in collision")
        if not world.apart(p1, p2):
            problems.append(f"state {k}: the robots overlap or touch")
    if starts is not None and tuple(plan[0]) != tuple(map(float, (*starts[0], *starts[1]))):
        problems.append(f"plan starts at {plan[0]}, not at {starts}")
    if goals is not None and tuple(plan[-1]) != tuple(map(float, (*goals[0], *goals[1]))):
        problems.append(f"plan ends at {plan[-1]}, not at {goals}")
    singles = {(0, 1), (0, -1), (-1, 0), (1, 0)} | ({(0, 0)} if allow_wait else set())
    for k in range(len(plan) - 1):
        s, t = plan[k], plan[k + 1]
        moves = []
        for robot in (0, 1):
            di = grid_index(t[2 * robot], dx)
            dj = grid_index(t[2 * robot + 1], dy)
            si = grid_index(s[2 * robot], dx)
            sj = grid_index(s[2 * robot + 1], dy)
            if None in (di, dj, si, sj):
                moves.append(None)
            else:
                moves.append((di - si, dj - sj))
        if None in moves or moves[0] not in singles or moves[1] not in singles or moves == [(0, 0), (0, 0)]:
            problems.append(f"step {k} {s} -> {t} is not a joint action (moves {moves})")
            continue
        a1, b1 = (Fraction(s[0]), Fraction(s[1])), (Fraction(t[0]), Fraction(t[1]))
        a2, b2 = (Fraction(s[2]), Fraction(s[3])), (Fraction(t[2]), Fraction(t[3]))
        for name, a, b in (("robot 1", a1, b1), ("robot 2", a2, b2)):
            if not world.move_ok(a, b):
                problems.append(f"step {k}: {name}'s segment comes within r + r_o of an obstacle")
        if not world.robots_ok(a1, b1, a2, b2, check):
            problems.append(f"step {k}: the robots come within 2r ({check})")
    return problems


def brute_force_steps(r, xmax, ymax, obstacles, dx, dy, check, allow_wait, s1, g1, s2, g2):
    """Fewest joint steps by plain BFS over every joint grid state (None: unreachable)."""
    world = World(r, xmax, ymax, obstacles, dx, dy, exact=False)
    nx = int(xmax / dx + 1e-9) + 1
    ny = int(ymax / dy + 1e-9) + 1
    cells = [(i, j) for i in range(nx) for j in range(ny) if world.point_ok(i * dx, j * dy)]
    free = set(cells)
    steps = [(0, 1), (0, -1), (-1, 0), (1, 0)] + ([(0, 0)] if allow_wait else [])
    single = {}
    for c in cells:
        single[c] = []
        for st in steps:
            t = (c[0] + st[0], c[1] + st[1])
            if t in free and world.move_ok((c[0] * dx, c[1] * dy), (t[0] * dx, t[1] * dy)):
                single[c].append((st, t))
    start = (round(s1[0] / dx), round(s1[1] / dy), round(s2[0] / dx), round(s2[1] / dy))
    goal = (round(g1[0] / dx), round(g1[1] / dy), round(g2[0] / dx), round(g2[1] / dy))
    dist = {start: 0}
    todo = deque([start])
    while todo:
        state = todo.popleft()
        if state == goal:
            return dist[state]
        c1, c2 = state[:2], state[2:]
        for (u1, t1), (u2, t2) in itertools.product(single[c1], single[c2]):
            if u1 == (0, 0) and u2 == (0, 0):
                continue
            nxt = (*t1, *t2)
            if nxt in dist:
                continue
            a1, b1 = (c1[0] * dx, c1[1] * dy), (t1[0] * dx, t1[1] * dy)
            a2, b2 = (c2[0] * dx, c2[1] * dy), (t2[0] * dx, t2[1] * dy)
            if world.apart(b1, b2) and world.robots_ok(a1, b1, a2, b2, check):
                dist[nxt] = dist[state] + 1
                todo.append(nxt)
    return None


def assert_valid(planner, plan, starts, goals):
    problems = plan_violations(
        plan, planner.robot_radius, planner.Xmax, planner.Ymax, planner.obstacles.tolist(), planner.dx, planner.dy,
        planner.check, planner.allow_wait, starts, goals,
    )
    assert not problems, problems[:5]


# --------------------------------------------------------------------------------------
# The checker itself must be able to fail


def test_checker_rejects_bad_plans():
    args = (0.4, 5.0, 3.0, [(2.5, 2.0, 0.3)], 1.0, 1.0)
    good = [(1.0, 1.0, 4.0, 1.0), (2.0, 1.0, 3.0, 1.0)]
    assert plan_violations(good, *args, "timed", False) == []
    # Segments [1, 2] and [3, 4] on one line are 1 apart: fine under both checks.
    assert plan_violations(good, *args, "segments", False) == []
    collide = [(1.0, 1.0, 2.0, 1.0), (2.0, 1.0, 3.0, 1.0)]  # follow the leader: the segments share (2, 1)
    assert any("within 2r" in p for p in plan_violations(collide, *args, "segments", False))
    assert plan_violations(collide, *args, "timed", False) == []
    diagonal = [(1.0, 1.0, 4.0, 1.0), (2.0, 2.0, 3.0, 1.0)]
    assert any("not a joint action" in p for p in plan_violations(diagonal, *args, "timed", False))
    both_wait = [(1.0, 1.0, 4.0, 1.0), (1.0, 1.0, 4.0, 1.0)]
    assert any("not a joint action" in p for p in plan_violations(both_wait, *args, "timed", True))
    one_waits = [(1.0, 1.0, 4.0, 1.0), (1.0, 1.0, 3.0, 1.0)]
    assert plan_violations(one_waits, *args, "timed", True) == []
    assert any("not a joint action" in p for p in plan_violations(one_waits, *args, "timed", False))
    through = [(2.0, 1.0, 4.0, 1.0), (2.0, 2.0, 4.0, 2.0)]  # robot 1 ends 0.5 from the obstacle's centre
    assert plan_violations(through, *args, "timed", False)
    ints = [(1, 1, 4, 1)]
    assert any("plain floats" in p for p in plan_violations(ints, *args, "timed", False))


def test_checker_is_exact_at_tangency():
    # Segment (1, 1)-(2, 1) passes exactly r + r_o = 0.75 from (1.5, 1.75): a collision.
    world = World(0.25, 4, 4, [(1.5, 1.75, 0.5)], 1, 1)
    assert not world.move_ok((Fraction(1), Fraction(1)), (Fraction(2), Fraction(1)))
    world = World(0.25, 4, 4, [(1.5, 1.75, 0.4999)], 1, 1)
    assert world.move_ok((Fraction(1), Fraction(1)), (Fraction(2), Fraction(1)))


# --------------------------------------------------------------------------------------
# Parity, follow-the-leader, dead ends


def test_parity_without_waiting_has_no_plan_and_with_waiting_has_one():
    world = (0.3, 6.0, 6.0, [], 1.0, 1.0)
    s1, g1, s2, g2 = (1.0, 1.0), (2.0, 1.0), (4.0, 4.0), (4.0, 2.0)  # one step and two steps away
    planner = TwoRobotGridPlanning(*world)
    assert planner.plan(s1, g1, s2, g2) == []
    assert planner.last_result.solved is False
    assert "parity" in planner.last_result.reason
    for check in ("segments", "timed"):
        assert brute_force_steps(*world, check, False, s1, g1, s2, g2) is None
    waiting = TwoRobotGridPlanning(*world, allow_wait=True)
    plan = waiting.plan(s1, g1, s2, g2)
    assert len(plan) - 1 == 2 == brute_force_steps(*world, "segments", True, s1, g1, s2, g2)
    assert_valid(waiting, plan, (s1, s2), (g1, g2))
    assert waiting.last_result.solved and waiting.last_result.steps == 2


# A corridor one grid point wide made by the walls: r = 0.4 in [0, 5] x [0, 1] with
# dy = 0.5 leaves only y = 0.5 and x = 1, 2, 3, 4.
CORRIDOR = (0.4, 5.0, 1.0, [], 1.0, 0.5)


def test_follow_the_leader_needs_timed_check():
    s1, g1, s2, g2 = (1.0, 0.5), (3.0, 0.5), (2.0, 0.5), (4.0, 0.5)
    segments = TwoRobotGridPlanning(*CORRIDOR, check="segments")
    assert segments.plan(s1, g1, s2, g2) == []
    assert not segments.last_result.solved and "no plan" in segments.last_result.reason
    assert brute_force_steps(*CORRIDOR, "segments", False, s1, g1, s2, g2) is None
    timed = TwoRobotGridPlanning(*CORRIDOR, check="timed")
    plan = timed.plan(s1, g1, s2, g2)
    assert plan == [(1.0, 0.5, 2.0, 0.5), (2.0, 0.5, 3.0, 0.5), (3.0, 0.5, 4.0, 0.5)]
    assert_valid(timed, plan, (s1, s2), (g1, g2))
    # Under the segments check the same plan is illegal: the segments share endpoints.
    assert plan_violations(plan, *CORRIDOR, "segments", False)
    # With waiting, segments can do it one robot at a time, in more steps.
    waiting = TwoRobotGridPlanning(*CORRIDOR, check="segments", allow_wait=True)
    plan = waiting.plan(s1, g1, s2, g2)
    assert len(plan) - 1 == 3 == brute_force_steps(*CORRIDOR, "segments", True, s1, g1, s2, g2)
    assert_valid(waiting, plan, (s1, s2), (g1, g2))


def test_follow_the_leader_in_an_obstacle_corridor():
    # Rows y = 1 and y = 3 blocked by obstacles, row 2 is a one-point-wide corridor.
    obstacles = [(x + 0.5, y, 0.45) for x in range(0, 7) for y in (1.0, 3.0)]
    world = (0.3, 7.0, 4.0, obstacles, 1.0, 1.0)
    s1, g1, s2, g2 = (1.0, 2.0), (4.0, 2.0), (2.0, 2.0), (5.0, 2.0)
    segments = TwoRobotGridPlanning(*world)
    assert segments.plan(s1, g1, s2, g2) == []
    timed = TwoRobotGridPlanning(*world, check="timed")
    plan = timed.plan(s1, g1, s2, g2)
    assert len(plan) - 1 == 3 == brute_force_steps(*world, "timed", False, s1, g1, s2, g2)
    assert_valid(timed, plan, (s1, s2), (g1, g2))


@pytest.mark.parametrize("check", ["segments", "timed"])
@pytest.mark.parametrize("allow_wait", [False, True])
def test_no_swap_in_a_corridor_without_pocket(check, allow_wait):
    s1, g1, s2, g2 = (1.0, 0.5), (4.0, 0.5), (4.0, 0.5), (1.0, 0.5)
    planner = TwoRobotGridPlanning(*CORRIDOR, check=check, allow_wait=allow_wait)
    assert planner.plan(s1, g1, s2, g2) == []
    result = planner.last_result
    assert not result.solved and result.steps is None and result.expanded > 0
    assert "searched" in result.reason
    assert brute_force_steps(*CORRIDOR, check, allow_wait, s1, g1, s2, g2) is None


def test_pocket_makes_the_swap_possible():
    # A corridor y = 1, x = 1..4, with a pocket of one point above x = 2: disks block
    # (1, 2), (3, 2), (4, 2) but keep the corridor and the pocket free.
    walls = [(x, 2.3, 0.5) for x in (1.0, 3.0, 4.0)]
    world = (0.4, 5.0, 3.0, walls, 1.0, 1.0)
    planner = TwoRobotGridPlanning(*world, allow_wait=True)
    assert sorted(planner.free_grid_points().tolist()) == [[1.0, 1.0], [2.0, 1.0], [2.0, 2.0], [3.0, 1.0], [4.0, 1.0]]
    s1, g1, s2, g2 = (1.0, 1.0), (4.0, 1.0), (4.0, 1.0), (1.0, 1.0)
    plan = planner.plan(s1, g1, s2, g2)
    expected = brute_force_steps(*world, "segments", True, s1, g1, s2, g2)
    assert expected is not None and len(plan) - 1 == expected
    assert_valid(planner, plan, (s1, s2), (g1, g2))
    assert any(state[1] == 2.0 or state[3] == 2.0 for state in plan)  # someone used the pocket
    # Without the pocket (a disk on it too) there is no plan.
    blocked = TwoRobotGridPlanning(0.4, 5.0, 3.0, walls + [(2.0, 2.3, 0.5)], 1.0, 1.0, allow_wait=True)
    assert blocked.plan(s1, g1, s2, g2) == []


# --------------------------------------------------------------------------------------
# Exact verdicts at tangencies


def test_move_tangent_to_an_obstacle_is_forbidden():
    # Robot 1 from (1, 2) to (2, 2): the segment passes exactly r + r_o = 0.75 from
    # (1.5, 2.75); the endpoints are farther. Robot 2 stays home (waiting allowed).
    s1, g1, s2 = (1.0, 2.0), (2.0, 2.0), (5.0, 3.0)
    tangent = TwoRobotGridPlanning(0.25, 6.0, 4.0, [(1.5, 2.75, 0.5)], 1.0, 1.0, allow_wait=True)
    plan = tangent.plan(s1, g1, s2, s2)
    assert len(plan) - 1 == 3  # around, through y = 1
    assert_valid(tangent, plan, (s1, s2), (g1, s2))
    clear = TwoRobotGridPlanning(0.25, 6.0, 4.0, [(1.5, 2.75, 0.4999)], 1.0, 1.0, allow_wait=True)
    assert len(clear.plan(s1, g1, s2, s2)) - 1 == 1


def test_robots_passing_exactly_2r_apart_collide_under_segments():
    # r = 0.5: robot 1 (2, 2) -> (3, 2) and robot 2 (3, 3) -> (4, 3). The segments come
    # exactly 1 = 2r apart (at (3, 2) and (3, 3)); in time the robots stay sqrt(2) apart.
    world = (0.5, 6.0, 5.0, [], 1.0, 1.0)
    s1, g1, s2, g2 = (2.0, 2.0), (3.0, 2.0), (3.0, 3.0), (4.0, 3.0)
    timed = TwoRobotGridPlanning(*world, check="timed")
    assert timed.plan(s1, g1, s2, g2) == [(2.0, 2.0, 3.0, 3.0), (3.0, 2.0, 4.0, 3.0)]
    segments = TwoRobotGridPlanning(*world, check="segments")
    plan = segments.plan(s1, g1, s2, g2)
    expected = brute_force_steps(*world, "segments", False, s1, g1, s2, g2)
    assert expected is not None and expected > 1 and len(plan) - 1 == expected
    assert_valid(segments, plan, (s1, s2), (g1, g2))


def test_robots_barely_more_than_2r_apart_are_free():
    # r a hair below 0.5: robots one grid unit apart are legal, so following each other
    # down a line takes one step under "timed" (the verdict near 2r is decided exactly).
    r = 0.5 - 1e-12
    world = (r, 6.0, 5.0, [], 1.0, 1.0)
    s1, g1, s2, g2 = (2.0, 2.0), (3.0, 2.0), (3.0, 2.0), (4.0, 2.0)
    timed = TwoRobotGridPlanning(*world, check="timed")
    plan = timed.plan(s1, g1, s2, g2)
    assert plan == [(2.0, 2.0, 3.0, 2.0), (3.0, 2.0, 4.0, 2.0)]
    assert_valid(timed, plan, (s1, s2), (g1, g2))
    # Side by side, one unit apart, both moving up: D_lsls = 1 > 2r.
    segments = TwoRobotGridPlanning(*world, check="segments")
    plan = segments.plan((2.0, 2.0), (2.0, 3.0), (3.0, 2.0), (3.0, 3.0))
    assert plan == [(2.0, 2.0, 3.0, 2.0), (2.0, 3.0, 3.0, 3.0)]
    assert_valid(segments, plan, ((2.0, 2.0), (3.0, 2.0)), ((2.0, 3.0), (3.0, 3.0)))
    # A hair above 0.5 the same start is rejected.
    with pytest.raises(ValueError, match="touch"):
        TwoRobotGridPlanning(0.5 + 1e-12, 6.0, 5.0, [], 1.0, 1.0).plan(s1, g1, s2, g2)


def test_grid_point_exactly_r_plus_ro_from_an_obstacle_is_in_collision():
    # (2, 2) is exactly r + r_o = 0.75 from (2, 2.75): touching, so not free.
    planner = TwoRobotGridPlanning(0.25, 5.0, 4.0, [(2.0, 2.75, 0.5)], 1.0, 1.0, allow_wait=True)
    assert [2.0, 2.0] not in planner.free_grid_points().tolist()
    assert [2.0, 1.0] in planner.free_grid_points().tolist()
    with pytest.raises(ValueError, match="goal_1 = \\(2, 2\\) is in collision with obstacle 0"):
        planner.plan((1, 2), (2, 2), (4, 1), (4, 1))
    # Robot 1 from (1, 2) to (3, 2) must go around (2, 2): 4 steps, not 2.
    plan = planner.plan((1, 2), (3, 2), (4, 3), (4, 3))
    assert len(plan) - 1 == 4
    assert_valid(planner, plan, ((1.0, 2.0), (4.0, 3.0)), ((3.0, 2.0), (4.0, 3.0)))


@pytest.mark.parametrize("allow_wait", [False, True])
def test_crossing_robots_get_fewest_steps(allow_wait):
    # An open grid where the robots' straight routes cross: a greedy or inadmissible
    # search (e.g. the sum of the two distances as heuristic) returns more steps here.
    world = (0.3, 7.0, 7.0, [], 1.0, 1.0)
    task = ((1.0, 4.0), (4.0, 1.0), (1.0, 1.0), (4.0, 4.0))
    for search in ("astar", "bfs"):
        planner = TwoRobotGridPlanning(*world, allow_wait=allow_wait, search=search)
        plan = planner.plan(*task)
        assert len(plan) - 1 == 6 == brute_force_steps(*world, "segments", allow_wait, *task)
        assert_valid(planner, plan, (task[0], task[2]), (task[1], task[3]))


def test_robots_exactly_2r_apart_touch():
    with pytest.raises(ValueError, match="start_1.*start_2.*touch"):
        TwoRobotGridPlanning(0.5, 5.0, 4.0, [], 1.0, 1.0).plan((1, 1), (3, 3), (2, 1), (1, 3))


# --------------------------------------------------------------------------------------
# Optimal step counts against the brute force on random small worlds


def _random_world(rng):
    dx = float(rng.choice([1.0, 0.5]))
    nx, ny = int(rng.integers(4, 7)), int(rng.integers(3, 6))
    r = 0.0 if rng.random() < 0.2 else float(rng.uniform(0.2, 0.48)) * dx  # r = 0: point robots
    xmax, ymax = nx * dx, ny * dx
    obstacles = [
        (float(rng.uniform(0, xmax)), float(rng.uniform(0, ymax)), float(rng.uniform(0.1, 0.6)) * dx)
        for _ in range(int(rng.integers(0, 4)))
    ]
    return r, xmax, ymax, obstacles, dx, dx


def _random_task(rng, world):
    r, xmax, ymax, obstacles, dx, dy = world
    checker = World(*world, exact=False)
    points = [(i * dx, j * dy) for i in range(int(xmax / dx) + 1) for j in range(int(ymax / dy) + 1)]
    points = [p for p in points if checker.point_ok(*p)]
    for _ in range(50):
        if len(points) < 2:
            return None
        s1, g1, s2, g2 = (points[k] for k in rng.integers(0, len(points), 4))
        if checker.apart(s1, s2) and checker.apart(g1, g2):
            return s1, g1, s2, g2
    return None


@pytest.mark.parametrize("seed", range(12))
def test_fewest_steps_match_brute_force(seed):
    rng = np.random.default_rng(seed)
    tasks = 0
    while tasks < 2:
        world = _random_world(rng)
        task = _random_task(rng, world)
        if task is None:
            continue
        tasks += 1
        for check, allow_wait in itertools.product(("segments", "timed"), (False, True)):
            expected = brute_force_steps(*world, check, allow_wait, *task)
            for search in ("astar", "bfs"):
                planner = TwoRobotGridPlanning(*world, check=check, allow_wait=allow_wait, search=search)
                s1, g1, s2, g2 = task
                plan = planner.plan(s1, g1, s2, g2)
                label = (seed, world, task, check, allow_wait, search)
                if expected is None:
                    assert plan == [] and not planner.last_result.solved, label
                else:
                    assert len(plan) - 1 == expected == planner.last_result.steps, label
                    assert_valid(planner, plan, (s1, s2), (g1, g2))


@pytest.mark.parametrize("seed", range(4))
def test_lazily_built_robot_robot_table_agrees(seed, monkeypatch):
    # Wide robots on fine grids get their robot-robot verdicts offset by offset, when
    # first met, instead of a table built up front; force that path on small worlds.
    from diskplan.multirobot import planner as multirobot

    monkeypatch.setattr(multirobot, "_TABULATE_LIMIT", 0)
    rng = np.random.default_rng(100 + seed)
    world = _random_world(rng)
    task = None
    while task is None:
        world = _random_world(rng)
        task = _random_task(rng, world)
    for check in ("segments", "timed"):
        planner = TwoRobotGridPlanning(*world, check=check, allow_wait=True)
        assert planner._conflicts == {}
        plan = planner.plan(*task)
        expected = brute_force_steps(*world, check, True, *task)
        assert (plan == []) if expected is None else (len(plan) - 1 == expected)
        if plan:
            s1, g1, s2, g2 = task
            assert_valid(planner, plan, (s1, s2), (g1, g2))


def test_astar_expands_fewer_states_than_bfs_on_the_example():
    example = COOPERATIVE_EXAMPLE
    task = (example.start_1, example.goal_1, example.start_2, example.goal_2)
    astar = example.planner()
    bfs = example.planner(search="bfs")
    plan = astar.plan(*task)
    assert len(plan) - 1 == len(bfs.plan(*task)) - 1
    assert astar.last_result.expanded < bfs.last_result.expanded
    assert_valid(astar, plan, (example.start_1, example.start_2), (example.goal_1, example.goal_2))
    # The corridor is one point wide: the robots can only pass using the pocket above it.
    assert any(state[1] > 15.0 or state[3] > 15.0 for state in plan if 10 < state[0] < 21 or 10 < state[2] < 21)


@pytest.mark.parametrize("options", [dict(allow_wait=True), dict(check="timed")])
def test_example_variants_are_valid(options):
    example = COOPERATIVE_EXAMPLE
    planner = example.planner(**options)
    plan = planner.plan(example.start_1, example.goal_1, example.start_2, example.goal_2)
    assert planner.last_result.solved
    assert_valid(planner, plan, (example.start_1, example.start_2), (example.goal_1, example.goal_2))


# --------------------------------------------------------------------------------------
# Interface


def test_plan_format_and_trivial_plan():
    planner = TwoRobotGridPlanning(0.3, 5, 5, [(2.5, 2.5, 0.5)], 1, 1)
    plan = planner.plan((1, 1), (1, 1), (4, 4), (4, 4))
    assert plan == [(1.0, 1.0, 4.0, 4.0)] and all(type(v) is float for v in plan[0])
    assert planner.last_result.solved and planner.last_result.steps == 0
    plan = planner.plan((1, 1), (4, 4), (4, 4), (1, 1))
    assert plan[0] == (1.0, 1.0, 4.0, 4.0) and plan[-1] == (4.0, 4.0, 1.0, 1.0)
    result = planner.last_result
    assert result.solved and result.expanded > 0 and result.generated >= result.expanded and result.seconds >= 0
    assert result.search == "astar" and result.check == "segments" and result.allow_wait is False


def test_decimal_grid_coordinates():
    planner = TwoRobotGridPlanning(0.04, 1.0, 0.5, [(0.5, 0.25, 0.08)], 0.1, 0.1)
    s1, g1, s2, g2 = (0.1, 0.1), (0.7, 0.4), (0.9, 0.4), (0.2, 0.2)
    plan = planner.plan(s1, g1, s2, g2)
    assert plan[0] == (0.1, 0.1, 0.9, 0.4) and plan[-1] == (0.7, 0.4, 0.2, 0.2)
    assert_valid(planner, plan, (s1, s2), (g1, g2))
    # 7 * 0.1 is 0.7000000000000001 in floats: still that grid point.
    assert planner.plan((7 * 0.1, 0.3), g1, s2, g2)[0][0] == 0.7


def test_obstacle_objects_and_tuples_agree():
    class Disk:
        def __init__(self, x, y, r):
            self.x, self.y, self.r = x, y, r

    tuples = [(2.0, 2.5, 0.6), (4.0, 1.5, 0.4)]
    task = ((1, 1), (5, 4), (5, 4), (1, 1))
    a = TwoRobotGridPlanning(0.3, 6, 5, tuples, 1, 1).plan(*task)
    b = TwoRobotGridPlanning(0.3, 6, 5, [Disk(*t) for t in tuples[:1]] + tuples[1:], 1, 1).plan(*task)
    assert a == b and a


def test_joint_action_counts():
    assert len(TwoRobotGridPlanning(0.3, 5, 5, [], 1, 1).joint_actions) == 16
    actions = TwoRobotGridPlanning(0.3, 5, 5, [], 1, 0.5, allow_wait=True).joint_actions
    assert len(actions) == 24 and ((0.0, 0.0), (0.0, 0.0)) not in actions
    assert ((0.0, 0.5), (-1.0, 0.0)) in actions


def test_expansion_limit():
    planner = TwoRobotGridPlanning(0.3, 8, 8, [], 1, 1, search="bfs", max_expansions=5)
    assert planner.plan((1, 1), (7, 7), (7, 7), (1, 1)) == []
    assert planner.last_result.expanded == 5 and "expansion limit" in planner.last_result.reason
    # A search that runs out of states exactly at the limit reports the exhaustion.
    task = ((1.0, 0.5), (4.0, 0.5), (4.0, 0.5), (1.0, 0.5))
    unlimited = TwoRobotGridPlanning(*CORRIDOR)
    assert unlimited.plan(*task) == []
    exact = TwoRobotGridPlanning(*CORRIDOR, max_expansions=unlimited.last_result.expanded)
    assert exact.plan(*task) == [] and exact.last_result.reason == unlimited.last_result.reason
    assert "searched" in exact.last_result.reason


# --------------------------------------------------------------------------------------
# Bad input


GOOD = dict(robot_radius=0.3, Xmax=5.0, Ymax=4.0, circular_obstacles=[(2.5, 2.0, 0.5)], dx=1.0, dy=1.0)


@pytest.mark.parametrize(
    "change, error, words",
    [
        (dict(robot_radius=-0.1), ValueError, "robot_radius"),
        (dict(robot_radius=float("nan")), ValueError, "robot_radius"),
        (dict(robot_radius="0.3"), TypeError, "robot_radius"),
        (dict(Xmax=0.6), ValueError, "Xmax"),
        (dict(Ymax=float("inf")), ValueError, "Ymax"),
        (dict(dx=0.0), ValueError, "dx"),
        (dict(dy=-1.0), ValueError, "dy"),
        (dict(dx=True), TypeError, "dx"),
        (dict(dy=float("nan")), ValueError, "dy"),
        (dict(dx=1e-6), ValueError, "coarser grid"),
        (dict(circular_obstacles=[(1.0, 2.0)]), TypeError, "obstacle 0"),
        (dict(circular_obstacles=[(1.0, 2.0, -1.0)]), ValueError, "obstacle 0"),
        (dict(circular_obstacles=5), TypeError, "circular_obstacles"),
        (dict(check="sampled"), ValueError, "check"),
        (dict(allow_wait="yes"), TypeError, "allow_wait"),
        (dict(search="dfs"), ValueError, "search"),
        (dict(max_expansions=0), ValueError, "max_expansions"),
        (dict(max_expansions=2.5), TypeError, "max_expansions"),
    ],
)
def test_bad_planner_arguments(change, error, words):
    with pytest.raises(error, match=words):
        TwoRobotGridPlanning(**{**GOOD, **change})


@pytest.mark.parametrize(
    "task, error, words",
    [
        ((("a", 1), (4, 1), (4, 3), (1, 3)), TypeError, r"start_1\[0\]"),
        (((1, 1), (4, 1, 0, 0), (4, 3), (1, 3)), ValueError, "goal_1"),
        (((1, 1), (4, 1), 7, (1, 3)), TypeError, "start_2"),
        (((1, 1), (4, 1), (4, 3), (1, float("nan"))), ValueError, r"goal_2\[1\]"),
        (((0, 1), (4, 1), (4, 3), (1, 3)), ValueError, "start_1 x = 0 is outside"),
        (((1, 1), (4, 1), (4, 3), (1, 4)), ValueError, "goal_2 y = 4 is outside"),
        (((1.5, 1), (4, 1), (4, 3), (1, 3)), ValueError, "start_1 x = 1.5 is off the grid"),
        (((1, 1), (4, 1), (4, 2.25), (1, 3)), ValueError, "start_2 y = 2.25 is off the grid"),
        (((1, 1), (2, 2), (4, 3), (1, 3)), ValueError, "goal_1 .* collision with obstacle 0"),
        (((1, 1), (4, 1), (1, 1), (1, 3)), ValueError, "start_1 .* start_2"),
        (((1, 1), (4, 1), (4, 3), (4, 1)), ValueError, "goal_1 .* goal_2"),
    ],
)
def test_bad_starts_and_goals(task, error, words):
    planner = TwoRobotGridPlanning(**GOOD)
    with pytest.raises(error, match=words):
        planner.plan(*task)


# --------------------------------------------------------------------------------------
# Pictures (headless)


def test_drawing_animation_and_command_line(tmp_path, capsys):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from diskplan.multirobot.drawing import animate_two_robot_plan, draw_two_robot_plan, two_robot_figure

    planner = TwoRobotGridPlanning(*CORRIDOR, check="timed")
    plan = planner.plan((1.0, 0.5), (3.0, 0.5), (2.0, 0.5), (4.0, 0.5))
    fig, ax = plt.subplots()
    draw_two_robot_plan(ax, planner, plan, snapshots=3, title="t")
    assert len(ax.patches) >= 2 * 3
    plt.close(fig)
    plt.close(two_robot_figure(planner, plan))
    frames = []
    gif = tmp_path / "two.gif"
    count = animate_two_robot_plan(planner, plan, str(gif), frames_per_step=2, progress=lambda i, n: frames.append(i))
    assert gif.stat().st_size > 0 and count == 5 and len(frames) == 5
    with pytest.raises(ValueError, match="empty"):
        animate_two_robot_plan(planner, [], str(gif))
    with pytest.raises(ValueError, match=r"\.gif"):
        animate_two_robot_plan(planner, plan, str(tmp_path / "two.mp4"))

    import main

    png = tmp_path / "two.png"
    assert main.main(["--two-robots", "--save", str(png)]) == 0
    out = capsys.readouterr().out
    assert png.stat().st_size > 0 and "solved: 27 joint steps" in out and f"figure saved to {png}" in out
    assert main.main(["--two-robots", "--save", str(png), "--animate", str(tmp_path / "two.mp4")]) == 2
    assert ".gif" in capsys.readouterr().err
