"""geometry.py against brute force and exact hand cases.

Brute force here means dense sampling of the segment parameter with a Lipschitz bound:
if f(t) is Lipschitz with constant L on [0, 1], its true minimum lies within
L / (2 (N - 1)) below the minimum over N equally spaced samples. The oracles use only
plain numpy arithmetic written in this file, never the package's functions.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import geometry

N_SAMPLES = 20_001
TS = np.linspace(0.0, 1.0, N_SAMPLES)

coord = st.floats(min_value=-50.0, max_value=50.0, allow_nan=False, allow_infinity=False)
point = st.tuples(coord, coord)
# Small integers make exact ties: endpoints on each other, collinear and axis-parallel segments.
grid_point = st.tuples(st.integers(-4, 4).map(float), st.integers(-4, 4).map(float))
any_point = st.one_of(point, grid_point)
radius = st.floats(min_value=1e-3, max_value=30.0, allow_nan=False)

FAST = settings(deadline=None, max_examples=150)


def _arr(p):
    return np.asarray(p, dtype=float)


def _scale(*points) -> float:
    return max([1.0] + [abs(float(c)) for p in points for c in np.ravel(p)])


def _brute_point_segment(p, a, b):
    """(min sampled distance, Lipschitz slack) from p to segment a-b."""
    p, a, b = _arr(p), _arr(a), _arr(b)
    samples = a + TS[:, None] * (b - a)
    d = np.hypot(samples[:, 0] - p[0], samples[:, 1] - p[1])
    return float(d.min()), float(np.hypot(*(b - a))) / (2 * (N_SAMPLES - 1))


def _own_point_segment_distance(points, a, b):
    """Distance from each of ``points`` (k, 2) to segment a-b: this file's own projection."""
    points, a, b = _arr(points).reshape(-1, 2), _arr(a), _arr(b)
    d = b - a
    length_sq = d @ d
    if length_sq == 0.0:
        return np.hypot(points[:, 0] - a[0], points[:, 1] - a[1])
    t = np.clip(((points - a) @ d) / length_sq, 0.0, 1.0)
    closest = a + t[:, None] * d
    return np.hypot(points[:, 0] - closest[:, 0], points[:, 1] - closest[:, 1])


# ------------------------------------------------------------- nearest point / D_pls
@FAST
@given(p=any_point, a=any_point, b=any_point)
def test_nearest_point_on_segment_matches_brute_force(p, a, b):
    near, t = geometry.nearest_point_on_segment(p, a, b)
    near, t = _arr(near), float(t)
    pa, aa, ba = _arr(p), _arr(a), _arr(b)
    tol = 1e-9 * _scale(p, a, b)
    assert near.shape == (2,)
    assert 0.0 <= t <= 1.0
    assert np.allclose(near, aa + t * (ba - aa), rtol=0, atol=tol)
    d = float(np.hypot(*(pa - near)))
    brute, slack = _brute_point_segment(p, a, b)
    assert d <= brute + tol
    assert d >= brute - slack - tol
    # First-order optimality of the clamped projection, checked on its own.
    direction = ba - aa
    g = float((pa - near) @ direction)
    length = float(np.hypot(*direction))
    # (A segment whose squared length underflows to 0 counts as a point: no condition on t.)
    if length * length > 1e-280:
        if 0.0 < t < 1.0:
            assert abs(g) <= tol * length
        elif t == 0.0:
            assert g <= tol * length
        else:
            assert g >= -tol * length


@FAST
@given(p=any_point, a=any_point, b=any_point)
def test_point_segment_distance_matches_brute_force(p, a, b):
    d = float(geometry.point_segment_distance(p, a, b))
    d_sq = float(geometry.point_segment_distance_sq(p, a, b))
    tol = 1e-9 * _scale(p, a, b)
    brute, slack = _brute_point_segment(p, a, b)
    assert brute - slack - tol <= d <= brute + tol
    assert math.isclose(d_sq, d * d, rel_tol=1e-12, abs_tol=tol * tol)


@FAST
@given(p=any_point, a=any_point)
def test_degenerate_segment_is_its_point(p, a):
    near, t = geometry.nearest_point_on_segment(p, a, a)
    assert float(t) == 0.0
    assert tuple(_arr(near)) == (float(a[0]), float(a[1]))
    # abs_tol: distances below 1e-150 may underflow when squared.
    assert math.isclose(float(geometry.point_segment_distance(p, a, a)), math.hypot(p[0] - a[0], p[1] - a[1]), rel_tol=1e-12, abs_tol=1e-150)


def test_nearest_point_hand_cases():
    near, t = geometry.nearest_point_on_segment((0.0, 1.0), (-1.0, 0.0), (1.0, 0.0))
    assert float(t) == 0.5 and tuple(_arr(near)) == (0.0, 0.0)
    near, t = geometry.nearest_point_on_segment((5.0, 3.0), (-1.0, 0.0), (1.0, 0.0))
    assert float(t) == 1.0 and tuple(_arr(near)) == (1.0, 0.0)
    near, t = geometry.nearest_point_on_segment((-7.0, -3.0), (-1.0, 0.0), (1.0, 0.0))
    assert float(t) == 0.0 and tuple(_arr(near)) == (-1.0, 0.0)
    # A point on the segment is its own nearest point, at distance 0.
    assert float(geometry.point_segment_distance((0.25, 0.0), (-1.0, 0.0), (1.0, 0.0))) == 0.0
    assert float(geometry.point_segment_distance((3.0, 4.0), (0.0, 0.0), (0.0, 0.0))) == 5.0


@FAST
@given(ps=st.lists(any_point, min_size=1, max_size=20), a=any_point, b=any_point)
def test_point_segment_functions_broadcast_over_many_points(ps, a, b):
    points = _arr(ps)
    near, t = geometry.nearest_point_on_segment(points, a, b)
    assert near.shape == (len(ps), 2) and np.shape(t) == (len(ps),)
    d = geometry.point_segment_distance(points, a, b)
    assert np.shape(d) == (len(ps),)
    expected = _own_point_segment_distance(points, a, b)
    assert np.allclose(d, expected, rtol=1e-9, atol=1e-9 * _scale(ps, a, b))
    one_by_one = [float(geometry.point_segment_distance(p, a, b)) for p in ps]
    assert np.array_equal(d, one_by_one)


def test_euclidean_distance():
    assert geometry.euclidean_distance((0, 0), (3, 4)) == 5.0
    assert type(geometry.euclidean_distance((0, 0), (3, 4))) is float
    assert geometry.get_euclidean_distance((1, 1), (1, 1)) == 0.0
    many = geometry.euclidean_distance(np.zeros((3, 2)), np.array([[3, 4], [0, 1], [5, 12]]))
    assert np.array_equal(many, [5.0, 1.0, 13.0])


# ----------------------------------------------------------------------- D_lsls
def _brute_segment_segment(a1, b1, a2, b2):
    """(min sampled distance, slack): points of segment 1 sampled, exact distance to segment 2."""
    a1, b1 = _arr(a1), _arr(b1)
    samples = a1 + TS[:, None] * (b1 - a1)
    d = _own_point_segment_distance(samples, a2, b2)
    return float(d.min()), float(np.hypot(*(b1 - a1))) / (2 * (N_SAMPLES - 1))


@FAST
@given(a1=any_point, b1=any_point, a2=any_point, b2=any_point)
def test_segment_segment_distance_matches_brute_force(a1, b1, a2, b2):
    d = float(geometry.segment_segment_distance(a1, b1, a2, b2))
    tol = 1e-9 * _scale(a1, b1, a2, b2)
    brute12, slack12 = _brute_segment_segment(a1, b1, a2, b2)
    brute21, slack21 = _brute_segment_segment(a2, b2, a1, b1)
    # Each sampled minimum is an upper bound; the better Lipschitz bound is a lower bound.
    assert d <= min(brute12, brute21) + tol
    assert d >= max(brute12 - slack12, brute21 - slack21) - tol
    # Symmetric, and independent of each segment's direction.
    for other in ((a2, b2, a1, b1), (b1, a1, a2, b2), (a1, b1, b2, a2)):
        assert math.isclose(float(geometry.segment_segment_distance(*other)), d, rel_tol=1e-12, abs_tol=tol)


@FAST
@given(a1=any_point, b1=any_point, a2=any_point, b2=any_point)
def test_segments_intersect_agrees_with_distance(a1, b1, a2, b2):
    crosses = bool(geometry.segments_intersect(a1, b1, a2, b2))
    brute12, slack12 = _brute_segment_segment(a1, b1, a2, b2)
    tol = 1e-9 * _scale(a1, b1, a2, b2)
    if crosses:
        assert brute12 <= 2 * slack12 + tol
        assert float(geometry.segment_segment_distance(a1, b1, a2, b2)) == 0.0
    if brute12 - slack12 > tol:
        assert not crosses


@pytest.mark.parametrize(
    "a1, b1, a2, b2, expected",
    [
        ((-1, -1), (1, 1), (-1, 1), (1, -1), 0.0),  # an X: proper crossing
        ((0, 0), (2, 0), (1, 0), (1, 3), 0.0),  # T-junction: an endpoint on the other's interior
        ((0, 0), (2, 0), (2, 0), (3, 5), 0.0),  # sharing an endpoint
        ((0, 0), (3, 0), (1, 0), (5, 0), 0.0),  # collinear, overlapping
        ((0, 0), (1, 0), (3, 0), (5, 0), 2.0),  # collinear, disjoint
        ((0, 0), (4, 0), (1, 2), (3, 2), 2.0),  # parallel, offset 2
        ((0, 0), (0, 0), (3, 4), (3, 4), 5.0),  # two points
        ((1, 0), (1, 0), (0, 0), (2, 0), 0.0),  # a point on a segment
        ((0, 3), (0, 3), (-1, 0), (1, 0), 3.0),  # a point above a segment
        ((0, 0), (1, 1), (3, 0), (0, 3), math.sqrt(0.5)),  # skew, closest at an endpoint
    ],
)
def test_segment_segment_distance_hand_cases(a1, b1, a2, b2, expected):
    d = float(geometry.segment_segment_distance(a1, b1, a2, b2))
    assert math.isclose(d, expected, rel_tol=1e-12, abs_tol=1e-15)


def test_segments_intersect_only_proper_crossings():
    assert geometry.segments_intersect((-1, -1), (1, 1), (-1, 1), (1, -1))
    assert not geometry.segments_intersect((0, 0), (2, 0), (1, 0), (1, 3))  # touching: not proper
    assert not geometry.segments_intersect((0, 0), (1, 0), (0, 1), (1, 1))
    many = geometry.segments_intersect(np.array([[-1.0, -1.0], [0.0, 0.0]]), np.array([[1.0, 1.0], [1.0, 0.0]]), (-1.0, 1.0), (1.0, -1.0))
    assert many.tolist() == [True, False]


# ------------------------------------------------------------------ first contact
def _first_contact_violations(a, b, c, R, t_star):
    """Why t_star is not the first parameter at which a + t (b - a) enters disk (c, R), if it is not.

    q(t) = |a + t d - c|^2 - R^2 (inside iff <= 0), q'(t) its derivative (approaching iff <= 0).
    The first contact is the smallest t in [0, 1] with q(t) <= 0 and q'(t) <= 0, or inf.
    """
    a, b, c = _arr(a), _arr(b), _arr(c)
    d = b - a
    f = a - c
    scale = max(float(np.hypot(*f)), float(np.hypot(*d)), R, 1e-300)
    tol_q = 1e-9 * scale * scale

    def q(t):
        w = f + np.multiply.outer(t, d)
        return w[..., 0] ** 2 + w[..., 1] ** 2 - R * R

    def dq(t):
        w = f + np.multiply.outer(t, d)
        return 2.0 * (w[..., 0] * d[0] + w[..., 1] * d[1])

    qs, dqs = q(TS), dq(TS)
    problems = []
    if math.isinf(t_star):
        deep = (qs < -tol_q) & (dqs < -tol_q)
        if deep.any():
            problems.append(f"inf, but at t = {TS[deep][0]} the point is inside and approaching")
        return problems
    if not 0.0 <= t_star <= 1.0:
        return [f"t = {t_star} outside [0, 1]"]
    if q(t_star) > tol_q:
        problems.append(f"at t = {t_star} the point is outside (q = {q(t_star)})")
    if dq(t_star) > tol_q:
        problems.append(f"at t = {t_star} the point moves away (q' = {dq(t_star)})")
    if t_star > 0.0:
        if abs(q(t_star)) > tol_q:
            problems.append(f"t = {t_star} > 0 is not on the circle (q = {q(t_star)})")
        earlier = TS < t_star - 1e-12
        if (qs[earlier] < -tol_q).any():
            problems.append(f"the point is inside before t = {t_star}")
    return problems


@settings(deadline=None, max_examples=200)
@given(a=any_point, b=any_point, c=any_point, R=radius)
def test_first_contact_matches_brute_force(a, b, c, R):
    t = geometry.first_contact(a, b, np.array([c]), np.array([R]))
    assert t.shape == (1,)
    t = float(t[0])
    if a == b:
        assert math.isinf(t)
    assert _first_contact_violations(a, b, c, R, t) == []


@settings(deadline=None, max_examples=60)
@given(a=any_point, b=any_point, disks=st.lists(st.tuples(any_point, radius), min_size=0, max_size=12))
def test_first_contact_is_vectorised_over_disks(a, b, disks):
    centres = np.array([c for c, _ in disks], dtype=float).reshape(-1, 2)
    radii = np.array([R for _, R in disks], dtype=float)
    t = geometry.first_contact(a, b, centres, radii)
    assert t.shape == (len(disks),)
    for k, (c, R) in enumerate(disks):
        alone = float(geometry.first_contact(a, b, centres[k : k + 1], radii[k : k + 1])[0])
        assert t[k] == alone
        assert _first_contact_violations(a, b, c, R, float(t[k])) == []


@pytest.mark.parametrize(
    "a, b, c, R, expected",
    [
        ((-3, 0), (1, 0), (0, 0), 1, 0.5),  # enters the unit disk at x = -1
        ((-3, 0), (-1, 0), (0, 0), 1, 1.0),  # touches it exactly at the end
        ((-3, 0), (-1.5, 0), (0, 0), 1, math.inf),  # stops short
        ((-1, 1), (1, 1), (0, 0), 1, 0.5),  # tangent: the closed disk is touched at (0, 1)
        ((-1, 2), (1, 2), (0, 0), 1, math.inf),  # passes above
        ((0.5, 0), (-2, 0), (0, 0), 1, 0.0),  # starts inside, moving inward
        ((0.5, 0), (2, 0), (0, 0), 1, math.inf),  # starts inside, moving outward
        ((1, 0), (-1, 0), (0, 0), 1, 0.0),  # starts on the circle, moving inward
        ((1, 0), (2, 0), (0, 0), 1, math.inf),  # starts on the circle, moving outward
        ((1, 0), (1, 1), (0, 0), 1, math.inf),  # starts on the circle, moving along the tangent
        ((0, 0), (0, 0), (0, 0), 1, math.inf),  # does not move (inside): enters nothing
        ((3, 0), (3, 0), (0, 0), 1, math.inf),  # does not move (outside)
        ((0, -5), (0, 5), (0, 0), 1, 0.4),  # through the centre
    ],
)
def test_first_contact_hand_cases(a, b, c, R, expected):
    t = float(geometry.first_contact(a, b, np.array([c], dtype=float), np.array([R], dtype=float))[0])
    if math.isinf(expected):
        assert math.isinf(t)
    else:
        assert math.isclose(t, expected, rel_tol=1e-12, abs_tol=1e-15)


def test_first_contact_several_disks_at_once():
    centres = np.array([[0.0, 0.0], [5.0, 0.0], [2.0, 10.0]])
    radii = np.array([1.0, 2.0, 1.0])
    t = geometry.first_contact((-3.0, 0.0), (7.0, 0.0), centres, radii)
    assert np.allclose(t[:2], [0.2, 0.6], rtol=1e-12)
    assert math.isinf(t[2])


# ------------------------------------------------------------ timed_min_distance
@FAST
@given(p1a=any_point, p1b=any_point, p2a=any_point, p2b=any_point)
def test_timed_min_distance_matches_brute_force(p1a, p1b, p2a, p2b):
    d = float(geometry.timed_min_distance(p1a, p1b, p2a, p2b))
    p1 = _arr(p1a) + TS[:, None] * (_arr(p1b) - _arr(p1a))
    p2 = _arr(p2a) + TS[:, None] * (_arr(p2b) - _arr(p2a))
    gaps = np.hypot(p1[:, 0] - p2[:, 0], p1[:, 1] - p2[:, 1])
    relative_speed = float(np.hypot(*((_arr(p1b) - _arr(p1a)) - (_arr(p2b) - _arr(p2a)))))
    slack = relative_speed / (2 * (N_SAMPLES - 1))
    tol = 1e-9 * _scale(p1a, p1b, p2a, p2b)
    assert gaps.min() - slack - tol <= d <= gaps.min() + tol
    # Never more than at the start or the end.
    assert d <= min(gaps[0], gaps[-1]) + tol


def test_timed_min_distance_hand_cases():
    # Head-on: they meet half way.
    assert float(geometry.timed_min_distance((0, 0), (2, 0), (2, 0), (0, 0))) == 0.0
    # Same velocity: the gap never changes.
    assert math.isclose(float(geometry.timed_min_distance((0, 0), (5, 5), (0, 3), (5, 8))), 3.0, rel_tol=1e-12)
    # The paths cross at (1, 0) but not at the same time: closest at t = 0.75, gap sqrt(0.5).
    assert math.isclose(float(geometry.timed_min_distance((0, 0), (2, 0), (1, -2), (1, 0))), math.sqrt(0.5), rel_tol=1e-12)
    # Both stand still.
    assert float(geometry.timed_min_distance((1, 1), (1, 1), (4, 5), (4, 5))) == 5.0
    many = geometry.timed_min_distance(np.zeros((2, 2)), np.array([[2.0, 0.0], [0.0, 0.0]]), np.array([[2.0, 0.0], [0.0, 3.0]]), np.array([[0.0, 0.0], [0.0, 3.0]]))
    assert np.allclose(many, [0.0, 3.0])


# -------------------------------------------------------------- grid_cells_on_segment
def _missing_samples(a, b, origin, cell, shape, eps, got):
    """Dense samples of segment a-b whose cell (clipped to the grid) is not in ``got``.

    A sample within ``eps`` (in cell units) of a cell border may count for either side.
    Returns the samples' candidate cell ids, one row per missing sample (-1 = no candidate).
    """
    nx, ny = shape
    a, b = _arr(a), _arr(b)
    samples = np.vstack([a, a + np.linspace(0.0, 1.0, 4001)[:, None] * (b - a), b])
    g = (samples - np.asarray(origin, dtype=float)) / cell
    shifts = np.array([-eps, 0.0, eps])
    ix = np.clip(np.floor(g[:, 0, None] + shifts), 0, nx - 1).astype(np.int64)  # (k, 3)
    iy = np.clip(np.floor(g[:, 1, None] + shifts), 0, ny - 1).astype(np.int64)
    candidates = (iy[:, :, None] * nx + ix[:, None, :]).reshape(len(samples), 9)
    covered = np.isin(candidates, np.fromiter(got, dtype=np.int64, count=len(got))).any(axis=1)
    return candidates[~covered]


def _check_grid_cells(a, b, origin, cell, shape, eps):
    cells = geometry.grid_cells_on_segment(a, b, origin, cell, shape)
    nx, ny = shape
    assert cells.ndim == 1 and len(cells) >= 1
    assert np.array_equal(cells, np.unique(cells)), "ids must be unique and sorted"
    assert cells.min() >= 0 and cells.max() < nx * ny
    got = set(cells.tolist())
    missing = _missing_samples(a, b, origin, cell, shape, eps, got)
    assert len(missing) == 0, f"sampled points in cells {[sorted(set(m)) for m in missing[:5].tolist()]} not reported ({sorted(got)})"


@settings(deadline=None, max_examples=150)
@given(
    a=st.tuples(st.integers(-8, 56), st.integers(-8, 56)),
    b=st.tuples(st.integers(-8, 56), st.integers(-8, 56)),
    cell=st.sampled_from([0.25, 0.5, 1.0, 2.0]),
    origin=st.tuples(st.integers(-3, 3), st.integers(-3, 3)),
    shape=st.tuples(st.integers(1, 12), st.integers(1, 12)),
)
def test_grid_cells_superset_on_borders_and_corners(a, b, cell, origin, shape):
    # Endpoints on a quarter-cell lattice and power-of-two cells: the arithmetic is exact,
    # so segments run exactly along cell borders and through cell corners.
    quarter = cell / 4
    a = (origin[0] * cell + a[0] * quarter, origin[1] * cell + a[1] * quarter)
    b = (origin[0] * cell + b[0] * quarter, origin[1] * cell + b[1] * quarter)
    _check_grid_cells(a, b, (origin[0] * cell, origin[1] * cell), cell, shape, eps=1e-12)


@settings(deadline=None, max_examples=150)
@given(
    a=st.tuples(st.floats(-0.5, 1.5), st.floats(-0.5, 1.5)),
    b=st.tuples(st.floats(-0.5, 1.5), st.floats(-0.5, 1.5)),
    nx=st.integers(1, 40),
    ny=st.integers(1, 40),
    cell=st.floats(0.1, 10.0),
    origin=st.tuples(st.floats(-2, 2), st.floats(-2, 2)),
)
def test_grid_cells_superset_random_near_the_grid(a, b, nx, ny, cell, origin):
    # Endpoints in units of the grid's extent: inside it or up to half of it beyond.
    a = (origin[0] + a[0] * nx * cell, origin[1] + a[1] * ny * cell)
    b = (origin[0] + b[0] * nx * cell, origin[1] + b[1] * ny * cell)
    _check_grid_cells(a, b, origin, cell, (nx, ny), eps=1e-9)


@settings(deadline=None, max_examples=100)
@given(
    a=st.tuples(st.floats(-5, 25), st.floats(-5, 25)),
    b=st.tuples(st.floats(-5, 25), st.floats(-5, 25)),
    cell=st.floats(0.05, 7.0),
    origin=st.tuples(st.floats(-2, 2), st.floats(-2, 2)),
    shape=st.tuples(st.integers(1, 40), st.integers(1, 40)),
)
def test_grid_cells_superset_random_far_beyond_the_grid(a, b, cell, origin, shape):
    # The contract: points beyond the grid count as lying in its border cells, however far.
    _check_grid_cells(a, b, origin, cell, shape, eps=1e-9)


@pytest.mark.parametrize(
    "a, b, must_include",
    [
        ((0.0, 1.0), (3.0, 1.0), {4, 5, 6, 7}),  # along the border y = 1: row 1 (floor)
        ((2.0, 0.0), (2.0, 4.0), {2, 6, 10, 14}),  # along the border x = 2
        ((0.0, 0.0), (4.0, 4.0), {0, 5, 10, 15}),  # through every corner of the diagonal
        ((4.0, 0.0), (0.0, 4.0), {3, 6, 9, 12}),  # the other diagonal (its corner cells)
        ((-1.0, 0.5), (5.0, 0.5), {0, 1, 2, 3}),  # starts and ends outside the grid
        ((-5.0, -5.0), (-1.0, -3.0), {0}),  # entirely outside: the border cell
        ((1.5, 2.5), (1.5, 2.5), {9}),  # a point
        ((0.1, 0.1), (3.9, 0.2), {0, 1, 2, 3}),  # long and nearly flat
    ],
)
def test_grid_cells_hand_cases(a, b, must_include):
    cells = set(geometry.grid_cells_on_segment(a, b, (0.0, 0.0), 1.0, (4, 4)).tolist())
    assert must_include <= cells
    assert cells <= set(range(16))
