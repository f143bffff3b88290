"""matplotlib rendering of the Cox–de Boor recursion diagrams (Diagram: Hovey Figs. 1.5, 1.6,
1.9) and their walk steps.

Geometry in inches: a cell is a label with a small graph under it; links run in the gaps.
"""

from __future__ import annotations

import numpy as np
from matplotlib import rc_context
from matplotlib.patches import FancyArrowPatch

from bsviz.figures import style
from bsviz.figures.description import Diagram, Series
from bsviz.render.graphs import blank_page, draw_steps, is_steps, math_lines, save_figure

LABEL_DY = 0.55  # label centre above the cell centre
GRAPH_W, GRAPH_H = 1.3, 0.72  # the cell's graph
GRAPH_TOP = 0.28  # graph top above the cell centre
TICKS_BELOW = 0.3  # room taken by the graph's tick labels
HEADER_W = 1.15  # width of each header column


KNOT_ROW_PITCH = 1.1  # inches below a row of knot labels only (it has no graphs)
HEADER_DY = 0.5  # a column header above its first value


def row_offsets(nodes, row_pitch: float) -> dict:
    """Inches from the top row down to each row of a diagram: ``row_pitch`` per row, except
    below a row holding only knot labels (no graphs), which takes ``KNOT_ROW_PITCH``."""
    rows = sorted({n.row for n in nodes})
    knot_only = {r for r in rows if all(n.degree is None for n in nodes if n.row == r)}
    down = {rows[0]: 0.0}
    for a, b in zip(rows[:-1], rows[1:], strict=True):
        pitch = min(row_pitch, KNOT_ROW_PITCH) if a in knot_only else row_pitch
        down[b] = down[a] + (b - a) * pitch
    return down


def _coef_box() -> dict:
    # not snapped to whole pixels: the thin frame is anti-aliased like the rest of the figure
    fc, ec = style.BACKGROUND, style.themed("#707070")
    return {"boxstyle": "square,pad=0.25", "fc": fc, "ec": ec, "lw": 1.0, "snap": False}


NEW_TINT = "#fde6f2"  # the background of what a walk step computes
KNOT_PAD = 0.5  # font sizes of margin in a highlighted knot's frame
LINK_GAP = 0.04  # inches between a link's end and a highlighted label's frame
INSET_PAD = 0.06  # of the knot range, each side of a cell's graph: its end dots clear the axis


def _new_label_box(knot: bool) -> dict:
    """The frame around the label of the cell (or knot) a walk step computes; the cell's graph
    gets the same colour on its axes, so nothing is framed that the links run across. A knot,
    which has no graph, gets a wider margin."""
    fc, pad = style.themed(NEW_TINT), KNOT_PAD if knot else 0.2
    return {"boxstyle": f"round,pad={pad}", "fc": fc, "ec": style.RESULT, "lw": 2.5, "snap": False}


def _label_frames(fig, ax, labels: dict) -> dict:
    """Inch boxes (x0, y0, x1, y1), grown by ``LINK_GAP``, of the framed labels, as drawn."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    renderer = FigureCanvasAgg(fig).get_renderer()
    to_inch = ax.transData.inverted()
    frames = {}
    for k, text in labels.items():
        text.update_bbox_position_size(renderer)
        box = text.get_bbox_patch().get_window_extent(renderer)
        (x0, y0), (x1, y1) = to_inch.transform([[box.x0, box.y0], [box.x1, box.y1]])
        frames[k] = (x0 - LINK_GAP, y0 - LINK_GAP, x1 + LINK_GAP, y1 + LINK_GAP)
    return frames


def leave_box(p, q, box):
    """``p`` moved along the segment p→q to where it leaves ``box`` (x0, y0, x1, y1), or ``p``
    itself when it is outside: a link starting inside a framed label starts at its frame."""
    (px, py), (qx, qy) = p, q
    if not (box[0] < px < box[2] and box[1] < py < box[3]):
        return p
    exits = [1.0]
    for start, d, lo, hi in ((px, qx - px, box[0], box[2]), (py, qy - py, box[1], box[3])):
        if d:
            exits.append(((hi if d > 0 else lo) - start) / d)
    t = min(exits)
    return (px + t * (qx - px), py + t * (qy - py))


def _clipped(at_parent, at_child, link, frames: dict):
    """A link's two ends, each moved out of its node's highlighted label frame if it has one."""
    if link.parent in frames:
        at_parent = leave_box(at_parent, at_child, frames[link.parent])
    if link.child in frames:
        at_child = leave_box(at_child, at_parent, frames[link.child])
    return at_parent, at_child


TITLE_TOP = 0.2  # inches above a walk step's title
#: The banner of eq. 1.8 (Fig. 1.9): mathtext sets its sub- and superscripts at 0.7 of it,
#: 12.6 pt, not under the cells' 12-pt tick digits (at 16 pt they were 11.2).
BANNER_SIZE = 18
TITLE_SPACING = 1.3  # its lines' pitch, in font sizes


def _left(diagram: Diagram) -> float:
    """Inches from the left edge to the centre of the first column of cells."""
    return 0.3 + HEADER_W * len(diagram.columns) + GRAPH_W / 2 + 0.2


def diagram_width(diagram: Diagram) -> float:
    """The width in inches of ``diagram``'s figure (its title is wrapped to it)."""
    cols = [n.col for n in diagram.nodes]
    return _left(diagram) + (max(cols) - min(cols)) * diagram.col_pitch + GRAPH_W / 2 + 0.5


def title_lines(diagram: Diagram) -> str | None:
    """A walk step's title in the lines it is drawn in (:func:`~bsviz.render.graphs.math_lines`
    at the figure's width)."""
    if not diagram.title:
        return None
    return math_lines(diagram.title, diagram_width(diagram), _title_size(diagram))


def _title_size(diagram: Diagram) -> float:
    return diagram.title_size or style.FONT_SIZE + 3


def title_band(title: str | None, size: float) -> float:
    """The inches ``title`` (its lines, at ``size``) takes at the top, a margin each side."""
    if not title:
        return 0.0
    return TITLE_TOP + (title.count("\n") + 1) * TITLE_SPACING * size / 72 + 0.1


def render_diagram(diagram: Diagram, path) -> None:
    """Draw a Cox–de Boor recursion diagram into ``path`` (:func:`diagram_figure`)."""
    with rc_context(style.MPL_RC):
        save_figure(diagram_figure(diagram), path)


def diagram_figure(diagram: Diagram):
    """A Cox–de Boor recursion diagram (eq. 1.8): labelled cells with small graphs, and their
    links; in a walk step the new cells' labels and graphs framed, the links ending at frames."""
    cp, rp = diagram.col_pitch, diagram.row_pitch
    cols = [n.col for n in diagram.nodes]
    rows = [n.row for n in diagram.nodes]
    left = _left(diagram)
    title = title_lines(diagram)
    band = title_band(title, _title_size(diagram))
    top = 0.35 + (0.95 if diagram.banner else 0.0) + LABEL_DY + 0.25 + band
    width = diagram_width(diagram)
    bottom_pad = GRAPH_H - GRAPH_TOP + TICKS_BELOW + 0.3
    down = row_offsets(diagram.nodes, rp)
    height = top + max(down.values()) + bottom_pad

    def row_y(row):
        return height - top - down[row]

    def centre(node):
        return left + (node.col - min(cols)) * cp, row_y(node.row)

    with rc_context(style.MPL_RC):
        fig, ax = blank_page(width, height)
        fs = style.FONT_SIZE

        if title:  # a walk step's narration, above the banner, in its lines
            ax.text(
                width / 2,
                height - TITLE_TOP,
                title,
                ha="center",
                va="top",
                fontsize=_title_size(diagram),
                linespacing=TITLE_SPACING,
            )
        if diagram.banner:
            ax.text(
                width / 2,
                height - 0.6 - band,
                diagram.banner,
                ha="center",
                va="center",
                fontsize=BANNER_SIZE,
                bbox={
                    "boxstyle": "round,pad=0.4",
                    "fc": style.themed("#eeeeee"),
                    "ec": style.themed("#999999"),
                },
            )
        if diagram.note:  # in a corner the cells leave empty
            below_top = 0.3 + (1.1 if diagram.banner else 0.0) + band  # under a title
            at_top = diagram.note_corner == "top right"
            ax.text(
                width - 0.25, height - below_top if at_top else 0.25, diagram.note, ha="right",
                va="top" if at_top else "bottom", multialignment="left", fontsize=fs,
                color=style.TEXT, linespacing=1.4,
                bbox={"boxstyle": "round,pad=0.4", "fc": style.BACKGROUND, "ec": style.GRID},
            )  # fmt: skip
        for h, (header, values) in enumerate(diagram.columns):
            hx = 0.3 + HEADER_W * (h + 0.5)
            # the header directly above its first value (Hovey's Fig. 1.6), not at the top row
            y_head = row_y(min(values, default=min(rows))) + LABEL_DY + HEADER_DY
            ax.text(hx, y_head, header, ha="center", va="center", fontsize=fs + 1)
            # a thin rule centred on a pixel row: its two edge rows anti-aliased at any layout
            y_rule = (np.floor((y_head - 0.2) * style.DPI) + 0.5) / style.DPI
            ax.plot([hx - 0.45, hx + 0.45], [y_rule] * 2, color=style.TEXT, lw=1.2, snap=False)
            for row, v in values.items():
                y = row_y(row) + LABEL_DY
                ax.text(hx, y, v, ha="center", va="center", fontsize=fs + 2)

        framed = {}
        for k, node in enumerate(diagram.nodes):
            cx, cy = centre(node)
            knot = node.degree is None
            if node.emphasis == "hidden":  # not yet computed in a walk step (keeps the layout)
                continue
            alpha = 0.25 if node.emphasis == "faint" else 1.0
            new = node.emphasis == "new"  # the cell a walk step computes
            label = ax.text(
                cx,
                cy + LABEL_DY,
                node.text,
                ha="center",
                va="center",
                fontsize=fs + (6 if knot else 5),
                color=style.KNOT if knot else style.basis_color(node.index or 0),
                zorder=5,
                alpha=alpha,
                bbox=_new_label_box(knot) if new else None,
            )
            if new:
                framed[k] = label
            if node.curve is None or diagram.x is None:
                continue
            gx, gy = cx - GRAPH_W / 2, cy + GRAPH_TOP - GRAPH_H
            inset = fig.add_axes((gx / width, gy / height, GRAPH_W / width, GRAPH_H / height))
            color = style.basis_color(node.index or 0)
            curve = Series(diagram.x, node.curve, index=node.index)
            if node.degree == 0 and is_steps(curve):  # no riser: the jump as ● and ○
                draw_steps(inset, curve, color, "-", style.LINEWIDTH, zeros=True, dot=5.5)
            else:
                inset.plot(diagram.x, node.curve, color=color, lw=style.LINEWIDTH)
            for artist in (*inset.lines, *inset.collections):
                artist.set_alpha(alpha)
            inset.patch.set_alpha(alpha)
            inset.set_ylim(-0.1, 1.15)
            pad = INSET_PAD * (diagram.x[-1] - diagram.x[0])
            inset.set_xlim(diagram.x[0] - pad, diagram.x[-1] + pad)
            if diagram.knots is not None:
                inset.set_xticks(sorted(set(diagram.knots)))
            inset.set_yticks([0, 1])
            # tick text as large as the graphs' tick labels (legible when projected)
            inset.tick_params(labelsize=style.MPL_RC["xtick.labelsize"], length=2, pad=2)
            inset.grid(True, lw=0.4)
            for spine in inset.spines.values():
                spine.set_color(style.RESULT if new else style.themed("#909090"))
                spine.set_linewidth(2.5 if new else 0.8)
            if new:
                inset.set_facecolor(style.themed(NEW_TINT))

        frames = _label_frames(fig, ax, framed) if framed else {}
        for link in diagram.links:
            if link.emphasis == "hidden":
                continue
            child, parent = diagram.nodes[link.child], diagram.nodes[link.parent]
            link_color = {"faint": "#d0d0d0", "new": style.RESULT}.get(link.emphasis, "#404040")
            link_color = style.themed(link_color)
            (cx, cy), (px, py) = centre(child), centre(parent)
            label_top = cy + LABEL_DY + 0.22
            if parent.degree is None:
                parent_bottom = py + LABEL_DY - 0.25
            else:
                parent_bottom = py + GRAPH_TOP - GRAPH_H - TICKS_BELOW - 0.05
            if link.style == "dots":  # Fig. 1.5: ⋮ and ⋰ from the parent down to the child
                upper, lower = _clipped((px, parent_bottom), (cx, label_top), link, frames)
                ax.plot(
                    [upper[0], lower[0]],
                    [upper[1], lower[1]],
                    linestyle=(0, (0.01, 2.2)),  # round dots (anti-aliased), as Hovey's ⋮
                    dash_capstyle="round",
                    color=style.themed("#606060") if link.emphasis is None else link_color,
                    lw=3.2 if link.emphasis == "new" else 2.4,
                )
                continue
            if abs(px - cx) < 1e-9:  # ↑ to the cell above
                start, end = (cx, label_top), (px, parent_bottom)
                at, ha = (cx + 0.12, (start[1] + end[1]) / 2), "left"
            else:  # → to the cell on the right, at label height
                y = cy + LABEL_DY
                start, end = (cx + 0.4, y), (px - 0.4, y)
                at, ha = ((start[0] + end[0]) / 2, y), "center"
            end, start = _clipped(end, start, link, frames)  # the label stays where it was
            ax.add_patch(
                FancyArrowPatch(
                    start,
                    end,
                    arrowstyle="-|>",
                    mutation_scale=18,
                    lw=2.5 if link.emphasis == "new" else 1.7,
                    color=link_color,
                    shrinkA=0,
                    shrinkB=0,
                    snap=False,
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
    return fig
