"""Sederberg's construction walks, corrected (review §2.13).

The figures' own sketches give the steps (5.6 and 5.7's Böhm steps with their parent edges,
5.7's Bézier polygon, 5.12's new polygon, 5.20's points M and 5.25's auxiliary points are named
and announced by the figures themselves); this walk adds the numbers at t = 4.5 (5.13).
"""

from __future__ import annotations

from bsviz.figures.description import FigureSpec, Walk
from bsviz.figures.polar import main_cubic
from bsviz.figures.walks import fraction_text, walk_for
from bsviz.geometry.constructions import de_boor_steps


def _drawn(spec: FigureSpec) -> Walk:
    """The walk of the figure's own sketch (its begin_step narration)."""
    return spec._run().walk()


def _pt(p) -> str:
    return "(" + ", ".join(f"{float(v):.2f}" for v in p) + ")"


@walk_for("sederberg-5.13")
def de_boor_walk(spec: FigureSpec) -> Walk:
    """Each ratio of the de Boor algorithm with its value at t = 4.5 and the point it gives."""
    knots, n, P = main_cubic()
    walk = _drawn(spec)
    t = 4.5
    numeric = de_boor_steps(knots, n, P, t, symbol=None)
    symbolic = de_boor_steps(knots, n, P, t, symbol="t")
    narration = []
    for sym, num in zip(symbolic.steps, numeric.steps, strict=True):
        a, b = sym.parents
        narration.append(
            f"{sym.label} = {num.label} lies {sym.ratio_text.replace('-', '−')} = "
            f"{fraction_text(num.ratio)} of the "
            f"way from {a} to {b}: {_pt(num.point)}"
        )
    narration[-1] += f", the curve point C({fraction_text(t)})"
    return Walk(walk.scene, walk.step_of, narration)
