"""PyVista rendering of 3-D scenes (surfaces, nets, points) in matplotlib's camera convention.

Hovey's figures were drawn with matplotlib's 3-D axes, so a view is given as matplotlib gives it:
(elevation, azimuth) in degrees, data limits per axis and a *box aspect* (matplotlib's default
4 : 4 : 3). The renderer maps the data box onto a world box of that aspect (each axis scaled on
its own), points the camera at the box centre from the direction

    d = (cos el · cos az, cos el · sin az, sin el)

with z up, and draws matplotlib's furniture itself: the three back panes in light grey with grid
lines at the ticks, tick marks and tick labels on the front edges, axis titles. The camera is
always set explicitly, never reset from data bounds. Text is placed in pixels, at the projection
of its 3-D anchor, with DejaVu Sans (the font of the plane scenes).

Unlike matplotlib, VTK hides what lies behind an opaque pane, so a view's limits are widened to
cover every layer (:func:`covering_view`): the panes sit on the far side of the box and the data
inside it, so no pane can occlude data. Tick labels are placed beyond their tick marks and axis
titles beyond the tick labels, by measured text extents; a tick label that would pile onto
another axis's label at a shared corner is dropped. Translucent patches are blended by depth
peeling (also under the SSAA render pass, which otherwise disables it).

Control points are hollow circles of a fixed pixel size (rings facing the camera), evaluation
points dark dots with a white rim (visible on any patch colour), dashed lines have a fixed dash
length measured on the screen, so foreshortened segments keep their dashes.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pyvista as pv
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (the FreeType text renderer)
from vtkmodules.vtkRenderingCore import vtkTextProperty, vtkTextRenderer

from bsviz.figures import style
from bsviz.figures.description import Label, Markers, Polyline, Scene, Surface, View3D
from bsviz.figures.layout import TITLE_LINE_SPACING
from bsviz.render.axis_texts import (
    MAX_PUSH,
    AxisText,
    corner_ends,
    hits_disc,
    one_per_value,
    relaxed,
    title_fraction,
    unpiled,
)
from bsviz.render.frame3d import Frame3D, dashes_screen, project
from bsviz.render.peeling import PEELS, disable_peeling, enable_peeling  # noqa: F401
from bsviz.render.primitives import (
    FONT_FILE,
    LINE_SCALE,
    MIN_WIDTH,
    add_polyline,
    lift,
    lines_mesh,
    ring_mesh,
    screen_text,
    shared_plotter,
    snapshot,
    tick_text,
    ticks,
)

PANE = "#f2f2f2"
PANE_EDGE = "#c8c8c8"
GRID_3D = "#d4d4d4"
AXIS = "#202020"
TICK_FONT, TITLE_FONT = 10, 12
TICK_IN, TICK_OUT = 3.0, 6.0  # tick marks: pixels inside and outside the box edge
TICK_GAP, TITLE_GAP = 4.0, 10.0  # pixels between tick mark and label, labels and axis title
# labels of two axes closer than this (pixels side by side, and stacked) at a corner are pushed
# apart: side by side "1 0" reads "10", stacked "0" over "1" reads as two labels (matplotlib)
WIDEN = 0.04  # a limit widened to cover the data leaves this fraction of the extent as margin
EVAL_RADIUS, EVAL_RIM = 3.2, 1.4  # evaluation points: dot radius and white rim (pixels)
DENSE_EVAL = (2.3, 1.0)  # the same on grids of more than 5 × 5 points
EVAL_COLOR = "#0b0b3b"
RING_WIDTH = 2.0  # pixels: the stroke of a hollow control-point circle
# final-image line widths (pixels); VTK lines are drawn LINE_SCALE wider under SSAA
AXIS_WIDTH = MIN_WIDTH  # the axis lines and tick marks
AXIS_LIFT = 1.5  # pixels the axis lines and ticks sit outside the box edge that carries them
PANE_WIDTH = 1.2  # pane edges and grid lines: background, lighter than any content line
ISOLINE_WIDTH = 1.2  # the white isoparametric lines on a patch
FIT_MARGIN = 14.0  # pixels kept free around the fitted box and its axis texts
TITLE_FONTS = (18, 14)  # a scene title's font size: large images, and images ≤ SMALL pixels high
NARRATION_FONT, NARRATION_TOP = 14, 8  # a walk step's narration (a title with line breaks)
SMALL = 500
MAX_FIT = 1.6  # the fit magnifies (or shrinks) the matplotlib-like framing at most this much
FIT_PASSES = 3  # texts keep their pixel size, so the fit converges in a few passes
# the role of a Markers layer that is fitted, not drawn: a walk's steps carry the marker rings
# of every step, so they share one camera and the axis texts sit still (figures.walks.morphs)
EXTENT = "extent"


def title_font(size) -> int:
    """The font size of a scene title in an image of ``size`` (a flip-book panel's is smaller)."""
    return TITLE_FONTS[0] if size[1] > SMALL else TITLE_FONTS[1]


def title_band(size, title=None, lines: int = 0) -> float:
    """Pixels kept above the fitted content for a scene title (56 at font size 18); a walk
    step's wrapped narration (``title`` with line breaks, drawn at font 14 from
    ``NARRATION_TOP`` px below the top) keeps the height of ``lines`` lines (the walk's
    longest title, ``Scene.title_lines``; its own if it has more) and 10 px under it: the steps
    of one walk keep one camera, and a walk of two-line titles no band of three."""
    band = 2.4 * title_font(size) + 13.0
    if isinstance(title, str) and "\n" in title:
        lines = max(title.count("\n") + 1, lines)
        text = "\n".join([title] + ["Ag"] * (lines - title.count("\n") - 1))
        height = text_extent(text, NARRATION_FONT, TITLE_LINE_SPACING)[1]
        band = max(band, height + NARRATION_TOP + 10 - FIT_MARGIN)
    return band


def _layer_points(layer) -> np.ndarray | None:
    if isinstance(layer, Surface):
        return np.asarray(layer.points, dtype=float).reshape(-1, 3)
    if isinstance(layer, Polyline | Markers):
        P = np.asarray(layer.points, dtype=float)
        return P if P.ndim == 2 and P.shape[1] == 3 else None
    return None


def covering_view(view: View3D, layers) -> View3D:
    """``view`` with each axis limit widened, where needed, to cover every layer's points.

    matplotlib draws data outside its 3-D limits over the panes; VTK's opaque panes would hide
    it (Hovey Table 5.2 has P_02 and P_31 at z = −3 under a z = −2 floor). A limit the data
    passes is moved beyond the data by ``WIDEN`` of the axis extent; limits that already cover
    the data, and the ticks, are kept.
    """
    clouds = [P for P in map(_layer_points, layers) if P is not None and len(P)]
    if not clouds:
        return view
    P = np.concatenate(clouds)
    lo, hi = P.min(axis=0), P.max(axis=0)
    changes = {}
    for k, name in enumerate(("xlim", "ylim", "zlim")):
        a, b = (float(v) for v in getattr(view, name))
        pad = WIDEN * (b - a)
        na = min(a, lo[k] - pad) if lo[k] < a - 1e-9 * (b - a) else a
        nb = max(b, hi[k] + pad) if hi[k] > b + 1e-9 * (b - a) else b
        if (na, nb) != (a, b):
            changes[name] = (na, nb)
    return dataclasses.replace(view, **changes) if changes else view


def text_extent(text: str, size: int, line_spacing: float | None = None) -> tuple[float, float]:
    """Width and height in pixels of ``text`` drawn by :func:`screen_text` at ``size``
    (PyVista's ``add_text`` sets the VTK font size to twice its ``font_size``) and
    ``line_spacing`` (None: VTK's 1.1)."""
    prop = vtkTextProperty()
    prop.SetFontFamilyAsString("File")
    prop.SetFontFile(FONT_FILE)
    prop.SetFontSize(int(size * 2))
    if line_spacing is not None:
        prop.SetLineSpacing(line_spacing)
    bbox = [0, 0, 0, 0]
    vtkTextRenderer.GetInstance().GetBoundingBox(prop, text, bbox, 72)
    return float(bbox[1] - bbox[0] + 1), float(bbox[3] - bbox[2] + 1)


def _to_display(plotter, world_point) -> tuple[float, float]:
    ren = plotter.renderer
    ren.SetWorldPoint(*world_point, 1.0)
    ren.WorldToDisplay()
    x, y, _ = ren.GetDisplayPoint()
    k = style.SCALE  # logical pixels at --scale k (the window is k times larger)
    return float(x) / k, float(y) / k


def _rings(frame: Frame3D, centers, radii, inner=0.0) -> pv.PolyData:
    """Circles (``inner`` 0) or rings facing the camera, one mesh (:func:`ring_mesh`)."""
    return ring_mesh(centers, radii, inner, axes=frame.screen_axes())


def _draw_surface(plotter, layer: Surface, frame: Frame3D) -> None:
    P = frame.world(layer.points)
    grid = pv.StructuredGrid(P[..., 0], P[..., 1], P[..., 2])
    smooth = False
    if layer.normals is not None and not layer.faceted:
        # Normals scale with the inverse box scaling; the structured grid's points are ordered
        # with the first index fastest (Fortran order), like its coordinates.
        N = np.asarray(layer.normals, dtype=float) / frame.scale
        N = N / np.maximum(np.linalg.norm(N, axis=-1, keepdims=True), 1e-300)
        grid.point_data["Normals"] = N.reshape(-1, 3, order="F")
        grid.point_data.active_normals_name = "Normals"
        smooth = True
    plotter.add_mesh(
        grid,
        color=layer.color,
        opacity=layer.opacity,
        smooth_shading=smooth,
        ambient=0.35,
        diffuse=0.7,
        specular=0.05,
        show_edges=False,
    )
    if layer.isolines:
        # a hair in front of the patch, so that depth peeling does not z-fight them into dashes
        Q = frame.toward_camera(P.reshape(-1, 3), 0.002).reshape(P.shape)
        lines = [Q[i, :, :] for i in range(Q.shape[0])] + [Q[:, j, :] for j in range(Q.shape[1])]
        plotter.add_mesh(
            lines_mesh(lines),
            color="white",
            line_width=ISOLINE_WIDTH * LINE_SCALE,
            opacity=0.45,
            lighting=False,
        )
    if layer.points_shown:
        # opaque dark dots with a white rim, just in front of the patch: visible on any colour
        pts = frame.toward_camera(P.reshape(-1, 3), 0.004)
        px = frame.pixel(pts)
        radius, rim = (EVAL_RADIUS, EVAL_RIM) if max(P.shape[:2]) <= 5 else DENSE_EVAL
        rim = _rings(frame, pts, (radius + rim) * px)
        plotter.add_mesh(rim, color=style.BACKGROUND, lighting=False)
        dots = _rings(frame, frame.toward_camera(pts, 0.002), radius * px)
        plotter.add_mesh(dots, color=style.themed(EVAL_COLOR), lighting=False)


def _draw_layer_3d(plotter, layer, frame: Frame3D) -> None:
    if isinstance(layer, Surface):
        _draw_surface(plotter, layer, frame)
    elif isinstance(layer, Polyline):
        points = frame.world(lift(layer.points, 0.0))
        add_polyline(plotter, layer, points, lambda p: dashes_screen(p, plotter))
    elif isinstance(layer, Markers) and layer.role == EXTENT:
        return  # not drawn: the rings of every step of a walk, which its camera fits
    elif isinstance(layer, Markers):
        pts = frame.world(lift(layer.points, 0.0))
        lifted = frame.toward_camera(pts, 0.12)
        px = frame.pixel(lifted)
        r = layer.size / 2 * px
        inner = r - RING_WIDTH * px if layer.hollow else 0.0
        plotter.add_mesh(
            _rings(frame, lifted, r, inner),
            color=layer.color,
            opacity=layer.opacity,
            lighting=False,
        )
    elif isinstance(layer, Label):
        world = frame.world(lift(np.atleast_2d(layer.position), 0.0))[0]
        x, y = _to_display(plotter, world)
        screen_text(
            plotter, layer.text, x + layer.offset[0], y + layer.offset[1], layer.size, layer.color
        )


def _axis_ticks(view: View3D):
    return (
        ticks(view.xlim, view.xticks),
        ticks(view.ylim, view.yticks),
        ticks(view.zlim, view.zticks),
    )


def _draw_axes_3d(plotter, frame: Frame3D, draw: bool = True) -> list:
    """matplotlib's 3-D furniture: back panes, grid lines, front edges with ticks and labels."""
    view, d, B = frame.view, frame.direction, frame.box
    ticks = _axis_ticks(view)
    # the pane perpendicular to axis k lies on the far side from the camera
    far = [B[k] if d[k] < 0 else 0.0 for k in range(3)]
    near = [B[k] - far[k] for k in range(3)]
    visible = [abs(d[k]) < 0.999 for k in range(3)]  # an axis seen end-on is not drawn
    panes, grid = [], []
    eps = 4e-3  # panes sit a hair behind the box so that surfaces lying on it stay in front
    for k in range(3):
        a, b = [i for i in range(3) if i != k]
        behind = far[k] + (eps if d[k] < 0 else -eps)
        c = np.zeros((4, 3))
        c[:, k] = behind
        c[:, a] = [0, B[a], B[a], 0]
        c[:, b] = [0, 0, B[b], B[b]]
        panes.append(c)
        for axis, other in ((a, b), (b, a)):
            for v in ticks[axis]:
                w = (v - frame.lo[axis]) * frame.scale[axis]
                if not -1e-9 <= w <= B[axis] + 1e-9:
                    continue
                seg = np.zeros((2, 3))
                seg[:, k] = (far[k] + behind) / 2
                seg[:, axis] = w
                seg[:, other] = [0, B[other]]
                grid.append(seg)
    faces = np.concatenate([[4, 4 * k, 4 * k + 1, 4 * k + 2, 4 * k + 3] for k in range(3)])
    pane, edge, grey = (style.themed(c) for c in (PANE, PANE_EDGE, GRID_3D))  # in the theme
    if draw:
        plotter.add_mesh(
            pv.PolyData(np.concatenate(panes), faces=faces), color=pane, lighting=False
        )
        edges = [np.vstack([c, c[:1]]) for c in panes]
        plotter.add_mesh(
            lines_mesh(edges), color=edge, line_width=PANE_WIDTH * LINE_SCALE, lighting=False
        )
        if grid:
            plotter.add_mesh(
                lines_mesh(grid), color=grey, line_width=PANE_WIDTH * LINE_SCALE, lighting=False
            )

    frame.apply(plotter)
    center_px = project(plotter, frame.center)[0]
    names = (view.xlabel, view.ylabel, view.zlabel)
    # the edge that carries each axis: x and y on the bottom pane's front edges, z on the
    # vertical edge that projects furthest left (matplotlib's usual choice)
    edges_of = {
        0: (None, near[1], far[2]),
        1: (near[0], None, far[2]),
        2: (near[0], far[1], None),  # matplotlib's z edge in every view of the documents
    }
    axis_lines, tick_marks = [], []
    labels: list[AxisText] = []
    titles = []  # per axis: (AxisText, the title's anchor on the axis, out)
    for k in range(3):
        if not visible[k]:
            continue
        fixed = edges_of[k]
        a = np.array([0.0 if f is None else f for f in fixed])
        b = a.copy()
        a[k], b[k] = 0.0, B[k]
        a_px, b_px = project(plotter, [a, b])
        mid_px = (a_px + b_px) / 2
        along = (b_px - a_px) / max(np.linalg.norm(b_px - a_px), 1e-9)
        # outward direction on screen: away from the box centre, perpendicular to the axis
        out = mid_px - center_px
        out = out - np.dot(out, along) * along
        out = out / max(np.linalg.norm(out), 1e-9)
        # tick marks outward in world space, from the carrying edge away from the box
        outward = np.array(
            [0.0 if i == k else (1.0 if a[i] > B[i] / 2 else -1.0) for i in range(3)]
        )
        outward = outward / np.linalg.norm(outward)
        px = float(frame.pixel((a + b) / 2)[0])
        # the line and its ticks sit AXIS_LIFT pixels outside the box, so a patch lying on a
        # face of the box (the cubes of 5.6, 5.7, the caps) cannot hide them at the shared edge
        lift = AXIS_LIFT * px * outward
        axis_lines.append(np.array([a, b]) + lift)
        values = [v for v in ticks[k] if -1e-9 <= (v - frame.lo[k]) * frame.scale[k] <= B[k] + 1e-9]
        fractions = []
        for v in values:
            p = a.copy()
            p[k] = (v - frame.lo[k]) * frame.scale[k]
            fractions.append(p[k] / B[k])
            inner, outer = p - TICK_IN * px * outward, p + TICK_OUT * px * outward
            tick_marks.append(np.array([inner, outer]) + lift)
            p_px, tip_px = project(plotter, [p, outer])
            text = tick_text(v)
            size = np.array(text_extent(text, TICK_FONT))
            half = abs(out[0]) * size[0] / 2 + abs(out[1]) * size[1] / 2
            d = max(float(np.dot(tip_px - p_px, out)), 0.0) + TICK_GAP + half
            at_end = abs(v - ticks[k][0]) < 1e-12 or abs(v - ticks[k][-1]) < 1e-12
            label = AxisText(k, False, text, p_px + d * out, size, TICK_FONT, at_end)
            label.out, label.half, label.anchor = out, half, p_px
            label.at_corner = min(p[k], B[k] - p[k]) <= 1e-9 * B[k]
            labels.append(label)
        # the title goes between two ticks (the gap nearest the axis's middle), never beside
        # a tick label where it would read as one text with it ("z 0.5")
        f = title_fraction(fractions)
        anchor = a_px + f * (b_px - a_px)
        size = np.array(text_extent(names[k], TITLE_FONT))
        title = AxisText(k, True, names[k], anchor, size, TITLE_FONT)
        title.out = out
        title.half = abs(out[0]) * size[0] / 2 + abs(out[1]) * size[1] / 2
        titles.append((title, anchor, out))
    discs = _obstacles(plotter, frame)
    labels = relaxed(corner_ends(labels), discs)
    for title, anchor, out in titles:
        mine = [lab for lab in labels if lab.axis == title.axis]
        # the furthest extent of this axis's tick labels from the axis line (pixels)
        reach = max(
            (float(np.dot(lab.centre - lab.anchor, out)) + lab.half for lab in mine),
            default=TICK_OUT + TICK_GAP,
        )
        dist = reach + TITLE_GAP + title.half
        for _ in range(MAX_PUSH // 2):  # off any control point ring
            title.centre = anchor + dist * out
            if not any(hits_disc(title, c, r) for c, r in discs):
                break
            dist += 2.0
        labels.append(title)
    kept = one_per_value(unpiled(labels))
    if not draw:
        return kept
    axis = style.themed(AXIS)
    if axis_lines:
        plotter.add_mesh(
            lines_mesh(axis_lines), color=axis, line_width=AXIS_WIDTH * LINE_SCALE, lighting=False
        )
    if tick_marks:
        plotter.add_mesh(
            lines_mesh(tick_marks), color=axis, line_width=AXIS_WIDTH * LINE_SCALE, lighting=False
        )
    for label in kept:
        x, y = label.centre
        screen_text(plotter, label.text, x, y, label.font, style.TEXT)
    return kept


def _obstacles(plotter, frame: Frame3D) -> list[tuple[np.ndarray, float]]:
    """The marker circles (display centre, radius in pixels) axis texts must keep clear of."""
    discs = []
    for points, radius in frame.obstacles:
        for c in project(plotter, frame.world(points)):
            discs.append((c, float(radius)))
    return discs


def content_box(plotter, frame: Frame3D, axes: bool) -> np.ndarray:
    """(x0, y0, x1, y1) display pixels of the box's corners, the axis texts and the marker rings
    of ``frame.obstacles`` (a flip-book's run: those of every frame, so one camera fits all)."""
    B = frame.box
    corners = np.array(
        [[i * B[0], j * B[1], k * B[2]] for i in (0, 1) for j in (0, 1) for k in (0, 1)]
    )
    px = project(plotter, corners)
    lo, hi = px.min(axis=0), px.max(axis=0)
    for centre, radius in _obstacles(plotter, frame):  # a marker ring keeps its whole radius
        lo = np.minimum(lo, centre - radius)
        hi = np.maximum(hi, centre + radius)
    if axes:
        for label in _draw_axes_3d(plotter, frame, draw=False):
            half = np.asarray(label.size) / 2
            lo = np.minimum(lo, np.asarray(label.centre) - half)
            hi = np.maximum(hi, np.asarray(label.centre) + half)
    return np.concatenate([lo, hi])


def fit_frame(plotter, frame: Frame3D, axes: bool, title: bool, lines: int = 0) -> None:
    """Centre the box and its axis texts in the image and magnify them to fill it, leaving
    ``FIT_MARGIN`` pixels (and the title's band): the camera stays explicit, computed from the
    view's limits (not from the data, and never by VTK's reset_camera), so a live view does
    not jump while a point is dragged inside the box; a wrapped title's band holds ``lines``."""
    w, h = frame.size
    top = h - FIT_MARGIN - (title_band(frame.size, title, lines) if title else 0.0)
    for _ in range(FIT_PASSES):
        frame.apply(plotter)
        x0, y0, x1, y1 = content_box(plotter, frame, axes)
        scale = min((w - 2 * FIT_MARGIN) / (x1 - x0), (top - FIT_MARGIN) / (y1 - y0))
        scale = float(np.clip(scale, 1 / MAX_FIT, MAX_FIT))
        centre = np.array([w / 2, (top + FIT_MARGIN) / 2])
        frame.refit(((x0 + x1) / 2 - centre[0], (y0 + y1) / 2 - centre[1]), scale)
    frame.apply(plotter)


def fitted_scene(scene: Scene) -> Scene:
    """``scene`` with its canvas shrunk to its fitted content, as a plane scene's is: the box,
    its axis texts and the title fill the image up to ``FIT_MARGIN`` on every side, instead of
    leaving bands where the canvas's aspect is not the content's (5.5's 900 × 860 canvas had
    70–80 px empty above and below). Never larger than ``scene.size``; a scene already
    fitted (``prepared``) is returned as it is."""
    if scene.prepared or not isinstance(scene.view, View3D):
        return scene
    frame = Frame3D(covering_view(scene.view, scene.layers), scene.size)
    frame.obstacles = marker_obstacles([scene])
    axes = getattr(scene.view, "axes", True)
    plotter = shared_plotter(scene.size)
    fit_frame(plotter, frame, axes, scene.title, scene.title_lines)
    x0, y0, x1, y1 = content_box(plotter, frame, axes)
    W, H = scene.size
    w = x1 - x0 + 2 * FIT_MARGIN
    band = title_band(scene.size, scene.title, scene.title_lines) if scene.title else 0
    h = y1 - y0 + 2 * FIT_MARGIN + band
    if scene.title:  # the title keeps its width (a narration was wrapped to the canvas's)
        w = max(w, text_extent(scene.title, title_font(scene.size))[0] + 2 * FIT_MARGIN)
    w, h = min(W, int(np.ceil(w))), min(H, int(np.ceil(h)))
    if H > SMALL:  # the title's font size stays that of the canvas it was described for
        h = max(h, SMALL + 1)
    return dataclasses.replace(scene, size=(w, h), prepared=True)


def _needs_peeling(scene: Scene) -> bool:
    return any(getattr(layer, "opacity", 1.0) < 1.0 for layer in scene.layers)


def marker_obstacles(scenes) -> list[tuple[np.ndarray, float]]:
    """The marker circles of the scenes' layers, as :attr:`Frame3D.obstacles`."""
    return [
        (lift(layer.points, 0.0), layer.size / 2)
        for scene in scenes
        for layer in scene.layers
        if isinstance(layer, Markers) and len(layer.points)
    ]


def draw_furniture_3d(scene: Scene, plotter: pv.Plotter, obstacles=None) -> Frame3D:
    """The camera fitted to the view, and the axes furniture: everything of a 3-D
    scene but its layers and title (the part the frames of a morph share). Axis texts keep clear of
    ``obstacles`` (default: the scene's own marker circles, :func:`marker_obstacles`)."""
    frame = Frame3D(covering_view(scene.view, scene.layers), scene.size)
    frame.obstacles = marker_obstacles([scene]) if obstacles is None else list(obstacles)
    if _needs_peeling(scene):
        enable_peeling(plotter)
    else:
        disable_peeling(plotter)
    axes = getattr(scene.view, "axes", True)
    fit_frame(plotter, frame, axes, scene.title, scene.title_lines)
    if axes:
        _draw_axes_3d(plotter, frame)
    return frame


def draw_layers_3d(scene: Scene, plotter: pv.Plotter, frame: Frame3D) -> list[str]:
    """Draw the scene's layers in order and its title; returns the names of the actors they
    added."""
    before = set(plotter.renderer.actors)
    for layer in scene.layers:
        _draw_layer_3d(plotter, layer, frame)
    if scene.title and "\n" in scene.title:  # a walk step's narration, wrapped: smaller, on top
        W, H = scene.size
        # at a plane title's line pitch: VTK's 1.1 left 7 px between the lines (20-px digits)
        screen_text(plotter, scene.title, W / 2, H - NARRATION_TOP, NARRATION_FONT, style.TEXT,
                    valign="top", line_spacing=TITLE_LINE_SPACING)  # fmt: skip
    elif scene.title:
        font = title_font(scene.size)
        y = scene.size[1] - FIT_MARGIN - 0.9 * font  # its centre, 30 px down at font size 18
        screen_text(plotter, scene.title, scene.size[0] / 2, y, font, style.TEXT)
    frame.apply(plotter)
    return [name for name in plotter.renderer.actors if name not in before]


def render_scene_3d(scene: Scene, plotter: pv.Plotter) -> Frame3D:
    """Draw a 3-D scene: axes furniture first, then the layers in order, then the camera."""
    frame = draw_furniture_3d(scene, plotter)
    draw_layers_3d(scene, plotter, frame)
    return frame


def shares_furniture(a: Scene, b: Scene) -> bool:
    """Whether ``b`` draws the same camera and axes as ``a`` (its layers and title may differ)."""
    return (
        isinstance(b.view, View3D)
        and tuple(a.size) == tuple(b.size)
        and bool(a.title) == bool(b.title)
        and covering_view(a.view, a.layers) == covering_view(b.view, b.layers)
        and _needs_peeling(a) == _needs_peeling(b)
    )


def furniture_runs(scenes: list[Scene]) -> list[list[int]]:
    """The scenes' indices in runs of consecutive scenes sharing the first one's furniture."""
    runs: list[list[int]] = []
    for k, scene in enumerate(scenes):
        if runs and shares_furniture(scenes[runs[-1][0]], scene):
            runs[-1].append(k)
        else:
            runs.append([k])
    return runs


def frame_images_3d(scenes: list[Scene]) -> list[np.ndarray]:
    """RGB images of the frames of a 3-D animation, updating one scene per run of frames that
    share their furniture (:func:`furniture_runs`): the camera and axes are drawn once, their
    texts kept clear of the control points of every frame of the run (so they do not jump
    from frame to frame), and each frame only replaces the layers' actors."""
    images: list[np.ndarray] = []
    for run in furniture_runs(scenes):
        group = [scenes[k] for k in run]
        plotter = shared_plotter(group[0].size)
        frame = draw_furniture_3d(group[0], plotter, marker_obstacles(group))
        actors: list[str] = []
        for scene in group:
            plotter.suppress_rendering = True
            plotter.remove_actor(actors, render=False)
            actors = draw_layers_3d(scene, plotter, frame)
            images.append(snapshot(plotter))
    return images
