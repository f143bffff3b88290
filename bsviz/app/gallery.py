"""The classroom gallery: ``out/index.html``, every built figure grouped by document and chapter.

Self-contained and offline (no CDN, no network: it opens from file://), large type and high
contrast for a projector, one column on a phone. Captions' TeX-ish notation (``N_i^{p−1}``) is
drawn as MathML (:mod:`bsviz.figures.notation`). A table of contents links every document and
chapter; a filter box (a few lines of inline script; without script every card stays shown) hides
the cards whose id, title and caption do not contain what is typed. ``out/present.html``, the
presenter (:mod:`bsviz.app.present`), is written beside it and linked from its header.
"""

from __future__ import annotations

import html
from pathlib import Path

from bsviz.app.present import page_style
from bsviz.figures.description import FigureSpec
from bsviz.figures.i18n import N_, Texts, language_of
from bsviz.figures.notation import plain_text, to_mathml, to_unicode

_ = Texts("bsviz")  # the gallery's own strings (bsviz/locale/<lang>/LC_MESSAGES/bsviz.po)

DOCUMENTS = {
    "hovey": N_("Hovey — B-Spline Geometry"),
    "sederberg": N_("Sederberg — Chapter 5, B-spline curves (polar form)"),
    "cao": "Cao — Courbes de Bézier et B-splines",
    "extra": N_("Beyond the documents"),
}
CHAPTERS = {
    ("hovey", "1"): N_("Chapter 1 — Basis functions"),
    ("hovey", "2"): N_("Chapter 2 — B-spline curves"),
    ("hovey", "3"): N_("Chapter 3 — Curves from sample points"),
    ("hovey", "4"): N_("Chapter 4 — NURBS"),
    ("hovey", "5"): N_("Chapter 5 — Surfaces and volumes"),
}

STYLE = """
body{font:20px/1.45 "DejaVu Sans",Verdana,sans-serif;margin:0;background:#fff;color:#111}
header{background:#0b1f4d;color:#fff;padding:1rem 1.5rem}
header h1{margin:0;font-size:2rem}
header p{margin:.3rem 0 0}
main{padding:0 1.5rem 2rem}
h2{font-size:1.7rem;border-bottom:3px solid #0b1f4d}
h3{font-size:1.35rem;margin-top:1.6rem}
.grid{display:grid;gap:1.2rem;
  grid-template-columns:repeat(auto-fill,minmax(min(360px,100%),1fr))}
figure{margin:0;min-width:0;border:2px solid #333;border-radius:6px;padding:.6rem;
  background:#fafafa}
figure.failed{border-color:#b00020;background:#fff0f0}
figure img{width:100%;height:auto;background:#fff;border:1px solid #bbb}
figcaption{margin-top:.4rem;overflow-wrap:anywhere}
.id{font-family:"DejaVu Sans Mono",monospace;font-weight:bold}
.src{color:#333;font-size:.9rem}
.steps{display:flex;gap:.3rem;overflow-x:auto;margin-top:.4rem}
.steps img{height:90px;width:auto}
a{color:#0b3d91}
header a{color:#fff}
nav.toc{padding:.4rem 1.5rem;background:#eef1f8;border-bottom:2px solid #0b1f4d}
nav.toc ul{margin:.2rem 0;padding-left:1.2rem}
nav.toc>ul{columns:2 22rem}
nav.toc li{break-inside:avoid}
.filter{display:flex;gap:.6rem;align-items:center;margin:.8rem 0 0}
.filter input{font:inherit;padding:.3rem .5rem;width:min(30rem,100%);border:2px solid #333;
  border-radius:4px}
[hidden]{display:none!important}
math{font-size:1em}
@media (max-width:600px){
  body{font-size:18px}
  main{padding:0 .6rem 1rem}
  .grid{grid-template-columns:minmax(0,1fr)}
}
"""

#: After :data:`STYLE` when the figures were built with ``--theme dark``: the page as dark as
#: its images (the figures' background, #232323), text and links light.
DARK_STYLE = """
body{background:#1a1a1a;color:#e8e8e8}
header,nav.toc{background:#0d1b33;color:#e8e8e8}
h2{border-bottom-color:#5aa9ff}
figure{border-color:#555;background:#232323}
figure.failed{border-color:#ff6f6f;background:#3a1f1f}
figure img{background:#232323;border-color:#444}
.src{color:#bbb}
a{color:#8fc1ff}
nav.toc{border-bottom-color:#5aa9ff}
.filter input{background:#2a2a2a;color:#e8e8e8;border-color:#888}
"""


def _chapter(spec: FigureSpec) -> tuple[str, str]:
    doc = spec.source.document
    number = spec.source.figure.split(".")[0] if "." in spec.source.figure else ""
    if (doc, number) in CHAPTERS:
        return doc, _(CHAPTERS[doc, number])
    return doc, _("Chapter {number}", number=number) if number else _("Figures")


def _card(spec: FigureSpec, out: Path) -> str:
    e = html.escape
    png = f"{spec.id}.png"
    gif = out / f"{spec.id}.gif"
    page = out / f"{spec.id}.html"
    shown = f"{spec.id}.gif" if gif.exists() else png
    full, movie, rotate = _("full image"), _("animation"), _("rotate in 3-D")
    links = [f'<a href="{e(png)}">{e(full)}</a>']
    if gif.exists():
        links.append(f'<a href="{e(spec.id)}.gif">{e(movie)}</a>')
    if page.exists():
        links.append(f'<a href="{e(spec.id)}.html">{e(rotate)}</a>')
    steps = sorted((out / spec.id).glob("step-*.png")) if (out / spec.id).is_dir() else []
    strip = ""
    if steps:
        strip = (
            '<div class="steps">'
            + "".join(
                f'<a href="{e(spec.id)}/{e(s.name)}"><img src="{e(spec.id)}/{e(s.name)}" '
                f'alt="{e(spec.id)} {e(s.stem)}" loading="lazy"></a>'
                for s in steps
            )
            + "</div>"
        )
    lang = language_of(spec.source.document)  # the figure's texts may differ from the page's
    return (
        f'<figure id="{e(spec.id)}" lang="{lang}" data-search="{e(_search_text(spec))}">'
        f'<a href="{e(png)}"><img src="{e(shown)}" '
        f'alt="{e(to_unicode(spec.title))}" loading="lazy"></a>'
        f'<figcaption><span class="id">{e(spec.id)}'
        f"</span> — <b>{to_mathml(spec.title)}</b><br>{to_mathml(spec.caption)}<br>"
        f'<span class="src">{e(str(spec.source))} · {" · ".join(links)}</span></figcaption>'
        f"{strip}</figure>"
    )


def _search_text(spec: FigureSpec) -> str:
    """What the filter box searches: id, title and caption, lowercase, in source and Unicode."""
    return " ".join((spec.id.lower(), plain_text(spec.title), plain_text(spec.caption)))


def _anchor(*parts: str) -> str:
    """A section's anchor; ``doc-``/``ch-`` prefixes keep it apart from the figure ids."""
    return "-".join(p.replace(" ", "_") for p in parts)


FILTER_SCRIPT = """<script>
(() => {
  const box = document.getElementById('filter'), count = document.getElementById('shown');
  const cards = [...document.querySelectorAll('figure[data-search]')];
  function apply() {
    const words = box.value.toLowerCase().split(/\\s+/).filter(Boolean);
    let shown = 0;
    for (const c of cards) {
      const hit = words.every(w => c.dataset.search.includes(w));
      c.hidden = !hit; shown += hit;
    }
    for (const group of document.querySelectorAll('[data-group]'))
      group.hidden = !group.querySelector('figure[data-search]:not([hidden])');
    count.textContent = words.length ? shown + ' of ' + cards.length + ' shown' : '';
  }
  box.addEventListener('input', apply);
  apply();
})();
</script>"""


def _failed_card(spec: FigureSpec, error: str) -> str:
    e = html.escape
    return (
        f'<figure id="{e(spec.id)}" class="failed"><figcaption><span class="id">{e(spec.id)}'
        f"</span> — <b>{e(spec.title)}</b><br><b>not built: the last build of this figure "
        f"failed</b> ({e(error)})</figcaption></figure>"
    )


def gallery_html(figures: list[FigureSpec], out: Path, failed: dict | None = None) -> str:
    """The page for the figures whose PNG exists in ``out``; those in ``failed`` ({id: error})
    are shown as failed, without their (removed) image."""
    out = Path(out)
    failed = failed or {}
    present = [f for f in figures if f.id in failed or (out / f"{f.id}.png").exists()]
    e = html.escape
    parts = []
    toc = []
    for doc, title in DOCUMENTS.items():
        mine = [f for f in present if f.source.document == doc]
        if not mine:
            continue
        doc_anchor = _anchor("doc", doc)
        parts.append(f'<section id="{e(doc_anchor)}" data-group><h2>{e(_(title))}</h2>')
        chapters: dict[str, list[FigureSpec]] = {}
        for f in mine:
            chapters.setdefault(_chapter(f)[1], []).append(f)
        toc_chapters = []
        for k, (chapter, specs) in enumerate(chapters.items(), 1):
            ch_anchor = _anchor("ch", doc, str(k))
            parts.append(
                f'<div id="{e(ch_anchor)}" data-group><h3>{e(chapter)}</h3><div class="grid">'
            )
            parts.extend(
                _failed_card(s, failed[s.id]) if s.id in failed else _card(s, out) for s in specs
            )
            parts.append("</div></div>")
            toc_chapters.append(
                f'<li><a href="#{e(ch_anchor)}">{e(chapter)}</a> ({len(specs)})</li>'
            )
        parts.append("</section>")
        toc.append(
            f'<li><a href="#{e(doc_anchor)}">{e(_(title))}</a><ul>{"".join(toc_chapters)}</ul></li>'
        )
    page_title = _("bsviz gallery")
    heading = _("bsviz — B-splines, rebuilt from the mathematics")
    count = _("{count} figures. Click a figure for the full image.", count=len(present))
    presenter = ' <a href="present.html">Presenter mode</a>: one figure per screen, → or a clicker.'
    return (
        f"<!DOCTYPE html><html lang='{language_of('bsviz')}'><head><meta charset='utf-8'>"
        "<meta name='viewport' content='width=device-width, initial-scale=1'>"
        f"<title>{e(page_title)}</title><style>{page_style(STYLE, DARK_STYLE)}</style></head><body>"
        f"<header><h1>{e(heading)}</h1>"
        f"<p>{e(count)}{presenter}</p>"
        '<p class="filter"><label for="filter">Filter</label>'
        '<input id="filter" type="search" placeholder="id, title or caption: knot insertion, '
        'hovey-1." autocomplete="off"><span id="shown" aria-live="polite"></span></p></header>'
        f'<nav class="toc" aria-label="Contents"><ul>{"".join(toc)}</ul></nav>'
        f"<main>{''.join(parts)}</main>{FILTER_SCRIPT}</body></html>\n"
    )


def write_gallery(figures: list[FigureSpec], out, failed: dict | None = None) -> Path:
    """Write ``out/index.html`` and the presenter ``out/present.html`` atomically; return the
    gallery's path."""
    from bsviz.app.present import write_presenter
    from bsviz.files import write_atomically

    path = Path(out) / "index.html"
    text = gallery_html(figures, Path(out), failed)
    write_atomically(path, lambda tmp: Path(tmp).write_text(text, encoding="utf-8"))
    write_presenter(figures, out)
    title_3d_pages(figures, out)
    return path


def title_3d_pages(figures: list[FigureSpec], out) -> None:
    """Title each 3-D page ``out/<id>.html`` with its figure's id, title and caption."""
    from bsviz.render.html3d import heading_html, set_heading

    for spec in figures:
        page = Path(out) / f"{spec.id}.html"
        if page.exists():
            set_heading(
                page,
                f"{spec.id} — {to_unicode(spec.title)}",
                heading_html(spec.id, to_mathml(spec.title), to_mathml(spec.caption)),
            )
