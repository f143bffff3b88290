"""SVG and PDF output, for slides and print, with text kept as text.

- Graphs, recursion diagrams and tables: matplotlib writes SVG and PDF natively (the writer picks
  the format from the file's suffix); SVG text stays ``<text>`` (``svg.fonttype: none``), PDF
  text is DejaVu Sans embedded as TrueType (``pdf.fonttype: 42``), so it can be searched and
  copied.
- PyVista scenes, 2-D and 3-D: VTK's GL2PS exporter (``Plotter.save_graphic``). Under VTK's
  OpenGL2 back end GL2PS writes every text actor (labels, ticks, titles) as text but captures the
  3-D props, which is all the geometry, as one raster image at the scene's pixel size; the raster
  is the same picture as the PNG. The exporter's SVG is read back (the image and the texts) and
  written out again: as SVG with the image embedded as PNG and each text a ``<text>`` in DejaVu
  Sans, or as a PDF page through matplotlib with the raster at one pixel per point and the texts
  placed where GL2PS put them.
- Several scenes side by side (:class:`Panels`) and animation flip-book sheets are laid out as in
  their PNGs (:mod:`bsviz.render.scene`, :mod:`bsviz.render.animate`), each cell as above.
"""

from __future__ import annotations

import base64
import html
import io
import re
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from bsviz.figures.description import Animation, Diagram, Graph, Panels, Scene, Table

FONT = "DejaVu Sans, Helvetica, Arial, sans-serif"
VECTOR_RC = {"svg.fonttype": "none", "svg.hashsalt": "bsviz", "pdf.fonttype": 42}
SVG_NS = "{http://www.w3.org/2000/svg}"
XLINK_HREF = "{http://www.w3.org/1999/xlink}href"


@dataclass
class Text:
    """One text of a GL2PS export, in its pixel coordinates (y down)."""

    x: float
    y: float
    text: str
    size: float
    color: str
    anchor: str = "middle"  # SVG text-anchor: start, middle, end
    dy: float = 0.0  # baseline below y
    angle: float = 0.0  # SVG rotation about (x, y), degrees clockwise


@dataclass
class Graphic:
    """A scene as GL2PS exported it: its size in pixels, the raster of its geometry, its texts."""

    width: int
    height: int
    image: np.ndarray | None = None  # (h, w, 3 or 4) uint8
    texts: list[Text] = field(default_factory=list)


def scene_graphic(scene: Scene) -> Graphic:
    """Draw ``scene`` offscreen and export it through GL2PS."""
    from bsviz.render.scene import draw_scene, make_plotter

    plotter = make_plotter(scene.size)
    try:
        draw_scene(scene, plotter)
        with tempfile.TemporaryDirectory(prefix="bsviz-gl2ps-") as folder:
            path = Path(folder) / "scene.svg"
            plotter.save_graphic(path, title="bsviz", raster=True, painter=True)
            return parse_gl2ps_svg(path.read_text(encoding="utf-8"))
    finally:
        plotter.close()


def parse_gl2ps_svg(svg: str) -> Graphic:
    """The raster image and the texts of an SVG written by GL2PS."""
    from PIL import Image

    root = ET.fromstring(svg)
    _, _, width, height = (float(v) for v in root.get("viewBox").split())
    graphic = Graphic(int(round(width)), int(round(height)))
    for node in root.iter():
        if node.tag == f"{SVG_NS}image":
            href = node.get(XLINK_HREF) or node.get("href") or ""
            if href.startswith("data:image/png;base64,"):
                data = base64.b64decode(href.split(",", 1)[1])
                graphic.image = np.asarray(Image.open(io.BytesIO(data)).convert("RGB"))
        elif node.tag == f"{SVG_NS}text" and (node.text or "").strip():
            rotate = re.match(r"rotate\(\s*([-\d.e]+)", node.get("transform") or "")
            graphic.texts.append(
                Text(
                    x=float(node.get("x", 0)),
                    y=float(node.get("y", 0)),
                    text=node.text,
                    size=float(node.get("font-size", 12)),
                    color=node.get("fill", "#000000"),
                    anchor=node.get("text-anchor", "start"),
                    dy=float(node.get("dy", 0)),
                    angle=float(rotate.group(1)) if rotate else 0.0,
                )
            )
    return graphic


@dataclass
class Sheet:
    """Cells placed on a page: (x, y) of each cell's top-left corner, in pixels."""

    width: int
    height: int
    cells: list[tuple[int, int, Graphic]]
    background: str = "#ffffff"


def grid_sheet(graphics: list[Graphic], cols: int, gap: int = 0, background="#ffffff") -> Sheet:
    """``graphics`` in rows of ``cols``, each cell as large as the largest, ``gap`` around."""
    w = max(g.width for g in graphics)
    h = max(g.height for g in graphics)
    rows = -(-len(graphics) // cols)
    cells = []
    for k, graphic in enumerate(graphics):
        r, c = divmod(k, cols)
        cells.append((gap + c * (w + gap), gap + r * (h + gap), graphic))
    return Sheet(cols * w + (cols + 1) * gap, rows * h + (rows + 1) * gap, cells, background)


def _png_data(image: np.ndarray) -> str:
    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(image).save(buffer, format="PNG", optimize=True)
    return base64.b64encode(buffer.getvalue()).decode("ascii")


def sheet_svg(sheet: Sheet, title: str = "bsviz") -> str:
    """The sheet as SVG: each cell's raster as an embedded PNG, its texts as ``<text>``."""
    e = html.escape
    out = [
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" '
        f'width="{sheet.width}pt" height="{sheet.height}pt" '
        f'viewBox="0 0 {sheet.width} {sheet.height}">',
        f"<title>{e(title)}</title>",
        f'<rect width="{sheet.width}" height="{sheet.height}" fill="{sheet.background}"/>',
    ]
    for x, y, g in sheet.cells:
        out.append(f'<g transform="translate({x},{y})">')
        if g.image is not None:
            out.append(
                f'<image width="{g.image.shape[1]}" height="{g.image.shape[0]}" '
                f'xlink:href="data:image/png;base64,{_png_data(g.image)}"/>'
            )
        for t in g.texts:
            rotate = f' transform="rotate({t.angle:g}, {t.x:g}, {t.y:g})"' if t.angle else ""
            out.append(
                f'<text x="{t.x:g}" y="{t.y:g}" dy="{t.dy:g}" font-size="{t.size:g}" '
                f'fill="{e(t.color)}" text-anchor="{e(t.anchor)}" font-family="{FONT}"{rotate}>'
                f"{e(t.text)}</text>"
            )
        out.append("</g>")
    out.append("</svg>\n")
    return "\n".join(out)


def sheet_pdf(sheet: Sheet, path, title: str = "bsviz") -> None:
    """The sheet as a one-page PDF through matplotlib: one pixel per point, texts as text."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import rc_context
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    with rc_context(VECTOR_RC):
        fig = Figure(figsize=(sheet.width / 72, sheet.height / 72), dpi=72)
        FigureCanvasAgg(fig)
        fig.patch.set_facecolor(sheet.background)
        for x, y, g in sheet.cells:
            if g.image is not None:
                h = g.image.shape[0]
                fig.figimage(g.image, xo=x, yo=sheet.height - y - h, origin="upper")
            for t in g.texts:
                ha = {"start": "left", "middle": "center", "end": "right"}.get(t.anchor, "left")
                va = "baseline"
                if abs(t.dy - t.size / 2) < 0.26 * t.size:
                    va = "center"
                elif t.dy > 0.75 * t.size:
                    va = "top"
                fig.text(
                    (x + t.x) / sheet.width,
                    1 - (y + t.y) / sheet.height,
                    t.text,
                    fontsize=t.size,
                    color=t.color,
                    ha=ha,
                    va=va,
                    rotation=-t.angle,
                    rotation_mode="anchor",
                    family="DejaVu Sans",
                )
        fig.savefig(path, format="pdf", dpi=72, metadata={"CreationDate": None, "Title": title})


def _scenes_sheet(content) -> Sheet:
    if isinstance(content, Scene):
        return grid_sheet([scene_graphic(content)], 1)
    if isinstance(content, Panels):
        return grid_sheet([scene_graphic(s) for s in content.scenes], content.cols)
    from bsviz.render.animate import SHEET_GAP

    graphics: dict[int, Graphic] = {}
    for k in content.sheet:
        if k not in graphics:
            graphics[k] = scene_graphic(content.frames[k])
    return grid_sheet(
        [graphics[k] for k in content.sheet], content.sheet_cols, SHEET_GAP, "#c8c8c8"
    )


def render_vector(content, path, fmt: str) -> None:
    """Write ``content`` to ``path`` as ``fmt`` (``"svg"`` or ``"pdf"``); the path's suffix
    must be ``fmt``'s (matplotlib chooses the writer by it)."""
    import matplotlib

    if fmt not in ("svg", "pdf"):
        raise ValueError(f"render_vector writes svg or pdf, not {fmt}")
    if isinstance(content, Graph | Diagram | Table):
        from bsviz.render.graphs import render_diagram, render_graph
        from bsviz.render.tables import render_table

        draw = {Graph: render_graph, Diagram: render_diagram}.get(type(content), render_table)
        with matplotlib.rc_context(VECTOR_RC):
            draw(content, path)
        return
    if isinstance(content, Scene | Panels | Animation):
        sheet = _scenes_sheet(content)
        if fmt == "svg":
            Path(path).write_text(sheet_svg(sheet), encoding="utf-8")
        else:
            sheet_pdf(sheet, path)
        return
    raise TypeError(f"no renderer for {type(content).__name__}")
