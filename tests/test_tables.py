"""Tables (render/tables.py): the font follows the image size, and no cell has a hard border."""

from __future__ import annotations

import numpy as np
import pytest

from bsviz.figures import style
from bsviz.figures.description import Table

pytestmark = pytest.mark.render

ROWS = [["knot vector", "[0,0,0,1,3,4,4,4]"], ["control points", "P(0,0,0)"]]
WIDE = [[*r, "[0,0,0,1,2,3,4,4,4]"] for r in ROWS]


def test_a_table_is_as_wide_as_a_graph_and_its_font_fills_it():
    from bsviz.render.tables import table_layout

    fs, col_w, _row_h, _title, _th, (width, _height) = table_layout(
        Table(["", "Initial", "After"], WIDE)
    )
    assert width == pytest.approx(style.GRAPH_WIDTH, rel=0.01)
    assert fs > style.FONT_SIZE + 1  # a narrow table grows its font to the graphs' width
    assert sum(col_w) > 0.8 * width
    # two short columns stop growing at MAX_GROWTH: a narrower image, not giant type
    from bsviz.render.tables import MAX_GROWTH

    fs2, *_, (width2, _h) = table_layout(Table(["", "x"], [["a", "b"]]))
    assert fs2 == pytest.approx(MAX_GROWTH * (style.FONT_SIZE + 1)) and width2 < width


def test_the_font_follows_a_given_size():
    from bsviz.render.tables import table_layout

    small = table_layout(Table(["", "Initial"], ROWS, size=(8.0, 3.0)))
    large = table_layout(Table(["", "Initial"], ROWS, size=(12.0, 4.5)))
    assert large[0] == pytest.approx(1.5 * small[0], rel=0.02)
    assert small[-1] == pytest.approx((8.0, 3.0), rel=0.01)
    assert large[-1] == pytest.approx((12.0, 4.5), rel=0.01)
    # too little height: the font shrinks until the table fits
    flat = table_layout(Table(["", "Initial"], ROWS, size=(12.0, 1.5)))
    assert flat[0] < small[0] and flat[-1][1] == pytest.approx(1.5, rel=0.01)


def test_a_long_title_wraps_inside_the_table_width():
    from bsviz.render.tables import _text_width_pt, table_layout

    title = "Step 4/6: " + "the banded system N P = Q, row k holds N_j(τk) " * 3
    fs, _c, _r, lines, _th, (width, _h) = table_layout(Table(["", "Initial"], ROWS, title))
    assert lines.count("\n") >= 1
    assert all(_text_width_pt(line, fs) <= width * 72 for line in lines.splitlines())


def test_a_rendered_table_has_soft_rules(tmp_path):
    """No cell border jumps straight from white to black (the image lint's softness)."""
    from PIL import Image

    from bsviz.render.tables import render_table

    path = tmp_path / "t.png"
    render_table(Table(["", "Initial", "After"], WIDE * 4), path)
    a = np.asarray(Image.open(path).convert("L"), dtype=int)
    assert a.shape[1] == round(style.GRAPH_WIDTH * style.DPI)
    dark_rows = [y for y in range(a.shape[0]) if (a[y] < 140).mean() > 0.5]
    assert not dark_rows  # no black rule across the table
    ruled = [y for y in range(a.shape[0]) if (a[y] < 200).mean() > 0.5]
    assert len(ruled) >= 3  # but the top, header and bottom rules are there
