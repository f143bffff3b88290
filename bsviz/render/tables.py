"""Tables as matplotlib figures (Sederberg's Figure 5.11, the banded system of a walk step)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

from matplotlib import rc_context  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from bsviz.figures import style  # noqa: E402
from bsviz.render.graphs import save_figure, wrap_title  # noqa: E402


def render_table(table, path) -> None:
    """Draw a :class:`~bsviz.figures.description.Table` as a ruled grid of text (header row
    shaded)."""
    ncols = len(table.header)
    nrows = len(table.rows)
    widths = [
        max(len(str(c)) for c in [table.header[j]] + [r[j] for r in table.rows])
        for j in range(ncols)
    ]
    col_w = [0.35 + 0.125 * w for w in widths]  # inches per column
    row_h = 0.42
    width = sum(col_w) + 0.4
    fs = style.FONT_SIZE + 1
    title = wrap_title(table.title, width, fs) if table.title else None
    title_h = 0.3 + 0.3 * (title.count("\n") + 1) if title else 0.15
    height = title_h + row_h * (nrows + 1) + 0.25
    if table.size:
        width, height = table.size
    with rc_context(style.MPL_RC):
        fig = Figure(figsize=(width, height))
        ax = fig.add_axes((0, 0, 1, 1))
        ax.set_axis_off()
        ax.set_xlim(0, width)
        ax.set_ylim(0, height)
        x0 = (width - sum(col_w)) / 2
        top = height - title_h
        if title:
            ax.text(width / 2, height - 0.12, title, ha="center", va="top", fontsize=fs)
        xs = [x0]
        for w in col_w:
            xs.append(xs[-1] + w)
        ax.fill_between([xs[0], xs[-1]], top - row_h, top, color=style.themed("#e8e8e8"), lw=0)
        for r in range(nrows + 2):
            y = top - r * row_h
            lw = 1.4 if r in (0, 1, nrows + 1) else 0.5
            ax.plot([xs[0], xs[-1]], [y, y], color=style.themed("#404040"), lw=lw)
        for x in xs:
            ax.plot([x, x], [top, top - (nrows + 1) * row_h], color=style.themed("#404040"), lw=0.8)
        for r, row in enumerate([table.header, *table.rows]):
            y = top - (r + 0.5) * row_h
            for j, text in enumerate(row):
                color = table.highlight.get((r - 1, j), style.TEXT) if r else style.TEXT
                weight = "bold" if r == 0 else "normal"
                ax.text(
                    xs[j] + 0.15,
                    y,
                    str(text),
                    ha="left",
                    va="center",
                    fontsize=fs,
                    color=color,
                    fontweight=weight,
                )
        save_figure(fig, path)
