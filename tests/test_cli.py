"""The command line: user errors are one line and exit 2, builds write exactly what was asked."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def bsviz(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "bsviz.app.cli", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=300,
    )


def figure_files(folder):
    """The figure files in a build folder (not the gallery and presenter pages, the cache or the
    warm-build stamp)."""
    pages = ("index.html", "present.html", ".bsviz-cache.json", ".bsviz-warm.json")
    return sorted(p.name for p in folder.iterdir() if p.name not in pages)


def one_error_line(proc):
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert "Traceback" not in proc.stderr
    return lines[0]


def test_version_and_help():
    assert bsviz("--version").stdout.startswith("bsviz ")
    for command in ([], ["list"], ["build"]):
        proc = bsviz(*command, "--help")
        assert proc.returncode == 0 and "Usage" in proc.stdout


def test_list_json_names_every_figure():
    rows = json.loads(bsviz("list", "--json").stdout)
    ids = {r["id"] for r in rows}
    assert {f"hovey-1.{k}" for k in range(1, 24)} <= ids
    assert all(r["title"] and r["source"]["document"] for r in rows)


def test_unknown_id_suggests_close_matches(tmp_path):
    line = one_error_line(bsviz("build", "hovey-1.99", "--out", str(tmp_path / "o")))
    assert "unknown figure id 'hovey-1.99'" in line and "bsviz list" in line
    assert "hovey-1.9" in line
    assert not (tmp_path / "o").exists() or not any((tmp_path / "o").iterdir())


def test_list_unknown_pattern():
    assert "unknown figure id" in one_error_line(bsviz("list", "nothing-*"))


def test_unwritable_out_dir(tmp_path):
    """One line, exit 2, nothing written. Root may write into any folder whatever its mode, so
    for root the folder is one no user can make: a path below a regular file."""
    if os.geteuid() == 0:
        blocker = tmp_path / "file"
        blocker.write_text("x")
        d, message = blocker / "ro", "cannot create output folder"
    else:
        d, message = tmp_path / "ro", "cannot write"
        d.mkdir()
        d.chmod(0o500)
    assert message in one_error_line(bsviz("build", "hovey-1.1", "--out", str(d)))
    assert sorted(p.name for p in tmp_path.rglob("*")) in (["file"], ["ro"])


def test_out_dir_that_is_a_file(tmp_path):
    f = tmp_path / "file"
    f.write_text("x")
    line = one_error_line(bsviz("build", "hovey-1.1", "--out", str(f / "sub")))
    assert "cannot create output folder" in line


@pytest.mark.parametrize("jobs", ["0", "abc", "-3"])
def test_bad_jobs(tmp_path, jobs):
    one_error_line(bsviz("build", "hovey-1.1", "--jobs", jobs, "--out", str(tmp_path)))
    assert list(tmp_path.iterdir()) == []


@pytest.mark.render
def test_building_one_id_writes_exactly_that_file(tmp_path):
    proc = bsviz("build", "hovey-1.17", "--out", str(tmp_path))
    assert proc.returncode == 0, proc.stderr
    assert figure_files(tmp_path) == ["hovey-1.17.png"]
    assert (tmp_path / "index.html").exists() and (tmp_path / "present.html").exists()


@pytest.mark.render
@pytest.mark.slow  # over 9 s here
def test_pattern_and_parallel_build(tmp_path):
    proc = bsviz("build", "hovey-1.1?", "--out", str(tmp_path), "--jobs", "2")
    assert proc.returncode == 0, proc.stderr
    assert figure_files(tmp_path) == sorted(f"hovey-1.{k}.png" for k in range(10, 20))


@pytest.mark.render
def test_lesson_file_runs_on_its_own(tmp_path):
    proc = subprocess.run(
        [
            sys.executable,
            str(ROOT / "lessons" / "hovey_1_basis.py"),
            "--out",
            str(tmp_path),
            "hovey-1.1",
        ],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    assert figure_files(tmp_path) == ["hovey-1.1.png"]


@pytest.mark.render
def test_a_failing_figure_does_not_stop_the_others(tmp_path, monkeypatch):
    from bsviz.app import build as build_mod
    from bsviz.app.lessons import select

    good, bad = select(["hovey-1.1", "hovey-1.2"])

    def broken():
        raise RuntimeError("boom")

    bad = type(bad)(**{**bad.__dict__, "draw": broken, "reads": None})
    results = build_mod.build([bad, good], tmp_path, jobs=1)
    assert [r.ok for r in results] == [False, True]
    assert figure_files(tmp_path) == ["hovey-1.1.png"]  # no partial file
    assert not [p for p in tmp_path.iterdir() if ".tmp" in p.name]
    assert build_mod.build_cli([], str(tmp_path), 1, figures=[bad, good], quiet=True) == 1


def test_interrupt_leaves_no_partial_file(tmp_path):
    from bsviz.app.build import write_atomically

    def write(tmp):
        Path(tmp).write_bytes(b"half")
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        write_atomically(tmp_path / "x.png", write)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.render
def test_cache_rebuilds_only_what_changed(tmp_path):
    from bsviz.app import build as build_mod
    from bsviz.app.lessons import select

    specs = select(["hovey-1.1", "hovey-1.2"])
    first = build_mod.build(specs, tmp_path, jobs=1)
    assert [r.cached for r in first] == [False, False]
    again = build_mod.build(specs, tmp_path, jobs=1)
    assert [r.cached for r in again] == [True, True]
    (tmp_path / "hovey-1.2.png").unlink()  # a missing output is rebuilt
    third = build_mod.build(specs, tmp_path, jobs=1)
    assert [r.cached for r in third] == [True, False]
    forced = build_mod.build(specs, tmp_path, jobs=1, force=True)
    assert [r.cached for r in forced] == [False, False]


def test_cache_key_follows_the_lesson_source(tmp_path):
    from bsviz.app.cache import figure_key
    from bsviz.app.lessons import select

    (spec,) = select(["hovey-1.1"])
    copy = tmp_path / "lesson.py"
    copy.write_bytes(Path(spec.lesson_path).read_bytes())
    moved = type(spec)(**{**spec.__dict__, "lesson_path": str(copy)})
    assert figure_key(moved) == figure_key(spec)
    copy.write_text(copy.read_text() + "\n# changed\n")
    assert figure_key(moved) != figure_key(spec)
