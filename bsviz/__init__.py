"""bsviz — Bézier curves, B-splines, NURBS and B-spline surfaces, taught by figures.

The mathematics (this package above ``bsviz.render``) imports numpy only.
"""

from bsviz.basis import basis_functions, basis_table
from bsviz.bezier import bernstein
from bsviz.errors import BsvizError

__version__ = "0.1.0"

__all__ = ["BsvizError", "basis_functions", "basis_table", "bernstein", "__version__"]
