"""Placing labels so they stay off the curve, the polygon and each other (no drawing imports).

Scenes in the plane have equal scales in x and y, so a direction in data space is the same
direction in pixels: labels are placed by a direction and a distance in pixels.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Pixels around the plot rectangle of a plane scene (room for ticks, axis labels, a title).
MARGIN = {"left": 90, "right": 30, "top": 60, "bottom": 80}


@dataclass
class Frame2D:
    """The exact map between data and pixels of a plane scene."""

    width: int
    height: int
    scale: float  # data units per pixel
    cx: float  # data point at the window's centre
    cy: float
    x0: int  # the plot rectangle, in pixels
    y0: int
    x1: int
    y1: int

    @classmethod
    def fit(cls, view, size, title: bool) -> Frame2D:
        W, H = size
        top = MARGIN["top"] + (30 if title else 0)
        left = MARGIN["left"] if view.axes else 30
        bottom = MARGIN["bottom"] if view.axes else 30
        pw, ph = W - left - MARGIN["right"], H - top - bottom
        xr = view.xlim[1] - view.xlim[0]
        yr = view.ylim[1] - view.ylim[0]
        s = max(xr / pw, yr / ph)  # equal scales: the tighter direction decides
        # centre the data window inside the plot rectangle
        pcx, pcy = left + pw / 2, bottom + ph / 2
        dcx, dcy = sum(view.xlim) / 2, sum(view.ylim) / 2
        cx = dcx + (W / 2 - pcx) * s
        cy = dcy + (H / 2 - pcy) * s
        f = cls(W, H, s, cx, cy, 0, 0, 0, 0)
        f.x0, f.y0 = (int(round(v)) for v in f.to_px(view.xlim[0], view.ylim[0]))
        f.x1, f.y1 = (int(round(v)) for v in f.to_px(view.xlim[1], view.ylim[1]))
        return f

    def to_px(self, x, y):
        return self.width / 2 + (x - self.cx) / self.scale, self.height / 2 + (
            y - self.cy
        ) / self.scale

    def to_data(self, px, py):
        return self.cx + (px - self.width / 2) * self.scale, self.cy + (
            py - self.height / 2
        ) * self.scale


def ring_radius(label) -> float:
    """Pixel radius of the ring around a ``circled`` label: room for two digits inside."""
    return 1.2 * label.size


SUBSCRIPTS = str.maketrans("0123456789+-=()", "₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎")


def subscript(text) -> str:
    """``subscript(12)`` → '₁₂' (DejaVu Sans, the scenes' font, has these glyphs)."""
    return str(text).translate(SUBSCRIPTS)


def outward_offsets(anchors, center=None, distance: float = 24.0) -> list[tuple[float, float]]:
    """Pixel offsets that push each label away from ``center`` (default: the anchors' centroid).

    Labels of control points and knots placed this way sit outside the polygon.
    """
    A = np.asarray(anchors, dtype=float)[:, :2]
    c = A.mean(axis=0) if center is None else np.asarray(center, dtype=float)[:2]
    out = []
    for a in A:
        d = a - c
        n = np.linalg.norm(d)
        d = np.array([0.0, 1.0]) if n < 1e-12 else d / n
        out.append((float(d[0] * distance), float(d[1] * distance)))
    return out


def normal_offsets(points, tangents, center=None, distance: float = 24.0):
    """Offsets along each point's curve normal, on the side away from ``center``."""
    P = np.asarray(points, dtype=float)[:, :2]
    D = np.asarray(tangents, dtype=float)[:, :2]
    c = P.mean(axis=0) if center is None else np.asarray(center, dtype=float)[:2]
    out = []
    for p, d in zip(P, D, strict=True):
        n = np.array([-d[1], d[0]])
        norm = np.linalg.norm(n)
        n = np.array([0.0, 1.0]) if norm < 1e-12 else n / norm
        if np.dot(n, p - c) < 0:
            n = -n
        out.append((float(n[0] * distance), float(n[1] * distance)))
    return out


def spread_labels(
    anchor_px,
    offsets,
    min_gap: float = 26.0,
    iterations: int = 60,
    obstacles=None,
    clearance: float = 20.0,
):
    """Nudge label positions (pixels) apart until no two are closer than ``min_gap``.

    ``anchor_px`` are the labelled points in pixels; ``obstacles`` are fixed points (markers)
    that a label keeps ``clearance`` pixels away from. Returns new offsets. Deterministic.
    """
    A = np.asarray(anchor_px, dtype=float)
    pos = A + np.asarray(offsets, dtype=float)
    O = np.zeros((0, 2)) if obstacles is None else np.asarray(obstacles, dtype=float).reshape(-1, 2)
    for _ in range(iterations):
        moved = False
        for i in range(len(pos)):
            for j in range(i + 1, len(pos)):
                d = pos[j] - pos[i]
                dist = np.hypot(*d)
                if dist < min_gap:
                    unit = d / dist if dist > 1e-9 else np.array([1.0, 0.0])
                    push = unit * (min_gap - dist) / 2
                    pos[i] -= push
                    pos[j] += push
                    moved = True
            for o in O:
                d = pos[i] - o
                dist = np.hypot(*d)
                if dist < clearance:
                    unit = d / dist if dist > 1e-9 else np.array([0.0, 1.0])
                    pos[i] += unit * (clearance - dist)
                    moved = True
        if not moved:
            break
    return [tuple(map(float, o)) for o in pos - A]
