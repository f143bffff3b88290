"""The TeX-ish notation of titles, captions and narrations, made readable.

Lessons write subscripts and superscripts as in TeX: ``N_i^{p−1}``, ``B_{0,3}``, ``t_i``,
``C^0``, ``(1−t)^(2−i)``, ``h^1.5``. :func:`to_mathml` turns a text into HTML in which each such
term is a MathML element (Chromium draws MathML natively: no script, no network);
:func:`to_unicode` turns it into plain text with Unicode sub- and superscripts, for places that
cannot hold markup (a page's ``<title>``, a search index, a terminal).

What counts as a term: a *base* (one letter, with any combining marks, that does not continue a
word, or a closing parenthesis or a digit) followed by ``_`` and/or ``^`` and an *operand*: a braced
group ``{…}``, a parenthesised group ``(…)`` (the parentheses are dropped, the raised position
groups it), a number (``1.5``) or a run of letters (``P_ij`` is ``P_{ij}``). ``view_bspline`` or
``step_of`` are words, not terms, and stay as they are.
"""

from __future__ import annotations

import html
import re
import unicodedata

__all__ = ["parse", "plain_text", "to_mathml", "to_unicode"]

SUB = dict(
    zip(
        "0123456789+−-=()aehijklmnoprstuvxβγρφχ",
        "₀₁₂₃₄₅₆₇₈₉₊₋₋₌₍₎ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓᵦᵧᵨᵩᵪ",
        strict=True,
    )
)
SUP = dict(
    zip(
        "0123456789+−-=()abcdefghijklmnoprstuvwxyzABDEGHIJKLMNOPRTUVWβγδθφχ",
        "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁻⁼⁽⁾ᵃᵇᶜᵈᵉᶠᵍʰⁱʲᵏˡᵐⁿᵒᵖʳˢᵗᵘᵛʷˣʸᶻᴬᴮᴰᴱᴳᴴᴵᴶᴷᴸᴹᴺᴼᴾᴿᵀᵁⱽᵂᵝᵞᵟᶿᵠᵡ",
        strict=True,
    )
)
SUP[" "] = " "
SUB[" "] = " "
SUP["*"] = "*"
SUB[","] = ","  # no subscript comma exists; a plain one reads well between subscripts
SUP[","] = ","
SUB["."] = "."
SUP["."] = "·"


def _is_letter(ch: str) -> bool:
    return ch.isalpha()


def _is_mark(ch: str) -> bool:
    return unicodedata.category(ch).startswith("M")


def _operand(text: str, i: int) -> tuple[str, int] | None:
    """The operand starting at ``text[i]`` and the index after it, or None."""
    if i >= len(text):
        return None
    ch = text[i]
    if ch in "{(":
        close = "}" if ch == "{" else ")"
        depth = 0
        for j in range(i, len(text)):
            if text[j] == ch:
                depth += 1
            elif text[j] == close:
                depth -= 1
                if depth == 0:
                    return text[i + 1 : j], j + 1
        return None
    number = re.match(r"[0-9]+(?:\.[0-9]+)?", text[i:])
    if number:
        return number.group(), i + number.end()
    if _is_letter(ch) or ch in "∞*":
        j = i + 1  # a run of letters: P_ij is P_{ij}
        while j < len(text) and (_is_mark(text[j]) or (_is_letter(ch) and _is_letter(text[j]))):
            j += 1
        return text[i:j], j
    return None


def _base_start(text: str, end: int) -> int | None:
    """Where the base ending just before ``end`` starts, or None when there is no base."""
    j = end
    while j > 0 and _is_mark(text[j - 1]):
        j -= 1
    if j == 0:
        return None
    ch = text[j - 1]
    if ch == ")" or ch == "'":
        return j - 1
    if ch.isdigit():
        k = j - 1
        while k > 0 and text[k - 1].isdigit():
            k -= 1
        return k if k == 0 or not _is_letter(text[k - 1]) else None
    if _is_letter(ch):
        start = j - 1
        if start > 0 and (_is_letter(text[start - 1]) or text[start - 1] in "_\\"):
            return None  # a word such as view_bspline
        return start
    return None


def parse(text: str) -> list:
    """Split ``text`` into plain strings and ``(base, sub, sup)`` terms (sub/sup may be None)."""
    parts: list = []
    plain_from = 0
    i = 0
    while i < len(text):
        if text[i] in "_^":
            start = _base_start(text, i)
            sub = sup = None
            j = i
            ok = start is not None and start >= plain_from
            while ok and j < len(text) and text[j] in "_^":
                got = _operand(text, j + 1)
                if got is None or (text[j] == "_" and sub is not None):
                    break
                if text[j] == "^" and sup is not None:
                    break
                if text[j] == "_":
                    sub = got[0]
                else:
                    sup = got[0]
                j = got[1]
            if ok and (sub is not None or sup is not None):
                if start > plain_from:
                    parts.append(text[plain_from:start])
                parts.append((text[start:i], sub, sup))
                i = plain_from = j
                continue
        i += 1
    if plain_from < len(text):
        parts.append(text[plain_from:])
    return parts


def _script(text: str, table: dict[str, str], mark: str) -> str:
    """``text`` in Unicode sub/superscript, or ``mark`` + the text where a character has none."""
    inner = to_unicode(text)
    if all(ch in table for ch in inner):
        return "".join(table[ch] for ch in inner)
    return mark + (inner if len(inner) == 1 else f"({inner})")


def to_unicode(text: str) -> str:
    """``text`` with each term in Unicode sub/superscripts: ``N_i^{p−1}`` → ``Nᵢᵖ⁻¹``.

    A character with no Unicode sub/superscript form (``S_f``) keeps the mark: ``S_f``.
    """
    out = []
    for part in parse(text):
        if isinstance(part, str):
            out.append(part)
            continue
        base, sub, sup = part
        out.append(base)
        if sub is not None:
            out.append(_script(sub, SUB, "_"))
        if sup is not None:
            out.append(_script(sup, SUP, "^"))
    return "".join(out)


_TOKEN = re.compile(r"\s+|[0-9]+(?:\.[0-9]+)?|[^\W\d_][\u0300-\u036f]*|.", re.UNICODE)


def _mrow(text: str, script: bool = False) -> str:
    """MathML for a short operand or base: numbers ``mn``, letters ``mi``, the rest ``mo``
    (without operator spacing in a script, as TeX sets them)."""
    parts = parse(text)
    if len(parts) != 1 or not isinstance(parts[0], str):
        inner = (_term(p) if not isinstance(p, str) else _mrow(p, script) for p in parts)
        return "<mrow>" + "".join(inner) + "</mrow>"
    items = []
    for token in _TOKEN.findall(text):
        if token.isspace():
            continue
        e = html.escape(token)
        if token[0].isdigit():
            items.append(f"<mn>{e}</mn>")
        elif token[0].isalpha() or token == "∞":
            items.append(f"<mi>{e}</mi>")
        else:
            items.append(f'<mo lspace="0" rspace="0">{e}</mo>' if script else f"<mo>{e}</mo>")
    if len(items) == 1:
        return items[0]
    return "<mrow>" + "".join(items) + "</mrow>"


def _term(part: tuple) -> str:
    base, sub, sup = part
    b = _mrow(base)
    if sub is not None and sup is not None:
        return f"<msubsup>{b}{_mrow(sub, True)}{_mrow(sup, True)}</msubsup>"
    if sub is not None:
        return f"<msub>{b}{_mrow(sub, True)}</msub>"
    return f"<msup>{b}{_mrow(sup, True)}</msup>"


def to_mathml(text: str) -> str:
    """``text`` as HTML (escaped) with each term an inline ``<math>`` element.

    Each ``<math>`` carries the Unicode form as ``aria-label``, so screen readers and
    copy-paste get readable text.
    """
    out = []
    for part in parse(text):
        if isinstance(part, str):
            out.append(html.escape(part))
        else:
            label = html.escape(to_unicode("".join(_source(part))))
            out.append(f'<math aria-label="{label}">{_term(part)}</math>')
    return "".join(out)


def _source(part: tuple) -> list[str]:
    base, sub, sup = part
    out = [base]
    if sub is not None:
        out.append("_{" + sub + "}")
    if sup is not None:
        out.append("^{" + sup + "}")
    return out


def plain_text(text: str) -> str:
    """The words of ``text`` for a search index: its Unicode form and its source, lowercase."""
    unicode = to_unicode(text)
    return (unicode if unicode == text else f"{unicode} {text}").lower()
