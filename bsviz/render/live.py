"""``bsviz show``: a figure's scene in a window whose control points can be dragged.

The curve, its polygon and its knot markers follow the dragged point live. The update itself,
:meth:`LiveScene.move`, needs no window, so tests drive it offscreen.
"""

from __future__ import annotations

import numpy as np

from bsviz.display import has_display
from bsviz.errors import BsvizError
from bsviz.figures import style
from bsviz.figures.curves import moved_control_point
from bsviz.figures.description import Scene, View2D
from bsviz.geometry.curve import BSplineCurve


class LiveScene:
    """A plane scene drawn into a plotter, redrawn whenever a control point moves."""

    def __init__(self, scene: Scene, plotter):
        if not isinstance(scene.view, View2D) or scene.editable is None:
            raise BsvizError(
                "this figure has no movable control points; 'bsviz show' works on "
                "curve figures such as hovey-2.2"
            )
        self.scene = scene
        self.plotter = plotter
        self._actors: list = []
        self.draw()

    @property
    def curve(self) -> BSplineCurve:
        """The curve being edited, as it is now."""
        return self.scene.editable.curve

    def curve_points(self) -> np.ndarray:
        """The drawn curve's points (what a viewer sees move)."""
        (line,) = self.scene.of_role("curve")
        return np.asarray(line.points)

    def draw(self) -> None:
        """Draw the scene into the plotter, remembering the actors it added."""
        from bsviz.render.scene import draw_scene

        before = set(self.plotter.renderer.actors)
        draw_scene(self.scene, self.plotter)
        self._actors = [a for a in self.plotter.renderer.actors if a not in before]

    def move(self, index: int, point) -> None:
        """Move control point ``index`` to ``point`` and redraw curve, polygon and knots."""
        self.scene = moved_control_point(self.scene, index, point)
        for name in self._actors:
            self.plotter.remove_actor(name, render=False)
        self.draw()

    def add_handles(self) -> None:
        """A draggable sphere on every control point (needs an interactive window)."""
        P = np.asarray(self.curve.control_points, dtype=float)
        view = self.scene.view
        radius = 0.012 * max(view.xlim[1] - view.xlim[0], view.ylim[1] - view.ylim[0])
        centers = [(float(x), float(y), 2.0) for x, y in P[:, :2]]

        def dragged(point, index):
            self.move(int(index), point[:2])

        self.plotter.add_sphere_widget(
            dragged,
            center=centers,
            radius=radius,
            color=style.CONTROL,
            interaction_event="always",
            test_callback=False,
        )


def show(scene: Scene) -> None:
    """Open ``scene`` in a window with draggable control points, at the current ``--scale``
    (the window is the figure's PNG size × k; plane scenes draw lines and text × k)."""
    if not has_display():
        raise BsvizError(
            "'bsviz show' needs a display and none is set (no DISPLAY); "
            "use 'bsviz build ID' to write the figure as a PNG"
        )
    import pyvista as pv

    from bsviz.render.scene import live_window_size, make_plotter

    pv.OFF_SCREEN = False
    plotter = make_plotter(live_window_size(scene), off_screen=False)
    live = LiveScene(scene, plotter)
    live.add_handles()
    plotter.show(title="bsviz show")
