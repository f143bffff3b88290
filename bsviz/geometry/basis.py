"""B-spline basis functions by the Cox–de Boor recursion, vectorised over t.

Conventions (Hovey §1.4):

* N_i^0 is 1 on the half-open span [T_i, T_{i+1}) and 0 elsewhere (eq. 1.6), except that the
  right end of the *last non-empty* span is closed, so that at t = T_I the basis still sums to one
  and a curve ends at its last control point (scipy does the same). Hovey's strict eq. 1.6 would
  give 0 there.
* Degrees p ≥ 1 follow eq. 1.8, with the quotient 0/0 set to 0 (eq. 1.9).
* Every function is evaluated over all of [T_0, T_I], not only over the base interval
  [T_p, T_{I−p}], so the incomplete functions at the ends of a uniform knot vector are shown too.
  Outside [T_0, T_I] every function is 0.
"""

from __future__ import annotations

import numpy as np

from bsviz.errors import BsvizError
from bsviz.geometry.checks import real_array
from bsviz.geometry.knots import check_degree, validate_knots

__all__ = ["basis_functions", "basis_nonzero", "basis_table", "find_spans"]


def _as_parameters(t) -> np.ndarray:
    x = np.atleast_1d(real_array(t, "parameter values t", "a flat list"))
    if x.ndim != 1:
        raise BsvizError(f"parameter values t must be a flat list, got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        raise BsvizError("parameter values t must be finite numbers")
    return x


def find_spans(knots, t) -> np.ndarray:
    """Index j of the non-empty span T_j ≤ t < T_{j+1} holding each t (−1 outside [T_0, T_I]).

    t = T_I falls in the last non-empty span (the closed right end).
    """
    T = np.asarray(knots, dtype=float)
    x = np.asarray(t, dtype=float)
    j = np.searchsorted(T, x, side="right") - 1
    last = int(np.flatnonzero(np.diff(T) > 0)[-1])
    j = np.where(x == T[-1], last, j)
    return np.where((x < T[0]) | (x > T[-1]), -1, j)


def _pad(T: np.ndarray, p: int) -> np.ndarray:
    """Knot vector extended by p distinct knots on each side.

    N_i^p depends on T_i..T_{i+p+1} only, so the extra knots change none of the real functions;
    they let the local triangular scheme run unchanged in the first and last p spans.
    """
    if p == 0:
        return T
    h = max(T[-1] - T[0], 1.0)
    left = T[0] - h * np.arange(p, 0, -1)
    right = T[-1] + h * np.arange(1, p + 1)
    return np.concatenate([left, T, right])


def _local_values(T: np.ndarray, p: int, x: np.ndarray, j: np.ndarray) -> np.ndarray:
    """The p + 1 non-zero values N_{j−p..j}^p(x) on span j, for every x at once.

    This is Cox–de Boor (Hovey eq. 1.8) restricted to the functions that are non-zero on the span
    (the triangular scheme of Piegl & Tiller, algorithm A2.2), run on whole columns at once.
    ``T`` is padded (see :func:`_pad`) and ``j`` indexes it, so j − p ≥ 0 and j + p < len(T).
    Returns shape (len(x), p + 1); column r holds N_{j−p+r}^p.
    """
    left = [None] + [x - T[j + 1 - r] for r in range(1, p + 1)]
    right = [None] + [T[j + r] - x for r in range(1, p + 1)]
    N = np.empty((p + 1, x.size))
    N[0] = 1.0
    temp, saved, denom = np.empty_like(x), np.empty_like(x), np.empty_like(x)
    for r in range(1, p + 1):  # in place: the temporaries stay in cache
        saved.fill(0.0)
        for s in range(r):
            np.add(right[s + 1], left[r - s], out=denom)
            np.divide(N[s], denom, out=temp)
            np.multiply(right[s + 1], temp, out=N[s])
            N[s] += saved
            np.multiply(left[r - s], temp, out=saved)
        N[r] = saved
    return N.T


_CHUNK = 4096  # points per block: keeps the recursion's temporaries in cache


def basis_nonzero(knots, degree: int, t) -> tuple[np.ndarray, np.ndarray]:
    """The compact form of :func:`basis_functions`: only the p + 1 functions alive at each t.

    Returns ``(first, values)``: ``values[k, r]`` is N_{first[k] + r}^p(t_k), shape (len(t), p + 1).
    On a span near either end of the knot vector some of those indices fall outside 0..n−1
    (functions that need knots the vector does not have); their values are 0. Outside [T_0, T_I]
    every value is 0. This carries the same information as scipy's sparse ``design_matrix``.
    """
    p = check_degree(degree)
    T = validate_knots(knots, degree=p)
    x = _as_parameters(t)
    return _nonzero(T, p, x)


def _nonzero(T: np.ndarray, p: int, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    n = T.size - p - 1
    j = find_spans(T, x)
    inside = j >= 0
    jj = np.where(inside, j, int(np.flatnonzero(np.diff(T) > 0)[0])) + p
    padded = _pad(T, p)
    values = np.empty((x.size, p + 1))
    for s in range(0, x.size, _CHUNK):
        sl = slice(s, s + _CHUNK)
        values[sl] = _local_values(padded, p, x[sl], jj[sl])
    first = jj - 2 * p
    if first.min() < 0 or first.max() + p >= n:  # spans whose functions run off the vector
        cols = first[:, None] + np.arange(p + 1)
        values[(cols < 0) | (cols >= n)] = 0.0
    if not inside.all():
        values[~inside] = 0.0
    return first, values


def _dense_values(T: np.ndarray, p: int, x: np.ndarray) -> np.ndarray:
    """All n = len(T) − p − 1 functions N_i^p at every x, shape (len(x), n)."""
    n = T.size - p - 1
    first, values = _nonzero(T, p, x)
    out = np.zeros((x.size, n))
    if x.size > 64 * T.size and np.all(x[1:] >= x[:-1]):
        # sorted t (the usual case): each span's points are one block of rows; copy block-wise
        cuts = np.flatnonzero(np.diff(first)) + 1
        for a, b in zip(np.r_[0, cuts], np.r_[cuts, x.size], strict=True):
            f = int(first[a])
            lo, hi = max(f, 0), min(f + p + 1, n)
            out[a:b, lo:hi] = values[a:b, lo - f : hi - f]
        return out
    cols = first[:, None] + np.arange(p + 1)
    ok = (cols >= 0) & (cols < n)
    flat = np.arange(x.size)[:, None] * n + cols
    out.ravel()[flat[ok]] = values[ok]
    return out


def _derivative_from(lower: np.ndarray, T: np.ndarray, p: int) -> np.ndarray:
    """d/dt N_i^p = p N_i^{p−1}/(T_{i+p}−T_i) − p N_{i+1}^{p−1}/(T_{i+p+1}−T_{i+1}).

    ``lower`` holds (a derivative of) the n + 1 functions of degree p − 1; 0/0 is 0 (Hovey eq. 1.9).
    """
    n = T.size - p - 1
    i = np.arange(n)
    d1 = T[i + p] - T[i]
    d2 = T[i + p + 1] - T[i + 1]
    a = np.divide(p, d1, out=np.zeros(n), where=d1 > 0)
    b = np.divide(p, d2, out=np.zeros(n), where=d2 > 0)
    return lower[:, :n] * a - lower[:, 1 : n + 1] * b


def basis_functions(knots, degree: int, t, derivative: int = 0) -> np.ndarray:
    """Every B-spline basis function N_i^p (or its k-th derivative) at every t.

    Cox–de Boor recursion, Hovey eq. 1.6–1.9, vectorised over t; see the module docstring for
    the closed right end. Returns an array of shape ``(len(t), len(knots) − degree − 1)``.

    >>> import numpy as np
    >>> basis_functions([0, 0, 0, 1, 1, 1], 2, [0.5])   # Bernstein B_i^2(1/2)
    array([[0.25, 0.5 , 0.25]])
    """
    p = check_degree(degree)
    T = validate_knots(knots, degree=p)
    x = _as_parameters(t)
    k = check_degree(derivative)
    if k > p:
        raise BsvizError(f"derivative order {k} exceeds the degree {p}; use 0 <= derivative <= {p}")
    values = _dense_values(T, p - k, x)
    for q in range(p - k + 1, p + 1):
        values = _derivative_from(values, T, q)
    return values


def basis_table(knots, degree: int, t) -> list[np.ndarray]:
    """The whole Cox–de Boor triangle: ``table[q]`` holds N_i^q(t) for q = 0..p.

    ``table[q]`` has shape (len(t), len(knots) − q − 1). Built literally by eq. 1.8 from the row
    below, starting from the indicator functions of eq. 1.6 — the recursion figures draw each cell.
    """
    p = check_degree(degree)
    T = validate_knots(knots, degree=p)
    x = _as_parameters(t)
    spans = T.size - 1
    N0 = (T[None, :-1] <= x[:, None]) & (x[:, None] < T[None, 1:])
    last = int(np.flatnonzero(np.diff(T) > 0)[-1])
    N0[x == T[-1], last] = True
    table = [N0.astype(float)]
    for q in range(1, p + 1):
        prev = table[-1]
        n = spans - q
        i = np.arange(n)
        d1 = T[i + q] - T[i]
        d2 = T[i + q + 1] - T[i + 1]
        a = np.divide(x[:, None] - T[i], d1, out=np.zeros((x.size, n)), where=d1 > 0)
        b = np.divide(T[i + q + 1] - x[:, None], d2, out=np.zeros((x.size, n)), where=d2 > 0)
        table.append(a * prev[:, :n] + b * prev[:, 1 : n + 1])
    return table
