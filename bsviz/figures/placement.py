"""Placing a plane scene's labels once, where the figure is described (no drawing imports).

:func:`prepare_scene` fits the canvas, merges coincident labels, thins knot labels and puts each
label at the first free place near its preferred direction (:func:`place_boxes`, O(n log n) with
a KD-tree of obstacles); the renderer then draws every label exactly where it is.
"""

from __future__ import annotations

import numpy as np

from bsviz.figures.layout import Frame2D, label_box, text_size, title_band

#: Most knot labels drawn on one curve: a dense curve keeps every k-th (ends always kept).
MAX_KNOT_LABELS = 24
#: Pixels a label keeps from lines and markers, and from other labels.
CLEARANCE, LABEL_GAP = 4.0, 4.0
#: Pixels a label keeps from a horizontal grid line (View2D.labels_off_grid).
GRID_CLEARANCE = 1.5
_DIRECTIONS = 16
LEADER_GAP = 40.0  # a label this many pixels from its anchor gets a thin leader line
_RADII = 14  # gaps d + 0, 7, …, 49, then 56, 80, … 176 pixels
#: A label the 16 directions put more than FAR_GAP px from its point (within a ring of a leader),
#: or nowhere, gets a finer scan: every 5° (_FINE_DIRECTIONS), gaps 3 px apart (_FINE_STEP),
#: nearest first; its spot is taken if it is _NEARER px nearer and within 60° of the preferred
#: direction (_CONE, a cosine; a leader's replacement may lie on any side, leaderless).
FAR_GAP, _NEARER, _CONE = 35.0, 7.0, 0.5
_FINE_DIRECTIONS, _FINE_STEP = 72, 3.0


def _ring_gap(ring: int) -> float:
    """Pixels beyond the preferred gap of the ring ``ring`` (0, 7, …, 49, 56, 80, … 176)."""
    return 7.0 * ring if ring < 8 else 56.0 + 24.0 * (ring - 8)


def _reach(half, d) -> float:
    """Pixels from a box's centre to its edge along the unit direction ``d``."""
    return min(
        half[0] / abs(d[0]) if abs(d[0]) > 1e-9 else np.inf,
        half[1] / abs(d[1]) if abs(d[1]) > 1e-9 else np.inf,
    )


def _finer_spot(a, half, p, gap, limit, fits, cone: float = -1.0):
    """The nearest centre clear of everything on a finer set of spots than the 16 directions:
    gaps from ``gap`` up to ``limit`` every :data:`_FINE_STEP` px, at each gap the
    :data:`_FINE_DIRECTIONS` directions whose cosine with ``p`` is at least ``cone``, in order
    of their angle from ``p``; None if none fits."""
    ang = np.linspace(0.0, 2 * np.pi, _FINE_DIRECTIONS, endpoint=False)
    dirs = np.column_stack([np.cos(ang), np.sin(ang)])
    dirs = dirs[np.argsort(1.0 - dirs @ p, kind="stable")]
    dirs = dirs[dirs @ p >= cone - 1e-9]
    for r in np.arange(gap, limit + 1e-9, _FINE_STEP):
        for d in dirs:
            c = a + d * (_reach(half, d) + r)
            if fits(c, half, True):
                return c
    return None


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
    that fits. One the 16 directions leave more than :data:`FAR_GAP` px out, with a leader, or
    nowhere, takes instead the nearest clear spot of a finer scan (:func:`_finer_spot`: 5° and
    3 px apart), if it has one :data:`_NEARER` px nearer within 60° of its preferred direction,
    or any leaderless one in place of a leader. If none fits, the first candidate that keeps
    clear of the other labels only; failing that, its preferred candidate moved inside the
    bounds.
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

    def fits(c, half, strict: bool) -> bool:
        obstacles = tree if strict else None
        return _fits(c, half, obstacles, obs, rmax, placed, grid, bounds, clearance, label_gap)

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
                r = float(distances[k]) + _ring_gap(ring)
                for d in cand_dirs:
                    c = a + d * (_reach(half, d) + r)
                    if fits(c, half, strict):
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
            if strict and (found is None or r > FAR_GAP):
                # the 16 directions left it far out, with a leader, or nowhere: the nearest
                # clear spot of a finer scan, if it has one nearer (and leaderless)
                far = found is not None and r <= LEADER_GAP
                limit = r - _NEARER if far else LEADER_GAP
                cone = _CONE if far else -1.0
                finer = _finer_spot(a, half, p, float(distances[k]), limit, fits, cone)
                found = finer if finer is not None else found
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


def grid_obstacles(view, to_px) -> np.ndarray:
    """The horizontal grid lines of ``view`` (one per y tick inside it, 1.2 px as the renderer
    draws them) as obstacle circles, for a view with ``labels_off_grid``: a light line need
    only miss the text, so a label keeps :data:`GRID_CLEARANCE` px from it, not the
    :data:`CLEARANCE` of content lines (the circles' radius is the difference)."""
    ys = [y for y in (view.yticks or []) if view.ylim[0] <= y <= view.ylim[1]]
    out = [np.zeros((0, 3))]
    for y in ys:
        P = to_px(np.array([[view.xlim[0], y], [view.xlim[1], y]]))
        out.append(line_obstacles(P, 0.6 + GRID_CLEARANCE - CLEARANCE))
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
    if view.axes and view.labels_off_grid:
        obstacles = np.vstack([obstacles, grid_obstacles(view, to_px)])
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
