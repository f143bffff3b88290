"""bsviz — Bézier curves, B-splines, NURBS and B-spline surfaces, taught by figures.

The mathematics (this package above ``bsviz.render``) imports numpy, and scipy for LAPACK's
banded solvers and sparse products (imported on first use). ``bsviz.figure(id)``,
``bsviz.render(description, path)`` and ``bsviz.curve_scene(curve)`` come from :mod:`bsviz.api`,
loaded on first use, so that ``import bsviz`` draws in nothing. The mathematics' names
(``bsviz.BSplineCurve``, ...) load on first use too: ``bsviz build`` of nothing changed
(:mod:`bsviz.app.cache`) starts without numpy.
"""

import sys
from importlib import import_module

from bsviz.errors import BsvizError

#: The public names of bsviz.geometry and the module each comes from (imported on first use).
GEOMETRY = {
    "basis_functions": "basis",
    "basis_nonzero": "basis",
    "basis_table": "basis",
    "bernstein": "bezier",
    "bezier_curve": "casteljau",
    "de_casteljau": "casteljau",
    "subdivide": "casteljau",
    "BSplineCurve": "curve",
    "approximate": "fit",
    "interpolate": "fit",
    "sample_parameters": "fit",
    "spline_approximation": "fit",
    "periodic_curve": "periodic",
    "periodic_modified_bezier_elements": "periodic",
    "BSplineSurface": "surface",
    "BSplineVolume": "surface",
}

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
    """``bsviz.figure``, ``bsviz.render``, ``bsviz.curve_scene`` and the mathematics' names,
    imported on first use.

    ``bsviz.render`` is the subpackage :mod:`bsviz.render`, which is callable: once imported it is
    an attribute of this package and this function is no longer asked for it.
    """
    if name in GEOMETRY:
        value = getattr(import_module(f"bsviz.geometry.{GEOMETRY[name]}"), name)
        globals()[name] = value  # asked once
        return value
    if name in FACADE:
        import bsviz.api

        return sys.modules["bsviz.render"] if name == "render" else getattr(bsviz.api, name)
    raise AttributeError(f"module 'bsviz' has no attribute {name!r}")


def __dir__() -> list[str]:
    """The module's names, those loaded on first use included."""
    return sorted(set(globals()) | set(__all__))
