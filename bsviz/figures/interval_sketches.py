"""Drawing helpers of Sederberg's knot-interval figures (Figs. 5.17–5.25): a knot ruler, 5.18's
cubic, degree elevation panels with their interval texts, split intervals side by side,
closed-form constructions with their ratio formulas."""

from __future__ import annotations

import dataclasses
from collections import Counter
from fractions import Fraction

import numpy as np

from bsviz.figures.layout import Frame2D, subscript
from bsviz.figures.placement import prepare_scene
from bsviz.figures.polar import (
    PANEL,
    SUBSCRIPT_LABEL,
    WALK_TITLE_SIZE,
    bezier_samples,
    clip_polyline,
    close_label,
    corner_label,
    curve_with_ticks,
    d_name,
    interval_label_edges,
    interval_labels,
    interval_texts,
    intervals_data,
    magnified_copies,
    magnifier_frames,
    p_i,
    p_name,
    p_of,
    ratio_text,
    view,
    zoom,
)
from bsviz.figures.sketch import Sketch
from bsviz.figures.style import INTERVAL, KNOT, LEVEL_COLORS, NOTE, RESULT, TEXT
from bsviz.geometry.blossom import polar_curve
from bsviz.geometry.constructions import boehm_steps, cubic_bezier_pieces, cubic_insert_knot
from bsviz.geometry.intervals import (
    KnotIntervals,
    curve_points,
    elevate_degree_intervals,
    expand_split_interval,
    interval_curve,
    unwrap,
)
from bsviz.geometry.knots import format_number as fmt

NEW = dict(dashed=False, markers=False, width=2.0, role="new_polygon")  # a construction's result
SPLIT = (680, None)  # Figures 5.23, 5.24: three panels in a row, cropped to ≤ 1920 px in all
SPLIT_X = (-3.6, 11.6)  # room beside the square for the 22-px side intervals
#: Figure 5.24: the box round (c)'s triple knot corner (P(t,t,t), the two level-2 points, the
#: level-1 point on the old edge), and its panel's magnification
BOX_5_24, MAGNIFY_5_24 = ((1.2, 4.45), (4.8, 6.2)), 4
KNOT_NAMES = ["kᵢ₋₂", "kᵢ₋₁", "kᵢ", "kᵢ₊₁", "kᵢ₊₂", "kᵢ₊₃"]  # knots[1:7] for piece i = 2


def elevation_sketch(P, iv, title, v, closed, texts=None, size=PANEL, label_size=13) -> Sketch:
    """A curve with its polygon and knot intervals, before or after degree elevation."""
    sk = Sketch(v, size, title)
    curve_with_ticks(sk, interval_curve(P, iv))
    sk.polygon(P, closed=closed)
    interval_labels(sk, P, iv, texts or interval_texts(iv), size=label_size)
    return sk


def elevation_scene(P, iv, title, v, closed, texts=None, **options):
    """:func:`elevation_sketch`, finished."""
    return elevation_sketch(P, iv, title, v, closed, texts, **options).scene()


def elevated_texts(iv: KnotIntervals, e: KnotIntervals) -> list[str]:
    """The elevated intervals named after the ones they came from (d₀, 0, d₁, 0, … for an odd
    degree, 0, d₀, 0, d₁, … for degree 2 → 3): the text's names, never renumbered."""
    names = iter(interval_texts(iv))
    first = 0 if iv.degree == 2 else 1  # where the old intervals sit in the new list
    return [next(names) if k % 2 == first else fmt(x) for k, x in enumerate(e.d)]


def elevated_scene(P, iv, title, v, closed, **options):
    """The elevated curve of ``P``, ``iv`` with intervals named as before elevation, its new
    control points (those not in ``P``) filled in the result colour."""
    Q, e = elevate_degree_intervals(P, iv)
    sk = elevation_sketch(Q, e, title, v, closed, elevated_texts(iv, e), **options)
    old = np.asarray(P, float)
    new = [q for q in Q if not np.any(np.all(np.isclose(old, q, atol=1e-9), axis=1))]
    if new:
        sk.points(np.array(new), RESULT, size=11, role="new_points")
    return sk.scene()


def split_scenes(parts, j=0):
    """(a) the curve, (b) interval j written as ``parts`` with the knots they add marked on the
    curve, (c) the expanded form: the parts as bare numbers, the other intervals keep their
    names, the new control points marked in the result colour."""
    P, iv = square_data()
    v = view(SPLIT_X, (-1.6, 7.8))
    size = SUBSCRIPT_LABEL  # the subscripts as tall as the tick labels' digits
    texts = interval_texts(iv)
    written = ", ".join(fmt(p) for p in parts)
    a = Sketch(v, SPLIT, f"(a) top edge interval {fmt(iv.d[j])}")
    curve_with_ticks(a, interval_curve(P, iv), size=13)
    a.polygon(P, closed=True)
    interval_label_edges(a, P, texts, size=size)
    b = Sketch(v, SPLIT, f"(b) top interval written {written}")
    c_b = interval_curve(P, iv)
    curve_with_ticks(b, c_b, size=13)
    b.polygon(P, closed=True)
    interval_label_edges(b, P, texts[:j] + [f"{d_name(j)}={written}"] + texts[j + 1 :], size=size)
    s, _ = unwrap(P, iv)
    sums = np.cumsum(parts)[:-1]
    new_knots = sorted({float(s[iv.offset + j] + x) for x in sums})
    where = curve_points(P, iv, new_knots)
    b.points(where, RESULT, size=14, role="new_knot")
    E, e = expand_split_interval(P, iv, j, parts)
    m = len(parts)
    c = Sketch(v, SPLIT, f"(c) expanded: {fmt(iv.d[j])} → {written}")
    curve_with_ticks(c, interval_curve(E, e), size=13)
    c.polygon(E, closed=True)
    names = iter(texts[:j] + texts[j + 1 :])
    labels = [fmt(x) if j <= k < j + m else next(names) for k, x in enumerate(e.d)]
    centre = E.mean(axis=0)
    for k, text in enumerate(labels):  # the bare parts at 17 (were 14), the names at 22
        mid = 0.5 * (E[k] + E[(k + 1) % len(E)])
        big = 17 if j <= k < j + m else size
        c.label(mid, text, INTERVAL, big, prefer=mid - centre, role="interval")
    fresh = [k for k, q in enumerate(E) if not np.any(np.all(np.isclose(P, q), axis=1))]
    c.points(E[fresh], RESULT, size=13, role="new_points")
    return [a, b, c], (P, iv), (E, e, fresh, where)


def magnified_panel(sk: Sketch, lo, hi, factor: int, title: str) -> Sketch:
    """The box ``lo``–``hi`` of ``sk`` as a panel of its own, ``factor`` times ``sk``'s scale:
    ``sk``'s lines clipped to the box (curves 1.5, other lines 1.25 times wider) and its points
    inside it (1.5 times larger), in the box's own data coordinates, framed in grey as the box
    is in ``sk`` (Figure 5.24's triple knot corner beside its panel (c), where an inset under
    (c) left an empty band under (a) and (b)). Call it once the box's lines and points are
    drawn; label the panel's points at their own positions."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    scale = Frame2D.fit(sk.view, sk.size, sk.title).scale  # data units per pixel of sk
    border = sum(Frame2D.margins(view(SPLIT_X, (0, 1)), None)[:2])  # left + right, no axes
    width = int(round((hi[0] - lo[0]) / scale * factor + border))
    panel = Sketch(view((lo[0], hi[0]), (lo[1], hi[1])), (width, None), title)

    def same(p):
        return np.asarray(p, float)[..., :2]

    def inside(p):
        return bool(np.all(same(p) >= lo) and np.all(same(p) <= hi))

    for layer in list(sk.layers):
        for copy in magnified_copies(layer, lo, hi, same, inside):
            panel.add(copy)
    region, frame = magnifier_frames(lo, hi, same)
    sk.add(region)
    panel.add(frame)
    return panel


def aligned_row(sketches) -> list:
    """The finished scenes of one row of panels drawn at one scale, each cropped to what it
    draws and then extended to the row's common data height: one y falls on one pixel row in
    every panel, so the shared polygon sits level across (a), (b), (c) (a panel cropped alone is
    shorter and would sit high, its top at the row's top)."""
    scenes = [prepare_scene(sk.scene()) for sk in sketches]
    lo = min(sc.view.ylim[0] for sc in scenes)
    hi = max(sc.view.ylim[1] for sc in scenes)
    heights = []
    for sc in scenes:
        s = Frame2D.fit(sc.view, sc.size, sc.title).scale  # data units per pixel, kept
        heights.append(sc.size[1] + ((sc.view.ylim[0] - lo) + (hi - sc.view.ylim[1])) / s)
    h = round(max(heights))  # one height: the rounding of each would differ by a pixel
    return [
        dataclasses.replace(
            sc, view=dataclasses.replace(sc.view, ylim=(lo, hi)), size=(sc.size[0], h)
        )
        for sc in scenes
    ]


def fig_5_18_data():
    """Figure 5.18's open cubic, the interval it splits and where."""
    d = intervals_data("fig_5_18")
    P = np.array(d["control_points"], float)
    iv = KnotIntervals(3, d["intervals"], d["start"], d["end"])
    return P, iv, int(d["split"]), Fraction(d["t"]).limit_denominator(100)


def labelled_open_cubic(title) -> Sketch:
    """Figure 5.18's cubic: curve, knots, polygon and the names P₀ … P₅ (both panels)."""
    P, iv, _j, _t = fig_5_18_data()
    sk = Sketch(view((-1.5, 13.5), (-2.0, 8.5)), (950, None), title)  # two in 1920 px
    curve_with_ticks(sk, interval_curve(P, iv))
    sk.polygon(P)
    sk.labels_outward(P, [p_name(i) for i in range(len(P))], size=SUBSCRIPT_LABEL)
    return sk


def knot_ruler(sk: Sketch, y, x0, x1, knots, gaps, size=17, heading=None, stagger=False) -> None:
    """A horizontal ruler from ``x0`` to ``x1`` at height ``y``: a tick for each knot with its
    value (``knots``, texts) under it, the interval between two knots (``gaps``, one fewer)
    named above the line between their ticks, and a ``heading`` above it all."""
    xs = np.linspace(x0, x1, len(knots))
    sk.segment((x0, y), (x1, y), NOTE, width=2.0, role="ruler")
    for k, (x, text) in enumerate(zip(xs, knots, strict=True)):
        sk.segment((x, y - 0.14), (x, y + 0.14), NOTE, width=2.0, role="ruler_tick")
        # every other value lower, so long neighbours (d₀+d₁+d₂, d₀+d₁+d₂+d₃) keep apart; its
        # tick runs down to it
        low = y - 0.14 - (0.5 if stagger and k % 2 else 0.0)
        if low < y - 0.14:
            sk.segment((x, y), (x, low), NOTE, width=1.0, role="ruler_tick")
        sk.label((x, low), text, TEXT, size, prefer=(0, -1), role="knot_value", distance=6.0)
    for a, b, text in zip(xs[:-1], xs[1:], gaps, strict=True):
        sk.label(((a + b) / 2, y), text, INTERVAL, size + 3, prefer=(0, 1), role="ruler_interval")
    if heading:
        sk.label(((x0 + x1) / 2, y + 0.85), heading, NOTE, size, role="note", distance=0.0)


def cubic_525():
    """The cubic of Figures 5.25 and 5.26: knots, control points, and the piece i they show."""
    d = intervals_data("fig_5_25")
    return [float(k) for k in d["knots"]], np.array(d["control_points"], float), int(d["i"])


def closed_form_sketch(knots, P, title, size=(1400, None)) -> Sketch:
    """The cubic of Figures 5.25, 5.26 with its polygon labelled P_{i-1} … P_{i+4} and its
    knots k_{i-1} … k_{i+2} marked on the curve with their values."""
    sk = Sketch(view((-1.5, 16.5), (-1.5, 10.5)), size, title)
    sk.title_size = WALK_TITLE_SIZE  # the walks' frame titles as large as their 22-px labels
    c = polar_curve(knots, 3, P)
    sk.curve(c(c.sample(96)), width=3.0)
    sk.polygon(P)
    sk.labels_outward(P, [p_i(k) for k in range(-1, 5)], size=SUBSCRIPT_LABEL)
    a, b = c.domain
    inner = [k for k in np.unique(knots) if a <= k <= b]
    where = c(np.array(inner, float))
    sk.points(where, KNOT, size=12, hollow=True, role="knots")
    center = P.mean(axis=0)
    for k, q in zip(inner, where, strict=True):
        sk.label(q, f"t={fmt(k)}", KNOT, 14, prefer=center - q, role="knot")
    return sk


def ratio_formula(step) -> str:
    """(u − a)/(b − a) = r: the ratio of a polar-form step from the knots that differ."""
    left, right = (Counter(p.args) for p in step.parents)
    common = left & right
    ((a,),), ((b,),) = [(tuple((left - common).elements()),), (tuple((right - common).elements()),)]
    (u,) = tuple((Counter(step.label.args) - common).elements())
    return f"({fmt(u)}−{fmt(a)})/({fmt(b)}−{fmt(a)}) = {ratio_text(step)}"


def square_data():
    """The square polygon of Figures 5.23 and 5.24 and its periodic knot intervals."""
    d = intervals_data("square")
    return np.array(d["control_points"], float), KnotIntervals(3, d["intervals"], periodic=True)


ZOOM_5_25 = ((4.0, 12.0), (4.4, 9.5))  # the box of Figure 5.25 around its construction
# the ratio lines' pitch in data units, at SUBSCRIPT_LABEL (5.25 is enlarged, 5.26 is not)
ROW_5_25, ROW_5_26 = 0.3, 0.75


#: Edges Pᵢ…Pᵢ₊₃ named in walk-frame titles, which carry no subscripts (at the title's 18 px a
#: subscript is 11 px tall, under the 13-px tick digits); the narration keeps the names.
EDGE_ORDINAL = ("first", "middle", "last")


def _plain(shown: str, who, ratio: str) -> str:
    """Figure 5.25's step sentence without subscripts, for its frame title: Q₁ is 'Bézier point
    1', an edge Pᵢ₊ₖPᵢ₊ₖ₊₁ is 'the first / middle / last edge'."""
    digits = str.maketrans("₀₁₂₃₄₅₆₇₈₉", "0123456789")

    def name(x, head=False):
        return (
            ("Bézier point " if head else "point ") + x[1:].translate(digits) if x[0] == "Q" else x
        )

    edges = {(p_i(k), p_i(k + 1)): EDGE_ORDINAL[k] for k in range(3)}
    if tuple(who) in edges:
        return f"{name(shown, True)} lies {ratio} of the way along the {edges[tuple(who)]} edge"
    return f"{name(shown, True)} lies {ratio} of the way from {name(who[0])} to {name(who[1])}"


def extraction_sketch(walk: bool = False) -> Sketch:
    """Figure 5.25: the i-th Bézier curve of :func:`cubic_525` by the closed forms (eq.
    5.10–5.13), each step naming its equation; for a ``walk``, each level-1 step highlights the
    control polygon edge it divides."""
    knots, P, i = cubic_525()
    Qs = cubic_bezier_pieces(knots, P)[i - 1]
    a, b = knots[i + 1], knots[i + 2]  # k_i, k_{i+1} (Sederberg numbering from k_{-1})
    con = boehm_steps(knots, 3, P, (a, b))
    title = f"Bézier curve over [{fmt(a)}, {fmt(b)}], enlarged"
    sk = closed_form_sketch(knots, P, title, size=(1780, None))
    names = {str(lab): f"Q{subscript(j)}" for j, lab in enumerate(con.result_labels)}
    eqs = {"Q₀": "5.11", "Q₁": "5.10", "Q₂": "5.12", "Q₃": "5.13"}
    lines = []
    for st in con.steps:
        name = names.get(str(st.label))
        pa, pb = (np.asarray(con.point(p), float) for p in st.parents)
        who = [names.get(str(p)) or p_of(p, knots, i) for p in st.parents]
        shown = name or str(st.label)
        text = f"{shown} lies {ratio_text(st)} of the way from {who[0]} to {who[1]}"
        why = f" (eq. {eqs[name]})" if name else " (an auxiliary point)"
        sk.begin_step(text + why, _plain(shown, who, ratio_text(st)) + why)
        color = LEVEL_COLORS[st.level]
        if st.level > 1:
            sk.segment(pa, pb, color, width=1.6)
        elif walk:  # the control polygon edge it divides, as draw_steps(parents=True)
            sk.segment(pa, pb, color, width=2.4, role="parent_edge")
        sk.points(st.point, color, size=13)
        normal = np.array([-(pb - pa)[1], (pb - pa)[0]])
        if normal[1] < 0:
            normal = -normal
        size = SUBSCRIPT_LABEL if name else 15  # Q₀…Q₃ carry subscripts, P(2,4,4) none
        sk.label(st.point, shown, color, size, prefer=normal if name else -normal)
        lines.append((color, f"{shown}: {ratio_formula(st)} of {who[0]}→{who[1]}"))
    sk.begin_step(
        "Q₀…Q₃ is the Bézier curve of the B-spline over [kᵢ, kᵢ₊₁]",
        f"The Bézier polygon of the B-spline over [{fmt(a)}, {fmt(b)}]",
    )
    sk.polygon(Qs, color=RESULT, dashed=False, markers=False, width=2.5, role="bezier_polygon")
    sk.curve(bezier_samples(Qs), color=RESULT, width=5.0, role="bezier_curve")
    (x0, x1), (y0, y1) = ZOOM_5_25
    zoom(sk, (x0, x1), (y0, y1))
    for near, far, name in ((P[i], P[i - 1], p_i(0)), (P[i + 1], P[i + 2], p_i(3))):
        (piece,) = clip_polyline(np.array([near, far]), (x0, y0), (x1, y1))
        text = f"to {name}"  # where the edge leaves
        close_label(sk, piece[-1], text, TEXT, SUBSCRIPT_LABEL, near - far, step=0)
    knots_line = ", ".join(f"{n}={fmt(k)}" for n, k in zip(KNOT_NAMES, knots[1:7], strict=True))
    rows = [(TEXT, knots_line)] + [(c, t) for c, t in lines]
    last = sk.step
    for r, (color, text) in enumerate(rows):  # the knots from the start, each ratio in its step
        sk.step = r
        sk.label(
            ((x0 + x1) / 2, y0 + 0.2 + ROW_5_25 * (len(rows) - 1 - r)),
            text,
            color,
            SUBSCRIPT_LABEL,
            role="ratio",
            distance=0.0,
        )
    sk.step = last
    return sk


def insertion_sketch(walk: bool = False) -> Sketch:
    """Figure 5.26: the knot of :func:`cubic_525`'s data inserted in closed form (eq.
    5.15–5.17), A, B, C on three consecutive edges; for a ``walk``, each step highlights the
    control polygon edge its point divides."""
    knots, P, i = cubic_525()
    u = float(intervals_data("fig_5_25")["insert"])
    _, newP = cubic_insert_knot(knots, P, u)
    span = f"[{fmt(knots[i + 1])}, {fmt(knots[i + 2])}]"
    title = f"Inserting the knot {fmt(u)} into {span} (eq. 5.15–5.17)"
    # 1800 px wide: at 1400 A, B, C, the new knot and four labels crowded one 250-px corner
    sk = closed_form_sketch(knots, P, title, size=(1920, None))
    center = P.mean(axis=0)
    c = polar_curve(knots, 3, P)
    q_new = c(np.array([u]))[0]
    sk.points(q_new, RESULT, size=14, role="new_knot")

    def k(j):  # Sederberg's k_j (his numbering starts at k_{-1})
        return knots[j + 1]

    rows = [
        ("A", i, (k(i + 1), k(i - 2)), "5.15"),
        ("B", i + 1, (k(i + 2), k(i - 1)), "5.16"),
        ("C", i + 2, (k(i + 3), k(i)), "5.17"),
    ]
    color = LEVEL_COLORS[1]
    lines = []
    for name, j, (hi, lo), eq in rows:
        a, b = P[j - 1], P[j]  # P_j, P_{j+1} in Sederberg's 1-based numbering
        f = (u - lo) / (hi - lo)
        q = a + f * (b - a)
        sk.begin_step(
            f"{name} lies {f:.3g} of the way from {p_i(j - i)} to {p_i(j + 1 - i)} (eq. {eq})",
            f"{name} lies {f:.3g} of the way along the {EDGE_ORDINAL[j - i]} edge (eq. {eq})",
        )
        if walk:  # the control polygon edge it divides, as draw_steps(parents=True)
            sk.segment(a, b, color, width=2.4, role="parent_edge")
        sk.points(q, color, size=13)
        normal = np.array([-(b - a)[1], (b - a)[0]])
        if normal @ (q - center) < 0:
            normal = -normal
        sk.label(q, name, color, 20, prefer=normal)
        lines.append(
            f"{name} (eq. {eq}): ({fmt(u)}−{fmt(lo)})/({fmt(hi)}−{fmt(lo)}) = {f:.3g} "
            f"of {p_i(j - i)}→{p_i(j + 1 - i)}"
        )
    sk.begin_step(
        f"A, B, C replace {p_i(1)} and {p_i(2)}: the new polygon, the same curve",
        "A, B, C replace the two middle points: the new polygon, the same curve",
    )
    sk.polygon(newP, color=RESULT, **NEW)
    knots_line = ", ".join(f"{n}={fmt(x)}" for n, x in zip(KNOT_NAMES, knots[1:7], strict=True))
    last = sk.step
    for r, (col, text) in enumerate([(TEXT, knots_line)] + [(color, t) for t in lines]):
        sk.step = r  # the knots from the start, each ratio in its step
        sk.label((8.0, 3.6 - ROW_5_26 * r), text, col, SUBSCRIPT_LABEL, role="ratio", distance=0.0)
    sk.step = last
    # straight under the curve, where it is free, clear of the t=4 beside: above it A, B,
    # P(i+1) and the two polygons crowd one corner
    last, sk.step = sk.step, 0
    corner_label(sk, q_new, f"new knot\nt={fmt(u)}", (0, -1), RESULT, 15, gap=56.0, role="knot")
    sk.step = last
    return sk
