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


@pytest.mark.render
@pytest.mark.parametrize("name", ["Piegl_Fig3p2.json", "Cottrell_Fig2p5.json", "Piegl_Ex9p1.json"])
def test_hovey_files_render(tmp_path, name):
    proc = run("view", str(ROOT / "data" / name), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    stem = json.loads((ROOT / "data" / name).read_text())["name"]
    assert [p.name for p in tmp_path.iterdir()] == [f"{stem}.png"]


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
        "knot_vector_t' has a non-finite value at index 1",
    ),
    ("nan point", {**GOOD, "coefficients": [[0, 0], [1, float("nan")], [2, 0]]}, "coefficients"),
    ("bad degree", {**GOOD, "degree_t": -1}, "degree_t"),
    ("list at top", "[1, 2]", "top level must be a JSON object"),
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
