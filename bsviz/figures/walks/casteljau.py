"""De Casteljau with all its levels on Cao's curves (FIG. 1 and 2), as a construction sketch.

Cao's control points (``data/cao_*.json``), t = 2/5: each new point lies t of the way along its
parent segment (levels in the construction colours); the last level is the curve point S(t).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from bsviz.figures.description import FigureSpec, Walk
from bsviz.figures.polar import bezier_samples, draw_control, draw_steps, view
from bsviz.figures.recipe import load_json
from bsviz.figures.sketch import Sketch
from bsviz.figures.style import LEVEL_COLORS, RESULT
from bsviz.figures.walks import walk_for
from bsviz.geometry.blossom import bezier_labels
from bsviz.geometry.constructions import de_casteljau_steps

T = Fraction(2, 5)
DATA = {"cao-1": "cao_bezier_cubic", "cao-2": "cao_polygon10"}


def _pt(p) -> str:
    return "(" + ", ".join(f"{float(v):.3g}" for v in p) + ")"


@walk_for("cao-1", "cao-2")
def casteljau_walk(spec: FigureSpec) -> Walk:
    """One step per level r = 1..n: every point P_i^r = (1 − t) P_i^(r−1) + t P_(i+1)^(r−1)."""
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
        sk.begin_step(
            f"Level {level}: {len(steps)} point{'s' if len(steps) > 1 else ''}, each t = {T} "
            f"of the way along its segment; {first.label if n <= 3 else f'P₀^{level}'} = "
            f"{_pt(first.point)}" + (f" is the curve point S({T})" if last else "")
        )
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
    return sk.walk()
