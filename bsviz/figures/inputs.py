"""Reading input files with one-line errors: a JSON object (a ``view`` file, a lesson's input)
and points from a CSV file (Hovey's sample points, a teacher's own)."""

from __future__ import annotations

import json
import math

import numpy as np

from bsviz.errors import BsvizError
from bsviz.figures.limits import MAX_NESTING
from bsviz.files import MAX_INPUT_BYTES, printable, read_input
from bsviz.geometry.checks import MAX_COORDINATE

MAX_CSV_POINTS = 100_000  #: rows of a CSV file of points


def read_points_csv(path) -> np.ndarray:
    """Points from a CSV file: one ``x,y`` (or ``x,y,z``) row each, an optional header row.

    A regular file of at most 4 MB and :data:`MAX_CSV_POINTS` rows, values as in
    :func:`bsviz.geometry.checks.point_rows`.
    """
    shown = printable(path)
    data = read_input(path, MAX_INPUT_BYTES, "CSV file")
    try:
        lines = data.decode("utf-8-sig").splitlines()
    except UnicodeDecodeError as exc:
        raise BsvizError(f"{shown}: not UTF-8 text (byte {exc.start})") from None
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
                f"{shown}, line {number}: {printable(line.strip(), 60)!r} is not a row of numbers"
            ) from None
        if not all(math.isfinite(v) and abs(v) <= MAX_COORDINATE for v in values):
            raise BsvizError(
                f"{shown}, line {number}: values must be finite numbers within ±{MAX_COORDINATE:g}"
            )
        if rows and len(values) != len(rows[0]):
            raise BsvizError(
                f"{shown}, line {number}: {len(values)} values, but earlier rows have "
                f"{len(rows[0])}"
            )
        rows.append(values)
        if len(rows) > MAX_CSV_POINTS:
            raise BsvizError(f"{shown}: more than {MAX_CSV_POINTS:,} points; give fewer rows")
    if not rows:
        raise BsvizError(f"{shown}: no points found; write one 'x,y' row per point")
    arr = np.array(rows)
    if arr.shape[1] not in (2, 3):
        raise BsvizError(f"{shown}: each row needs 2 or 3 numbers (x,y[,z]), got {arr.shape[1]}")
    return arr


def _depth_ok(data, src: str) -> None:
    stack = [(data, 1)]
    while stack:
        value, depth = stack.pop()
        if depth > MAX_NESTING:
            raise BsvizError(
                f"{src}: lists or objects nested more than {MAX_NESTING} levels deep; a "
                "view_bspline file needs at most 5"
            )
        if isinstance(value, list):
            stack.extend((v, depth + 1) for v in value)
        elif isinstance(value, dict):
            stack.extend((v, depth + 1) for v in value.values())


def read_json(path) -> dict:
    """Load a JSON object from ``path`` with one-line errors (line and column for bad JSON).

    A regular file of at most 4 MB (:func:`bsviz.files.read_input`), nested at most
    :data:`MAX_NESTING` levels.
    """
    shown = printable(path)
    data_bytes = read_input(path, MAX_INPUT_BYTES, "JSON file")
    try:
        text = data_bytes.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise BsvizError(
            f"{shown}: not UTF-8 text (byte {exc.start}); give a UTF-8 JSON file"
        ) from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise BsvizError(
            f"{shown} is not valid JSON: {exc.msg} at line {exc.lineno}, column {exc.colno}"
        ) from None
    except RecursionError:
        raise BsvizError(
            f"{shown}: lists or objects nested too deeply; a view_bspline file needs at most 5 "
            "levels"
        ) from None
    except ValueError as exc:  # e.g. an integer literal of more than 4300 digits
        raise BsvizError(f"{shown} is not valid JSON: {printable(exc, 80)}") from None
    if not isinstance(data, dict):
        raise BsvizError(
            f"{shown}: the top level must be a JSON object {{...}}, got {type(data).__name__}"
        )
    _depth_ok(data, shown)
    return data
