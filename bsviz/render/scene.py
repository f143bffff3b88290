"""PyVista offscreen rendering of :class:`~bsviz.figures.description.Scene` descriptions.

Plane scenes use a parallel camera looking down −z whose window is computed from the view's data
limits, so a data point's pixel is known exactly: markers are circles of a fixed pixel radius,
dashes have a fixed pixel length, labels sit a fixed number of pixels from their anchor, and the
axes (frame, ticks, tick labels) are drawn as geometry and text at computed pixels. No camera is
ever reset from data bounds. 3-D scenes are drawn by :mod:`bsviz.render.scene3d`.
"""

from __future__ import annotations

from bsviz.display import offscreen_without_display

offscreen_without_display()  # before VTK is imported

import numpy as np  # noqa: E402
import pyvista as pv  # noqa: E402

from bsviz.figures import style  # noqa: E402
from bsviz.figures.description import Label, Markers, Polyline, Scene, View2D  # noqa: E402
from bsviz.figures.layout import (  # noqa: E402, F401
    MARGIN,
    TITLE_LINE_SPACING,
    TITLE_SIZE,
    Frame2D,
    panel_layout,
    ring_radius,
    title_drop,
    ylabel_x,
)
from bsviz.figures.placement import prepare_scene  # noqa: E402
from bsviz.figures.theming import themed_content  # noqa: E402
from bsviz.render.primitives import (  # noqa: E402
    add_stroke,
    lift,
    make_plotter,
    ring_mesh,
    scaled_size,
    screen_text,
    shared_plotter,
    snapshot,
    stroke_mesh,
    tick_text,
    ticks,
)

__all__ = [
    "draw_scene",
    "live_window_size",
    "make_plotter",
    "render_panels",
    "render_scene",
    "scene_image",
]


def _draw_axes_2d(plotter, frame: Frame2D, view: View2D) -> None:
    xs = [t for t in ticks(view.xlim, view.xticks) if view.xlim[0] <= t <= view.xlim[1]]
    ys = [t for t in ticks(view.ylim, view.yticks) if view.ylim[0] <= t <= view.ylim[1]]
    x0, x1 = view.xlim
    y0, y1 = view.ylim
    s = frame.scale
    grid = [np.array([[x, y0, -1], [x, y1, -1]]) for x in xs]
    grid += [np.array([[x0, y, -1], [x1, y, -1]]) for y in ys]
    if grid:  # the grid is background: 1.2 px, lighter than any content line
        plotter.add_mesh(stroke_mesh(grid, 0.6 * s), color=style.GRID, lighting=False)
    e = 1.0 * s  # half the frame's 2-px width: the corners close
    box = np.array(
        [[x0 - e, y0, 0.5], [x1 + e, y0, 0.5], [x1, y0, 0.5], [x1, y1 + e, 0.5], [x1, y1, 0.5]]
    )
    box = [box[:2], box[2:4], np.array([[x1 + e, y1, 0.5], [x0 - e, y1, 0.5]])]
    box.append(np.array([[x0, y1 + e, 0.5], [x0, y0 - e, 0.5]]))
    tick = 7 * s
    marks = [np.array([[x, y0, 0.5], [x, y0 - tick, 0.5]]) for x in xs]
    marks += [np.array([[x0, y, 0.5], [x0 - tick, y, 0.5]]) for y in ys]
    plotter.add_mesh(stroke_mesh([*box, *marks], 1.0 * s), color=style.FRAME, lighting=False)
    fs = 13
    for x in xs:
        px, py = frame.to_px(x, y0)
        screen_text(plotter, tick_text(x), px, py - 12, fs, style.TEXT, valign="top")
    corner = bool(xs) and abs(xs[0] - x0) < 1e-9 * max(1.0, abs(x0))
    drawn = []  # (text, pixel y of its middle) of each y tick label
    for y in ys:
        px, py = frame.to_px(x0, y)
        if corner and abs(y - y0) < 1e-9 * max(1.0, abs(y0)):
            # the corner's y label sits above the corner, clear of the x label below it
            screen_text(plotter, tick_text(y), px - 12, py + 1, fs, style.TEXT, "right", "bottom")
            drawn.append((tick_text(y), py + 14))
            continue
        screen_text(plotter, tick_text(y), px - 12, py, fs, style.TEXT, halign="right")
        drawn.append((tick_text(y), py))
    cx, _ = frame.to_px(sum(view.xlim) / 2, y0)
    screen_text(plotter, view.xlabel, cx, frame.y0 - 45, 15, style.TEXT, valign="top")
    _, cy = frame.to_px(x0, sum(view.ylim) / 2)
    lx = ylabel_x(frame.x0, cy, view.ylabel, drawn)
    screen_text(plotter, view.ylabel, lx, cy, 15, style.TEXT, angle=90)


def _draw_layer_2d(plotter, frame: Frame2D, layer, z: float) -> None:
    s = frame.scale
    if isinstance(layer, Polyline):
        add_stroke(plotter, layer, lift(layer.points, z), s)
    elif isinstance(layer, Markers):
        if not len(layer.points):
            return
        r = layer.size / 2 * s
        inner = r - 2.2 * s if layer.hollow else 0.0
        mesh = ring_mesh(lift(layer.points, z), r, inner)
        plotter.add_mesh(mesh, color=layer.color, lighting=False, opacity=layer.opacity)
    elif isinstance(layer, Label):
        px, py = frame.to_px(float(layer.position[0]), float(layer.position[1]))
        px, py = px + layer.offset[0], py + layer.offset[1]
        if layer.circled or layer.boxed:
            center = (*frame.to_data(px, py), z)
            r = ring_radius(layer) * s
            plotter.add_mesh(ring_mesh([center], r, 0.0), color=style.BACKGROUND, lighting=False)
            ring = ring_mesh([center], r, r - 2 * s)
            plotter.add_mesh(ring, color=layer.color, lighting=False)
        screen_text(plotter, layer.text, px, py, layer.size, layer.color)


def draw_title(plotter, scene: Scene) -> None:
    r"""The title (one line per ``\n``), centred, its top 10 px below the image's top edge
    (and :func:`~bsviz.figures.layout.title_drop` more under an accented capital)."""
    screen_text(
        plotter,
        scene.title,
        scene.size[0] / 2,
        scene.size[1] - 10 - title_drop(scene.title),
        scene.title_size or TITLE_SIZE,
        style.TEXT,
        valign="top",
        line_spacing=TITLE_LINE_SPACING,
    )


def _set_camera_2d(plotter, frame: Frame2D) -> None:
    cam = plotter.camera
    plotter.camera_position = [(frame.cx, frame.cy, 50.0), (frame.cx, frame.cy, 0.0), (0, 1, 0)]
    cam.parallel_projection = True
    cam.parallel_scale = frame.height * frame.scale / 2
    cam.clipping_range = (1.0, 200.0)


def _draw_legend(plotter, scene: Scene) -> None:
    entries = [
        (layer.label, layer.color) for layer in scene.layers if getattr(layer, "label", None)
    ]
    if not entries:
        return
    plotter.add_legend(
        entries,
        bcolor=style.BACKGROUND,
        border=True,
        size=(0.24, 0.05 * len(entries)),
        loc="upper right",
        face="line",
        font_family="arial",
    )


def render_scene_2d(scene: Scene, plotter: pv.Plotter) -> Frame2D:
    """Draw a plane scene; its labels exactly where :func:`prepare_scene` put them.

    A scene that was not prepared where it was described (e.g. built by hand in a test) is
    prepared here by that same function; nothing else moves a label.
    """
    scene = prepare_scene(scene)
    view = scene.view
    frame = Frame2D.fit(view, scene.size, scene.title, scene.title_size)
    if view.axes:
        _draw_axes_2d(plotter, frame, view)
    for k, layer in enumerate(scene.layers):
        _draw_layer_2d(plotter, frame, layer, z=1.0 + 0.05 * k)
    if scene.title:
        draw_title(plotter, scene)
    if scene.legend:
        _draw_legend(plotter, scene)
    _set_camera_2d(plotter, frame)
    return frame


def draw_scene(scene: Scene, plotter: pv.Plotter):
    """Draw ``scene`` into ``plotter`` (used by the PNG writer and by live windows), in the
    current theme (:func:`~bsviz.figures.theming.themed_content`)."""
    scene = themed_content(scene)
    if isinstance(scene.view, View2D):
        return render_scene_2d(scene, plotter)
    from bsviz.render.scene3d import render_scene_3d

    return render_scene_3d(scene, plotter)


def scene_image(scene: Scene) -> np.ndarray:
    """Render ``scene`` offscreen and return the RGB image (height, width, 3).

    The process's one plotter is reused (:func:`bsviz.render.primitives.shared_plotter`), at
    the size of the scene as prepared: preparing a scene that was not (``bsviz view``, a scene
    built by hand) fits its canvas to its content, which may change its size.
    """
    if isinstance(scene.view, View2D):
        scene = prepare_scene(themed_content(scene))
    else:  # a 3-D canvas is fitted to its content too
        from bsviz.render.scene3d import fitted_scene

        scene = fitted_scene(scene)
    plotter = shared_plotter(scene.size)
    draw_scene(scene, plotter)
    return snapshot(plotter)


def live_window_size(scene: Scene) -> tuple[int, int]:
    """The pixels of a live window showing plane ``scene``: its PNG's, at the current ``--scale``
    (the scene as :func:`scene_image` prepares it, whose canvas may be fitted to its content)."""
    return scaled_size(prepare_scene(themed_content(scene)).size)


def render_scene(scene: Scene, path) -> None:
    """Render ``scene`` into the PNG file ``path``."""
    from PIL import Image

    Image.fromarray(scene_image(scene)).save(path, format="PNG")


def background_rgb() -> tuple[int, int, int]:
    """The theme's background colour as 0–255 RGB (the fill of sheets and gaps)."""
    c = style.NAMED.get(style.BACKGROUND, style.BACKGROUND)
    return tuple(int(c[k : k + 2], 16) for k in (1, 3, 5))


def render_panels(panels, path) -> None:
    """Several scenes side by side in one PNG (rows of ``panels.cols``)."""
    from PIL import Image

    images = [scene_image(s) for s in panels.scenes]
    width, height, corners = panel_layout([(i.shape[1], i.shape[0]) for i in images], panels.cols)
    sheet = np.full((height, width, 3), background_rgb(), dtype=np.uint8)
    for img, (x, y) in zip(images, corners, strict=True):
        sheet[y : y + img.shape[0], x : x + img.shape[1]] = img
    Image.fromarray(sheet).save(path, format="PNG")
