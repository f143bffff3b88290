"""The public API for one's own figure: ``bsviz.figure``, ``bsviz.render``, ``bsviz.curve_scene``.

The top of the house: it may use every layer. ``bsviz/__init__.py`` reaches it only lazily (its
module ``__getattr__``), so ``import bsviz`` stays the mathematics (numpy only); the first call
here imports :mod:`bsviz.render`, which also makes every description show inline in Jupyter.

    >>> import bsviz
    >>> grid = bsviz.figure("hovey-1.9")          # the description: numbers, no pixels yet
    >>> bsviz.render(grid, "grid.svg")            # or .png / .pdf
"""

from __future__ import annotations

from pathlib import Path

import bsviz.render  # noqa: F401  (registers the Jupyter PNG renderer)
from bsviz.errors import BsvizError
from bsviz.figures.curves import curve_scene
from bsviz.figures.description import Animation, Diagram, Graph, Panels, Scene, Table

Content = Graph | Diagram | Scene | Panels | Table | Animation

__all__ = ["curve_scene", "figure", "render"]


def figure(id: str) -> Content:
    """The description of the catalogue figure ``id`` (``bsviz list`` shows them all).

    An unknown id is a :class:`~bsviz.errors.BsvizError` that names the closest ids.
    """
    import difflib

    from bsviz.app.lessons import all_figures

    by_id = {spec.id: spec for spec in all_figures()}
    spec = by_id.get(id)
    if spec is None:
        close = difflib.get_close_matches(str(id), list(by_id), n=3, cutoff=0.6)
        hint = f"did you mean {', '.join(close)}? " if close else ""
        raise BsvizError(f"unknown figure id {id!r}: {hint}bsviz list shows every id")
    return spec.make()


def render(description, path: str | Path, format: str | None = None) -> Path:
    """Write ``description`` (from :func:`figure`, :func:`curve_scene` or a lesson) to ``path``.

    ``format`` is ``"png"``, ``"svg"`` or ``"pdf"``; by default the path's suffix says. Returns
    the path written (atomically: an error leaves no partial file).
    """
    from bsviz.render import render_file

    return render_file(description, path, format)
