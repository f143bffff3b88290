"""bsviz — Bézier curves, B-splines, NURBS and B-spline surfaces, taught by figures.

The mathematics (this package above ``bsviz.render``) imports numpy only.
"""

from bsviz.basis import basis_functions, basis_nonzero, basis_table
from bsviz.bezier import bernstein
from bsviz.casteljau import bezier_curve, de_casteljau, subdivide
from bsviz.curve import BSplineCurve
from bsviz.errors import BsvizError
from bsviz.fit import approximate, interpolate, sample_parameters, spline_approximation
from bsviz.periodic import periodic_curve, periodic_modified_bezier_elements
from bsviz.surface import BSplineSurface, BSplineVolume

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
