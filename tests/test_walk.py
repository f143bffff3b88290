"""``bsviz walk``: construction figures step by step, narrated, as PNG frames and a GIF."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from bsviz.app.lessons import select
from bsviz.app.walk import frame, walk_of, write_frames
from bsviz.figures.description import Walk

HERE = Path(__file__).parent
BASELINE = HERE / "baseline" / "walk"
FAILED = HERE / "failed" / "walk"
THRESHOLD = 20.0
WALKED = [
    "sederberg-5.5",
    "sederberg-5.6",
    "sederberg-5.7",
    "sederberg-5.12",
    "sederberg-5.13",
    "sederberg-5.18",
    "sederberg-5.19",
    "sederberg-5.20",
    "sederberg-5.25",
    "sederberg-5.26",
]  # the layered walks; tests/test_walks_all.py checks every walk
REGRESSION = "sederberg-5.6"  # its frames are image baselines


def bsviz(*args):
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    return subprocess.run(
        [sys.executable, "-m", "bsviz.app.cli", *args],
        capture_output=True,
        text=True,
        timeout=300,
        env=env,
    )


@pytest.mark.render
@pytest.mark.parametrize("figure_id", WALKED)
def test_construction_figures_declare_walks(figure_id):
    (spec,) = select([figure_id])
    walk = walk_of(spec)
    assert isinstance(walk, Walk) and walk.count >= 3
    assert len(walk.step_of) == len(walk.scene.layers)
    assert set(range(1, walk.count + 1)) <= set(walk.step_of)  # every step draws something
    last = frame(walk, walk.count)
    assert last.title.startswith(f"Step {walk.count}/{walk.count}:")


def test_boehm_walk_narrates_the_text():
    (spec,) = select(["sederberg-5.6"])
    walk = walk_of(spec)  # Figure 5.6's one construction: it stops at the text's two points
    assert walk.narration[1:] == [
        "P(3,3,4) lies 1/3 of the way from P(2,3,4) to P(3,4,5)",
        "P(3,4,4) lies 2/3 of the way from P(2,3,4) to P(3,4,5)",
    ]
    # 5.7 goes on from there to the end points, then announces its result (review §2.13)
    (spec7,) = select(["sederberg-5.7"])
    seven = walk_of(spec7).narration
    assert seven[:2] == walk.narration[1:]
    assert seven[4:6] == [
        "P(3,3,3) lies halfway between P(2,3,3) and P(3,3,4)",
        "P(4,4,4) lies halfway between P(3,4,4) and P(4,4,5)",
    ]


@pytest.mark.render
def test_frames_show_earlier_steps_faint_and_later_ones_not_at_all():
    (spec,) = select(["sederberg-5.6"])
    walk = walk_of(spec)
    f2 = frame(walk, 2)
    assert len(f2.layers) == sum(1 for k in walk.step_of if k <= 2)
    faint = [lay for lay, k in zip(walk.scene.layers, walk.step_of, strict=True) if k == 1]
    shown = [lay for lay in f2.layers if getattr(lay, "opacity", 1.0) < 1.0]
    assert len(shown) == sum(1 for lay in faint if hasattr(lay, "opacity"))


@pytest.mark.render
@pytest.mark.slow  # over 9 s here
def test_walk_writes_step_files_and_gif(tmp_path):
    from PIL import Image

    proc = bsviz("walk", "sederberg-5.6", "--out", str(tmp_path), "--gif")
    assert proc.returncode == 0, proc.stderr
    assert "P(3,3,4) lies 1/3 of the way from P(2,3,4) to P(3,4,5)" in proc.stdout
    folder = tmp_path / "sederberg-5.6"
    steps = sorted(folder.glob("step-*.png"))
    assert [p.name for p in steps] == [f"step-{k:02d}.png" for k in range(1, 4)]
    gif = Image.open(folder / "sederberg-5.6.gif")
    assert gif.n_frames == 3
    assert not list(folder.glob(".*tmp*"))  # atomic writes leave nothing behind


@pytest.mark.render
def test_gif_frames_of_different_sizes_are_centred_not_stretched():
    from PIL import Image

    from bsviz.app.walk import _centred

    table = Image.new("RGB", (40, 20), "white")
    table.paste((200, 0, 0), (10, 5, 30, 15))  # a 20 × 10 red block in the middle
    framed = _centred(table, (60, 50))
    assert framed.size == (60, 50) and framed.getpixel((0, 0)) == (255, 255, 255)
    box = Image.eval(framed, lambda v: 255 - v).getbbox()  # where it is not white
    assert box == (20, 20, 40, 30)  # unscaled: still 20 × 10, centred


def test_figure_without_steps_is_one_line_exit_2():
    proc = bsviz("walk", "sederberg-5.3")
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "no construction steps" in lines[0]
    assert "Traceback" not in proc.stderr


def test_unknown_id_is_the_build_error():
    walk, build = bsviz("walk", "sederberg-9.9"), bsviz("build", "sederberg-9.9")
    assert walk.returncode == build.returncode == 2
    assert walk.stderr == build.stderr
    assert len(walk.stderr.strip().splitlines()) == 1


@pytest.mark.render
def test_walk_frames_match_baselines(tmp_path):
    import pyvista

    (spec,) = select([REGRESSION])
    paths = write_frames(spec, tmp_path)
    for new in paths:
        base = BASELINE / REGRESSION / new.name
        assert base.exists(), f"no baseline {base}: look at {new}, then make the baseline"
        error = pyvista.compare_images(str(base), str(new))
        if error > THRESHOLD:
            FAILED.mkdir(parents=True, exist_ok=True)
            kept = FAILED / f"{REGRESSION}-{new.name}"
            kept.write_bytes(new.read_bytes())
            pytest.fail(f"{REGRESSION} {new.name}: image error {error:.1f}; see {kept}")


@pytest.mark.render
def test_window_keys_step_forward_and_back_offscreen():
    from bsviz.app.walk import WalkView
    from bsviz.render.scene import make_plotter

    (spec,) = select(["sederberg-5.6"])
    walk = walk_of(spec)
    plotter = make_plotter(walk.scene.size)
    try:
        view = WalkView(walk, plotter, spec.id)
        first = len(plotter.renderer.actors)
        view.move(+1)
        view.move(+1)
        assert view.step == 3 and len(plotter.renderer.actors) > first
        view.move(-5)
        assert view.step == 1 and len(plotter.renderer.actors) == first
        view.move(+99)
        assert view.step == walk.count
    finally:
        plotter.close()


def test_sketch_walks_and_framed_walks_fade_by_one_rule():
    """bsviz walk's frames of a sketch and the framed walks' scene steps are one function, and
    its ``faint`` is the opacity of earlier lines and sets how much colour earlier labels keep."""
    from bsviz.figures.description import Label, Markers, Polyline, Scene, View2D
    from bsviz.figures.walks import layered_frame, scene_frames

    layers = [
        Polyline([[0, 0], [1, 1]], color="#ff0000", width=2.0),
        Label([0, 0], "P", color="#000000"),
        Markers([[1, 1]], color="#0000ff", size=6.0),
    ]
    scene = Scene(layers, View2D((0, 1), (0, 1)), (200, 200))
    step_of = [1, 1, 2]
    walk = Walk(scene, step_of, ["one", "two"])
    assert frame(walk, 2).layers[0].opacity == layered_frame(scene, step_of, 2).layers[0].opacity
    assert scene_frames(scene, step_of, 2)[1].layers[0].opacity == 0.25
    f = layered_frame(scene, step_of, 2, faint=0.5)
    line, label, markers = f.layers
    assert line.opacity == 0.5 and line.width == 2.0
    assert label.color == "#4c4c4c"  # keeps 0.5 + 0.2 of black: 255 − 0.7 · 255 = 76.5 → 76
    assert markers.size == 6.0 * 1.3 and markers.opacity == layers[2].opacity
    assert len(layered_frame(scene, step_of, 1).layers) == 2 and not f.legend
