"""matplotlib renderings: graphs of functions (:class:`Graph`) and recursion diagrams (:class:`Diagram`).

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

from bsviz.figure import Diagram, Graph, Panel, Series  # noqa: E402
from bsviz.render import style  # noqa: E402


def _save(fig: Figure, path) -> None:
    FigureCanvasAgg(fig)
    fig.savefig(path, format="png", dpi=style.DPI, metadata={"Software": None})


def _draw_series(ax, s: Series) -> None:
    color = s.color or (style.basis_color(s.index) if s.index is not None else style.CURVE)
    if s.marker:
        ax.plot(
            s.x,
            s.y,
            linestyle="none",
            marker=s.marker,
            markersize=4,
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
        _save(fig, path)


# -- recursion diagrams -------------------------------------------------------------------------

CELL_W = 1.0
CELL_H = 1.0


def _cell_center(diagram: Diagram, node) -> tuple[float, float]:
    return node.col * CELL_W, -node.row * CELL_H


def render_diagram(diagram: Diagram, path) -> None:
    """Draw a Cox–de Boor recursion diagram: labelled cells with small graphs, and their links."""
    with rc_context(style.MPL_RC):
        fig = Figure(figsize=diagram.size)
        ax = fig.add_axes((0, 0, 1, 1))
        ax.set_axis_off()
        cols = [n.col for n in diagram.nodes]
        rows = [n.row for n in diagram.nodes]
        n_head = len(diagram.columns)
        x0 = min(cols) - 0.5 - 0.75 * n_head
        x1 = max(cols) + 0.6
        y1 = -min(rows) + 0.55 + (0.6 if diagram.banner else 0.0)
        y0 = -max(rows) - 0.55
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        fig_w, fig_h = diagram.size
        sx = fig_w / (x1 - x0)  # inches per data unit
        sy = fig_h / (y1 - y0)

        def to_fig(x, y):
            return (x - x0) / (x1 - x0), (y - y0) / (y1 - y0)

        if diagram.banner:
            ax.text(
                (x0 + x1) / 2,
                y1 - 0.3,
                diagram.banner,
                ha="center",
                va="center",
                fontsize=style.FONT_SIZE + 3,
                bbox={"boxstyle": "round,pad=0.4", "fc": "#eeeeee", "ec": "#999999"},
            )
        for h, (header, values) in enumerate(diagram.columns):
            hx = x0 + 0.45 + 0.75 * h
            ax.text(hx, 0.0, header, ha="center", va="center", fontsize=style.FONT_SIZE + 1)
            ax.plot([hx - 0.3, hx + 0.3], [-0.22, -0.22], color=style.TEXT, lw=1.0)
            for row, v in values.items():
                ax.text(hx, -row * CELL_H + 0.3, v, ha="center", va="center",
                        fontsize=style.FONT_SIZE + 1)

        # the cells
        gw, gh = 0.62, 0.42  # graph size in data units
        for node in diagram.nodes:
            cx, cy = _cell_center(diagram, node)
            is_knot = node.degree is None
            ax.text(
                cx,
                cy + (0.0 if is_knot else 0.3),
                node.text,
                ha="center",
                va="center",
                fontsize=style.FONT_SIZE + (4 if is_knot else 3),
                color=style.KNOT if is_knot else style.basis_color(node.index or 0),
                zorder=5,
            )
            if node.curve is not None and diagram.x is not None:
                fx, fy = to_fig(cx - gw / 2, cy - 0.38)
                inset = fig.add_axes((fx, fy, gw * sx / fig_w, gh * sy / fig_h))
                inset.plot(diagram.x, node.curve, color=style.basis_color(node.index or 0), lw=1.6)
                inset.set_ylim(-0.08, 1.12)
                inset.set_xlim(diagram.x[0], diagram.x[-1])
                if diagram.knots is not None:
                    inset.set_xticks(sorted(set(diagram.knots)))
                inset.set_yticks([0, 1])
                inset.tick_params(labelsize=7, length=2, pad=1)
                inset.grid(True, lw=0.4)
                for sp in inset.spines.values():
                    sp.set_color("#909090")

        # the links
        for link in diagram.links:
            child, parent = diagram.nodes[link.child], diagram.nodes[link.parent]
            (cx, cy), (px, py) = _cell_center(diagram, child), _cell_center(diagram, parent)
            if link.style == "dots":
                # a dotted line from the parent's cell down to the child's label
                start = (px, py - (0.42 if parent.degree is not None else 0.2))
                end = (cx, cy + 0.45)
                ax.plot(
                    [start[0], end[0]],
                    [start[1], end[1]],
                    linestyle=(0, (1, 3)),
                    color="#606060",
                    lw=1.8,
                )
                continue
            # an arrow from the child towards the parent it depends on (Hovey draws ↑ and →)
            if abs(px - cx) < 1e-9:  # ↑
                start, end = (cx, cy + 0.5), (px, py - (0.45 if parent.degree is not None else 0.2))
                label_at, rot = ((cx + 0.03, (start[1] + end[1]) / 2), 0)
            else:  # →
                start, end = (cx + 0.36, cy + 0.3), (px - 0.36, py + (0.3 if parent.degree is not None else 0))
                label_at, rot = (((start[0] + end[0]) / 2, cy + 0.3), 0)
            ax.add_patch(
                FancyArrowPatch(
                    start, end, arrowstyle="-|>", mutation_scale=16, lw=1.4, color="#404040"
                )
            )
            if link.label:
                ax.text(
                    *label_at,
                    link.label,
                    ha="center",
                    va="center",
                    rotation=rot,
                    fontsize=style.FONT_SIZE - 1,
                    bbox={"boxstyle": "square,pad=0.2", "fc": "white", "ec": "#707070"},
                    zorder=6,
                )
        _save(fig, path)
