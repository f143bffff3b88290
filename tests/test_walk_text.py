"""The texts of a walk: the terminal narration of ``bsviz walk`` (lines never end on a lone
short word) and the titles of graph frames (terms without Unicode subscripts in mathtext)."""

import os
import re
import subprocess
import sys

import pytest

from bsviz.app.lessons import select
from bsviz.app.walk import (
    GLUED,
    INEQUALITIES,
    RELATIONS,
    frame,
    math_title,
    walk_of,
    wrap_narration,
)
from bsviz.figures import i18n
from bsviz.figures.description import Graph, Panels, Scene, Table, View2D
from bsviz.figures.walks import visible_texts

CAO_WALKS = ["cao-1", "cao-2", "cao-11", "cao-12", "cao-13", "cao-14"]
BOX = "│"


def orphans(lines, width):
    """The faults of terminal lines: too wide, ending with a word of one or two characters,
    or a last line of one word under a fifth of the width."""
    faults = [line for line in lines if len(line) > width]
    faults += [line for line in lines[:-1] if len(line.split(" ")[-1]) <= 2]
    if len(lines) > 1 and " " not in lines[-1] and len(lines[-1]) < width / 5:
        faults.append(lines[-1])
    return faults


def narrations():
    with i18n.choose(None):
        for spec in select(["cao-*", "sederberg-5.6", "hovey-1.9"]):
            if spec.steps is not None:
                yield from walk_of(spec).narration


@pytest.mark.parametrize("width", range(36, 121, 3))
def test_narration_lines_keep_short_words_with_their_neighbours(width):
    for text in narrations():
        lines = wrap_narration(text, width)
        assert " ".join(lines) == " ".join(w for w in text.split(" ") if w), "no word lost"
        assert not orphans(lines, width), (width, lines)


def test_a_one_letter_word_and_a_coordinate_stay_together():
    nb = "\u00a0"  # the French narration's no-break spaces: before « : » and « ; », in (x ; y)
    text = (
        f"Niveau 8{nb}: 2 points, chacun à t = 2/5 le long de son segment{nb}; "
        f"P₀⁸ = (4,19{nb};{nb}2,4)"
    )
    for width in range(20, 80):
        lines = wrap_narration(text, width)
        assert not [line for line in lines if line.endswith((" à", " t", " =", " de", " le"))]
        assert any(line.endswith(f"(4,19{nb};{nb}2,4)") for line in lines)
    # « t » goes with « à », « = » with its value, « son » with « segment », the last line
    # takes its name
    assert wrap_narration(text, 28)[1] == "à t = 2/5 le long"
    assert wrap_narration(text, 79)[-1] == f"P₀⁸ = (4,19{nb};{nb}2,4)"  # not « 2,4) » alone


@pytest.mark.render
def test_bsviz_walk_prints_no_orphaned_line(tmp_path):
    """At 80 columns rich's own wrapping left « 1,2) » alone under step 1 of cao-2."""
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    env["COLUMNS"] = "80"
    out = subprocess.run(
        [sys.executable, "-m", "bsviz.app.cli", "walk", "cao-2", "--out", str(tmp_path)],
        capture_output=True, text=True, timeout=300, env=env,
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    panels, lines = [], []
    for row in out.stdout.splitlines():
        if row.startswith(BOX):
            lines.append(row.strip(BOX).strip())
        elif row.startswith("╰"):
            panels.append(lines)
            lines = []
    assert len(panels) == 9
    for lines in panels:
        assert not orphans(lines, 76), lines


def test_graph_titles_set_terms_without_unicode_subscripts_in_mathtext():
    assert math_title("‖f − S_f‖∞ = 0,0226") == "‖f − $S_{f}$‖∞ = 0,0226"
    assert math_title("S_f′(0) = −6,1 ; Bᵢ,₃ B_{i,3}") == "$S_{f}'$(0) = −6,1 ; Bᵢ,₃ Bᵢ,₃"
    assert math_title("f″ costs $5") == r"f″ costs \$5"


@pytest.mark.parametrize("figure_id", ["cao-11", "cao-13", "cao-14"])
def test_no_raw_s_f_in_the_titles_of_cao_graph_walks(figure_id):
    (spec,) = select([figure_id])
    walk = walk_of(spec)
    for s in range(1, walk.count + 1):
        title = frame(walk, s).title
        assert isinstance(frame(walk, s), Graph)
        assert "S_f" in walk.narration[s - 1] or figure_id != "cao-11"
        outside = re.sub(r"\$[^$]*\$", "", title)
        assert "S_f" not in outside and "_" not in outside, title
        assert title.count("$") % 2 == 0
        lines = title.split("\n")  # broken here, in the lines the renderer keeps
        assert len(lines) > 1 and not orphans(lines, 82), lines  # 82: wrap_title at 10 in


def test_cao_14_frames_are_titled_by_what_the_step_adds():
    """cao-14's frame titles were its whole narration, five lines over the graph; now two at
    most: n, h, the error and the text's bound's factor, the slopes so far; the narration keeps
    the rest (both errors, the valid bound, the fall from the previous h)."""
    (spec,) = select(["cao-14"])
    walk = walk_of(spec)
    assert walk.titles is not None and len(walk.titles) == walk.count == 6
    for s in range(1, walk.count + 1):
        lines = frame(walk, s).title.split("\n")
        assert len(lines) <= 2, lines
        assert len(walk.titles[s - 1]) < len(walk.narration[s - 1])
    assert "1,99" in walk.titles[-1] and "1,00" in walk.titles[-1]  # FIG. 14's slopes


def test_no_break_inside_a_parenthesis_or_after_an_equals_sign():
    """hovey-3.1 step 3's title broke inside « (5/17 + 9/17 + 14/17)/3 » and after « = »."""
    text = (
        "Averaged knots (eq. 3.13): T₄ = (5/17 + 9/17 + 14/17)/3 = 28/51, so T = {0×4, 28/51, 1×4}"
    )
    for width in range(30, 90):
        lines = wrap_narration(text, width)
        assert " ".join(lines) == text
        for line in lines:
            assert line.count("(") == line.count(")"), (width, lines)
            assert line.count("{") == line.count("}"), (width, lines)
            assert not line.endswith("="), (width, lines)
    # a parenthesis wider than the line still breaks, rather than overflow
    long = "see (" + " ".join(["word"] * 30) + ")"
    assert max(len(line) for line in wrap_narration(long, 40)) <= 40


# an ASCII apostrophe inside or after a word (element's, B-spline's), or opening a quote, and
# any ASCII double quote: typography wants ’ and “ ”; inside mathtext ($f'$) it is a prime
ASCII_QUOTE = re.compile(r"[^\W\d_]'[^\W\d_]|(?<![^\W\d_])'|\"")


def test_walk_texts_use_typographic_apostrophes_and_quotes():
    """Every walk's narration, frame titles and drawn texts, in its document's language:
    hovey-2.4 wrote "that element's Bézier points" and "the B-spline's own point"."""
    wrong = []
    with i18n.choose(None):
        for spec in select(["*"]):
            if spec.steps is None:
                continue
            w = walk_of(spec)
            texts = [*w.narration, *(w.titles or [])]
            for s in range(1, w.count + 1):
                texts += [t for t in visible_texts(frame(w, s)) if isinstance(t, str)]
            for text in texts:
                if ASCII_QUOTE.search(re.sub(r"\$[^$]*\$", "", text)):
                    wrong.append((spec.id, text))
    assert not wrong, wrong
    assert ASCII_QUOTE.search("that element's") and ASCII_QUOTE.search('a "circle"')
    assert not ASCII_QUOTE.search("that element’s, a “circle”, 2′")


def test_figure_titles_and_captions_use_typographic_quotes():
    """Every figure, in its document's language: « Hovey’s strict eq. 1.6 », « Fig. 1.12’s
    N_0 », « a quadratic “circle” », « Chaikin’s algorithm » (they read Hovey's, 1.12's,
    'circle', Chaikin's); mathtext ($f'$) aside."""
    wrong = []
    for spec in select(["*"]):
        for text in (spec.title, spec.caption):
            if ASCII_QUOTE.search(re.sub(r"\$[^$]*\$", "", text or "")):
                wrong.append((spec.id, text))
    assert not wrong, wrong


S_F_FORMS = re.compile(r"S[_{}$\\\u0300-\u036f]*[fƒ𝑓]")  # S_f, $S_f$, S_{f}, Sƒ, S𝑓, S + marks


@pytest.mark.parametrize("lang", ["fr", "en"])
def test_the_terminal_writes_s_f_as_the_walk_list_does(lang, capsys, monkeypatch):
    """Unicode has no subscript f, so plain text keeps Cao's S_f (TeX's own notation, which a
    student reads as S sub f) in the narration of ``bsviz walk`` and in ``bsviz walk --list``
    alike: never ``$S_f$``, ``S_{f}``, a look-alike (ƒ, 𝑓) or a combining mark; the PNG titles
    set it in mathtext (the test above)."""
    from bsviz.app.cli import list_walkthroughs
    from bsviz.figures.notation import to_unicode

    monkeypatch.setenv("COLUMNS", "200")
    with i18n.choose(lang):
        list_walkthroughs()
        listed = [row for row in capsys.readouterr().out.splitlines() if "│ cao-" in row]
        texts = [to_unicode(t) for spec in select(["cao-11", "cao-13", "cao-14"])
                 for t in walk_of(spec).narration]  # fmt: skip
    assert len(listed) == 6
    for text in [*listed, *texts]:
        assert set(S_F_FORMS.findall(text)) <= {"S_f"} and "$" not in text, text
    assert sum("S_f" in row for row in listed) == 4  # cao-11 to 14
    assert all("S_f" in text for text in texts[:4])  # each step of cao-11


def frame_titles():
    """(id, step, frame) of every walk's frames, in each document's language."""
    with i18n.choose(None):
        for spec in select(["*"]):
            if spec.steps is not None:
                w = walk_of(spec)
                for s in range(1, w.count + 1):
                    f = frame(w, s)
                    yield spec.id, s, f.scenes[0] if isinstance(f, Panels) else f


def test_frame_title_lines_never_start_with_a_relation_nor_end_with_an_article():
    """hovey-2.6 began a line with « = (1, 1/2) », hovey-2.4's step 6 with « = C(0.9) », cao-11
    with « ≤ (k+1)h²‖f″‖∞/24 », sederberg-5.12 with « … P(4,4,4) »; hovey-1.17 ended one on
    « its » and sederberg-5.12 on « the »."""
    from bsviz.figures import style

    wrong = []
    for figure_id, s, f in frame_titles():
        lines = f.title.split("\n")
        for k, line in enumerate(lines):
            if k > 0 and line.split(" ")[0] in RELATIONS:
                if isinstance(f, Graph) and line.split(" ")[0] in INEQUALITIES:
                    # a graph keeps its size: an inequality may start a line, if holding it
                    # to the term before costs a line (cao-11's steps 2–4)
                    chars = int((f.size[0] - 0.5) * 72 / (0.55 * (style.FONT_SIZE + 2)))
                    held = wrap_narration(" ".join(lines), chars, balance=True)
                    if len(held) > len(lines):
                        continue
                wrong.append((figure_id, s, line))
            if k < len(lines) - 1 and line.rsplit(" ", 1)[-1] in GLUED:
                wrong.append((figure_id, s, line))
    assert not wrong, wrong
    (spec,) = select(["cao-11"])
    for s in (1, 2, 3, 4):  # three lines, as before: a fourth squeezed the plots
        assert len(frame(walk_of(spec), s).title.split("\n")) == 3


def test_plane_frame_titles_are_balanced():
    """A centred title takes the narrowest width that needs no more lines than a greedy fill:
    cao-2's steps 2–7 put all but « P₀² = (0,96 ; 2,16) » on a first line 1300 px wide."""
    from bsviz.figures.layout import TITLE_SIZE, text_size

    widths = {}
    for figure_id, s, f in frame_titles():
        lines = f.title.split("\n")
        if not isinstance(f, Scene) or not isinstance(f.view, View2D) or len(lines) < 2:
            continue
        size = f.title_size or TITLE_SIZE  # a walk may title its frames larger
        measure = lambda line, size=size: text_size(line, size)[0]  # noqa: E731
        greedy = wrap_narration(" ".join(lines), f.size[0] - 24, measure)
        assert len(lines) == len(greedy), (figure_id, s, lines, greedy)
        widest = max(map(measure, lines))
        assert widest <= max(map(measure, greedy)) + 0.5, (figure_id, s, lines, greedy)
        widths[figure_id, s] = widest / max(map(measure, greedy))
    assert widths  # the frames of two lines or more were measured


def test_cao_casteljau_frame_titles_keep_their_phrases_whole():
    """cao-1's titles took three lines, broken « le long | de son segment » (and cao-2's steps 1
    and 8): each frame is titled by its level's points « aux 2/5 de leur segment », a phrase
    never broken, and its first point; cao-1's steps 1–2 take two lines, cao-2's 2–7 one."""
    for lang, phrase in ((None, "aux 2/5 de leur segment"), ("en", "at 2/5 of their segments")):
        with i18n.choose(lang):
            for figure_id, one_line in (("cao-1", ()), ("cao-2", range(2, 8))):
                (spec,) = select([figure_id])
                walk = walk_of(spec)
                for s in range(1, walk.count):
                    lines = frame(walk, s).title.replace("\u00a0", " ").split("\n")
                    assert any(phrase in line for line in lines), (figure_id, s, lines)
                    assert len(lines) == (1 if s in one_line else 2 if figure_id == "cao-1"
                                          else len(lines)), (figure_id, s, lines)  # fmt: skip
                    first = "P₁³" if (figure_id, s) == ("cao-2", 3) else "P₀" + "¹²³⁴⁵⁶⁷⁸"[s - 1]
                    assert first in " ".join(lines), (figure_id, s, lines)
                # the narration keeps the long form
                assert "2/5" in walk.narration[0] and walk.narration[0] != walk.heading(1)


def test_a_polygon_named_point_by_point_stays_on_one_line():
    """sederberg-5.5's last step split the left half's polygon after « P(0,0,t) »."""
    (spec,) = select(["sederberg-5.5"])
    w = walk_of(spec)
    lines = frame(w, w.count).title.replace("\u00a0", " ").split("\n")
    for polygon in ("P(0,0,0) P(0,0,t) P(0,t,t) P(t,t,t)", "P(t,t,t) P(t,t,1) P(t,1,1) P(1,1,1)"):
        assert any(polygon in line for line in lines), lines
    assert len(lines) == 3, lines


def test_balanced_titles_break_after_a_clause_where_it_costs_little():
    """The narrowest-width balancing split « 9 control | points » (hovey-2.4, step 1) and
    « agrandis en bas | à droite : » (cao-2, step 8); breaking after « : » keeps them whole."""
    (spec,) = select(["hovey-2.4"])
    lines = frame(walk_of(spec), 1).title.replace("\u00a0", " ").split("\n")
    assert lines[0].endswith("of Fig. 2.4:") and lines[1].startswith("9 control points,"), lines
    with i18n.choose(None):
        (spec,) = select(["cao-2"])
        lines = frame(walk_of(spec), 8).title.split("\n")
    assert lines[1].replace("\u00a0", " ").endswith("en bas à droite :"), lines


def test_cao_11_frame_titles_break_only_between_clauses():
    """cao-11's steps 2–4 broke « ‖f − S_f‖∞ = 0,02256 | ≤ (k+1)… » and « la majoration | du
    texte »: each frame title now keeps the error, « ≤ » and the valid bound on one line and the
    text's bound in one phrase; the narration keeps the long form."""
    for lang, phrase in ((None, "la majoration du texte"), ("en", "the text’s bound")):
        with i18n.choose(lang):
            (spec,) = select(["cao-11"])
            walk = walk_of(spec)
            for s in range(1, walk.count + 1):
                lines = frame(walk, s).title.replace("\u00a0", " ").split("\n")
                (formula,) = [line for line in lines if "≤" in line]
                assert "‖f − $S_{f}$‖∞ = " in formula and "/24 = " in formula, (s, lines)
                assert not formula.startswith("≤"), (s, lines)
                assert any(line.startswith(phrase) for line in lines), (s, lines)
                assert len(lines) <= 3, (s, lines)


def test_cao_13_frame_titles_are_two_lines_without_indexed_formulas():
    """cao-13's frames were titled by their whole narration, up to four lines of tᵢ₋₁* and Bᵢ,₃
    (Unicode subscripts smaller than the tick digits): each now says what its step adds in two
    lines, without an indexed term; the narration keeps the formulas."""
    subscripts = set("ᵢₖ₀₁₂₃₄₅₆₇₈₉₋₊")
    for lang in (None, "en"):
        with i18n.choose(lang):
            (spec,) = select(["cao-13"])
            walk = walk_of(spec)
            for s in range(1, walk.count + 1):
                title = frame(walk, s).title
                assert len(title.split("\n")) == 2, (s, title)
                assert not subscripts & set(title), (s, title)
            assert subscripts & set(walk.narration[1])  # the formula of the coefficients


def test_cao_14_frames_name_only_the_meshes_computed_so_far():
    """cao-14's frames kept the figure's panel title « n = 10, 20, 40, 80, 160, 320 » from the
    first step, naming meshes not yet on the graph: frame s names the first s."""
    (spec,) = select(["cao-14"])
    walk = walk_of(spec)
    ns = [10, 20, 40, 80, 160, 320]
    for s, graph in enumerate(walk.frames, start=1):
        title = graph.panels[0].title
        assert title.endswith("$n$ = " + ", ".join(map(str, ns[:s]))), (s, title)
    assert spec.make().panels[0].title.endswith("160, 320")  # the figure keeps all six


#: Unicode sub- and superscripts: in a frame title (VTK, 18 pt) such a digit is 15 px tall,
#: under the 19 px of the tick digits (measured in the PNGs of hovey-2.4, 2.6)
SCRIPTS = re.compile("[₀-ₜᵢ-ᵪⱼ⁰-ⁿ¹²³]")


@pytest.mark.parametrize("figure_id", ["hovey-2.4", "hovey-2.6", "hovey-2.7", "hovey-3.1"])
def test_hovey_walk_titles_carry_no_unicode_scripts(figure_id):
    """hovey-2.4's titles said « C³ » (step 1) and « 5.0 × 10⁻¹⁴ » (step 7), 2.6's and 2.7's
    « P₀ = (1, 0) »; the narration keeps them, the frame titles say them in words or by
    coordinates; « 18 → 21 control points » stays whole; a label with a subscript (P₀) is
    drawn at SUBSCRIPT_LABEL, its subscript as tall as the tick digits (it was 16: 13 px)."""
    from bsviz.figures.description import Label
    from bsviz.figures.polar import SUBSCRIPT_LABEL

    (spec,) = select([figure_id])
    w = walk_of(spec)
    assert any(SCRIPTS.search(text) for text in w.narration)
    for s in range(1, w.count + 1):
        f = frame(w, s)
        assert not SCRIPTS.search(f.title), (s, f.title)
        if isinstance(f, Table):  # hovey-3.1 step 4: « j = 0 », « τ = 5/17 », not N₀(τ), τ₁
            cells = [*f.header, *(c for row in f.rows for c in row)]
            assert not [c for c in cells if SCRIPTS.search(c)], (s, cells)
            continue
        for la in f.layers:
            # a label with a subscript is drawn at SUBSCRIPT_LABEL (3.1's knot labels T₀, T₄,
            # T₅ too, which the figure draws at 17)
            if isinstance(la, Label) and SCRIPTS.search(la.text):
                assert la.size >= SUBSCRIPT_LABEL, (s, la.text, la.size)
        if figure_id == "hovey-2.4" and 2 <= s <= 5:
            lines = f.title.replace("\u00a0", " ").split("\n")
            assert any(re.search(r"\d+ → \d+ control points", line) for line in lines), lines


# -- glyph sizes: no title text smaller than the tick digits ----------------------------------

#: Unicode's sub- and superscript digits, signs and letters (N₀¹, Tᵢ₊₄, t²): drawn small
UNICODE_SCRIPTS = "₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ₐₑₒₓₔₕₖₗₘₙₚₛₜᵢⱼ⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁱⁿ"
FULL_SIZE = "0123456789+-=()aeoxəhklmnpstij0123456789+-=()in"


def ink_height(char: str, size: float) -> float:
    """The height in points of ``char``'s ink in DejaVu Sans at ``size`` points."""
    from matplotlib.font_manager import FontProperties, findfont
    from matplotlib.ft2font import FT2Font

    font = FT2Font(findfont(FontProperties(family="DejaVu Sans")))
    font.set_size(size, 72)
    return font.load_char(ord(char)).height / 64  # 26.6 fixed point


def glyph_sizes(line: str, size: float) -> list[tuple[str, float]]:
    """(character, size in points it is set at) of every glyph of one line of a figure's text at
    ``size``, as matplotlib draws it: mathtext's sub- and superscripts at 0.7 (0.49) of it, and a
    Unicode sub- or superscript character at its ink height over that of the full-size one
    (≈0.6: ``N₀¹`` at 16 pt draws its indices as if at ≈9.6 pt)."""
    from matplotlib.cbook import is_math_text
    from matplotlib.font_manager import FontProperties
    from matplotlib.mathtext import MathTextParser

    prop = FontProperties(family="DejaVu Sans", size=size)
    if is_math_text(line):
        parsed = MathTextParser("path").parse(line, 72, prop)
        glyphs = [(chr(glyph[2]), glyph[1]) for glyph in parsed.glyphs]  # (font, size, code, …)
    else:
        glyphs = [(ch, size) for ch in line if not ch.isspace()]
    sizes = []
    for ch, pt in glyphs:
        if ch in UNICODE_SCRIPTS:
            full = FULL_SIZE[UNICODE_SCRIPTS.index(ch)]
            pt *= ink_height(ch, 100) / ink_height(full, 100)
        sizes.append((ch, pt))
    return sizes


def drawn_title(content):
    """(text, font size) of the title a graph or diagram frame draws."""
    from matplotlib import rc_context

    from bsviz.figures import style
    from bsviz.figures.description import Diagram
    from bsviz.render.diagrams import diagram_figure
    from bsviz.render.graphs import graph_figure

    with rc_context(style.MPL_RC):
        fig = diagram_figure(content) if isinstance(content, Diagram) else graph_figure(content)
        if fig._suptitle is not None:  # a graph's (wrapped by its renderer, maybe)
            return fig._suptitle.get_text(), fig._suptitle.get_fontsize()
        words = content.title.split()  # a diagram's, in the lines its renderer broke it into
        (title,) = [t for a in fig.axes for t in a.texts if t.get_text().split() == words]
        return title.get_text(), title.get_fontsize()


@pytest.mark.render
def test_glyph_sizes_see_small_unicode_indices_and_mathtext_scripts():
    """The helpers measure what the eye sees: N₀¹ at 16 pt has indices of ≈9–10 pt, $N_0^1$ at
    18 pt of 12.6 pt (mathtext's 0.7), plain digits their own size."""
    unicode = dict(glyph_sizes("N₀¹ = 1", 16))
    assert unicode["N"] == unicode["1"] == 16 and 8.5 < unicode["₀"] < 10.5
    assert 8.5 < unicode["¹"] < 10.5
    math = glyph_sizes("Step 6: $N_0^1 = 1$", 18)
    assert min(pt for _ch, pt in math) == pytest.approx(18 * 0.7)
    assert dict(math)["S"] == 18


HOVEY_CH1_WALKS = ["hovey-1.5", "hovey-1.6", "hovey-1.9", "hovey-1.17", "hovey-1.18",
                   "hovey-1.19", "hovey-1.20"]  # fmt: skip


@pytest.mark.render
@pytest.mark.parametrize("figure_id", HOVEY_CH1_WALKS)
def test_no_title_glyph_is_smaller_than_the_tick_digits(figure_id):
    """The recursion and recovery walks' titles read « N₀¹ = t·N₀⁰ + … »: Unicode indices at
    ≈0.6 of a 16-pt title, ≈9.6 pt, side by side, under the cells' 12-pt tick digits; now in
    mathtext ($N_0^1$, stacked as in the cells' labels) at a size whose scripts are not smaller
    than the ticks. Measured on the text and size the frame draws."""
    from bsviz.figures import style

    tick = style.MPL_RC["xtick.labelsize"]
    walk = walk_of(select([figure_id])[0])
    heights = set()
    for s in range(1, walk.count + 1):
        content = frame(walk, s)
        text, size = drawn_title(content)
        lines = text.split("\n")
        for line in lines:
            small = [(ch, round(pt, 1)) for ch, pt in glyph_sizes(line, size) if pt < tick]
            assert not small, (figure_id, s, line, small)
            assert not set(line) & set(UNICODE_SCRIPTS), (figure_id, s, line)
            assert line.count("$") % 2 == 0, (figure_id, s, line)  # each line whole mathtext
        heights.add(len(lines))
    assert len(heights) == 1, heights  # every frame's title as many lines: nothing moves


@pytest.mark.render
def test_math_titles_break_between_formulas_never_inside_one():
    """A mathtext title breaks at its spaces outside ``$…$`` and parentheses only, within the
    width where it can, never after « the », « at », « is »; its own line breaks stay."""
    from bsviz.render.graphs import math_lines, text_width

    text = (
        r"Step 10/11: $N_{1}^{2} = (t-1)/2\cdot N_{1}^{1} + (4-t)/2\cdot N_{2}^{1}$ (eq. 1.8); "
        r"$N_{1}^{2}(5/2) = 3/4$ is the peak of the cell at $t = 5/2$ ($i = 0$)"
    )
    counts = []
    for width in (3.0, 4.0, 5.0, 7.0, 9.0, 12.0, 20.0):
        lines = math_lines(text, width, 18).split("\n")
        counts.append(len(lines))
        assert " ".join(lines) == text
        for line in lines:
            assert line.count("$") % 2 == 0, (width, lines)
            assert line.count("(") == line.count(")"), (width, lines)
            assert line.rsplit(" ", 1)[-1] not in ("the", "at", "is", "of"), (width, lines)
            if " " in re.sub(r"\$[^$]*\$|\([^)]*\)", "", line).strip():  # two units or more
                assert text_width(line, 18) <= (width - 0.5) * 72 + 1, (width, line)
    assert counts[-1] == 1 and counts[0] > 3 and counts == sorted(counts, reverse=True)
    assert math_lines("a $b$\nc", 20, 18) == "a $b$\nc"


SEDERBERG_WALKS = [
    "sederberg-5.5", "sederberg-5.6", "sederberg-5.7", "sederberg-5.12", "sederberg-5.13",
    "sederberg-5.18", "sederberg-5.19", "sederberg-5.20", "sederberg-5.21", "sederberg-5.22",
    "sederberg-5.25", "sederberg-5.26",
]  # fmt: skip


def test_sederberg_frame_titles_are_no_smaller_than_their_labels():
    """The 18-px titles of 5.13, 5.18–5.22, 5.25, 5.26 read small beside their 22-px labels:
    those walks title their frames at 22 (Walk.title_size), and the plot keeps its place."""
    from bsviz.figures.description import Label
    from bsviz.figures.layout import TITLE_SIZE, Frame2D

    for spec in select(SEDERBERG_WALKS):
        w = walk_of(spec)
        for s in range(1, w.count + 1):
            f = frame(w, s)
            labels = [la.size for la in f.layers if isinstance(la, Label) and la.role != "note"]
            assert (f.title_size or TITLE_SIZE) >= max(labels), (spec.id, s, f.title_size)
            before = w.frames[s - 1] if w.frames is not None else w.scene
            a = Frame2D.fit(before.view, before.size, before.title, before.title_size)
            b = Frame2D.fit(f.view, f.size, f.title, f.title_size)
            assert (a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0) == (b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0)


def test_sederberg_frame_titles_keep_noun_phrases_and_point_lists_whole():
    """« the split | interval’s part » (5.18 steps 1–3), « the two | middle points » (5.18 step
    4), « the two | halves » (5.5 step 7), and the polygons named point by point (5.6 step 1,
    5.7 step 7, 5.12 step 4) were broken across the lines of their frame titles."""
    whole = {
        ("sederberg-5.5", 7): ["two halves"],
        ("sederberg-5.6", 1): ["P(3,3,3), P(3,3,4), P(3,4,4), P(4,4,4)"],
        ("sederberg-5.7", 7): ["P(3,3,3) … P(4,4,4)"],  # one line, as its other frames
        ("sederberg-5.12", 4): ["P(0,0,0) … P(4,4,4) (pink)"],
        ("sederberg-5.18", 1): ["the split interval"],
        ("sederberg-5.18", 4): ["the two middle points"],
    }
    for (figure_id, s), phrases in whole.items():
        (spec,) = select([figure_id])
        lines = frame(walk_of(spec), s).title.replace("\u00a0", " ").split("\n")
        for phrase in phrases:
            assert any(phrase in line for line in lines), (figure_id, s, lines)
