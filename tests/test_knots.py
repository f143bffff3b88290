import numpy as np
import pytest

from bsviz.errors import BsvizError
from bsviz.geometry.knots import (
    distinct_knots,
    greville_abscissae,
    multiplicity,
    nonempty_spans,
    open_uniform_knots,
    uniform_knots,
    validate_knots,
)


def test_knot_count_follows_hovey_eq_2_2():
    validate_knots([0, 0, 0, 0, 1, 1, 1, 1], degree=3, n_control=4)
    with pytest.raises(BsvizError, match=r"needs 8 knots .* got 7"):
        validate_knots([0, 0, 0, 1, 1, 1, 1], degree=3, n_control=4)


def test_open_uniform_matches_hovey_examples():
    assert open_uniform_knots(2, 9).tolist() == [0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7]
    assert open_uniform_knots(4, 9).tolist() == [0] * 5 + [1, 2, 3, 4] + [5] * 5
    assert open_uniform_knots(3, 7, end=1).tolist() == [0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1]


def test_multiplicity_spans_and_distinct():
    T = [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5]
    assert multiplicity(T, 4) == 2
    values, counts, first = distinct_knots(T)
    assert values.tolist() == [0, 1, 2, 3, 4, 5]
    assert counts.tolist() == [3, 1, 1, 1, 2, 3]
    assert first.tolist() == [0, 3, 4, 5, 6, 8]
    assert nonempty_spans(T).tolist() == [2, 3, 4, 5, 7]
    assert uniform_knots(4).tolist() == [0, 1, 2, 3]


def test_greville_abscissae_give_linear_precision():
    T = [0, 0, 0, 0, 1, 5, 6, 8, 8, 8, 8]
    g = greville_abscissae(T, 3)
    from bsviz import basis_functions

    x = np.linspace(0, 8, 33)
    assert np.allclose(basis_functions(T, 3, x) @ g, x)


def test_interior_multiplicity_above_degree_plus_one():
    with pytest.raises(BsvizError, match="repeated 3 times"):
        validate_knots([0, 0, 1, 1, 1, 2, 2], degree=1)


def test_knots_too_close_to_tell_apart():
    # a subnormal span would overflow Cox-de Boor's quotients: refuse it with a clear message
    with pytest.raises(BsvizError, match="knots 1 and 2 differ by only"):
        validate_knots([0, 0, 5e-324, 1, 1], degree=1)
