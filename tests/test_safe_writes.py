"""Safe writes: planted symlinks are not followed, view writes where it says, names escaped."""

import itertools
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from bsviz.files import write_atomically

CURVE = {
    "class": "curve",
    "name": "my_curve",
    "degree_t": 2,
    "knot_vector_t": [0, 0, 0, 1, 1, 1],
    "coefficients": [[0, 0], [1, 1], [2, 0]],
}


def bsviz(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "bsviz.app.cli", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=300,
    )


@pytest.fixture
def victim(tmp_path):
    v = tmp_path / "victim.txt"
    v.write_text("precious")
    return v


def test_a_symlink_at_the_next_temporary_name_is_skipped(tmp_path, victim, monkeypatch):
    """Make mkstemp's random names predictable, plant a symlink at the first one: O_EXCL makes
    mkstemp pass it by, and the victim is untouched."""
    out = tmp_path / "out"
    out.mkdir()
    names = itertools.chain(["AAAAAAAA"], itertools.repeat("BBBBBBBB"))
    monkeypatch.setattr(tempfile, "_get_candidate_names", lambda: names)
    import os

    planted = out / f".fig.png.{os.getpid()}.AAAAAAAA.tmp.png"
    planted.symlink_to(victim)
    write_atomically(out / "fig.png", lambda tmp: Path(tmp).write_bytes(b"new image"))
    assert victim.read_text() == "precious"
    assert (out / "fig.png").read_bytes() == b"new image"
    assert planted.is_symlink()  # left as it was, not followed, not ours to remove


def test_a_symlink_at_the_target_is_replaced_not_followed(tmp_path, victim):
    target = tmp_path / "fig.png"
    target.symlink_to(victim)
    write_atomically(target, lambda tmp: Path(tmp).write_bytes(b"new image"))
    assert victim.read_text() == "precious"
    assert not target.is_symlink() and target.read_bytes() == b"new image"


def test_a_build_into_a_folder_full_of_planted_symlinks(tmp_path, victim):
    out = tmp_path / "shared"
    out.mkdir()
    for name in [
        "hovey-1.17.png",
        "index.html",
        ".bsviz-cache.json",
        ".hovey-1.17.png.tmp.png",  # the names older versions used
        ".hovey-1.17.png.tmp",
        ".bsviz-cache.json.tmp",
        ".bsviz-cache.lock",
    ]:
        (out / name).symlink_to(victim)
    proc = bsviz("build", "hovey-1.17", "--out", out)
    assert proc.returncode == 0, proc.stderr
    assert victim.read_text() == "precious"
    for name in ["hovey-1.17.png", "index.html", ".bsviz-cache.json"]:
        assert not (out / name).is_symlink()
    assert (out / "hovey-1.17.png").read_bytes()[:4] == b"\x89PNG"


def test_view_out_symlink_is_replaced(tmp_path, victim):
    src = tmp_path / "c.json"
    src.write_text(json.dumps(CURVE))
    target = tmp_path / "o.png"
    target.symlink_to(victim)
    assert bsviz("view", src, "--out", target, cwd=tmp_path).returncode == 0
    assert victim.read_text() == "precious" and not target.is_symlink()


def test_view_without_out_writes_into_the_default_output_folder(tmp_path):
    src = tmp_path / "input" / "c.json"
    src.parent.mkdir()
    src.write_text(json.dumps(CURVE))
    work = tmp_path / "work"
    work.mkdir()
    proc = bsviz("view", src, cwd=work)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "wrote out/my_curve.png"
    assert [p.relative_to(work).as_posix() for p in sorted(work.rglob("*"))] == [
        "out",
        "out/my_curve.png",
    ]


def test_names_printed_to_the_terminal_are_escaped(tmp_path):
    src = tmp_path / "e\x1b[2J\x07.json"
    src.write_text(json.dumps({**CURVE, "f\x1b]0;owned\x07": 1}))
    proc = bsviz("view", src, "--out", tmp_path / "o\x1b[31m.png", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    for text in (proc.stdout, proc.stderr):
        assert "\x1b" not in text and "\x07" not in text
    assert "\\x1b[2J" in proc.stderr and "\\x1b[31m" in proc.stdout
    assert len(proc.stderr.strip().splitlines()) == 1  # the unknown-key warning, one line
