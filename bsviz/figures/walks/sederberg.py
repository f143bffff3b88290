"""Sederberg's construction walks, corrected (review §2.13).

The figures' own sketches give the steps (5.6 and 5.7's Böhm steps with their parent edges,
5.7's Bézier polygon, 5.12's new polygon, 5.20's points M and 5.25's auxiliary points are named
and announced by the figures themselves); 5.13's lesson narrates its walk with the numbers at
t = 4.5 (:func:`de_boor_numbers`).
"""

from __future__ import annotations

from bsviz.figures.description import Walk
from bsviz.figures.polar import main_cubic
from bsviz.figures.walks import fraction_text
from bsviz.geometry.constructions import de_boor_steps


def _pt(p) -> str:
    return "(" + ", ".join(f"{float(v):.2f}" for v in p) + ")"


def de_boor_numbers(walk: Walk) -> Walk:
    """Figure 5.13's walk (its sketch's, drawn for a walk) narrated with each ratio's value at
    t = 4.5 and the point it gives."""
    knots, n, P = main_cubic()
    t = 4.5
    numeric = de_boor_steps(knots, n, P, t, symbol=None)
    symbolic = de_boor_steps(knots, n, P, t, symbol="t")
    narration, titles = [], []
    # the frame titles one line at the walk's 22 px, 12 px clear of the 1526-px frame's edges
    # (VTK draws them 1.7 % wider than measured): « P(3,4,t): (t−2)/3 = 5/6 of the way … », as
    # the frame's ratio rows write it, without the numeric label and the point's coordinates,
    # and the last one « is halfway » (its ratio t−4 = 1/2 is written in the frame)
    for sym, num in zip(symbolic.steps, numeric.steps, strict=True):
        a, b = sym.parents
        ratio = f"{sym.ratio_text.replace('-', '−')} = {fraction_text(num.ratio)}"
        narration.append(
            f"{sym.label} = {num.label} lies {ratio} of the way from {a} to {b}: {_pt(num.point)}"
        )
        titles.append(f"{sym.label}: {ratio} of the way from {a} to {b}")
    narration[-1] += f", the curve point C({fraction_text(t)})"
    last, (a, b) = symbolic.steps[-1].label, symbolic.steps[-1].parents
    assert numeric.steps[-1].ratio == 0.5  # t = 4.5 in [4, 5]: the last ratio t − 4 is 1/2
    titles[-1] = f"{last} = C({fraction_text(t)}) is halfway from {a} to {b}"
    return Walk(walk.scene, walk.step_of, narration, titles=titles, title_size=walk.title_size)
