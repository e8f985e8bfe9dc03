"""``margin=``: the robot keeps at least the margin from obstacles and walls, for every
planner; the proof that no path exists and the optimum are those of radius r + margin."""

from __future__ import annotations

import math
from fractions import Fraction

import pytest
from barrier_checker import certificate_problems
from exact_checker import path_violations
from oracles import brute_force_shortest_length, exact_segment_free

import diskplan
from diskplan.registry import PLANNERS
from diskplan.world.world import World, planning_radius

COURSE = ((0.5, 6.0, 5.0, [(3.0, 1.5, 1.12), (2.5, 3.0, 0.5)]), (1.0, 1.0), (5.0, 3.0))
#: a wall of two disks across a 10 x 4 box, touching the bottom and top walls, with one
#: gap between their C-space disks of exactly 0.5 at margin 0 (r = 0.25: grown radii 1.25,
#: centres 3 apart): every path passes the gap
GAP = ((0.25, 10.0, 4.0, [(5.0, 0.5, 1.0), (5.0, 3.5, 1.0)]), (1.0, 2.0), (9.0, 2.0))


def _plan(world, qI, qG, algorithm, margin):
    r, X, Y, obstacles = world
    planner = diskplan.CircularMobileRobotPathPlanning(r, X, Y, obstacles, algorithm=algorithm, margin=margin, seed=0, time_limit=20.0)
    G, p = planner.plan(qI, qG)
    return planner, p


@pytest.mark.parametrize("algorithm", PLANNERS)
@pytest.mark.parametrize("margin", [0.125, 0.1, 0.0])
def test_plans_keep_the_margin(algorithm, margin):
    (r, X, Y, obstacles), qI, qG = COURSE
    planner, p = _plan(COURSE[0], qI, qG, algorithm, margin)
    assert p, planner.last_result.reason
    # R >= r + margin exactly; a path free for R is free for the real r + margin.
    R = planner.world.radius
    assert Fraction(R) >= Fraction(r) + Fraction(margin)
    assert path_violations(p, R, X, Y, obstacles, qI, qG) == []
    assert all(exact_segment_free(a, b, R, X, Y, obstacles) for a, b in zip(p, p[1:]))


def test_the_planning_radius_rounds_up():
    for r, m in ((0.5, 0.1), (0.1, 0.2), (1e-3, 1e-17), (0.3, 0.6), (0.5, 0.25), (0.0, 0.1)):
        R = planning_radius(r, m)
        assert Fraction(R) >= Fraction(r) + Fraction(m) > Fraction(math.nextafter(R, 0.0))
    assert planning_radius(0.5, 0.0) == 0.5


@pytest.mark.parametrize("algorithm", PLANNERS)
def test_a_gap_the_margin_closes_is_certified_closed(algorithm):
    world, qI, qG = GAP
    r, X, Y, obstacles = world
    planner, p = _plan(world, qI, qG, algorithm, 0.0)
    assert p and path_violations(p, r, X, Y, obstacles, qI, qG) == []
    # A margin just under a quarter keeps the gap open (for the shortest path at least).
    if algorithm == "shortest":
        planner, p = _plan(world, qI, qG, algorithm, 0.25 - 2.0**-20)
        assert p and path_violations(p, planner.world.radius, X, Y, obstacles, qI, qG) == []
    # margin 0.25: the C-space disks (1.25 + 0.25 each, centres 3 apart) touch exactly.
    planner, p = _plan(world, qI, qG, algorithm, 0.25)
    result = planner.last_result
    assert p == [] and result.certificate is not None and result.reason.startswith("no path exists")
    assert sorted(c for c in result.certificate.chain if not isinstance(c, str)) == [0, 1]
    assert certificate_problems(result.certificate, r + 0.25, X, Y, obstacles, qI, qG) == []
    assert diskplan.find_barrier(r, X, Y, obstacles, qI, qG, margin=0.25) is not None
    assert diskplan.find_barrier(r, X, Y, obstacles, qI, qG) is None


def test_the_optimum_does_not_shrink_as_the_margin_grows():
    for ((r, X, Y, obstacles), qI, qG), grows in ((COURSE, True), (GAP, False)):
        lengths = []
        for margin in (0.0, 0.015625, 0.0625, 0.125, 0.1875):
            planner, p = _plan((r, X, Y, obstacles), qI, qG, "shortest", margin)
            optimum = planner.last_result.optimal_length
            R = planner.world.radius
            assert optimum == pytest.approx(brute_force_shortest_length(R, X, Y, obstacles, qI, qG), rel=1e-9)
            lengths.append(optimum)
        assert all(b >= a for a, b in zip(lengths, lengths[1:])), lengths
        # The course's optimum hugs the obstacles; the gap's runs straight through it.
        assert lengths[-1] > lengths[0] if grows else lengths[-1] == lengths[0] == 8.0


def test_a_start_within_the_margin_is_refused_and_said_so():
    (r, X, Y, obstacles), _, qG = COURSE
    planner = diskplan.CircularMobileRobotPathPlanning(r, X, Y, obstacles, margin=0.25)
    with pytest.raises(ValueError, match=r"qI x = 0\.6 is outside \[0\.75, 5\.25\].*0\.5 plus the margin 0\.25"):
        planner.plan((0.6, 1.0), qG)
    with pytest.raises(ValueError, match=r"qI .* collision with obstacle 1 .*R \+ r_o = 1\.25"):
        planner.plan((2.5, 4.2), qG)


@pytest.mark.parametrize(
    "margin, error, fragment",
    [(-0.1, ValueError, r"margin must be >= 0"), (math.nan, ValueError, r"margin must be finite"), ("0.1", TypeError, r"margin must be a real number"), (2.5, ValueError, r"Xmax = 6 must be larger than 2 \(r \+ margin\) = 6"), (2.0, ValueError, r"Ymax = 5 must be larger than 2 \(r \+ margin\) = 5")],
)
def test_bad_margins(margin, error, fragment):
    with pytest.raises(error, match=fragment):
        World(0.5, 6.0, 5.0, [], margin=margin)
    with pytest.raises(error, match=fragment):
        diskplan.CircularMobileRobotPathPlanning(0.5, 6.0, 5.0, [], margin=margin)
