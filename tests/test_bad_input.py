"""Bad input raises ValueError or TypeError at once, with a message naming the culprit;
legal but unusual input (obstacles outside the workspace or overlapping, walls touched,
r = 0, numpy types) is accepted."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from exact_checker import path_violations
from diskplan.path_planning import CircularMobileRobotPathPlanning
from diskplan.registry import PLANNERS
from diskplan.world.obstacles import CircularObstacle, parse_circular_obstacles

R, X, Y = 0.5, 6.0, 5.0
OBSTACLES = [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)]
nan, inf = math.nan, math.inf


def _planner(r=R, xmax=X, ymax=Y, obstacles=OBSTACLES, **options):
    return CircularMobileRobotPathPlanning(r, xmax, ymax, obstacles, **options)


class OnlyXY:
    def __init__(self, x, y):
        self.x, self.y = x, y


class Disk:
    def __init__(self, x, y, r):
        self.x, self.y, self.r = x, y, r


def _raises(error, fragments, call):
    with pytest.raises(error) as info:
        call()
    message = str(info.value)
    for fragment in fragments:
        assert re.search(fragment, message), f"{fragment!r} not in {message!r}"
    assert "\n" not in message
    return message


# ----------------------------------------------------------------- the robot and box
@pytest.mark.parametrize(
    "kwargs, error, fragments",
    [
        (dict(r=-0.1), ValueError, [r"robot_radius", r">= 0", r"-0\.1"]),
        (dict(r=nan), ValueError, [r"robot_radius", r"finite"]),
        (dict(r=inf), ValueError, [r"robot_radius", r"finite"]),
        (dict(r=-inf), ValueError, [r"robot_radius", r"finite"]),
        (dict(r="0.5"), TypeError, [r"robot_radius", r"real number", r"'0\.5'"]),
        (dict(r=None), TypeError, [r"robot_radius", r"real number"]),
        (dict(r=True), TypeError, [r"robot_radius", r"real number"]),
        (dict(r=[0.5]), TypeError, [r"robot_radius"]),
        (dict(xmax=1.0), ValueError, [r"Xmax", r"2r = 1"]),
        (dict(xmax=1.0 - 1e-12), ValueError, [r"Xmax", r"2r"]),
        (dict(ymax=1.0), ValueError, [r"Ymax", r"2r = 1"]),  # exactly 2r: not larger
        (dict(ymax=0.3), ValueError, [r"Ymax", r"diameter"]),
        (dict(xmax=-6.0), ValueError, [r"Xmax"]),
        (dict(r=0.0, xmax=0.0), ValueError, [r"Xmax"]),
        (dict(xmax=nan), ValueError, [r"Xmax", r"finite"]),
        (dict(ymax=inf), ValueError, [r"Ymax", r"finite"]),
        (dict(xmax="6"), TypeError, [r"Xmax", r"real number"]),
        (dict(ymax="five"), TypeError, [r"Ymax", r"real number", r"five"]),
    ],
)
@pytest.mark.parametrize("algorithm", PLANNERS)
def test_bad_robot_or_workspace(kwargs, error, fragments, algorithm):
    _raises(error, fragments, lambda: _planner(algorithm=algorithm, **kwargs))


# ---------------------------------------------------------------------- obstacles
@pytest.mark.parametrize(
    "obstacles, error, fragments",
    [
        ([(1.0, 2.0)], TypeError, [r"obstacle 0", r"3 numbers", r"got 2"]),
        ([(1.0, 2.0, 0.5, 9.0)], TypeError, [r"obstacle 0", r"3 numbers", r"got 4"]),
        ([(1.0, 2.0, 0.5), (1.0, 2.0)], TypeError, [r"obstacle 1", r"3 numbers"]),
        ([()], TypeError, [r"obstacle 0", r"got 0"]),
        ([(1.0, 2.0, 0.0)], ValueError, [r"obstacle 0", r"radius", r"positive", r"0\.0"]),
        ([(3.0, 1.5, 1.12), (1.0, 2.0, -1.0)], ValueError, [r"obstacle 1", r"radius", r"positive", r"-1\.0"]),
        ([(1.0, 2.0, nan)], ValueError, [r"obstacle 0", r"\br\b", r"finite"]),
        ([(1.0, 2.0, inf)], ValueError, [r"obstacle 0", r"\br\b", r"finite"]),
        ([(nan, 2.0, 1.0)], ValueError, [r"obstacle 0", r"\bx\b", r"finite"]),
        ([(1.0, -inf, 1.0)], ValueError, [r"obstacle 0", r"\by\b", r"finite"]),
        ([("a", 2.0, 1.0)], TypeError, [r"obstacle 0", r"\bx\b", r"real number", r"'a'"]),
        ([(1.0, 2.0, "1")], TypeError, [r"obstacle 0", r"\br\b", r"real number"]),
        ([(1.0, None, 1.0)], TypeError, [r"obstacle 0", r"\by\b", r"real number"]),
        ([(1.0, 2.0, True)], TypeError, [r"obstacle 0", r"\br\b", r"real number"]),
        ([object()], TypeError, [r"obstacle 0", r"\.x \.y \.r"]),
        ([(3.0, 1.5, 1.12), OnlyXY(1.0, 2.0)], TypeError, [r"obstacle 1", r"\.x \.y \.r", r"OnlyXY"]),
        ([Disk(1.0, 2.0, 0.0)], ValueError, [r"obstacle 0", r"radius", r"positive"]),
        ([Disk(1.0, 2.0, nan)], ValueError, [r"obstacle 0", r"finite"]),
        ([Disk("1", 2.0, 1.0)], TypeError, [r"obstacle 0", r"\bx\b", r"real number"]),
        ([CircularObstacle(1.0, 2.0, 0.5), 7.0], TypeError, [r"obstacle 1", r"float"]),
        (["abc"], TypeError, [r"obstacle 0"]),
        (None, TypeError, [r"circular_obstacles", r"NoneType"]),
        ("(1, 2, 3)", TypeError, [r"circular_obstacles", r"str"]),
        (5, TypeError, [r"circular_obstacles", r"int"]),
    ],
)
def test_bad_obstacles(obstacles, error, fragments):
    _raises(error, fragments, lambda: _planner(obstacles=obstacles))
    _raises(error, fragments, lambda: parse_circular_obstacles(obstacles))


# -------------------------------------------------------------------- planner options
@pytest.mark.parametrize(
    "options, error, fragments",
    [
        (dict(pr=-0.1), ValueError, [r"\bpr\b", r"\[0, 1\]", r"-0\.1"]),
        (dict(pr=1.5), ValueError, [r"\bpr\b", r"\[0, 1\]", r"1\.5"]),
        (dict(pr=nan), ValueError, [r"\bpr\b", r"finite"]),
        (dict(pr="0.1"), TypeError, [r"\bpr\b", r"real number"]),
        (dict(seed="1"), TypeError, [r"seed", r"int"]),
        (dict(seed=1.5), TypeError, [r"seed", r"int"]),
        (dict(seed=-1), ValueError, [r"seed", r"non-negative"]),
        (dict(max_iterations=0), ValueError, [r"max_iterations", r"at least 1"]),
        (dict(max_iterations=10.0), TypeError, [r"max_iterations", r"int"]),
        (dict(time_limit=0.0), ValueError, [r"time_limit", r"positive"]),
        (dict(time_limit=-1.0), ValueError, [r"time_limit", r"positive"]),
        (dict(time_limit=nan), ValueError, [r"time_limit"]),
        (dict(time_limit="10"), TypeError, [r"time_limit", r"real number"]),
        (dict(max_iterations=None, time_limit=None), ValueError, [r"max_iterations", r"time_limit"]),
        (dict(max_iterations=None, time_limit=inf), ValueError, [r"max_iterations", r"time_limit"]),
        (dict(clearance=-1e-9), ValueError, [r"clearance", r">= 0"]),
        (dict(tol=-1.0), ValueError, [r"\btol\b", r">= 0"]),
        (dict(tol="small"), TypeError, [r"\btol\b", r"real number"]),
    ],
)
def test_bad_planner_options(options, error, fragments):
    _raises(error, fragments, lambda: _planner(**options))


@pytest.mark.parametrize("pr", [0.0, 1.0, 0, 1, np.float64(0.5)])
def test_pr_bounds_are_legal(pr):
    assert _planner(pr=pr).pr == float(pr)


# -------------------------------------------------------------------- start and goal
@pytest.mark.parametrize("which", ["qI", "qG"])
@pytest.mark.parametrize(
    "q, error, fragments",
    [
        ((1.0,), ValueError, [r"{q}", r"2 entries", r"got 1"]),
        ((1.0, 1.0, 0.0, 9.0), ValueError, [r"{q}", r"got 4"]),
        ((), ValueError, [r"{q}", r"got 0"]),
        ("ab", TypeError, [r"{q}", r"\(x, y\)"]),
        (None, TypeError, [r"{q}"]),
        (5.0, TypeError, [r"{q}"]),
        ((nan, 1.0), ValueError, [r"{q}\[0\]", r"finite"]),
        ((1.0, inf), ValueError, [r"{q}\[1\]", r"finite"]),
        ((1.0, 1.0, nan), ValueError, [r"{q}\[2\]", r"finite"]),
        (("1", 1.0), TypeError, [r"{q}\[0\]", r"real number", r"'1'"]),
        ((1.0, "one"), TypeError, [r"{q}\[1\]", r"real number"]),
        ((0.4, 1.0), ValueError, [r"{q} x = 0\.4", r"outside \[0\.5, 5\.5\]"]),
        ((5.5000001, 1.0), ValueError, [r"{q} x", r"outside"]),
        ((1.0, 4.6), ValueError, [r"{q} y = 4\.6", r"outside \[0\.5, 4\.5\]"]),
        ((1.0, -2.0), ValueError, [r"{q} y", r"outside"]),
        ((3.0, 1.5), ValueError, [r"{q}", r"collision", r"obstacle 0", r"x=3, y=1\.5, r=1\.12"]),
        ((2.5, 3.5, 1.0), ValueError, [r"{q}", r"collision", r"obstacle 1", r"x=2\.5, y=3, r=0\.5"]),
        ((2.5, 4.0), ValueError, [r"{q}", r"collision", r"obstacle 1", r"r \+ r_o = 1"]),  # exactly r + r_o away: closed
    ],
)
@pytest.mark.parametrize("algorithm", PLANNERS)
def test_bad_start_or_goal(which, q, error, fragments, algorithm):
    planner = _planner(seed=0, max_iterations=100, algorithm=algorithm)
    good = (5.0, 3.0)
    args = (q, good) if which == "qI" else (good, q)
    _raises(error, [f.replace("{q}", which) for f in fragments], lambda: planner.plan(*args))


def test_collision_message_names_the_callers_obstacle_index():
    # Obstacles 0 and 1 cannot reach the box (the planner may drop them); the message must
    # still name the caller's index 2 and say why.
    obstacles = [(100.0, 100.0, 1.0), Disk(-50.0, 2.0, 3.0), CircularObstacle(3.0, 3.0, 1.0)]
    planner = _planner(obstacles=obstacles)
    message = _raises(ValueError, [r"qG", r"obstacle 2", r"x=3, y=3, r=1\b", r"not more than r \+ r_o = 1\.5"], lambda: planner.plan((1.0, 1.0), (3.5, 3.5)))
    assert "0.707107" in message  # the centre's distance to the obstacle


@pytest.mark.parametrize("algorithm", PLANNERS)
def test_bad_input_is_rejected_before_planning(algorithm):
    planner = _planner(max_iterations=10, algorithm=algorithm)
    with pytest.raises(ValueError):
        planner.plan((1.0, 1.0), (3.0, 1.5))
    assert planner.last_result is None


# --------------------------------------------------------------------- legal input
@pytest.mark.parametrize(
    "r, obstacles, qI, qG",
    [
        # obstacles wholly outside the workspace, and one overlapping the wall
        (0.5, [(-3.0, -3.0, 1.0), (100.0, 2.0, 5.0), (6.2, 2.5, 0.5)], (1.0, 1.0), (5.0, 4.0)),
        # overlapping obstacles, duplicated obstacles
        (0.25, [(3.0, 2.5, 1.0), (3.5, 2.5, 1.0), (3.5, 2.5, 1.0)], (0.5, 2.5), (5.5, 2.5)),
        # walls touched: centres exactly r from the walls
        (0.5, OBSTACLES, (0.5, 0.5), (5.5, 4.5)),
        (0.5, OBSTACLES, (0.5, 4.5, math.pi), (5.5, 0.5, -1.0)),
        # a point robot on the walls themselves
        (0.0, OBSTACLES, (0.0, 0.0), (6.0, 5.0)),
        # no obstacles at all
        (0.5, [], (1.0, 1.0), (5.0, 4.0)),
        # numpy arrays as obstacles, numpy rows, tuples of numpy scalars
        (0.5, np.array(OBSTACLES), (np.float64(1.0), np.int64(1)), np.array([5.0, 3.0, 0.0])),
        (0.5, [np.array([3.0, 1.5, 1.12]), (np.float32(2.5), np.int32(3), np.float64(0.5))], (1.0, 1.0), (5.0, 3.0)),
        # a start just outside an obstacle's C-space disk
        (0.5, [(3.0, 2.5, 1.0)], (3.0 + 1.5 + 1e-9, 2.5), (0.6, 0.6)),
    ],
)
@pytest.mark.parametrize("algorithm", PLANNERS)
def test_legal_unusual_input_plans_a_valid_path(r, obstacles, qI, qG, algorithm):
    planner = CircularMobileRobotPathPlanning(r, X, Y, obstacles, seed=1, max_iterations=30_000, time_limit=None, algorithm=algorithm)
    G, p = planner.plan(qI, qG)
    plain = [tuple(map(float, o)) if not hasattr(o, "x") else (o.x, o.y, o.r) for o in obstacles]
    assert path_violations(p, r, X, Y, plain, tuple(map(float, qI)), tuple(map(float, qG))) == []


def test_obstacles_may_be_any_iterable():
    assert parse_circular_obstacles(iter([(1, 2, 3)])).tolist() == [[1.0, 2.0, 3.0]]
    assert parse_circular_obstacles(x for x in [[1, 2, 3], Disk(4, 5, 6)]).tolist() == [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]
    empty = parse_circular_obstacles([])
    assert empty.shape == (0, 3) and empty.dtype == float
    assert parse_circular_obstacles(np.zeros((0, 3))).shape == (0, 3)


def test_the_fast_parse_of_plain_tuples_agrees_with_the_general_one():
    # Plain tuples/lists of floats and ints (and float arrays) take a fast path; objects
    # with .x .y .r and numpy scalars take the general one. Same rows either way.
    cases = [[(1, 2.5, 3), [-0.0, 1e300, 2.0]], [(0.1, 0.2, 0.3)] * 5, [], [(2**60, 1, 1)]]
    for rows in cases:
        fast = parse_circular_obstacles(rows)
        general = parse_circular_obstacles([Disk(*row) for row in rows])
        assert fast.dtype == general.dtype == float and fast.shape == general.shape == (len(rows), 3)
        assert np.array_equal(fast, general) and fast.tolist() == [[float(v) for v in row] for row in rows]
    assert parse_circular_obstacles(np.array([[1, 2, 3]], dtype=np.float32)).tolist() == [[1.0, 2.0, 3.0]]
    assert parse_circular_obstacles(np.array([[1, 2, 3]])).tolist() == [[1.0, 2.0, 3.0]]  # ints: the general path
    # Bad rows still get the general path's messages.
    _raises(TypeError, [r"obstacle 1", r"\br\b", r"real number"], lambda: parse_circular_obstacles([(1.0, 2.0, 3.0), (1.0, 2.0, True)]))
    _raises(ValueError, [r"obstacle 0", r"radius", r"positive"], lambda: parse_circular_obstacles(np.array([[1.0, 2.0, 0.0]])))
    _raises(ValueError, [r"obstacle 0", r"\bx\b", r"finite"], lambda: parse_circular_obstacles([(nan, 2.0, 1.0)]))
    _raises((TypeError, ValueError), [r"obstacle 0"], lambda: parse_circular_obstacles([(10**400, 2.0, 1.0)]))
