"""The classroom gallery: ``out/index.html``, every built figure grouped by document and chapter.

Self-contained and offline (no script, no CDN, no network: it opens from file://), large type and
high contrast for a projector, one column on a phone.
"""

from __future__ import annotations

import html
from pathlib import Path

from bsviz.figures.description import FigureSpec
from bsviz.figures.i18n import N_, Texts, language_of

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
figure img{width:100%;height:auto;background:#fff;border:1px solid #bbb}
figcaption{margin-top:.4rem;overflow-wrap:anywhere}
.id{font-family:"DejaVu Sans Mono",monospace;font-weight:bold}
.src{color:#333;font-size:.9rem}
.steps{display:flex;gap:.3rem;overflow-x:auto;margin-top:.4rem}
.steps img{height:90px;width:auto}
a{color:#0b3d91}
@media (max-width:600px){
  body{font-size:18px}
  main{padding:0 .6rem 1rem}
  .grid{grid-template-columns:minmax(0,1fr)}
}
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
        f'<figure id="{e(spec.id)}" lang="{lang}"><a href="{e(png)}"><img src="{e(shown)}" '
        f'alt="{e(spec.title)}" loading="lazy"></a><figcaption><span class="id">{e(spec.id)}'
        f"</span> — <b>{e(spec.title)}</b><br>{e(spec.caption)}<br>"
        f'<span class="src">{e(str(spec.source))} · {" · ".join(links)}</span></figcaption>'
        f"{strip}</figure>"
    )


def gallery_html(figures: list[FigureSpec], out: Path) -> str:
    """The page for the figures whose PNG exists in ``out``."""
    out = Path(out)
    present = [f for f in figures if (out / f"{f.id}.png").exists()]
    parts = []
    for doc, title in DOCUMENTS.items():
        mine = [f for f in present if f.source.document == doc]
        if not mine:
            continue
        parts.append(f"<section><h2>{html.escape(_(title))}</h2>")
        chapters: dict[str, list[FigureSpec]] = {}
        for f in mine:
            chapters.setdefault(_chapter(f)[1], []).append(f)
        for chapter, specs in chapters.items():
            parts.append(f"<h3>{html.escape(chapter)}</h3><div class='grid'>")
            parts.extend(_card(s, out) for s in specs)
            parts.append("</div>")
        parts.append("</section>")
    e = html.escape
    title = _("bsviz gallery")
    heading = _("bsviz — B-splines, rebuilt from the mathematics")
    count = _("{count} figures. Click a figure for the full image.", count=len(present))
    return (
        f"<!DOCTYPE html><html lang='{language_of('bsviz')}'><head><meta charset='utf-8'>"
        "<meta name='viewport' content='width=device-width, initial-scale=1'>"
        f"<title>{e(title)}</title><style>{STYLE}</style></head><body>"
        f"<header><h1>{e(heading)}</h1><p>{e(count)}</p></header>"
        f"<main>{''.join(parts)}</main></body></html>\n"
    )


def write_gallery(figures: list[FigureSpec], out) -> Path:
    """Write ``out/index.html`` atomically and return its path."""
    from bsviz.files import write_atomically

    path = Path(out) / "index.html"
    text = gallery_html(figures, Path(out))
    write_atomically(path, lambda tmp: Path(tmp).write_text(text, encoding="utf-8"))
    return path
