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
from bsviz.geometry.knots import check_degree, padded_knots, validate_knots

__all__ = [
    "basis_functions",
    "basis_nonzero",
    "basis_table",
    "compact_basis",
    "compact_derivative",
    "find_spans",
]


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


_OFFSETS: dict[int, np.ndarray] = {}  # p → the knot offsets 1 − p .. p of a span's triangle
_min, _max = np.minimum.reduce, np.maximum.reduce  # no Python wrapper: small arrays are common


def _local_values(T: np.ndarray, p: int, x: np.ndarray, j: np.ndarray, out: np.ndarray) -> None:
    """The p + 1 non-zero values N_{j−p..j}^p(x) on span j, for every x at once, into ``out``.

    This is Cox–de Boor (Hovey eq. 1.8) restricted to the functions that are non-zero on the span
    (the triangular scheme of Piegl & Tiller, algorithm A2.2), each degree r computed for all its
    r + 1 functions and all x in a few array operations. ``T`` is padded (see ``padded_knots``) and
    ``j`` indexes it, so j − p ≥ 0 and j + p < len(T). ``out`` has shape (p + 1, len(x)); row r
    receives N_{j−p+r}^p. On a non-empty span no denominator T_{j+s+1} − T_{j+1−r+s} is 0.
    """
    offsets = _OFFSETS.get(p)
    if offsets is None:
        offsets = _OFFSETS[p] = np.arange(1 - p, p + 1)[:, None]
    W = T[j + offsets]  # the knots T_{j+1−p} .. T_{j+p} of each x's span, in one gather
    # left[r − 1] = x − T_{j+1−r} and right[r − 1] = T_{j+r} − x, r = 1..p; left is kept
    # reversed (back[p − r] = left[r − 1]) so that every slice below runs forward
    back = x - W[:p]
    right = W[p:] - x
    N = out
    np.add(right[0], back[p - 1], out=N[0])  # degree 1: N_{j−1} = right / (left + right), ...
    np.divide(back[p - 1], N[0], out=N[1])
    np.subtract(1.0, N[1], out=N[0])
    for q in range(2, p + 1):
        left = back[p - q :]  # left[q − 1], ..., left[0]
        temp = N[:q] / (right[:q] + left)
        saved = left * temp
        np.multiply(right[:q], temp, out=N[:q])
        N[q] = saved[q - 1]
        N[1:q] += saved[: q - 1]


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
    return compact_basis(T, p, x)


def compact_basis(T: np.ndarray, p: int, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`basis_nonzero` without its checks, for callers that have validated their inputs.

    ``T`` a valid float knot vector (``validate_knots``), ``p`` an int degree, ``x`` a flat
    float array of finite parameters.
    """
    n = T.size - p - 1
    # the non-empty spans run from lo to hi; t = T_I belongs to the last (its closed right end)
    lo = int(T.searchsorted(T[0], "right")) - 1
    hi = int(T.searchsorted(T[-1], "left")) - 1
    j = T.searchsorted(x, "right")
    j -= 1
    np.maximum(j, lo, out=j)
    np.minimum(j, hi, out=j)
    clamped = lo >= p and hi <= n - 1  # every span has its p knots on either side
    values = np.empty((p + 1, x.size))
    if p == 0:
        values.fill(1.0)
    elif x.size <= _CHUNK and clamped:  # the usual case: one pass, nothing padded
        _local_values(T, p, x, j, values)
    else:
        padded, jp = (T, j) if clamped else (padded_knots(T, p), j + p)
        for s in range(0, x.size, _CHUNK):
            sl = slice(s, s + _CHUNK)
            _local_values(padded, p, x[sl], jp[sl], values[:, sl])
    values = values.T
    first = j - p
    if not clamped:  # spans whose functions run off the vector
        cols = first[:, None] + np.arange(p + 1)
        values[(cols < 0) | (cols >= n)] = 0.0
    if x.size and (_min(x) < T[0] or _max(x) > T[-1]):
        values[(x < T[0]) | (x > T[-1])] = 0.0
    return first, values


def compact_derivative(
    T: np.ndarray, p: int, x: np.ndarray, k: int
) -> tuple[np.ndarray, np.ndarray]:
    """The k-th derivatives of the p + 1 basis functions alive at each x, in compact form.

    Same layout as :func:`compact_basis` (``first`` is the same): ``values[m, r]`` is
    d^k/dt^k N_{first[m] + r}^p(x_m). Built from the compact degree p − k values by the
    derivative formula d/dt N_i^q = q N_i^{q−1}/(T_{i+q} − T_i) − q N_{i+1}^{q−1}/(T_{i+q+1} −
    T_{i+1}) (Piegl & Tiller eq. 2.7; 0/0 = 0, Hovey eq. 1.9), once per order; zero for k > p.
    Inputs unchecked, as for :func:`compact_basis`.
    """
    if k == 0:
        return compact_basis(T, p, x)
    low_degree = max(p - k, 0)
    first, low = compact_basis(T, low_degree, x)
    j = first + low_degree  # the span index, the same for every degree
    if k > p:
        return j - p, np.zeros((x.size, p + 1))
    n = T.size - p - 1
    padded = padded_knots(T, p)
    values = low
    for q in range(p - k + 1, p + 1):
        i = (j - q + p)[:, None] + np.arange(q + 1)  # functions j − q .. j, in padded indices
        d1 = padded[i + q] - padded[i]
        d2 = padded[i + q + 1] - padded[i + 1]
        a = np.divide(q, d1, out=np.zeros_like(d1), where=d1 > 0)
        b = np.divide(q, d2, out=np.zeros_like(d2), where=d2 > 0)
        new = np.zeros((x.size, q + 1))
        new[:, 1:] = a[:, 1:] * values
        new[:, :-1] -= b[:, :-1] * values
        values = new
    first = j - p
    cols = first[:, None] + np.arange(p + 1)
    values[(cols < 0) | (cols >= n)] = 0.0
    return first, values


def _dense_values(T: np.ndarray, p: int, x: np.ndarray) -> np.ndarray:
    """All n = len(T) − p − 1 functions N_i^p at every x, shape (len(x), n)."""
    n = T.size - p - 1
    ordered = x.size > 64 * T.size and not (x[1:] < x[:-1]).any()  # sorted t: the usual case
    if ordered and p and x.size > 512 * T.size:  # hundreds of t a span: span by span
        return _dense_sorted(T, p, x)
    first, values = compact_basis(T, p, x)
    out = np.zeros((x.size, n))
    if ordered:  # each span's points are one block of rows; copy block-wise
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


def _dense_sorted(T: np.ndarray, p: int, x: np.ndarray) -> np.ndarray:
    """:func:`_dense_values` for sorted x, span by span (Hovey eq. 1.6–1.8), compact bits.

    The x of span j = [T_j, T_{j+1}) are one block of rows (found by searching the knots in x,
    not x in the knots); the block's 2p knots are numbers, so the triangle runs without a gather
    on 1-D arrays (``_span_triangle``), in buffers that stay in cache, and its p + 1 rows are
    copied into the zero array. The closed right end, and zero outside [T_0, T_I], are those of
    :func:`compact_basis`.
    """
    m, n = x.size, T.size - p - 1
    out = np.zeros((m, n))
    lo = int(T.searchsorted(T[0], "right")) - 1  # the non-empty spans run from lo to hi
    hi = int(T.searchsorted(T[-1], "left")) - 1
    edges = x.searchsorted(T, "left").tolist()  # edges[k]: how many x lie below T_k
    edges[hi + 1] = int(x.searchsorted(T[-1], "right"))  # t = T_I belongs to span hi
    clamped = lo >= p and hi <= n - 1
    padded, shift = (T, 0) if clamped else (padded_knots(T, p), p)
    knots = padded.tolist()
    rows = 5 * p + 1
    flat = np.empty(rows * min(m, _CHUNK))  # contiguous rows for every length: faster operations
    for j in range(lo, hi + 1):
        a, b = edges[j], edges[j + 1]
        c0, c1 = max(j - p, 0), min(j + 1, n)  # the functions j − p .. j that exist
        window = knots[j + shift + 1 - p : j + shift + p + 1]
        for s in range(a, b, _CHUNK):
            e = min(s + _CHUNK, b)
            N = _span_triangle(window, p, x[s:e], flat[: rows * (e - s)].reshape(rows, e - s))
            out[s:e, c0:c1].T[...] = N[c0 - j + p : c1 - j + p]
    return out


def _span_triangle(W: list[float], p: int, x: np.ndarray, buffer: np.ndarray) -> np.ndarray:
    """:func:`_local_values` (Hovey eq. 1.8) for x on one span, knots ``W`` = T_{j+1−p} .. T_{j+p}.

    The same operations on each value in the same order, so the same bits, but no gather, and
    every array operation on rows of ``buffer`` without broadcasting or negative strides (each of
    those costs numpy several times a plain operation here). ``buffer`` has 5p + 1 rows of
    len(x); returns its first p + 1 rows, N_{j−p..j}^p(x).
    """
    N, rest = buffer[: p + 1], buffer[p + 1 :]
    back, right, temp, saved = rest[:p], rest[p : 2 * p], rest[2 * p : 3 * p], rest[3 * p :]
    for r in range(p):
        np.subtract(x, W[r], out=back[r])  # back[r] = x − T_{j+1−p+r} = left[p − 1 − r]
        np.subtract(W[p + r], x, out=right[r])  # right[r] = T_{j+1+r} − x
    np.add(right[0], back[p - 1], out=N[0])  # degree 1
    np.divide(back[p - 1], N[0], out=N[1])
    np.subtract(1.0, N[1], out=N[0])
    for q in range(2, p + 1):
        left = back[p - q :]  # left[q − 1], ..., left[0], as in _local_values
        np.add(right[:q], left, out=temp[:q])
        np.divide(N[:q], temp[:q], out=temp[:q])
        np.multiply(left, temp[:q], out=saved[:q])
        np.multiply(right[:q], temp[:q], out=N[:q])
        N[q] = saved[q - 1]
        N[1:q] += saved[: q - 1]
    return N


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
