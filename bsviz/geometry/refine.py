"""Knot refinement of a B-spline's coefficients: many knots inserted in one pass (the Oslo
algorithm, by blossoms) and clamping a curve to its domain."""

from __future__ import annotations

import numpy as np

from bsviz.geometry.knots import nonempty_spans, padded_knots

__all__ = ["clamp", "insert_repeated", "refine"]


def refine(T: np.ndarray, p: int, A: np.ndarray, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Insert all the knots X (in the domain [T_p, T_n]) at once (Oslo algorithm, by blossoms).

    With τ the merged knot vector, the new control points are blossom values of the curve,
    Q_i = b(τ_{i+1}, …, τ_{i+p}) (Sederberg §5.1 rule 2, §5.9; Lyche–Mørken's Oslo algorithm
    computes the same numbers), where b is the polar form of the polynomial piece on an old span
    containing a non-empty new span τ_k < τ_{k+1} with i ≤ k ≤ i + p (N_i's support has one).
    Each blossom is de Boor's algorithm (Piegl & Tiller A3.1) with the arguments τ_{i+r} at level
    r, run for every i at once: p array steps whatever the number of knots inserted. The knots
    and coefficients are padded by p knots and p zero coefficients at each end
    (``padded_knots``), which changes no function of the curve and gives every old span its
    p + 1 control points. Returns (τ, Q).
    """
    if X.size == 0:
        return T, A
    tau = np.sort(np.concatenate([T, X]))
    if p == 0:
        return tau, A[np.minimum(np.searchsorted(T, tau[:-1], side="right") - 1, A.shape[0] - 1)]
    Tp, taup = padded_knots(T, p), padded_knots(tau, p)
    zeros = np.zeros((p, A.shape[1]))
    Ap = np.concatenate([zeros, A, zeros])
    n_new = tau.size - p - 1
    i = np.arange(p, p + n_new)  # padded indices of the new functions
    start = np.where(taup[1:] > taup[:-1], np.arange(taup.size - 1), 0)
    k = np.maximum.accumulate(start)[i + p]  # the last non-empty new span at or before i + p
    mu = np.searchsorted(Tp, taup[k], side="right") - 1  # the old span holding it
    r = np.arange(p + 1)[:, None]
    D = Ap.T[:, mu - p + r]  # (dim, p + 1, n_new): the long axis last, for fast array steps
    for level in range(1, p + 1):
        idx = mu - p + level + r[: p + 1 - level]
        left = Tp[idx]
        alpha = (taup[i + level] - left) / (Tp[idx + p + 1 - level] - left)
        D = D[:, :-1] + alpha * (D[:, 1:] - D[:, :-1])
    return tau, np.ascontiguousarray(D[:, 0].T)


def insert_repeated(
    T: np.ndarray, p: int, A: np.ndarray, u: float, times: int
) -> tuple[np.ndarray, np.ndarray]:
    """Insert the one knot u (in the domain [T_p, T_n]) ``times`` times, one insertion at a time.

    Sederberg §5.8 by polar values (Fig. 5.11, 5.12): with T_k ≤ u < T_{k+1}, the p polar values
    whose arguments straddle u are replaced by p + 1 that contain it, the others are kept;
    the new point i is the affine combination Q_i = P_{i−1} + α_i (P_i − P_{i−1}) with
    α_i = (u − T_i) / (T_{i+p} − T_i), k − p < i ≤ k (Boehm's algorithm). Only those p rows are
    computed, where :func:`refine` recomputes every blossom; it returns the same (τ, Q). At the
    domain's end u = T_n the span T_k < u ≤ T_{k+1} is used, which gives the same curve.
    """
    for _ in range(times):
        side = "left" if u == T[A.shape[0]] else "right"
        k = int(np.searchsorted(T, u, side=side)) - 1
        i = np.arange(k - p + 1, k + 1)
        alpha = ((u - T[i]) / (T[i + p] - T[i]))[:, None]
        new = A[i - 1] + alpha * (A[i] - A[i - 1])
        A = np.concatenate([A[: k - p + 1], new, A[k:]])
        T = np.concatenate([T[: k + 1], [u], T[k + 1 :]])
    return T, A


def clamp(T: np.ndarray, p: int, A: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The same curve on its domain [a, b] = [T_p, T_n] with clamped knots (Hovey eq. 1.18).

    Knot insertion raises a and b to multiplicity p; the control points outside the domain
    are then dropped and the first and last knot set to a and b, which the curve on [a, b] does
    not depend on.
    """
    n = A.shape[0]
    a, b = T[p], T[n]
    X = [v for v in (a, b) for _ in range(p - int(np.count_nonzero(T == v)))]
    T, A = refine(T, p, A, np.array(X, dtype=float))
    spans = nonempty_spans(T)
    inside = spans[(T[spans] >= a) & (T[spans + 1] <= b)]
    s, e = int(inside[0]), int(inside[-1])
    knots = T[s - p : e + p + 2].copy()
    knots[0], knots[-1] = a, b
    return knots, A[s - p : e + 1]
