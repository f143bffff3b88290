"""The captions' TeX-ish notation, drawn as MathML in the gallery and as Unicode elsewhere."""

import html.parser
import re

import pytest

from bsviz.app.lessons import all_figures
from bsviz.figures.notation import parse, plain_text, to_mathml, to_unicode

RAW = re.compile(r"(?<![A-Za-z])[A-Za-z\u0300-\u036f)]+[_^][{(\w]")  # N_i, B_{, )^(2


class Visible(html.parser.HTMLParser):
    """The text a reader sees: character data, not attributes."""

    def __init__(self):
        super().__init__()
        self.text = []

    def handle_data(self, data):
        self.text.append(data)


def visible(markup: str) -> str:
    parser = Visible()
    parser.feed(markup)
    return "".join(parser.text)


@pytest.mark.parametrize(
    ("source", "unicode"),
    [
        ("N_i^{p−1}", "Nᵢᵖ⁻¹"),
        ("B_{0,3}(0) = 1", "B₀,₃(0) = 1"),
        ("t_0…t_12", "t₀…t₁₂"),
        ("t_5.", "t₅."),
        ("(1−t)^(2−i)", "(1−t)²⁻ⁱ"),
        ("C^{p−r}, C^0", "Cᵖ⁻ʳ, C⁰"),
        ("P_ij", "Pᵢⱼ"),
        ("f(t_{i−1}*)", "f(tᵢ₋₁*)"),
        ("N̆_0", "N̆₀"),
        ("S_f", "S_f"),  # no Unicode subscript f: the mark stays, without braces
        ("view_bspline and step_of", "view_bspline and step_of"),  # words, not terms
        ("P₀ and 2¹", "P₀ and 2¹"),
    ],
)
def test_unicode_form(source, unicode):
    assert to_unicode(source) == unicode


def test_mathml_structure():
    assert to_mathml("N_i^{p−1}") == (
        '<math aria-label="Nᵢᵖ⁻¹"><msubsup><mi>N</mi><mi>i</mi><mrow><mi>p</mi>'
        '<mo lspace="0" rspace="0">−</mo><mn>1</mn></mrow></msubsup></math>'
    )
    assert "<msub><mi>B</mi><mrow><mn>0</mn>" in to_mathml("B_{0,3}")
    assert "<msup><mi>h</mi><mn>1.5</mn></msup>" in to_mathml("like h^1.5:")
    assert to_mathml("a < b & view_bspline") == "a &lt; b &amp; view_bspline"
    assert parse("x T_{i+1}) y") == ["x ", ("T", "i+1", None), ") y"]


def test_search_text_holds_both_forms():
    assert plain_text("B_{0,3}") == "b₀,₃ b_{0,3}"


@pytest.mark.parametrize("spec", all_figures(), ids=lambda s: s.id)
def test_every_title_and_caption_reads_without_raw_notation(spec):
    for text in (spec.title, spec.caption):
        shown = visible(to_mathml(text))
        assert not RAW.search(shown), shown
        assert "_{" not in shown and "^{" not in shown
        unicode = to_unicode(text)
        assert "_{" not in unicode and "^{" not in unicode, unicode
        # nothing is lost: the plain parts of the text survive in order
        for part in parse(text):
            if isinstance(part, str):
                assert part in shown
