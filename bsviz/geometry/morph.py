"""Morphs between two control nets of one shape (Hovey Figs. 5.9 and 5.14)."""

from __future__ import annotations

import numbers

import numpy as np

from bsviz.errors import BsvizError
from bsviz.geometry.checks import MAX_COORDINATE, real_array

__all__ = ["morph", "morph_frames"]


def morph(net_start, net_end, s: float) -> np.ndarray:
    """The net (1 − s)·start + s·end: control points moving linearly in s ∈ [0, 1].

    This is how hovey-5.9 and hovey-5.14 animate a patch; because the surface is linear in its
    control points (eq. 5.8), the surface itself moves linearly too. Works on a single net or on a
    stack of nets of the same shape. s = 0 gives ``net_start`` and s = 1 gives ``net_end``
    exactly.
    """
    A = _control_array_any("start net", net_start)
    B = _control_array_any("end net", net_end)
    if A.shape != B.shape:
        raise BsvizError(
            f"start and end nets must have the same shape to morph, got {A.shape} and {B.shape}"
        )
    try:
        s = float(s)
    except (TypeError, ValueError):
        raise BsvizError(f"morph parameter s must be a number in [0, 1], got {s!r}") from None
    if not 0.0 <= s <= 1.0:
        raise BsvizError(f"morph parameter s = {s!r} is outside [0, 1]; use 0 <= s <= 1")
    return (1.0 - s) * A + s * B


def morph_frames(net_start, net_end, n: int = 20) -> np.ndarray:
    """The n + 1 morph frames at s = i/n, i = 0..n, stacked: shape (n + 1, *net.shape).

    The default n = 20 gives Hovey's 21 frames (hovey-5.9, hovey-5.14); frame 0 is the start
    net and frame n the end net.
    """
    if isinstance(n, bool) or not isinstance(n, numbers.Integral) or n < 1:
        raise BsvizError(f"number of morph intervals n must be a whole number >= 1, got {n!r}")
    return np.stack([morph(net_start, net_end, i / n) for i in range(n + 1)])


def _control_array_any(name: str, values) -> np.ndarray:
    P = real_array(values, f"the {name}", "an array")
    if P.ndim < 1 or P.size == 0:
        raise BsvizError(f"the {name} must be a non-empty array of points")
    if not np.all(np.isfinite(P)) or np.abs(P).max() > MAX_COORDINATE:
        raise BsvizError(
            f"the {name} has a coordinate that is not finite or beyond ±{MAX_COORDINATE:g}"
        )
    return P
