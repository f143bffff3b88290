"""Knot intervals (Sederberg §5.12–5.13): each polygon rule agrees with the knot-vector
algorithm of bsviz.geometry.blossom on the same curve."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bsviz.errors import BsvizError
from bsviz.geometry.basis import basis_functions
from bsviz.geometry.blossom import control_point_labels, polar_value, with_dummy_knots
from bsviz.geometry.constructions import bezier_pieces, elevate_degree, hodograph, insert_knot
from bsviz.geometry.intervals import (
    KnotIntervals,
    curve_points,
    edge_division_points,
    elevate_degree_intervals,
    expand_split_interval,
    halve_intervals,
    hodograph_intervals,
    interval_polar_labels,
    knot_intervals,
    split_interval,
    unwrap,
)

TOL = 1e-12
SETTINGS = settings(max_examples=30, deadline=None)


def curve(knots, degree, P, t):
    return basis_functions(with_dummy_knots(knots), degree, t) @ np.asarray(P, dtype=float)


def periodic(n, N, seed, zeros=False):
    rng = np.random.default_rng(seed)
    d = rng.uniform(0.3, 2.0, N)
    if zeros:
        d[0] = 0.0  # a double knot (Figure 5.16)
    return rng.uniform(-1, 1, size=(N, 2)), KnotIntervals(n, d, periodic=True)


def open_curve(n, N, seed):
    rng = np.random.default_rng(seed)
    s = np.cumsum(np.r_[0.0, rng.uniform(0.3, 2.0, N + n - 2)])
    return s, rng.uniform(-1, 1, size=(N, 2))


def taus(iv, k=40):
    L = sum(iv.d)
    return np.linspace(-L, 2 * L, k)


# ---- notation --------------------------------------------------------------------------


def test_intervals_are_knot_differences_figure_5_14():
    s = [0, 0, 0, 1, 3, 4, 4, 4]
    iv = knot_intervals(s, 3)
    assert iv.on == "edges" and iv.n_points == 6
    assert iv.start == (0.0,) and iv.end == (0.0,)  # one end-condition interval per end
    assert iv.d == (0.0, 1.0, 2.0, 1.0, 0.0)
    assert np.allclose(np.r_[iv.start, iv.d, iv.end], np.diff(s))
    assert np.allclose(iv.knot_vector(origin=0.0), s)
    q = knot_intervals(list(range(1, 9)), 2)  # quadratic: on vertices, no end intervals
    assert q.on == "vertices" and q.start == () and len(q.d) == 7
    assert len(knot_intervals(range(12), 5).start) == 2


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5])
def test_interval_roundtrip_and_periodic_closed(n):
    s, _ = open_curve(n, 7, n)
    assert np.allclose(knot_intervals(s, n).knot_vector(origin=s[(n - 1) // 2]), s)
    P, iv = periodic(n, 6, n)
    L = sum(iv.d)
    x = np.linspace(0, L, 7)
    assert np.abs(curve_points(P, iv, x) - curve_points(P, iv, x + L)).max() < TOL  # closed
    if n >= 2:  # C^{n-1} across the seam: compare one-sided derivatives numerically via knots
        knots, U = unwrap(P, iv)
        a = knots[n - 1]
        d1 = basis_functions(with_dummy_knots(knots), n, [a, a + L], derivative=1) @ U
        assert np.abs(d1[0] - d1[1]).max() < 1e-9


def test_segment_lengthens_with_interval_figure_5_15():
    P = np.array([[0, 0], [4, 0], [4, 3], [0, 3.0]])
    short = KnotIntervals(3, [1, 1, 1, 1], periodic=True)
    long = KnotIntervals(3, [1, 3, 1, 1], periodic=True)

    def seg_length(iv):
        x = np.linspace(sum(iv.d[:1]), sum(iv.d[:2]), 200)  # the segment of d_1
        c = curve_points(P, iv, x)
        return np.linalg.norm(np.diff(c, axis=0), axis=1).sum()

    assert seg_length(long) > seg_length(short)


def test_interval_polar_labels_figure_5_17():
    iv = KnotIntervals(3, [1, 2, 3, 4], periodic=True)
    labels = interval_polar_labels(iv)
    assert labels[0] == "P(-d_3,0,d_0)" and labels[1] == "P(0,d_0,d_0+d_1)"
    numeric = control_point_labels(iv.knot_vector(), 3)
    d = dict(d_0=1, d_1=2, d_2=3, d_3=4)
    for text, lab in zip(labels, numeric, strict=False):
        args = [eval(a, {}, d) for a in text[2:-1].split(",")]  # noqa: S307 (test-only)
        assert sorted(args) == [float(x) for x in lab.args]


# ---- knot insertion ----------------------------------------------------------------------


@SETTINGS
@given(st.integers(1, 5), st.integers(0, 2**31), st.floats(0.05, 0.95), st.data())
def test_split_interval_equals_knot_insertion_open(n, seed, t, data):
    N = n + 4
    s, P = open_curve(n, N, seed)
    iv = knot_intervals(s, n)
    o = iv.offset
    j = data.draw(st.integers(n - 1 - o, N - 2 - o))
    P2, iv2 = split_interval(P, iv, j, t)
    u = s[j + o] + t * iv.d[j]
    k2, Q = insert_knot(s, n, P, u)
    assert np.abs(P2 - Q).max() < TOL
    assert np.allclose(iv2.knot_vector(origin=s[o]), k2)


@SETTINGS
@given(
    st.integers(1, 5), st.integers(0, 2**31), st.floats(0, 1).map(lambda f: round(f, 6)), st.data()
)
def test_split_interval_periodic_keeps_curve(n, seed, t, data):
    N = data.draw(st.integers(n + 1, n + 4))
    P, iv = periodic(n, N, seed, zeros=data.draw(st.booleans()) and n >= 2)
    j = data.draw(st.integers(0, N - 1))
    P2, iv2 = split_interval(P, iv, j, t)
    assert len(P2) == N + 1 and np.isclose(iv2.d[j] + iv2.d[j + 1], iv.d[j])
    x = taus(iv)
    assert np.abs(curve_points(P2, iv2, x) - curve_points(P, iv, x)).max() < 1e-11


def test_figure_5_18_split_d1_at_one_third():
    P = np.array([[0, 0], [1, 3], [4, 3.5], [6, 1], [4, -1.0]])
    iv = KnotIntervals(3, [1, 2, 1, 1.5, 1], periodic=True)
    P2, iv2 = split_interval(P, iv, 1, 1 / 3)
    assert np.allclose(iv2.d, [1, 2 / 3, 4 / 3, 1, 1.5, 1])
    # A, B, C replace P_1 and P_2; each lies 1/3 along the segment labelled d_1 of its edge
    A, B, C = P2[1], P2[2], P2[3]
    assert np.allclose(A, P[0] + (1 + 1 + 2 / 3) / (1 + 1 + 2) * (P[1] - P[0]))  # d_4, d_0, d_1
    assert np.allclose(B, P[1] + (1 + 2 / 3) / (1 + 2 + 1) * (P[2] - P[1]))
    assert np.allclose(C, P[2] + (2 / 3) / (2 + 1 + 1.5) * (P[3] - P[2]))
    assert np.allclose(P2[[0, 4, 5]], P[[0, 3, 4]])


def test_edge_division_points_are_bezier_points():
    s, P = open_curve(3, 7, 3)
    iv = knot_intervals(s, 3)
    pieces = dict(((float(a), float(b)), Q) for (a, b), Q in bezier_pieces(s, 3, P))
    divs = edge_division_points(P, iv)
    for e in range(1, len(P) - 2):  # edges with their segment in the domain
        Q = pieces[(s[e + 1], s[e + 2])]
        assert np.abs(divs[e] - Q[1:3]).max() < TOL


# ---- interval halving -------------------------------------------------------------------


@pytest.mark.parametrize("seed", range(4))
def test_halving_quadratic_open_eq_5_3(seed):
    s, P = open_curve(2, 7, seed)
    iv = knot_intervals(s, 2)
    Q, iv2 = halve_intervals(P, iv)
    assert len(Q) == 2 * len(P) - 2
    x = np.linspace(s[1], s[-2], 31)
    assert (
        np.abs(curve(iv2.knot_vector(origin=s[0] + iv.d[0] / 2), 2, Q, x) - curve(s, 2, P, x)).max()
        < TOL
    )
    # the knot-vector algorithm: insert every midpoint of the domain
    k, R = s, P
    for a, b in zip(s[1:-2], s[2:-1], strict=True):
        k, R = insert_knot(k, 2, R, (a + b) / 2)
    assert np.abs(Q[1:-1] - R[1:-1]).max() < TOL


@pytest.mark.parametrize("n", [2, 3])
@pytest.mark.parametrize("seed", range(3))
def test_halving_periodic_eq_5_3_to_5_5(n, seed):
    P, iv = periodic(n, 5 + seed, seed)
    Q, iv2 = halve_intervals(P, iv)
    assert len(Q) == 2 * len(P)
    assert np.allclose(sorted(iv2.d), sorted([x / 2 for x in iv.d] * 2))
    shift = iv.d[0] / 2 if n == 2 else 0.0  # quadratic Q_0 carries the second half of d_0
    x = taus(iv)
    assert np.abs(curve_points(Q, iv2, x, origin=shift) - curve_points(P, iv, x)).max() < TOL


def test_halving_unsupported_degree():
    P, iv = periodic(4, 6, 0)
    with pytest.raises(BsvizError, match="insert_knot"):
        halve_intervals(P, iv)


# ---- degree elevation ---------------------------------------------------------------------


@pytest.mark.parametrize("n", [1, 2, 3])
@pytest.mark.parametrize("seed", range(3))
def test_degree_elevation_periodic(n, seed):
    P, iv = periodic(n, 5 + seed, seed)
    Q, iv2 = elevate_degree_intervals(P, iv)
    assert iv2.degree == n + 1 and len(Q) == 2 * len(P)
    assert sorted(iv2.d) == sorted(list(iv.d) + [0.0] * len(iv.d))  # d_1, 0, d_2, 0, ...
    x = taus(iv)
    assert np.abs(curve_points(Q, iv2, x) - curve_points(P, iv, x)).max() < TOL
    # the knot-vector (polar form) elevation of the unwrapped curve gives the same curve
    k, U = unwrap(P, iv)
    k2, U2 = elevate_degree(k, n, U)
    a, L = k[n - 1], sum(iv.d)
    y = np.linspace(a, a + L, 17)
    assert np.abs(curve(k2, n + 1, U2, y) - curve_points(P, iv, y)).max() < TOL


def test_degree_elevation_degree_one_open():
    s, P = open_curve(1, 5, 7)
    iv = knot_intervals(s, 1)
    Q, iv2 = elevate_degree_intervals(P, iv)
    assert np.allclose(Q[1::2], (P[:-1] + P[1:]) / 2)
    k2, R = elevate_degree(s, 1, P)
    assert np.allclose(iv2.knot_vector(origin=s[0]), k2) and np.abs(Q - R).max() < TOL


def test_degree_elevation_open_needs_periodic():
    s, P = open_curve(2, 5, 7)
    with pytest.raises(BsvizError, match="elevate_degree"):
        elevate_degree_intervals(P, knot_intervals(s, 2))


# ---- hodograph -------------------------------------------------------------------------


@pytest.mark.parametrize("n", [2, 3, 4, 5])
def test_hodograph_eq_5_6_open(n):
    s, P = open_curve(n, n + 4, n)
    iv = knot_intervals(s, n)
    Q, iv2 = hodograph_intervals(P, iv)
    k2, _, H = hodograph(s, n, P)
    assert np.abs(Q - H).max() < TOL
    assert np.allclose(iv2.knot_vector(origin=k2[iv2.offset]), k2)


@pytest.mark.parametrize("n", [2, 3, 4, 5])
def test_hodograph_eq_5_6_periodic(n):
    P, iv = periodic(n, n + 3, n)
    Q, iv2 = hodograph_intervals(P, iv)
    k, U = unwrap(P, iv)
    x = np.linspace(k[n - 1], k[n - 1] + sum(iv.d), 13)[:-1]
    dP = basis_functions(with_dummy_knots(k), n, x, derivative=1) @ U
    origin = iv.d[0] if n % 2 == 0 else 0.0  # even n: the hodograph's d_0 is the old d_1
    assert np.abs(curve_points(Q, iv2, x, origin=origin) - dP).max() < 1e-10


# ---- split-interval notation ---------------------------------------------------------------


def test_split_interval_notation_figure_5_23():
    P = np.array([[0, 0], [0, 3], [4, 3], [4, 0.0]])
    iv = KnotIntervals(3, [1, 3, 1, 2], periodic=True)  # top edge P_1P_2 has interval 3
    P2, iv2 = expand_split_interval(P, iv, 1, [1, 2])
    assert np.allclose(iv2.d, [1, 1, 2, 1, 2])
    x = taus(iv)
    assert np.abs(curve_points(P2, iv2, x) - curve_points(P, iv, x)).max() < TOL


def test_split_interval_notation_de_boor_figure_5_24():
    P = np.array([[0, 0], [0, 3], [4, 3], [4, 0.0]])
    iv = KnotIntervals(3, [1, 3, 1, 2], periodic=True)
    P2, iv2 = expand_split_interval(P, iv, 1, [1.2, 0, 0, 1.8])
    assert np.allclose(iv2.d, [1, 1.2, 0, 0, 1.8, 1, 2])  # a triple knot
    x = taus(iv)
    assert np.abs(curve_points(P2, iv2, x) - curve_points(P, iv, x)).max() < TOL
    # the control point between the two zero intervals is the curve point: de Boor
    tau = iv.d[0] + 1.2
    assert np.abs(P2[3] - curve_points(P, iv, [tau])[0]).max() < TOL
    k, U = unwrap(P, iv)
    assert np.allclose(P2[3], polar_value(k, 3, U, [tau] * 3))


def test_split_errors():
    P, iv = periodic(3, 5, 0)
    with pytest.raises(BsvizError, match="sum to"):
        expand_split_interval(P, iv, 1, [0.1, 0.1])
    s, Po = open_curve(3, 6, 0)
    with pytest.raises(BsvizError, match="domain"):
        split_interval(Po, knot_intervals(s, 3), -1, 0.5)
    with pytest.raises(BsvizError, match="control points go with"):
        split_interval(Po[:-1], knot_intervals(s, 3), 1, 0.5)
