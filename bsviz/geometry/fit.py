"""Curves from sample points (Hovey ch. 3) and spline approximation of functions (cao).

Interpolation (s = n, Hovey §3.1.2) and least-squares approximation (s > n, Hovey §3.1.3 after
Piegl & Tiller §9.4.1) solve with the sample basis matrix N of Hovey eq. 3.2–3.5. N has at most
p + 1 non-zeros per row, in consecutive columns, so bsviz builds it in compact form from
``basis_nonzero`` and solves banded systems with LAPACK (:mod:`bsviz.geometry.banded`), never a
dense one.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bsviz.errors import BsvizError
from bsviz.geometry.banded import (
    collocation_band,
    normal_equations,
    solve_band,
    solve_positive_definite,
)
from bsviz.geometry.basis import basis_nonzero, compact_basis
from bsviz.geometry.checks import point_rows
from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.knots import (
    check_degree,
    greville_abscissae,
    open_uniform_knots,
    validate_knots,
)

__all__ = [
    "sample_parameters",
    "fit_knots",
    "interpolate",
    "approximate",
    "SplineApproximation",
    "spline_approximation",
]

_min = np.minimum.reduce  # no Python wrapper: small arrays are common
_PARAMETER_METHODS = ("uniform", "chord", "centripetal")
_KNOT_METHODS = ("equal", "average")


def _as_samples(points) -> np.ndarray:
    return point_rows(points, "sample points", "sample point", min_rows=2)


def sample_parameters(points, method: str = "chord") -> np.ndarray:
    """Parameters τ_0 = 0 < … < τ_s = 1 for the sample points Π_0..Π_s (Hovey §3.1.1–3.1.2).

    ``'uniform'``: τ_k = k / s (eq. 3.6). ``'chord'``: steps |Π_k − Π_{k−1}| / C, C the total
    chord length (eq. 3.7–3.8). ``'centripetal'``: steps √|Π_k − Π_{k−1}| / D (eq. 3.10–3.11).
    Two equal consecutive points would repeat a parameter; that raises :class:`BsvizError`.
    """
    Q = _as_samples(points)
    s = Q.shape[0] - 1
    if method == "uniform":
        return np.arange(s + 1) / s
    if method not in _PARAMETER_METHODS:
        raise BsvizError(f"unknown parameter method {method!r}; use one of {_PARAMETER_METHODS}")
    d = np.diff(Q, axis=0)
    steps = np.sqrt(np.einsum("ij,ij->i", d, d))
    same = np.flatnonzero(steps == 0)
    if same.size:
        k = int(same[0])
        raise BsvizError(
            f"two sample points coincide (points {k} and {k + 1}): {method} parameters repeat; "
            "remove duplicates"
        )
    if method == "centripetal":
        steps = np.sqrt(steps)
    tau = np.concatenate([[0.0], np.cumsum(steps)]) / steps.sum()
    tau[-1] = 1.0
    return tau


def _as_parameters(params, count: int | None = None) -> np.ndarray:
    tau = np.asarray(params, dtype=float)
    if tau.ndim != 1 or tau.size < 2 or not np.isfinite(tau).all():
        raise BsvizError("parameters must be a flat list of at least two finite numbers")
    if count is not None and tau.size != count:
        raise BsvizError(f"need one parameter per sample point ({count}), got {tau.size}")
    steps = tau[1:] - tau[:-1]
    if steps.min() <= 0:
        k = int(np.flatnonzero(steps <= 0)[0])
        raise BsvizError(
            f"parameters must increase: τ_{k + 1} = {tau[k + 1]:g} does not exceed "
            f"τ_{k} = {tau[k]:g} (sample points {k} and {k + 1})"
        )
    return tau


def fit_knots(params, degree: int, n_control: int, method: str = "average") -> np.ndarray:
    """An open knot vector (Hovey eq. 1.18) for fitting n_control control points at ``params``.

    ``'equal'``: T_{p+j} = τ_0 + (τ_s − τ_0) j / (n + 1 − p), j = 1..n − p (Hovey eq. 3.12, with
    n + 1 = n_control). ``'average'``: for interpolation (as many parameters as control points)
    T_{p+j} = (τ_j + … + τ_{j+p−1}) / p (Hovey eq. 3.13); for approximation (more parameters)
    Piegl & Tiller eq. 9.69, which puts at least one parameter in every knot span: with
    d = (s + 1)/(n − p + 1), i = ⌊j d⌋, α = j d − i, T_{p+j} = (1 − α) τ_{i−1} + α τ_i.
    """
    tau = _as_parameters(params)
    p = check_degree(degree)
    N = int(n_control)
    if p < 1:
        raise BsvizError("curve fitting needs degree >= 1")
    if N < p + 1:
        raise BsvizError(f"degree {p} needs at least {p + 1} control points, got {N}")
    if tau.size < N:
        raise BsvizError(
            f"{N} control points need at least {N} sample points, got {tau.size}; "
            "use fewer control points"
        )
    a, b = tau[0], tau[-1]
    j = np.arange(1, N - p)
    if method == "equal":
        inner = a + (b - a) * j / (N - p)
    elif method == "average":
        if tau.size == N:
            c = np.concatenate([[0.0], np.cumsum(tau)])
            inner = (c[j + p] - c[j]) / p
        else:
            d = tau.size / (N - p)
            i = np.floor(j * d).astype(int)
            alpha = j * d - i
            inner = (1.0 - alpha) * tau[i - 1] + alpha * tau[i]
    else:
        raise BsvizError(f"unknown knot method {method!r}; use one of {_KNOT_METHODS}")
    return np.concatenate([np.full(p + 1, a), inner, np.full(p + 1, b)])


def _setup(Q, degree, n_control, parameters, knots):
    """Degree, parameters and knots of a fit to the sample points Q (checked by the caller)."""
    p = check_degree(degree)
    if p < 1:
        raise BsvizError("curve fitting needs degree >= 1")
    if isinstance(parameters, str):
        tau = sample_parameters(Q, parameters)
    else:
        tau = _as_parameters(parameters, Q.shape[0])
    if isinstance(knots, str):
        T = fit_knots(tau, p, n_control, knots)
    else:
        T = validate_knots(knots, p, n_control)
    return Q, p, tau, T


def interpolate(points, degree: int = 3, parameters="chord", knots="average") -> BSplineCurve:
    """The B-spline curve of ``degree`` through every sample point (Hovey §3.1.2, s = n).

    ``parameters``: a method of :func:`sample_parameters` or the τ_k themselves; ``knots``: a
    method of :func:`fit_knots` or a knot vector. Solves N P̃ = Π (Hovey eq. 3.4–3.5), N in LAPACK
    band storage (LU, ``dgbsv``). The Schoenberg–Whitney condition N_k(τ_k) ≠ 0 is checked first,
    so a singular system is reported with the sample point that causes it.
    """
    Q0 = _as_samples(points)
    n = Q0.shape[0]
    Q, p, tau, T = _setup(Q0, degree, n, parameters, knots)
    first, values = compact_basis(T, p, tau)
    ab, kl, ku = collocation_band(first, values)
    diagonal = ab[kl + ku]  # N_k(τ_k), k = 0..n − 1 (0 where τ_k is outside its support)
    if _min(diagonal) <= 1e-14:
        k = int(np.flatnonzero(diagonal <= 1e-14)[0])
        raise BsvizError(
            f"sample point {k} (τ = {tau[k]:g}) lies outside the support of basis function N_{k}: "
            f"the knots fail the Schoenberg–Whitney condition T_{k} < τ_{k} < T_{k + p + 1}; "
            "use knots='average'"
        )
    P = solve_band(ab, kl, ku, Q, "interpolation system")
    return BSplineCurve.from_checked(T, p, P)


def approximate(
    points, degree: int = 3, n_control: int = 8, parameters="chord", knots="average"
) -> BSplineCurve:
    """Least-squares B-spline curve with n_control control points (Hovey §3.1.3, s > n).

    This is Piegl & Tiller's method (§9.4.1), which Hovey cites: the end control points are fixed
    to the end samples, P̃_0 = Π_0 and P̃_n = Π_s, and the interior control points minimise
    Σ_{k=1}^{s−1} |Π_k − C(τ_k)|². The normal equations (Nᵀ N) P̃ = Nᵀ R are banded (bandwidth p)
    and symmetric positive definite when every interior basis function meets a parameter; the
    default knot placement (Piegl eq. 9.69) ensures that.
    """
    Q0 = _as_samples(points)
    N = int(n_control)
    s1 = Q0.shape[0]
    if N >= s1:
        if N == s1:
            return interpolate(Q0, degree, parameters, knots)
        raise BsvizError(
            f"{N} control points need at least {N} sample points, got {s1}; "
            "use fewer control points"
        )
    Q, p, tau, T = _setup(Q0, degree, N, parameters, knots)
    P = np.empty((N, Q.shape[1]))
    P[0], P[-1] = Q[0], Q[-1]
    if N > 2:
        first, values = compact_basis(T, p, tau[1:-1])
        cols = first[:, None] + np.arange(p + 1)
        R = Q[1:-1] - (
            np.where(cols == 0, values, 0.0).sum(axis=1)[:, None] * Q[0]
            + np.where(cols == N - 1, values, 0.0).sum(axis=1)[:, None] * Q[-1]
        )
        # unknowns P̃_1..P̃_{N−2}: columns 1..N − 2 of N, renumbered from 0
        band, rhs = normal_equations(first - 1, values, R, N - 2)
        bad = np.flatnonzero(band[0] <= 1e-14)
        if bad.size:
            i = int(bad[0]) + 1
            raise BsvizError(
                f"control point {i} influences no sample point: no parameter lies in "
                f"(T_{i}, T_{i + p + 1}); use fewer control points or knots='average'"
            )
        P[1:-1] = solve_positive_definite(band, rhs, "least-squares system")
    return BSplineCurve.from_checked(T, p, P)


@dataclass(frozen=True)
class SplineApproximation:
    """cao's spline approximation S_f(t) = Σ_{i=0}^{n−1} f(t_i*) B_{i,k}(t) of f on [a, b].

    ``knots`` t_0 = … = t_k = a < … < b = t_n = … = t_{n+k}, ``greville`` the t_i* (mean of k
    knots), ``coefficients`` the f(t_i*). Because Σ t_i* B_{i,k}(t) = t (Sederberg §5.10),
    :attr:`curve` — the control points (t_i*, f(t_i*)) — is the graph of S_f.
    """

    knots: np.ndarray
    degree: int
    greville: np.ndarray
    coefficients: np.ndarray

    @property
    def interval(self) -> tuple[float, float]:
        return float(self.knots[0]), float(self.knots[-1])

    @property
    def mesh(self) -> float:
        """h = sup_i (t_{i+1} − t_i), the mesh size of cao's error bound."""
        return float(np.diff(self.knots).max())

    @property
    def curve(self) -> BSplineCurve:
        """The graph of S_f as a plane B-spline curve with control points (t_i*, f(t_i*))."""
        return BSplineCurve(
            self.knots, self.degree, np.column_stack([self.greville, self.coefficients])
        )

    def _evaluate(self, degree: int, coefficients: np.ndarray, x) -> np.ndarray:
        t = np.atleast_1d(np.asarray(x, dtype=float))
        a, b = self.interval
        if t.size and (t.min() < a or t.max() > b):
            raise BsvizError(f"x must lie in the interval [{a:g}, {b:g}]")
        first, values = basis_nonzero(self.knots, degree, t)
        idx = first[:, None] + np.arange(degree + 1)
        ok = (idx >= 0) & (idx < coefficients.size)
        return np.where(ok, values * coefficients[np.clip(idx, 0, coefficients.size - 1)], 0.0).sum(
            1
        )

    def __call__(self, x) -> np.ndarray:
        """S_f(x) for x in [a, b]."""
        return self._evaluate(self.degree, self.coefficients, x)

    def derivative(self, x) -> np.ndarray:
        """S_f'(x) = Σ_{i=1}^{n−1} k (f(t_i*) − f(t_{i−1}*)) / (t_{i+k} − t_i) B_{i,k−1}(x) (cao).

        The B_{i,k−1} live on the same knot vector (n + 1 of them; i = 0 and i = n get 0), with
        x/0 = 0. The right derivative is used at the knots.
        """
        k, T, c = self.degree, self.knots, self.coefficients
        n = c.size
        if k == 0:
            return np.zeros(np.atleast_1d(x).shape)
        i = np.arange(1, n)
        d = T[i + k] - T[i]
        inner = np.divide(k * (c[1:] - c[:-1]), d, out=np.zeros(n - 1), where=d > 0)
        return self._evaluate(k - 1, np.concatenate([[0.0], inner, [0.0]]), x)

    def printed_error_bound(self, second_derivative_sup: float) -> float:
        """cao's bound as printed: h²/(2k²) ‖f''‖∞, h = sup_i (t_{i+1} − t_i).

        Warning: it holds for k = 1 and k = 2 (sharp for k = 2) but not for k ≥ 3: with f = x²
        and uniform interior knots the error of the cubic S_f is h²/3, three times this bound.
        :meth:`error_bound` is a bound that holds.
        """
        k = max(self.degree, 1)
        return self.mesh**2 / (2 * k * k) * float(second_derivative_sup)

    def error_bound(self, second_derivative_sup: float, per_span: int = 64) -> float:
        """A valid bound: ‖f − S_f‖∞ ≤ ½ ‖f''‖∞ max_x Σ_i B_{i,k}(x) (t_i* − x)².

        S_f reproduces straight lines, so Taylor's theorem at x gives the bound (de Boor, *A
        Practical Guide to Splines*, Schoenberg's variation-diminishing approximation). The
        maximum is taken on ``per_span`` points a span; for uniform interior knots and k ≥ 2 it
        equals (k + 1) h²/12, so the bound is (k + 1) h²/24 ‖f''‖∞.
        """
        a, b = self.interval
        x = np.linspace(a, b, per_span * (self.knots.size - 1) + 1)
        variance = self._evaluate(self.degree, self.greville**2, x) - x * x
        return 0.5 * float(second_derivative_sup) * float(max(variance.max(), 0.0))

    def errors(self, f, df=None, per_span: int = 64, gauss: int = 8) -> dict[str, float]:
        """L∞ and L² errors of S_f (and of S_f' when the derivative ``df`` is given).

        L∞ is the maximum over ``per_span`` equal steps in every knot span; L² is
        (∫_a^b (f − S_f)² dx)^{1/2} by ``gauss``-point Gauss–Legendre on four sub-intervals of
        every span. Keys: ``linf``, ``l2`` and, with ``df``, ``linf_derivative``, ``l2_derivative``.
        """
        a, b = self.interval
        x = np.linspace(a, b, per_span * (self.knots.size - 1) + 1)
        nodes, w = np.polynomial.legendre.leggauss(gauss)
        edges = np.unique(self.knots)
        edges = np.unique(
            np.concatenate(
                [np.linspace(u, v, 5) for u, v in zip(edges[:-1], edges[1:], strict=True)]
            )
        )
        half = 0.5 * np.diff(edges)
        xq = (0.5 * (edges[:-1] + edges[1:]))[:, None] + half[:, None] * nodes[None, :]
        wq = (half[:, None] * w[None, :]).ravel()
        xq = np.clip(xq.ravel(), a, b)

        def norms(g, s):
            return float(np.abs(g(x) - s(x)).max()), float(
                np.sqrt(np.sum(wq * (g(xq) - s(xq)) ** 2))
            )

        out = dict(zip(("linf", "l2"), norms(f, self), strict=True))
        if df is not None:
            out.update(
                zip(("linf_derivative", "l2_derivative"), norms(df, self.derivative), strict=True)
            )
        return out


def spline_approximation(
    f, degree: int = 3, n: int = 10, interval=(0.0, 1.0)
) -> SplineApproximation:
    """cao's B-spline approximation S_f of a function f on [a, b] (§"Approximation par B-Splines").

    n basis functions B_{i,k}, i = 0..n − 1, on the clamped knot vector of n + k + 1 knots with
    n − k equal interior spans (t_0 = … = t_k = a, t_n = … = t_{n+k} = b); t_i* = (t_{i+1} + … +
    t_{i+k})/k (the Greville abscissae) and S_f = Σ f(t_i*) B_{i,k}. ``f`` is called once with the
    array of the t_i*.
    """
    k = check_degree(degree)
    if k < 1:
        raise BsvizError("spline approximation needs degree k >= 1 (t_i* averages k knots)")
    try:
        a, b = (float(v) for v in interval)
    except (TypeError, ValueError):
        raise BsvizError(f"interval must be a pair (a, b), got {interval!r}") from None
    if not (np.isfinite(a) and np.isfinite(b) and a < b):
        raise BsvizError(f"interval must satisfy a < b, got ({a:g}, {b:g})")
    T = open_uniform_knots(k, n, a, b)
    g = greville_abscissae(T, k)
    c = np.asarray(f(g), dtype=float).reshape(-1)
    if c.shape != g.shape or not np.all(np.isfinite(c)):
        raise BsvizError("f must return one finite number for each of the n points t_i*")
    return SplineApproximation(T, k, g, c)
