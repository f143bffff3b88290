"""The Cox–de Boor recursion degree by degree (Hovey Figs. 1.5, 1.6, 1.9).

A step is the whole diagram with the cells computed so far: each new cell appears framed, with
the two cells it comes from at full strength and the links carrying its coefficients of eq. 1.8;
cells of earlier steps are faint and later ones hidden (the layout never moves).
"""

from __future__ import annotations

import copy

import numpy as np

from bsviz.figures.description import Diagram, FigureSpec, Walk
from bsviz.figures.recursion import DIAGRAM_KNOTS
from bsviz.figures.walks import fraction_text, walk_for
from bsviz.geometry.basis import basis_functions


def _name(j: int, q: int) -> str:
    return f"N_{j}^{q}"


def _linear(num_knot: int, sign: int, den: int, minus: str = " − ") -> str:
    """(t − a)/d or (a − t)/d with numbers; ``/1`` dropped; ``minus="-"`` for mathtext."""
    text = f"(t{minus}{num_knot})" if sign > 0 else f"({num_knot}{minus}t)"
    if num_knot == 0 and sign > 0:
        text = "t"
    return text if den == 1 else f"{text}/{den}"


def cell_sentence(j: int, q: int, T=DIAGRAM_KNOTS) -> str:
    """Eq. 1.8 for N_j^q with the knots T = {0,1,2,3,4} substituted, and its peak value."""
    if q == 0:
        return (
            f"{_name(j, 0)} = 1 on [T_{j}, T_{j + 1}) = [{T[j]}, {T[j + 1]}), 0 elsewhere (eq. 1.6)"
        )
    up = _linear(T[j], +1, T[j + q] - T[j])
    right = _linear(T[j + q + 1], -1, T[j + q + 1] - T[j + 1])
    mid = (T[j] + T[j + q + 1]) / 2
    peak = basis_functions(T, q, np.array([mid]))[0, j]
    return (
        f"{_name(j, q)} = {up}·{_name(j, q - 1)} + {right}·{_name(j + 1, q - 1)} (eq. 1.8); "
        f"{_name(j, q)}({fraction_text(mid)}) = {fraction_text(peak)}"
    )


def _math_name(j: int, q: int) -> str:
    return f"N_{{{j}}}^{{{q}}}"


def _knot(j: int) -> str:
    return rf"\mathsf{{T}}_{{{j}}}"


def _math_linear(num_knot: int, sign: int, den: int) -> str:
    """:func:`_linear` in mathtext: ``t``, ``(t-1)/2``, ``(4-t)/3``."""
    return _linear(num_knot, sign, den, minus="-")


def cell_title(j: int, q: int, T=DIAGRAM_KNOTS) -> str:
    r""":func:`cell_sentence` in mathtext for the frame's title: eq. 1.8 with the numbers,
    ``$N_0^1 = t\,N_0^0 + (2-t)\,N_1^0$``, the indices stacked as in the cells' labels."""
    if q == 0:
        return (
            rf"${_math_name(j, 0)} = 1$ on $[{_knot(j)}, {_knot(j + 1)}) = [{T[j]}, {T[j + 1]})$,"
            " 0 elsewhere (eq. 1.6)"
        )
    up = _math_linear(T[j], +1, T[j + q] - T[j])
    right = _math_linear(T[j + q + 1], -1, T[j + q + 1] - T[j + 1])
    mid = (T[j] + T[j + q + 1]) / 2
    peak = basis_functions(T, q, np.array([mid]))[0, j]
    times = r"\cdot " if "/" in up + right else r"\,"  # t/3·N, not t/3 N
    return (
        f"${_math_name(j, q)} = {up}{times}{_math_name(j, q - 1)} + "
        f"{right}{times}{_math_name(j + 1, q - 1)}$ (eq. 1.8); "
        f"${_math_name(j, q)}({fraction_text(mid)}) = {fraction_text(peak)}$"
    )


def diagram_walk(
    diagram: Diagram,
    order: list[int],
    sentences: list[str],
    first: list[int],
    titles: list[str] | None = None,
):
    """Frames of ``diagram``: step 1 shows the nodes ``first``, step s ≥ 2 adds ``order[s-2]``.

    A node's links appear with it; a node first needed as a link's parent (a knot cell) appears
    with that link's child.
    """
    step_of = {k: 1 for k in first}
    for s, k in enumerate(order, start=2):
        step_of[k] = s
        for link in diagram.links:
            if link.child == k:
                step_of.setdefault(link.parent, s)
    frames = []
    count = len(order) + 1
    for s in range(1, count + 1):
        d = copy.copy(diagram)
        new = [k for k, v in step_of.items() if v == s]
        sources = {lk.parent for lk in diagram.links if lk.child in new}
        d.nodes = []
        for k, node in enumerate(diagram.nodes):
            node = copy.copy(node)
            v = step_of.get(k, count + 1)
            if v > s:
                node.emphasis = "hidden"
            elif v == s:
                node.emphasis = "new"
            elif k not in sources:
                node.emphasis = "faint"
            d.nodes.append(node)
        d.links = []
        for link in diagram.links:
            link = copy.copy(link)
            v = step_of.get(link.child, count + 1)
            link.emphasis = "hidden" if v > s else "new" if v == s else "faint"
            d.links.append(link)
        frames.append(d)
    results = [
        [diagram.nodes[k].text for k, v in step_of.items() if v == s] for s in range(1, count + 1)
    ]
    return Walk(
        frames[-1],
        [],
        list(sentences),
        frames=frames,
        results=results,
        titles=titles,
        math_titles=titles is not None,
    )


@walk_for("hovey-1.5", "hovey-1.6", "hovey-1.9")
def recursion_walk(spec: FigureSpec) -> Walk:
    """Knots first, then every cell N_j^q in an order where its two sources come before it."""
    diagram = spec.make()
    cells = [(k, n) for k, n in enumerate(diagram.nodes) if n.degree is not None]
    knots = [k for k, n in enumerate(diagram.nodes) if n.degree is None]
    if spec.id == "hovey-1.5":  # triangle: degree by degree, left to right
        order = [k for k, n in sorted(cells, key=lambda c: (c[1].degree, c[1].index))]
        first = knots
        knots = ", ".join(str(t) for t in DIAGRAM_KNOTS)
        opening = f"The knots T_i … T_(i+4) = {knots} (i = 0): the recursion starts from them"
        heading = (
            rf"the knots $\mathsf{{T}}_i, \ldots, \mathsf{{T}}_{{i+4}} = {knots}$ ($i = 0$)"
            " start the recursion"
        )
    else:  # grid: row p = q + j, right to left (N_(j+1)^(q−1) is to the right)
        order = [k for k, n in sorted(cells, key=lambda c: (c[1].degree + c[1].index, -c[1].index))]
        first = [knots[0]]
        opening = f"The knot T_i = {DIAGRAM_KNOTS[0]} (i = 0): the grid grows row by row"
        heading = (
            rf"The knot $\mathsf{{T}}_i = {DIAGRAM_KNOTS[0]}$ ($i = 0$): the grid grows row by row"
        )
    sentences, titles = [opening], [heading]
    for k in order:
        n = diagram.nodes[k]
        sentences.append(cell_sentence(n.index, n.degree))
        titles.append(cell_title(n.index, n.degree))
    return diagram_walk(diagram, order, sentences, first, titles)
