"""Presenter mode: ``out/present.html``, one figure per screen, for a projector and a clicker.

Written by ``bsviz build`` beside the gallery (``out/index.html`` links to it). Each screen fills
the window: the figure as large as it fits, its id and title, and its caption in large type. A
figure built with ``--walks`` has its construction steps (``out/<id>/step-NN.png``) as further
screens, each with its narration in large type: the same sentences ``bsviz walk`` prints (the
figure's :class:`~bsviz.figures.description.Walk`).

Keys: → / PageDown / Space / Enter the next step or figure, ← / PageUp / Backspace / Shift+Space
back (clickers send PageDown and PageUp), ↓ / ↑ the next / previous figure skipping steps,
Home / End the first / last screen, F full screen. The address follows: ``present.html#hovey-1.9``
is a figure, ``#sederberg-5.6/2`` its step 2; opening such an address shows that screen.

Offline from file://: the style, the script and the data are inline; the images are the files of
``out`` beside it, linked relatively. No network, no CDN.
"""

from __future__ import annotations

import html
import json
from pathlib import Path

from bsviz.figures.description import FigureSpec
from bsviz.figures.i18n import Texts, language_of
from bsviz.figures.notation import to_mathml, to_unicode

_ = Texts("bsviz")  # the presenter's own strings, as the gallery's (bsviz/locale/*/bsviz.po)


def page_style(base: str, dark: str) -> str:
    """``base`` CSS, followed by ``dark`` when the current theme is dark (``--theme dark``)."""
    from bsviz.figures import style

    return base + (dark if style.THEME == "dark" else "")


STYLE = """
*{box-sizing:border-box}
html,body{height:100%;margin:0}
body{font:22px/1.35 "DejaVu Sans",Verdana,sans-serif;background:#fff;color:#111;
  display:flex;flex-direction:column;overflow:hidden}
#top{display:flex;justify-content:space-between;align-items:baseline;gap:1rem;
  padding:.4rem 1rem;background:#0b1f4d;color:#fff;font-size:clamp(18px,2.2vw,34px)}
#top a{color:#fff;font-size:.6em}
#heading{font-weight:bold;overflow:hidden;text-overflow:ellipsis;white-space:nowrap}
#where{font-size:.7em;white-space:nowrap}
#stage{flex:1;min-height:0;display:flex;align-items:center;justify-content:center;padding:.4rem}
#stage img{max-width:100%;max-height:100%;object-fit:contain}
#text{padding:.5rem 1.2rem .8rem;font-size:clamp(20px,2.4vw,40px);border-top:3px solid #0b1f4d;
  max-height:38vh;overflow:auto}
#text.step{font-size:clamp(24px,3.2vw,54px);background:#fff8e1}
#source{font-size:.55em;color:#333;margin-top:.3rem}
#help{position:fixed;right:.6rem;bottom:.3rem;font-size:14px;color:#555}
math{font-size:1em}
"""
DARK_STYLE = """
body{background:#1a1a1a;color:#e8e8e8}
#top{background:#0d1b33}
#text{border-top-color:#5aa9ff}
#text.step{background:#2e2a1c}
#source{color:#bbb}
#help{color:#999}
"""

SCRIPT = r"""
(() => {
  const slides = JSON.parse(document.getElementById('slides').textContent);
  const ui = JSON.parse(document.getElementById('ui').textContent);  // in the page's language
  const img = document.getElementById('figure'), heading = document.getElementById('heading');
  const text = document.getElementById('text'), where = document.getElementById('where');
  let f = 0, s = 0;  // figure index; step (0: the figure itself, 1..n: its walkthrough)
  const last = i => slides[i].steps.length;

  function fromHash() {
    const h = decodeURIComponent(location.hash.replace(/^#/, ''));
    const m = h.match(/^(.*?)(?:\/(\d+))?$/);
    const i = slides.findIndex(x => x.id === m[1]);
    if (i < 0) return false;
    f = i; s = Math.min(Math.max(m[2] ? +m[2] : 0, 0), last(i));
    return true;
  }

  function show() {
    const x = slides[f], step = s ? x.steps[s - 1] : null;
    img.src = step ? step.src : x.src;
    img.alt = x.alt + (step ? ', ' + ui.step + ' ' + s : '');
    heading.innerHTML = x.heading;
    text.className = step ? 'step' : '';
    text.innerHTML = step
      ? '<b>' + step.label + '.</b> ' + step.html
      : x.caption + '<div id="source">' + x.source + '</div>';
    where.textContent = (f + 1) + '/' + slides.length
      + (last(f) ? ' · ' + ui.step + ' ' + s + '/' + last(f) : '');
    document.title = x.id + (step ? ' ' + ui.step + ' ' + s : '') + ' — ' + ui.title;
    const hash = '#' + x.id + (s ? '/' + s : '');
    if (location.hash !== hash) history.replaceState(null, '', hash);
    const next = s < last(f) ? x.steps[s].src : (slides[f + 1] || {}).src;
    if (next) new Image().src = next;  // preload: the clicker never waits
  }

  function forward() {
    if (s < last(f)) s++; else if (f < slides.length - 1) { f++; s = 0; }
    show();
  }
  function back() {
    if (s > 0) s--; else if (f > 0) { f--; s = last(f); }
    show();
  }
  function figure(d) { f = Math.min(Math.max(f + d, 0), slides.length - 1); s = 0; show(); }

  document.addEventListener('keydown', ev => {
    if (ev.altKey || ev.ctrlKey || ev.metaKey) return;
    const k = ev.key;
    if (k === 'ArrowRight' || k === 'PageDown' || k === 'Enter' || (k === ' ' && !ev.shiftKey))
      forward();
    else if (k === 'ArrowLeft' || k === 'PageUp' || k === 'Backspace' || k === ' ') back();
    else if (k === 'ArrowDown') figure(+1);
    else if (k === 'ArrowUp') figure(-1);
    else if (k === 'Home') { f = 0; s = 0; show(); }
    else if (k === 'End') { f = slides.length - 1; s = last(f); show(); }
    else if (k === 'f' || k === 'F') {
      if (document.fullscreenElement) document.exitFullscreen();
      else document.documentElement.requestFullscreen().catch(() => {});
    } else return;
    ev.preventDefault();
  });
  window.addEventListener('hashchange', () => { if (fromHash()) show(); });
  if (!slides.length) { text.textContent = ui.empty; return; }
  fromHash();
  show();
})();
"""


def _narration(spec: FigureSpec, count: int) -> tuple[list[str], list[str]]:
    """The sentences of the figure's walk (as ``bsviz walk`` prints them), ``count`` of them,
    and each step's label in the figure's language ("Step 2/4", "Étape 2/4": its frame heading
    without the sentence)."""
    from bsviz.app.walk import walk_of

    try:
        walk = walk_of(spec)
        sentences = list(walk.narration)
        heads = [walk.label(s) for s in range(1, min(count, walk.count) + 1)]
    except Exception:  # a walk that fails to compute still shows its images
        sentences, heads = [], []
    heads += [f"{s}/{count}" for s in range(len(heads) + 1, count + 1)]
    return (sentences + [""] * count)[:count], heads[:count]


def slides(figures: list[FigureSpec], out: Path) -> list[dict]:
    """One entry per figure whose PNG exists in ``out``, with its steps found beside it."""
    out = Path(out)
    e = html.escape
    result = []
    for spec in figures:
        if not (out / f"{spec.id}.png").exists():
            continue
        gif = out / f"{spec.id}.gif"
        folder = out / spec.id
        steps = sorted(folder.glob("step-*.png")) if folder.is_dir() and spec.steps else []
        sentences, heads = _narration(spec, len(steps)) if steps else ([], [])
        result.append(
            {
                "id": spec.id,
                "src": gif.name if gif.exists() else f"{spec.id}.png",
                "alt": to_unicode(spec.title),
                "heading": f"{e(spec.id)} — {to_mathml(spec.title)}",
                "caption": to_mathml(spec.caption),
                "source": e(str(spec.source)),
                "steps": [
                    {
                        "src": f"{spec.id}/{p.name}",
                        "html": to_mathml(text),
                        "text": text,
                        "label": head,
                    }
                    for p, text, head in zip(steps, sentences, heads, strict=True)
                ],
            }
        )
    return result


def presenter_html(figures: list[FigureSpec], out: Path) -> str:
    """The presenter page for the figures built in ``out``."""
    data = json.dumps(slides(figures, out), ensure_ascii=False)
    data = data.replace("<", "\\u003c")  # nothing in the data can close the script element
    title = _("bsviz presenter")
    ui = {"step": _("step"), "title": title, "empty": _("No figures built yet: run bsviz build.")}
    words = json.dumps(ui, ensure_ascii=False).replace("<", "\\u003c")
    keys = _("→ / PageDown next · ← / PageUp back · ↓ ↑ figure · Home End · F")
    back = _("gallery")  # not inside an f-string: pybabel does not extract from those
    return (
        f"<!DOCTYPE html><html lang='{language_of('bsviz')}'><head><meta charset='utf-8'>"
        "<meta name='viewport' content='width=device-width, initial-scale=1'>"
        f"<title>{html.escape(title)}</title><style>{page_style(STYLE, DARK_STYLE)}</style>"
        "</head><body>"
        '<div id="top"><span id="heading"></span><span id="where"></span>'
        f'<a href="index.html">{html.escape(back)}</a></div>'
        '<div id="stage"><img id="figure" alt=""></div><div id="text"></div>'
        f'<div id="help">{html.escape(keys)}</div>'
        f'<script type="application/json" id="ui">{words}</script>'
        f'<script type="application/json" id="slides">{data}</script>'
        f"<script>{SCRIPT}</script></body></html>\n"
    )


def write_presenter(figures: list[FigureSpec], out) -> Path:
    """Write ``out/present.html`` atomically and return its path."""
    from bsviz.files import write_atomically

    path = Path(out) / "present.html"
    text = presenter_html(figures, Path(out))
    write_atomically(path, lambda tmp: Path(tmp).write_text(text, encoding="utf-8"))
    return path
