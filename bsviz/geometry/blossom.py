"""Polar form (blossoms) of Bézier and B-spline curves, after Sederberg chapter 5 (Ramshaw's rules).

Knot vectors in this module are written the way Sederberg writes them (§5.3): *without* the
meaningless dummy knot at each end. A degree-n B-spline with N control points therefore has
m = N + n − 1 knots [t_1, ..., t_m], and its i-th control point is the polar value
P(t_i, ..., t_{i+n−1}) (§5.1, rule 2). Python lists are 0-based, so ``control_points[i]`` is
P(knots[i], ..., knots[i+n−1]). The curve is defined over [knots[n−1], knots[m−n]] and each
non-empty span [knots[k], knots[k+1]] with n−1 ≤ k ≤ m−n−1 carries one Bézier segment.
:func:`with_dummy_knots` and :func:`without_dummy_knots` convert to and from the full knot vector
(one extra knot at each end) used by Hovey, scipy and :func:`bsviz.geometry.basis.basis_functions`.

Everything is computed from the four rules of §5.1: Bézier labelling (rule 1), B-spline
labelling (rule 2), symmetry (rule 3) and the affine map (rule 4). A *segment* (span) is chosen
by the pair of knot values (a, b) that bound it; see :func:`segment_spans`.
"""

from __future__ import annotations

import numbers
from dataclasses import dataclass
from fractions import Fraction
from math import comb

import numpy as np

from bsviz.errors import BsvizError
from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.knots import check_degree, validate_knots

__all__ = [
    "Symbol",
    "PolarLabel",
    "with_dummy_knots",
    "without_dummy_knots",
    "polar_curve",
    "segment_spans",
    "control_point_labels",
    "bezier_labels",
    "polar_value",
    "bezier_polar_value",
    "polynomial_blossom",
    "bernstein_from_polynomial",
]

# --------------------------------------------------------------------------------------------
# Polar labels
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Symbol:
    """A symbolic polar argument such as the ``t`` of P(0,0,t) (Sederberg §5.1.1).

    ``value`` (optional) is the number the symbol stands for; it places the symbol among the
    numeric arguments when a label is sorted, so P(0,t,1) prints with t between 0 and 1.
    """

    name: str
    value: Fraction | float | None = None

    def __str__(self) -> str:
        return self.name


def exact(x):
    """A polar argument as Fraction when it is a (short) rational, else float; str → Symbol."""
    if isinstance(x, Symbol):
        return x
    if isinstance(x, str):
        try:
            return Fraction(x)
        except ValueError:
            return Symbol(x)
    if isinstance(x, bool):
        raise BsvizError(f"a polar argument must be a number or a symbol name, got {x!r}")
    if isinstance(x, Fraction):
        return x
    if isinstance(x, numbers.Integral):
        return Fraction(int(x))
    if isinstance(x, numbers.Real):
        xf = float(x)
        if not np.isfinite(xf):
            raise BsvizError(f"a polar argument must be finite, got {x!r}")
        f = Fraction(xf).limit_denominator(1000)
        return f if float(f) == xf else xf
    raise BsvizError(f"a polar argument must be a number or a symbol name, got {x!r}")


def _sort_key(a):
    if isinstance(a, Symbol):
        return (float("inf") if a.value is None else float(a.value), 1, a.name)
    return (float(a), 0, "")


def format_arg(a) -> str:
    if isinstance(a, Symbol):
        return a.name
    if isinstance(a, Fraction):
        return str(a)
    return f"{a:.6g}"


def format_exact(x) -> str:
    return format_arg(exact(x))


@dataclass(frozen=True)
class PolarLabel:
    """The label P(u_1, ..., u_n) of a polar value; arguments are kept sorted (rule 3, symmetry).

    Rational arguments are stored as :class:`fractions.Fraction`, so ``str()`` prints exactly as
    the text does: ``P(3,3,4)``, ``P(1/3,1,2)``; a string argument becomes a :class:`Symbol`:
    ``PolarLabel.of(0, 0, "t")`` prints ``P(0,0,t)``.
    """

    args: tuple

    def __post_init__(self):
        object.__setattr__(self, "args", tuple(sorted(map(exact, self.args), key=_sort_key)))

    @classmethod
    def of(cls, *args) -> PolarLabel:
        """``PolarLabel.of(3, 3, 4)`` — the label P(3,3,4)."""
        return cls(tuple(args))

    @property
    def degree(self) -> int:
        """Number of arguments n (the degree of the curve it labels)."""
        return len(self.args)

    def values(self) -> np.ndarray:
        """The arguments as floats; a symbol needs a ``value``."""
        out = []
        for a in self.args:
            if isinstance(a, Symbol):
                if a.value is None:
                    raise BsvizError(f"symbol {a.name} in {self} has no value to evaluate with")
                out.append(float(a.value))
            else:
                out.append(float(a))
        return np.array(out)

    def __str__(self) -> str:
        return "P(" + ",".join(format_arg(a) for a in self.args) + ")"


# --------------------------------------------------------------------------------------------
# Knot vectors in Sederberg's form
# --------------------------------------------------------------------------------------------


def with_dummy_knots(knots, first=None, last=None) -> np.ndarray:
    """Sederberg's knot vector plus one dummy knot at each end: the full (Hovey/scipy) vector.

    Sederberg §5.3: "in the real world you will always find a meaningless additional knot at the
    beginning and end of a knot vector"; its value has no effect on the curve. By default the
    end knots are repeated, so [0,0,0,1,3,4,4,4] becomes [0,0,0,0,1,3,4,4,4,4].
    """
    s = validate_knots(knots)
    a = s[0] if first is None else float(first)
    b = s[-1] if last is None else float(last)
    if a > s[0] or b < s[-1]:
        raise BsvizError(
            f"dummy knots must keep the vector non-decreasing: need first <= {s[0]:g} and "
            f"last >= {s[-1]:g}, got {a:g} and {b:g}"
        )
    return np.concatenate([[a], s, [b]])


def polar_curve(knots, degree, control_points) -> BSplineCurve:
    """The B-spline of a knot vector in Sederberg's form (§5.3: no dummy end knots)."""
    return BSplineCurve(with_dummy_knots(knots), degree, control_points)


def without_dummy_knots(full_knots) -> np.ndarray:
    """Drop the first and last knot of a full knot vector, giving Sederberg's form (§5.3)."""
    T = validate_knots(full_knots)
    if T.size < 4:
        raise BsvizError(f"a full knot vector needs at least 4 knots, got {T.size}")
    return T[1:-1]


@dataclass
class PolarSpline:
    sx: list  # exact knots (labels)
    s: np.ndarray  # float knots
    n: int
    P: np.ndarray  # (N, dim)
    scalar: bool  # control points were scalars

    @property
    def lo(self) -> int:
        return self.n - 1

    @property
    def hi(self) -> int:
        return self.s.size - self.n - 1


def as_points(control_points) -> tuple[np.ndarray, bool]:
    try:
        P = np.asarray(control_points, dtype=float)
    except (TypeError, ValueError):
        raise BsvizError("control points must be numbers or rows of coordinates") from None
    if P.ndim == 1:
        return P[:, None], True
    if P.ndim != 2:
        raise BsvizError(f"control points must be an (N, dim) array, got shape {P.shape}")
    if not np.all(np.isfinite(P)):
        raise BsvizError("control points must be finite numbers")
    return P, False


def polar_spline(knots, degree, control_points=None) -> PolarSpline:
    n = check_degree(degree)
    if n < 1:
        raise BsvizError("polar form needs degree >= 1 (a degree-0 polar value has no arguments)")
    s = validate_knots(knots)
    raw = list(knots) if isinstance(knots, list | tuple) else s.tolist()
    sx = [exact(x) for x in raw]
    values, counts = np.unique(s, return_counts=True)
    over = np.flatnonzero(counts > n)
    if over.size:
        v = values[over[0]]
        raise BsvizError(
            f"knot {v:g} appears {counts[over[0]]} times; in Sederberg's knot vector (no dummy end "
            f"knots) degree {n} allows at most {n} — use without_dummy_knots() on a full vector"
        )
    if control_points is None:
        P, scalar = np.zeros((s.size - n + 1, 1)), True
    else:
        P, scalar = as_points(control_points)
    want = s.size - n + 1
    if P.shape[0] != want:
        raise BsvizError(
            f"wrong number of control points: degree {n} with {s.size} knots (Sederberg's form, "
            f"no dummy end knots) needs {want} (knots − degree + 1), got {P.shape[0]}"
        )
    if want < n + 1:
        raise BsvizError(
            f"degree {n} needs at least {2 * n} knots (n + 1 control points), got {s.size}"
        )
    return PolarSpline(sx, s, n, P, scalar)


def spline_spans(sp: PolarSpline) -> list[int]:
    return [k for k in range(sp.lo, sp.hi + 1) if sp.s[k] < sp.s[k + 1]]


def segment_spans(knots, degree) -> list[tuple]:
    """The non-empty knot spans (a, b) of the curve's Bézier segments, left to right (§5.4).

    For cubic knots 1..8 (Figure 5.3) this is [(3, 4), (4, 5), (5, 6)]. These pairs are what
    the ``span`` argument of the other functions accepts.
    """
    sp = polar_spline(knots, degree)
    return [(sp.sx[k], sp.sx[k + 1]) for k in spline_spans(sp)]


def span_of_value(sp: PolarSpline, x: float) -> int:
    ks = spline_spans(sp)
    if not ks:
        raise BsvizError("the curve has no non-empty span (all its domain knots are equal)")
    if x < sp.s[ks[0]]:
        return ks[0]
    for k in ks:
        if x < sp.s[k + 1]:
            return k
    return ks[-1]


def span_index(sp: PolarSpline, span, args=None) -> int:
    if span is None:
        if args is None:
            raise BsvizError("say which segment: pass span=(a, b)")
        return span_of_value(sp, float(np.mean(args)))
    try:
        a, b = (float(v) for v in span)
    except (TypeError, ValueError):
        raise BsvizError(f"span must be a pair of knot values (a, b), got {span!r}") from None
    good = ", ".join(
        f"[{format_arg(sp.sx[k])},{format_arg(sp.sx[k + 1])}]" for k in spline_spans(sp)
    )
    hits = np.flatnonzero(sp.s == a)
    if a >= b or hits.size == 0 or hits[-1] + 1 >= sp.s.size or sp.s[hits[-1] + 1] != b:
        raise BsvizError(
            f"[{a:g},{b:g}] is not a non-empty knot span; the curve's spans are {good}"
        )
    k = int(hits[-1])
    if not sp.lo <= k <= sp.hi:
        raise BsvizError(f"[{a:g},{b:g}] lies outside the curve's domain; its spans are {good}")
    return k


def control_point_labels(knots, degree) -> list[PolarLabel]:
    """Polar labels of the control points: the i-th is P(t_i, ..., t_{i+n−1}) (§5.1 rule 2).

    >>> [str(p) for p in control_point_labels([0, 0, 0, 1, 3, 4, 4, 4], 3)]
    ['P(0,0,0)', 'P(0,0,1)', 'P(0,1,3)', 'P(1,3,4)', 'P(3,4,4)', 'P(4,4,4)']
    """
    sp = polar_spline(knots, degree)
    return [PolarLabel(tuple(sp.sx[i : i + sp.n])) for i in range(sp.P.shape[0])]


def bezier_labels(degree, interval=(0, 1)) -> list[PolarLabel]:
    """Polar labels of a Bézier curve over [a, b]: P_i = P(a^{n−i}, b^i) (§5.1 rule 1)."""
    n = check_degree(degree)
    a, b = interval
    return [PolarLabel((a,) * (n - i) + (b,) * i) for i in range(n + 1)]


# --------------------------------------------------------------------------------------------
# Polar values
# --------------------------------------------------------------------------------------------


def polar_rows(sp: PolarSpline, k: int, U: np.ndarray) -> np.ndarray:
    """Polar values of segment k at each row of U (shape (M, n)), by rule 4 applied n times.

    Level r replaces one knot of each label by u_r: Q_i^r = ((t_{i+n−r} − u_r) Q_{i−1}^{r−1} +
    (u_r − t_{i−1}) Q_i^{r−1}) / (t_{i+n−r} − t_{i−1}), whose label is {t_i..t_{i+n−r−1}, u_1..u_r}.
    """
    n, s = sp.n, sp.s
    M = U.shape[0]
    Q = [np.broadcast_to(sp.P[i], (M, sp.P.shape[1])) for i in range(k - n + 1, k + 2)]
    for r in range(1, n + 1):
        u = U[:, r - 1 : r]
        Q = [
            Q[j] + (u - s[i - 1]) / (s[i + n - r] - s[i - 1]) * (Q[j + 1] - Q[j])
            for j, i in enumerate(range(k - n + 1 + r, k + 2))
        ]
    return Q[0]


def _as_args(args, n: int) -> tuple[np.ndarray, bool]:
    if isinstance(args, PolarLabel):
        args = args.values()
    U = np.asarray(args, dtype=float)
    single = U.ndim == 1
    U = np.atleast_2d(U)
    if U.ndim != 2 or U.shape[1] != n:
        raise BsvizError(f"a degree-{n} polar value takes {n} arguments, got shape {U.shape}")
    if not np.all(np.isfinite(U)):
        raise BsvizError("polar arguments must be finite numbers")
    return U, single


def polar_value(knots, degree, control_points, args, span=None) -> np.ndarray:
    """The polar value (blossom) P(u_1, ..., u_n) of one segment of a B-spline (§5.1, §5.9).

    ``knots`` is Sederberg's knot vector (no dummy end knots), ``control_points`` has
    len(knots) − degree + 1 rows. ``span=(a, b)`` picks the segment over [a, b]; with
    ``span=None`` the segment containing the mean of the arguments is used (clamped to the
    domain), so P(t,...,t) is the curve point at t. ``args`` is one list of n arguments, or an
    (M, n) array for M polar values at once. The result is symmetric, affine in each argument,
    and equals control point i when ``args`` is its label.
    """
    sp = polar_spline(knots, degree, control_points)
    U, single = _as_args(args, sp.n)
    k = span_index(sp, span, U[0] if span is None else None)
    out = polar_rows(sp, k, U)
    if sp.scalar:
        out = out[:, 0]
    return out[0] if single else out


def bezier_knots(n: int, interval) -> list:
    a, b = interval
    if not float(a) < float(b):
        raise BsvizError(f"a Bézier parameter interval [a, b] needs a < b, got [{a}, {b}]")
    return [a] * n + [b] * n


def bezier_polar_value(points, args, interval=(0, 1)) -> np.ndarray:
    """Polar value of a Bézier curve over [a, b] with control points P(a^{n−i} b^i) (§5.1.1).

    A Bézier curve is the B-spline with Sederberg knot vector [a,...,a, b,...,b] (n of each).
    """
    P, _ = as_points(points)
    n = P.shape[0] - 1
    if n < 1:
        raise BsvizError("a Bézier curve needs at least two control points")
    return polar_value(bezier_knots(n, interval), n, points, args, span=interval)


def polynomial_blossom(coeffs, degree=None):
    """The blossom p[t_1..t_n] of p(t) = Σ c_i t^i (§5.2); ``coeffs`` ascending: c_0, c_1, ...

    p[t_1..t_n] = Σ_i c_i e_i(t_1..t_n) / C(n, i), with e_i the elementary symmetric polynomials,
    which is the text's recursive p_i. ``degree`` n defaults to len(coeffs) − 1 and may be larger
    (then the blossom is of p seen as a degree-n polynomial). Exact inputs (ints, Fractions) give
    exact results. Coefficient rows (shape (m+1, dim)) blossom a polynomial curve.

    >>> b = polynomial_blossom([1, 3, 6, 1])        # t^3 + 6t^2 + 3t + 1
    >>> b(0, 0, 1), b(0, 1, 1)
    (Fraction(2, 1), Fraction(5, 1))
    """
    exact = all(isinstance(c, numbers.Rational) for c in np.ravel(np.asarray(coeffs, dtype=object)))
    c = list(coeffs) if exact else np.asarray(coeffs, dtype=float)
    m = len(c) - 1
    n = m if degree is None else check_degree(degree)
    if m < 0 or n < m:
        raise BsvizError(f"a degree-{n} blossom needs at most {n + 1} coefficients, got {m + 1}")

    def blossom(*args):
        if len(args) == 1 and np.ndim(args[0]) == 1:
            args = tuple(args[0])
        if len(args) != n:
            raise BsvizError(f"this blossom takes {n} arguments, got {len(args)}")
        ok = exact and all(isinstance(a, numbers.Rational) for a in args)
        xs = [Fraction(a) for a in args] if ok else [float(a) for a in args]
        e = [Fraction(1) if ok else 1.0] + [0] * n
        for x in xs:
            for i in range(n, 0, -1):
                e[i] = e[i] + x * e[i - 1]
        if ok:
            return sum((Fraction(ci) * e[i] / comb(n, i) for i, ci in enumerate(c)), Fraction(0))
        w = np.array([float(e[i]) / comb(n, i) for i in range(m + 1)])
        return np.tensordot(w, np.asarray(c, dtype=float), axes=1)

    return blossom


def bernstein_from_polynomial(coeffs, interval=(0, 1), degree=None) -> np.ndarray:
    """Bernstein (Bézier) coefficients b_i = p[a^{n−i}, b^i] of p(t) = Σ c_i t^i (§5.2 theorem).

    >>> bernstein_from_polynomial([1, 3, 6, 1])     # t^3 + 6t^2 + 3t + 1 over [0, 1]
    array([ 1.,  2.,  5., 11.])
    """
    blossom = polynomial_blossom(coeffs, degree)
    m = len(coeffs) - 1
    n = m if degree is None else check_degree(degree)
    a, b = interval
    return np.array([blossom(*([a] * (n - i) + [b] * i)) for i in range(n + 1)], dtype=float)
