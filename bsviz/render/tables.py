"""Tables as matplotlib figures (Sederberg's Figure 5.11, the banded system of a walk step).

A table is laid out in units of its font size, so the font follows the image: by default the
table is :data:`~bsviz.figures.style.GRAPH_WIDTH` wide (as wide as every graph) and its font
grows to fill that width; a ``Table.size`` is filled the same way. Rules are drawn in the
booktabs manner, without vertical lines: a grey rule above and below the table and under the
header, hairline separators between rows, the header on a light band, so no cell has a hard
black border.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

from matplotlib import rc_context  # noqa: E402
from matplotlib.font_manager import FontProperties  # noqa: E402
from matplotlib.textpath import TextToPath  # noqa: E402

from bsviz.figures import style  # noqa: E402
from bsviz.render.graphs import blank_page, save_figure  # noqa: E402

#: Rules and bands, in grey levels a projector shows without hard edges.
RULE, HAIRLINE, BAND = "#8c8c8c", "#d4d4d4", "#ececec"
#: Without a given size the font never shrinks below the graphs' text, nor grows past this
#: many times it.
MAX_GROWTH = 1.8
#: Cell padding and row height in em (multiples of the font size).
PAD_EM, ROW_EM, MARGIN_EM = 0.8, 2.0, 1.0


def _text_width_pt(text: str, fontsize: float, bold: bool = False) -> float:
    """The advance width of ``text`` in points at ``fontsize`` (DejaVu Sans, measured)."""
    prop = FontProperties(family="DejaVu Sans", size=fontsize, weight="bold" if bold else None)
    w, _h, _d = TextToPath().get_text_width_height_descent(str(text), prop, ismath=False)
    return float(w)


def _title_lines(text: str, width_in: float, fontsize: float) -> str:
    """``text`` on as few lines as fit ``width_in`` inches (less a margin of one em each side)
    at ``fontsize``, measured, the lines balanced (no word left alone on the last line)."""
    room = width_in * 72 - 2 * fontsize
    total = _text_width_pt(text, fontsize)
    if total <= room:
        return text

    def greedy(limit):
        lines = [""]
        for w in text.split():
            trial = f"{lines[-1]} {w}".strip()
            if lines[-1] and _text_width_pt(trial, fontsize) > limit:
                lines.append(w)
            else:
                lines[-1] = trial
        return lines

    lines = greedy(room)
    balanced = greedy(min(room, 1.08 * total / len(lines)))
    return "\n".join(balanced if len(balanced) == len(lines) else lines)


def table_layout(table, fontsize: float | None = None):
    """Font size (points), column widths (inches), row height, title and image size of
    ``table``: everything in em, scaled so the table fills its width (or ``table.size``)."""
    ncols = len(table.header)
    cells = [[table.header[j]] + [r[j] for r in table.rows] for j in range(ncols)]
    # widths at 1 pt (text scales linearly), then the font that fills the target width
    unit = [
        max(_text_width_pt(c, 10.0, bold=(k == 0)) / 10.0 for k, c in enumerate(col)) + 2 * PAD_EM
        for col in cells
    ]
    nrows = len(table.rows) + 1
    base = style.FONT_SIZE + 1
    if fontsize is None:
        width_in = table.size[0] if table.size else style.GRAPH_WIDTH
        fontsize = width_in * 72 / (sum(unit) + 2 * MARGIN_EM)
        if not table.size:  # a few short columns: a narrower image, not giant type
            fontsize = min(max(fontsize, base), MAX_GROWTH * base)
    em = fontsize / 72  # inches
    col_w = [u * em for u in unit]
    row_h = ROW_EM * em
    width = sum(col_w) + 2 * MARGIN_EM * em
    if table.size:
        width = max(width, table.size[0])
    title = _title_lines(table.title, width, fontsize) if table.title else None
    title_h = (0.6 + 1.3 * (title.count("\n") + 1)) * em if title else 0.5 * em
    height = title_h + row_h * nrows + MARGIN_EM * em
    if table.size and table.size[1] and height > table.size[1] * 1.001 and fontsize > 1:
        return table_layout(table, fontsize * table.size[1] / height)  # too tall: shrink to fit
    if table.size and table.size[1]:
        height = max(height, table.size[1])
    return fontsize, col_w, row_h, title, title_h, (width, height)


def render_table(table, path) -> None:
    """Draw a :class:`~bsviz.figures.description.Table` as text in columns under booktabs
    rules (header bold on a light band, the cells of ``highlight`` in their colour)."""
    fs, col_w, row_h, title, title_h, (width, height) = table_layout(table)
    nrows = len(table.rows)
    with rc_context(style.MPL_RC):
        fig, ax = blank_page(width, height)
        x0 = (width - sum(col_w)) / 2
        top = height - title_h
        if title:
            em = fs / 72
            ax.text(width / 2, height - 0.4 * em, title, ha="center", va="top", fontsize=fs)
        xs = [x0]
        for w in col_w:
            xs.append(xs[-1] + w)
        band, rule, hair = (style.themed(c) for c in (BAND, RULE, HAIRLINE))  # in the theme
        ax.fill_between([xs[0], xs[-1]], top - row_h, top, color=band, lw=0)
        rule_lw, hair_lw = 0.11 * fs, 0.05 * fs  # points: rules thicken with the font
        for r in range(nrows + 2):
            y = top - r * row_h
            heavy = r in (0, 1, nrows + 1)
            ax.plot(
                [xs[0], xs[-1]],
                [y, y],
                color=rule if heavy else hair,
                lw=rule_lw if heavy else hair_lw,
                solid_capstyle="butt",
            )
        pad = PAD_EM * fs / 72
        for r, row in enumerate([table.header, *table.rows]):
            y = top - (r + 0.5) * row_h
            for j, text in enumerate(row):
                color = table.highlight.get((r - 1, j), style.TEXT) if r else style.TEXT
                ax.text(
                    xs[j] + pad,
                    y,
                    str(text),
                    ha="left",
                    va="center_baseline",
                    fontsize=fs,
                    color=color,
                    fontweight="bold" if r == 0 else "normal",
                )
        save_figure(fig, path)
