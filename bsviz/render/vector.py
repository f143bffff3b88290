"""SVG and PDF output, for slides and print, with text kept as text.

- Graphs, recursion diagrams and tables: matplotlib writes SVG and PDF natively (the writer picks
  the format from the file's suffix); SVG text stays ``<text>`` (``svg.fonttype: none``), PDF
  text is DejaVu Sans embedded as TrueType (``pdf.fonttype: 42``), so it can be searched and
  copied.
- Plane (2-D) scenes: fully vector. The scene's description is drawn again with matplotlib
  (:mod:`bsviz.render.vector2d`) on a page of one point per PNG pixel, through the same
  data-to-pixel map as the PNG's camera: curves, polygons, markers, knot ticks, frame and grid
  are paths, labels, ticks and titles are texts, at the PNG's places, colours and widths.
- 3-D scenes: the PNG's picture without its texts, embedded as one raster (PNG in SVG, an image
  XObject in PDF), and every text (title, axis names, ticks, labels) as text at its pixel
  (:mod:`bsviz.render.raster3d`, which reads the texts back from VTK's text actors).
- Several scenes side by side (:class:`Panels`) and animation flip-book sheets are laid out as in
  their PNGs (:mod:`bsviz.render.scene`, :mod:`bsviz.render.animate`: cells as large as the
  largest, flip-book cells cut to the box of the drawing of every frame, grey gaps), each cell as
  above, on one matplotlib page written as SVG or PDF.

Output is deterministic: no dates (``metadata``), fixed SVG ids (``svg.hashsalt``).
"""

from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass

from bsviz.figures.description import (
    Animation,
    Diagram,
    Graph,
    Panels,
    Scene,
    Table,
    View2D,
    View3D,
)
from bsviz.figures.layout import panel_layout
from bsviz.render.raster3d import Graphic, frame_graphics, scene_graphic

VECTOR_RC = {"svg.fonttype": "none", "svg.hashsalt": "bsviz", "pdf.fonttype": 42}


@dataclass
class Cell:
    """One cell of a page: a 3-D scene's ``graphic`` (raster, texts) or a plane ``scene``.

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
    a 3-D scene's graphic (raster geometry, texts)."""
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


def panels_sheet(items, cols: int) -> Sheet:
    """A figure's panels (from :func:`scene_cell`) on the page of the PNG
    (:func:`bsviz.figures.layout.panel_layout`: columns and rows fitted to their panels)."""
    width, height, corners = panel_layout([size for _, _, size in items], cols)
    cells = [
        Cell(x, y, (0, 0, size[0], size[1]), graphic, scene)
        for (graphic, scene, size), (x, y) in zip(items, corners, strict=True)
    ]
    return Sheet(width, height, cells)


def _graphic_into(ax, g: Graphic) -> None:
    """A 3-D scene's graphic in an axes whose data coordinates are its pixels (y up): the
    raster of its geometry, and its texts where VTK put them."""
    from bsviz.figures.layout import EM_PER_SIZE

    if g.image is not None:
        ax.imshow(
            g.image,
            extent=(0, g.width, 0, g.height),
            origin="upper",
            interpolation="none",
            zorder=1,
        )
    for t in g.texts:
        ax.text(
            t.x,
            t.y,
            t.text,
            fontsize=t.size * EM_PER_SIZE / 2,  # VTK's size is twice PyVista's font_size
            color=t.color,
            alpha=t.opacity,
            ha=t.halign,
            va=t.valign,
            rotation=t.angle,
            rotation_mode="anchor",
            family="DejaVu Sans",
            parse_math=False,
            linespacing=t.line_spacing,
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
        return panels_sheet([scene_cell(s) for s in content.scenes], content.cols)
    from bsviz.render.animate import SHEET_GAP

    made: dict[int, tuple] = {}
    if all(isinstance(f.view, View3D) for f in content.frames):  # as the PNG's frames
        for k, graphic in frame_graphics(list(content.frames), content.sheet).items():
            made[k] = (graphic, None, (graphic.width, graphic.height))
    for k in content.sheet:
        if k not in made:
            made[k] = scene_cell(content.frames[k])
    items = [made[k] for k in content.sheet]
    windows = _flipbook_windows(content, items)
    return grid_sheet(items, content.sheet_cols, SHEET_GAP, "#c8c8c8", windows)


_KEPT: dict[int, tuple] = {}


@contextmanager
def sharing_sheet(content):
    """Within the block, the SVG and the PDF of ``content`` share one sheet: each scene is
    prepared and each 3-D scene rendered once, not once per format."""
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
        from bsviz.render.diagrams import render_diagram
        from bsviz.render.graphs import render_graph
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
