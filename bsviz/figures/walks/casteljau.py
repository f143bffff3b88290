"""De Casteljau with all its levels on Cao's curves (FIG. 1 and 2), as a construction sketch.

Cao's control points (``data/cao_*.json``), t = 2/5: each new point lies t of the way along its
parent segment (levels in the construction colours); the last level is the curve point S(t).
Narrated in the document's French by default (catalogue ``cao``, :mod:`bsviz.figures.i18n`),
coordinates with the decimal comma.
"""

from __future__ import annotations

import dataclasses
from fractions import Fraction

import numpy as np

from bsviz.figures.description import FigureSpec, Walk
from bsviz.figures.i18n import Texts, speaking
from bsviz.figures.polar import bezier_samples, draw_control, draw_steps, view
from bsviz.figures.recipe import load_json
from bsviz.figures.sketch import Sketch
from bsviz.figures.style import LEVEL_COLORS, RESULT
from bsviz.figures.walks import walk_for
from bsviz.geometry.blossom import bezier_labels
from bsviz.geometry.constructions import de_casteljau_steps

T = Fraction(2, 5)
DATA = {"cao-1": "cao_bezier_cubic", "cao-2": "cao_polygon10"}
_ = Texts("cao")


def _pt(p) -> str:
    """A plane point as the active language writes it: (1.2, 3.4), in French (1,2 ; 3,4)."""
    return _("({x}, {y})", x=float(p[0]), y=float(p[1]))


@walk_for("cao-1", "cao-2")
def casteljau_walk(spec: FigureSpec) -> Walk:
    """One step per level r = 1..n: every point P_i^r = (1 − t) P_i^(r−1) + t P_(i+1)^(r−1)
    (Cao, de Casteljau's algorithm), narrated in the document's language."""
    with speaking(spec.source.document):
        return _casteljau_walk(spec)


def _casteljau_walk(spec: FigureSpec) -> Walk:
    P = np.asarray(load_json(f"{DATA[spec.id]}.json")["control_points"], float)
    n = len(P) - 1
    con = de_casteljau_steps(P, T, symbol="t")
    lo, hi = P.min(axis=0) - 1.0, P.max(axis=0) + 1.0
    sk = Sketch(view((lo[0], hi[0]), (lo[1], hi[1])), (1000, None))
    sk.curve(bezier_samples(P), width=2.0)
    draw_control(sk, P, bezier_labels(n) if n <= 3 else None)
    by_level: dict[int, list] = {}
    for st in con.steps:
        by_level.setdefault(st.level, []).append(st)
    for level, steps in sorted(by_level.items()):
        last = level == n
        first = steps[0]
        name, point = first.label if n <= 3 else f"P₀^{level}", _pt(first.point)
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
        if n <= 3:
            draw_steps(sk, con, steps, narrate=False, label_size=14)
        else:  # degree 9: 45 polar labels would hide the construction; the levels' colours
            color = LEVEL_COLORS[level % len(LEVEL_COLORS)]
            points = np.array([st.point for st in steps], float)
            if len(points) > 1:
                sk.polygon(points, color=color, dashed=False, markers=False, width=1.6,
                           role="construction_line")  # fmt: skip
            sk.points(points, color, size=11)
            sk.label(first.point, f"P₀^{level}", color, 13)
        if last:
            sk.points(first.point, RESULT, size=16, role="curve_point")
    return dataclasses.replace(sk.walk(), step_title=_("Step {s}/{count}: {text}"))
