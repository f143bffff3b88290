"""A banded linear solver in numpy, for B-spline collocation and least-squares systems.

A matrix whose non-zeros satisfy |row − column| ≤ w is block tridiagonal once it is cut into
square blocks of size b ≥ w. Block LU (the block Thomas algorithm) then needs one small dense
solve per block row, so the work is O(n b²) and the Python overhead O(n / b), instead of the
O(n³) of a dense solve. Block cyclic reduction does the same elimination with batched solves,
O(log n) numpy calls in all. The small solves pivot inside each block (LAPACK through
``numpy.linalg.solve``); between blocks there is no pivoting, which is safe for the matrices
bsviz builds: B-spline collocation matrices are totally positive (de Boor, *A Practical Guide to
Splines*, ch. XIII) and normal-equation matrices are symmetric positive definite.
"""

from __future__ import annotations

import numpy as np

from bsviz.errors import BsvizError

__all__ = ["solve_banded"]

_MIN_BLOCK = 8


def _assemble(rows, cols, values, n: int, b: int):
    """The three block diagonals (below, on, above), each of shape (n_blocks, b, b)."""
    nb = -(-n // b)
    blocks = np.zeros((3, nb, b, b))
    bk, bc = rows // b, cols // b
    index = np.ravel_multi_index((bc - bk + 1, bk, rows % b, cols % b), blocks.shape)
    blocks.ravel()[:] = np.bincount(index, weights=values, minlength=blocks.size)
    pad = np.arange(n, nb * b)
    blocks[1, pad // b, pad % b, pad % b] = 1.0  # identity rows complete the last block
    return blocks[0], blocks[1], blocks[2]


def _cyclic_reduction(L, D, U, R):
    """Block cyclic reduction: eliminate the odd block rows at once, recurse on the even ones.

    Every level is a handful of batched numpy operations, so the Python overhead is O(log n).
    ``L[k]`` couples block row k to block k − 1, ``U[k]`` to block k + 1 (L[0] = U[-1] = 0).
    """
    m = D.shape[0]
    if m == 1:
        return np.linalg.solve(D, R)
    b = D.shape[1]
    odd = np.arange(1, m, 2)
    X = np.linalg.solve(D[odd], np.concatenate([L[odd], U[odd], R[odd]], axis=2))
    XL, XU, XR = X[:, :, :b], X[:, :, b : 2 * b], X[:, :, 2 * b :]
    zero_b = np.zeros((1, b, b))
    zero_r = np.zeros((1, b, R.shape[2]))
    # even block e sees odd o = e − 1 (index (e − 1)//2) and o = e + 1 (index e//2)
    even = np.arange(0, m, 2)
    before = (
        np.concatenate([zero_b, XL]),
        np.concatenate([zero_b, XU]),
        np.concatenate([zero_r, XR]),
    )
    after = np.concatenate([XL, zero_b]), np.concatenate([XU, zero_b]), np.concatenate([XR, zero_r])
    ib, ia = even // 2, even // 2  # position in the padded 'before' / 'after' arrays
    Le, Ue = L[even], U[even]
    D2 = D[even] - Le @ before[1][ib] - Ue @ after[0][ia]
    L2 = -Le @ before[0][ib]
    U2 = -Ue @ after[1][ia]
    R2 = R[even] - Le @ before[2][ib] - Ue @ after[2][ia]
    x_even = _cyclic_reduction(L2, D2, U2, R2)
    x = np.empty_like(R)
    x[even] = x_even
    nxt = np.concatenate([x_even, zero_r])
    x[odd] = XR - XL @ x_even[(odd - 1) // 2] - XU @ nxt[(odd + 1) // 2]
    return x


def _block_lu(L, D, U, R):
    """Sequential block LU (block Thomas algorithm): the fallback, one block row at a time."""
    nb, b = D.shape[0], D.shape[1]
    G = np.empty_like(D)
    Y = np.empty_like(R)
    for k in range(nb):
        S, y = D[k], R[k]
        if k:
            S = S - L[k] @ G[k - 1]
            y = y - L[k] @ Y[k - 1]
        X = np.linalg.solve(S, np.hstack([U[k], y]))
        G[k], Y[k] = X[:, :b], X[:, b:]
    x = np.empty_like(R)
    x[-1] = Y[-1]
    for k in range(nb - 2, -1, -1):
        x[k] = Y[k] - G[k] @ x[k + 1]
    return x


def solve_banded(rows, cols, values, n: int, rhs: np.ndarray, what: str = "system") -> np.ndarray:
    """Solve A x = rhs for the n × n matrix A given by triplets (rows[k], cols[k], values[k]).

    Repeated (row, column) pairs are summed. ``rhs`` has shape (n,) or (n, d). Block cyclic
    reduction is tried first and its residual checked; if it is not small, sequential block LU
    is used. Raises :class:`BsvizError` naming ``what`` if the matrix is singular.
    """
    rows = np.asarray(rows, dtype=np.intp)
    cols = np.asarray(cols, dtype=np.intp)
    values = np.asarray(values, dtype=float)
    r = np.asarray(rhs, dtype=float)
    flat = r.ndim == 1
    r = r.reshape(n, -1)
    b = max(_MIN_BLOCK, int(np.abs(rows - cols).max(initial=0)))
    L, D, U = _assemble(rows, cols, values, n, b)
    R = np.zeros((D.shape[0] * b, r.shape[1]))
    R[:n] = r
    R = R.reshape(D.shape[0], b, -1)
    scale = np.abs(values).max(initial=0.0)
    out = None
    for method in (_cyclic_reduction, _block_lu):
        try:
            x = method(L, D, U, R).reshape(-1, r.shape[1])[:n]
        except np.linalg.LinAlgError:
            continue
        if not np.all(np.isfinite(x)):
            continue
        residual = r.copy()
        for d in range(r.shape[1]):
            residual[:, d] -= np.bincount(rows, weights=values * x[cols, d], minlength=n)
        tol = 1e-10 * (scale * np.abs(x).max(initial=0.0) + np.abs(r).max(initial=0.0))
        if np.abs(residual).max(initial=0.0) <= tol:
            out = x
            break
    if out is None:
        raise BsvizError(f"the {what} is singular; check for repeated parameters or knots")
    return out[:, 0] if flat else out
