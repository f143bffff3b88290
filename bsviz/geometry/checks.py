"""One validator for the coordinates and weights every geometry entry point takes.

Control points of curves (Hovey eq. 2.1), nets of surfaces (eq. 5.8) and lattices of volumes,
sample points to fit (eq. 3.1) and NURBS weights (eq. 4.2) all pass through here, so each kind
of bad input gets the same one-line :class:`~bsviz.errors.BsvizError` wherever it enters:

- not numbers (text, ``None``, booleans, ragged lists): named with the expected shape;
- complex numbers: refused, never silently cut to their real part;
- NaN or infinity: the first such point named with its coordinates;
- magnitude above :data:`MAX_COORDINATE` (1e12): refused, so sums and squares such as chord
  lengths can never overflow to infinity (1e308 would);
- the wrong shape: the expected and the given shape;
- weights not in [:data:`MIN_WEIGHT`, :data:`MAX_WEIGHT`] (positive, eq. 4.2).
"""

from __future__ import annotations

import numpy as np

from bsviz.errors import BsvizError

__all__ = [
    "MAX_COORDINATE",
    "MAX_WEIGHT",
    "MIN_WEIGHT",
    "point_grid",
    "point_rows",
    "real_array",
    "weight_array",
]

#: Largest |coordinate| accepted: squares (1e24) and sums of them stay far from overflow.
MAX_COORDINATE = 1e12
#: NURBS weights must lie in [MIN_WEIGHT, MAX_WEIGHT] (positive, Hovey eq. 4.2).
MIN_WEIGHT, MAX_WEIGHT = 1e-12, 1e12


def _index(idx):
    idx = tuple(int(k) for k in idx)
    return idx[0] if len(idx) == 1 else idx


def real_array(values, what: str, expected: str) -> np.ndarray:
    """``values`` as a float array of real numbers (any shape), or a one-line error.

    ``what`` names the input ("control points"), ``expected`` its shape ("an (n, 2) array").
    Finiteness and magnitude are the callers' (they name a point, not a number).
    """
    try:
        arr = np.asarray(values)
    except (TypeError, ValueError, RecursionError):  # ragged lists, nesting too deep
        raise BsvizError(f"{what} must be {expected} of real numbers") from None
    if arr.dtype.kind == "O":  # mixed Python objects: complex, None, text, huge integers
        flat = [v for v in arr.reshape(-1)]
        if any(isinstance(v, complex) or np.iscomplexobj(v) for v in flat):
            arr = np.asarray(flat, dtype=complex).reshape(arr.shape)
        elif all(isinstance(v, int | float | np.integer | np.floating) for v in flat) and not any(
            isinstance(v, bool) for v in flat
        ):
            try:
                arr = np.asarray(flat, dtype=float).reshape(arr.shape)
            except OverflowError:  # an integer beyond the float range
                raise BsvizError(
                    f"{what} holds a number too large for a float; coordinates must lie within "
                    f"±{MAX_COORDINATE:g}"
                ) from None
        else:
            raise BsvizError(f"{what} must be {expected} of real numbers")
    if arr.dtype.kind == "c":
        bad = np.argwhere(arr.imag != 0)
        where = f" at index {_index(bad[0])}" if bad.size and arr.ndim else ""
        raise BsvizError(
            f"{what} holds a complex number{where}; give real numbers (bsviz does not drop "
            "imaginary parts)"
        )
    if arr.dtype.kind not in "iuf":
        raise BsvizError(f"{what} must be {expected} of real numbers")
    return arr.astype(float, copy=True)


def _check_points(P: np.ndarray, item: str, of: str = "") -> None:
    """Every coordinate finite and within ±MAX_COORDINATE; the first bad point named."""
    # the usual case in one pass: the largest |coordinate| is NaN or beyond the limit otherwise
    if not P.size or np.abs(P).max() <= MAX_COORDINATE:
        return
    coords = P.reshape(-1, P.shape[-1]) if P.ndim > 1 else P.reshape(-1, 1)
    bad_finite = ~np.all(np.isfinite(coords), axis=1)
    with np.errstate(invalid="ignore"):
        bad_large = np.any(np.abs(coords) > MAX_COORDINATE, axis=1) & ~bad_finite
    for bad, rule in (
        (bad_finite, "not finite; every coordinate must be a finite number"),
        (bad_large, f"coordinates must lie within ±{MAX_COORDINATE:g}; rescale the points"),
    ):
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            idx = _index(np.unravel_index(k, P.shape[:-1])) if P.ndim > 1 else k
            values = ", ".join(f"{v:g}" for v in coords[k])
            raise BsvizError(f"{item} {idx}{of} is ({values}): {rule}")


def point_rows(values, what="control points", item="control point", dims=(2, 3), min_rows=1):
    """An (n, d) array of n >= ``min_rows`` points with d in ``dims``, checked (see module)."""
    dims_text = " or ".join(f"(n, {d})" for d in dims)
    P = real_array(values, what, f"an {dims_text} array")
    if P.ndim != 2 or P.shape[1] not in dims or P.shape[0] < min_rows:
        more = f" with at least {min_rows} rows" if min_rows > 1 else ""
        raise BsvizError(f"{what} must be an {dims_text} array{more}, got shape {P.shape}")
    _check_points(P, item)
    return P


def point_grid(values, what: str, n_dirs: int, item: str = "control point") -> np.ndarray:
    """A net (``n_dirs`` = 2) or lattice (3) of points, shape (n_t, n_u[, n_v], d), checked."""
    names = ", ".join(f"n_{d}" for d in "tuv"[:n_dirs])
    P = real_array(values, f"the {what}", f"an array of shape ({names}, 3)")
    if P.ndim != n_dirs + 1 or min(P.shape) < 1:
        raise BsvizError(
            f"the {what} must have shape ({names}, 3): {n_dirs} levels of lists around each "
            f"[x, y, z] point, got shape {P.shape}"
        )
    _check_points(P, item, f" of the {what}")
    return P


def weight_array(values, shape: tuple[int, ...], what: str = "control point") -> np.ndarray:
    """Positive NURBS weights (Hovey eq. 4.2), one per ``what``, of the given ``shape``."""
    w = real_array(values, "NURBS weights", f"an array of shape {shape}")
    if w.shape != tuple(shape):
        raise BsvizError(
            f"NURBS weights need one weight per {what}, shape {tuple(shape)}, got shape {w.shape}"
        )
    with np.errstate(invalid="ignore"):
        bad = ~np.isfinite(w) | ~(w >= MIN_WEIGHT) | ~(w <= MAX_WEIGHT)
    if bad.any():
        idx = _index(np.argwhere(bad)[0])
        raise BsvizError(
            f"NURBS weights must be positive numbers from {MIN_WEIGHT:g} to {MAX_WEIGHT:g} "
            f"(Hovey eq. 4.2): weight {idx} is {w[idx]:g}"
        )
    return w
