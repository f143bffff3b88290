"""Curves from sample points (Hovey ch. 3) and cao's spline approximation of functions."""

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import make_interp_spline

from bsviz.errors import BsvizError
from bsviz.geometry.banded import (
    normal_equations,
    solve_collocation,
    solve_positive_definite,
)
from bsviz.geometry.basis import basis_functions
from bsviz.geometry.fit import (
    approximate,
    fit_knots,
    interpolate,
    sample_parameters,
    spline_approximation,
)

Q31 = np.array([(0, 0), (3, 4), (-1, 4), (-4, 0), (-4, -3)], float)  # hovey-3.1


def test_hovey_3_1_parameters_and_knots_exact():
    tau = sample_parameters(Q31, "chord")
    want = [Fraction(0), Fraction(5, 17), Fraction(9, 17), Fraction(14, 17), Fraction(1)]
    assert np.abs(tau - np.array([float(f) for f in want])).max() <= 1e-15
    T = fit_knots(tau, 3, 5, "average")
    assert T.size == 9
    assert np.abs(T - np.array([0, 0, 0, 0, 28 / 51, 1, 1, 1, 1])).max() <= 1e-15
    assert Fraction(sum(want[1:4]), 3) == Fraction(28, 51)


def test_hovey_3_1_curve_passes_through_samples():
    curve = interpolate(Q31, 3, "chord", "average")
    np.testing.assert_allclose(curve(sample_parameters(Q31)), Q31, atol=1e-13)
    ref = make_interp_spline(sample_parameters(Q31), Q31, k=3, t=curve.knots)
    np.testing.assert_allclose(curve.control_points, ref.c, atol=1e-12)


def test_parameter_methods():
    Q = np.array([(0, 0), (1, 0), (1, 4), (2, 4)], float)
    np.testing.assert_allclose(sample_parameters(Q, "uniform"), [0, 1 / 3, 2 / 3, 1])
    np.testing.assert_allclose(sample_parameters(Q, "chord"), [0, 1 / 6, 5 / 6, 1])
    np.testing.assert_allclose(sample_parameters(Q, "centripetal"), [0, 0.25, 0.75, 1])


def test_equal_knots_eq_3_12():
    T = fit_knots(np.linspace(0, 1, 9), 2, 9, "equal")  # Hovey Example 27, Fig. 1.12 row
    np.testing.assert_allclose(T, [0, 0, 0, *(np.arange(1, 7) / 7), 1, 1, 1])


@settings(max_examples=30, deadline=None)
@given(
    st.integers(1, 5),
    st.integers(0, 20),
    st.sampled_from(["chord", "centripetal", "uniform"]),
    st.sampled_from([2, 3]),
    st.integers(0, 2**31),
)
def test_interpolants_pass_through_samples(p, extra, method, dim, seed):
    rng = np.random.default_rng(seed)
    Q = rng.uniform(-5, 5, (p + 1 + extra, dim))
    curve = interpolate(Q, p, method)
    tau = sample_parameters(Q, method)
    assert np.abs(curve(tau) - Q).max() <= 1e-9


def test_large_interpolation_matches_scipy():
    rng = np.random.default_rng(5)
    t = np.sort(rng.random(3000))
    Q = np.column_stack([np.cos(7 * t), np.sin(5 * t), t])
    curve = interpolate(Q, 3)
    ref = make_interp_spline(sample_parameters(Q), Q, k=3, t=curve.knots)
    np.testing.assert_allclose(curve.control_points, ref.c, atol=1e-9)


def test_approximation_least_squares_with_fixed_ends():
    rng = np.random.default_rng(6)
    t = np.linspace(0, 1, 400)
    Q = np.column_stack([np.cos(3 * t), np.sin(2 * t)]) + 1e-3 * rng.standard_normal((400, 2))
    curve = approximate(Q, 3, 12)
    assert curve.n_control == 12
    np.testing.assert_allclose(curve.control_points[[0, -1]], Q[[0, -1]])
    tau = sample_parameters(Q)
    residual = np.abs(curve(tau) - Q).max()
    assert residual < 1e-2
    # normal equations solved right: compare with a dense least-squares solve
    N = basis_functions(curve.knots, 3, tau[1:-1])
    R = Q[1:-1] - np.outer(N[:, 0], Q[0]) - np.outer(N[:, -1], Q[-1])
    dense = np.linalg.lstsq(N[:, 1:-1], R, rcond=None)[0]
    np.testing.assert_allclose(curve.control_points[1:-1], dense, atol=1e-10)


def test_approximation_with_as_many_controls_interpolates():
    curve = approximate(Q31, 3, 5)
    np.testing.assert_allclose(curve(sample_parameters(Q31)), Q31, atol=1e-13)


def test_duplicate_points_named():
    Q = np.array([(0, 0), (1, 0), (2, 1), (3, 1), (3, 1), (4, 0)], float)
    with pytest.raises(BsvizError, match=r"points 3 and 4.*remove duplicates"):
        interpolate(Q, 3)


def test_schoenberg_whitney_failure_named():
    Q = np.column_stack([np.arange(6.0), np.arange(6.0) ** 2])
    T = [0, 0, 0, 0, 0.1, 0.15, 1, 1, 1, 1]  # N_1 lives on [0, 0.1] but τ_1 = 0.2
    with pytest.raises(BsvizError, match=r"sample point 1 .*Schoenberg"):
        interpolate(Q, 3, "uniform", T)


def test_approximation_empty_span_named():
    tau = np.r_[np.linspace(0, 0.1, 20), 1.0]
    Q = np.column_stack([tau, tau**2])
    with pytest.raises(BsvizError, match="influences no sample"):
        approximate(Q, 3, 10, parameters=tau, knots="equal")


def test_too_few_points():
    with pytest.raises(BsvizError, match="at least"):
        interpolate(Q31[:3], 3)
    with pytest.raises(BsvizError, match="at least 5 sample points"):
        approximate(Q31[:4], 3, 5)


def _compact(rng, rows, n, width):
    """A random compact matrix: row k has ``width`` values from column first[k] (sorted)."""
    first = np.sort(rng.integers(-width + 1, n, rows))
    values = rng.random((rows, width)) + 0.1
    cols = first[:, None] + np.arange(width)
    values[(cols < 0) | (cols >= n)] = 0.0
    dense = np.zeros((rows, n))
    ok = values != 0
    dense[np.broadcast_to(np.arange(rows)[:, None], cols.shape)[ok], cols[ok]] = values[ok]
    return first, values, dense


def test_collocation_solver_matches_dense():
    rng = np.random.default_rng(7)
    for n, width in ((300, 4), (40, 6), (5, 2), (1, 1)):
        first = np.clip(np.arange(n) - rng.integers(0, width, n), 0, None)
        first = np.maximum.accumulate(np.minimum(first, n - 1))
        values = rng.random((n, width)) + 0.1
        values[np.arange(n), np.clip(np.arange(n) - first, 0, width - 1)] += 2 * width
        cols = first[:, None] + np.arange(width)
        values[cols >= n] = 0.0
        dense = np.zeros((n, n))
        ok = values != 0
        dense[np.broadcast_to(np.arange(n)[:, None], cols.shape)[ok], cols[ok]] = values[ok]
        b = rng.random((n, 2))
        x = solve_collocation(first, values, b, "test system")
        np.testing.assert_allclose(x, np.linalg.solve(dense, b), atol=1e-12)
        assert solve_collocation(first, values, b[:, 0], "test system").shape == (n,)


def test_collocation_solver_reports_singular():
    first = np.array([0, 0, 1])
    values = np.array([[1.0, 0.0], [1.0, 0.0], [1.0, 1.0]])  # rows 0 and 1 are equal
    with pytest.raises(BsvizError, match="the test system is singular"):
        solve_collocation(first, values, np.ones(3), "test system")


def test_normal_equations_match_dense():
    rng = np.random.default_rng(8)
    first, values, dense = _compact(rng, 200, 30, 4)
    R = rng.random((200, 3))
    band, rhs = normal_equations(first, values, R, 30)
    M = dense.T @ dense
    for d in range(4):
        np.testing.assert_allclose(band[d, : 30 - d], np.diagonal(M, -d), atol=1e-12)
    np.testing.assert_allclose(rhs, dense.T @ R, atol=1e-12)
    x = solve_positive_definite(band, rhs, "test system")
    np.testing.assert_allclose(x, np.linalg.lstsq(dense, R, rcond=None)[0], atol=1e-9)


# -- cao: spline approximation of a function ------------------------------------------------


def f(x):
    return np.sin(3 * x) + 0.5 * x**2


def df(x):
    return 3 * np.cos(3 * x) + x


F2_SUP = 9 + 1  # ‖f''‖∞ ≤ 9 + 1 on any interval (f'' = −9 sin 3x + 1)


def test_cao_derivative_formula_equals_derivative_of_sf():
    approx = spline_approximation(f, 3, 20, (0, 2))
    x = np.linspace(0, 2, 501)
    exact = basis_functions(approx.knots, 3, x, derivative=1) @ approx.coefficients
    np.testing.assert_allclose(approx.derivative(x), exact, atol=1e-12)
    np.testing.assert_allclose(approx.curve.derivative_values(x)[:, 1], exact, atol=1e-11)


def test_cao_graph_curve_has_x_equal_t():
    approx = spline_approximation(f, 3, 10, (0, 2))
    x = np.linspace(0, 2, 101)
    pts = approx.curve(x)
    np.testing.assert_allclose(pts[:, 0], x, atol=1e-14)
    np.testing.assert_allclose(pts[:, 1], approx(x), atol=1e-14)


@pytest.mark.parametrize("k", [1, 2])
def test_cao_printed_bound_holds_for_low_degree(k):
    for n in range(max(5, k + 1), 81):
        approx = spline_approximation(f, k, n, (0, 2))
        assert approx.errors(f)["linf"] <= approx.printed_error_bound(F2_SUP) * (1 + 1e-9)


def test_cao_valid_bound_holds_for_cubic_n_5_to_80():
    for n in range(5, 81):
        approx = spline_approximation(f, 3, n, (0, 2))
        assert approx.errors(f)["linf"] <= approx.error_bound(F2_SUP) * (1 + 1e-9)


def test_cao_printed_bound_fails_for_cubic_counterexample():
    """f = x², ‖f''‖∞ = 2: the cubic error is h²/3, three times h²/(2k²)·‖f''‖∞."""
    approx = spline_approximation(np.square, 3, 40, (0, 1))
    h = approx.mesh
    err = approx.errors(np.square)["linf"]
    assert err == pytest.approx(h * h / 3, rel=1e-9)
    assert err == pytest.approx(3 * approx.printed_error_bound(2.0), rel=1e-9)
    assert approx.error_bound(2.0) == pytest.approx((3 + 1) * h * h / 24 * 2, rel=1e-9)


def test_cao_14_error_slope_is_two():
    hs, errs, derrs = [], [], []
    for n in (10, 20, 40, 80):
        approx = spline_approximation(f, 3, n, (0, 2))
        e = approx.errors(f, df)
        hs.append(approx.mesh)
        errs.append(e["linf"])
        derrs.append(e["linf_derivative"])
        assert e["l2"] <= e["linf"] * np.sqrt(2) + 1e-15
    slope = np.polyfit(np.log(hs), np.log(errs), 1)[0]
    assert 1.9 < slope < 2.1
    assert np.all(np.diff(derrs) < 0)


def test_cao_bad_input():
    with pytest.raises(BsvizError, match="one finite number"):
        spline_approximation(lambda x: np.full(x.shape, np.nan), 3, 10)
    with pytest.raises(BsvizError, match="a < b"):
        spline_approximation(f, 3, 10, (1, 0))
