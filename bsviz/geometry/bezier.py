"""Bézier curves: the Bernstein polynomials.

B_i^n(t) = C(n, i) t^i (1 − t)^(n − i), i = 0..n (Hovey eq. 1.19–1.20, cao §1).
"""

from __future__ import annotations

from math import comb

import numpy as np
from numpy.typing import ArrayLike

from bsviz.geometry.knots import check_degree

__all__ = ["bernstein"]


def bernstein(n: int, t: ArrayLike) -> np.ndarray:
    """The n + 1 Bernstein polynomials of degree n at every t, shape (len(t), n + 1).

    >>> bernstein(2, [0.5])
    array([[0.25, 0.5 , 0.25]])
    """
    n = check_degree(n)
    x = np.atleast_1d(np.asarray(t, dtype=float))
    i = np.arange(n + 1)
    c = np.array([comb(n, k) for k in i], dtype=float)
    return c * x[:, None] ** i * (1.0 - x[:, None]) ** (n - i)
