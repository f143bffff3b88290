"""Cao’s approximation S_f as the mesh h is refined (FIG. 11, 12), its derivative (FIG. 13) and
its L∞ convergence against h (FIG. 14, one mesh a step on the log-log graph).

f(x) = cos(2πx), the function of the lesson ``cao_approximation``; k = 3. The refinement walk
draws f and S_f for one n a step (earlier n faint) and states the measured error beside the valid
bound (k+1)h²‖f″‖∞/24 (k ≥ 2) and the text’s h²‖f″‖∞/(2k²), which fails for k = 3. The derivative
walk (FIG. 13, n = 20) builds S_f' by the text’s formula S_f' = Σ k (f(t_i*) − f(t_{i−1}*))/(t_{i+k}
− t_i) B_{i,k−1}: its coefficients are the slopes of the legs of S_f’s control polygon. Narrated
in the document’s French by default (catalogue ``cao``), numbers with the decimal comma.
"""

from __future__ import annotations

import numpy as np

from bsviz.figures import style
from bsviz.figures.description import FigureSpec, Graph, Panel, Series, Walk
from bsviz.figures.i18n import Texts, fixed, number, speaking
from bsviz.figures.walks import fraction_text, graph_frames, held, walk_for
from bsviz.geometry.fit import spline_approximation
from bsviz.geometry.knots import span_samples

DEGREE = 3
STEPS_N = [10, 20, 40, 80]  # n ≥ 7, as the lesson’s convergence figures
F2_SUP = 4 * np.pi**2  # ‖f''‖∞ of cos(2πx) on [0, 1]
_ = Texts("cao")


def f(x):
    """cos(2πx), the lesson’s function."""
    return np.cos(2 * np.pi * x)


def refinement(n: int):
    """(S_f, x, measured max |f − S_f|, valid bound, the text’s bound) for n functions."""
    s = spline_approximation(f, degree=DEGREE, n=n, interval=(0.0, 1.0))
    x = span_samples(s.knots, 32)
    err = float(np.abs(f(x) - s(x)).max())
    return s, x, err, s.error_bound(F2_SUP), s.printed_error_bound(F2_SUP)


@walk_for("cao-11", "cao-12")
def approximation_walk(spec: FigureSpec) -> Walk:
    """n = 10, 20, 40, 80: S_f closes on f, the error falls as h² (ratio ≈ 4 a halving); Cao’s
    bound ‖f − S_f‖∞ ≤ h²‖f''‖∞/(2k²) against the valid (k+1)h²‖f''‖∞/24."""
    with speaking(spec.source.document):
        return _approximation_walk()


def _approximation_walk() -> Walk:
    fine = np.linspace(0.0, 1.0, 401)
    top = [Series(fine, f(fine), label=r"$f(x) = \cos 2\pi x$", color=style.SUM,
                  linestyle=":", linewidth=2.2, role="f")]  # fmt: skip
    bottom = []
    step_of_top, step_of_bottom = [0], []
    narration, titles, previous = [], [], None
    for step, n in enumerate(STEPS_N, start=1):
        s, x, err, valid, printed = refinement(n)
        color = style.basis_color(step - 1)
        top.append(Series(x, s(x), label=rf"$S_f$, $n = {n}$", color=color, role="S_f"))
        bottom.append(Series(x, np.abs(f(x) - s(x)), label=rf"$|f - S_f|$, $n = {n}$",
                             color=color, role="error"))  # fmt: skip
        # the valid bound of this n: the error’s maximum reaches it (the bound is sharp)
        bound = _("valid bound (k ≥ 2), $n = {n}$", n=n)  # the French legend said (k ≥ 2)
        bottom.append(Series(x[[0, -1]], [valid, valid], label=bound, color=color,
                             linestyle="--", linewidth=1.4, role="bound"))  # fmt: skip
        step_of_top.append(step)
        step_of_bottom += [step, step]
        h = fraction_text(s.mesh)
        # four digits: the error is 0.95 to 1.00 of the valid bound, 0,00111 ≤ 0,00111 at three
        values = {"n": n, "h": h, "err": number(err, 4), "valid": number(valid, 4),
                  "printed": printed}  # fmt: skip
        if err > printed:
            text = _(
                "n = {n}, h = {h}: max |f − S_f| = {err} ≤ (k+1)h²‖f″‖∞/24 = {valid} (k ≥ 2); "
                "the text’s h²‖f″‖∞/(2k²) = {printed} is exceeded",
                **values,
            )
        else:
            text = _(
                "n = {n}, h = {h}: max |f − S_f| = {err} ≤ (k+1)h²‖f″‖∞/24 = {valid} (k ≥ 2); "
                "the text’s h²‖f″‖∞/(2k²) = {printed} holds",
                **values,
            )
        if previous is not None:
            text += _("; the error fell {ratio}×", ratio=fixed(previous / err, 2))
        narration.append(text)
        titles.append(refinement_title(values, err > printed, previous and previous / err))
        previous = err
    graph = Graph(
        [
            Panel(
                top,
                xlabel="$x$",
                ylabel="$y$",
                ylim=(-1.25, 1.25),
                legend=True,
                legend_inside=True,
                legend_loc="upper center",
            ),  # fmt: skip
            # |f − S_f| vanishes where S_f crosses f: the log axis stops at 10⁻⁶, not at 10⁻¹⁶
            Panel(
                bottom,
                xlabel="$x$",
                ylabel=r"$|f - S_f|$",
                yscale="log",
                ylim=(1e-6, 1.0),
                legend=True,
                legend_inside=True,
                legend_loc="lower center",  # under the dips at x = 1/4, 3/4: nothing there
            ),  # fmt: skip
        ],
        rows=2,
        size=(10.0, 7.0),
    )
    frames = graph_frames(graph, step_of_top + step_of_bottom, len(STEPS_N))
    results = [[rf"$S_f$, $n = {n}$"] for n in STEPS_N]
    return Walk(frames[-1], [], narration, frames=frames, results=results, titles=titles,
                step_title=_("Step {s}/{count}: {text}"))  # fmt: skip


def refinement_title(values: dict, exceeded: bool, fall: float | None) -> str:
    """The frame title of one n of FIG. 11's walk, shorter than its narration and broken only
    between its clauses: n and h (and the error's fall), the measured error against the valid
    bound (k+1)h²‖f″‖∞/24 as one unbroken formula, and whether the text's bound holds (the
    titles broke « ‖f − S_f‖∞ = 0,02256 | ≤ (k+1)… » and « la majoration | du texte »)."""
    formula = held("‖f − S_f‖∞ = {err} ≤ (k+1)h²‖f″‖∞/24 = {valid}".format(**values))
    if fall is None:
        head = _("n = {n}, h = {h}", **values)
    else:
        head = _("n = {n}, h = {h}, the error fell {ratio}×", ratio=fixed(fall, 2), **values)
    if exceeded:
        tail = held(_("the text’s bound, {printed}, is exceeded", **values))
    else:
        tail = held(_("the text’s bound, {printed}, holds", **values))
    return _("{head}: {formula}; {tail}", head=head, formula=formula, tail=tail)


DERIVATIVE_N = 20  # FIG. 13's n


def derivative_coefficients(s) -> tuple[np.ndarray, np.ndarray]:
    """(abscissae, values) of the control polygon of S_f' (Cao, the derivative formula).

    The values are the text’s k (f(t_i*) − f(t_{i−1}*))/(t_{i+k} − t_i), i = 1..n − 1, written as
    the slopes (f(t_i*) − f(t_{i−1}*))/(t_i* − t_{i−1}*) of the legs of S_f’s control polygon:
    the same numbers, since t_i* − t_{i−1}* = (t_{i+k} − t_i)/k. Each sits at the mean of the
    k − 1 knots t_{i+1} … t_{i+k−1}, the t_i* of the degree k − 1 (so the polygon is drawn in the
    plane of S_f' as that of S_f is in the plane of f).
    """
    T, k = s.knots, s.degree
    slopes = np.diff(s.coefficients) / np.diff(s.greville)
    i = np.arange(1, s.coefficients.size)
    at = np.array([T[j + 1 : j + k].mean() for j in i])
    return at, slopes


@walk_for("cao-13")
def derivative_walk(spec: FigureSpec) -> Walk:
    """FIG. 13 built step by step for n = 20: S_f and its control polygon, the slopes of its
    legs (the coefficients of the text’s S_f' = Σ k (f(t_i*) − f(t_{i−1}*))/(t_{i+k} − t_i)
    B_{i,k−1}), the quadratic spline S_f' against f', and the error f' − S_f', largest at the
    clamped ends where S_f'(a) is the slope of the first leg."""
    with speaking(spec.source.document):
        return _derivative_walk()


def df(x):
    """f'(x) = −2π sin(2πx)."""
    return -2 * np.pi * np.sin(2 * np.pi * x)


def _derivative_walk() -> Walk:
    n = DERIVATIVE_N
    s = spline_approximation(f, degree=DEGREE, n=n, interval=(0.0, 1.0))
    k, h = s.degree, s.mesh
    x = span_samples(s.knots, 32)
    at, slopes = derivative_coefficients(s)
    ds = s.derivative(x)
    err = df(x) - ds
    worst = float(np.abs(err).max())
    quarter = 0.25
    ends = np.array([0.0, 1.0])

    polygon = _("control polygon $(t_i^*, f(t_i^*))$")
    slope_label = _("slopes of its legs: control polygon of $S_f'$")
    s_label = rf"$S_f'$, $n = {n}$, $k = {k}$"
    err_label = _("$f' - S_f'$ (maximum {err})", err=worst)
    f_series = Series(x, f(x), label=r"$f(x) = \cos 2\pi x$", color=style.SUM, linestyle=":",
                      linewidth=2.2, role="f")  # fmt: skip
    df_series = Series(x, df(x), label=r"$f'(x) = -2\pi \sin 2\pi x$", color=style.SUM,
                       linestyle=":", linewidth=2.2, role="f'")  # fmt: skip
    control = Series(s.greville, s.coefficients, label=polygon, color=style.CONTROL, marker="o",
                     linestyle="--", linewidth=1.2, role="control")  # fmt: skip
    # step 2 reads the slopes off the polygon’s legs: the polygon again, strong, over faint S_f
    again = Series(s.greville, s.coefficients, color=style.CONTROL, marker="o", linestyle="--",
                   linewidth=1.2, role="control_legs")  # fmt: skip
    s_f = Series(x, s(x), label=rf"$S_f$, $n = {n}$, $k = {k}$", color=style.CURVE,
                 linewidth=2.2, role="S_f")  # fmt: skip
    legs = Series(at, slopes, label=slope_label, color=style.CONTROL, marker="o",
                  linestyle="--", linewidth=1.2, role="derivative_control")  # fmt: skip
    s_df = Series(x, ds, label=s_label, color=style.CURVE, linewidth=2.2, role="S_f'")
    error = Series(x, err, label=err_label, color=style.CURVE, linewidth=2.2, role="error",
                   meta={"max": worst})  # fmt: skip
    end_marks = Series(ends, df(ends) - s.derivative(ends), color=style.RESULT, marker="o",
                       linestyle="none", linewidth=2.0, role="end_error")  # fmt: skip
    common = {"xlabel": "$x$", "xlim": (-0.02, 1.02), "xticks": [0, 0.2, 0.4, 0.6, 0.8, 1.0],
              "legend": True, "legend_inside": True}  # fmt: skip
    top = Panel([f_series, control, s_f, again], ylabel="$y$", ylim=(-1.25, 1.25),
                yticks=[-1, -0.5, 0, 0.5, 1], legend_loc="upper center", **common)  # fmt: skip
    derivative = Panel([df_series, legs, s_df], ylabel=r"$f'$, $S_f'$", ylim=(-7.5, 7.5),
                       yticks=[-6, -3, 0, 3, 6], legend_loc="upper left", **common)  # fmt: skip
    # as FIG. 13: no band over the data, the legend between the two end peaks
    bottom = Panel([error, end_marks], ylabel=r"$f' - S_f'$", ylim=(-1.15 * worst, 1.15 * worst),
                   legend_loc="upper center", **common)  # fmt: skip
    size = (10.0, 7.4)
    first = graph_frames(Graph([top, derivative], rows=2, size=size), [0, 1, 1, 2, 0, 2, 3], 3)
    # the last step is FIG. 13 itself: f' and S_f' over the error (S_f has done its part)
    last = graph_frames(Graph([derivative, bottom], rows=2, size=size), [0, 3, 0, 4, 4], 4)[-1]

    values = {"n": n, "h": fraction_text(h), "k": k}
    narration = [
        _(
            "S_f = Σ f(tᵢ*) Bᵢ,₃, n = {n}, h = {h}: its control polygon joins the points "
            "(tᵢ*, f(tᵢ*)), tᵢ* the mean of k = {k} knots; below, f′ = −2π sin 2πx, which "
            "S_f′ is to approach",
            **values,
        ),
        _(
            "The coefficients of S_f′: k (f(tᵢ*) − f(tᵢ₋₁*))/(tᵢ₊ₖ − tᵢ) = (f(tᵢ*) − f(tᵢ₋₁*))/"
            "(tᵢ* − tᵢ₋₁*), the slope of leg i of the polygon, since tᵢ* − tᵢ₋₁* = (tᵢ₊ₖ − tᵢ)/k; "
            "placed at (tᵢ₊₁ + tᵢ₊₂)/2: from {first} (i = 1) to {last} (i = {i})",
            first=float(slopes[0]),
            last=float(slopes[-1]),
            i=n - 1,
        ),  # fmt: skip
        _(
            "S_f′ = Σ (those slopes) Bᵢ,₂: a quadratic spline, degree k − 1, on the same "
            "knots; it follows f′ closely inside: at x = 1/4, S_f′ = {value} against "
            "f′ = −2π = {exact}",
            value=float(s.derivative(np.array([quarter]))[0]),
            exact=float(df(quarter)),
        ),  # fmt: skip
        _(
            "|f′ − S_f′| is largest at the clamped ends, {err} at x = 0 and 1: S_f′(0) = {start} "
            "is the slope of the first leg, from t₀* = 0 to t₁* = h/3, close to f′(h/6), not to "
            "f′(0) = 0; so the error ≈ |f″(0)| h/6 = {estimate} falls only like h (FIG. 14)",
            err=worst,
            start=float(slopes[0]),
            estimate=float(F2_SUP * h / 6),
        ),  # fmt: skip
    ]
    # the frames' titles: what each step adds, in two lines broken between clauses, without
    # the narration's indexed formulas (four lines of tᵢ₋₁* and Bᵢ,₃ at subscript size)
    legs_slopes = held(_("the slopes of the polygon’s legs"))
    titles = [
        _("S_f for n = {n}, h = {h}, and its control polygon; below, f′ = −2π sin 2πx, which "
          "S_f′ is to approach", **values),
        _("The coefficients of S_f′: {slopes}, from {first} (i = 1) to {last} (i = {i})",
          slopes=legs_slopes, first=float(slopes[0]), last=float(slopes[-1]), i=n - 1),
        _("S_f′, a quadratic spline on the same knots, follows f′ closely: at x = 1/4, "
          "S_f′ = {value} against f′ = −2π = {exact}",
          value=float(s.derivative(np.array([quarter]))[0]), exact=float(df(quarter))),
        _("|f′ − S_f′| is largest at the clamped ends, {err} at x = 0 and 1: it falls only "
          "like h (FIG. 14)", err=worst),
    ]  # fmt: skip
    results = [[polygon], [slope_label], [s_label], [err_label]]
    return Walk(last, [], narration, frames=[*first, last], results=results, titles=titles,
                step_title=_("Step {s}/{count}: {text}"))  # fmt: skip


@walk_for("cao-14")
def convergence_walk(spec: FigureSpec) -> Walk:
    """FIG. 14 one mesh a step: n = 10 … 320, each adding its h's L∞ errors of S_f and S_f′, the
    valid bound (k+1)h²‖f″‖∞/24 (k ≥ 2), the text's h²‖f″‖∞/(2k²) and their ratios to the
    log-log graph; the narration states them, and from the second step the errors' fall from
    the previous h and the least-squares slopes of log e against log h so far (h² and h)."""
    with speaking(spec.source.document):
        return _convergence_walk(spec.make())


# the legend names of the measured errors (the figure's labels add the slope to them)
ERROR_NAMES = {"error_f": r"$\|f - S_f\|_\infty$", "error_derivative": r"$\|f' - S_f'\|_\infty$"}


def slope_so_far(h, e) -> float:
    """Least-squares slope of log e against log h: the order p of e ≈ C hᵖ (FIG. 14's slopes)."""
    return float(np.polyfit(np.log(h), np.log(e), 1)[0])


def _autoscaled(x, margin: float = 0.05) -> tuple[float, float]:
    """The x range matplotlib gives log axes over ``x`` (a 5 % margin in log x): the earlier
    frames keep the last one's axes, so the points do not move as the later ones come."""
    a, b = np.log10(min(x)), np.log10(max(x))
    return 10.0 ** (a - margin * (b - a)), 10.0 ** (b + margin * (b - a))


def _convergence_walk(figure: Graph) -> Walk:
    import copy

    top, ratios = figure.panels
    by_role = {s.role: s for p in figure.panels for s in p.series}
    h = np.asarray(by_role["error_f"].x)
    ns = list(by_role["error_f"].meta["n"])
    e_f, e_d = by_role["error_f"].y, by_role["error_derivative"].y
    valid, printed = by_role["bound"].y, by_role["printed_bound"].y
    count = len(h)
    xlim = _autoscaled(h)
    frames, narration, titles = [], [], []
    for s in range(1, count + 1):
        g = copy.copy(figure)
        g.panels = []
        for k, panel in enumerate(figure.panels):
            p = copy.copy(panel)
            p.series, new = [], []
            for series in panel.series:
                if series.role == "one":  # the line at ratio 1: background, whole
                    p.series.append(series)
                    continue
                kept = copy.copy(series)
                kept.x, kept.y = np.asarray(series.x)[:s], np.asarray(series.y)[:s]
                if series.role in ERROR_NAMES:
                    name = ERROR_NAMES[series.role]
                    kept.label = name if s == 1 else _(
                        "{name}, slope {slope}", name=name,
                        slope=fixed(slope_so_far(kept.x, kept.y), 2),
                    )  # fmt: skip
                p.series.append(kept)
                # this h's point, and the leg from the previous one, highlighted over it
                lit = copy.copy(kept)
                lit.x, lit.y = kept.x[max(0, s - 2) :], kept.y[max(0, s - 2) :]
                lit.label, lit.role = None, "new_" + series.role
                lit.linewidth = (series.linewidth or 2.0) * (1.0 if series.role == "bound" else 1.6)
                if s == 1:  # a single point: a line of one point would not show
                    lit.marker = "o"
                new.append(lit)
            p.series += new
            if p.title and "$n$ = " in p.title:  # the meshes computed so far, not all six
                p.title = p.title.split("$n$ = ")[0] + "$n$ = " + ", ".join(map(str, ns[:s]))
            if s < count:  # the last frame is the figure's, its axes autoscaled to these
                # the ratio panel's limits a hair wider: the panels keep their own x labels,
                # as the figure's do (equal limits would make the renderer share the x axis)
                p.xlim = xlim if k == 0 else (xlim[0], xlim[1] * (1 + 1e-9))
            g.panels.append(p)
        frames.append(g)
        values = {
            "n": ns[s - 1], "h": fraction_text(h[s - 1]), "ef": number(e_f[s - 1], 3),
            "ed": number(e_d[s - 1], 3), "valid": number(valid[s - 1], 3),
            "rv": fixed(e_f[s - 1] / valid[s - 1], 3), "printed": number(printed[s - 1], 3),
            "rp": fixed(e_f[s - 1] / printed[s - 1], 2),
        }  # fmt: skip
        if e_f[s - 1] > printed[s - 1]:
            text = _(
                "n = {n}, h = {h}: ‖f − S_f‖∞ = {ef}, ‖f′ − S_f′‖∞ = {ed}; valid bound "
                "(k+1)h²‖f″‖∞/24 = {valid} (error / bound {rv}); the text’s "
                "h²‖f″‖∞/(2k²) = {printed} is exceeded {rp}×",
                **values,
            )
        else:
            text = _(
                "n = {n}, h = {h}: ‖f − S_f‖∞ = {ef}, ‖f′ − S_f′‖∞ = {ed}; valid bound "
                "(k+1)h²‖f″‖∞/24 = {valid} (error / bound {rv}); the text’s "
                "h²‖f″‖∞/(2k²) = {printed} holds",
                **values,
            )
        if s > 1:
            text += _(
                "; from h = {previous} the errors fell {qf}× and {qd}×: slopes so far {sf} "
                "(S_f) and {sd} (S_f′)",
                previous=fraction_text(h[s - 2]),
                qf=fixed(e_f[s - 2] / e_f[s - 1], 2),
                qd=fixed(e_d[s - 2] / e_d[s - 1], 2),
                sf=fixed(slope_so_far(h[:s], e_f[:s]), 2),
                sd=fixed(slope_so_far(h[:s], e_d[:s]), 2),
            )
        narration.append(text)
        # the frame's title: what this step adds to the graph; the narration keeps the rest
        title = _("n = {n}, h = {h}: ‖f − S_f‖∞ = {ef}, {rp}× the text’s bound", **values)
        if s > 1:
            title += _("; slopes so far {sf} and {sd}",
                       sf=fixed(slope_so_far(h[:s], e_f[:s]), 2),
                       sd=fixed(slope_so_far(h[:s], e_d[:s]), 2))  # fmt: skip
        titles.append(title)
    return Walk(frames[-1], [], narration, frames=frames, titles=titles,
                step_title=_("Step {s}/{count}: {text}"))  # fmt: skip
