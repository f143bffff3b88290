"""Figures shown inline in Jupyter: the ``_repr_png_`` of every content type.

This layer does not draw, so it holds only a registry: :mod:`bsviz.render` registers the function
that turns a description into PNG bytes when it is imported (the first use of ``bsviz.figure``,
``bsviz.render`` or ``bsviz.curve_scene`` imports it). Until then ``_repr_png_`` returns None and
IPython falls back to the text form.
"""

from __future__ import annotations

from collections.abc import Callable

__all__ = ["ShowsInline", "png_bytes", "set_png_renderer"]

RENDERERS: list[Callable[[object], bytes]] = []


def set_png_renderer(render: Callable[[object], bytes]) -> None:
    """Register ``render(description) -> PNG bytes`` (called by :mod:`bsviz.render`)."""
    RENDERERS[:] = [render]


def png_bytes(content) -> bytes | None:
    """The PNG of ``content`` through the registered renderer, or None without one."""
    return RENDERERS[0](content) if RENDERERS else None


class ShowsInline:
    """Mixin of the content types: Jupyter shows them as their PNG."""

    def _repr_png_(self) -> bytes | None:
        return png_bytes(self)
