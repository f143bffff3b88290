"""The morphs of Hovey Figs. 5.9 and 5.14: one step per s = i/20 (every frame of the movie)."""

from __future__ import annotations

import copy
from fractions import Fraction

import numpy as np

from bsviz.figures.description import FigureSpec, Markers, Walk
from bsviz.figures.style import RESULT
from bsviz.figures.walks import NB, held, walk_for
from bsviz.geometry.shapes import half_cylinder_to_sphere_nets, square_to_triangle_net

MOVING = 27.0  # pixels: the ring round the control point a step's title follows, P(2,0)


def _pt(p) -> str:
    """``(0, 0.95, 0)`` with no-break spaces: a wrapped narration never splits a point."""
    return "(" + f",{NB}".join(f"{float(v):.6g}" for v in p) + ")"


@walk_for("hovey-5.9", "hovey-5.14")
def morph_walk(spec: FigureSpec) -> Walk:
    """Frame i at s = i/20, with the control point that moves most and where it is at s.

    The narration is the whole sentence; each frame's title (``Walk.titles``) keeps only the
    formulas, each held whole by no-break spaces, so a title breaks between them, never inside
    one (Hovey's morphs move every control point linearly in s, eq. 5.8 at each s)."""
    animation = spec.make()
    count = len(animation.frames)
    narration, titles, moving = [], [], []
    for i in range(count):
        s = Fraction(i, count - 1)
        head = held(f"s = {s}:")
        if spec.id == "hovey-5.9":
            net = square_to_triangle_net(float(s))
            start, end = square_to_triangle_net(0.0)[2, 0], square_to_triangle_net(1.0)[2, 0]
            formula = f"P(2,0) = (1{NB}−{NB}s)·{_pt(start)} + s·{_pt(end)} = {_pt(net[2, 0])}"
            text = f"s = {s}: every control point moves linearly in s; {formula}"
            # the rule as well as the formula: three lines, the band the walk's longest title
            # sets (Scene.title_lines), with no empty line under two
            title = f"{head} {held('every control point moves linearly in s;')} {held(formula)}"
            moving.append(net[2, 0])
        else:
            A, _ = half_cylinder_to_sphere_nets(float(s))
            row1 = f"row 1 at x = 1{NB}−{NB}s/4 = {float(1 - s / 4):g}"
            row2 = f"row 2 at x = 2{NB}−{NB}5s/4 = {float(2 - 5 * s / 4):g}"
            point = f"P(2,0){NB}={NB}{_pt(A[2, 0])}"
            moving.append(A[2, 0])
            text = f"s = {s}: {row1}, {row2}; {point}"
            # one clause a line: every step three lines (a balanced wrap gave two where the
            # numbers are short, three where long: the title jumped and left an empty line)
            title = f"{head} {held(row1 + ',')}\n{held(row2 + ';')}\n{point}"
            if s == 1:
                text += f": row{NB}2 has coalesced at the pole"
                title += f": row{NB}2 has coalesced at the pole"
        narration.append(text)
        titles.append(title)
    # the control-point rings of every step, carried by each step as a layer that is fitted,
    # not drawn (role "extent", bsviz.render.scene3d): every step has one camera and its axis
    # texts keep clear of the rings of all steps, so nothing moves but the net
    rings: dict[float, list] = {}
    for scene in animation.frames:
        for layer in scene.layers:
            if isinstance(layer, Markers) and len(layer.points):
                rings.setdefault(float(layer.size), []).append(np.asarray(layer.points, float))
    rings[MOVING] = [np.asarray(moving, float)]
    extent = [Markers(np.vstack(P), "#000000", size, True, "extent") for size, P in rings.items()]
    frames = []
    for scene, point in zip(animation.frames, moving, strict=True):  # larger than the cells
        scene = copy.copy(scene)
        # P(2,0), whose coordinates the title gives, ringed in the result colour
        ring = Markers(np.asarray([point], float), RESULT, MOVING, True, "moving_point")
        scene.layers = [*scene.layers, ring, *extent]
        scene.size = (2 * scene.size[0], 2 * scene.size[1])
        # one canvas for every step (not each fitted to its own narration's width): the
        # object stays put from step to step, as in the movie
        scene.prepared = True
        frames.append(scene)
    return Walk(frames[-1], [], narration, frames=frames, titles=titles)
