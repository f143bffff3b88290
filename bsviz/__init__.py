"""bsviz — Bézier curves, B-splines, NURBS and B-spline surfaces, taught by figures.

The mathematics (this package above ``bsviz.render``) imports numpy, and scipy for LAPACK's
banded solvers and sparse products (imported on first use). ``bsviz.figure(id)``,
``bsviz.render(description, path)`` and ``bsviz.curve_scene(curve)`` come from :mod:`bsviz.api`,
loaded on first use, so that ``import bsviz`` draws in nothing.
"""

import sys

from bsviz.errors import BsvizError
from bsviz.geometry.basis import basis_functions, basis_nonzero, basis_table
from bsviz.geometry.bezier import bernstein
from bsviz.geometry.casteljau import bezier_curve, de_casteljau, subdivide
from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.fit import approximate, interpolate, sample_parameters, spline_approximation
from bsviz.geometry.periodic import periodic_curve, periodic_modified_bezier_elements
from bsviz.geometry.surface import BSplineSurface, BSplineVolume

__version__ = "0.1.0"

__all__ = [
    "BSplineCurve",
    "BSplineSurface",
    "BSplineVolume",
    "BsvizError",
    "__version__",
    "approximate",
    "basis_functions",
    "basis_nonzero",
    "basis_table",
    "bernstein",
    "bezier_curve",
    "curve_scene",
    "de_casteljau",
    "figure",
    "interpolate",
    "periodic_curve",
    "periodic_modified_bezier_elements",
    "render",
    "sample_parameters",
    "spline_approximation",
    "subdivide",
]

FACADE = ("curve_scene", "figure", "render")


def __getattr__(name: str):
    """``bsviz.figure``, ``bsviz.render`` and ``bsviz.curve_scene``, imported on first use.

    ``bsviz.render`` is the subpackage :mod:`bsviz.render`, which is callable: once imported it is
    an attribute of this package and this function is no longer asked for it.
    """
    if name in FACADE:
        import bsviz.api

        return sys.modules["bsviz.render"] if name == "render" else getattr(bsviz.api, name)
    raise AttributeError(f"module 'bsviz' has no attribute {name!r}")
