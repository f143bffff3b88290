"""The numbers in Hovey chapter 1's figures, checked on the figure descriptions themselves."""

import numpy as np
import pytest

from bsviz import basis_functions, bernstein
from bsviz.app.lessons import select
from bsviz.figures.description import Diagram, Graph


def content(figure_id):
    (spec,) = select([figure_id])
    return spec.make()


def basis_series(graph: Graph):
    return [s for p in graph.panels for s in p.series if s.role == "basis"]


def test_all_23_figures_are_declared():
    ids = [f.id for f in select(["hovey-1.*"])]
    assert ids == [f"hovey-1.{k}" for k in range(1, 24)]
    for spec in select(["hovey-1.*"]):
        assert spec.title and spec.caption and spec.source.page


@pytest.mark.parametrize("fid, first", [("hovey-1.1", 0), ("hovey-1.2", 3)])
def test_constants_are_half_open_switches(fid, first):
    """eq. 1.6: N_i^0 = 1 on [T_i, T_{i+1}), 0 elsewhere (right end of the last span closed)."""
    for k, s in enumerate(basis_series(content(fid))):
        i = first + k
        want = ((s.x >= i) & (s.x < i + 1)).astype(float)
        if i == 5:
            want[s.x == 6] = 1.0
        assert np.array_equal(s.y, want), i
        assert s.x.min() == 0 and s.x.max() == 6  # all of [T_0, T_6]


def test_linear_hats_eq_1_14():
    for i, s in enumerate(basis_series(content("hovey-1.3")) + basis_series(content("hovey-1.4"))):
        want = np.clip(1 - np.abs(s.x - (i + 1)), 0, None)
        assert np.allclose(s.y, want, atol=1e-14), i


def test_quadratic_eq_1_17():
    series = basis_series(content("hovey-1.7")) + basis_series(content("hovey-1.8"))
    for i, s in enumerate(series):
        u = s.x - i
        want = np.select(
            [(u >= 0) & (u < 1), (u >= 1) & (u < 2), (u >= 2) & (u < 3)],
            [u**2 / 2, (-2 * u**2 + 6 * u - 3) / 2, (3 - u) ** 2 / 2],
        )
        assert np.allclose(s.y, want, atol=1e-14), i


def _check_recursion_cells(d: Diagram):
    """Every N cell equals eq. 1.8 applied to the two cells it links to."""
    checked = 0
    for k, node in enumerate(d.nodes):
        if node.degree is None or node.degree == 0:
            continue
        links = [link for link in d.links if link.child == k]
        assert len(links) == 2
        total = sum(link.weight * d.nodes[link.parent].curve for link in links)
        assert np.allclose(node.curve, total, atol=1e-14)
        checked += 1
    return checked


def test_recursion_triangle_fig_1_5():
    d = content("hovey-1.5")
    assert _check_recursion_cells(d) == 6
    assert [n.text for n in d.nodes if n.degree is None][0] == r"$\mathsf{T}_{i}$"
    ref = basis_functions(d.knots, 3, d.x)[:, 0]
    cubic = next(n for n in d.nodes if n.degree == 3)
    assert np.allclose(cubic.curve, ref)


@pytest.mark.parametrize("fid", ["hovey-1.6", "hovey-1.9"])
def test_recursion_grid_figs_1_6_and_1_9(fid):
    d = content(fid)
    assert _check_recursion_cells(d) == 6
    headers = dict(d.columns)
    assert list(headers["# spans"].values()) == ["1", "2", "3", "4"]  # spans = p + 1
    assert list(headers["# knots"].values()) == ["2", "3", "4", "5"]  # knots = p + 2
    # row p: N_i^p, N_{i+1}^{p-1}, ..., N_{i+p}^0, then the knot T_{i+p+1}
    for p in range(4):
        row = sorted((n for n in d.nodes if n.row == p + 1), key=lambda n: n.col)
        assert [n.degree for n in row] == [*range(p, -1, -1), None]


def test_fig_1_9_coefficients_are_those_of_eq_1_8():
    d = content("hovey-1.9")
    t = d.x
    T = d.knots
    for link in d.links:
        child, parent = d.nodes[link.child], d.nodes[link.parent]
        if child.degree == 0:
            continue
        j, q = child.index, child.degree
        if parent.col == child.col:  # ↑ from N_j^{q-1}: (t - T_j)/(T_{j+q} - T_j)
            assert parent.index == j
            assert np.allclose(link.weight, (t - T[j]) / (T[j + q] - T[j]))
            assert link.label.startswith(r"$\dfrac{t-\mathsf{T}_{")
        else:  # → from N_{j+1}^{q-1}: (T_{j+q+1} - t)/(T_{j+q+1} - T_{j+1})
            assert parent.index == j + 1
            assert np.allclose(link.weight, (T[j + q + 1] - t) / (T[j + q + 1] - T[j + 1]))
            assert link.label.endswith("-t}{" + link.label.split("-t}{")[1])


def test_fig_1_10_support_and_symmetry():
    for s in content("hovey-1.10").panels[0].series:
        p = s.meta["degree"]
        y = np.nan_to_num(s.y)
        assert s.x[0] == 0 and s.x[-1] == p + 1  # support [0, p+1]
        if p > 0:
            assert np.allclose(y, y[::-1], atol=1e-12)  # N_0^p(t) = N_0^p(p+1-t)


@pytest.mark.parametrize(
    "fid, count",
    [
        ("hovey-1.11", 9),
        ("hovey-1.12", 9),
        ("hovey-1.15", 9),
        ("hovey-1.16", 9),
        ("hovey-1.21", 8),
        ("hovey-1.22", 15),
        ("hovey-1.23", 7),
    ],
)
def test_open_vectors_partition_of_unity(fid, count):
    series = basis_series(content(fid))
    assert len(series) == count
    total = sum(s.y for s in series)
    assert np.allclose(total, 1.0, atol=1e-12)  # on all of [T_0, T_I], both ends included


@pytest.mark.parametrize(
    "fid, p", [("hovey-1.17", 1), ("hovey-1.18", 2), ("hovey-1.19", 3), ("hovey-1.20", 4)]
)
def test_bezier_recovery_figures(fid, p):
    series = basis_series(content(fid))
    assert len(series) == p + 1
    B = bernstein(p, series[0].x)
    for i, s in enumerate(series):
        assert np.allclose(s.y, B[:, i], atol=1e-14)


def test_fig_1_13_periodic_modified_equals_uniform_quadratic_pieces():
    series = basis_series(content("hovey-1.13"))
    t = series[0].x
    # on a uniform vector, span [2, 3) carries N_0, N_1, N_2 pieces of the periodic quadratic
    N = basis_functions([0, 1, 2, 3, 4, 5], 2, t + 2)
    for i, s in enumerate(series):
        assert np.allclose(s.y[:-1], N[:-1, i], atol=1e-14)
    assert np.allclose(sum(s.y for s in series), 1.0)


def test_fig_1_14_left_open_equals_fig_1_12_first_element():
    series = basis_series(content("hovey-1.14"))
    t = series[0].x[:-1]
    N = basis_functions([0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7], 2, t)
    for i, s in enumerate(series):
        assert np.allclose(s.y[:-1], N[:, i], atol=1e-14)


def test_fig_1_21_piegl_n6_and_c0_at_the_double_knot():
    series = basis_series(content("hovey-1.21"))
    s = series[6]
    m = (s.x >= 4) & (s.x < 5)
    assert np.allclose(s.y[m], 2 * (s.x[m] - 4) * (5 - s.x[m]))
    assert series[5].y[s.x == 4][0] == pytest.approx(1.0)  # N_5 = 1 at the double knot t = 4
