"""One cache of parsed mathtext for the whole process, instead of one per matplotlib renderer.

matplotlib keeps the last 50 parsed math strings per :class:`matplotlib.mathtext.MathTextParser`,
and every figure's Agg renderer has its own parser, so a label such as ``$N_{0,3}$`` is parsed
again in every graph that shows it (pyparsing: ≈7 ms a string here). Measured on the 73 graphs,
tables and plane scenes of one process: 606 parses asked for, 302 done, 179 distinct. With
:func:`share_parses` a string is parsed once per process for each (output type, dpi, font,
antialiasing, hinting) — the key matplotlib's own cache uses, less the parser — so the result,
which the renderers only read, is the one matplotlib would have computed: same pixels.
"""

from __future__ import annotations

import functools

#: Parsed strings kept (the oldest go first); a build needs a few hundred.
SIZE = 4096


def share_parses() -> None:
    """Replace matplotlib's per-parser cache by one cache shared by every parser (once)."""
    from matplotlib import mathtext

    cls = mathtext.MathTextParser
    current = cls.__dict__.get("_parse_cached")
    if getattr(current, "_bsviz_shared", False):
        return
    parse = getattr(current, "__wrapped__", None)  # matplotlib's uncached method
    if parse is None:  # not the matplotlib this was written for: leave it as it is
        return

    @functools.lru_cache(SIZE)
    def shared(output_type, s, dpi, prop, antialiased, load_glyph_flags, parser):
        return parse(parser.value, s, dpi, prop, antialiased, load_glyph_flags)

    def parse_cached(self, s, dpi, prop, antialiased, load_glyph_flags):
        return shared(
            self._output_type, s, dpi, prop, antialiased, load_glyph_flags, _Ignored(self)
        )

    parse_cached.__wrapped__ = parse
    parse_cached._bsviz_shared = True
    parse_cached.cache_info = shared.cache_info
    cls._parse_cached = parse_cached


class _Ignored:
    """The parser, passed through the cache without being part of its key."""

    __slots__ = ("value",)

    def __init__(self, value):
        self.value = value

    def __hash__(self) -> int:
        return 0

    def __eq__(self, other) -> bool:
        return isinstance(other, _Ignored)
