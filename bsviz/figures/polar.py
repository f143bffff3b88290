"""Drawing the polar-form and knot-interval constructions of Sederberg's chapter 5.

The lessons ``sederberg_5_polar`` (Figures 5.1–5.13) and ``sederberg_5_intervals`` (5.14–5.26)
say what each figure shows; the pieces they share live here: the inputs (``data/sederberg_*.json``),
the construction drawing (one colour per level, ``style.LEVEL_COLORS``, the ratio the text states
beside each new point) and the knot-interval labels on edges or vertices.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from bsviz.figures.description import View2D
from bsviz.figures.layout import subscript
from bsviz.figures.recipe import load_json
from bsviz.figures.sketch import Sketch, fit_height
from bsviz.figures.style import CONTROL, GUIDE, INTERVAL, KNOT, LEVEL_COLORS, RESULT, TEXT
from bsviz.geometry.blossom import control_point_labels
from bsviz.geometry.casteljau import bezier_curve
from bsviz.geometry.constructions import Construction, Step
from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.intervals import KnotIntervals, interval_curve
from bsviz.geometry.knots import format_number

__all__ = [
    "PANEL",
    "SIZE",
    "SUBSCRIPT_LABEL",
    "TICK_SIZE",
    "bezier_polygons",
    "bezier_samples",
    "bounds_view",
    "clip_polyline",
    "magnified_copies",
    "magnifier_frames",
    "close_label",
    "close_pending",
    "corner_label",
    "curve_with_ticks",
    "d_name",
    "draw_control",
    "draw_steps",
    "end_cubic",
    "interval_label_edges",
    "interval_label_vertices",
    "intervals_data",
    "interval_text",
    "interval_texts",
    "main_cubic",
    "p_i",
    "p_name",
    "p_of",
    "periodic_data",
    "periodic_interval_sketch",
    "ratio_text",
    "view",
    "zoom",
]

SIZE = (1000, None)  # height follows each view's aspect
PANEL = (800, None)

#: DejaVu Sans draws the subscript digits (d₀, P₁) at about 0.6 of its digits' height (12 of
#: 20 px at font 14), so a label that carries them needs font 22 for them to be as tall as
#: the digits of the scenes' 13-px tick labels (19 px; tests/test_sederberg_figures.py).
TICK_SIZE = 13
SUBSCRIPT_LABEL = 22
#: The font size of the frame titles of the walks whose labels are :data:`SUBSCRIPT_LABEL`
#: (5.13, 5.18–5.22, 5.25, 5.26): at the titles' usual 18 px they read small beside the 22-px
#: labels on a projector; 5.5–5.7 and 5.12, labelled at 16–17 px, keep 18.
WALK_TITLE_SIZE = SUBSCRIPT_LABEL

# -- inputs -------------------------------------------------------------------------------------


def main_cubic():
    """Figure 5.3's cubic: knots 1..8 and six control points P(1,2,3)..P(6,7,8)."""
    d = load_json("sederberg_cubic.json")
    return [int(k) for k in d["knots"]], int(d["degree"]), np.array(d["control_points"], float)


def end_cubic():
    """Figure 5.10's cubic: knots [0,0,0,1,3,4,4,4] (Bézier end conditions)."""
    d = load_json("sederberg_end.json")
    return [int(k) for k in d["knots"]], int(d["degree"]), np.array(d["control_points"], float)


def intervals_data(key: str):
    """One entry of ``data/sederberg_intervals.json`` (the knot-interval figures' inputs)."""
    return load_json("sederberg_intervals.json")[key]


def periodic_data() -> tuple[np.ndarray, KnotIntervals]:
    """The periodic cubic of Figures 5.9 and 5.22: its polygon and knot intervals."""
    d = intervals_data("periodic")
    return np.array(d["control_points"], float), KnotIntervals(3, d["intervals"], periodic=True)


# -- names and views ----------------------------------------------------------------------------


def view(xlim, ylim) -> View2D:
    """A plane view without axes (the constructions are drawn on blank paper)."""
    return View2D(xlim=tuple(xlim), ylim=tuple(ylim), axes=False)


def bounds_view(points, pad=1.2, extra_top=0.0) -> View2D:
    """The view of whole units around all of ``points`` (a list of point arrays)."""
    A = np.concatenate([np.asarray(p, float)[:, :2] for p in points])
    lo, hi = A.min(axis=0) - pad, A.max(axis=0) + pad
    hi[1] += extra_top
    return view((np.floor(lo[0]), np.ceil(hi[0])), (np.floor(lo[1]), np.ceil(hi[1])))


def ratio_text(step: Step, value: bool = False) -> str:
    """The ratio a construction step divides its segment in, as the text writes it; with
    ``value`` a symbolic ratio is followed by its number (``(t−2)/3 = 5/6``)."""
    r = step.ratio
    if step.ratio_text is not None:
        if not value:
            return step.ratio_text
        num = str(r) if isinstance(r, Fraction) else f"{float(r):.3g}"
        return f"{step.ratio_text} = {num}".replace("-", "−")
    return str(r) if isinstance(r, Fraction) else f"{float(r):.3g}"


def d_name(j) -> str:
    """The knot interval d_j, subscript in the scenes' font."""
    return "d" + subscript(j)


def p_name(j) -> str:
    """The control point P_j, subscript in the scenes' font."""
    return "P" + subscript(j)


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


def p_i(k: int) -> str:
    """Sederberg's P_{i+k} (k relative to the extracted curve's index i)."""
    return "Pᵢ" + (subscript(f"{k:+d}") if k else "")


def p_of(label, knots, i) -> str:
    """The name P_{i+k} of a control point given by its polar label."""
    for j, lab in enumerate(control_point_labels(knots, 3)):
        if str(lab) == str(label):
            return p_i(j + 1 - i)  # control point j (0-based) is P_{j+1}
    return str(label)


def interval_texts(iv: KnotIntervals, names: bool = True) -> list[str]:
    """``d₀=1``, ``d₁=2``, … (or the bare values) for the intervals of ``iv``."""
    return [
        f"{d_name(i)}={format_number(x)}" if names else format_number(x) for i, x in enumerate(iv.d)
    ]


def bezier_samples(P, n=120) -> np.ndarray:
    """``n`` points of the Bézier curve of ``P`` over [0, 1] (de Casteljau)."""
    return bezier_curve(np.asarray(P, float), np.linspace(0, 1, n))


# -- drawing ------------------------------------------------------------------------------------


def draw_control(sk: Sketch, P, labels=None, closed=False, center=None, size=16, color=CONTROL):
    """Control polygon (dashed red, hollow circles) and its labels, pushed outward."""
    sk.polygon(P, color=color, closed=closed)
    if labels is not None:
        sk.labels_outward(P, [str(x) for x in labels], color=TEXT, size=size, center=center)


def draw_steps(
    sk: Sketch,
    con: Construction,
    steps=None,
    ratios=True,
    label_size=15,
    narrate=True,
    ratio_size=15,
    values=False,
    prefer: dict | None = None,
    parents: bool = False,
) -> None:
    """One construction step per Step: parent segment, new point and label in the level colour.

    When the construction's result is its last step alone (P(t,t,t), the curve point of the de
    Casteljau and de Boor algorithms, §5.1.1 and §5.9), that point and its label are drawn in
    the result colour, as every construction's result is (its segment keeps the level colour).
    A level-1 parent is an edge of the control polygon, drawn already; with ``parents`` (for
    walks) it is drawn again in the level colour, so the step that uses it highlights it.

    Level-1 labels go outside the control polygon, deeper levels inside it (toward the centroid
    of the initial points), each across the parent segment from its ratio, written as large
    as the label (at 12 px the ratios of 5.6 and 5.7 were smaller than the tick labels).
    ``prefer`` maps a label (``"P(4,4,5)"``) to other directions (label, ratio; ``None`` keeps
    one) where the curve runs too close across the segment: a ratio given a direction is placed
    before its label, which then finds room around it.
    """
    center = np.mean([np.asarray(p, float) for _, p in con.initial], axis=0)
    final = [str(x) for x in con.result_labels] == [str(con.steps[-1].label)]
    for st in con.steps if steps is None else steps:
        if narrate:
            sk.begin_step(st.narrate())
        line = LEVEL_COLORS[st.level % len(LEVEL_COLORS)]
        color = RESULT if final and st is con.steps[-1] else line
        a, b = (np.asarray(con.point(p), float) for p in st.parents)
        if st.level > 1:
            sk.segment(a, b, line, width=1.6)
        elif parents:
            sk.segment(a, b, line, width=2.4, role="parent_edge")
        sk.points(st.point, color, size=12)
        normal = np.array([-(b - a)[1], (b - a)[0]])
        inward = normal @ (center - np.asarray(st.point, float)) > 0
        if inward != (st.level > 1):
            normal = -normal
        towards, ratio_towards = (prefer or {}).get(str(st.label), (None, None))
        if ratios and ratio_towards is not None:  # placed first: the label finds room after it
            sk.label(st.point, ratio_text(st, values), color, ratio_size, ratio_towards, "ratio")
        sk.label(st.point, str(st.label), color, label_size, normal if towards is None else towards)
        if ratios and ratio_towards is None:  # beside its point, across the segment
            sk.label(st.point, ratio_text(st, values), color, ratio_size, -normal, "ratio")


def curve_with_ticks(
    sk: Sketch, c: BSplineCurve, per_span=48, values=False, size=11, label_size=14
) -> None:
    """The curve over its domain and its knots on it (hollow dark-cyan circles); with
    ``values`` each knot is written beside its circle (``t=3``), toward the polygon's inside."""
    sk.curve(c(c.sample(per_span)))
    a, b = c.domain
    ks = [k for k in np.unique(c.knots) if a <= k <= b]
    where = c(np.array(ks))
    sk.points(where, KNOT, size=size, hollow=True, role="knots")
    if values:
        center = np.asarray(c.control_points, float)[:, :2].mean(axis=0)
        for k, q in zip(ks, where, strict=True):
            sk.label(q, f"t={format_number(k)}", KNOT, label_size, prefer=center - q, role="knot")


def bezier_polygons(sk: Sketch, pieces, width=2.2, opacity=1.0, point_size=9) -> None:
    """The Bézier polygons of a B-spline's pieces, grey under it, their points small and filled
    (a wide band at ``opacity`` < 1 shows under a control polygon that runs along it)."""
    from bsviz.figures.description import Markers, Polyline

    for _span, Q in pieces:
        Q = np.asarray(Q, float)
        sk.add(Polyline(Q, GUIDE, width, role="bezier_polygon", opacity=opacity))
        sk.add(Markers(Q, GUIDE, point_size, False, "bezier_points"))


def corner_label(sk: Sketch, p, text, toward, color=TEXT, size=16, gap=8.0, role="label"):
    """A label whose box sits in the quadrant ``toward`` (signs of x and y) of the point ``p``,
    its nearest corner ``gap`` pixels from it on both axes (a zero sign centres it on that axis,
    its nearest side ``gap`` pixels away): drawn exactly there (the placer
    keeps the other labels clear of it), for long texts that fit only along one side."""
    from bsviz.figures.description import Label
    from bsviz.figures.layout import label_box

    lab = Label(np.asarray(p, float)[:2], str(text), color, size, role=role)
    w, h = label_box(lab)
    sx, sy = (1.0 if v > 0 else -1.0 if v < 0 else 0.0 for v in np.asarray(toward, float)[:2])
    lab.offset = (sx * (0.52 * w + gap), sy * (h / 2 + gap))  # 4 % for measured widths
    lab.placed = True
    return sk.add(lab)


def close_label(
    sk: Sketch,
    p,
    text,
    color=TEXT,
    size=16,
    prefer=(0, 1),
    step=None,
    clearance=1.5,
    reach=38,
    ignore=(),
    role="label",
    cone=-1.0,
    rivals=(),
):
    """A label for a point in a crowded corner, drawn within ``reach`` pixels of it: the first
    place, nearest first and then closest to the ``prefer`` direction, whose box keeps
    ``clearance`` pixels from every line and marker already in ``sk`` (the placer's own
    clearance is 4 px and would send it further, with a leader). Call it after everything
    near the point is drawn; ``step`` is the walk step it belongs to (default: the current);
    layers of a role in ``ignore`` may be crossed; ``cone`` keeps only the directions whose
    cosine with ``prefer`` is at least that (0: the half-plane of ``prefer``, so no line
    between the point and its label can part them); the box must be nearer ``p`` than every
    point of ``rivals`` (so it cannot be read as theirs). Falls back to the placer when no such
    place exists."""
    from bsviz.figures.description import Label
    from bsviz.figures.layout import label_box
    from bsviz.figures.placement import scene_obstacles
    from bsviz.figures.sketch import pixel_map

    to_px, _scale, _rect = pixel_map(sk.view, sk.size, bool(sk.title))
    lab = Label(np.asarray(p, float)[:2], str(text), color, size, role=role)
    half = np.asarray(label_box(lab), float) / 2
    layers = [la for la in sk.layers if getattr(la, "role", None) not in ignore]
    obs = scene_obstacles(layers, lambda q: to_px(np.asarray(q, float).reshape(-1, 2)))
    a = to_px(lab.position)
    others = to_px(np.asarray(rivals, float).reshape(-1, 2)) if len(rivals) else np.zeros((0, 2))
    drawn = [  # labels already fixed in place: kept apart as the placer keeps them
        (to_px(la.position) + np.asarray(la.offset), np.asarray(label_box(la)) / 2 + 2.0)
        for la in sk.layers
        if isinstance(la, Label) and la.placed
    ]
    u = np.asarray(prefer, float)[:2]
    u = u / (np.linalg.norm(u) or 1.0)
    ang = np.linspace(0.0, 2 * np.pi, 48, endpoint=False)
    dirs = np.column_stack([np.cos(ang), np.sin(ang)])
    dirs = dirs[np.argsort(-(dirs @ u), kind="stable")]
    dirs = dirs[dirs @ u >= cone - 1e-9]
    for r in np.arange(2.0, reach + 0.1, 2.0):
        for d in dirs:
            along = min(
                half[0] / abs(d[0]) if abs(d[0]) > 1e-9 else np.inf,
                half[1] / abs(d[1]) if abs(d[1]) > 1e-9 else np.inf,
            )
            c = a + d * (along + r)
            dx = np.maximum(np.abs(obs[:, 0] - c[0]) - half[0], 0.0)
            dy = np.maximum(np.abs(obs[:, 1] - c[1]) - half[1], 0.0)
            apart = all(np.any(np.abs(c - c2) >= half + h2) for c2, h2 in drawn)
            own = np.hypot(*np.maximum(np.abs(a - c) - half, 0.0))
            nearest = (np.hypot(*np.maximum(np.abs(others - c) - half, 0.0).T) > own).all()
            if apart and nearest and (dx * dx + dy * dy >= (obs[:, 2] + clearance) ** 2).all():
                lab.offset, lab.placed = (float(c[0] - a[0]), float(c[1] - a[1])), True
                sk.layers.append(lab)
                sk.step_of.append(sk.step if step is None else step)
                return lab
    sk.label(p, text, color, size, prefer=prefer, role=role)
    return None


def close_pending(sk: Sketch, text: str, prefer=None, **options) -> None:
    """Take the labels ``text`` still waiting for the placer out of ``sk`` and draw each now
    beside its point (:func:`close_label`, in the walk step it was made in): for labels that
    the placer's 4-px clearance would send more than 40 px away, onto a leader line. Call it
    once everything near their points is drawn."""
    mine = [p for p in sk.pending if p.text == text]
    sk.pending = [p for p in sk.pending if p.text != text]
    for p in mine:
        towards = p.prefer if prefer is None else prefer
        close_label(
            sk, p.position, p.text, p.color, p.size, towards, p.step, role=p.role, **options
        )


def interval_label_edges(sk: Sketch, P, texts, center=None, size=15) -> None:
    """Knot intervals on polygon edges (odd degree), each pushed outward from the polygon.

    With as many texts as points the polygon is closed (the last edge joins P_{N-1} to P_0).
    """
    P = np.asarray(P, float)
    c = P.mean(axis=0) if center is None else center
    N = len(P)
    for e, text in enumerate(texts):
        a, b = P[e], P[(e + 1) % N]
        mid = 0.5 * (a + b)
        sk.label(mid, text, INTERVAL, size, prefer=mid - c, role="interval")


def interval_label_vertices(sk: Sketch, P, texts, center=None, size=15) -> None:
    """Knot intervals on polygon vertices (even degree), each pushed outward from the polygon."""
    P = np.asarray(P, float)
    c = P.mean(axis=0) if center is None else center
    for p, text in zip(P, texts, strict=True):
        sk.label(p, text, INTERVAL, size, prefer=p - c, role="interval")


def interval_labels(sk: Sketch, P, iv: KnotIntervals, texts, size=14) -> None:
    """Knot intervals where the text puts them: on edges for odd degree, vertices for even."""
    if iv.degree % 2:
        interval_label_edges(sk, P, texts, size=size)
    else:
        interval_label_vertices(sk, P, texts, size=size)


def periodic_interval_sketch(
    P, iv: KnotIntervals, title, names=True, size=PANEL, v=None, label_size=14
) -> Sketch:
    """A periodic B-spline with its closed polygon and knot intervals (Figures 5.15, 5.16)."""
    P = np.asarray(P, float)
    c = interval_curve(P, iv)
    sk = Sketch(v or bounds_view([P, c(c.sample(48))], pad=1.8), size, title)
    curve_with_ticks(sk, c)
    sk.polygon(P, closed=True)
    interval_labels(sk, P, iv, interval_texts(iv, names), size=label_size)
    return sk


def _clip_segment(a, b, lo, hi):
    """The part of segment ab inside the box [lo, hi] (Liang–Barsky), or None."""
    t0, t1, d = 0.0, 1.0, b - a
    for k in range(2):
        for p, q in ((-d[k], a[k] - lo[k]), (d[k], hi[k] - a[k])):
            if p == 0:
                if q < 0:
                    return None
            elif p < 0:
                t0 = max(t0, q / p)
            else:
                t1 = min(t1, q / p)
    return None if t0 > t1 else (a + t0 * d, a + t1 * d)


def clip_polyline(points, lo, hi) -> list[np.ndarray]:
    """The pieces of the polyline ``points`` inside the box [lo, hi] (a zoom cuts, not scales)."""
    P = np.asarray(points, float)[:, :2]
    pieces, cur = [], []
    for a, b in zip(P[:-1], P[1:], strict=True):
        seg = _clip_segment(a, b, lo, hi)
        if seg is None:
            if len(cur) > 1:
                pieces.append(np.array(cur))
            cur = []
            continue
        if not cur or np.linalg.norm(cur[-1] - seg[0]) > 1e-9:
            if len(cur) > 1:
                pieces.append(np.array(cur))
            cur = [seg[0]]
        cur.append(seg[1])
    if len(cur) > 1:
        pieces.append(np.array(cur))
    return pieces


def magnified_copies(layer, lo, hi, to_target, inside) -> list:
    """The copies of ``layer`` a magnified view draws of the box [lo, hi]: a polyline clipped to
    the box (curves 1.5, other lines 1.25 times wider), a marker layer's points for which
    ``inside`` holds (1.5 times larger), each moved by ``to_target``; none of another kind."""
    import dataclasses

    from bsviz.figures.description import Markers, Polyline

    role = f"magnified_{layer.role}"
    if isinstance(layer, Polyline):
        P = np.asarray(layer.points, float)[:, :2]
        P = np.vstack([P, P[:1]]) if layer.closed else P
        width = layer.width * (1.5 if layer.role == "curve" else 1.25)
        return [
            dataclasses.replace(
                layer, points=to_target(piece), closed=False, width=width, label=None, role=role
            )  # fmt: skip
            for piece in clip_polyline(P, lo, hi)
        ]
    if isinstance(layer, Markers):
        keep = [p for p in np.asarray(layer.points, float) if inside(p)]
        if keep:
            return [dataclasses.replace(layer, points=to_target(np.array(keep)),
                                        size=layer.size * 1.5, label=None, role=role)]  # fmt: skip
    return []


def magnifier_frames(lo, hi, to_target) -> list:
    """The grey rectangles round the box [lo, hi] and round its magnified view."""
    from bsviz.figures.description import Polyline

    def rectangle(a, b, role):
        corners = np.array([a, (b[0], a[1]), b, (a[0], b[1])])
        return Polyline(corners, GUIDE, 1.5, closed=True, role=role)

    return [rectangle(lo, hi, "magnified_region"),
            rectangle(to_target(lo), to_target(hi), "magnifier")]  # fmt: skip


def zoom(sk: Sketch, xlim, ylim) -> None:
    """Cut ``sk`` to the box ``xlim`` × ``ylim``: polylines clipped, points and labels outside
    dropped, so the canvas (fitted to what is drawn) shows the box at a larger scale."""
    import dataclasses

    from bsviz.figures.description import Markers, Polyline

    lo, hi = np.array([xlim[0], ylim[0]], float), np.array([xlim[1], ylim[1]], float)

    def inside(p):
        return bool(np.all(p >= lo - 1e-9) and np.all(p <= hi + 1e-9))

    layers, steps = [], []
    for layer, step in zip(sk.layers, sk.step_of, strict=True):
        if isinstance(layer, Polyline):
            P = np.asarray(layer.points, float)[:, :2]
            if layer.closed:
                P = np.vstack([P, P[:1]])
            for piece in clip_polyline(P, lo, hi):
                layers.append(dataclasses.replace(layer, points=piece, closed=False))
                steps.append(step)
        elif isinstance(layer, Markers):
            keep = np.array([inside(p) for p in np.asarray(layer.points, float)[:, :2]])
            if keep.any():
                layers.append(dataclasses.replace(layer, points=np.asarray(layer.points)[keep]))
                steps.append(step)
        else:
            layers.append(layer)
            steps.append(step)
    sk.layers, sk.step_of = layers, steps
    sk.pending = [p for p in sk.pending if inside(p.position)]
    sk.view = view(xlim, ylim)
    if sk.size[1] is not None:
        sk.size = (sk.size[0], fit_height(sk.view, sk.size[0], bool(sk.title)))
