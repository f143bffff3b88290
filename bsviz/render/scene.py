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
from bsviz.figures.layout import MARGIN, Frame2D  # noqa: E402, F401
from bsviz.render.primitives import (  # noqa: E402
    add_polyline,
    dashes,
    lift,
    lines_mesh,
    make_plotter,
    ring,
    screen_text,
    tick_text,
    ticks,
)


def _draw_axes_2d(plotter, frame: Frame2D, view: View2D) -> None:
    xs = [t for t in ticks(view.xlim, view.xticks) if view.xlim[0] <= t <= view.xlim[1]]
    ys = [t for t in ticks(view.ylim, view.yticks) if view.ylim[0] <= t <= view.ylim[1]]
    x0, x1 = view.xlim
    y0, y1 = view.ylim
    grid = [np.array([[x, y0, -1], [x, y1, -1]]) for x in xs]
    grid += [np.array([[x0, y, -1], [x1, y, -1]]) for y in ys]
    if grid:
        plotter.add_mesh(lines_mesh(grid), color=style.GRID, line_width=1)
    box = np.array([[x0, y0, 0.5], [x1, y0, 0.5], [x1, y1, 0.5], [x0, y1, 0.5], [x0, y0, 0.5]])
    tick = 7 * frame.scale
    marks = [np.array([[x, y0, 0.5], [x, y0 - tick, 0.5]]) for x in xs]
    marks += [np.array([[x0, y, 0.5], [x0 - tick, y, 0.5]]) for y in ys]
    plotter.add_mesh(lines_mesh([box, *marks]), color="#303030", line_width=1.5)
    fs = 13
    for x in xs:
        px, py = frame.to_px(x, y0)
        screen_text(plotter, tick_text(x), px, py - 12, fs, "#202020", valign="top")
    for y in ys:
        px, py = frame.to_px(x0, y)
        screen_text(plotter, tick_text(y), px - 12, py, fs, "#202020", halign="right")
    cx, _ = frame.to_px(sum(view.xlim) / 2, y0)
    screen_text(plotter, view.xlabel, cx, frame.y0 - 45, 15, "#202020", valign="top")
    _, cy = frame.to_px(x0, sum(view.ylim) / 2)
    screen_text(plotter, view.ylabel, frame.x0 - 62, cy, 15, "#202020", angle=90)


def _draw_layer_2d(plotter, frame: Frame2D, layer, z: float) -> None:
    s = frame.scale
    if isinstance(layer, Polyline):
        add_polyline(plotter, layer, lift(layer.points, z), lambda p: dashes(p, 10 * s, 6 * s))
    elif isinstance(layer, Markers):
        r = layer.size / 2 * s
        inner = r - 2.2 * s if layer.hollow else 0.0
        discs = [ring(tuple(p), r, inner) for p in lift(layer.points, z)]
        plotter.add_mesh(pv.merge(discs), color=layer.color, lighting=False, opacity=layer.opacity)
    elif isinstance(layer, Label):
        px, py = frame.to_px(float(layer.position[0]), float(layer.position[1]))
        px, py = px + layer.offset[0], py + layer.offset[1]
        if layer.circled or layer.boxed:
            center = (*frame.to_data(px, py), z)
            r = (layer.size * 0.95) * s
            plotter.add_mesh(ring(center, r, 0.0), color="white", lighting=False)
            plotter.add_mesh(ring(center, r, r - 2 * s), color=layer.color, lighting=False)
        screen_text(plotter, layer.text, px, py, layer.size, layer.color)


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
        bcolor="white",
        border=True,
        size=(0.24, 0.05 * len(entries)),
        loc="upper right",
        face="line",
        font_family="arial",
    )


def _placed_labels(scene: Scene, frame: Frame2D) -> list:
    """The scene's layers with every label moved apart from the others and into the plot box.

    Labels never overlap each other (:func:`bsviz.figures.layout.spread_labels`) and never leave the
    plot rectangle, whatever offsets the figure asked for.
    """
    import dataclasses

    from bsviz.figures.layout import spread_labels

    layers = list(scene.layers)
    index = [k for k, layer in enumerate(layers) if isinstance(layer, Label)]
    if not index:
        return layers
    anchors = np.array([frame.to_px(*map(float, layers[k].position[:2])) for k in index])
    offsets = np.array([layers[k].offset for k in index], dtype=float)
    gap = 1.7 * max(layers[k].size for k in index)
    markers = [m for m in layers if isinstance(m, Markers) and len(m.points)]
    obstacles = [frame.to_px(*map(float, p[:2])) for m in markers for p in m.points]
    offsets = np.array(
        spread_labels(anchors, offsets, min_gap=gap, obstacles=obstacles, clearance=0.9 * gap)
    )
    pos = anchors + offsets
    pad = 0.9 * gap / 1.7
    pos[:, 0] = np.clip(pos[:, 0], frame.x0 + pad, frame.x1 - pad)
    pos[:, 1] = np.clip(pos[:, 1], frame.y0 + pad, frame.y1 - pad)
    for k, (dx, dy) in zip(index, pos - anchors, strict=True):
        layers[k] = dataclasses.replace(layers[k], offset=(float(dx), float(dy)))
    return layers


def render_scene_2d(scene: Scene, plotter: pv.Plotter) -> Frame2D:
    view = scene.view
    frame = Frame2D.fit(view, scene.size, bool(scene.title))
    if view.axes:
        _draw_axes_2d(plotter, frame, view)
    for k, layer in enumerate(_placed_labels(scene, frame)):
        _draw_layer_2d(plotter, frame, layer, z=1.0 + 0.05 * k)
    if scene.title and "\n" in scene.title:  # a walk step's narration, wrapped: smaller, on top
        screen_text(
            plotter, scene.title, scene.size[0] / 2, scene.size[1] - 4, 14, "#202020", valign="top"
        )
    elif scene.title:
        screen_text(plotter, scene.title, scene.size[0] / 2, scene.size[1] - 30, 18, "#202020")
    if scene.legend:
        _draw_legend(plotter, scene)
    _set_camera_2d(plotter, frame)
    return frame


def draw_scene(scene: Scene, plotter: pv.Plotter):
    """Draw ``scene`` into ``plotter`` (used by the PNG writer and by live windows)."""
    if isinstance(scene.view, View2D):
        return render_scene_2d(scene, plotter)
    from bsviz.render.scene3d import render_scene_3d

    return render_scene_3d(scene, plotter)


def scene_image(scene: Scene) -> np.ndarray:
    """Render ``scene`` offscreen and return the RGB image (height, width, 3)."""
    plotter = make_plotter(scene.size)
    try:
        draw_scene(scene, plotter)
        return plotter.screenshot(return_img=True)
    finally:
        plotter.close()


def render_scene(scene: Scene, path) -> None:
    """Render ``scene`` into the PNG file ``path``."""
    from PIL import Image

    Image.fromarray(scene_image(scene)).save(path, format="PNG")


def render_panels(panels, path) -> None:
    """Several scenes side by side in one PNG (rows of ``panels.cols``)."""
    from PIL import Image

    images = [scene_image(s) for s in panels.scenes]
    h = max(i.shape[0] for i in images)
    w = max(i.shape[1] for i in images)
    cols = panels.cols
    rows = -(-len(images) // cols)
    sheet = np.full((rows * h, cols * w, 3), 255, dtype=np.uint8)
    for k, img in enumerate(images):
        r, c = divmod(k, cols)
        sheet[r * h : r * h + img.shape[0], c * w : c * w + img.shape[1]] = img
    Image.fromarray(sheet).save(path, format="PNG")
