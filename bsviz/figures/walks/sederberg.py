"""Sederberg's construction walks, corrected (review §2.13).

The figures' own sketches give the steps; these walks move a result that was drawn from the
start to the step that announces it (5.7, 5.12), add the numbers at t = 4.5 (5.13) and name and
mark the points the narration speaks of (5.20's M, 5.25's auxiliary points).
"""

from __future__ import annotations

import copy

import numpy as np

from bsviz.figures.description import FigureSpec, Label, Markers, Walk
from bsviz.figures.polar import end_cubic, intervals_data, main_cubic
from bsviz.figures.recipe import load_json
from bsviz.figures.style import LEVEL_COLORS
from bsviz.figures.walks import fraction_text, walk_for
from bsviz.geometry.constructions import boehm_steps, de_boor_steps, insert_knot_steps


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


@walk_for("sederberg-5.12")
def insertion_walk(spec: FigureSpec) -> Walk:
    """The three new points, then the new polygon (it was background from step 1)."""
    knots, n, P = end_cubic()
    u = load_json("sederberg_end.json")["insert"]
    con = insert_knot_steps(knots, n, P, u)
    names = ", ".join(str(lab) for lab in con.result_labels)
    kv = ",".join(fraction_text(k) for k in con.knots)
    walk = _announce(
        _drawn(spec),
        {"new_polygon"},
        f"The new polygon {names} (knots [{kv}]) defines the same curve",
    )
    walk.results = [[] for _ in walk.narration]
    walk.results[-1] = ["new_polygon"]
    return walk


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
            f"{sym.label} = {num.label} lies {sym.ratio_text} = {fraction_text(num.ratio)} of the "
            f"way from {a} to {b}: {_pt(num.point)}"
        )
    narration[-1] += f", the curve point C({fraction_text(t)})"
    return Walk(walk.scene, walk.step_of, narration)


@walk_for("sederberg-5.20")
def halving_walk(spec: FigureSpec) -> Walk:
    """Eq. 5.4 and 5.5, with each vertex step's auxiliary point M marked and named."""
    walk = _drawn(spec)
    layers, step_of = list(walk.scene.layers), list(walk.step_of)
    narration = list(walk.narration)
    for layer, k in zip(walk.scene.layers, walk.step_of, strict=True):
        if getattr(layer, "role", None) == "construction_line" and layer.dashed:
            m = layer.points[1]
            layers.append(Markers(np.atleast_2d(m), LEVEL_COLORS[2], 10.0, True, "construction"))
            layers.append(Label(m, "M", LEVEL_COLORS[2], 15, (-18.0, 18.0)))
            step_of += [k, k]
            narration[k - 1] = narration[k - 1].replace("and the point", "and M, the point", 1)
    scene = copy.copy(walk.scene)
    scene.layers = layers
    scene.prepared = False  # the labels added here are placed by the lesson loader
    return Walk(scene, step_of, narration)


@walk_for("sederberg-5.25")
def extraction_walk(spec: FigureSpec) -> Walk:
    """Eq. 5.10–5.13, the auxiliary points named by their polar labels where they are made."""
    walk = _drawn(spec)
    d = intervals_data("fig_5_25")
    knots, P, i = [float(k) for k in d["knots"]], np.array(d["control_points"], float), d["i"]
    con = boehm_steps(knots, 3, P, (knots[i + 1], knots[i + 2]))
    results = {str(lab) for lab in con.result_labels}
    layers, step_of = list(walk.scene.layers), list(walk.step_of)
    narration = list(walk.narration)
    for s, st in enumerate(con.steps, start=1):
        if str(st.label) in results:
            continue
        narration[s - 1] = narration[s - 1].replace(
            "an auxiliary point", f"The auxiliary point {st.label}", 1
        )
        layers.append(Label(st.point, str(st.label), LEVEL_COLORS[st.level], 15, (0.0, 24.0)))
        step_of.append(s)
    scene = copy.copy(walk.scene)
    scene.layers = layers
    scene.prepared = False  # the labels added here are placed by the lesson loader
    return Walk(scene, step_of, narration)
