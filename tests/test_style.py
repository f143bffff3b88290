"""The colour rules of the catalogue, measured in CIELAB (ΔE76, D65 white)."""

import math
from itertools import combinations

import pytest
from colours import delta_e, lab  # tests/colours.py

from bsviz.figures import style

pytestmark = pytest.mark.render  # the whole module draws (not imported by make test-fast)


def test_fifteen_basis_functions_have_fifteen_projector_colours():
    colors = [style.basis_color(i) for i in range(15)]
    assert len(set(colors)) == 15
    for washed in ("#bcbd22", "#17becf", "#e377c2", "#7f7f7f", "#8c564b"):
        assert washed not in style.BASIS_COLORS
    for c in colors:
        lightness = lab(c)[0]
        assert 30 <= lightness <= 70, (c, lightness)  # neither washed out nor near-black
    assert min(delta_e(a, b) for a, b in combinations(colors, 2)) > 10


def test_colours_of_one_line_style_are_far_apart():
    """Colour plus dash: two functions drawn with the same dash differ clearly in colour."""
    n = len(style.BASIS_COLORS)
    assert math.gcd(n, len(style.BASIS_LINESTYLES)) == 1  # N_i and N_{i+n} differ in dash
    for i, j in combinations(range(n), 2):
        if style.basis_linestyle(i) == style.basis_linestyle(j):
            assert delta_e(style.basis_color(i), style.basis_color(j)) > 30, (i, j)


def test_the_result_colour_is_distinct_from_every_construction_colour():
    for other in [*style.LEVEL_COLORS, style.CONTROL, style.CURVE, style.KNOT]:
        assert delta_e(style.RESULT, other) > 45, other


def test_the_degree_palette_is_one_hue_growing_darker():
    lightness = [lab(style.degree_color(p))[0] for p in range(5)]
    assert all(a > b for a, b in zip(lightness[:-1], lightness[1:], strict=True))
    assert style.degree_color(9) == style.DEGREE_COLORS[-1]
