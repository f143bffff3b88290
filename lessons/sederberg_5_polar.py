"""Sederberg, chapter 5 (B-spline curves, polar form): Figures 5.1–5.13.

The physical spline, Bézier curves and B-splines labelled in polar form, de Casteljau
subdivision, Böhm's algorithm, multiple knots, periodic curves, knot insertion and de Boor's
algorithm. Every polar label is computed by :mod:`bsviz.geometry.blossom` (never typed);
construction points keep one colour per level in every figure, and the ratios the text states
are written beside them (:mod:`bsviz.figures.polar`). A figure that returns its construction
also has a walk (``bsviz walk sederberg-5.5``). Coordinates are bsviz's choice
(``data/sederberg_*.json``): the text gives knots and labels only. The knot-interval figures
5.14–5.26 are the lesson ``sederberg_5_intervals``.
Run on its own: ``python lessons/sederberg_5_polar.py --out DIR``.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from bsviz.figures import Panels, Source, Table, figure, load_json
from bsviz.figures.polar import (
    SIZE,
    SUBSCRIPT_LABEL,
    WALK_TITLE_SIZE,
    bezier_polygons,
    bezier_samples,
    close_pending,
    curve_with_ticks,
    draw_control,
    draw_steps,
    end_cubic,
    interval_label_edges,
    interval_texts,
    intervals_data,
    main_cubic,
    p_name,
    periodic_data,
    ratio_text,
    view,
    zoom,
)
from bsviz.figures.sketch import Sketch
from bsviz.figures.style import (
    COMB,
    COMB_TOOTH,
    CONTROL,
    CURVE,
    KNOT,
    LEVEL_COLORS,
    NOTE,
    RESULT,
    TEXT,
)
from bsviz.figures.walks.sederberg import de_boor_numbers
from bsviz.geometry.blossom import (
    PolarLabel,
    bezier_labels,
    bezier_polar_value,
    control_point_labels,
    polar_curve,
    polar_value,
)
from bsviz.geometry.constructions import (
    bezier_pieces,
    boehm_steps,
    de_boor_steps,
    de_casteljau_steps,
    insert_knot_steps,
)
from bsviz.geometry.intervals import interval_curve
from bsviz.geometry.knots import format_number
from bsviz.geometry.natural import curvature_comb, natural_cubic

DOUBLE_KNOTS = [1, 2, 3, 5, 5, 6, 7, 8]  # Figure 5.8: knot 4 moved onto 5
DE_BOOR_T = 4.5  # Figure 5.13
ZOOM_5_13 = ((5.9, 16.1), (8.4, 13.3))  # the box of Figure 5.13 around its construction


def src(n) -> Source:
    return Source("sederberg", f"5.{n}")


@figure(
    "Spline and ducks",
    "A draftsman’s spline threaded between weights is the natural cubic interpolating spline "
    "through the duck positions; its curvature comb is continuous at every duck (κ = M/EI).",
    src(1),
)
def fig_5_1() -> Sketch:
    d = intervals_data("fig_5_1")
    x, y = np.array(d["ducks_x"], float), np.array(d["ducks_y"], float)
    s = natural_cubic(x, y)
    sk = Sketch(view((-1, 17), (-1.5, 3.5)), SIZE, "Spline and ducks: the natural cubic spline")
    base, tips = curvature_comb(s, np.linspace(x[0], x[-1], 121), scale=2.0)
    for p, q in zip(base, tips, strict=True):
        sk.segment(p, q, COMB_TOOTH, width=1.0, role="comb_tooth")
    sk.curve(tips, color=COMB, width=2.0, role="comb")
    t = np.linspace(x[0], x[-1], 400)
    sk.curve(np.column_stack([t, s(t)]), color=CURVE, width=5.0)
    sk.points(np.column_stack([x, y]), NOTE, size=22, hollow=False, role="ducks")
    sk.label((x[0], y[0]), "ducks (weights)", NOTE, 15, prefer=(0, -1))
    j = len(x) // 2  # the comb's kink at an inner duck: κ continuous, its slope jumps
    kink = tips[int(np.argmin(np.abs(np.linspace(x[0], x[-1], 121) - x[j])))]
    sk.points(kink, COMB, size=12, hollow=True, role="kink")
    sk.label(kink, "kink at each duck: κ continuous, κ′ jumps", COMB, 14, prefer=(0, 1))
    k = int(np.argmax(np.linalg.norm(tips - base, axis=1)))
    sk.label(tips[k], "curvature comb", COMB, 14, prefer=tips[k] - base[k])
    m = (x[1] + x[2]) / 2
    sk.label(m * np.array([1, 0]) + [0, s(m)], "spline", CURVE, 15, prefer=(0, -1))
    return sk


@figure(
    "Bézier curves labelled using polar form",
    "A cubic Bézier curve over [a, b] has control points P(a,a,a), P(a,a,b), P(a,b,b), P(b,b,b); "
    "the curve point at t is P(t,t,t).",
    src(2),
)
def fig_5_2() -> Sketch:
    d = load_json("sederberg_bezier.json")["fig_5_2"]
    sk = Sketch(view((-1.5, 13.5), (-1.8, 6.5)), (1300, None))
    P1, P2 = (np.array(d[part]["control_points"], float) for part in ("first", "second"))
    for P in (P1, P2):
        sk.curve(bezier_samples(P))
        sk.polygon(P)
    first = bezier_labels(3, tuple(d["first"]["interval"]))
    second = bezier_labels(3, tuple(d["second"]["interval"]))
    center = np.concatenate([P1, P2]).mean(axis=0)
    # the curve points first, inside the hump they sit on (under the first, over the second),
    # so the control points' labels, with room outside the polygon, make way for them
    for t, P, iv, side in ((1, P1, (0, 2), -1), (Fraction(5, 2), P2, (2, 3), 1)):
        q = bezier_polar_value(P, [t, t, t], iv)
        sk.points(q, LEVEL_COLORS[3], size=14)
        sk.label(q, str(PolarLabel.of(t, t, t)), LEVEL_COLORS[3], 15, prefer=(0, side))
    sk.labels_outward(
        np.concatenate([P1, P2[1:]]), [str(x) for x in first + second[1:]], center=center
    )
    return sk


#: Figure 5.3's cubic is drawn this wide so that every junction label P(k,k,k) finds room
#: beside its point, between the curve and the polygons, without a leader line. Figure 5.8's two
#: panels fit 1920 px together (a projector's width, so its 14-px labels stay 14 px), and label
#: only the junctions inside the domain: the end points have no room at that scale.
POLAR_SIZE, POLAR_PANEL, LABEL_5_8 = (1400, None), (930, None), 15


def polar_sketch(knots, title=None, size=POLAR_SIZE, label_size=16, ends=True) -> Sketch:
    """Figure 5.3's cubic on ``knots``: polygon, grey Bézier polygons, curve, polar labels
    (without ``ends``, the domain's end points P(a,a,a), P(b,b,b) are left unlabelled)."""
    _, n, P = main_cubic()
    sk = Sketch(view((-1.5, 23.5), (-1.5, 13.5)), size, title)
    sk.polygon(P)
    bezier_polygons(sk, bezier_pieces(knots, n, P))
    c = polar_curve(knots, n, P)
    curve_with_ticks(sk, c, size=13)
    a, b = c.domain
    center = P.mean(axis=0)
    inner = [k for k in sorted(set(knots)) if (a <= k <= b if ends else a < k < b)]
    for k in inner:  # the junctions P(k,k,k) first:
        q = c(np.array([float(k)]))[0]  # they sit where the lines crowd
        sk.label(
            q, str(PolarLabel.of(k, k, k)), KNOT, label_size - 1, prefer=q - center, role="knot"
        )
    sk.labels_outward(P, [str(x) for x in control_point_labels(knots, n)], size=label_size)
    return sk


@figure(
    "B-spline curve labelled using polar form",
    "A cubic B-spline with knots 1..8: the i-th control point is the polar value of three "
    "consecutive knots; the curve is three Bézier pieces over [3,4], [4,5], [5,6].",
    src(3),
)
def fig_5_3() -> Sketch:
    knots, n, P = main_cubic()
    sk = polar_sketch(knots)
    center = P.mean(axis=0)
    for (a, b), _Q in bezier_pieces(knots, n, P):
        m = polar_curve(knots, n, P)(np.array([(float(a) + float(b)) / 2]))[0]
        sk.label(m, f"[{a},{b}]", CURVE, 15, prefer=center - m, role="span")
    return sk


@figure(
    "Affine map property of polar values",
    "Varying one argument of a polar value moves it along a line at constant speed: P(0,t,1) "
    "runs from P(0,0,1) to P(0,1,1) in equal steps for equal steps of t.",
    src(4),
)
def fig_5_4() -> Sketch:
    P = np.array(load_json("sederberg_bezier.json")["fig_5_4"]["control_points"], float)
    sk = Sketch(view((-1.5, 11.5), (-1.0, 6.6)), (1500, None), "P(0,t,1) for t = 0, ¼, ½, ¾, 1")
    sk.curve(bezier_samples(P), width=2.0)
    sk.polygon(P)
    sk.labels_outward(P, [str(x) for x in bezier_labels(3)])
    a, b = P[1], P[2]
    color = LEVEL_COLORS[1]
    sk.segment(a, b, color, width=3.0, role="affine_line")
    normal = np.array([-(b - a)[1], (b - a)[0]])
    normal /= np.linalg.norm(normal)
    if normal[1] < 0:
        normal = -normal  # the ruler's values above the line, the polar labels below
    for k in range(5):
        t = Fraction(k, 4)
        q = bezier_polar_value(P, [0, t, 1])
        sk.segment(q - 0.25 * normal, q + 0.25 * normal, color, width=2.0, role="tick")
        if 0 < k < 4:
            sk.points(q, color, size=11)
            sk.label(q, str(PolarLabel.of(0, t, 1)), color, 15, prefer=-normal)
        sk.label(q + 0.25 * normal, f"t={t}", NOTE, 14, prefer=normal, role="tick_label")
    return sk


@figure(
    "Subdividing a cubic Bézier curve",
    "The de Casteljau algorithm derived from polar values: three steps replace one argument at a "
    "time by t, ending at P(t,t,t); the two halves P(0,0,0)…P(t,t,t) and P(t,t,t)…P(1,1,1) "
    "are Bézier polygons of the same curve.",
    src(5),
    steps=lambda: subdivision_sketch(walk=True).walk(),
)
def fig_5_5() -> Sketch:
    return subdivision_sketch()


def subdivision_sketch(walk: bool = False) -> Sketch:
    """Figure 5.5's de Casteljau subdivision; for a ``walk``, each level-1 step highlights the
    control polygon edge it divides."""
    d = load_json("sederberg_bezier.json")["fig_5_5"]
    P = np.array(d["control_points"], float)
    sk = Sketch(view((-1.5, 11.5), (-1.5, 8.0)), SIZE, "Subdivision at t = 0.4")
    sk.curve(bezier_samples(P))
    draw_control(sk, P, bezier_labels(3))
    con = de_casteljau_steps(P, d["t"], symbol="t")
    draw_steps(sk, con, ratios=False, parents=walk)
    left, right = "P(0,0,0) P(0,0,t) P(0,t,t) P(t,t,t)", "P(t,t,t) P(t,t,1) P(t,1,1) P(1,1,1)"
    nb = "\u00a0"  # no-break spaces: a wrapped title never splits a polygon, nor « two halves »
    sk.begin_step(
        f"The Bézier polygons of the two{nb}halves: {left.replace(' ', nb)} and "
        f"{right.replace(' ', nb)}"
    )
    pt = {str(lab): np.asarray(p, float) for lab, p in con.initial}
    pt |= {str(st.label): np.asarray(st.point, float) for st in con.steps}
    left = [pt[k] for k in ("P(0,0,0)", "P(0,0,t)", "P(0,t,t)", "P(t,t,t)")]
    right = [pt[k] for k in ("P(t,t,t)", "P(t,t,1)", "P(t,1,1)", "P(1,1,1)")]
    for half in (left, right):
        sk.polygon(half, color=RESULT, dashed=False, markers=False, width=2.5, role="new_polygon")
    close_pending(sk, "P(0,t,t)")  # between the halves and the curve, the placer finds no room
    last, sk.step = sk.step, 0  # the value of t from the walk's first step (its titles are steps)
    sk.label(
        (5.0, -1.0),
        f"every new point divides its segment at t = {d['t']}",
        NOTE,
        15,
        role="note",
        distance=0.0,
    )
    sk.step = last
    return sk


#: A no-break space: a wrapped frame title never splits the polygon it names.
NB = "\u00a0"


#: Ratio directions of Figures 5.6's walk and 5.7 where the usual ones crowd: P(4,4,5)'s goes
#: above the edge, up and left, before its label (under the edge the curve runs too close);
#: P(2,3,3)'s under its label, outside, and P(3,3,3)'s label up and left, its ratio under it,
#: so each ratio lies on its point's far side from the other (inside, side by side under the
#: segment joining them, 2/3 and 1/2 could be read as either point's).
BOEHM_PREFER = {
    "P(4,4,5)": (None, (-0.6, 1.0)),
    "P(2,3,3)": (None, (-0.4, -1.0)),
    "P(3,3,3)": ((-0.6, 1.0), None),
}
#: Figure 5.7's note on P(4,4,5), two lines under the arch's apex: above the polygon it took
#: a band of its own, empty in the walk's frames before P(4,4,5)'s step.
NOTE_5_7 = (11.8, 6.8)


def boehm_sketch(first_only: bool, result: bool = True, walk: bool = False) -> Sketch:
    """Böhm's algorithm on Figure 5.3's cubic over [3, 4]: the interior points, or all (with
    the Bézier polygon they give, unless not ``result``); for a ``walk``, each level-1 step
    highlights the control polygon edge it divides."""
    knots, n, P = main_cubic()
    con = boehm_steps(knots, n, P, (3, 4))
    title = "First step: the interior points" if first_only else "Second step: the end points"
    # 1500 px: the ratios at 15 (were 12 at 1400) find room beside their points
    sk = Sketch(view((-1.5, 23.5), (-1.5, 13.5)), (1500, None), title)
    c = polar_curve(knots, n, P)
    sk.curve(c(c.sample(48)), width=2.0)
    draw_control(sk, P, control_point_labels(knots, n))
    interior = {str(x) for x in con.result_labels[1:-1]}
    steps = [st for st in con.steps if str(st.label) in interior] if first_only else con.steps
    if first_only:  # the piece the algorithm extracts, over [3, 4]
        text = (
            "The Bézier curve over [3,4] has the control points {}; the first step finds the "
            "two interior ones"
        )
        points = "P(3,3,3), P(3,3,4), P(3,4,4), P(4,4,4)"
        sk.begin_step(text.format(points), text.format(points.replace(" ", NB)))  # title: one line
        sk.curve(c(np.linspace(3, 4, 48)), color=RESULT, width=5.0, role="extracted_piece")
        m = c(np.array([3.5]))[0]
        sk.label(m, "the piece over [3,4]", RESULT, 15, prefer=(0, -1), role="span")
    draw_steps(sk, con, steps, prefer=BOEHM_PREFER, parents=walk)
    if not first_only:  # the note with P(4,4,5), in the walk too (step k + 1 draws steps[k])
        k = next(k for k, st in enumerate(con.steps) if str(st.label) == "P(4,4,5)")
        last, sk.step = sk.step, k + 1
        sk.label(
            NOTE_5_7,
            "P(4,4,5): 1/3 of the way\n(the book prints 2/3)",
            NOTE,
            14,
            role="note",
            distance=0.0,
        )
        sk.step = last
    if not first_only and result:
        if walk:  # the answer in a step of its own, not with P(4,4,4)
            names = ", ".join(str(lab) for lab in con.result_labels)
            text = "The Bézier polygon over [3,4]: {} (pink) defines the B-spline there"
            # the frame title on one line, as every other step's (on two the last frame grew)
            ends = f"{con.result_labels[0]}{NB}…{NB}{con.result_labels[-1]}"
            sk.begin_step(
                text.format(names), f"The pink Bézier polygon {ends} defines the curve over [3,4]"
            )
        sk.polygon(
            con.result, color=RESULT, dashed=False, markers=False, width=2.0, role="bezier_polygon"
        )
    return sk


@figure(
    "First step in Böhm algorithm",
    "To find the Bézier points over [3,4], P(3,3,4) is 1/3 and P(3,4,4) 2/3 of the way from "
    "P(2,3,4) to P(3,4,5): the affine rule replaces the knot 2 or 5 by 3 or 4.",
    src(6),
    # the figure's one construction: the piece, then P(3,3,4) and P(3,4,4) on their edge
    steps=lambda: boehm_sketch(True, walk=True).walk(),
)
def fig_5_6() -> Sketch:
    return boehm_sketch(True)


@figure(
    "Second step in Böhm algorithm",
    "The auxiliary points P(2,3,3) and P(4,4,5) (1/3 of the way, where the book prints 2/3), then "
    "P(3,3,3) and P(4,4,4) halfway between their neighbours: the Bézier polygon over [3,4] (pink) "
    "defines the B-spline there.",
    src(7),
    steps=lambda: boehm_sketch(False, walk=True).walk(),
)
def fig_5_7() -> Sketch:
    return boehm_sketch(False)


@figure(
    "Double knot",
    "Moving two knots together makes the Bézier piece between them degenerate: the interior knot "
    "4 moves onto 5 ([1,2,3,5,5,6,7,8], so the join stays inside the curve) and the piece over "
    "[5,5] is the single point P(5,5,5), where the curve is only C¹.",
    src(8),
)
def fig_5_8():
    knots, n, P = main_cubic()
    a = polar_sketch(knots, "(a) knots 1,2,3,4,5,6,7,8", POLAR_PANEL, LABEL_5_8, ends=False)
    title = "(b) knot 4 moved onto 5: 1,2,3,5,5,6,7,8"
    b = polar_sketch(DOUBLE_KNOTS, title, POLAR_PANEL, LABEL_5_8, ends=False)
    q = polar_value(DOUBLE_KNOTS, n, P, [5, 5, 5])
    left, right = (polar_value(DOUBLE_KNOTS, n, P, lab) for lab in ([3, 5, 5], [5, 5, 6]))
    b.segment(left, right, RESULT, width=3.0, role="c1_edge")  # why C¹: P(5,5,5) lies on it
    b.points(q, RESULT, size=14, role="degenerate")
    b.label((12.0, 1.4), "C¹: 2/3 along the pink edge", RESULT, 14, role="note", distance=0.0)
    return Panels([a.scene(), b.scene()], cols=2)


@figure(
    "Periodic B-spline",
    "A periodic cubic B-spline closes on itself: its first three control points are repeated at "
    "the end, and the first four knot intervals equal the last four (2n − 2 = 4; the text says "
    "n = 3).",
    src(9),
)
def fig_5_9() -> Sketch:
    P, iv = periodic_data()
    knots = ",".join(format_number(k) for k in iv.knot_vector()).replace("-", "−")
    N = len(P)
    title = "Periodic B-spline: first four intervals = last four"
    sk = Sketch(view((-2.5, 13.5), (-2.5, 11.5)), (1100, None), title)
    curve_with_ticks(sk, interval_curve(P, iv), size=13)
    sk.polygon(P, closed=True)
    sk.labels_outward(
        P,
        [f"{p_name(i)} = {p_name(i + N)}" if i < 3 else p_name(i) for i in range(N)],
        size=SUBSCRIPT_LABEL,
    )
    interval_label_edges(sk, P, interval_texts(iv), size=SUBSCRIPT_LABEL)
    sk.label((5.5, 4.6), "knots " + knots, NOTE, 14, role="note", distance=0.0)
    sk.label(
        (5.5, 3.6),
        "4 intervals repeat (2n − 2; the text says n)",
        NOTE,
        14,
        role="note",
        distance=0.0,
    )
    return sk


@figure(
    "Bézier end condition",
    "With a triple knot at each end ([0,0,0,1,3,4,4,4]) the end control points P(0,0,0) and "
    "P(4,4,4) are already Bézier points: the curve interpolates them, tangent to the polygon.",
    src(10),
)
def fig_5_10() -> Sketch:
    knots, n, P = end_cubic()
    sk = Sketch(view((-1.5, 17.5), (-1.5, 7.5)), (1100, None), "Triple end knots: Bézier ends")
    pieces = bezier_pieces(knots, n, P)
    # the end pieces' Bézier polygons as wide light bands: their first edges lie on the
    # control polygon's, so a thin grey line vanished under the red dashes
    bezier_polygons(sk, [pieces[0], pieces[-1]], width=9.0, opacity=0.45, point_size=12)
    curve_with_ticks(sk, polar_curve(knots, n, P), values=True, size=13)
    draw_control(sk, P, control_point_labels(knots, n))
    sk.label(
        (7.2, 1.8),  # under the curve, where nothing else is
        "grey bands: the end Bézier polygons;\nthe two control points at each end\nare "
        "already Bézier points",
        NOTE,
        15,
        role="note",
        distance=0.0,
    )
    return sk


def insertion():
    """Figure 5.10's cubic, the knot Figures 5.11 and 5.12 insert, and the insertion."""
    knots, n, P = end_cubic()
    u = load_json("sederberg_end.json")["insert"]
    return knots, n, P, u, insert_knot_steps(knots, n, P, u)


def insertion_rows():
    """Rows of Figure 5.11: old and new labels side by side, ordered by their mean argument."""
    knots, n, _P, _u, con = insertion()
    old = [str(x) for x in control_point_labels(knots, n)]
    new = [str(x) for x in con.result_labels]
    means = {str(lab): float(np.mean(lab.values())) for lab in control_point_labels(knots, n)}
    means |= {str(lab): float(np.mean(lab.values())) for lab in con.result_labels}
    rows = [
        ["", lab if lab in old else "", lab if lab in new else ""]
        for lab in sorted(set(old) | set(new), key=lambda s: (means[s], s))
    ]
    rows[0][0] = "control points"
    kv_old = "[" + ",".join(format_number(k) for k in knots) + "]"
    kv_new = "[" + ",".join(format_number(k) for k in con.knots) + "]"
    return [["knot vector", kv_old, kv_new], *rows], new, old


@figure(
    "Before and after",
    "Inserting the knot 2 into [0,0,0,1,3,4,4,4] replaces P(0,1,3) and P(1,3,4) by P(0,1,2), "
    "P(1,2,3) and P(2,3,4); the other control points stay.",
    src(11),
)
def fig_5_11():
    rows, new, old = insertion_rows()
    highlight = {}
    for r, row in enumerate(rows[1:], start=1):
        if row[2] and row[2] not in old:
            highlight[(r, 2)] = RESULT
        if row[1] and row[1] not in new:
            highlight[(r, 1)] = CONTROL
    title = "Before and after inserting the knot 2 (pink: new, red: replaced)"
    return Table(["", "Initial", "After knot insertion"], rows, title, highlight)


@figure(
    "Knot insertion",
    "Knot insertion at t = 2: the new control points lie on the old polygon’s edges at "
    "the ratios the affine rule gives, and the new polygon defines the same curve.",
    src(12),
    steps=lambda: insertion_sketch(walk=True).walk(),
)
def fig_5_12() -> Sketch:
    return insertion_sketch()


#: Where Figure 5.12's ratio lines start (the first line's centre), under the arch.
RATIO_LINES_5_12 = np.array([6.5, 1.6])


def insertion_sketch(walk: bool = False) -> Sketch:
    """Figure 5.12's knot insertion; for a ``walk``, each step highlights the old polygon edge
    its new point divides."""
    knots, n, P, u, con = insertion()
    sk = Sketch(view((-1.5, 17.5), (-1.5, 7.5)), (1300, None), f"Inserting the knot t = {u}")
    c = polar_curve(knots, n, P)
    curve_with_ticks(sk, c, values=True, size=13)
    q = c(np.array([float(u)]))[0]
    sk.points(q, RESULT, size=15, role="new_knot")
    sk.label(q, f"new knot t={u}", RESULT, 15, prefer=(1, -1), role="knot")
    sk.polygon(P)
    kept = {str(x) for x in con.result_labels}
    center = P.mean(axis=0)
    for lab, p in con.initial:  # the labels that go in red
        sk.label(p, str(lab), TEXT if str(lab) in kept else CONTROL, 15, prefer=p - center)
    draw_steps(sk, con, ratios=False, parents=walk)
    # the ratios in the empty middle under the arch, a column in the step of each point: beside
    # the points (at 12 px) they crowded P(0,1,2) and P(1,2,3), and larger took leaders there
    for k, st in enumerate(con.steps):
        line = f"{st.label}: {ratio_text(st)} from {st.parents[0]} to {st.parents[1]}"
        last, sk.step = sk.step, k + 1
        color = LEVEL_COLORS[st.level % len(LEVEL_COLORS)]
        sk.label(RATIO_LINES_5_12 - (0, 0.6 * k), line, color, 15, role="ratio", distance=0.0)
        sk.step = last
    text = "The new polygon {} (pink): the same curve"  # the title names it on one line
    sk.begin_step(text.format("P(0,0,0) … P(4,4,4)"), text.format(f"P(0,0,0){NB}…{NB}P(4,4,4)"))
    new = dict(color=RESULT, dashed=False, markers=False, width=2.5, role="new_polygon")
    sk.polygon(con.result, **new)
    return sk


@figure(
    "De Boor algorithm",
    "Inserting t three times evaluates the B-spline: each level replaces one more knot by t, and "
    "the last point P(t,t,t) is the curve point.",
    src(13),
    steps=lambda: de_boor_numbers(de_boor_sketch(walk=True).walk()),
)
def fig_5_13() -> Sketch:
    return de_boor_sketch()


def de_boor_sketch(walk: bool = False) -> Sketch:
    """Figure 5.13's de Boor construction at t = 4.5, enlarged; for a ``walk``, each level-1
    step highlights the control polygon edge it divides."""
    knots, n, P = main_cubic()
    title = f"de Boor algorithm at t = {DE_BOOR_T}: the span [4,5] enlarged"
    sk = Sketch(view((-1, 23), (-1, 13.5)), (1600, None), title)
    sk.title_size = WALK_TITLE_SIZE  # the walk's frame titles as large as its 22-px labels
    c = polar_curve(knots, n, P)
    sk.curve(c(c.sample(96)), width=3.0)
    draw_control(sk, P, control_point_labels(knots, n), size=17)
    con = de_boor_steps(knots, n, P, DE_BOOR_T, symbol="t")
    draw_steps(sk, con, ratios=False, label_size=18, parents=walk)
    zoom(sk, ZOOM_5_13[0], ZOOM_5_13[1])
    last = sk.step
    # the ratios, one line per level, stacked like the construction; low in the arch, where the
    # curve leaves room for level 1's line (one row higher, it touched the curve at both ends)
    for level in (1, 2, 3):
        line = "   ".join(
            f"{st.label}: {ratio_text(st, True)}" for st in con.steps if st.level == level
        )
        # in the walk, with the level's last point (step k + 1 draws con.steps[k])
        sk.step = 1 + max(k for k, st in enumerate(con.steps) if st.level == level)
        sk.label((11, 8.45 + 0.42 * level), line, LEVEL_COLORS[level], 15, role="ratio", distance=0)
    sk.step = 0  # the note from the start
    sk.label(
        (11, 8.4),
        "enlarged: P(2,3,4) and P(5,6,7) lie further down the cut edges",
        NOTE,
        15,
        prefer=(0, 1),
        role="note",
        distance=0.0,
    )
    sk.step = last
    return sk


if __name__ == "__main__":
    from bsviz.app.cli import run_lesson_main

    run_lesson_main(__file__)
