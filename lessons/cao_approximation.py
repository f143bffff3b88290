"""Cao, « Courbes pour la CAO » : approximation par B-splines (FIG. 11–15).

The spline approximation S_f = Σ f(t_i*) B_{i,k} of f(x) = cos(2πx) on uniform clamped knots
(:func:`bsviz.geometry.fit.spline_approximation`), its derivative, and its error against the
mesh h next to the text’s bound h²‖f''‖∞/(2k²). That bound holds for k ≤ 2 and fails for k ≥ 3
(review, section 4.5); the valid one drawn is (k+1)h²‖f''‖∞/24, for k ≥ 2 (for k = 1 it is
h²‖f''‖∞/8, max(k+1, 3)/24 in general). FIG. 1–10 are the lesson ``cao_courbes``. Every text is
in the document’s French by default (:mod:`bsviz.figures.i18n`).
Run on its own: ``python lessons/cao_approximation.py --out DIR``.
"""

from __future__ import annotations

import numpy as np

from bsviz.figures import Graph, Panel, Series, Source, figure, style
from bsviz.figures.i18n import N_, Texts, fixed, number
from bsviz.geometry.fit import spline_approximation
from bsviz.geometry.knots import span_samples

SRC = "cao"
_ = Texts(SRC)

F_TEX = r"$f(x) = \cos 2\pi x$"
F2_SUP = 4 * np.pi**2  # ‖f''‖∞ on [0, 1]
DEGREE = 3
CONVERGENCE_N = [10, 20, 40, 80, 160, 320]  # n ≥ 7: the uniform-knot formulas hold
X_TICKS = [0, 0.2, 0.4, 0.6, 0.8, 1.0]
VALID_TEX = r"$\dfrac{k+1}{24}h^2\|f''\|_\infty$"  # \dfrac: fractions at full size
PRINTED_TEX = r"$\dfrac{h^2}{2k^2}\|f''\|_\infty$"
BOUND_COLOR = style.SUM  # the bounds are not basis functions: no basis-index colour
PRINTED_COLOR = style.CONTROL


def f(x):
    return np.cos(2 * np.pi * x)


def df(x):
    return -2 * np.pi * np.sin(2 * np.pi * x)


def approximation(n: int):
    return spline_approximation(f, degree=DEGREE, n=n, interval=(0.0, 1.0))


def fitted_slope(h, e) -> float:
    """Least-squares slope of log e against log h."""
    return float(np.polyfit(np.log(h), np.log(e), 1)[0])


def valid_label(value: float | None = None) -> str:
    """The legend of the bound that holds: (k+1)/24 h²‖f''‖∞, stated for k ≥ 2 only."""
    if value is None:
        return _("valid bound (k ≥ 2) {formula}", formula=VALID_TEX)
    return _("valid bound (k ≥ 2) {formula} = {bound}", formula=VALID_TEX, bound=value)


def printed_label(value: float | None = None) -> str:
    """The legend of the text’s bound: it holds for k ≤ 2 and fails for k ≥ 3."""
    if value is None:
        return _("text’s bound {formula} (fails for k ≥ 3)", formula=PRINTED_TEX)
    return _("text’s bound {formula} = {bound} (fails for k ≥ 3)", formula=PRINTED_TEX, bound=value)


def knot_series(s, y_of) -> Series:
    """The knots t_j as points (t_j, S(t_j)) on a curve, as cao’s scenes mark them: no
    vertical lines (n = 20 would make a curtain of them)."""
    t = np.unique(s.knots)
    return Series(
        t,
        y_of(t),
        label=_("knots $t_j$"),
        color=style.KNOT,
        marker="D",
        linestyle="none",
        role="knots",
    )


def band(x, value: float, label: str, color: str, linestyle: str, role: str) -> list[Series]:
    """A bound ±value drawn as two horizontal lines, one legend entry."""
    return [
        Series(
            x[[0, -1]],
            [sgn * value] * 2,
            color=color,
            linestyle=linestyle,
            linewidth=1.8,
            label=label if sgn > 0 else None,
            role=role,
            meta={"bound": value},
        )
        for sgn in (1, -1)
    ]


def approximation_graph(n: int) -> Graph:
    """f (dotted), S_f (navy), the points (t_i*, f(t_i*)) and below them f − S_f with bounds."""
    s = approximation(n)
    x = span_samples(s.knots, 32)
    fx, sx = f(x), s(x)
    err = float(np.abs(fx - sx).max())
    valid, printed = s.error_bound(F2_SUP), s.printed_error_bound(F2_SUP)
    control = Series(
        s.greville,
        s.coefficients,
        label=_("control polygon $(t_i^*, f(t_i^*))$"),
        color=style.CONTROL,
        marker="o" if n <= 10 else ".",  # 20 circles would hide the two curves
        linestyle="--",
        linewidth=1.0,
        role="control",
    )
    curves = [
        Series(x, fx, label=F_TEX, color=style.SUM, linestyle=":", linewidth=2.2, role="f"),
        Series(
            x,
            sx,
            label=rf"$S_f$, $n = {n}$, $k = {DEGREE}$",
            color=style.CURVE,
            linewidth=2.2,
            role="S_f",
        ),
    ]
    # n = 20: the polygon lies on S_f; drawn under it, it would vanish (a legend entry for
    # nothing visible), so its dashes and dots go over the curves
    ordered = [control, *curves] if n <= 10 else [*curves, control]
    top = Panel(
        [*ordered, knot_series(s, s)],
        xlabel="$x$",
        ylabel="$y$",
        xlim=(-0.02, 1.02),
        ylim=(-1.25, 1.25),
        xticks=X_TICKS,
        yticks=[-1, -0.5, 0, 0.5, 1],
        legend=True,
        legend_inside=True,
    )
    scale = max(valid, err)
    bottom = Panel(
        [
            Series(
                x,
                fx - sx,
                label=_("$f - S_f$ (maximum {err})", err=err),
                color=style.CURVE,
                linewidth=2.2,
                role="error",
                meta={"max": err},
            ),
            *band(x, valid, valid_label(valid), BOUND_COLOR, "--", "bound"),
            *band(x, printed, printed_label(printed), PRINTED_COLOR, ":", "printed_bound"),
        ],
        xlabel="$x$",
        ylabel=r"$f - S_f$",
        xlim=(-0.02, 1.02),
        ylim=(-1.15 * scale, 1.15 * scale),  # the bounds ±valid and a margin: no empty band
        xticks=X_TICKS,
        legend=True,
        legend_inside=True,
        legend_loc="above",  # the bounds cross the whole plot: no corner is free
    )
    return Graph([top, bottom], rows=2, size=(10.0, 7.6))


def slope_triangle(h, e, slope: float, color: str, factor: float):
    """A reference triangle of ``slope`` on log-log axes, one octave wide (h to 2h) at the
    middle of the ``h`` range: its vertical side rises by 2^slope. ``factor`` < 1 puts it that
    many times under the errors ``e`` (right angle bottom right), > 1 over them (top left).
    Returns the series (no legend entry) and the text (x, y, slope, ha) beside that side."""
    h0 = float(np.sqrt(h.min() * h.max())) / 1.4
    h1 = 2.0 * h0
    c = factor * float(np.exp(np.interp(np.log(h0), np.log(h[::-1]), np.log(e[::-1])))) / h0**slope
    lo, hi = c * h0**slope, c * h1**slope
    if factor < 1:
        x, y, side, ha = [h0, h1, h1, h0], [lo, lo, hi, lo], h1 * 1.08, "left"
    else:
        x, y, side, ha = [h0, h1, h0, h0], [lo, hi, hi, lo], h0 / 1.08, "right"
    tri = Series(np.array(x), np.array(y), color=color, linewidth=1.4, role="slope_triangle",
                 meta={"slope": slope})  # fmt: skip
    return tri, (side, float(np.sqrt(lo * hi)), number(slope), ha)


def convergence_graph(norm: str) -> Graph:
    """Errors of S_f and S_f' against h on log-log axes with fitted slopes (norm: linf or l2);
    for L∞ the two bounds, and below the ratio of the error to each bound."""
    runs = [approximation(n) for n in CONVERGENCE_N]
    h = np.array([s.mesh for s in runs])
    errs = [s.errors(f, df) for s in runs]
    e_f = np.array([e[norm] for e in errs])
    e_d = np.array([e[f"{norm}_derivative"] for e in errs])
    sym = r"\infty" if norm == "linf" else "2"

    def measured(y, name, color, role):
        slope = fitted_slope(h, y)
        return Series(
            h,
            y,
            label=_("{name}, slope {slope}", name=name, slope=fixed(slope, 2)),
            color=color,
            marker="o",
            linestyle="-",
            linewidth=2.2,
            role=role,
            meta={"n": CONVERGENCE_N, "slope": slope},
        )

    series = [
        measured(e_f, rf"$\|f - S_f\|_{sym}$", style.CURVE, "error_f"),
        measured(e_d, rf"$\|f' - S_f'\|_{sym}$", style.basis_color(2), "error_derivative"),
    ]
    title = rf"{F_TEX}, $k = {DEGREE}$, $n$ = " + ", ".join(map(str, CONVERGENCE_N))
    xlabel = _("mesh $h$")
    common = {"xlabel": xlabel, "xscale": "log", "legend": True, "legend_inside": True}
    if norm != "linf":
        triangles, texts = [], []
        for y, slope, color, factor in (
            (e_f, 2.0, style.CURVE, 1 / 3),  # under the error of S_f
            (e_d, 1.5, style.basis_color(2), 3.0),  # over that of S_f', clear of the other
        ):
            t, at = slope_triangle(h, y, slope, color, factor)
            triangles.append(t)
            texts.append(at)
        panel = Panel(series + triangles, ylabel=_("$L^2$ error"), yscale="log", title=title,
                      texts=texts, **common)  # fmt: skip
        return Graph([panel], size=(10.0, 5.6))
    valid = np.array([s.error_bound(F2_SUP) for s in runs])
    printed = np.array([s.printed_error_bound(F2_SUP) for s in runs])
    bound = Series(
        h, valid, label=valid_label(), color=style.BOUND, linestyle="-", linewidth=7.0,
        role="bound",
    )  # fmt: skip
    text = Series(
        h, printed, label=printed_label(), color=PRINTED_COLOR, linestyle=":", linewidth=2.2,
        role="printed_bound",
    )  # fmt: skip
    # the axes end at the decade under the data and a little over it (no empty decades); the
    # lines cross the plot diagonally and leave no corner for four entries, two of them
    # fractions: the legend goes over the plot in two columns, the bounds in its first row (the
    # valid one over the error it bounds), the measured errors in its second
    top = Panel(
        [bound, series[0], text, series[1]],
        ylabel=_("$L^\\infty$ error"),
        yscale="log",
        ylim=(10.0 ** np.floor(np.log10(printed.min())), 3.0 * max(e_d.max(), valid.max())),
        title=title,
        legend_loc="above",
        legend_columns=2,
        **common,
    )
    ratios = Panel(
        [
            Series(
                h[[0, -1]],
                [1.0, 1.0],
                label=_("ratio 1: the bound is reached"),
                color=style.GUIDE,
                linewidth=1.6,
                role="one",
                steps=False,  # a line at 1, not a piecewise constant with jump dots
            ),
            Series(
                h,
                e_f / valid,
                label=_("error / valid bound"),
                color=BOUND_COLOR,
                marker="o",
                linestyle="-",
                linewidth=2.2,
                role="ratio_valid",
            ),
            Series(
                h,
                e_f / printed,
                label=_("error / text’s bound"),
                color=PRINTED_COLOR,
                marker="o",
                linestyle=":",
                linewidth=2.2,
                role="ratio_printed",
            ),
        ],  # fmt: skip
        ylabel=r"$\|f - S_f\|_\infty$ / " + _("bound"),
        ylim=(0.85, 3.15),  # the ratios, 0.948 to 3.00, and a margin: 0 would add an empty band
        yticks=[1, 1.5, 2, 2.5, 3],
        legend_loc="center right",  # between the ratios near 1 and those near 3: nothing there
        **common,
    )
    return Graph([top, ratios], rows=2, size=(10.0, 8.6))


@figure(
    N_("Cubic spline approximation S_f of f(x) = cos(2πx), n = 10"),
    N_(
        "S_f = Σ f(t_i*) B_{i,3}, t_i* the mean of 3 knots, for f(x) = cos(2πx) on [0, 1] "
        "(dotted). Its error 0.127 stays under the valid bound (k+1)h²‖f″‖∞/24 = 0.134 (for "
        "k ≥ 2; h²‖f″‖∞/6 for k = 3; below, dashed) but not under the text’s h²‖f″‖∞/(2k²) = "
        "0.0448 (dotted), which holds for k ≤ 2 and fails for k ≥ 3: here it is 2.84 times too "
        "small, and 3 times for f = x², which attains the valid bound with error exactly h²/3 "
        "for n ≥ 7."
    ),
    Source(SRC, "11"),
)
def fig_11():
    return approximation_graph(10)


@figure(
    N_("Cubic spline approximation S_f of f(x) = cos(2πx), n = 20"),
    N_(
        "Doubling n to 20 for f(x) = cos(2πx) cuts the mesh h from 1/7 to 1/17 and the error "
        "from 0.127 to 0.0226, close to the factor (17/7)² ≈ 5.9 of an h² method; the error is "
        "again under the valid bound 0.0228 (k ≥ 2) and above the text’s 0.00759, which fails "
        "for k ≥ 3."
    ),
    Source(SRC, "12"),
)
def fig_12():
    return approximation_graph(20)


@figure(
    N_("Derivatives f′ and S_f′ of f(x) = cos(2πx) and its cubic approximation, n = 20"),
    N_(
        "S_f′ from the text’s formula Σ k (f(t_i*) − f(t_{i−1}*))/(t_{i+k} − t_i) B_{i,k−1}: "
        "a quadratic spline close to f′ = −2π sin(2πx) inside, with its largest error 0.387 at "
        "the clamped ends, where it shrinks only like h."
    ),
    Source(SRC, "13"),
)
def fig_13():
    s = approximation(20)
    x = span_samples(s.knots, 32)
    d, ds = df(x), s.derivative(x)
    top = Panel(
        [
            Series(
                x,
                d,
                label=r"$f'(x) = -2\pi \sin 2\pi x$",
                color=style.SUM,
                linestyle=":",
                linewidth=2.2,
                role="f'",
            ),
            Series(
                x,
                ds,
                label=r"$S_f'$, $n = 20$, $k = 3$",
                color=style.CURVE,
                linewidth=2.2,
                role="S_f'",
            ),
            knot_series(s, s.derivative),
        ],
        xlabel="$x$",
        ylabel=r"$f'$, $S_f'$",
        xlim=(-0.02, 1.02),
        ylim=(-7.5, 7.5),
        xticks=X_TICKS,
        yticks=[-6, -3, 0, 3, 6],
        legend=True,
        legend_inside=True,
    )
    err = d - ds
    m = float(np.abs(err).max())
    bottom = Panel(
        [
            Series(
                x,
                err,
                label=_("$f' - S_f'$ (maximum {err})", err=m),
                color=style.CURVE,
                linewidth=2.2,
                role="error",
                meta={"max": m},
            )
        ],
        xlabel="$x$",
        ylabel=r"$f' - S_f'$",
        xlim=(-0.02, 1.02),
        ylim=(-1.15 * m, 1.15 * m),  # no band over the data: the legend goes in the middle,
        xticks=X_TICKS,  # over the small inner error, between the two end peaks
        legend=True,
        legend_inside=True,
        legend_loc="upper center",
    )
    return Graph([top, bottom], rows=2, size=(10.0, 7.0))


@figure(
    N_("L∞ error of S_f and S_f′ against the mesh h"),
    N_(
        "For f(x) = cos(2πx) and k = 3 the error of S_f falls like h² (slope 1.99) and that of "
        "S_f′ like h (slope 1.00: its boundary layer at the clamped ends). The valid bound "
        "(k+1)h²‖f″‖∞/24 (k ≥ 2) holds: the error is 0.948 to 1.00 of it (below), the bound is "
        "sharp. The text’s h²‖f″‖∞/(2k²), true for k ≤ 2, is below the measured error for "
        "every h: it fails for k = 3, by a factor 2.84 to 3.00 here, 3 for f = x²."
    ),
    Source(SRC, "14"),
)
def fig_14():
    return convergence_graph("linf")


@figure(
    N_("L2 error of S_f and S_f′ against the mesh h"),
    N_(
        "In the mean square, for f(x) = cos(2πx), S_f converges like h² (slope 1.93) and S_f′ "
        "like h^1.5 (slope 1.56): the derivative’s O(h) error lives only in a boundary layer of "
        "width about h."
    ),
    Source(SRC, "15"),
)
def fig_15():
    return convergence_graph("l2")


if __name__ == "__main__":
    from bsviz.app.cli import run_lesson_main

    run_lesson_main(__file__)
