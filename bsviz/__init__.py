"""bsviz — Bézier curves, B-splines, NURBS and B-spline surfaces, taught by figures.

The mathematics (this package above ``bsviz.render``) imports numpy, and scipy for
LAPACK's banded solvers and sparse products, only (imported on first use).
"""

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
    "de_casteljau",
    "interpolate",
    "periodic_curve",
    "periodic_modified_bezier_elements",
    "sample_parameters",
    "spline_approximation",
    "subdivide",
]
