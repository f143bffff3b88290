"""Plane scenes drawn as vector graphics with matplotlib, the same picture as their PNG.

A :class:`~bsviz.figures.description.Scene` with a :class:`View2D` is drawn into a matplotlib
axes whose data coordinates are the PNG's pixels (origin bottom-left, y up, as VTK's display
coordinates): every point goes through the same :class:`~bsviz.figures.layout.Frame2D` map
``to_px`` that the PyVista camera of :mod:`bsviz.render.scene` realises, and a page of one point
per pixel (72 dpi) keeps every size. What :mod:`bsviz.render.scene` draws, drawn here:

- polylines: one path per layer, its width in points = pixels (at least
  :data:`~bsviz.render.primitives.MIN_WIDTH`), mitred joins, butt ends, dashes cut by the same
  :func:`~bsviz.render.primitives.dash_pattern` (the pattern in pixels runs on through joins);
- markers: discs of radius ``size / 2``, hollow ones a ring 2.2 px wide inside that radius, one
  compound path per layer;
- labels: text centred at ``to_px(position) + offset``, a PyVista font size ``s`` drawn at
  ``EM_PER_SIZE · s`` points (the pixels per em VTK gives it), a circled or boxed label on a
  white disc with a 2-px ring of radius ``1.2 size``;
- axes: grid (1.2 px, :data:`style.GRID`), frame and 7-px ticks (2 px, #303030), tick labels
  (13), axis names (15, the y name turned 90°), and the title (``TITLE_SIZE``, top 10 px below
  the top edge); a legend box in the upper right as PyVista's ``add_legend``.

Layers keep their order (the PNG's depth order: grid, frame, layers, then every text on top).
Texts are matplotlib texts (``parse_math=False``: a ``$`` is a dollar), so SVG keeps them as
``<text>`` and PDF as DejaVu Sans text.
"""

from __future__ import annotations

import numpy as np
from matplotlib.patches import PathPatch, Rectangle
from matplotlib.path import Path as MPath

from bsviz.figures import style
from bsviz.figures.description import Label, Markers, Polyline, Scene
from bsviz.figures.layout import (
    EM_PER_SIZE,
    TITLE_LINE_SPACING,
    TITLE_SIZE,
    Frame2D,
    ring_radius,
    title_drop,
    ylabel_x,
)
from bsviz.figures.placement import prepare_scene
from bsviz.render.primitives import MIN_WIDTH, dash_pattern, pattern_of, tick_text, ticks

FONT_FAMILY = "DejaVu Sans"
#: Every text above all geometry (VTK draws its 2-D text actors over the 3-D props).
TEXT_Z = 10_000
INK = "#202020"
FRAME_INK = "#303030"


def _compound(pieces: list[np.ndarray], closed: bool = False) -> MPath | None:
    verts, codes = [], []
    for P in pieces:
        if len(P) < 2:
            continue
        verts.append(P)
        codes += [MPath.MOVETO] + [MPath.LINETO] * (len(P) - 1)
        if closed:
            verts.append(P[:1])
            codes.append(MPath.CLOSEPOLY)
    if not verts:
        return None
    return MPath(np.concatenate(verts), codes)


def _circles(centres, radius: float) -> MPath:
    unit = MPath.circle((0.0, 0.0), 1.0)
    verts = [unit.vertices * radius + c for c in centres]
    return MPath(np.concatenate(verts), np.tile(unit.codes, len(verts)))


def _stroke(ax, pieces, color, width, z, alpha=1.0, closed=False) -> None:
    path = _compound(pieces, closed)
    if path is None:
        return
    patch = PathPatch(path, fill=False, edgecolor=color, linewidth=width, alpha=alpha, zorder=z)
    patch.set_joinstyle("miter")
    patch.set_capstyle("butt")
    ax.add_patch(patch)


def _text(
    ax, x, y, text, size, color, ha="center", va="center", angle=0.0, linespacing=1.1
) -> None:
    ax.text(
        x,
        y,
        text,
        fontsize=size * EM_PER_SIZE,
        color=color,
        ha=ha,
        va=va,
        rotation=angle,
        rotation_mode="anchor",
        family=FONT_FAMILY,
        parse_math=False,
        linespacing=linespacing,
        zorder=TEXT_Z,
        clip_on=True,
    )


def _axes(ax, frame: Frame2D, view) -> None:
    xs = [t for t in ticks(view.xlim, view.xticks) if view.xlim[0] <= t <= view.xlim[1]]
    ys = [t for t in ticks(view.ylim, view.yticks) if view.ylim[0] <= t <= view.ylim[1]]
    (x0, y0), (x1, y1) = (view.xlim[0], view.ylim[0]), (view.xlim[1], view.ylim[1])
    px = lambda x, y: np.array(frame.to_px(x, y), dtype=float)  # noqa: E731
    grid = [np.array([px(x, y0), px(x, y1)]) for x in xs]
    grid += [np.array([px(x0, y), px(x1, y)]) for y in ys]
    _stroke(ax, grid, style.GRID, 1.2, z=1)
    corners = np.array([px(x0, y0), px(x1, y0), px(x1, y1), px(x0, y1)])
    _stroke(ax, [corners], FRAME_INK, 2.0, z=2, closed=True)
    marks = [np.array([px(x, y0), px(x, y0) - (0, 7)]) for x in xs]
    marks += [np.array([px(x0, y), px(x0, y) - (7, 0)]) for y in ys]
    _stroke(ax, marks, FRAME_INK, 2.0, z=2)
    for x in xs:
        p = px(x, y0)
        _text(ax, p[0], p[1] - 12, tick_text(x), 13, INK, va="top")
    corner = bool(xs) and abs(xs[0] - x0) < 1e-9 * max(1.0, abs(x0))
    drawn = []  # (text, pixel y of its middle) of each y tick label, as render.scene
    for y in ys:
        p = px(x0, y)
        if corner and abs(y - y0) < 1e-9 * max(1.0, abs(y0)):
            _text(ax, p[0] - 12, p[1] + 1, tick_text(y), 13, INK, "right", "bottom")
            drawn.append((tick_text(y), p[1] + 14))
            continue
        _text(ax, p[0] - 12, p[1], tick_text(y), 13, INK, ha="right")
        drawn.append((tick_text(y), p[1]))
    cx = px(sum(view.xlim) / 2, y0)[0]
    _text(ax, cx, frame.y0 - 45, view.xlabel, 15, INK, va="top")
    cy = px(x0, sum(view.ylim) / 2)[1]
    _text(ax, ylabel_x(frame.x0, cy, view.ylabel, drawn), cy, view.ylabel, 15, INK, angle=90)


def _layer(ax, frame: Frame2D, layer, z: float) -> None:
    def to_px(points):
        P = np.asarray(points, dtype=float)[:, :2]
        return np.column_stack(frame.to_px(P[:, 0], P[:, 1]))

    if isinstance(layer, Polyline):
        P = to_px(layer.points)
        if layer.closed:
            P = np.vstack([P, P[:1]])
        pattern = pattern_of(layer)
        pieces = [P] if pattern is None else dash_pattern(P, pattern)
        width = max(float(layer.width), MIN_WIDTH)
        _stroke(ax, pieces, layer.color, width, z, layer.opacity)
    elif isinstance(layer, Markers) and len(layer.points):
        r = layer.size / 2
        C = to_px(layer.points)
        if layer.hollow:
            ring = 2.2 if r > 2.2 else r
            path = _circles(C, r - ring / 2)
            patch = PathPatch(path, fill=False, edgecolor=layer.color, linewidth=ring)
        else:
            patch = PathPatch(_circles(C, r), facecolor=layer.color, edgecolor="none")
        patch.set_alpha(layer.opacity)
        patch.set_zorder(z)
        ax.add_patch(patch)
    elif isinstance(layer, Label):
        p = np.array(frame.to_px(float(layer.position[0]), float(layer.position[1])))
        p = p + np.asarray(layer.offset, dtype=float)
        if layer.circled or layer.boxed:
            r = ring_radius(layer)
            ax.add_patch(PathPatch(_circles([p], r), facecolor="white", edgecolor="none", zorder=z))
            ring = PathPatch(_circles([p], r - 1), fill=False, edgecolor=layer.color, linewidth=2)
            ring.set_zorder(z)
            ax.add_patch(ring)
        _text(ax, p[0], p[1], layer.text, layer.size, layer.color)


def _legend(ax, scene: Scene) -> None:
    entries = [(la.label, la.color) for la in scene.layers if getattr(la, "label", None)]
    if not entries:
        return
    W, H = scene.size
    w, h = 0.24 * W, 0.05 * len(entries) * H
    x, y = W - w - 0.01 * W, H - h - 0.01 * H
    ax.add_patch(
        Rectangle((x, y), w, h, facecolor="white", edgecolor="black", lw=1, zorder=TEXT_Z - 1)
    )
    row = h / len(entries)
    for k, (text, color) in enumerate(entries):
        yc = y + h - (k + 0.5) * row
        ax.plot([x + 6, x + 0.3 * w], [yc, yc], color=color, lw=2, zorder=TEXT_Z - 1)
        size = min(14.0, 0.6 * row) / EM_PER_SIZE
        _text(ax, x + 0.35 * w, yc, text, size, "black", ha="left")


def draw_scene_2d(ax, scene: Scene) -> tuple[int, int]:
    """Draw the plane ``scene`` into ``ax`` (data coordinates: its PNG's pixels, y up), exactly
    as :func:`bsviz.render.scene.render_scene_2d` draws it; returns the PNG's (width, height)."""
    scene = prepare_scene(scene)
    view = scene.view
    frame = Frame2D.fit(view, scene.size, scene.title, scene.title_size)
    if view.axes:
        _axes(ax, frame, view)
    for k, layer in enumerate(scene.layers):
        _layer(ax, frame, layer, z=10 + k)
    if scene.title:
        W, H = scene.size
        top = H - 10 - title_drop(scene.title)  # lines TITLE_LINE apart, as in the PNG
        size = scene.title_size or TITLE_SIZE
        _text(ax, W / 2, top, scene.title, size, INK, va="top", linespacing=TITLE_LINE_SPACING)
    if scene.legend:
        _legend(ax, scene)
    return tuple(int(v) for v in scene.size)
