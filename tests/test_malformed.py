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
