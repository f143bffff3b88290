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
SLIDE_COST = 1.0  # cost of a pixel of slide along the crest (2 a pixel of height above it)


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
    last = N.shape[1] - 1  # N_0 is solid; the last, dashed, may end in a gap of its pattern
    if style.basis_linestyle(last) != "-" and N[-1, last] > 0.5:
        # its last sample interval solid, so the line ends on ink at N_last(T_I) = 1 (eq. 1.6
        # closed at T_I): Fig. 1.15's dash-dot N_8 ended on a dot 4 px short of 1
        series.append(Series(t[-2:], N[-2:, last], index=last, linestyle="-", role="end"))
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


def _label_candidates(X, Y, i, k, w, h, ox, oy) -> list[tuple[float, tuple[float, ...]]]:
    """Every place (cost, box) for the label of N_i that keeps ``CLEARANCE_PX`` from the other
    curves: slid up to 40 px along its own function's crest, lifted up to 60 px above it.

    Cost: the slide plus twice the height above the peak, in pixels, and 1000 more where
    another function is nearer the label than its own; cheapest first.
    """
    found = []
    for dx in np.arange(-40.0, 40.5, 2.0):
        cx = X[k] + dx
        if not X[0] <= cx <= X[-1]:
            continue
        under = (X >= cx - w / 2 - CLEARANCE_PX) & (X <= cx + w / 2 + CLEARANCE_PX)
        base = float(Y[under, i].max()) + CLEARANCE_PX
        for lift in np.arange(0.0, 60.5, 2.0):
            box = (cx - w / 2, base + lift, cx + w / 2, base + lift + h)
            other = _gap(box, ox, oy)
            if other < CLEARANCE_PX:
                continue
            cost = SLIDE_COST * abs(dx) + 2.0 * abs(base + lift - Y[k, i])
            cost += 0.0 if _gap(box, X, Y[:, i]) <= other else 1000.0  # nearest its own
            found.append((float(cost), box))
    return sorted(found, key=lambda c: c[0])


def _cheapest_clear(candidates, placed: dict, skip: int):
    """The first of ``candidates`` keeping ``CLEARANCE_PX`` from every placed label but ``skip``."""
    for cost, box in candidates:
        if all(_boxes_gap(box, b) >= CLEARANCE_PX for j, (_, b) in placed.items() if j != skip):
            return cost, box
    return None


def peak_label_boxes(t, N, xlim, ylim, axes_px=AXES_PX) -> list[tuple[float, ...]]:
    """Pixel boxes (x0, y0, x1, y1), y up, of the index labels i over the peaks of N_i.

    Each label sits over its own function, as near its peak (argmax of N_i, eq. 1.6) as it can
    while it keeps ``CLEARANCE_PX`` from every curve and every other label
    (:func:`_label_candidates`). Placed tallest peak first; then, while it lowers the summed
    cost of all labels, a label takes its best place among the curves alone and the labels in
    its way move aside (so a peak walled in by its neighbours' labels, N_12 of Fig. 1.22
    between 11 and 13, gets its label down at its peak while theirs move aside).
    """
    sx = axes_px[0] / (xlim[1] - xlim[0])
    sy = axes_px[1] / (ylim[1] - ylim[0])
    X, Y = (t - xlim[0]) * sx, (N - ylim[0]) * sy
    count = N.shape[1]
    candidates = {}
    for i in range(count):
        k = int(np.argmax(N[:, i]))
        w, h = DIGIT_PX[0] * len(str(i)) + 2.0, DIGIT_PX[1]
        others = np.arange(count) != i
        ox = np.repeat(X[:, None], count - 1, axis=1).ravel()
        candidates[i] = _label_candidates(X, Y, i, k, w, h, ox, Y[:, others].ravel())
        if not candidates[i]:  # nowhere clear: over the peak regardless
            candidates[i] = [(1e6, (X[k] - w / 2, Y[k, i], X[k] + w / 2, Y[k, i] + h))]
    placed: dict[int, tuple[float, tuple[float, ...]]] = {}
    for i in sorted(range(count), key=lambda i: -N[:, i].max()):
        placed[i] = _cheapest_clear(candidates[i], placed, i) or candidates[i][0]
    improved = True
    while improved:
        improved = False
        for i in range(count):
            best_cost, best_box = candidates[i][0]
            if placed[i][0] <= best_cost:
                continue
            trial = dict(placed)
            trial[i] = (best_cost, best_box)
            moved = [
                j for j in trial if j != i and _boxes_gap(best_box, trial[j][1]) < CLEARANCE_PX
            ]
            for j in moved:
                del trial[j]
            for j in sorted(moved, key=lambda j: -N[:, j].max()):
                trial[j] = _cheapest_clear(candidates[j], trial, j)
                if trial[j] is None:
                    break
            else:
                if sum(c for c, _ in trial.values()) < sum(c for c, _ in placed.values()) - 1e-9:
                    placed, improved = trial, True
    return [placed[i][1] for i in range(count)]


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
            color=style.TEXT,  # the circles' colour (a walk fades it for earlier steps)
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
