"""Translations (bsviz/figures/i18n.py): complete French catalogues, .mo matching .po, every
user-visible text of the Cao figures translated, the decimal comma, and no language leaking
from one figure to the next."""

import gettext
import re
from pathlib import Path

import pytest
from babel.messages.extract import extract_from_file
from babel.messages.pofile import read_po

from bsviz.app.lessons import select
from bsviz.errors import BsvizError
from bsviz.figures import i18n
from bsviz.figures.description import Graph, Label, Panels, Scene

ROOT = Path(__file__).resolve().parent.parent
LOCALE = ROOT / "bsviz" / "locale"
SOURCES = {
    "cao": [
        ROOT / "lessons" / "cao_courbes.py",
        ROOT / "lessons" / "cao_approximation.py",
        ROOT / "bsviz" / "figures" / "walks" / "casteljau.py",
        ROOT / "bsviz" / "figures" / "walks" / "approximation.py",
    ],
    "bsviz": [ROOT / "bsviz" / "app" / "gallery.py", ROOT / "bsviz" / "app" / "present.py"],
}
CATALOGUES = sorted(LOCALE.glob("*/LC_MESSAGES/*.po"))


def extracted(domain):
    """Every msgid marked with _() or N_() in the domain's source files."""
    ids = set()
    for path in SOURCES[domain]:
        for _line, msgid, _comments, _context in extract_from_file("python", str(path)):
            ids.add(msgid)
    return ids


def catalogue(path):
    with open(path, "rb") as fh:
        return read_po(fh)


def test_there_are_french_catalogues_for_cao_and_the_gallery():
    names = {(p.parent.parent.name, p.stem) for p in CATALOGUES}
    assert {("fr", "cao"), ("fr", "bsviz")} <= names
    assert i18n.languages() == ("en", "fr")


@pytest.mark.parametrize("po", CATALOGUES, ids=lambda p: f"{p.parent.parent.name}/{p.stem}")
def test_every_msgid_of_the_sources_is_translated(po):
    cat = catalogue(po)
    translated = {m.id: m.string for m in cat if m.id}
    missing = sorted(extracted(po.stem) - set(translated))
    assert not missing, f"{po} lacks: {missing}"
    empty = sorted(k for k, v in translated.items() if not v)
    assert not empty, f"{po} leaves untranslated: {empty}"
    assert not [m.id for m in cat if m.id and m.fuzzy], "fuzzy entries are not used by gettext"
    stale = sorted(set(translated) - extracted(po.stem))
    assert not stale, f"{po} keeps msgids no source uses: {stale}"
    for m in cat:  # the {fields} a text is filled with survive the translation
        if m.id:
            assert set(re.findall(r"\{(\w+)\}", m.id)) == set(re.findall(r"\{(\w+)\}", m.string))


@pytest.mark.parametrize("po", CATALOGUES, ids=lambda p: f"{p.parent.parent.name}/{p.stem}")
def test_shipped_mo_matches_its_po(po):
    with open(po.with_suffix(".mo"), "rb") as fh:
        shipped = gettext.GNUTranslations(fh)._catalog
    written = {m.id: m.string for m in catalogue(po) if m.id}
    assert {k: v for k, v in shipped.items() if k} == written, "run `make locale`"


def texts(content):
    """Every string a figure description shows: legends, axis labels, titles, scene labels."""
    if isinstance(content, Graph):
        yield content.title
        for p in content.panels:
            yield from (p.xlabel, p.ylabel, p.title, p.note)
            yield from (s.label for s in p.series)
            yield from (str(t[2]) for t in p.texts)  # direct labels: slopes, multiplicities
    elif isinstance(content, Scene):
        yield content.title
        yield from (v.xlabel, v.ylabel) if (v := content.view) else ()
        for layer in content.layers:
            yield getattr(layer, "text", None) if isinstance(layer, Label) else layer.label
    elif isinstance(content, Panels):
        for s in content.scenes:
            yield from texts(s)


CAO = [s.id for s in select(["cao-*"])]
CAO_WALKED = [s.id for s in select(["cao-*"]) if s.steps is not None]
# English words that no French text of these figures contains (whole words)
ENGLISH = {
    "the", "and", "of", "bound", "valid", "text's", "false", "fails", "slope", "mesh", "error",
    "knots", "curve", "degree", "convex", "hull", "uniform", "moved", "whole", "typo", "ratio",
    "control", "polygon", "wrapped", "says", "not", "max", "times", "below", "dashed", "dotted",
}  # fmt: skip


def english_msgids():
    """The msgids whose French differs (so finding one means a text was not translated)."""
    cat = catalogue(LOCALE / "fr" / "LC_MESSAGES" / "cao.po")
    return {m.id for m in cat if m.id and m.string != m.id}


@pytest.mark.parametrize("figure_id", CAO)
def test_cao_figure_is_french_by_default(figure_id):
    (spec,) = select([figure_id])
    content = spec.make()
    shown = [t for t in [spec.title, spec.caption, *texts(content)] if t]
    english = english_msgids()
    for text in shown:
        plain = re.sub(r"\$[^$]*\$", " ", text)  # mathematics is not language
        words = set(re.findall(r"[A-Za-z']+", plain.replace("’", "'")))
        assert not words & ENGLISH, (figure_id, text)
        assert text not in english, (figure_id, text)
        assert not re.search(r"\d\.\d", plain), f"decimal point in French: {text!r}"
    if isinstance(content, Graph):
        assert all(p.decimal == "," for p in content.panels)


@pytest.mark.parametrize("figure_id", CAO)
def test_cao_figure_in_english_with_lang_en(figure_id):
    (spec,) = select([figure_id])
    with i18n.choose("en"):
        content = spec.make()
        shown = [t for t in [spec.title, spec.caption, *texts(content)] if t]
    french = {"le", "la", "les", "du", "des", "nœuds", "majoration", "pente", "maille", "degré"}
    for text in shown:
        words = set(re.findall(r"\w+", re.sub(r"\$[^$]*\$", " ", text)))
        assert not words & french, (figure_id, text)
    if isinstance(content, Graph):
        assert all(p.decimal == "." for p in content.panels)


def test_the_words_the_review_asks_for():
    fr = {
        "cao-2": ["enveloppe convexe"],
        "cao-3": ["degré k = 1"],
        "cao-8": ["courbe de Bézier (FIG. 2)", "nœuds uniformes (FIG. 7)"],
        "cao-11": ["majoration valable (k ≥ 2)", "(fausse pour k ≥ 3)", "majoration du texte"],
        "cao-14": ["pente", "maille $h$", "erreur $L^\\infty$"],
    }
    for fid, wanted in fr.items():
        shown = " | ".join(t for t in texts(select([fid])[0].make()) if t)
        for w in wanted:
            assert w in shown, (fid, w)


def test_numbers_take_the_decimal_comma_in_french_only():
    with i18n.speaking("cao"):
        assert i18n.number(0.12729) == "0,127" and i18n.fixed(1.98843, 2) == "1,99"
        assert i18n.decimal_sign() == ","
    with i18n.choose("en"), i18n.speaking("cao"):
        assert i18n.number(0.12729) == "0.127" and i18n.decimal_sign() == "."
    with i18n.speaking("hovey"):
        assert i18n.number(0.5) == "0.5"


def test_negative_numbers_take_the_minus_sign_not_a_hyphen():
    with i18n.speaking("cao"):
        assert i18n.number(-0.38655) == "\u22120,387" and i18n.fixed(-1.5, 2) == "\u22121,50"
    with i18n.choose("en"), i18n.speaking("cao"):
        assert i18n.number(-0.38655) == "\u22120.387"


def test_hovey_stays_english_under_lang_fr_without_a_catalogue():
    with i18n.choose("fr"):
        assert i18n.language_of("hovey") == "en"
        assert i18n.language_of("cao") == "fr" and i18n.language_of("bsviz") == "fr"
        (spec,) = select(["hovey-1.1"])
        graph = spec.make()
        assert all(p.decimal == "." for p in graph.panels)
    assert i18n.language_of("bsviz") == "en"  # the gallery: English unless asked


def test_language_does_not_leak_between_figures_of_one_process():
    cao, hovey = select(["cao-11"])[0], select(["hovey-1.11"])[0]
    assert cao.make().panels[0].decimal == ","
    assert hovey.make().panels[0].decimal == "."  # made right after, in the same process
    assert i18n.active() == "en" and i18n.chosen() is None


def test_unknown_language_is_one_line():
    with pytest.raises(BsvizError, match="unknown language 'de': choose one of en, fr"):
        with i18n.choose("de"):
            pass


def test_gallery_strings_follow_lang(tmp_path):
    from bsviz.app.gallery import gallery_html

    specs = select(["cao-1", "hovey-1.1"])
    for s in specs:
        (tmp_path / f"{s.id}.png").write_bytes(b"")
    page = gallery_html(specs, tmp_path)
    assert "<html lang='en'>" in page and "full image" in page
    assert 'id="cao-1" lang="fr"' in page and "Courbe élémentaire de Bézier" in page
    with i18n.choose("fr"):
        page = gallery_html(specs, tmp_path)
    assert "<html lang='fr'>" in page and "image entière" in page and "Chapitre 1" in page
    assert 'id="hovey-1.1" lang="en"' in page


def test_cache_key_depends_on_the_language():
    from bsviz.app.cache import figure_key

    (spec,) = select(["cao-1"])
    fr = figure_key(spec)
    with i18n.choose("en"):
        assert figure_key(spec) != fr
    (hovey,) = select(["hovey-1.1"])
    plain = figure_key(hovey)
    with i18n.choose("fr"):
        assert figure_key(hovey) == plain  # no catalogue: the same English figure


@pytest.mark.render
def test_french_graph_ticks_carry_the_decimal_comma():
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from bsviz.render.graphs import DecimalSign, _draw_panel

    assert DecimalSign(None, ",")._swap("0.5") == "0,5"
    assert DecimalSign(None, ",")._swap("$\\mathdefault{0.5}$") == "$\\mathdefault{0{,}5}$"
    for lang, sign in (("fr", ","), ("en", ".")):
        with i18n.choose(lang):
            graph = select(["cao-11"])[0].make()
        fig = Figure()
        FigureCanvasAgg(fig)
        ax = fig.add_subplot()
        _draw_panel(ax, graph.panels[0])
        fig.canvas.draw()
        shown = [t.get_text() for t in ax.get_xticklabels()]
        assert shown[1].replace("\u2212", "-") == f"0{sign}2", shown


def _report_language(spec, out, extras=()):
    """Stands in for build_one in the workers: what language the figure was made in."""
    from bsviz.app.build import Result

    content = spec.make()
    decimal = content.panels[0].decimal if isinstance(content, Graph) else "-"
    return Result(spec.id, True, 0.0, error=f"{i18n.chosen()}|{decimal}")


def test_build_passes_lang_to_every_figure(tmp_path, monkeypatch):
    from bsviz.app import build as build_module

    monkeypatch.setattr(build_module, "build_one", _report_language)
    specs = select(["cao-11", "hovey-1.11", "cao-14"])
    with i18n.choose("en"):
        results = build_module.build(specs, tmp_path, jobs=1, force=True)
    assert [r.error for r in results] == ["en|.", "en|.", "en|."]
    results = build_module.build(specs, tmp_path / "b", jobs=1, force=True)
    assert [r.error for r in results] == ["None|,", "None|.", "None|,"]  # Cao's own French


@pytest.mark.render
def test_build_passes_lang_to_every_worker(tmp_path):
    """Workers come from a fork server (no monkeypatch reaches them): each real result says the
    language it was built in."""
    from bsviz.app import build as build_module

    specs = select(["cao-14", "hovey-1.11"])
    with i18n.choose("en"):
        results = build_module.build(specs, tmp_path, jobs=2, force=True)
    assert [(r.ok, r.lang) for r in results] == [(True, "en"), (True, "en")]
    results = build_module.build(specs, tmp_path / "b", jobs=2, force=True)
    assert [(r.ok, r.lang) for r in results] == [(True, None), (True, None)]


def test_cli_refuses_an_unknown_language_in_one_line(tmp_path, capsys):
    from bsviz.app.cli import main

    with pytest.raises(SystemExit) as stop:
        main(["build", "--lang", "xx", "--out", str(tmp_path), "cao-1"])
    assert stop.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["bsviz: error: unknown language 'xx': choose one of en, fr"]


@pytest.mark.render
def test_cli_build_lang_en_gives_an_english_gallery_and_cao(tmp_path):
    from bsviz.app.cli import main

    with pytest.raises(SystemExit) as stop:
        main(["build", "--lang", "en", "--jobs", "1", "--out", str(tmp_path), "cao-4"])
    assert stop.value.code == 0
    page = (tmp_path / "index.html").read_text(encoding="utf-8")
    assert "for the knots" in page and "full image" in page  # the caption in English
    with pytest.raises(SystemExit) as stop:
        main(["build", "--jobs", "1", "--out", str(tmp_path), "cao-4"])
    assert stop.value.code == 0  # rebuilt (the key follows the language), in French
    page = (tmp_path / "index.html").read_text(encoding="utf-8")
    assert "pour les nœuds" in page  # the caption in French


# -- every text a cao figure or walk shows, through a catalogue that marks what it translates ----

DONE, END, LACKS = "\ue000", "\ue002", "\ue001"  # private use: no figure text holds them
SEGMENT = re.compile(f"{DONE}[^{DONE}{END}]*{END}")


class MarkingCatalogue(gettext.NullTranslations):
    """The French cao catalogue, each translation it gives wrapped in DONE…END and each msgid
    it lacks shown as LACKS msgid LACKS: scanning what the figures show then finds both a msgid
    without translation and a text that never went through the catalogue."""

    def __init__(self, real):
        super().__init__()
        self.real = real

    def gettext(self, message):
        if message in self.real:
            return DONE + self.real[message] + END
        return LACKS + message + LACKS


@pytest.fixture
def marked(monkeypatch):
    """Translations of the cao domain in French come from :class:`MarkingCatalogue`."""
    with open(LOCALE / "fr" / "LC_MESSAGES" / "cao.mo", "rb") as fh:
        real = {k: v for k, v in gettext.GNUTranslations(fh)._catalog.items() if k}
    original = i18n._catalogue

    def catalogue_of(domain, lang):
        if (domain, lang) == ("cao", "fr"):
            return MarkingCatalogue(real)
        return original(domain, lang)

    monkeypatch.setattr(i18n, "_catalogue", catalogue_of)


def shown_texts(spec):
    """Every text of a figure: title, caption, its content's texts, and for a figure with a
    walk every narration, frame heading and text a frame shows (legends, labels, titles)."""
    from bsviz.app.walk import walk_of
    from bsviz.figures.walks import visible_texts

    out = [spec.title, spec.caption, *texts(spec.make())]
    if spec.steps is not None:
        walk = walk_of(spec)
        out += walk.narration + [walk.heading(s) for s in range(1, walk.count + 1)]
        for content in walk.frames or [walk.scene]:
            out += [*texts(content), *visible_texts(content)]
    return [t for t in out if t]


def untranslated(text: str) -> list[str]:
    """The words of ``text`` outside every translated segment and outside mathematics."""
    while SEGMENT.search(text):  # innermost first: a heading holds its narration's segments
        text = SEGMENT.sub(" ", text)
    text = re.sub(r"\$[^$]*\$", " ", text)
    return re.findall(r"[A-Za-zÀ-ÿœŒ]{2,}", text)  # P₀, t₃ = t₈, S_f: symbols, not words


@pytest.mark.parametrize("figure_id", CAO)
def test_every_text_of_a_cao_figure_and_its_walk_goes_through_the_catalogue(figure_id, marked):
    (spec,) = select([figure_id])
    shown = shown_texts(spec)
    assert shown, figure_id
    for text in shown:
        assert LACKS not in text, f"{figure_id}: no French for {text.split(LACKS)[1]!r}"
        assert not untranslated(text), f"{figure_id}: shown but never translated: {text!r}"
        plain = text.replace(DONE, "").replace(END, "")
        assert not re.search(r"\d\.\d", plain), f"{figure_id}: decimal point in French: {plain!r}"
        assert not re.search(r" [:;!?]", plain), f"{figure_id}: no-break space before : ; ! ?"
        assert not re.search(r"«(?!\u00a0)|(?<!\u00a0)»", plain), f"{figure_id}: « text »"


def test_the_cao_walks_are_those_of_the_process_figures():
    assert CAO_WALKED == ["cao-1", "cao-2", "cao-11", "cao-12", "cao-13", "cao-14"]


@pytest.mark.parametrize("figure_id", CAO_WALKED)
def test_cao_walks_are_french_by_default_and_english_with_lang_en(figure_id):
    from bsviz.app.walk import walk_of

    (spec,) = select([figure_id])
    fr = walk_of(spec)
    for text in [fr.heading(s) for s in range(1, fr.count + 1)]:
        assert text.startswith("Étape "), text
        words = set(re.findall(r"[A-Za-z']+", text))
        assert not words & ENGLISH, (figure_id, text)
        assert not re.search(r"\d\.\d", text), f"decimal point in French: {text!r}"
    if isinstance(fr.frames[0] if fr.frames else fr.scene, Graph):
        assert all(p.decimal == "," for g in fr.frames for p in g.panels)
    with i18n.choose("en"):
        en = walk_of(spec)
    french = {"le", "la", "les", "du", "des", "niveau", "étape", "maille", "majoration", "point"}
    french.discard("point")  # an English word too
    for text in [en.heading(s) for s in range(1, en.count + 1)]:
        assert text.startswith("Step "), text
        assert not set(re.findall(r"\w+", text.lower())) & french, (figure_id, text)
        numbers = re.sub(r"P\([^)]*\)", " ", text)  # polar labels P(0,0,t) are no numbers
        assert not re.search(r"\d,\d", numbers), f"decimal comma in English: {text!r}"


def test_presenter_strings_follow_lang_and_cao_steps_are_french(tmp_path):
    """The presenter's own words follow --lang (domain bsviz); each step screen is labelled in
    its figure's language: « Étape 2/4 » for Cao's walks by default, "Step" under --lang en."""
    import json

    from bsviz.app.present import presenter_html, slides

    specs = select(["cao-11", "hovey-1.9"])
    for spec in specs:
        (tmp_path / f"{spec.id}.png").write_bytes(b"")
        (tmp_path / spec.id).mkdir()
        for s in (1, 2):
            (tmp_path / spec.id / f"step-{s:02d}.png").write_bytes(b"")
    cao, hovey = slides(specs, tmp_path)
    assert [st["label"] for st in cao["steps"]] == ["Étape 1/4", "Étape 2/4"]  # of its 4
    assert [st["label"] for st in hovey["steps"]] == ["Step 1/11", "Step 2/11"]
    assert "maille h" in cao["steps"][0]["text"]
    with i18n.choose("en"):
        (cao,) = slides(specs[:1], tmp_path)
    assert cao["steps"][1]["label"] == "Step 2/4" and "mesh" not in cao["steps"][1]["text"]
    page = presenter_html(specs, tmp_path)
    assert "<html lang='en'>" in page and ">gallery</a>" in page
    with i18n.choose("fr"):
        page = presenter_html(specs, tmp_path)
    assert "<html lang='fr'>" in page and ">galerie</a>" in page and "précédent" in page
    ui = page[page.index('id="ui">') + len('id="ui">') :]
    words = json.loads(ui[: ui.index("</script>")])
    assert words["step"] == "étape" and "lancez" in words["empty"]
    assert "'Step '" not in page and "' step '" not in page  # no English left in the script


def test_scene_titles_never_break_at_a_french_no_break_space():
    from bsviz.figures.layout import text_size, wrap_text

    text = "Niveau 1\u00a0: P₀¹ = (0,48\u00a0;\u00a01,2) " * 4
    lines = wrap_text(text, 300).splitlines()
    assert len(lines) > 1 and all("(0,48\u00a0;\u00a01,2)" in ln or "(" not in ln for ln in lines)
    assert not any(ln.startswith((";", ":")) for ln in lines)
    assert text_size("a\u00a0b", 16) == text_size("a b", 16)  # a space, not an unknown glyph


# an ASCII apostrophe right after a one-letter symbol (S'(1), f'', n') or S_f, outside $…$
ASCII_PRIME = re.compile(r"(?:(?<![A-Za-z])[A-Za-z]|_[a-z])'")


def test_cao_derivatives_are_written_with_primes_not_apostrophes():
    """S′(1), f″, S_f′, n′: the prime U+2032 (double prime U+2033), in the English msgid and
    the French msgstr; inside mathtext ($S_f'$) the apostrophe is TeX's prime and stays."""
    wrong = []
    for m in catalogue(LOCALE / "fr" / "LC_MESSAGES" / "cao.po"):
        for text in (m.id, m.string) if m.id else ():
            plain = re.sub(r"\$[^$]*\$", "", text)
            if ASCII_PRIME.search(plain):
                wrong.append(text)
    assert not wrong, wrong
    assert "S′(0) = 9·P₀P₁, S′(1) = 9·P₈P₉\n(the text: −n·P₀P₁ and 3·Pₙ₋₁Pₙ, typos)" in extracted(
        "cao"
    )
