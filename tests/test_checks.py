"""The one validator of coordinates and weights, through every geometry entry point."""

import warnings

import numpy as np
import pytest

from bsviz.errors import BsvizError
from bsviz.geometry.checks import MAX_COORDINATE, point_grid, point_rows, weight_array
from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.fit import interpolate
from bsviz.geometry.morph import morph
from bsviz.geometry.periodic import periodic_modified_bezier_elements
from bsviz.geometry.surface import BSplineSurface

T2 = [0, 0, 0, 1, 1, 1]
NET_T = [0, 0, 1, 1]


def curve(points):
    return BSplineCurve(T2, 2, points)


def surface(net):
    return BSplineSurface(NET_T, NET_T, 1, 1, net)


def fit(points):
    return interpolate(points, 2)


def periodic(points):
    return list(periodic_modified_bezier_elements(points, 2))


GOOD_ROWS = [[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]
GOOD_NET = [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]

ROWS = [
    ("complex", [[0, 0], [1 + 2j, 2], [2, 0]], "complex number"),
    ("complex array", np.array(GOOD_ROWS, dtype=complex) + 1j, "complex number"),
    ("zero imaginary part", np.array(GOOD_ROWS, dtype=complex), "complex number"),
    ("1e308", [[0, 0], [1e308, 2], [2, 0]], "within ±1e+12"),
    ("huge integer", [[0, 0], [10**400, 2], [2, 0]], "too large"),
    ("nan", [[0, 0], [np.nan, 2], [2, 0]], "point 1 is (nan, 2): not finite"),
    ("inf", [[0, 0], [1, -np.inf], [2, 0]], "not finite"),
    ("text", [[0, 0], ["1", 2], [2, 0]], "of real numbers"),
    ("none", [[0, 0], [None, 2], [2, 0]], "of real numbers"),
    ("ragged", [[0, 0], [1], [2, 0]], "of real numbers"),
    ("flat", [0, 1, 2], "got shape (3,)"),
    ("4-D points", [[0, 0, 0, 0]] * 3, "got shape (3, 4)"),
]


@pytest.mark.parametrize("make", [curve, fit, periodic], ids=["curve", "fit", "periodic"])
@pytest.mark.parametrize("label, points, words", ROWS, ids=[r[0] for r in ROWS])
def test_points_are_refused_with_one_line(make, label, points, words):
    with pytest.raises(BsvizError) as err:
        make(points)
    message = str(err.value)
    assert words in message and "\n" not in message


@pytest.mark.parametrize("make", [curve, fit, periodic], ids=["curve", "fit", "periodic"])
def test_good_points_pass(make):
    make(GOOD_ROWS)


NETS = [
    ("complex", [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1j]]], "complex number"),
    ("1e308", [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1e308]]], "(1, 1) of the net"),
    ("nan", [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, np.nan, 1]]], "not finite"),
    ("a grid of numbers", [[0, 1], [2, 3]], "2 levels of lists"),
    ("text", [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, "z"]]], "real numbers"),
]


@pytest.mark.parametrize("label, net, words", NETS, ids=[n[0] for n in NETS])
def test_nets_are_refused_with_one_line(label, net, words):
    with pytest.raises(BsvizError, match=None) as err:
        surface(net)
    assert words in str(err.value)
    with pytest.raises(BsvizError):
        morph(net, GOOD_NET, 0.5)


@pytest.mark.parametrize(
    "weights, words",
    [
        ([1, 0, 1], "weight 1 is 0"),
        ([1, 1e-300, 1], "weight 1 is 1e-300"),
        ([1, 1e300, 1], "weight 1 is 1e+300"),
        ([1, 1 + 1j, 1], "complex number"),
        ([1, 1], "shape (3,)"),
    ],
)
def test_weights(weights, words):
    with pytest.raises(BsvizError) as err:
        BSplineCurve(T2, 2, GOOD_ROWS, weights)
    assert words in str(err.value)
    with pytest.raises(BsvizError):
        weight_array(weights, (3,))


def test_the_limit_itself_is_accepted_and_nothing_overflows():
    big = MAX_COORDINATE * np.array(GOOD_ROWS) / 2.0  # up to the limit exactly
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # an overflow warning would fail here
        c = curve(big)
        assert np.all(np.isfinite(c(np.linspace(0, 1, 11))))
        q = fit(big / 4)  # an interpolant's polygon overshoots its samples
        assert np.all(np.isfinite(q.control_points))
    assert point_rows([[MAX_COORDINATE, -MAX_COORDINATE]]).shape == (1, 2)
    assert point_grid(GOOD_NET, "net", 2).shape == (2, 2, 3)
