"""De Casteljau with all its levels on Cao's curves (FIG. 1 and 2), as a construction sketch.

Cao's control points (``data/cao_*.json``), t = 2/5: each new point lies t of the way along its
parent segment (levels in the construction colours); the last level is the curve point S(t), in
the one result colour. Narrated in the document's French by default (catalogue ``cao``,
:mod:`bsviz.figures.i18n`), coordinates with the decimal comma. The degree 9 of FIG. 2 has nine
levels of 45 points: there each step shows its level strongly, the one before it faint (the
segments it divides) and the older ones barely, without their labels, on a wider canvas.
"""

from __future__ import annotations

import dataclasses
from fractions import Fraction

import numpy as np

from bsviz.figures.description import FigureSpec, Markers, Polyline, Scene, Walk
from bsviz.figures.i18n import Texts, speaking
from bsviz.figures.layout import subscript
from bsviz.figures.polar import bezier_samples, draw_control, view
from bsviz.figures.recipe import load_json
from bsviz.figures.sketch import Sketch
from bsviz.figures.style import LEVEL_COLORS, RESULT
from bsviz.figures.walks import FAINT, layered_frame, walk_for
from bsviz.geometry.constructions import de_casteljau_steps

T = Fraction(2, 5)
DATA = {"cao-1": "cao_bezier_cubic", "cao-2": "cao_polygon10"}
_ = Texts("cao")
SUPERSCRIPTS = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")
# level r's colour: the construction colours without red, the control polygon's (LEVEL_COLORS[0])
LEVELS = LEVEL_COLORS[1:]
PREVIOUS, OLD = 0.5, 0.1  # opacity of the previous level and of those before it (degree 9)


def _pt(p) -> str:
    """A plane point as the active language writes it: (1.2, 3.4), in French (1,2 ; 3,4)."""
    return _("({x}, {y})", x=float(p[0]), y=float(p[1]))


@walk_for("cao-1", "cao-2")
def casteljau_walk(spec: FigureSpec) -> Walk:
    """One step per level r = 1..n: every point P_i^r = (1 − t) P_i^(r−1) + t P_(i+1)^(r−1)
    (Cao, de Casteljau's algorithm), narrated in the document's language."""
    with speaking(spec.source.document):
        return _casteljau_walk(spec)


def cao_name(i: int, r: int) -> str:
    """The name of de Casteljau's point P_i^r in Cao's notation of control points, ``P₀³``:
    no polar label P(0,0,t), which the decimal comma of the French text would make ambiguous."""
    return f"P{subscript(i)}{str(r).translate(SUPERSCRIPTS)}"


def level_color(level: int) -> str:
    """The colour of de Casteljau's level ``level`` (1, 2, …): green, purple, orange, brown,
    then again; two consecutive levels always differ, and none is the polygon's red."""
    return LEVELS[(level - 1) % len(LEVELS)]


def _casteljau_walk(spec: FigureSpec) -> Walk:
    P = np.asarray(load_json(f"{DATA[spec.id]}.json")["control_points"], float)
    n = len(P) - 1
    dense = n > 3  # FIG. 2: nine levels
    con = de_casteljau_steps(P, T, symbol="t")
    lo, hi = P.min(axis=0) - 1.0, P.max(axis=0) + 1.0
    sk = Sketch(view((lo[0], hi[0]), (lo[1], hi[1])), (1400 if dense else 1000, None))
    sk.curve(bezier_samples(P), width=2.0)
    draw_control(sk, P, [f"P{subscript(i)}" for i in range(n + 1)], size=14 if dense else 16)
    by_level: dict[int, list] = {}
    for st in con.steps:
        by_level.setdefault(st.level, []).append(st)
    names = []
    for level, steps in sorted(by_level.items()):
        last = level == n
        first = steps[0]
        name, point = cao_name(0, level), _pt(first.point)
        names.append(name)
        if last:
            text = _(
                "Level {level}: one point, t = {t} of the way along its segment; "
                "{name} = {point} is the curve point S({t})",
                level=level, t=str(T), name=name, point=point,
            )  # fmt: skip
        else:
            text = _(
                "Level {level}: {count} points, each t = {t} of the way along its segment; "
                "{name} = {point}",
                level=level, count=len(steps), t=str(T), name=name, point=point,
            )  # fmt: skip
        sk.begin_step(text)
        # the level's points in its colour, joined: the segments the next level divides
        color = RESULT if last else level_color(level)
        points = np.array([st.point for st in steps], float)
        if len(points) > 1:
            sk.polygon(points, color=color, dashed=False, markers=False, width=1.6,
                       role="construction_line")  # fmt: skip
        if last:
            sk.points(first.point, RESULT, size=18 if dense else 16, role="curve_point")
        else:
            sk.points(points, color, size=12)
        if not dense:  # every point named; degree 9 (45 points) names the first of each level
            for i, q in enumerate(points):
                sk.label(q, cao_name(i, level), color, 15)
        else:
            sk.label(first.point, name, color, 17)
    walk = dataclasses.replace(sk.walk(), step_title=_("Step {s}/{count}: {text}"))
    walk.results = [[name] for name in names]
    frames = [level_frame(sk, walk, s, dense) for s in range(1, walk.count + 1)]
    return dataclasses.replace(walk, scene=frames[-1], step_of=[], frames=frames)


def level_frame(sk: Sketch, walk: Walk, s: int, dense: bool) -> Scene:
    """Step ``s``: the layers of steps 0..s drawn by :func:`layered_frame` (the new level
    highlighted), the previous level half strong (the segments the new points divide), the
    older ones faint, every label where the whole construction placed it. ``dense`` (degree 9):
    the older levels barely there, and only the labels of the polygon and of levels s − 1 and s,
    placed for this frame (no leader runs across hidden labels' places): two levels are read at
    a time."""
    scene, step_of = walk.scene, walk.step_of
    if dense:
        sub = Sketch(sk.view, sk.size, sk.title)
        for layer, k in zip(sk.layers, sk.step_of, strict=True):
            if k <= s:  # the same layer objects: layered_frame copies what it changes
                sub.layers.append(layer)
                sub.step_of.append(k)
        sub.pending = [p for p in sk.pending if p.step in (0, s - 1, s)]
        scene, step_of = sub._scene_and_steps()
    frame = layered_frame(scene, step_of, s)
    shown = [k for k in step_of if k <= s]  # the steps of the layers layered_frame kept
    for layer, k in zip(frame.layers, shown, strict=True):
        if 0 < k < s and isinstance(layer, Polyline | Markers):
            layer.opacity = PREVIOUS if k == s - 1 else OLD if dense else FAINT
    return frame
