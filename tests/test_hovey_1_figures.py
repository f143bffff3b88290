"""The numbers in Hovey chapter 1's figures, checked on the figure descriptions themselves."""

import numpy as np
import pytest

from bsviz import basis_functions, bernstein
from bsviz.app.lessons import select
from bsviz.figures import style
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
    """eq. 1.6, strict also at T_I = 6: N_i^0 = 1 on [T_i, T_{i+1}), 0 elsewhere (Hovey's lone
    dot at (6, 0) in Fig. 1.2, which says so in a note)."""
    for k, s in enumerate(basis_series(content(fid))):
        i = first + k
        want = ((s.x >= i) & (s.x < i + 1)).astype(float)
        assert np.array_equal(s.y, want), i
        assert s.x.min() == 0 and s.x.max() == 6  # all of [T_0, T_6]


def test_fig_1_2_says_it_uses_the_strict_eq_1_6():
    graph = content("hovey-1.2")
    assert "strict eq. 1.6" in graph.panels[-1].note
    assert basis_series(graph)[-1].y[-1] == 0.0  # N_5^0(6) = 0
    (spec,) = select(["hovey-1.2"])
    assert "N_5^0(6) = 0" in spec.caption


@pytest.mark.parametrize("fid", ["hovey-1.1", "hovey-1.2", "hovey-1.3", "hovey-1.7", "hovey-1.10"])
def test_graphs_show_their_knots(fid):
    for panel in content(fid).panels:
        assert panel.knots == [0.0, 1.0, 2.0, 3.0, 4.0, 5.0] + (
            [] if fid == "hovey-1.10" else [6.0]
        )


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
    graph = content(fid)
    assert graph.panels[0].knots == [0.0] * (p + 1) + [1.0] * (p + 1)  # {0×(p+1), 1×(p+1)}
    series = basis_series(graph)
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


def test_fig_1_10_colours_mark_the_degree_not_the_index():
    series = content("hovey-1.10").panels[0].series
    assert [s.color for s in series] == [style.degree_color(p) for p in range(5)]
    assert len({str(s.linestyle) for s in series}) == 5  # one line style per degree


def test_figs_1_13_1_14_axes_and_colours():
    g13, g14 = content("hovey-1.13"), content("hovey-1.14")
    assert g13.panels[0].ylabel == r"$\hat{N}_i^{2}(t)$"
    assert g14.panels[0].ylabel == r"$\breve{N}_i^{2}(t)$"
    # N̂_0..N̂_2 are the pieces of Fig. 1.12's N_1..N_3 on element 1: coloured so
    assert [s.index for s in basis_series(g13)] == [1, 2, 3]
    assert [s.index for s in basis_series(g14)] == [0, 1, 2]


def _elements_spanned(fid):
    """How many non-empty elements each N_i of a figure is non-zero on."""
    series = basis_series(content(fid))
    knots = np.asarray(content(fid).panels[0].knots)
    ends = np.unique(knots)
    counts = []
    for s in series:
        mids = (ends[:-1] + ends[1:]) / 2
        counts.append(int(sum(np.interp(m, s.x, s.y) > 1e-9 for m in mids)))
    return counts


def test_caption_spans_of_figs_1_15_and_1_16():
    """The captions: cubic N_0..N_8 span 1, 2, 3, 4, 4, 4, 3, 2, 1 of six elements; quartic
    N_0..N_8 span 1, 2, 3, 4, 5, 4, 3, 2, 1 of five."""
    assert _elements_spanned("hovey-1.15") == [1, 2, 3, 4, 4, 4, 3, 2, 1]
    assert _elements_spanned("hovey-1.16") == [1, 2, 3, 4, 5, 4, 3, 2, 1]
    assert len(np.unique(content("hovey-1.15").panels[0].knots)) - 1 == 6
    assert len(np.unique(content("hovey-1.16").panels[0].knots)) - 1 == 5


def test_fig_1_20_every_function_nonzero_on_its_single_element():
    s = basis_series(content("hovey-1.20"))
    inner = (s[0].x > 0) & (s[0].x < 1)
    assert all(np.all(f.y[inner] > 0) for f in s)


def test_fig_1_22_multiplicities_and_continuity_written():
    panel = content("hovey-1.22").panels[0]
    written = {x: t for x, _, t, *_ in panel.texts if "r=" in t}
    assert written == {1.0: "r=1, C$^3$", 2.0: "r=2, C$^2$", 3.0: "r=3, C$^1$", 4.0: "r=4, C$^0$"}
    knots = np.asarray(panel.knots)
    for x, t in written.items():
        assert f"r={int(np.sum(knots == x))}" in t
    peaks = [t for _, _, t, *_ in panel.texts if "r=" not in t]
    assert peaks == [str(i) for i in range(15)]


def test_fig_1_23_span_lengths_written():
    panel = content("hovey-1.23").panels[0]
    assert [t for *_, t in panel.texts] == ["length 1", "length 4", "length 1", "length 2"]
    assert list(np.diff(np.unique(panel.knots))) == [1, 4, 1, 2]


def test_fig_1_21_double_knot_marked():
    panel = content("hovey-1.21").panels[0]
    assert list(panel.knots).count(4.0) == 2
    assert any("×2" in t[2] and abs(t[0] - 4) < 0.1 for t in panel.texts)


def test_fig_1_11_draws_the_sum():
    (total,) = [s for s in content("hovey-1.11").panels[0].series if s.role == "sum"]
    assert np.allclose(total.y, 1.0)


def test_fig_1_12_labels_its_seven_elements():
    texts = [t for *_, t in content("hovey-1.12").panels[0].texts]
    assert [t.split("\n")[0] for t in texts] == [f"element {e}" for e in range(7)]
    assert "open" in texts[0] and "open" in texts[6]


@pytest.mark.parametrize("fid", ["hovey-1.5", "hovey-1.6", "hovey-1.9"])
def test_recursion_notes_state_the_cells_knot_vector(fid):
    d = content(fid)
    assert d.knots == [0, 1, 2, 3, 4]
    assert r"\{0, 1, 2, 3, 4\}" in d.note and "i = 0" in d.note
    assert ("1 and 0 on the arrows" in d.note) == (fid == "hovey-1.9")
    if fid == "hovey-1.9":  # the 1 and 0 boxes are on the arrows of the N^0 cells, and only there
        boxed = [link for link in d.links if link.label in ("1", "0")]
        assert boxed and all(d.nodes[link.child].degree == 0 for link in boxed)


def test_fig_1_12_interior_elements_carry_the_periodic_shape():
    """The caption: elements 1–5 carry shifted copies of one shape (eq. 1.23's N̂_0..N̂_2,
    Fig. 1.13), the end elements 0 and 6 do not."""
    series = basis_series(content("hovey-1.12"))
    x = series[0].x
    for e in range(7):
        m = (x >= e) & (x < e + 1)
        u = x[m] - e
        hat = [(1 - u) ** 2 / 2, (-2 * u**2 + 2 * u + 1) / 2, u**2 / 2]  # eq. 1.23
        pieces = zip(series[e : e + 3], hat, strict=True)
        same = all(np.allclose(s.y[m], h, atol=1e-12) for s, h in pieces)
        assert same == (1 <= e <= 5), e


@pytest.mark.parametrize("fid", ["hovey-1.5", "hovey-1.6", "hovey-1.9"])
def test_recursion_constants_are_half_open(fid):
    """eq. 1.6 in every N^0 cell: 1 on [T_j, T_{j+1}), so 0 at T_{j+1} (also at T_{i+4})."""
    d = content(fid)
    for n in d.nodes:
        if n.degree == 0:
            j = n.index
            want = ((d.x >= j) & (d.x < j + 1)).astype(float)
            assert np.array_equal(n.curve, want), j


def test_fig_1_22_peak_labels_clear_of_every_curve_and_near_their_own():
    """Each index label keeps CLEARANCE_PX (measured in the plot's pixels) from every curve and
    every other label, and is nearer its own N_i than any other function, within 8 px of it
    (N_12, walled in by N_11 and N_13, once had its label 33 px above its peak)."""
    from bsviz.figures.basis_graphs import CLEARANCE_PX, _boxes_gap, _gap, peak_label_boxes

    panel = content("hovey-1.22").panels[0]
    s = basis_series(content("hovey-1.22"))
    t, N = s[0].x, np.column_stack([f.y for f in s])
    xlim, ylim = (-0.25, 5.25), panel.ylim
    boxes = peak_label_boxes(t, N, xlim, ylim)
    sx, sy = 676.0 / (xlim[1] - xlim[0]), 270.0 / (ylim[1] - ylim[0])
    X, Y = (t - xlim[0]) * sx, (N - ylim[0]) * sy
    for i, box in enumerate(boxes):
        gaps = [_gap(box, X, Y[:, j]) for j in range(N.shape[1])]
        assert min(g for j, g in enumerate(gaps) if j != i) >= CLEARANCE_PX - 1e-9, i
        assert gaps[i] == min(gaps) and gaps[i] < 8.0, (i, gaps[i])
        for j, other in enumerate(boxes[:i]):
            assert _boxes_gap(box, other) >= CLEARANCE_PX, (i, j)
    colours = [tx[4] for tx in panel.texts if "r=" not in tx[2]]
    assert colours == [style.basis_color(i) for i in range(15)]


@pytest.mark.render
def test_fig_1_22_drawn_peak_labels_clear_other_curves_in_the_rendered_pixels():
    """The placement's assumed plot area (AXES_PX) is the drawn one, and every drawn index label
    (its real text extent) keeps at least 3 px from every other function's line and comes
    within 10 px of its own (so it reads as that function's, also when the layout drifts)."""
    from matplotlib import rc_context
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from bsviz.figures.basis_graphs import AXES_PX
    from bsviz.render.graphs import graph_figure

    graph = content("hovey-1.22")
    with rc_context(style.MPL_RC):
        fig = graph_figure(graph)
        fig.set_dpi(style.DPI)
        FigureCanvasAgg(fig).draw()
    ax = fig.axes[0]
    bbox = ax.get_window_extent()
    assert abs(bbox.width - AXES_PX[0]) < 8 and abs(bbox.height - AXES_PX[1]) < 8
    lines = {s.index: ax.transData.transform(np.column_stack([s.x, s.y]))
             for s in basis_series(graph)}  # fmt: skip
    labels = [t for t in ax.texts if t.get_text().isdigit()]
    assert sorted(int(t.get_text()) for t in labels) == list(range(15))
    for t in labels:
        box = t.get_window_extent()
        i = int(t.get_text())
        for j, xy in lines.items():
            dx = np.maximum(np.maximum(box.x0 - xy[:, 0], xy[:, 0] - box.x1), 0)
            dy = np.maximum(np.maximum(box.y0 - xy[:, 1], xy[:, 1] - box.y1), 0)
            if j == i:
                assert np.hypot(dx, dy).min() <= 10.0, i
            else:
                assert np.hypot(dx, dy).min() >= 3.0, (i, j)


@pytest.mark.parametrize("fid", ["hovey-1.17", "hovey-1.18", "hovey-1.19", "hovey-1.20"])
def test_recovery_walk_steps_each_name_the_bernstein_circles_once(fid):
    """Every step of the Table 1.1 walk draws Bernstein circles and its legend says what they
    are (from step 2 on the entry was gone while the circles stayed): this step's B_i^p, as the
    entry above it names this step's N_i^p (it read B_i^p, the earlier circles being faint)."""
    from bsviz.app.walk import walk_of

    (spec,) = select([fid])
    frames = walk_of(spec).frames
    p = len(frames) - 1
    for s, frame in enumerate(frames, start=1):
        labels = [x.label for x in frame.panels[0].series if x.role == "bernstein" and x.label]
        assert labels == [rf"$B_{{{s - 1}}}^{{{p}}}$ (Bernstein)"], s


@pytest.mark.parametrize("fid", ["hovey-1.11", "hovey-1.12", "hovey-1.15", "hovey-1.16"])
def test_a_dashed_last_function_ends_on_ink_at_one(fid):
    """N_last(T_I) = 1 (eq. 1.6 closed at T_I): its dashed line could end in a gap of its
    pattern (Fig. 1.15's N_8 stopped on a dot 4 px short of 1), so its last sample interval is
    drawn solid too, from the same values."""
    series = content(fid).panels[0].series
    last = basis_series(content(fid))[-1]
    end = [s for s in series if s.role == "end"]
    assert len(end) == 1 and end[0].index == last.index and end[0].linestyle == "-"
    assert np.array_equal(end[0].x, last.x[-2:]) and np.array_equal(end[0].y, last.y[-2:])
    assert end[0].y[-1] == pytest.approx(1.0) and end[0].label is None
