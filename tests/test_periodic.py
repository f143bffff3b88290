"""Closed curves: cao's periodic spline and Hovey's periodic modified Bézier elements."""

import numpy as np
import pytest

from bsviz.errors import BsvizError
from bsviz.geometry.basis import basis_functions
from bsviz.geometry.periodic import (
    left_open_modified_quadratic_basis,
    periodic_curve,
    periodic_modified_bezier_elements,
    periodic_modified_quadratic_basis,
)

CIRCLE8 = np.array([(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1)], float)
FIVE = np.array([(0, 0), (2, 0), (3, 2), (1, 3), (-1, 1)], float)


@pytest.mark.parametrize("degree", [2, 3])
def test_cao_9_10_periodic_spline_is_closed_and_smooth(degree):
    curve = periodic_curve(FIVE, degree)
    a, b = curve.domain
    assert (a, b) == (degree, 5 + degree)
    ends = np.array([a, b])
    start, end = curve(ends)
    np.testing.assert_allclose(start, end, atol=1e-14)
    for order in range(1, degree):  # C^{k−1}: C^1 for quadratic, C^2 for cubic
        d = curve.derivative_values(ends, order)
        np.testing.assert_allclose(d[0], d[1], atol=1e-12)


def test_hovey_1_13_periodic_basis_is_uniform_quadratic_piece():
    t = np.linspace(0, 1, 101)
    Nhat = periodic_modified_quadratic_basis(t)
    N = basis_functions(np.arange(6.0), 2, 2 + t[:-1])  # span [2, 3) of T = {0..5}
    np.testing.assert_allclose(Nhat[:-1], N[:, :3], atol=1e-15)
    np.testing.assert_allclose(Nhat.sum(axis=1), 1.0, atol=1e-15)


def test_hovey_1_14_left_open_basis_is_first_element_of_open_quadratic():
    t = np.linspace(0, 1, 101)[:-1]
    T = [0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7]  # hovey-1.12
    N = basis_functions(T, 2, t)
    np.testing.assert_allclose(left_open_modified_quadratic_basis(t), N[:, :3], atol=1e-15)


def test_hovey_2_6_element_endpoints_and_c1_joins():
    elements = periodic_modified_bezier_elements(CIRCLE8, 2)
    assert [k for k, _ in elements] == list(range(8))
    h = 1e-7
    for k, element in elements:
        P = CIRCLE8
        np.testing.assert_allclose(element.start, (P[k] + P[(k + 1) % 8]) / 2)
        np.testing.assert_allclose(element.end, (P[(k + 1) % 8] + P[(k + 2) % 8]) / 2)
        nxt = elements[(k + 1) % 8][1]
        out_slope = (element(1.0) - element(1 - h)) / h
        in_slope = (nxt(h) - nxt(0.0)) / h
        np.testing.assert_allclose(out_slope, in_slope, atol=1e-6)


def test_hovey_2_6_elements_equal_periodic_quadratic_bspline():
    curve = periodic_curve(CIRCLE8, 2)
    t = np.linspace(0, 1, 21)
    for k, element in periodic_modified_bezier_elements(CIRCLE8, 2):
        np.testing.assert_allclose(element(t), curve(2 + k + t), atol=1e-14)


def test_hovey_2_7_linear_elements_are_the_closed_polygon():
    elements = periodic_modified_bezier_elements(CIRCLE8, 1)
    for k, element in elements:
        np.testing.assert_allclose(element(0.5)[0], (CIRCLE8[k] + CIRCLE8[(k + 1) % 8]) / 2)


def test_bad_degree():
    with pytest.raises(BsvizError, match="degree 1 or 2"):
        periodic_modified_bezier_elements(CIRCLE8, 3)
    with pytest.raises(BsvizError):
        periodic_curve(CIRCLE8, 0)
