"""The Cox–de Boor recursion drawn as a diagram (Hovey Figs. 1.5, 1.6, 1.9).

Each cell graphs one N_j^q for i = 0 on T = {0, 1, 2, 3, 4}; each link carries the weight of
eq. 1.8 that takes the cell it starts from into the one it ends at.
"""

from __future__ import annotations

import numpy as np

from bsviz.figures.description import Diagram, Link, Node
from bsviz.geometry.basis import basis_table

__all__ = [
    "DIAGRAM_KNOTS",
    "recursion_grid",
    "recursion_triangle",
    "right_coefficient",
    "up_coefficient",
]

DIAGRAM_KNOTS = [0, 1, 2, 3, 4]  # the cells' graphs: i = 0 on T = {0, 1, 2, 3, 4}
CELLS_NOTE = (
    "each small graph: $i = 0$ on\n$\\mathsf{T} = \\{0, 1, 2, 3, 4\\}$ ($\\mathsf{T}_{i+k} = k$)"
)
BOXES_NOTE = (
    "1 and 0 on the arrows of $N^0$:\n"
    "$N_{j}^0(t) = 1$ for $\\mathsf{T}_{j} \\leq t < \\mathsf{T}_{j+1}$, else 0"
)


def _recursion_values():
    """The cells' parameter values and every N_j^q on the diagram's knots (eq. 1.8).

    T_{i+4} is not the end of a knot vector here, so N_{i+3}^0 keeps eq. 1.6's open right end
    (0 at t = T_{i+4}; the higher cells are 0 there either way).
    """
    t = np.linspace(0.0, 4.0, 161)
    table = basis_table(DIAGRAM_KNOTS, 3, t)
    table[0][t >= DIAGRAM_KNOTS[-1], :] = 0.0
    return t, table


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


def recursion_triangle() -> Diagram:
    """Hovey Fig. 1.5: knots T_i…T_{i+4} on top, each N_i^p below the two cells it needs."""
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
    return Diagram(
        nodes,
        links,
        x=t,
        knots=DIAGRAM_KNOTS,
        col_pitch=2.1,
        row_pitch=1.9,
        note=CELLS_NOTE,
        note_corner="bottom right",
    )


def recursion_grid(with_coefficients: bool) -> Diagram:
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
        note=CELLS_NOTE + ("\n" + BOXES_NOTE if with_coefficients else ""),
    )
