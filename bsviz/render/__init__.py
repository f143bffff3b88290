"""Turning figure descriptions into pixels: the only part of bsviz that imports drawing code.

:func:`render_png` draws one description as PNG; :func:`render_file` writes it in the format a
path's suffix (or ``format``) names: ``png``, ``svg`` or ``pdf`` (:mod:`bsviz.render.vector`).
Called, the package itself is the public ``bsviz.render(description, path, format=None)``
(:class:`RenderPackage`). Importing it registers the PNG renderer that shows descriptions inline
in Jupyter (:mod:`bsviz.figures.display`); the drawing libraries themselves load on first use.
"""

from __future__ import annotations

import sys
import types
from pathlib import Path

from bsviz.errors import BsvizError
from bsviz.figures.description import Animation, Diagram, Graph, Panels, Scene, Table
from bsviz.figures.display import set_png_renderer

FORMATS = ("png", "svg", "pdf")


def render_png(content, path: str | Path) -> None:
    """Render one figure description into the PNG file ``path``, in the current theme and scale
    (:func:`bsviz.figures.style.look`)."""
    from bsviz.figures.theming import themed_content

    content = themed_content(content)
    if isinstance(content, Graph):
        from bsviz.render.graphs import render_graph

        render_graph(content, path)
    elif isinstance(content, Diagram):
        from bsviz.render.diagrams import render_diagram

        render_diagram(content, path)
    elif isinstance(content, Scene):
        from bsviz.render.scene import render_scene

        render_scene(content, path)
    elif isinstance(content, Panels):
        from bsviz.render.scene import render_panels

        render_panels(content, path)
    elif isinstance(content, Table):
        from bsviz.render.tables import render_table

        render_table(content, path)
    elif isinstance(content, Animation):
        from bsviz.render.animate import render_sheet

        render_sheet(content, path)
    else:
        raise TypeError(f"no renderer for {type(content).__name__}")


def write_extras(content, png_path: str | Path, extras=()) -> None:
    """Files beside a figure's PNG: an animation's GIF (and its MP4 with ``"movie"`` in
    ``extras``); a 3-D scene's interactive page with ``"html"``; the figure as SVG and PDF with
    ``"svg"`` and ``"pdf"`` (``bsviz build --format``)."""
    from bsviz.figures.theming import themed_content

    content = themed_content(content)
    vector = [fmt for fmt in ("svg", "pdf") if fmt in extras]
    if vector:
        from bsviz.render.vector import sharing_sheet

        with sharing_sheet(content):  # one drawing of the scenes for both formats
            for fmt in vector:
                render_file(content, Path(png_path).with_suffix(f".{fmt}"), fmt)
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


def output_format(path: str | Path, format: str | None = None) -> str:
    """The format to write ``path`` in: ``format`` if given, else the path's suffix."""
    name = (format or Path(path).suffix.lstrip(".")).lower()
    if not name:
        raise BsvizError(
            f"{path}: cannot tell the format; end the name in .png, .svg or .pdf or pass format="
        )
    if name not in FORMATS:
        raise BsvizError(f"unknown format {name!r}: choose one of {', '.join(FORMATS)}")
    return name


def render_file(content, path: str | Path, format: str | None = None) -> Path:
    """Write ``content`` to ``path`` in ``format`` (default: from the suffix), atomically; a path
    without a suffix gets the format's. Returns the path written."""
    from bsviz.files import write_atomically

    path = Path(path)
    name = output_format(path, format)
    if not path.suffix:
        path = path.with_suffix(f".{name}")
    elif path.suffix.lower() != f".{name}":
        raise BsvizError(f"{path}: a {name} file must end in .{name}; rename it")
    if not path.parent.is_dir():
        raise BsvizError(f"{path}: folder {path.parent} does not exist; create it first")
    from bsviz.figures.theming import themed_content

    content = themed_content(content)  # the SVG/PDF writer reads the description's colours
    if name == "png":
        draw = render_png
    else:
        from bsviz.render.vector import render_vector

        def draw(content, tmp):
            render_vector(content, tmp, name)

    try:
        write_atomically(path, lambda tmp: draw(content, tmp))
    except PermissionError:
        raise BsvizError(f"{path}: cannot write there; choose another path") from None
    return path


def png_bytes(content) -> bytes:
    """``content`` drawn as PNG, in memory (Jupyter's ``_repr_png_``)."""
    import tempfile

    with tempfile.TemporaryDirectory(prefix="bsviz-") as folder:
        path = Path(folder) / "figure.png"
        render_png(content, path)
        return path.read_bytes()


set_png_renderer(png_bytes)


class RenderPackage(types.ModuleType):
    """``bsviz.render`` is both this package and the public call ``bsviz.render(description,
    path, format=None)``: the import system binds the subpackage to the name ``render`` of
    ``bsviz``, so the package is made callable instead of fighting over the name."""

    def __call__(self, description, path: str | Path, format: str | None = None) -> Path:
        """Write ``description`` to ``path`` as png, svg or pdf (see :func:`render_file`)."""
        return render_file(description, path, format)


sys.modules[__name__].__class__ = RenderPackage
