"""Hovey, B-Spline Geometry, chapter 1: basis functions (Figures 1.1–1.23).

Each figure is a small function that computes with bsviz and returns a figure description.
Run on its own: ``python lessons/hovey_1_basis.py --out DIR``.
"""

from __future__ import annotations

import numpy as np

from bsviz.figures import Diagram, Graph, Link, Node, Panel, Series, Source, figure, load_json
from bsviz.figures.config import parse_config
from bsviz.geometry.basis import basis_functions, basis_table
from bsviz.geometry.bezier import bernstein

UNIFORM = [0, 1, 2, 3, 4, 5, 6]  # Hovey eq. 1.7
PER_SPAN = 32  # evaluation points per knot span, as in Hovey's plots


def parameters(knots, per_span: int = PER_SPAN) -> np.ndarray:
    """Parameter values over all of [T_0, T_I]: ``per_span`` intervals on each non-empty span."""
    T = np.unique(np.asarray(knots, dtype=float))
    pieces = [
        np.linspace(a, b, per_span, endpoint=False) for a, b in zip(T[:-1], T[1:], strict=True)
    ]
    return np.concatenate([*pieces, T[-1:]])


def json_basis(name: str) -> tuple[np.ndarray, int]:
    """Knot vector and degree of one of Hovey's ``view_bspline`` JSON files (``data/``).

    His files give either ``knot_vector_t`` or only ``ncp``, the number of basis functions: then
    the knots are the open uniform vector (eq. 1.18), as his tool and ``bsviz view`` make it.
    """
    config = parse_config(load_json(f"{name}.json"), f"data/{name}.json")
    return config.knots, config.degree


def n_label(i: int, p: int, hat: str = "") -> str:
    accent = {"": "N", "hat": r"\hat{N}", "breve": r"\breve{N}"}[hat]
    return rf"${accent}_{{{i}}}^{{{p}}}$"


def knot_ticks(knots) -> list[float]:
    return [float(k) for k in np.unique(knots)]


def stacked_panels(knots, p: int, indices, dots: bool) -> Graph:
    """One panel per N_i^p, stacked, over all of [T_0, T_I] (Hovey Figs. 1.1–1.4, 1.7, 1.8)."""
    t = parameters(knots)
    N = basis_functions(knots, p, t)
    panels = [
        Panel(
            [Series(t, N[:, i], index=i, marker="." if dots else None)],
            ylabel=n_label(i, p) + r"$(t)$",
            ylim=(-0.12, 1.12),
            yticks=[0, 1],
            xticks=knot_ticks(knots),
            xlim=(knots[0] - 0.1, knots[-1] + 0.1),
        )
        for i in indices
    ]
    return Graph(panels, rows=len(panels))


def all_functions(knots, p: int, with_sum: bool = False, legend_columns: int = 1) -> Graph:
    """Every N_i^p of a knot vector on one axes with a legend (Hovey Figs. 1.11–1.23)."""
    t = parameters(knots)
    N = basis_functions(knots, p, t)
    series = [Series(t, N[:, i], label=n_label(i, p), index=i) for i in range(N.shape[1])]
    if with_sum:
        series.append(
            Series(
                t,
                N.sum(axis=1),
                label=r"$\sum_i N_i$",
                color="black",
                linestyle=":",
                linewidth=1.5,
                role="sum",
            )
        )
    panel = Panel(
        series,
        ylabel=rf"$N_i^{{{p}}}(t)$",
        ylim=(-0.06, 1.1),
        yticks=[0, 0.5, 1],
        xticks=knot_ticks(knots),
        legend=True,
        legend_columns=legend_columns,
        knots=list(map(float, knots)),
    )
    return Graph([panel], size=(10.0, 3.8))


def recovery(name: str) -> Graph:
    """N_i^p on {0×(p+1), 1×(p+1)} drawn with the Bernstein B_i^p over them (Hovey Table 1.1)."""
    knots, p = json_basis(name)
    t = np.linspace(0.0, 1.0, 257)
    N = basis_functions(knots, p, t)
    B = bernstein(p, t)
    series = [Series(t, N[:, i], label=n_label(i, p), index=i) for i in range(p + 1)]
    series += [
        Series(
            t,
            B[:, i],
            label=(rf"$B_i^{{{p}}}$ (Bernstein)" if i == 0 else None),
            color="black",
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
        knots=[0.0, 1.0],
    )
    return Graph([panel], size=(7.5, 4.6))


SRC = "hovey"


# -- 1.4 Basis functions: uniform knot vectors -------------------------------------------------


@figure(
    "hovey-1.1",
    "Constant basis functions N_0^0, N_1^0, N_2^0",
    "Each piecewise constant N_i^0 (eq. 1.6) is a switch: 1 on its own half-open span "
    "[T_i, T_{i+1}) and 0 elsewhere, here on T = {0,…,6}.",
    Source(SRC, "1.1", 10),
)
def fig_1_1():
    return stacked_panels(UNIFORM, 0, [0, 1, 2], dots=True)


@figure(
    "hovey-1.2",
    "Constant basis functions N_3^0, N_4^0, N_5^0",
    "The remaining constants. bsviz closes the right end of the last span (as scipy does), so "
    "N_5^0(6) = 1 where Hovey's strict eq. 1.6 gives 0: the basis still sums to one at T_I.",
    Source(SRC, "1.2", 11),
)
def fig_1_2():
    return stacked_panels(UNIFORM, 0, [3, 4, 5], dots=True)


@figure(
    "hovey-1.3",
    "Linear basis functions N_0^1, N_1^1, N_2^1",
    "Cox–de Boor (eq. 1.8) blends two neighbouring constants into a hat over two spans "
    "(eq. 1.13, 1.14): local support grows with the degree.",
    Source(SRC, "1.3", 15),
)
def fig_1_3():
    return stacked_panels(UNIFORM, 1, [0, 1, 2], dots=True)


@figure(
    "hovey-1.4",
    "Linear basis functions N_3^1, N_4^1",
    "Seven knots give only five complete hats: each degree has one fewer complete function "
    "than the degree below.",
    Source(SRC, "1.4", 16),
)
def fig_1_4():
    return stacked_panels(UNIFORM, 1, [3, 4], dots=True)


# -- the recursion diagrams --------------------------------------------------------------------

DIAGRAM_KNOTS = [0, 1, 2, 3, 4]  # the cells' graphs: i = 0 on T = {0, 1, 2, 3, 4}


def _recursion_values():
    t = np.linspace(0.0, 4.0, 161)
    return t, basis_table(DIAGRAM_KNOTS, 3, t)


def _sub(k: int) -> str:
    return "i" if k == 0 else f"i+{k}"


def _knot_text(k: int) -> str:
    return rf"$\mathsf{{T}}_{{{_sub(k)}}}$"


def _n_text(k: int, q: int) -> str:
    return rf"$N_{{{_sub(k)}}}^{{{q}}}$"


def up_coefficient(t, j: int, q: int):
    """(t − T_j)/(T_{j+q} − T_j), the weight of N_j^{q−1} in N_j^q (eq. 1.8), 0/0 = 0."""
    T = DIAGRAM_KNOTS
    d = T[j + q] - T[j]
    return (t - T[j]) / d if d else np.zeros_like(t)


def right_coefficient(t, j: int, q: int):
    """(T_{j+q+1} − t)/(T_{j+q+1} − T_{j+1}), the weight of N_{j+1}^{q−1} in N_j^q (eq. 1.8)."""
    T = DIAGRAM_KNOTS
    d = T[j + q + 1] - T[j + 1]
    return (T[j + q + 1] - t) / d if d else np.zeros_like(t)


@figure(
    "hovey-1.5",
    "Cox–de Boor recursion triangle up to the cubic",
    "Knots T_i…T_{i+4} on top; each N_i^p hangs from the two cells above it, N_i^{p−1} and "
    "N_{i+1}^{p−1} (eq. 1.8). Each cell graphs its function for i = 0 on T = {0,1,2,3,4}.",
    Source(SRC, "1.5", 17),
)
def fig_1_5():
    t, table = _recursion_values()
    nodes = [Node(c, 0, _knot_text(c), index=None) for c in range(5)]
    cell = {}
    for q in range(4):
        for c in range(4 - q):
            cell[q, c] = len(nodes)
            nodes.append(Node(c, q + 1, _n_text(c, q), degree=q, index=c, curve=table[q][:, c]))
    links = []
    for (q, c), k in cell.items():
        for parent_col, weight in ((c, up_coefficient), (c + 1, right_coefficient)):
            parent = parent_col if q == 0 else cell[q - 1, parent_col]  # knot cells are 0..4
            links.append(Link(k, parent, "dots", weight=None if q == 0 else weight(t, c, q)))
    return Diagram(nodes, links, x=t, knots=DIAGRAM_KNOTS, col_pitch=2.1, row_pitch=1.9)


def _grid(with_coefficients: bool) -> Diagram:
    """Hovey Figs. 1.6/1.9: row p holds N_i^p → N_{i+1}^{p−1} → … → N_{i+p}^0 → T_{i+p+1}."""
    t, table = _recursion_values()
    nodes = [Node(3, 0, _knot_text(0))]  # T_i above N_i^0
    cell = {("T", 0): 0}
    for p in range(4):
        for c in range(p + 1):
            q, j = p - c, c
            cell[p, c] = len(nodes)
            nodes.append(Node(3 + c, p + 1, _n_text(j, q), degree=q, index=j, curve=table[q][:, j]))
        cell[p, p + 1] = len(nodes)
        nodes.append(Node(3 + p + 1, p + 1, _knot_text(p + 1)))

    def frac(num: str, den: str) -> str:
        return rf"$\dfrac{{{num}}}{{{den}}}$"

    def T(k: int) -> str:
        return rf"\mathsf{{T}}_{{{_sub(k)}}}"

    links = []
    for p in range(4):
        for c in range(p + 1):
            q, j = p - c, c
            k = cell[p, c]
            up = cell[p - 1, c] if p > 0 else 0
            right = cell[p, c + 1]
            if q == 0:
                up_label, right_label = "1", "0"
                w_up = w_right = None
            else:
                up_label = frac(f"t-{T(j)}", f"{T(j + q)}-{T(j)}")
                right_label = frac(f"{T(j + q + 1)}-t", f"{T(j + q + 1)}-{T(j + 1)}")
                w_up, w_right = up_coefficient(t, j, q), right_coefficient(t, j, q)
            links.append(Link(k, up, "arrow", up_label if with_coefficients else None, w_up))
            links.append(
                Link(k, right, "arrow", right_label if with_coefficients else None, w_right)
            )
    columns = [
        ("degree", {p + 1: f"$p = {p}$" for p in range(4)}),
        ("# spans", {p + 1: str(p + 1) for p in range(4)}),
        ("# knots", {p + 1: str(p + 2) for p in range(4)}),
    ]
    banner = (
        r"From eq. 1.8:  $N_i^p(t) = \dfrac{t-\mathsf{T}_i}{\mathsf{T}_{i+p}-\mathsf{T}_i}"
        r"\,N_i^{p-1}(t) + \dfrac{\mathsf{T}_{i+p+1}-t}{\mathsf{T}_{i+p+1}-\mathsf{T}_{i+1}}"
        r"\,N_{i+1}^{p-1}(t)$"
        if with_coefficients
        else None
    )
    col_pitch, row_pitch = (2.75, 2.3) if with_coefficients else (2.1, 1.9)
    return Diagram(
        nodes,
        links,
        x=t,
        knots=DIAGRAM_KNOTS,
        columns=columns,
        banner=banner,
        col_pitch=col_pitch,
        row_pitch=row_pitch,
    )


@figure(
    "hovey-1.6",
    "Cox–de Boor recursion as a grid",
    "Row p: N_i^p needs N_i^{p−1} (↑) and N_{i+1}^{p−1} (→); a degree-p function spans p + 1 "
    "knot spans and needs p + 2 knots.",
    Source(SRC, "1.6", 18),
)
def fig_1_6():
    return _grid(with_coefficients=False)


@figure(
    "hovey-1.9",
    "Cox–de Boor recursion grid with its coefficients",
    "The grid of Fig. 1.6 with the weights of eq. 1.8 on the arrows: (t−T_i)/(T_{i+p}−T_i) "
    "on ↑, (T_{i+p+1}−t)/(T_{i+p+1}−T_{i+1}) on →; N^0 is 1 on its own span, 0 beyond it.",
    Source(SRC, "1.9", 22),
)
def fig_1_9():
    return _grid(with_coefficients=True)


@figure(
    "hovey-1.7",
    "Quadratic basis functions N_0^2, N_1^2",
    "Each quadratic N_i^2 is made of three parabolic pieces over three spans (eq. 1.17), "
    "joined with continuous slope.",
    Source(SRC, "1.7", 20),
)
def fig_1_7():
    return stacked_panels(UNIFORM, 2, [0, 1], dots=True)


@figure(
    "hovey-1.8",
    "Quadratic basis functions N_2^2, N_3^2",
    "On a uniform knot vector every complete quadratic is a shifted copy of N_0^2 (periodicity).",
    Source(SRC, "1.8", 21),
)
def fig_1_8():
    return stacked_panels(UNIFORM, 2, [2, 3], dots=True)


DEGREE_STYLES = [
    ("#1f77b4", "-"),
    ("#ff7f0e", "--"),
    ("#2ca02c", "-."),
    ("#d62728", "-"),
    ("#9467bd", "--"),
]


@figure(
    "hovey-1.10",
    "The first basis function N_0^p for p = 0 … 4",
    "On uniform knots N_0^p lives on p + 1 spans, [0, p+1], is symmetric about its middle, "
    "and grows wider and lower as the degree rises. (Here colour marks the degree, since i = 0.)",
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
            Series(t, y, label=n_label(0, p), color=color, linestyle=ls, meta={"degree": p})
        )
    panel = Panel(
        series,
        ylabel=r"$N_0^{p}(t)$",
        ylim=(-0.05, 1.1),
        xticks=[0, 1, 2, 3, 4, 5],
        yticks=[0, 0.5, 1],
        legend=True,
    )
    return Graph([panel], size=(10.0, 3.8))


# -- 1.5 Non-uniform (open) knot vectors ---------------------------------------------------------


@figure(
    "hovey-1.11",
    "Nine linear basis functions, open knot vector",
    "T = {0,0,1,…,8,8}: repeating the end knots makes N_0 and N_8 interpolate the ends; the "
    "nine functions sum to one on all of [0, 8].",
    Source(SRC, "1.11", 26),
    data=("linear_expanded.json",),
)
def fig_1_11():
    return all_functions(*json_basis("linear_expanded"))


@figure(
    "hovey-1.12",
    "Nine quadratic basis functions, open knot vector",
    "T = {0,0,0,1,…,6,7,7,7}: seven elements; interior elements 1–5 carry shifted copies of "
    "one periodic shape, the end elements are open.",
    Source(SRC, "1.12", 27),
    data=("quadratic_expanded.json",),
)
def fig_1_12():
    return all_functions(*json_basis("quadratic_expanded"))


def _element_basis(matrix: np.ndarray, hat: str, source_fig: str) -> Graph:
    t = np.linspace(0.0, 1.0, 129)
    N = (matrix @ np.vstack([t**2, t, np.ones_like(t)])).T
    series = [Series(t, N[:, i], label=n_label(i, 2, hat), index=i) for i in range(3)]
    series.append(
        Series(
            t, N.sum(axis=1), label="sum", color="black", linestyle=":", linewidth=1.5, role="sum"
        )
    )
    panel = Panel(
        series,
        ylabel=r"$N_i^{2}(t)$",
        ylim=(-0.05, 1.1),
        xticks=[0, 0.5, 1],
        yticks=[0, 0.5, 1],
        legend=True,
    )
    return Graph([panel], size=(7.5, 4.6))


#: Hovey eq. 1.23: ⟨N̂_0, N̂_1, N̂_2⟩ = ½ [[1, −2, 1], [−2, 2, 1], [1, 0, 0]] [t², t, 1]ᵀ
PERIODIC_MATRIX = 0.5 * np.array([[1.0, -2.0, 1.0], [-2.0, 2.0, 1.0], [1.0, 0.0, 0.0]])
#: Hovey eq. 1.27: N̆_0 = (1−t)², N̆_1 = 2(1−t)t + t²/2, N̆_2 = t²/2
LEFT_OPEN_MATRIX = np.array([[1.0, -2.0, 1.0], [-1.5, 2.0, 0.0], [0.5, 0.0, 0.0]])


@figure(
    "hovey-1.13",
    "Periodic modified quadratic Bézier basis",
    "Split the end Bernstein functions in half and give each half to the middle point (eq. "
    "1.22, 1.23): the result is one element of the uniform quadratic B-spline basis.",
    Source(SRC, "1.13", 29),
)
def fig_1_13():
    return _element_basis(PERIODIC_MATRIX, "hat", "1.13")


@figure(
    "hovey-1.14",
    "Left-open, right-periodic modified quadratic Bézier basis",
    "Give the half of B_0 back (eq. 1.27): N̆_0 interpolates P_0 at t = 0, and the three "
    "functions equal Fig. 1.12's N_0, N_1, N_2 on its first element [0, 1).",
    Source(SRC, "1.14", 31),
)
def fig_1_14():
    return _element_basis(LEFT_OPEN_MATRIX, "breve", "1.14")


@figure(
    "hovey-1.15",
    "Nine cubic basis functions, open knot vector",
    "T = {0×4, 1,…,5, 6×4}: six elements; each cubic spans four of them.",
    Source(SRC, "1.15", 32),
    data=("cubic_expanded.json",),
)
def fig_1_15():
    return all_functions(*json_basis("cubic_expanded"))


@figure(
    "hovey-1.16",
    "Nine quartic basis functions, open knot vector",
    "T = {0×5, 1,…,4, 5×5}: five elements; with nine control points the quartic functions "
    "overlap five spans each.",
    Source(SRC, "1.16", 33),
    data=("quartic_expanded.json",),
)
def fig_1_16():
    return all_functions(*json_basis("quartic_expanded"))


@figure(
    "hovey-1.17",
    "Bézier linear basis recovered from the B-spline basis",
    "With T = {0,0,1,1} (Table 1.1) the B-spline functions N_i^1 are exactly the Bernstein "
    "polynomials B_i^1 (dotted).",
    Source(SRC, "1.17", 35),
    data=("recover_bezier_linear.json",),
)
def fig_1_17():
    return recovery("recover_bezier_linear")


@figure(
    "hovey-1.18",
    "Bézier quadratic basis recovered from the B-spline basis",
    "T = {0×3, 1×3}: N_i^2 = B_i^2 = C(2,i) t^i (1−t)^(2−i) (dotted).",
    Source(SRC, "1.18", 36),
    data=("recover_bezier_quadratic.json",),
)
def fig_1_18():
    return recovery("recover_bezier_quadratic")


@figure(
    "hovey-1.19",
    "Bézier cubic basis recovered from the B-spline basis",
    "T = {0×4, 1×4}: one element, four cubic functions equal to the Bernstein B_i^3 (dotted).",
    Source(SRC, "1.19", 37),
    data=("recover_bezier_cubic.json",),
)
def fig_1_19():
    return recovery("recover_bezier_cubic")


@figure(
    "hovey-1.20",
    "Bézier quartic basis recovered from the B-spline basis",
    "T = {0×5, 1×5}: the B-spline basis of one element with p + 1 repeated end knots is the "
    "Bernstein basis (dotted); unlike B-splines it has global support.",
    Source(SRC, "1.20", 38),
    data=("recover_bezier_quartic.json",),
)
def fig_1_20():
    return recovery("recover_bezier_quartic")


@figure(
    "hovey-1.21",
    "Eight quadratic functions with a repeated interior knot",
    "T = {0,0,0,1,2,3,4,4,5,5,5} (Cottrell Fig. 2.5, Piegl Fig. 2.6): at the double knot t = 4 "
    "the basis is only C^0 and N_5 peaks at 1 there, e.g. N_6 = 2(t−4)(5−t) on [4, 5).",
    Source(SRC, "1.21", 40),
    data=("Cottrell_Fig2p5.json",),
)
def fig_1_21():
    return all_functions(*json_basis("Cottrell_Fig2p5"))


@figure(
    "hovey-1.22",
    "Fifteen quartic functions with repeated interior knots",
    "T = {0×5,1,2,2,3,3,3,4,4,4,4,5×5} (Cottrell Fig. 2.6): at a knot of multiplicity r the "
    "basis is C^{p−r}, from C^3 at t = 1 down to C^0 at t = 4.",
    Source(SRC, "1.22", 41),
    data=("Cottrell_Fig2p6.json",),
)
def fig_1_22():
    return all_functions(*json_basis("Cottrell_Fig2p6"), legend_columns=2)


@figure(
    "hovey-1.23",
    "Seven cubic functions on non-uniform spans",
    "T = {0×4, 1, 5, 6, 8×4} (Piegl Fig. 2.12): unequal spans stretch and skew the functions, "
    "but they still sum to one on [0, 8].",
    Source(SRC, "1.23", 42),
    data=("Piegl_Fig2p12.json",),
)
def fig_1_23():
    return all_functions(*json_basis("Piegl_Fig2p12"))


if __name__ == "__main__":
    from bsviz.app.cli import run_lesson_main

    run_lesson_main(__file__)
