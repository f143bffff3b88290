"""Sederberg's construction walks, corrected (review §2.13).

The figures' own sketches give the steps (5.12's new polygon, 5.20's points M and 5.25's
auxiliary points are named and announced by the figures themselves); these walks move a result
that was drawn from the start to the step that announces it (5.7) and add the numbers at
t = 4.5 (5.13).
"""

from __future__ import annotations

from bsviz.figures.description import FigureSpec, Walk
from bsviz.figures.polar import main_cubic
from bsviz.figures.walks import fraction_text, walk_for
from bsviz.geometry.constructions import boehm_steps, de_boor_steps


def _drawn(spec: FigureSpec) -> Walk:
    """The walk of the figure's own sketch (its begin_step narration)."""
    return spec._run().walk()


def _announce(walk: Walk, roles: set[str], sentence: str) -> Walk:
    """Move the layers of ``roles`` (drawn at step 0, so visible from step 1) to a new last step."""
    step = walk.count + 1
    step_of = [
        step if getattr(layer, "role", None) in roles else k
        for layer, k in zip(walk.scene.layers, walk.step_of, strict=True)
    ]
    return Walk(walk.scene, step_of, [*walk.narration, sentence])


def _pt(p) -> str:
    return "(" + ", ".join(f"{float(v):.2f}" for v in p) + ")"


@walk_for("sederberg-5.7")
def boehm_walk(spec: FigureSpec) -> Walk:
    """Böhm's two steps, then the Bézier polygon over [3, 4] announced in its own step."""
    knots, n, P = main_cubic()
    con = boehm_steps(knots, n, P, (3, 4))
    names = ", ".join(str(lab) for lab in con.result_labels)
    return _announce(
        _drawn(spec),
        {"bezier_polygon"},
        f"The Bézier polygon over [3,4]: {names} (pink) defines the B-spline there",
    )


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
