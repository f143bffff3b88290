"""Placing labels so they stay off the curve, the polygon and each other (no drawing imports).

Scenes in the plane have equal scales in x and y, so a direction in data space is the same
direction in pixels: labels are placed by a direction and a distance in pixels.
"""

from __future__ import annotations

import numpy as np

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
