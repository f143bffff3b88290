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
    "format_number",
    "span_samples",
    "padded_knots",
]


def format_number(x) -> str:
    """A number as messages and figure labels write it: ``3``, ``0.5``, ``1e-09`` (``%g``)."""
    return f"{float(x):g}"


def span_samples(knots, per_span: int, domain=None) -> np.ndarray:
    """Parameter values over the non-empty spans of ``knots``, the last knot included.

    Each span [T_j, T_{j+1}] (inside ``domain`` = (a, b), if given) gets ``per_span`` equal
    steps, T_j + (T_{j+1} − T_j)·k/per_span for k = 0..per_span−1; then the end, so the values
    increase from the first knot (or a) to the last (or b). Every graph and curve of a lesson
    is sampled this way, so knots are always among the samples.
    """
    m = int(per_span)
    if m < 1:
        raise BsvizError(f"per_span must be at least 1, got {per_span!r}")
    T = np.unique(np.asarray(knots, dtype=float))
    a, b = (T[0], T[-1]) if domain is None else (float(domain[0]), float(domain[1]))
    T = T[(T >= a) & (T <= b)]
    steps = np.arange(m) / m
    parts = [lo + (hi - lo) * steps for lo, hi in zip(T[:-1], T[1:], strict=True)]
    return np.concatenate([*parts, [b]])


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
    if _plain_knots(T, degree, n_control):
        return T
    if not np.isfinite(T).all():
        i = int(np.flatnonzero(~np.isfinite(T))[0])
        raise BsvizError(f"knot {i} is {float(T[i])}: every knot must be a finite number")
    with np.errstate(over="ignore"):  # knots near ±1e308: their difference may overflow
        gaps = T[1:] - T[:-1]
        width = T[-1] - T[0]
    if gaps.min() < 0:
        i = int(np.flatnonzero(gaps < 0)[0]) + 1
        raise BsvizError(
            f"knot vector decreases at index {i}: T_{i} = {format_number(T[i])} < T_{i - 1} = "
            f"{format_number(T[i - 1])}; knots must be non-decreasing"
        )
    tiny = (gaps > 0) & (gaps < 1e-12 * width)
    if tiny.any():
        i = int(np.flatnonzero(tiny)[0])
        raise BsvizError(
            f"knots {i} and {i + 1} differ by only {gaps[i]:.3g}: too close to compute with; "
            "make them equal (a repeated knot) or move them apart"
        )
    if T[0] == T[-1]:
        raise BsvizError(
            f"knot vector has no non-empty span: every knot equals {format_number(T[0])}; "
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
        # sorted, so a value repeated more than p + 1 times has inner[i] == inner[i + p + 1]
        if inner.size > p + 1 and (inner[p + 1 :] == inner[: -p - 1]).any():
            values, counts = np.unique(inner, return_counts=True)
            over = np.flatnonzero(counts > p + 1)
            if over.size:
                v = values[over[0]]
                raise BsvizError(
                    f"knot {format_number(v)} is repeated {counts[over[0]]} times inside the "
                    "vector; "
                    f"degree {p} allows at most {p + 1}"
                )
    return T


_min = np.minimum.reduce  # without the Python wrapper of ndarray.min: small arrays are common


def _plain_knots(T: np.ndarray, degree, n_control) -> bool:
    """True if ``T`` (flat, floats, ≥ 2 knots) passes every rule of :func:`validate_knots`.

    The usual case in a few array operations; False sends the vector through the checks one
    by one, which find the rule it breaks and name it. Non-decreasing finite end knots make
    every knot finite; a NaN fails the comparisons.
    """
    if degree is not None and (type(degree) is not int or degree < 0):
        return False
    width = T[-1] - T[0]
    if not (0.0 < width < np.inf):
        return False
    gaps = T[1:] - T[:-1]
    if not _min(gaps) >= 0.0:
        return False
    if _min(gaps, where=gaps > 0.0, initial=np.inf) < 1e-12 * width:
        return False
    if degree is None:
        return True
    p = degree
    if n_control is None:
        if T.size < p + 2:
            return False
    elif type(n_control) is not int or T.size != p + 1 + n_control:
        return False
    inner = T[1:-1]
    return not (inner.size > p + 1 and (inner[p + 1 :] == inner[: -p - 1]).any())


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
    x(t) = t (linear precision). Each t_i* is the mean of its own p knots, clipped to
    [T_{i+1}, T_{i+p}] where the mean lies exactly: a difference of running sums would lose
    digits and can put the last abscissa one ulp beyond T_I, outside every basis function.
    """
    T = np.asarray(knots, dtype=float)
    p = check_degree(degree)
    n = T.size - p - 1
    if p == 0:
        return 0.5 * (T[:-1] + T[1:])
    g = T[1 : n + 1].copy()
    for k in range(2, p + 1):
        g += T[k : n + k]
    g /= p
    return np.clip(g, T[1 : n + 1], T[p : n + p], out=g)


def padded_knots(T: np.ndarray, p: int) -> np.ndarray:
    """The knot vector extended by p distinct knots on each side (steps of max(T_I − T_0, 1)).

    N_i^p depends on T_i..T_{i+p+1} only, so the extra knots change none of the real functions;
    they give every span of [T_0, T_I] its p knots on either side, so local schemes (Cox–de
    Boor's triangle, de Boor's algorithm) run unchanged in the first and last spans. Two knot
    vectors with the same end knots get the same padding.
    """
    if p == 0:
        return T
    h = max(float(T[-1] - T[0]), 1.0)
    left = T[0] - h * np.arange(p, 0, -1)
    right = T[-1] + h * np.arange(1, p + 1)
    return np.concatenate([left, T, right])
