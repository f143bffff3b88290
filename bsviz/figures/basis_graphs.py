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
    if peak_labels:
        for i in range(N.shape[1]):
            k = int(np.argmax(N[:, i]))
            texts.append((float(t[k]), float(N[k, i]) + 0.07, str(i)))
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
