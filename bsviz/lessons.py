"""Finding lessons and the figures they declare.

A lesson is a file ``lessons/<name>.py``; each figure in it is a small function decorated with
:func:`figure`. The files travel with the package: in a wheel they live in ``bsviz/_lessons``
(and the inputs in ``bsviz/_data``), in a source checkout in ``lessons/`` and ``data/``.
"""

from __future__ import annotations

import difflib
import fnmatch
import importlib.util
import json
import re
import sys
from functools import cache
from pathlib import Path

from bsviz.errors import BsvizError
from bsviz.figure import FigureSpec, Source

_PKG = Path(__file__).resolve().parent


def _resource_dir(installed: str, checkout: str) -> Path:
    inside = _PKG / installed
    return inside if inside.is_dir() else _PKG.parent / checkout


def lessons_dir() -> Path:
    """The folder holding the lesson files."""
    return _resource_dir("_lessons", "lessons")


def data_dir() -> Path:
    """The folder holding the documents' inputs (JSON in Hovey's schema, CSV)."""
    return _resource_dir("_data", "data")


def load_json(name: str):
    """Read ``data/<name>`` (a lesson's input file)."""
    path = data_dir() / name
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        raise BsvizError(f"data file {path} is missing; reinstall bsviz") from None


def figure(
    id: str, title: str, caption: str, source: Source, data: tuple[str, ...] = (), steps=None
):
    """Declare a figure: catalogue id, title, caption (what it teaches) and source.

    ``steps`` (optional) is a function returning a :class:`~bsviz.figure.Walk`: the figure's
    construction step by step, for ``bsviz walk``.
    """

    def mark(make):
        make.__bsviz_figure__ = FigureSpec(
            id=id,
            title=title,
            caption=caption,
            source=source,
            make=make,
            data_files=data,
            steps=steps,
        )
        return make

    return mark


def natural_key(figure_id: str):
    """Sort key that puts hovey-1.2 before hovey-1.10."""
    return [int(p) if p.isdigit() else p for p in re.split(r"(\d+)", figure_id)]


def load_lesson(path: Path) -> list[FigureSpec]:
    """Import one lesson file and return its figures in the order they are declared."""
    name = f"bsviz_lesson_{path.stem}"
    module = sys.modules.get(name)
    if module is None:
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    found = []
    for value in vars(module).values():
        spec = getattr(value, "__bsviz_figure__", None)
        if isinstance(spec, FigureSpec):
            spec.lesson = path.stem
            spec.lesson_path = str(path)
            found.append(spec)
    return sorted(found, key=lambda s: natural_key(s.id))


@cache
def all_figures() -> tuple[FigureSpec, ...]:
    """Every figure of every lesson, in document order."""
    figures: list[FigureSpec] = []
    for path in sorted(lessons_dir().glob("*.py")):
        if not path.name.startswith("_"):
            figures.extend(load_lesson(path))
    ids = [f.id for f in figures]
    dupes = {i for i in ids if ids.count(i) > 1}
    if dupes:
        raise RuntimeError(f"figure ids declared twice: {sorted(dupes)}")
    return tuple(sorted(figures, key=lambda s: natural_key(s.id)))


def select(patterns: list[str] | None, figures=None) -> list[FigureSpec]:
    """Figures named by ids or glob patterns (``hovey-1.*``); all when ``patterns`` is empty.

    An id or pattern that matches nothing is a user error that suggests close matches.
    """
    figures = list(all_figures() if figures is None else figures)
    if not patterns:
        return figures
    ids = [f.id for f in figures]
    chosen: list[str] = []
    for pattern in patterns:
        hits = [i for i in ids if fnmatch.fnmatchcase(i, pattern)]
        if not hits:
            close = difflib.get_close_matches(pattern, ids, n=3, cutoff=0.6)
            hint = f"did you mean {', '.join(close)}? " if close else ""
            raise BsvizError(
                f"unknown figure id '{pattern}': {hint}run 'bsviz list' to see all ids"
            )
        chosen.extend(h for h in hits if h not in chosen)
    by_id = {f.id: f for f in figures}
    return [by_id[i] for i in chosen]


def run_lesson_main(path: str) -> None:
    """``python lessons/<lesson>.py [--out DIR] [ID ...]``: build that lesson's figures."""
    import argparse

    from bsviz.build import build_cli

    parser = argparse.ArgumentParser(description=f"Build the figures of lesson {Path(path).stem}")
    parser.add_argument("ids", nargs="*", help="figure ids or patterns (default: all)")
    parser.add_argument("--out", default="out", help="output folder (default: out)")
    parser.add_argument("--jobs", type=int, default=1)
    args = parser.parse_args()
    figures = load_lesson(Path(path).resolve())
    raise SystemExit(build_cli(args.ids, args.out, args.jobs, figures=figures))
