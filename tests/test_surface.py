"""Surfaces (Hovey eq. 5.8), volumes (eq. 5.9), NURBS (eq. 4.2), the §5.3 shapes and morphs."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline, NdBSpline

from bsviz.errors import BsvizError
from bsviz.geometry.basis import basis_functions
from bsviz.geometry.morph import morph, morph_frames
from bsviz.geometry.shapes import (
    TABLE_5_2_NET,
    bilinear_shape_function,
    half_cylinder_to_sphere,
    half_cylinder_to_sphere_nets,
    quad_to_tri,
    quarter_circle_comparison,
    quarter_cylinder,
    quarter_cylinder_to_sphere,
    square_net,
    square_to_triangle,
    square_to_triangle_net,
    table_5_2_surface,
    triangle_net,
    trilinear_cube,
    triquadratic_cube,
)
from bsviz.geometry.surface import BSplineSurface, BSplineVolume, refined_parameters

FAST = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
Q = (0, 0, 0, 1, 1, 1)
CUBIC_KNOTS = (0, 0, 0, 0, 1, 1, 1, 1)
L = (0, 0, 1, 1)


# --------------------------------------------------------------------------------------------
# random cases
# --------------------------------------------------------------------------------------------


@st.composite
def directions(draw, max_degree=3):
    """(knots, degree, n_control, parameters) of one direction: open knots, random interior."""
    p = draw(st.integers(0, max_degree))
    n = draw(st.integers(p + 1, p + 3))
    end = draw(st.sampled_from([1.0, 2.5]))
    inner = draw(st.lists(st.integers(1, 9), min_size=n - p - 1, max_size=n - p - 1, unique=p == 0))
    inner = sorted(inner)
    knots = np.array([0.0] * (p + 1) + [end * k / 10 for k in inner] + [end] * (p + 1))
    x = draw(st.lists(st.floats(0, 1), min_size=1, max_size=5))
    t = np.array(x + [0.0, 1.0]) * end
    return knots, p, n, t


@st.composite
def surfaces(draw, rational=None):
    kt, p, nt, t = draw(directions())
    ku, q, nu, u = draw(directions())
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    net = rng.uniform(-5, 5, (nt, nu, 3))
    if rational is None:
        rational = draw(st.booleans())
    w = rng.uniform(0.2, 3.0, (nt, nu)) if rational else None
    return BSplineSurface(kt, ku, p, q, net, w), t, u


def double_sum(S: BSplineSurface, t, u) -> np.ndarray:
    """Eq. 5.8 literally (eq. 4.2 for NURBS): Python loops over points and control points."""
    Nt = basis_functions(S.knots_t, S.degree_t, t)
    Nu = basis_functions(S.knots_u, S.degree_u, u)
    w = np.ones(S.shape) if S.weights is None else S.weights
    out = np.zeros((len(t), len(u), 3))
    for a in range(len(t)):
        for b in range(len(u)):
            num, den = np.zeros(3), 0.0
            for i in range(S.shape[0]):
                for j in range(S.shape[1]):
                    c = Nt[a, i] * Nu[b, j] * w[i, j]
                    num += c * S.net[i, j]
                    den += c
            out[a, b] = num / den
    return out


def scipy_surface(S: BSplineSurface, t, u) -> np.ndarray:
    """Two scipy design matrices, Dt · P · Duᵀ, in homogeneous coordinates."""
    Dt = BSpline.design_matrix(t, S.knots_t, S.degree_t).toarray()
    Du = BSpline.design_matrix(u, S.knots_u, S.degree_u).toarray()
    w = np.ones(S.shape) if S.weights is None else S.weights
    num = np.einsum("ai,ijk,bj->abk", Dt, S.net * w[..., None], Du)
    den = Dt @ w @ Du.T
    return num / den[..., None]


# --------------------------------------------------------------------------------------------
# eq. 5.8 against independent evaluations
# --------------------------------------------------------------------------------------------


@FAST
@given(surfaces())
def test_surface_matches_double_sum(case):
    S, t, u = case
    np.testing.assert_allclose(S.evaluate(t, u), double_sum(S, t, u), rtol=1e-12, atol=1e-12)


@FAST
@given(surfaces())
def test_surface_matches_scipy_design_matrices(case):
    S, t, u = case
    np.testing.assert_allclose(S.evaluate(t, u), scipy_surface(S, t, u), rtol=1e-12, atol=1e-12)


def test_surface_matches_scipy_ndbspline():
    rng = np.random.default_rng(1)
    kt = [0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1]
    ku = [0, 0, 0, 0.5, 1, 1, 1]
    net = rng.normal(size=(6, 4, 3))
    S = BSplineSurface(kt, ku, 3, 2, net)
    t, u = np.linspace(0, 1, 7), np.linspace(0, 1, 5)
    spl = NdBSpline((np.array(kt, float), np.array(ku, float)), net, (3, 2))
    xi = np.stack(np.meshgrid(t, u, indexing="ij"), axis=-1).reshape(-1, 2)
    ref = spl(xi).reshape(7, 5, 3)
    np.testing.assert_allclose(S.evaluate(t, u), ref, atol=1e-12)


@FAST
@given(surfaces())
def test_evaluate_points_matches_grid(case):
    S, t, u = case
    grid = S.evaluate(t, u)
    T, U = np.meshgrid(t, u, indexing="ij")
    pts = S.evaluate_points(T.ravel(), U.ravel())
    np.testing.assert_allclose(pts, grid.reshape(-1, 3), rtol=1e-12, atol=1e-12)


def test_table_5_2_centre_point():
    """S(0.5, 0.5) of Example 30 from eq. 5.8 with the Bernstein values written out by hand.

    The document does not print the number; by hand x = 3, y = 4, z = 9/16 (0.5625).
    """
    bt = [1 / 8, 3 / 8, 3 / 8, 1 / 8]  # B_i^3(1/2)
    bu = [1 / 4, 1 / 2, 1 / 4]  # B_j^2(1/2)
    ref = sum(bt[i] * bu[j] * TABLE_5_2_NET[i, j] for i in range(4) for j in range(3))
    np.testing.assert_allclose(ref, [3.0, 4.0, 0.5625], atol=1e-15)
    S = table_5_2_surface()
    np.testing.assert_allclose(S.evaluate([0.5], [0.5])[0, 0], [3.0, 4.0, 0.5625], atol=1e-14)


def test_table_5_2_grids():
    S = table_5_2_surface()
    t, u, P = S.grid(1)
    assert P.shape == (3, 3, 3)
    np.testing.assert_array_equal(t, [0, 0.5, 1])
    np.testing.assert_allclose(P[1, 1], [3.0, 4.0, 0.5625])
    _, _, P4 = S.grid(4)
    assert P4.shape == (17, 17, 3)
    # a Bézier patch interpolates its four corner control points
    for a, i in ((0, 0), (-1, -1)):
        for b, j in ((0, 0), (-1, -1)):
            np.testing.assert_allclose(P4[a, b], TABLE_5_2_NET[i, j], atol=1e-14)


def test_uniform_knots_use_the_base_interval():
    """A uniform (not open) knot vector: the domain is [T_p, T_n] and the basis sums to one."""
    S = BSplineSurface(range(7), range(7), 2, 2, np.ones((4, 4, 3)) * [1.0, 2.0, 3.0])
    assert S.domain_t == (2.0, 4.0)
    t, u, P = S.grid(2)
    np.testing.assert_allclose(t, [2, 2.25, 2.5, 2.75, 3, 3.25, 3.5, 3.75, 4])
    np.testing.assert_allclose(P, np.broadcast_to([1.0, 2.0, 3.0], P.shape), atol=1e-14)
    with pytest.raises(BsvizError, match="outside the parameter domain"):
        S.evaluate([1.0], [3.0])


def test_patch_is_immutable_and_does_not_alias_its_input():
    net = TABLE_5_2_NET.copy()
    S = BSplineSurface(CUBIC_KNOTS, Q, 3, 2, net)
    net[:] = 0
    np.testing.assert_allclose(S.evaluate([0.5], [0.5])[0, 0], [3.0, 4.0, 0.5625])
    with pytest.raises(ValueError):
        S.net[0, 0, 0] = 1.0


def test_refined_parameters_per_nonempty_span():
    T = [0, 0, 0, 1, 1, 3, 3, 3]
    x = refined_parameters(T, 2, degree=2)
    np.testing.assert_allclose(x, [0, 0.25, 0.5, 0.75, 1, 1.5, 2, 2.5, 3])
    np.testing.assert_allclose(refined_parameters(T, 0, degree=2), [0, 1, 3])


# --------------------------------------------------------------------------------------------
# derivatives and normals
# --------------------------------------------------------------------------------------------


@FAST
@given(surfaces())
def test_partials_match_finite_differences(case):
    S, _, _ = case
    (t0, t1), (u0, u1) = S.domain_t, S.domain_u
    # interior points away from knots (derivatives jump at knots of low continuity)
    t = t0 + (t1 - t0) * np.array([0.137, 0.713])
    u = u0 + (u1 - u0) * np.array([0.291, 0.853])
    kt = np.asarray(S.knots_t)
    ku = np.asarray(S.knots_u)
    if np.min(np.abs(t[:, None] - kt)) < 1e-3 or np.min(np.abs(u[:, None] - ku)) < 1e-3:
        return
    h = 1e-6
    St, Su = S.partials(t, u)
    fd_t = (S.evaluate(t + h, u) - S.evaluate(t - h, u)) / (2 * h)
    fd_u = (S.evaluate(t, u + h) - S.evaluate(t, u - h)) / (2 * h)
    for got, ref in ((St, fd_t), (Su, fd_u)):
        np.testing.assert_allclose(got, ref, rtol=1e-6, atol=1e-6 * (1 + np.abs(ref).max()))
    Stt, Stu, Suu = S.second_partials(t, u)
    h = 1e-4
    fd_tu = (S.partials(t, u + h)[0] - S.partials(t, u - h)[0]) / (2 * h)
    fd_tt = (S.partials(t + h, u)[0] - S.partials(t - h, u)[0]) / (2 * h)
    fd_uu = (S.partials(t, u + h)[1] - S.partials(t, u - h)[1]) / (2 * h)
    for got, ref in ((Stt, fd_tt), (Stu, fd_tu), (Suu, fd_uu)):
        np.testing.assert_allclose(got, ref, rtol=1e-5, atol=1e-5 * (1 + np.abs(ref).max()))


def test_bilinear_shape_function():
    """hovey-5.5: z = (1 − t)(1 − u), x = t, y = u."""
    (S,) = bilinear_shape_function()
    t, u, P = S.grid(3)
    T, U = np.meshgrid(t, u, indexing="ij")
    np.testing.assert_allclose(P[..., 0], T, atol=1e-15)
    np.testing.assert_allclose(P[..., 1], U, atol=1e-15)
    np.testing.assert_allclose(P[..., 2], (1 - T) * (1 - U), atol=1e-15)
    # normal ∝ (−∂z/∂x, −∂z/∂y, 1) = (1 − u, 1 − t, 1)
    n = S.normals(t, u)
    ref = np.stack([1 - U, 1 - T, np.ones_like(T)], axis=-1)
    ref /= np.linalg.norm(ref, axis=-1, keepdims=True)
    np.testing.assert_allclose(n, ref, atol=1e-14)


# Patches whose net has a whole row or column at one point, and where it sits: (shape, patch
# index, "t0"/"t1"/"u0"/"u1").
POLES = [
    ("5.8", 2, "u0"),
    ("5.8", 3, "u0"),
    ("5.10", 0, "u0"),
    ("5.10", 2, "u0"),
    ("5.12", 0, "u0"),
    ("5.12", 2, "u0"),
    ("5.14", 0, "t1"),
    ("5.14", 1, "t1"),
]
SHAPES = {
    "5.8": quad_to_tri,
    "5.10": quarter_cylinder,
    "5.12": quarter_cylinder_to_sphere,
    "5.14": lambda: half_cylinder_to_sphere(1.0),
}


@pytest.mark.parametrize(("shape", "index", "edge"), POLES)
def test_normals_unit_at_coalesced_control_points(shape, index, edge):
    S = SHAPES[shape]()[index]
    t, u, _ = S.grid(3)
    # the edge really is a pole: S_t × S_u vanishes there
    St, Su = S.partials(t, u)
    raw = np.linalg.norm(np.cross(St, Su), axis=-1)
    sel = {"u0": (slice(None), 0), "t1": (-1, slice(None))}[edge]
    assert np.all(raw[sel] < 1e-12)
    n = S.normals(t, u)
    assert np.all(np.isfinite(n))
    np.testing.assert_allclose(np.linalg.norm(n, axis=-1), 1.0, atol=1e-12)
    # the pole normal is the limit of the interior normals next to it
    eps = 1e-5
    if edge == "u0":
        near = S.normals(t, [eps])[:, 0]
    else:
        near = S.normals([1 - eps], u)[0]
    assert np.all(np.sum(n[sel] * near, axis=-1) > 1 - 1e-6)


def test_normals_every_figure_patch_finite_and_unit():
    patches = [
        *quad_to_tri(),
        *quarter_cylinder(),
        *quarter_cylinder_to_sphere(),
        *trilinear_cube(),
        *triquadratic_cube(),
        table_5_2_surface(),
    ]
    for s in np.arange(21) / 20:
        patches += half_cylinder_to_sphere(s) + square_to_triangle(s)
    for S in patches:
        t, u, _ = S.grid(2)
        n = S.normals(t, u)
        assert np.all(np.isfinite(n))
        np.testing.assert_allclose(np.linalg.norm(n, axis=-1), 1.0, atol=1e-12)


def test_normals_at_a_second_order_pole_use_the_neighbouring_parameter():
    """Columns u = 0 and u = 1/2 of the net at one point: S_t, S_u and S_tu all vanish at u = 0."""
    net = triangle_net(0.0)
    net[:, 1] = net[:, 0]
    S = BSplineSurface(Q, Q, 2, 2, net)
    t = np.linspace(0, 1, 9)
    St, Su = S.partials(t, [0.0])
    assert np.all(np.linalg.norm(St, axis=-1) < 1e-14)
    assert np.all(np.linalg.norm(Su, axis=-1) < 1e-14)
    n = S.normals(t, [0.0])[:, 0]
    assert np.all(np.isfinite(n))
    np.testing.assert_allclose(np.linalg.norm(n, axis=-1), 1.0, atol=1e-12)
    near = S.normals(t, [1e-3])[:, 0]
    assert np.all(np.sum(n * near, axis=-1) > 1 - 1e-4)


def test_normal_of_a_patch_collapsed_to_a_point_is_zero_not_nan():
    S = BSplineSurface(Q, Q, 2, 2, np.ones((3, 3, 3)))
    n = S.normals([0, 0.5, 1], [0, 1])
    assert np.all(np.isfinite(n))
    np.testing.assert_array_equal(n, 0.0)


def test_normals_on_planar_patch():
    (S,) = square_to_triangle(0.0)  # the square in the plane x = 0
    t, u, _ = S.grid(2)
    n = S.normals(t, u)
    np.testing.assert_allclose(np.abs(n[..., 0]), 1.0, atol=1e-14)


# --------------------------------------------------------------------------------------------
# NURBS
# --------------------------------------------------------------------------------------------


def test_nurbs_quarter_cylinder_is_exactly_circular():
    """Weights (1, √2/2, 1) across the hovey-5.10 cylinder make the arc a circle of radius 1."""
    cyl = quarter_cylinder()[1]
    w = np.tile([1.0, np.sqrt(2) / 2, 1.0], (3, 1))
    S = BSplineSurface(Q, Q, 2, 2, cyl.net, w)
    t, u, P = S.grid(6)
    r = np.hypot(P[..., 1], P[..., 2])
    np.testing.assert_allclose(r, 1.0, rtol=0, atol=1e-14)
    # and its normals are radial
    n = S.normals(t, u)
    radial = P.copy()
    radial[..., 0] = 0
    np.testing.assert_allclose(np.abs(np.sum(n * radial, axis=-1)), 1.0, atol=1e-13)
    # the non-rational cylinder bulges to 3√2/4 at u = 1/2
    r0 = np.hypot(*cyl.evaluate([0.5], [0.5])[0, 0, 1:])
    assert r0 == pytest.approx(3 * np.sqrt(2) / 4, abs=1e-15)


def test_quarter_circle_comparison():
    c = quarter_circle_comparison(nbi=6)
    assert c.t.shape == (65,)
    assert np.max(np.abs(c.rational_error)) < 1e-14
    assert np.max(c.polynomial_error) == pytest.approx(3 * np.sqrt(2) / 4 - 1, abs=1e-15)
    assert np.all(c.polynomial_error >= -1e-15)
    assert c.polynomial_error[0] == pytest.approx(0, abs=1e-15)
    assert c.polynomial_error[-1] == pytest.approx(0, abs=1e-15)
    # both arcs run from angle 0 to 90° and share their end points
    np.testing.assert_allclose(c.rational[[0, -1]], [[1, 0], [0, 1]], atol=1e-15)
    np.testing.assert_allclose(c.rational_angle[[0, -1]], [0, np.pi / 2], atol=1e-15)
    assert np.all(np.diff(c.rational_angle) > 0)


def test_rational_with_equal_weights_is_the_bspline():
    rng = np.random.default_rng(3)
    net = rng.normal(size=(4, 3, 3))
    a = BSplineSurface([0, 0, 0, 0.5, 1, 1, 1], Q, 2, 2, net)
    b = BSplineSurface([0, 0, 0, 0.5, 1, 1, 1], Q, 2, 2, net, np.full((4, 3), 2.5))
    t = np.linspace(0, 1, 9)
    np.testing.assert_allclose(a.evaluate(t, t), b.evaluate(t, t), atol=1e-14)
    for x, y in zip(a.partials(t, t), b.partials(t, t), strict=True):
        np.testing.assert_allclose(x, y, atol=1e-13)


# --------------------------------------------------------------------------------------------
# volumes (eq. 5.9)
# --------------------------------------------------------------------------------------------


def test_trilinear_box_volume_is_the_affine_map():
    i, j, k = np.meshgrid([0, 1], [0, 1], [0, 1], indexing="ij")
    lattice = np.stack([10.0 * i, 20.0 * j, 30.0 * k], axis=-1)
    V = BSplineVolume(L, L, L, 1, 1, 1, lattice)
    t, u, v = np.linspace(0, 1, 5), np.linspace(0, 1, 6), np.linspace(0, 1, 7)
    P = V.evaluate(t, u, v)
    assert P.shape == (5, 6, 7, 3)
    T, U, W = np.meshgrid(t, u, v, indexing="ij")
    np.testing.assert_allclose(P, np.stack([10 * T, 20 * U, 30 * W], axis=-1), atol=1e-13)
    _, _, _, G = V.grid(2)
    assert G.shape == (5, 5, 5, 3)


def test_volume_matches_triple_sum():
    rng = np.random.default_rng(7)
    kt, ku, kv = [0, 0, 0, 0, 1, 1, 1, 1], [0, 0, 0, 0.4, 1, 1, 1], [0, 0, 0.5, 1, 1]
    lattice = rng.normal(size=(4, 4, 3, 3))
    w = rng.uniform(0.5, 2, (4, 4, 3))
    t, u, v = rng.uniform(0, 1, 3), rng.uniform(0, 1, 4), np.array([0.0, 0.3, 1.0])
    Nt, Nu, Nv = (basis_functions(k, p, x) for k, p, x in ((kt, 3, t), (ku, 2, u), (kv, 1, v)))
    for weights in (None, w):
        V = BSplineVolume(kt, ku, kv, 3, 2, 1, lattice, weights)
        ww = np.ones((4, 4, 3)) if weights is None else weights
        ref = np.empty((3, 4, 3, 3))
        for a in range(3):
            for b in range(4):
                for c in range(3):
                    R = Nt[a][:, None, None] * Nu[b][None, :, None] * Nv[c][None, None, :] * ww
                    ref[a, b, c] = np.tensordot(R, lattice, axes=3) / R.sum()
        np.testing.assert_allclose(V.evaluate(t, u, v), ref, atol=1e-12)


# --------------------------------------------------------------------------------------------
# shapes and morphs
# --------------------------------------------------------------------------------------------


def test_cubes_lie_on_the_unit_cube_and_agree():
    lin, quad = trilinear_cube(), triquadratic_cube()
    assert len(lin) == len(quad) == 6
    t = np.linspace(0, 1, 5)
    for face, (a, b) in enumerate(zip(lin, quad, strict=True)):
        P = a.evaluate(t, t)
        # linear precision: the biquadratic face with nets at 0, 0.5, 1 is the bilinear face
        np.testing.assert_allclose(b.evaluate(t, t), P, atol=1e-15)
        axis, side = divmod(face, 2)
        np.testing.assert_allclose(P[..., axis], float(side), atol=1e-15)
        assert P.min() >= -1e-15 and P.max() <= 1 + 1e-15


def test_quad_to_tri_end_cap_coalesces():
    patches = quad_to_tri()
    assert len(patches) == 4
    for x, S in enumerate(patches):
        t, u, P = S.grid(2)
        np.testing.assert_allclose(P[..., 0], x, atol=1e-15)
    t = np.linspace(0, 1, 9)
    for S in patches[2:]:
        edge = S.evaluate(t, [0.0])[:, 0]
        np.testing.assert_allclose(edge[:, 1:], 0.0, atol=1e-15)


def test_quarter_cylinder_is_watertight():
    cap0, cyl, cap3 = quarter_cylinder()
    t = np.linspace(0, 1, 11)
    np.testing.assert_allclose(
        cap0.evaluate(t, [1.0])[:, 0], cyl.evaluate([0.0], t[::-1])[0], atol=1e-15
    )
    np.testing.assert_allclose(
        cap3.evaluate(t, [1.0])[:, 0], cyl.evaluate([1.0], t[::-1])[0], atol=1e-15
    )


def test_morph_frames_square_to_triangle():
    frames = morph_frames(square_net(), triangle_net(), n=20)
    assert frames.shape == (21, 3, 3, 3)
    np.testing.assert_array_equal(frames[0], square_net())
    np.testing.assert_array_equal(frames[20], triangle_net())
    np.testing.assert_array_equal(frames[20][..., 1:], quad_to_tri()[3].net[..., 1:])
    for i in range(21):
        np.testing.assert_allclose(frames[i], square_to_triangle_net(i / 20), atol=1e-15)


def test_morph_frames_half_cylinder_to_half_sphere():
    start = np.stack(half_cylinder_to_sphere_nets(0.0))
    end = np.stack(half_cylinder_to_sphere_nets(1.0))
    frames = morph_frames(start, end)
    assert frames.shape == (21, 2, 3, 3, 3)
    np.testing.assert_array_equal(frames[0], start)
    np.testing.assert_array_equal(frames[-1], end)
    for i in range(21):
        np.testing.assert_allclose(
            frames[i], np.stack(half_cylinder_to_sphere_nets(i / 20)), atol=1e-15
        )
    np.testing.assert_allclose(end[:, 2], np.tile([0.75, 0, 0], (2, 3, 1)), atol=1e-15)
    a, b = half_cylinder_to_sphere(1.0)
    np.testing.assert_allclose(a.evaluate([1.0], [0, 0.5, 1])[0], [[0.75, 0, 0]] * 3, atol=1e-15)
    np.testing.assert_allclose(b.net[..., 1], -a.net[..., 1])


def test_morph_midpoint():
    np.testing.assert_allclose(morph(np.zeros((2, 2, 3)), np.ones((2, 2, 3)), 0.25), 0.25)


def test_with_net_keeps_knots_and_degrees():
    S = table_5_2_surface()
    R = S.with_net(TABLE_5_2_NET + 1)
    assert R.degree_t == 3 and R.degree_u == 2
    np.testing.assert_allclose(R.evaluate([0.5], [0.5])[0, 0], [4, 5, 1.5625])


# --------------------------------------------------------------------------------------------
# bad input
# --------------------------------------------------------------------------------------------

NET = np.zeros((3, 3, 3))


@pytest.mark.parametrize(
    ("make", "words"),
    [
        (lambda: BSplineSurface(Q, (0, 0, 1, 1), 2, 2, NET), "u direction"),
        (lambda: BSplineSurface((0, 0, 1, 1, 1), Q, 2, 2, NET), "t direction"),
        (lambda: BSplineSurface(Q, Q, 2, -1, NET), "u direction"),
        (lambda: BSplineSurface(Q, (0, 0, 0, 2, 1, 1), 2, 2, NET), "u direction"),
        (lambda: BSplineSurface(Q, Q, 2, 2, np.zeros((3, 3))), "shape"),
        (lambda: BSplineSurface(Q, Q, 2, 2, [[["a"]]]), "numbers"),
        (lambda: BSplineSurface(Q, Q, 2, 2, np.full((3, 3, 3), np.nan)), "not finite"),
        (lambda: BSplineSurface(Q, Q, 2, 2, NET, np.zeros((3, 3))), "positive"),
        (lambda: BSplineSurface(Q, Q, 2, 2, NET, -np.ones((3, 3))), "positive"),
        (lambda: BSplineSurface(Q, Q, 2, 2, NET, np.full((3, 3), np.inf)), "positive"),
        (lambda: BSplineSurface(Q, Q, 2, 2, NET, np.ones((3, 2))), "one weight per"),
        (lambda: BSplineSurface(Q, Q, 2, 2, NET).evaluate([1.5], [0]), "outside"),
        (lambda: BSplineSurface(Q, Q, 2, 2, NET).evaluate([0], [np.nan]), "finite"),
        (lambda: BSplineSurface(Q, Q, 2, 2, NET).grid(-1), "nbi"),
        (lambda: BSplineSurface(Q, Q, 2, 2, np.zeros((3, 3, 2))).normals([0], [0]), "3"),
        (lambda: BSplineVolume(L, L, Q, 1, 1, 1, np.zeros((2, 2, 2, 3))), "v direction"),
        (lambda: BSplineVolume(L, L, L, 1, 1, 1, np.zeros((2, 2, 3))), "shape"),
        (lambda: morph(np.zeros((3, 3, 3)), np.zeros((2, 3, 3)), 0.5), "same shape"),
        (lambda: morph(NET, NET, 1.5), "outside [0, 1]"),
        (lambda: morph_frames(NET, NET, 0), "whole number"),
    ],
)
def test_bad_input_raises_one_line_bsviz_error(make, words):
    with pytest.raises(BsvizError) as err:
        make()
    msg = str(err.value)
    assert words in msg
    assert "\n" not in msg


def _scipy_grid(s: BSplineSurface, t, u):
    Dt = BSpline.design_matrix(t, s.knots_t, s.degree_t).toarray()
    Du = BSpline.design_matrix(u, s.knots_u, s.degree_u).toarray()
    return np.einsum("ai,bj,ijd->abd", Dt, Du, s.net, optimize=True)


def test_grid_results_of_successive_calls_are_independent():
    # the first contraction goes through a buffer kept between calls: no result may share it
    rng = np.random.default_rng(5)
    knots = np.r_[[0.0] * 4, np.linspace(0, 1, 98)[1:-1], [1.0] * 4]
    s = BSplineSurface(knots, knots, 3, 3, rng.normal(size=(100, 100, 3)))
    t, u = np.linspace(0, 1, 200), np.linspace(0, 1, 150)
    first = s.evaluate(t, u)
    kept = first.copy()
    second = s.evaluate(u, t)
    np.testing.assert_array_equal(first, kept)
    assert not np.shares_memory(first, second)
    assert np.abs(first - _scipy_grid(s, t, u)).max() < 1e-12
    assert np.abs(second - _scipy_grid(s, u, t)).max() < 1e-12


def test_grid_evaluation_in_threads_gives_each_its_own_values():
    # same shapes in every thread, so a buffer shared between threads would be overwritten
    from concurrent.futures import ThreadPoolExecutor

    rng = np.random.default_rng(6)
    cases = []
    for _ in range(4):
        knots = np.r_[[0.0] * 4, np.sort(rng.uniform(0, 1, 96)), [1.0] * 4]
        s = BSplineSurface(knots, knots, 3, 3, rng.normal(size=(100, 100, 3)))
        t = np.sort(rng.uniform(0, 1, 400))
        cases.append((s, t, _scipy_grid(s, t, t)))

    def run(case):
        s, t, ref = case
        return max(np.abs(s.evaluate(t, t) - ref).max() for _ in range(20))

    with ThreadPoolExecutor(4) as pool:
        assert max(pool.map(run, cases)) < 1e-12
