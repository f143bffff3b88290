"""Placing labels so they stay off the curve, the polygon and each other (no drawing imports).

Scenes in the plane have equal scales in x and y, so a direction in data space is the same
direction in pixels: labels are placed by a direction and a distance in pixels.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Pixels around the plot rectangle of a plane scene (room for ticks, axis labels, a title).
MARGIN = {"left": 90, "right": 30, "top": 60, "bottom": 80}
#: Extra pixels above the plot for a title, and for each further line of a wrapped title.
TITLE_BAND, TITLE_LINE = 40, 34
TITLE_SIZE = 18  # font size of a scene's title


def wrap_text(text: str, width: float, size: float = TITLE_SIZE) -> str:
    """``text`` broken at spaces into lines no wider than ``width`` pixels at font ``size``
    (a single word wider than that stays whole on its line)."""
    lines: list[str] = []
    for word in str(text).split():
        if lines and text_size(f"{lines[-1]} {word}", size)[0] <= width:
            lines[-1] = f"{lines[-1]} {word}"
        else:
            lines.append(word)
    return "\n".join(lines)


def title_band(title) -> int:
    """Pixels a title adds above the plot: ``title`` is a bool or the title's text."""
    if not title:
        return 0
    lines = title.count("\n") + 1 if isinstance(title, str) else 1
    return TITLE_BAND + TITLE_LINE * (lines - 1)


@dataclass
class Frame2D:
    """The exact map between data and pixels of a plane scene."""

    width: int
    height: int
    scale: float  # data units per pixel
    cx: float  # data point at the window's centre
    cy: float
    x0: int  # the plot rectangle, in pixels
    y0: int
    x1: int
    y1: int

    @staticmethod
    def margins(view, title) -> tuple[float, float, float, float]:
        """(left, right, bottom, top) pixels around the plot rectangle; ``title`` a bool or the
        title text (each line after the first adds :data:`TITLE_LINE` pixels)."""
        if not view.axes:  # nothing to label around the plot: a thin border of air
            return 12, 12, 12, 12 + title_band(title)
        top = MARGIN["top"] + title_band(title)
        return MARGIN["left"], MARGIN["right"], MARGIN["bottom"], top

    @classmethod
    def fitted_size(cls, view, size, title) -> tuple[int, int]:
        """``size`` shrunk so that the equal-aspect plot fills it: no empty bands."""
        W, H = size
        left, right, bottom, top = cls.margins(view, title)
        pw, ph = W - left - right, H - top - bottom
        xr = view.xlim[1] - view.xlim[0]
        yr = view.ylim[1] - view.ylim[0]
        s = max(xr / pw, yr / ph)
        return int(round(W - (pw - xr / s))), int(round(H - (ph - yr / s)))

    @classmethod
    def fit(cls, view, size, title) -> Frame2D:
        W, H = size
        left, right, bottom, top = cls.margins(view, title)
        pw, ph = W - left - right, H - top - bottom
        xr = view.xlim[1] - view.xlim[0]
        yr = view.ylim[1] - view.ylim[0]
        s = max(xr / pw, yr / ph)  # equal scales: the tighter direction decides
        # centre the data window inside the plot rectangle
        pcx, pcy = left + pw / 2, bottom + ph / 2
        dcx, dcy = sum(view.xlim) / 2, sum(view.ylim) / 2
        cx = dcx + (W / 2 - pcx) * s
        cy = dcy + (H / 2 - pcy) * s
        f = cls(W, H, s, cx, cy, 0, 0, 0, 0)
        f.x0, f.y0 = (int(round(v)) for v in f.to_px(view.xlim[0], view.ylim[0]))
        f.x1, f.y1 = (int(round(v)) for v in f.to_px(view.xlim[1], view.ylim[1]))
        return f

    def to_px(self, x, y):
        return self.width / 2 + (x - self.cx) / self.scale, self.height / 2 + (
            y - self.cy
        ) / self.scale

    def to_data(self, px, py):
        return self.cx + (px - self.width / 2) * self.scale, self.cy + (
            py - self.height / 2
        ) * self.scale


def ring_radius(label) -> float:
    """Pixel radius of the ring around a ``circled`` label: room for two digits inside."""
    return 1.2 * label.size


SUBSCRIPTS = str.maketrans("0123456789+-=()", "₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎")


def subscript(text) -> str:
    """``subscript(12)`` → '₁₂' (DejaVu Sans, the scenes' font, has these glyphs)."""
    return str(text).translate(SUBSCRIPTS)


def outward_offsets(anchors, center=None, distance: float = 24.0) -> list[tuple[float, float]]:
    """Pixel offsets that push each label away from ``center`` (default: the anchors' centroid).

    Labels of control points and knots placed this way sit outside the polygon.
    """
    A = np.asarray(anchors, dtype=float)[:, :2]
    c = A.mean(axis=0) if center is None else np.asarray(center, dtype=float)[:2]
    out = []
    for a in A:
        d = a - c
        n = np.linalg.norm(d)
        d = np.array([0.0, 1.0]) if n < 1e-12 else d / n
        out.append((float(d[0] * distance), float(d[1] * distance)))
    return out


def normal_offsets(points, tangents, center=None, distance: float = 24.0):
    """Offsets along each point's curve normal, on the side away from ``center``."""
    P = np.asarray(points, dtype=float)[:, :2]
    D = np.asarray(tangents, dtype=float)[:, :2]
    c = P.mean(axis=0) if center is None else np.asarray(center, dtype=float)[:2]
    out = []
    for p, d in zip(P, D, strict=True):
        n = np.array([-d[1], d[0]])
        norm = np.linalg.norm(n)
        n = np.array([0.0, 1.0]) if norm < 1e-12 else n / norm
        if np.dot(n, p - c) < 0:
            n = -n
        out.append((float(n[0] * distance), float(n[1] * distance)))
    return out


def spread_labels(
    anchor_px,
    offsets,
    min_gap: float = 26.0,
    iterations: int = 60,
    obstacles=None,
    clearance: float = 20.0,
):
    """Nudge label positions (pixels) apart until no two are closer than ``min_gap``.

    ``anchor_px`` are the labelled points in pixels; ``obstacles`` are fixed points (markers)
    that a label keeps ``clearance`` pixels away from. Returns new offsets. Deterministic.
    """
    A = np.asarray(anchor_px, dtype=float)
    pos = A + np.asarray(offsets, dtype=float)
    O = np.zeros((0, 2)) if obstacles is None else np.asarray(obstacles, dtype=float).reshape(-1, 2)
    for _ in range(iterations):
        moved = False
        for i in range(len(pos)):
            for j in range(i + 1, len(pos)):
                d = pos[j] - pos[i]
                dist = np.hypot(*d)
                if dist < min_gap:
                    unit = d / dist if dist > 1e-9 else np.array([1.0, 0.0])
                    push = unit * (min_gap - dist) / 2
                    pos[i] -= push
                    pos[j] += push
                    moved = True
            for o in O:
                d = pos[i] - o
                dist = np.hypot(*d)
                if dist < clearance:
                    unit = d / dist if dist > 1e-9 else np.array([0.0, 1.0])
                    pos[i] += unit * (clearance - dist)
                    moved = True
        if not moved:
            break
    return [tuple(map(float, o)) for o in pos - A]


# -- label placement ------------------------------------------------------------------------------

#: Advance widths of DejaVu Sans (the scenes' font) in ems, measured with FreeType.
_ADVANCE = {
    0.23: "′",
    0.25: "₍₎",
    0.27: "'",
    0.28: "ijlî",
    0.29: "IJ",
    0.32: " ,.·",
    0.34: "/:;\\|",
    0.35: "f",
    0.36: "-",
    0.37: "″",
    0.39: "()[]t",
    0.4: "!₀₁₂₃₄₅₆₇₈₉⁰¹²³⁴⁵⁶⁷⁸⁹",
    0.41: "r",
    0.46: '"',
    0.5: "*_`–",
    0.52: "sz∂",
    0.53: "?₊₋₌",
    0.54: "ε",
    0.55: "cç",
    0.56: "L",
    0.58: "Fk",
    0.59: "vxyγκλ",
    0.6: "Pτπ",
    0.61: "TYaoθδâàô«»",
    0.62: "eéèê",
    0.63: "ESbdghnpquσΣû",
    0.64: "$0123456789{}βμ",
    0.66: "Kαφψ",
    0.68: "AVΔ",
    0.69: "BRXZ",
    0.7: "C",
    0.73: "U",
    0.75: "HN",
    0.77: "DG",
    0.78: "&",
    0.79: "OQ",
    0.82: "w",
    0.83: "∞",
    0.84: "#+<=>^~−×ω≤≥≈",
    0.86: "M",
    0.95: "%",
    0.97: "m½¼¾",
    0.99: "W",
    1.0: "@…—",
    1.02: "œ",
}
_WIDTH = {ch: w for w, chars in _ADVANCE.items() for ch in chars}
#: Pixels per em of a PyVista text of font size 1 (measured: size 16 sets 10 "H" in 234 px).
EM_PER_SIZE = 1.95


def text_size(text: str, size: float) -> tuple[float, float]:
    """Pixel width and height of ``text`` drawn by the scenes at font ``size`` (one line each).

    Widths come from DejaVu Sans' advance widths (unknown characters count 0.64 em); the height
    is the font's ink height from descender to accent, 0.95 em, per line.
    """
    em = EM_PER_SIZE * size
    lines = str(text).split("\n")
    width = max(sum(_WIDTH.get(ch, 0.64) for ch in line) for line in lines)
    return width * em + 2.0, 0.95 * em * len(lines) + 2.0


def label_box(label) -> tuple[float, float]:
    """Pixel (width, height) a label takes: its text, or its ring for a ``circled`` label."""
    if label.circled or label.boxed:
        d = 2 * ring_radius(label) + 2.0
        return d, d
    return text_size(label.text, label.size)


#: Most knot labels drawn on one curve: a dense curve keeps every k-th (ends always kept).
MAX_KNOT_LABELS = 24
#: Pixels a label keeps from lines and markers, and from other labels.
CLEARANCE, LABEL_GAP = 4.0, 4.0
_DIRECTIONS = 16
_RADII = 14  # gaps d + 0, 7, …, 49, then 56, 80, … 176 pixels


def _fits(c, half, tree, obs, rmax, boxes, grid, bounds, clearance, label_gap):
    """Does a label box (centre, half sizes) keep clear of obstacles, labels and the bounds?"""
    x0, y0, x1, y1 = bounds
    if c[0] - half[0] < x0 or c[0] + half[0] > x1 or c[1] - half[1] < y0 or c[1] + half[1] > y1:
        return False
    seen = set()
    for key in _cells(c, half + label_gap, 64.0):
        for k in grid.get(key, ()):
            if k in seen:
                continue
            seen.add(k)
            c2, h2 = boxes[k]
            if abs(c[0] - c2[0]) < half[0] + h2[0] + label_gap and abs(c[1] - c2[1]) < (
                half[1] + h2[1] + label_gap
            ):
                return False
    if tree is not None:
        near = tree.query_ball_point(c, float(np.hypot(*half)) + rmax + clearance)
        if near:
            o = obs[near]
            dx = np.maximum(np.abs(o[:, 0] - c[0]) - half[0], 0.0)
            dy = np.maximum(np.abs(o[:, 1] - c[1]) - half[1], 0.0)
            if (dx * dx + dy * dy < (o[:, 2] + clearance) ** 2).any():
                return False
    return True


def _cells(c, half, cell):
    """The grid cells a box (centre, half sizes) overlaps."""
    i0, i1 = int((c[0] - half[0]) // cell), int((c[0] + half[0]) // cell)
    j0, j1 = int((c[1] - half[1]) // cell), int((c[1] + half[1]) // cell)
    return [(i, j) for i in range(i0, i1 + 1) for j in range(j0, j1 + 1)]


def place_boxes(
    anchors_px,
    boxes,
    preferred,
    distances,
    obstacles_px,
    bounds,
    clearance: float = CLEARANCE,
    label_gap: float = LABEL_GAP,
    fixed=(),
) -> np.ndarray:
    """Centres (pixels) for label boxes near their anchors, clear of everything.

    ``fixed`` is a list of (centre, half size) boxes already drawn (labels the lesson placed):
    the new boxes keep apart from them as from each other.

    ``anchors_px`` (k, 2); ``boxes`` (k, 2) widths and heights; ``preferred`` (k, 2) a
    direction per label and ``distances`` (k,) the preferred gap in pixels between the anchor
    and the box; ``obstacles_px`` (m, 3) circles (x, y, radius) the boxes keep ``clearance``
    from (lines as dense samples, markers); ``bounds`` (x0, y0, x1, y1) the rectangle every box
    stays inside with its whole text. Greedy and deterministic, in the given order: a label
    takes the first candidate, in order of (distance ring, angle from its preferred direction),
    that fits; if none does, the first that keeps clear of the other labels only; failing that,
    its preferred candidate moved inside the bounds.
    Obstacles sit in a KD-tree and placed boxes in a grid, so each test looks only at what is
    near: O(n log n) for n labels and obstacles.
    """
    from scipy.spatial import cKDTree

    A = np.asarray(anchors_px, dtype=float).reshape(-1, 2)
    B = np.asarray(boxes, dtype=float).reshape(-1, 2)
    obs = np.asarray(obstacles_px, dtype=float).reshape(-1, 3)
    tree = cKDTree(obs[:, :2]) if len(obs) else None
    rmax = float(obs[:, 2].max()) if len(obs) else 0.0
    ang = np.linspace(0.0, 2 * np.pi, _DIRECTIONS, endpoint=False)
    dirs = np.column_stack([np.cos(ang), np.sin(ang)])
    x0, y0, x1, y1 = bounds
    placed: list[tuple[np.ndarray, np.ndarray]] = []
    grid: dict = {}
    for c, half in fixed:
        for key in _cells(c, half, 64.0):
            grid.setdefault(key, []).append(len(placed))
        placed.append((np.asarray(c, dtype=float), np.asarray(half, dtype=float)))
    out = np.zeros_like(A)
    for k, a in enumerate(A):
        half = B[k] / 2
        p = np.asarray(preferred[k], dtype=float)
        p = p / (np.linalg.norm(p) or 1.0)
        order = np.argsort(1.0 - dirs @ p, kind="stable")
        # the preferred direction itself first, then the 16 directions nearest it
        cand_dirs = np.vstack([p, dirs[order]])
        best = found = None
        for strict in (True, False):  # then: clear of labels only, lines and markers ignored
            for ring in range(_RADII):
                r = float(distances[k]) + (7.0 * ring if ring < 8 else 56.0 + 24.0 * (ring - 8))
                for d in cand_dirs:
                    reach = min(
                        half[0] / abs(d[0]) if abs(d[0]) > 1e-9 else np.inf,
                        half[1] / abs(d[1]) if abs(d[1]) > 1e-9 else np.inf,
                    )
                    c = a + d * (reach + r)
                    if _fits(
                        c,
                        half,
                        tree if strict else None,
                        obs,
                        rmax,
                        placed,
                        grid,
                        bounds,
                        clearance,
                        label_gap,
                    ):
                        found = c
                        break
                    if best is None:
                        best = np.array(
                            [
                                np.clip(c[0], x0 + half[0], max(x0 + half[0], x1 - half[0])),
                                np.clip(c[1], y0 + half[1], max(y0 + half[1], y1 - half[1])),
                            ]
                        )
                if found is not None:
                    break
            if found is not None:
                break
        c = found if found is not None else best
        out[k] = c
        for key in _cells(c, half, 64.0):
            grid.setdefault(key, []).append(len(placed))
        placed.append((c, half))
    return out


def line_obstacles(points_px, half_width: float, spacing: float = 3.0) -> np.ndarray:
    """A polyline (k, 2) in pixels as circles (x, y, r) every ``spacing`` pixels or closer."""
    P = np.asarray(points_px, dtype=float).reshape(-1, 2)
    if len(P) < 2:
        return np.column_stack([P, np.full(len(P), half_width)])
    seg = np.diff(P, axis=0)
    n = np.maximum(1, np.ceil(np.hypot(seg[:, 0], seg[:, 1]) / spacing).astype(int))
    start = np.repeat(P[:-1], n, axis=0)
    step = np.repeat(seg / n[:, None], n, axis=0)
    k = np.concatenate([np.arange(m) for m in n])
    pts = np.vstack([start + step * k[:, None], P[-1:]])
    return np.column_stack([pts, np.full(len(pts), half_width)])


LEADER_GAP = 40.0  # a label this many pixels from its anchor gets a thin leader line


def _preference(label, half) -> tuple[np.ndarray, float]:
    """A label's preferred direction and gap (pixels between anchor and box)."""
    d = label.direction if label.direction is not None else label.offset
    d = np.asarray(d, dtype=float)[:2]
    n = float(np.linalg.norm(d))
    if n < 1e-9:
        return np.array([0.0, 1.0]), float(label.distance or 6.0)
    u = d / n
    if label.distance is not None or label.direction is not None:
        return u, float(label.distance if label.distance is not None else 8.0)
    reach = min(
        half[0] / abs(u[0]) if abs(u[0]) > 1e-9 else np.inf,
        half[1] / abs(u[1]) if abs(u[1]) > 1e-9 else np.inf,
    )
    return u, max(n - reach, 4.0)


def merge_coincident(labels: list, anchors_px: np.ndarray) -> list[int]:
    """Indices of the labels kept after merging labels of one role and colour on one anchor
    (within half a pixel): the first keeps "T₀ = T₉", the others are dropped."""
    keep, seen = [], {}
    for k, (lab, a) in enumerate(zip(labels, anchors_px, strict=True)):
        if lab.circled or lab.boxed:
            keep.append(k)
            continue
        key = (lab.role, lab.color, int(round(a[0] * 2)), int(round(a[1] * 2)))
        if key in seen:
            first = labels[seen[key]]
            if lab.text not in first.text.split(" = "):
                first.text = f"{first.text} = {lab.text}"
            continue
        seen[key] = k
        keep.append(k)
    return keep


def thin_knot_labels(labels: list, keep: list[int]) -> list[int]:
    """At most :data:`MAX_KNOT_LABELS` labels of role ``knot_label`` (24): on a denser curve
    every k-th is kept, the first and last always."""
    knots = [k for k in keep if labels[k].role == "knot_label"]
    if len(knots) <= MAX_KNOT_LABELS:
        return keep
    chosen = {knots[int(round(i))] for i in np.linspace(0, len(knots) - 1, MAX_KNOT_LABELS)}
    return [k for k in keep if labels[k].role != "knot_label" or k in chosen]


def scene_obstacles(layers, to_px) -> np.ndarray:
    """Circles (x, y, r) in pixels that labels keep clear of: every polyline (sampled every
    3 px, radius half its width) and every marker."""
    from bsviz.figures.description import Markers, Polyline

    out = [np.zeros((0, 3))]
    for layer in layers:
        if isinstance(layer, Polyline) and len(layer.points):
            P = to_px(np.asarray(layer.points, dtype=float))
            if layer.closed:
                P = np.vstack([P, P[:1]])
            out.append(line_obstacles(P, max(float(layer.width), 2.0) / 2 + 0.5))
        elif isinstance(layer, Markers) and len(layer.points):
            P = to_px(np.asarray(layer.points, dtype=float))
            out.append(np.column_stack([P, np.full(len(P), layer.size / 2 + 0.5)]))
    return np.concatenate(out)


def prepare_scene(scene, steps: list[int] | None = None):
    """Place a plane scene's labels once and fit its canvas; returns the prepared scene.

    This is where a figure is described, not drawn: the renderer draws every label exactly at
    ``position + offset`` pixels and never moves it. With the exact map of the renderer
    (:class:`Frame2D`):

    * the canvas shrinks to the equal-aspect plot (no empty bands), or, for a scene without
      axes, to the bounding box of everything drawn, labels included (its scale kept);
    * coincident labels of one role are merged ("T₀ = T₉"), knot labels thinned to
      :data:`MAX_KNOT_LABELS`;
    * each label goes to the first candidate near its preferred direction (``direction``, or
      the direction of a legacy pixel ``offset``) whose whole text box stays inside the plot
      rectangle (or the image), off every polyline and marker, and apart from the labels
      already placed (:func:`place_boxes`);
    * a label that had to go further than :data:`LEADER_GAP` pixels gets a thin leader.

    ``steps`` (one per layer, for walks) is extended for the leaders; it is returned as the
    second item when given. Idempotent: a prepared scene is returned unchanged.
    """
    import copy
    import dataclasses

    from bsviz.figures.description import Label, Polyline, View2D

    if scene.prepared or not isinstance(scene.view, View2D):
        return scene if steps is None else (scene, list(steps))
    want_steps = steps is not None
    steps = list(steps) if want_steps else [0] * len(scene.layers)
    view = scene.view
    size = tuple(scene.size)
    if view.axes:
        size = Frame2D.fitted_size(view, size, scene.title)
    frame = Frame2D.fit(view, size, scene.title)

    def to_px(p):
        p = np.asarray(p, dtype=float).reshape(-1, np.shape(p)[-1])[:, :2]
        return np.column_stack(frame.to_px(p[:, 0], p[:, 1]))

    layers = [copy.copy(layer) for layer in scene.layers]
    index = [k for k, layer in enumerate(layers) if isinstance(layer, Label)]
    labels = [layers[k] for k in index]
    anchors = to_px(np.array([lab.position[:2] for lab in labels])) if labels else np.zeros((0, 2))
    keep = thin_knot_labels(labels, merge_coincident(labels, anchors))
    fixed = [k for k in keep if labels[k].placed]  # placed by the lesson: drawn where they are
    keep = [k for k in keep if not labels[k].placed]
    if view.axes:
        bounds = (frame.x0 + 2, frame.y0 + 2, frame.x1 - 2, frame.y1 - 2)
    else:
        bounds = (4, 4, size[0] - 4, size[1] - 4 - title_band(scene.title))
    obstacles = scene_obstacles([la for la in layers if not isinstance(la, Label)], to_px)
    boxes = np.array([label_box(labels[k]) for k in keep]).reshape(-1, 2)
    prefs, gaps = [], []
    for k, box in zip(keep, boxes, strict=True):
        u, g = _preference(labels[k], box / 2)
        prefs.append(u)
        gaps.append(g)
    drawn = [
        (
            anchors[k] + np.asarray(labels[k].offset, dtype=float),
            np.asarray(label_box(labels[k])) / 2,
        )
        for k in fixed
    ]
    centres = place_boxes(anchors[keep], boxes, prefs, gaps, obstacles, bounds, fixed=drawn)
    placed = {index[k]: labels[k] for k in fixed}
    leaders = []
    for k, c, box in zip(keep, centres, boxes, strict=True):
        lab = labels[k]
        off = c - anchors[k]
        placed[index[k]] = dataclasses.replace(
            lab, offset=(float(off[0]), float(off[1])), placed=True
        )
        dist = float(np.linalg.norm(off))
        if dist > 1e-9:
            u = off / dist
            half = box / 2
            reach = min(
                half[0] / abs(u[0]) if abs(u[0]) > 1e-9 else np.inf,
                half[1] / abs(u[1]) if abs(u[1]) > 1e-9 else np.inf,
            )
            gap = dist - reach
            if gap > LEADER_GAP:
                a = np.asarray(lab.position[:2], float) + u * 6.0 * frame.scale
                b = np.asarray(lab.position[:2], float) + u * (gap - 2.0) * frame.scale
                line = Polyline(np.array([a, b]), lab.color, 1.0, False, False, "leader")
                leaders.append((line, steps[index[k]]))
    new_layers, new_steps = [], []
    for k, (layer, st) in enumerate(zip(layers, steps, strict=True)):
        if isinstance(layer, Label):
            if k in placed:
                new_layers.append(placed[k])
                new_steps.append(st)
            continue
        new_layers.append(layer)
        new_steps.append(st)
    for line, st in leaders:
        new_layers.append(line)
        new_steps.append(st)
    out = dataclasses.replace(scene, layers=new_layers, size=size, prepared=True)
    if not view.axes:
        out = _crop_to_content(out, frame)
    return (out, new_steps) if want_steps else out


def _crop_to_content(scene, frame: Frame2D):
    """A scene without axes cut to the bounding box of what it draws (labels included), 10 px
    of air around it; the scale of the frame is kept, so label offsets stay valid."""
    import dataclasses

    from bsviz.figures.description import Label, Markers, Polyline

    boxes = []
    for layer in scene.layers:
        if isinstance(layer, Polyline | Markers) and len(layer.points):
            P = np.asarray(layer.points, dtype=float)[:, :2]
            P = np.column_stack(frame.to_px(P[:, 0], P[:, 1]))
            r = (layer.width if isinstance(layer, Polyline) else layer.size) / 2 + 1
            boxes.append(np.concatenate([P.min(axis=0) - r, P.max(axis=0) + r]))
        elif isinstance(layer, Label):
            a = np.array(frame.to_px(float(layer.position[0]), float(layer.position[1])))
            c = a + np.asarray(layer.offset)
            half = np.asarray(label_box(layer)) / 2
            boxes.append(np.concatenate([c - half, c + half]))
    if not boxes:
        return scene
    B = np.array(boxes)
    lo, hi = B[:, :2].min(axis=0) - 10, B[:, 2:].max(axis=0) + 10
    (x0, y0), (x1, y1) = frame.to_data(*lo), frame.to_data(*hi)
    view = dataclasses.replace(scene.view, xlim=(float(x0), float(x1)), ylim=(float(y0), float(y1)))
    left, right, bottom, top = Frame2D.margins(view, scene.title)
    w = int(np.ceil((hi[0] - lo[0]) + left + right))
    h = int(np.ceil((hi[1] - lo[1]) + top + bottom))
    if scene.title:  # the title needs its own width
        w = max(w, int(text_size(scene.title, 18)[0]) + 24)
    return dataclasses.replace(scene, view=view, size=(w, h))


def prepare_content(content):
    """``content`` with every plane scene in it prepared (:func:`prepare_scene`): a scene, the
    scenes of a Panels, the frames of an Animation. Other content is returned as it is."""
    import dataclasses

    from bsviz.figures.description import Animation, Panels, Scene

    if isinstance(content, Scene):
        return prepare_scene(content)
    if isinstance(content, Panels):
        return dataclasses.replace(content, scenes=[prepare_scene(s) for s in content.scenes])
    if isinstance(content, Animation):
        return dataclasses.replace(content, frames=[prepare_scene(s) for s in content.frames])
    return content
