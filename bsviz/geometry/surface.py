"""B-spline (and NURBS) surfaces and volumes as tensor products of basis functions.

A surface of degree p in t and q in u over the knot vectors T and U (Hovey eq. 5.1–5.2) is

    S(t, u) = Σ_i Σ_j N_i^p(t) N_j^q(u) P_ij                                  (Hovey eq. 5.8)

and a volume adds a third direction v of degree r over V (Hovey eq. 5.9). The control points
P_ij form the *net*: an array of shape (n_t, n_u, 3) whose rows follow t (index i) and whose
columns follow u (index j). The knot count in each direction follows Hovey eq. 5.4–5.6:
len(T) = p + 1 + n_t.

With weights w_ij > 0 the surface is rational (NURBS): the basis functions become
R_ij = N_i N_j w_ij / Σ_kl N_k N_l w_kl, the tensor-product form of Hovey eq. 4.2. It is evaluated
in homogeneous coordinates (w P, w), which keeps the tensor-product structure, and divided by w
at the end.

Evaluation on a parameter grid contracts the net with the compact basis (the p + 1 functions alive
at each parameter, ``compact_derivative``), one direction at a time (``bsviz.geometry.tensor``):
never the dense basis matrices, whose zeros would cost n / (p + 1) times the work.

The parameter domain of each direction is the base interval [T_p, T_{n_t}] (for Hovey's open
knot vectors, eq. 5.1, this is all of [T_a, T_b]); parameters outside it raise
:class:`~bsviz.errors.BsvizError`.
"""

from __future__ import annotations

import numbers

import numpy as np

from bsviz.errors import BsvizError
from bsviz.geometry.basis import basis_functions
from bsviz.geometry.checks import point_grid, real_array, weight_array
from bsviz.geometry.knots import check_degree, nonempty_spans, validate_knots
from bsviz.geometry.knots import format_number as _fmt
from bsviz.geometry.tensor import Compact, grid_contract, point_contract, tensor_contract

__all__ = ["BSplineSurface", "BSplineVolume", "refined_parameters"]

_min, _max = np.minimum.reduce, np.maximum.reduce  # no Python wrapper: small arrays are common

# A normal St × Su shorter than this fraction of max(|St|, |Su|)² is treated as degenerate.
_DEGENERATE = 1e-10


# --------------------------------------------------------------------------------------------
# shared helpers
# --------------------------------------------------------------------------------------------


class DirectionError(BsvizError):
    """A problem with one parametric direction: ``direction`` is "t", "u" or "v" and ``part``
    is "degree" or "knots", so a caller can name its own key (e.g. ``knot_vector_u``)."""

    def __init__(self, message: str, direction: str, part: str):
        super().__init__(message)
        self.direction, self.part = direction, part


def _direction(name: str, knots, degree, n_control: int) -> tuple[np.ndarray, int]:
    """Validate one parametric direction; every message is prefixed with the direction."""
    try:
        p = check_degree(degree)
    except BsvizError as err:
        raise DirectionError(f"{name} direction: {err}", name, "degree") from None
    try:
        T = validate_knots(knots, degree=p, n_control=n_control).copy()
    except BsvizError as err:
        raise DirectionError(f"{name} direction: {err}", name, "knots") from None
    if n_control < p + 1:
        raise DirectionError(
            f"{name} direction: degree {p} needs at least {p + 1} control points, got "
            f"{n_control}; add control points or lower the degree",
            name,
            "degree",
        )
    if not T[p] < T[n_control]:
        raise DirectionError(
            f"{name} direction: the knot vector has an empty parameter domain "
            f"[T_{p}, T_{n_control}] = [{_fmt(T[p])}, {_fmt(T[n_control])}]; "
            "use an open knot vector such as {0 x (p+1), 1 x (p+1)}",
            name,
            "knots",
        )
    return T, p


def _control_array(name: str, values, n_dirs: int) -> np.ndarray:
    """The net (or lattice) as a float array of shape (n_1, ..., n_dirs, dim), all finite."""
    return point_grid(values, name, n_dirs)


def _weight_array(weights, shape: tuple[int, ...], name: str) -> np.ndarray | None:
    """Positive finite weights w > 0 (Hovey eq. 4.2) of the given shape, or None."""
    return None if weights is None else weight_array(weights, shape, f"control point of the {name}")


def _parameters(name: str, values, T: np.ndarray, p: int, n: int) -> np.ndarray:
    """Parameter values as a flat float array inside the domain [T_p, T_n].

    When the domain ends before the last knot (a knot vector that is not open), the right end
    is nudged one ulp to the left so the basis there is the left limit and still sums to one.
    """
    lo, hi = T[p], T[n]
    x = values  # the usual case, floats inside the domain, in two reductions (False for NaN)
    plain = type(x) is np.ndarray and x.dtype == np.float64 and x.ndim == 1 and x.size > 0
    if not (plain and _min(x) >= lo and _max(x) <= hi):
        x = np.atleast_1d(real_array(values, f"parameter values {name}", "a flat list"))
        if x.ndim != 1:
            raise BsvizError(f"parameter values {name} must be a flat list, got shape {x.shape}")
        if not np.all(np.isfinite(x)):
            raise BsvizError(f"parameter values {name} must be finite numbers")
        out = np.flatnonzero((x < lo) | (x > hi))
        if out.size:
            v = x[out[0]]
            raise BsvizError(
                f"{name} = {_fmt(v)} is outside the parameter domain [{_fmt(lo)}, {_fmt(hi)}]; "
                f"use {_fmt(lo)} <= {name} <= {_fmt(hi)}"
            )
    if hi < T[-1]:
        x = np.where(x == hi, np.nextafter(hi, -np.inf), x)
    return x


def refined_parameters(knots, nbi: int, degree: int | None = None) -> np.ndarray:
    """Parameter values splitting every non-empty knot span into 2^nbi equal intervals.

    This is Hovey's ``nbi`` (number of bisections): nbi = 1 gives 2 evaluation intervals per span
    (hovey-5.3), nbi = 4 gives 16 (hovey-5.4). With ``degree`` p only the spans of the domain
    [T_p, T_{I−p}] are used. The knots themselves are always among the values.
    """
    if isinstance(nbi, bool) or not isinstance(nbi, numbers.Integral) or nbi < 0:
        raise BsvizError(f"nbi (number of bisections) must be a whole number >= 0, got {nbi!r}")
    if nbi > 16:
        raise BsvizError(f"nbi = {nbi} gives 2^{nbi} intervals per knot span; use nbi <= 16")
    T = validate_knots(knots, degree=degree)
    if degree is not None:
        p = check_degree(degree)
        T = T[p : T.size - p]
    spans = nonempty_spans(T)
    m = 2 ** int(nbi)
    frac = np.arange(m) / m
    a, b = T[spans], T[spans + 1]
    inner = (a[:, None] + (b - a)[:, None] * frac[None, :]).ravel()
    return np.concatenate([inner, [T[spans[-1] + 1]]])


def _rational(H: dict[tuple[int, ...], np.ndarray]) -> dict[tuple[int, ...], np.ndarray]:
    """Derivatives of S = A / w from those of the homogeneous (A, w) (quotient rule).

    Up to second order (Piegl & Tiller eq. 4.20): S = A/w, S_a = (A_a − w_a S)/w,
    S_ab = (A_ab − w_a S_b − w_b S_a − w_ab S)/w.
    """
    zero = next(k for k in H if sum(k) == 0)
    w = H[zero][..., -1:]
    out = {zero: H[zero][..., :-1] / w}
    S = out[zero]
    firsts = [k for k in H if sum(k) == 1]
    for k in firsts:
        out[k] = (H[k][..., :-1] - H[k][..., -1:] * S) / w
    for k in H:
        if sum(k) != 2:
            continue
        parts = [
            tuple(int(i == d) for i in range(len(k))) for d in range(len(k)) for _ in range(k[d])
        ]
        a, b = parts
        acc = H[k][..., :-1] - H[k][..., -1:] * S
        acc = acc - H[a][..., -1:] * out[b] - H[b][..., -1:] * out[a]
        out[k] = acc / w
    return out


def _norm(v: np.ndarray) -> np.ndarray:
    """Euclidean length along the last axis (faster than np.linalg.norm on small last axes)."""
    return np.sqrt(np.einsum("...k,...k->...", v, v))


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a × b along the last axis of length 3."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def _freeze(*arrays) -> None:
    """Make the stored arrays read-only: a patch is immutable (use ``with_net`` to change it)."""
    for a in arrays:
        if a is not None:
            a.setflags(write=False)


def _unit(v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit vectors along the last axis and the lengths; zero vectors stay zero."""
    length = _norm(v)
    safe = np.where(length > 0, length, 1.0)
    return v / safe[..., None], length


# --------------------------------------------------------------------------------------------
# surface
# --------------------------------------------------------------------------------------------


class BSplineSurface:
    """A tensor-product B-spline surface patch, or NURBS patch with ``weights`` (Hovey eq. 5.8).

    Parameters
    ----------
    knots_t, knots_u:
        Knot vectors T and U (Hovey eq. 5.1, 5.2); len(T) = degree_t + 1 + n_t (eq. 5.4).
    degree_t, degree_u:
        Degrees p and q.
    net:
        Control net, shape (n_t, n_u, 3): row i follows t, column j follows u (Table 5.2 layout).
        Any number of coordinates ≥ 1 is accepted; :meth:`normals` needs three.
    weights:
        Optional positive weights, shape (n_t, n_u) (Hovey eq. 4.2). ``None`` means a
        non-rational B-spline surface.
    """

    def __init__(self, knots_t, knots_u, degree_t, degree_u, net, weights=None):
        P = _control_array("net", net, 2)
        n_t, n_u = P.shape[:2]
        self.knots_t, self.degree_t = _direction("t", knots_t, degree_t, n_t)
        self.knots_u, self.degree_u = _direction("u", knots_u, degree_u, n_u)
        self.net = P
        self.weights = _weight_array(weights, (n_t, n_u), "net")
        if self.weights is None:
            self._coeffs = P
        else:
            w = self.weights[..., None]
            self._coeffs = np.concatenate([P * w, w], axis=-1)
        _freeze(self.knots_t, self.knots_u, self.net, self.weights, self._coeffs)
        self._rows_u: np.ndarray | None = None  # _coeffs as rows along u, made on first use

    # -- description -------------------------------------------------------------------------

    @property
    def shape(self) -> tuple[int, int]:
        """(n_t, n_u): control points along t and along u."""
        return self.net.shape[:2]

    @property
    def dim(self) -> int:
        """Number of coordinates of each control point (3 for the figures)."""
        return self.net.shape[-1]

    @property
    def is_rational(self) -> bool:
        return self.weights is not None

    @property
    def domain_t(self) -> tuple[float, float]:
        """Parameter domain [T_p, T_{n_t}] in t (all of [T_a, T_b] for an open knot vector)."""
        return float(self.knots_t[self.degree_t]), float(self.knots_t[self.shape[0]])

    @property
    def domain_u(self) -> tuple[float, float]:
        return float(self.knots_u[self.degree_u]), float(self.knots_u[self.shape[1]])

    def with_net(self, net, weights=None) -> BSplineSurface:
        """The same knot vectors and degrees with another net (e.g. a morph frame)."""
        w = self.weights if weights is None else weights
        return BSplineSurface(self.knots_t, self.knots_u, self.degree_t, self.degree_u, net, w)

    def __repr__(self) -> str:
        kind = "NURBS" if self.is_rational else "B-spline"
        return (
            f"BSplineSurface({kind}, degree ({self.degree_t}, {self.degree_u}), "
            f"net {self.shape[0]}x{self.shape[1]})"
        )

    # -- evaluation ----------------------------------------------------------------------------

    def _params(self, t, u) -> tuple[np.ndarray, np.ndarray]:
        n_t, n_u = self.shape
        return (
            _parameters("t", t, self.knots_t, self.degree_t, n_t),
            _parameters("u", u, self.knots_u, self.degree_u, n_u),
        )

    def _derivatives(self, t, u, orders, pointwise=False) -> dict[tuple[int, int], np.ndarray]:
        """Derivatives ∂^(a+b) S / ∂t^a ∂u^b for each (a, b) in ``orders`` (a + b ≤ 2)."""
        need = set(orders)
        if self.is_rational:  # the quotient rule needs every lower order too
            for a, b in list(need):
                need |= {(i, j) for i in range(a + 1) for j in range(b + 1)}
        Nt, Nu = self._compact_bases(t, u, {k[0] for k in need}, {k[1] for k in need})
        P = self._coeffs
        if not pointwise and self._rows_u is None:  # the net u-major, once (it is immutable)
            self._rows_u = np.ascontiguousarray(P.transpose(1, 0, 2)).reshape(P.shape[1], -1)
        rows = self._rows_u
        if pointwise:
            H = {k: point_contract(Nt[k[0]], Nu[k[1]], P) for k in need}
        else:
            H = {k: grid_contract(Nt[k[0]], Nu[k[1]], P, rows) for k in need}
        if self.is_rational:
            H = _rational(H)
        return {k: H[k] for k in orders}

    def _compact_bases(self, t, u, orders_t, orders_u):
        """Compact basis values (or their derivatives) per order in each direction.

        When both directions share knot vector and degree (every Hovey §5.3 patch), each order
        takes one basis evaluation of the parameters t and u together.
        """
        same = (
            self.degree_t == self.degree_u
            and self.knots_t.shape == self.knots_u.shape
            and np.array_equal(self.knots_t, self.knots_u)
        )
        Nt, Nu = {}, {}
        if same:
            tu = np.concatenate([t, u])
            for k in orders_t & orders_u:
                N = Compact(self.knots_t, self.degree_t, tu, k)
                Nt[k], Nu[k] = N.rows(slice(0, t.size)), N.rows(slice(t.size, None))
        for k in orders_t - Nt.keys():
            Nt[k] = Compact(self.knots_t, self.degree_t, t, k)
        for k in orders_u - Nu.keys():
            Nu[k] = Compact(self.knots_u, self.degree_u, u, k)
        return Nt, Nu

    def evaluate(self, t, u) -> np.ndarray:
        """Surface points S(t_a, u_b) on the grid t × u, shape (len(t), len(u), dim) (eq. 5.8)."""
        t, u = self._params(t, u)
        return self._derivatives(t, u, [(0, 0)])[(0, 0)]

    def evaluate_points(self, t, u) -> np.ndarray:
        """Surface points at paired parameters (t_k, u_k), shape (len(t), dim)."""
        t, u = self._params(t, u)
        if t.shape != u.shape:
            raise BsvizError(f"t and u must have the same length, got {t.size} and {u.size}")
        return self._derivatives(t, u, [(0, 0)], pointwise=True)[(0, 0)]

    def __call__(self, t, u) -> np.ndarray:
        return self.evaluate(t, u)

    def partials(self, t, u) -> tuple[np.ndarray, np.ndarray]:
        """First partial derivatives (S_t, S_u) on the grid t × u, each (len(t), len(u), dim).

        Built from the basis derivatives dN/dt (Hovey eq. 5.8 differentiated term by term);
        rational surfaces use the quotient rule on the homogeneous form.
        """
        t, u = self._params(t, u)
        D = self._derivatives(t, u, [(1, 0), (0, 1)])
        return D[(1, 0)], D[(0, 1)]

    def second_partials(self, t, u) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Second partial derivatives (S_tt, S_tu, S_uu) on the grid t × u."""
        t, u = self._params(t, u)
        D = self._derivatives(t, u, [(2, 0), (1, 1), (0, 2)])
        return D[(2, 0)], D[(1, 1)], D[(0, 2)]

    def normals(self, t, u) -> np.ndarray:
        """Unit normals (S_t × S_u)/|S_t × S_u| on the grid t × u, shape (len(t), len(u), 3).

        Where the net coalesces (a whole row or column of control points at one point, as at the
        poles of hovey-5.8, 5.12 and 5.14) S_t × S_u vanishes. There the normal is its limit from
        the interior of the patch: moving a small step δ inward along the direction (σ_t, σ_u)
        (σ = +1 in the first half of a domain, −1 in the second: inward at an edge),

            S_t × S_u ≈ δ (σ_t (S_tt × S_u + S_t × S_tu) + σ_u (S_tu × S_u + S_t × S_uu)),

        so the normalised first-order term is used. If that vanishes too, the normal at a
        neighbouring parameter (t + σ_t h, u + σ_u h) is taken, for h growing from 10⁻⁶ to 10⁻²
        of the domain. A patch with no normal anywhere near (one collapsed to a point or a
        line) gets the zero vector; the result never holds NaN.
        """
        if self.dim != 3:
            raise BsvizError(f"normals need control points with 3 coordinates, got {self.dim}")
        t, u = self._params(t, u)
        D = self._derivatives(t, u, [(1, 0), (0, 1)])
        St, Su = D[(1, 0)], D[(0, 1)]
        n, length = _unit(_cross(St, Su))
        scale = np.maximum(_norm(St), _norm(Su))
        bad = ~(length > _DEGENERATE * scale**2)
        if np.any(bad):
            ia, ib = np.nonzero(bad)
            n[ia, ib] = self._limit_normals(t[ia], u[ib])
        return n

    def _limit_normals(self, t: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Normals at paired parameters where S_t × S_u vanishes (see :meth:`normals`)."""
        (t0, t1), (u0, u1) = self.domain_t, self.domain_u
        # step toward the middle of the domain: inward at an edge, either way inside
        st = np.where(t > 0.5 * (t0 + t1), -1.0, 1.0)
        su = np.where(u > 0.5 * (u0 + u1), -1.0, 1.0)
        D = self._derivatives(t, u, [(1, 0), (0, 1), (2, 0), (1, 1), (0, 2)], pointwise=True)
        St, Su = D[(1, 0)], D[(0, 1)]
        Stt, Stu, Suu = D[(2, 0)], D[(1, 1)], D[(0, 2)]
        dn_dt = _cross(Stt, Su) + _cross(St, Stu)
        dn_du = _cross(Stu, Su) + _cross(St, Suu)
        first = st[:, None] * dn_dt + su[:, None] * dn_du
        n, length = _unit(first)
        scale = np.maximum.reduce([_norm(X) for X in (St, Su, Stt, Stu, Suu)])
        todo = ~(length > _DEGENERATE * scale**2)
        for h in (1e-6, 1e-4, 1e-2):
            if not np.any(todo):
                break
            k = np.flatnonzero(todo)
            tk = t[k] + st[k] * h * (t1 - t0)
            uk = u[k] + su[k] * h * (u1 - u0)
            Dk = self._derivatives(tk, uk, [(1, 0), (0, 1)], pointwise=True)
            c = _cross(Dk[(1, 0)], Dk[(0, 1)])
            nk, lk = _unit(c)
            sk = np.maximum(_norm(Dk[(1, 0)]), _norm(Dk[(0, 1)]))
            ok = lk > _DEGENERATE * sk**2
            n[k[ok]] = nk[ok]
            todo[k[ok]] = False
        n[todo] = 0.0
        return n

    def grid(self, nbi: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(t, u, points) at 2^nbi evaluation intervals per non-empty knot span in each direction.

        Hovey's nbi (number of bisections): nbi = 1 on the Bézier patch of Table 5.2 gives 3 × 3
        points (hovey-5.3), nbi = 4 gives 17 × 17 (hovey-5.4). ``points`` has shape
        (len(t), len(u), dim).
        """
        t = refined_parameters(self.knots_t, nbi, self.degree_t)
        u = refined_parameters(self.knots_u, nbi, self.degree_u)
        return t, u, self.evaluate(t, u)


# --------------------------------------------------------------------------------------------
# volume
# --------------------------------------------------------------------------------------------


class BSplineVolume:
    """A tensor-product B-spline (or NURBS) volume (Hovey eq. 5.9).

    ``lattice`` has shape (n_t, n_u, n_v, 3): P_ijk with i along t, j along u, k along v, and
    len(V) = degree_v + 1 + n_v (Hovey eq. 5.6). ``weights`` (optional) has shape (n_t, n_u, n_v).
    """

    def __init__(
        self, knots_t, knots_u, knots_v, degree_t, degree_u, degree_v, lattice, weights=None
    ):
        P = _control_array("lattice", lattice, 3)
        n_t, n_u, n_v = P.shape[:3]
        self.knots_t, self.degree_t = _direction("t", knots_t, degree_t, n_t)
        self.knots_u, self.degree_u = _direction("u", knots_u, degree_u, n_u)
        self.knots_v, self.degree_v = _direction("v", knots_v, degree_v, n_v)
        self.lattice = P
        self.weights = _weight_array(weights, (n_t, n_u, n_v), "lattice")
        if self.weights is None:
            self._coeffs = P
        else:
            w = self.weights[..., None]
            self._coeffs = np.concatenate([P * w, w], axis=-1)
        _freeze(self.knots_t, self.knots_u, self.knots_v, self.lattice, self.weights, self._coeffs)

    @property
    def shape(self) -> tuple[int, int, int]:
        return self.lattice.shape[:3]

    @property
    def is_rational(self) -> bool:
        return self.weights is not None

    def _dirs(self):
        n = self.shape
        return [
            (self.knots_t, self.degree_t, n[0]),
            (self.knots_u, self.degree_u, n[1]),
            (self.knots_v, self.degree_v, n[2]),
        ]

    def evaluate(self, t, u, v) -> np.ndarray:
        """V(t_a, u_b, v_c) on the grid t × u × v, shape (len(t), len(u), len(v), dim) (eq. 5.9).

        A tensor product of the three basis matrices (one matrix product per direction).
        """
        xs = [
            _parameters(nm, x, T, p, n)
            for nm, x, (T, p, n) in zip("tuv", (t, u, v), self._dirs(), strict=True)
        ]
        bases = [basis_functions(T, p, x) for x, (T, p, _) in zip(xs, self._dirs(), strict=True)]
        H = tensor_contract(bases, self._coeffs)
        if self.is_rational:
            H = H[..., :-1] / H[..., -1:]
        return H

    def __call__(self, t, u, v) -> np.ndarray:
        return self.evaluate(t, u, v)

    def grid(self, nbi: int):
        """(t, u, v, points) at 2^nbi evaluation intervals per non-empty knot span per direction."""
        xs = [refined_parameters(T, nbi, p) for T, p, _ in self._dirs()]
        return (*xs, self.evaluate(*xs))

    def __repr__(self) -> str:
        kind = "NURBS" if self.is_rational else "B-spline"
        d = (self.degree_t, self.degree_u, self.degree_v)
        return f"BSplineVolume({kind}, degree {d}, lattice {'x'.join(map(str, self.shape))})"
