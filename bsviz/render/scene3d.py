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

Control points are hollow circles of a fixed pixel size (rings facing the camera), evaluation
points small dots, dashed lines have a fixed pixel dash length.
"""

from __future__ import annotations

import numpy as np
import pyvista as pv

from bsviz.figures import style
from bsviz.figures.description import Label, Markers, Polyline, Scene, Surface, View3D
from bsviz.figures.layout import spread_labels
from bsviz.render.primitives import add_polyline, lift, lines_mesh, screen_text, tick_text, ticks

PANE = "#f2f2f2"
PANE_EDGE = "#c8c8c8"
GRID_3D = "#d4d4d4"
AXIS = "#202020"
VIEW_ANGLE = 22.0  # degrees: matplotlib's mild perspective
TICK_FONT, TITLE_FONT = 10, 12
DISTANCE = 2.9  # camera distance in units of the world box diagonal


class Frame3D:
    """The data → world map (box aspect) and the camera of one 3-D view."""

    def __init__(self, view: View3D, size):
        self.view = view
        self.size = size
        self.lo = np.array([view.xlim[0], view.ylim[0], view.zlim[0]], dtype=float)
        hi = np.array([view.xlim[1], view.ylim[1], view.zlim[1]], dtype=float)
        self.extent = hi - self.lo
        aspect = np.asarray(view.box_aspect, dtype=float)
        self.box = aspect / np.linalg.norm(aspect)  # world box edge lengths, diagonal 1
        self.scale = self.box / self.extent
        self.center = self.box / 2
        el, az = np.radians(view.elevation), np.radians(view.azimuth)
        self.direction = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
        self.distance = DISTANCE / view.zoom
        self.position = self.center + self.distance * self.direction
        up = np.array([0.0, 0.0, 1.0])
        if abs(self.direction[2]) > 0.999:  # looking straight down: matplotlib keeps +y up
            up = np.array([-np.cos(az), -np.sin(az), 0.0])
        self.up = up
        # height of the visible window at the box centre, in world units
        if view.parallel:
            self.parallel_scale = 0.62 / view.zoom
            self.window = 2 * self.parallel_scale
        else:
            self.window = 2 * self.distance * np.tan(np.radians(VIEW_ANGLE) / 2)

    def world(self, points) -> np.ndarray:
        return (np.asarray(points, dtype=float) - self.lo) * self.scale

    def pixel(self, world_points) -> np.ndarray:
        """World units per pixel at each point (perspective: grows with depth)."""
        P = np.atleast_2d(world_points)
        if self.view.parallel:
            return np.full(len(P), self.window / self.size[1])
        depth = (self.position - P) @ self.direction
        return 2 * depth * np.tan(np.radians(VIEW_ANGLE) / 2) / self.size[1]

    def toward_camera(self, world_points, amount: float) -> np.ndarray:
        """Points moved ``amount`` (world units) along their rays toward the camera.

        Their pixels do not move, but surfaces through them no longer hide them: control
        points stay visible through the semi-transparent patches, as in matplotlib.
        """
        P = np.atleast_2d(world_points)
        if self.view.parallel:
            return P + amount * self.direction
        ray = self.position - P
        return P + amount * ray / np.linalg.norm(ray, axis=1, keepdims=True)

    def apply(self, plotter) -> None:
        plotter.camera_position = [tuple(self.position), tuple(self.center), tuple(self.up)]
        cam = plotter.camera
        cam.view_angle = VIEW_ANGLE
        if self.view.parallel:
            cam.parallel_projection = True
            cam.parallel_scale = self.parallel_scale
        cam.clipping_range = (max(self.distance - 2.0, 0.01), self.distance + 2.0)


def _to_display(plotter, world_point) -> tuple[float, float]:
    ren = plotter.renderer
    ren.SetWorldPoint(*world_point, 1.0)
    ren.WorldToDisplay()
    x, y, _ = ren.GetDisplayPoint()
    return float(x), float(y)


def _rings(centers, normal, radii, inner_frac) -> pv.PolyData:
    discs = [
        pv.Disc(center=tuple(c), inner=r * f, outer=r, normal=tuple(normal), r_res=1, c_res=32)
        for c, r, f in zip(centers, radii, inner_frac, strict=True)
    ]
    return pv.merge(discs) if len(discs) > 1 else discs[0]


def _dashes_px(points: np.ndarray, frame: Frame3D, dash_px=9.0, gap_px=6.0) -> list[np.ndarray]:
    """Split a world polyline into dashes of a fixed pixel length (at each piece's depth)."""
    out = []
    for a, b in zip(points[:-1], points[1:], strict=True):
        length = float(np.linalg.norm(b - a))
        if length == 0:
            continue
        px = float(frame.pixel((a + b) / 2)[0])
        dash, gap = dash_px * px, gap_px * px
        s = 0.0
        while s < length:
            e = min(s + dash, length)
            out.append(np.array([a + (b - a) * s / length, a + (b - a) * e / length]))
            s = e + gap
    return out


def _draw_surface(plotter, layer: Surface, frame: Frame3D) -> None:
    P = frame.world(layer.points)
    grid = pv.StructuredGrid(P[..., 0], P[..., 1], P[..., 2])
    smooth = False
    if layer.normals is not None:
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
        lines = [P[i, :, :] for i in range(P.shape[0])] + [P[:, j, :] for j in range(P.shape[1])]
        plotter.add_mesh(
            lines_mesh(lines), color="white", line_width=1, opacity=0.45, lighting=False
        )
    if layer.points_shown:
        pts = P.reshape(-1, 3)
        r = 1.6 * frame.pixel(pts)
        plotter.add_mesh(
            _rings(frame.toward_camera(pts, 0.004), frame.direction, r, np.zeros(len(pts))),
            color=style.CURVE,
            opacity=0.8,
            lighting=False,
        )


def _draw_layer_3d(plotter, layer, frame: Frame3D) -> None:
    if isinstance(layer, Surface):
        _draw_surface(plotter, layer, frame)
    elif isinstance(layer, Polyline):
        points = frame.world(lift(layer.points, 0.0))
        add_polyline(plotter, layer, points, lambda p: _dashes_px(p, frame))
    elif isinstance(layer, Markers):
        pts = frame.world(lift(layer.points, 0.0))
        lifted = frame.toward_camera(pts, 0.12)
        px = frame.pixel(lifted)
        r = layer.size / 2 * px
        inner = (r - 1.8 * px) / r if layer.hollow else np.zeros(len(pts))
        plotter.add_mesh(
            _rings(lifted, frame.direction, r, np.broadcast_to(inner, len(pts))),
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


def _draw_axes_3d(plotter, frame: Frame3D) -> None:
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
    plotter.add_mesh(pv.PolyData(np.concatenate(panes), faces=faces), color=PANE, lighting=False)
    edges = [np.vstack([c, c[:1]]) for c in panes]
    plotter.add_mesh(lines_mesh(edges), color=PANE_EDGE, line_width=1, lighting=False)
    if grid:
        plotter.add_mesh(lines_mesh(grid), color=GRID_3D, line_width=1, lighting=False)

    frame.apply(plotter)
    center_px = np.array(_to_display(plotter, frame.center))
    names = (view.xlabel, view.ylabel, view.zlabel)
    # the edge that carries each axis: x and y on the bottom pane's front edges, z on the
    # vertical edge that projects furthest left (matplotlib's usual choice)
    edges_of = {
        0: (None, near[1], far[2]),
        1: (near[0], None, far[2]),
    }
    zx, zy = near[0], far[1]  # matplotlib's z edge in every view of the documents
    edges_of[2] = (zx, zy, None)
    axis_lines, tick_marks = [], []
    labels = []
    for k in range(3):
        if not visible[k]:
            continue
        fixed = edges_of[k]
        a = np.array([0.0 if f is None else f for f in fixed])
        b = a.copy()
        a[k], b[k] = 0.0, B[k]
        axis_lines.append(np.array([a, b]))
        mid = (a + b) / 2
        mid_px = np.array(_to_display(plotter, mid))
        # outward direction on screen: away from the box centre, perpendicular to the axis
        a_px, b_px = np.array(_to_display(plotter, a)), np.array(_to_display(plotter, b))
        along = b_px - a_px
        along = along / max(np.linalg.norm(along), 1e-9)
        out = mid_px - center_px
        out = out - np.dot(out, along) * along
        out = out / max(np.linalg.norm(out), 1e-9)
        # tick marks outward in world space, from the carrying edge away from the box
        outward = np.zeros(3)
        for i in range(3):
            if i != k:
                outward[i] = 1.0 if a[i] > B[i] / 2 else -1.0
        outward = outward / np.linalg.norm(outward)
        px = float(frame.pixel(mid)[0])
        for v in ticks[k]:
            w = (v - frame.lo[k]) * frame.scale[k]
            if not -1e-9 <= w <= B[k] + 1e-9:
                continue
            p = a.copy()
            p[k] = w
            tick_marks.append(np.array([p - 3 * px * outward, p + 6 * px * outward]))
            x, y = _to_display(plotter, p)
            labels.append((tick_text(v), x + 20 * out[0], y + 20 * out[1], TICK_FONT))
        labels.append((names[k], mid_px[0] + 44 * out[0], mid_px[1] + 44 * out[1], TITLE_FONT))
    if axis_lines:
        plotter.add_mesh(lines_mesh(axis_lines), color=AXIS, line_width=1.2, lighting=False)
    if tick_marks:
        plotter.add_mesh(lines_mesh(tick_marks), color=AXIS, line_width=1.2, lighting=False)
    ticks_at = [(x, y) for text, x, y, fs in labels if fs == TICK_FONT]
    moved = spread_labels(ticks_at, [(0.0, 0.0)] * len(ticks_at), min_gap=20.0)
    k = 0
    for text, x, y, fs in labels:
        if fs == TICK_FONT:
            x, y = x + moved[k][0], y + moved[k][1]
            k += 1
        screen_text(plotter, text, x, y, fs, style.TEXT)


def render_scene_3d(scene: Scene, plotter: pv.Plotter) -> Frame3D:
    """Draw a 3-D scene: axes furniture first, then the layers in order, then the camera."""
    frame = Frame3D(scene.view, scene.size)
    frame.apply(plotter)
    if getattr(scene.view, "axes", True):
        _draw_axes_3d(plotter, frame)
    for layer in scene.layers:
        _draw_layer_3d(plotter, layer, frame)
    if scene.title and "\n" in scene.title:  # a walk step's narration, wrapped: smaller, on top
        W, H = scene.size
        screen_text(plotter, scene.title, W / 2, H - 4, 14, style.TEXT, valign="top")
    elif scene.title:
        screen_text(plotter, scene.title, scene.size[0] / 2, scene.size[1] - 30, 18, style.TEXT)
    frame.apply(plotter)
    return frame
