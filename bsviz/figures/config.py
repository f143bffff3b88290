"""Reading figure inputs: JSON files in the schema of Hovey's ``view_bspline`` tool.

His users' files work unchanged. Every problem is a :class:`BsvizError` whose one-line message
names the file and the key or index at fault, and the fix.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from bsviz.errors import BsvizError
from bsviz.geometry.knots import check_degree, open_uniform_knots, validate_knots

CLASSES = ("basis", "curve", "curvefit", "surface")
KNOWN_KEYS = {
    "class", "name", "degree_t", "degree_u", "ncp", "knot_vector_t", "knot_vector_u",
    "knot_offset", "coefficients", "samples", "sample_time_method", "nbi", "knots_shown",
    "control_points_shown", "control_net_shown", "evaluation_points_shown",
    "surface_triangulation", "camera-elevation", "camera-azimuth", "xticks", "yticks", "zticks",
    "xlim", "ylim", "zlim", "serialize", "display", "dpi", "latex", "xlabel", "ylabel", "zlabel",
    "ncp_t", "ncp_u", "colors", "linewidth", "title",
}  # fmt: skip
REQUIRED = ("class", "name", "degree_t")
TIME_METHODS = ("chord", "centripetal", "uniform")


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


def read_json(path) -> dict:
    """Load a JSON object from ``path`` with one-line errors (line and column for bad JSON)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise BsvizError(f"{path}: no such file; check the path") from None
    except IsADirectoryError:
        raise BsvizError(f"{path} is a folder, not a JSON file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise BsvizError(
            f"{path}: cannot read it ({exc}); give a readable UTF-8 JSON file"
        ) from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise BsvizError(
            f"{path} is not valid JSON: {exc.msg} at line {exc.lineno}, column {exc.colno}"
        ) from None
    if not isinstance(data, dict):
        raise BsvizError(
            f"{path}: the top level must be a JSON object {{...}}, got {type(data).__name__}"
        )
    return data


def _numbers(value, key: str, src: str, shape_hint: str) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise BsvizError(f"{src}: key '{key}' must be {shape_hint} of numbers") from None
    if arr.size and not np.all(np.isfinite(arr)):
        idx = tuple(int(i) for i in np.argwhere(~np.isfinite(arr))[0])
        where = idx[0] if len(idx) == 1 else list(idx)
        raise BsvizError(f"{src}: key '{key}' has a non-finite value at index {where}")
    return arr


def _points(value, key: str, src: str) -> np.ndarray:
    arr = _numbers(value, key, src, "a list of [x, y] points")
    if arr.ndim != 2 or arr.shape[1] not in (2, 3) or arr.shape[0] == 0:
        raise BsvizError(
            f"{src}: key '{key}' must be a non-empty list of [x, y] or [x, y, z] points, "
            f"got shape {arr.shape}"
        )
    return arr


def _pair(value, key: str, src: str):
    if value is None:
        return None
    arr = _numbers(value, key, src, "a pair [low, high]")
    if arr.shape != (2,) or not arr[0] < arr[1]:
        raise BsvizError(f"{src}: key '{key}' must be [low, high] with low < high")
    return (float(arr[0]), float(arr[1]))


def _ticks(value, key: str, src: str):
    if value is None:
        return None
    arr = _numbers(value, key, src, "a list")
    if arr.ndim != 1:
        raise BsvizError(f"{src}: key '{key}' must be a flat list of numbers")
    return [float(v) for v in arr]


def _flag(raw: dict, key: str, default: bool) -> bool:
    value = raw.get(key, default)
    return bool(value)


def parse_config(raw: dict, source: str = "<config>") -> ViewConfig:
    """Validate one ``view_bspline`` dictionary; ``source`` names it in messages."""
    src = source
    for key in REQUIRED:
        if key not in raw:
            raise BsvizError(f"{src}: required key '{key}' is missing")
    kind = raw["class"]
    if kind not in CLASSES:
        raise BsvizError(f"{src}: unknown class {kind!r}; known classes: {', '.join(CLASSES)}")
    warnings = [f"{src}: unknown key '{k}' ignored" for k in raw if k not in KNOWN_KEYS]
    name = raw["name"]
    if not isinstance(name, str) or not name.strip() or "/" in name:
        raise BsvizError(f"{src}: key 'name' must be a non-empty file name without '/'")
    try:
        degree = check_degree(raw["degree_t"])
    except BsvizError as exc:
        raise BsvizError(f"{src}: key 'degree_t': {exc}") from None
    nbi = raw.get("nbi", 2)
    if isinstance(nbi, bool) or not isinstance(nbi, int) or not 0 <= nbi <= 10:
        raise BsvizError(f"{src}: key 'nbi' must be a whole number from 0 to 10, got {nbi!r}")

    coefficients = samples = None
    if kind == "curve":
        if "coefficients" not in raw:
            raise BsvizError(f"{src}: class 'curve' needs key 'coefficients' (control points)")
        coefficients = _points(raw["coefficients"], "coefficients", src)
    if kind == "curvefit":
        if "samples" not in raw:
            raise BsvizError(f"{src}: class 'curvefit' needs key 'samples' (points to fit)")
        samples = _points(raw["samples"], "samples", src)
    method = raw.get("sample_time_method", "chord")
    if method not in TIME_METHODS:
        raise BsvizError(
            f"{src}: key 'sample_time_method' is {method!r}; use one of {', '.join(TIME_METHODS)}"
        )

    n_control = None
    if coefficients is not None:
        n_control = len(coefficients)
    elif kind == "curvefit":
        n_control = len(samples)
    elif "ncp" in raw:
        n_control = raw["ncp"]
        if isinstance(n_control, bool) or not isinstance(n_control, int) or n_control < 1:
            raise BsvizError(f"{src}: key 'ncp' must be a whole number >= 1, got {n_control!r}")
    knots = None
    if "knot_vector_t" in raw:
        values = _numbers(raw["knot_vector_t"], "knot_vector_t", src, "a list")
        try:
            knots = validate_knots(values, degree=degree, n_control=n_control)
        except BsvizError as exc:
            raise BsvizError(f"{src}: key 'knot_vector_t': {exc}") from None
    elif kind != "curvefit":
        if n_control is None:
            raise BsvizError(f"{src}: key 'knot_vector_t' is missing and so is 'ncp'; give either")
        try:
            knots = open_uniform_knots(degree, n_control)
        except BsvizError as exc:
            raise BsvizError(f"{src}: {exc}") from None
        warnings.append(
            f"{src}: no 'knot_vector_t'; using the open uniform vector "
            f"{[float(k) if k % 1 else int(k) for k in knots]}"
        )
    offset = raw.get("knot_offset")
    if offset is not None and (
        isinstance(offset, bool) or not isinstance(offset, int | float) or not math.isfinite(offset)
    ):
        raise BsvizError(f"{src}: key 'knot_offset' must be a number")
    return ViewConfig(
        kind=kind,
        name=name,
        degree=degree,
        knots=knots,
        coefficients=coefficients,
        samples=samples,
        time_method=method,
        nbi=nbi,
        knots_shown=_flag(raw, "knots_shown", True),
        control_points_shown=_flag(raw, "control_points_shown", True),
        knot_offset=None if offset is None else float(offset),
        xticks=_ticks(raw.get("xticks"), "xticks", src),
        yticks=_ticks(raw.get("yticks"), "yticks", src),
        xlim=_pair(raw.get("xlim"), "xlim", src),
        ylim=_pair(raw.get("ylim"), "ylim", src),
        raw=raw,
        source=src,
        warnings=warnings,
    )


def read_config(path) -> ViewConfig:
    """Read and validate a ``view_bspline`` JSON file."""
    return parse_config(read_json(path), str(path))


def read_points_csv(path) -> np.ndarray:
    """Points from a CSV file: one ``x,y`` (or ``x,y,z``) row each, an optional header row."""
    path = Path(path)
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except FileNotFoundError:
        raise BsvizError(f"{path}: no such file; check the path") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise BsvizError(f"{path}: cannot read it ({exc})") from None
    rows = []
    for number, line in enumerate(lines, start=1):
        cells = [c.strip() for c in line.split(",")]
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        try:
            values = [float(c) for c in cells]
        except ValueError:
            if not rows and number == 1:  # a header row
                continue
            raise BsvizError(
                f"{path}, line {number}: {line.strip()!r} is not a row of numbers"
            ) from None
        if not all(math.isfinite(v) for v in values):
            raise BsvizError(f"{path}, line {number}: values must be finite numbers")
        if rows and len(values) != len(rows[0]):
            raise BsvizError(
                f"{path}, line {number}: {len(values)} values, but earlier rows have {len(rows[0])}"
            )
        rows.append(values)
    if not rows:
        raise BsvizError(f"{path}: no points found; write one 'x,y' row per point")
    arr = np.array(rows)
    if arr.shape[1] not in (2, 3):
        raise BsvizError(f"{path}: each row needs 2 or 3 numbers (x,y[,z]), got {arr.shape[1]}")
    return arr
