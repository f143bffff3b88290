"""The drawing primitives: one-mesh markers, dashes through joins, strokes without slits, and
the shared plotter rendering the same pixels whatever it drew before."""

from __future__ import annotations

import numpy as np
import pytest

from bsviz.figures.description import Label, Markers, Polyline, Scene, View2D
from bsviz.render import primitives as P

pytestmark = pytest.mark.render  # the whole module draws (not imported by make test-fast)


def test_rings_of_a_layer_are_one_mesh():
    centres = np.column_stack([np.arange(100.0), np.zeros(100), np.zeros(100)])
    rings = P.ring_mesh(centres, 2.0, 1.5, n=40)
    discs = P.ring_mesh(centres, 2.0, 0.0, n=40)
    assert rings.n_cells == 100 * 80 and discs.n_cells == 100 * 40
    r = np.linalg.norm(rings.points[:40] - centres[0], axis=1)
    assert np.allclose(r, 2.0) and np.allclose(np.linalg.norm(rings.points[40:80], axis=1), 1.5)


def test_dashes_keep_their_length_through_a_join():
    """An L of two 10-unit legs, dashes 4 on / 3 off: the dash over the corner is one piece."""
    L = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])
    pieces = P.dash_pattern(L, (4.0, 3.0))
    lengths = [np.linalg.norm(np.diff(p, axis=0), axis=1).sum() for p in pieces]
    assert np.allclose(lengths[:-1], 4.0)  # the last is cut by the end
    corner = [p for p in pieces if any(np.allclose(q, [10.0, 0.0]) for q in p[1:-1])]
    assert len(corner) == 1  # the dash from 7 to 11 bends at the corner
    dashdot = P.dash_pattern(L, (4.0, 1.0, 1.0, 1.0))
    assert np.allclose(np.linalg.norm(np.diff(dashdot[1], axis=0), axis=1).sum(), 1.0)


def test_stroke_has_its_width_and_no_slit_at_a_join():
    L = np.array([[0.0, 0.0, 0.0], [10.0, 0.0, 0.0], [10.0, 10.0, 0.0]])
    mesh = P.stroke_mesh([L], 0.5)
    pts = mesh.points
    # the two sides at the join are shared by both segments: one vertex pair per polyline point
    assert mesh.n_points == 6 and mesh.n_cells == 4
    assert np.allclose(np.abs(pts[0, 1] - pts[1, 1]), 1.0)  # full width at the start


def test_unknown_linestyle_is_refused():
    import pytest

    with pytest.raises(ValueError, match="dashdot"):
        P.pattern_of(Polyline(np.zeros((2, 2)), linestyle="dotted"))


def _scene(size, text):
    layers = [
        Polyline(np.array([[0.0, 0.0], [9.0, 7.0]]), width=4.0),
        Markers(np.array([[2.0, 2.0]])),
        Label(np.array([5.0, 3.0]), text, offset=(20, 0)),
    ]
    return Scene(layers, View2D((0.0, 10.0), (0.0, 8.0)), size=size)


def test_the_shared_plotter_renders_the_same_pixels_in_any_order():
    from bsviz.figures.placement import prepare_scene
    from bsviz.render.scene import scene_image

    a, b = _scene((500, 413), "4 the label"), _scene((611, 377), "other")
    width, height = prepare_scene(_scene((500, 413), "4 the label")).size  # canvas fitted
    if P._SHARED.get("plotter") is not None:
        P._SHARED["plotter"].close()
    P._SHARED.clear()
    first = scene_image(a)
    scene_image(b)
    again = scene_image(a)
    assert (width, height) != (611, 377)  # a and b are drawn at two sizes
    assert first.shape == (height, width, 3) and (first == again).all()
