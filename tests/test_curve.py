"""B-spline and NURBS curves: evaluation against scipy, hodograph, knot insertion, Bézier
segments, degree elevation, the Hovey ch. 2 and cao curve checks, and input validation."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from bsviz.errors import BsvizError
from bsviz.geometry.casteljau import de_casteljau
from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.knots import uniform_knots

FAST = settings(max_examples=40, deadline=None)


@st.composite
def curves(draw, rational=False):
    """Random valid curves: degree 0..5, 2-D or 3-D, integer knots with repeats."""
    p = draw(st.integers(0, 5))
    n = draw(st.integers(p + 1, p + 7))
    steps = draw(st.lists(st.integers(0, 3), min_size=n + p, max_size=n + p))
    T = np.concatenate([[0], np.cumsum(steps)]).astype(float)
    if draw(st.booleans()):
        T = np.concatenate([np.full(p, T[p]), T[p : n + 1], np.full(p, T[n])])  # clamped
    # at most p + 1 equal knots anywhere, and a non-empty domain
    if np.unique(T, return_counts=True)[1].max() > p + 1 or T[n] <= T[p]:
        T = np.arange(n + p + 1, dtype=float)
    dim = draw(st.sampled_from([2, 3]))
    rng = np.random.default_rng(draw(st.integers(0, 2**31)))
    P = rng.uniform(-10, 10, (n, dim))
    w = rng.uniform(0.2, 3.0, n) if rational else None
    return BSplineCurve(T, p, P, w)


def domain_points(curve, count=1000):
    a, b = curve.domain
    return np.linspace(a, b, count)


@FAST
@given(curves())
def test_curve_matches_scipy(curve):
    # scipy returns 0 at t = T_n when T_n is repeated p + 2 times (e.g. {0, 0, 1, 1, 1}, p = 1);
    # bsviz closes the domain with the limit from the left, so compare on [a, b) and check b
    t = domain_points(curve)
    ref = BSpline(curve.knots, curve.control_points, curve.degree)(t[:-1])
    got = curve(t)
    scale = max(1.0, np.abs(ref).max())
    assert np.abs(got[:-1] - ref).max() <= 1e-12 * scale
    a, b = curve.domain
    assert np.abs(got[-1] - curve([b - 1e-13 * (b - a)])[0]).max() <= 1e-10 * scale


@FAST
@given(curves(rational=True))
def test_nurbs_matches_direct_rational_sum(curve):
    t = domain_points(curve)
    T, p, w = curve.knots, curve.degree, curve.weights
    t = t[:-1]  # see test_curve_matches_scipy for the right end
    N = BSpline(T, np.eye(len(w)), p)(t)  # every N_i^p(t), scipy's design
    R = N * w / (N @ w)[:, None]
    np.testing.assert_allclose(curve(t), R @ curve.control_points, rtol=0, atol=1e-12 * 10)


def test_quarter_circle_nurbs():
    curve = BSplineCurve([0, 0, 0, 1, 1, 1], 2, [(1, 0), (1, 1), (0, 1)], [1, np.sqrt(2) / 2, 1])
    pts = curve(np.linspace(0, 1, 1001))
    assert np.abs(np.hypot(pts[:, 0], pts[:, 1]) - 1).max() <= 1e-14


@FAST
@given(curves(), st.integers(0, 100).map(lambda i: i / 100), st.integers(1, 3))
def test_knot_insertion_keeps_curve(curve, where, times):
    a, b = curve.domain
    u = a + where * (b - a)
    p = curve.degree
    times = min(times, p + 1 - int(np.count_nonzero(curve.knots == u)))
    if times < 1:
        return
    refined = curve.insert_knot(u, times)
    assert refined.n_control == curve.n_control + times
    t = domain_points(curve)
    scale = max(1.0, np.abs(curve.control_points).max())
    assert np.abs(refined(t) - curve(t)).max() <= 1e-12 * scale


@FAST
@given(curves(), st.integers(0, 8), st.integers(1, 3))
def test_boehm_insertion_equals_the_oslo_pass(curve, where, times):
    """insert_repeated (Boehm, one knot, the p rows it changes) gives refine's (τ, Q): at a
    knot, between knots, at both ends of the domain, with repeats."""
    from bsviz.geometry.refine import insert_repeated, refine

    T, p, P = curve.knots, curve.degree, curve.control_points
    if p == 0:
        return
    a, b = curve.domain
    inside = T[(T >= a) & (T <= b)]
    candidates = np.unique(np.concatenate([inside, (inside[:-1] + inside[1:]) / 2]))
    u = float(candidates[where % candidates.size])
    times = min(times, p + 1 - int(np.count_nonzero(T == u)))
    if times < 1:
        return
    tau, Q = insert_repeated(T, p, P, u, times)
    tau_ref, Q_ref = refine(T, p, P, np.full(times, u))
    assert np.array_equal(tau, tau_ref)
    assert np.abs(Q - Q_ref).max() <= 1e-12 * max(1.0, np.abs(P).max())


@FAST
@given(curves(rational=True), st.integers(1, 99).map(lambda i: i / 100))
def test_nurbs_knot_insertion_keeps_curve(curve, where):
    a, b = curve.domain
    u = a + where * (b - a)
    if np.count_nonzero(curve.knots == u) >= curve.degree + 1:
        return
    t = domain_points(curve)
    np.testing.assert_allclose(curve.insert_knot(u)(t), curve(t), atol=1e-11)


@FAST
@given(curves())
def test_bezier_segments_reproduce_curve(curve):
    t = domain_points(curve)
    ref = curve(t)
    got = np.full_like(ref, np.nan)
    segments = curve.bezier_segments()
    assert all(pts.shape == (curve.degree + 1, curve.dim) for _, _, pts in segments)
    for t0, t1, pts in segments:
        inside = (t >= t0) & (t <= t1)
        got[inside] = de_casteljau(pts, (t[inside] - t0) / (t1 - t0))[-1][:, 0]
    scale = max(1.0, np.abs(curve.control_points).max())
    assert np.abs(got - ref).max() <= 1e-12 * scale


@FAST
@given(curves(), st.integers(1, 2))
def test_degree_elevation_keeps_curve(curve, times):
    a, b = curve.domain
    inner = curve.knots[(curve.knots > a) & (curve.knots < b)]
    if inner.size and np.unique(inner, return_counts=True)[1].max() > curve.degree:
        with pytest.raises(BsvizError, match="discontinuous"):
            curve.elevate_degree(times)
        return
    high = curve.elevate_degree(times)
    assert high.degree == curve.degree + times
    t = domain_points(curve)
    scale = max(1.0, np.abs(curve.control_points).max())
    assert np.abs(high(t) - curve(t)).max() <= 1e-12 * scale


def test_degree_elevation_of_nurbs_circle_and_multiplicity():
    curve = BSplineCurve([0, 0, 0, 1, 1, 1], 2, [(1, 0), (1, 1), (0, 1)], [1, np.sqrt(2) / 2, 1])
    t = np.linspace(0, 1, 1000)
    np.testing.assert_allclose(curve.elevate_degree(2)(t), curve(t), atol=1e-14)
    cubic = BSplineCurve(uniform_knots(11), 3, np.random.default_rng(0).random((7, 2)))
    high = cubic.elevate_degree()  # Sederberg: knot intervals d_1, 0, d_2, 0, …
    assert list(high.knots) == [3] * 5 + [4, 4, 5, 5, 6, 6] + [7] * 5


@FAST
@given(curves())
def test_hodograph_matches_scipy_derivative(curve):
    if curve.degree == 0:
        return
    a, b = curve.domain
    inner = curve.knots[(curve.knots > a) & (curve.knots < b)]
    if inner.size and np.unique(inner, return_counts=True)[1].max() > curve.degree:
        return
    # scipy's nu=1 at the right end of the domain is 0 for some knot vectors: compare on [a, b)
    # and check the end against the limit from the left
    t = domain_points(curve)
    ref = BSpline(curve.knots, curve.control_points, curve.degree)(t[:-1], nu=1)
    got = curve.derivative()(t)
    scale = max(1.0, np.abs(ref).max())
    assert np.abs(got[:-1] - ref).max() <= 1e-11 * scale
    a, b = curve.domain
    left = BSpline(curve.knots, curve.control_points, curve.degree)([b - 1e-9 * (b - a)], nu=1)
    assert np.abs(got[-1] - left[0]).max() <= 1e-6 * scale
    np.testing.assert_allclose(curve.derivative_values(t), got, atol=1e-12 * scale)


def test_nurbs_derivative_values_by_finite_differences():
    curve = BSplineCurve([0, 0, 0, 1, 1, 1], 2, [(1, 0), (1, 1), (0, 1)], [1, np.sqrt(2) / 2, 1])
    t = np.linspace(0.1, 0.9, 9)
    h = 1e-6
    fd = (curve(t + h) - curve(t - h)) / (2 * h)
    np.testing.assert_allclose(curve.derivative_values(t), fd, atol=1e-8)
    fd2 = (curve(t + 1e-4) - 2 * curve(t) + curve(t - 1e-4)) / 1e-8
    np.testing.assert_allclose(curve.derivative_values(t, 2), fd2, atol=1e-5)
    with pytest.raises(BsvizError, match="derivative_values"):
        curve.derivative()


def test_hovey_2_3_double_knot_interpolates_control_point():
    P = [(0, 1), (1, 0), (2, 0), (2, 2), (4, 2), (5, 4), (2, 5), (1, 3)]
    curve = BSplineCurve([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], 2, P)
    np.testing.assert_allclose(curve([4.0])[0], (5, 4), atol=1e-14)


def test_hovey_2_4_equals_sum_of_bezier_pieces():
    P = [(5, 10), (15, 25), (30, 30), (45, 5), (55, 5), (70, 40), (60, 60), (35, 60), (20, 40)]
    curve = BSplineCurve([0] * 5 + [0.2, 0.4, 0.6, 0.8] + [1] * 5, 4, P)
    segments = curve.bezier_segments()
    assert [(t0, t1) for t0, t1, _ in segments] == [
        (0, 0.2),
        (0.2, 0.4),
        (0.4, 0.6),
        (0.6, 0.8),
        (0.8, 1.0),
    ]
    for t0, t1, pts in segments:
        u = np.linspace(0, 1, 50)
        pieces = de_casteljau(pts, u)[-1][:, 0]
        np.testing.assert_allclose(pieces, curve(t0 + (t1 - t0) * u), atol=1e-12)


def test_cao_5_uniform_cubic_start():
    P = np.array([(0, 0), (1, 2), (3, 2), (4, 0)], float)
    curve = BSplineCurve(uniform_knots(8), 3, P)
    np.testing.assert_allclose(curve([3.0])[0], (P[0] + 4 * P[1] + P[2]) / 6, atol=1e-14)
    np.testing.assert_allclose(curve.derivative_values([3.0])[0], (P[2] - P[0]) / 2, atol=1e-14)


def test_cao_8_clamped_interpolates_end_points():
    rng = np.random.default_rng(8)
    P = rng.random((10, 2))
    curve = BSplineCurve([0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7, 7], 3, P)
    np.testing.assert_allclose(curve([0.0, 7.0]), P[[0, 9]], atol=1e-14)


def test_sample_covers_domain_with_knots():
    curve = BSplineCurve([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], 2, np.zeros((8, 2)))
    t = curve.sample(per_span=4)
    assert t[0] == 0 and t[-1] == 5 and np.all(np.diff(t) > 0)
    assert set(range(6)) <= set(t.tolist())
    assert t.size == 5 * 4 + 1


def test_properties_and_evaluation_beyond_domain():
    curve = BSplineCurve(uniform_knots(8), 3, [(0, 0), (1, 2), (3, 2), (4, 0)], None)
    assert curve.domain == (3.0, 4.0) and curve.dim == 2 and not curve.is_rational
    assert curve(np.linspace(0, 7, 5)).shape == (5, 2)  # Hovey evaluates all of [T_0, T_I]
    with pytest.raises(BsvizError, match="outside the knot vector"):
        curve([7.5])


@pytest.mark.parametrize(
    "args, message",
    [
        (([0, 1, 0.5, 2, 3, 4], 1, [(0, 0)] * 4), "decreases at index 2"),
        (([0, 0, 1, 1, 2], 1, [(0, 0)] * 4), "wrong number of knots"),
        (([0, 0, 0, 1, 1, 1], 2, [(0, 0), (1, np.nan), (2, 0)]), "control point 1"),
        (([0, 0, 0, 1, 1, 1], 2, [(0,), (1,), (2,)]), "shape"),
        (([0, 0, 0, 0, 1, 1, 1, 1], 3, [(0, 0)] * 3), "at least 4 control points"),
    ],
)
def test_bad_input_raises(args, message):
    with pytest.raises(BsvizError, match=message):
        BSplineCurve(*args)


def test_bad_weights_raise():
    T, P = [0, 0, 0, 1, 1, 1], [(1, 0), (1, 1), (0, 1)]
    with pytest.raises(BsvizError, match=r"weight 1 is -1"):
        BSplineCurve(T, 2, P, [1, -1, 1])
    with pytest.raises(BsvizError, match=r"weight 2 is nan"):
        BSplineCurve(T, 2, P, [1, 1, np.nan])
    with pytest.raises(BsvizError, match="one weight per control point"):
        BSplineCurve(T, 2, P, [1, 1])


def test_bad_knot_insertion():
    curve = BSplineCurve([0, 0, 0, 1, 1, 1], 2, [(1, 0), (1, 1), (0, 1)])
    with pytest.raises(BsvizError, match="outside the domain"):
        curve.insert_knot(2.0)
    with pytest.raises(BsvizError, match="multiplicity 3"):
        curve.insert_knot(1.0)


@FAST
@given(curves(), st.lists(st.integers(0, 100), min_size=1, max_size=12))
def test_batch_insertion_equals_one_by_one(curve, where):
    a, b = curve.domain
    p = curve.degree
    X = []
    counts = {}
    for w in where:  # keep every multiplicity within p + 1
        u = a + w / 100 * (b - a)
        have = int(np.count_nonzero(curve.knots == u)) + counts.get(u, 0)
        if have < p + 1:
            X.append(u)
            counts[u] = counts.get(u, 0) + 1
    if not X:
        return
    batch = curve.insert_knots(X[::-1])
    one = curve
    for u in X:
        one = one.insert_knot(u)
    np.testing.assert_array_equal(batch.knots, one.knots)
    scale = max(1.0, np.abs(curve.control_points).max())
    assert np.abs(batch.control_points - one.control_points).max() <= 1e-11 * scale
    t = domain_points(curve)
    assert np.abs(batch(t) - curve(t)).max() <= 1e-11 * scale


def test_batch_insertion_against_scipy_and_its_errors():
    rng = np.random.default_rng(5)
    T = np.array([0, 0, 0, 0, 0.2, 0.5, 0.5, 0.7, 1, 1, 1, 1.0])
    P = rng.random((8, 2))
    X = [0.1, 0.5, 0.5 + 1e-3, 0.9, 0.9]
    ref = BSpline(T, P, 3)
    for u in X:
        ref = ref.insert_knot(u)
    got = BSplineCurve(T, 3, P).insert_knots(X)
    np.testing.assert_array_equal(got.knots, ref.t)
    np.testing.assert_allclose(got.control_points, ref.c, atol=1e-14)
    with pytest.raises(BsvizError, match="outside the domain"):
        BSplineCurve(T, 3, P).insert_knots([0.5, 1.5])
    with pytest.raises(BsvizError, match="multiplicity above the 4"):
        BSplineCurve(T, 3, P).insert_knots([0.5, 0.5, 0.5])
    with pytest.raises(BsvizError, match="must be numbers"):
        BSplineCurve(T, 3, P).insert_knots(["x"])


@pytest.mark.parametrize("unclamped", [False, True])
def test_many_sorted_parameters_locate_their_spans_by_the_breaks(unclamped):
    # sorted t (runs of one span each) and the same t shuffled (a search per point) must give
    # the same bits, the domain end taking its left limit, and agree with scipy on the domain
    rng = np.random.default_rng(8)
    n, p = 30, 3
    if unclamped:
        T = np.arange(n + p + 1, dtype=float)  # T_n < T_I: the domain end is an inner break
    else:
        T = np.r_[[0.0] * 4, np.sort(rng.uniform(0, 1, n - 4)), [1.0] * 4]
    curve = BSplineCurve(T, p, rng.normal(size=(n, 2)))
    a, b = curve.domain
    t = np.sort(np.concatenate([rng.uniform(a, b, 20_000), T[p : n + 1], [b] * 5]))
    order = rng.permutation(t.size)
    for _ in range(3):  # the first call, then the built span polynomials
        sorted_values = curve(t)
        shuffled = np.empty_like(sorted_values)
        shuffled[order] = curve(t[order])
        np.testing.assert_array_equal(sorted_values, shuffled)
    ref = BSpline(T, curve.control_points, p)(t)
    assert np.abs(sorted_values - ref).max() < 1e-12
