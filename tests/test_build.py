"""Builds that are interrupted, run twice at once, fail, or find damaged files and caches."""

import dataclasses
import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from bsviz.app import build as build_mod
from bsviz.app import cache
from bsviz.app.gallery import gallery_html
from bsviz.app.lessons import select

pytestmark = pytest.mark.render  # builds figures (not imported by make test-fast)

CACHE = ".bsviz-cache.json"


def bsviz_args(*args):
    return [sys.executable, "-m", "bsviz.app.cli", *args]


def cache_entries(out: Path) -> dict:
    return json.loads((out / CACHE).read_text())


def temporary_files(out: Path) -> list[str]:
    return sorted(str(p) for p in out.rglob("*") if ".tmp" in p.name)


def test_ctrl_c_stops_a_parallel_build_and_keeps_what_was_finished(tmp_path):
    out = tmp_path / "o"
    proc = subprocess.Popen(
        bsviz_args("build", "hovey-1.*", "--out", str(out), "--jobs", "2"),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 240
        while not (out / CACHE).exists():  # the first figure is finished
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline, "no figure finished"
            time.sleep(0.05)
        proc.send_signal(signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=20)
    finally:
        proc.kill()
    assert proc.returncode == 130, stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr
    match = re.fullmatch(r"bsviz: interrupted: (\d+) of 23 figures built", lines[0])
    assert match, lines
    done = int(match.group(1))
    assert 1 <= done < 23
    assert temporary_files(out) == []
    assert len(cache_entries(out)) == done
    # the next build does only the rest
    again = subprocess.run(
        bsviz_args("build", "hovey-1.*", "--out", str(out), "--jobs", "2"),
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert again.returncode == 0, again.stderr
    assert f"built {23 - done} of 23 figures" in again.stdout
    assert f"{done} unchanged" in again.stdout


def test_ctrl_c_in_a_single_process_build(tmp_path):
    out = tmp_path / "o"
    proc = subprocess.Popen(
        bsviz_args("build", "hovey-1.*", "--out", str(out), "--jobs", "1"),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 240
        while not (out / CACHE).exists():
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline
            time.sleep(0.05)
        proc.send_signal(signal.SIGINT)
        _, stderr = proc.communicate(timeout=20)
    finally:
        proc.kill()
    assert proc.returncode == 130
    assert re.fullmatch(r"bsviz: interrupted: \d+ of 23 figures built", stderr.strip())
    assert temporary_files(out) == []


def test_two_builds_into_one_folder_keep_each_others_entries(tmp_path):
    out = tmp_path / "o"
    out.mkdir()
    first = ["hovey-1.1", "hovey-1.2", "hovey-1.3", "hovey-1.4"]
    second = ["hovey-1.11", "hovey-1.12", "hovey-1.15", "hovey-1.16"]
    procs = [
        subprocess.Popen(
            bsviz_args("build", *ids, "--out", str(out), "--jobs", "1"),
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for ids in (first, second)
    ]
    for p in procs:
        _, err = p.communicate(timeout=600)
        assert p.returncode == 0, err
    assert sorted(cache_entries(out)) == sorted(first + second)
    # --force on a few figures keeps the others
    forced = subprocess.run(
        bsviz_args("build", "hovey-1.1", "--out", str(out), "--force"),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert forced.returncode == 0, forced.stderr
    assert sorted(cache_entries(out)) == sorted(first + second)


def test_concurrent_cache_updates_merge(tmp_path):
    """Many processes updating the cache at once: every entry survives (the flock + merge)."""
    code = (
        "import sys; from bsviz.app import cache\n"
        "for k in range(20):\n"
        "    cache.update(sys.argv[1], {f'{sys.argv[2]}-{k}': {'failed': 'x'}})\n"
    )
    procs = [
        subprocess.Popen([sys.executable, "-c", code, str(tmp_path), f"w{w}"]) for w in range(4)
    ]
    for p in procs:
        assert p.wait(timeout=120) == 0
    assert len(cache_entries(tmp_path)) == 80


def broken(spec):
    def make():
        raise RuntimeError("boom")

    return dataclasses.replace(spec, draw=make, reads=None)


def test_a_failed_figure_loses_its_old_png_and_is_marked_failed(tmp_path):
    (spec,) = select(["hovey-1.1"])
    assert build_mod.build([spec], tmp_path)[0].ok
    assert (tmp_path / "hovey-1.1.png").exists()
    (result,) = build_mod.build([broken(spec)], tmp_path, force=True)
    assert not result.ok
    assert not (tmp_path / "hovey-1.1.png").exists()
    failed = cache.failures(tmp_path)
    assert "boom" in failed["hovey-1.1"]
    page = gallery_html([spec], tmp_path, failed)
    assert 'class="failed"' in page and "boom" in page
    # fixed again: built, no longer failed
    assert not build_mod.build([spec], tmp_path)[0].cached
    assert cache.failures(tmp_path) == {}


@pytest.mark.parametrize("damage", ["truncate", "flip", "symlink"])
def test_a_damaged_output_is_rebuilt(tmp_path, damage):
    (spec,) = select(["hovey-1.17"])
    build_mod.build([spec], tmp_path)
    png = tmp_path / "hovey-1.17.png"
    good = png.read_bytes()
    if damage == "truncate":
        png.write_bytes(good[: len(good) // 2])
    elif damage == "flip":
        png.write_bytes(good[:-20] + bytes([good[-20] ^ 0xFF]) + good[-19:])
    else:
        other = tmp_path / "elsewhere.png"
        other.write_bytes(good)
        png.unlink()
        png.symlink_to(other)
    (again,) = build_mod.build([spec], tmp_path)
    assert again.ok and not again.cached
    assert png.read_bytes() == good and not png.is_symlink()
    assert build_mod.build([spec], tmp_path)[0].cached


def test_slowest_figures_first(tmp_path):
    specs = select(["hovey-1.1", "hovey-1.2", "hovey-1.3"])
    build_mod.build(specs, tmp_path)
    entries = cache_entries(tmp_path)
    for figure_id, seconds in [("hovey-1.1", 0.1), ("hovey-1.2", 9.0), ("hovey-1.3", 3.0)]:
        entries[figure_id].update(key="stale", seconds=seconds)
    (tmp_path / CACHE).write_text(json.dumps(entries))
    order = []
    build_mod.build(specs, tmp_path, on_done=lambda r: order.append(r.id))
    assert order == ["hovey-1.2", "hovey-1.3", "hovey-1.1"]


def test_a_first_build_starts_with_the_flip_books():
    """No cache yet: the two animations (3 s of CPU each) go first, the cheap graphs last."""
    specs = select(["hovey-1.*", "hovey-5.*", "cao-*"])
    order = [s.id for s in sorted(specs, key=lambda s: -build_mod._expected_seconds(s, None))]
    assert order[:2] == ["hovey-5.14", "hovey-5.9"]
    assert order.index("hovey-5.2") < order.index("hovey-1.1")


@pytest.mark.parametrize(
    "damage",
    ["folder", "junk", "list", "wrong entries", "deep"],
)
def test_a_bad_cache_file_is_ignored_with_a_warning(tmp_path, damage):
    out = tmp_path / "o"
    out.mkdir()
    target = out / CACHE
    if damage == "folder":
        target.mkdir()
    elif damage == "junk":
        target.write_bytes(b"\x00\xffnot json")
    elif damage == "list":
        target.write_text("[1, 2, 3]")
    elif damage == "wrong entries":
        target.write_text(
            json.dumps(
                {
                    "hovey-1.17": {"key": 3, "files": "x"},
                    "hovey-1.18": ["a"],
                    "hovey-1.19": {"key": "k", "files": {"../../etc/passwd": [1, "h"]}},
                }
            )
        )
    else:
        target.write_text("[" * 100_000 + "]" * 100_000)
    proc = subprocess.run(
        bsviz_args("build", "hovey-1.17", "--out", str(out)),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    warnings = [line for line in proc.stderr.splitlines() if line.startswith("bsviz: warning")]
    assert len(warnings) == len(proc.stderr.strip().splitlines()) >= 1, proc.stderr
    assert "built 1 of 1" in proc.stdout
    if damage != "folder":  # a fresh, valid cache replaces the bad one
        assert list(cache_entries(out)) == ["hovey-1.17"]
        assert cache.load(out)["hovey-1.17"]["files"]


def test_worker_temporary_files_of_other_processes_are_left_alone(tmp_path):
    from bsviz.files import remove_temporary_files

    mine = tmp_path / f".a.png.{os.getpid()}.xyz.tmp.png"
    theirs = tmp_path / f".a.png.{os.getpid() + 1}.xyz.tmp.png"
    mine.write_text("x")
    theirs.write_text("x")
    assert remove_temporary_files(tmp_path, [os.getpid()]) == [mine]
    assert theirs.exists()


def test_a_worker_that_dies_fails_its_figure_only(tmp_path):
    from bsviz.app.lessons import load_lesson

    lesson = tmp_path / "crash_lesson.py"
    lesson.write_text(
        "import os\n"
        "from bsviz.figures import Source, figure\n\n\n"
        '@figure("Crash", "A figure whose process dies.", Source("extra", "crash"))\n'
        "def crash():\n"
        f"    if os.getpid() != {os.getpid()}:  # a worker; the test's process only reads it\n"
        "        os._exit(3)\n"
        "    return None\n"
    )
    (crash,) = load_lesson(lesson)
    specs = [crash, *select(["hovey-1.1", "hovey-1.2"])]
    out = tmp_path / "o"
    results = build_mod.build(specs, out, jobs=2)
    by_id = {r.id: r for r in results}
    assert not by_id["extra-crash"].ok and "exit code 3" in by_id["extra-crash"].error
    assert by_id["hovey-1.1"].ok and by_id["hovey-1.2"].ok
    assert cache.failures(out) == {"extra-crash": by_id["extra-crash"].error}
    assert temporary_files(out) == []


WARM = (
    "import sys\n"
    "from bsviz.app.cli import main\n"
    "try:\n"
    "    main(sys.argv[1:])\n"
    "except SystemExit as stop:\n"
    "    heavy = [m for m in ('numpy', 'vtkmodules', 'matplotlib', 'PIL') if m in sys.modules]\n"
    "    print('loaded:', ','.join(heavy) or '-', 'lessons:',\n"
    "          any(m.startswith('bsviz_lesson_') for m in sys.modules))\n"
    "    raise\n"
)


def test_a_build_of_nothing_changed_loads_no_lesson_nor_drawing_code(tmp_path):
    out = tmp_path / "o"
    args = ["build", "hovey-1.1", "hovey-1.17", "--out", str(out), "--jobs", "1"]
    first = subprocess.run(bsviz_args(*args), capture_output=True, text=True, timeout=300)
    assert first.returncode == 0, first.stderr
    assert (out / cache.STAMP_NAME).is_file()
    warm = subprocess.run(
        [sys.executable, "-c", WARM, *args], capture_output=True, text=True, timeout=60
    )
    assert warm.returncode == 0, warm.stderr
    assert "built 0 of 2 figures" in warm.stdout and "2 unchanged" in warm.stdout
    assert "loaded: - lessons: False" in warm.stdout, warm.stdout
    # another request (one figure of the two) is checked figure by figure, still unchanged
    one = subprocess.run(
        [sys.executable, "-c", WARM, *args[:2], *args[3:]],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert "built 0 of 1 figures" in one.stdout and "lessons: True" in one.stdout, one.stdout
    # an output changed in place, same size: the stamp no longer holds, the figure is rebuilt
    png = out / "hovey-1.17.png"
    good = png.read_bytes()
    png.write_bytes(good[:-20] + bytes([good[-20] ^ 0xFF]) + good[-19:])
    again = subprocess.run(bsviz_args(*args), capture_output=True, text=True, timeout=300)
    assert again.returncode == 0, again.stderr
    assert "built 1 of 2 figures" in again.stdout, again.stdout
    assert png.read_bytes() == good


ENTRY = (
    "import sys\n"
    "from bsviz.app.entry import main\n"
    "try:\n"
    "    main(sys.argv[1:])\n"
    "except SystemExit as stop:\n"
    "    print('parser:', 'typer' in sys.modules)\n"
    "    raise\n"
)


def test_the_same_command_again_returns_before_the_parser_is_loaded(tmp_path):
    out = tmp_path / "o"
    args = ["build", "hovey-1.1", "--out", str(out), "--jobs", "1"]
    env = {**os.environ, "BSVIZ_TEST_MARK": "a"}

    def run(*argv, **extra):
        return subprocess.run(
            [sys.executable, "-c", ENTRY, *argv],
            capture_output=True, text=True, timeout=300, env={**env, **extra},
        )  # fmt: skip

    first = run(*args)
    assert first.returncode == 0, first.stderr
    assert "built 1 of 1 figures" in first.stdout and "parser: True" in first.stdout
    again = run(*args)
    assert again.returncode == 0, again.stderr
    assert "built 0 of 1 figures" in again.stdout and "1 unchanged" in again.stdout
    assert "parser: False" in again.stdout, again.stdout
    # the same request written otherwise, or another environment: parsed and checked as usual
    other = run("build", "hovey-1.1", f"--out={out}", "--jobs", "1")
    assert "1 unchanged" in other.stdout and "parser: True" in other.stdout, other.stdout
    assert "parser: True" in run(*args, BSVIZ_TEST_MARK="b").stdout
    # an input or output changed: the shortcut no longer holds, the figure is rebuilt
    png = out / "hovey-1.1.png"
    good = png.read_bytes()
    png.write_bytes(good[:-20] + bytes([good[-20] ^ 0xFF]) + good[-19:])
    fixed = run(*args)
    assert "built 1 of 1 figures" in fixed.stdout and "parser: True" in fixed.stdout
    assert png.read_bytes() == good


def test_an_output_touched_but_unchanged_is_not_rebuilt(tmp_path):
    (spec,) = select(["hovey-1.1"])
    build_mod.build([spec], tmp_path)
    png = tmp_path / "hovey-1.1.png"
    stat = png.stat()
    os.utime(png, ns=(stat.st_atime_ns, stat.st_mtime_ns + 10**9))  # touched: hashed again
    (again,) = build_mod.build([spec], tmp_path)
    assert again.cached
    assert cache_entries(tmp_path)["hovey-1.1"]["reads"] == []


def test_the_stamp_follows_every_file_it_lists(tmp_path):
    source = tmp_path / "lesson.py"
    source.write_text("x = 1\n")
    out = tmp_path / "o"
    out.mkdir()
    (out / "a.png").write_bytes(b"png")
    cache.update(out, {"a": {"failed": "x"}})
    request = {"patterns": ["a"], "lang": None}
    cache.write_stamp(out, request, 1, {str(source): cache._stat(str(source))}, ["a.png"])
    assert cache.unchanged_build(out, request) == 1
    assert cache.unchanged_build(out, {**request, "lang": "fr"}) is None  # another request
    source.write_text("x = 2\n")  # an input edited
    assert cache.unchanged_build(out, request) is None
    cache.write_stamp(out, request, 1, {str(source): cache._stat(str(source))}, ["a.png"])
    cache.update(out, {"b": {"failed": "y"}})  # another build wrote the cache
    assert cache.unchanged_build(out, request) is None
    cache.write_stamp(out, request, 1, {str(source): cache._stat(str(source))}, ["a.png"])
    (out / "a.png").unlink()  # an output removed
    assert cache.unchanged_build(out, request) is None
    (out / cache.STAMP_NAME).write_text("{not json")
    assert cache.unchanged_build(out, request) is None


def test_a_ctrl_c_python_drops_still_stops_the_build(tmp_path, monkeypatch, capsys):
    """SIGINT arriving in a garbage-collector callback (here a ``__del__``) raises a
    KeyboardInterrupt Python prints as ignored and drops; a single-process build then ran on to
    its end (the flaky test_ctrl_c_in_a_single_process_build: status 0). The build stops after
    the figure in hand, and the dropped exception's traceback stays off the terminal."""

    class Dropped:
        def __del__(self):
            os.kill(os.getpid(), signal.SIGINT)  # the handler runs here, inside __del__

    built = []

    def fake_build_one(spec, out, extras=()):
        Dropped()  # deleted at once: Ctrl-C during it
        built.append(spec.id)
        (out / f"{spec.id}.png").write_bytes(b"png")
        return build_mod.Result(spec.id, True, 0.0, path=str(out / f"{spec.id}.png"))

    monkeypatch.setattr(build_mod, "build_one", fake_build_one)
    specs = select(["hovey-1.1", "hovey-1.2", "hovey-1.3"])
    with pytest.raises(build_mod.BuildInterrupted) as stop:
        build_mod.build(specs, tmp_path, jobs=1, force=True)
    assert built == ["hovey-1.1"]
    assert stop.value.line == "interrupted: 1 of 3 figures built"
    assert "Exception ignored" not in capsys.readouterr().err
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # put back
