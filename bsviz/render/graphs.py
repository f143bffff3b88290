"""matplotlib renderings: graphs of functions (Graph) and recursion diagrams (Diagram).

Only the object-oriented Agg API is used (no pyplot state), so renders are reproducible and safe
in worker processes.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

from matplotlib import rc_context  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import FancyArrowPatch  # noqa: E402

from bsviz.figures import style  # noqa: E402
from bsviz.figures.description import Diagram, Graph, Panel, Series  # noqa: E402


def _save(fig: Figure, path) -> None:
    FigureCanvasAgg(fig)
    fig.savefig(path, format="png", dpi=style.DPI, metadata={"Software": None})


def _draw_series(ax, s: Series) -> None:
    color = s.color or (style.basis_color(s.index) if s.index is not None else style.CURVE)
    if s.marker:
        hollow = s.marker == "o"  # hollow circles, like the control points of the scenes
        ax.plot(
            s.x,
            s.y,
            linestyle=s.linestyle or "none",
            lw=s.linewidth or style.LINEWIDTH,
            marker=s.marker,
            markersize=7 if hollow else 4,
            markerfacecolor="none" if hollow else color,
            markeredgewidth=1.5 if hollow else 1.0,
            color=color,
            label=s.label,
        )
        return
    ls = s.linestyle or (style.basis_linestyle(s.index) if s.index is not None else "-")
    ax.plot(s.x, s.y, linestyle=ls, color=color, lw=s.linewidth or style.LINEWIDTH, label=s.label)


def _draw_panel(ax, panel: Panel) -> None:
    ax.set_xscale(panel.xscale)
    ax.set_yscale(panel.yscale)
    if panel.knots is not None:
        for k in sorted(set(panel.knots)):
            ax.axvline(k, color="#b0b0b0", lw=0.8, zorder=0)
    for s in panel.series:
        _draw_series(ax, s)
    if panel.xlim:
        ax.set_xlim(*panel.xlim)
    if panel.ylim:
        ax.set_ylim(*panel.ylim)
    if panel.xticks is not None:
        ax.set_xticks(panel.xticks)
    if panel.yticks is not None:
        ax.set_yticks(panel.yticks)
    ax.set_xlabel(panel.xlabel)
    ax.set_ylabel(panel.ylabel)
    if panel.title:
        ax.set_title(panel.title)
    if panel.equal_aspect:
        ax.set_aspect("equal", adjustable="box")
    ax.minorticks_on() if panel.xscale == "linear" else None
    ax.grid(True, which="major", linestyle="-", color=style.GRID, lw=0.8)
    ax.grid(True, which="minor", linestyle=":", color=style.GRID, lw=0.6)
    if panel.legend:
        ax.legend(
            loc="upper left",
            bbox_to_anchor=(1.01, 1.0),
            ncols=panel.legend_columns,
            frameon=True,
            borderaxespad=0.0,
        )


def render_graph(graph: Graph, path) -> None:
    """Draw ``graph`` into the PNG file ``path``."""
    with rc_context(style.MPL_RC):
        size = graph.size or (style.GRAPH_WIDTH, style.PANEL_HEIGHT * graph.rows + 0.4)
        fig = Figure(figsize=size, layout="constrained")
        axes = fig.subplots(graph.rows, graph.cols, squeeze=False)
        for ax, panel in zip(axes.ravel(), graph.panels, strict=False):
            _draw_panel(ax, panel)
        for ax in axes.ravel()[len(graph.panels) :]:
            ax.set_visible(False)
        if graph.title:  # a walk step's narration
            fig.suptitle(graph.title, fontsize=style.FONT_SIZE + 2, wrap=True)
        _save(fig, path)


# -- recursion diagrams -------------------------------------------------------------------------
# Geometry in inches: a cell is a label with a small graph under it; links run in the gaps.

LABEL_DY = 0.55  # label centre above the cell centre
GRAPH_W, GRAPH_H = 1.3, 0.72  # the cell's graph
GRAPH_TOP = 0.28  # graph top above the cell centre
TICKS_BELOW = 0.2  # room taken by the graph's tick labels
HEADER_W = 1.15  # width of each header column


def _coef_box() -> dict:
    return {"boxstyle": "square,pad=0.25", "fc": "white", "ec": "#707070", "lw": 0.8}


def _new_cell(cx: float, cy: float):
    """The frame around the cell a walk step computes."""
    from matplotlib.patches import FancyBboxPatch

    w, top, bottom = GRAPH_W + 0.3, cy + LABEL_DY + 0.3, cy + GRAPH_TOP - GRAPH_H - TICKS_BELOW
    return FancyBboxPatch(
        (cx - w / 2, bottom),
        w,
        top - bottom,
        boxstyle="round,pad=0.05",
        fc="#fff4fa",
        ec=style.RESULT,
        lw=2.5,
        zorder=0,
    )


def render_diagram(diagram: Diagram, path) -> None:
    """Draw a Cox–de Boor recursion diagram: labelled cells with small graphs, and their links."""
    cp, rp = diagram.col_pitch, diagram.row_pitch
    cols = [n.col for n in diagram.nodes]
    rows = [n.row for n in diagram.nodes]
    left = 0.3 + HEADER_W * len(diagram.columns) + GRAPH_W / 2 + 0.2
    top = 0.35 + (0.95 if diagram.banner else 0.0) + LABEL_DY + 0.25
    top += 0.6 if diagram.title else 0.0
    width = left + (max(cols) - min(cols)) * cp + GRAPH_W / 2 + 0.5
    bottom_pad = GRAPH_H - GRAPH_TOP + TICKS_BELOW + 0.3
    height = top + (max(rows) - min(rows)) * rp + bottom_pad

    def centre(node):
        return left + (node.col - min(cols)) * cp, height - top - (node.row - min(rows)) * rp

    with rc_context(style.MPL_RC):
        fig = Figure(figsize=(width, height))
        ax = fig.add_axes((0, 0, 1, 1))
        ax.set_axis_off()
        ax.set_xlim(0, width)
        ax.set_ylim(0, height)
        fs = style.FONT_SIZE

        if diagram.title:  # a walk step's narration, above the banner
            ax.text(
                width / 2,
                height - 0.4,
                diagram.title,
                ha="center",
                va="center",
                fontsize=fs + 3,
                wrap=True,
            )
        if diagram.banner:
            ax.text(
                width / 2,
                height - 0.6 - (0.6 if diagram.title else 0.0),
                diagram.banner,
                ha="center",
                va="center",
                fontsize=fs + 3,
                bbox={"boxstyle": "round,pad=0.4", "fc": "#eeeeee", "ec": "#999999"},
            )
        for h, (header, values) in enumerate(diagram.columns):
            hx = 0.3 + HEADER_W * (h + 0.5)
            y_head = height - top + LABEL_DY
            ax.text(hx, y_head, header, ha="center", va="center", fontsize=fs + 1)
            ax.plot([hx - 0.45, hx + 0.45], [y_head - 0.2] * 2, color=style.TEXT, lw=1.0)
            for row, v in values.items():
                y = height - top - (row - min(rows)) * rp + LABEL_DY
                ax.text(hx, y, v, ha="center", va="center", fontsize=fs + 2)

        for node in diagram.nodes:
            cx, cy = centre(node)
            knot = node.degree is None
            if node.emphasis == "hidden":  # not yet computed in a walk step (keeps the layout)
                continue
            alpha = 0.25 if node.emphasis == "faint" else 1.0
            if node.emphasis == "new":  # the cell a walk step computes
                ax.add_patch(_new_cell(cx, cy))
            ax.text(
                cx,
                cy + LABEL_DY,
                node.text,
                ha="center",
                va="center",
                fontsize=fs + (6 if knot else 5),
                color=style.KNOT if knot else style.basis_color(node.index or 0),
                zorder=5,
                alpha=alpha,
            )
            if node.curve is None or diagram.x is None:
                continue
            gx, gy = cx - GRAPH_W / 2, cy + GRAPH_TOP - GRAPH_H
            inset = fig.add_axes((gx / width, gy / height, GRAPH_W / width, GRAPH_H / height))
            inset.plot(
                diagram.x, node.curve, color=style.basis_color(node.index or 0), lw=1.6, alpha=alpha
            )
            inset.patch.set_alpha(alpha)
            inset.set_ylim(-0.1, 1.15)
            inset.set_xlim(diagram.x[0], diagram.x[-1])
            if diagram.knots is not None:
                inset.set_xticks(sorted(set(diagram.knots)))
            inset.set_yticks([0, 1])
            inset.tick_params(labelsize=8, length=2, pad=1)
            inset.grid(True, lw=0.4)
            for spine in inset.spines.values():
                spine.set_color("#909090")

        for link in diagram.links:
            if link.emphasis == "hidden":
                continue
            child, parent = diagram.nodes[link.child], diagram.nodes[link.parent]
            link_color = {"faint": "#d0d0d0", "new": style.RESULT}.get(link.emphasis, "#404040")
            (cx, cy), (px, py) = centre(child), centre(parent)
            label_top = cy + LABEL_DY + 0.22
            if parent.degree is None:
                parent_bottom = py + LABEL_DY - 0.25
            else:
                parent_bottom = py + GRAPH_TOP - GRAPH_H - TICKS_BELOW - 0.05
            if link.style == "dots":  # Fig. 1.5: ⋮ and ⋰ from the parent down to the child
                ax.plot(
                    [px, cx],
                    [parent_bottom, label_top],
                    linestyle=(0, (1, 3)),
                    color="#606060" if link.emphasis is None else link_color,
                    lw=3.0 if link.emphasis == "new" else 2.0,
                )
                continue
            if abs(px - cx) < 1e-9:  # ↑ to the cell above
                start, end = (cx, label_top), (px, parent_bottom)
                at, ha = (cx + 0.12, (start[1] + end[1]) / 2), "left"
            else:  # → to the cell on the right, at label height
                y = cy + LABEL_DY
                start, end = (cx + 0.4, y), (px - 0.4, y)
                at, ha = ((start[0] + end[0]) / 2, y), "center"
            ax.add_patch(
                FancyArrowPatch(
                    start,
                    end,
                    arrowstyle="-|>",
                    mutation_scale=18,
                    lw=2.5 if link.emphasis == "new" else 1.5,
                    color=link_color,
                    shrinkA=0,
                    shrinkB=0,
                )
            )
            if link.label:
                ax.text(
                    *at,
                    link.label,
                    ha=ha,
                    va="center",
                    fontsize=fs,
                    bbox=_coef_box(),
                    zorder=6,
                    alpha=0.3 if link.emphasis == "faint" else 1.0,
                )
        _save(fig, path)


# -- tables -------------------------------------------------------------------------------------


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
    title_h = 0.6 if table.title else 0.15
    width = sum(col_w) + 0.4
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
        fs = style.FONT_SIZE + 1
        if table.title:
            ax.text(width / 2, height - 0.32, table.title, ha="center", va="center", fontsize=fs)
        xs = [x0]
        for w in col_w:
            xs.append(xs[-1] + w)
        ax.fill_between([xs[0], xs[-1]], top - row_h, top, color="#e8e8e8", lw=0)
        for r in range(nrows + 2):
            y = top - r * row_h
            lw = 1.4 if r in (0, 1, nrows + 1) else 0.5
            ax.plot([xs[0], xs[-1]], [y, y], color="#404040", lw=lw)
        for x in xs:
            ax.plot([x, x], [top, top - (nrows + 1) * row_h], color="#404040", lw=0.8)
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
        _save(fig, path)
