"""Bézier extraction of Hovey's quartic (Fig. 2.4) as a walk: knot insertion, then de Casteljau.

Hovey §2.3 states that the curve "equals the sum of its Bézier pieces"; the walk shows why. Each
interior knot is inserted until its multiplicity is p = 4 (Boehm's algorithm, one knot a step;
Sederberg §5.8 gives the polar form), after which the control points of each element are the
Bézier points of that element (Sederberg §5.3). De Casteljau's algorithm (Cao eq. 1.3, Sederberg
§5.2) on one element's five points then gives the B-spline's own point. Every number a narration
states is computed here.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from bsviz.figures.description import FigureSpec, Walk
from bsviz.figures.polar import clip_polyline
from bsviz.figures.recipe import load_json
from bsviz.figures.sketch import Sketch
from bsviz.figures.style import CONTROL, CURVE, KNOT, LEVEL_COLORS, RESULT, basis_color
from bsviz.figures.walks import NB, held, layered_frame, scene_frames, walk_for
from bsviz.geometry.casteljau import bezier_curve, de_casteljau
from bsviz.geometry.curve import BSplineCurve

_SUPER = "⁰¹²³⁴⁵⁶⁷⁸⁹"
_COUNT = {5: "five"}
_WORDS = {1: "once", 2: "twice", 3: "three times", 4: "four times"}
_ORDINAL = {1: "first", 2: "second", 3: "third", 4: "fourth", 5: "fifth"}


def _num(x: float) -> str:
    return f"{float(x):.4g}"


def _pt(p) -> str:
    return "(" + ", ".join(f"{float(v):.2f}" for v in p) + ")"


def _power(x: float) -> str:
    """``5.0 × 10⁻¹⁴``: a small number as the text writes one, not ``5.0e-14``."""
    mantissa, exponent = f"{float(x):.1e}".split("e")
    return f"{mantissa} × 10" + str(int(exponent)).translate(_EXPONENT)


_EXPONENT = str.maketrans("-0123456789", "⁻" + _SUPER)


def _knots_text(T) -> str:
    values, counts = np.unique(np.asarray(T, float), return_counts=True)
    parts = [_num(v) + (f"×{c}" if c > 1 else "") for v, c in zip(values, counts, strict=True)]
    return "{" + ", ".join(parts) + "}"


@walk_for("hovey-2.4")
def extraction_walk(spec: FigureSpec) -> Walk:
    """The quartic's five Bézier elements by knot insertion, one interior knot a step, then
    de Casteljau on the middle element (s = 1/2) and all five pieces over the curve."""
    figure = spec.make()
    cfg = load_json("Bingol_2D_curve.json")
    p = int(cfg["degree_t"])
    T0 = np.asarray(cfg["knot_vector_t"], float)
    curve = BSplineCurve(T0, p, np.asarray(cfg["coefficients"], float))
    a, b = curve.domain
    inner = [float(u) for u in np.unique(T0) if a < u < b]
    t = np.linspace(a, b, 801)
    C = curve(t)

    sk = Sketch(figure.view, (1000, None))
    n = len(curve.control_points)
    knots = f"T = {_knots_text(T0)}, {len(inner) + 1} elements; "
    # the frame's title says C³ in words (a superscript there is smaller than the tick digits)
    # and holds « 9 control points » whole
    sk.begin_step(
        f"The quartic (p = {p}) of Fig. 2.4: {n} control points, {knots}at each interior knot "
        f"it is C{_SUPER[p - 1]}, one polynomial piece per element",
        title=f"The quartic (p = {p}) of Fig. 2.4: {n}{NB}control{NB}points, "
        f"T = {_knots_text(T0)}, {len(inner) + 1} elements, one polynomial piece each, joined "
        f"with continuous derivatives up to the {_ORDINAL[p - 1]}",
    )
    sk.curve(C, CURVE, 3.0)
    sk.polygon(curve.control_points, CONTROL, width=1.8, size=13.0)
    sk.points(curve(np.array(inner + [a, b])), KNOT, 15.0, role="knots")
    for u in [a, *inner, b]:
        sk.label(curve(np.array([u]))[0], f"t = {_num(u)}", KNOT, 15, role="knot_label")

    pieces = []
    for j, u in enumerate(inner):
        before = len(curve.control_points)
        m = int(np.count_nonzero(curve.knots == u))
        curve = curve.insert_knots([u] * (p - m))
        segments = curve.bezier_segments()
        done = [s for s in segments if s[1] <= u + 1e-12 and s[0] >= (inner[j - 1] if j else a)]
        last = j == len(inner) - 1
        new = [s for s in segments if s[0] >= u - 1e-12] if last else []
        finished = done + new
        names = ", ".join(f"[{_num(s[0])}, {_num(s[1])}]" for s in finished)
        count = f"{before} → {len(curve.control_points)} control points"
        head = (f"Insert t = {_num(u)} {_WORDS.get(p - m, f'{p - m} times')} "
                f"(multiplicity {m} → {p} = p, Boehm): ")  # fmt: skip
        over = [f"over{NB}[{_num(e[0])}, {_num(e[1])}]" for e in finished]
        tail = (
            f"the five points over {names} are the Bézier points of those two elements"
            if last
            else f"the five points over {names} are that element’s Bézier points"
        )
        # the frame's title holds the count whole (it broke « 18 → 21 control | points ») and
        # names each element's five points (« the five points over [0.6, 0.8], [0.8, 1] »),
        # « over [0, 0.2] » held whole
        short = (
            f"the five points {over[0]} and {held(f'the five {over[1]}')} are those "
            "two elements’ Bézier points"
            if last
            else f"the five points {over[0]} are that element’s Bézier points"
        )
        sk.begin_step(f"{head}{count}; {tail}", title=f"{head}{count.replace(' ', NB)}; {short}")
        sk.polygon(curve.control_points, "#808080", width=1.4, size=10.0, role="refined_polygon")
        for s in finished:
            k = len(pieces)
            pieces.append(s)
            sk.polygon(s[2], basis_color(k), dashed=False, width=2.6, size=13.0,
                       role="bezier_polygon")  # fmt: skip
            # Hovey's own element numbers (Fig. 2.6): a circled k in the element's colour, small
            # enough to sit by its polygon ("element 2" needed a leader, "element 1" sat on
            # an edge of the original polygon)
            sk.label(s[2].mean(axis=0), str(k), basis_color(k), 16, circled=True,
                     prefer=s[2].mean(axis=0) - C.mean(axis=0), role="element_label")  # fmt: skip

    # the element whose Bézier polygon is largest: its de Casteljau levels are readable
    mid = int(np.argmax([np.ptp(piece[2], axis=0).prod() for piece in pieces]))
    t0, t1, Q = pieces[mid][:3]
    s_half = 0.5
    levels = de_casteljau(Q, s_half)
    point = levels[-1][0]
    t_mid = t0 + s_half * (t1 - t0)
    casteljau_step = sk.begin_step(
        f"De Casteljau on element\u00a0{mid} (t from {_num(t0)} to {_num(t1)}) at s = 1/2: "
        f"{p} levels, each point halfway along its segment, end at {_pt(point)} = "
        f"C({_num(t_mid)}), the B-spline’s own point"
    )
    colors = level_colors(basis_color(mid))
    for r, level in enumerate(levels[1:], start=1):
        color = colors[(r - 1) % len(colors)]
        if len(level) > 1:
            sk.polygon(level, color, dashed=False, markers=False, width=1.6,
                       role="construction_line")  # fmt: skip
        sk.points(level, color, 10.0)
    sk.points(point, RESULT, 16.0, role="result")
    sk.label(point, f"C({_num(t_mid)})", RESULT, 17, role="result_label")
    zoom = _magnified(figure.view, C, Q, levels, point, f"C({_num(t_mid)})", basis_color(mid))

    s = np.linspace(0.0, 1.0, 161)
    error = 0.0
    sk.begin_step("")
    for k, (u0, u1, P) in enumerate(piece[:3] for piece in pieces):
        B = bezier_curve(P, s)
        error = max(error, float(np.abs(B - curve(u0 + s * (u1 - u0))).max()))
        sk.curve(B, basis_color(k), 4.0, role="bezier_piece")
    head = (
        f"The {_COUNT.get(len(pieces), len(pieces))} Bézier pieces, each drawn by de Casteljau "
        "from its five points, are the curve: "
    )
    sk.narration[-1] = head + f"they differ from C(t) by at most {_power(error)}"
    # the frame's title without 10⁻¹⁴'s superscripts (smaller than the tick digits): the
    # decimal places to which the pieces and C(t) agree (their difference is under half a unit
    # of the last one)
    places = int(np.floor(-np.log10(2.0 * error)))
    sk.titles[-1] = head + f"they agree with C(t) to {places} decimal places"
    walk = sk.walk()
    frames = scene_frames(walk.scene, walk.step_of, walk.count)
    frames[casteljau_step - 1] = zoom  # the levels magnified: the full view crowds them
    # the last step, back in the full view, leaves them out (faint, they crowded the top)
    keep = [k for k, st in enumerate(walk.step_of) if st != casteljau_step]
    rest = dataclasses.replace(walk.scene, layers=[walk.scene.layers[k] for k in keep])
    frames[-1] = layered_frame(rest, [walk.step_of[k] for k in keep], walk.count)
    walk.narration[casteljau_step - 1] += f" (magnified {zoom.magnification:.1f}×)"
    walk.titles[casteljau_step - 1] = walk.narration[casteljau_step - 1]
    results = [[] for _ in walk.narration]
    results[casteljau_step - 1] = [f"C({_num(t_mid)})"]  # no earlier step shows it
    return Walk(frames[-1], [], walk.narration, frames=frames, results=results, titles=walk.titles)


def level_colors(element: str) -> list[str]:
    """The de Casteljau levels' colours (``LEVEL_COLORS``) without the element's own colour
    (in the current theme): element 4 is purple, as the third level was, so that level read as
    an edge of its faint Bézier polygon (Cao eq. 1.3's levels drawn over that polygon)."""
    from bsviz.figures import style

    own = style.themed(element)
    return [c for c in LEVEL_COLORS if style.themed(c) != own]


def _inside(P, box) -> np.ndarray:
    x0, x1, y0, y1 = box
    return (P[:, 0] >= x0) & (P[:, 0] <= x1) & (P[:, 1] >= y0) & (P[:, 1] <= y1)


def _magnified(view, C, Q, levels, point, name: str, color: str):
    """De Casteljau's levels on one element (Cao eq. 1.3) in a view magnified around them: the
    element's Bézier polygon and the curve faint, each level in its colour, ``point`` named.

    The box is that of the level points with a margin; the panel takes the box's own aspect
    (equal scales, 1000 px wide), so no empty band is left above or below the levels (a box
    widened to 5 : 3 left one, a fifth of the panel, over and under them), and the tick labels
    and the levels keep the full view's pixel sizes at about twice the scale.
    """
    from bsviz.figures.description import Scene, View2D

    pts = np.vstack(levels[1:])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = 0.12 * (hi - lo).max()
    lo, hi = lo - pad, hi + pad
    width = hi[0] - lo[0]
    height = max(hi[1] - lo[1], 0.3 * width)  # at least two y ticks, 5 apart
    mid_y = (lo[1] + hi[1]) / 2
    box = (float(lo[0]), float(hi[0]), float(mid_y - height / 2), float(mid_y + height / 2))
    step = 5.0 if width > 25 else 2.0
    ticks = lambda a, b: [float(v) for v in np.arange(np.ceil(a / step) * step, b, step)]  # noqa: E731
    zview = View2D(box[:2], box[2:], ticks(*box[:2]), ticks(*box[2:]), top_margin=view.top_margin)
    zs = Sketch(zview, (1000, None))
    zs.begin_step("context")
    lo, hi = (box[0], box[2]), (box[1], box[3])
    for run in clip_polyline(C, lo, hi):
        zs.curve(run, CURVE, 3.0)
    for run in clip_polyline(Q, lo, hi):
        zs.polygon(run, color, dashed=False, markers=False, width=2.6, role="bezier_polygon")
    zs.points(Q[_inside(Q, box)], color, 13.0, hollow=True, role="control_points")
    zs.begin_step("levels")
    colors = level_colors(color)
    for r, level in enumerate(levels[1:], start=1):
        c = colors[(r - 1) % len(colors)]
        if len(level) > 1:
            zs.polygon(level, c, dashed=False, markers=False, width=1.6, role="construction_line")
        zs.points(level, c, 10.0)
    zs.points(point, RESULT, 16.0, role="result")
    zs.label(point, name, RESULT, 17, prefer=(0.0, -1.0), role="result_label")
    w = zs.walk()
    scene = layered_frame(w.scene, w.step_of, 2)
    scene = Scene(scene.layers, scene.view, scene.size, prepared=True)
    scene.magnification = (view.xlim[1] - view.xlim[0]) / (box[1] - box[0])
    return scene
