"""Walkthroughs of the figures that show a process, declared by figure id (``bsviz walk ID``).

A walk function takes the figure's :class:`~bsviz.figures.description.FigureSpec` (so it can
start from the figure's own content, ``spec.make()``) and returns a
:class:`~bsviz.figures.description.Walk`. It is registered with :func:`walk_for`; the figure
finds it through :func:`registered`, so lessons need no change. Every number a narration states
is computed (:mod:`bsviz.geometry`), never typed.

:func:`visible_texts` lists what a step's description shows, so tests can check that no step
shows a result before the step that computes it.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from fractions import Fraction

from bsviz.figures.description import (
    Diagram,
    FigureSpec,
    Graph,
    Label,
    Panels,
    Scene,
    Table,
    Walk,
)

__all__ = [
    "faint_color",
    "fraction_text",
    "layered_frame",
    "registered",
    "scene_frames",
    "visible_texts",
    "walk_for",
]

_WALKS: dict[str, Callable[[FigureSpec], Walk]] = {}
_MODULES = (
    "recursion",
    "recovery",
    "curves",
    "approximation",
    "morphs",
    "casteljau",
    "elevation",
    "sederberg",
    "extraction",
)
_loaded = False


#: A no-break space: the title wrapper (``app.walk.wrap_narration``) breaks at ASCII spaces only.
NB = "\u00a0"


def held(text: str) -> str:
    """``text`` with no-break spaces: a phrase or formula a frame title never breaks inside
    (« à t = 2/5 | de leur segment » read as two, « over | [0, 0.2] »)."""
    return text.replace(" ", NB)


def walk_for(*ids: str):
    """Register the decorated ``fn(spec) -> Walk`` as the walk of the figures ``ids``."""

    def mark(fn):
        for figure_id in ids:
            _WALKS[figure_id] = fn
        return fn

    return mark


def registered(figure_id: str) -> Callable[[FigureSpec], Walk] | None:
    """The walk function registered for ``figure_id``, or None."""
    global _loaded
    if not _loaded:
        _loaded = True
        for name in _MODULES:
            importlib.import_module(f"{__name__}.{name}")
    return _WALKS.get(figure_id)


def fraction_text(x, limit: int = 1000) -> str:
    """``x`` as the documents write it: ``5/17``, ``3``, ``-1/2`` (exact for small rationals)."""
    f = x if isinstance(x, Fraction) else Fraction(float(x)).limit_denominator(limit)
    return str(f)


def visible_texts(content) -> list[str]:
    """Every text a frame's description shows: labels, titles, cells, legend entries."""
    out: list[str] = []
    if isinstance(content, Scene):
        out += [layer.text for layer in content.layers if isinstance(layer, Label)]
        out += [layer.label for layer in content.layers if getattr(layer, "label", None)]
        out += [content.title] if content.title else []
    elif isinstance(content, Panels):
        for scene in content.scenes:
            out += visible_texts(scene)
    elif isinstance(content, Diagram):
        out += [n.text for n in content.nodes if n.emphasis != "hidden"]
        out += [lk.label for lk in content.links if lk.label and lk.emphasis != "hidden"]
        out += [content.title] if content.title else []
    elif isinstance(content, Graph):
        for panel in content.panels:
            out += [s.label for s in panel.series if s.label]
            out += [panel.title] if panel.title else []
        out += [content.title] if content.title else []
    elif isinstance(content, Table):
        out += list(content.header) + [c for row in content.rows for c in row]
        out += [content.title] if content.title else []
    return out


FAINT_TEXT = "#b8b8b8"  # labels of earlier steps (a label has no opacity)
FAINT = 0.25  # opacity of the lines and markers of earlier steps
LABEL_KEEP = 0.2  # a faint label keeps ``faint + LABEL_KEEP`` of its colour (text needs more)


def layered_frame(scene: Scene, step_of: list[int], s: int, faint: float = FAINT) -> Scene:
    """Step ``s`` (1-based) of a layered walk: ``step_of[k]`` is the step of layer k.

    Layers of later steps are left out; those of earlier steps are faint (lines and markers at
    opacity ``faint``, labels mixed with white keeping ``faint + LABEL_KEEP`` of their colour);
    those of step s are highlighted (lines 1.7 × wider, markers 1.3 × larger); step 0 is the
    background, drawn as it is. The rule of ``bsviz walk`` for sketches and of the framed walks'
    scene steps alike.
    """
    import copy

    from bsviz.figures.description import Markers, Polyline

    layers = []
    for layer, k in zip(scene.layers, step_of, strict=True):
        if k > s:
            continue
        layer = copy.copy(layer)
        if 0 < k < s:
            if isinstance(layer, Polyline | Markers):
                layer.opacity = faint
            elif isinstance(layer, Label):
                layer.color = faint_color(layer.color, keep=faint + LABEL_KEEP)
        elif k == s:
            if isinstance(layer, Polyline):
                layer.width *= 1.7
            elif isinstance(layer, Markers):
                layer.size *= 1.3
        layers.append(layer)
    frame = copy.copy(scene)
    frame.layers, frame.legend = layers, False
    return frame


def scene_frames(scene: Scene, step_of: list[int], count: int, faint: float = FAINT) -> list[Scene]:
    """The ``count`` frames of a layered walk (:func:`layered_frame` of each step), so a framed
    walk can mix scene steps with tables or graphs."""
    return [layered_frame(scene, step_of, s, faint) for s in range(1, count + 1)]


_NAMED = {"black": "#000000", "navy": "#000080", "red": "#ff0000", "orange": "#ffa500",
          "darkcyan": "#008b8b", "white": "#ffffff"}  # fmt: skip


def faint_color(color: str, keep: float = 0.3) -> str:
    """``color`` (``#rrggbb`` or one of the few names the figures use) mixed with white; in the
    dark theme its dark counterpart mixed with the dark background (:func:`style.final`)."""
    from bsviz.figures import style

    if style.THEME != "light":
        return style.final(style.mix(style.themed(color), style.BACKGROUND, keep))
    hexa = _NAMED.get(color, color)
    if not (isinstance(hexa, str) and hexa.startswith("#") and len(hexa) == 7):
        return FAINT_TEXT
    rgb = [int(hexa[k : k + 2], 16) for k in (1, 3, 5)]
    return "#" + "".join(f"{round(255 - keep * (255 - c)):02x}" for c in rgb)


def graph_frames(graph: Graph, step_of: list[int], count: int) -> list[Graph]:
    """Frames of a graph walk: ``step_of[k]`` is the step of the k-th series (panels in order);
    series of earlier steps faint, the new ones wider, later ones absent."""
    import copy

    frames = []
    for s in range(1, count + 1):
        g = copy.copy(graph)
        g.panels, k = [], 0
        for panel in graph.panels:
            p = copy.copy(panel)
            p.series = []
            for series in panel.series:
                v = step_of[k]
                k += 1
                if v > s:
                    continue
                series = copy.copy(series)
                if 0 < v < s:
                    from bsviz.figures.style import CURVE, basis_color

                    base = series.color or (
                        basis_color(series.index) if series.index is not None else CURVE
                    )
                    series.color = faint_color(base)
                    series.label = None
                elif v == s:
                    series.linewidth = (series.linewidth or 2.0) * 1.6
                p.series.append(series)
            g.panels.append(p)
        frames.append(g)
    return frames
