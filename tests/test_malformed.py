"""Malformed input, swept: generated garbage at every entry point.

Each call ends in success or in a one-line :class:`BsvizError` (exit 2 at the CLI): never another
exception, never a traceback, never a hang, never a partial file.
"""

import contextlib
import io
import json
import math
import signal

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from bsviz import BSplineCurve, BSplineSurface, basis_functions
from bsviz.app.cli import main
from bsviz.errors import BsvizError
from bsviz.figures.config import parse_config, read_points_csv
from bsviz.geometry.knots import validate_knots

numbers = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, width=64),
    st.integers(-(10**6), 10**6),
    st.sampled_from([0, 1, -1, 0.5, 1e300, -1e-300]),
)
junk = st.recursive(
    st.one_of(st.none(), st.booleans(), numbers, st.text(max_size=5)),
    lambda inner: st.one_of(
        st.lists(inner, max_size=5), st.dictionaries(st.text(max_size=4), inner, max_size=4)
    ),
    max_leaves=12,
)
degrees = st.one_of(
    st.integers(-3, 12), st.floats(allow_nan=True), st.text(max_size=2), st.none(), st.booleans()
)


@contextlib.contextmanager
def deadline(seconds=20):
    def fail(*_):
        raise TimeoutError("hang")

    old = signal.signal(signal.SIGALRM, fail)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


def only_user_errors(f, *args):
    """Run f; a BsvizError must be one line; anything else fails the test."""
    with deadline():
        try:
            return f(*args)
        except BsvizError as exc:
            assert "\n" not in str(exc) and str(exc)
            return None


SWEEP = settings(
    max_examples=120,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)


@SWEEP
@given(st.one_of(st.lists(numbers, max_size=12), junk), degrees)
def test_knot_vectors_and_degrees(knots, degree):
    only_user_errors(validate_knots, knots, degree)
    only_user_errors(basis_functions, knots, degree, [0.0, 0.5, 1.0])


@SWEEP
@given(
    st.lists(numbers, min_size=0, max_size=10),
    st.integers(-1, 6),
    junk,
    st.one_of(st.none(), st.lists(numbers, max_size=8), junk),
)
def test_curves(knots, degree, points, weights):
    curve = only_user_errors(BSplineCurve, knots, degree, points, weights)
    if curve is not None:
        a, b = curve.domain
        only_user_errors(curve, np.linspace(a, b, 5))


@SWEEP
@given(
    st.integers(0, 3),
    st.integers(0, 3),
    st.integers(1, 4),
    st.integers(1, 4),
    st.sampled_from(["ok", "nan", "shape", "weights0", "weightsneg", "knots"]),
)
def test_surfaces(p, q, nt, nu, flaw):
    net = np.random.default_rng(0).random((nt, nu, 3))
    kt = list(np.linspace(0, 1, nt + p + 1))
    ku = list(np.linspace(0, 1, nu + q + 1))
    weights = None
    if flaw == "nan":
        net[0, 0, 0] = math.nan
    elif flaw == "shape":
        net = net[..., 0]  # a grid of numbers, not of points
    elif flaw == "weights0":
        weights = np.zeros((nt, nu))
    elif flaw == "weightsneg":
        weights = -np.ones((nt, nu))
    elif flaw == "knots":
        kt = kt[::-1]
    s = only_user_errors(BSplineSurface, kt, ku, p, q, net, weights)
    if flaw != "ok":
        assert s is None


def run_cli(argv, tmp_path):
    out, err = io.StringIO(), io.StringIO()
    with deadline(60), contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            main(argv)
        except SystemExit as exc:
            code = exc.code
        else:
            code = 0
    stderr = err.getvalue()
    assert "Traceback" not in stderr
    assert code in (0, 2), (argv, code, stderr)
    if code == 2:
        errors = [line for line in stderr.splitlines() if line.startswith("bsviz: error")]
        assert len(errors) == 1 and len(stderr.strip().splitlines()) == 1, stderr
    return code


@settings(
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(junk, st.sampled_from(["basis", "curve", "curvefit", "surface", "nope", 3, None]))
def test_json_files_through_view(tmp_path, body, kind):
    data = body if isinstance(body, dict) else {"coefficients": body}
    if kind is not None:
        data = {"class": kind, "name": "g", "degree_t": 2, **data}
    src = tmp_path / "in.json"
    src.write_text(json.dumps(data, allow_nan=True))
    target = tmp_path / "o" / "fig.png"
    target.parent.mkdir(exist_ok=True)
    for f in target.parent.iterdir():
        f.unlink()
    code = run_cli(["view", str(src), "--out", str(target)], tmp_path)
    left = sorted(p.name for p in target.parent.iterdir())
    assert left == (["fig.png"] if code == 0 else [])  # never a partial file


@pytest.mark.parametrize(
    "text",
    [
        '{"class": "curve"',
        "",
        "null",
        "[]",
        '{"class": 1}',
        '{"class": "curve", "name": "x", "degree_t": "two"}',
        '{"class": "curve", "name": "x", "degree_t": 2, "coefficients": [[1, 2], [3]]}',
        '{"class": "curvefit", "name": "x", "degree_t": 3, '
        '"samples": [[0, 0], [0, 0], [1, 1], [2, 2]]}',
    ],
)
def test_truncated_and_wrongly_typed_json(tmp_path, text):
    src = tmp_path / "in.json"
    src.write_text(text)
    assert run_cli(["view", str(src), "--out", str(tmp_path / "x.png")], tmp_path) == 2
    assert not (tmp_path / "x.png").exists()


@SWEEP
@given(st.lists(st.lists(st.one_of(numbers.map(str), st.text(max_size=3)), max_size=4), max_size=6))
def test_csv_files(tmp_path, rows):
    path = tmp_path / "p.csv"
    path.write_text("\n".join(",".join(r) for r in rows))
    only_user_errors(read_points_csv, path)


@pytest.mark.parametrize(
    "argv",
    [
        ["build", "no-such-figure"],
        ["build", "--jobs", "x"],
        ["build", "--jobs", "0"],
        ["build", "--nope"],
        ["list", "zzz*"],
        ["view"],
        ["view", "/nonexistent.json"],
        ["walk", "hovey-1.1"],
        ["show", "hovey-1.1"],
        ["show", "hovey-2.2", "--scale", "9"],
        ["show", "hovey-2.2", "--scale", "2", "--dpi", "200"],
        ["frobnicate"],
        ["build", "-j", "-1"],
    ],
)
def test_cli_arguments(tmp_path, argv, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.chdir(tmp_path)
    assert run_cli(argv, tmp_path) == 2
    assert list(tmp_path.iterdir()) == []


def test_parse_config_never_crashes_on_junk():
    for raw in [
        {},
        {"class": "curve"},
        {"class": "curve", "name": "", "degree_t": 1},
        {"class": "basis", "name": "b", "degree_t": 1, "nbi": -1},
        {"class": "basis", "name": "b", "degree_t": 1, "knot_vector_t": "abc"},
    ]:
        only_user_errors(parse_config, raw, "x.json")


# -- hostile files and arguments, each through the real command line (a subprocess) -------------

import os  # noqa: E402
import resource  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402

MEMORY_LIMIT = 1536 * 2**20  # 1.5 GB of address space: enough to render, far below the requests


def limited_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


def bsviz(*args, cwd=None, timeout=120, memory=False):
    return subprocess.run(
        [sys.executable, "-m", "bsviz.app.cli", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=timeout,
        preexec_fn=limited_memory if memory else None,
    )


def one_line(proc, words=""):
    assert proc.returncode == 2, (proc.returncode, proc.stderr)
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("bsviz: error: "), proc.stderr
    assert "Traceback" not in proc.stderr
    assert words in lines[0], lines[0]
    assert all(ch.isprintable() for ch in lines[0]), repr(lines[0])
    return lines[0]


CURVE = {
    "class": "curve",
    "name": "c",
    "degree_t": 2,
    "knot_vector_t": [0, 0, 0, 1, 1, 1],
    "coefficients": [[0, 0], [1, 1], [2, 0]],
}
SURFACE = {
    "class": "surface",
    "name": "s",
    "degree_t": 1,
    "degree_u": 1,
    "knot_vector_t": [0, 0, 1, 1],
    "knot_vector_u": [0, 0, 1, 1],
    "coefficients": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]],
}


def with_text(data, extra):
    """``data`` as JSON text with ``extra`` (text JSON cannot write, such as NaN) added."""
    return json.dumps(data)[:-1] + ", " + extra + "}"


def big_net(n, nbi=2):
    knots = [0, 0, 0, *range(1, n - 2), n - 2, n - 2, n - 2]
    net = [[[i, j, (i * j) % 3] for j in range(n)] for i in range(n)]
    return {**SURFACE, "degree_t": 2, "degree_u": 2, "knot_vector_t": knots,
            "knot_vector_u": knots, "coefficients": net, "nbi": nbi}  # fmt: skip


def dense_basis(n_knots, nbi=5):
    return {"class": "basis", "name": "b", "degree_t": 3, "nbi": nbi,
            "knot_vector_t": [0] * 3 + list(range(n_knots - 6)) + [n_knots - 7] * 3}  # fmt: skip


HOSTILE = [
    # (label, file content (dict, or raw text), words in the one error line)
    ("zlim nan", with_text(SURFACE, '"zlim": [NaN, 1]'), "zlim[0]"),
    ("zlim reversed", {**SURFACE, "zlim": [1, 0]}, "low < high"),
    ("zlim text", {**SURFACE, "zlim": "0,1"}, "key 'zlim' must be a list of numbers"),
    ("zticks inf", with_text(SURFACE, '"zticks": [0, Infinity]'), "zticks[1]"),
    ("zticks junk", {**SURFACE, "zticks": [0, "a"]}, "zticks[1]"),
    ("too many ticks", {**CURVE, "xticks": list(range(51))}, "the limit is 50"),
    ("xlim nan", with_text(CURVE, '"xlim": [0, NaN]'), "xlim[1]"),
    ("xticks 1e308", {**CURVE, "xticks": [0, 1e308]}, "xticks[1]"),
    ("elevation text", {**SURFACE, "camera-elevation": "high"}, "camera-elevation"),
    ("elevation 1e308", {**SURFACE, "camera-elevation": 1e308}, "-90 to 90"),
    ("azimuth nan", with_text(SURFACE, '"camera-azimuth": -Infinity'), "camera-azimuth"),
    ("colors number", {**SURFACE, "colors": [1]}, "colors[0]"),
    ("colors unknown", {**SURFACE, "colors": ["notacolour"]}, "colors[0]"),
    ("title number", {**SURFACE, "title": 5}, "key 'title'"),
    ("title control", {**CURVE, "title": "a\u001b[2Jb"}, "key 'title'"),
    ("alpha 2", {**SURFACE, "surface_triangulation_alpha": 2}, "0 to 1"),
    ("flag text", {**SURFACE, "control_net_shown": "no"}, "true or false"),
    ("nbi huge", {**CURVE, "nbi": 10**6}, "key 'nbi'"),
    ("ncp wrong", {**CURVE, "ncp": 4}, "key 'ncp' is 4"),
    ("dpi", {**CURVE, "dpi": 300}, "key 'dpi' is not supported"),
    ("coefficient 1e308", {**CURVE, "coefficients": [[0, 0], [1e308, 1], [2, 0]]}, "±1e+12"),
    (
        "net 1e308",
        {**SURFACE, "coefficients": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, -1e308]]]},
        "±1e+12",
    ),  # fmt: skip
    (
        "integer beyond float",
        '{"class": "curve", "name": "c", "degree_t": 1, '
        '"coefficients": [[0, 0], [1' + "0" * 400 + ", 1]]}",
        "too large",
    ),  # fmt: skip
    ("bool coordinate", {**CURVE, "coefficients": [[0, 0], [True, 1], [2, 0]]}, "only numbers"),
    ("null coordinate", {**CURVE, "coefficients": [[0, 0], [None, 1], [2, 0]]}, "only numbers"),
    (
        "2-D net for a surface",
        {**SURFACE, "coefficients": [[[0, 0], [0, 1]], [[1, 0], [1, 1]]]},
        "3 coordinates",
    ),  # fmt: skip
    ("grid of numbers", {**SURFACE, "coefficients": [[0, 1], [2, 3]]}, "2 levels of lists"),
    ("surface weights", {**SURFACE, "weights": [[1, 1], [1, 0]]}, "weight (1, 1) is 0"),
    ("name with NUL", {**CURVE, "name": "a\u0000b"}, "key 'name'"),
    ("name 300 long", {**CURVE, "name": "n" * 300}, "key 'name'"),
    ("name with slash", {**CURVE, "name": "../../etc/x"}, "key 'name'"),
    ("name dot", {**CURVE, "name": ".hidden"}, "key 'name'"),
    (
        "deep nesting",
        '{"class": "curve", "x": ' + "[" * 100_000 + "]" * 100_000 + "}",
        "nested too deeply",
    ),  # fmt: skip
    ("nesting 20", {**CURVE, "coefficients": [[[[[[[[[[[0]]]]]]]]]]]}, "nested more than 8"),
    ("not utf-8", b'{"class": "curve", "name": "\xff"}', "not UTF-8"),
    ("3001 knots", dense_basis(3001), "at most 1000"),
    ("many functions", dense_basis(999), "at most 200"),
    ("dense basis", dense_basis(190, nbi=10), "lower 'nbi' (now 10)"),
    ("60 x 60 net", big_net(60), "the limit is 2,500"),
    ("fine grid", big_net(30, nbi=4), "lower 'nbi' (now 4)"),
    ("degree 50", {**CURVE, "degree_t": 50}, "0 to 10"),
    (
        "cao lesson file",
        {"class": "curve", "name": "c", "control_points": [[0, 0]]},
        "lesson inputs",
    ),  # fmt: skip
    ("sederberg lesson file", {"comment": "x", "degree": 3, "knots": [1, 2]}, "view_bspline"),
]


@pytest.mark.parametrize("label, content, words", HOSTILE, ids=[h[0] for h in HOSTILE])
def test_hostile_files_through_view(tmp_path, label, content, words):
    src = tmp_path / "in.json"
    if isinstance(content, bytes):
        src.write_bytes(content)
    else:
        src.write_text(content if isinstance(content, str) else json.dumps(content))
    out = tmp_path / "o.png"
    proc = bsviz("view", src, "--out", out, cwd=tmp_path, memory=True, timeout=60)
    one_line(proc, words)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.json"]  # no partial file


def test_a_fifo_is_refused_without_hanging(tmp_path):
    fifo = tmp_path / "in.json"
    os.mkfifo(fifo)
    one_line(bsviz("view", fifo, "--out", tmp_path / "o.png", timeout=30), "FIFO")


@pytest.mark.parametrize("path, words", [("/dev/zero", "a device"), ("/", "a folder")])
def test_devices_and_folders_are_refused(tmp_path, path, words):
    one_line(bsviz("view", path, "--out", tmp_path / "o.png", memory=True, timeout=30), words)


def test_a_huge_file_is_refused_unread(tmp_path):
    src = tmp_path / "in.json"
    with open(src, "wb") as f:
        f.truncate(50 * 2**20)  # 50 MB (sparse)
    one_line(bsviz("view", src, "--out", tmp_path / "o.png", memory=True), "4 MB limit")


def test_csv_entry_point(tmp_path):
    from bsviz.errors import BsvizError

    fifo = tmp_path / "p.csv"
    os.mkfifo(fifo)
    with pytest.raises(BsvizError, match="FIFO"):
        read_points_csv(fifo)
    big = tmp_path / "big.csv"
    big.write_text("0,0\n1e308,1\n")
    with pytest.raises(BsvizError, match="line 2"):
        read_points_csv(big)
    with pytest.raises(BsvizError, match="not a row of numbers"):
        big.write_text("0,0\n1+2j,1\n")
        read_points_csv(big)


@pytest.mark.parametrize(
    "args, words",
    [
        (["build", "hovey-1.1", "--out", "/proc/bsviz-out"], "cannot create output folder"),
        (["build", "hovey-1.1", "--out", "FILE"], "is a file, not a folder"),
        (["view", "CURVE", "--out", "/proc/x.png"], "cannot write there"),
        (["view", "CURVE", "--out", "/proc/self/x.png"], "cannot write there"),
        (["view", "CURVE", "--out", "."], "is a folder"),
        (["view", "CURVE", "--out", "x.jpg"], ".png"),
        (["view", "CURVE", "--out", "nowhere/x.png"], "does not exist"),
        (["view", "\u001b[31mred.json"], "no such file"),
        (["build", "zz\u001b[31m"], "unknown figure id 'zz\\x1b[31m'"),
        (["build", "n" * 300], "unknown figure id"),
        (["list", "\u0007"], "unknown figure id"),
    ],
)
def test_hostile_arguments(tmp_path, args, words):
    (tmp_path / "FILE").write_text("x")
    (tmp_path / "CURVE").write_text(json.dumps(CURVE))
    before = sorted(p.name for p in tmp_path.iterdir())
    one_line(bsviz(*args, cwd=tmp_path, timeout=120), words)
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_library_entry_points_answer_with_bsviz_errors():
    from bsviz.errors import BsvizError
    from bsviz.figures.config import parse_config
    from bsviz.figures.surfaces import surface_scene_from_config
    from bsviz.files import prepare_out_dir

    for call in (
        lambda: prepare_out_dir("a\u0000b"),
        lambda: basis_functions([0, 0, 1, 1], 1, [0.5j]),
        lambda: basis_functions([0, 0, 1 + 1j, 1], 1, [0.5]),
        lambda: basis_functions([0, 0, 1, 1], 1, ["x"]),
        lambda: BSplineCurve([0, 0, 1, 1], 1, [[0, 0], [1, 1]])(["a"]),
        lambda: BSplineCurve([0, 0, 1, 1], 1, [[0, 0], [1, 1]])(np.array([0.5 + 1j])),
        lambda: BSplineSurface([0, 0, 1, 1], [0, 0, 1, 1], 1, 1, np.zeros((2, 2, 3)))([0.5j], [0]),
        lambda: parse_config([1, 2]),
        lambda: surface_scene_from_config({**SURFACE, "zlim": [0, float("nan")]}),
        lambda: surface_scene_from_config("not a dict"),
    ):
        with pytest.raises(BsvizError) as err:
            call()
        assert "\n" not in str(err.value)


JUNK_VALUES = [None, True, False, -1, 0, 2, 0.5, 1e308, -1e308, math.nan, math.inf, "x", "",
               "\u0000", [], [1], [[1]], [[[1]]], {}, {"a": 1}, [0, 1], [1, 0], [0, math.nan],
               ["a", "b"], [True, False], 10**30]  # fmt: skip
BASES = {
    "curve": CURVE,
    "surface": SURFACE,
    "basis": {"class": "basis", "name": "b", "degree_t": 1, "ncp": 3},
    "curvefit": {"class": "curvefit", "name": "f", "degree_t": 2,
                 "samples": [[0, 0], [1, 2], [3, 1], [4, 4]]},
}  # fmt: skip


@pytest.mark.parametrize("kind", sorted(BASES))
def test_every_key_of_every_class_with_junk(kind):
    """Each schema key set to each junk value: a figure description or one BsvizError line."""
    from bsviz.figures.config import SCHEMA
    from bsviz.figures.curves import config_content

    for key in SCHEMA:
        for value in JUNK_VALUES:
            raw = {**BASES[kind], key.name: value}
            only_user_errors(lambda raw=raw: config_content(parse_config(raw, "x.json")))


def test_many_unknown_keys_make_one_warning_line(tmp_path):
    src = tmp_path / "in.json"
    src.write_text(json.dumps({**CURVE, **{f"k{i}": i for i in range(50_000)}}))
    proc = bsviz("view", src, "--out", tmp_path / "o.png", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    (line,) = proc.stderr.strip().splitlines()
    assert "unknown keys 'k0', 'k1', 'k2', 'k3', 'k4', 49,995 more ignored" in line
