"""Colour measures shared by the palette tests: CIELAB (D65 white) and its ΔE76 distance.

Colours are ``#rrggbb`` or a name of :data:`bsviz.figures.style.NAMED`, so no drawing library is
needed (the theme tests run in ``make test-fast``).
"""

import numpy as np

from bsviz.figures import style


def lab(color) -> np.ndarray:
    """CIELAB coordinates of ``color``."""
    c = style._hex(color)
    rgb = np.array([int(c[k : k + 2], 16) / 255 for k in (1, 3, 5)])
    rgb = np.where(rgb > 0.04045, ((rgb + 0.055) / 1.055) ** 2.4, rgb / 12.92)
    m = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]])
    xyz = m @ rgb / np.array([0.95047, 1.0, 1.08883])
    f = np.where(xyz > 0.008856, np.cbrt(xyz), 7.787 * xyz + 16 / 116)
    return np.array([116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])])


def delta_e(a, b) -> float:
    """ΔE76 between two colours."""
    return float(np.linalg.norm(lab(a) - lab(b)))
