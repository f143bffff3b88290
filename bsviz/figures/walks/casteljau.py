"""De Casteljau with all its levels on Cao’s curves (FIG. 1 and 2), as a construction sketch.

Cao’s control points (``data/cao_*.json``), t = 2/5: each new point lies t of the way along its
parent segment (levels in the construction colours); the last level is the curve point S(t), in
the one result colour. Narrated in the document’s French by default (catalogue ``cao``,
:mod:`bsviz.figures.i18n`), coordinates with the decimal comma. The degree 9 of FIG. 2 has nine
levels of 45 points: there each step shows its level strongly, the one before it faint (the
segments it divides) and the older ones barely, without their labels, on a wider canvas; the
last levels converge into a small area, so every frame has a magnifier: the region around S(t)
(a grey rectangle) drawn 2.5 times larger in the empty lower right, with the names of the
points of the step’s level that lie in it.
"""

from __future__ import annotations

import dataclasses
from fractions import Fraction

import numpy as np

from bsviz.figures.description import FigureSpec, Label, Markers, Polyline, Scene, Walk
from bsviz.figures.i18n import Texts, fixed, speaking
from bsviz.figures.layout import subscript
from bsviz.figures.polar import (
    bezier_samples,
    draw_control,
    magnified_copies,
    magnifier_frames,
    view,
)
from bsviz.figures.recipe import load_json
from bsviz.figures.sketch import Sketch, text_box
from bsviz.figures.style import LEVEL_COLORS, NOTE, RESULT
from bsviz.figures.walks import FAINT, held, layered_frame, walk_for
from bsviz.geometry.constructions import de_casteljau_steps

T = Fraction(2, 5)
DATA = {"cao-1": "cao_bezier_cubic", "cao-2": "cao_polygon10"}
_ = Texts("cao")
SUPERSCRIPTS = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")
# level r’s colour: the construction colours without red, the control polygon’s (LEVEL_COLORS[0])
LEVELS = LEVEL_COLORS[1:]
PREVIOUS, OLD = 0.5, 0.1  # opacity of the previous level and of those before it (degree 9)
HIGHLIGHT_WIDTH, HIGHLIGHT_SIZE = 1.7, 1.3  # the new level as layered_frame draws it
REGION_CLEAR = 8.0  # pixels a name keeps from the magnified region’s frame, beyond the placer’s 4
# FIG. 2's magnifier (data units of cao_polygon10): SOURCE, the region around S(2/5) where levels
# 8 and 9 lie, drawn MAGNIFY times larger in TARGET, the empty lower right under P₉ (the view
# reaches DROP further down for it)
MAGNIFY = 2.5
SOURCE_HALF = np.array([0.82, 0.70])
TARGET = np.array([10.85, -0.85])  # the target’s centre
DROP = 1.2
EDGE = 0.06  # a point this close to the region’s sides is not repeated in the magnifier


def _pt(p) -> str:
    """A plane point as the active language writes it: (1.2, 3.4), in French (1,2 ; 3,4)."""
    return _("({x}, {y})", x=float(p[0]), y=float(p[1]))


@walk_for("cao-1", "cao-2")
def casteljau_walk(spec: FigureSpec) -> Walk:
    """One step per level r = 1..n: every point P_i^r = (1 − t) P_i^(r−1) + t P_(i+1)^(r−1)
    (Cao, de Casteljau’s algorithm), narrated in the document’s language."""
    with speaking(spec.source.document):
        return _casteljau_walk(spec)


def cao_name(i: int, r: int) -> str:
    """The name of de Casteljau’s point P_i^r in Cao’s notation of control points, ``P₀³``:
    no polar label P(0,0,t), which the decimal comma of the French text would make ambiguous."""
    return f"P{subscript(i)}{str(r).translate(SUPERSCRIPTS)}"


def magnifier_text(level: int, n: int) -> str:
    """What the magnifier of FIG. 2's walk shows at ``level`` (of ``n``), told where it matters:
    at the start (what it is), and at the last two levels (the points it makes legible)."""
    m = fixed(MAGNIFY, 1)
    if level == 1:
        return _("; the grey rectangle around S({t}) is magnified ×{m} at the lower right",
                 t=str(T), m=m)  # fmt: skip
    if level == n - 1:
        return _("; magnified at the lower right: {a} and {b}, the segment on which S({t}) lies",
                 a=cao_name(0, level), b=cao_name(1, level), t=str(T))  # fmt: skip
    if level == n:
        a, b = cao_name(0, n - 1), cao_name(1, n - 1)
        return _("; magnified: {name} on the curve, {t} of the way from {a} to {b}",
                 name=cao_name(0, n), t=str(T), a=a, b=b)  # fmt: skip
    return ""


def level_title(level: int, n: int, count: int, name: str, point: str) -> str:
    """The frame title of de Casteljau's ``level`` (of ``n``): its ``count`` points, each t of
    the way along its segment, and the first one, ``name`` = ``point``; at the last level that
    point on the segment of the level before, S(t). Shorter than the narration, its phrases
    unbroken (:func:`held`), so that a frame of FIG. 1 takes two lines, not three broken
    « le long | de son segment »."""
    if level == n:
        segment = cao_name(0, n - 1) + cao_name(1, n - 1)
        where = held(_("at {t} of {segment}", t=str(T), segment=segment))
        what = held(_("the curve point"))
        return _("{name} = {point}, {where}, is S({t}), {what}", name=name, point=point,
                 where=where, t=str(T), what=what)  # fmt: skip
    where = held(_("{count} points at {t} of their segments", count=count, t=str(T)))
    return _("{where}; {name} = {point}", where=where, name=name, point=point)


def curve_side(curve, point) -> np.ndarray | None:
    """The direction from the curve's nearest sample to ``point``: the side of the curve the
    point lies on (None on the curve, S(t))."""
    q = np.asarray(curve, float)[:, :2]
    p = np.asarray(point, float)[:2]
    side = p - q[np.argmin(np.linalg.norm(q - p, axis=1))]
    return side if np.linalg.norm(side) > 1e-9 else None


def level_color(level: int) -> str:
    """The colour of de Casteljau’s level ``level`` (1, 2, …): green, purple, orange, brown,
    then again; two consecutive levels always differ, and none is the polygon’s red."""
    return LEVELS[(level - 1) % len(LEVELS)]


def _casteljau_walk(spec: FigureSpec) -> Walk:
    """The walk, each frame of FIG. 2's naming its level's first point whose name has a clean
    spot on its side of the curve: P₀ʳ, unless the placer could only put P₀ʳ's name across the
    curve (P₀³, wedged between the level before, which runs through it, and the edges P₀P₁,
    P₁P₂: no spot within a leader's reach), then the next point of the level that has one."""
    named: dict[int, int] = {}
    walk = _built(spec, named)
    if walk.frames is None or len(walk.frames) < 4:  # FIG. 1: every point is named
        return walk
    curve = bezier_samples(np.asarray(load_json(f"{DATA[spec.id]}.json")["control_points"]))
    for s, shown in enumerate(walk.frames[:-1], start=1):
        if name_on_its_side(shown, curve):
            continue
        for i in range(1, len(walk.frames) - s + 1):  # level s has n − s + 1 points
            trial = _built(spec, {**named, s: i})
            if name_on_its_side(trial.frames[s - 1], curve, required=True):
                named[s], walk = i, trial
                break
    return walk


def name_on_its_side(shown: Scene, curve, required: bool = False) -> bool:
    """Whether the frame's level name (P_iʳ, role ``label``) lies on its point's side of the
    curve (its pixel offset and the point's side agree); a frame naming its level in the
    magnifier only passes unless the name is ``required`` in the frame."""
    for lab in shown.of_role("label"):
        if lab.text[-1] in "¹²³⁴⁵⁶⁷⁸⁹":
            side = curve_side(curve, lab.position)
            return side is None or float(np.dot(lab.offset, side)) > 0.0
    return not required


def _built(spec: FigureSpec, named: dict[int, int]) -> Walk:
    """The walk, level r naming its point ``named.get(r, 0)``."""
    P = np.asarray(load_json(f"{DATA[spec.id]}.json")["control_points"], float)
    n = len(P) - 1
    dense = n > 3  # FIG. 2: nine levels
    con = de_casteljau_steps(P, T, symbol="t")
    lo, hi = P.min(axis=0) - 1.0, P.max(axis=0) + 1.0
    if dense:  # room for the magnifier under P₉
        lo[1] -= DROP
    sk = Sketch(view((lo[0], hi[0]), (lo[1], hi[1])), (1400 if dense else 1000, None))
    curve = bezier_samples(P)
    sk.curve(curve, width=2.0)
    draw_control(sk, P, [f"P{subscript(i)}" for i in range(n + 1)], size=14 if dense else 16)
    by_level: dict[int, list] = {}
    for st in con.steps:
        by_level.setdefault(st.level, []).append(st)
    names = []
    for level, steps in sorted(by_level.items()):
        last = level == n
        first = steps[named.get(level, 0)]  # the point the frame names (P₀ʳ, or P_iʳ)
        name, point = cao_name(named.get(level, 0), level), _pt(first.point)
        names.append(name)
        if last:
            text = _(
                "Level {level}: one point, t = {t} of the way along its segment; "
                "{name} = {point} is the curve point S({t})",
                level=level, t=str(T), name=name, point=point,
            )  # fmt: skip
        else:
            text = _(
                "Level {level}: {count} points, each t = {t} of the way along its segment; "
                "{name} = {point}",
                level=level, count=len(steps), t=str(T), name=name, point=point,
            )  # fmt: skip
        # the frame's title, shorter than the narration: the title of three lines broke
        # « le long | de son segment » (cao-1, cao-2 steps 1 and 8)
        title = level_title(level, n, len(steps), name, point)
        if dense:
            text += magnifier_text(level, n)
            title += magnifier_text(level, n)
        sk.begin_step(text, title=title)
        # the level’s points in its colour, joined: the segments the next level divides
        color = RESULT if last else level_color(level)
        points = np.array([st.point for st in steps], float)
        if len(points) > 1:
            sk.polygon(points, color=color, dashed=False, markers=False, width=1.6,
                       role="construction_line")  # fmt: skip
        if last:
            sk.points(first.point, RESULT, size=18 if dense else 16, role="curve_point")
        else:
            sk.points(points, color, size=12)
        if not dense:  # every point named; degree 9 (45 points) names the first of each level
            for i, q in enumerate(points):
                sk.label(q, cao_name(i, level), color, 15)
        else:  # on its point's side of the curve (the name across it reads as the curve's)
            sk.label(first.point, name, color, 17, prefer=curve_side(curve, first.point))
    walk = dataclasses.replace(sk.walk(), step_title=_("Step {s}/{count}: {text}"))
    walk.results = [[name] for name in names]
    if dense:
        centre = np.asarray(con.steps[-1].point, float)  # S(t)
        points = {level: [st.point for st in steps] for level, steps in by_level.items()}
        magnifier = Magnifier(centre, points)
        frames = [level_frame(sk, walk, s, dense, magnifier) for s in range(1, walk.count + 1)]
        return dataclasses.replace(walk, scene=frames[-1], step_of=[], frames=frames)
    frames = [level_frame(sk, walk, s, dense) for s in range(1, walk.count + 1)]
    return dataclasses.replace(walk, scene=frames[-1], step_of=[], frames=frames)


@dataclasses.dataclass
class Magnifier:
    """The region around ``centre`` (S(t)) drawn :data:`MAGNIFY` times larger around
    :data:`TARGET`; ``points`` the de Casteljau points of each level (to name those inside)."""

    centre: np.ndarray
    points: dict

    @property
    def source(self) -> tuple[np.ndarray, np.ndarray]:
        """The corners (lower left, upper right) of the magnified region."""
        return self.centre - SOURCE_HALF, self.centre + SOURCE_HALF

    def to_target(self, p) -> np.ndarray:
        """The point of the magnifier that shows ``p``: TARGET + MAGNIFY (p − centre)."""
        return TARGET + MAGNIFY * (np.asarray(p, float)[..., :2] - self.centre)

    def inside(self, p) -> bool:
        """Whether the point ``p`` lies in the magnified region, :data:`EDGE` clear of its
        sides (a point on the frame would be cut by it)."""
        lo, hi = self.source
        p = np.asarray(p, float)[:2]
        return bool(np.all(p >= lo + EDGE) and np.all(p <= hi - EDGE))

    def add_to(self, sub: Sketch, s: int) -> None:
        """The magnified copies of ``sub``'s lines and points of the polygon, the curve and
        levels s − 1 and s (each in its step, so it fades as its original does; the older
        levels, at opacity OLD, would only crowd the names), the two rectangles, and the names
        of the points of levels s − 1 and s."""
        lo, hi = self.source
        copies, steps = [], []
        for layer, k in zip(sub.layers, sub.step_of, strict=True):
            if 0 < k < s - 1:  # the older levels, barely there in the frame, are left out
                continue
            made = magnified_copies(layer, lo, hi, self.to_target, self.inside)
            copies += made
            steps += [k] * len(made)
        frames = magnifier_frames(lo, hi, self.to_target)
        sub.layers[:0] = frames
        sub.step_of[:0] = [0, 0]
        sub.layers += copies
        sub.step_of += steps
        top_right = self.to_target(hi)
        text = _("magnified ×{m}", m=fixed(MAGNIFY, 1))
        w, h = text_box(text, 14)  # the caption right-aligned above the magnifier, 6 px clear
        caption = Label(top_right, text, NOTE, 14, offset=(-w / 2, h / 2 + 6),
                        role="magnifier_caption", placed=True)  # fmt: skip
        sub.layers.append(caption)
        sub.step_of.append(0)
        last = max(self.points)
        for r in (s - 1, s):  # the names of the levels the frame shows strongly
            for i, p in enumerate(self.points.get(r, [])):
                if self.inside(p):
                    color = RESULT if r == last else level_color(r)
                    sub.step = r  # the label belongs to step r: highlighted or faded with it
                    sub.label(self.to_target(p), cao_name(i, r), color, 17,
                              role="magnified_label")  # fmt: skip


def placed_as_drawn(sub: Sketch, s: int) -> tuple[Scene, list[int]]:
    """``sub``'s labels placed against frame ``s`` as it is drawn: level s at its highlighted
    size (:func:`layered_frame` draws its lines :data:`HIGHLIGHT_WIDTH` × wider, its points
    :data:`HIGHLIGHT_SIZE` × larger), and the grey frame of the magnified region
    :data:`REGION_CLEAR` px wider on each side (a name beside it would seem to touch it).
    Returns the scene with ``sub``'s own layers (highlighted later) and the step of each."""
    probe = Sketch(sub.view, sub.size, sub.title)
    for layer, k in zip(sub.layers, sub.step_of, strict=True):
        if 0 < k < s - 1 and isinstance(layer, Polyline | Markers):
            # the older levels, barely drawn (OLD), are no obstacle: a name may lie over them
            # on its point's side of the curve rather than across the curve
            layer = dataclasses.replace(layer, points=np.zeros((0, 2)))
        elif layer.role == "magnified_region":
            layer = dataclasses.replace(layer, width=layer.width + 2 * REGION_CLEAR)
        elif k == s and isinstance(layer, Polyline):
            layer = dataclasses.replace(layer, width=layer.width * HIGHLIGHT_WIDTH)
        elif k == s and isinstance(layer, Markers):
            layer = dataclasses.replace(layer, size=layer.size * HIGHLIGHT_SIZE)
        probe.layers.append(layer)
        probe.step_of.append(k)
    probe.pending = list(sub.pending)
    scene, steps = probe._scene_and_steps()
    # the drawn layers are sub’s, in the same order (placement keeps every layer that is not a
    # label); the placed labels and the leaders, appended after them, are the probe’s
    source = iter([layer for layer in sub.layers if not isinstance(layer, Label)])
    layers, kept = [], []
    for lay, k in zip(scene.layers, steps, strict=True):
        layers.append(lay if isinstance(lay, Label) else next(source, lay))
        kept.append(k)
    return dataclasses.replace(scene, layers=layers), kept


def level_frame(
    sk: Sketch, walk: Walk, s: int, dense: bool, magnifier: Magnifier | None = None
) -> Scene:
    """Step ``s``: the layers of steps 0..s drawn by :func:`layered_frame` (the new level
    highlighted), the previous level half strong (the segments the new points divide), the
    older ones faint, every label where the whole construction placed it. ``dense`` (degree 9):
    the older levels barely there, the polygon’s labels where the whole construction placed
    them, and only the name of level s placed for this frame (no leader runs across hidden
    labels' places); the magnifier names levels s − 1 and s: two levels are read at a time."""
    scene, step_of = walk.scene, walk.step_of
    if dense:
        sub = Sketch(sk.view, sk.size, sk.title)
        for layer, k in zip(sk.layers, sk.step_of, strict=True):
            if k <= s:  # the same layer objects: layered_frame copies what it changes
                sub.layers.append(layer)
                sub.step_of.append(k)
        # the polygon’s names where the whole construction put them, the same in every frame
        # (placed against every level, they keep their places when the old levels stop
        # pushing labels away); the names of levels s − 1 and s placed around them
        for layer, k in zip(walk.scene.layers, walk.step_of, strict=True):
            if k == 0 and (isinstance(layer, Label) or layer.role == "leader"):
                sub.layers.append(layer)
                sub.step_of.append(0)
        # only the new level is named (P₀ˢ): the previous one is read in its faint colour; a
        # P₀ˢ inside the magnified region is named in the magnifier only (beside the region
        # the name sat past its frame, on a leader), but for S(t), the construction’s result
        last = max(sk.step_of)
        in_loupe = lambda p: magnifier is not None and magnifier.inside(p.position)  # noqa: E731
        sub.pending = [p for p in sk.pending if p.step == s and (s == last or not in_loupe(p))]
        if magnifier is not None:
            magnifier.add_to(sub, s)
        scene, step_of = placed_as_drawn(sub, s)
    frame = layered_frame(scene, step_of, s)
    shown = [k for k in step_of if k <= s]  # the steps of the layers layered_frame kept
    for layer, k in zip(frame.layers, shown, strict=True):
        if 0 < k < s and isinstance(layer, Polyline | Markers):
            layer.opacity = PREVIOUS if k == s - 1 else OLD if dense else FAINT
    return frame
