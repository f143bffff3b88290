"""A figure as data: what to draw, computed from the mathematics, before any pixel exists.

A lesson function returns one of the *content* types below; ``bsviz.render`` turns it into a PNG
(matplotlib for :class:`Graph` and :class:`Diagram`, PyVista for scenes). In Jupyter a content
object shows as its image (``_repr_png_``, :mod:`bsviz.figures.display`). Tests check the numbers
in these objects directly, without rendering.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from bsviz.errors import BsvizError
from bsviz.figures.display import ShowsInline
from bsviz.figures.i18n import decimal_sign
from bsviz.geometry.curve import BSplineCurve

__all__ = [
    "Source",
    "Series",
    "Panel",
    "Graph",
    "Node",
    "Link",
    "Diagram",
    "Polyline",
    "Markers",
    "Label",
    "Surface",
    "View2D",
    "View3D",
    "EditableCurve",
    "Scene",
    "Panels",
    "Table",
    "Walk",
    "Animation",
    "FigureSpec",
]


@dataclass(frozen=True)
class Source:
    """Where a figure comes from: document key, its figure number and (for Hovey) the PDF page."""

    document: str
    figure: str
    page: int | None = None

    def __str__(self) -> str:
        names = {
            "hovey": "Hovey, B-Spline Geometry",
            "sederberg": "Sederberg, ch. 5",
            "cao": "Cao, Courbes de Bézier et B-splines",
            "extra": "bsviz extra",
        }
        text = f"{names.get(self.document, self.document)}, Fig. {self.figure}"
        return text + (f", PDF p. {self.page}" if self.page else "")


@dataclass
class Series:
    """One graph of a function: y over x.

    ``index`` picks the basis-function colour and line style (one per N_i, the same in every
    figure); ``color``/``linestyle`` override it. ``marker='.'`` draws the samples as dots (Hovey
    draws piecewise constants so, which shows the half-open ends). ``role`` tells tests what a
    series is (e.g. ``"basis"``, ``"sum"``, ``"bernstein"``). ``steps`` draws a piecewise
    constant with a filled dot at the closed (left) end of each piece and a hollow one at the
    open (right) end, Hovey eq. 1.6's T_i ≤ t < T_{i+1}; ``None``: so when every value is 0 or 1.
    """

    x: np.ndarray
    y: np.ndarray
    label: str | None = None
    index: int | None = None
    color: str | None = None
    linestyle: str | None = None
    marker: str | None = None
    linewidth: float | None = None
    role: str = "basis"
    meta: dict = field(default_factory=dict)
    steps: bool | None = None


@dataclass
class Panel:
    """One set of axes."""

    series: list[Series]
    xlabel: str = "$t$"
    ylabel: str = ""
    xlim: tuple[float, float] | None = None
    ylim: tuple[float, float] | None = None
    xticks: list[float] | None = None
    yticks: list[float] | None = None
    legend: bool = False
    legend_columns: int = 1
    decimal: str = field(default_factory=decimal_sign)  # tick labels' decimal sign (i18n)
    title: str | None = None
    xscale: str = "linear"
    yscale: str = "linear"
    knots: list[float] | None = None  # hollow circles under the axis, one per repeat
    equal_aspect: bool = False  # one unit is as long in x as in y (geometry, not a graph)
    minor: float | None = None  # minor grid step on linear axes; None: quarters or automatic
    legend_inside: bool = False  # the legend inside the axes instead of the legend column
    legend_loc: str = "best"  # where inside (matplotlib's loc): a place the data leaves empty;
    # "above": over the axes, outside them, under the panel's title (no room inside)
    note: str | None = None  # a short remark printed in the plot (e.g. a departure from the text)
    # texts in data coordinates, (x, y, text[, ha[, colour]]), e.g. multiplicities over knots
    texts: list[tuple] = field(default_factory=list)


@dataclass
class Graph(ShowsInline):
    """Graphs of functions on one or more panels, stacked in ``rows`` × ``cols``."""

    panels: list[Panel]
    rows: int = 1
    cols: int = 1
    size: tuple[float, float] | None = None  # inches; None: the style's default for the layout
    title: str | None = None  # above all panels (a walk step's narration)
    title_size: float | None = None  # points; None: the graphs' own (a walk's mathtext titles)


@dataclass
class Node:
    """A cell of a recursion diagram at grid position (col, row), row 0 at the top.

    ``degree``/``index`` name N_index^degree (``degree=None`` for a knot cell T_index); ``curve``
    is that basis function sampled on ``Diagram.x`` (drawn as a small graph in the cell).
    """

    col: float
    row: float
    text: str
    degree: int | None = None
    index: int | None = None
    curve: np.ndarray | None = None
    emphasis: str | None = None  # in a walk step: "hidden" (later), "faint" (earlier), "new"


@dataclass
class Link:
    """A dependency of the Cox–de Boor recursion: ``child`` is built from ``parent``.

    ``weight`` is the recursion coefficient of Hovey eq. 1.8 sampled on ``Diagram.x`` (or None
    where the figure shows no coefficient); ``label`` is how it is written on the link.
    """

    child: int
    parent: int
    style: str = "dots"  # "dots" (Fig. 1.5) or "arrow" (Figs. 1.6, 1.9)
    label: str | None = None
    weight: np.ndarray | None = None
    emphasis: str | None = None  # as :attr:`Node.emphasis`


@dataclass
class Diagram(ShowsInline):
    """A symbolic diagram of the recursion: nodes on a grid, links between them, header columns."""

    nodes: list[Node]
    links: list[Link]
    x: np.ndarray | None = None  # the t values of every node's curve
    knots: list[float] | None = None  # the knot vector the curves are drawn on
    columns: list[tuple[str, dict[float, str]]] = field(default_factory=list)  # header, row->text
    banner: str | None = None  # a formula shown above the diagram
    note: str | None = None  # a remark in a corner clear of the cells (what their axes are)
    note_corner: str = "top right"  # or "bottom right"
    col_pitch: float = 2.0  # inches between cell centres
    row_pitch: float = 1.9
    title: str | None = None  # a walk step's narration, above everything
    title_size: float | None = None  # points; None: the diagrams' own (FONT_SIZE + 3)


# -- scenes (rendered by PyVista) ---------------------------------------------------------------


@dataclass
class Polyline:
    """A curve or polygon through ``points`` (k, 2) or (k, 3); ``dashed`` for control polygons.

    ``linestyle`` is ``"solid"``, ``"dashed"`` or ``"dashdot"`` (dashes of a fixed pixel length,
    the pattern running on through the joins); None (the default) means ``"dashed"`` if
    ``dashed`` else ``"solid"``. ``width`` is in pixels of the final image.
    """

    points: np.ndarray
    color: str = "navy"
    width: float = 3.0
    dashed: bool = False
    closed: bool = False
    role: str = "curve"
    label: str | None = None  # a legend entry
    opacity: float = 1.0
    linestyle: str | None = None


@dataclass
class Markers:
    """Points drawn as circles of ``size`` pixels; ``hollow`` circles show what lies beneath."""

    points: np.ndarray
    color: str = "red"
    size: float = 14.0
    hollow: bool = True
    role: str = "control_points"
    label: str | None = None
    opacity: float = 1.0


@dataclass
class Label:
    """Text at a data point; ``circled`` rings it.

    Where it goes is decided once, by :func:`bsviz.figures.placement.prepare_scene`: ``direction``
    (dx, dy) is the side it prefers, ``distance`` the preferred pixels between the point and the
    text (a legacy pixel ``offset`` still works as a preference). After placement ``offset`` is
    the drawn pixel offset of the text's centre and ``placed`` is true; a label made with
    ``placed=True`` (a note the lesson puts in an empty part of the plot) is drawn at its offset.
    """

    position: np.ndarray
    text: str
    color: str = "#202020"
    size: int = 16
    offset: tuple[float, float] = (0.0, 0.0)
    circled: bool = False
    boxed: bool = False
    role: str = "label"
    direction: tuple[float, float] | None = None
    distance: float | None = None
    placed: bool = False


@dataclass
class Surface:
    """A tensor-product patch sampled on a grid: points (n_t, n_u, 3), drawn as a structured grid.

    ``isolines`` draws the grid's parameter lines lightly; ``points_shown`` marks each evaluation
    point as a small dot (Hovey's evaluation points). ``faceted`` shades each cell flat (ignoring
    ``normals``), for coarse evaluations whose point is that the cells are facets.
    """

    points: np.ndarray
    color: str = "#6fa8dc"
    opacity: float = 0.6
    isolines: bool = True
    points_shown: bool = False
    role: str = "surface"
    normals: np.ndarray | None = None  # (n_t, n_u, 3) unit normals for shading; None: computed
    faceted: bool = False


@dataclass
class View2D:
    """A plane view: the data window, ticks and axis labels; equal scales in x and y."""

    xlim: tuple[float, float]
    ylim: tuple[float, float]
    xticks: list[float] | None = None
    yticks: list[float] | None = None
    xlabel: str = "x"
    ylabel: str = "y"
    axes: bool = True
    # pixels above the plot rectangle (under any title); None: layout.MARGIN["top"]. A view
    # whose plot top carries only tick labels keeps just their half height and the air below.
    top_margin: float | None = None
    # labels placed off the horizontal grid lines too (a grid line through a label's middle
    # reads as a strike-through); the vertical ones, across a word, are left to cross it
    labels_off_grid: bool = False


@dataclass
class View3D:
    """A 3-D view in matplotlib's convention: elevation/azimuth in degrees, box limits, ticks."""

    xlim: tuple[float, float]
    ylim: tuple[float, float]
    zlim: tuple[float, float]
    elevation: float = 30.0
    azimuth: float = -60.0
    parallel: bool = False
    xticks: list[float] | None = None
    yticks: list[float] | None = None
    zticks: list[float] | None = None
    zoom: float = 1.0
    box_aspect: tuple[float, float, float] = (4.0, 4.0, 3.0)  # matplotlib's default box
    xlabel: str = "x"
    ylabel: str = "y"
    zlabel: str = "z"


@dataclass(frozen=True)
class EditableCurve:
    """The curve a plane scene was drawn from, and how to draw it again (``bsviz show``).

    A live window moves one control point (:meth:`moved`) and draws the scene ``rebuild``
    returns for the moved curve: curve, polygon and knot markers follow; the rest of the look
    (view, sampling, which layers are shown) is the one ``rebuild`` was made with.
    """

    curve: BSplineCurve
    rebuild: Callable[[BSplineCurve], Scene]

    @property
    def control_points(self) -> np.ndarray:
        """The curve's control points (rows)."""
        return self.curve.control_points

    @property
    def knots(self) -> np.ndarray:
        """The curve's full knot vector."""
        return self.curve.knots

    @property
    def degree(self) -> int:
        """The curve's degree."""
        return self.curve.degree

    def moved(self, index: int, point) -> Scene:
        """The scene of the same curve with control point ``index`` moved to ``point``."""
        P = np.array(self.curve.control_points, dtype=float)
        if not 0 <= index < len(P):
            raise BsvizError(f"control point {index} does not exist (0..{len(P) - 1})")
        P[index] = np.asarray(point, dtype=float)[: P.shape[1]]
        c = self.curve
        return self.rebuild(BSplineCurve(c.knots, c.degree, P, c.weights))


@dataclass
class Scene(ShowsInline):
    """A geometric scene: layers drawn in order, a fixed view, a fixed window size (pixels).

    ``editable`` is set on plane curve scenes whose control points a live window may drag.
    """

    layers: list
    view: View2D | View3D
    size: tuple[int, int] = (1000, 800)
    title: str | None = None
    legend: bool = False
    editable: EditableCurve | None = None
    prepared: bool = False  # labels placed, canvas fitted (bsviz.figures.placement.prepare_scene)
    title_size: float | None = None  # the title's font size (None: layout.TITLE_SIZE)
    title_lines: int = 0  # lines a 3-D walk frame's title band holds: its walk's longest title

    def of_role(self, role: str) -> list:
        """The layers of one role (tests use it to find the curve, the knots, ...)."""
        return [layer for layer in self.layers if getattr(layer, "role", None) == role]


@dataclass
class Panels(ShowsInline):
    """Several scenes side by side (e.g. a before/after pair), ``cols`` across."""

    scenes: list[Scene]
    cols: int = 2


@dataclass
class Table(ShowsInline):
    """A table drawn as an image (e.g. Sederberg Figure 5.11's before/after of a knot insertion).

    ``header`` names the columns, ``rows`` hold the cell texts (``""`` for an empty cell);
    ``highlight`` maps (row, col) to a colour for cells that the text draws attention to.
    """

    header: list[str]
    rows: list[list[str]]
    title: str | None = None
    highlight: dict[tuple[int, int], str] = field(default_factory=dict)
    size: tuple[float, float] | None = None  # inches


@dataclass
class Walk:
    """A construction shown step by step (``bsviz walk``).

    Two forms. Layered: ``scene`` is the complete figure; ``step_of[k]`` says at which step
    layer k appears (0: from the start, as background). Framed: ``frames[s - 1]`` is the content
    of step s (a :class:`Scene`, :class:`Diagram`, :class:`Graph`, :class:`Panels` or
    :class:`Table`), already drawn with earlier steps faint and the new one highlighted; then
    ``scene`` is the last frame and ``step_of`` is empty. ``narration[s - 1]`` is the sentence
    of step s. ``results[s - 1]`` (optional) names the texts step s computes: no earlier frame
    shows them (tests check the descriptions). ``step_title`` heads each frame, filled with
    ``s``, ``count`` and ``text`` (the narration, or ``titles[s - 1]`` when given: a short
    title for a frame whose narration is long): a walk in French gives its own. With
    ``math_titles`` the titles are matplotlib mathtext (``$N_0^1 = t N_0^0$``, indices stacked
    as in the documents), set as written at a size whose sub- and superscripts are not smaller
    than the tick digits (graph and diagram frames: ``bsviz.app.walk.MATH_TITLE_SIZE``).
    ``title_size`` is the font size of a plane frame's title (None: ``layout.TITLE_SIZE``): a
    walk whose labels are larger than that gives its own, so that the title does not read
    small beside them.
    """

    scene: Content
    step_of: list[int]
    narration: list[str]
    frames: list | None = None
    results: list[list[str]] = field(default_factory=list)
    step_title: str = "Step {s}/{count}: {text}"
    titles: list[str] | None = None
    math_titles: bool = False
    title_size: float | None = None

    def heading(self, s: int) -> str:
        """The title of step ``s``'s frame: its number and its title (default: its narration)."""
        text = self.titles[s - 1] if self.titles else self.narration[s - 1]
        return self.step_title.format(s=s, count=self.count, text=text)

    def label(self, s: int) -> str:
        """Step ``s``'s number in the walk's language, without its sentence (``Étape 2/4``)."""
        return self.step_title.format(s=s, count=self.count, text="").rstrip(" :\u00a0")

    @property
    def count(self) -> int:
        """How many steps the walk has."""
        return len(self.narration)


@dataclass
class Animation(ShowsInline):
    """A sequence of scenes played as a movie, and the flip-book sheet a document prints of it.

    ``frames`` are the distinct frames in order; ``sequence`` the order they are played in
    (indices into ``frames``, e.g. forward then back), each shown ``duration_ms``, looping
    ``loop`` times (0: forever). ``sheet`` picks the frames of the printed flip-book, laid out
    ``sheet_cols`` across: the figure's PNG is that sheet, its GIF (and MP4) the movie.
    """

    frames: list[Scene]
    sequence: list[int]
    sheet: list[int]
    sheet_cols: int = 5
    duration_ms: int = 100
    loop: int = 0


Content = Graph | Diagram | Scene | Panels | Table | Animation


class _Translated:
    """A text field of :class:`FigureSpec` read in the current language of its document
    (:func:`bsviz.figures.i18n.translate`, domain = the source's document). The msgid is kept
    in the instance's ``__dict__`` under the field's own name (so ``spec.__dict__`` still
    rebuilds the spec)."""

    def __set_name__(self, owner, name):
        self.name = name

    def __get__(self, spec, owner=None):
        if spec is None:
            raise AttributeError(self.name)  # no default: the field stays required
        from bsviz.figures.i18n import translate

        return translate(spec.__dict__[self.name], spec.source.document)

    def __set__(self, spec, value):
        spec.__dict__[self.name] = value


@dataclass(eq=False)
class FigureSpec:
    """A figure declared by a lesson: title, caption, source, and the function that draws it.

    ``id`` is the source's (``hovey-1.5`` for Hovey's Figure 1.5). ``draw`` returns the content,
    or a construction sketch (anything with ``scene()`` and ``walk()``): then :meth:`make` gives
    its scene and :attr:`steps` its walk, unless ``walk`` names another one. ``data_files`` are
    the inputs ``draw`` read (recorded by :mod:`bsviz.figures.reads`); asked before any
    :meth:`make`, they come from one trial run. ``title`` and ``caption`` read in the language
    of the document (:mod:`bsviz.figures.i18n`); ``draw`` runs with that language active.
    """

    title: str = _Translated()
    caption: str = _Translated()
    source: Source
    draw: Callable[[], object]
    lesson: str = ""
    lesson_path: str = ""
    walk: Callable[[], Walk] | None = None
    id: str = ""
    reads: tuple[str, ...] | None = None  # what the last run of ``draw`` read
    drawn_walk: bool | None = None  # whether ``draw`` returns a construction with steps

    def __post_init__(self) -> None:
        if not self.id:
            self.id = f"{self.source.document}-{self.source.figure}"

    def _run(self):
        from bsviz.figures.i18n import speaking
        from bsviz.figures.reads import recording

        with recording() as reads, speaking(self.source.document):
            try:
                result = self.draw()
            finally:
                self.reads = tuple(sorted(reads))
        is_sketch = hasattr(result, "walk") and hasattr(result, "scene")
        self.drawn_walk = is_sketch and bool(getattr(result, "narration", ()))
        return result

    def make(self) -> Content:
        """The figure's content (a construction sketch's scene)."""
        result = self._run()
        return result.scene() if hasattr(result, "walk") and hasattr(result, "scene") else result

    @property
    def data_files(self) -> tuple[str, ...]:
        """The data files (names under ``data/``) the figure reads."""
        if self.reads is None:
            try:
                self._run()
            except Exception:  # the build reports it when it makes the figure
                pass
        return self.reads

    @property
    def steps(self) -> Callable[[], Walk] | None:
        """A function returning the figure's walk, or None when it has no construction steps."""
        if self.walk is not None:
            return self.walk
        if self.drawn_walk is None:
            try:
                self._run()
            except Exception:  # a figure that fails has no walk to show
                return None
        return self._drawn_walk if self.drawn_walk else None

    def _drawn_walk(self) -> Walk:
        return self._run().walk()
