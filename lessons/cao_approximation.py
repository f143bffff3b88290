"""Cao, « Courbes pour la CAO » : approximation par B-splines (FIG. 11–15).

The spline approximation S_f = Σ f(t_i*) B_{i,k} of f(x) = cos(2πx) on uniform clamped knots
(:func:`bsviz.geometry.fit.spline_approximation`), its derivative, and its error against the
mesh h next to the text's bound, which is false for k = 3. FIG. 1–10 are the lesson
``cao_courbes``.
Run on its own: ``python lessons/cao_approximation.py --out DIR``.
"""

from __future__ import annotations

import numpy as np

from bsviz.figures import Graph, Panel, Series, Source, figure, style
from bsviz.geometry.fit import spline_approximation
from bsviz.geometry.knots import span_samples

SRC = "cao"


F_NAME = "f(x) = cos(2πx)"
F_TEX = r"$f(x) = \cos 2\pi x$"
F2_SUP = 4 * np.pi**2  # ‖f''‖∞ on [0, 1]
DEGREE = 3
CONVERGENCE_N = [10, 20, 40, 80, 160, 320]  # n ≥ 7: the uniform-knot formulas hold


def f(x):
    return np.cos(2 * np.pi * x)


def df(x):
    return -2 * np.pi * np.sin(2 * np.pi * x)


def approximation(n: int):
    return spline_approximation(f, degree=DEGREE, n=n, interval=(0.0, 1.0))


def fitted_slope(h, e) -> float:
    """Least-squares slope of log e against log h."""
    return float(np.polyfit(np.log(h), np.log(e), 1)[0])


def approximation_graph(n: int) -> Graph:
    """f (dotted), S_f (navy), the points (t_i*, f(t_i*)) and below them f − S_f with bounds."""
    s = approximation(n)
    x = span_samples(s.knots, 32)
    fx, sx = f(x), s(x)
    err = float(np.abs(fx - sx).max())
    valid, printed = s.error_bound(F2_SUP), s.printed_error_bound(F2_SUP)
    knots = [float(v) for v in np.unique(s.knots)]
    top = Panel(
        [
            Series(
                s.greville,
                s.coefficients,
                label=r"$(t_i^*, f(t_i^*))$",
                color=style.CONTROL,
                marker="o",
                linestyle="--",
                linewidth=1.0,
                role="control",
            ),
            Series(x, fx, label=F_TEX, color=style.SUM, linestyle=":", linewidth=2.2, role="f"),
            Series(
                x,
                sx,
                label=rf"$S_f$, $n = {n}$, $k = {DEGREE}$",
                color=style.CURVE,
                linewidth=2.2,
                role="S_f",
            ),
        ],
        xlabel="$x$",
        ylabel="$y$",
        xlim=(-0.02, 1.02),
        ylim=(-1.25, 1.25),
        xticks=[0, 0.2, 0.4, 0.6, 0.8, 1.0],
        yticks=[-1, -0.5, 0, 0.5, 1],
        legend=True,
        knots=knots,
    )
    scale = 1.35 * max(valid, err)
    bottom = Panel(
        [
            Series(
                x,
                fx - sx,
                label=rf"$f - S_f$ (max {err:.3g})",
                color=style.CURVE,
                linewidth=2.0,
                role="error",
            ),
            *[
                Series(
                    x[[0, -1]],
                    [sgn * valid] * 2,
                    color=style.SUM,
                    linestyle="--",
                    linewidth=1.4,
                    label=(
                        rf"valid bound $\frac{{k+1}}{{24}}h^2\|f''\|_\infty$ = {valid:.3g}"
                        if sgn > 0
                        else None
                    ),
                    role="bound",
                    meta={"bound": valid},
                )
                for sgn in (1, -1)
            ],
            *[
                Series(
                    x[[0, -1]],
                    [sgn * printed] * 2,
                    color=style.basis_color(1),
                    linestyle=":",
                    linewidth=1.8,
                    label=(
                        rf"text's bound $\frac{{h^2}}{{2k^2}}\|f''\|_\infty$ = {printed:.3g}"
                        " (false)"
                        if sgn > 0
                        else None
                    ),
                    role="printed_bound",
                    meta={"bound": printed},
                )
                for sgn in (1, -1)
            ],
        ],
        xlabel="$x$",
        ylabel=r"$f - S_f$",
        xlim=(-0.02, 1.02),
        ylim=(-scale, scale),
        xticks=[0, 0.2, 0.4, 0.6, 0.8, 1.0],
        legend=True,
        knots=knots,
    )
    return Graph([top, bottom], rows=2, size=(10.0, 7.0))


def convergence_graph(norm: str) -> Graph:
    """Errors of S_f and S_f' against h on log-log axes with fitted slopes (norm: linf or l2)."""
    runs = [approximation(n) for n in CONVERGENCE_N]
    h = np.array([s.mesh for s in runs])
    errs = [s.errors(f, df) for s in runs]
    e_f = np.array([e[norm] for e in errs])
    e_d = np.array([e[f"{norm}_derivative"] for e in errs])
    sym = r"\infty" if norm == "linf" else "2"
    series = [
        Series(
            h,
            e_f,
            label=rf"$\|f - S_f\|_{sym}$, slope {fitted_slope(h, e_f):.2f}",
            color=style.CURVE,
            marker="o",
            linestyle="-",
            role="error_f",
            meta={"n": CONVERGENCE_N, "slope": fitted_slope(h, e_f)},
        ),
        Series(
            h,
            e_d,
            label=rf"$\|f' - S_f'\|_{sym}$, slope {fitted_slope(h, e_d):.2f}",
            color=style.basis_color(2),
            marker="o",
            linestyle="-",
            role="error_derivative",
            meta={"n": CONVERGENCE_N, "slope": fitted_slope(h, e_d)},
        ),
    ]
    if norm == "linf":
        valid = np.array([s.error_bound(F2_SUP) for s in runs])
        printed = np.array([s.printed_error_bound(F2_SUP) for s in runs])
        bound = Series(
            h,
            valid,
            label=r"valid bound $\frac{k+1}{24}h^2\|f''\|_\infty$",
            color=style.BOUND,
            linestyle="-",
            linewidth=6.0,
            role="bound",
        )
        text = Series(
            h,
            printed,
            label=r"text's bound $\frac{h^2}{2k^2}\|f''\|_\infty$ (false)",
            color=style.basis_color(1),
            linestyle=":",
            linewidth=2.2,
            role="printed_bound",
        )
        series = [bound, *series, text]
    panel = Panel(
        series,
        xlabel="mesh $h$",
        ylabel=r"$L^\infty$ error" if norm == "linf" else r"$L^2$ error",
        xscale="log",
        yscale="log",
        legend=True,
        title=(rf"{F_TEX}, $k = {DEGREE}$, $n$ = " + ", ".join(map(str, CONVERGENCE_N))),
    )
    return Graph([panel], size=(10.0, 5.6))


@figure(
    "Cubic spline approximation S_f of f(x) = cos(2πx), n = 10",
    f"S_f = Σ f(t_i*) B_{{i,3}}, t_i* the mean of 3 knots, for {F_NAME} on [0, 1] (dotted). Its "
    "error 0.127 stays under the valid bound (k+1)h²‖f''‖∞/24 = 0.134 (below, dashed) but not "
    "under the text's h²‖f''‖∞/(2k²) = 0.045 (dotted): for k = 3 the printed bound is false, 3 "
    "times too small; f = x² attains the valid one, with error exactly h²/3 for n ≥ 7.",
    Source(SRC, "11"),
)
def fig_11():
    return approximation_graph(10)


@figure(
    "Cubic spline approximation S_f of f(x) = cos(2πx), n = 20",
    f"Doubling n to 20 for {F_NAME} cuts the mesh h from 1/7 to 1/17 and "
    "the error from 0.127 to 0.0226, close to the factor (17/7)² ≈ 5.9 of an h² method; the "
    "error is again under the valid bound and above the text's.",
    Source(SRC, "12"),
)
def fig_12():
    return approximation_graph(20)


@figure(
    "Derivatives f' and S_f' of f(x) = cos(2πx) and its cubic approximation, n = 20",
    "S_f' from the text's formula Σ k (f(t_i*) − f(t_{i−1}*))/(t_{i+k} − t_i) B_{i,k−1}: "
    "a quadratic spline close to f' = −2π sin(2πx) inside, with its largest error at the "
    "clamped ends, where it shrinks only like h.",
    Source(SRC, "13"),
)
def fig_13():
    s = approximation(20)
    x = span_samples(s.knots, 32)
    d, ds = df(x), s.derivative(x)
    knots = [float(v) for v in np.unique(s.knots)]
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
        ],
        xlabel="$x$",
        ylabel="$y$",
        xlim=(-0.02, 1.02),
        ylim=(-7.5, 7.5),
        xticks=[0, 0.2, 0.4, 0.6, 0.8, 1.0],
        yticks=[-6, -3, 0, 3, 6],
        legend=True,
        knots=knots,
    )
    err = d - ds
    m = float(np.abs(err).max())
    bottom = Panel(
        [
            Series(
                x,
                err,
                label=rf"$f' - S_f'$ (max {m:.3g})",
                color=style.CURVE,
                linewidth=2.0,
                role="error",
            )
        ],
        xlabel="$x$",
        ylabel=r"$f' - S_f'$",
        xlim=(-0.02, 1.02),
        ylim=(-1.2 * m, 1.2 * m),
        xticks=[0, 0.2, 0.4, 0.6, 0.8, 1.0],
        legend=True,
        knots=knots,
    )
    return Graph([top, bottom], rows=2, size=(10.0, 7.0))


@figure(
    "L∞ error of S_f and S_f' against the mesh h",
    f"For {F_NAME} and k = 3 the error of S_f falls like h² and that of S_f' like h "
    "(its boundary layer at the clamped ends). The valid bound (k+1)h²‖f''‖∞/24 holds; the "
    "text's h²‖f''‖∞/(2k²) is below the measured error for every h: false for k = 3, by a "
    "factor 3 for f = x².",
    Source(SRC, "14"),
)
def fig_14():
    return convergence_graph("linf")


@figure(
    "L2 error of S_f and S_f' against the mesh h",
    f"In the mean square, for {F_NAME}, S_f converges like h² and S_f' like h^1.5: the "
    "derivative's O(h) error lives only in a boundary layer of width about h.",
    Source(SRC, "15"),
)
def fig_15():
    return convergence_graph("l2")


if __name__ == "__main__":
    from bsviz.app.cli import run_lesson_main

    run_lesson_main(__file__)
