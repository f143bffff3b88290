"""3-D scenes for SVG and PDF: the PNG's geometry as one raster, every text kept as text.

A 3-D scene is drawn exactly as for its PNG (:mod:`bsviz.render.scene3d`, the process's shared
plotter, SSAA); then every visible VTK text actor (title, axis names, tick labels, point labels:
all of them are :func:`~bsviz.render.primitives.screen_text` actors) is read back — text,
display position, font size, colour, justification, orientation — and hidden, and the scene is
rendered once: that image is the PNG without its texts. The writer (:mod:`bsviz.render.vector`)
embeds the image and sets each text as text at its pixel. This replaces VTK's GL2PS exporter,
whose OpenGL2 back end also gave the geometry as one raster but cost one more full render
through a plotter of its own per scene (≈6 s a figure against ≈0.5 s).

Animation frames of 3-D scenes follow :func:`bsviz.render.scene3d.frame_images_3d`: the
furniture (camera, axes, their texts) is drawn once per run of frames that share it, each frame
replaces only the layers, so the texts sit where they sit in the PNG's flip-book.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from bsviz.figures.description import Scene


@dataclass
class ScreenText:
    """One text of a 3-D scene, at its display pixel (y up) with VTK's justification."""

    x: float
    y: float
    text: str
    size: float  # VTK font size (PyVista's font_size × 2)
    color: str
    halign: str = "center"  # left, center, right
    valign: str = "center"  # bottom, center, top
    angle: float = 0.0  # degrees, counter-clockwise
    opacity: float = 1.0
    line_spacing: float = 1.1


@dataclass
class Graphic:
    """A 3-D scene for a vector page: its size in pixels, the raster of its geometry (the PNG
    without texts), its texts."""

    width: int
    height: int
    image: np.ndarray | None = None  # (h, w, 3) uint8
    texts: list[ScreenText] = field(default_factory=list)


def take_texts(plotter) -> list[ScreenText]:
    """Every visible text actor of ``plotter``, read back and then hidden."""
    from matplotlib.colors import to_hex
    from vtkmodules.vtkRenderingCore import vtkTextActor

    out = []
    props = plotter.renderer.GetViewProps()
    props.InitTraversal()
    for _ in range(props.GetNumberOfItems()):
        actor = props.GetNextProp()
        if not isinstance(actor, vtkTextActor) or not actor.GetVisibility():
            continue
        prop = actor.GetTextProperty()
        text = actor.GetInput() or ""
        if text.strip():
            x, y = actor.GetPosition()
            out.append(
                ScreenText(
                    x=float(x),
                    y=float(y),
                    text=text,
                    size=float(prop.GetFontSize()),
                    color=to_hex(prop.GetColor()),
                    halign={"Left": "left", "Right": "right"}.get(
                        prop.GetJustificationAsString(), "center"
                    ),
                    valign={"Bottom": "bottom", "Top": "top"}.get(
                        prop.GetVerticalJustificationAsString(), "center"
                    ),
                    angle=float(prop.GetOrientation()),
                    opacity=float(prop.GetOpacity()),
                    line_spacing=float(prop.GetLineSpacing()),
                )
            )
        actor.VisibilityOff()
    return out


def scene_graphic(scene: Scene) -> Graphic:
    """A 3-D scene drawn as for its PNG, its texts taken out (:func:`take_texts`)."""
    from bsviz.render.primitives import shared_plotter, snapshot
    from bsviz.render.scene import draw_scene
    from bsviz.render.scene3d import fitted_scene

    scene = fitted_scene(scene)  # the PNG's canvas (scene_image)
    plotter = shared_plotter(scene.size)
    draw_scene(scene, plotter)
    texts = take_texts(plotter)
    image = snapshot(plotter)
    return Graphic(image.shape[1], image.shape[0], image, texts)


def frame_graphics(scenes: list[Scene], wanted) -> dict[int, Graphic]:
    """The graphics of the frames ``wanted`` (indices into ``scenes``) of a 3-D animation, drawn
    as :func:`bsviz.render.scene3d.frame_images_3d` draws its frames."""
    from bsviz.render.primitives import shared_plotter, snapshot
    from bsviz.render.scene3d import (
        draw_furniture_3d,
        draw_layers_3d,
        furniture_runs,
        marker_obstacles,
    )

    wanted = set(wanted)
    out: dict[int, Graphic] = {}
    for run in furniture_runs(scenes):
        if not wanted.intersection(run):
            continue
        group = [scenes[k] for k in run]
        plotter = shared_plotter(group[0].size)
        frame = draw_furniture_3d(group[0], plotter, marker_obstacles(group))
        furniture = take_texts(plotter)
        actors: list[str] = []
        for k in run:
            if k not in wanted:
                continue
            plotter.suppress_rendering = True
            plotter.remove_actor(actors, render=False)
            actors = draw_layers_3d(scenes[k], plotter, frame)
            texts = furniture + take_texts(plotter)
            image = snapshot(plotter)
            out[k] = Graphic(image.shape[1], image.shape[0], image, texts)
    return out
