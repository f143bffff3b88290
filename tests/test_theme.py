"""Themes and scale (issue #13): the two palettes, the one switch, the CLI options.

Colours are measured without a drawing library (WCAG 2 contrast, CIELAB ΔE76 with D65 white), so
these tests run in ``make test-fast``; the pictures are checked in tests/test_theme_images.py.
"""

from __future__ import annotations

import subprocess
import sys
from itertools import combinations

import numpy as np
import pytest
from colours import delta_e, lab  # tests/colours.py

from bsviz.errors import BsvizError
from bsviz.figures import style
from bsviz.figures.description import Animation, Label, Markers, Polyline, Scene, Table, View2D
from bsviz.figures.theming import themed_content

DARK = style.PALETTES["dark"]
BG = DARK["BACKGROUND"]


@pytest.fixture
def dark():
    with style.look("dark"):
        yield


def test_contrast_is_wcag():
    assert style.contrast("#ffffff", "#000000") == pytest.approx(21.0)
    assert style.contrast("#777777", "#ffffff") == pytest.approx(4.48, abs=0.01)  # WCAG's example


def test_the_light_palette_is_todays():
    """The catalogue's colours, unchanged, and restored after a dark build."""
    with style.look("dark", 2):
        assert style.CURVE != "navy" and style.SCALE == 2.0
    assert style.current_look() == ("light", 1.0)
    assert (style.CURVE, style.CONTROL, style.KNOT, style.BACKGROUND) == (
        "navy",
        "red",
        "darkcyan",
        "white",
    )
    assert style.BASIS_COLORS[:5] == ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"]
    assert style.RESULT == "#ff1493" and style.TEXT == "#202020" and style.GRID == "#d0d0d0"
    assert style.MPL_RC["figure.facecolor"] == "white" and "text.color" not in style.MPL_RC
    for name, value in style.LIGHT.items():
        assert getattr(style, name) == value, name


def test_dark_basis_colours_are_legible_and_distinct():
    colors = DARK["BASIS_COLORS"]
    assert len(colors) == len(style.LIGHT["BASIS_COLORS"]) == 16 == len(set(colors))
    for c in colors:
        assert style.contrast(c, BG) >= 4.5, c  # lines need 3:1; these also pass as text
    assert min(delta_e(a, b) for a, b in combinations(colors, 2)) > 10
    n = len(style.BASIS_LINESTYLES)
    for i, j in combinations(range(16), 2):
        if i % n == j % n:  # the same dash: colour alone tells them apart
            assert delta_e(colors[i], colors[j]) > 30, (i, j)


def test_dark_basis_colours_keep_each_index_hue():
    """N_i is 'the blue one' in both themes: hue angle within 40° of the light colour's."""
    for light, dark in zip(style.LIGHT["BASIS_COLORS"], DARK["BASIS_COLORS"], strict=True):
        h1, h2 = (np.degrees(np.arctan2(lab(c)[2], lab(c)[1])) for c in (light, dark))
        assert abs((h1 - h2 + 180) % 360 - 180) < 40, (light, dark)


def test_dark_roles_are_legible_and_apart():
    for name in ("CURVE", "CONTROL", "KNOT", "SUM", "RESULT", "SAMPLE", "NET", "EVALUATION",
                 "INTERVAL", "COMB", "COMPARE", "FRAME", "AXES_EDGE", "GUIDE"):  # fmt: skip
        assert style.contrast(DARK[name], BG) >= 3, name
    for c in DARK["LEVEL_COLORS"] + DARK["PATCH_COLORS"]:
        assert style.contrast(c, BG) >= 3, c
    for name in ("TEXT", "NOTE"):
        assert style.contrast(DARK[name], BG) >= 4.5, name
    for other in [*DARK["LEVEL_COLORS"], DARK["CONTROL"], DARK["CURVE"], DARK["KNOT"]]:
        assert delta_e(DARK["RESULT"], other) > 45, other
    for a, b in combinations(["CURVE", "CONTROL", "KNOT", "RESULT"], 2):
        assert delta_e(DARK[a], DARK[b]) > 30, (a, b)
    # background furniture stays below content lines
    assert style.contrast(DARK["GRID"], BG) < 2 and style.contrast(DARK["BOUND"], BG) < 3
    assert style.relative_luminance(BG) < 0.02  # near-black, like Hovey's pages (#232323)


def test_dark_degree_colours_are_one_hue_growing_in_contrast():
    c = [style.contrast(x, BG) for x in DARK["DEGREE_COLORS"]]
    assert all(a < b for a, b in zip(c[:-1], c[1:], strict=True))
    assert c[1] >= 3  # p ≥ 1 drawn as lines


def test_themed_translates_light_colours_and_keeps_dark_ones(dark):
    assert style.themed("navy") == DARK["CURVE"]
    assert style.themed("#1F77B4") == DARK["BASIS_COLORS"][0]
    assert style.themed(DARK["CURVE"]) == DARK["CURVE"]
    assert style.themed("none") == "none" and style.themed(None) is None
    for light in style.DARK_MAP:  # one translation per colour, and a fixed point on dark ones
        once = style.themed(light)
        assert style.themed(once) == once, light
    for value in style.DARK_VALUES & set(style.DARK_MAP):
        assert style.DARK_MAP[value] == value  # a colour of both palettes means the same


def test_colours_outside_the_palette_are_mirrored(dark):
    faint = style.themed("#e8e8e8")  # a light fill (a table's header row)
    assert style.contrast(faint, BG) < 1.5  # stays close to the background
    ink = style.themed("#0b0b3b")  # dark ink legible on white: legible on dark
    assert style.contrast(ink, BG) >= 3
    assert style.themed("white") == style._hex(BG)


def test_light_theme_leaves_colours_and_descriptions_alone():
    scene = Scene([Polyline(np.zeros((2, 2)), color="navy")], View2D((0, 1), (0, 1)))
    assert style.themed("navy") == "navy"
    assert themed_content(scene) is scene


def test_themed_content_translates_every_colour_field(dark):
    poly = Polyline(np.zeros((2, 2)), color="navy")
    scene = Scene(
        [poly, Markers(np.zeros((1, 2)), color="red"), Label(np.zeros(2), "P", color="#202020")],
        View2D((0, 1), (0, 1)),
    )
    table = Table(["a"], [["b"]], highlight={(0, 0): "#ff1493"})
    anim = Animation([scene], [0], [0])
    anim._images = ["light pixels"]
    out = themed_content(anim)
    layers = out.frames[0].layers
    assert [layer.color for layer in layers] == [DARK["CURVE"], DARK["CONTROL"], DARK["TEXT"]]
    assert poly.color == "navy"  # the original is untouched
    assert layers[0].points is poly.points  # arrays are shared, not copied
    assert not hasattr(out, "_images")  # the light pixels are not reused
    assert themed_content(anim) is out and themed_content(out) is out
    assert themed_content(table).highlight == {(0, 0): DARK["RESULT"]}


def test_scale_and_theme_bounds():
    for bad in (0, 0.49, 4.01, float("nan"), "abc"):
        with pytest.raises(BsvizError):
            style.check_scale(bad)
    assert style.check_scale("1.5") == 1.5
    assert style.scale_of_dpi(200) == 2.0
    with pytest.raises(BsvizError):
        style.scale_of_dpi(20)
    with pytest.raises(BsvizError, match="light or dark"):
        style.set_look("blue")
    assert style.current_look() == ("light", 1.0)


def test_the_cache_key_follows_theme_and_scale():
    from bsviz.app import cache
    from bsviz.app.lessons import select

    (spec,) = select(["hovey-1.1"])
    keys = set()
    for look in (("light", 1.0), ("dark", 1.0), ("light", 2.0), ("dark", 2.0)):
        with style.look(*look):
            keys.add(cache.figure_key(spec))
    assert len(keys) == 4


def bsviz(*args):
    return subprocess.run(
        [sys.executable, "-m", "bsviz.app.cli", *args], capture_output=True, text=True, timeout=300
    )


@pytest.mark.parametrize(
    "args, says",
    [
        (["--theme", "blue"], "--theme blue: choose light or dark"),
        (["--scale", "0"], "--scale 0.0: choose a number from 0.5 to 4"),
        (["--scale", "9"], "from 0.5 to 4"),
        (["--scale", "abc"], "--scale"),
        (["--dpi", "5000"], "--dpi 5000.0: choose a number from 50 to 400"),
        (["--scale", "2", "--dpi", "200"], "give one of them"),
    ],
)
def test_bad_theme_or_scale_is_one_line_exit_2(tmp_path, args, says):
    for command in (["build", "hovey-1.1", "--out", str(tmp_path / "o")], ["walk", "hovey-1.5"]):
        proc = bsviz(*command, *args)
        assert proc.returncode == 2, proc.stderr
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
        assert says in lines[0]
    assert not (tmp_path / "o").exists()


def test_no_colour_of_the_code_is_taken_for_a_dark_one():
    """A light colour written in the renderers or figures (a pane, a fill, a faint link) must be
    translated, not kept: none of them may equal a dark-palette colour."""
    import re
    from pathlib import Path

    root = Path(style.__file__).resolve().parent.parent
    found = set()
    for path in [*root.glob("render/*.py"), *root.glob("figures/**/*.py")]:
        if path.name != "style.py":
            found |= {
                c.lower() for c in re.findall(r"[\"'](#[0-9a-fA-F]{6})[\"']", path.read_text())
            }
    assert len(found) > 10  # the scan sees the renderers' own colours
    assert not found & style.DARK_VALUES


def test_the_3d_page_bar_follows_the_theme(dark):
    from bsviz.render.html3d import HEADING_STYLE, heading_html

    bar = heading_html("hovey-5.3", "Eight patches")
    assert "rgba(35,35,35" in bar and "color:#eeeeee" in bar and HEADING_STYLE not in bar
    with style.look("light"):
        assert HEADING_STYLE in heading_html("hovey-5.3")


def test_a_module_first_imported_under_the_dark_look_keeps_light_colours():
    """What a module captures at its first import is the light palette even when the dark look
    is selected then (the themed copy translates it): imported under ``look("dark")``, the
    sederberg helpers and the cao lesson must not hand dark colours to a later light figure.
    In a fresh interpreter, so the imports are first ones."""
    code = """
from bsviz.figures import style
light_control, light_guide = style.CONTROL, style.GUIDE
with style.look("dark", 1.0):
    assert style.CONTROL != light_control
    import bsviz.figures.polar as polar
    from bsviz.app.lessons import select
    select(["cao-2"])
    assert style.CONTROL != light_control  # the dark palette is back after the imports
import sys
lesson = sys.modules["bsviz_lesson_cao_courbes"]
assert polar.CONTROL == light_control, polar.CONTROL
assert lesson.HULL == light_guide, lesson.HULL
print("ok")
"""
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stderr[-800:]
