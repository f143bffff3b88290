"""Cao, « Courbes pour la CAO : courbes de Bézier et B-splines » (FIG. 1–10).

Bézier curves, B-spline basis functions B_{i,k} on knots t_0 ≤ … ≤ t_m, and B-spline curves
(open, clamped, periodic). The text gives no coordinates: the control polygons are bsviz’s
choice, in ``data/cao_*.json``. Notation is the text’s: B_{i,k} of degree k, knots t_i, points
P_i. The scenes are drawn by :mod:`bsviz.figures.plane`; the approximation S_f (FIG. 11–15) is
the lesson ``cao_approximation``.
Run on its own: ``python lessons/cao_courbes.py --out DIR``.
"""

from __future__ import annotations

import numpy as np

from bsviz.figures import (
    Graph,
    Label,
    Markers,
    Polyline,
    Scene,
    Series,
    Source,
    figure,
    load_json,
    style,
)
from bsviz.figures.i18n import N_, Texts
from bsviz.figures.layout import text_size
from bsviz.figures.plane import (
    PER_SPAN,
    basis_panel,
    curve_layer,
    plane_view,
    polygon_layers,
    spline_scene,
)
from bsviz.geometry.casteljau import bezier_curve
from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.hull import convex_hull
from bsviz.geometry.knots import uniform_knots
from bsviz.geometry.periodic import periodic_curve

SRC = "cao"
_ = Texts(SRC)  # every text in the document’s French by default (msgids English: bsviz/locale)
BEZIER_SAMPLES = 400
HULL = style.GUIDE  # the convex hull, and the Bézier curve drawn for comparison


def control_points(name: str) -> np.ndarray:
    """The control polygon stored in ``data/<name>.json`` (chosen by bsviz)."""
    return np.asarray(load_json(f"{name}.json")["control_points"], dtype=float)


def note(where, text: str) -> Label:
    """A departure from the document, stated in the image itself (not only in the caption)."""
    # centred on ``where``, chosen in the empty part of the plot between two horizontal grid
    # lines (tests/test_cao_figures.py): not moved by the label placer
    return Label(
        np.asarray(where, dtype=float), text, color=style.NOTE, size=14, role="note", placed=True
    )


# -- Courbes de Bézier --------------------------------------------------------------------------


@figure(
    N_("Elementary cubic Bézier curve and its control polygon"),
    N_(
        "The cubic Bézier curve starts at P₀ and ends at P₃, tangent there to P₀P₁ and P₂P₃ "
        "(S′(0) = 3·P₀P₁, S′(1) = 3·P₂P₃; the text’s minus sign is a typo), and stays inside "
        "the convex hull of its four control points."
    ),
    Source(SRC, "1"),
)
def fig_1():
    P = control_points("cao_bezier_cubic")
    t = np.linspace(0.0, 1.0, BEZIER_SAMPLES + 1)
    layers = [
        *polygon_layers(P),
        curve_layer(bezier_curve(P, t), role="curve"),
        note((3.0, 0.5), _("S′(0) = 3·P₀P₁, not −3·P₀P₁\n(a typo in the text)")),
    ]
    return Scene(layers, plane_view((-0.6, 5.8), (-0.6, 4.2)))


MOVED = 7  # cao-2: the control point moved to show that the whole curve changes
MOVED_TO = (9.6, 5.4)


@figure(
    N_("Bézier curve of a 10-point control polygon"),
    N_(
        "With 10 control points the Bézier curve has degree 9: it passes through P₀ and P₉ "
        "only, stays in the convex hull (grey) of the polygon, and moving one point (P₇, orange) "
        "changes the whole curve. Its end tangents are S′(0) = 9·P₀P₁ and S′(1) = 9·P₈P₉: the "
        "text’s general S′(0) = −n·P₀P₁ and S′(1) = 3·P_{n−1}P_n are typos for n·P₀P₁ and "
        "n·P_{n−1}P_n."
    ),
    Source(SRC, "2"),
)
def fig_2():
    P = control_points("cao_polygon10")
    t = np.linspace(0.0, 1.0, BEZIER_SAMPLES + 1)
    H = convex_hull(P)
    # broad and light under the polygon: where a hull edge is a leg of the polygon (P₀P₁, P₁P₂,
    # P₈P₉) the red dashes run on a grey band instead of mixing with a grey line into mud
    hull = Polyline(H, color=style.BOUND, width=6.0, closed=True, role="hull")
    # over the hull’s top edge, under the grid line y = 5, 3 px from each (left of the moved
    # point’s dashes): the placer found no place there clear of both, and the one cell under
    # the edge P₀P₅ is narrower than the name
    name = Label(np.array([6.8, 4.73]), _("convex hull"), color=HULL, size=14, role="hull_label",
                 placed=True)  # fmt: skip
    moved = P.copy()
    moved[MOVED] = MOVED_TO
    ghost = [
        Polyline(moved[MOVED - 1 : MOVED + 2], color=style.COMPARE, width=1.4, dashed=True,
                 role="moved_polygon"),
        Markers(moved[[MOVED]], color=style.COMPARE, size=12, role="moved_point"),
        Polyline(bezier_curve(moved, t), color=style.COMPARE, width=2.0, role="moved_curve"),
        Label(moved[MOVED], _("P₇ moved: the whole curve changes"), color=style.COMPARE,
              size=14, direction=(-1.0, 0.0), distance=24.0, role="moved_label"),
    ]  # fmt: skip
    layers = [
        hull,
        *ghost,
        *polygon_layers(P),
        curve_layer(bezier_curve(P, t), role="curve"),
        name,
        # both end derivatives of the text’s general statement are misprinted (−n·P₀P₁, 3·…)
        note(  # between the grid lines y = −3 and −2
            (4.2, -2.5),
            _("S′(0) = 9·P₀P₁, S′(1) = 9·P₈P₉\n(the text: −n·P₀P₁ and 3·Pₙ₋₁Pₙ, typos)"),
        ),  # fmt: skip
    ]
    prefer(layers, {"P₆": (-1.0, 0.3)})  # inside the hull, not across its edge P₅P₉
    return Scene(layers, plane_view((-1.6, 13.0), (-3.1, 6.0)), size=(1000, 700))


# -- Les B-Splines ------------------------------------------------------------------------------


@figure(
    N_("Five uniform B-splines and their sum, degrees 1 to 3"),
    N_(
        "On uniform knots t_i = i each B_{i,k} is B_{0,k} shifted by i, supported on "
        "[i, i+k+1]. Five of them sum to 1 only where all k+1 functions of a span are present, "
        "t_k ≤ t < t_5."
    ),
    Source(SRC, "3"),
)
def fig_3():
    panels = []
    for k in (1, 2, 3):
        panel = basis_panel(uniform_knots(k + 6), k, (-0.25, 8.25), title=_("degree k = {k}", k=k))
        for s in panel.series:  # one legend for the three panels: B_{i,k}, whatever k
            s.label = s.label.replace(f",{k}}}", ",k}") if s.label else None
        panel.legend, panel.legend_inside, panel.legend_columns = k == 1, True, 2
        panels.append(panel)
    return Graph(panels, rows=3, size=(10.0, 8.6))


CAO4_KNOTS = [0, 0, 0, 0, 1, 2, 3, 4, 5, 6]


@figure(
    N_("B_{0,3} … B_{5,3} for the knots 0,0,0,0,1,2,3,4,5,6 and their sum"),
    N_(
        "Ten knots (m = 9) carry six cubic B-splines. The fourfold knot at 0 makes "
        "B_{0,3}(0) = 1; the sum is 1 on t_3 ≤ t < t_6, that is [0, 3) (the bar above), and below "
        "1 after, where B_{6,3}, … would be needed."
    ),
    Source(SRC, "4"),
)
def fig_4():
    panel = basis_panel(CAO4_KNOTS, 3, (-0.1, 6.1))
    # the axes end just over the unity bar; the legend, which the curves and the bar leave no
    # room for inside, goes over the plot in four columns
    panel.ylim = (-0.06, 1.2)
    panel.legend_columns = 4
    panel.legend_loc = "above"
    panel.series.append(  # the partition of unity t_3 ≤ t < t_6 = [0, 3), drawn
        Series(
            np.array([0.0, 3.0]),
            np.array([1.1, 1.1]),
            label=_("Σ = 1 on [t₃, t₆) = [0, 3)"),
            color=style.KNOT,
            linewidth=6.0,
            role="unity",
            meta={"interval": (0.0, 3.0)},
        )
    )
    panel.legend_inside = True  # the unity label is longer than the legend column
    return Graph([panel], size=(10.0, 4.2))


# -- Courbes B-Spline ---------------------------------------------------------------------------


@figure(
    N_("Cubic spline with 4 control points and uniform knots"),
    N_(
        "One cubic piece, for t_3 ≤ t ≤ t_4: it starts at (P₀+4P₁+P₂)/6 and ends at "
        "(P₁+4P₂+P₃)/6, far from P₀ and P₃. Four control points need m + 1 = n + k + 1 = 8 "
        "knots t_0…t_7 (the text says 7)."
    ),
    Source(SRC, "5"),
)
def fig_5():
    config = load_json("cao_spline4.json")
    curve = BSplineCurve(config["knot_vector_t"], config["degree_t"], config["control_points"])
    count = len(config["knot_vector_t"])
    text = _("{count} knots t = 0, 1, …, {last} (the text says 7)", last=count - 1, count=count)
    return spline_scene(curve, plane_view((-0.6, 5.6), (-0.6, 3.9)), extra=[note((2.5, 0.5), text)])


@figure(
    N_("Cubic spline with 9 control points and 13 uniform knots"),
    N_(
        "Knots t_0…t_12 give six cubic pieces on t_3 ≤ t ≤ t_9; each piece S_i uses only "
        "P_i…P_{i+3} (the α form), and consecutive pieces join with equal position, tangent and "
        "second derivative (C²)."
    ),
    Source(SRC, "6"),
)
def fig_6():
    curve = BSplineCurve(uniform_knots(13), 3, control_points("cao_polygon9"))
    return spline_scene(curve, plane_view((-1.0, 11.0), (-1.8, 6.2)), size=(1000, 760))


@figure(
    N_("Cubic spline, the 10-point polygon of FIG. 2, 14 uniform knots"),
    N_(
        "Uniform knots t_0…t_13: seven cubic pieces on t_3 ≤ t ≤ t_10. Unlike the Bézier curve "
        "of FIG. 2 the spline follows the polygon closely, but it does not reach P₀ or P₉."
    ),
    Source(SRC, "7"),
)
def fig_7():
    curve = BSplineCurve(uniform_knots(14), 3, control_points("cao_polygon10"))
    return spline_scene(curve, plane_view((-1.0, 13.0), (-1.5, 6.0)), size=(1000, 620))


CAO8_KNOTS = [0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7, 7]


@figure(
    N_("Cubic spline, the same polygon, knots 0 0 0 0 1 2 3 4 5 6 7 7 7 7"),
    N_(
        "Fourfold end knots clamp the spline: it starts at P₀ and ends at P₉, tangent to the "
        "first and last legs, and in between follows the polygon like the uniform spline of "
        "FIG. 7 (thin green), much closer than the Bézier curve of FIG. 2 (thin grey)."
    ),
    Source(SRC, "8"),
)
def fig_8():
    P = control_points("cao_polygon10")
    curve = BSplineCurve(CAO8_KNOTS, 3, P)
    uniform = BSplineCurve(uniform_knots(14), 3, P)
    bezier = bezier_curve(P, np.linspace(0.0, 1.0, BEZIER_SAMPLES + 1))
    green = style.basis_color(2)
    extra = [
        Polyline(bezier, color=HULL, width=2.2, role="compare_bezier"),
        Polyline(uniform(uniform.sample(PER_SPAN)), color=green, width=2.2, role="compare_uniform"),
        *key_entry((-0.8, 5.7), _("Bézier curve (FIG. 2)"), HULL, 0.6),  # a row above the data
        *key_entry((5.9, 5.7), _("uniform knots (FIG. 7)"), green, 0.6),
    ]
    # off the grid lines (P₀ and S(t₃) lie on y = 0)
    view = plane_view((-1.0, 13.0), (-1.5, 6.0))
    scene = spline_scene(curve, view, size=(1000, 620), extra=extra)
    prefer(scene.layers, {"t₅": (-1.0, 0.0)})  # inside the bend, clear of the leg P₃P₄
    return scene


def prefer(layers, directions: dict) -> None:
    """The labels named in ``directions`` placed preferably on that side (dx, dy) of their
    points; the placer still finds the nearest spot clear of everything there."""
    for lab in layers:
        if isinstance(lab, Label) and lab.text in directions:
            lab.direction = directions[lab.text]


def key_entry(at, text: str, color: str, length: float = 0.8):
    """A key line: a sample of the line (``length`` data units) and its text to the right, kept
    where it is put (in a row clear of the data; tests check nothing lies under it)."""
    x, y = at
    sample = Polyline(np.array([[x, y], [x + length, y]]), color=color, width=2.2, role="key")
    half = text_size(text, 14)[0] / 2 + 6  # pixels: a label is centred on its point
    return [sample, Label(np.array([x + length + 0.15, y]), text, color=color, size=14,
                          offset=(half, 0.0), role="key_label", placed=True)]  # fmt: skip


# -- Courbe spline fermée -----------------------------------------------------------------------


def periodic_note(k: int) -> Label:
    """cao-9/10: the figure wraps n + k points, not the text’s n' = n + k + 1."""
    text = _("n′ = n + k = {wrapped} points\n(the text: n + k + 1)", wrapped=5 + k)
    return note((2.4, 1.5), text)  # between the grid lines y = 1 and 2


@figure(
    N_("Periodic spline of degree 2 with 5 control points"),
    N_(
        "The closed quadratic spline touches the midpoint of every side of the pentagon and is "
        "C¹. With P_{i+n} = P_i the uniform spline closes on itself after n = 5 pieces. (The "
        "text’s n′ = n + k + 1 wrapped points would run one piece past the period; n + k close "
        "it once.)"
    ),
    Source(SRC, "9"),
)
def fig_9():
    curve = periodic_curve(control_points("cao_periodic5"), 2)
    return spline_scene(
        curve,
        plane_view((-2.2, 7.2), (-2.0, 6.0)),
        size=(1000, 766),  # the plot 896 px wide, as with the 60-px top band and 800 px
        closed=True,
        n_labels=5,
        extra=[periodic_note(2)],
    )


@figure(
    N_("Periodic spline of degree 3 with 5 control points"),
    N_(
        "The closed cubic spline is C² everywhere, the join included, and keeps further inside "
        "the polygon than the quadratic of FIG. 9 (thin green). With P_{i+n} = P_i the uniform "
        "spline closes on itself after n = 5 pieces. (The text’s n′ = n + k + 1 wrapped points "
        "would run one piece past the period; n + k close it once.)"
    ),
    Source(SRC, "10"),
)
def fig_10():
    P = control_points("cao_periodic5")
    curve = periodic_curve(P, 3)
    quadratic = periodic_curve(P, 2)
    green = style.basis_color(2)
    extra = [
        Polyline(quadratic(quadratic.sample(PER_SPAN)), color=green, width=2.0,
                 role="compare_quadratic"),
        *key_entry((-1.9, 5.5), _("degree 2 (FIG. 9)"), green),
        periodic_note(3),
    ]  # fmt: skip
    return spline_scene(
        curve,
        plane_view((-2.2, 7.2), (-2.0, 6.0)),
        size=(1000, 766),
        closed=True,
        n_labels=5,
        extra=extra,
    )


if __name__ == "__main__":
    from bsviz.app.cli import run_lesson_main

    run_lesson_main(__file__)
