"""The graph renderer: supports, jumps (Hovey eq. 1.6), knots with multiplicity, quarter grid,
shared x axes, the fixed legend column, tick text."""

import numpy as np
import pytest
from matplotlib import rc_context
from matplotlib.ticker import MultipleLocator

from bsviz.figures import style
from bsviz.figures.description import Graph, Panel, Series
from bsviz.geometry.basis import basis_functions
from bsviz.render.graphs import (
    graph_figure,
    is_steps,
    knot_rows,
    step_runs,
    support_only,
    tick_label,
)

pytestmark = pytest.mark.render  # the whole module draws (not imported by make test-fast)


def test_support_only_keeps_the_support_and_its_end_zeros():
    y = np.array([0, 0, 0, 0.5, 1, 0.5, 0, 0, 0.0])
    masked = support_only(y)
    assert np.array_equal(np.isnan(masked), [1, 1, 0, 0, 0, 0, 0, 1, 1])
    assert np.array_equal(masked[2:7], y[2:7])


def test_degree_zero_pieces_are_half_open():
    """N_1^0 on T = {0,…,3}: 0 on [0,1), 1 on [1,2), 0 on [2,3] (eq. 1.6)."""
    knots = [0, 1, 2, 3]
    t = np.linspace(0, 3, 13)
    y = basis_functions(knots, 0, t)[:, 1]
    assert is_steps(Series(t, y))
    assert not is_steps(Series(t, np.sin(t)))
    assert not is_steps(Series(t, y, role="sum"))
    runs = step_runs(t, y)
    assert [(t[a], v) for a, b, v in runs] == [(0.0, 0.0), (1.0, 1.0), (2.0, 0.0)]
    assert [b for a, b, v in runs] == [4, 8, 13]  # t[4] = 1 and t[8] = 2 start the next piece


def test_jumps_are_drawn_filled_at_the_left_and_hollow_at_the_right():
    t = np.linspace(0, 3, 13)
    y = basis_functions([0, 1, 2, 3], 0, t)[:, 1]
    with rc_context(style.MPL_RC):
        fig = graph_figure(Graph([Panel([Series(t, y, index=1, marker=".")])]))
    ax = fig.axes[0]
    dots = [line for line in ax.lines if line.get_marker() == "o"]
    filled = {tuple(p) for d in dots if d.get_markerfacecolor() != "white" for p in d.get_xydata()}
    hollow = {tuple(p) for d in dots if d.get_markerfacecolor() == "white" for p in d.get_xydata()}
    assert filled == {(1.0, 1.0), (2.0, 0.0)}
    assert hollow == {(1.0, 0.0), (2.0, 1.0)}


def test_knot_rows_stack_one_circle_per_repeat():
    rows = knot_rows([0, 0, 0, 1, 2, 2, 3, 3, 3])
    assert [list(r) for r in rows] == [[0, 1, 2, 3], [0, 2, 3], [0, 3]]


def test_knots_are_drawn_as_circles_above_the_grid():
    t = np.linspace(0, 2, 21)
    knots = [0, 0, 1, 2, 2]
    panel = Panel([Series(t, t / 2, index=0)], knots=knots, xticks=[0, 1, 2])
    with rc_context(style.MPL_RC):
        fig = graph_figure(Graph([panel]))
    ax = fig.axes[0]
    circles = [line for line in ax.lines if line.get_markeredgecolor() == style.KNOT]
    assert sum(len(c.get_xdata()) for c in circles) == len(knots)
    assert all(not c.get_clip_on() and c.get_zorder() > 2 for c in circles)
    assert ax.get_axisbelow() is True  # the grid under everything


def test_quarter_minor_grid_on_quarter_ticks():
    t = np.linspace(0, 4, 9)
    with rc_context(style.MPL_RC):
        fig = graph_figure(Graph([Panel([Series(t, t)], xticks=[0, 1, 2, 3, 4], yticks=[0, 1])]))
    ax = fig.axes[0]
    assert isinstance(ax.xaxis.get_minor_locator(), MultipleLocator)
    minors = ax.yaxis.get_minor_locator().tick_values(0, 1)
    assert np.allclose(minors[(minors >= 0) & (minors <= 1)], [0, 0.25, 0.5, 0.75, 1])


def test_stacked_panels_share_x_and_legends_keep_one_plot_width():
    t = np.linspace(0, 1, 5)

    def panel(label):
        return Panel([Series(t, t, label=label, index=0)], xlim=(0, 1), legend=True)

    with rc_context(style.MPL_RC):
        stacked = graph_figure(Graph([panel("a"), panel("b")], rows=2))
        short = graph_figure(Graph([panel("$N_0$")], size=(10, 4)))
        longer = graph_figure(Graph([panel("$N_{10}^{4}$")], size=(10, 4)))
    top, bottom = stacked.axes[0], stacked.axes[2]
    assert top.get_shared_x_axes().joined(top, bottom)
    assert not any(label.get_visible() for label in top.get_xticklabels())

    def plot_width(fig):
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        FigureCanvasAgg(fig).draw()
        return fig.axes[0].get_window_extent().width

    assert abs(plot_width(short) - plot_width(longer)) < 1.0


def test_tick_text_is_as_printed():
    assert [tick_label(v) for v in (0.0, 1.0, 0.5, -0.25, 1e-17)] == ["0", "1", "0.5", "−0.25", "0"]


def test_a_row_of_knot_labels_takes_less_than_a_row_pitch():
    from bsviz.figures.description import Node
    from bsviz.render.diagrams import KNOT_ROW_PITCH, row_offsets

    nodes = [Node(0, 0, "T_i"), Node(1, 0, "T_i+1"), Node(0, 1, "N", degree=0, index=0)]
    nodes += [Node(0, 2, "N", degree=1, index=0), Node(1, 1, "T", degree=None)]
    down = row_offsets(nodes, 1.9)
    assert down == {0: 0.0, 1: KNOT_ROW_PITCH, 2: KNOT_ROW_PITCH + 1.9}


def test_legend_fractions_are_set_at_full_size():
    from bsviz.render.graphs import legible

    assert legible(r"bound $\frac{k+1}{24}h^2$") == r"bound $\dfrac{k+1}{24}h^2$"
    assert legible("no math \\frac") == "no math \\frac"


def test_a_panel_note_is_printed_in_the_plot_at_tick_size():
    t = np.linspace(0, 1, 5)
    note = "closed at $T_I$, so $\\sum_i N_i(6) = 1$"
    with rc_context(style.MPL_RC):
        fig = graph_figure(Graph([Panel([Series(t, t)], note=note)]))
        (text,) = [x for x in fig.axes[0].texts if x.get_text() == note]
        assert text.get_fontsize() == style.MPL_RC["xtick.labelsize"]
        plain = graph_figure(Graph([Panel([Series(t, t)])]))
    assert len(plain.axes[0].texts) == 0


def test_walk_titles_wrap_without_splitting_a_reference():
    """Hovey 1.19's step 2 broke "(Table | 1.1)" across its two lines."""
    from bsviz.render.graphs import wrap_title

    text = (
        "Step 2/4: On T = {0×4, 1×4}: N₁³ = B₁³ = 3t(1−t)² (Table 1.1); its peak at t = 1/3 is 4/9"
    )
    lines = wrap_title(text, 7.5, 15).splitlines()
    assert len(lines) == 2
    assert not any(line.rstrip().endswith(("Table", "(Table", "eq.")) for line in lines)
    assert " ".join(lines).replace("\u00a0", " ") == text
