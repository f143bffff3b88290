"""The 3-D renderer's furniture: limits that cover the data, depth peeling under SSAA, measured
text, screen-space dashes, corner pile-ups, and flip-book cells that fill with their drawing."""

import numpy as np
import pytest

from bsviz.figures import load_json
from bsviz.figures.description import Animation, Markers, Polyline, Scene, View3D
from bsviz.figures.surfaces import surface_scene_from_config
from bsviz.render.animate import CELL_PAD, content_box, sheet_image
from bsviz.render.axis_texts import AxisText, unpiled
from bsviz.render.frame3d import DASH_PX, Frame3D, dashes_screen, project
from bsviz.render.primitives import make_plotter, screen_text
from bsviz.render.scene3d import (
    covering_view,
    enable_peeling,
    render_scene_3d,
    text_extent,
)

pytestmark = pytest.mark.render  # the whole module draws (not imported by make test-fast)


def test_covering_view_widens_only_the_limits_the_data_pass():
    """Hovey Table 5.2: P_02 and P_31 at z = −3 under the file's zlim [−2, 6]."""
    scene = surface_scene_from_config(load_json("hovey_5_2_table_5_2.json"))
    assert scene.view.zlim == (-2.0, 6.0)
    view = covering_view(scene.view, scene.layers)
    assert view.zlim[0] < -3.0 and view.zlim[1] == 6.0
    assert view.xlim == scene.view.xlim and view.ylim == scene.view.ylim
    assert view.zticks == scene.view.zticks
    inside = View3D((0, 8), (0, 8), (-4, 6))
    assert covering_view(inside, scene.layers) is inside


def test_points_below_the_files_floor_are_drawn_not_hidden_by_the_pane():
    config = load_json("hovey_5_1_table_5_2.json")
    scene = surface_scene_from_config(config)
    low = np.array([[0.0, 8.0, -3.0], [6.0, 4.0, -3.0]])
    scene.layers.append(Markers(low, color="#00ff00", size=16, hollow=False))
    plotter = make_plotter(scene.size)
    try:
        frame = render_scene_3d(scene, plotter)
        image = plotter.screenshot(return_img=True)
        pixels = project(plotter, frame.world(low))
    finally:
        plotter.close()
    h = image.shape[0]
    for x, y in np.rint(pixels).astype(int):
        r, g, b = image[h - 1 - y, x][:3]
        assert g > 200 and r < 80 and b < 80, (x, y, image[h - 1 - y, x])


def test_depth_peeling_survives_the_ssaa_pass():
    from vtkmodules.vtkRenderingOpenGL2 import (
        vtkDualDepthPeelingPass,
        vtkRenderStepsPass,
        vtkSequencePass,
    )

    plotter = make_plotter((200, 200))
    try:
        plotter.enable_anti_aliasing("ssaa")
        enable_peeling(plotter)
        p = plotter.renderer.GetPass()
        while not isinstance(p, vtkSequencePass):
            p = p.GetDelegatePass()
        passes = p.GetPasses()
        steps = [passes.GetItemAsObject(i) for i in range(passes.GetNumberOfItems())]
        steps = [s for s in steps if isinstance(s, vtkRenderStepsPass)]
        assert steps and all(
            isinstance(s.GetTranslucentPass(), vtkDualDepthPeelingPass) for s in steps
        )
        assert plotter.renderer.GetUseDepthPeeling()
    finally:
        plotter.close()


@pytest.mark.parametrize("text", ["0", "0.75", "−1", "x"])
def test_text_extent_is_the_drawn_size(text):
    import vtkmodules.vtkRenderingFreeType  # noqa: F401
    from vtkmodules.vtkRenderingCore import vtkTextRenderer

    plotter = make_plotter((300, 200))
    try:
        actor = screen_text(plotter, text, 100, 100, 10, "black")
        bbox = [0, 0, 0, 0]
        vtkTextRenderer.GetInstance().GetBoundingBox(actor.GetTextProperty(), text, bbox, 72)
    finally:
        plotter.close()
    assert text_extent(text, 10) == (bbox[1] - bbox[0] + 1, bbox[3] - bbox[2] + 1)


def test_dashes_keep_their_screen_length_on_a_foreshortened_segment():
    """A segment nearly along the line of sight: world-length dashes would turn to dots."""
    view = View3D((0, 1), (0, 1), (0, 1), elevation=30, azimuth=-60)
    frame = Frame3D(view, (600, 600))
    plotter = make_plotter((600, 600))
    try:
        frame.apply(plotter)
        a = frame.center - 0.4 * frame.direction
        b = frame.center + 0.4 * frame.direction + np.array([0.0, 0.0, 0.15])
        pieces = dashes_screen(np.array([a, b]), plotter)
        lengths = [
            np.linalg.norm(np.diff(project(plotter, d), axis=0), axis=1).sum() for d in pieces
        ]
    finally:
        plotter.close()
    assert len(pieces) >= 2
    assert np.allclose(lengths[:-1], DASH_PX, atol=0.05)
    assert lengths[-1] <= DASH_PX + 0.05


def _label(axis, x, y, title=False, at_end=True):
    return AxisText(axis, title, "0", np.array([x, y]), np.array([12.0, 20.0]), 10, at_end)


def test_a_corner_pile_up_keeps_one_label_and_every_title():
    z0, y0 = _label(2, 100, 100), _label(1, 104, 96)
    inner = _label(1, 300, 100, at_end=False)
    x_title = _label(0, 300, 110, title=True)  # over the inner y tick
    kept = unpiled([z0, y0, inner, x_title])
    assert z0 not in kept and y0 in kept  # z's end tick gives way at the corner
    assert inner not in kept and x_title in kept  # a title is never dropped
    apart = [_label(2, 100, 100), _label(1, 140, 100)]
    assert unpiled(apart) == apart


def test_flip_book_cells_are_cropped_to_their_drawing():
    white = np.full((100, 120, 3), 255, np.uint8)
    a, b = white.copy(), white.copy()
    a[40:50, 30:40] = 0
    b[45:70, 35:90] = 0
    assert content_box([a, b], pad=5) == (35, 75, 25, 95)
    scene = Scene(layers=[Polyline(np.zeros((2, 3)))], view=View3D((0, 1), (0, 1), (0, 1)))
    animation = Animation(frames=[scene, scene], sequence=[0, 1], sheet=[0, 1], sheet_cols=2)
    animation._images = [a, b]
    sheet = sheet_image(animation)
    pad = CELL_PAD  # the drawing spans rows 40–70, columns 30–90 of both frames
    assert sheet.shape == (30 + 2 * pad + 2 * 6, 2 * (60 + 2 * pad) + 3 * 6, 3)


def _long_box_scene() -> Scene:
    """The long box of hovey-5.8–5.13 (aspect 2.5 : 1 : 1) with one point, in 1000 × 820."""
    view = View3D(
        (0, 3), (0, 1), (0, 1), xticks=[0, 1, 2, 3], yticks=[0, 1], zticks=[0, 1],
        box_aspect=(2.5, 1, 1),
    )  # fmt: skip
    return Scene(layers=[Markers(np.array([[1.0, 0.5, 0.5]]))], view=view, size=(1000, 820))


def _drawn_box(scene: Scene) -> tuple[float, float, float, float]:
    """(x0, y0, x1, y1): the pixels the drawn box and its axis texts cover."""
    from bsviz.render.scene3d import content_box

    plotter = make_plotter(scene.size)
    try:
        frame = render_scene_3d(scene, plotter)
        return content_box(plotter, frame, axes=True)
    finally:
        plotter.close()


def test_the_box_and_its_axis_texts_fill_the_image_within_the_margin():
    from bsviz.render.scene3d import FIT_MARGIN

    scene = _long_box_scene()
    x0, y0, x1, y1 = _drawn_box(scene)
    w, h = scene.size
    assert x0 >= FIT_MARGIN - 1 and y0 >= FIT_MARGIN - 1
    assert x1 <= w - FIT_MARGIN + 1 and y1 <= h - FIT_MARGIN + 1
    # filled: the content reaches the margins on two opposite sides
    assert (
        min(x0, w - x1) < FIT_MARGIN + 2
        and max(x0, w - x1) < FIT_MARGIN + 2
        or (min(y0, h - y1) < FIT_MARGIN + 2 and max(y0, h - y1) < FIT_MARGIN + 2)
    )


def test_a_fitted_canvas_has_no_band_on_any_side():
    """A 3-D canvas shrinks to its content like a plane scene's (``fitted_scene``): the long box
    of 5.8–5.13 in 1000 × 820 left ~70 px empty above and below; fitted, every side of the box
    and its axis texts is ``FIT_MARGIN`` from the edge, and the canvas never grows."""
    from bsviz.render.scene3d import FIT_MARGIN, fitted_scene

    fitted = fitted_scene(_long_box_scene())
    w, h = fitted.size
    assert w <= 1000 and h < 760 and fitted.prepared and fitted_scene(fitted) is fitted
    x0, y0, x1, y1 = _drawn_box(fitted)
    for side in (x0, y0, w - x1, h - y1):
        assert FIT_MARGIN - 1 <= side <= FIT_MARGIN + 2, (x0, y0, w - x1, h - y1)


def test_a_label_on_a_control_point_circle_moves_outward_until_clear():
    from bsviz.render.axis_texts import RING_PAD, hits_disc, relaxed

    label = _label(2, 100, 100, at_end=False)
    label.out = np.array([-1.0, 0.0])
    disc = (np.array([110.0, 100.0]), 8.5)
    assert hits_disc(label, *disc)
    (moved,) = relaxed([label], [disc])
    assert not hits_disc(moved, *disc) and moved.centre[0] < 100 and moved.centre[1] == 100
    assert moved.centre[0] >= 110 - 8.5 - RING_PAD - 6 - 2.0 - 1e-9  # no further than needed


def test_side_by_side_labels_of_two_axes_are_pushed_apart_equal_ones_too():
    from bsviz.render.axis_texts import CORNER_PAD, MAX_PUSH, overlap, relaxed

    one, zero = _label(0, 100, 100), _label(1, 125, 100)
    one.text, zero.text = "1", "0"
    one.out, zero.out = np.array([-0.6, -0.8]), np.array([0.6, -0.8])
    assert overlap(one, zero, CORNER_PAD)
    kept = relaxed([one, zero], [])
    assert kept == [one, zero] and not overlap(one, zero, CORNER_PAD)
    # "0" and "0" of two axes at one corner, pushed the same way: both kept, apart (Hovey 5.1)
    a, b = _label(0, 100, 100), _label(2, 104, 100)
    a.out = b.out = np.array([0.0, -1.0])
    kept = relaxed([a, b], [])
    assert kept == [a, b] and not overlap(a, b, CORNER_PAD)
    for lab in kept:
        assert np.linalg.norm(lab.centre - lab.base) <= MAX_PUSH
    c, d = _label(0, 100, 100), _label(2, 100, 100)  # coincident, same out
    c.out = d.out = np.array([0.0, -1.0])
    assert relaxed([c, d], []) == [c, d] and not overlap(c, d, CORNER_PAD)


@pytest.mark.parametrize("figure_id", ["hovey-5.1", "hovey-5.5", "hovey-5.13"])
def test_every_tick_of_the_documents_3d_views_keeps_its_label(figure_id, monkeypatch, tmp_path):
    """The corners where two axes meet (5.1: y 0 with x 0; 5.5: y 1 with x 1; 5.13: z 0 with
    y 0) keep both labels, as Hovey's figures do: no pile-up is dropped (5.1's y "8", stacked
    under z's "−2", goes before that, by ``corner_ends``)."""
    import bsviz.render.axis_texts as axis_texts
    import bsviz.render.scene3d as scene3d
    from bsviz.app.lessons import select
    from bsviz.render import render_png

    dropped, real = [], axis_texts.unpiled

    def spy(labels, pad=6.0):
        kept = real(labels, pad)
        dropped.extend(lab.text for lab in labels if lab not in kept)
        return kept

    monkeypatch.setattr(axis_texts, "unpiled", spy)
    monkeypatch.setattr(scene3d, "unpiled", spy)
    (spec,) = select([figure_id])
    render_png(spec.make(), tmp_path / "f.png")
    assert (tmp_path / "f.png").exists() and dropped == []


def test_a_title_goes_between_two_ticks_not_beside_the_middle_one():
    from bsviz.render.axis_texts import title_fraction

    assert title_fraction([0.0, 1.0]) == 0.5
    assert title_fraction([0.0, 0.5, 1.0]) == 0.75
    assert title_fraction([0.0, 0.25, 0.5, 0.75, 1.0]) == 0.625
    assert title_fraction([0.0, 1 / 3, 2 / 3, 1.0]) == 0.5


def test_animation_frames_updated_in_one_scene_equal_frames_drawn_alone():
    from bsviz.app.lessons import select
    from bsviz.render.primitives import shared_plotter, snapshot
    from bsviz.render.scene3d import (
        draw_furniture_3d,
        draw_layers_3d,
        frame_images_3d,
        furniture_runs,
        marker_obstacles,
    )

    (spec,) = select(["hovey-5.14"])
    frames = [spec.make().frames[k] for k in (0, 9, 20)]
    assert furniture_runs(frames) == [[0, 1, 2]]
    images = frame_images_3d(frames)
    obstacles = marker_obstacles(frames)
    for scene, image in zip(frames, images, strict=True):
        plotter = shared_plotter(scene.size)
        frame = draw_furniture_3d(scene, plotter, obstacles)
        draw_layers_3d(scene, plotter, frame)
        assert np.array_equal(snapshot(plotter), image)
    assert not np.array_equal(images[0], images[2])


def _ring_gap_and_camera(scene):
    """The smallest gap (px) between a control-point ring and the image edge, and the camera."""
    from bsviz.render.primitives import shared_plotter
    from bsviz.render.scene3d import (
        _obstacles,
        covering_view,
        fit_frame,
        fitted_scene,
        marker_obstacles,
    )

    scene = fitted_scene(scene)
    frame = Frame3D(covering_view(scene.view, scene.layers), scene.size)
    frame.obstacles = marker_obstacles([scene])
    plotter = shared_plotter(scene.size)
    fit_frame(plotter, frame, True, scene.title)
    w, h = scene.size
    gaps = [
        min(c[0] - r, w - c[0] - r, c[1] - r, h - c[1] - r) for c, r in _obstacles(plotter, frame)
    ]
    return min(gaps), (tuple(np.round(frame.target, 6)), round(frame.view_angle, 6))


@pytest.mark.parametrize("figure_id", ["hovey-5.5", "hovey-5.6", "hovey-5.10"])
def test_a_ring_at_a_box_corner_keeps_the_fit_margin(figure_id):
    """The fit holds the markers' whole screen radius: 5.6's corner rings sat 5.5 px from the
    edge (the box corner, their centre, was what was fitted)."""
    from bsviz.app.lessons import select
    from bsviz.render.scene3d import FIT_MARGIN

    (spec,) = select([figure_id])
    gap, _ = _ring_gap_and_camera(spec.make())
    assert gap >= FIT_MARGIN - 1


def test_the_steps_of_a_morph_walk_share_one_camera():
    """hovey-5.14's 21 steps: the control points move, yet every step has the same camera (the
    rings of all steps are fitted), so nothing but the net moves; on main there were two."""
    from bsviz.app.lessons import select
    from bsviz.app.walk import frame, walk_of

    (spec,) = select(["hovey-5.14"])
    w = walk_of(spec)
    cameras = {_ring_gap_and_camera(frame(w, s))[1] for s in range(1, w.count + 1)}
    assert len(cameras) == 1


def test_one_of_two_equal_end_ticks_stacked_at_a_corner_is_kept():
    """hovey-5.11: y's "0" and z's "0" stacked 29 px apart at the y = z = 0 corner read as one;
    "1" over "0", and a "0" beside a "0" (another corner's pair, 5.5), both stay."""
    from bsviz.render.axis_texts import one_per_value

    def tick(axis, text, x, y):
        return AxisText(axis, False, text, np.array([x, y], float), np.array([13.0, 20.0]), 10,
                        at_end=True)  # fmt: skip

    y0, z0 = tick(1, "0", 935, 202), tick(2, "0", 940, 231)
    assert one_per_value([y0, z0]) == [y0]
    y1 = tick(1, "1", 935, 202)
    assert one_per_value([y1, z0]) == [y1, z0]
    beside = tick(1, "0", 960, 231)
    assert one_per_value([beside, z0]) == [beside, z0]


def test_an_end_tick_at_a_corner_stacked_on_another_axis_goes_if_its_axis_keeps_three():
    """hovey-5.1: y's "8" at the corner the z axis starts from, z's "−2" just above it (not at
    the corner: z starts at −3.3): "8" goes, y keeps 0, 2, 4, 6. Both labels at the corner
    ("0" over "1", 5.6), or an axis of fewer ticks, keep both."""
    from bsviz.render.axis_texts import corner_ends

    def tick(axis, text, y, corner):
        lab = AxisText(axis, False, text, np.array([80.0, y]), np.array([13.0, 20.0]), 10, True)
        lab.at_corner = corner
        return lab

    y8, z2 = tick(1, "8", 540, True), tick(2, "−2", 560, False)
    ys = [tick(1, t, 540 - 120 * k, False) for k, t in enumerate("642", 1)]
    assert corner_ends([y8, z2, *ys]) == [z2, *ys]
    assert corner_ends([y8, z2, *ys[:2]]) == [y8, z2, *ys[:2]]  # y would keep two
    z0 = tick(2, "0", 560, True)
    assert corner_ends([y8, z0, *ys]) == [y8, z0, *ys]


def _axis_labels(figure_id):
    """The axis texts of a figure's 3-D view as placed (fitted as its PNG is)."""
    from bsviz.app.lessons import select
    from bsviz.render.primitives import shared_plotter
    from bsviz.render.scene3d import (
        _draw_axes_3d,
        covering_view,
        fit_frame,
        fitted_scene,
        marker_obstacles,
    )

    (spec,) = select([figure_id])
    scene = fitted_scene(spec.make())
    frame = Frame3D(covering_view(scene.view, scene.layers), scene.size)
    frame.obstacles = marker_obstacles([scene])
    plotter = shared_plotter(scene.size)
    fit_frame(plotter, frame, True, scene.title)
    return _draw_axes_3d(plotter, frame, draw=False)


@pytest.mark.parametrize("figure_id", ["hovey-5.1", "hovey-5.4"])
def test_no_two_axes_tick_labels_stack_into_one_column(figure_id):
    """Tick labels of two axes one over the other (centres within a label width across) keep
    at least a label's height between their boxes: on main z's "−2" sat 10 px over y's "8"
    and the two read as the end of z's column "6, 4, 2, 0, −2"."""
    ticks = [lab for lab in _axis_labels(figure_id) if not lab.title]
    for i, p in enumerate(ticks):
        for q in ticks[i + 1 :]:
            if p.axis == q.axis:
                continue
            dx, dy = np.abs(p.centre - q.centre)
            if dx < max(p.size[0], q.size[0]):
                gap = dy - (p.size[1] + q.size[1]) / 2
                assert gap >= p.size[1], (p.text, q.text, gap)


def test_a_3d_walk_title_is_wrapped_at_the_font_it_is_drawn_at():
    """app.walk wraps a 3-D frame's title (without importing the renderer) at NARRATION_3D:
    it must be the font the renderer draws it at."""
    from bsviz.app.walk import NARRATION_3D
    from bsviz.render.scene3d import NARRATION_FONT

    assert NARRATION_3D == NARRATION_FONT


def test_a_wrapped_titles_band_holds_the_lines_its_walk_asks_for_not_a_fixed_three():
    """render.scene3d kept a band of three lines over every wrapped title (NARRATION_LINES), so
    a walk of two-line titles had an empty line over its box; the band now holds the frame's
    ``title_lines`` (its walk's longest title) or the title's own lines, whichever is more."""
    from bsviz.render.scene3d import title_band

    two, three = "Step 1/2: s = 0:\nrow 1", "Step 1/2: s = 0:\nrow 1\nrow 2"
    pitch = title_band((800, 900), three, 3) - title_band((800, 900), two, 2)
    assert pitch > 20  # one line of 14-px text at the title's line spacing
    assert title_band((800, 900), two, 3) == title_band((800, 900), three, 3)
    assert title_band((800, 900), three, 2) == title_band((800, 900), three, 3)
