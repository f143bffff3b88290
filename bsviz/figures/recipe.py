"""Declaring a figure in a lesson, and the files a lesson reads.

A lesson is a file ``lessons/<name>.py``; each figure in it is a small function decorated with
:func:`figure`. The files travel with the package: in a wheel they live in ``bsviz/_lessons``
(and the inputs in ``bsviz/_data``), in a source checkout in ``lessons/`` and ``data/``.
"""

from __future__ import annotations

import functools
import json
from collections.abc import Callable
from pathlib import Path

from bsviz.errors import BsvizError
from bsviz.figures.description import FigureSpec, Source, Walk
from bsviz.figures.placement import prepare_content
from bsviz.figures.reads import note

__all__ = ["data_dir", "data_path", "figure", "lessons_dir", "load_json"]

_PKG = Path(__file__).resolve().parent.parent


def _resource_dir(installed: str, checkout: str) -> Path:
    inside = _PKG / installed
    return inside if inside.is_dir() else _PKG.parent / checkout


def lessons_dir() -> Path:
    """The folder holding the lesson files."""
    return _resource_dir("_lessons", "lessons")


def data_dir() -> Path:
    """The folder holding the documents' inputs (JSON in Hovey's schema, CSV)."""
    return _resource_dir("_data", "data")


def data_path(name: str) -> Path:
    """The path of ``data/<name>``, recorded as one of the running figure's inputs."""
    note(name)
    return data_dir() / name


def load_json(name: str):
    """Read ``data/<name>`` (a lesson's input file), recorded as the running figure's input."""
    path = data_path(name)
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        raise BsvizError(f"data file {path} is missing; reinstall bsviz") from None


def figure(title: str, caption: str, source: Source, steps: Callable[[], Walk] | None = None):
    """Declare a figure: title, caption (what it teaches) and source; its id is the source's.

    The decorated function returns the figure's content, or a
    :class:`~bsviz.figures.sketch.Sketch` whose construction steps become the figure's walk
    (``bsviz walk``) as well. ``steps`` (optional) gives another walk instead. The data files
    the function reads are recorded when it runs (:mod:`bsviz.figures.reads`).
    """

    def mark(draw):
        @functools.wraps(draw)
        def described():
            # labels are placed where the figure is described, once; the renderer draws them
            result = draw()
            is_sketch = hasattr(result, "walk") and hasattr(result, "scene")
            return result if is_sketch else prepare_content(result)  # a sketch places its own

        draw.__bsviz_figure__ = FigureSpec(
            title=title, caption=caption, source=source, draw=described, walk=steps
        )
        return draw

    return mark
