"""Building plane scenes with labels that stay clear of everything else (no drawing imports).

A :class:`Sketch` collects polylines, markers and labels in data coordinates, optionally grouped
into numbered construction steps, and places every label once at the end with
:func:`bsviz.figures.placement.prepare_scene` (the exact data-to-pixel map of the 2-D renderer,
equal scales), which also cuts the canvas to what is drawn. ``scene()`` returns the
:class:`~bsviz.figures.description.Scene`, ``walk()`` the same scene as a
:class:`~bsviz.figures.description.Walk` for ``bsviz walk``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bsviz.figures.description import Label, Markers, Polyline, Scene, View2D, Walk
from bsviz.figures.layout import Frame2D, text_size
from bsviz.figures.placement import prepare_scene
from bsviz.figures.style import CONTROL, CURVE, TEXT  # constants only; no drawing code


def pixel_map(view: View2D, size, title: bool):
    """(to_px, scale, plot rectangle) of a plane view: the renderer's own :class:`Frame2D`."""
    frame = Frame2D.fit(view, size, title)
    W, H = size
    left, right, bottom, top = Frame2D.margins(view, title)

    def to_px(p):
        p = np.asarray(p, dtype=float)[..., :2]
        return np.stack(frame.to_px(p[..., 0], p[..., 1]), axis=-1)

    x0, y0 = to_px([view.xlim[0], view.ylim[0]])
    x1, y1 = to_px([view.xlim[1], view.ylim[1]])
    if not view.axes:
        x0, y0, x1, y1 = 4, 4, W - 4, H - 4 - (top - bottom)
    return to_px, frame.scale, (float(x0), float(y0), float(x1), float(y1))


def text_box(text: str, size: float) -> tuple[float, float]:
    """Pixel width and height of ``text`` at font ``size`` (:func:`layout.text_size`)."""
    return text_size(text, size)


def fit_height(view: View2D, width: int, title: bool) -> int:
    """The window height at which ``view`` fills a window ``width`` pixels wide."""
    left, right, bottom, top = Frame2D.margins(view, title)
    pw = width - left - right
    ph = pw * (view.ylim[1] - view.ylim[0]) / (view.xlim[1] - view.xlim[0])
    return int(round(ph + top + bottom))


@dataclass
class _Pending:
    position: np.ndarray
    text: str
    color: str
    size: int
    prefer: np.ndarray | None
    step: int
    role: str
    distance: float
    circled: bool = False


class Sketch:
    """A plane scene under construction; see the module docstring."""

    def __init__(self, view: View2D, size=(1000, 800), title: str | None = None):
        if size[1] is None:  # height from the view's aspect: no empty bands
            size = (size[0], fit_height(view, size[0], bool(title)))
        self.view, self.size, self.title = view, tuple(size), title
        self.layers: list = []
        self.step_of: list[int] = []
        self.narration: list[str] = []
        self.titles: list[str | None] = []  # a step's short frame title, None: its narration
        self.pending: list[_Pending] = []
        self.step = 0
        self.legend = False
        self.title_size: float | None = None  # the walk frames' title size (Walk.title_size)

    # -- steps ---------------------------------------------------------------------------------
    def begin_step(self, text: str, title: str | None = None) -> int:
        """Start a new construction step narrated by ``text``; later layers belong to it.
        ``title`` heads the step's walk frame instead of ``text`` (:attr:`Walk.titles`)."""
        self.narration.append(text)
        self.titles.append(title)
        self.step = len(self.narration)
        return self.step

    def add(self, layer):
        """Append ``layer`` to the scene, as part of the current step."""
        self.layers.append(layer)
        self.step_of.append(self.step)
        return layer

    # -- geometry ------------------------------------------------------------------------------
    def curve(self, points, color=CURVE, width=3.0, role="curve", label=None, closed=False):
        """The curve through ``points`` (navy, solid)."""
        return self.add(
            Polyline(np.asarray(points, float), color, width, False, closed, role, label)
        )

    def polygon(
        self,
        points,
        color=CONTROL,
        closed=False,
        dashed=True,
        role="control_polygon",
        markers=True,
        width=2.0,
        label=None,
        size=14.0,
    ):
        """A control polygon (red, dashed) and, with ``markers``, its points as hollow circles."""
        P = np.asarray(points, dtype=float)
        self.add(Polyline(P, color, width, dashed, closed, role, label))
        if markers:
            self.add(Markers(P, color, size, True, "control_points"))

    def points(self, points, color, size=12.0, hollow=False, role="construction"):
        """Construction points (filled, or ``hollow`` circles)."""
        return self.add(
            Markers(np.atleast_2d(np.asarray(points, float)), color, size, hollow, role)
        )

    def segment(self, a, b, color, width=1.5, dashed=False, role="construction_line"):
        """The segment from ``a`` to ``b``."""
        pts = np.array([np.asarray(a, float)[:2], np.asarray(b, float)[:2]])
        return self.add(Polyline(pts, color, width, dashed, False, role))

    def label(
        self,
        position,
        text,
        color=TEXT,
        size=16,
        prefer=None,
        role="label",
        distance=10.0,
        circled=False,
    ):
        """A label for ``position``, placed later clear of everything; ``prefer`` a direction,
        ``circled`` a ring around it (Hovey's element numbers, Fig. 2.6)."""
        pref = None if prefer is None else np.asarray(prefer, dtype=float)[:2]
        self.pending.append(
            _Pending(
                np.asarray(position, float)[:2],
                str(text),
                color,
                size,
                pref,
                self.step,
                role,
                distance,
                circled,
            )
        )

    def labels_outward(self, points, texts, color=TEXT, size=16, center=None, role="label"):
        """One label per point, each pushed away from ``center`` (default: the centroid)."""
        P = np.asarray(points, dtype=float)[:, :2]
        c = P.mean(axis=0) if center is None else np.asarray(center, dtype=float)[:2]
        for p, t in zip(P, texts, strict=True):
            self.label(p, t, color, size, prefer=p - c, role=role)

    # -- output --------------------------------------------------------------------------------
    def _scene_and_steps(self) -> tuple[Scene, list[int]]:
        """The finished scene with its pending labels placed (:func:`prepare_scene`), and the
        step of every layer (leaders take their label's step)."""
        layers, steps = list(self.layers), list(self.step_of)
        for p in self.pending:
            direction = (0.0, 1.0) if p.prefer is None or not np.any(p.prefer) else p.prefer
            layers.append(
                Label(
                    p.position,
                    p.text,
                    p.color,
                    p.size,
                    role=p.role,
                    direction=tuple(map(float, direction)),
                    distance=p.distance,
                    circled=p.circled,
                )
            )
            steps.append(p.step)
        scene = Scene(layers, self.view, self.size, self.title, self.legend)
        return prepare_scene(scene, steps)

    def scene(self) -> Scene:
        """The finished scene: every pending label placed once, canvas fitted to the content."""
        return self._scene_and_steps()[0]

    def walk(self) -> Walk:
        """The construction step by step: the scene and, per layer, the step that draws it."""
        scene, steps = self._scene_and_steps()
        titles = None
        if any(t is not None for t in self.titles):
            titles = [
                n if t is None else t for n, t in zip(self.narration, self.titles, strict=True)
            ]
        return Walk(scene, steps, list(self.narration), titles=titles, title_size=self.title_size)
