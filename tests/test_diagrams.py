"""The recursion diagrams of Hovey Figs. 1.5, 1.6, 1.9 and their walk steps, as drawn."""

import numpy as np
import pytest

from bsviz.app.lessons import select
from bsviz.app.walk import frame, walk_of
from bsviz.figures import style

pytestmark = pytest.mark.render


def drawn(content):
    from matplotlib import rc_context
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from bsviz.render.diagrams import diagram_figure

    with rc_context(style.MPL_RC):
        fig = diagram_figure(content)
        FigureCanvasAgg(fig).draw()
    return fig


def test_leave_box_moves_an_inside_end_to_the_frame_and_keeps_an_outside_one():
    from bsviz.render.diagrams import leave_box

    box = (0.0, 0.0, 2.0, 1.0)
    assert leave_box((1.0, 0.5), (1.0, 3.0), box) == pytest.approx((1.0, 1.0))  # ↑
    assert leave_box((1.0, 0.5), (5.0, 0.5), box) == pytest.approx((2.0, 0.5))  # →
    assert leave_box((1.0, 0.5), (3.0, 1.5), box) == pytest.approx((2.0, 1.0))  # corner
    assert leave_box((3.0, 0.5), (1.0, 0.5), box) == (3.0, 0.5)


@pytest.mark.parametrize("figure_id", ["hovey-1.5", "hovey-1.9"])
def test_walk_links_stop_at_the_frames_of_the_new_labels(figure_id):
    """No link (dotted ⋮/⋰ or arrow) runs into a highlighted label's frame, and only the new
    cells are framed: their graphs get the result colour on their axes."""
    from matplotlib.patches import FancyArrowPatch

    (spec,) = select([figure_id])
    w = walk_of(spec)
    for s in range(1, w.count + 1):
        content = frame(w, s)
        fig = drawn(content)
        ax = fig.axes[0]
        framed = [t for t in ax.texts if t.get_bbox_patch() is not None]
        frames = [
            t.get_bbox_patch().get_window_extent()
            for t in framed
            if t.get_bbox_patch().get_edgecolor()[:3] == pytest.approx((1.0, 20 / 255, 147 / 255))
        ]
        new = [n for n in content.nodes if n.emphasis == "new"]
        assert len(frames) == len(new), s
        ends = [ax.transData.transform(line.get_xydata()[[0, -1]]) for line in ax.lines]
        ends += [
            p.get_path().vertices[[0, -1]] for p in ax.patches if isinstance(p, FancyArrowPatch)
        ]
        for a, b in ends:
            for box in frames:
                for x, y in (a, b):
                    inside = box.x0 + 1 < x < box.x1 - 1 and box.y0 + 1 < y < box.y1 - 1
                    assert not inside, (s, x, y)
        red = [i for i in fig.axes[1:] if i.spines["left"].get_linewidth() > 2]
        assert len(red) == sum(n.degree is not None for n in new), s


def test_cell_graph_end_dots_clear_the_axes():
    """The N^0 cells' ● at t = T_i and the last ● at T_{i+4} sit inside the graph, off its
    left and right edges (they touched the tick labels 1 and 0)."""
    (spec,) = select(["hovey-1.5"])
    d = spec.make()
    fig = drawn(d)
    for inset in fig.axes[1:]:
        lo, hi = inset.get_xlim()
        span = d.x[-1] - d.x[0]
        assert lo <= d.x[0] - 0.05 * span and hi >= d.x[-1] + 0.05 * span
    assert np.isclose(len(fig.axes) - 1, sum(n.degree is not None for n in d.nodes))
