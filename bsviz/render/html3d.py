"""Interactive 3-D pages: a surface figure as a self-contained ``out/<id>.html``.

The page is vtk.js with the scene's meshes embedded (trame-pyvista's exporter): it opens from
file://, needs no network, and rotates with the mouse or a finger. Extra ``html`` installs it.
Each page is titled with its figure's id (and, once the gallery is written, its title and caption:
:func:`set_heading`) and links back to the gallery ``index.html`` beside it.
"""

from __future__ import annotations

import html
import importlib.util
import re
import sys
from pathlib import Path

from bsviz.errors import BsvizError
from bsviz.figures.description import Scene, View3D


def check_html_support() -> None:
    """Raise a one-line error when the exporter (trame-pyvista) is missing."""
    if importlib.util.find_spec("trame_pyvista") is None:
        raise BsvizError("--html needs trame-pyvista: pip install 'bsviz[html]'")


def has_page(content) -> bool:
    """Whether a figure gets an interactive page: the 3-D scenes."""
    return isinstance(content, Scene) and isinstance(content.view, View3D)


HEADING_STYLE = (
    "position:fixed;z-index:10;top:0;left:0;right:0;margin:0;padding:.4rem .8rem;"
    "background:rgba(255,255,255,.9);color:#111;border-bottom:2px solid #0b1f4d;"
    'font:18px/1.35 "DejaVu Sans",Verdana,sans-serif'
)
#: The bar under ``--theme dark``: Hovey's page colour, light text, a light link.
DARK_HEADING_STYLE = HEADING_STYLE.replace(
    "background:rgba(255,255,255,.9);color:#111;border-bottom:2px solid #0b1f4d;",
    "background:rgba(35,35,35,.92);color:#eeeeee;border-bottom:2px solid #8fb4ff;",
)
_START, _END = "<!--bsviz-heading-->", "<!--/bsviz-heading-->"


def heading_html(figure_id: str, title_html: str = "", caption_html: str = "") -> str:
    """The bar on top of a 3-D page: a link back to the gallery, the id, title and caption."""
    from bsviz.figures import style

    e = html.escape
    dark = style.THEME == "dark"
    bar = DARK_HEADING_STYLE if dark else HEADING_STYLE
    link = ' style="color:#9cc3ff"' if dark else ""
    title = f" — <b>{title_html}</b>" if title_html else ""
    caption = f'<br><span style="font-size:.85em">{caption_html}</span>' if caption_html else ""
    return (
        f"<header id='bsviz-heading' style='{bar}'>"
        f'<a href="index.html#{e(figure_id)}"{link}>← gallery</a> '
        f'<span style="font-family:monospace;font-weight:bold">{e(figure_id)}</span>{title}'
        f"{caption}</header>"
    )


# vtk.js empties <body> when it starts, so the bar waits in a <template> and a small script puts it
# back whenever it is missing
_KEEP = (
    "<script>(() => { const put = () => { if (!document.body || document.getElementById("
    "'bsviz-heading')) return; document.body.appendChild(document.getElementById("
    "'bsviz-heading-template').content.cloneNode(true)); };"
    " new MutationObserver(put).observe(document.documentElement, {childList: true,"
    " subtree: true}); addEventListener('DOMContentLoaded', put); })();</script>"
)


def with_heading(page: str, title: str, heading: str) -> str:
    """``page`` with the document title ``title`` and the bar ``heading`` (replacing any earlier
    one)."""
    page = re.sub(
        r"<title>.*?</title>",
        lambda _: f"<title>{html.escape(title)}</title>",
        page,
        count=1,
        flags=re.S,
    )
    page = re.sub(re.escape(_START) + ".*?" + re.escape(_END), "", page, flags=re.S)
    block = f'{_START}<template id="bsviz-heading-template">{heading}</template>{_KEEP}{_END}'
    return re.sub(r"</head>", lambda m: block + m.group(), page, count=1)


def set_heading(path: Path, title: str, heading: str) -> None:
    """Give the page at ``path`` the document title ``title`` and the bar ``heading``."""
    from bsviz.files import write_atomically

    path = Path(path)
    page = with_heading(path.read_text(encoding="utf-8"), title, heading)
    write_atomically(path, lambda tmp: Path(tmp).write_text(page, encoding="utf-8"))


def write_page(content: Scene, path: Path, title: str | None = None, heading: str | None = None):
    """Write the interactive page of a 3-D scene to ``path``, atomically.

    ``title`` and ``heading`` default to the figure id (the file's stem) with a link back.
    """
    from bsviz.files import write_atomically
    from bsviz.render.scene import draw_scene, make_plotter

    check_html_support()
    path = Path(path)
    plotter = make_plotter(content.size)
    try:
        draw_scene(content, plotter)

        def export(tmp):
            # trame parses sys.argv for its server options (-p/--port, ...): the program's own
            # arguments (pytest's -p, a lesson's flags) must not reach it
            argv, sys.argv = sys.argv, sys.argv[:1]
            try:
                plotter.trame.export_html(tmp)
            finally:
                sys.argv = argv
            page = Path(tmp).read_text(encoding="utf-8")
            page = with_heading(page, title or path.stem, heading or heading_html(path.stem))
            Path(tmp).write_text(page, encoding="utf-8")

        write_atomically(path, export)
    finally:
        plotter.close()
