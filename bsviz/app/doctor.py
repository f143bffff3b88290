"""``bsviz doctor``: what this machine renders with, and whether it works.

Reports the OpenGL window class VTK picks (EGL, OSMesa or X), the versions of vtk, pyvista,
matplotlib and numpy, whether a display exists, and the result of a small test render, with a fix
when rendering fails.
"""

from __future__ import annotations

import os
import platform
from importlib import metadata

from bsviz.display import display_name, offscreen_without_display


def _version(name: str) -> str:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "not installed"


def checks() -> list[tuple[str, str, bool]]:
    """(what, finding, ok) rows; the last is a test render."""
    offscreen_without_display()
    rows = [("python", platform.python_version(), True)]
    for name in ("numpy", "vtk", "pyvista", "matplotlib", "typer", "rich"):
        v = _version(name)
        rows.append((name, v, v != "not installed"))
    display = display_name()
    rows.append(("display", display or "none (offscreen only; 'bsviz show' needs one)", True))
    rows.append(
        ("VTK_DEFAULT_OPENGL_WINDOW", os.environ.get("VTK_DEFAULT_OPENGL_WINDOW", ""), True)
    )
    try:
        import numpy as np

        from bsviz.figures import style
        from bsviz.figures.description import Polyline, Scene, View2D
        from bsviz.render.scene import draw_scene, make_plotter

        scene = Scene(
            [Polyline(np.array([[0.0, 0.0], [1.0, 1.0]]), color=style.CURVE, width=6)],
            View2D((0, 1), (0, 1), axes=False),
            size=(64, 64),
        )
        plotter = make_plotter(scene.size)
        try:
            window = plotter.render_window.GetClassName()
            draw_scene(scene, plotter)
            image = plotter.screenshot(return_img=True)
        finally:
            plotter.close()
        drawn = int((image.sum(axis=2) < 600).sum())
        rows.append(("OpenGL window", window, True))
        ok = drawn > 0
        rows.append(
            (
                "test render",
                f"{drawn} dark pixels of {image.shape[0] * image.shape[1]}"
                if ok
                else "blank image: the line was not drawn",
                ok,
            )
        )
    except Exception as exc:  # report, never crash: this command is for broken machines
        rows.append(("test render", f"failed: {type(exc).__name__}: {exc}".splitlines()[0], False))
    return rows


FIX = (
    "rendering failed: install Mesa's EGL (Debian: apt-get install libegl1 libegl-mesa0 "
    "libgl1-mesa-dri) or OSMesa (VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow)"
)
