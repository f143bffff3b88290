"""Knot intervals (Sederberg §5.12–5.13): knot information written on the control polygon.

A knot interval is the difference of two consecutive knots, the parameter length of one curve
segment (§5.12). For odd degree n = 2m + 1 the interval d_i sits on the polygon edge P_i–P_{i+1};
for even degree n = 2m on the control point P_i. In Sederberg's knot vector (no dummy end knots,
see :mod:`bsviz.geometry.blossom`) with knots t_0, t_1, ... (0-based) this means

* odd n: edge i carries d_i = t_{i+m+1} − t_{i+m} — the middle span of P_i's and P_{i+1}'s labels;
* even n: vertex i carries d_i = t_{i+m} − t_{i+m−1} — the middle span of P_i's label.

So the difference t_{q+1} − t_q is d_{q−o} with o = (n − 1) // 2. An open curve has o
"end-condition" intervals d_{−o}..d_{−1} before the first edge or vertex and o after the last
one (the text says (n − 1)/2, which is right for odd n; for even n it is n/2 − 1), hung on
phantom edges or vertices. A periodic curve has none: its N control points carry d_0..d_{N−1}
and all indices are taken modulo N.

Every operation here is the polygon-level rule of the text; the tests check each against the
knot-vector algorithm of :mod:`bsviz.geometry.blossom` on the same curve. Parameters: for both
kinds of
curve the knot at the start of d_0 is the ``origin`` (0 by default), as in Figure 5.17.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bsviz.errors import BsvizError
from bsviz.geometry.basis import basis_functions
from bsviz.geometry.blossom import polar_curve, with_dummy_knots
from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.knots import check_degree, validate_knots

__all__ = [
    "KnotIntervals",
    "knot_intervals",
    "unwrap",
    "curve_points",
    "interval_curve",
    "edge_division_points",
    "split_interval",
    "expand_split_interval",
    "halve_intervals",
    "elevate_degree_intervals",
    "hodograph_intervals",
    "interval_polar_labels",
]


@dataclass(frozen=True)
class KnotIntervals:
    """The knot intervals of a B-spline (§5.12).

    ``d[i]`` is d_i, on edge P_i–P_{i+1} (odd degree) or on vertex P_i (even degree); ``start``
    and ``end`` are an open curve's end-condition intervals (d_{−o}..d_{−1} and those after the
    last edge or vertex, o = (degree − 1) // 2 each); a ``periodic`` curve has none.
    """

    degree: int
    d: tuple
    start: tuple = ()
    end: tuple = ()
    periodic: bool = False

    def __post_init__(self):
        n = check_degree(self.degree)
        if n < 1:
            raise BsvizError("knot intervals need degree >= 1")
        object.__setattr__(self, "degree", n)
        for name in ("d", "start", "end"):
            v = np.asarray(getattr(self, name), dtype=float).ravel()
            if not np.all(np.isfinite(v)) or np.any(v < 0):
                raise BsvizError(f"knot intervals must be finite and >= 0, got {name} = {v}")
            object.__setattr__(self, name, tuple(float(x) for x in v))
        o = self.offset
        if self.periodic:
            if self.start or self.end:
                raise BsvizError("a periodic curve has no end-condition intervals")
            if len(self.d) < n + 1:
                raise BsvizError(f"a periodic degree-{n} curve needs at least {n + 1} intervals")
        elif len(self.start) != o or len(self.end) != o:
            raise BsvizError(
                f"an open degree-{n} curve needs {o} end-condition interval(s) at each end, got "
                f"{len(self.start)} and {len(self.end)}"
            )

    @property
    def offset(self) -> int:
        """o = (n − 1) // 2: t_{q+1} − t_q = d_{q−o}, and the number of end intervals per end."""
        return (self.degree - 1) // 2

    @property
    def on(self) -> str:
        """``"edges"`` for odd degree, ``"vertices"`` for even degree."""
        return "edges" if self.degree % 2 else "vertices"

    @property
    def n_points(self) -> int:
        """Number of control points the intervals belong to (distinct ones, if periodic)."""
        if self.periodic or self.degree % 2 == 0:
            return len(self.d)
        return len(self.d) + 1

    def __getitem__(self, j: int) -> float:
        """d_j, with end-condition intervals at j < 0 and j ≥ len(d) (periodic: j mod N)."""
        if self.periodic:
            return self.d[j % len(self.d)]
        seq = self.start + self.d + self.end
        q = j + self.offset
        if not 0 <= q < len(seq):
            raise BsvizError(f"d_{j} does not exist for this curve")
        return seq[q]

    def differences(self) -> np.ndarray:
        """All knot differences t_{q+1} − t_q of the (unwrapped) Sederberg knot vector."""
        if self.periodic:
            N, n, o = len(self.d), self.degree, self.offset
            return np.array([self.d[(q - o) % N] for q in range(N + 2 * n - 2)])
        return np.array(self.start + self.d + self.end)

    def knot_vector(self, origin: float = 0.0) -> np.ndarray:
        """Sederberg's knot vector with the knot at the start of d_0 equal to ``origin``.

        A periodic curve is unwrapped into an open one whose N + n control points repeat the
        first n (§5.6).
        """
        diffs = self.differences()
        t = np.concatenate([[0.0], np.cumsum(diffs)])
        return t - t[self.offset] + float(origin)


def knot_intervals(knots, degree) -> KnotIntervals:
    """The knot intervals of a Sederberg knot vector (§5.12, Figure 5.14).

    >>> knot_intervals([0, 0, 0, 1, 3, 4, 4, 4], 3)    # cubic: one end interval per end
    KnotIntervals(degree=3, d=(0.0, 1.0, 2.0, 1.0, 0.0), start=(0.0,), end=(0.0,), periodic=False)
    """
    n = check_degree(degree)
    s = validate_knots(knots)
    o = (n - 1) // 2
    diffs = np.diff(s)
    if diffs.size < 2 * o + 1:
        raise BsvizError(f"degree {n} needs at least {2 * o + 2} knots")
    return KnotIntervals(n, diffs[o : diffs.size - o], diffs[:o], diffs[diffs.size - o :])


def _points(points, iv: KnotIntervals) -> np.ndarray:
    P = np.asarray(points, dtype=float)
    if P.ndim != 2:
        raise BsvizError(f"control points must be an (N, dim) array, got shape {P.shape}")
    if P.shape[0] != iv.n_points:
        raise BsvizError(
            f"{iv.n_points} control points go with these {len(iv.d)} knot intervals "
            f"(degree {iv.degree}, on {iv.on}), got {P.shape[0]}"
        )
    return P


def unwrap(points, intervals: KnotIntervals, origin: float = 0.0):
    """(Sederberg knot vector, control points) of the same curve, for knot-vector algorithms.

    A periodic polygon P_0..P_{N−1} becomes P_0..P_{N−1}, P_0..P_{n−1} (§5.6).
    """
    P = _points(points, intervals)
    if intervals.periodic:
        P = np.concatenate([P, P[: intervals.degree]])
    return intervals.knot_vector(origin), P


def interval_curve(points, intervals: KnotIntervals, origin: float = 0.0) -> BSplineCurve:
    """The B-spline the polygon and knot intervals define, through its knot vector (§5.12)."""
    s, P = unwrap(points, intervals, origin)
    return polar_curve(s, intervals.degree, P)


def curve_points(points, intervals: KnotIntervals, tau, origin: float = 0.0) -> np.ndarray:
    """Curve points at parameters ``tau`` (the knot at the start of d_0 is ``origin``).

    A periodic curve is evaluated at tau modulo its period Σ d_i.
    """
    s, P = unwrap(points, intervals, origin)
    n = intervals.degree
    x = np.atleast_1d(np.asarray(tau, dtype=float))
    if intervals.periodic:
        a, period = s[n - 1], float(sum(intervals.d))
        x = a + np.mod(x - a, period)
    return basis_functions(with_dummy_knots(s), n, x) @ P


def _edge_fraction(iv: KnotIntervals, e: int, q0: int, t: float) -> float:
    """Where the point t of the way along d_{q0−o} sits on edge e (segments D_e..D_{e+n−1})."""
    o, n = iv.offset, iv.degree
    seg = [iv[q - o] for q in range(e, e + n)]
    total = sum(seg)
    if total == 0:
        raise BsvizError(f"edge {e} carries only zero knot intervals; it cannot be split")
    return (sum(seg[: q0 - e]) + t * seg[q0 - e]) / total


def edge_division_points(points, intervals: KnotIntervals) -> list[np.ndarray]:
    """The points dividing each edge in proportion to its n knot intervals (§5.12.1, Fig. 5.18a).

    For a cubic, edge P_i–P_{i+1} is split in the ratio d_{i−1} : d_i : d_{i+1}; the two points
    are P(t_{i+1}, t_{i+1}, t_{i+2}) and P(t_{i+1}, t_{i+2}, t_{i+2}), the Bézier points of
    segment d_i. Returns one (n − 1, dim) array per edge.
    """
    P = _points(points, intervals)
    n, N = intervals.degree, P.shape[0]
    edges = range(N) if intervals.periodic else range(N - 1)
    out = []
    for e in edges:
        a, b = P[e], P[(e + 1) % N]
        seg = np.array([intervals[q - intervals.offset] for q in range(e, e + n)])
        f = np.cumsum(seg)[:-1] / seg.sum()
        out.append(a + f[:, None] * (b - a))
    return out


def split_interval(points, intervals: KnotIntervals, j: int, t: float):
    """Knot insertion by splitting knot interval d_j at the fraction t (§5.12.1, Figure 5.18).

    Each of the n edges that carry d_j gets a new point t of the way along its d_j segment; those
    n points replace the n − 1 control points between them, and d_j becomes t·d_j, (1 − t)·d_j.
    Indices of the other intervals are kept (for a periodic curve the polygon is rotated to
    match). Returns (points, intervals).
    """
    iv = intervals
    P = _points(points, iv)
    n, o, N = iv.degree, iv.offset, P.shape[0]
    t = float(t)
    if not 0.0 <= t <= 1.0:
        raise BsvizError(f"split fraction t must lie in [0, 1], got {t:g}")
    if iv.periodic:
        j %= N
        if N < n:
            raise BsvizError(f"a periodic polygon needs at least {n} points to split an interval")
    elif not n - 1 - o <= j <= N - 2 - o:
        raise BsvizError(
            f"d_{j} is not a knot interval of the curve's domain; split one of "
            f"d_{n - 1 - o}..d_{N - 2 - o}"
        )
    q0 = j + o
    first = q0 - n + 1
    new = []
    for e in range(first, q0 + 1):
        f = _edge_fraction(iv, e, q0, t)
        a, b = P[e % N], P[(e + 1) % N]
        new.append(a + f * (b - a))
    dj = iv.d[j]
    pieces = [t * dj, (1.0 - t) * dj]
    if not iv.periodic:
        pts = np.concatenate([P[: first + 1], new, P[q0 + 1 :]])
        d = iv.d[:j] + tuple(pieces) + iv.d[j + 1 :]
        return pts, KnotIntervals(n, d, iv.start, iv.end)
    r = first % N
    R = np.roll(P, -r, axis=0)
    dr = list(np.roll(np.array(iv.d), -r))
    jr = (j - r) % N
    pts = np.concatenate([R[:1], new, R[n:]])
    d = np.array(dr[:jr] + pieces + dr[jr + 1 :])
    shift = r if j >= r else r + 1
    return np.roll(pts, shift, axis=0), KnotIntervals(n, np.roll(d, shift), periodic=True)


def expand_split_interval(points, intervals: KnotIntervals, j: int, parts):
    """The expanded form of split-interval notation (§5.13, Figures 5.23, 5.24).

    ``parts`` are non-negative knot intervals summing to d_j (e.g. d_j = 3 written as 1, 2);
    the expanded form inserts a knot at each partial sum, so d_j is replaced by ``parts``. Zero
    parts make multiple knots: parts (a, 0, 0, b) on a cubic give a triple knot — the de Boor
    algorithm (Figure 5.24). Returns (points, intervals).
    """
    parts = [float(p) for p in parts]
    dj = intervals.d[j % len(intervals.d)] if intervals.periodic else intervals[j]
    if len(parts) < 2 or min(parts) < 0 or not np.isclose(sum(parts), dj, rtol=1e-12, atol=0):
        raise BsvizError(f"split intervals must be >= 0, at least two, and sum to d_{j} = {dj:g}")
    P, iv = np.asarray(points, dtype=float), intervals
    rest = dj
    for p in parts[:-1]:
        frac = p / rest if rest > 0 else 0.0
        P, iv = split_interval(P, iv, j, frac)
        j, rest = j + 1, rest - p
    return P, iv


def _halve_quadratic(P: np.ndarray, iv: KnotIntervals):
    N = P.shape[0]
    edges = range(N) if iv.periodic else range(N - 1)
    Q, e = [], []
    for i in edges:
        di, dn = iv[i], iv[i + 1]
        a, b = P[i], P[(i + 1) % N]
        Q.append(((di + 2 * dn) * a + di * b) / (2 * (di + dn)))  # eq. 5.3
        Q.append((dn * a + (2 * di + dn) * b) / (2 * (di + dn)))
        e += [di / 2, dn / 2]
    return np.array(Q), KnotIntervals(2, e, periodic=iv.periodic)


def _halve_cubic(P: np.ndarray, iv: KnotIntervals):
    N = P.shape[0]
    odd = []
    for i in range(N):
        dm, di, dp = iv[i - 1], iv[i], iv[i + 1]
        odd.append(((di + 2 * dp) * P[i] + (di + 2 * dm) * P[(i + 1) % N]) / (2 * (dm + di + dp)))
    Q = []
    for i in range(N):
        dm, di = iv[i - 1], iv[i]
        even = (di * odd[i - 1] + (dm + di) * P[i] + dm * odd[i]) / (2 * (dm + di))  # eq. 5.5
        Q += [even, odd[i]]
    e = [x for di in iv.d for x in (di / 2, di / 2)]
    return np.array(Q), KnotIntervals(3, e, periodic=True)


def halve_intervals(points, intervals: KnotIntervals):
    """Interval halving: cut every knot interval in half (§5.12.2).

    Quadratic (eq. 5.3, Figure 5.19; open or periodic): each edge P_i–P_{i+1} gives
    Q_{2i} = ((d_i + 2d_{i+1})P_i + d_i P_{i+1}) / (2(d_i + d_{i+1})) and
    Q_{2i+1} = (d_{i+1}P_i + (2d_i + d_{i+1})P_{i+1}) / (2(d_i + d_{i+1})) — Chaikin's algorithm
    with knot intervals; Q_{2i} carries d_i/2 and Q_{2i+1} carries d_{i+1}/2, so the new d_0
    starts d_0/2 after the old one. Cubic periodic (eq. 5.4, 5.5, Figure 5.20): an edge point
    Q_{2i+1} and a vertex point Q_{2i}; edges Q_{2i}Q_{2i+1} and Q_{2i+1}Q_{2i+2} carry d_i/2.
    Returns (points, intervals).
    """
    P = _points(points, intervals)
    if intervals.degree == 2:
        return _halve_quadratic(P, intervals)
    if intervals.degree == 3 and intervals.periodic:
        return _halve_cubic(P, intervals)
    raise BsvizError(
        "interval halving is given in the text for quadratic curves and periodic cubic curves; "
        "use bsviz.geometry.constructions.insert_knot for others"
    )


def elevate_degree_intervals(points, intervals: KnotIntervals):
    """Degree elevation with knot intervals (§5.12.4): d_0, d_1, ... become d_0, 0, d_1, 0, ...

    * degree 1 → 2 (Figure 5.21a,b): a new point at the midpoint of each edge; vertex intervals
      0 (old vertex), d_i (midpoint). Open or periodic.
    * degree 2 → 3 (eq. 5.9, Figure 5.21c,d; periodic): P_{i,j} = ((2d_i + 3d_j)P_i + d_i P_j) /
      (3d_i + 3d_j) for j = i ∓ 1; edge P_{i,i−1}P_{i,i+1} carries d_i, the next edge 0.
    * degree 3 → 4 (Figure 5.22; periodic): P_{i,i+1} = ((d_i + 2d_{i+1})P_i + (2d_{i−1} + d_i)
      P_{i+1}) / (2(d_{i−1} + d_i + d_{i+1})) and the text's Q_i from P_{i−1}, P_i, P_{i+1};
      vertex intervals 0 (Q_i), d_i (P_{i,i+1}).

    Each follows from eq. 5.7–5.8. Returns (points, intervals).
    """
    iv = intervals
    P = _points(points, iv)
    n, N = iv.degree, P.shape[0]
    if n == 1:
        edges = range(N) if iv.periodic else range(N - 1)
        pts, e = [], []
        for i in edges:
            pts += [P[i], 0.5 * (P[i] + P[(i + 1) % N])]
            e += [0.0, iv[i]]
        if not iv.periodic:
            pts.append(P[-1])
            e.append(0.0)
        return np.array(pts), KnotIntervals(2, e, periodic=iv.periodic)
    if not iv.periodic or n > 3:
        raise BsvizError(
            "the text gives knot-interval degree elevation for periodic curves of degree 1–3; "
            "use bsviz.geometry.blossom.elevate_degree otherwise"
        )
    pts, e = [], []
    if n == 2:
        for i in range(N):
            for j in (i - 1, i + 1):
                di, dj = iv[i], iv[j]
                pts.append(((2 * di + 3 * dj) * P[i] + di * P[j % N]) / (3 * di + 3 * dj))
            e += [iv[i], 0.0]
        return np.array(pts), KnotIntervals(3, e, periodic=True)
    for i in range(N):
        d2, d1, d0, dp = iv[i - 2], iv[i - 1], iv[i], iv[i + 1]
        A, B = d2 + d1 + d0, d1 + d0 + dp
        q = (
            d0 / (4 * A) * P[i - 1]
            + ((d2 + d1) / (4 * A) + (d0 + dp) / (4 * B) + 0.5) * P[i]
            + d1 / (4 * B) * P[(i + 1) % N]
        )
        edge = ((d0 + 2 * dp) * P[i] + (2 * d1 + d0) * P[(i + 1) % N]) / (2 * B)
        pts += [q, edge]
        e += [0.0, d0]
    return np.array(pts), KnotIntervals(4, e, periodic=True)


def hodograph_intervals(points, intervals: KnotIntervals):
    """The hodograph with knot intervals (§5.12.3, eq. 5.6): Q_i = c_i (P_{i+1} − P_i).

    c_i = n / (d_{i−m+1} + ... + d_{i+m}) for even n = 2m and n / (d_{i−m} + ... + d_{i+m}) for
    odd n = 2m + 1: n over the n intervals under the edge. The hodograph is a degree n − 1
    B-spline with the same knot intervals (now on the other kind of element): for odd n, Q_i
    carries d_i; for even n, edge Q_i–Q_{i+1} carries d_{i+1} (the edges meet at P_{i+1}), so a
    periodic hodograph's d_0 is the old d_1 and starts d_0 later — evaluate it with
    ``origin=d_0``. Returns (points, intervals).
    """
    iv = intervals
    P = _points(points, iv)
    n, N = iv.degree, P.shape[0]
    if n < 2:
        raise BsvizError("the hodograph of a degree-1 curve is piecewise constant (degree 0)")
    m = n // 2
    lo, hi = (-m + 1, m) if n % 2 == 0 else (-m, m)
    edges = range(N) if iv.periodic else range(N - 1)
    Q = []
    for i in edges:
        c = n / sum(iv[i + k] for k in range(lo, hi + 1))
        Q.append(c * (P[(i + 1) % N] - P[i]))
    if iv.periodic:
        d = np.array(iv.d) if n % 2 else np.roll(np.array(iv.d), -1)
        return np.array(Q), KnotIntervals(n - 1, d, periodic=True)
    s = iv.knot_vector()
    return np.array(Q), knot_intervals(s[1:-1], n - 1)


def _sum_text(idx: list[int], sign: str, periodic: int | None) -> str:
    def name(j):
        j = j % periodic if periodic else j
        return f"d_{j}" if 0 <= j <= 9 else f"d_{{{j}}}"

    if not idx:
        return "0"
    body = sign.join(name(j) for j in idx)
    return ("-" if sign == "-" else "") + body


def interval_polar_labels(intervals: KnotIntervals) -> list[str]:
    """Polar labels written as sums of knot intervals, origin at P_0 (§5.12, Figure 5.17).

    The knot at the start of d_0 is 0 (for odd degree the middle argument of P_0). A periodic
    cubic with four points gives P(-d_3,0,d_0), P(0,d_0,d_0+d_1), ...
    """
    iv = intervals
    n, o, N = iv.degree, iv.offset, iv.n_points
    per = len(iv.d) if iv.periodic else None

    def knot(q):
        if q >= o:
            return _sum_text([p - o for p in range(o, q)], "+", per)
        return _sum_text([p - o for p in range(q, o)], "-", per)

    return ["P(" + ",".join(knot(q) for q in range(i, i + n)) + ")" for i in range(N)]
