"""Translations: every text a figure or the app shows, in the language asked or the document's.

gettext catalogues: ``bsviz/locale/<lang>/LC_MESSAGES/<domain>.po``, compiled to ``.mo`` next to
it by Babel (``make locale``; a test checks the two agree). A *domain* is a document key
(``cao``, ``hovey``, ``sederberg``: the lesson's titles, captions, labels and legends) or
``bsviz`` (the gallery's own strings). The msgids are English, so English needs no catalogue,
and adding a language is adding a ``.po`` file.

Which language a text is shown in: the one chosen (``bsviz build --lang fr``, :func:`choose`)
when its domain has a catalogue in it, else the document's own (:data:`DOCUMENT_LANGUAGE`: Cao's
notes are French), else English. So ``--lang en`` gives English Cao, and Hovey stays English
under ``--lang fr`` until a ``hovey.po`` exists. While a figure is described its language is
*active* (:func:`speaking`): numbers are formatted by Babel in it (the decimal comma in French,
:func:`number`) and its graphs' tick labels take its decimal sign. Both are context variables,
set and reset around each figure, so nothing leaks from one figure to the next in a worker.
"""

from __future__ import annotations

import gettext
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from functools import cache
from pathlib import Path

from bsviz.errors import BsvizError

__all__ = [
    "DOCUMENT_LANGUAGE",
    "LOCALE_DIR",
    "N_",
    "Texts",
    "active",
    "choose",
    "chosen",
    "decimal_sign",
    "has_catalogue",
    "language_of",
    "languages",
    "number",
    "speaking",
    "translate",
]

LOCALE_DIR = Path(__file__).resolve().parent.parent / "locale"
SOURCE_LANGUAGE = "en"  # the language of the msgids
DOCUMENT_LANGUAGE = {"cao": "fr"}  # a document's own language where it is not English

_chosen: ContextVar[str | None] = ContextVar("bsviz_language_chosen", default=None)
_active: ContextVar[str | None] = ContextVar("bsviz_language_active", default=None)


def N_(msgid: str) -> str:
    """Mark ``msgid`` for extraction without translating it now (titles and captions of
    ``@figure``, translated each time they are read)."""
    return msgid


@cache
def languages() -> tuple[str, ...]:
    """The languages there are catalogues for, English first."""
    found = sorted(p.name for p in LOCALE_DIR.glob("*") if (p / "LC_MESSAGES").is_dir())
    return (SOURCE_LANGUAGE, *[lang for lang in found if lang != SOURCE_LANGUAGE])


def has_catalogue(domain: str, lang: str) -> bool:
    """Whether ``domain`` can be shown in ``lang`` (English always can)."""
    return lang == SOURCE_LANGUAGE or (LOCALE_DIR / lang / "LC_MESSAGES" / f"{domain}.mo").exists()


def check_language(lang: str) -> str:
    """``lang`` if there is a catalogue for it, else a one-line :class:`BsvizError`."""
    if lang not in languages():
        raise BsvizError(f"unknown language '{lang}': choose one of {', '.join(languages())}")
    return lang


@contextmanager
def choose(lang: str | None) -> Iterator[None]:
    """Within the block, show every domain that has a catalogue in ``lang`` in ``lang``
    (None: each document in its own language)."""
    token = _chosen.set(check_language(lang) if lang else None)
    try:
        yield
    finally:
        _chosen.reset(token)


def chosen() -> str | None:
    """The language chosen by the user (``--lang``), or None."""
    return _chosen.get()


def language_of(domain: str) -> str:
    """The language the texts of ``domain`` are shown in now."""
    lang = _chosen.get()
    if lang is not None and has_catalogue(domain, lang):
        return lang
    return DOCUMENT_LANGUAGE.get(domain, SOURCE_LANGUAGE)


@contextmanager
def speaking(domain: str) -> Iterator[str]:
    """Make ``domain``'s language the active one while a figure of it is described."""
    lang = language_of(domain)
    token = _active.set(lang)
    try:
        yield lang
    finally:
        _active.reset(token)


def active() -> str:
    """The language numbers are formatted in: the active figure's, else the chosen, else
    English."""
    return _active.get() or _chosen.get() or SOURCE_LANGUAGE


@cache
def _catalogue(domain: str, lang: str) -> gettext.NullTranslations:
    if lang == SOURCE_LANGUAGE:
        return gettext.NullTranslations()
    return gettext.translation(domain, LOCALE_DIR, [lang], fallback=True)


def translate(msgid: str, domain: str) -> str:
    """``msgid`` in the language of ``domain`` (the msgid itself where no translation exists)."""
    if not msgid:
        return msgid
    return _catalogue(domain, language_of(domain)).gettext(msgid)


MINUS = "\u2212"  # the minus sign of typeset mathematics (Babel writes a hyphen, -0,387)


def number(value: float, digits: int = 3) -> str:
    """``value`` to ``digits`` significant digits (as ``%.3g``), with the active language's
    decimal sign (Babel: 0,127 in French, 0.127 in English) and a true minus sign (−0,387)."""
    from babel.numbers import format_decimal

    pattern = "@" + "#" * (digits - 1)
    return format_decimal(float(value), format=pattern, locale=active()).replace("-", MINUS)


def fixed(value: float, decimals: int = 2) -> str:
    """``value`` with exactly ``decimals`` decimals (as ``%.2f``) in the active language, and a
    true minus sign."""
    from babel.numbers import format_decimal

    pattern = "0." + "0" * decimals if decimals else "0"
    return format_decimal(float(value), format=pattern, locale=active()).replace("-", MINUS)


def decimal_sign() -> str:
    """The active language's decimal sign ("," in French): graphs' tick labels use it."""
    from babel.numbers import get_decimal_symbol

    return get_decimal_symbol(active())


class Texts:
    """A lesson's translator: ``_ = Texts("cao")``, then ``_("convex hull")`` in the lesson.

    ``_(msgid, **values)`` translates, then fills ``{name}`` fields: floats through
    :func:`number` (so ``{bound}`` prints 0,134 in French), everything else as ``str``.
    """

    def __init__(self, domain: str):
        self.domain = domain

    def __call__(self, msgid: str, **values) -> str:
        """``msgid`` translated, its ``{fields}`` filled from ``values``."""
        text = translate(msgid, self.domain)
        if not values:
            return text
        shown = {k: number(v) if isinstance(v, float) else v for k, v in values.items()}
        return text.format(**shown)
