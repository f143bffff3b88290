"""Closed curves: the periodic B-spline (cao) and Hovey's periodic modified Bézier elements.

* cao §"Courbe Spline fermée - spline périodique": uniform knots and wrapped control points
  P_{i+n} = P_i give a closed curve of degree k.
* Hovey Example 9 (eq. 1.21–1.23): the periodic modified quadratic Bézier basis N̂_0, N̂_1, N̂_2
  is the uniform quadratic B-spline written on one unit element; Example 10 (eq. 1.26–1.27) gives
  the left-open, right-periodic variant N̆ for the first element of an open knot vector.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from bsviz.errors import BsvizError
from bsviz.geometry.bezier import bernstein
from bsviz.geometry.curve import BSplineCurve, as_control_points
from bsviz.geometry.knots import check_degree, uniform_knots

__all__ = [
    "periodic_curve",
    "PeriodicElement",
    "periodic_modified_bezier_elements",
    "periodic_modified_quadratic_basis",
    "left_open_modified_quadratic_basis",
    "PERIODIC_QUADRATIC_MATRIX",
]

#: The curve-independent matrix of Hovey eq. 1.23 (the factor 1/2 not included).
PERIODIC_QUADRATIC_MATRIX = np.array([[1.0, -2.0, 1.0], [-2.0, 2.0, 1.0], [1.0, 0.0, 0.0]])


def _parameters(t) -> np.ndarray:
    x = np.atleast_1d(np.asarray(t, dtype=float))
    if x.ndim != 1 or not np.all(np.isfinite(x)):
        raise BsvizError("parameter values t must be a flat list of finite numbers")
    return x


def periodic_curve(points: ArrayLike, degree: int) -> BSplineCurve:
    """The closed B-spline of degree k through the polygon P_0..P_{n−1} (cao, spline périodique).

    Control points P_0..P_{n−1}, P_0..P_{k−1} (that is P_{i+n} = P_i), uniform knots t_i = i,
    i = 0..n + 2k. The domain [t_k, t_{n+k}] = [k, n + k] is exactly one period: the curve is
    closed and C^{k−1} at the join. (cao writes n' = n + k + 1 control points, which runs one span
    past the period and retraces the first span; n + k is the number that closes the curve once.)
    """
    P = as_control_points(points)
    k = check_degree(degree)
    n = P.shape[0]
    if k < 1:
        raise BsvizError("a periodic curve needs degree >= 1; degree 0 cannot close a polygon")
    if n < 2:
        raise BsvizError(f"a closed curve needs at least 2 control points, got {n}")
    wrapped = P[np.arange(n + k) % n]
    return BSplineCurve(uniform_knots(n + 2 * k + 1), k, wrapped)


def periodic_modified_quadratic_basis(t) -> np.ndarray:
    """N̂_0^2, N̂_1^2, N̂_2^2 at every t in [0, 1], shape (len(t), 3) (Hovey eq. 1.22–1.23).

    N̂_0 = (1 − t)²/2, N̂_1 = (1 − t)²/2 + 2(1 − t)t + t²/2, N̂_2 = t²/2: the three uniform quadratic
    B-spline pieces alive on one unit span; they sum to one.
    """
    x = _parameters(t)
    powers = np.column_stack([x * x, x, np.ones_like(x)])
    return 0.5 * powers @ PERIODIC_QUADRATIC_MATRIX.T


def left_open_modified_quadratic_basis(t) -> np.ndarray:
    """N̆_0^2, N̆_1^2, N̆_2^2 at every t in [0, 1], shape (len(t), 3) (Hovey eq. 1.27).

    N̆_0 = (1 − t)², N̆_1 = 2(1 − t)t + t²/2, N̆_2 = t²/2: element 0 of the open quadratic knot
    vector {0, 0, 0, 1, 2, …}; N̆_0(0) = 1 so the curve starts at P_0.
    """
    x = _parameters(t)
    u = 1.0 - x
    return np.column_stack([u * u, 2.0 * u * x + 0.5 * x * x, 0.5 * x * x])


@dataclass(frozen=True)
class PeriodicElement:
    """One element (unit knot span) of a periodic modified Bézier curve (Hovey Fig. 2.6, 2.7).

    ``index`` is the element number k, ``control_points`` the p + 1 points P_k..P_{k+p} (indices
    mod n) it depends on. Calling the element with t in [0, 1] gives its points.
    """

    index: int
    degree: int
    control_points: np.ndarray

    def basis(self, t) -> np.ndarray:
        """The element's basis: linear Bernstein for p = 1, N̂ of eq. 1.22 for p = 2."""
        if self.degree == 1:
            return bernstein(1, _parameters(t))
        return periodic_modified_quadratic_basis(t)

    def __call__(self, t) -> np.ndarray:
        return self.basis(t) @ self.control_points

    @property
    def start(self) -> np.ndarray:
        """The element's point at t = 0 ((P_k + P_{k+1})/2 for p = 2)."""
        return self(0.0)[0]

    @property
    def end(self) -> np.ndarray:
        """The element's point at t = 1 ((P_{k+1} + P_{k+2})/2 for p = 2)."""
        return self(1.0)[0]


def periodic_modified_bezier_elements(
    points: ArrayLike, degree: int
) -> list[tuple[int, PeriodicElement]]:
    """The n elements of Hovey's periodic modified Bézier closed curve, degree 1 or 2.

    Returns ``[(k, element), …]``, one per control point. For degree 2 element k is
    Ĉ(t) = ½ ⟨P_k P_{k+1} P_{k+2}⟩ M [t², t, 1]ᵀ (Hovey eq. 1.23, indices mod n) and runs from
    (P_k + P_{k+1})/2 to (P_{k+1} + P_{k+2})/2 with C¹ joins (Fig. 2.6). For degree 1 element k is
    the segment P_k → P_{k+1}: the closed control polygon (Fig. 2.7).
    """
    P = as_control_points(points)
    p = check_degree(degree)
    if p not in (1, 2):
        raise BsvizError(
            f"periodic modified Bézier elements exist for degree 1 or 2 (Hovey eq. 1.22), got {p}; "
            "use periodic_curve for other degrees"
        )
    n = P.shape[0]
    if n < p + 1:
        raise BsvizError(f"degree {p} needs at least {p + 1} control points, got {n}")
    out = []
    for k in range(n):
        pts = P[(k + np.arange(p + 1)) % n]
        pts.setflags(write=False)
        out.append((k, PeriodicElement(k, p, pts)))
    return out
