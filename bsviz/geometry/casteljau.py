"""Bézier curves evaluated two ways: the Bernstein form and the de Casteljau construction.

S(t) = Σ_k B_k^n(t) P_k for 0 ≤ t ≤ 1 (cao §"Courbes de Bézier", Hovey eq. 1.19–1.20). De Casteljau
computes the same point by repeated linear interpolation of the control polygon; its triangle of
intermediate points also splits the curve in two (Sederberg Figure 5.5).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from bsviz.errors import BsvizError
from bsviz.geometry.bezier import bernstein

__all__ = ["bezier_curve", "de_casteljau", "subdivide"]


def _as_points(points) -> np.ndarray:
    try:
        P = np.asarray(points, dtype=float)
    except (TypeError, ValueError):
        raise BsvizError("control points must be an (n, d) array of numbers") from None
    if P.ndim != 2 or P.shape[0] < 1:
        raise BsvizError(f"control points must be an (n, d) array of coordinates, got {P.shape}")
    bad = np.flatnonzero(~np.all(np.isfinite(P), axis=1))
    if bad.size:
        raise BsvizError(
            f"control point {bad[0]} is {tuple(P[bad[0]])}: coordinates must be finite"
        )
    return P


def bezier_curve(points: ArrayLike, t: ArrayLike) -> np.ndarray:
    """The Bézier curve S(t) = Σ_k B_k^n(t) P_k at every t, shape (len(t), d).

    Bernstein form (cao §"Courbes de Bézier"; Hovey eq. 1.20 for n = 2). A polygon of n + 1
    points gives degree n.
    """
    P = _as_points(points)
    x = np.atleast_1d(np.asarray(t, dtype=float))
    return bernstein(P.shape[0] - 1, x) @ P


def de_casteljau(points: ArrayLike, t: ArrayLike) -> list[np.ndarray]:
    """Every level of the de Casteljau triangle at t.

    Level 0 is the control polygon; level r holds P_k^r = (1 − t) P_k^{r−1} + t P_{k+1}^{r−1},
    k = 0..n − r; the last level is the single curve point S(t). For a scalar t level r has shape
    (n + 1 − r, d); for an array of parameters it has shape (len(t), n + 1 − r, d).
    """
    P = _as_points(points)
    x = np.asarray(t, dtype=float)
    if x.ndim > 1:
        raise BsvizError(f"t must be a number or a flat list of numbers, got shape {x.shape}")
    level = P if x.ndim == 0 else np.broadcast_to(P, (x.size, *P.shape))
    s = x if x.ndim == 0 else x[:, None, None]
    levels = [np.array(level)]
    while level.shape[-2] > 1:
        level = (1.0 - s) * level[..., :-1, :] + s * level[..., 1:, :]
        levels.append(level)
    return levels


def subdivide(points: ArrayLike, t: float) -> tuple[np.ndarray, np.ndarray]:
    """Split a Bézier curve at t into two Bézier curves of the same degree (Sederberg Fig. 5.5).

    The left polygon is the first point of every de Casteljau level, the right polygon the last
    point of every level in reverse; the left half over [0, 1] traces S on [0, t], the right half
    traces S on [t, 1].
    """
    levels = de_casteljau(points, float(t))
    left = np.array([lv[0] for lv in levels])
    right = np.array([lv[-1] for lv in reversed(levels)])
    return left, right
