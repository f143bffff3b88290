"""Hovey, B-Spline Geometry, chapter 1: basis functions (Figures 1.1–1.23).

Each figure is a small function that computes with bsviz and returns a figure description;
the graphs are drawn by :mod:`bsviz.figures.basis_graphs`, the recursion diagrams by
:mod:`bsviz.figures.recursion`. Run on its own: ``python lessons/hovey_1_basis.py --out DIR``.
"""

from __future__ import annotations

import numpy as np

from bsviz.figures import (
    Graph,
    Panel,
    Series,
    Source,
    figure,
    load_json,
    style,
)
from bsviz.figures.basis_graphs import (
    all_functions,
    bernstein_comparison,
    element_basis,
    n_label,
    stacked_panels,
)
from bsviz.figures.config import parse_config
from bsviz.figures.recursion import recursion_grid, recursion_triangle
from bsviz.geometry.basis import basis_functions

UNIFORM = [0, 1, 2, 3, 4, 5, 6]  # Hovey eq. 1.7


def json_basis(name: str) -> tuple[np.ndarray, int]:
    """Knot vector and degree of one of Hovey's ``view_bspline`` JSON files (``data/``).

    His files give either ``knot_vector_t`` or only ``ncp``, the number of basis functions: then
    the knots are the open uniform vector (eq. 1.18), as his tool and ``bsviz view`` make it.
    """
    config = parse_config(load_json(f"{name}.json"), f"data/{name}.json")
    return config.knots, config.degree


SRC = "hovey"


# -- 1.4 Basis functions: uniform knot vectors -------------------------------------------------


@figure(
    "Constant basis functions N_0^0, N_1^0, N_2^0",
    "Each piecewise constant N_i^0 (eq. 1.6) is a switch: 1 on its own half-open span "
    "[T_i, T_{i+1}) and 0 elsewhere, here on T = {0,…,6}.",
    Source(SRC, "1.1", 10),
)
def fig_1_1():
    return stacked_panels(UNIFORM, 0, [0, 1, 2], dots=True)


@figure(
    "Constant basis functions N_3^0, N_4^0, N_5^0",
    "The remaining constants, drawn with Hovey’s strict eq. 1.6 also at T_I = 6, so N_5^0(6) = 0 "
    "(the lone dot at (6, 0)); bsviz elsewhere closes the last span so that the basis sums to "
    "one at T_I.",
    Source(SRC, "1.2", 11),
)
def fig_1_2():
    graph = stacked_panels(UNIFORM, 0, [3, 4, 5], dots=True, strict_end=True)
    graph.panels[-1].note = "strict eq. 1.6: N$_5^0$(6) = 0"
    return graph


@figure(
    "Linear basis functions N_0^1, N_1^1, N_2^1",
    "Cox–de Boor (eq. 1.8) blends two neighbouring constants into a hat over two spans "
    "(eq. 1.13, 1.14): local support grows with the degree.",
    Source(SRC, "1.3", 15),
)
def fig_1_3():
    return stacked_panels(UNIFORM, 1, [0, 1, 2], dots=True)


@figure(
    "Linear basis functions N_3^1, N_4^1",
    "Seven knots give only five complete hats: each degree has one fewer complete function "
    "than the degree below.",
    Source(SRC, "1.4", 16),
)
def fig_1_4():
    return stacked_panels(UNIFORM, 1, [3, 4], dots=True)


# -- the recursion diagrams --------------------------------------------------------------------


@figure(
    "Cox–de Boor recursion triangle up to the cubic",
    "Knots T_i…T_{i+4} on top; each N_i^p hangs from the two cells above it, N_i^{p−1} and "
    "N_{i+1}^{p−1} (eq. 1.8). Each cell graphs its function for i = 0 on T = {0,1,2,3,4}.",
    Source(SRC, "1.5", 17),
)
def fig_1_5():
    return recursion_triangle()


@figure(
    "Cox–de Boor recursion as a grid",
    "Row p: N_i^p needs N_i^{p−1} (↑) and N_{i+1}^{p−1} (→); a degree-p function spans p + 1 "
    "knot spans and needs p + 2 knots.",
    Source(SRC, "1.6", 18),
)
def fig_1_6():
    return recursion_grid(with_coefficients=False)


@figure(
    "Cox–de Boor recursion grid with its coefficients",
    "The grid of Fig. 1.6 with the weights of eq. 1.8 on the arrows: (t−T_i)/(T_{i+p}−T_i) "
    "on ↑, (T_{i+p+1}−t)/(T_{i+p+1}−T_{i+1}) on →; N^0 is 1 on its own span, 0 beyond it.",
    Source(SRC, "1.9", 22),
)
def fig_1_9():
    return recursion_grid(with_coefficients=True)


@figure(
    "Quadratic basis functions N_0^2, N_1^2",
    "Each quadratic N_i^2 is made of three parabolic pieces over three spans (eq. 1.17), "
    "joined with continuous slope.",
    Source(SRC, "1.7", 20),
)
def fig_1_7():
    return stacked_panels(UNIFORM, 2, [0, 1], dots=True)


@figure(
    "Quadratic basis functions N_2^2, N_3^2",
    "On a uniform knot vector every complete quadratic is a shifted copy of N_0^2 (periodicity).",
    Source(SRC, "1.8", 21),
)
def fig_1_8():
    return stacked_panels(UNIFORM, 2, [2, 3], dots=True)


# One colour (a sequential blue, never an index colour) and line style per degree p = 0..4.
DEGREE_STYLES = [
    (style.degree_color(p), ls)
    for p, ls in enumerate(["-", "--", "-.", ":", (0, (6, 1.5, 1, 1.5, 1, 1.5))])
]


@figure(
    "The first basis function N_0^p for p = 0 … 4",
    "On uniform knots N_0^p lives on p + 1 spans, [0, p+1], is symmetric about its middle, "
    "and grows wider and lower as the degree rises. Here colour and line style mark the degree "
    "(darker blue for higher p), since i = 0 throughout.",
    Source(SRC, "1.10", 23),
)
def fig_1_10():
    series = []
    for p, (color, ls) in enumerate(DEGREE_STYLES):
        knots = list(range(p + 2))
        t = np.linspace(0.0, p + 1.0, 64 * (p + 1) + 1)
        y = basis_functions(knots, p, t)[:, 0]
        if p == 0:  # the constant is 1 on [0, 1): stop the line at its jump
            y = np.where(t < 1.0, y, np.nan)
        series.append(
            Series(
                t,
                y,
                label=n_label(0, p),
                color=color,
                linestyle=ls,
                linewidth=2.6,
                meta={"degree": p},
            )  # fmt: skip
        )
    panel = Panel(
        series,
        ylabel=r"$N_0^{p}(t)$",
        ylim=(-0.05, 1.1),
        xticks=[0, 1, 2, 3, 4, 5],
        yticks=[0, 0.5, 1],
        legend=True,
        knots=[0.0, 1.0, 2.0, 3.0, 4.0, 5.0],
    )
    return Graph([panel], size=(10.0, 3.8))


# -- 1.5 Non-uniform (open) knot vectors ---------------------------------------------------------


@figure(
    "Nine linear basis functions, open knot vector",
    "T = {0,0,1,…,8,8}: repeating the end knots makes N_0 and N_8 interpolate the ends; the "
    "nine functions sum to one on all of [0, 8] (dotted Σ N_i).",
    Source(SRC, "1.11", 26),
)
def fig_1_11():
    return all_functions(*json_basis("linear_expanded"), with_sum=True, ytop=1.14)


@figure(
    "Nine quadratic basis functions, open knot vector",
    "T = {0,0,0,1,…,6,7,7,7}: seven elements; interior elements 1–5 carry shifted copies of "
    "one periodic shape, the end elements are open.",
    Source(SRC, "1.12", 27),
)
def fig_1_12():
    kind = {0: "\n(open)", 6: "\n(open)"}
    labels = [(e + 0.5, 1.0, f"element {e}" + kind.get(e, "")) for e in range(7)]
    return all_functions(*json_basis("quadratic_expanded"), texts=labels, ytop=1.14)


#: Hovey eq. 1.23: ⟨N̂_0, N̂_1, N̂_2⟩ = ½ [[1, −2, 1], [−2, 2, 1], [1, 0, 0]] [t², t, 1]ᵀ
PERIODIC_MATRIX = 0.5 * np.array([[1.0, -2.0, 1.0], [-2.0, 2.0, 1.0], [1.0, 0.0, 0.0]])
#: Hovey eq. 1.27: N̆_0 = (1−t)², N̆_1 = 2(1−t)t + t²/2, N̆_2 = t²/2
LEFT_OPEN_MATRIX = np.array([[1.0, -2.0, 1.0], [-1.5, 2.0, 0.0], [0.5, 0.0, 0.0]])


@figure(
    "Periodic modified quadratic Bézier basis",
    "Split the end Bernstein functions in half and give each half to the middle point (eq. "
    "1.22, 1.23): the result is one element of the uniform quadratic B-spline basis.",
    Source(SRC, "1.13", 29),
)
def fig_1_13():
    return element_basis(PERIODIC_MATRIX, "hat", "1.13", first=1)


@figure(
    "Left-open, right-periodic modified quadratic Bézier basis",
    "Give the half of B_0 back (eq. 1.27): N̆_0 interpolates P_0 at t = 0, and the three "
    "functions equal Fig. 1.12’s N_0, N_1, N_2 on its first element [0, 1).",
    Source(SRC, "1.14", 31),
)
def fig_1_14():
    return element_basis(LEFT_OPEN_MATRIX, "breve", "1.14", knots=[0.0, 0.0, 0.0, 1.0])


@figure(
    "Nine cubic basis functions, open knot vector",
    "T = {0×4, 1,…,5, 6×4}: six elements; the interior cubics N_3–N_5 span p + 1 = 4 of them, "
    "the repeated end knots shorten the first and last three (N_0–N_2 span 1, 2, 3 elements, "
    "N_6–N_8 span 3, 2, 1).",
    Source(SRC, "1.15", 32),
)
def fig_1_15():
    return all_functions(*json_basis("cubic_expanded"))


@figure(
    "Nine quartic basis functions, open knot vector",
    "T = {0×5, 1,…,4, 5×5}: five elements; only the middle quartic N_4 spans all five, the "
    "repeated end knots shorten the others (N_0–N_3 span 1, 2, 3, 4 elements, N_5–N_8 span "
    "4, 3, 2, 1).",
    Source(SRC, "1.16", 33),
)
def fig_1_16():
    return all_functions(*json_basis("quartic_expanded"))


@figure(
    "Bézier linear basis recovered from the B-spline basis",
    "With T = {0,0,1,1} (Table 1.1) the B-spline functions N_i^1 are exactly the Bernstein "
    "polynomials B_i^1 (circles).",
    Source(SRC, "1.17", 35),
)
def fig_1_17():
    return bernstein_comparison(*json_basis("recover_bezier_linear"))


@figure(
    "Bézier quadratic basis recovered from the B-spline basis",
    "T = {0×3, 1×3}: N_i^2 = B_i^2 = C(2,i) t^i (1−t)^(2−i) (circles).",
    Source(SRC, "1.18", 36),
)
def fig_1_18():
    return bernstein_comparison(*json_basis("recover_bezier_quadratic"))


@figure(
    "Bézier cubic basis recovered from the B-spline basis",
    "T = {0×4, 1×4}: one element, four cubic functions equal to the Bernstein B_i^3 (circles).",
    Source(SRC, "1.19", 37),
)
def fig_1_19():
    return bernstein_comparison(*json_basis("recover_bezier_cubic"))


@figure(
    "Bézier quartic basis recovered from the B-spline basis",
    "T = {0×5, 1×5}: the B-spline basis of one element with p + 1 repeated end knots is the "
    "Bernstein basis (circles): a single element, so every function is non-zero on all of it.",
    Source(SRC, "1.20", 38),
)
def fig_1_20():
    return bernstein_comparison(*json_basis("recover_bezier_quartic"))


@figure(
    "Eight quadratic functions with a repeated interior knot",
    "T = {0,0,0,1,2,3,4,4,5,5,5} (Cottrell Fig. 2.5, Piegl Fig. 2.6): at the double knot t = 4 "
    "the basis is only C^0 and N_5 peaks at 1 there, e.g. N_6 = 2(t−4)(5−t) on [4, 5).",
    Source(SRC, "1.21", 40),
)
def fig_1_21():
    double = [(3.93, 1.04, "double knot t = 4 (×2): C$^0$ ", "right")]
    return all_functions(*json_basis("Cottrell_Fig2p5"), texts=double, ytop=1.14)


@figure(
    "Fifteen quartic functions with repeated interior knots",
    "T = {0×5,1,2,2,3,3,3,4,4,4,4,5×5} (Cottrell Fig. 2.6): at a knot of multiplicity r the "
    "basis is C^{p−r}, from C^3 at t = 1 down to C^0 at t = 4.",
    Source(SRC, "1.22", 41),
)
def fig_1_22():
    knots, p = json_basis("Cottrell_Fig2p6")
    values, counts = np.unique(knots, return_counts=True)
    texts = [
        (float(v), 1.27, f"r={r}, C$^{p - r}$")
        for v, r in zip(values, counts, strict=True)
        if 0 < v < knots[-1]
    ]
    return all_functions(knots, p, legend_columns=2, texts=texts, peak_labels=True, ytop=1.36)


@figure(
    "Seven cubic functions on non-uniform spans",
    "T = {0×4, 1, 5, 6, 8×4} (Piegl Fig. 2.12): unequal spans stretch and skew the functions, "
    "but they still sum to one on [0, 8].",
    Source(SRC, "1.23", 42),
)
def fig_1_23():
    knots, p = json_basis("Piegl_Fig2p12")
    ends = np.unique(knots)
    spans = zip(ends[:-1], ends[1:], strict=True)
    texts = [(float(a + b) / 2, 1.04, f"length {b - a:g}") for a, b in spans]
    return all_functions(knots, p, texts=texts, ytop=1.14)


if __name__ == "__main__":
    from bsviz.app.cli import run_lesson_main

    run_lesson_main(__file__)
