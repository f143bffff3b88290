"""Building plane scenes with labels that stay clear of everything else (no drawing imports).

A :class:`Sketch` collects polylines, markers and labels in data coordinates, optionally grouped
into numbered construction steps, and places every label at the end with
:func:`bsviz.figures.layout.place_labels`, using the exact data-to-pixel map of the 2-D renderer
(fixed
margins, equal scales). ``scene()`` returns the :class:`~bsviz.figures.description.Scene`,
``walk()`` the same
scene as a :class:`~bsviz.figures.description.Walk` for ``bsviz walk``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bsviz.figures.description import Label, Markers, Polyline, Scene, View2D, Walk
from bsviz.figures.layout import MARGIN, Frame2D
from bsviz.figures.style import CONTROL, CURVE, TEXT  # constants only; no drawing code


def pixel_map(view: View2D, size, title: bool):
    """(to_px, scale, plot rectangle) of a plane view: the renderer's own :class:`Frame2D`."""
    frame = Frame2D.fit(view, size, title)
    W, H = size

    def to_px(p):
        p = np.asarray(p, dtype=float)[..., :2]
        return np.stack(frame.to_px(p[..., 0], p[..., 1]), axis=-1)

    x0, y0 = to_px([view.xlim[0], view.ylim[0]])
    x1, y1 = to_px([view.xlim[1], view.ylim[1]])
    if not view.axes:
        x0, y0, x1, y1 = 4, 4, W - 4, H - 4 - (30 if title else 0)
    return to_px, frame.scale, (float(x0), float(y0), float(x1), float(y1))


def text_box(text: str, size: float) -> tuple[float, float]:
    """Approximate pixel width and height of ``text`` at font ``size`` (DejaVu Sans)."""
    return 1.0 * size * len(str(text)) + 6.0, 1.45 * size + 4.0


def _box_clearance(center, half, obstacles: np.ndarray) -> float:
    """Distance from a label box (centre, half sizes) to the nearest obstacle (x, y, radius)."""
    if obstacles.size == 0:
        return np.inf
    dx = np.maximum(np.abs(obstacles[:, 0] - center[0]) - half[0], 0.0)
    dy = np.maximum(np.abs(obstacles[:, 1] - center[1]) - half[1], 0.0)
    return float(np.min(np.hypot(dx, dy) - obstacles[:, 2]))


def _box_gap(c1, h1, c2, h2) -> float:
    """Gap between two boxes (negative: they overlap)."""
    dx = abs(c1[0] - c2[0]) - h1[0] - h2[0]
    dy = abs(c1[1] - c2[1]) - h1[1] - h2[1]
    if dx < 0 and dy < 0:
        return float(max(dx, dy))
    return float(np.hypot(max(dx, 0.0), max(dy, 0.0)))


def place_labels(
    anchors_px,
    boxes,
    obstacles_px,
    preferred,
    bounds=None,
    distance=8.0,
    clearance=5.0,
    label_gap=10.0,
) -> list[tuple[float, float]]:
    """Pixel offsets for labels that overlap no obstacle, no other label and stay in ``bounds``.

    ``anchors_px`` (k, 2): the labelled points in pixels; ``boxes``: (width, height) of each
    label (:func:`text_box`); ``obstacles_px`` (m, 3): points to keep clear of, with a radius
    (lines sampled densely); ``preferred`` (k, 2): a preferred direction per label (outward from
    the polygon, as :func:`bsviz.figures.layout.outward_offsets` pushes). Greedy and deterministic:
    each
    label takes the candidate (24 directions, growing distances) nearest its preferred direction
    whose box keeps ``clearance`` pixels from obstacles and from the labels already placed; if
    none does, the candidate with the largest clearance.
    """
    A = np.asarray(anchors_px, dtype=float).reshape(-1, 2)
    obs = np.asarray(obstacles_px, dtype=float).reshape(-1, 3)
    placed: list[tuple[np.ndarray, np.ndarray]] = []
    out = []
    angles = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    dirs = np.column_stack([np.cos(angles), np.sin(angles)])
    for k, a in enumerate(A):
        half = np.asarray(boxes[k], dtype=float) / 2
        p = np.asarray(preferred[k], dtype=float)
        p = p / (np.linalg.norm(p) or 1.0)
        best, best_score, fallback, fallback_c = None, np.inf, a, -np.inf
        for step in range(14):
            r = distance + 8.0 * step
            for d in dirs:
                reach = min(
                    half[0] / abs(d[0]) if abs(d[0]) > 1e-9 else np.inf,
                    half[1] / abs(d[1]) if abs(d[1]) > 1e-9 else np.inf,
                )
                c = a + d * (reach + r)
                if bounds is not None:
                    x0, y0, x1, y1 = bounds
                    if c[0] - half[0] < x0 or c[0] + half[0] > x1:
                        continue
                    if c[1] - half[1] < y0 or c[1] + half[1] > y1:
                        continue
                cl = _box_clearance(c, half, obs)
                for c2, h2 in placed:
                    cl = min(cl, _box_gap(c, half, c2, h2) - label_gap)
                score = (1.0 - float(d @ p)) * 30.0 + step * 10.0
                if cl >= clearance and score < best_score:
                    best, best_score = c, score
                if cl > fallback_c:
                    fallback, fallback_c = c, cl
            if best is not None and step >= 2:
                break
        c = best if best is not None else fallback
        placed.append((c, half))
        out.append((float(c[0] - a[0]), float(c[1] - a[1])))
    return out


def fit_height(view: View2D, width: int, title: bool) -> int:
    """The window height at which ``view`` fills a window ``width`` pixels wide."""
    top = MARGIN["top"] + (30 if title else 0)
    left = MARGIN["left"] if view.axes else 30
    bottom = MARGIN["bottom"] if view.axes else 30
    pw = width - left - MARGIN["right"]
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


class Sketch:
    """A plane scene under construction; see the module docstring."""

    def __init__(self, view: View2D, size=(1000, 800), title: str | None = None):
        if size[1] is None:  # height from the view's aspect: no empty bands
            size = (size[0], fit_height(view, size[0], bool(title)))
        self.view, self.size, self.title = view, tuple(size), title
        self.layers: list = []
        self.step_of: list[int] = []
        self.narration: list[str] = []
        self.pending: list[_Pending] = []
        self.step = 0
        self.legend = False

    # -- steps ---------------------------------------------------------------------------------
    def begin_step(self, text: str) -> int:
        """Start a new construction step narrated by ``text``; later layers belong to it."""
        self.narration.append(text)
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

    def label(self, position, text, color=TEXT, size=16, prefer=None, role="label", distance=10.0):
        """A label for ``position``, placed later clear of everything; ``prefer`` a direction."""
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
            )
        )

    def labels_outward(self, points, texts, color=TEXT, size=16, center=None, role="label"):
        """One label per point, each pushed away from ``center`` (default: the centroid)."""
        P = np.asarray(points, dtype=float)[:, :2]
        c = P.mean(axis=0) if center is None else np.asarray(center, dtype=float)[:2]
        for p, t in zip(P, texts, strict=True):
            self.label(p, t, color, size, prefer=p - c, role=role)

    # -- output --------------------------------------------------------------------------------
    def _obstacles(self, to_px, scale) -> np.ndarray:
        out = []
        for layer in self.layers:
            if isinstance(layer, Polyline):
                P = to_px(layer.points)
                if layer.closed:
                    P = np.vstack([P, P[:1]])
                for a, b in zip(P[:-1], P[1:], strict=True):
                    k = max(2, int(np.hypot(*(b - a)) / 3) + 1)
                    s = np.linspace(0, 1, k)[:, None]
                    seg = a + s * (b - a)
                    out.append(np.column_stack([seg, np.full(k, layer.width / 2 + 1)]))
            elif isinstance(layer, Markers):
                P = to_px(layer.points)
                out.append(np.column_stack([P, np.full(len(P), layer.size / 2 + 1)]))
        return np.concatenate(out) if out else np.zeros((0, 3))

    def scene(self) -> Scene:
        """The finished scene: every pending label placed and appended as a Label layer."""
        if self.pending:
            to_px, scale, bounds = pixel_map(self.view, self.size, bool(self.title))
            obs = self._obstacles(to_px, scale)
            anchors = to_px(np.array([p.position for p in self.pending]))
            boxes = [text_box(p.text, p.size) for p in self.pending]
            prefs = [
                (np.array([0.0, 1.0]) if p.prefer is None or not np.any(p.prefer) else p.prefer)
                for p in self.pending
            ]
            offsets = place_labels(anchors, boxes, obs, prefs, bounds, distance=8.0)
            for p, off, box in zip(self.pending, offsets, boxes, strict=True):
                self._leader(p, np.asarray(off), np.asarray(box) / 2, scale)
            for p, off in zip(self.pending, offsets, strict=True):
                self.layers.append(Label(p.position, p.text, p.color, p.size, off, role=p.role))
                self.step_of.append(p.step)
            self.pending = []
        return Scene(list(self.layers), self.view, self.size, self.title, self.legend)

    def _leader(self, p: _Pending, off: np.ndarray, half: np.ndarray, scale: float) -> None:
        """A thin line from the anchor to a label that had to move far away from it."""
        dist = np.linalg.norm(off)
        if dist < 1e-9:
            return
        u = off / dist
        reach = min(
            half[0] / abs(u[0]) if abs(u[0]) > 1e-9 else np.inf,
            half[1] / abs(u[1]) if abs(u[1]) > 1e-9 else np.inf,
        )
        gap = dist - reach
        if gap < 40.0:
            return
        a = p.position + u * 6.0 * scale
        b = p.position + u * (gap - 2.0) * scale
        self.layers.append(Polyline(np.array([a, b]), p.color, 1.0, False, False, "leader"))
        self.step_of.append(p.step)

    def walk(self) -> Walk:
        """The construction step by step: the scene and, per layer, the step that draws it."""
        scene = self.scene()
        return Walk(scene, list(self.step_of), list(self.narration))
