"""Bézier curves: Bernstein form, de Casteljau levels and subdivision (cao-1, cao-2, hovey-2.1)."""

import numpy as np
import pytest

from bsviz.errors import BsvizError
from bsviz.geometry.casteljau import bezier_curve, de_casteljau, subdivide
from bsviz.geometry.curve import BSplineCurve

CUBIC = np.array([(0, 0), (0.6, 1.6), (2.1, 1.9), (3, 0)])  # hovey-2.1


def test_de_casteljau_matches_bernstein_form():
    t = np.linspace(0, 1, 101)
    levels = de_casteljau(CUBIC, t)
    assert [lv.shape for lv in levels] == [(101, 4 - r, 2) for r in range(4)]
    np.testing.assert_allclose(levels[-1][:, 0], bezier_curve(CUBIC, t), atol=1e-14)


def test_scalar_levels_shape_and_first_level():
    levels = de_casteljau(CUBIC, 0.3)
    assert [lv.shape for lv in levels] == [(4, 2), (3, 2), (2, 2), (1, 2)]
    np.testing.assert_allclose(levels[1][0], 0.7 * CUBIC[0] + 0.3 * CUBIC[1])


def test_cao_1_end_point_and_tangent():
    h = 1e-7
    s0 = bezier_curve(CUBIC, [0.0])[0]
    np.testing.assert_allclose(s0, CUBIC[0])
    slope = (bezier_curve(CUBIC, [h])[0] - s0) / h
    np.testing.assert_allclose(slope, 3 * (CUBIC[1] - CUBIC[0]), rtol=1e-5)
    np.testing.assert_allclose(bezier_curve(CUBIC, [1.0])[0], CUBIC[3])


def test_cao_2_convex_hull_of_ten_points():
    rng = np.random.default_rng(2)
    P = rng.random((10, 2))
    pts = bezier_curve(P, np.linspace(0, 1, 200))
    assert pts.min(axis=0).min() >= P.min() - 1e-14
    assert np.all(pts >= P.min(axis=0) - 1e-14) and np.all(pts <= P.max(axis=0) + 1e-14)


def test_hovey_2_1_bspline_equals_bernstein():
    curve = BSplineCurve([0, 0, 0, 0, 1, 1, 1, 1], 3, CUBIC)
    t = np.linspace(0, 1, 1000)
    np.testing.assert_allclose(curve(t), bezier_curve(CUBIC, t), atol=1e-14)


def test_subdivide_halves_reproduce_curve():
    left, right = subdivide(CUBIC, 0.4)
    u = np.linspace(0, 1, 50)
    np.testing.assert_allclose(bezier_curve(left, u), bezier_curve(CUBIC, 0.4 * u), atol=1e-14)
    np.testing.assert_allclose(
        bezier_curve(right, u), bezier_curve(CUBIC, 0.4 + 0.6 * u), atol=1e-14
    )


def test_bad_points():
    with pytest.raises(BsvizError, match="control point 1"):
        bezier_curve([[0, 0], [np.nan, 1]], [0.5])
