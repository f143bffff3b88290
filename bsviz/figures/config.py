"""Reading figure inputs: JSON files in the schema of Hovey's ``view_bspline`` tool, CSV points.

His users' files work unchanged, surfaces included (``ncp`` there counts the control points of
the whole net). Every key of every class is checked against :data:`SCHEMA`: its type, its range
and the work it asks for (samples × basis functions, evaluation grid points), before anything is
allocated. Keys that bsviz accepts but does not draw (``display``, ``latex``, line widths, ...)
are checked and ignored; unknown keys are ignored with a warning. Every problem is a
:class:`BsvizError` whose one-line message names the file, the key at fault and the fix.
The README section "bsviz view" lists the schema; a test keeps the two in step.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from bsviz.errors import BsvizError
from bsviz.figures import limits as lim
from bsviz.figures.inputs import read_json, read_points_csv  # noqa: F401  (view's inputs)
from bsviz.figures.limits import MAX_GRID_POINTS  # noqa: F401  (re-exported: the surface builder)
from bsviz.files import printable
from bsviz.geometry.checks import MAX_COORDINATE, point_grid, point_rows, weight_array
from bsviz.geometry.knots import check_degree, nonempty_spans, open_uniform_knots, validate_knots

CLASSES = ("basis", "curve", "curvefit", "surface")
TIME_METHODS = ("chord", "centripetal", "uniform")

_HEX = re.compile(r"#[0-9a-fA-F]{6}")


def _number(value, key: str, low=-MAX_COORDINATE, high=MAX_COORDINATE) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise BsvizError(f"key '{key}' must be a number, got {_show(value)}")
    try:
        x = float(value)
    except OverflowError:
        x = math.inf
    if not math.isfinite(x) or not low <= x <= high:
        raise BsvizError(
            f"key '{key}' must be a finite number from {low:g} to {high:g}, got {_show(value)}"
        )
    return x


def _whole(value, key: str, low: int, high: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise BsvizError(
            f"key '{key}' must be a whole number from {low} to {high}, got {_show(value)}"
        )
    return value


def _show(value) -> str:
    text = (
        json.dumps(value)
        if isinstance(value, str | int | float | bool | None)
        else type(value).__name__
    )
    return printable(text, 40)


def _flag(value, key: str) -> bool:
    if value in (0, 1) and not isinstance(value, float) or isinstance(value, bool):
        return bool(value)
    raise BsvizError(f"key '{key}' must be true or false (or 1 or 0), got {_show(value)}")


def _text(value, key: str, limit: int = lim.MAX_TEXT) -> str:
    if not isinstance(value, str) or len(value) > limit or not value.isprintable():
        raise BsvizError(
            f"key '{key}' must be text of at most {limit} printable characters, got {_show(value)}"
        )
    return value


def _name(value, key: str) -> str:
    if (
        not isinstance(value, str)
        or not value.strip()
        or len(value) > lim.MAX_NAME
        or not value.isprintable()
        or any(c in value for c in '/\\:*?"<>|')
        or value.startswith((".", "-"))
    ):
        raise BsvizError(
            f"key 'name' must be a file name of 1 to {lim.MAX_NAME} printable characters without "
            f"/ \\ : * ? \" < > | and not starting with '.' or '-', got {_show(value)}"
        )
    return value


def _flat_numbers(value, key: str, limit: int) -> list[float]:
    if not isinstance(value, list):
        raise BsvizError(f"key '{key}' must be a list of numbers, got {_show(value)}")
    if len(value) > limit:
        raise BsvizError(f"key '{key}' has {len(value)} entries; the limit is {limit}")
    return [_number(v, f"{key}[{i}]") for i, v in enumerate(value)]


def _numbers_tree(value, key: str):
    """Nested lists of numbers (no booleans, text or null), as they are (checked lazily)."""
    stack = [value]
    while stack:
        v = stack.pop()
        if isinstance(v, list):
            stack.extend(v)
        elif isinstance(v, bool) or not isinstance(v, int | float):
            if isinstance(v, dict):
                raise BsvizError(f"key '{key}' must hold only lists and numbers, got an object")
            raise BsvizError(f"key '{key}' must hold only numbers, got {_show(v)}")
    return value


def _knots(value, key: str) -> list[float]:
    if not isinstance(value, list):
        raise BsvizError(f"key '{key}' must be a list of numbers, got {_show(value)}")
    if len(value) > lim.MAX_KNOTS:
        raise BsvizError(
            f"key '{key}' has {len(value)} knots; bsviz view draws at most {lim.MAX_KNOTS}: "
            "use fewer knots (a coarser knot vector)"
        )
    _numbers_tree(value, key)
    return value  # checked with the degree by validate_knots


def _pair(value, key: str):
    values = _flat_numbers(value, key, 2)
    if len(values) != 2 or not values[0] < values[1]:
        raise BsvizError(f"key '{key}' must be [low, high], finite numbers with low < high")
    return (values[0], values[1])


def _ticks(value, key: str):
    return _flat_numbers(value, key, lim.MAX_TICKS)


def _label(value, key: str) -> str:
    text = _text(value, key)
    inner = re.fullmatch(r"\$(.*)\$", text)  # Hovey's LaTeX labels, "$x$": drawn as x
    return inner.group(1) if inner else text


def _colors(value, key: str) -> list[str]:
    if not isinstance(value, list) or not value or len(value) > lim.MAX_PATCHES:
        raise BsvizError(f"key '{key}' must be a list of 1 to {lim.MAX_PATCHES} colours")
    for i, c in enumerate(value):
        if not isinstance(c, str) or not (_HEX.fullmatch(c) or c.lower() in lim.COLOR_NAMES):
            raise BsvizError(
                f"key '{key}[{i}]' is {_show(c)}: give '#rrggbb' or a colour name such as "
                "'navy', 'darkcyan', 'tab:blue'"
            )
    return [c.lower() if c.lower() in lim.COLOR_NAMES else c for c in value]


def _choice(options):
    def check(value, key):
        if value not in options:
            raise BsvizError(f"key '{key}' is {_show(value)}; use one of {', '.join(options)}")
        return value

    return check


def _reject(why: str):
    def check(value, key):
        raise BsvizError(f"key '{key}' is not supported: {why}; remove it")

    return check


@dataclass(frozen=True)
class Key:
    """One key of the schema: which classes read it, its type, default and meaning."""

    name: str
    classes: tuple[str, ...]
    type: str
    default: str
    doc: str
    check: Callable
    used: bool = True  # False: accepted, checked and ignored


ALL = CLASSES
CURVES = ("curve", "curvefit")
PLANE = ("basis", "curve", "curvefit")


def _flagkey(name, classes, default, doc, used=True):
    return Key(name, classes, "true/false or 1/0", default, doc, _flag, used)


SCHEMA: tuple[Key, ...] = (
    Key("class", ALL, "text", "required", "basis, curve, curvefit or surface", _choice(CLASSES)),
    Key("name", ALL, "text", "required", "names the PNG (<name>.png): a file name", _name),
    Key("degree_t", ALL, "whole number", "required", f"degree p in t, 0 to {lim.MAX_DEGREE}",
        lambda v, k: _whole(v, k, 0, lim.MAX_DEGREE)),
    Key("degree_u", ("surface",), "whole number", "required",
        f"degree q in u, 0 to {lim.MAX_DEGREE}", lambda v, k: _whole(v, k, 0, lim.MAX_DEGREE)),
    Key("ncp", ("basis", "curve", "surface"), "whole number", "from the other keys",
        "number of control points: of the curve (basis, curve), of the whole net (surface); "
        "must agree with coefficients",
        lambda v, k: _whole(v, k, 1, lim.MAX_NET_POINTS)),
    Key("knot_vector_t", ALL, "list of numbers",
        "basis, curve: open uniform from ncp; surface: required",
        f"knots T_0..T_I in t, non-decreasing, at most {lim.MAX_KNOTS}; curvefit: ignored, the "
        "knots are averaged (Hovey eq. 3.13)", _knots),
    Key("knot_vector_u", ("surface",), "list of numbers", "required", "knots in u", _knots),
    Key("coefficients", ("curve", "surface"), "list of points", "required",
        "curve: control points [x, y]; surface: the net [t-rows][u-columns][x, y, z], or a list "
        "of such nets (patches sharing knots and degrees)", _numbers_tree),
    Key("weights", ("curve", "surface"), "list of numbers", "none (B-spline)",
        "NURBS weights, one per control point, positive (Hovey eq. 4.2): a list (curve), "
        "a [t][u] grid (surface) or a list of grids (patches)", _numbers_tree),
    Key("samples", ("curvefit",), "list of points", "required",
        f"points [x, y] to interpolate, 2 to {lim.MAX_POINTS}", _numbers_tree),
    Key("sample_time_method", ("curvefit",), "text", "chord",
        "parameters of the samples: chord, centripetal or uniform", _choice(TIME_METHODS)),
    Key("nbi", ALL, "whole number", "5 (surface: 2)",
        "number of bisections: 2^nbi evaluation intervals per knot span; 0 to 10 (surface 0 to 8)",
        lambda v, k: _whole(v, k, 0, lim.CURVE_NBI)),
    _flagkey("knots_shown", ("curve", "curvefit", "surface"), "true",
             "knot markers and T_i labels on the curve (surface: accepted, not drawn)"),
    _flagkey("control_points_shown", ("curve", "curvefit", "surface"), "true",
             "control points (and the control polygon of a curve)"),
    _flagkey("samples_shown", ("curvefit",), "true", "the sample points"),
    _flagkey("control_net_shown", ("surface",), "false", "the control net as dashed lines"),
    _flagkey("evaluation_points_shown", ("surface",), "true", "the evaluation points as dots"),
    _flagkey("surface_triangulation", ("surface",), "true", "the surface itself"),
    Key("surface_triangulation_alpha", ("surface",), "number", "0.6",
        "opacity of the surface, 0 to 1", lambda v, k: _number(v, k, 0.0, 1.0)),
    Key("camera-elevation", ("surface",), "number", "30", "degrees, -90 to 90",
        lambda v, k: _number(v, k, -90.0, 90.0)),
    Key("camera-azimuth", ("surface",), "number", "-60", "degrees, -360 to 360",
        lambda v, k: _number(v, k, -360.0, 360.0)),
    Key("xlim", ALL, "[low, high]", "the data's range", "axis limits", _pair),
    Key("ylim", ("curve", "curvefit", "surface"), "[low, high]", "the data's range",
        "axis limits", _pair),
    Key("zlim", ("surface",), "[low, high]", "the net's range", "axis limits", _pair),
    Key("xticks", ALL, "list of numbers", "automatic (basis: the knots)",
        f"tick positions, at most {lim.MAX_TICKS}", _ticks),
    Key("yticks", ("curve", "curvefit", "surface"), "list of numbers", "automatic",
        f"tick positions, at most {lim.MAX_TICKS}", _ticks),
    Key("zticks", ("surface",), "list of numbers", "automatic",
        f"tick positions, at most {lim.MAX_TICKS}", _ticks),
    Key("xlabel", ("curve", "curvefit", "surface"), "text", "x",
        "axis title; Hovey's $x$ is drawn as x", _label),
    Key("ylabel", ("curve", "curvefit", "surface"), "text", "y", "axis title", _label),
    Key("zlabel", ("surface",), "text", "z", "axis title", _label),
    Key("title", ALL, "text", "none",
        f"a title above the figure, at most {lim.MAX_TEXT} characters", _text),
    Key("colors", ("surface",), "list of colours", "Hovey's blue, orange, green, ...",
        "one colour per patch: '#rrggbb' or a name ('navy', 'tab:blue')", _colors),
    Key("dpi", ALL, "-", "-",
        "refused with a message: bsviz draws each figure at a fixed size in pixels",
        _reject("bsviz draws every figure at a fixed size in pixels")),
    _flagkey("display", ALL, "-", "Hovey's: show a window (ignored: bsviz view writes a PNG)",
             used=False),
    _flagkey("serialize", ALL, "-", "Hovey's: also save the figure (ignored)", used=False),
    _flagkey("latex", ALL, "-", "Hovey's: LaTeX fonts (ignored)", used=False),
    _flagkey("verbosity", ALL, "-", "Hovey's: print more (ignored)", used=False),
    Key("knot_offset", PLANE, "number", "-", "Hovey's knot label offset (ignored)",
        lambda v, k: _number(v, k), used=False),
    Key("linewidth", ALL, "number", "-", "Hovey's line width (ignored)",
        lambda v, k: _number(v, k, 0.0, 100.0), used=False),
    Key("control_points_linewidth", ("surface",), "number", "-",
        "Hovey's marker edge width (ignored)", lambda v, k: _number(v, k, 0.0, 100.0), used=False),
    Key("evaluation_points_linewidth", ("surface",), "number", "-",
        "Hovey's marker edge width (ignored)", lambda v, k: _number(v, k, 0.0, 100.0), used=False),
)  # fmt: skip
KEYS = {k.name: k for k in SCHEMA}
REQUIRED = {
    "basis": ("class", "name", "degree_t"),
    "curve": ("class", "name", "degree_t", "coefficients"),
    "curvefit": ("class", "name", "degree_t", "samples"),
    "surface": ("class", "name", "degree_t", "degree_u", "knot_vector_t", "knot_vector_u",
                "coefficients"),
}  # fmt: skip
#: The keys of bsviz's own lesson inputs (data/cao_*.json, data/sederberg_*.json).
LESSON_KEYS = ("control_points", "figures", "note", "comment", "knots", "degree")


@dataclass
class ViewConfig:
    """A validated ``view_bspline`` file."""

    kind: str
    name: str
    degree: int
    knots: np.ndarray | None
    coefficients: np.ndarray | None
    samples: np.ndarray | None
    time_method: str
    nbi: int
    knots_shown: bool
    control_points_shown: bool
    knot_offset: float | None
    xticks: list | None
    yticks: list | None
    xlim: tuple | None
    ylim: tuple | None
    raw: dict
    source: str
    warnings: list[str] = field(default_factory=list)
    weights: np.ndarray | None = None
    title: str | None = None
    samples_shown: bool = True
    xlabel: str = "x"
    ylabel: str = "y"
    options: dict = field(default_factory=dict)  # every checked key (surfaces read these)


def check_keys(raw: dict, kind: str) -> tuple[dict, list[str]]:
    """Every key of ``raw`` checked for class ``kind``: (checked values, warnings).

    Unknown keys and keys of another class are ignored with a warning; a bad value raises.
    """
    clean, warnings, unknown = {}, [], []
    for key, value in raw.items():
        spec = KEYS.get(key)
        if spec is None:
            unknown.append(key)
            continue
        if kind not in spec.classes:
            warnings.append(f"key '{key}' is not used by class '{kind}'; ignored")
            continue
        checked = spec.check(value, key)
        if spec.used:
            clean[key] = checked
    shown = [f"'{printable(k, 40)}'" for k in unknown[: lim.MAX_UNKNOWN_SHOWN]]
    if len(unknown) > lim.MAX_UNKNOWN_SHOWN:
        shown.append(f"{len(unknown) - lim.MAX_UNKNOWN_SHOWN:,} more")
    if unknown:
        what = "unknown key" if len(unknown) == 1 else "unknown keys"
        warnings.insert(0, f"{what} {', '.join(shown)} ignored")
    for key in REQUIRED[kind]:
        if key not in raw:
            raise BsvizError(f"class '{kind}' needs key '{key}' ({KEYS[key].doc})")
    return clean, warnings


def _control_count(clean: dict, kind: str, n_points: int | None) -> int | None:
    ncp = clean.get("ncp")
    if ncp is not None and n_points is not None and ncp != n_points:
        what = "the net" if kind == "surface" else "'coefficients'"
        raise BsvizError(
            f"key 'ncp' is {ncp} but {what} has {n_points} control points; fix 'ncp' or drop it"
        )
    return n_points if n_points is not None else ncp


def samples_per_vector(knots, nbi: int) -> int:
    """Evaluation samples over a knot vector: 2^nbi per non-empty span, plus the end."""
    return len(nonempty_spans(np.asarray(knots, dtype=float))) * 2**nbi + 1


def _check_work(kind: str, knots, degree: int, nbi: int) -> None:
    samples = samples_per_vector(knots, nbi)
    if kind == "basis":
        functions = len(knots) - degree - 1
        if functions > lim.MAX_BASIS_FUNCTIONS:
            raise BsvizError(
                f"the basis has {functions:,} functions; one graph shows at most "
                f"{lim.MAX_BASIS_FUNCTIONS}: use fewer knots (or a lower 'ncp')"
            )
        values = samples * functions
        if values > lim.MAX_BASIS_VALUES:
            raise BsvizError(
                f"the basis asks for {samples:,} samples × {functions:,} functions = {values:,} "
                f"values; the limit is {lim.MAX_BASIS_VALUES:,}: lower 'nbi' (now {nbi}) or use "
                "fewer knots"
            )
    elif samples > lim.MAX_CURVE_SAMPLES:
        raise BsvizError(
            f"the curve asks for {samples:,} evaluation samples; the limit is "
            f"{lim.MAX_CURVE_SAMPLES:,}: lower 'nbi' (now {nbi}) or use fewer knots"
        )


def parse_config(raw: dict, source: str = "<config>") -> ViewConfig:
    """Validate one ``view_bspline`` dictionary; ``source`` names it in messages."""
    src = printable(source)
    if not isinstance(raw, dict):
        raise BsvizError(f"{src}: the top level must be a JSON object {{...}}")
    kind = raw.get("class")
    if kind is None:
        lesson = [k for k in LESSON_KEYS if k in raw]
        why = (
            f"its keys ({', '.join(lesson)}) are those of a bsviz lesson input, " if lesson else ""
        )
        raise BsvizError(
            f"{src}: required key 'class' is missing: {why}not Hovey's view_bspline schema, "
            "which bsviz view reads (class basis, curve, curvefit or surface; see the README)"
        )
    if kind not in CLASSES:
        raise BsvizError(f"{src}: unknown class {_show(kind)}; known classes: {', '.join(CLASSES)}")
    if "control_points" in raw and "coefficients" not in raw:
        raise BsvizError(
            f"{src}: key 'control_points' belongs to bsviz's lesson inputs (data/cao_*.json), "
            "not to the view_bspline schema; bsviz view needs 'coefficients' and 'degree_t'"
        )
    try:
        return _parse(raw, kind, src)
    except BsvizError as exc:
        raise BsvizError(f"{src}: {exc}") from None


def _parse(raw: dict, kind: str, src: str) -> ViewConfig:
    for key in ("class", "name", "degree_t"):
        if key not in raw:
            raise BsvizError(f"required key '{key}' is missing")
    clean, warnings = check_keys(raw, kind)
    warnings = [f"{src}: {w}" for w in warnings]
    degree = check_degree(clean["degree_t"])
    nbi = clean.get("nbi", 2 if kind == "surface" else 5)
    if kind == "surface":
        if nbi > lim.MAX_NBI["surface"]:
            raise BsvizError(f"key 'nbi' must be a whole number from 0 to 8, got {nbi}")
        return ViewConfig(
            kind=kind, name=clean["name"], degree=degree, knots=None, coefficients=None,
            samples=None, time_method="chord", nbi=nbi, knots_shown=False,
            control_points_shown=clean.get("control_points_shown", True), knot_offset=None,
            xticks=clean.get("xticks"), yticks=clean.get("yticks"), xlim=clean.get("xlim"),
            ylim=clean.get("ylim"), raw=raw, source=src, warnings=warnings,
            title=clean.get("title"), options=clean,
        )  # fmt: skip
    coefficients = samples = weights = None
    if kind == "curve":
        coefficients = point_rows(
            clean["coefficients"],
            "key 'coefficients'",
            "key 'coefficients': control point",
            dims=(2,),
        )
        if len(coefficients) > lim.MAX_POINTS:
            raise BsvizError(
                f"key 'coefficients' has {len(coefficients)} control points; the limit is "
                f"{lim.MAX_POINTS}"
            )
        if "weights" in clean:
            weights = weight_array(clean["weights"], (len(coefficients),))
    if kind == "curvefit":
        samples = point_rows(
            clean["samples"], "key 'samples'", "key 'samples': sample", dims=(2,), min_rows=2
        )
        if len(samples) > lim.MAX_POINTS:
            raise BsvizError(
                f"key 'samples' has {len(samples)} points; the limit is {lim.MAX_POINTS}"
            )
    n_control = _control_count(clean, kind, None if coefficients is None else len(coefficients))
    if kind == "curvefit":
        n_control = len(samples)
        if "knot_vector_t" in clean:
            warnings.append(
                f"{src}: key 'knot_vector_t' ignored for class curvefit: the knots are averaged "
                "from the samples (Hovey eq. 3.13)"
            )
    knots = None
    if "knot_vector_t" in clean and kind != "curvefit":
        try:
            knots = validate_knots(clean["knot_vector_t"], degree=degree, n_control=n_control)
        except BsvizError as exc:
            raise BsvizError(f"key 'knot_vector_t': {exc}") from None
    elif kind != "curvefit":
        if n_control is None:
            raise BsvizError("key 'knot_vector_t' is missing and so is 'ncp'; give either")
        if n_control > lim.MAX_KNOTS:
            raise BsvizError(f"key 'ncp' is {n_control}; the limit is {lim.MAX_KNOTS} here")
        knots = open_uniform_knots(degree, n_control)
        warnings.append(
            f"{src}: no 'knot_vector_t'; using the open uniform vector "
            f"{[float(k) if k % 1 else int(k) for k in knots]}"
        )
    if knots is not None:
        _check_work(kind, knots, degree, nbi)
    elif kind == "curvefit":
        _check_work(kind, np.arange(n_control + degree + 1, dtype=float), degree, nbi)
    return ViewConfig(
        kind=kind,
        name=clean["name"],
        degree=degree,
        knots=knots,
        coefficients=coefficients,
        samples=samples,
        time_method=clean.get("sample_time_method", "chord"),
        nbi=nbi,
        knots_shown=clean.get("knots_shown", True),
        control_points_shown=clean.get("control_points_shown", True),
        knot_offset=None,
        xticks=clean.get("xticks"),
        yticks=clean.get("yticks"),
        xlim=clean.get("xlim"),
        ylim=clean.get("ylim"),
        raw=raw,
        source=src,
        warnings=warnings,
        weights=weights,
        title=clean.get("title"),
        samples_shown=clean.get("samples_shown", True),
        xlabel=clean.get("xlabel", "x"),
        ylabel=clean.get("ylabel", "y"),
        options=clean,
    )


def surface_options(config: dict) -> dict:
    """The checked keys of a class ``surface`` dictionary (for :mod:`bsviz.figures.surfaces`)."""
    if not isinstance(config, dict):
        raise BsvizError("a surface configuration must be a JSON object {...}")
    if config.get("class") != "surface":
        raise BsvizError(f"class must be 'surface', got {_show(config.get('class'))}")
    clean, _ = check_keys(config, "surface")
    nbi = clean.get("nbi", 2)
    if nbi > lim.MAX_NBI["surface"]:
        raise BsvizError(f"key 'nbi' must be a whole number from 0 to 8, got {nbi}")
    return clean


def net_array(value, key: str = "coefficients") -> list[np.ndarray]:
    """The patches' nets of a surface's ``coefficients`` (one net or a list of nets)."""
    depth, v = 0, value
    while isinstance(v, list) and v:
        v, depth = v[0], depth + 1
    if depth == 3:
        nets = [value]
    elif depth == 4:
        nets = list(value)
    else:
        raise BsvizError(
            f"key '{key}' must be a net [t-rows][u-columns][x, y, z] (or a list of nets), got "
            f"{depth} levels of lists"
        )
    if len(nets) > lim.MAX_PATCHES:
        raise BsvizError(f"key '{key}' has {len(nets)} patches; the limit is {lim.MAX_PATCHES}")
    arrays = [point_grid(net, f"net of key '{key}'", 2) for net in nets]
    for P in arrays:
        if P.shape[-1] != 3:
            raise BsvizError(
                f"key '{key}': a surface's control points need 3 coordinates [x, y, z], got "
                f"{P.shape[-1]} (net of shape {P.shape})"
            )
    total = sum(P.shape[0] * P.shape[1] for P in arrays)
    if total > lim.MAX_NET_POINTS:
        raise BsvizError(
            f"key '{key}' has {total:,} control points; the limit is {lim.MAX_NET_POINTS:,} "
            "(a 50 × 50 net): use a smaller net"
        )
    return arrays


def read_config(path) -> ViewConfig:
    """Read and validate a ``view_bspline`` JSON file."""
    return parse_config(read_json(path), str(path))
