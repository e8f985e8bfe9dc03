"""diskplan.check_path against the tests' own Fraction-exact checker (tests/oracles.py), on
random paths and on tangencies built exactly (dyadic numbers: touching, one ulp inside,
one ulp outside); and what its verdict says about every kind of bad path."""

from __future__ import annotations

import math

import numpy as np
import pytest

from oracles import exact_point_free, exact_segment_free

import diskplan.checking.pairs as pairs
from diskplan import COURSE_EXAMPLE, CircularMobileRobotPathPlanning, World, check_path


# ------------------------------------------------------------------ the cases
def _random_world(rng):
    X, Y = float(rng.uniform(2, 20)), float(rng.uniform(2, 20))
    r = float(rng.choice([0.0, rng.uniform(0.01, 0.1) * min(X, Y)]))
    n = int(rng.integers(1, 25))
    obstacles = [(float(rng.uniform(-1, X + 1)), float(rng.uniform(-1, Y + 1)), float(rng.uniform(0.05, 0.15) * min(X, Y))) for _ in range(n)]
    return r, X, Y, obstacles


def _dyadic_world(rng):
    """Every number a multiple of 1/32, so r + r_o, X - r and the tangents below are exact."""
    X, Y = int(rng.integers(8, 20)) * 1.0, int(rng.integers(8, 20)) * 1.0
    r = int(rng.integers(0, 16)) / 32
    obstacles = []
    for _ in range(int(rng.integers(2, 8))):
        m = int(rng.integers(2, 12))  # the reach r + r_o = 5 m / 32: the 3-4-5 tangent is exact
        ro = 5 * m / 32 - r
        if ro > 0:
            obstacles.append((int(rng.integers(0, 32 * X)) / 32, int(rng.integers(0, 32 * Y)) / 32, ro))
    return r, X, Y, obstacles or [(X / 2, Y / 2, 5 / 32)]


def _nudge(v, way):
    return v if way == 0 else math.nextafter(v, math.inf if way > 0 else -math.inf)


def _tangent_paths(rng, world):
    """Segments touching an obstacle exactly (horizontal, vertical, along (3, 4)), pushed
    one ulp in or out; segments ending exactly on a C-space circle; vertices on the box's
    edges and one ulp outside; points on a circle."""
    r, X, Y, obstacles = world
    out = []
    for cx, cy, ro in obstacles:
        reach = ro + r  # exact (dyadic)
        half = int(rng.integers(1, 40)) / 16
        way = int(rng.integers(-1, 2))
        y = _nudge(cy + reach, way)
        out.append([(cx - half, y), (cx + half, y)])
        x = _nudge(cx - reach, way)
        out.append([(x, cy - half), (x, cy + half)])
        m = reach * 32 / 5
        tx, ty = cx + 4 * m / 32, cy - 3 * m / 32  # c + reach (4, -3) / 5: the tangent point
        q = int(rng.integers(1, 20)) / 16
        a, b = (tx - 3 * q, ty - 4 * q), (tx + 3 * q, ty + 4 * q)
        if way:
            a = (_nudge(a[0], way), a[1]) if rng.integers(2) else (a[0], _nudge(a[1], -way))
        out.append([a, b])
        # Ending exactly on the circle (touching), or one ulp short of it, from outside.
        end = (_nudge(cx + reach, max(way, 0)), cy)
        out.append([(cx + reach + half, cy + half), end])
        out.append([(cx + reach, _nudge(cy, way))])  # a one-point path on the circle
    for _ in range(3):
        way = int(rng.integers(-1, 2))
        edge = [(_nudge(r, -way), float(rng.uniform(r, Y - r))), (_nudge(X - r, way), float(rng.uniform(r, Y - r)))]
        out.append(edge)
        out.append([(float(rng.uniform(r, X - r)), _nudge(r, -way)), (float(rng.uniform(r, X - r)), _nudge(Y - r, way))])
    return out


def _random_paths(rng, world, count):
    r, X, Y, _ = world
    paths = []
    for _ in range(count):
        m = int(rng.integers(1, 6))
        points = [(float(rng.uniform(r - 0.05 * X, X - r + 0.05 * X)), float(rng.uniform(r - 0.05 * Y, Y - r + 0.05 * Y))) for _ in range(m)]
        if m > 1 and rng.integers(4) == 0:
            points[1] = points[0]  # a zero-length segment
        paths.append(points)
    return paths


def _cases():
    rng = np.random.default_rng(16)
    cases = []
    for _ in range(25):
        world = _random_world(rng)
        cases += [(world, p, "random") for p in _random_paths(rng, world, 24)]
    for _ in range(40):
        world = _dyadic_world(rng)
        cases += [(world, p, "tangent") for p in _tangent_paths(rng, world)]
        cases += [(world, p, "random") for p in _random_paths(rng, world, 4)]
    return cases


CASES = _cases()


def _oracle_segments(world, path):
    """Per segment (or the one point): free under tests/oracles.py."""
    r, X, Y, obstacles = world
    if len(path) == 1:
        return [exact_point_free(path[0], r, X, Y, obstacles)]
    return [exact_segment_free(a, b, r, X, Y, obstacles) for a, b in zip(path, path[1:])]


_WORLDS: dict = {}


def _verdict_segments(world, path):
    """Per segment: free according to check_path's violations."""
    r, X, Y, obstacles = world
    key = id(world)
    if key not in _WORLDS:
        _WORLDS[key] = World(r, X, Y, obstacles)
    verdict = check_path(_WORLDS[key], None, None, path, max_violations=10_000)
    assert verdict.omitted == 0
    bad_vertices = {v.vertex for v in verdict.violations if v.kind == "box"}
    hit = {v.segment for v in verdict.violations if v.kind == "collision" and v.segment is not None}
    if len(path) == 1:
        return verdict, [not verdict.violations]
    return verdict, [i not in hit and i not in bad_vertices and i + 1 not in bad_vertices for i in range(len(path) - 1)]


_ORACLE: list = []


def _disagreements(every: int = 1):
    if not _ORACLE:
        _ORACLE.extend(_oracle_segments(world, path) for world, path, _ in CASES)
    wrong = []
    for (world, path, _), expected in list(zip(CASES, _ORACLE))[::every]:
        verdict, got = _verdict_segments(world, path)
        if got != expected or verdict.valid != all(expected):
            wrong.append((world, path, expected, got))
    return wrong


def test_the_cases_are_many_and_near_ties_both_ways():
    tangents = [c for c in CASES if c[2] == "tangent"]
    assert len(CASES) >= 1000 and len(tangents) >= 400
    outcomes = [all(_oracle_segments(world, path)) for world, path, _ in tangents]
    assert len(tangents) >= 400
    assert 0.2 < sum(outcomes) / len(outcomes) < 0.8  # touching/inside and outside both occur


def test_check_path_agrees_with_the_exact_oracle():
    assert _disagreements() == []


def test_check_path_agrees_with_the_exact_oracle_through_its_grid(monkeypatch):
    # The grid that culls (segment, obstacle) pairs for big inputs, forced on for all.
    monkeypatch.setattr(pairs, "ALL_PAIRS_LIMIT", 0)
    assert _disagreements(every=3) == []


@pytest.mark.parametrize("limit", [pairs.ALL_PAIRS_LIMIT, 0])  # all pairs, and the grid
def test_large_inputs_agree_with_the_oracle_on_a_sample(monkeypatch, limit):
    monkeypatch.setattr(pairs, "ALL_PAIRS_LIMIT", limit)
    rng = np.random.default_rng(3)
    obstacles = [(float(x), float(y), 0.05) for x, y in rng.uniform(0, 50, (700, 2))]
    world = World(0.02, 50.0, 50.0, obstacles)
    path = [tuple(map(float, q)) for q in rng.uniform(1, 49, (700, 2))]
    verdict = check_path(world, None, None, path, max_violations=100_000)
    hit = {v.segment for v in verdict.violations if v.kind == "collision"}
    for i in rng.choice(len(path) - 1, 60, replace=False).tolist():
        assert (i not in hit) == exact_segment_free(path[i], path[i + 1], 0.02, 50.0, 50.0, obstacles), i


# ------------------------------------------------------------------ the verdict
COURSE = COURSE_EXAMPLE


def test_a_valid_path_and_what_is_accepted():
    path = [(1.0, 1.0), (1.0, 4.2), (5.0, 3.0)]
    planner = CircularMobileRobotPathPlanning(COURSE.robot_radius, COURSE.Xmax, COURSE.Ymax, COURSE.obstacles, seed=0)
    _, p = planner.plan(COURSE.qI, COURSE.qG)
    for world in (COURSE, World(COURSE.robot_radius, COURSE.Xmax, COURSE.Ymax, COURSE.obstacles), planner, COURSE.to_json()):
        verdict = check_path(world, COURSE.qI, COURSE.qG, p)
        assert verdict and verdict.valid and verdict.violations == [] and verdict.vertices == len(p)
        assert verdict.length == pytest.approx(sum(math.dist(a, b) for a, b in zip(p, p[1:])))
    assert str(check_path(COURSE, COURSE.qI, COURSE.qG, p)).startswith(f"valid path: {len(p)} vertices")
    # (1, 4.2) -> (5, 3) passes the upper obstacle (2.5, 3, 0.5): too close
    assert not check_path(COURSE, COURSE.qI, COURSE.qG, path)
    array = np.array(p)
    verdict = check_path(COURSE, (1, 1, 0.3), (5, 3, 2.0), array)
    assert verdict.valid and any("numpy array" in n for n in verdict.notes)
    verdict = check_path(COURSE, COURSE.qI, COURSE.qG, tuple((x, y, 0.0) for x, y in p))
    assert verdict.valid and any("headings" in n and "ignored" in n for n in verdict.notes) and any("tuple, not a list" in n for n in verdict.notes)
    verdict = check_path(COURSE, COURSE.qI, COURSE.qG, [np.array(q) for q in p])
    assert verdict.valid and any("numpy array vertices" in n for n in verdict.notes)


def test_a_collision_names_the_segment_the_obstacle_and_the_clearance():
    verdict = check_path(COURSE, COURSE.qI, COURSE.qG, [(1.0, 1.0), (5.0, 3.0)])
    assert not verdict and verdict.kinds == ["collision"]
    (v,) = verdict.violations
    assert (v.segment, v.obstacle, v.required) == (0, 0, 0.0)
    # distance from (3, 1.5) to the line through (1, 1) and (5, 3), minus r_o and r
    assert v.clearance == pytest.approx(0.5 / math.sqrt(1.25) - 1.12 - 0.5)
    assert "segment 0" in v.message and "obstacle 0" in v.message and "overlaps" in v.message
    assert v.point == pytest.approx((2.8, 1.9))


def test_touching_is_a_collision_and_one_ulp_away_is_not():
    world = World(0.25, 8.0, 8.0, [(4.0, 4.0, 0.75)])  # reach exactly 1
    touching = check_path(world, None, None, [(2.0, 5.0), (6.0, 5.0)])
    assert not touching and "touches obstacle 0" in touching.violations[0].message and touching.violations[0].clearance == 0.0
    assert check_path(world, None, None, [(2.0, math.nextafter(5.0, 9)), (6.0, math.nextafter(5.0, 9))])
    assert not check_path(world, None, None, [(2.0, math.nextafter(5.0, 0)), (6.0, 5.0)])


def test_box_violations_name_the_wall():
    verdict = check_path(COURSE, None, None, [(0.4, 1.0), (1.0, 1.0), (1.0, 4.6)])
    walls = [(v.vertex, v.wall) for v in verdict.violations if v.kind == "box"]
    assert walls == [(0, "left"), (2, "top")]
    assert verdict.violations[0].clearance == pytest.approx(-0.1) and "crosses the left wall" in verdict.violations[0].message
    assert check_path(COURSE, None, None, [(0.5, 1.0), (1.0, 4.5)])  # on the box's edges: allowed


def test_endpoints():
    verdict = check_path(COURSE, COURSE.qI, COURSE.qG, [(5.0, 3.0), (1.0, 1.0)])
    assert verdict.kinds[:2] == ["start", "goal"]
    assert "p[0] = (5, 3) is not qI's position (1, 1)" in verdict.violations[0].message
    near = [(1.0 + 1e-12, 1.0), (1.0, 4.2), (2.5, 4.4), (5.0, 3.0)]
    assert check_path(COURSE, COURSE.qI, COURSE.qG, near).kinds == ["start"]
    assert check_path(COURSE, COURSE.qI, COURSE.qG, near, endpoint_tolerance=1e-9)


@pytest.mark.parametrize(
    "path, kind, words",
    [
        (None, "type", "the path is None"),
        ("[(1, 1)]", "type", "a str"),
        ({"p": 1}, "type", "a dict"),
        ((q for q in [(1, 1)]), "type", "a generator"),
        (np.zeros(2), "type", "shape (2,)"),
        ([], "empty", "empty"),
        (np.empty((0, 2)), "empty", "empty"),
        ([(1, 1), (1, 2, 3, 4)], "shape", "vertex 1 has 4 entries"),
        ([(1, 1), "ab"], "shape", "vertex 1 is a str"),
        ([(1, 1), (True, 2)], "shape", "vertex 1: entry 0 is a bool"),
        ([(1, 1), (float("nan"), 2)], "shape", "not finite"),
        ([(1, 1), 3.0], "shape", "vertex 1 is a float"),
        (np.array([[1.0, 1.0], [np.inf, 2.0]]), "shape", "not finite"),
    ],
)
def test_bad_shapes_are_violations_not_exceptions(path, kind, words):
    verdict = check_path(COURSE, COURSE.qI, COURSE.qG, path)
    assert not verdict and verdict.kinds == [kind] and verdict.length is None
    assert words in verdict.violations[0].message, verdict.violations[0].message


def test_bad_world_or_query_raise():
    with pytest.raises(TypeError, match="robot_radius, Xmax, Ymax and obstacles"):
        check_path(42, (1, 1), (5, 3), [(1, 1)])
    with pytest.raises(ValueError, match="qI must have 2 or 3 entries"):
        check_path(COURSE, (1,), (5, 3), [(1, 1)])
    with pytest.raises(TypeError, match="qG"):
        check_path(COURSE, (1, 1), "goal", [(1, 1)])
    with pytest.raises(ValueError, match="endpoint_tolerance"):
        check_path(COURSE, (1, 1), (5, 3), [(1, 1)], endpoint_tolerance=-1)


def test_the_margin_counts():
    path = [(1.0, 1.0), (1.0, 4.2), (2.5, 4.4), (5.0, 3.0)]
    assert check_path(COURSE, COURSE.qI, COURSE.qG, path)
    verdict = check_path(COURSE, COURSE.qI, COURSE.qG, path, margin=0.2)
    assert not verdict and all(v.required == pytest.approx(0.2) for v in verdict.violations)
    assert "margin" in verdict.violations[0].message
    assert not check_path(World(0.5, 6, 5, COURSE.obstacles, margin=0.2), None, None, path)


def test_max_violations_lists_some_and_counts_all():
    world = World(0.1, 10.0, 10.0, [(float(x), 5.0, 0.2) for x in range(1, 10)])
    verdict = check_path(world, None, None, [(0.5, 5.0), (9.5, 5.0)], max_violations=3)
    assert len(verdict.violations) == 3 and verdict.omitted == 6 and "and 6 more" in str(verdict)
    outside = [(0.05, 0.01 * i) for i in range(1, 60)]  # 59 vertices beyond the left wall
    verdict = check_path(world, None, None, outside, max_violations=5)
    assert [v.kind for v in verdict.violations] == ["box"] * 5 and verdict.omitted >= 54


def _distance(a, b, c):
    """The test's own segment-to-point distance (floats)."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    length_sq = dx * dx + dy * dy
    t = 0.0 if length_sq == 0 else min(1.0, max(0.0, ((c[0] - a[0]) * dx + (c[1] - a[1]) * dy) / length_sq))
    return math.hypot(a[0] + t * dx - c[0], a[1] + t * dy - c[1])


@pytest.mark.parametrize("seed", range(4))
def test_the_grid_cull_keeps_every_pair_that_can_touch(seed):
    rng = np.random.default_rng(seed)
    n, k = 600, int(rng.integers(450, 900))
    centres = rng.uniform(0, 60, (n, 2))
    reach = rng.uniform(0.05, 1.5, n) ** 2
    starts = rng.uniform(-5, 65, (k, 2))
    ends = starts + rng.normal(0, [0.5, 3, 12, 30][seed], (k, 2))
    seg, disk = pairs.grid_pairs(starts, ends, centres, reach)
    found = set(zip(seg.tolist(), disk.tolist()))
    assert len(found) == len(seg) and list(seg) == sorted(seg)
    assert len(found) < k * n  # culled
    needed = {(i, j) for i in range(k) for j in np.flatnonzero(np.hypot(*(centres - (starts[i] + ends[i]) / 2).T) <= reach + np.hypot(*(ends[i] - starts[i])) / 2 + 1).tolist()
              if _distance(starts[i], ends[i], centres[j]) <= reach[j] * (1 + 1e-9)}
    assert needed and needed <= found
