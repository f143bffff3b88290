"""PyVista rendering of 3-D scenes (surfaces, nets, points) in matplotlib's camera convention.

Hovey's figures were drawn with matplotlib's 3-D axes, so views are given as (elevation, azimuth)
in degrees; the camera is always set explicitly, never reset from data bounds.
"""

from __future__ import annotations

import numpy as np
import pyvista as pv

from bsviz.figure import Label, Markers, Polyline, Scene, Surface, View3D
from bsviz.render import style
from bsviz.render.scene import _dashes, _lift, _lines_mesh, _text


def _structured(points: np.ndarray) -> pv.StructuredGrid:
    P = np.asarray(points, dtype=float)
    grid = pv.StructuredGrid(P[..., 0], P[..., 1], P[..., 2])
    return grid


def _draw_layer_3d(plotter, layer, pixel: float) -> None:
    if isinstance(layer, Surface):
        grid = _structured(layer.points)
        plotter.add_mesh(
            grid,
            color=layer.color,
            opacity=layer.opacity,
            smooth_shading=True,
            specular=0.2,
            show_edges=False,
        )
        if layer.isolines:
            P = np.asarray(layer.points, dtype=float)
            lines = [P[i, :, :] for i in range(P.shape[0])] + [
                P[:, j, :] for j in range(P.shape[1])
            ]
            plotter.add_mesh(
                _lines_mesh(lines), color="#505050", line_width=1, opacity=0.35, lighting=False
            )
        if layer.points_shown:
            plotter.add_points(
                np.asarray(layer.points).reshape(-1, 3),
                color=style.CURVE,
                point_size=5,
                render_points_as_spheres=False,
            )
    elif isinstance(layer, Polyline):
        pts = _lift(layer.points, 0.0)
        if layer.closed:
            pts = np.vstack([pts, pts[:1]])
        lines = _dashes(pts, 10 * pixel, 6 * pixel) if layer.dashed else [pts]
        if lines:
            plotter.add_mesh(
                _lines_mesh(lines),
                color=layer.color,
                line_width=layer.width,
                opacity=layer.opacity,
                lighting=False,
            )
    elif isinstance(layer, Markers):
        pts = _lift(layer.points, 0.0)
        plotter.add_points(
            pts,
            color=layer.color,
            point_size=layer.size,
            render_points_as_spheres=False,
            opacity=layer.opacity,
        )
        if layer.hollow:
            plotter.add_points(
                pts,
                color="white",
                point_size=max(layer.size - 5, 1),
                render_points_as_spheres=False,
            )
    elif isinstance(layer, Label):
        plotter.add_point_labels(
            _lift(np.atleast_2d(layer.position), 0.0),
            [layer.text],
            font_size=layer.size,
            text_color=layer.color,
            shape=None,
            show_points=False,
            always_visible=True,
            font_family="arial",
        )


def camera_3d(view: View3D):
    """Camera position, focal point and up vector for matplotlib's (elevation, azimuth)."""
    center = np.array([sum(view.xlim), sum(view.ylim), sum(view.zlim)]) / 2
    extent = np.array(
        [view.xlim[1] - view.xlim[0], view.ylim[1] - view.ylim[0], view.zlim[1] - view.zlim[0]]
    )
    el, az = np.radians(view.elevation), np.radians(view.azimuth)
    direction = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    distance = 3.2 * np.linalg.norm(extent) / view.zoom
    return center + distance * direction, center, (0.0, 0.0, 1.0), extent


def render_scene_3d(scene: Scene, plotter: pv.Plotter) -> None:
    view = scene.view
    position, focal, up, extent = camera_3d(view)
    pixel = float(np.linalg.norm(extent)) / scene.size[1]
    for layer in scene.layers:
        _draw_layer_3d(plotter, layer, pixel)
    bounds = (*view.xlim, *view.ylim, *view.zlim)
    plotter.show_bounds(
        bounds=bounds,
        grid=False,
        location="outer",
        ticks="outside",
        xtitle="x",
        ytitle="y",
        ztitle="z",
        font_size=12,
        color="#303030",
        n_xlabels=len(view.xticks) if view.xticks else 5,
        n_ylabels=len(view.yticks) if view.yticks else 5,
        n_zlabels=len(view.zticks) if view.zticks else 5,
        fmt="%g",
    )
    if scene.title:
        _text(plotter, scene.title, scene.size[0] / 2, scene.size[1] - 30, 18, "#202020")
    plotter.camera_position = [tuple(position), tuple(focal), up]
    cam = plotter.camera
    cam.view_angle = 30.0
    if view.parallel:
        cam.parallel_projection = True
        cam.parallel_scale = 0.62 * float(np.linalg.norm(extent)) / view.zoom
    plotter.renderer.ResetCameraClippingRange()
