"""Which data files a figure reads, recorded as it reads them.

:func:`bsviz.figures.recipe.load_json` and :func:`~bsviz.figures.recipe.data_path` call
:func:`note`; :meth:`bsviz.figures.description.FigureSpec.make` runs the lesson's function inside
:func:`recording`, so the build cache (:mod:`bsviz.app.cache`) knows a figure's inputs without a
list declared by hand.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

__all__ = ["note", "recording"]

_ACTIVE: list[set[str]] = []


def note(name: str) -> None:
    """Record that ``data/<name>`` is being read (by every recording in progress)."""
    for reads in _ACTIVE:
        reads.add(name)


@contextmanager
def recording() -> Iterator[set[str]]:
    """Collect the names passed to :func:`note` while the ``with`` block runs."""
    reads: set[str] = set()
    _ACTIVE.append(reads)
    try:
        yield reads
    finally:
        _ACTIVE.remove(reads)
