"""Turning figure descriptions into pixels: the only part of bsviz that imports drawing code."""

from __future__ import annotations

from pathlib import Path

from bsviz.figures.description import Animation, Diagram, Graph, Panels, Scene, Table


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
    elif isinstance(content, Table):
        from bsviz.render.graphs import render_table

        render_table(content, path)
    elif isinstance(content, Animation):
        from bsviz.render.animate import render_sheet

        render_sheet(content, path)
    else:
        raise TypeError(f"no renderer for {type(content).__name__}")


def write_extras(content, png_path: str | Path, extras=()) -> None:
    """Files beside a figure's PNG: an animation's GIF (and its MP4 with ``"movie"`` in
    ``extras``); a 3-D scene's interactive page with ``"html"``."""
    if isinstance(content, Animation):
        from bsviz.render.animate import write_animation_files

        write_animation_files(content, png_path, movie="movie" in extras)
    if "html" in extras:
        from bsviz.render.html3d import has_page, write_page

        if has_page(content):
            write_page(content, Path(png_path).with_suffix(".html"))


def check_movie_support() -> None:
    """Raise a one-line :class:`BsvizError` when MP4 writing (imageio-ffmpeg) is missing."""
    import importlib.util

    from bsviz.errors import BsvizError

    if importlib.util.find_spec("imageio_ffmpeg") is None:
        raise BsvizError("--movie needs imageio-ffmpeg: pip install 'bsviz[movie]'")
