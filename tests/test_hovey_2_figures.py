"""Hovey chapters 2–3: the numbers the document states, read from the figure descriptions."""

from fractions import Fraction

import numpy as np
import pytest

from bsviz import bernstein
from bsviz.app.lessons import select
from bsviz.errors import BsvizError
from bsviz.figures.curves import moved_control_point
from bsviz.geometry.casteljau import de_casteljau
from bsviz.geometry.fit import fit_knots, sample_parameters


def content(fid):
    (spec,) = select([fid])
    return spec.make()


def curve_of(fid):
    return content(fid).editable.curve


def test_declared():
    ids = [f.id for f in select(["hovey-2.*", "hovey-3.*"])]
    assert ids == [f"hovey-2.{k}" for k in range(1, 8)] + ["hovey-3.1"]


def test_2_1_bezier_equals_bernstein_form():
    c = curve_of("hovey-2.1")
    P = np.array([(0, 0), (0.6, 1.6), (2.1, 1.9), (3, 0)])
    assert np.allclose(c.control_points, P) and c.knots.tolist() == [0] * 4 + [1] * 4
    t = np.linspace(0, 1, 101)
    assert np.allclose(c(t), bernstein(3, t) @ P, atol=1e-14)
    labels = [lab.text for lab in content("hovey-2.1").of_role("knot_label")]
    assert labels == ["T₀", "T₄"]  # first index of each repeated knot


def test_2_2_inputs_and_knot_labels():
    c = curve_of("hovey-2.2")
    assert c.knots.tolist() == [0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1]
    assert c.control_points.tolist()[4] == [20, -1.5]
    labels = [lab.text for lab in content("hovey-2.2").of_role("knot_label")]
    assert labels == ["T₀", "T₄", "T₅", "T₆", "T₇"]


def test_2_3_double_knot_interpolates_p5():
    scene = content("hovey-2.3")
    c = scene.editable.curve
    assert np.allclose(c([4.0])[0], (5, 4), atol=1e-14)
    (knots,) = scene.of_role("knots")
    assert any(np.allclose(p, (5, 4)) for p in knots.points)
    assert "T₆" in [lab.text for lab in scene.of_role("knot_label")]


def test_2_4_equals_its_bezier_pieces_by_de_casteljau():
    c = curve_of("hovey-2.4")
    for t0, t1, Q in c.bezier_segments():
        for u in np.linspace(0, 1, 7):
            t = t0 + u * (t1 - t0)
            assert np.allclose(de_casteljau(Q, u)[-1][0], c([t])[0], atol=1e-11)


def test_2_5_asymmetric_about_x0():
    c = curve_of("hovey-2.5")
    pts = c(np.linspace(0, 7, 701))
    mirrored = pts * [-1, 1]
    # distance from each mirrored point to the curve: not zero everywhere
    d = np.min(np.linalg.norm(mirrored[:, None] - pts[None], axis=2), axis=1)
    assert d.max() > 1e-2
    assert np.allclose(pts[0], (1, 0)) and np.allclose(pts[-1], (1, 0))


@pytest.mark.parametrize("fid, degree", [("hovey-2.6", 2), ("hovey-2.7", 1)])
def test_periodic_elements(fid, degree):
    scene = content(fid)
    elements = scene.of_role("element")
    labels = scene.of_role("element_label")
    assert len(elements) == 8 and [lab.text for lab in labels] == [str(k) for k in range(8)]
    # Hovey's line styles by element index: solid, dashed, dash-dot, repeating
    assert [e.linestyle for e in elements] == ["solid", "dashed", "dashdot"] * 2 + [
        "solid",
        "dashed",
    ]
    P = np.array([(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1)], float)
    for k, e in enumerate(elements):
        if degree == 2:  # element k runs from (P_k+P_{k+1})/2 to (P_{k+1}+P_{k+2})/2
            assert np.allclose(e.points[0], (P[k] + P[(k + 1) % 8]) / 2)
            assert np.allclose(e.points[-1], (P[(k + 1) % 8] + P[(k + 2) % 8]) / 2)
        else:  # degree 1: the sides of the closed polygon
            assert np.allclose(e.points[0], P[k]) and np.allclose(e.points[-1], P[(k + 1) % 8])
    if degree == 2:  # C1 joins: the derivative leaving element k equals the one entering k + 1
        from bsviz.geometry.periodic import periodic_modified_bezier_elements

        parts = [element for _, element in periodic_modified_bezier_elements(P, 2)]
        h = 1e-6
        for k, part in enumerate(parts):
            nxt = parts[(k + 1) % 8]
            d_out = (part(1.0)[0] - part(1.0 - h)[0]) / h
            d_in = (nxt(h)[0] - nxt(0.0)[0]) / h
            assert np.allclose(d_out, d_in, atol=1e-5)
            assert np.allclose(d_out, P[(k + 2) % 8] - P[(k + 1) % 8], atol=1e-5)


def test_3_1_piegl_example_9_1():
    Q = np.array([(0, 0), (3, 4), (-1, 4), (-4, 0), (-4, -3)], float)
    tau = sample_parameters(Q, "chord")
    want = [Fraction(0), Fraction(5, 17), Fraction(9, 17), Fraction(14, 17), Fraction(1)]
    assert np.allclose(tau, [float(f) for f in want], atol=1e-15)
    T = fit_knots(tau, 3, 5, "average")
    assert np.allclose(T, [0, 0, 0, 0, 28 / 51, 1, 1, 1, 1], atol=1e-15)
    scene = content("hovey-3.1")
    c = scene.editable.curve
    assert np.allclose(c.knots, T, atol=1e-15)
    assert np.allclose(c(tau), Q, atol=1e-12)  # passes through each Q_k at tau_k
    diamonds = scene.of_role("samples")  # Hovey: an orange '+' in a diamond outline
    assert np.allclose([d.points[:4].mean(axis=0) for d in diamonds], Q)
    assert len(scene.of_role("sample_plus")) == 2 * len(Q)


def test_drag_update_moves_the_curve():
    scene = content("hovey-2.2")
    before = scene.of_role("curve")[0].points
    moved = moved_control_point(scene, 3, (15, 20))
    after = moved.of_role("curve")[0].points
    assert moved.editable.control_points[3].tolist() == [15, 20]
    assert not np.allclose(before, after)
    assert np.allclose(moved.of_role("polygon")[0].points[3], (15, 20))


@pytest.mark.render
def test_the_live_window_edits_an_explicit_curve_object():
    from bsviz.figures.description import EditableCurve
    from bsviz.render.live import LiveScene

    scene = content("hovey-2.2")
    assert isinstance(scene.editable, EditableCurve)
    assert scene.editable.degree == scene.editable.curve.degree
    from bsviz.figures.placement import prepare_scene

    moved = prepare_scene(scene.editable.moved(0, (1.0, 2.0)))  # as the renderer prepares it
    assert moved.view == scene.view and moved.size == scene.size  # the look is kept
    assert np.array_equal(moved.editable.knots, scene.editable.knots)
    with pytest.raises(BsvizError, match="does not exist"):
        scene.editable.moved(len(scene.editable.control_points), (0, 0))
    surface = select(["hovey-5.3"])[0].make()
    assert getattr(surface, "editable", None) is None
    with pytest.raises(BsvizError, match="no movable control points"):
        LiveScene(surface, plotter=None)


@pytest.mark.render
def test_live_scene_offscreen():
    from bsviz.render.live import LiveScene
    from bsviz.render.scene import make_plotter

    scene = content("hovey-2.3")
    plotter = make_plotter(scene.size)
    try:
        live = LiveScene(scene, plotter)
        before = live.curve_points().copy()
        n_actors = len(plotter.renderer.actors)
        live.move(5, (4.0, 5.0))
        assert not np.allclose(before, live.curve_points())
        assert np.allclose(live.curve([4.0])[0], (4, 5))  # the double knot follows P_5
        assert len(plotter.renderer.actors) == n_actors  # old actors replaced, not piled up
        assert plotter.screenshot(return_img=True).shape[2] == 3
    finally:
        plotter.close()


@pytest.mark.render
def test_live_scene_at_scale_2_draws_what_the_png_at_scale_2_shows():
    """``bsviz show --scale 2`` (a 4K projector): the window is the PNG's size × 2 and its
    lines and text are × 2 too, as ``bsviz build --scale 2`` draws them."""
    from bsviz.figures import style
    from bsviz.render.live import LiveScene
    from bsviz.render.scene import live_window_size, make_plotter, scene_image

    scene = content("hovey-2.2")
    with style.look("light", 1.0):
        small = live_window_size(scene)
    with style.look("light", 2.0):
        size = live_window_size(scene)
        png = scene_image(scene)
        plotter = make_plotter(size)
        try:
            LiveScene(scene, plotter)
            window = plotter.screenshot(return_img=True)
        finally:
            plotter.close()
    assert size == (2 * small[0], 2 * small[1])
    assert window.shape == png.shape
    dark_window = (window.min(axis=2) < 128).sum()
    dark_png = (png.min(axis=2) < 128).sum()
    assert abs(dark_window - dark_png) < 0.05 * dark_png  # lines and text × 2 as well
    assert np.abs(window.astype(int) - png.astype(int)).mean() < 2.0
