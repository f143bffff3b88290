"""The banded systems of B-spline fitting, in LAPACK's band storage, solved by LAPACK.

Every system bsviz solves comes from a sample basis matrix in compact form (``basis_nonzero``):
row k holds the p + 1 values N_{f_k}(τ_k) .. N_{f_k + p}(τ_k) in the consecutive columns
f_k .. f_k + p (Hovey eq. 3.3). This module writes those values straight into LAPACK's band
storage, with no triplets and no dense matrix, and solves:

* square collocation systems (interpolation, Hovey eq. 3.4–3.5; degree elevation at the Greville
  abscissae) by LU with partial pivoting, LAPACK ``dgbsv`` — the routine behind
  ``scipy.linalg.solve_banded`` and ``scipy.interpolate.make_interp_spline``;
* least-squares normal equations (Nᵀ N) P = Nᵀ R (Piegl & Tiller §9.4.1), symmetric positive
  definite with bandwidth p, by banded Cholesky, LAPACK ``dpbsv`` — the routine behind
  ``scipy.linalg.solveh_banded``.

The routines are called through ``scipy.linalg.lapack`` rather than ``solve_banded``: that
function's batching wrapper costs about 25 µs a call, as much as the rest of a 100-point
interpolation. The inputs are validated by the callers, once. scipy is imported on the first
solve, not with bsviz: ``scipy.linalg`` takes 0.15–0.35 s to import, which every CLI start and
build worker would pay whether or not it fits a curve.
"""

from __future__ import annotations

import numpy as np

from bsviz.errors import BsvizError

__all__ = [
    "collocation_band",
    "solve_band",
    "solve_collocation",
    "normal_equations",
    "solve_positive_definite",
]

_min, _max = np.minimum.reduce, np.maximum.reduce  # no Python wrapper: small arrays are common
_ROUTINES: dict[str, object] = {}


def _lapack(name: str):
    """A routine of ``scipy.linalg.lapack``, imported on its first use (see the module)."""
    routine = _ROUTINES.get(name)
    if routine is None:
        from scipy.linalg import lapack

        routine = _ROUTINES[name] = getattr(lapack, name)
    return routine


def collocation_band(first: np.ndarray, values: np.ndarray) -> tuple[np.ndarray, int, int]:
    """The n × n matrix whose row k is ``values[k]`` at columns first[k] + r, in band storage.

    ``first`` has shape (n,), ``values`` (n, p + 1) (entries for columns outside 0..n − 1 must
    be 0). Returns ``(ab, kl, ku)``: the band widths read from ``first`` and A[k, j] at
    ``ab[kl + ku + k − j, j]``, ``dgbsv``'s storage (kl rows on top are its work space for the
    pivoting), so ``ab[kl + ku]`` is the diagonal A[k, k].
    """
    n, width = values.shape
    p = width - 1
    k = np.arange(n)
    offset = k - first  # row minus first column: kl = max offset, ku = max(p − offset)
    kl = max(int(_max(offset)), 0)
    ku = max(p - int(_min(offset)), 0)
    rows = 2 * kl + ku + 1
    # buf[j + p, kl + ku + k − j] = A[k, j]; its rows p..p + n − 1, transposed, are the band
    buf = np.zeros((n + 2 * p, rows))
    flat = buf.ravel()
    index = first * (rows - 1) + k + (p * rows + kl + ku)  # where A[k, first_k] goes
    for r in range(width):  # A[k, first_k + r] is rows − 1 further on
        flat[index] = values[:, r]
        index += rows - 1
    return buf[p : p + n].T, kl, ku


def solve_band(ab: np.ndarray, kl: int, ku: int, rhs, what: str):
    """Solve A x = rhs for A in ``dgbsv``'s band storage (:func:`collocation_band`), by LU.

    ``ab`` is overwritten. Raises :class:`BsvizError` naming ``what`` if A is singular.
    """
    n = ab.shape[1]
    b = np.array(np.reshape(rhs, (n, -1)), dtype=float, order="F")  # a copy: dgbsv overwrites it
    _, _, x, info = _lapack("dgbsv")(kl, ku, ab, b, overwrite_ab=1, overwrite_b=1)
    if info != 0 or not np.isfinite(x).all():
        raise BsvizError(f"the {what} is singular; check for repeated parameters or knots")
    return x[:, 0] if np.ndim(rhs) == 1 else x


def solve_collocation(first: np.ndarray, values: np.ndarray, rhs: np.ndarray, what: str):
    """Solve A x = rhs for the n × n matrix whose row k is ``values[k]`` at columns first[k] + r.

    ``first`` has shape (n,), ``values`` (n, p + 1) (entries for columns outside 0..n − 1 must
    be 0), ``rhs`` (n,) or (n, d): :func:`collocation_band` then :func:`solve_band`. Raises
    :class:`BsvizError` naming ``what`` if A is singular.
    """
    ab, kl, ku = collocation_band(first, values)
    return solve_band(ab, kl, ku, rhs, what)


def normal_equations(first: np.ndarray, values: np.ndarray, R: np.ndarray, n: int):
    """The band of Nᵀ N and the right-hand side Nᵀ R for a compact n-column matrix N.

    Row k of N is ``values[k]`` at columns first[k] + r; columns outside 0..n − 1 are left out
    (their values should already be 0 or moved to R). Returns ``(band, rhs)`` with ``band`` in
    LAPACK's lower band storage, band[i − j, j] = (Nᵀ N)[i, j] for 0 ≤ i − j ≤ p (so band[0] is
    the diagonal), and ``rhs`` of shape (n, d).
    """
    m, width = values.shape
    p = width - 1
    cols = first[:, None] + np.arange(width)
    v = np.where((cols >= 0) & (cols < n), values, 0.0)
    span = n + 2 * p  # columns padded by p on each side, so every index is in range
    r, s = np.tril_indices(width)  # pairs r ≥ s: entry (first + r, first + s)
    index = ((r - s) * span + p)[None, :] + first[:, None] + s[None, :]
    band = np.bincount(index.ravel(), (v[:, r] * v[:, s]).ravel(), minlength=width * span)
    band = band.reshape(width, span)[:, p : p + n]
    slots = (cols + p).ravel()
    rhs = np.empty((n, R.shape[1]))
    for d in range(R.shape[1]):
        rhs[:, d] = np.bincount(slots, (v * R[:, d : d + 1]).ravel(), minlength=span)[p : p + n]
    return band, rhs


def solve_positive_definite(band: np.ndarray, rhs: np.ndarray, what: str) -> np.ndarray:
    """Solve M x = rhs for the symmetric positive definite M in lower band storage (``dpbsv``).

    Raises :class:`BsvizError` naming ``what`` if M is not positive definite (a singular
    least-squares system).
    """
    ab = np.array(band, order="F")  # copies: dpbsv overwrites both
    b = np.array(rhs, dtype=float, order="F")
    _, x, info = _lapack("dpbsv")(ab, b, lower=1, overwrite_ab=1, overwrite_b=1)
    if info != 0 or not np.isfinite(x).all():
        raise BsvizError(f"the {what} is singular; use fewer control points or knots='average'")
    return x
