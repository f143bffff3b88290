"""A figure description in the current theme (:mod:`bsviz.figures.style`, issue #13).

Lessons and drawing helpers may hold a light-palette colour captured at import time
(``from bsviz.figures.style import CONTROL``); :func:`themed_content` returns the description
with every colour field translated by :func:`bsviz.figures.style.themed`, so the renderers (and
the SVG/PDF writer, which reads the description) draw the current theme's colours. In the light
theme the description itself is returned, untouched.
"""

from __future__ import annotations

import copy
import dataclasses

from bsviz.figures import style

#: Attributes caching drawn pixels on a description (an animation's frame images): not copied.
_PIXEL_CACHES = ("_images",)


def themed_content(content):
    """``content`` with its colours in the current theme (the same object in the light theme).

    The themed copy is kept on the original, so the PNG, the GIF and the SVG of one build share
    it (and an animation's frames are rendered once); a themed copy is returned as it is.
    """
    theme = style.THEME
    if theme == "light" or content is None:
        return content
    if getattr(content, "_bsviz_theme", None) == theme:
        return content
    kept = getattr(content, "_bsviz_themed", None)
    if kept is not None and kept[0] == theme:
        return kept[1]
    out = _themed(content)
    try:
        object.__setattr__(out, "_bsviz_theme", theme)
        object.__setattr__(content, "_bsviz_themed", (theme, out))
    except (AttributeError, TypeError):
        pass
    return out


def _themed(value):
    if isinstance(value, list):
        return [_themed(v) for v in value]
    if isinstance(value, tuple) and not hasattr(value, "_fields"):
        return tuple(_themed(v) for v in value)
    if not dataclasses.is_dataclass(value) or isinstance(value, type):
        return value
    if value.__dataclass_params__.frozen:  # Source, EditableCurve: no colours of their own
        return value
    out = copy.copy(value)
    for name in _PIXEL_CACHES + ("_bsviz_themed",):
        out.__dict__.pop(name, None)
    for f in dataclasses.fields(value):
        v = getattr(value, f.name)
        if f.name == "color":
            setattr(out, f.name, style.themed(v))
        elif f.name == "highlight" and isinstance(v, dict):
            setattr(out, f.name, {k: style.themed(c) for k, c in v.items()})
        elif isinstance(v, list | tuple) or dataclasses.is_dataclass(v):
            setattr(out, f.name, _themed(v))
    return out
