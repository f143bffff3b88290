"""Hovey, B-Spline Geometry, chapters 2–3: B-spline curves and curves from sample points.

Figures 2.1–2.7 and 3.1. The inputs are Hovey's own ``view_bspline`` JSON files (``data/``),
read by the same code as ``bsviz view``. Run on its own: ``python lessons/hovey_2_curves.py``.
"""

from __future__ import annotations

import numpy as np

from bsviz.figures import Label, Polyline, Scene, Source, View2D, data_path, figure, load_json
from bsviz.figures.config import parse_config, read_points_csv
from bsviz.figures.curves import TOP_MARGIN, config_content
from bsviz.figures.layout import outward_offsets
from bsviz.figures.style import basis_color, basis_linestyle
from bsviz.geometry.periodic import periodic_modified_bezier_elements

SRC = "hovey"
#: Hovey's line styles by element index (solid, dashed, dash-dot) in the scenes' names
LINESTYLES = {"-": "solid", "--": "dashed", "-.": "dashdot"}


#: bsviz's view of Hovey's unchanged files, which give no axis limits: the frame, the ticks and
#: nbi = 5 (32 samples per span, smooth at this size) chosen to match his figures.
VIEWS = {
    "Piegl_Fig3p1": {"nbi": 5, "xlim": [-0.3, 3.3], "ylim": [-0.35, 2.1]},
    "Piegl_Fig3p2": {
        "nbi": 5,
        "xlim": [-18, 22],
        "ylim": [-12, 15],
        "xticks": [-15, -10, -5, 0, 5, 10, 15, 20],
        "yticks": [-10, -5, 0, 5, 10],
    },
    "Cottrell_Fig2p20": {"nbi": 5, "xlim": [-0.3, 5.3], "ylim": [-0.3, 5.3]},
    "Bingol_2D_curve": {
        "nbi": 5,
        "xlim": [2, 73],
        "ylim": [2, 63],
        "xticks": [10, 20, 30, 40, 50, 60, 70],
        "yticks": [10, 20, 30, 40, 50, 60],
    },
    "circle_curve_9_points": {"xlim": [-1.5, 1.5], "ylim": [-1.5, 1.5]},
    "Piegl_Ex9p1": {
        "nbi": 5,
        "xlim": [-5.5, 8],
        "ylim": [-3.8, 7.2],
        "xticks": [-4, -2, 0, 2, 4, 6],
        "yticks": [-2, 0, 2, 4, 6],
    },
}


def from_json(name: str):
    """The figure of one of Hovey's JSON files (unchanged in ``data/``), drawn as ``bsviz view``
    draws it with the view settings of :data:`VIEWS`."""
    raw = {**load_json(f"{name}.json"), **VIEWS.get(name, {})}
    return config_content(parse_config(raw, f"data/{name}.json"))


@figure(
    "A cubic Bézier curve as a B-spline",
    "With T = {0×4, 1×4} (one element) the cubic B-spline is the Bézier curve of its four "
    "control points: it starts at P_0, ends at P_3 and is tangent to the polygon there.",
    Source(SRC, "2.1", 46),
)
def fig_2_1():
    return from_json("Piegl_Fig3p1")


@figure(
    "A cubic B-spline of four elements",
    "Seven control points, T = {0×4, .25, .5, .75, 1×4}: each interior knot T_4…T_6 joins two "
    "cubic pieces with C² continuity; the open ends interpolate P_0 and P_6.",
    Source(SRC, "2.2", 47),
)
def fig_2_2():
    return from_json("Piegl_Fig3p2")


@figure(
    "A quadratic B-spline with a repeated knot",
    "T = {0,0,0,1,2,3,4,4,5,5,5} (Cottrell Fig. 2.20): the double knot T_6 = T_7 = 4 lowers "
    "the continuity to C⁰ and the curve passes through the control point P_5 = (5, 4).",
    Source(SRC, "2.3", 48),
)
def fig_2_3():
    return from_json("Cottrell_Fig2p20")


@figure(
    "A quartic B-spline curve",
    "Nine control points, five elements (Bingol & Krishnamurthy): a quartic is C³ at its "
    "simple knots, so the joins at T_5…T_8 cannot be seen.",
    Source(SRC, "2.4", 49),
)
def fig_2_4():
    return from_json("Bingol_2D_curve")


@figure(
    "A quadratic “circle” through nine control points",
    "An open knot vector on a closed polygon: the curve starts and ends at P_0 = P_8 = (1, 0), "
    "and its ends are pulled to the corner points, so it is not symmetric about x = 0.",
    Source(SRC, "2.5", 50),
)
def fig_2_5():
    return from_json("circle_curve_9_points")


def _elements_scene(degree: int) -> Scene:
    """Hovey Figs. 2.6/2.7: one periodic modified Bézier element per control point, labelled."""
    P = read_points_csv(data_path("circle-points.csv"))
    t = np.linspace(0.0, 1.0, 65)
    layers: list = []
    mids = []
    for k, element in periodic_modified_bezier_elements(P, degree):
        layers.append(
            Polyline(
                element(t),
                color=basis_color(k),
                width=4.0,
                linestyle=LINESTYLES[basis_linestyle(k)],
                role="element",
                label=None,
            )
        )
        mids.append(element(0.5)[0])
    mids = np.array(mids)
    # labels inside the loop, like Hovey's: toward the centre
    inward = [(-x, -y) for x, y in outward_offsets(mids, center=(0.0, 0.0), distance=1.0)]
    for k, (m, side) in enumerate(zip(mids, inward, strict=True)):
        layers.append(
            Label(
                m,
                str(k),
                color=basis_color(k),
                size=16,
                direction=side,
                circled=True,
                role="element_label",
            )
        )
    ticks = [-1.0, -0.5, 0.0, 0.5, 1.0]
    view = View2D((-1.25, 1.25), (-1.25, 1.25), ticks, ticks, top_margin=TOP_MARGIN)
    return Scene(layers, view, size=(800, 800))


@figure(
    "Periodic modified quadratic Bézier closed curve",
    "Eight elements, one per control point (eq. 1.22): element k runs from (P_k+P_{k+1})/2 to "
    "(P_{k+1}+P_{k+2})/2, and neighbours join with continuous tangents (C¹).",
    Source(SRC, "2.6", 51),
)
def fig_2_6():
    return _elements_scene(2)


@figure(
    "Periodic modified linear Bézier closed curve",
    "With degree 1 each element is a side of the control polygon: the closed polygon itself is "
    "the periodic linear B-spline.",
    Source(SRC, "2.7", 52),
)
def fig_2_7():
    return _elements_scene(1)


@figure(
    "Cubic interpolation of five points",
    "Piegl Ex. 9.1: chord-length parameters τ = {0, 5/17, 9/17, 14/17, 1} (eq. 3.7) and averaged "
    "knots T = {0×4, 28/51, 1×4} (eq. 3.13); the curve passes through each sample at its τ_k.",
    Source(SRC, "3.1", 63),
)
def fig_3_1():
    return from_json("Piegl_Ex9p1")


if __name__ == "__main__":
    from bsviz.app.cli import run_lesson_main

    run_lesson_main(__file__)
