"""Basis functions (Cox–de Boor, Hovey eq. 1.6–1.9) against closed forms, scipy, properties."""

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from bsviz import basis_functions, basis_table, bernstein
from bsviz.errors import BsvizError
from bsviz.geometry.basis import basis_nonzero


@st.composite
def knot_vectors(draw, max_degree=5):
    """Random valid knot vectors with repeated knots (interior multiplicity ≤ p + 1)."""
    p = draw(st.integers(0, max_degree))
    n_distinct = draw(st.integers(2, 7))
    gaps = draw(st.lists(st.floats(0.05, 3.0), min_size=n_distinct - 1, max_size=n_distinct - 1))
    values = np.concatenate([[draw(st.floats(-5, 5))], np.cumsum(gaps)])
    values[1:] += values[0]
    mult = [draw(st.integers(1, p + 1)) for _ in values]
    T = np.repeat(values, mult)
    if T.size < p + 2:  # not even one function: pad the ends
        T = np.concatenate([[values[0]] * (p + 2 - T.size), T])
    return T, p


def sample(T, n=101):
    x = np.linspace(T[0], T[-1], n)
    return np.unique(np.concatenate([x, T]))


@settings(max_examples=150, deadline=None)
@given(knot_vectors())
def test_agrees_with_scipy_on_the_base_interval(case):
    T, p = case
    n = T.size - p - 1
    assume(n >= p + 1 and T[p] < T[n])  # scipy needs a base interval
    x = np.linspace(T[p], T[n], 97)
    if T[n] < T[-1]:  # scipy's right end is then not the closed end of the knot vector
        x = x[:-1]
    ref = BSpline(T, np.eye(n), p, extrapolate=False)(x)
    assert np.allclose(basis_functions(T, p, x), ref, atol=1e-12, rtol=0)


@settings(max_examples=150, deadline=None)
@given(knot_vectors())
def test_each_function_agrees_with_scipy_basis_element_over_all_knots(case):
    T, p = case
    x = sample(T)
    x = x[x < T[-1]]  # scipy's single elements are half-open at their right end
    N = basis_functions(T, p, x)
    for i in range(T.size - p - 1):
        local = T[i : i + p + 2]
        if local[0] == local[-1]:
            ref = np.zeros_like(x)
        else:
            ref = np.nan_to_num(BSpline.basis_element(local, extrapolate=False)(x))
        keep = x != local[-1]  # a single scipy element closes its own right end
        assert np.allclose(N[keep, i], ref[keep], atol=1e-12, rtol=0), i


@settings(max_examples=100, deadline=None)
@given(knot_vectors())
def test_local_scheme_equals_literal_recursion_and_properties(case):
    T, p = case
    x = sample(T)
    N = basis_functions(T, p, x)
    table = basis_table(T, p, x)
    assert np.allclose(N, table[-1], atol=1e-12, rtol=0)
    assert [a.shape[1] for a in table] == [T.size - q - 1 for q in range(p + 1)]
    assert np.all(N >= -1e-15)  # non-negativity
    for i in range(N.shape[1]):  # local support: zero outside [T_i, T_{i+p+1}]
        outside = (x < T[i]) | (x > T[i + p + 1])
        assert np.all(N[outside, i] == 0)
    n = T.size - p - 1
    inside = (x >= T[p]) & (x <= T[n])
    if T[p] < T[n]:  # partition of unity on the base interval, right end included
        assert np.allclose(N[inside].sum(axis=1), 1.0, atol=1e-12)


def test_outside_the_knot_vector_everything_is_zero():
    assert np.all(basis_functions([0, 1, 2, 3], 1, [-1.0, 3.5]) == 0)


def test_right_end_of_last_span_is_closed():
    # Hovey's strict eq. 1.6 gives 0 at T_I; bsviz closes the last non-empty span (like scipy).
    N = basis_functions([0, 0, 0, 1, 2, 2, 2], 2, [2.0])
    assert N.tolist() == [[0, 0, 0, 1.0]]
    N0 = basis_functions([0, 1, 2, 3, 3], 0, [3.0])
    assert N0.tolist() == [[0, 0, 1.0, 0]]


def test_nonzero_form_matches_dense():
    T = [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5]
    x = np.linspace(-0.5, 5.5, 301)
    first, values = basis_nonzero(T, 2, x)
    dense = np.zeros((x.size, len(T) - 3))
    for r in range(3):
        cols = first + r
        ok = (cols >= 0) & (cols < dense.shape[1])
        dense[np.flatnonzero(ok), cols[ok]] += values[ok, r]
    assert np.allclose(dense, basis_functions(T, 2, x), atol=1e-15)


def piecewise(t, pieces):
    out = np.zeros_like(t)
    for (a, b), f in pieces:
        m = (t >= a) & (t < b)
        out[m] = f(t[m])
    return out


def test_piegl_example_2_2_closed_forms():
    """Hovey Fig. 1.21: T = {0,0,0,1,2,3,4,4,5,5,5}, p = 2 (Piegl & Tiller Ex. 2.2)."""
    T = [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5]
    t = np.linspace(0, 5, 1001)[:-1]
    N = basis_functions(T, 2, t)
    forms = {
        0: [((0, 1), lambda t: (1 - t) ** 2)],
        1: [((0, 1), lambda t: 2 * t - 1.5 * t**2), ((1, 2), lambda t: 0.5 * (2 - t) ** 2)],
        2: [
            ((0, 1), lambda t: 0.5 * t**2),
            ((1, 2), lambda t: -1.5 + 3 * t - t**2),
            ((2, 3), lambda t: 0.5 * (3 - t) ** 2),
        ],
        3: [
            ((1, 2), lambda t: 0.5 * (t - 1) ** 2),
            ((2, 3), lambda t: -5.5 + 5 * t - t**2),
            ((3, 4), lambda t: 0.5 * (4 - t) ** 2),
        ],
        4: [((2, 3), lambda t: 0.5 * (t - 2) ** 2), ((3, 4), lambda t: -16 + 10 * t - 1.5 * t**2)],
        5: [((3, 4), lambda t: (t - 3) ** 2), ((4, 5), lambda t: (5 - t) ** 2)],
        6: [((4, 5), lambda t: 2 * (t - 4) * (5 - t))],
        7: [((4, 5), lambda t: (t - 4) ** 2)],
    }
    for i, pieces in forms.items():
        assert np.allclose(N[:, i], piecewise(t, pieces), atol=1e-13), f"N_{i}"


def test_cao_uniform_closed_forms():
    """cao §B-splines uniformes: B_{0,0..3} on the knots 0, 1, 2, ..."""
    t = np.linspace(0, 4, 801)[:-1]
    forms = {
        0: [((0, 1), lambda t: np.ones_like(t))],
        1: [((0, 1), lambda t: t), ((1, 2), lambda t: 2 - t)],
        2: [
            ((0, 1), lambda t: t**2 / 2),
            ((1, 2), lambda t: (-2 * t**2 + 6 * t - 3) / 2),
            ((2, 3), lambda t: (3 - t) ** 2 / 2),
        ],
        3: [
            ((0, 1), lambda t: t**3 / 6),
            ((1, 2), lambda t: (-3 * t**3 + 12 * t**2 - 12 * t + 4) / 6),
            ((2, 3), lambda t: (3 * t**3 - 24 * t**2 + 60 * t - 44) / 6),
            ((3, 4), lambda t: (4 - t) ** 3 / 6),
        ],
    }
    for k, pieces in forms.items():
        N = basis_functions(list(range(6)), k, t)[:, 0]  # uniform knots 0..5
        assert np.allclose(N, piecewise(t, pieces), atol=1e-13), f"B_0,{k}"


@pytest.mark.parametrize("p", [1, 2, 3, 4])
def test_bezier_recovery(p):
    """Hovey Table 1.1 / Figs. 1.17–1.20: {0×(p+1), 1×(p+1)} gives the Bernstein basis."""
    t = np.linspace(0, 1, 201)
    T = [0] * (p + 1) + [1] * (p + 1)
    assert np.allclose(basis_functions(T, p, t), bernstein(p, t), atol=1e-14)


def test_bernstein_values():
    assert np.allclose(bernstein(3, [0.5]), [[1 / 8, 3 / 8, 3 / 8, 1 / 8]])
    assert np.allclose(bernstein(4, np.linspace(0, 1, 11)).sum(axis=1), 1)


def test_continuity_at_repeated_knots():
    """Hovey Fig. 1.22: at a knot of multiplicity r the basis is C^{p−r}, and no smoother."""
    T = np.array([0] * 5 + [1, 2, 2, 3, 3, 3, 4, 4, 4, 4] + [5] * 5, dtype=float)
    p = 4
    eps = 1e-7
    for knot, r in [(1, 1), (2, 2), (3, 3), (4, 4)]:
        for k in range(p - r + 1):  # derivatives 0..p−r continuous
            left = basis_functions(T, p, [knot - eps], derivative=k)
            right = basis_functions(T, p, [knot + eps], derivative=k)
            assert np.allclose(left, right, atol=1e-4 * 10**k), (knot, k)
        k = p - r + 1  # the next derivative jumps
        left = basis_functions(T, p, [knot - eps], derivative=k)
        right = basis_functions(T, p, [knot + eps], derivative=k)
        assert np.abs(left - right).max() > 0.1, (knot, k)


@settings(max_examples=60, deadline=None)
@given(knot_vectors(), st.integers(1, 5))
def test_derivatives_against_scipy(case, k):
    T, p = case
    k = min(k, p)
    n = T.size - p - 1
    assume(p > 0 and n >= p + 1 and T[p] < T[n])
    x = np.linspace(T[p], T[n], 53)
    x = x[~np.isin(x, T)]  # derivatives jump at knots of high multiplicity
    ref = BSpline(T, np.eye(n), p)(x, nu=k)
    got = basis_functions(T, p, x, derivative=k)
    scale = max(1.0, np.abs(ref).max())
    assert np.allclose(got, ref, atol=1e-9 * scale, rtol=0)


def test_first_derivative_against_finite_differences():
    T = [0, 0, 0, 0, 1, 5, 6, 8, 8, 8, 8]
    x = np.linspace(0.1, 7.9, 40)
    h = 1e-6
    fd = (basis_functions(T, 3, x + h) - basis_functions(T, 3, x - h)) / (2 * h)
    assert np.allclose(basis_functions(T, 3, x, derivative=1), fd, atol=1e-6)


@pytest.mark.parametrize(
    "knots, degree, message",
    [
        ([0, 2, 1, 3], 1, "decreases at index 2"),
        ([0, np.nan, 1], 0, "knot 1 is nan"),
        ([0, 1], 1, "needs at least 3 knots"),
        ([1, 1, 1], 0, "no non-empty span"),
        ([0, 1, 2], -1, "degree must be a whole number"),
        ([0, 1, 2], 1.5, "degree must be a whole number"),
    ],
)
def test_bad_knot_vectors_are_named(knots, degree, message):
    with pytest.raises(BsvizError, match=message):
        basis_functions(knots, degree, [0.5])


def test_derivative_order_above_degree():
    with pytest.raises(BsvizError, match="exceeds the degree"):
        basis_functions([0, 1, 2], 1, [0.5], derivative=2)


def _scatter(first, values, n):
    """The dense matrix of a compact basis, built entry by entry."""
    dense = np.zeros((first.size, n))
    for r in range(values.shape[1]):
        cols = first + r
        ok = (cols >= 0) & (cols < n)
        dense[np.flatnonzero(ok), cols[ok]] = values[ok, r]
    return dense


@pytest.mark.parametrize(
    "knots, degree",
    [
        (np.r_[[0.0] * 4, np.linspace(0, 1, 12)[1:-1], [1.0] * 4], 3),  # clamped
        (np.arange(14.0), 3),  # uniform, not clamped: incomplete functions at the ends
        ([0, 0, 0, 1, 1, 2, 3, 3, 3, 4, 5, 5, 5], 2),  # repeated interior knots
        ([0, 1, 1, 1, 1, 2, 4, 7, 7], 4),  # a knot of multiplicity p
        ([-2, -1, 0, 0.5, 3], 1),
    ],
)
def test_dense_basis_of_many_sorted_t_is_the_compact_basis(knots, degree):
    # many sorted t take the span-by-span path (and a few thousand the block copy): both must
    # give the compact values bit for bit, t = T_I closed, zero outside [T_0, T_I]
    T = np.asarray(knots, dtype=float)
    n = T.size - degree - 1
    for m in (100 * T.size, 600 * T.size):
        x = np.sort(np.concatenate([np.linspace(T[0] - 0.5, T[-1] + 0.5, m), T]))
        first, values = basis_nonzero(T, degree, x)
        N = basis_functions(T, degree, x)
        np.testing.assert_array_equal(N, _scatter(first, values, n))
        assert np.all(N[(x < T[0]) | (x > T[-1])] == 0)
        end = x == T[-1]
        assert np.allclose(N[end].sum(axis=1), 1.0) == (T[degree] == T[0] and T[n] == T[-1])


def test_dense_basis_of_many_sorted_t_agrees_with_scipy():
    T = np.r_[[0.0] * 4, np.sort(np.random.default_rng(3).uniform(0, 1, 46)), [1.0] * 4]
    x = np.linspace(0.0, 1.0, 40_000)
    ref = BSpline.design_matrix(x, T, 3).toarray()
    np.testing.assert_allclose(basis_functions(T, 3, x), ref, rtol=1e-14, atol=1e-15)
