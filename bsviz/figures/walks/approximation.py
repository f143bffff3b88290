"""Cao's approximation S_f as the mesh h is refined (FIG. 11–14): one n a step.

f(x) = cos(2πx), the function of the lesson ``cao_approximation``; k = 3. Each step draws f and
S_f for one n (earlier n faint) and states the measured error beside the valid bound
(k+1)h²‖f''‖∞/24 (k ≥ 2) and the text's h²‖f''‖∞/(2k²), which fails for k = 3. Narrated in the
document's French by default (catalogue ``cao``), numbers with the decimal comma.
"""

from __future__ import annotations

import numpy as np

from bsviz.figures import style
from bsviz.figures.description import FigureSpec, Graph, Panel, Series, Walk
from bsviz.figures.i18n import Texts, fixed, speaking
from bsviz.figures.walks import fraction_text, graph_frames, walk_for
from bsviz.geometry.fit import spline_approximation
from bsviz.geometry.knots import span_samples

DEGREE = 3
STEPS_N = [10, 20, 40, 80]  # n ≥ 7, as the lesson's convergence figures
F2_SUP = 4 * np.pi**2  # ‖f''‖∞ of cos(2πx) on [0, 1]
_ = Texts("cao")


def f(x):
    """cos(2πx), the lesson's function."""
    return np.cos(2 * np.pi * x)


def refinement(n: int):
    """(S_f, x, measured max |f − S_f|, valid bound, the text's bound) for n functions."""
    s = spline_approximation(f, degree=DEGREE, n=n, interval=(0.0, 1.0))
    x = span_samples(s.knots, 32)
    err = float(np.abs(f(x) - s(x)).max())
    return s, x, err, s.error_bound(F2_SUP), s.printed_error_bound(F2_SUP)


@walk_for("cao-11", "cao-12", "cao-13", "cao-14")
def approximation_walk(spec: FigureSpec) -> Walk:
    """n = 10, 20, 40, 80: S_f closes on f, the error falls as h² (ratio ≈ 4 a halving); Cao's
    bound ‖f − S_f‖∞ ≤ h²‖f''‖∞/(2k²) against the valid (k+1)h²‖f''‖∞/24."""
    with speaking(spec.source.document):
        return _approximation_walk()


def _approximation_walk() -> Walk:
    fine = np.linspace(0.0, 1.0, 401)
    top = [Series(fine, f(fine), label=r"$f(x) = \cos 2\pi x$", color=style.SUM,
                  linestyle=":", linewidth=2.2, role="f")]  # fmt: skip
    bottom = []
    step_of_top, step_of_bottom = [0], []
    narration, previous = [], None
    for step, n in enumerate(STEPS_N, start=1):
        s, x, err, valid, printed = refinement(n)
        color = style.basis_color(step - 1)
        top.append(Series(x, s(x), label=rf"$S_f$, $n = {n}$", color=color, role="S_f"))
        bottom.append(Series(x, np.abs(f(x) - s(x)), label=rf"$|f - S_f|$, $n = {n}$",
                             color=color, role="error"))  # fmt: skip
        step_of_top.append(step)
        step_of_bottom.append(step)
        h = fraction_text(s.mesh)
        values = {"n": n, "h": h, "err": err, "valid": valid, "printed": printed}
        if err > printed:
            text = _(
                "n = {n}, h = {h}: max |f − S_f| = {err} ≤ (k+1)h²‖f''‖∞/24 = {valid} (k ≥ 2); "
                "the text's h²‖f''‖∞/(2k²) = {printed} is exceeded",
                **values,
            )
        else:
            text = _(
                "n = {n}, h = {h}: max |f − S_f| = {err} ≤ (k+1)h²‖f''‖∞/24 = {valid} (k ≥ 2); "
                "the text's h²‖f''‖∞/(2k²) = {printed} holds",
                **values,
            )
        if previous is not None:
            text += _("; the error fell {ratio}×", ratio=fixed(previous / err, 2))
        narration.append(text)
        previous = err
    graph = Graph(
        [
            Panel(top, xlabel="$x$", ylabel="$y$", ylim=(-1.25, 1.25), legend=True),
            # |f − S_f| vanishes where S_f crosses f: the log axis stops at 10⁻⁶, not at 10⁻¹⁶
            Panel(
                bottom,
                xlabel="$x$",
                ylabel=r"$|f - S_f|$",
                yscale="log",
                ylim=(1e-6, 1.0),
                legend=True,
            ),  # fmt: skip
        ],
        rows=2,
        size=(10.0, 7.0),
    )
    frames = graph_frames(graph, step_of_top + step_of_bottom, len(STEPS_N))
    results = [[rf"$S_f$, $n = {n}$"] for n in STEPS_N]
    return Walk(frames[-1], [], narration, frames=frames, results=results,
                step_title=_("Step {s}/{count}: {text}"))  # fmt: skip
