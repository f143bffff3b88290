"""The camera of a 3-D view as an exact world-to-pixel map: matplotlib's framing of the axis box
(its elevation, azimuth and mild perspective), refitted so the box and its texts fill the image;
the pixels of world points through a plotter's camera, and dashes of a fixed screen length.
"""

from __future__ import annotations

import numpy as np

from bsviz.figures import style
from bsviz.figures.description import View3D

VIEW_ANGLE = 22.0  # degrees: matplotlib's mild perspective
DISTANCE = 2.9  # camera distance in units of the world box diagonal
DASH_PX, GAP_PX = 9.0, 6.0  # dashes of the control nets, measured on the screen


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
        self.target = self.center.copy()  # the focal point (moved by fit)
        # marker circles the axis texts keep clear of: (data points (n, 3), radius in pixels)
        self.obstacles: list[tuple[np.ndarray, float]] = []
        self.position = self.target + self.distance * self.direction
        self.view_angle = VIEW_ANGLE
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
        """Data points in the world box the camera looks at (scaled so the box is a unit)."""
        return (np.asarray(points, dtype=float) - self.lo) * self.scale

    def pixel(self, world_points) -> np.ndarray:
        """World units per pixel at each point (perspective: grows with depth)."""
        P = np.atleast_2d(world_points)
        if self.view.parallel:
            return np.full(len(P), self.window / self.size[1])
        depth = (self.position - P) @ self.direction
        return 2 * depth * np.tan(np.radians(self.view_angle) / 2) / self.size[1]

    def refit(self, shift_px, scale: float) -> None:
        """Pan the camera so the pixel offset ``shift_px`` from the image centre moves to the
        centre, then magnify by ``scale`` (a narrower view angle, or a smaller parallel scale)."""
        right, screen_up = self.screen_axes()
        per_px = self.window / self.size[1]
        self.target = self.target + per_px * (shift_px[0] * right + shift_px[1] * screen_up)
        self.position = self.target + self.distance * self.direction
        self.window = self.window / scale
        if self.view.parallel:
            self.parallel_scale = self.parallel_scale / scale
        else:
            half = np.tan(np.radians(self.view_angle) / 2) / scale
            self.view_angle = float(np.degrees(2 * np.arctan(half)))

    def screen_axes(self) -> tuple[np.ndarray, np.ndarray]:
        """The camera's right and up vectors (world units): the plane of rings facing it."""
        forward = -self.direction
        right = np.cross(forward, self.up)
        right = right / np.linalg.norm(right)
        return right, np.cross(right, forward)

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
        """Set the plotter's camera to this frame (never reset from data bounds)."""
        plotter.camera_position = [tuple(self.position), tuple(self.target), tuple(self.up)]
        cam = plotter.camera
        cam.view_angle = self.view_angle
        if self.view.parallel:
            cam.parallel_projection = True
            cam.parallel_scale = self.parallel_scale
        cam.clipping_range = (max(self.distance - 2.0, 0.01), self.distance + 2.0)


def _clip(plotter, world_points) -> tuple[np.ndarray, np.ndarray]:
    """Display pixels (x right, y up) and the homogeneous w of world points (current camera).

    The renderer's viewport, not the window, gives the pixels: the shared plotter draws a
    figure in the lower-left corner of a larger window. Pixels are logical: at ``--scale`` k the
    viewport is k times larger and the result is divided by k.
    """
    P = np.atleast_2d(np.asarray(world_points, dtype=float))
    w, h = plotter.renderer.GetSize()
    M = plotter.camera.GetCompositeProjectionTransformMatrix(w / h, -1, 1)
    A = np.array([[M.GetElement(i, j) for j in range(4)] for i in range(4)])
    Q = np.column_stack([P, np.ones(len(P))]) @ A.T
    ndc = Q[:, :2] / Q[:, 3:4]
    w, h = w / style.SCALE, h / style.SCALE
    return np.column_stack([(ndc[:, 0] + 1) * w / 2, (ndc[:, 1] + 1) * h / 2]), Q[:, 3]


def project(plotter, world_points) -> np.ndarray:
    """Display pixels (x right, y up) of world points, through the plotter's current camera."""
    return _clip(plotter, world_points)[0]


def dashes_screen(points: np.ndarray, plotter, dash_px=DASH_PX, gap_px=GAP_PX):
    """Split a world polyline into dashes of ``dash_px`` screen pixels, ``gap_px`` apart.

    Lengths are measured along the projected polyline, and the pattern runs on across the
    joins, so a foreshortened segment keeps the same dashes as one seen face-on (its world
    dashes get longer instead of turning into dots). Within a segment the screen fraction σ
    maps to the world fraction λ = σ w_a / ((1 − σ) w_b + σ w_a) (perspective division by the
    homogeneous w at its ends), so the dashes are even on the screen, not in the world.
    """
    P = np.asarray(points, dtype=float)
    if len(P) < 2:
        return []
    px, wh = _clip(plotter, P)
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(px, axis=0), axis=1))])
    if s[-1] <= 0:
        return []

    def at(values):
        k = np.clip(np.searchsorted(s, values, side="right") - 1, 0, len(P) - 2)
        span = np.maximum(s[k + 1] - s[k], 1e-12)
        sigma = np.clip((values - s[k]) / span, 0.0, 1.0)
        wa, wb = wh[k], wh[k + 1]
        lam = sigma * wa / ((1 - sigma) * wb + sigma * wa)
        return P[k] + lam[:, None] * (P[k + 1] - P[k])

    out = []
    start = 0.0
    while start < s[-1]:
        stop = min(start + dash_px, s[-1])
        ts = np.concatenate([[start], s[(s > start) & (s < stop)], [stop]])
        out.append(at(ts))
        start = stop + gap_px
    return out
