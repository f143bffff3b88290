"""Figures as data: what a lesson returns, before any pixel exists.

The public face of this layer for lessons: the description types (:mod:`.description`), the
:func:`figure` decorator and the lesson's input files (:mod:`.recipe`), label placement
(:mod:`.layout`), the construction sketch (:mod:`.sketch`), the curve and surface scene builders
(:mod:`.curves`, :mod:`.surfaces`), the view_bspline input schema (:mod:`.config`) and the visual
language (:mod:`.style`). Nothing here draws: :mod:`bsviz.render` turns these into pixels.
"""

from importlib import import_module

#: The public names and the module each comes from, imported on first use: importing one of
#: this package's modules (``bsviz.figures.style`` for ``--theme``) loads no numpy.
_PUBLIC = {
    **dict.fromkeys(
        (
            "Animation", "Diagram", "FigureSpec", "Graph", "Label", "Link", "Markers", "Node",
            "Panel", "Panels", "Polyline", "Scene", "Series", "Source", "Surface", "Table",
            "View2D", "View3D", "Walk",
        ),
        "description",
    ),
    **dict.fromkeys(("data_dir", "data_path", "figure", "load_json"), "recipe"),
}  # fmt: skip


def __getattr__(name: str):
    if name not in _PUBLIC:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(import_module(f"{__name__}.{_PUBLIC[name]}"), name)
    globals()[name] = value
    return value


__all__ = [
    "Animation",
    "Diagram",
    "FigureSpec",
    "Graph",
    "Label",
    "Link",
    "Markers",
    "Node",
    "Panel",
    "Panels",
    "Polyline",
    "Scene",
    "Series",
    "Source",
    "Surface",
    "Table",
    "View2D",
    "View3D",
    "Walk",
    "data_dir",
    "data_path",
    "figure",
    "load_json",
]
