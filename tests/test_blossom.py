"""Polar form (Sederberg ch. 5): labels as the text prints them, and every construction
reproduces the curve evaluated independently by Cox–de Boor (bsviz.geometry.basis)."""

from __future__ import annotations

import itertools
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bsviz.errors import BsvizError
from bsviz.geometry.basis import basis_functions
from bsviz.geometry.bezier import bernstein
from bsviz.geometry.blossom import (
    PolarLabel,
    Symbol,
    bernstein_from_polynomial,
    bezier_labels,
    bezier_polar_value,
    control_point_labels,
    polar_value,
    polynomial_blossom,
    segment_spans,
    with_dummy_knots,
    without_dummy_knots,
)
from bsviz.geometry.constructions import (
    bezier_pieces,
    boehm_steps,
    combine_beziers,
    cubic_bezier_pieces,
    cubic_insert_knot,
    de_boor_steps,
    de_casteljau_steps,
    elevate_degree,
    explicit_bspline,
    hodograph,
    insert_knot,
    insert_knot_steps,
)

TOL = 1e-12
SETTINGS = settings(max_examples=40, deadline=None)


def curve(knots, degree, P, t):
    """Reference curve: Cox–de Boor on the full (Hovey/scipy) knot vector."""
    return basis_functions(with_dummy_knots(knots), degree, t) @ np.asarray(P, dtype=float)


def bezier_curve(Q, interval, t):
    a, b = interval
    return bernstein(len(Q) - 1, (np.asarray(t) - a) / (b - a)) @ np.asarray(Q, dtype=float)


def domain(knots, n):
    s = np.asarray(knots, dtype=float)
    return s[n - 1], s[len(s) - n]


@st.composite
def splines(draw, max_degree=5):
    """Random Sederberg knot vector (multiplicities ≤ degree), degree 1–5, planar points."""
    n = draw(st.integers(1, max_degree))
    N = draw(st.integers(n + 1, n + 5))
    m = N + n - 1
    steps = draw(
        st.lists(st.one_of(st.just(0.0), st.floats(0.1, 3.0)), min_size=m - 1, max_size=m - 1)
    )
    s = np.concatenate([[draw(st.floats(-2, 2))], steps]).cumsum()
    _, counts = np.unique(s, return_counts=True)
    if counts.max() > n or s[n - 1] == s[m - n]:
        s = np.arange(m, dtype=float)
    seed = draw(st.integers(0, 2**32 - 1))
    P = np.random.default_rng(seed).uniform(-1, 1, size=(N, 2))
    return s, n, P, seed


# ---- labels as the text gives them ---------------------------------------------------------


def test_labels_figure_5_3():
    labels = [str(p) for p in control_point_labels(list(range(1, 9)), 3)]
    assert labels == ["P(1,2,3)", "P(2,3,4)", "P(3,4,5)", "P(4,5,6)", "P(5,6,7)", "P(6,7,8)"]
    assert segment_spans(list(range(1, 9)), 3) == [(3, 4), (4, 5), (5, 6)]


def test_labels_figure_5_10():
    labels = [str(p) for p in control_point_labels([0, 0, 0, 1, 3, 4, 4, 4], 3)]
    assert labels == ["P(0,0,0)", "P(0,0,1)", "P(0,1,3)", "P(1,3,4)", "P(3,4,4)", "P(4,4,4)"]


def test_labels_figure_5_2_bezier():
    assert [str(p) for p in bezier_labels(3, (0, 2))] == [
        "P(0,0,0)",
        "P(0,0,2)",
        "P(0,2,2)",
        "P(2,2,2)",
    ]
    assert [str(p) for p in bezier_labels(3, (2, 3))][1:3] == ["P(2,2,3)", "P(2,3,3)"]


def test_polar_label_printing_and_symmetry():
    assert str(PolarLabel.of(2, 1, Fraction(1, 3))) == "P(1/3,1,2)"
    assert str(PolarLabel.of(1.0 / 3.0, 2, 1)) == "P(1/3,1,2)"
    assert str(PolarLabel.of("1/3", 2, 1)) == "P(1/3,1,2)"
    assert str(PolarLabel.of("t", 0, 0)) == "P(0,0,t)"
    t = Symbol("t", Fraction(2, 5))
    assert str(PolarLabel.of(1, t, t)) == "P(t,t,1)"
    assert PolarLabel.of(1, 0, 0, 2) == PolarLabel.of(2, 1, 0, 0)  # rule 3
    assert str(PolarLabel.of(0.25, 3)) == "P(1/4,3)"
    assert PolarLabel.of(3, 4, 3).values().tolist() == [3.0, 3.0, 4.0]


def test_knot_vector_conversion():
    full = with_dummy_knots([0, 0, 0, 1, 3, 4, 4, 4])
    assert full.tolist() == [0, 0, 0, 0, 1, 3, 4, 4, 4, 4]
    assert without_dummy_knots(full).tolist() == [0, 0, 0, 1, 3, 4, 4, 4]
    assert with_dummy_knots(range(1, 9), 0, 9).tolist() == list(range(0, 10))


# ---- polar values --------------------------------------------------------------------------


@SETTINGS
@given(splines(), st.data())
def test_polar_value_symmetric_multiaffine_diagonal(spl, data):
    s, n, P, seed = spl
    rng = np.random.default_rng(seed)
    spans = segment_spans(s, n)
    span = spans[data.draw(st.integers(0, len(spans) - 1))]
    a0, b0 = (float(v) for v in span)
    args = rng.uniform(a0 - 1, b0 + 1, size=n)
    v = polar_value(s, n, P, args, span=span)
    for perm in itertools.islice(itertools.permutations(range(n)), 6):  # rule 3
        assert np.allclose(polar_value(s, n, P, args[list(perm)], span=span), v, atol=TOL)
    a, b, c = rng.uniform(a0 - 1, b0 + 1, size=3)  # rule 4, in the last argument
    pa = polar_value(s, n, P, np.r_[args[:-1], a], span=span)
    pb = polar_value(s, n, P, np.r_[args[:-1], b], span=span)
    pc = polar_value(s, n, P, np.r_[args[:-1], c], span=span)
    assert np.allclose(pc, ((b - c) * pa + (c - a) * pb) / (b - a), atol=1e-10)
    t = np.linspace(a0, b0, 7)  # diagonal = curve
    diag = polar_value(s, n, P, np.repeat(t[:, None], n, axis=1), span=span)
    assert np.abs(diag - curve(s, n, P, t)).max() < TOL
    lo, hi = domain(s, n)
    ts = np.linspace(lo, hi, 9)
    auto = np.array([polar_value(s, n, P, [x] * n) for x in ts])  # span chosen from t
    assert np.abs(auto - curve(s, n, P, ts)).max() < TOL


@SETTINGS
@given(splines())
def test_control_points_are_their_polar_values(spl):
    s, n, P, _ = spl
    labels = control_point_labels(s, n)
    for span in segment_spans(s, n):
        k = int(np.flatnonzero(s == float(span[0]))[-1])
        for i in range(k - n + 1, k + 2):
            assert np.allclose(polar_value(s, n, P, labels[i], span=span), P[i], atol=TOL)


def test_bezier_polar_value_diagonal():
    Q = np.array([[0, 0], [1, 2], [3, 2], [4, 0.0]])
    t = 0.3
    assert np.allclose(bezier_polar_value(Q, [t, t, t]), bezier_curve(Q, (0, 1), [t])[0])
    assert np.allclose(bezier_polar_value(Q, [0, 0, 2], interval=(0, 2)), Q[1])
    assert np.allclose(bezier_polar_value(Q, [1, 2, 2], interval=(1, 2)), Q[2])


# ---- §5.2 symmetric polynomials -------------------------------------------------------------


def test_bernstein_coefficients_1_2_5_11():
    assert bernstein_from_polynomial([1, 3, 6, 1]).tolist() == [1, 2, 5, 11]
    b = polynomial_blossom([1, 3, 6, 1])
    assert [b(0, 0, 0), b(0, 0, 1), b(0, 1, 1), b(1, 1, 1)] == [1, 2, 5, 11]
    assert isinstance(b(0, 0, 1), Fraction)


def test_polynomial_blossom_matches_text_expression():
    b = polynomial_blossom([1, 3, 6, 1])
    rng = np.random.default_rng(0)
    for t1, t2, t3 in rng.uniform(-2, 2, size=(5, 3)):
        text = 1 + 3 * (t1 + t2 + t3) / 3 + 6 * (t1 * t2 + t1 * t3 + t2 * t3) / 3 + t1 * t2 * t3
        assert np.isclose(b(t1, t2, t3), text)
    t = 0.7
    assert np.isclose(b(t, t, t), t**3 + 6 * t**2 + 3 * t + 1)
    # degree raised to 4: p[t1..t4] of the same cubic; its Bernstein form still gives p(t)
    c4 = bernstein_from_polynomial([1, 3, 6, 1], interval=(-1, 2), degree=4)
    x = np.linspace(-1, 2, 5)
    assert np.allclose(bernstein(4, (x + 1) / 3) @ c4, x**3 + 6 * x**2 + 3 * x + 1)


# ---- constructions --------------------------------------------------------------------------

P53 = np.array([[0, 0], [1, 2], [3, 3], [5, 2.5], [6, 0.5], [8, 1.0]])


def test_boehm_figures_5_6_and_5_7():
    con = boehm_steps(list(range(1, 9)), 3, P53, (3, 4))
    assert [st.narrate() for st in con.steps] == [
        "P(3,3,4) lies 1/3 of the way from P(2,3,4) to P(3,4,5)",
        "P(3,4,4) lies 2/3 of the way from P(2,3,4) to P(3,4,5)",
        "P(2,3,3) lies 2/3 of the way from P(1,2,3) to P(2,3,4)",
        # the text says 2/3 here; rule 4 gives (4 − 3)/(6 − 3) = 1/3 from P(3,4,5) to P(4,5,6)
        "P(4,4,5) lies 1/3 of the way from P(3,4,5) to P(4,5,6)",
        "P(3,3,3) lies halfway between P(2,3,3) and P(3,3,4)",
        "P(4,4,4) lies halfway between P(3,4,4) and P(4,4,5)",
    ]
    assert [st.ratio for st in con.steps] == [Fraction(x) for x in ("1/3", "2/3", "2/3", "1/3")] + [
        Fraction(1, 2)
    ] * 2
    assert [st.level for st in con.steps] == [1, 1, 1, 1, 2, 2]
    assert [str(p) for p in con.result_labels] == ["P(3,3,3)", "P(3,3,4)", "P(3,4,4)", "P(4,4,4)"]
    t = np.linspace(3, 4, 11)
    assert np.abs(bezier_curve(con.result, (3, 4), t) - curve(range(1, 9), 3, P53, t)).max() < TOL
    # uniform cubic closed form: P(3,3,3) = (P0 + 4 P1 + P2) / 6
    assert np.allclose(con.point("P(3,3,3)"), (P53[0] + 4 * P53[1] + P53[2]) / 6)
    # local control: P(5,6,7), P(6,7,8) are not used
    assert all("7" not in str(p) for st in con.steps for p in st.parents)


@SETTINGS
@given(splines())
def test_boehm_pieces_equal_bspline(spl):
    s, n, P, _ = spl
    pieces = bezier_pieces(s, n, P)
    for span, Q in pieces:
        a, b = float(span[0]), float(span[1])
        con = boehm_steps(s, n, P, span)
        assert np.abs(con.result - Q).max() < TOL
        t = np.linspace(a, b, 6)
        assert np.abs(bezier_curve(Q, (a, b), t) - curve(s, n, P, t)).max() < 1e-11
        for stp in con.steps:  # every step is rule 4 between its parents
            pa, pb = con.point(stp.parents[0]), con.point(stp.parents[1])
            assert np.allclose(stp.point, pa + float(stp.ratio) * (pb - pa), atol=TOL)


def test_bezier_end_conditions_figure_5_10():
    s = [0, 0, 0, 1, 3, 4, 4, 4]
    first, last = bezier_pieces(s, 3, P53)[0][1], bezier_pieces(s, 3, P53)[-1][1]
    assert np.allclose(first[:2], P53[:2]) and np.allclose(last[2:], P53[4:])
    assert np.allclose(curve(s, 3, P53, [0.0, 4.0]), P53[[0, -1]])
    assert boehm_steps(s, 3, P53, (0, 1)).steps[0].label != PolarLabel.of(0, 0, 0)


def test_double_knot_figure_5_8():
    s = [1, 2, 3, 4, 5, 5, 7, 8]
    pieces = cubic_bezier_pieces(s, P53)
    assert np.allclose(pieces[2], pieces[2][0])  # the piece over [5,5] is one point P(5,5,5)
    assert np.allclose(pieces[2][0], polar_value(s, 3, P53, [5, 5, 5], span=(4, 5)))
    assert np.allclose(pieces[2][0], curve(s, 3, P53, [5.0])[0])


def test_de_casteljau_figure_5_5():
    Q = P53[:4]
    con = de_casteljau_steps(Q, 0.4)
    labels = [str(st.label) for st in con.steps]
    assert labels == ["P(0,0,t)", "P(0,t,1)", "P(t,1,1)", "P(0,t,t)", "P(t,t,1)", "P(t,t,t)"]
    assert all(st.ratio_text == "t" and st.ratio == Fraction(2, 5) for st in con.steps)
    assert con.steps[0].narrate() == "P(0,0,t) lies t of the way from P(0,0,0) to P(0,0,1)"
    assert np.allclose(con.result, bezier_curve(Q, (0, 1), [0.4])[0], atol=TOL)
    u = np.linspace(0, 1, 9)
    left, right = con.extra["left"], con.extra["right"]
    assert (
        np.abs(bezier_curve(left, (0, 0.4), 0.4 * u) - bezier_curve(Q, (0, 1), 0.4 * u)).max() < TOL
    )
    x = 0.4 + 0.6 * u
    assert np.abs(bezier_curve(right, (0.4, 1), x) - bezier_curve(Q, (0, 1), x)).max() < TOL
    numeric = de_casteljau_steps(Q, 0.5, symbol=None)
    assert str(numeric.steps[0].label) == "P(0,0,1/2)"


def test_knot_insertion_figure_5_11():
    s = [0, 0, 0, 1, 3, 4, 4, 4]
    con = insert_knot_steps(s, 3, P53, 2)
    assert [str(st.label) for st in con.steps] == ["P(0,1,2)", "P(1,2,3)", "P(2,3,4)"]
    assert [str(p) for p in con.result_labels] == [
        "P(0,0,0)",
        "P(0,0,1)",
        "P(0,1,2)",
        "P(1,2,3)",
        "P(2,3,4)",
        "P(3,4,4)",
        "P(4,4,4)",
    ]
    assert con.knots.tolist() == [0, 0, 0, 1, 2, 3, 4, 4, 4]
    assert [st.ratio for st in con.steps] == [Fraction(2, 3), Fraction(1, 2), Fraction(1, 3)]
    t = np.linspace(0, 4, 33)
    assert np.abs(curve(con.knots, 3, con.result, t) - curve(s, 3, P53, t)).max() < TOL


@SETTINGS
@given(splines(), st.floats(0, 1).map(lambda f: round(f, 6)))
def test_insertion_keeps_curve(spl, frac):
    s, n, P, _ = spl
    lo, hi = domain(s, n)
    u = min(lo + frac * (hi - lo), hi)  # lo + 1.0·(hi − lo) can round 1 ulp past hi
    if np.count_nonzero(s == u) >= n:
        return
    knots2, P2 = insert_knot(s, n, P, u)
    t = np.linspace(lo, hi, 13)
    assert np.abs(curve(knots2, n, P2, t) - curve(s, n, P, t)).max() < 1e-11
    if n == 3:  # eq. 5.15–5.17 give the same polygon
        k3, P3 = cubic_insert_knot(s, P, u)
        assert np.allclose(k3, knots2) and np.abs(P3 - P2).max() < TOL


@SETTINGS
@given(splines(), st.floats(0, 1).map(lambda f: round(f, 6)))
def test_de_boor_point_equals_curve(spl, frac):
    s, n, P, _ = spl
    lo, hi = domain(s, n)
    t = min(lo + frac * (hi - lo), hi)
    con = de_boor_steps(s, n, P, t)
    assert str(con.result_labels[0]) == "P(" + ",".join(["t"] * n) + ")"
    assert len(con.steps) == n * (n + 1) // 2
    assert np.abs(con.result - curve(s, n, P, [t])[0]).max() < TOL


def test_de_boor_figure_5_13_labels():
    con = de_boor_steps(list(range(1, 9)), 3, P53, 3.5)
    assert [str(st.label) for st in con.steps] == [
        "P(2,3,t)",
        "P(3,t,4)",
        "P(t,4,5)",
        "P(3,t,t)",
        "P(t,t,4)",
        "P(t,t,t)",
    ]
    assert con.steps[0].narrate() == "P(2,3,t) lies (t-1)/3 of the way from P(1,2,3) to P(2,3,4)"


@SETTINGS
@given(splines(max_degree=3).filter(lambda x: x[1] == 3))
def test_cubic_closed_forms_match_boehm(spl):
    s, _, P, _ = spl
    pieces = cubic_bezier_pieces(s, P)
    assert len(pieces) == len(P) - 3
    spans = dict(((float(a), float(b)), Q) for (a, b), Q in bezier_pieces(s, 3, P))
    for i, Q in enumerate(pieces, start=1):
        a, b = s[i + 1], s[i + 2]  # [k_i, k_{i+1}]: the text numbers knots from k_{-1}
        if a < b:
            assert np.abs(Q - spans[(a, b)]).max() < TOL


# ---- §5.14.3 combining Bézier curves ------------------------------------------------------


@pytest.mark.parametrize("mults", [(1, 1, 1), (2, 1, 3), (3, 2, 1), (1, 3, 2)])
def test_combine_beziers_detects_continuity(mults):
    rng = np.random.default_rng(sum(mults))
    inner = [1.0, 2.5, 3.0]
    s = [0.0] * 3 + [x for x, m in zip(inner, mults, strict=True) for _ in range(m)] + [4.5] * 3
    P = rng.uniform(-1, 1, size=(len(s) - 2, 2))
    pieces = bezier_pieces(s, 3, P)
    res = combine_beziers([Q for _, Q in pieces], knots=[0.0, *inner, 4.5])
    assert res.continuity == [3 - m for m in mults]
    t = np.linspace(0, 4.5, 41)
    assert np.abs(curve(res.knots, 3, res.control_points, t) - curve(s, 3, P, t)).max() < 1e-11
    assert np.allclose(res.knots, [0, 0, 0, *[k for k in s[3:-3]], 4.5, 4.5, 4.5])


def test_combine_beziers_chooses_knots():
    Q = P53[:4]
    con = de_casteljau_steps(Q, 0.3)
    res = combine_beziers([con.extra["left"], con.extra["right"]])
    # curve 1 on [0, 1]; e = 1 + 1 * |Q1 - Pn| / |Pn - Pn-1| = 1 + 0.7/0.3 makes the join C^1,
    # and here it is C^3: one polynomial, so the joint knot disappears
    assert res.continuity == [3]
    assert np.allclose(res.knots, [0, 0, 0, 10 / 3, 10 / 3, 10 / 3])
    assert np.allclose(res.control_points, Q)
    kink = [Q, np.array([Q[3], [9, 9], [10, 8], [11, 9.0]])]
    assert combine_beziers(kink).continuity == [0]


# ---- hodograph, explicit curves, degree elevation -----------------------------------------


@SETTINGS
@given(splines().filter(lambda x: x[1] >= 2))
def test_hodograph_is_derivative(spl):
    s, n, P, _ = spl
    k2, n2, H = hodograph(s, n, P)
    lo, hi = domain(s, n)
    t = np.linspace(lo, hi, 11)[:-1]  # an n-fold end knot leaves the hodograph open at t = hi
    dP = basis_functions(with_dummy_knots(s), n, t, derivative=1) @ P
    assert np.abs(curve(k2, n2, H, t) - dP).max() < 1e-9 * max(1.0, np.abs(dP).max())


@SETTINGS
@given(splines())
def test_explicit_bspline_has_x_equal_t(spl):
    s, n, P, _ = spl
    C = explicit_bspline(s, n, P[:, 1])
    lo, hi = domain(s, n)
    t = np.linspace(lo, hi, 9)
    assert np.abs(curve(s, n, C, t)[:, 0] - t).max() < 1e-12
    labels = control_point_labels(s, n)
    assert np.allclose(C[:, 0], [lab.values().mean() for lab in labels])


@SETTINGS
@given(splines(max_degree=4))
def test_degree_elevation_keeps_curve(spl):
    s, n, P, _ = spl
    k2, P2 = elevate_degree(s, n, P)
    lo, hi = domain(s, n)
    t = np.linspace(lo, hi, 13)
    assert np.allclose(domain(k2, n + 1), (lo, hi))
    assert np.abs(curve(k2, n + 1, P2, t) - curve(s, n, P, t)).max() < 1e-11


# ---- errors -------------------------------------------------------------------------------


def test_errors_are_user_facing():
    with pytest.raises(BsvizError, match="without_dummy_knots"):
        control_point_labels([0, 0, 0, 0, 1, 1, 1, 1], 3)
    with pytest.raises(BsvizError, match="needs 6"):
        polar_value(list(range(1, 9)), 3, P53[:5], [3, 3, 3])
    with pytest.raises(BsvizError, match="spans are"):
        boehm_steps(list(range(1, 9)), 3, P53, (2, 3))
    with pytest.raises(BsvizError, match="3 arguments"):
        polar_value(list(range(1, 9)), 3, P53, [3, 3])
    with pytest.raises(BsvizError, match="multiplicity 3"):
        insert_knot([0, 0, 0, 1, 3, 4, 4, 4], 3, P53, 4)
