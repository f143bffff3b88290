"""Graphs of B-spline basis functions as Hovey draws them (chapter 1).

One colour and line style per index i (``style.basis_color``), knots as ticks, the parameter
sampled ``PER_SPAN`` times a knot span (:func:`bsviz.geometry.knots.span_samples`).
"""

from __future__ import annotations

import numpy as np

from bsviz.figures import style
from bsviz.figures.description import Graph, Panel, Series
from bsviz.geometry.basis import basis_functions
from bsviz.geometry.bezier import bernstein
from bsviz.geometry.knots import span_samples

__all__ = [
    "PER_SPAN",
    "all_functions",
    "bernstein_comparison",
    "element_basis",
    "knot_ticks",
    "n_label",
    "stacked_panels",
]

PER_SPAN = 32  # evaluation points per knot span, as in Hovey's plots
# The plot area of a 10 × 3.8 in graph with a two-column legend at 100 dpi (measured on
# hovey-1.22), and the box of one tick-size digit: the scale on which peak labels keep clear.
AXES_PX = (676.0, 270.0)
DIGIT_PX = (9.0, 13.0)
CLEARANCE_PX = 5.0  # white space between a peak label and any curve or other label


def n_label(i: int, p: int, hat: str = "") -> str:
    """The legend entry N_i^p (with a hat or breve for Hovey's element functions)."""
    accent = {"": "N", "hat": r"\hat{N}", "breve": r"\breve{N}"}[hat]
    return rf"${accent}_{{{i}}}^{{{p}}}$"


def knot_ticks(knots) -> list[float]:
    """The distinct knots, as axis ticks."""
    return [float(k) for k in np.unique(knots)]


def stacked_panels(knots, p: int, indices, dots: bool, strict_end: bool = False) -> Graph:
    """One panel per N_i^p, stacked, over all of [T_0, T_I] (Hovey Figs. 1.1–1.4, 1.7, 1.8).

    ``strict_end``: Hovey's strict eq. 1.6 at t = T_I too (every N_i is 0 there, the lone dot of
    his Fig. 1.2), where bsviz elsewhere closes the last span so that the basis sums to one.
    """
    t = span_samples(knots, PER_SPAN)
    N = basis_functions(knots, p, t)
    if strict_end:
        N[t >= knots[-1], :] = 0.0
    panels = [
        Panel(
            [Series(t, N[:, i], index=i, marker="." if dots else None)],
            ylabel=n_label(i, p) + r"$(t)$",
            ylim=(-0.12, 1.12),
            yticks=[0, 1],
            xticks=knot_ticks(knots),
            xlim=(knots[0] - 0.1, knots[-1] + 0.1),
            knots=list(map(float, knots)),
        )
        for i in indices
    ]
    return Graph(panels, rows=len(panels))


def all_functions(
    knots,
    p: int,
    with_sum: bool = False,
    legend_columns: int = 1,
    texts: list | None = None,
    peak_labels: bool = False,
    ytop: float = 1.1,
) -> Graph:
    """Every N_i^p of a knot vector on one axes with a legend (Hovey Figs. 1.11–1.23).

    ``texts`` are direct labels (x, y, text[, ha]); ``peak_labels`` writes each index i over the
    peak of N_i; ``ytop`` raises the top of the axes to make room for them.
    """
    t = span_samples(knots, PER_SPAN)
    N = basis_functions(knots, p, t)
    series = [Series(t, N[:, i], label=n_label(i, p), index=i) for i in range(N.shape[1])]
    if with_sum:
        series.append(
            Series(
                t,
                N.sum(axis=1),
                label=r"$\Sigma_i\, N_i$",
                color=style.SUM,
                linestyle=":",
                linewidth=1.5,
                role="sum",
            )
        )
    texts = list(texts or [])
    xlim = (float(knots[0]), float(knots[-1]))
    xlim = (xlim[0] - 0.05 * (xlim[1] - xlim[0]), xlim[1] + 0.05 * (xlim[1] - xlim[0]))
    if peak_labels:
        texts += peak_label_texts(t, N, xlim, (-0.06, ytop))
    panel = Panel(
        series,
        ylabel=rf"$N_i^{{{p}}}(t)$",
        ylim=(-0.06, ytop),
        yticks=[0, 0.5, 1],
        xticks=knot_ticks(knots),
        legend=True,
        legend_columns=legend_columns,
        knots=list(map(float, knots)),
        texts=texts,
    )
    return Graph([panel], size=(10.0, 3.8))


def _gap(box, x, y) -> float:
    """Distance in pixels from the box (x0, y0, x1, y1) to the nearest of the points (x, y)."""
    dx = np.maximum(np.maximum(box[0] - x, x - box[2]), 0.0)
    dy = np.maximum(np.maximum(box[1] - y, y - box[3]), 0.0)
    return float(np.min(np.hypot(dx, dy))) if len(x) else np.inf


def _boxes_gap(a, b) -> float:
    """Distance in pixels between two boxes (0 when they overlap)."""
    dx = max(a[0] - b[2], b[0] - a[2], 0.0)
    dy = max(a[1] - b[3], b[1] - a[3], 0.0)
    return float(np.hypot(dx, dy))


def peak_label_boxes(t, N, xlim, ylim, axes_px=AXES_PX) -> list[tuple[float, ...]]:
    """Pixel boxes (x0, y0, x1, y1), y up, of the index labels i over the peaks of N_i.

    Each label sits over its own function, as near its peak (argmax of N_i, eq. 1.6) as it can
    while it keeps ``CLEARANCE_PX`` from every curve and from the labels already placed: it
    slides along its own function's crest first, then rises, preferring places where its own
    function is the nearest curve; placed tallest peak first.
    """
    sx = axes_px[0] / (xlim[1] - xlim[0])
    sy = axes_px[1] / (ylim[1] - ylim[0])
    X, Y = (t - xlim[0]) * sx, (N - ylim[0]) * sy
    count = N.shape[1]
    placed: dict[int, tuple[float, ...]] = {}
    for i in sorted(range(count), key=lambda i: -N[:, i].max()):
        k = int(np.argmax(N[:, i]))
        w, h = DIGIT_PX[0] * len(str(i)) + 2.0, DIGIT_PX[1]
        others = np.arange(count) != i
        ox, oy = np.repeat(X[:, None], count - 1, axis=1), Y[:, others]
        ox, oy = ox.ravel(), oy.ravel()
        best = None
        for dx in sorted(np.arange(-40.0, 40.5, 2.0), key=abs):
            cx = X[k] + dx
            if not X[0] <= cx <= X[-1]:
                continue
            under = (X >= cx - w / 2 - CLEARANCE_PX) & (X <= cx + w / 2 + CLEARANCE_PX)
            base = float(Y[under, i].max()) + CLEARANCE_PX
            for lift in np.arange(0.0, 60.5, 2.0):
                box = (cx - w / 2, base + lift, cx + w / 2, base + lift + h)
                other = _gap(box, ox, oy)
                clear = other >= CLEARANCE_PX and all(
                    _boxes_gap(box, b) >= CLEARANCE_PX for b in placed.values()
                )
                if clear:
                    cost = abs(dx) + 2.0 * abs(base + lift - Y[k, i])
                    cost += 0.0 if _gap(box, X, Y[:, i]) <= other else 1000.0  # nearest its own
                    if best is None or cost < best[0]:
                        best = (cost, box)
                    break
        placed[i] = best[1] if best else (X[k] - w / 2, Y[k, i], X[k] + w / 2, Y[k, i] + h)
    return [placed[i] for i in range(count)]


def peak_label_texts(t, N, xlim, ylim, axes_px=AXES_PX) -> list[tuple]:
    """The labels of :func:`peak_label_boxes` as panel texts (x, y, "i", "center", N_i colour)."""
    sx = axes_px[0] / (xlim[1] - xlim[0])
    sy = axes_px[1] / (ylim[1] - ylim[0])
    boxes = peak_label_boxes(t, N, xlim, ylim, axes_px)
    return [
        (
            xlim[0] + (b[0] + b[2]) / 2 / sx,
            ylim[0] + (b[1] + b[3]) / 2 / sy,
            str(i),
            "center",
            style.basis_color(i),
        )
        for i, b in enumerate(boxes)
    ]


def bernstein_comparison(knots, p: int) -> Graph:
    """N_i^p on {0×(p+1), 1×(p+1)} drawn with the Bernstein B_i^p over them (Hovey Table 1.1)."""
    t = np.linspace(0.0, 1.0, 257)
    N = basis_functions(knots, p, t)
    B = bernstein(p, t)
    series = [Series(t, N[:, i], label=n_label(i, p), index=i) for i in range(p + 1)]
    series += [
        Series(
            t,
            B[:, i],
            label=(rf"$B_i^{{{p}}}$ (Bernstein)" if i == 0 else None),
            color=style.SUM,
            linestyle=(0, (1, 2)),
            linewidth=1.2,
            role="bernstein",
        )
        for i in range(p + 1)
    ]
    panel = Panel(
        series,
        ylabel=rf"$N_i^{{{p}}}(t)$",
        ylim=(-0.05, 1.08),
        xticks=[0, 0.5, 1],
        yticks=[0, 0.5, 1],
        legend=True,
        knots=list(map(float, knots)),
    )
    return Graph([panel], size=(7.5, 4.6))


def element_basis(
    matrix: np.ndarray, hat: str, source_fig: str, first: int = 0, knots=(0.0, 1.0)
) -> Graph:
    """The three quadratic functions of one element, ``matrix`` @ [t², t, 1] (Hovey §1.6).

    The curves are coloured as the global N_{first+i} of Fig. 1.12 whose pieces they are; the
    axis names the accented functions (N̂ or N̆), as Hovey's does.
    """
    t = np.linspace(0.0, 1.0, 129)
    N = (matrix @ np.vstack([t**2, t, np.ones_like(t)])).T
    series = [
        Series(t, N[:, i], label=n_label(i, 2, hat), index=first + i, meta={"local": i})
        for i in range(3)
    ]
    series.append(
        Series(
            t, N.sum(axis=1), label="sum", color=style.SUM, linestyle=":", linewidth=1.5, role="sum"
        )
    )
    accent = {"": "N", "hat": r"\hat{N}", "breve": r"\breve{N}"}[hat]
    panel = Panel(
        series,
        ylabel=rf"${accent}_i^{{2}}(t)$",
        ylim=(-0.05, 1.1),
        xticks=[0, 0.5, 1],
        yticks=[0, 0.5, 1],
        legend=True,
        knots=list(map(float, knots)),
    )
    return Graph([panel], size=(7.5, 4.6))
