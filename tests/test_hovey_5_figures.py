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
