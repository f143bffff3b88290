"""Figures as data: what a lesson returns, before any pixel exists.

The public face of this layer for lessons: the description types (:mod:`.description`), the
:func:`figure` decorator and the lesson's input files (:mod:`.recipe`), label placement
(:mod:`.layout`), the construction sketch (:mod:`.sketch`), the curve and surface scene builders
(:mod:`.curves`, :mod:`.surfaces`), the view_bspline input schema (:mod:`.config`) and the visual
language (:mod:`.style`). Nothing here draws: :mod:`bsviz.render` turns these into pixels.
"""

from bsviz.figures.description import (
    Animation,
    Diagram,
    FigureSpec,
    Graph,
    Label,
    Link,
    Markers,
    Node,
    Panel,
    Panels,
    Polyline,
    Scene,
    Series,
    Source,
    Surface,
    Table,
    View2D,
    View3D,
    Walk,
)
from bsviz.figures.recipe import data_dir, data_path, figure, load_json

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
