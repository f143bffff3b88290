"""SVG and PDF output, for slides and print, with text kept as text.

- Graphs, recursion diagrams and tables: matplotlib writes SVG and PDF natively (the writer picks
  the format from the file's suffix); SVG text stays ``<text>`` (``svg.fonttype: none``), PDF
  text is DejaVu Sans embedded as TrueType (``pdf.fonttype: 42``), so it can be searched and
  copied.
- Plane (2-D) scenes: fully vector. The scene's description is drawn again with matplotlib
  (:mod:`bsviz.render.vector2d`) on a page of one point per PNG pixel, through the same
  data-to-pixel map as the PNG's camera: curves, polygons, markers, knot ticks, frame and grid
  are paths, labels, ticks and titles are texts, at the PNG's places, colours and widths.
- 3-D scenes: VTK's GL2PS exporter (``Plotter.save_graphic``). Under VTK's OpenGL2 back end
  GL2PS writes every text actor (labels, ticks, titles) as text but captures the 3-D props, which
  is all the geometry, as one raster image at the scene's pixel size; the raster is the same
  picture as the PNG. Its image is embedded (PNG in SVG, an image XObject in PDF) and its texts
  are placed as text where GL2PS put them.
- Several scenes side by side (:class:`Panels`) and animation flip-book sheets are laid out as in
  their PNGs (:mod:`bsviz.render.scene`, :mod:`bsviz.render.animate`: cells as large as the
  largest, flip-book cells cut to the box of the drawing of every frame, grey gaps), each cell as
  above, on one matplotlib page written as SVG or PDF.

Output is deterministic: no dates (``metadata``), fixed SVG ids (``svg.hashsalt``).
"""

from __future__ import annotations

import base64
import io
import re
import tempfile
import xml.etree.ElementTree as ET
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from bsviz.figures.description import Animation, Diagram, Graph, Panels, Scene, Table, View2D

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
class Cell:
    """One cell of a page: a 3-D scene's GL2PS ``graphic`` or a plane ``scene`` drawn as vector.

    ``(x, y)`` is the cell's top-left corner on the page (pixels, y down); ``window`` = (left,
    bottom, width, height) is the part of the scene's own pixels (y up) the cell shows.
    """

    x: int
    y: int
    window: tuple[float, float, float, float]
    graphic: Graphic | None = None
    scene: Scene | None = None


@dataclass
class Sheet:
    """Cells placed on a page of ``width`` × ``height`` pixels (one point each)."""

    width: int
    height: int
    cells: list[Cell]
    background: str = "#ffffff"


def scene_cell(scene: Scene) -> tuple[Graphic | None, Scene | None, tuple[int, int]]:
    """What a scene's cell holds, and the scene's PNG size: a prepared plane scene (vector), or
    a 3-D scene's GL2PS graphic (raster geometry, texts)."""
    if isinstance(scene.view, View2D):
        from bsviz.figures.placement import prepare_scene

        scene = prepare_scene(scene)
        return None, scene, (int(scene.size[0]), int(scene.size[1]))
    graphic = scene_graphic(scene)
    return graphic, None, (graphic.width, graphic.height)


def grid_sheet(items, cols: int, gap: int = 0, background="#ffffff", windows=None) -> Sheet:
    """``items`` (from :func:`scene_cell`) in rows of ``cols``, each cell as large as the largest
    (or as its ``windows`` entry), ``gap`` around: the layout of the PNG sheets."""
    if windows is None:
        windows = [(0, 0, size[0], size[1]) for _, _, size in items]
    w = int(max(win[2] for win in windows))
    h = int(max(win[3] for win in windows))
    rows = -(-len(items) // cols)
    cells = []
    for k, ((graphic, scene, _), win) in enumerate(zip(items, windows, strict=True)):
        r, c = divmod(k, cols)
        cells.append(Cell(gap + c * (w + gap), gap + r * (h + gap), win, graphic, scene))
    return Sheet(cols * w + (cols + 1) * gap, rows * h + (rows + 1) * gap, cells, background)


def _graphic_into(ax, g: Graphic) -> None:
    """A GL2PS graphic in an axes whose data coordinates are its pixels (y up)."""
    if g.image is not None:
        h, w = g.image.shape[:2]
        ax.imshow(g.image, extent=(0, w, 0, h), origin="upper", interpolation="none", zorder=1)
    for t in g.texts:
        ha = {"start": "left", "middle": "center", "end": "right"}.get(t.anchor, "left")
        va = "baseline"
        if abs(t.dy - t.size / 2) < 0.26 * t.size:
            va = "center"
        elif t.dy > 0.75 * t.size:
            va = "top"
        ax.text(
            t.x,
            g.height - t.y,
            t.text,
            fontsize=t.size,
            color=t.color,
            ha=ha,
            va=va,
            rotation=-t.angle,
            rotation_mode="anchor",
            family="DejaVu Sans",
            parse_math=False,
            zorder=2,
            clip_on=True,
        )


def sheet_figure(sheet: Sheet):
    """The sheet as one matplotlib figure, one point per pixel: an axes per cell."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from bsviz.render.vector2d import draw_scene_2d

    W, H = sheet.width, sheet.height
    fig = Figure(figsize=(W / 72, H / 72), dpi=72)
    FigureCanvasAgg(fig)
    fig.patch.set_facecolor(sheet.background)
    for cell in sheet.cells:
        left, bottom, w, h = cell.window
        ax = fig.add_axes((cell.x / W, 1 - (cell.y + h) / H, w / W, h / H))
        ax.set_facecolor("white")
        for spine in ax.spines.values():
            spine.set_visible(False)
        ax.set_xticks([])
        ax.set_yticks([])
        if cell.scene is not None:
            draw_scene_2d(ax, cell.scene)
        else:
            _graphic_into(ax, cell.graphic)
        ax.set_xlim(left, left + w)
        ax.set_ylim(bottom, bottom + h)
        ax.set_aspect("auto")
    return fig


def write_sheet(sheet: Sheet, path, fmt: str, title: str = "bsviz") -> None:
    """Write the sheet as ``fmt`` (svg or pdf), without dates, so builds are byte-identical."""
    from matplotlib import rc_context

    metadata = {"Date": None, "Title": title}
    if fmt == "pdf":
        metadata = {"CreationDate": None, "Title": title}
    with rc_context(VECTOR_RC):
        fig = sheet_figure(sheet)
        fig.savefig(path, format=fmt, dpi=72, metadata=metadata)


def _flipbook_windows(content: Animation, items) -> list[tuple[float, float, float, float]]:
    """Each flip-book cell's window: the box of the drawing of every chosen frame, as the PNG
    sheet cuts it (:func:`bsviz.render.animate.content_box`, measured on the PNG frames)."""
    from bsviz.render.animate import content_box, frame_images

    images = frame_images(content)
    chosen = [images[k] for k in content.sheet]
    if len({i.shape for i in chosen}) != 1:
        return [(0, 0, size[0], size[1]) for _, _, size in items]
    top, bottom, left, right = content_box(chosen)
    height = chosen[0].shape[0]
    return [(left, height - bottom, right - left, bottom - top)] * len(items)


def _scenes_sheet(content) -> Sheet:
    if isinstance(content, Scene):
        return grid_sheet([scene_cell(content)], 1)
    if isinstance(content, Panels):
        return grid_sheet([scene_cell(s) for s in content.scenes], content.cols)
    from bsviz.render.animate import SHEET_GAP

    made: dict[int, tuple] = {}
    for k in content.sheet:
        if k not in made:
            made[k] = scene_cell(content.frames[k])
    items = [made[k] for k in content.sheet]
    windows = _flipbook_windows(content, items)
    return grid_sheet(items, content.sheet_cols, SHEET_GAP, "#c8c8c8", windows)


_KEPT: dict[int, tuple] = {}


@contextmanager
def sharing_sheet(content):
    """Within the block, the SVG and the PDF of ``content`` share one sheet: each 3-D scene is
    exported through GL2PS once (≈10 s each under load), not once per format."""
    _KEPT[id(content)] = (content, None)
    try:
        yield
    finally:
        _KEPT.pop(id(content), None)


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
        kept = _KEPT.get(id(content))
        shared = kept is not None and kept[0] is content
        sheet = kept[1] if shared and kept[1] is not None else _scenes_sheet(content)
        if shared:
            _KEPT[id(content)] = (content, sheet)
        write_sheet(sheet, path, fmt)
        return
    raise TypeError(f"no renderer for {type(content).__name__}")
