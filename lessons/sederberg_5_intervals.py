"""Sederberg, chapter 5 (B-spline curves, knot intervals): Figures 5.14–5.26.

Knot intervals written on the control polygon (§5.12–5.13): labels inferred from them, knot
insertion, interval halving, degree elevation, split-interval notation, and the cubic closed
forms for Bézier extraction and knot insertion. The polygon-level rules are
:mod:`bsviz.geometry.intervals` (checked in the tests against the knot-vector algorithms of
:mod:`bsviz.geometry.blossom`); the shared drawing is :mod:`bsviz.figures.polar`. Coordinates
are bsviz's choice (``data/sederberg_intervals.json``). Figures 5.1–5.13 are the lesson
``sederberg_5_polar``.
Run on its own: ``python lessons/sederberg_5_intervals.py --out DIR``.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from bsviz.figures import Panels, Source, figure
from bsviz.figures.interval_sketches import (
    BOX_5_24,
    MAGNIFY_5_24,
    NEW,
    aligned_row,
    elevated_scene,
    elevated_texts,
    elevation_scene,
    elevation_sketch,
    extraction_sketch,
    fig_5_18_data,
    insertion_sketch,
    knot_ruler,
    labelled_open_cubic,
    magnified_panel,
    split_scenes,
)
from bsviz.figures.layout import subscript
from bsviz.figures.polar import (
    SUBSCRIPT_LABEL,
    WALK_TITLE_SIZE,
    close_label,
    close_pending,
    corner_label,
    curve_with_ticks,
    d_name,
    draw_control,
    interval_label_edges,
    interval_text,
    interval_texts,
    intervals_data,
    p_name,
    periodic_data,
    periodic_interval_sketch,
    view,
)
from bsviz.figures.sketch import Sketch
from bsviz.figures.style import GUIDE, INTERVAL, LEVEL_COLORS, RESULT, TEXT
from bsviz.geometry.blossom import PolarLabel, control_point_labels, polar_curve
from bsviz.geometry.intervals import (
    KnotIntervals,
    curve_points,
    edge_division_points,
    elevate_degree_intervals,
    halve_intervals,
    interval_curve,
    interval_polar_labels,
    knot_intervals,
    split_interval,
    unwrap,
)
from bsviz.geometry.knots import format_number as fmt

#: Edges and vertices named in walk-frame titles, which carry no subscripts (at the title's
#: 18 px a subscript is 11 px tall, under the 13-px tick digits; the narration names them).
ORDINAL = ("first", "second", "third", "fourth", "fifth", "sixth")


def src(n) -> Source:
    return Source("sederberg", f"5.{n}")


PANEL_5_14 = (950, None)
# 5.21, 5.22: two 950-px columns fit a 1920-px projector, the subscripts as large as tick labels
BIG = dict(size=(950, None), label_size=SUBSCRIPT_LABEL)


@figure(
    "Sample cubic B-spline",
    "The same cubic (a) with polar labels and (b) with knot intervals on its edges, each the "
    "difference of two consecutive knots; one end-condition interval hangs off each end.",
    src(14),
)
def fig_5_14():
    d = intervals_data("open_cubic")
    knots, n, P = [float(k) for k in d["knots"]], 3, np.array(d["control_points"], float)
    v = view((-3, 17.5), (-2.5, 8.5))
    # two 950-px panels fit a 1920-px projector; (b)'s subscripts as large as tick labels
    a = Sketch(v, PANEL_5_14, "(a) knots " + ",".join(fmt(k) for k in knots))
    curve_with_ticks(a, polar_curve(knots, n, P))
    draw_control(a, P, control_point_labels(knots, n), size=18)
    b = Sketch(v, PANEL_5_14, "(b) knot intervals")
    curve_with_ticks(b, polar_curve(knots, n, P))
    b.polygon(P)
    iv = knot_intervals(knots, n)
    interval_label_edges(b, P, interval_texts(iv), size=SUBSCRIPT_LABEL)
    # end-condition intervals on short 'phantom' edges at each end, written beyond them
    for end, nxt, value, j in ((P[0], P[1], iv.start[0], -1), (P[-1], P[-2], iv.end[0], len(iv.d))):
        u = (end - nxt) / np.linalg.norm(end - nxt)
        q = end + 2.2 * u
        b.segment(end, q, GUIDE, width=2.5, dashed=True, role="phantom_edge")
        b.label(
            q, f"{d_name(j)}={fmt(value)}", INTERVAL, SUBSCRIPT_LABEL, prefer=u, role="interval"
        )
    b.labels_outward(P, [p_name(i) for i in range(len(P))], size=SUBSCRIPT_LABEL)
    return Panels([a.scene(), b.scene()], cols=2)


@figure(
    "Periodic B-splines labelled with knot intervals",
    "Two periodic cubics on the same polygon, knot intervals on the edges: as d₁ grows from 1 "
    "to 3 the curve segment belonging to that edge lengthens (4.68 → 8.27 units).",
    src(15),
)
def fig_5_15():
    d = intervals_data("fig_5_15")
    P = np.array(d["control_points"], float)
    v = view((-2, 11), (-2.0, 8.0))
    scenes = []
    for d1, tag in zip(d["d1"], "ab", strict=True):
        iv = KnotIntervals(3, [1, d1, 1, 1], periodic=True)
        sk = periodic_interval_sketch(P, iv, f"({tag}) right edge’s interval {d1}", v=v, **BIG)
        sk.labels_outward(P, [p_name(i) for i in range(len(P))], size=SUBSCRIPT_LABEL)
        t = np.linspace(iv.d[0], iv.d[0] + d1, 160)  # the segment of d₁ (the knot origin at d₀)
        arc = curve_points(P, iv, t)
        sk.curve(arc, color=LEVEL_COLORS[3], width=6.0, role="d1_segment")
        length = float(np.linalg.norm(np.diff(arc, axis=0), axis=1).sum())
        # inside the curve, where it is free (beside the arc it crossed the curve and an edge)
        text = f"d₁ segment:\nlength {length:.2f}"
        sk.label(P.mean(axis=0), text, LEVEL_COLORS[3], SUBSCRIPT_LABEL, role="note", distance=0.0)
        scenes.append(sk.scene())
    return Panels(scenes, cols=2)


@figure(
    "Periodic B-splines with double and triple knots",
    "A zero knot interval is a multiple knot: d₀ = 0 gives a double knot (C¹), d₀ = d₁ = 0 a "
    "triple knot where the curve passes through a control point (C⁰).",
    src(16),
)
def fig_5_16():
    P = np.array(intervals_data("fig_5_15")["control_points"], float)
    v = view((-2, 12.5), (-2.0, 8.0))  # room right of P₁ for (b)'s note (11 wide: a leader)
    double = KnotIntervals(3, [0, 1, 1, 1], periodic=True)
    triple = KnotIntervals(3, [0, 0, 1, 1], periodic=True)
    a = periodic_interval_sketch(P, double, "(a) one zero interval: double knot", v=v, **BIG)
    b = periodic_interval_sketch(P, triple, "(b) two zero intervals: triple knot", v=v, **BIG)
    center = P.mean(axis=0)
    for sk, iv, text in ((a, double, "double knot: C¹"), (b, triple, "triple knot: C⁰")):
        sk.labels_outward(P, [p_name(i) for i in range(len(P))], size=SUBSCRIPT_LABEL)
        q = curve_points(P, iv, [0.0])[0]  # the multiple knot, at the origin of d₀
        sk.points(q, RESULT, size=14, role="multiple_knot")
        if iv is double:  # above the knot, inside the curve
            sk.label(q, text, RESULT, 15, prefer=center - q, role="note")
        else:  # beside P₁'s tip, right of the edge P₁P₂, over P₁'s name
            sk.label(q + (2.15, 0.5), text, RESULT, 15, role="note", distance=0.0)
    return Panels([a.scene(), b.scene()], cols=2)


@figure(
    "Inferring polar labels from knot intervals",
    "With the knot origin at P₀, each polar label is a sum of the knot intervals written on the "
    "edges: P₀ = P(−d₃,0,d₀), P₁ = P(0,d₀,d₀+d₁), and so on around the polygon.",
    src(17),
)
def fig_5_17() -> Sketch:
    P = np.array(intervals_data("fig_5_17")["control_points"], float)
    iv = KnotIntervals(3, [1, 1, 1, 1], periodic=True)
    title = "Knot intervals on the edges, polar labels at the vertices"
    x0, y0 = P.min(axis=0)
    x1, y1 = P.max(axis=0)
    sk = Sketch(view((x0 - 1.2, x1 + 1.2), (y0 - 1.0, y1 + 1.0)), (1920, None), title)
    sk.polygon(P, closed=True)
    interval_label_edges(sk, P, [d_name(i) for i in range(4)], size=SUBSCRIPT_LABEL)
    labels = [interval_text(x) for x in interval_polar_labels(iv)]
    center = P.mean(axis=0)
    # each polar label inside the polygon at its corner, where the long sums have room
    for i, (p, lab) in enumerate(zip(P, labels, strict=True)):
        corner_label(sk, p, f"{p_name(i)} = {lab}", center - p, TEXT, SUBSCRIPT_LABEL, gap=10.0)
    # in the middle, where the labels' arguments come from: the knots as sums of intervals
    knots = ["−d₃", "0", "d₀", "d₀+d₁", "d₀+d₁+d₂", "d₀+d₁+d₂+d₃"]
    gaps = [d_name(j % 4) for j in (3, 0, 1, 2, 3)]
    heading = "the knots, 0 at P₀: each label takes three consecutive ones"
    ruler = dict(size=SUBSCRIPT_LABEL, heading=heading, stagger=True)
    knot_ruler(sk, center[1] - 0.2, x0 + 1.0, x1 - 1.0, knots, gaps, **ruler)
    return sk


def sketch_5_18a() -> Sketch:
    """Each edge split in the proportion d_{i-1} : d_i : d_{i+1}."""
    P, iv, _j, _t = fig_5_18_data()
    sk = labelled_open_cubic("(a) each edge split in proportion to three intervals")
    center = P.mean(axis=0)
    for e, pts in enumerate(edge_division_points(P, iv)):
        sk.points(pts, LEVEL_COLORS[1], size=10, role="division")
        ends = [P[e], *pts, P[e + 1]]
        for q in range(3):
            m = 0.5 * (ends[q] + ends[q + 1])
            k = e - 1 + q
            sk.label(
                m,
                f"{d_name(k)}={fmt(iv[k])}",
                INTERVAL,
                SUBSCRIPT_LABEL,
                prefer=m - center,
                role="interval",
            )
    return sk


def sketch_5_18b() -> Sketch:
    """Splitting d_j at t: A, B, C on the three parts labelled d_j replace two points."""
    P, iv, j, t = fig_5_18_data()
    newP, _ = split_interval(P, iv, j, float(t))
    sk = labelled_open_cubic(f"(b) one interval split at t = {t}: A, B, C")
    sk.title_size = WALK_TITLE_SIZE  # the walk's frame titles as large as its 22-px labels
    center = P.mean(axis=0)
    divisions = edge_division_points(P, iv)
    for pts in divisions:  # the d_{i-1}:d_i:d_{i+1} division points of (a), lightly
        sk.points(pts, GUIDE, size=8, role="division")
    color, o = LEVEL_COLORS[1], iv.offset
    for k, name in enumerate("ABC"):
        e = j + o - 2 + k  # the edges carrying d_j
        ends = [P[e], *divisions[e], P[e + 1]]
        a, b = ends[j + o - e], ends[j + o - e + 1]  # the third of the edge that is d_j
        q = newP[e + 1]
        edge_frac = np.linalg.norm(q - P[e]) / np.linalg.norm(P[e + 1] - P[e])
        sk.begin_step(
            f"{name} lies {t} along the {d_name(j)} part of {p_name(e)}{p_name(e + 1)} "
            f"({edge_frac:.3g} of the edge)",
            f"{name} lies {t} of the way along the split interval on the {ORDINAL[k]} edge",
        )
        sk.segment(a, b, color, width=3.0, role="split_segment")
        sk.points(q, color, size=13)
        normal = np.array([-(b - a)[1], (b - a)[0]])
        if normal @ (q - center) < 0:
            normal = -normal
        sk.label(q, name, color, 17, prefer=-normal)
        sk.label(q, str(t), color, 15, prefer=normal, role="ratio")
        m = 0.5 * (a + b)  # the part it divides, named as in (a)
        text = f"{d_name(j)}={fmt(iv[j])}"
        sk.label(m, text, INTERVAL, SUBSCRIPT_LABEL, prefer=m - center, role="interval")
    sk.begin_step(
        "A, B, C replace P₁, P₂: P₀ A B C P₃ defines the same curve",
        "A, B, C replace the two\u00a0middle\u00a0points: the same curve",  # one noun phrase
    )
    sk.polygon(newP, color=RESULT, **NEW)
    u = sum(iv.d[:j]) + float(t) * iv.d[j]  # the new knot, 1/3 into d_j
    q = curve_points(P, iv, [u])[0]
    sk.points(q, RESULT, size=14, role="new_knot")
    sk.label(q, "new knot", RESULT, 14, prefer=center - q, role="knot")
    return sk


@figure(
    "Knot insertion on a cubic B-spline",
    "Knot insertion with knot intervals: (a) each edge is split in proportion to the three "
    "intervals around it; (b) splitting d₁ at t = 1/3 puts A, B, C 1/3 of the way along each "
    "part labelled d₁, and they replace P₁, P₂.",
    src(18),
    steps=lambda: sketch_5_18b().walk(),
)
def fig_5_18():
    return Panels([sketch_5_18a().scene(), sketch_5_18b().scene()], cols=2)


def fraction(x) -> Fraction:
    return Fraction(x).limit_denominator(64)


#: Where Figure 5.19's note on the new knots and intervals is centred, under the arch.
NOTE_5_19 = (5.3, 1.3)


@figure(
    "Interval halving for a non-uniform quadratic B-spline curve",
    "Cutting every knot interval in half generalises Chaikin’s algorithm: each edge gets two new "
    "points whose positions depend on the intervals of its two ends (eq. 5.3).",
    src(19),
)
def fig_5_19() -> Sketch:
    d = intervals_data("fig_5_19")
    P = np.array(d["control_points"], float)
    iv = KnotIntervals(2, d["intervals"])
    Q, _ = halve_intervals(P, iv)
    sk = Sketch(
        view((-1.5, 15.5), (-2.0, 8.0)), (1400, None), "Interval halving, quadratic (eq. 5.3)"
    )
    sk.title_size = WALK_TITLE_SIZE  # the walk's frame titles as large as its 22-px labels
    curve_with_ticks(sk, interval_curve(P, iv))
    sk.polygon(P)
    texts = [f"{p_name(i)} (d{subscript(i)}={fmt(x)})" for i, x in enumerate(iv.d)]
    sk.labels_outward(P, texts, size=SUBSCRIPT_LABEL)
    color, center = LEVEL_COLORS[1], P.mean(axis=0)
    for k, q in enumerate(Q):
        i = k // 2
        a, b = P[i], P[i + 1]
        f = np.linalg.norm(q - a) / np.linalg.norm(b - a)
        sk.begin_step(
            f"Q{subscript(k)} lies {fraction(f)} of the way from "
            f"{p_name(i)} to {p_name(i + 1)} (eq. 5.3)",
            f"a new point {fraction(f)} of the way along the {ORDINAL[i]} edge (eq. 5.3)",
        )
        sk.points(q, color, size=12)
        sk.label(q, "Q" + subscript(k), color, SUBSCRIPT_LABEL, prefer=center - q)
    sk.begin_step(
        "The new polygon Q₀…Q₇ defines the same curve, every interval halved",
        "The new polygon defines the same curve, every interval halved",
    )
    sk.polygon(Q, color=RESULT, **NEW)
    s, _ = unwrap(P, iv)
    a, b = interval_curve(P, iv).domain
    mids = [
        0.5 * (x + y) for x, y in zip(s[:-1], s[1:], strict=True) if a <= x and y <= b and y > x
    ]
    sk.points(curve_points(P, iv, mids), RESULT, size=12, hollow=True, role="new_knot")
    _, e = halve_intervals(P, iv)
    halves = ", ".join(fmt(x) for x in e.d)
    # the note in two lines in the empty middle under the arch (the list whole on the second):
    # in a band under the polygon it left 80 px empty in the walk's first eight frames
    sk.label(
        NOTE_5_19,
        f"pink ○: new knots; intervals now\n{halves}",
        RESULT,
        14,
        role="note",
        distance=0.0,
    )
    return sk


@figure(
    "Interval halving for a non-uniform cubic B-spline curve",
    "Halving every interval of a periodic cubic: a new point on each edge (eq. 5.4), then a new "
    "point for each old vertex (eq. 5.5); the refined polygon defines the same curve.",
    src(20),
    steps=lambda: sketch_5_20(walk=True).walk(),
)
def fig_5_20() -> Sketch:
    return sketch_5_20()


def halving_data() -> tuple[np.ndarray, KnotIntervals]:
    """Figure 5.20's periodic cubic: a pentagon and its knot intervals (bsviz's choice)."""
    d = intervals_data("fig_5_20")
    return np.array(d["control_points"], float), KnotIntervals(3, d["intervals"], periodic=True)


def sketch_5_20(walk: bool = False) -> Sketch:
    """Eq. 5.4's edge points, then eq. 5.5's vertex points; for a ``walk``, each edge point's
    step highlights the control polygon edge it divides (as draw_steps(parents=True)). The
    pentagon is 5.20's own (``halving_data``): on the hexagon of 5.9 and 5.22 the vertex points
    Q₀, Q₄, Q₆, Q₈ sat 76–107 px from P₀, P₂, P₃, P₄ at 22 px, too close for a label nearer its
    own point; on five vertices each corner is sharper and every Qᵢ label finds one."""
    P, iv = halving_data()
    Q, _ = halve_intervals(P, iv)
    N = len(P)
    title = "Interval halving, periodic cubic (eq. 5.4, 5.5)"
    sk = Sketch(view((-1.4, 14.4), (-2, 10)), (1920, None), title)
    sk.title_size = WALK_TITLE_SIZE  # the walk's frame titles as large as its 22-px labels
    curve_with_ticks(sk, interval_curve(P, iv))
    sk.polygon(P, closed=True)
    sk.labels_outward(P, [p_name(i) for i in range(N)], size=SUBSCRIPT_LABEL)
    center = P.mean(axis=0)
    for i, text in enumerate(interval_texts(iv)):  # on the edge, clear of its new point Q₂ᵢ₊₁
        a, b = P[i], P[(i + 1) % N]
        f = np.linalg.norm(Q[2 * i + 1] - a) / np.linalg.norm(b - a)
        m = a + (0.25 if f > 0.5 else 0.75) * (b - a)
        sk.label(m, text, INTERVAL, SUBSCRIPT_LABEL, prefer=m - center, role="interval")
    edge, vertex = LEVEL_COLORS[1], LEVEL_COLORS[2]
    for i in range(N):  # edge points, eq. 5.4
        q = Q[2 * i + 1]
        a, b = P[i], P[(i + 1) % N]
        f = np.linalg.norm(q - a) / np.linalg.norm(b - a)
        sk.begin_step(
            f"Q{subscript(2 * i + 1)} lies {fraction(f)} of the way from "
            f"{p_name(i)} to {p_name((i + 1) % N)} (eq. 5.4)",
            f"an edge point {fraction(f)} of the way along the {ORDINAL[i]} edge (eq. 5.4)",
        )
        if walk:
            sk.segment(a, b, edge, width=2.4, role="parent_edge")
        sk.points(q, edge, size=13)
        sk.label(
            q, "Q" + subscript(2 * i + 1), edge, SUBSCRIPT_LABEL, prefer=q - center, distance=6.0
        )
    corners, ms = [], []
    for i in range(N):  # vertex points, eq. 5.5
        q = Q[2 * i]
        left, right = Q[(2 * i - 1) % (2 * N)], Q[2 * i + 1]
        dm, di = iv[i - 1], iv[i]
        m = (di * left + dm * right) / (dm + di)
        sk.begin_step(
            f"M{subscript(i)} lies {fraction(dm / (dm + di))} of the way from "
            f"Q{subscript((2 * i - 1) % (2 * N))} to Q{subscript(2 * i + 1)}; "
            f"Q{subscript(2 * i)} lies halfway from {p_name(i)} to M{subscript(i)} (eq. 5.5)",
            f"a vertex point, halfway from the {ORDINAL[i]} vertex to M (eq. 5.5)",
        )
        sk.segment(left, right, GUIDE, width=1.2, role="chord")
        sk.segment(P[i], m, vertex, width=1.4, dashed=True, role="construction_line")
        sk.points(m, vertex, size=10, hollow=True, role="auxiliary")
        ms.append(m)
        sk.label(m, "M" + subscript(i), vertex, SUBSCRIPT_LABEL, prefer=center - m, distance=6.0)
        sk.points(q, vertex, size=13)
        corners.append((q, "Q" + subscript(2 * i), sk.step))
    last = "Q" + subscript(2 * N - 1)
    sk.begin_step(
        f"The new polygon Q₀…{last} (pink) defines the same curve, every interval halved",
        "The new polygon (pink) defines the same curve, every interval halved",
    )
    sk.polygon(Q, color=RESULT, closed=True, **NEW)
    named = np.vstack([P, Q, ms])
    for q, text, step in corners:  # each in its corner of the red and pink polygons, nearer
        # its own point than any other named one
        rivals = named[np.linalg.norm(named - q, axis=1) > 1e-9]
        options = dict(ignore={"knots"}, reach=75, cone=0.0, rivals=rivals)
        close_label(sk, q, text, vertex, SUBSCRIPT_LABEL, q - center, step, **options)
    return sk


@figure(
    "Degree elevating a degree one and degree two B-spline",
    "Degree elevation keeps the curve and puts a zero interval beside each old one, names kept "
    "(0, d₀, 0, d₁, … in b; d₀, 0, d₁, 0, … in d): (a, b) degree 1 → 2 adds the edge midpoints; "
    "(c, d) degree 2 → 3 by eq. 5.9.",
    src(21),
)
def fig_5_21():
    d = intervals_data("fig_5_21")
    P1 = np.array(d["linear"]["control_points"], float)
    iv1 = KnotIntervals(1, d["linear"]["intervals"])
    P2 = np.array(d["quadratic"]["control_points"], float)
    iv2 = KnotIntervals(2, d["quadratic"]["intervals"], periodic=True)
    va, vc = view((-1.5, 12.5), (-1.5, 9.5)), view((-2, 12.5), (-2.0, 10))
    return Panels(
        [
            elevation_scene(P1, iv1, "(a) degree 1 (curve = polygon)", va, False, **BIG),
            elevated_scene(P1, iv1, "(b) elevated to 2: pink midpoints added", va, False, **BIG),
            elevation_scene(P2, iv2, "(c) degree 2, periodic", vc, True, **BIG),
            elevated_scene(P2, iv2, "(d) elevated to 3: pink points by eq. 5.9", vc, True, **BIG),
        ],
        cols=2,
    )


#: Figure 5.22 (b)'s key: the centre of each line, the curve's widest part (in its walk too).
KEY_5_22 = (
    ((5.35, 4.15), LEVEL_COLORS[1], "green: edge points Pᵢ,ᵢ₊₁"),
    ((5.05, 3.35), LEVEL_COLORS[2], "purple: vertex points Qᵢ"),
)


@figure(
    "Degree elevating a degree three B-spline",
    "Degree elevation of a periodic cubic to degree 4: a new point for each edge and one for "
    "each vertex; the knot intervals become d₀, 0, d₁, 0, … and the curve is unchanged.",
    src(22),
)
def fig_5_22():
    P, iv = periodic_data()
    v = view((-2, 13), (-2, 10.5))
    Q, e = elevate_degree_intervals(P, iv)
    title = "(b) elevated to degree 4: intervals now on vertices"
    b = elevation_sketch(Q, e, title, v, True, elevated_texts(iv, e), **BIG)
    vertex, edge = Q[0::2], Q[1::2]  # Qᵢ (interval 0) and P_{i,i+1} (interval dᵢ)
    b.points(vertex, LEVEL_COLORS[2], size=12, role="vertex_points")
    b.points(edge, LEVEL_COLORS[1], size=12, role="edge_points")
    # the key inside the curve, one line each, centred exactly (the placer had pushed both
    # lines onto the curve) where the curve is widest: 19 px clear of it and of the polygon
    for where, color, text in KEY_5_22:
        corner_label(b, where, text, (0, 0), color, SUBSCRIPT_LABEL, role="note")
    return Panels([elevation_scene(P, iv, "(a) degree 3", v, True, **BIG), b.scene()], cols=2)


@figure(
    "Cubic B-spline with two knot intervals on one edge",
    "Split-interval notation: the top edge’s interval 3 is written as 1, 2; the expanded form "
    "performs the knot insertion and gives the same curve.",
    src(23),
)
def fig_5_23():
    sketches, _, (E, _e, fresh, where) = split_scenes([1, 2], 0)
    a, b, c = sketches
    b.label(where[0], "new knot:\nC∞ there", RESULT, 14, prefer=(0, -1), role="knot")
    center = E.mean(axis=0)
    for name, k in zip("ABC", fresh, strict=True):
        c.label(E[k], name, RESULT, 17, prefer=E[k] - center)
    return Panels(aligned_row(sketches), cols=3)


@figure(
    "Four knot intervals on one edge, expressing the de Boor algorithm",
    "Writing the top interval as 1, 0, 0, 2 inserts a triple knot t: the expanded form passes "
    "through one of its control points, P(t,t,t), the curve point the de Boor algorithm computes.",
    src(24),
)
def fig_5_24():
    d = intervals_data("fig_5_24")
    sketches, (P, iv), (E, _e, fresh, where) = split_scenes(d["parts"], d["split"])
    point = where[0]  # the triple knot t: 1 into the top interval
    b, c = sketches[1], sketches[2]
    b.label(point, "triple\nknot t", RESULT, 14, prefer=(0, -1), role="knot")
    label = str(PolarLabel.of("t", "t", "t"))
    (k,) = [k for k in fresh if np.allclose(E[k], point)]
    # P(t,t,t), the construction's result, in the result colour (as the triple knot in (b), 5.13)
    c.points(point, RESULT, size=15, role="de_boor_point")
    # the de Boor construction the expanded form performs: one insertion of t puts three
    # level-1 points on the old edges, the second two level-2 points, the third P(t,t,t)
    j, parts = d["split"], d["parts"]
    once, _ = split_interval(P, iv, j, parts[0] / iv.d[j])
    level1 = [q for q in once if not np.any(np.all(np.isclose(P, q), axis=1))]
    level2 = [E[q] for q in fresh if q != k and not any(np.allclose(E[q], r) for r in level1)]
    corner = [P[j % len(P)], P[(j + 1) % len(P)]]  # the old edge that carried the interval
    c.segment(*corner, GUIDE, width=1.4, dashed=True, role="old_edge")
    for r0, r1 in zip(level1[:-1], level1[1:], strict=True):
        c.segment(r0, r1, LEVEL_COLORS[1], width=1.8, role="construction_line")
    c.points(np.array(level1), LEVEL_COLORS[1], size=12, role="construction")
    c.segment(level2[0], level2[-1], LEVEL_COLORS[2], width=1.8, role="construction_line")
    c.points(np.array(level2), LEVEL_COLORS[2], size=12, role="construction")
    # the two zero intervals and P(t,t,t) in a panel of their own beside (c), the triple knot's
    # corner magnified 4× (in the full view they crowded the curve round P(t,t,t)); (a), (b)
    # above (c) and it: an inset under (c) left a 265-px empty band under (a) and (b)
    zeros = [p for p in c.pending if p.text == "0"]
    c.pending = [p for p in c.pending if p.text != "0"]
    m = magnified_panel(c, *BOX_5_24, MAGNIFY_5_24, f"the grey box of (c), ×{MAGNIFY_5_24}")
    for z in zeros:
        close_label(m, z.position, "0", z.color, z.size, z.prefer, role=z.role, cone=0.0)
    # the 2 outside the curve, above its edge (the placer put it inside, round P(t,t,t))
    close_pending(c, "2", cone=0.0)
    # under its point inside the curve, clear of the lines that meet there
    close_label(m, point, label, RESULT, 16, (0, -1), cone=0.7)
    # (a) and (b) side by side on one scale and data height (one pixel row per y); (c), in the
    # row under them, cropped to what it draws
    return Panels([*aligned_row(sketches[:2]), *aligned_row([c]), m.scene()], cols=2)


@figure(
    "Extracting a Bézier curve from a B-spline",
    "The i-th Bézier curve Q₀…Q₃ of a cubic B-spline from P_{i−1}…P_{i+4} by the closed forms "
    "eq. 5.10–5.13: Q₁, Q₂ divide the edge P_{i+1}P_{i+2}, Q₀ and Q₃ lie between them and "
    "auxiliary points on the neighbouring edges.",
    src(25),
    steps=lambda: extraction_sketch(walk=True).walk(),
)
def fig_5_25() -> Sketch:
    return extraction_sketch()


@figure(
    "Knot insertion",
    "Cubic knot insertion in closed form: the text’s P_A, P_B, P_C (A, B, C here) on three "
    "consecutive edges (eq. 5.15–5.17) replace P_{i+1} and P_{i+2}, and the curve does not change.",
    src(26),
    steps=lambda: insertion_sketch(walk=True).walk(),
)
def fig_5_26() -> Sketch:
    return insertion_sketch()


if __name__ == "__main__":
    from bsviz.app.cli import run_lesson_main

    run_lesson_main(__file__)
