"""The natural cubic interpolating spline: the drafting spline held by ducks (Sederberg Fig. 5.1).

A thin elastic strip threaded between weights ("ducks") takes the shape that minimises its bending
energy; for small deflections that is the natural cubic spline y(x) through the duck positions:
a cubic between consecutive ducks, C^2 at each duck, and y'' = 0 at both free ends (Sederberg
ch. 5 introduction: the bending moment M is C^0 at a duck, and the curvature κ = M/EI, so the
spline is curvature continuous). numpy only.
"""

from __future__ import annotations

import numpy as np

from bsviz.errors import BsvizError

__all__ = ["NaturalCubic", "natural_cubic", "curvature_comb"]


class NaturalCubic:
    """y(x) through (x_i, y_i) with second derivatives M_i at the nodes, M_0 = M_last = 0."""

    def __init__(self, x: np.ndarray, y: np.ndarray, M: np.ndarray):
        self.x, self.y, self.M = x, y, M

    def __call__(self, t, derivative: int = 0) -> np.ndarray:
        """y, y', y'' or y''' at ``t`` (inside [x_0, x_last]; clamped to the end cubics outside)."""
        x, y, M = self.x, self.y, self.M
        t = np.asarray(t, dtype=float)
        i = np.clip(np.searchsorted(x, t, side="right") - 1, 0, x.size - 2)
        h = x[i + 1] - x[i]
        a, b = x[i + 1] - t, t - x[i]
        if derivative == 0:
            return (
                M[i] * a**3 / (6 * h)
                + M[i + 1] * b**3 / (6 * h)
                + (y[i] / h - M[i] * h / 6) * a
                + (y[i + 1] / h - M[i + 1] * h / 6) * b
            )
        if derivative == 1:
            return (
                -M[i] * a**2 / (2 * h)
                + M[i + 1] * b**2 / (2 * h)
                + (y[i + 1] - y[i]) / h
                - (M[i + 1] - M[i]) * h / 6
            )
        if derivative == 2:
            return (M[i] * a + M[i + 1] * b) / h
        if derivative == 3:
            return (M[i + 1] - M[i]) / h
        return np.zeros_like(t)

    def curvature(self, t) -> np.ndarray:
        """Signed curvature κ = y'' / (1 + y'^2)^{3/2} of the graph."""
        d1, d2 = self(t, 1), self(t, 2)
        return d2 / (1.0 + d1**2) ** 1.5


def natural_cubic(x, y) -> NaturalCubic:
    """Natural cubic spline through (x_i, y_i), x strictly increasing (Sederberg Fig. 5.1).

    Solves the tridiagonal system h_{i−1} M_{i−1} + 2(h_{i−1} + h_i) M_i + h_i M_{i+1} =
    6((y_{i+1} − y_i)/h_i − (y_i − y_{i−1})/h_{i−1}) with M_0 = M_last = 0 (Thomas algorithm).

    >>> s = natural_cubic([0, 1, 2], [0, 1, 0])
    >>> float(s(1.0)), float(s(0.0, 2))
    (1.0, 0.0)
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.ndim != 1 or x.shape != y.shape or x.size < 2:
        raise BsvizError("natural_cubic needs two equal-length lists of at least 2 numbers")
    h = np.diff(x)
    if np.any(h <= 0):
        raise BsvizError("the duck positions x must be strictly increasing")
    n = x.size
    M = np.zeros(n)
    if n > 2:
        m = n - 2
        diag = 2 * (h[:-1] + h[1:])
        off = h[1:-1]
        rhs = 6 * (np.diff(y)[1:] / h[1:] - np.diff(y)[:-1] / h[:-1])
        c = np.zeros(m)
        d = np.zeros(m)
        c[0], d[0] = (off[0] / diag[0] if m > 1 else 0.0), rhs[0] / diag[0]
        for i in range(1, m):
            den = diag[i] - off[i - 1] * c[i - 1]
            c[i] = off[i] / den if i < m - 1 else 0.0
            d[i] = (rhs[i] - off[i - 1] * d[i - 1]) / den
        for i in range(m - 2, -1, -1):
            d[i] -= c[i] * d[i + 1]
        M[1:-1] = d
    return NaturalCubic(x, y, M)


def curvature_comb(spline: NaturalCubic, t, scale: float) -> tuple[np.ndarray, np.ndarray]:
    """Curvature comb: curve points and the tips p + scale·κ·n (n the unit normal) at ``t``.

    The teeth point away from the centre of curvature (the usual comb, on the convex side), their
    length proportional to |κ|; the envelope through the tips shows κ(x) at a glance.
    """
    t = np.asarray(t, dtype=float)
    p = np.column_stack([t, spline(t)])
    d = np.column_stack([np.ones_like(t), spline(t, 1)])
    d /= np.linalg.norm(d, axis=1)[:, None]
    nrm = np.column_stack([-d[:, 1], d[:, 0]])
    k = spline.curvature(t)
    return p, p - scale * k[:, None] * nrm
