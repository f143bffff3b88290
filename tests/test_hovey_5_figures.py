"""Numbers of the chapter-5 figures (Hovey eq. 5.8, 4.2–4.3) and the animation files."""

from pathlib import Path

import numpy as np
import pytest

from bsviz.app.lessons import select
from bsviz.figures import load_json
from bsviz.figures.description import Animation, Markers, Polyline, Scene, Surface
from bsviz.figures.surfaces import surface_scene_from_config
from bsviz.geometry.shapes import (
    TABLE_5_2_NET,
    half_cylinder_to_sphere_nets,
    square_to_triangle_net,
)


def make(figure_id):
    (spec,) = select([figure_id])
    return spec.make()


def test_table_5_2_json_is_the_table():
    config = load_json("hovey_5_3_table_5_2.json")
    assert np.array_equal(np.array(config["coefficients"], dtype=float), TABLE_5_2_NET)
    assert config["camera-elevation"] == 65 and config["camera-azimuth"] == -105


def test_figure_5_3_grid_gives_s_half_half():
    scene = make("hovey-5.3")
    (surface,) = scene.of_role("surface")
    assert surface.points.shape == (3, 3, 3)  # 2^1 intervals: t, u in {0, 1/2, 1}
    # eq. 5.8 by hand: Bernstein weights (1,3,3,1)/8 in t and (1,2,1)/4 in u
    bt = np.array([1, 3, 3, 1]) / 8
    bu = np.array([1, 2, 1]) / 4
    expected = np.einsum("i,j,ijk->k", bt, bu, TABLE_5_2_NET)
    assert np.allclose(surface.points[1, 1], expected, atol=1e-14)
    assert np.allclose(expected, [3.0, 4.0, 9 / 16])  # (−3/4 + 3·6/4 + 3·3/4 − 6/4)/8
    # the corners interpolate the corner control points
    assert np.allclose(surface.points[0, 0], TABLE_5_2_NET[0, 0])
    assert np.allclose(surface.points[-1, -1], TABLE_5_2_NET[-1, -1])


def test_figure_5_4_has_17_by_17_points_and_the_views_match_the_pdf():
    scene = make("hovey-5.4")
    (surface,) = scene.of_role("surface")
    assert surface.points.shape == (17, 17, 3)
    assert (scene.view.elevation, scene.view.azimuth) == (65, -105)
    assert scene.of_role("net") and all(p.dashed for p in scene.of_role("net"))
    assert not make("hovey-5.1").of_role("surface")
    assert not make("hovey-5.1").of_role("net")
    v = make("hovey-5.14").frames[0].view
    assert v.parallel and (v.elevation, v.azimuth) == (40, 70)


def test_bilinear_shape_function_is_the_product_of_hats():
    (surface,) = make("hovey-5.5").of_role("surface")
    P = surface.points
    assert np.allclose(P[..., 2], (1 - P[..., 0]) * (1 - P[..., 1]), atol=1e-14)


def test_patch_colours_in_document_order():
    colors = [s.color for s in make("hovey-5.6").of_role("surface")]
    assert colors == ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#17becf"]


def test_normals_finite_at_collapsed_control_points():
    for fid in ("hovey-5.8", "hovey-5.10", "hovey-5.12"):
        for surface in make(fid).of_role("surface"):
            n = surface.normals
            assert np.all(np.isfinite(n))
            assert np.allclose(np.linalg.norm(n, axis=-1), 1.0)


def test_nurbs_quarter_circle_has_radius_one():
    graph = make("extra-nurbs-circle")
    arcs, error = graph.panels
    (rational,) = [s for s in arcs.series if s.role == "rational"]
    assert np.max(np.abs(np.hypot(rational.x, rational.y) - 1.0)) < 1e-14
    (poly,) = [s for s in error.series if s.role == "polynomial"]
    assert poly.y.max() == pytest.approx(3 * np.sqrt(2) / 4 - 1, abs=1e-12)


def test_morph_frames_start_and_end_nets():
    anim = make("hovey-5.9")
    assert isinstance(anim, Animation) and len(anim.frames) == 21
    first = anim.frames[0].of_role("control_points")[0].points.reshape(3, 3, 3)
    last = anim.frames[20].of_role("control_points")[0].points.reshape(3, 3, 3)
    assert np.array_equal(first, square_to_triangle_net(0.0))
    assert np.array_equal(last, square_to_triangle_net(1.0))
    anim = make("hovey-5.14")
    A0, B0 = half_cylinder_to_sphere_nets(0.0)
    A1, B1 = half_cylinder_to_sphere_nets(1.0)
    pts = [m.points.reshape(3, 3, 3) for m in anim.frames[20].of_role("control_points")]
    assert np.array_equal(pts[0], A1) and np.array_equal(pts[1], B1)
    assert np.allclose(A1[2], [0.75, 0, 0])  # row 2 at the pole
    pts = [m.points.reshape(3, 3, 3) for m in anim.frames[0].of_role("control_points")]
    assert np.array_equal(pts[0], A0) and np.array_equal(pts[1], B0)
    assert anim.sequence == list(range(21)) + list(range(20, -1, -1))
    assert anim.sheet == list(range(0, 20, 2))


@pytest.mark.render
@pytest.mark.slow  # over 9 s here
def test_gif_is_21_frames_forward_then_back_at_100_ms(tmp_path):
    from PIL import Image

    from bsviz.app.build import build_one

    (spec,) = select(["hovey-5.9"])
    result = build_one(spec, tmp_path)
    assert result.ok, result.error
    gif = Path(result.path).with_suffix(".gif")
    assert gif.exists() and not list(tmp_path.glob(".*tmp*"))
    im = Image.open(gif)
    assert im.info["loop"] == 0
    w, h = spec.make().frames[0].size
    assert im.size[0] < w - 20 and im.size[1] < h  # cropped to the drawing, like the cells
    frames, durations = [], []
    for k in range(im.n_frames):
        im.seek(k)
        frames.append(np.asarray(im.convert("RGB")))
        durations.append(im.info["duration"])
    # identical consecutive frames (20, 20) are stored once at twice the duration
    assert all(d % 100 == 0 for d in durations) and sum(durations) == 42 * 100
    timeline = [f for f, d in zip(frames, durations, strict=True) for _ in range(d // 100)]
    assert len(timeline) == 42
    for k in range(21):
        assert np.array_equal(timeline[k], timeline[41 - k])
    assert not np.array_equal(timeline[0], timeline[20])
    sheet = Image.open(result.path)
    assert sheet.size[0] > 2 * sheet.size[1]  # 2 rows x 5 columns


def test_surface_scene_from_config_defaults_and_errors():
    from bsviz.errors import BsvizError

    config = {
        "class": "surface",
        "name": "x",
        "degree_t": 1,
        "degree_u": 1,
        "knot_vector_t": [0, 0, 1, 1],
        "knot_vector_u": [0, 0, 1, 1],
        "coefficients": [[[0, 0, 1], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]],
    }
    scene = surface_scene_from_config(config)
    assert isinstance(scene, Scene)
    assert any(isinstance(x, Surface) for x in scene.layers)
    assert any(isinstance(x, Markers) for x in scene.layers)
    assert not any(isinstance(x, Polyline) for x in scene.layers)
    assert scene.view.xlim == (0.0, 1.0)
    with pytest.raises(BsvizError, match="coefficients"):
        surface_scene_from_config({**config, "coefficients": [[0, 0, 0]]})
    with pytest.raises(BsvizError, match="knot_vector_u"):
        surface_scene_from_config({k: v for k, v in config.items() if k != "knot_vector_u"})


@pytest.mark.render
@pytest.mark.slow  # over 9 s here
def test_movie_is_written_when_asked(tmp_path):
    """``bsviz build --movie``: the animation also as MP4 (imageio-ffmpeg, extra ``movie``)."""
    pytest.importorskip("imageio_ffmpeg")
    import imageio.v3 as iio

    from bsviz.app.build import build_one
    from bsviz.app.lessons import select

    (spec,) = select(["hovey-5.9"])
    result = build_one(spec, tmp_path, extras=("movie",))
    assert result.ok, result.error
    frames = iio.imread(tmp_path / "hovey-5.9.mp4", index=None)
    assert frames.shape[0] >= 41 and frames.ndim == 4
    assert not [p for p in tmp_path.iterdir() if ".tmp" in p.name]


# -- every number a caption states, checked against the figure's data ------------------------


def caption(figure_id) -> str:
    (spec,) = select([figure_id])
    return spec.caption


def test_caption_5_1_a_4_by_3_net_cubic_in_t_quadratic_in_u():
    assert "4 × 3" in caption("hovey-5.1") and "cubic in t, quadratic in u" in caption("hovey-5.1")
    config = load_json("hovey_5_1_table_5_2.json")
    assert np.asarray(config["coefficients"]).shape == (4, 3, 3)
    assert (config["degree_t"], config["degree_u"]) == (3, 2)
    (markers,) = make("hovey-5.1").of_role("control_points")
    assert len(markers.points) == 12


def test_caption_5_3_nine_points_2_by_2_non_planar_cells_and_the_corners():
    text = caption("hovey-5.3")
    assert "{0, ½, 1}" in text and "nine points" in text and "2 × 2 cells" in text
    (surface,) = make("hovey-5.3").of_role("surface")
    P = surface.points
    assert P.shape == (3, 3, 3) and surface.faceted  # 9 points, 2 x 2 cells shaded flat
    from bsviz.geometry.shapes import table_5_2_surface

    t, u, _ = table_5_2_surface().grid(1)
    assert np.allclose(t, [0, 0.5, 1]) and np.allclose(u, [0, 0.5, 1])
    # "not planar": a cell's fourth corner lies off the plane of its other three
    a, b, c, d = P[1, 1], P[2, 1], P[1, 2], P[2, 2]
    n = np.cross(b - a, c - a)
    assert abs(np.dot(d - a, n / np.linalg.norm(n))) > 0.5
    assert "P_00, P_02, P_30, P_32" in text
    for i, j in ((0, 0), (0, -1), (-1, 0), (-1, -1)):
        assert np.allclose(P[i, j], TABLE_5_2_NET[i, j])


def test_caption_5_4_17_by_17_points():
    assert "17 × 17" in caption("hovey-5.4")
    (surface,) = make("hovey-5.4").of_role("surface")
    assert surface.points.shape[:2] == (17, 17)


def test_caption_5_5_p00_at_height_one_and_the_others_at_zero():
    assert "P_00 = (0, 0, 1)" in caption("hovey-5.5")
    (markers,) = make("hovey-5.5").of_role("control_points")
    P = markers.points
    assert np.array_equal(P[0], [0, 0, 1]) and np.all(P[1:, 2] == 0)


def test_caption_5_6_and_5_7_six_patches_and_3_by_3_nets_at_0_half_1():
    assert "six bilinear Bézier patches" in caption("hovey-5.6")
    assert len(make("hovey-5.6").of_role("surface")) == 6
    assert "3 × 3 control points per face at 0, ½, 1" in caption("hovey-5.7")
    markers = make("hovey-5.7").of_role("control_points")
    assert len(markers) == 6
    for m in markers:
        assert len(m.points) == 9 and set(np.unique(m.points)) == {0.0, 0.5, 1.0}


def test_caption_5_8_four_patches_from_a_square_at_x_0_to_a_triangle_at_x_3():
    text = caption("hovey-5.8")
    assert "Four biquadratic patches" in text and "x = 0" in text and "x = 3" in text
    nets = [m.points.reshape(3, 3, 3) for m in make("hovey-5.8").of_role("control_points")]
    assert [float(np.unique(n[..., 0])[0]) for n in nets] == [0, 1, 2, 3]
    assert all(len(np.unique(n[..., 0])) == 1 for n in nets)
    square = nets[0]
    assert {tuple(square[i, j, 1:]) for i in (0, -1) for j in (0, -1)} == {
        (0, 0), (0, 1), (1, 0), (1, 1)
    }  # fmt: skip
    triangle = nets[-1]
    assert np.all(triangle[:, 0] == [3, 0, 0])  # column u = 0 coalesced at (3, 0, 0)


def test_caption_5_9_and_5_14_s_is_i_over_20_and_the_sheet_shows_0_to_0_9():
    for fid in ("hovey-5.9", "hovey-5.14"):
        text = caption(fid)
        assert "Frames 0, 2, …, 18 (s = 0 to 0.9)" in text and "all 21" in text
        anim = make(fid)
        assert len(anim.frames) == 21
        assert [anim.frames[k].title for k in anim.sheet] == [
            f"s = {k / 20:.2f}" for k in range(0, 20, 2)
        ]
    assert "s = i/20" in caption("hovey-5.9")


def test_caption_5_10_two_caps_at_x_0_and_3_and_an_arc_off_the_circle():
    text = caption("hovey-5.10")
    assert "(x = 0, x = 3)" in text
    caps = [m.points for m in make("hovey-5.10").of_role("control_points")][::2]
    assert [float(np.unique(c[:, 0])[0]) for c in caps] == [0.0, 3.0]
    cylinder = make("hovey-5.10").of_role("surface")[1].points
    r = np.hypot(cylinder[..., 1], cylinder[..., 2])
    assert r.max() == pytest.approx(3 * np.sqrt(2) / 4) and r.min() == pytest.approx(1.0)


def test_caption_5_12_radii_of_the_control_points_and_of_the_surface():
    text = caption("hovey-5.12")
    for number in ("x = 0 and x = 2", "radius ½", "radius 1", "0.75", "0.795", "0.530"):
        assert number in text
    scene = make("hovey-5.12")
    caps_net = [m.points for m in scene.of_role("control_points")][::2]
    middle_net = scene.of_role("control_points")[1].points.reshape(3, 3, 3)
    assert [float(np.unique(c[:, 0])[0]) for c in caps_net] == [0.0, 2.0]
    for c in caps_net:  # the arc's control points (the last column): (½, 0), (½, ½), (0, ½)
        arc = c.reshape(3, 3, 3)[:, -1, 1:]
        assert np.allclose(np.sort(np.abs(arc), axis=None), [0, 0, 0.5, 0.5, 0.5, 0.5])
    assert np.allclose(middle_net[1][:, 0], 1.0)
    assert np.abs(middle_net[1][:, 1:]).max() == 1.0  # the middle row at radius 1
    cap0, middle, cap2 = (s.points for s in scene.of_role("surface"))
    half = middle.shape[0] // 2
    assert np.allclose(middle[half, :, 0], 1.0)  # t = ½ is x = 1
    r = np.hypot(middle[..., 1], middle[..., 2])
    assert r[half, 0] == pytest.approx(0.75) and r[half, -1] == pytest.approx(0.75)
    assert r.max() == pytest.approx(r[half, half]) and round(r.max(), 3) == 0.795
    for cap in (cap0, cap2):
        assert round(float(np.hypot(cap[..., 1], cap[..., 2]).max()), 3) == 0.530


def test_caption_5_14_rows_1_and_2_move_and_row_2_ends_at_the_pole():
    text = caption("hovey-5.14")
    assert "x = 1 − s/4" in text and "x = 2 − 5s/4" in text and "1 − s" in text
    assert "(0.75, 0, 0)" in text
    anim = make("hovey-5.14")
    for k in (0, 7, 13, 20):
        s = k / 20
        A = anim.frames[k].of_role("control_points")[0].points.reshape(3, 3, 3)
        assert np.allclose(A[0, :, 0], 0.0)  # row 0 fixed at x = 0
        assert np.allclose(A[1, :, 0], 1 - s / 4)
        assert np.allclose(A[2, :, 0], 2 - 5 * s / 4)
        assert np.abs(A[2, :, 1:]).max() == pytest.approx(1 - s)
    A = anim.frames[20].of_role("control_points")[0].points.reshape(3, 3, 3)
    assert np.allclose(A[2], [0.75, 0, 0])


@pytest.mark.render
@pytest.mark.parametrize("k", [0, 10, 18])
def test_5_14_cell_tick_labels_of_different_axes_keep_apart(k):
    """In a flip-book cell no tick label of one axis touches another axis's (z −1 sat right
    over y −1, 9 px apart, and y 1 met x 2, 22 px apart): at least 30 px between their boxes."""
    from bsviz.render.primitives import make_plotter
    from bsviz.render.scene3d import _draw_axes_3d, render_scene_3d

    scene = make("hovey-5.14").frames[k]
    plotter = make_plotter(scene.size)
    try:
        frame = render_scene_3d(scene, plotter)
        labels = [a for a in _draw_axes_3d(plotter, frame, draw=False) if not a.title]
    finally:
        plotter.close()
    assert {a.axis for a in labels} == {0, 1, 2}
    for i, a in enumerate(labels):
        for b in labels[i + 1 :]:
            if a.axis == b.axis:
                continue
            gap = np.abs(a.centre - b.centre) - (a.size + b.size) / 2
            assert max(gap) >= 30.0, (a.text, b.text, gap)


def _object_fill(figure_id):
    """(width, height) fractions of a flip-book cell that the morphing object spans: the
    projected surfaces and control points of every sheet frame, in the cell as the sheet crops
    it (:func:`bsviz.render.animate.content_box`), through the one camera of all the cells."""
    from bsviz.render.animate import content_box
    from bsviz.render.primitives import shared_plotter
    from bsviz.render.scene3d import (
        draw_furniture_3d,
        frame_images_3d,
        marker_obstacles,
        project,
    )

    anim = make(figure_id)
    frames = [anim.frames[k] for k in anim.sheet]
    top, bottom, left, right = content_box(frame_images_3d(frames))
    plotter = shared_plotter(frames[0].size)
    frame = draw_furniture_3d(frames[0], plotter, marker_obstacles(frames))
    points = [
        frame.world(np.asarray(layer.points, dtype=float).reshape(-1, 3))
        for scene in frames
        for layer in scene.layers
        if isinstance(layer, Surface | Markers)
    ]
    px = project(plotter, np.concatenate(points))
    span = px.max(axis=0) - px.min(axis=0)
    return span[0] / (right - left), span[1] / (bottom - top)


@pytest.mark.render
@pytest.mark.parametrize("figure_id", ["hovey-5.9", "hovey-5.14"])
def test_the_morphing_object_fills_its_flip_book_cell(figure_id):
    """The object, not an empty half of its axis box, fills the cell: 5.14's box ran to z = −1
    under a half cylinder that lives in z ≥ 0 (height 0.57 of the cell); the rest of a cell is
    its "s = …" title, tick labels and axis names."""
    width, height = _object_fill(figure_id)
    assert width >= 0.75 and height >= 0.65, (width, height)
    assert width * height >= 0.5, (width, height)
