"""Knot vectors: validation, multiplicity, spans and the usual constructors.

Vocabulary follows Hovey §1.2: a knot vector T = {T_0, ..., T_I} is a non-decreasing sequence of
I + 1 knots; it has I knot spans [T_i, T_{i+1}), some of which may be empty (repeated knots).
A curve of degree p with n + 1 control points needs I + 1 = (p + 1) + (n + 1) knots (Hovey eq. 2.2).
"""

from __future__ import annotations

import numbers

import numpy as np

from bsviz.errors import BsvizError
from bsviz.geometry.checks import real_array

__all__ = [
    "check_degree",
    "validate_knots",
    "multiplicity",
    "distinct_knots",
    "nonempty_spans",
    "uniform_knots",
    "open_uniform_knots",
    "greville_abscissae",
]


def _fmt(x: float) -> str:
    return f"{x:g}"


def check_degree(degree) -> int:
    """Return ``degree`` as an int, or raise :class:`BsvizError` if it is not a whole number ≥ 0."""
    if isinstance(degree, bool) or not isinstance(degree, numbers.Integral | float | np.floating):
        raise BsvizError(f"degree must be a whole number >= 0, got {degree!r}")
    if isinstance(degree, float | np.floating) and (
        not np.isfinite(degree) or degree != int(degree)
    ):
        raise BsvizError(f"degree must be a whole number >= 0, got {degree!r}")
    p = int(degree)
    if p < 0:
        raise BsvizError(f"degree must be a whole number >= 0, got {p}")
    return p


def validate_knots(knots, degree=None, n_control: int | None = None) -> np.ndarray:
    """Check a knot vector and return it as a float array.

    A valid knot vector (Hovey §1.2) has at least two knots, all finite and non-decreasing. With
    ``degree`` p it must hold at least p + 2 knots (one basis function); with ``n_control`` as well
    it must hold exactly (p + 1) + n_control knots (Hovey eq. 2.2). Each message names the offending
    index and value and says how to fix it.
    """
    T = real_array(knots, "knot vector", "a flat list")
    if T.ndim != 1:
        raise BsvizError(f"knot vector must be a flat list of numbers, got shape {T.shape}")
    if T.size < 2:
        raise BsvizError(f"knot vector needs at least two knots, got {T.size}")
    bad = np.flatnonzero(~np.isfinite(T))
    if bad.size:
        i = int(bad[0])
        raise BsvizError(f"knot {i} is {float(T[i])}: every knot must be a finite number")
    with np.errstate(over="ignore"):  # knots near ±1e308: their difference may overflow
        gaps = np.diff(T)
        width = T[-1] - T[0]
    drops = np.flatnonzero(gaps < 0)
    if drops.size:
        i = int(drops[0]) + 1
        raise BsvizError(
            f"knot vector decreases at index {i}: T_{i} = {_fmt(T[i])} < T_{i - 1} = "
            f"{_fmt(T[i - 1])}; knots must be non-decreasing"
        )
    tiny = np.flatnonzero((gaps > 0) & (gaps < 1e-12 * width))
    if tiny.size:
        i = int(tiny[0])
        raise BsvizError(
            f"knots {i} and {i + 1} differ by only {gaps[i]:.3g}: too close to compute with; "
            "make them equal (a repeated knot) or move them apart"
        )
    if T[0] == T[-1]:
        raise BsvizError(
            f"knot vector has no non-empty span: every knot equals {_fmt(T[0])}; "
            "the last knot must exceed the first"
        )
    if degree is not None:
        p = check_degree(degree)
        if n_control is not None:
            want = p + 1 + int(n_control)
            if T.size != want:
                raise BsvizError(
                    f"wrong number of knots: degree {p} with {n_control} control points needs "
                    f"{want} knots (degree + 1 + control points), got {T.size}"
                )
        elif T.size < p + 2:
            raise BsvizError(
                f"degree {p} needs at least {p + 2} knots for one basis function, got {T.size}"
            )
        inner = T[1:-1]
        if inner.size:
            values, counts = np.unique(inner, return_counts=True)
            over = np.flatnonzero(counts > p + 1)
            if over.size:
                v = values[over[0]]
                raise BsvizError(
                    f"knot {_fmt(v)} is repeated {counts[over[0]]} times inside the vector; "
                    f"degree {p} allows at most {p + 1}"
                )
    return T


def multiplicity(knots, value: float) -> int:
    """Number of times ``value`` occurs in the knot vector (exact comparison)."""
    return int(np.count_nonzero(np.asarray(knots, dtype=float) == value))


def distinct_knots(knots) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Distinct knot values, their multiplicities and the index of each one's first occurrence.

    The first index is what Hovey's curve figures label a repeated knot with (``T_i``).
    """
    T = np.asarray(knots, dtype=float)
    values, first, counts = np.unique(T, return_index=True, return_counts=True)
    return values, counts, first


def nonempty_spans(knots) -> np.ndarray:
    """Indices i of the non-empty knot spans [T_i, T_{i+1}) (T_i < T_{i+1}); Hovey's *elements*."""
    T = np.asarray(knots, dtype=float)
    return np.flatnonzero(np.diff(T) > 0)


def uniform_knots(n_knots: int, start: float = 0.0, step: float = 1.0) -> np.ndarray:
    """The uniform knot vector {start, start + step, ...} of ``n_knots`` knots (Hovey §1.3)."""
    if n_knots < 2:
        raise BsvizError(f"a knot vector needs at least two knots, got {n_knots}")
    return start + step * np.arange(n_knots, dtype=float)


def open_uniform_knots(degree: int, n_control: int, start: float = 0.0, end=None) -> np.ndarray:
    """The open (clamped) uniform knot vector of Hovey eq. 1.18.

    The first and last knots are repeated p + 1 times and the n_control − p interior spans are
    equal. With ``end=None`` the unit knot span convention is used (Hovey remark 1.2.2), so
    p = 2, 9 control points gives {0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7}.
    """
    p = check_degree(degree)
    n = int(n_control)
    if n < p + 1:
        raise BsvizError(f"degree {p} needs at least {p + 1} control points, got {n}")
    elements = n - p
    stop = start + elements if end is None else float(end)
    inner = np.linspace(start, stop, elements + 1)
    return np.concatenate([np.full(p, start), inner, np.full(p, stop)])


def greville_abscissae(knots, degree: int) -> np.ndarray:
    """Greville abscissae t_i* = (T_{i+1} + ... + T_{i+p}) / p (Sederberg §5.10; cao's t_i*).

    For degree 0 the span midpoints are returned. With control points x_i = t_i* the curve has
    x(t) = t (linear precision).
    """
    T = np.asarray(knots, dtype=float)
    p = check_degree(degree)
    n = T.size - p - 1
    if p == 0:
        return 0.5 * (T[:-1] + T[1:])
    c = np.concatenate([[0.0], np.cumsum(T)])
    i = np.arange(n)
    return (c[i + p + 1] - c[i + 1]) / p
