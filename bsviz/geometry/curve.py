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
from bsviz.geometry.banded import solve_collocation
from bsviz.geometry.basis import compact_basis
from bsviz.geometry.checks import point_rows, real_array, weight_array
from bsviz.geometry.knots import (
    check_degree,
    greville_abscissae,
    multiplicity,
    nonempty_spans,
    span_samples,
    validate_knots,
)
from bsviz.geometry.knots import format_number as _fmt
from bsviz.geometry.refine import clamp, insert_repeated, refine

__all__ = ["BSplineCurve"]


def as_control_points(control_points) -> np.ndarray:
    """(n, 2) or (n, 3) real, finite, bounded points: :func:`bsviz.geometry.checks.point_rows`."""
    return point_rows(control_points)


def _as_weights(weights, n: int) -> np.ndarray | None:
    return None if weights is None else weight_array(weights, (n,))


@cache
def _columns(p: int) -> np.ndarray:
    """0..p: the offsets of the p + 1 functions alive on a span from the first one."""
    r = np.arange(p + 1)
    r.setflags(write=False)
    return r


_min, _max = np.minimum.reduce, np.maximum.reduce  # no Python wrapper: small arrays are common
_CHUNK = 8192  # points per block in evaluation: keeps the temporaries in cache
_SMALL = 1024  # up to this many points: one binary search and one gather of the coefficients


@cache
def _chebyshev_inverse(p: int) -> tuple[np.ndarray, np.ndarray]:
    """Chebyshev nodes s_a in (−1, 1) and the inverse of the Vandermonde matrix V[a, k] = s_a^k."""
    a = np.arange(p + 1)
    s = np.cos(np.pi * (2 * a + 1) / (2 * (p + 1)))
    return s, np.linalg.inv(np.vander(s, p + 1, increasing=True))


def _direct(T: np.ndarray, p: int, A: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Σ_i N_i^p(x) A_i from the p + 1 non-zero basis values at each x (Hovey eq. 2.1).

    No set-up: the cheapest way to evaluate a curve once, at fewer points than building its
    span polynomials would take. t = T_I belongs to the last non-empty span.
    """
    first, values = compact_basis(T, p, x)
    idx = first[:, None] + _columns(p)
    if T[p] != T[0] or T[A.shape[0]] != T[-1]:  # a vector that is not clamped: functions beyond
        np.maximum(idx, 0, out=idx)  # either end have the value 0
        np.minimum(idx, A.shape[0] - 1, out=idx)
    # take(axis=0) gathers whole rows, several times faster than the fancy index A[idx]
    return (values[:, None, :] @ A.take(idx, axis=0))[:, 0]


class _Pieces:
    """The spline C(t) = Σ N_i^p(t) A_i (A of any width) as one polynomial per non-empty span.

    On span [T_j, T_{j+1}) the sum of eq. 2.1 is a polynomial of degree p. It is sampled by the
    Cox–de Boor basis (``compact_basis``) at p + 1 Chebyshev points of the span and stored in
    the local variable s = (2t − T_j − T_{j+1}) / (T_{j+1} − T_j) ∈ [−1, 1]; evaluation is then a
    span search and Horner's rule, the same work as scipy's ``BSpline``.
    """

    def __init__(self, T: np.ndarray, p: int, A: np.ndarray, domain_end: float):
        spans = nonempty_spans(T)
        left, right = T[spans], T[spans + 1]
        self.breaks = np.concatenate((left, right[-1:]))
        self.mid = 0.5 * (left + right)
        self.inv_half = 2.0 / (right - left)
        nodes, inverse = _chebyshev_inverse(p)
        x = (self.mid[:, None] + nodes[None, :] / self.inv_half[:, None]).ravel()
        samples = _direct(T, p, A, x).reshape(spans.size, p + 1, -1)
        # coef[k, j, d]: coefficient of s^k on span j for coordinate d
        coef = (inverse @ samples).transpose(1, 0, 2)
        p1, nspans, self.width = coef.shape
        self.coef = coef
        # columns[:, j]: mid, 1 / half-width and the coefficients of span j (row 2 + k·w + d:
        # s^k, coordinate d), one column a span
        cols = coef.transpose(0, 2, 1).reshape(p1 * self.width, nspans)
        self.columns = np.concatenate((self.mid[None], self.inv_half[None], cols))
        self.by_coord: np.ndarray | None = None  # for many unsorted points; made by their call
        self.p = p
        self.domain_end = domain_end
        # a parameter equal to the domain end is evaluated on the last span inside the domain
        self.end_span = int(self.breaks.searchsorted(domain_end, "left")) - 1
        self.fix_end = self.end_span != spans.size - 1
        self.inner_breaks = self.breaks[1:-1]
        self.search_breaks = np.concatenate([[-np.inf], self.inner_breaks, [np.inf]])
        self.steps = 0  # the lookup grid is built on the second large call
        self.large_calls = 0

    def _build_lookup(self) -> None:
        """A uniform grid over [T_0, T_I] that tells each cell the first span it can meet.

        Locating t is then one multiplication and a few vectorised "step right" corrections,
        cheaper than a binary search when the t are many and in random order. If the knots are
        so uneven that a cell meets more than a few spans, the binary search is used instead.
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
        if not self.steps and self.large_calls > 1 and x.size > _SMALL:
            self._build_lookup()  # not for one call: a binary search is as fast on sorted x
        if not self.steps or self.steps > 4 or x.size <= _SMALL:
            j = np.searchsorted(self.inner_breaks, x, side="right")
        else:
            cell = ((x - self.breaks[0]) * self.scale).astype(np.intp)
            np.minimum(cell, self.cells - 1, out=cell)
            np.maximum(cell, 0, out=cell)
            j = self.cell_start[cell]
            for _ in range(self.steps):
                j += x >= self.next_break[j]
        if self.fix_end:
            j[x == self.domain_end] = self.end_span
        return j

    def __call__(self, x: np.ndarray) -> np.ndarray:
        if x.size <= _SMALL:  # few points: one gather of their spans' coefficients
            j = self.inner_breaks.searchsorted(x, "right")
            if self.fix_end:
                j[x == self.domain_end] = self.end_span
            out = np.empty((x.size, self.width))
            self._horner_columns(self.columns.take(j, axis=1), x, out)
            return out
        self.large_calls += 1
        out = np.empty((x.size, self.width))
        ordered = not (x[1:] < x[:-1]).any()
        for start in range(0, x.size, _CHUNK):
            chunk = slice(start, start + _CHUNK)
            if ordered:
                self._horner_runs(x[chunk], out[chunk])
            else:
                self._horner(x[chunk], out[chunk])
        return out

    def _horner_columns(self, C: np.ndarray, x: np.ndarray, out: np.ndarray) -> None:
        """C(x) of eq. 2.1 by Horner's rule on C, each x's span columns (rows as in ``columns``).

        Each operation runs along the points (a long inner loop), all coordinates at once.
        """
        w, p = self.width, self.p
        if p == 0:
            out.T[...] = C[2:]
            return
        s = (x - C[0]) * C[1]
        H = C[2 + p * w :] * s
        for k in range(p - 1, 0, -1):
            H += C[2 + k * w : 2 + (k + 1) * w]
            H *= s
        np.add(H, C[2 : 2 + w], out=out.T)

    def _horner_runs(self, x: np.ndarray, out: np.ndarray) -> None:
        """:meth:`_horner_columns` for sorted x: the breaks are searched in x, not x in them.

        The points from break k on and below break k + 1 are span k's (a binary search a break,
        not a point), so the columns of their spans are one ``repeat``, no gather.
        """
        edges = x.searchsorted(self.search_breaks, "left")  # [0, ..., len(x)]: −inf and inf
        if self.fix_end:  # a point at the domain end belongs to the span before it
            edges[self.end_span + 1] = x.searchsorted(self.domain_end, "right")
        self._horner_columns(self.columns.repeat(edges[1:] - edges[:-1], axis=1), x, out)

    def _horner(self, x: np.ndarray, out: np.ndarray) -> None:
        """Horner's rule, one coordinate at a time on 1-D arrays along x, into out (len(x), w)."""
        j = self.locate(x)
        s = (x - self.mid.take(j)) * self.inv_half.take(j)
        p = self.p
        if self.by_coord is None:  # by_coord[d][k][j]: coefficient of s^k, span j, coordinate d
            self.by_coord = np.ascontiguousarray(self.coef.transpose(2, 0, 1))
        for d, c in enumerate(self.by_coord):
            h = c[p].take(j)
            for k in range(p - 1, -1, -1):
                h *= s
                h += c[k].take(j)
            out[:, d] = h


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
        self._store(T, p, P, w)

    def _store(self, T, p, P, w) -> None:
        for array in (T, P, w):
            if array is not None:
                array.setflags(write=False)
        self._knots, self._degree, self._points, self._weights = T, p, P, w
        self._pieces: _Pieces | None = None
        # t = T_n takes the left limit; compact_basis does so only if T_n is the last knot
        self._direct_ok = bool(T[P.shape[0]] == T[-1])
        self._derivatives: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        self._derivative_pieces: dict[int, _Pieces] = {}

    @classmethod
    def from_checked(cls, knots, degree, control_points, weights=None) -> BSplineCurve:
        """A curve from arrays that already satisfy every rule of the constructor, unchecked.

        For the mathematics that produces curves (fitting, knot insertion, degree elevation):
        ``knots`` a valid float knot vector of degree + 1 + n knots, ``degree`` an int,
        ``control_points`` an (n, 2) or (n, 3) finite float array, ``weights`` None or n
        positive floats. The arrays are kept (and made read-only), not copied.
        """
        curve = cls.__new__(cls)
        curve._store(knots, int(degree), control_points, weights)
        return curve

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
        if type(t) is np.ndarray and t.dtype == np.float64 and t.ndim == 1:
            x = t  # the usual case: read, never written or kept, so not copied
        else:
            x = np.atleast_1d(real_array(t, "parameter values t", "a flat list"))
            if x.ndim != 1:
                if x.ndim:
                    raise BsvizError(f"parameter values t must be a flat list, got shape {x.shape}")
                x = x.reshape(1)
        if x.size == 0:
            return x
        low, high = _min(x), _max(x)
        if low >= lo and high <= hi:  # also false for NaN: one test for the usual case
            return x
        if not np.all(np.isfinite(x)):
            raise BsvizError("parameter values t must be finite numbers")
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
        if self._pieces is not None:
            values = self._pieces(x)
        elif self._direct_ok and x.size <= 4 * (self._degree + 1) * self._knots.size:
            # a first evaluation at few points (what a figure does): no set-up; the span
            # polynomials are built by the next call
            self._direct_ok = False
            values = _direct(self._knots, self._degree, self._coefficients(), x)
        else:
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
                T, A = clamp(T, p, A)
            for q in range(p, p - k, -1):
                T, A = _hodograph(T, q, A)
            self._derivatives[k] = (T, A)
        return self._derivatives[k]

    def _homogeneous_derivative(self, x: np.ndarray, k: int) -> np.ndarray:
        """The k-th derivative of the (homogeneous) coefficient curve at x, by its hodograph."""
        if k > self._degree:
            return np.zeros((x.size, self._coefficients().shape[1]))
        if k not in self._derivative_pieces:
            T, A = self._derivative_form(k)
            self._derivative_pieces[k] = _Pieces(T, self._degree - k, A, self.domain[1])
        return self._derivative_pieces[k](x)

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
            return self._homogeneous_derivative(x, k)  # only the order asked for
        H = [self._homogeneous_derivative(x, q) for q in range(k + 1)]  # the quotient rule's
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
        return span_samples(self._knots, per_span, self.domain)

    # -- knot insertion and Bézier segments --------------------------------------------------
    def _from_coefficients(self, T: np.ndarray, p: int, A: np.ndarray) -> BSplineCurve:
        if self._weights is None:
            return BSplineCurve.from_checked(T, p, A)
        w = A[:, -1]
        if np.any(w <= 0):
            raise BsvizError("the operation produced a non-positive NURBS weight")
        return BSplineCurve.from_checked(T, p, A[:, :-1] / w[:, None], w)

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
        if p == 0:
            T, A = refine(self._knots, p, self._coefficients(), np.full(r, u))
        else:
            T, A = insert_repeated(self._knots, p, self._coefficients(), u, r)
        return self._from_coefficients(T, p, A)

    def insert_knots(self, values) -> BSplineCurve:
        """The same curve with every knot in ``values`` inserted, all in one pass.

        ``values`` may repeat a knot (each occurrence is one insertion) and be in any order;
        each must lie in the domain [T_p, T_n] and no multiplicity may exceed p + 1. The new
        control points come from the Oslo algorithm in its polar form (see
        :func:`bsviz.geometry.refine.refine`),
        the same curve as inserting the knots one by one with Boehm's algorithm (Sederberg
        §5.8), at the cost of one insertion. NURBS curves are refined in homogeneous coordinates.
        """
        try:
            X = np.sort(np.array(values, dtype=float).reshape(-1))
        except (TypeError, ValueError):
            raise BsvizError(f"the knots to insert must be numbers, got {values!r}") from None
        a, b = self.domain
        bad = np.flatnonzero(~np.isfinite(X) | (X < a) | (X > b))
        if bad.size:
            raise BsvizError(
                f"knot {X[bad[0]]!r} is outside the domain [{_fmt(a)}, {_fmt(b)}]; "
                "insert knots inside it"
            )
        p = self._degree
        merged = np.sort(np.concatenate([self._knots[1:-1], X]))
        if merged.size > p + 1 and (merged[p + 1 :] == merged[: -p - 1]).any():
            v = merged[p + 1 :][merged[p + 1 :] == merged[: -p - 1]][0]
            raise BsvizError(
                f"inserting these knots gives knot {_fmt(v)} a multiplicity above the "
                f"{p + 1} that degree {p} allows; insert it fewer times"
            )
        T, A = refine(self._knots, p, self._coefficients(), X)
        return self._from_coefficients(T, p, A)

    def _bezier_form(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Knots and coefficients after raising every domain knot to multiplicity p."""
        T, p = self._knots, self._degree
        a, b = self.domain
        D = T[np.searchsorted(T, a, side="left") : np.searchsorted(T, b, side="right")]
        starts = np.flatnonzero(np.concatenate([[True], D[1:] != D[:-1], [True]]))
        counts = np.diff(starts)  # multiplicity of each distinct knot of the (sorted) domain
        X = np.repeat(D[starts[:-1]], np.maximum(p - counts, 0))
        T, A = refine(T, p, self._coefficients(), X)
        spans = nonempty_spans(T)
        spans = spans[(T[spans] >= a) & (T[spans + 1] <= b)]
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
        blocks = A[(spans - p)[:, None] + np.arange(p + 1)]  # (segments, p + 1, width), one gather
        t0, t1 = T[spans].tolist(), T[spans + 1].tolist()
        if self._weights is None:
            return list(zip(t0, t1, blocks, strict=True))
        w = blocks[:, :, -1]
        points = blocks[:, :, :-1] / w[:, :, None]
        return list(zip(t0, t1, points, w, strict=True))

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
        first, vals = compact_basis(new_T, q, g)
        A = solve_collocation(first, vals, samples, "elevation system")
        return self._from_coefficients(new_T, q, A)
