"""Contractions of a control net with compact basis values: the sums of Hovey eq. 5.8 and 5.9.

A tensor-product patch S(t, u) = Σ_i Σ_j N_i^p(t) N_j^q(u) P_ij (Hovey eq. 5.8) is evaluated on
a grid one direction at a time, each a sum over the p + 1 basis functions alive at a parameter
(:class:`Compact`), never over the zeros of a dense basis matrix. ``bsviz.geometry.surface``
uses these for its patches and volumes.
"""

from __future__ import annotations

import threading

import numpy as np

from bsviz.geometry.basis import compact_derivative

__all__ = ["Compact", "contract_rows", "grid_contract", "point_contract", "tensor_contract"]


class Compact:
    """The k-th derivatives of the p + 1 basis functions alive at each parameter, and where.

    ``values[a, r]`` belongs to function ``index[a, r]`` (clipped into 0..n − 1: the values of
    functions beyond either end of the vector are 0) and ``first[a] = index[a, 0]`` before the
    clip. This is the information of one row of a basis matrix, without its zeros.
    """

    __slots__ = ("first", "values", "index")

    def __init__(self, T: np.ndarray, p: int, x: np.ndarray, k: int):
        first, values = compact_derivative(T, p, x, k)
        index = first[:, None] + np.arange(p + 1)
        np.maximum(index, 0, out=index)
        np.minimum(index, T.size - p - 2, out=index)
        self.first, self.values, self.index = first, values, index

    def rows(self, sl: slice) -> Compact:
        """The same information for the parameters ``sl`` only (views, no copy)."""
        part = Compact.__new__(Compact)
        part.first, part.values, part.index = self.first[sl], self.values[sl], self.index[sl]
        return part


_DENSE = 4096  # basis matrices up to this many entries are used dense


def _blocks(first: np.ndarray) -> np.ndarray | None:
    """Where a sorted ``first`` changes value (cut points), or None if the runs are short.

    A run of parameters on one span shares its p + 1 functions, so it is one small matrix
    product; that pays when the runs hold a few parameters each on average.
    """
    if first.size < 2 or not (first[1:] >= first[:-1]).all():
        return None
    cuts = np.flatnonzero(first[1:] != first[:-1]) + 1
    if 8 * (cuts.size + 1) > first.size:
        return None
    return np.concatenate([[0], cuts, [first.size]])


def contract_rows(b: Compact, M: np.ndarray) -> np.ndarray:
    """R[a] = Σ_r N[a, r] M[index[a, r]] for a matrix M of rows: one direction of eq. 5.8.

    Per run of parameters in one span, one matrix product (BLAS) of the run's basis values with
    the p + 1 rows of M they touch; unsorted or scattered parameters go through scipy's sparse
    product, the compact rows being a CSR matrix as they stand. A small basis matrix (at most
    ``_DENSE`` entries) is filled in, zeros and all, for one BLAS product: less overhead.
    Otherwise (p + 1) products per output entry, where a dense basis matrix would take n.
    """
    v, idx = b.values, b.index
    m, width = v.shape
    if m * M.shape[0] <= _DENSE:  # small: one BLAS product with the basis matrix, zeros and all
        flat = (np.arange(m)[:, None] * M.shape[0] + idx).ravel()
        D = np.bincount(flat, v.ravel(), minlength=m * M.shape[0]).reshape(m, M.shape[0])
        return D @ M
    cuts = _blocks(b.first)
    if cuts is None:  # scipy's sparse product: the compact rows are a CSR matrix as they stand
        from scipy.sparse import csr_array  # here, not at import: scipy.sparse is slow to load

        A = csr_array(
            (v.ravel(), idx.ravel(), np.arange(0, m * width + 1, width)), shape=(m, M.shape[0])
        )
        return A @ M
    R = np.empty((v.shape[0], M.shape[1]))
    for lo, hi in zip(cuts[:-1], cuts[1:], strict=True):
        np.matmul(v[lo:hi], M[idx[lo]], out=R[lo:hi])
    return R


_SCRATCH = threading.local()  # per thread: the buffer of the turned first contraction


def grid_contract(bt: Compact, bu: Compact, coeffs: np.ndarray, rows_u) -> np.ndarray:
    """S[a, b] = Σ_r Σ_s Nt[a, r] Nu[b, s] P[it[a, r], iu[b, s]] on the grid (Hovey eq. 5.8).

    First along u, on the net as rows P[:, j] (n_u × n_t·dim): C[b] = Σ_s Nu[b, s] P[:, iu[b, s]];
    then, C turned to rows C[i] (n_t × len(u)·dim), along t. Every array operation runs along a
    long last axis; the dense product Nt · P · Nuᵀ would do n / (p + 1) times the work.
    ``rows_u`` is the net as those rows, contiguous, made once per patch. C is turned as a
    (len(u), n_t) matrix of dim-float items (a 2-D copy, not numpy's 3-D one of 3-float rows)
    into a buffer kept for the next call of this thread: a fresh one a call, freed at once, made
    the allocator give its pages back to the system and fault them in again every call.
    """
    n_t, n_u, d = coeffs.shape
    mu = bu.values.shape[0]
    C = contract_rows(bu, rows_u)  # (mu, n_t·d)
    point = np.dtype((np.void, 8 * d))
    turned = getattr(_SCRATCH, "turned", None)
    if turned is None or turned.shape != (n_t, mu) or turned.dtype != point:
        turned = _SCRATCH.turned = np.empty((n_t, mu), dtype=point)
    np.copyto(turned, C.view(point).reshape(mu, n_t).T)
    del C
    return contract_rows(bt, turned.view(np.float64)).reshape(-1, mu, d)


def point_contract(bt: Compact, bu: Compact, coeffs: np.ndarray) -> np.ndarray:
    """S[k] = Σ_r Σ_s Nt[k, r] Nu[k, s] P[it[k, r], iu[k, s]] at paired parameters."""
    G = coeffs[bt.index[:, :, None], bu.index[:, None, :]]  # (k, p + 1, q + 1, dim)
    return np.einsum("kr,ks,krsd->kd", bt.values, bu.values, G, optimize=True)


def tensor_contract(bases: list[np.ndarray], coeffs: np.ndarray) -> np.ndarray:
    """Σ over every control index of Π_d N_d[a_d, i_d] · coeffs[i_1, ..., i_D, :].

    One matrix product per direction (BLAS); the result has shape (len(a_1), ..., len(a_D), dim).
    """
    out = coeffs
    for d, N in enumerate(bases):
        out = np.moveaxis(np.tensordot(N, out, axes=(1, d)), 0, d)
    return out
