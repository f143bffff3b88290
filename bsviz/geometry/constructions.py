"""Constructions in polar form (Sederberg chapter 5): the affine steps of de Casteljau, Böhm,
knot insertion and de Boor, the cubic closed forms (§5.14), and the hodograph and degree
elevation of a B-spline.

Each construction is a list of :class:`Step` — a new point on the segment between two known
polar values, at the ratio rule 4 (the affine map) gives — so a figure can draw it step by step
and a test can check every step. Polar labels, knot vectors in Sederberg's form and polar values
are :mod:`bsviz.geometry.blossom`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from bsviz.errors import BsvizError
from bsviz.geometry.blossom import (
    PolarLabel,
    PolarSpline,
    Symbol,
    as_points,
    bezier_knots,
    exact,
    format_arg,
    format_exact,
    polar_rows,
    polar_spline,
    span_index,
    span_of_value,
    spline_spans,
    with_dummy_knots,
)
from bsviz.geometry.knots import greville_abscissae

__all__ = [
    "Step",
    "Construction",
    "de_boor_steps",
    "de_casteljau_steps",
    "boehm_steps",
    "bezier_pieces",
    "insert_knot_steps",
    "insert_knot",
    "cubic_bezier_pieces",
    "cubic_insert_knot",
    "CombinedSpline",
    "combine_beziers",
    "hodograph",
    "explicit_bspline",
    "elevate_degree",
]

# --------------------------------------------------------------------------------------------
# Constructions: lists of affine steps
# --------------------------------------------------------------------------------------------


@dataclass
class Step:
    """One application of rule 4: ``label`` lies ``ratio`` of the way from parents[0] to parents[1].

    ``level`` is the number of arguments replaced so far (1 for the first column of a de Boor or
    de Casteljau triangle). ``ratio_text`` is the ratio written symbolically (e.g. ``t``), if any.
    """

    label: PolarLabel
    point: np.ndarray
    parents: tuple[PolarLabel, PolarLabel]
    ratio: Fraction | float
    level: int
    ratio_text: str | None = None

    def narrate(self) -> str:
        """E.g. ``P(3,3,4) lies 1/3 of the way from P(2,3,4) to P(3,4,5)``."""
        a, b = self.parents
        if self.ratio_text is None and self.ratio == Fraction(1, 2):
            return f"{self.label} lies halfway between {a} and {b}"
        r = self.ratio_text if self.ratio_text is not None else format_exact(self.ratio)
        return f"{self.label} lies {r} of the way from {a} to {b}"


@dataclass
class Construction:
    """A labelled construction: the initial points, the steps in order, and what they produce.

    ``initial`` holds every control point with its label; ``result`` the constructed points
    (``result_labels`` says which); ``knots`` the new knot vector when the construction changes
    it; ``extra`` any further named polygons (the two halves of a subdivision).
    """

    title: str
    initial: list[tuple[PolarLabel, np.ndarray]]
    steps: list[Step]
    result: np.ndarray
    result_labels: list[PolarLabel]
    knots: np.ndarray | None = None
    extra: dict[str, np.ndarray] = field(default_factory=dict)

    def point(self, label) -> np.ndarray:
        """The point with this label (a :class:`PolarLabel` or its string, e.g. ``"P(3,3,4)"``)."""
        key = str(label)
        for step in reversed(self.steps):
            if str(step.label) == key:
                return step.point
        for lab, p in self.initial:
            if str(lab) == key:
                return p
        raise BsvizError(f"{key} is not part of this construction")

    def labels(self) -> list[PolarLabel]:
        """Every label in the construction, initial points first."""
        return [lab for lab, _ in self.initial] + [st.label for st in self.steps]

    def narrate(self) -> str:
        """The title and one sentence per step."""
        return "\n".join([self.title] + [st.narrate() for st in self.steps])


class _Builder:
    """Memoised polar recursion on one segment k, recording each new point as a :class:`Step`.

    A node (i, us) is Q_i^r of :func:`polar_rows` for the argument tuple ``us`` of (label, value)
    pairs; its label is {t_i..t_{i+n−r−1}} ∪ us. A node whose label is already known (it equals a
    parent when u coincides with the knot it replaces) is reused, not recomputed.
    """

    def __init__(self, sp: PolarSpline, k: int):
        self.sp, self.k = sp, k
        self.known: dict[PolarLabel, np.ndarray] = {}
        self.nodes: dict[tuple, PolarLabel] = {}
        self.steps: list[Step] = []
        n = sp.n
        for i in range(k - n + 1, k + 2):
            lab = PolarLabel(tuple(sp.sx[i : i + n]))
            self.known[lab] = sp.P[i]
            self.nodes[(i, ())] = lab

    def node(self, i: int, us: tuple) -> PolarLabel:
        key = (i, us)
        if key in self.nodes:
            return self.nodes[key]
        sp, n = self.sp, self.sp.n
        r = len(us)
        lab = PolarLabel(tuple(sp.sx[i : i + n - r]) + tuple(u for u, _ in us))
        left = self.node(i - 1, us[:-1])
        right = self.node(i, us[:-1])
        if lab not in self.known:
            u_lab, u = us[-1]
            a, b = sp.s[i - 1], sp.s[i + n - r]
            w = (u - a) / (b - a)
            self.known[lab] = self.known[left] + w * (self.known[right] - self.known[left])
            ax, bx = sp.sx[i - 1], sp.sx[i + n - r]
            text = None
            if isinstance(u_lab, Symbol):
                ratio = exact(w)
                text = _ratio_text(u_lab.name, ax, bx)
            elif all(isinstance(v, Fraction) for v in (u_lab, ax, bx)):
                ratio = (u_lab - ax) / (bx - ax)
            else:
                ratio = float(w)
            self.steps.append(Step(lab, self.known[lab], (left, right), ratio, r, text))
        self.nodes[key] = lab
        return lab

    def initial(self) -> list[tuple[PolarLabel, np.ndarray]]:
        sp = self.sp
        labs = [PolarLabel(tuple(sp.sx[i : i + sp.n])) for i in range(sp.P.shape[0])]
        return [(lab, _out(sp, sp.P[i])) for i, lab in enumerate(labs)]


def _ratio_text(name: str, a, b) -> str:
    num = name if a == 0 else f"{name}-{format_arg(a)}" if a > 0 else f"{name}+{format_arg(-a)}"
    d = b - a
    if d == 1:
        return num
    if a != 0:
        num = f"({num})"
    return f"{num}/{format_arg(d)}"


def _out(sp: PolarSpline, p: np.ndarray):
    return p[..., 0] if sp.scalar else p


def _finish_steps(sp: PolarSpline, steps: list[Step]) -> list[Step]:
    if sp.scalar:
        for st in steps:
            st.point = st.point[0]
    return steps


def _arg(x, symbol):
    v = exact(x)
    if isinstance(v, Symbol):
        raise BsvizError("pass the parameter as a number; name it with symbol=")
    return (Symbol(symbol, v) if symbol else v), float(x)


def de_boor_steps(knots, degree, control_points, t, symbol: str | None = "t") -> Construction:
    """The de Boor algorithm as polar-value steps: insert t n times (§5.9, Figure 5.13).

    Level r holds the polar values {t_i..t_{i+n−r−1}} ∪ {t^r} of the segment containing t; the
    last step is P(t,...,t), the curve point. Labels use ``symbol`` for t (``symbol=None``: the
    number itself).
    """
    sp = polar_spline(knots, degree, control_points)
    k = span_of_value(sp, float(t))
    con = _triangle(sp, k, t, symbol, f"de Boor algorithm at t = {format_exact(t)}")
    con.extra.pop("_known")
    return con


def _triangle(sp: PolarSpline, k: int, t, symbol, title: str) -> Construction:
    n = sp.n
    b = _Builder(sp, k)
    u = _arg(t, symbol)
    for r in range(1, n + 1):
        for i in range(k - n + 1 + r, k + 2):
            b.node(i, (u,) * r)
    top = b.node(k + 1, (u,) * n)
    return Construction(
        title,
        b.initial(),
        _finish_steps(sp, b.steps),
        _out(sp, b.known[top]),
        [top],
        extra={"_known": b.known},
    )


def de_casteljau_steps(points, t, interval=(0, 1), symbol: str | None = "t") -> Construction:
    """Subdivision of a Bézier curve at t by polar values (§5.1.1, Figure 5.5).

    For a cubic over [0, 1] the steps give P(0,0,t), P(0,t,1), P(t,1,1); then P(0,t,t), P(t,t,1);
    then P(t,t,t). ``extra["left"]`` and ``extra["right"]`` are the control polygons
    P(0,0,0), P(0,0,t), P(0,t,t), P(t,t,t) and P(t,t,t), P(t,t,1), P(t,1,1), P(1,1,1).
    """
    P, _ = as_points(points)
    n = P.shape[0] - 1
    if n < 1:
        raise BsvizError("a Bézier curve needs at least two control points")
    a, b = interval
    sp = polar_spline(bezier_knots(n, interval), n, points)
    con = _triangle(sp, n - 1, t, symbol, f"de Casteljau subdivision at t = {format_exact(t)}")
    known = con.extra.pop("_known")
    u = _arg(t, symbol)[0]
    left = [known[PolarLabel((a,) * (n - j) + (u,) * j)] for j in range(n + 1)]
    right = [known[PolarLabel((u,) * (n - j) + (b,) * j)] for j in range(n + 1)]
    con.extra = {"left": _out(sp, np.array(left)), "right": _out(sp, np.array(right))}
    return con


def boehm_steps(knots, degree, control_points, span) -> Construction:
    """Böhm's algorithm: the Bézier control points P(a^{n−j} b^j) of the segment over [a, b] (§5.4).

    Steps follow the text (Figures 5.6, 5.7): first the interior Bézier points (for a cubic over
    [3,4]: P(3,3,4) and P(3,4,4), 1/3 and 2/3 of the way from P(2,3,4) to P(3,4,5)), then the
    auxiliary points and the end points, level by level (P(2,3,3), P(4,4,5), then P(3,3,3),
    P(4,4,4)). Each new argument is a or b replacing the outermost knot (a's before b's).
    The text says P(4,4,5) is "2/3 of the way from P(3,4,5) to P(6,4,5)"; rule 4 gives
    (4 − 3)/(6 − 3) = 1/3 (it is 2/3 of the way from P(4,5,6) back to P(3,4,5)).
    """
    sp = polar_spline(knots, degree, control_points)
    k = span_index(sp, span)
    n = sp.n
    a, b = (sp.sx[k], float(sp.s[k])), (sp.sx[k + 1], float(sp.s[k + 1]))
    bld = _Builder(sp, k)

    def target(j):
        if j == 0:
            return bld.node(k, (a,) * (n - 1))
        if j == n:
            return bld.node(k + 1, (b,) * (n - 1))
        return bld.node(k, (a,) * (n - j - 1) + (b,) * (j - 1))

    labels = [None] * (n + 1)
    for j in range(1, n):
        labels[j] = target(j)
    stage1 = len(bld.steps)
    labels[0], labels[n] = target(0), target(n)
    steps = sorted(bld.steps[:stage1], key=lambda s: s.level)
    steps += sorted(bld.steps[stage1:], key=lambda s: s.level)
    result = np.array([bld.known[lab] for lab in labels])
    return Construction(
        f"Böhm algorithm: Bézier control points over [{format_arg(a[0])},{format_arg(b[0])}]",
        bld.initial(),
        _finish_steps(sp, steps),
        _out(sp, result),
        labels,
    )


def bezier_pieces(knots, degree, control_points) -> list[tuple[tuple, np.ndarray]]:
    """Every Bézier segment of the B-spline: a list of ((a, b), control points) (§5.4)."""
    sp = polar_spline(knots, degree, control_points)
    n = sp.n
    out = []
    for k in spline_spans(sp):
        a, b = sp.s[k], sp.s[k + 1]
        U = np.array([[a] * (n - j) + [b] * j for j in range(n + 1)])
        out.append(((sp.sx[k], sp.sx[k + 1]), _out(sp, polar_rows(sp, k, U))))
    return out


def insert_knot_steps(knots, degree, control_points, u) -> Construction:
    """Knot insertion by polar values (§5.8, Figures 5.11, 5.12).

    With t_k ≤ u < t_{k+1}, the n − 1 control points P(t_{k−n+2}..t_k ... ) that contain both t_k
    and t_{k+1} are replaced by the n points {t_i..t_{i+n−2}} ∪ {u}, i = k−n+2..k+1, each an
    affine combination of two old neighbours. ``result`` is the new control polygon,
    ``result_labels`` its labels and ``knots`` the new knot vector (Sederberg's form).
    """
    sp = polar_spline(knots, degree, control_points)
    n = sp.n
    uf = float(u)
    if not sp.s[sp.lo] <= uf <= sp.s[sp.hi + 1]:
        raise BsvizError(
            f"cannot insert {uf:g}: it lies outside the curve's domain "
            f"[{sp.s[sp.lo]:g}, {sp.s[sp.hi + 1]:g}]"
        )
    if np.count_nonzero(sp.s == uf) >= n:
        raise BsvizError(f"knot {uf:g} already has multiplicity {n}, the most degree {n} allows")
    k = span_of_value(sp, uf)
    bld = _Builder(sp, k)
    ux = _arg(u, None)
    new = [bld.node(i, (ux,)) for i in range(k - n + 2, k + 2)]
    pts = list(sp.P[: k - n + 2]) + [bld.known[lab] for lab in new] + list(sp.P[k + 1 :])
    new_knots = sp.sx[: k + 1] + [ux[0]] + sp.sx[k + 1 :]
    labels = [PolarLabel(tuple(new_knots[i : i + n])) for i in range(len(pts))]
    return Construction(
        f"knot insertion at {format_arg(ux[0])}",
        bld.initial(),
        _finish_steps(sp, bld.steps),
        _out(sp, np.array(pts)),
        labels,
        knots=np.array([float(x) for x in new_knots]),
    )


def insert_knot(knots, degree, control_points, u) -> tuple[np.ndarray, np.ndarray]:
    """Insert knot u (§5.8): returns (new knots, new control points), the same curve."""
    con = insert_knot_steps(knots, degree, control_points, u)
    return con.knots, con.result


# --------------------------------------------------------------------------------------------
# Cubic closed forms (§5.14)
# --------------------------------------------------------------------------------------------


def _cubic(knots, control_points) -> tuple[PolarSpline, callable, callable]:
    sp = polar_spline(knots, 3, control_points)

    # Sederberg §5.14 numbers knots k_{-1}..k_n (no dummies) and control points P_1..P_n.
    def K(j):
        return sp.s[j + 1]

    def Pt(j):
        return sp.P[j - 1]

    return sp, K, Pt


def cubic_bezier_pieces(knots, control_points) -> np.ndarray:
    """All N − 3 Bézier curves of a cubic B-spline by the closed forms eq. 5.10–5.14 (§5.14.1).

    Sederberg numbers the control points P_1..P_N and the knots k_{−1}..k_N (the dummies
    k_{−2}, k_{N+1} dropped); curve i (1 ≤ i ≤ N−3) lives on [k_i, k_{i+1}]. Entry i − 1 of the
    result, shape (N−3, 4, dim), holds its Q_0..Q_3; when k_i = k_{i+1} all four are the single
    point of eq. 5.14.
    """
    sp, k, P = _cubic(knots, control_points)
    N = sp.P.shape[0]
    pieces = []
    for i in range(1, N - 2):
        q1 = ((k(i + 2) - k(i)) * P(i + 1) + (k(i) - k(i - 1)) * P(i + 2)) / (k(i + 2) - k(i - 1))
        if k(i) == k(i + 1):  # eq. 5.14: a zero-length curve
            pieces.append([q1] * 4)
            continue
        q2 = ((k(i + 2) - k(i + 1)) * P(i + 1) + (k(i + 1) - k(i - 1)) * P(i + 2)) / (
            k(i + 2) - k(i - 1)
        )
        left = ((k(i + 1) - k(i)) * P(i) + (k(i) - k(i - 2)) * P(i + 1)) / (k(i + 1) - k(i - 2))
        q0 = ((k(i + 1) - k(i)) * left + (k(i) - k(i - 1)) * q1) / (k(i + 1) - k(i - 1))
        right = ((k(i + 3) - k(i + 1)) * P(i + 2) + (k(i + 1) - k(i)) * P(i + 3)) / (
            k(i + 3) - k(i)
        )
        q3 = ((k(i + 1) - k(i)) * right + (k(i + 2) - k(i + 1)) * q2) / (k(i + 2) - k(i))
        pieces.append([q0, q1, q2, q3])
    out = np.array(pieces)
    return out[..., 0] if sp.scalar else out


def cubic_insert_knot(knots, control_points, u) -> tuple[np.ndarray, np.ndarray]:
    """Cubic knot insertion by the closed forms P_A, P_B, P_C of eq. 5.15–5.17 (§5.14.2).

    With k_i ≤ u < k_{i+1} (Sederberg's §5.14 numbering), P_{i+1} and P_{i+2} are replaced by
    P_A = P(k_{i−1},k_i,u), P_B = P(k_i,u,k_{i+1}) and P_C = P(u,k_{i+1},k_{i+2}).
    Returns (new knots, new control points).
    """
    sp, k, P = _cubic(knots, control_points)
    uf = float(u)
    j = span_of_value(sp, uf)  # 0-based: s[j] = k_i, so i = j - 1
    if not sp.s[sp.lo] <= uf <= sp.s[sp.hi + 1]:
        raise BsvizError(f"cannot insert {uf:g}: it lies outside the curve's domain")
    if np.count_nonzero(sp.s == uf) >= 3:
        raise BsvizError(f"knot {uf:g} already has multiplicity 3, the most a cubic allows")
    i = j - 1
    pa = ((k(i + 1) - uf) * P(i) + (uf - k(i - 2)) * P(i + 1)) / (k(i + 1) - k(i - 2))
    pb = ((k(i + 2) - uf) * P(i + 1) + (uf - k(i - 1)) * P(i + 2)) / (k(i + 2) - k(i - 1))
    pc = ((k(i + 3) - uf) * P(i + 2) + (uf - k(i)) * P(i + 3)) / (k(i + 3) - k(i))
    pts = np.concatenate([sp.P[:i], [pa, pb, pc], sp.P[i + 2 :]])
    new_knots = np.concatenate([sp.s[: j + 1], [uf], sp.s[j + 1 :]])
    return new_knots, (pts[:, 0] if sp.scalar else pts)


@dataclass
class CombinedSpline:
    """Result of :func:`combine_beziers`: a cubic B-spline (Sederberg knots) and the continuity
    C^r detected at each joint between consecutive Bézier curves."""

    knots: np.ndarray
    control_points: np.ndarray
    continuity: list[int]


def combine_beziers(beziers, knots=None, tol=None) -> CombinedSpline:
    """Combine a string of cubic Bézier curves into one cubic B-spline (§5.14.3).

    Starts from the first curve with knot vector [k0,k0,k0,k0,k1,k1,k1,k1] (full form) and appends
    each next curve Q_0 = P_n, Q_1, Q_2, Q_3 with the C^0, C^1, C^2 or C^3 row of the text's table,
    removing as many copies of the joint knot as the continuity allows. ``knots`` gives the
    parameter breakpoints (one more than the curves); without it curve 1 lives on [0, 1] and each
    later end knot e is chosen as the text says: to make the join C^1 when P_{n−1}, P_n, Q_1 are
    collinear (same direction), else e = k_{i+1} + 1.

    The tests are written in position units, each equivalent to the text's: C^1 when P_n is the
    point knot removal predicts, ((e − k_{i+1})P_{n−1} + (k_{i+1} − k_i)Q_1)/(e − k_i) (the text's
    inequality has the two knot intervals swapped); C^2 when the two expressions for
    P_α = P(k_i, k_{i+1}, e) agree — from the left ((k_{i+1} − e)P_{n−2} + (e − k_{i−1})P_{n−1}) /
    (k_{i+1} − k_{i−1}) and from the right ((e − k_i)Q_1 − (k_{i+1} − k_i)Q_2)/(e − k_{i+1}) (the
    text prints the right one wrongly; its C^2 inequality is right); C^3 by the text's test with
    P_β = P(k_{i−1}, k_i, e) = ((k_{i+1} − e)P_{n−3} + (e − k_{i−2})P_{n−2})/(k_{i+1} − k_{i−2})
    (corrected from the text) and its P_γ. ``tol`` defaults to 1e-9 times the size of the
    control points' bounding box (the text suggests a pixel's width).
    """
    curves = [np.asarray(b, dtype=float) for b in beziers]
    if not curves or any(c.ndim != 2 or c.shape[0] != 4 for c in curves):
        raise BsvizError("combine_beziers takes a list of cubic Bézier polygons, 4 points each")
    allp = np.concatenate(curves)
    if tol is None:
        tol = 1e-9 * max(1.0, float(np.max(np.ptp(allp, axis=0))))
    if knots is not None:
        ks = [float(x) for x in knots]
        if len(ks) != len(curves) + 1 or np.any(np.diff(ks) <= 0):
            raise BsvizError(
                f"knots must be {len(curves) + 1} increasing breakpoints, one more than the curves"
            )
    else:
        ks = [0.0, 1.0]
    K = [ks[0]] * 3 + [ks[1]] * 3
    pts = list(curves[0])
    cont = []
    for j, Q in enumerate(curves[1:], start=1):
        c, ki, km1, km2 = K[-1], K[-4], K[-5], K[-6]
        Pn, Pn1, Pn2, Pn3 = pts[-1], pts[-2], pts[-3], pts[-4]
        if np.linalg.norm(Q[0] - Pn) > tol:
            raise BsvizError(f"Bézier curve {j} does not start where curve {j - 1} ends")
        if knots is not None:
            e = ks[j + 1]
        else:
            v0, v1 = Pn - Pn1, Q[1] - Pn
            l0, l1 = np.linalg.norm(v0), np.linalg.norm(v1)
            collinear = l0 > tol and l1 > tol and np.linalg.norm(v0 / l0 - v1 / l1) * l1 < tol
            e = c + (c - ki) * l1 / l0 if collinear else c + 1.0
        X = ((e - c) * Pn1 + (c - ki) * Q[1]) / (e - ki)
        if np.linalg.norm(Pn - X) >= tol:  # C^0
            K += [e] * 3
            pts += [Q[1], Q[2], Q[3]]
            cont.append(0)
            continue
        pa_left = ((c - e) * Pn2 + (e - km1) * Pn1) / (c - km1)
        pa_right = ((e - ki) * Q[1] - (c - ki) * Q[2]) / (e - c)
        if np.linalg.norm(pa_left - pa_right) >= tol:  # C^1
            K = K[:-1] + [e] * 3
            pts = pts[:-1] + [Q[1], Q[2], Q[3]]
            cont.append(1)
            continue
        pa = 0.5 * (pa_left + pa_right)
        pb = ((c - e) * Pn3 + (e - km2) * Pn2) / (c - km2)
        pg = ((e - ki) * Q[2] + (ki - c) * Q[3]) / (e - c)
        if np.linalg.norm(pa - ((e - c) * pb + (c - km1) * pg) / (e - km1)) >= tol:  # C^2
            K = K[:-2] + [e] * 3
            pts = pts[:-2] + [pa, Q[2], Q[3]]
            cont.append(2)
            continue
        K = K[:-3] + [e] * 3  # C^3: the joint knot disappears
        pts = pts[:-3] + [pb, pg, Q[3]]
        cont.append(3)
    return CombinedSpline(np.array(K), np.array(pts), cont)


# --------------------------------------------------------------------------------------------
# Hodograph, explicit curves, degree elevation
# --------------------------------------------------------------------------------------------


def hodograph(knots, degree, control_points) -> tuple[np.ndarray, int, np.ndarray]:
    """The hodograph P'(t) (§5.11, eq. 5.2): H_i = n (P_{i+1} − P_i) / (t_{i+n} − t_i).

    It has the same knot vector without its first and last knots, and degree n − 1. Returns
    (knots, degree, control points). A knot of multiplicity n (the derivative jumps there) keeps
    multiplicity n in a vector of degree n − 1.
    """
    sp = polar_spline(knots, degree, control_points)
    n, s = sp.n, sp.s
    N = sp.P.shape[0]
    i = np.arange(N - 1)
    h = s[i + n] - s[i]
    H = n * np.diff(sp.P, axis=0) / h[:, None]
    return s[1:-1], n - 1, _out(sp, H)


def explicit_bspline(knots, degree, y) -> np.ndarray:
    """Control points (x_i, y_i) of the explicit B-spline x(t) = t, y(t) = Σ y_i B_i(t) (§5.10).

    The x_i are the Greville abscissae of eq. 5.1, x_i = (t_i + ... + t_{i+n−1}) / n: the mean of
    each control point's polar label.
    """
    sp = polar_spline(knots, degree, y)
    if not sp.scalar:
        raise BsvizError("explicit_bspline takes one y value per control point")
    x = greville_abscissae(with_dummy_knots(sp.s), sp.n)
    return np.column_stack([x, sp.P[:, 0]])


def elevate_degree(knots, degree, control_points) -> tuple[np.ndarray, np.ndarray]:
    """Degree elevation n → n+1 by polar form (§5.12.4, eq. 5.7–5.8).

    Each distinct knot value of the domain gains one in multiplicity (segments are not made
    smoother, eq. 5.7's "d_1, 0, d_2, 0, ..."); the n − 1 end-condition knots at each end are kept
    and the extra copy of each domain end knot becomes the n-th. A
    new control point with label (u_0..u_n) is the mean of the n + 1 polar values that leave one
    argument out (eq. 5.8). Returns (knots, control points), Sederberg's form.
    """
    sp = polar_spline(knots, degree, control_points)
    n, s = sp.n, sp.s
    lo, hi = sp.lo, sp.hi + 1
    new = []
    for p, x in enumerate(s):
        if lo <= p <= hi and (p == lo or x != s[p - 1]):
            new.append(x)  # one more copy of each distinct knot value of the domain
        new.append(x)
    t = np.array(new)
    n1 = n + 1
    N1 = t.size - n1 + 1
    old = {(float(s[k]), float(s[k + 1])): k for k in spline_spans(sp)}
    pts = []
    for i in range(N1):
        lab = t[i : i + n1]
        ks = [
            q
            for q in range(max(i - 1, n1 - 1), min(i + n1 - 1, t.size - n1 - 1) + 1)
            if t[q] < t[q + 1]
        ]
        if not ks:  # the point touches no segment of the domain: any segment's blossom will do
            spans = [q for q in range(n1 - 1, t.size - n1) if t[q] < t[q + 1]]
            ks = [min(spans, key=lambda q: abs(q - i))]
        k = old[(float(t[ks[0]]), float(t[ks[0] + 1]))]
        U = np.array([np.delete(lab, j) for j in range(n1)])
        pts.append(polar_rows(sp, k, U).mean(axis=0))
    return t, _out(sp, np.array(pts))
