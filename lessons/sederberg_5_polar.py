"""Sederberg, chapter 5 (B-spline curves, polar form): Figures 5.1–5.26.

Every polar label is computed by :mod:`bsviz.geometry.blossom` (never typed); knot-interval figures
use
:mod:`bsviz.geometry.intervals`. Construction points keep one colour per level
(``style.LEVEL_COLORS``) in
every figure, and the ratios the text states are written on the segments. Figures with a
construction also declare a walk (``bsviz walk sederberg-5.6``). Coordinates are bsviz's choice
(``data/sederberg_*.json``): the text gives knots and labels only.
Run on its own: ``python lessons/sederberg_5_polar.py --out DIR``.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from bsviz.figures import Panels, Source, Table, View2D, figure, load_json
from bsviz.figures.layout import subscript
from bsviz.figures.sketch import Sketch
from bsviz.figures.style import CONTROL, CURVE, KNOT, LEVEL_COLORS
from bsviz.geometry.blossom import (
    PolarLabel,
    bezier_labels,
    bezier_pieces,
    bezier_polar_value,
    boehm_steps,
    control_point_labels,
    cubic_bezier_pieces,
    cubic_insert_knot,
    de_boor_steps,
    de_casteljau_steps,
    insert_knot_steps,
    polar_value,
    with_dummy_knots,
)
from bsviz.geometry.casteljau import bezier_curve
from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.intervals import (
    KnotIntervals,
    curve_points,
    edge_division_points,
    elevate_degree_intervals,
    expand_split_interval,
    halve_intervals,
    interval_polar_labels,
    knot_intervals,
    split_interval,
    unwrap,
)
from bsviz.geometry.natural import curvature_comb, natural_cubic

SIZE = (1000, None)  # height follows each view's aspect
PANEL = (800, None)
GREY = "#909090"
INTERVAL = "#1f5f8b"  # knot-interval labels
RESULT = "#e377c2"  # a construction's result (Bézier polygon, degenerate piece): pink
FILES = ("sederberg_cubic.json", "sederberg_bezier.json", "sederberg_end.json")
IFILE = ("sederberg_intervals.json",)


def src(n) -> Source:
    return Source("sederberg", f"5.{n}")


# -- data and curves ----------------------------------------------------------------------------


def main_cubic():
    """Figure 5.3's cubic: knots 1..8 and six control points P(1,2,3)..P(6,7,8)."""
    d = load_json("sederberg_cubic.json")
    return [int(k) for k in d["knots"]], int(d["degree"]), np.array(d["control_points"], float)


def end_cubic():
    """Figure 5.10's cubic: knots [0,0,0,1,3,4,4,4] (Bézier end conditions)."""
    d = load_json("sederberg_end.json")
    return [int(k) for k in d["knots"]], int(d["degree"]), np.array(d["control_points"], float)


def intervals_data(key):
    return load_json("sederberg_intervals.json")[key]


def bspline(knots, degree, P) -> BSplineCurve:
    """The curve of a Sederberg knot vector (no dummy end knots)."""
    return BSplineCurve(with_dummy_knots(knots), degree, P)


def curve_samples(knots, degree, P, per_span=48) -> np.ndarray:
    c = bspline(knots, degree, P)
    return c(c.sample(per_span))


def bezier_samples(P, n=120) -> np.ndarray:
    return bezier_curve(np.asarray(P, float), np.linspace(0, 1, n))


def view(xlim, ylim) -> View2D:
    return View2D(xlim=tuple(xlim), ylim=tuple(ylim), axes=False)


def ratio_text(step) -> str:
    if step.ratio_text is not None:
        return step.ratio_text
    r = step.ratio
    return str(r) if isinstance(r, Fraction) else f"{float(r):.3g}"


def d_name(j) -> str:
    return "d" + subscript(j)


def p_name(j) -> str:
    return "P" + subscript(j)


# -- drawing helpers ----------------------------------------------------------------------------


def draw_control(sk: Sketch, P, labels=None, closed=False, center=None, size=16, color=CONTROL):
    """Control polygon (dashed red, hollow circles) and its labels, pushed outward."""
    sk.polygon(P, color=color, closed=closed)
    if labels is not None:
        sk.labels_outward(P, [str(x) for x in labels], color="#202020", size=size, center=center)


def draw_steps(sk: Sketch, con, steps=None, ratios=True, label_size=15, narrate=True):
    """One construction step per Step: parent segment, new point and label in the level colour.

    Level-1 labels go outside the control polygon, deeper levels inside it (toward the centroid
    of the initial points), each across the parent segment from its ratio.
    """
    center = np.mean([np.asarray(p, float) for _, p in con.initial], axis=0)
    for st in con.steps if steps is None else steps:
        if narrate:
            sk.begin_step(st.narrate())
        color = LEVEL_COLORS[st.level % len(LEVEL_COLORS)]
        a, b = (np.asarray(con.point(p), float) for p in st.parents)
        if st.level > 1:
            sk.segment(a, b, color, width=1.6)
        sk.points(st.point, color, size=12)
        normal = np.array([-(b - a)[1], (b - a)[0]])
        inward = normal @ (center - np.asarray(st.point, float)) > 0
        if inward != (st.level > 1):
            normal = -normal
        sk.label(st.point, str(st.label), color, label_size, prefer=normal)
        if ratios:  # the ratio beside its point, across the segment from the label
            sk.label(st.point, ratio_text(st), color, 12, prefer=-normal, role="ratio")


def curve_with_ticks(sk: Sketch, c: BSplineCurve, label_knots=False, per_span=48):
    t = c.sample(per_span)
    sk.curve(c(t))
    a, b = c.domain
    ks = [k for k in np.unique(c.knots) if a <= k <= b]
    sk.points(c(np.array(ks)), KNOT, size=11, hollow=True, role="knots")


def interval_label_edges(sk: Sketch, P, texts, closed, center=None, size=15):
    """Knot intervals on polygon edges (odd degree), each pushed outward from the polygon."""
    P = np.asarray(P, float)
    c = P.mean(axis=0) if center is None else center
    N = len(P)
    for e, text in enumerate(texts):
        a, b = P[e], P[(e + 1) % N]
        mid = 0.5 * (a + b)
        sk.label(mid, text, INTERVAL, size, prefer=mid - c, role="interval")


def interval_label_vertices(sk: Sketch, P, texts, center=None, size=15):
    P = np.asarray(P, float)
    c = P.mean(axis=0) if center is None else center
    for p, text in zip(P, texts, strict=True):
        sk.label(p, text, INTERVAL, size, prefer=p - c, role="interval")


def fmt(x) -> str:
    return f"{float(x):g}"


def periodic_curve_points(P, iv: KnotIntervals, per_span=48):
    s, Q = unwrap(P, iv)
    return curve_samples(s, iv.degree, Q, per_span)


def open_curve_points(P, iv: KnotIntervals, per_span=48):
    s, Q = unwrap(P, iv)
    return curve_samples(s, iv.degree, Q, per_span)


def bounds_view(points, pad=1.2, extra_top=0.0):
    A = np.concatenate([np.asarray(p, float)[:, :2] for p in points])
    lo, hi = A.min(axis=0) - pad, A.max(axis=0) + pad
    hi[1] += extra_top
    return view((np.floor(lo[0]), np.ceil(hi[0])), (np.floor(lo[1]), np.ceil(hi[1])))


# -- 5.1 the physical spline --------------------------------------------------------------------


def sketch_5_1() -> Sketch:
    d = intervals_data("fig_5_1")
    x, y = np.array(d["ducks_x"], float), np.array(d["ducks_y"], float)
    s = natural_cubic(x, y)
    t = np.linspace(x[0], x[-1], 400)
    sk = Sketch(view((-1, 17), (-1.5, 3.5)), SIZE, "Spline and ducks: the natural cubic spline")
    teeth_t = np.linspace(x[0], x[-1], 121)
    base, tips = curvature_comb(s, teeth_t, scale=2.0)
    for p, q in zip(base, tips, strict=True):
        sk.segment(p, q, "#b0b0b0", width=1.0, role="comb_tooth")
    sk.curve(tips, color="#ff7f0e", width=2.0, role="comb")
    sk.curve(np.column_stack([t, s(t)]), color=CURVE, width=5.0)
    sk.points(np.column_stack([x, y]), "#404040", size=22, hollow=False, role="ducks")
    for xi, yi in zip(x, y, strict=True):
        sk.label((xi, yi), "duck", "#404040", 14, prefer=(0, -1))
    k = int(np.argmax(np.linalg.norm(tips - base, axis=1)))
    sk.label(tips[k], "curvature comb", "#ff7f0e", 14, prefer=tips[k] - base[k])
    sk.label(
        (x[1] + x[2]) / 2 * np.array([1, 0]) + [0, s((x[1] + x[2]) / 2)],
        "spline",
        CURVE,
        15,
        prefer=(0, -1),
    )
    return sk


@figure(
    "sederberg-5.1",
    "Spline and ducks",
    "A draftsman's spline threaded between weights is the natural cubic interpolating spline "
    "through the duck positions; its curvature comb is continuous at every duck (κ = M/EI).",
    src(1),
    data=IFILE,
)
def fig_5_1():
    return sketch_5_1().scene()


# -- 5.2 Bézier curves in polar form -----------------------------------------------------------


@figure(
    "sederberg-5.2",
    "Bézier curves labelled using polar form",
    "A cubic Bézier curve over [a, b] has control points P(a,a,a), P(a,a,b), P(a,b,b), P(b,b,b); "
    "the curve point at t is P(t,t,t).",
    src(2),
    data=("sederberg_bezier.json",),
)
def fig_5_2():
    d = load_json("sederberg_bezier.json")["fig_5_2"]
    sk = Sketch(view((-1.5, 13.5), (-1.8, 6.5)), SIZE)
    allP = []
    for part in ("first", "second"):
        P = np.array(d[part]["control_points"], float)
        allP.append(P)
        sk.curve(bezier_samples(P))
        sk.polygon(P)
    P1, P2 = allP
    center = np.concatenate(allP).mean(axis=0)
    labels = (
        bezier_labels(3, tuple(d["first"]["interval"]))
        + bezier_labels(3, tuple(d["second"]["interval"]))[1:]
    )
    pts = np.concatenate([P1, P2[1:]])
    sk.labels_outward(pts, [str(x) for x in labels], center=center)
    for t, P, iv in ((1, P1, (0, 2)), (Fraction(5, 2), P2, (2, 3))):
        q = bezier_polar_value(P, [t, t, t], iv)
        sk.points(q, CURVE, size=10)
        sk.label(q, str(PolarLabel.of(t, t, t)), CURVE, 15, prefer=(0, -1))
    return sk.scene()


# -- 5.3 a B-spline labelled in polar form ------------------------------------------------------


def sketch_5_3(title=None, size=SIZE) -> Sketch:
    knots, n, P = main_cubic()
    sk = Sketch(view((-1.5, 23.5), (-1.5, 13.5)), size, title)
    c = bspline(knots, n, P)
    sk.polygon(P)
    for (_a, _b), Q in bezier_pieces(knots, n, P):
        sk.polygon(Q, color=GREY, dashed=False, markers=False, width=1.0, role="bezier_polygon")
    curve_with_ticks(sk, c)
    sk.labels_outward(P, [str(x) for x in control_point_labels(knots, n)])
    return sk


@figure(
    "sederberg-5.3",
    "B-spline curve labelled using polar form",
    "A cubic B-spline with knots 1..8: the i-th control point is the polar value of three "
    "consecutive knots; the curve is three Bézier pieces over [3,4], [4,5], [5,6].",
    src(3),
    data=FILES,
)
def fig_5_3():
    knots, n, P = main_cubic()
    sk = sketch_5_3()
    for (a, b), _Q in bezier_pieces(knots, n, P):
        m = bspline(knots, n, P)(np.array([(float(a) + float(b)) / 2]))[0]
        sk.label(m, f"[{a},{b}]", CURVE, 14, prefer=(0, -1), role="span")
    return sk.scene()


# -- 5.4 affine map property --------------------------------------------------------------------


@figure(
    "sederberg-5.4",
    "Affine map property of polar values",
    "Varying one argument of a polar value moves it along a line at constant speed: P(0,t,1) "
    "runs from P(0,0,1) to P(0,1,1) in equal steps for equal steps of t.",
    src(4),
    data=("sederberg_bezier.json",),
)
def fig_5_4():
    P = np.array(load_json("sederberg_bezier.json")["fig_5_4"]["control_points"], float)
    sk = Sketch(view((-1.5, 11.5), (-1.5, 7.5)), SIZE)
    sk.curve(bezier_samples(P), width=2.0)
    sk.polygon(P)
    sk.labels_outward(P, [str(x) for x in bezier_labels(3)])
    a, b = P[1], P[2]
    sk.segment(a, b, LEVEL_COLORS[1], width=3.0, role="affine_line")
    normal = np.array([-(b - a)[1], (b - a)[0]])
    normal /= np.linalg.norm(normal)
    for k in range(5):
        t = Fraction(k, 4)
        q = bezier_polar_value(P, [0, t, 1])
        sk.segment(q - 0.25 * normal, q + 0.25 * normal, LEVEL_COLORS[1], width=2.0, role="tick")
        if 0 < k < 4:
            sk.points(q, LEVEL_COLORS[1], size=11)
            sk.label(q, str(PolarLabel.of(0, t, 1)), LEVEL_COLORS[1], 14, prefer=-normal)
        sk.label(q, f"t={t}", "#404040", 13, prefer=normal, role="tick_label")
    return sk.scene()


# -- 5.5 de Casteljau subdivision ---------------------------------------------------------------


def casteljau_construction():
    d = load_json("sederberg_bezier.json")["fig_5_5"]
    P = np.array(d["control_points"], float)
    return P, de_casteljau_steps(P, d["t"], symbol="t")


def sketch_5_5() -> Sketch:
    P, con = casteljau_construction()
    sk = Sketch(view((-1.5, 11.5), (-1.5, 8.0)), SIZE, "Subdivision at t = 0.4")
    sk.curve(bezier_samples(P))
    draw_control(sk, P, bezier_labels(3))
    draw_steps(sk, con)
    return sk


@figure(
    "sederberg-5.5",
    "Subdividing a cubic Bézier curve",
    "The de Casteljau algorithm derived from polar values: three steps replace one argument at a "
    "time by t, ending at P(t,t,t); the two halves P(0,0,0)…P(t,t,t) and P(t,t,t)…P(1,1,1) "
    "are Bézier polygons of the same curve.",
    src(5),
    data=("sederberg_bezier.json",),
    steps=lambda: sketch_5_5().walk(),
)
def fig_5_5():
    return sketch_5_5().scene()


# -- 5.6, 5.7 Böhm's algorithm ------------------------------------------------------------------


def boehm_construction():
    knots, n, P = main_cubic()
    return knots, n, P, boehm_steps(knots, n, P, (3, 4))


def sketch_boehm(first_only: bool) -> Sketch:
    knots, n, P, con = boehm_construction()
    title = "First step: the interior points" if first_only else "Second step: the end points"
    sk = Sketch(view((-1.5, 23.5), (-1.5, 13.5)), (1400, None), title)
    c = bspline(knots, n, P)
    sk.curve(c(c.sample(48)), width=2.0)
    draw_control(sk, P, control_point_labels(knots, n))
    interior = {str(x) for x in con.result_labels[1:-1]}
    steps = [st for st in con.steps if str(st.label) in interior] if first_only else con.steps
    draw_steps(sk, con, steps)
    if not first_only:
        sk.polygon(
            con.result,
            color=RESULT,
            dashed=False,
            markers=False,
            width=2.0,
            role="bezier_polygon",
        )
    return sk


@figure(
    "sederberg-5.6",
    "First step in Böhm algorithm",
    "To find the Bézier points over [3,4], P(3,3,4) is 1/3 and P(3,4,4) 2/3 of the way from "
    "P(2,3,4) to P(3,4,5): the affine rule replaces the knot 2 or 5 by 3 or 4.",
    src(6),
    data=FILES,
    steps=lambda: sketch_boehm(False).walk(),
)
def fig_5_6():
    return sketch_boehm(True).scene()


@figure(
    "sederberg-5.7",
    "Second step in Böhm algorithm",
    "The auxiliary points P(2,3,3) and P(4,4,5), then P(3,3,3) and P(4,4,4) halfway between "
    "their neighbours: the Bézier polygon over [3,4] (pink) defines the B-spline there.",
    src(7),
    data=FILES,
    steps=lambda: sketch_boehm(False).walk(),
)
def fig_5_7():
    return sketch_boehm(False).scene()


# -- 5.8 double knot ----------------------------------------------------------------------------

DOUBLE_KNOTS = [1, 2, 3, 5, 5, 6, 7, 8]  # knot 4 moved onto 5 (see the report in the tests)


def sketch_double(knots, title) -> Sketch:
    _, n, P = main_cubic()
    sk = Sketch(view((-1.5, 23.5), (-1.5, 13.5)), PANEL, title)
    c = bspline(knots, n, P)
    sk.polygon(P)
    for (_a, _b), Q in bezier_pieces(knots, n, P):
        sk.polygon(Q, color=GREY, dashed=False, markers=False, width=1.0, role="bezier_polygon")
    curve_with_ticks(sk, c)
    sk.labels_outward(P, [str(x) for x in control_point_labels(knots, n)], size=14)
    return sk


@figure(
    "sederberg-5.8",
    "Double knot",
    "Moving two knots together makes the Bézier piece between them degenerate: with knots "
    "[1,2,3,5,5,6,7,8] the piece over [5,5] is the single point P(5,5,5), where the curve is "
    "only C¹.",
    src(8),
    data=FILES,
)
def fig_5_8():
    knots, n, P = main_cubic()
    a = sketch_double(knots, "(a) knots 1,2,3,4,5,6,7,8")
    b = sketch_double(DOUBLE_KNOTS, "(b) knots 1,2,3,5,5,6,7,8")
    q = polar_value(DOUBLE_KNOTS, n, P, [5, 5, 5])
    b.points(q, RESULT, size=14, role="degenerate")
    b.label(q, str(PolarLabel.of(5, 5, 5)), RESULT, 15, prefer=(0, -1))
    return Panels([a.scene(), b.scene()], cols=2)


# -- 5.9 periodic B-spline ----------------------------------------------------------------------


def periodic_data():
    d = intervals_data("periodic")
    P = np.array(d["control_points"], float)
    return P, KnotIntervals(3, d["intervals"], periodic=True)


@figure(
    "sederberg-5.9",
    "Periodic B-spline",
    "A periodic cubic B-spline closes on itself: its first three control points are repeated at "
    "the end, and its knot intervals repeat with the period (the first four equal the last four).",
    src(9),
    data=IFILE,
)
def fig_5_9():
    P, iv = periodic_data()
    s, Q = unwrap(P, iv)
    sk = Sketch(view((-2, 13), (-2, 10.5)), SIZE, "knots " + ",".join(fmt(k) for k in s))
    curve_with_ticks(sk, bspline(s, 3, Q))
    sk.polygon(P, closed=True)
    N = len(P)
    names = [f"{p_name(i)} = {p_name(i + N)}" if i < 3 else p_name(i) for i in range(N)]
    sk.labels_outward(P, names)
    return sk.scene()


# -- 5.10–5.12 Bézier end conditions and knot insertion -----------------------------------------


@figure(
    "sederberg-5.10",
    "Bézier end condition",
    "With a triple knot at each end ([0,0,0,1,3,4,4,4]) the end control points P(0,0,0) and "
    "P(4,4,4) are already Bézier points: the curve interpolates them, tangent to the polygon.",
    src(10),
    data=FILES,
)
def fig_5_10():
    knots, n, P = end_cubic()
    sk = Sketch(view((-1.5, 17.5), (-1.5, 7.5)), SIZE)
    curve_with_ticks(sk, bspline(knots, n, P))
    draw_control(sk, P, control_point_labels(knots, n))
    return sk.scene()


def insertion_rows():
    """Rows of Figure 5.11: old and new labels side by side, ordered by their mean argument."""
    knots, n, P = end_cubic()
    u = load_json("sederberg_end.json")["insert"]
    con = insert_knot_steps(knots, n, P, u)
    old = [str(x) for x in control_point_labels(knots, n)]
    new = [str(x) for x in con.result_labels]
    means = {}
    for lab in control_point_labels(knots, n) + con.result_labels:
        means[str(lab)] = float(np.mean(lab.values()))
    rows = []
    for lab in sorted(set(old) | set(new), key=lambda s: (means[s], s)):
        rows.append(["", lab if lab in old else "", lab if lab in new else ""])
    rows[0][0] = "control points"
    kv_old = "[" + ",".join(fmt(k) for k in knots) + "]"
    kv_new = "[" + ",".join(fmt(k) for k in con.knots) + "]"
    return [["knot vector", kv_old, kv_new], *rows], new, old


@figure(
    "sederberg-5.11",
    "Before and after",
    "Inserting the knot 2 into [0,0,0,1,3,4,4,4] replaces P(0,1,3) and P(1,3,4) by P(0,1,2), "
    "P(1,2,3) and P(2,3,4); the other control points stay.",
    src(11),
    data=FILES,
)
def fig_5_11():
    rows, new, old = insertion_rows()
    highlight = {}
    for r, row in enumerate(rows[1:], start=1):
        if row[2] and row[2] not in old:
            highlight[(r, 2)] = LEVEL_COLORS[1]
        if row[1] and row[1] not in new:
            highlight[(r, 1)] = CONTROL
    return Table(["", "Initial", "After knot insertion"], rows, "Figure 5.11", highlight)


def sketch_5_12() -> Sketch:
    knots, n, P = end_cubic()
    u = load_json("sederberg_end.json")["insert"]
    con = insert_knot_steps(knots, n, P, u)
    sk = Sketch(view((-1.5, 17.5), (-1.5, 7.5)), SIZE, f"Inserting the knot t = {u}")
    curve_with_ticks(sk, bspline(knots, n, P))
    sk.polygon(P)
    kept = {str(x) for x in con.result_labels}
    center = P.mean(axis=0)
    for lab, p in con.initial:
        color = "#202020" if str(lab) in kept else CONTROL
        sk.label(p, str(lab), color, 15, prefer=p - center)
    sk.polygon(
        con.result,
        color=LEVEL_COLORS[1],
        dashed=False,
        markers=False,
        width=2.0,
        role="new_polygon",
    )
    draw_steps(sk, con)
    return sk


@figure(
    "sederberg-5.12",
    "Knot insertion",
    "Knot insertion at t = 2: the new control points (green) lie on the old polygon's edges at "
    "the ratios the affine rule gives, and the new polygon defines the same curve.",
    src(12),
    data=FILES,
    steps=lambda: sketch_5_12().walk(),
)
def fig_5_12():
    return sketch_5_12().scene()


# -- 5.13 de Boor -------------------------------------------------------------------------------

DE_BOOR_T = 4.5


def sketch_5_13() -> Sketch:
    knots, n, P = main_cubic()
    con = de_boor_steps(knots, n, P, DE_BOOR_T, symbol="t")
    sk = Sketch(view((-1, 23), (-1, 13.5)), (1600, None), f"de Boor algorithm at t = {DE_BOOR_T}")
    c = bspline(knots, n, P)
    sk.curve(c(c.sample(48)), width=2.0)
    draw_control(sk, P, control_point_labels(knots, n))
    draw_steps(sk, con, ratios=False, label_size=15)  # the text states no ratios here
    return sk


@figure(
    "sederberg-5.13",
    "De Boor algorithm",
    "Inserting t three times evaluates the B-spline: each level replaces one more knot by t, and "
    "the last point P(t,t,t) is the curve point.",
    src(13),
    data=FILES,
    steps=lambda: sketch_5_13().walk(),
)
def fig_5_13():
    return sketch_5_13().scene()


# -- 5.14–5.17 knot intervals -------------------------------------------------------------------


def open_cubic():
    d = intervals_data("open_cubic")
    return [float(k) for k in d["knots"]], 3, np.array(d["control_points"], float)


def phantom_edges(sk: Sketch, P, iv: KnotIntervals, length=1.6):
    """End-condition intervals on short 'phantom' edges hanging off each end (Figure 5.14b)."""
    P = np.asarray(P, float)
    center = P.mean(axis=0)
    for end, nxt, value, j in ((P[0], P[1], iv.start[0], -1), (P[-1], P[-2], iv.end[0], len(iv.d))):
        u = (end - nxt) / np.linalg.norm(end - nxt)
        q = end + length * u
        sk.segment(end, q, GREY, width=1.5, dashed=True, role="phantom_edge")
        m = 0.5 * (end + q)
        sk.label(m, f"{d_name(j)}={fmt(value)}", INTERVAL, 14, prefer=m - center, role="interval")


@figure(
    "sederberg-5.14",
    "Sample cubic B-spline",
    "The same cubic (a) with polar labels and (b) with knot intervals on its edges, each the "
    "difference of two consecutive knots; one end-condition interval hangs off each end.",
    src(14),
    data=IFILE,
)
def fig_5_14():
    knots, n, P = open_cubic()
    iv = knot_intervals(knots, n)
    v = view((-3, 17.5), (-2.5, 8.5))
    a = Sketch(v, PANEL, "(a) knots " + ",".join(fmt(k) for k in knots))
    curve_with_ticks(a, bspline(knots, n, P))
    draw_control(a, P, control_point_labels(knots, n), size=14)
    b = Sketch(v, PANEL, "(b) knot intervals")
    curve_with_ticks(b, bspline(knots, n, P))
    b.polygon(P)
    texts = [f"{d_name(i)}={fmt(x)}" for i, x in enumerate(iv.d)]
    interval_label_edges(b, P, texts, closed=False, size=14)
    phantom_edges(b, P, iv)
    return Panels([a.scene(), b.scene()], cols=2)


def periodic_interval_scene(P, iv: KnotIntervals, title, names=True, size=PANEL, v=None):
    P = np.asarray(P, float)
    curve = periodic_curve_points(P, iv)
    sk = Sketch(v or bounds_view([P, curve], pad=1.8), size, title)
    s, Q = unwrap(P, iv)
    curve_with_ticks(sk, bspline(s, iv.degree, Q))
    sk.polygon(P, closed=True)
    if iv.degree % 2:
        texts = [f"{d_name(i)}={fmt(x)}" if names else fmt(x) for i, x in enumerate(iv.d)]
        interval_label_edges(sk, P, texts, closed=True, size=14)
    else:
        texts = [f"{d_name(i)}={fmt(x)}" if names else fmt(x) for i, x in enumerate(iv.d)]
        interval_label_vertices(sk, P, texts, size=14)
    return sk


@figure(
    "sederberg-5.15",
    "Periodic B-splines labelled with knot intervals",
    "Two periodic cubics on the same polygon, knot intervals on the edges: as d₁ grows from 1 "
    "to 3 the curve segment belonging to that edge lengthens.",
    src(15),
    data=IFILE,
)
def fig_5_15():
    d = intervals_data("fig_5_15")
    P = np.array(d["control_points"], float)
    v = view((-2, 11), (-2.5, 8.5))
    scenes = []
    for d1, tag in zip(d["d1"], "ab", strict=True):
        iv = KnotIntervals(3, [1, d1, 1, 1], periodic=True)
        scenes.append(periodic_interval_scene(P, iv, f"({tag}) d₁ = {d1}", v=v).scene())
    return Panels(scenes, cols=2)


@figure(
    "sederberg-5.16",
    "Periodic B-splines with double and triple knots",
    "A zero knot interval is a multiple knot: d₀ = 0 gives a double knot (C¹), d₀ = d₁ = 0 a "
    "triple knot where the curve passes through a control point (C⁰).",
    src(16),
    data=IFILE,
)
def fig_5_16():
    d = intervals_data("fig_5_15")
    P = np.array(d["control_points"], float)
    v = view((-2, 11), (-2.5, 8.5))
    a = periodic_interval_scene(
        P, KnotIntervals(3, [0, 1, 1, 1], periodic=True), "(a) d₀ = 0: double knot", v=v
    )
    b = periodic_interval_scene(
        P, KnotIntervals(3, [0, 0, 1, 1], periodic=True), "(b) d₀ = d₁ = 0: triple knot", v=v
    )
    return Panels([a.scene(), b.scene()], cols=2)


def interval_text(text: str) -> str:
    """'P(-d_3,0,d_0+d_1)' → 'P(−d₃,0,d₀+d₁)' (subscripts in the scenes' font)."""
    out, k = [], 0
    while k < len(text):
        if text.startswith("d_", k):
            j = k + 2
            while j < len(text) and text[j].isdigit():
                j += 1
            out.append("d" + subscript(text[k + 2 : j]))
            k = j
        else:
            out.append("−" if text[k] == "-" else text[k])
            k += 1
    return "".join(out)


@figure(
    "sederberg-5.17",
    "Inferring polar labels from knot intervals",
    "With the knot origin at P₀, each polar label is a sum of knot intervals: (a) the intervals "
    "on the edges, (b) the labels they imply.",
    src(17),
    data=IFILE,
)
def fig_5_17():
    P = np.array(intervals_data("fig_5_17")["control_points"], float)
    iv = KnotIntervals(3, [1, 1, 1, 1], periodic=True)
    v = view((-12, 20), (-2.5, 8.5))
    a = Sketch(v, (1000, None), "(a) knot intervals")
    a.polygon(P, closed=True)
    interval_label_edges(a, P, [d_name(i) for i in range(4)], closed=True)
    a.labels_outward(P, [p_name(i) for i in range(4)])
    b = Sketch(v, (1000, None), "(b) polar labels, origin at P₀")
    b.polygon(P, closed=True)
    b.labels_outward(P, [interval_text(x) for x in interval_polar_labels(iv)], size=14)
    return Panels([a.scene(), b.scene()], cols=2)


# -- 5.18 knot insertion with knot intervals ----------------------------------------------------


def fig_5_18_data():
    d = intervals_data("fig_5_18")
    P = np.array(d["control_points"], float)
    iv = KnotIntervals(3, d["intervals"], d["start"], d["end"])
    return P, iv, int(d["split"]), Fraction(d["t"]).limit_denominator(100)


def sketch_5_18a() -> Sketch:
    P, iv, j, t = fig_5_18_data()
    v = view((-1.5, 13.5), (-2.0, 8.5))
    sk = Sketch(v, PANEL, "(a) edges split d₋₁:d₀:d₁, d₀:d₁:d₂, d₁:d₂:d₃")
    curve_with_ticks(sk, _open_curve(P, iv))
    sk.polygon(P)
    sk.labels_outward(P, [p_name(i) for i in range(len(P))])
    center = P.mean(axis=0)
    for e, pts in enumerate(edge_division_points(P, iv)):
        sk.points(pts, LEVEL_COLORS[1], size=10, role="division")
        ends = [P[e], *pts, P[e + 1]]
        for q in range(3):
            m = 0.5 * (ends[q] + ends[q + 1])
            sk.label(m, d_name(e - 1 + q), INTERVAL, 13, prefer=m - center, role="interval")
    return sk


def _open_curve(P, iv):
    s, Q = unwrap(P, iv)
    return bspline(s, 3, Q)


def sketch_5_18b() -> Sketch:
    P, iv, j, t = fig_5_18_data()
    newP, newiv = split_interval(P, iv, j, float(t))
    v = view((-1.5, 13.5), (-2.0, 8.5))
    sk = Sketch(v, PANEL, f"(b) d₁ split at t = {t}: P₁, P₂ → A, B, C")
    curve_with_ticks(sk, _open_curve(P, iv))
    sk.polygon(P)
    sk.labels_outward(P, [p_name(i) for i in range(len(P))])
    center = P.mean(axis=0)
    divisions = edge_division_points(P, iv)
    for pts in divisions:  # the d_{i-1}:d_i:d_{i+1} division points of (a), lightly
        sk.points(pts, GREY, size=8, role="division")
    o = iv.offset
    for k, name in enumerate("ABC"):
        e = j + o - 2 + k  # the edges carrying d_j
        ends = [P[e], *divisions[e], P[e + 1]]
        seg = j + o - e  # which third of the edge is d_j
        a, b = ends[seg], ends[seg + 1]
        q = newP[e + 1]
        edge_frac = np.linalg.norm(q - P[e]) / np.linalg.norm(P[e + 1] - P[e])
        sk.begin_step(
            f"{name} lies {t} of the way along the {d_name(j)} part of edge "
            f"{p_name(e)}{p_name(e + 1)} ({edge_frac:.3g} of the whole edge)"
        )
        sk.segment(a, b, LEVEL_COLORS[1], width=3.0, role="split_segment")
        sk.points(q, LEVEL_COLORS[1], size=13)
        normal = np.array([-(b - a)[1], (b - a)[0]])
        if normal @ (q - center) < 0:
            normal = -normal
        sk.label(q, name, LEVEL_COLORS[1], 17, prefer=-normal)
        sk.label(q, str(t), LEVEL_COLORS[1], 12, prefer=normal, role="ratio")
    sk.begin_step("A, B, C replace P₁ and P₂: the new polygon P₀ A B C P₃ defines the same curve")
    sk.polygon(
        newP, color=LEVEL_COLORS[1], dashed=False, markers=False, width=2.0, role="new_polygon"
    )
    return sk


@figure(
    "sederberg-5.18",
    "Knot insertion on a cubic B-spline",
    "Knot insertion with knot intervals: (a) each edge is split in proportion to the three "
    "intervals around it; (b) splitting d₁ at t = 1/3 puts A, B, C 1/3 of the way along each "
    "part labelled d₁, and they replace P₁, P₂.",
    src(18),
    data=IFILE,
    steps=lambda: sketch_5_18b().walk(),
)
def fig_5_18():
    return Panels([sketch_5_18a().scene(), sketch_5_18b().scene()], cols=2)


# -- 5.19, 5.20 interval halving ----------------------------------------------------------------


def sketch_5_19() -> Sketch:
    d = intervals_data("fig_5_19")
    P = np.array(d["control_points"], float)
    iv = KnotIntervals(2, d["intervals"])
    Q, qiv = halve_intervals(P, iv)
    sk = Sketch(view((-1.5, 15.5), (-2.0, 8.0)), SIZE, "Interval halving, quadratic (eq. 5.3)")
    curve_with_ticks(sk, _curve_of(P, iv))
    sk.polygon(P)
    sk.labels_outward(P, [f"{p_name(i)} (d{subscript(i)}={fmt(x)})" for i, x in enumerate(iv.d)])
    color = LEVEL_COLORS[1]
    center = P.mean(axis=0)
    for k, q in enumerate(Q):
        i = k // 2
        a, b = P[i], P[i + 1]
        f = np.linalg.norm(q - a) / np.linalg.norm(b - a)
        sk.begin_step(
            f"Q{subscript(k)} lies {Fraction(f).limit_denominator(64)} of the way from "
            f"{p_name(i)} to {p_name(i + 1)} (eq. 5.3)"
        )
        sk.points(q, color, size=12)
        sk.label(q, "Q" + subscript(k), color, 15, prefer=center - q)
    sk.begin_step("The new polygon Q₀…Q₇ defines the same curve, every interval halved")
    sk.polygon(Q, color=color, dashed=False, markers=False, width=2.0, role="new_polygon")
    return sk


def _curve_of(P, iv):
    s, Q = unwrap(P, iv)
    return bspline(s, iv.degree, Q)


@figure(
    "sederberg-5.19",
    "Interval halving for a non-uniform quadratic B-spline curve",
    "Cutting every knot interval in half generalises Chaikin's algorithm: each edge gets two new "
    "points whose positions depend on the intervals of its two ends (eq. 5.3).",
    src(19),
    data=IFILE,
    steps=lambda: sketch_5_19().walk(),
)
def fig_5_19():
    return sketch_5_19().scene()


def sketch_5_20() -> Sketch:
    P, iv = periodic_data()
    Q, qiv = halve_intervals(P, iv)
    N = len(P)
    sk = Sketch(view((-2, 13), (-2, 10.5)), SIZE, "Interval halving, periodic cubic (eq. 5.4, 5.5)")
    curve_with_ticks(sk, _curve_of(P, iv))
    sk.polygon(P, closed=True)
    sk.labels_outward(P, [p_name(i) for i in range(N)])
    interval_label_edges(
        sk, P, [f"{d_name(i)}={fmt(x)}" for i, x in enumerate(iv.d)], True, size=13
    )
    center = P.mean(axis=0)
    for i in range(N):  # edge points, eq. 5.4
        q = Q[2 * i + 1]
        a, b = P[i], P[(i + 1) % N]
        f = np.linalg.norm(q - a) / np.linalg.norm(b - a)
        sk.begin_step(
            f"Q{subscript(2 * i + 1)} lies {Fraction(f).limit_denominator(64)} of the way from "
            f"{p_name(i)} to {p_name((i + 1) % N)} (eq. 5.4)"
        )
        sk.points(q, LEVEL_COLORS[1], size=12)
        sk.label(q, "Q" + subscript(2 * i + 1), LEVEL_COLORS[1], 14, prefer=center - q)
    for i in range(N):  # vertex points, eq. 5.5
        q = Q[2 * i]
        left, right = Q[(2 * i - 1) % (2 * N)], Q[2 * i + 1]
        dm, di = iv[i - 1], iv[i]
        m = (di * left + dm * right) / (dm + di)
        sk.begin_step(
            f"Q{subscript(2 * i)} lies halfway between {p_name(i)} and the point "
            f"{Fraction(dm / (dm + di)).limit_denominator(64)} of the way from "
            f"Q{subscript((2 * i - 1) % (2 * N))} to Q{subscript(2 * i + 1)} (eq. 5.5)"
        )
        sk.segment(left, right, LEVEL_COLORS[2], width=0.8, role="construction_line")
        sk.segment(P[i], m, LEVEL_COLORS[2], width=1.0, dashed=True, role="construction_line")
        sk.points(q, LEVEL_COLORS[2], size=12)
        sk.label(q, "Q" + subscript(2 * i), LEVEL_COLORS[2], 14, prefer=center - q)
    sk.begin_step("The new polygon Q₀…Q₁₁ defines the same curve, every interval halved")
    sk.polygon(
        Q,
        color=LEVEL_COLORS[2],
        dashed=False,
        markers=False,
        width=2.0,
        closed=True,
        role="new_polygon",
    )
    return sk


@figure(
    "sederberg-5.20",
    "Interval halving for a non-uniform cubic B-spline curve",
    "Halving every interval of a periodic cubic: a new point on each edge (eq. 5.4), then a new "
    "point for each old vertex (eq. 5.5); the refined polygon defines the same curve.",
    src(20),
    data=IFILE,
    steps=lambda: sketch_5_20().walk(),
)
def fig_5_20():
    return sketch_5_20().scene()


# -- 5.21, 5.22 degree elevation ----------------------------------------------------------------


def elevation_scene(P, iv, title, v, closed):
    sk = Sketch(v, PANEL, title)
    curve_with_ticks(sk, _curve_of(P, iv))
    sk.polygon(P, closed=closed)
    texts = [fmt(x) if len(iv.d) > 8 else f"{d_name(i)}={fmt(x)}" for i, x in enumerate(iv.d)]
    if iv.degree % 2:
        interval_label_edges(sk, P, texts, closed=closed, size=13)
    else:
        interval_label_vertices(sk, P, texts, size=13)
    return sk.scene()


@figure(
    "sederberg-5.21",
    "Degree elevating a degree one and degree two B-spline",
    "Degree elevation keeps the curve and turns the knot intervals d₁, d₂, … into d₁, 0, d₂, 0, "
    "…: (a, b) degree 1 → 2 adds the edge midpoints; (c, d) degree 2 → 3 by eq. 5.9.",
    src(21),
    data=IFILE,
)
def fig_5_21():
    d = intervals_data("fig_5_21")
    P1 = np.array(d["linear"]["control_points"], float)
    iv1 = KnotIntervals(1, d["linear"]["intervals"])
    E1, e1 = elevate_degree_intervals(P1, iv1)
    P2 = np.array(d["quadratic"]["control_points"], float)
    iv2 = KnotIntervals(2, d["quadratic"]["intervals"], periodic=True)
    E2, e2 = elevate_degree_intervals(P2, iv2)
    va = view((-1.5, 12.5), (-1.5, 6.5))
    vc = view((-2, 12.5), (-2.0, 10))
    return Panels(
        [
            elevation_scene(P1, iv1, "(a) degree 1", va, False),
            elevation_scene(E1, e1, "(b) elevated to degree 2", va, False),
            elevation_scene(P2, iv2, "(c) degree 2, periodic", vc, True),
            elevation_scene(E2, e2, "(d) elevated to degree 3 (eq. 5.9)", vc, True),
        ],
        cols=2,
    )


@figure(
    "sederberg-5.22",
    "Degree elevating a degree three B-spline",
    "Degree elevation of a periodic cubic to degree 4: a new point for each edge and one for "
    "each vertex; the knot intervals become d₀, 0, d₁, 0, … and the curve is unchanged.",
    src(22),
    data=IFILE,
)
def fig_5_22():
    P, iv = periodic_data()
    E, e = elevate_degree_intervals(P, iv)
    v = view((-2, 13), (-2, 10.5))
    return Panels(
        [
            elevation_scene(P, iv, "(a) degree 3", v, True),
            elevation_scene(E, e, "(b) elevated to degree 4", v, True),
        ],
        cols=2,
    )


# -- 5.23, 5.24 split-interval notation ---------------------------------------------------------


def square_data():
    d = intervals_data("square")
    return np.array(d["control_points"], float), KnotIntervals(3, d["intervals"], periodic=True)


def split_scenes(parts, j=0):
    P, iv = square_data()
    v = view((-2.5, 10.5), (-2.5, 8.5))
    texts = [f"{d_name(i)}={fmt(x)}" for i, x in enumerate(iv.d)]
    a = Sketch(v, PANEL, f"(a) top edge interval {fmt(iv.d[j])}")
    curve_with_ticks(a, _curve_of(P, iv))
    a.polygon(P, closed=True)
    interval_label_edges(a, P, texts, closed=True)
    b = Sketch(v, PANEL, "(b) written " + ",".join(fmt(p) for p in parts))
    curve_with_ticks(b, _curve_of(P, iv))
    b.polygon(P, closed=True)
    texts_b = list(texts)
    texts_b[j] = ", ".join(fmt(p) for p in parts)
    interval_label_edges(b, P, texts_b, closed=True)
    E, e = expand_split_interval(P, iv, j, parts)
    c = Sketch(v, PANEL, "(c) expanded form")
    curve_with_ticks(c, _curve_of(E, e))
    c.polygon(E, closed=True)
    interval_label_edges(c, E, [fmt(x) for x in e.d], closed=True, size=14)
    return [a, b, c], (P, iv, E, e)


@figure(
    "sederberg-5.23",
    "Cubic B-spline with two knot intervals on one edge",
    "Split-interval notation: the top edge's interval 3 is written as 1, 2; the expanded form "
    "performs the knot insertion and gives the same curve.",
    src(23),
    data=IFILE,
)
def fig_5_23():
    sketches, _ = split_scenes([1, 2], 0)
    return Panels([s.scene() for s in sketches], cols=3)


@figure(
    "sederberg-5.24",
    "Four knot intervals on one edge, expressing the de Boor algorithm",
    "Writing the top interval as 1, 0, 0, 2 inserts a triple knot: the expanded form passes "
    "through one of its control points, the curve point the de Boor algorithm computes.",
    src(24),
    data=IFILE,
)
def fig_5_24():
    d = intervals_data("fig_5_24")
    sketches, (P, iv, E, e) = split_scenes(d["parts"], d["split"])
    c = sketches[2]
    s, Q = unwrap(P, iv)
    knot = s[iv.offset + d["split"]] + d["parts"][0]
    point = curve_points(P, iv, [knot])[0]  # periodic: the parameter is taken modulo the period
    c.points(point, LEVEL_COLORS[3], size=14, role="de_boor_point")
    c.label(point, str(PolarLabel.of("t", "t", "t")), LEVEL_COLORS[3], 15, prefer=(0, -1))
    return Panels([s.scene() for s in sketches], cols=3)


# -- 5.25, 5.26 cubic closed forms --------------------------------------------------------------


def cubic_525():
    d = intervals_data("fig_5_25")
    return [float(k) for k in d["knots"]], np.array(d["control_points"], float), int(d["i"])


def p_i(k: int) -> str:
    """Sederberg's P_{i+k} (k relative to the extracted curve's index i)."""
    return "Pᵢ" + (subscript(f"{k:+d}") if k else "")


def sketch_5_25() -> Sketch:
    knots, P, i = cubic_525()
    pieces = cubic_bezier_pieces(knots, P)
    Qs = pieces[i - 1]
    a, b = knots[i + 1], knots[i + 2]  # k_i, k_{i+1} (Sederberg numbering from k_{-1})
    con = boehm_steps(knots, 3, P, (a, b))
    sk = Sketch(
        view((-1.5, 16.5), (-1.5, 10.5)),
        (1400, None),
        f"Bézier curve i over [kᵢ, kᵢ₊₁] = [{fmt(a)}, {fmt(b)}]",
    )
    c = bspline(knots, 3, P)
    sk.curve(c(c.sample(48)), width=2.0)
    sk.polygon(P)
    sk.labels_outward(P, [p_i(k) for k in range(-1, 5)])
    names = {str(lab): f"Q{subscript(j)}" for j, lab in enumerate(con.result_labels)}
    eqs = {"Q₀": "5.11", "Q₁": "5.10", "Q₂": "5.12", "Q₃": "5.13"}
    for st in con.steps:
        name = names.get(str(st.label))
        pa, pb = (np.asarray(con.point(p), float) for p in st.parents)
        who = [names.get(str(p)) or _p_of(p, knots, i) for p in st.parents]
        what = name or "an auxiliary point"
        text = f"{what} lies {ratio_text(st)} of the way from {who[0]} to {who[1]}"
        sk.begin_step(text + (f" (eq. {eqs[name]})" if name else ""))
        color = LEVEL_COLORS[st.level]
        if st.level > 1:
            sk.segment(pa, pb, color, width=1.6)
        sk.points(st.point, color, size=12)
        normal = np.array([-(pb - pa)[1], (pb - pa)[0]])
        if name:
            sk.label(st.point, name, color, 17, prefer=normal)
        sk.label(st.point, ratio_text(st), color, 12, prefer=-normal, role="ratio")
    sk.begin_step("Q₀…Q₃ is the Bézier curve of the B-spline over [kᵢ, kᵢ₊₁]")
    sk.polygon(Qs, color=RESULT, dashed=False, markers=False, width=2.0, role="bezier_polygon")
    sk.curve(bezier_samples(Qs), color=RESULT, width=4.0, role="bezier_curve")
    return sk


def _p_of(label, knots, i) -> str:
    """The name P_{i+k} of a control point given by its polar label."""
    for j, lab in enumerate(control_point_labels(knots, 3)):
        if str(lab) == str(label):
            return p_i(j + 1 - i)  # control point j (0-based) is P_{j+1}
    return str(label)


@figure(
    "sederberg-5.25",
    "Extracting a Bézier curve from a B-spline",
    "The i-th Bézier curve Q₀…Q₃ of a cubic B-spline from P_{i−1}…P_{i+4} by the closed forms "
    "eq. 5.10–5.13: Q₁, Q₂ divide the edge P_{i+1}P_{i+2}, Q₀ and Q₃ lie between them and "
    "auxiliary points on the neighbouring edges.",
    src(25),
    data=IFILE,
    steps=lambda: sketch_5_25().walk(),
)
def fig_5_25():
    return sketch_5_25().scene()


def sketch_5_26() -> Sketch:
    knots, P, i = cubic_525()
    u = float(intervals_data("fig_5_25")["insert"])
    newk, newP = cubic_insert_knot(knots, P, u)
    span = f"[{fmt(knots[i + 1])}, {fmt(knots[i + 2])}]"
    sk = Sketch(
        view((-1.5, 16.5), (-1.5, 10.5)),
        (1400, None),
        f"Inserting the knot {fmt(u)} into [kᵢ, kᵢ₊₁] = {span} (eq. 5.15–5.17)",
    )
    c = bspline(knots, 3, P)
    sk.curve(c(c.sample(48)), width=2.0)
    sk.polygon(P)
    sk.labels_outward(P, [p_i(k) for k in range(-1, 5)])
    center = P.mean(axis=0)

    def k(j):
        return knots[j + 1]

    rows = [
        ("A", i, (k(i + 1) - u, u - k(i - 2)), "5.15"),
        ("B", i + 1, (k(i + 2) - u, u - k(i - 1)), "5.16"),
        ("C", i + 2, (k(i + 3) - u, u - k(i)), "5.17"),
    ]
    for name, j, (wa, wb), eq in rows:
        a, b = P[j - 1], P[j]  # P_j, P_{j+1} in Sederberg's 1-based numbering
        f = wb / (wa + wb)
        q = a + f * (b - a)
        sk.begin_step(
            f"P_{name} lies {f:.3g} of the way from {p_i(j - i)} to {p_i(j + 1 - i)} (eq. {eq})"
        )
        sk.points(q, LEVEL_COLORS[1], size=13)
        normal = np.array([-(b - a)[1], (b - a)[0]])
        if normal @ (q - center) > 0:
            normal = -normal
        sk.label(q, f"P_{name}", LEVEL_COLORS[1], 16, prefer=normal)
        sk.label(q, f"{f:.3g}", LEVEL_COLORS[1], 12, prefer=-normal, role="ratio")
    sk.begin_step(f"P_A, P_B, P_C replace {p_i(1)} and {p_i(2)}: the same curve")
    sk.polygon(
        newP, color=LEVEL_COLORS[1], dashed=False, markers=False, width=2.0, role="new_polygon"
    )
    return sk


@figure(
    "sederberg-5.26",
    "Knot insertion",
    "Cubic knot insertion in closed form: P_A, P_B, P_C on three consecutive edges (eq. "
    "5.15–5.17) replace P_{i+1} and P_{i+2}, and the curve does not change.",
    src(26),
    data=IFILE,
    steps=lambda: sketch_5_26().walk(),
)
def fig_5_26():
    return sketch_5_26().scene()


if __name__ == "__main__":
    from bsviz.app.cli import run_lesson_main

    run_lesson_main(__file__)
