"""``bsviz view``: Hovey's view_bspline JSON files, and every bad file as one line, exit 2."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def run(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "bsviz.app.cli", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=300,
    )


def write(tmp_path, data, name="in.json"):
    p = tmp_path / name
    p.write_text(data if isinstance(data, str) else json.dumps(data))
    return p


GOOD = {
    "class": "curve",
    "name": "fig",
    "degree_t": 2,
    "knot_vector_t": [0, 0, 0, 1, 1, 1],
    "coefficients": [[0, 0], [1, 1], [2, 0]],
}


SEEDS = ROOT.parent / "shared" / "seeds" / "hovey-json"  # beside the clone, as in CI
HOVEY = sorted(
    p.name
    for p in (ROOT / "data").glob("*.json")
    if not p.name.startswith(("cao_", "sederberg_", "hovey_5_"))
)
HOVEY_BAD = {
    "schema_incomplete.json": "required key 'degree_t' is missing",
    "class_request_not_exist.json": "unknown class",
}


def test_hoveys_files_are_his_byte_for_byte():
    assert len(HOVEY) == 27
    if not SEEDS.is_dir():
        pytest.skip("Hovey's published files are not on this machine")
    for name in HOVEY:
        assert (ROOT / "data" / name).read_bytes() == (SEEDS / name).read_bytes(), name
    assert {p.name for p in SEEDS.glob("*.json")} == set(HOVEY)


@pytest.mark.render
@pytest.mark.parametrize("name", HOVEY)
def test_each_of_hoveys_files_through_view(tmp_path, name):
    target = tmp_path / "o.png"
    proc = run("view", str(ROOT / "data" / name), "--out", str(target), cwd=tmp_path)
    assert "Traceback" not in proc.stderr
    if name in HOVEY_BAD:
        assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1
        assert HOVEY_BAD[name] in proc.stderr
        assert not target.exists()
    else:
        assert proc.returncode == 0, proc.stderr
        assert target.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert all(line.startswith("bsviz: warning") for line in proc.stderr.splitlines())


@pytest.mark.parametrize(
    "name",
    ["cao_polygon10.json", "cao_spline4.json", "sederberg_cubic.json", "sederberg_bezier.json"],
)
def test_the_projects_own_inputs_are_refused_naming_the_schema(tmp_path, name):
    proc = run("view", str(ROOT / "data" / name), "--out", str(tmp_path / "o.png"), cwd=tmp_path)
    assert proc.returncode == 2
    (line,) = proc.stderr.strip().splitlines()
    assert "view_bspline" in line and "lesson input" in line
    assert not (tmp_path / "o.png").exists()


def test_hoveys_surface_files_read_ncp_as_the_whole_net():
    from bsviz.figures.config import read_config
    from bsviz.figures.curves import config_content
    from bsviz.figures.surfaces import surfaces_from_config

    for name, shape in [
        ("Bingol_3D_surface.json", (4, 3)),
        ("recover_bezier_bilinear_B00_p1.json", (2, 2)),
    ]:
        cfg = read_config(ROOT / "data" / name)
        assert cfg.raw["ncp"] == shape[0] * shape[1]
        (patch,) = surfaces_from_config(cfg.raw)
        assert patch.net.shape == (*shape, 3)
        scene = config_content(cfg)
        assert scene.view.elevation == cfg.raw["camera-elevation"]
        assert scene.view.zticks == cfg.raw["zticks"]
        (surface,) = [layer for layer in scene.layers if layer.role == "surface"]
        assert surface.opacity == cfg.raw["surface_triangulation_alpha"]


def test_weights_are_honoured():
    from bsviz.figures.config import parse_config
    from bsviz.figures.curves import config_content

    cfg = parse_config({**GOOD, "weights": [1, 2**-0.5, 1]})
    scene = config_content(cfg)
    curve = scene.editable.curve
    assert curve.is_rational
    # the rational quadratic on a right-angle polygon is a quarter circle (Hovey ch. 4)
    circle = parse_config(
        {**GOOD, "coefficients": [[1, 0], [1, 1], [0, 1]], "weights": [1, 2**-0.5, 1]}
    )
    points = config_content(circle).editable.curve([0.1, 0.5, 0.9])
    assert abs((points**2).sum(axis=1) - 1).max() < 1e-12


def test_a_wrong_ncp_for_a_surface_is_named(tmp_path):
    data = json.loads((ROOT / "data" / "Bingol_3D_surface.json").read_text())
    data["ncp"] = 3
    proc = run("view", str(write(tmp_path, data)), "--out", str(tmp_path / "o.png"), cwd=tmp_path)
    assert proc.returncode == 2
    assert "key 'ncp' is 3 but the net has 4 × 3 = 12 control points" in proc.stderr


def test_readme_documents_every_key():
    from bsviz.figures.config import SCHEMA

    readme = (ROOT / "README.md").read_text()
    section = readme[readme.index("## bsviz view") :]
    for key in SCHEMA:
        assert f"`{key.name}`" in section, key.name


@pytest.mark.render
def test_out_option_and_warnings(tmp_path):
    data = {**GOOD, "foo": 1}
    data.pop("knot_vector_t")
    proc = run("view", str(write(tmp_path, data)), "--out", str(tmp_path / "x.png"), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "unknown key 'foo'" in proc.stderr and "open uniform" in proc.stderr
    assert (tmp_path / "x.png").exists()


@pytest.mark.render
def test_degree_zero_is_valid(tmp_path):
    data = {"class": "basis", "name": "b0", "degree_t": 0, "knot_vector_t": [0, 1, 2, 3]}
    assert run("view", str(write(tmp_path, data)), cwd=tmp_path).returncode == 0


BAD = [
    ("missing file", None, "no such file"),
    ("not json", '{"class": "curve",\n "name": "x" "degree_t": 2}', "line 2, column 14"),
    ("no class", {k: v for k, v in GOOD.items() if k != "class"}, "required key 'class'"),
    ("no degree", {k: v for k, v in GOOD.items() if k != "degree_t"}, "required key 'degree_t'"),
    ("no name", {k: v for k, v in GOOD.items() if k != "name"}, "required key 'name'"),
    ("unknown class", {**GOOD, "class": "blob"}, "known classes: basis, curve, curvefit"),
    (
        "surface knots u",
        {
            "class": "surface",
            "name": "s",
            "degree_t": 1,
            "degree_u": 1,
            "knot_vector_t": [0, 0, 1, 1],
            "knot_vector_u": [0, 0, 1, 0.5],
            "coefficients": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]],
        },
        "knot_vector_u",
    ),
    ("knot count", {**GOOD, "knot_vector_t": [0, 0, 0, 1, 1]}, "needs 6 knots"),
    ("decreasing", {**GOOD, "knot_vector_t": [0, 0, 1, 0.5, 1, 1]}, "decreases at index 3"),
    (
        "nan knot",
        '{"class": "curve", "name": "x", "degree_t": 1, "knot_vector_t": [0, NaN, 1, 1],'
        ' "coefficients": [[0,0],[1,1]]}',
        "key 'knot_vector_t': knot 1 is nan",
    ),
    ("nan point", {**GOOD, "coefficients": [[0, 0], [1, float("nan")], [2, 0]]}, "coefficients"),
    ("bad degree", {**GOOD, "degree_t": -1}, "degree_t"),
    ("list at top", "[1, 2]", "top level must be a JSON object"),
    ("dpi", {**GOOD, "dpi": 300}, "key 'dpi' is not supported"),
    ("weights", {**GOOD, "weights": [1, -1, 1]}, "weight 1 is -1"),
    ("3-D curve", {**GOOD, "coefficients": [[0, 0, 0], [1, 1, 1], [2, 0, 0]]}, "(n, 2)"),
]


@pytest.mark.parametrize("label, data, message", BAD, ids=[b[0] for b in BAD])
def test_bad_files(tmp_path, label, data, message):
    path = tmp_path / "missing.json" if data is None else write(tmp_path, data)
    proc = run("view", str(path), "--out", str(tmp_path / "o.png"), cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr
    assert message in lines[0]
    assert not (tmp_path / "o.png").exists()


def test_show_without_display(tmp_path):
    import os

    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    proc = subprocess.run(
        [sys.executable, "-m", "bsviz.app.cli", "show", "hovey-2.2"],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )
    assert proc.returncode == 2
    assert len(proc.stderr.strip().splitlines()) == 1 and "display" in proc.stderr


def test_csv_points(tmp_path):
    from bsviz.errors import BsvizError
    from bsviz.figures.config import read_points_csv

    assert read_points_csv(ROOT / "data" / "circle-points.csv").shape == (8, 2)
    bad = tmp_path / "b.csv"
    bad.write_text("x,y\n1,2\n3,oops\n")
    with pytest.raises(BsvizError, match="line 3"):
        read_points_csv(bad)


@pytest.mark.render
def test_an_unprepared_scene_renders_at_its_prepared_size_not_stretched(tmp_path):
    """``bsviz view`` draws a scene nobody prepared: the plotter takes the size the canvas is
    fitted to, so the tick labels sit at their ticks (Piegl_Fig3p2 was drawn squeezed)."""
    import numpy as np
    from PIL import Image

    from bsviz.figures.config import parse_config
    from bsviz.figures.curves import config_content
    from bsviz.figures.placement import prepare_scene
    from bsviz.render import render_png

    src = ROOT / "data" / "Piegl_Fig3p2.json"
    raw = parse_config(json.loads(src.read_text()), str(src))
    scene = config_content(raw)
    prepared = prepare_scene(config_content(raw))
    assert not scene.prepared and prepared.size != scene.size  # the case that went wrong
    render_png(scene, tmp_path / "as-given.png")
    render_png(prepared, tmp_path / "prepared.png")
    a = np.asarray(Image.open(tmp_path / "as-given.png"))
    b = np.asarray(Image.open(tmp_path / "prepared.png"))
    assert a.shape[:2] == (prepared.size[1], prepared.size[0])
    assert np.array_equal(a, b)


#: the air a built figure keeps between its content and the canvas edge (12–24 px); an empty
#: band is more than this
BAND = 30


@pytest.mark.render
@pytest.mark.parametrize(
    "name",
    [
        "Piegl_Fig3p2.json",
        "circle_curve_9_points.json",
        "sin_x_half_cycle.json",
        "Bingol_3D_surface.json",
        "recover_bezier_bilinear_B00_p1.json",
    ],
)
def test_view_fills_its_canvas_without_a_band(tmp_path, name):
    """``bsviz view`` fills the canvas as the built figures do: nothing on the outermost pixels,
    content over three quarters of the canvas (the image lint), and no empty band along any edge
    (Piegl_Fig3p2 had 58 px of white above its plot; the bilinear surface 79 and 89 px above and
    below its box, Bingol's surface 41 px left of it)."""
    import numpy as np
    from PIL import Image
    from test_image_lint import lint  # tests/test_image_lint.py

    target = tmp_path / "o.png"
    proc = run("view", str(ROOT / "data" / name), "--out", str(target), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert lint(target) == []
    a = np.asarray(Image.open(target).convert("RGB"), dtype=np.int16)
    ys, xs = np.nonzero(np.abs(a - a[0, 0]).max(axis=2) > 8)
    h, w = a.shape[:2]
    air = {"top": ys.min(), "bottom": h - 1 - ys.max(), "left": xs.min(), "right": w - 1 - xs.max()}
    assert max(air.values()) <= BAND, air


def _leaders(scene) -> int:
    from bsviz.figures.placement import prepare_scene

    prepared = prepare_scene(scene)
    return sum(getattr(layer, "role", None) == "leader" for layer in prepared.layers)


def test_a_tall_view_gets_a_taller_canvas_where_its_knot_labels_need_no_leader():
    """sin_x_full_cycle.json (x 0–1, y −1–1, equal scales) drawn 800 px high was 515 px wide
    and two of its 22 knot labels took leaders; ``view`` gives limits more than 1.25 times
    taller than wide a canvas taller in proportion (at most 1000 px): none then. (The placer's
    finer scan, which came after, now finds leaderless spots on the default canvas too; the
    taller canvas still draws the curve larger.) A square view (circle_curve_9_points.json)
    keeps the default canvas."""
    from bsviz.app.cli import TALL_HEIGHT, tall_canvas
    from bsviz.figures.config import read_config
    from bsviz.figures.curves import config_content

    cfg = read_config(ROOT / "data" / "sin_x_full_cycle.json")
    default = config_content(cfg)
    size = tall_canvas(default)
    assert size == (default.size[0], TALL_HEIGHT)
    assert _leaders(config_content(cfg, size)) == 0
    square = config_content(read_config(ROOT / "data" / "circle_curve_9_points.json"))
    assert tall_canvas(square) is None
