"""Bézier recovered from repeated knots (Hovey Figs. 1.17–1.20, Table 1.1): one function a step."""

from __future__ import annotations

from fractions import Fraction
from math import comb

from bsviz.figures.description import FigureSpec, Walk
from bsviz.figures.walks import graph_frames, walk_for

POWERS = "⁰¹²³⁴⁵⁶⁷⁸⁹"


def _power(base: str, e: int) -> str:
    return "" if e == 0 else base if e == 1 else base + POWERS[e]


def bernstein_text(p: int, i: int) -> str:
    """C(p,i) t^i (1−t)^(p−i) with the numbers, e.g. ``3t²(1−t)``."""
    c = comb(p, i)
    body = _power("t", i) + _power("(1−t)", p - i)
    return (str(c) if c != 1 or not body else "") + (body or "")


def bernstein_math(p: int, i: int) -> str:
    """:func:`bernstein_text` in mathtext: ``3t^{2}(1-t)``."""

    def power(base: str, e: int) -> str:
        return "" if e == 0 else base if e == 1 else f"{base}^{{{e}}}"

    c = comb(p, i)
    body = power("t", i) + power("(1-t)", p - i)
    if body == "(1-t)":
        body = "1-t"  # alone, not a factor
    return (str(c) if c != 1 or not body else "") + (body or "")


@walk_for("hovey-1.17", "hovey-1.18", "hovey-1.19", "hovey-1.20")
def recovery_walk(spec: FigureSpec) -> Walk:
    """Step i: N_i^p with B_i^p dotted over it; its peak B_i^p(i/p) as an exact fraction."""
    graph = spec.make()
    series = graph.panels[0].series
    N = [s for s in series if s.role == "basis"]
    p = len(N) - 1
    step_of = [(s.index + 1) if s.role == "basis" else 0 for s in series]
    bern = [k for k, s in enumerate(series) if s.role == "bernstein"]
    for i, k in enumerate(bern):
        step_of[k] = i + 1
    knots = "{" + f"0×{p + 1}, 1×{p + 1}" + "}"
    math_knots = rf"\{{0{{\times}}{p + 1}, 1{{\times}}{p + 1}\}}"
    narration, titles = [], []
    for i in range(p + 1):
        x = Fraction(i, p)
        peak = comb(p, i) * x**i * (1 - x) ** (p - i)
        narration.append(
            f"On T = {knots}: N_{i}^{p} = B_{i}^{p} = {bernstein_text(p, i)} (Table 1.1); "
            f"its peak at t = {x} is {peak}"
        )
        # the same in mathtext (N_i^p's indices stacked): the formula and its table on one
        # line, the knots and the peak on the next
        formula = rf"$N_{{{i}}}^{{{p}}} = B_{{{i}}}^{{{p}}} = {bernstein_math(p, i)}$"
        titles.append(
            f"{formula} (Table 1.1)\n"
            rf"on $\mathsf{{T}} = {math_knots}$; its peak at $t = {x}$ is ${peak}$"
        )
    frames = graph_frames(graph, step_of, p + 1)
    for i, frame in enumerate(frames):  # each step's legend names the circles of its B_i^p
        for s in frame.panels[0].series:
            if s.y is series[bern[i]].y:
                s.label = rf"$B_{{{i}}}^{{{p}}}$ (Bernstein)"
    results = [[f"$N_{{{i}}}^{{{p}}}$"] for i in range(p + 1)]
    return Walk(
        frames[-1], [], narration, frames=frames, results=results, titles=titles, math_titles=True
    )
