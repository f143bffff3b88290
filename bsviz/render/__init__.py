"""Turning figure descriptions into pixels: the only part of bsviz that imports drawing code."""

from __future__ import annotations

from pathlib import Path

from bsviz.figure import Diagram, Graph, Panels, Scene


def render_png(content, path: str | Path) -> None:
    """Render one figure description into the PNG file ``path``."""
    if isinstance(content, Graph):
        from bsviz.render.graphs import render_graph

        render_graph(content, path)
    elif isinstance(content, Diagram):
        from bsviz.render.graphs import render_diagram

        render_diagram(content, path)
    elif isinstance(content, Scene):
        from bsviz.render.scene import render_scene

        render_scene(content, path)
    elif isinstance(content, Panels):
        from bsviz.render.scene import render_panels

        render_panels(content, path)
    else:
        raise TypeError(f"no renderer for {type(content).__name__}")
