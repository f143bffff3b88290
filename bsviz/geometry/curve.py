"""B-spline and NURBS curves in the plane or in space.

A degree p curve with n control points P_0..P_{n−1} on a knot vector T of n + p + 1 knots is
C(t) = Σ_i N_i^p(t) P_i (Hovey eq. 2.1, 2.2). With positive weights w_i it is the NURBS curve
C(t) = Σ_i R_i^p(t) P_i, R_i^p = N_i^p w_i / Σ_k N_k^p w_k (Hovey eq. 4.2, 4.3), which bsviz
evaluates as the non-rational curve of the homogeneous points (w_i P_i, w_i) followed by a division
by the last coordinate.

The *domain* is the base interval [T_p, T_n] on which the basis sums to one (cao: t_k ≤ t < t_n).
The curve may be evaluated on all of [T_0, T_I], as Hovey does; outside the domain the sum of
eq. 2.1 is incomplete. At t = T_n the curve takes its limit from the left (the domain is closed).
"""

from __future__ import annotations

from functools import cache
from math import comb

import numpy as np

from bsviz.errors import BsvizError
from bsviz.geometry.banded import solve_banded
from bsviz.geometry.basis import basis_nonzero
from bsviz.geometry.checks import point_rows, real_array, weight_array
from bsviz.geometry.knots import (
    check_degree,
    greville_abscissae,
    multiplicity,
    nonempty_spans,
    validate_knots,
)

__all__ = ["BSplineCurve"]


def _fmt(x: float) -> str:
    return f"{x:g}"


def as_control_points(control_points) -> np.ndarray:
    """(n, 2) or (n, 3) real, finite, bounded points: :func:`bsviz.geometry.checks.point_rows`."""
    return point_rows(control_points)


def _as_weights(weights, n: int) -> np.ndarray | None:
    return None if weights is None else weight_array(weights, (n,))


_CHUNK = 8192  # points per block in evaluation: keeps the temporaries in cache


@cache
def _chebyshev_inverse(p: int) -> tuple[np.ndarray, np.ndarray]:
    """Chebyshev nodes s_a in (−1, 1) and the inverse of the Vandermonde matrix V[a, k] = s_a^k."""
    a = np.arange(p + 1)
    s = np.cos(np.pi * (2 * a + 1) / (2 * (p + 1)))
    return s, np.linalg.inv(np.vander(s, p + 1, increasing=True))


class _Pieces:
    """The spline C(t) = Σ N_i^p(t) A_i (A of any width) as one polynomial per non-empty span.

    On span [T_j, T_{j+1}) the sum of eq. 2.1 is a polynomial of degree p. It is sampled by the
    Cox–de Boor basis (``basis_nonzero``) at p + 1 Chebyshev points of the span and stored in
    the local variable s = (2t − T_j − T_{j+1}) / (T_{j+1} − T_j) ∈ [−1, 1]; evaluation is then a
    span search and Horner's rule, the same work as scipy's ``BSpline``.
    """

    def __init__(self, T: np.ndarray, p: int, A: np.ndarray, domain_end: float):
        spans = nonempty_spans(T)
        left, right = T[spans], T[spans + 1]
        self.breaks = np.append(left, right[-1])
        self.mid = 0.5 * (left + right)
        self.inv_half = 2.0 / (right - left)
        nodes, inverse = _chebyshev_inverse(p)
        x = (self.mid[:, None] + nodes[None, :] / self.inv_half[:, None]).ravel()
        first, values = basis_nonzero(T, p, x)
        idx = np.clip(first[:, None] + np.arange(p + 1), 0, A.shape[0] - 1)
        samples = np.einsum("kr,krd->kd", values, A[idx]).reshape(spans.size, p + 1, -1)
        coef = np.einsum("ka,jad->dkj", inverse, samples)  # (width, p + 1, spans)
        self.coef = [
            [np.ascontiguousarray(coef[d, k]) for k in range(p + 1)] for d in range(coef.shape[0])
        ]
        self.p = p
        self.domain_end = domain_end
        # a parameter equal to the domain end is evaluated on the last span inside the domain
        self.end_span = int(np.searchsorted(self.breaks, domain_end, side="left")) - 1
        self._build_lookup()

    def _build_lookup(self) -> None:
        """A uniform grid over [T_0, T_I] that tells each cell the first span it can meet.

        Locating t is then one multiplication and a few vectorised "step right" corrections,
        cheaper than a binary search when the t are in random order. If the knots are so uneven
        that a cell meets more than a few spans, the binary search is used instead.
        """
        nspans = self.mid.size
        cells = 4 * nspans
        lo, hi = self.breaks[0], self.breaks[-1]
        self.scale = cells / (hi - lo)
        edges = lo + np.arange(cells + 1) / self.scale
        span = np.clip(np.searchsorted(self.breaks, edges, side="right") - 1, 0, nspans - 1)
        self.cell_start = np.maximum(span[:-1] - 1, 0)
        self.steps = int((span[1:] - self.cell_start).max()) + 1
        self.cells = cells
        self.next_break = np.append(self.breaks[1:-1], [np.inf, np.inf])

    def locate(self, x: np.ndarray) -> np.ndarray:
        """Index of the non-empty span holding each x (the last span is closed on the right)."""
        if self.steps > 4:
            j = np.searchsorted(self.breaks, x, side="right") - 1
            np.clip(j, 0, self.mid.size - 1, out=j)
        else:
            cell = ((x - self.breaks[0]) * self.scale).astype(np.intp)
            np.clip(cell, 0, self.cells - 1, out=cell)
            j = self.cell_start[cell]
            for _ in range(self.steps):
                j += x >= self.next_break[j]
        j[x == self.domain_end] = self.end_span
        return j

    def __call__(self, x: np.ndarray) -> np.ndarray:
        out = np.empty((x.size, len(self.coef)))
        for start in range(0, x.size, _CHUNK):
            self._horner(x[start : start + _CHUNK], out[start : start + _CHUNK])
        return out

    def _horner(self, x: np.ndarray, out: np.ndarray) -> None:
        j = self.locate(x)
        s = (x - self.mid[j]) * self.inv_half[j]
        for d, c in enumerate(self.coef):
            acc = c[self.p][j]
            for k in range(self.p - 1, -1, -1):
                acc *= s
                acc += c[k][j]
            out[:, d] = acc


def _hodograph(T: np.ndarray, p: int, A: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Knots and control points of C'(t) (Sederberg §5.11, eq. 5.2 in Hovey's indexing).

    H_i = p (P_{i+1} − P_i) / (T_{i+p+1} − T_{i+1}), i = 0..n − 2, on the knots T_1..T_{I−1}
    (first and last knot dropped), degree p − 1. A zero denominator belongs to a basis function
    that is identically zero, so that H_i is set to 0 (Hovey eq. 1.9).
    """
    n = A.shape[0]
    i = np.arange(n - 1)
    d = T[i + p + 1] - T[i + 1]
    scale = np.divide(p, d, out=np.zeros(n - 1), where=d > 0)
    return T[1:-1], scale[:, None] * (A[1:] - A[:-1])


def _insert_once(T: np.ndarray, p: int, A: np.ndarray, u: float) -> tuple[np.ndarray, np.ndarray]:
    """Boehm's knot insertion of one knot u in the domain (Sederberg §5.8; Piegl & Tiller A5.1).

    With T_k ≤ u ≤ T_{k+1}, the control points P_{k−p+1}..P_k are replaced by
    Q_i = α_i P_i + (1 − α_i) P_{i−1}, α_i = (u − T_i) / (T_{i+p} − T_i), and one point is added.
    """
    n = A.shape[0]
    k = min(int(np.searchsorted(T, u, side="right")) - 1, n - 1)
    i = np.arange(k - p + 1, k + 1)
    d = T[i + p] - T[i]
    alpha = np.divide(u - T[i], d, out=np.ones(i.size), where=d > 0)[:, None]
    Q = alpha * A[i] + (1.0 - alpha) * A[i - 1]
    A_new = np.concatenate([A[: k - p + 1], Q, A[k:]])
    T_new = np.concatenate([T[: k + 1], [u], T[k + 1 :]])
    return T_new, A_new


def _clamp(T: np.ndarray, p: int, A: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The same curve on its domain [a, b] = [T_p, T_n] with clamped knots (Hovey eq. 1.18).

    Knot insertion raises a and b to multiplicity p; the control points outside the domain
    are then dropped and the first and last knot set to a and b, which the curve on [a, b] does
    not depend on.
    """
    n = A.shape[0]
    a, b = T[p], T[n]
    for v in (a, b):
        for _ in range(p - int(np.count_nonzero(T == v))):
            T, A = _insert_once(T, p, A, float(v))
    spans = nonempty_spans(T)
    inside = spans[(T[spans] >= a) & (T[spans + 1] <= b)]
    s, e = int(inside[0]), int(inside[-1])
    knots = T[s - p : e + p + 2].copy()
    knots[0], knots[-1] = a, b
    return knots, A[s - p : e + 1]


class BSplineCurve:
    """A B-spline curve (Hovey eq. 2.1) or, with ``weights``, a NURBS curve (Hovey eq. 4.3).

    Parameters
    ----------
    knots
        Knot vector T_0..T_I, non-decreasing, I + 1 = degree + 1 + number of control points
        (Hovey eq. 2.2).
    degree
        Degree p ≥ 0.
    control_points
        (n, 2) or (n, 3) array, n ≥ p + 1.
    weights
        Optional n positive weights (Hovey eq. 4.2); ``None`` for a non-rational curve.

    Calling the curve, ``curve(t)``, returns the points C(t) with shape (len(t), dim).
    """

    def __init__(self, knots, degree, control_points, weights=None):
        p = check_degree(degree)
        P = as_control_points(control_points)
        if P.shape[0] < p + 1:
            raise BsvizError(f"degree {p} needs at least {p + 1} control points, got {P.shape[0]}")
        T = validate_knots(knots, degree=p, n_control=P.shape[0])
        w = _as_weights(weights, P.shape[0])
        for array in (T, P, w):
            if array is not None:
                array.setflags(write=False)
        self._knots, self._degree, self._points, self._weights = T, p, P, w
        self._pieces: _Pieces | None = None
        self._derivatives: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        self._derivative_pieces: dict[int, _Pieces] = {}

    # -- properties ------------------------------------------------------------------------
    @property
    def knots(self) -> np.ndarray:
        """The knot vector T (read-only)."""
        return self._knots

    @property
    def degree(self) -> int:
        """The degree p."""
        return self._degree

    @property
    def control_points(self) -> np.ndarray:
        """The control points, shape (n, dim) (read-only)."""
        return self._points

    @property
    def weights(self) -> np.ndarray | None:
        """The NURBS weights, or ``None`` for a non-rational curve."""
        return self._weights

    @property
    def is_rational(self) -> bool:
        """True for a NURBS curve (one with weights)."""
        return self._weights is not None

    @property
    def dim(self) -> int:
        """2 for a plane curve, 3 for a space curve."""
        return self._points.shape[1]

    @property
    def n_control(self) -> int:
        """Number of control points n."""
        return self._points.shape[0]

    @property
    def domain(self) -> tuple[float, float]:
        """The base interval (T_p, T_n) on which the basis functions sum to one."""
        return float(self._knots[self._degree]), float(self._knots[self.n_control])

    @property
    def homogeneous_points(self) -> np.ndarray:
        """The points (w_i P_i, w_i), shape (n, dim + 1); weights 1 for a non-rational curve."""
        w = np.ones(self.n_control) if self._weights is None else self._weights
        return np.column_stack([self._points * w[:, None], w])

    def _coefficients(self) -> np.ndarray:
        return self._points if self._weights is None else self.homogeneous_points

    def __repr__(self) -> str:
        kind = "NURBS" if self.is_rational else "B-spline"
        return (
            f"BSplineCurve({kind}, degree={self._degree}, {self.n_control} control points in "
            f"{self.dim}-D, domain=[{_fmt(self.domain[0])}, {_fmt(self.domain[1])}])"
        )

    # -- evaluation ------------------------------------------------------------------------
    def _parameters(self, t, lo: float, hi: float, where: str) -> np.ndarray:
        x = np.atleast_1d(real_array(t, "parameter values t", "a flat list"))
        if x.ndim != 1:
            raise BsvizError(f"parameter values t must be a flat list, got shape {x.shape}")
        if x.size == 0:
            return x
        if not np.all(np.isfinite(x)):
            raise BsvizError("parameter values t must be finite numbers")
        low, high = x.min(), x.max()
        if low < lo or high > hi:
            bad = low if low < lo else high
            raise BsvizError(
                f"parameter t = {_fmt(bad)} is outside {where} [{_fmt(lo)}, {_fmt(hi)}]; "
                "evaluate inside it"
            )
        return x

    def __call__(self, t) -> np.ndarray:
        """Curve points C(t), shape (len(t), dim), for t in [T_0, T_I] (Hovey eq. 2.1 / 4.3)."""
        x = self._parameters(t, self._knots[0], self._knots[-1], "the knot vector")
        if self._pieces is None:
            self._pieces = _Pieces(self._knots, self._degree, self._coefficients(), self.domain[1])
        values = self._pieces(x)
        if self._weights is None:
            return values
        return values[:, :-1] / values[:, -1:]

    def derivative(self, order: int = 1) -> BSplineCurve:
        """The hodograph C^(order) as a B-spline curve of degree p − order (Sederberg §5.11).

        Each step uses H_i = p (P_{i+1} − P_i) / (T_{i+p+1} − T_{i+1}) on the knot vector without
        its first and last knot, after the curve is first written with clamped knots on its domain
        (so the result has the same domain and equals the derivative there). A NURBS
        derivative is not a B-spline curve: use :meth:`derivative_values` for it.
        """
        if self.is_rational:
            raise BsvizError(
                "the derivative of a NURBS curve is not a B-spline curve; use "
                "curve.derivative_values(t, order) for its values"
            )
        T, A = self._derivative_form(order)
        return BSplineCurve(T, self._degree - order, A)

    def _derivative_form(self, order: int) -> tuple[np.ndarray, np.ndarray]:
        k = check_degree(order)
        p = self._degree
        if k > p:
            raise BsvizError(
                f"derivative order {k} exceeds the degree {p}; use 1 <= order <= {p} "
                "(higher derivatives are zero)"
            )
        if k not in self._derivatives:
            a, b = self.domain
            inner = self._knots[(self._knots > a) & (self._knots < b)]
            values, counts = np.unique(inner, return_counts=True)
            if k and np.any(counts > p):
                v = values[counts > p][0]
                raise BsvizError(
                    f"the curve is discontinuous at knot {_fmt(v)} (multiplicity {p + 1}); "
                    "it has no derivative there"
                )
            T, A = self._knots, self._coefficients()
            if k:
                T, A = _clamp(T, p, A)
            for q in range(p, p - k, -1):
                T, A = _hodograph(T, q, A)
            self._derivatives[k] = (T, A)
        return self._derivatives[k]

    def _homogeneous_derivatives(self, x: np.ndarray, order: int) -> list[np.ndarray]:
        out = []
        for k in range(order + 1):
            if k > self._degree:
                out.append(np.zeros((x.size, self._coefficients().shape[1])))
                continue
            if k not in self._derivative_pieces:
                T, A = self._derivative_form(k)
                self._derivative_pieces[k] = _Pieces(T, self._degree - k, A, self.domain[1])
            out.append(self._derivative_pieces[k](x))
        return out

    def derivative_values(self, t, order: int = 1) -> np.ndarray:
        """The order-th derivative C^(order)(t) on the domain, shape (len(t), dim).

        Non-rational: the hodograph evaluated. NURBS: with A(t) = Σ N_i w_i P_i and
        W(t) = Σ N_i w_i (both non-rational), the quotient rule
        C^(k) = (A^(k) − Σ_{i=1..k} C(k, i) W^(i) C^(k−i)) / W (Piegl & Tiller eq. 4.8).
        """
        k = check_degree(order)
        a, b = self.domain
        x = self._parameters(t, a, b, "the domain")
        if self._weights is None:
            if k > self._degree:
                return np.zeros((x.size, self.dim))
            return self._homogeneous_derivatives(x, k)[k]
        H = self._homogeneous_derivatives(x, k)
        A = [h[:, :-1] for h in H]
        W = [h[:, -1:] for h in H]
        C = []
        for q in range(k + 1):
            v = A[q] - sum(comb(q, i) * W[i] * C[q - i] for i in range(1, q + 1))
            C.append(v / W[0])
        return C[k]

    def sample(self, per_span: int = 32) -> np.ndarray:
        """Parameter values spread over the non-empty spans of the domain, knots included.

        Each span [T_j, T_{j+1}] inside the domain gets ``per_span`` equal steps; the values are
        increasing and start and end at the domain ends.
        """
        m = int(per_span)
        if m < 1:
            raise BsvizError(f"per_span must be at least 1, got {per_span!r}")
        a, b = self.domain
        T = self._knots
        spans = [j for j in nonempty_spans(T) if a <= T[j] and T[j + 1] <= b]
        steps = np.arange(m) / m
        parts = [T[j] + (T[j + 1] - T[j]) * steps for j in spans]
        return np.concatenate([*parts, [b]])

    # -- knot insertion and Bézier segments --------------------------------------------------
    def _from_coefficients(self, T: np.ndarray, p: int, A: np.ndarray) -> BSplineCurve:
        if self._weights is None:
            return BSplineCurve(T, p, A)
        w = A[:, -1]
        if np.any(w <= 0):
            raise BsvizError("the operation produced a non-positive NURBS weight")
        return BSplineCurve(T, p, A[:, :-1] / w[:, None], w)

    def insert_knot(self, u: float, times: int = 1) -> BSplineCurve:
        """The same curve with knot u inserted ``times`` times (Boehm; Sederberg §5.8).

        u must lie in the domain [T_p, T_n]; its multiplicity may grow to at most p + 1. NURBS
        curves are refined in homogeneous coordinates, so the rational curve is unchanged too.
        """
        try:
            u = float(u)
        except (TypeError, ValueError):
            raise BsvizError(f"the knot to insert must be a number, got {u!r}") from None
        r = check_degree(times)
        a, b = self.domain
        if not (np.isfinite(u) and a <= u <= b):
            raise BsvizError(
                f"knot {u!r} is outside the domain [{_fmt(a)}, {_fmt(b)}]; insert knots inside it"
            )
        p = self._degree
        m = multiplicity(self._knots, u)
        if m + r > p + 1:
            raise BsvizError(
                f"knot {_fmt(u)} has multiplicity {m}; inserting it {r} more times exceeds the "
                f"{p + 1} that degree {p} allows"
            )
        T, A = self._knots, self._coefficients()
        for _ in range(r):
            T, A = _insert_once(T, p, A, u)
        return self._from_coefficients(T, p, A)

    def _bezier_form(self) -> tuple[np.ndarray, np.ndarray, list[int]]:
        """Knots and coefficients after raising every domain knot to multiplicity p."""
        T, A, p = self._knots, self._coefficients(), self._degree
        a, b = self.domain
        for v in np.unique(T[(T >= a) & (T <= b)]):
            for _ in range(p - multiplicity(T, v)):
                T, A = _insert_once(T, p, A, float(v))
        spans = [int(j) for j in nonempty_spans(T) if a <= T[j] and T[j + 1] <= b]
        return T, A, spans

    def bezier_segments(self) -> list[tuple]:
        """The Bézier pieces of the curve, one per non-empty span of the domain.

        Knot insertion raises every knot of the domain to multiplicity p; then on span
        [T_j, T_{j+1}] the control points P_{j−p}..P_j are the Bézier control points of that piece
        (Sederberg §5.3). Returns ``(t0, t1, points)`` tuples, or ``(t0, t1, points, weights)``
        for a NURBS curve; the piece is the Bézier curve of ``points`` with
        s = (t − t0) / (t1 − t0).
        """
        T, A, spans = self._bezier_form()
        p = self._degree
        out = []
        for j in spans:
            block = A[j - p : j + 1]
            if self._weights is None:
                out.append((float(T[j]), float(T[j + 1]), block.copy()))
            else:
                w = block[:, -1]
                out.append((float(T[j]), float(T[j + 1]), block[:, :-1] / w[:, None], w.copy()))
        return out

    # -- degree elevation ------------------------------------------------------------------
    def elevate_degree(self, times: int = 1) -> BSplineCurve:
        """The same curve written with degree p + times (Sederberg §5.12.4).

        The new knot vector keeps the domain [a, b], clamps both ends (multiplicity p + times + 1,
        Hovey eq. 1.18) and gives every interior knot of multiplicity m the multiplicity
        m + times, so continuity C^{p−m} is kept — Sederberg's knot intervals d_1, 0, d_2, 0, …
        for times = 1. The elevated spline space contains the curve, so its control points are
        found exactly (to rounding) by interpolating the curve at the Greville abscissae of the
        new knot vector; that collocation system is banded and non-singular (Schoenberg–Whitney).
        NURBS curves are elevated in homogeneous coordinates.
        """
        r = check_degree(times)
        if r == 0:
            return self
        p, T = self._degree, self._knots
        q = p + r
        a, b = self.domain
        values, counts = np.unique(T[(T > a) & (T < b)], return_counts=True)
        if np.any(counts > p):
            v = values[counts > p][0]
            raise BsvizError(
                f"the curve is discontinuous at knot {_fmt(v)} (multiplicity {p + 1}); split it "
                "there (bezier_segments) before elevating the degree"
            )
        new_T = np.concatenate(
            [np.full(q + 1, a), np.repeat(values, counts + r), np.full(q + 1, b)]
        )
        g = greville_abscissae(new_T, q)
        if self._pieces is None:
            self._pieces = _Pieces(T, p, self._coefficients(), b)
        samples = self._pieces(g)
        first, vals = basis_nonzero(new_T, q, g)
        n = g.size
        cols = first[:, None] + np.arange(q + 1)
        keep = (cols >= 0) & (cols < n) & (vals != 0)
        rows = np.broadcast_to(np.arange(n)[:, None], cols.shape)
        A = solve_banded(rows[keep], cols[keep], vals[keep], n, samples, "elevation system")
        return self._from_coefficients(new_T, q, A)
