"""diskplan.random_world: worlds pinned bit for bit (the stability promise), their answers
checked by the tests' own oracles (tests/oracles.py), JSON round trips, and
diskplan.testing.random_layouts for parametrized tests."""

from __future__ import annotations

import math

import pytest

from oracles import brute_force_shortest_length, certificate_problems, exact_point_free

from diskplan import load_world, random_world, save_world
from diskplan.random_worlds import WORLD_KINDS, GeneratedWorld, StableRandom, _cos_sin, derive_seed, world_series
from diskplan.testing import random_layouts


def test_the_generator_is_pinned():
    # splitmix64's published first outputs for seed 0, and the derivation of seeds.
    rng = StableRandom(0)
    assert [rng.next64() for _ in range(3)] == [16294208416658607535, 7960286522194355700, 487617019471545679]
    assert derive_seed(0) == 3220344897584144929 and derive_seed(7, 1, 2) == 1084496928725450663
    assert derive_seed(1 << 70) != derive_seed(0)
    rng = StableRandom(5)
    values = [rng.random() for _ in range(1000)]
    assert all(0.0 <= v < 1.0 for v in values) and all(v * 2**53 == int(v * 2**53) for v in values)
    assert {StableRandom(9).integer(3, 5) for _ in range(1)} <= {3, 4, 5}


#: (kind, solvable, attempt, r, Xmax, Ymax, len(obstacles), first obstacle, last obstacle, qI, qG)
#: of random_world(11, kind, solvable): generator version 1. These must never change.
PINNED = [
    ("uniform", True, 0, 0.692, 9.94, 7.58, 2, (0.462, 5.113, 1.02), (0.585, 6.177, 1.174), (6.1225, 4.451, -2.9706), (8.0791, 2.7894, -1.1093)),
    ("uniform", False, 55, 0.631, 8.39, 9.55, 9, (4.496, 8.282, 1.438), (3.242, 2.907, 0.761), (2.7277, 5.1426, -2.3454), (6.9772, 7.2435, 0.5258)),
    ("forest", True, 0, 0.3, 19.81, 14.09, 51, (13.225, 13.218, 0.521), (16.392, 3.276, 0.284), (0.8824, 0.949, 1.8044), (17.4, 11.4767, 2.3121)),
    ("forest", False, 2, 0.209, 12.07, 11.72, 41, (3.529, -0.742, 0.835), (1.343, 4.769, 0.437), (2.6624, 0.3486, -0.4024), (9.4104, 9.0698, 1.643)),
    ("narrow_gap", True, 0, 0.203125, 12.5, 7.75, 13, (7.5, -1.9970703125, 0.5625), (8.125, 7.1875, 0.423828125), (4.6484375, 6.4423828125, 3.0281), (10.7529296875, 6.4140625, 1.2242)),
    ("narrow_gap", False, 0, 0.203125, 12.5, 7.75, 17, (-1.8154296875, 3.6875, 0.5625), (11.5625, 6.375, 0.37841796875), (10.478515625, 1.880859375, 1.2242), (10.4306640625, 7.4912109375, -1.5321)),
    ("enclosed_goal", True, 0, 0.163, 11.54, 8.69, 17, (8.3601, 5.5447, 0.309), (11.199, 7.611, 0.364), (3.4353, 2.1413, -2.5855), (8.861, 3.7312, 0.9546)),
    ("enclosed_goal", False, 0, 0.163, 11.54, 8.69, 13, (9.0683, 5.5426, 0.309), (9.6944, 5.2116, 0.309), (6.8228, 5.6395, 2.8635), (8.9094, 4.5717, -2.0542)),
]


@pytest.mark.parametrize("pinned", PINNED, ids=lambda p: f"{p[0]}-{p[1]}")
def test_worlds_are_pinned_bit_for_bit(pinned):
    kind, solvable = pinned[:2]
    w = random_world(11, kind, solvable, optimum=False)
    got = (kind, w.solvable, w.extra["attempt"], w.robot_radius, w.Xmax, w.Ymax, len(w.obstacles), w.obstacles[0], w.obstacles[-1], w.qI, w.qG)
    assert got == pinned  # == on floats: bit for bit
    assert w.name == f"{kind}-11-{'path' if solvable else 'nopath'}" and w.extra["generator"] == "diskplan.random_world/1"


def test_cos_sin_series_is_accurate():
    for k in range(-40, 41):
        a = k * math.pi / 40
        c, s = _cos_sin(a)
        assert abs(c - math.cos(a)) < 1e-15 and abs(s - math.sin(a)) < 1e-15


WORLDS = [random_world(seed, kind, wish) for seed in (1, 2) for kind in WORLD_KINDS for wish in (True, False)]


@pytest.mark.parametrize("world", WORLDS, ids=str)
def test_the_known_answer_is_right(world):
    args = (world.robot_radius, world.Xmax, world.Ymax, world.obstacles)
    assert exact_point_free(world.qI, *args) and exact_point_free(world.qG, *args)
    assert len(world.qI) == len(world.qG) == 3
    if world.solvable:
        assert world.certificate is None and "barrier" not in world.extra
        if world.kind != "forest" or world.extra["seed"] == 1:  # the O(n^3) oracle: one forest
            assert world.optimal_length == pytest.approx(brute_force_shortest_length(*args, world.qI, world.qG), rel=1e-9)
    else:
        assert world.optimal_length is None and world.extra["barrier"] == list(world.certificate.chain)
        assert certificate_problems(world.certificate, *args, world.qI, world.qG) == []


def test_a_narrow_gap_closed_by_a_tangency_is_exact():
    # Dyadic worlds: the tangency is exact in floats, so "touching closes the gap" is tested.
    tangent = [w for w in (random_world(s, "narrow_gap", False, optimum=False) for s in range(12)) if "tangency" in w.note]
    assert tangent
    for w in tangent:
        assert certificate_problems(w.certificate, w.robot_radius, w.Xmax, w.Ymax, w.obstacles, w.qI, w.qG) == []


def test_worlds_round_trip_through_world_files(tmp_path):
    for world in WORLDS[:8]:
        path = tmp_path / f"{world.name}.json"
        save_world(world, str(path))
        loaded = load_world(str(path))
        assert loaded.extra["optimal_length" if world.solvable else "barrier"] == world.extra["optimal_length" if world.solvable else "barrier"]
        again = GeneratedWorld.from_scenario(loaded)
        assert again == world and again.optimal_length == world.optimal_length
        assert (again.certificate is None) == (world.certificate is None)


def test_a_world_file_whose_answer_is_wrong_is_refused(tmp_path):
    world = random_world(3, "enclosed_goal", False, optimum=False)
    world.solvable = True
    save_world(world, str(tmp_path / "w.json"))
    with pytest.raises(ValueError, match="solvable = True, but no path exists"):
        GeneratedWorld.from_scenario(load_world(str(tmp_path / "w.json")))


@pytest.mark.parametrize(
    "call, error, words",
    [
        (lambda: random_world(-1), ValueError, "seed"),
        (lambda: random_world(1.5), ValueError, "seed"),
        (lambda: random_world(1, "maze"), ValueError, "kind must be one of"),
        (lambda: random_world(1, solvable="yes"), TypeError, "solvable"),
        (lambda: random_world(1, n_obstacles=-2), ValueError, "n_obstacles"),
        (lambda: world_series(3, kinds=()), ValueError, "kinds"),
        (lambda: random_layouts(2, solvable="sometimes"), ValueError, "solvable"),
    ],
)
def test_bad_arguments(call, error, words):
    with pytest.raises(error, match=words):
        call()


def test_obstacle_counts_and_wishes():
    assert len(random_world(4, "uniform", n_obstacles=7, optimum=False).obstacles) == 7
    assert len(random_world(4, "forest", n_obstacles=33, optimum=False).obstacles) == 33
    for kind in WORLD_KINDS:
        for wish in (True, False):
            assert random_world(8, kind, wish, optimum=False).solvable is wish


def test_random_layouts_for_pytest():
    layouts = random_layouts(8, seed=1)
    assert [str(w) for w in layouts] == [f"{k}-{1_000_000 + i}-{'path' if i < 4 else 'nopath'}" for i, k in enumerate(WORLD_KINDS * 2)]
    assert [w.solvable for w in layouts] == [True] * 4 + [False] * 4
    assert all(w.optimal_length is None for w in layouts)  # optimum=False by default
    assert [w.solvable for w in random_layouts(3, 2, "forest", solvable=False)] == [False] * 3
    assert layouts == random_layouts(8, seed=1)
