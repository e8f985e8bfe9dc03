"""Exact at every edge (issue 14): the yes/no answers that decide correctness are exact.

Each world below is one of the issue's examples; the expected answer is first confirmed
here in Fraction arithmetic, independently of the package.
"""

from __future__ import annotations

from fractions import Fraction

import pytest

import diskplan
from diskplan.registry import PLANNERS


def _exactly_inside(q, r, obstacle):
    x, y, ro = (Fraction(v) for v in obstacle)
    dx, dy = Fraction(q[0]) - x, Fraction(q[1]) - y
    reach = ro + Fraction(r)
    return dx * dx + dy * dy <= reach * reach


def _exactly_in_box(q, r, X, Y):
    r, X, Y = Fraction(r), Fraction(X), Fraction(Y)
    return r <= Fraction(q[0]) <= X - r and r <= Fraction(q[1]) <= Y - r


# ---------------------------------------------------------------- qI / qG legality
INSIDE_BY_4E_18 = (0.25, 10.0, 6.1, [(4.480783293700443, 2.395261959345047, 0.9572266880998033)], (4.439997880128913, 3.6017994956447756))
FREE_BY_A_HAIR = (0.0, 40.0, 40.0, [(16.0, 12.0, 2.5), (21.0, 12.0, 2.5)], (18.5, 12.0 + 5 * 2.0**-40))
OUTSIDE_THE_BOX = (0.1, 1.0, 1.0, [(0.5, 0.5, 0.1)], (0.9, 0.5))


def test_the_examples_are_what_the_issue_says():
    r, X, Y, obstacles, q = INSIDE_BY_4E_18
    assert _exactly_inside(q, r, obstacles[0]) and _exactly_in_box(q, r, X, Y)
    r, X, Y, obstacles, q = FREE_BY_A_HAIR
    assert not any(_exactly_inside(q, r, o) for o in obstacles) and _exactly_in_box(q, r, X, Y)
    r, X, Y, obstacles, q = OUTSIDE_THE_BOX
    assert not _exactly_in_box(q, r, X, Y) and 1.0 - 0.1 == 0.9  # fl(1 - 0.1) = 0.9: a float test accepts it


@pytest.mark.parametrize("algorithm", PLANNERS)
def test_a_goal_inside_an_obstacle_by_4e_18_is_refused(algorithm):
    r, X, Y, obstacles, q = INSIDE_BY_4E_18
    planner = diskplan.CircularMobileRobotPathPlanning(r, X, Y, obstacles, algorithm=algorithm, seed=0)
    with pytest.raises(ValueError, match=r"qG = .* is in collision with obstacle 0"):
        planner.plan((1.0, 1.0), q)
    with pytest.raises(ValueError, match=r"qG .* collision with obstacle 0"):
        diskplan.find_barrier(r, X, Y, obstacles, (1.0, 1.0), q)


@pytest.mark.parametrize("algorithm", PLANNERS)
def test_a_start_free_by_a_hair_is_accepted(algorithm):
    r, X, Y, obstacles, q = FREE_BY_A_HAIR
    planner = diskplan.CircularMobileRobotPathPlanning(r, X, Y, obstacles, algorithm=algorithm, seed=0, max_iterations=500, time_limit=5.0)
    G, p = planner.plan(q, (1.0, 1.0))  # a point robot in the cusp above the contact: it can leave upwards
    assert planner.last_result.certificate is None  # accepted, and a path exists
    assert p == [] or p[0] == q


@pytest.mark.parametrize("algorithm", PLANNERS)
def test_a_goal_outside_the_exact_box_is_refused(algorithm):
    r, X, Y, obstacles, q = OUTSIDE_THE_BOX
    planner = diskplan.CircularMobileRobotPathPlanning(r, X, Y, obstacles, algorithm=algorithm, seed=0)
    with pytest.raises(ValueError, match=r"qG x = 0\.9 is outside \[0\.1, 0\.9\]"):
        planner.plan((0.2, 0.2), q)
    # The largest float inside is legal (a robot touching the wall).
    inside = (0.8999999999999999, 0.5)
    assert _exactly_in_box(inside, r, X, Y)
    planner.plan((0.2, 0.2), inside)


def test_the_box_of_centres_is_rounded_inwards():
    world = diskplan.World(0.1, 1.0, 1.0, [])
    (xmin, xmax), (ymin, ymax) = world.bounds
    assert Fraction(xmax) <= 1 - Fraction(0.1) < Fraction(xmax) + Fraction(2.0**-53)
    assert xmin == 0.1 and world.in_box((0.1, 0.8999999999999999)) and not world.in_box((0.9, 0.5))
