"""The public API: bsviz.figure, bsviz.render, bsviz.curve_scene, and inline display in Jupyter."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

import bsviz
from bsviz.errors import BsvizError
from bsviz.figures.description import Diagram, Graph, Scene

ROOT = Path(__file__).resolve().parent.parent
PNG = b"\x89PNG\r\n\x1a\n"


def readme_example() -> str:
    text = (ROOT / "README.md").read_text()
    section = text[text.index("## Your own figure") :]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


@pytest.mark.render
def test_readme_draws_a_curve_with_knots_and_polygon_in_five_lines(tmp_path, monkeypatch):
    code = readme_example()
    lines = [line for line in code.splitlines() if line.strip() and not line.startswith("#")]
    assert len(lines) == 5, code
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    exec(compile(code, "README.md", "exec"), namespace)
    scene = namespace["scene"]
    assert isinstance(scene, Scene)
    assert scene.of_role("knots") and scene.of_role("polygon") and scene.of_role("curve")
    svg = (tmp_path / "my-curve.svg").read_text()
    assert "<svg" in svg and "<text" in svg  # the knot labels T_i stay text
    assert scene._repr_png_().startswith(PNG)


def test_figure_returns_the_description():
    grid = bsviz.figure("hovey-1.9")
    assert isinstance(grid, Diagram) and grid.nodes
    assert isinstance(bsviz.figure("hovey-1.1"), Graph)


def test_unknown_figure_names_close_matches():
    with pytest.raises(BsvizError, match=r"unknown figure id 'hovey-1.99': did you mean hovey-1.9"):
        bsviz.figure("hovey-1.99")
    with pytest.raises(BsvizError, match="bsviz list"):
        bsviz.figure("nothing-like-it")


@pytest.mark.render
def test_render_format_from_suffix_or_argument(tmp_path):
    curve = bsviz.BSplineCurve([0, 0, 1, 1], 1, [(0, 0), (1, 1)])
    scene = bsviz.curve_scene(curve)
    assert bsviz.render(scene, tmp_path / "a.png").read_bytes().startswith(PNG)
    written = bsviz.render(scene, tmp_path / "b", format="png")
    assert written == tmp_path / "b.png" and written.read_bytes().startswith(PNG)
    assert bsviz.render(scene, tmp_path / "c.PDF").read_bytes().startswith(b"%PDF-")
    assert bsviz.render(bsviz.figure("hovey-1.1"), tmp_path / "d", "svg").suffix == ".svg"
    assert bsviz.render is sys.modules["bsviz.render"]  # the package is the call
    assert bsviz.render.render_png  # and still the package


@pytest.mark.parametrize(
    ("name", "fmt", "message"),
    [
        ("c.jpg", None, "unknown format 'jpg': choose one of png, svg, pdf"),
        ("c.png", "svg", "a svg file must end in .svg"),
        ("c", None, "cannot tell the format"),
        ("missing/c.png", None, "folder .*missing does not exist"),
    ],
)
def test_render_refuses_bad_paths_in_one_line(tmp_path, name, fmt, message):
    scene = bsviz.curve_scene(bsviz.BSplineCurve([0, 0, 1, 1], 1, [(0, 0), (1, 1)]))
    with pytest.raises(BsvizError, match=message) as info:
        bsviz.render(scene, tmp_path / name, format=fmt)
    assert "\n" not in str(info.value)
    assert list(tmp_path.iterdir()) == []  # no partial file


@pytest.mark.render
def test_descriptions_show_inline_from_a_plain_import():
    """The Jupyter path: ``import bsviz`` and a description; IPython calls ``_repr_png_``."""
    code = (
        "import sys, bsviz\n"
        "assert 'bsviz.render' not in sys.modules and 'matplotlib' not in sys.modules\n"
        "graph = bsviz.figure('hovey-1.10')\n"
        "sys.stdout.buffer.write(graph._repr_png_()[:8])\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, check=True)
    assert out.stdout == PNG


def test_without_the_renderer_a_description_falls_back_to_text():
    code = (
        "from bsviz.figures.curves import curve_scene\n"
        "from bsviz.geometry.curve import BSplineCurve\n"
        "s = curve_scene(BSplineCurve([0, 0, 1, 1], 1, [(0, 0), (1, 1)]))\n"
        "print(s._repr_png_() is None)\n"
        "import bsviz.render\n"
        "print(s._repr_png_()[:4])\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.splitlines() == ["True", "b'\\x89PNG'"]
