"""Interactive 3-D pages: a surface figure as a self-contained ``out/<id>.html``.

The page is vtk.js with the scene's meshes embedded (trame-pyvista's exporter): it opens from
file://, needs no network, and rotates with the mouse or a finger. Extra ``html`` installs it.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

from bsviz.errors import BsvizError
from bsviz.figures.description import Scene, View3D


def check_html_support() -> None:
    """Raise a one-line error when the exporter (trame-pyvista) is missing."""
    if importlib.util.find_spec("trame_pyvista") is None:
        raise BsvizError("--html needs trame-pyvista: pip install 'bsviz[html]'")


def has_page(content) -> bool:
    """Whether a figure gets an interactive page: the 3-D scenes."""
    return isinstance(content, Scene) and isinstance(content.view, View3D)


def write_page(content: Scene, path: Path) -> None:
    """Write the interactive page of a 3-D scene to ``path``, atomically."""
    from bsviz.files import write_atomically
    from bsviz.render.scene import draw_scene, make_plotter

    check_html_support()
    plotter = make_plotter(content.size)
    try:
        draw_scene(content, plotter)
        write_atomically(Path(path), lambda tmp: plotter.trame.export_html(tmp))
    finally:
        plotter.close()
