"""Declaring a figure in a lesson, and the files a lesson reads.

A lesson is a file ``lessons/<name>.py``; each figure in it is a small function decorated with
:func:`figure`. The files travel with the package: in a wheel they live in ``bsviz/_lessons``
(and the inputs in ``bsviz/_data``), in a source checkout in ``lessons/`` and ``data/``.
"""

from __future__ import annotations

import json
from pathlib import Path

from bsviz.errors import BsvizError
from bsviz.figures.description import FigureSpec, Source

__all__ = ["data_dir", "figure", "lessons_dir", "load_json"]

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

    ``steps`` (optional) is a function returning a :class:`~bsviz.figures.description.Walk`: the
    figure's
    construction step by step, for ``bsviz walk``.
    """

    def mark(make):
        def described():
            # labels are placed where the figure is described, once; the renderer draws them
            from bsviz.figures.layout import prepare_content

            return prepare_content(make())

        described.__name__ = getattr(make, "__name__", "make")
        described.__doc__ = make.__doc__
        described.__wrapped__ = make
        make.__bsviz_figure__ = FigureSpec(
            id=id,
            title=title,
            caption=caption,
            source=source,
            make=described,
            data_files=data,
            steps=steps,
        )
        return make

    return mark
