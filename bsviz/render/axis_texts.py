"""Axis texts of a 3-D view as boxes in pixels: tick labels pushed outward off control-point
circles and apart where two axes meet (every tick keeps its label), axis titles between two
ticks; a pile-up that no move clears is the last resort, dropped."""

from __future__ import annotations

import dataclasses

import numpy as np

RING_PAD = 6.0  # pixels kept between an axis text and a control-point circle
CORNER_PAD = (22.0, 8.0)
# two end ticks of one value stacked at the corner two axes share read as one ("0" over "0"):
# centres this far apart across, and their boxes this close up and down (pixels)
STACKED = (8.0, 12.0)
MAX_PUSH = 30  # pixels an axis text may move outward to clear a circle or another label


@dataclasses.dataclass(eq=False)
class AxisText:
    """A tick label or axis title of the 3-D furniture, placed in display pixels."""

    axis: int
    title: bool
    text: str
    centre: np.ndarray
    size: np.ndarray  # width, height (pixels)
    font: int
    at_end: bool = False  # the first or last tick of its axis (where axes share corners)
    out: np.ndarray | None = None  # unit screen direction away from the box
    half: float = 0.0  # the text's half extent along ``out``
    anchor: np.ndarray | None = None  # a tick label's tick, on the axis line (pixels)
    at_corner: bool = False  # its tick is at an end of the axis line, a corner of the box

    def __post_init__(self):
        self.base = np.asarray(self.centre, dtype=float).copy()  # where it was first placed


def title_fraction(fractions: list[float]) -> float:
    """Where along its axis (0–1) a title goes: the middle, or if a tick lies within a fifth of
    a tick gap of it, the middle of the tick gap nearest the axis's middle."""
    fs = sorted(fractions)
    if len(fs) < 2:
        return 0.5
    gap = min(b - a for a, b in zip(fs, fs[1:], strict=False))
    if min(abs(f - 0.5) for f in fs) > 0.2 * gap:
        return 0.5
    mids = [(a + b) / 2 for a, b in zip(fs, fs[1:], strict=False)]
    return min(mids, key=lambda m: (abs(m - 0.5), -m))


def hits_disc(label: AxisText, centre, radius: float, pad: float = RING_PAD) -> bool:
    """Whether the text's box comes within ``pad`` pixels of the circle."""
    # the distance is at least the larger gap along x or y: most discs are decided here, in
    # plain floats (this test runs ~10^5 times for an animation's axes); the margin keeps the
    # answer that of the exact test below
    gap = max(
        abs(float(centre[0]) - float(label.centre[0])) - float(label.size[0]) / 2,
        abs(float(centre[1]) - float(label.centre[1])) - float(label.size[1]) / 2,
    )
    if gap > (radius + pad) * (1 + 1e-9) + 1e-9:
        return False
    half = np.asarray(label.size) / 2
    nearest = np.clip(np.asarray(centre), label.centre - half, label.centre + half)
    return bool(np.linalg.norm(np.asarray(centre) - nearest) < radius + pad)


def relaxed(labels: list[AxisText], discs) -> list[AxisText]:
    """Tick labels moved (at most ``MAX_PUSH`` pixels) off the control-point circles, outward
    along their axis's ``out``, and apart where labels of two axes meet at a corner the axes
    share: each of the two moves outward and away from the other (:func:`apart`), equal texts
    too, so a corner keeps both its "0"s as the documents' figures do and "1 0" never reads
    "10". A pile-up that moving cannot clear is left to :func:`unpiled`."""
    labels = list(labels)
    for _ in range(MAX_PUSH):
        moved = False
        for lab in labels:
            if any(hits_disc(lab, c, r) for c, r in discs) and push(lab, 2.0):
                moved = True
        for i, p in enumerate(labels):
            for q in labels[i + 1 :]:
                if p.axis == q.axis or not overlap(p, q, CORNER_PAD):
                    continue
                dp, dq = apart(p, q)
                moved |= push(p, 2.0, dp) | push(q, 2.0, dq)
        if not moved:
            break
    return unpiled(labels, CORNER_PAD)


def apart(p: AxisText, q: AxisText) -> tuple[np.ndarray, np.ndarray]:
    """Unit screen directions that take two colliding labels apart: each its own ``out`` plus
    the direction away from the other (from their centres; for coincident centres, from their
    ``out``; for equal ``out``, across it, the lower axis first)."""
    away = np.asarray(p.centre, float) - np.asarray(q.centre, float)
    if np.linalg.norm(away) < 1e-6:
        away = _out(p) - _out(q)
    if np.linalg.norm(away) < 1e-6:
        o = _out(p)
        away = np.array([-o[1], o[0]]) * (1.0 if p.axis < q.axis else -1.0)
    away = away / np.linalg.norm(away)

    def unit(v):
        n = np.linalg.norm(v)
        return v / n if n > 1e-9 else away

    return unit(_out(p) + away), unit(_out(q) - away)


def _out(label: AxisText) -> np.ndarray:
    return np.zeros(2) if label.out is None else np.asarray(label.out, float)


def push(label: AxisText, step: float, direction=None) -> bool:
    """Move ``label`` by ``step`` pixels along ``direction`` (default its ``out``) unless that
    takes it further than ``MAX_PUSH`` from where it was first placed."""
    d = label.out if direction is None else direction
    if np.linalg.norm(label.centre + step * d - label.base) > MAX_PUSH:
        return False
    label.centre = label.centre + step * d
    return True


def overlap(p: AxisText, q: AxisText, pad=6.0) -> bool:
    """Whether the boxes of two texts come closer than ``pad`` pixels (one value, or (x, y))."""
    d = np.abs(np.asarray(p.centre) - np.asarray(q.centre))
    return bool(np.all(d < (np.asarray(p.size) + np.asarray(q.size)) / 2 + np.asarray(pad)))


def unpiled(labels: list[AxisText], pad=6.0) -> list[AxisText]:
    """The axis labels without pile-ups: where two labels of different axes overlap (at a
    corner the axes share), the tick label is dropped (z's before y's before x's, an end tick
    before an inner one), so "0 0" at a corner becomes one "0"; titles are always kept."""
    kept = list(labels)
    # candidates for dropping, in order: z end ticks, y end ticks, x end ticks, then inner ticks
    ticks_only = [lab for lab in labels if not lab.title]
    order = sorted(ticks_only, key=lambda lab: (not lab.at_end, -lab.axis))
    for lab in order:
        others = [o for o in kept if o is not lab and o.axis != lab.axis]
        if any(overlap(lab, o, pad) for o in others):
            kept.remove(lab)
    return kept


def corner_ends(labels: list[AxisText], pad=CORNER_PAD, keep: int = 3) -> list[AxisText]:
    """The axis labels without an end tick's label that sits at a corner of the box, stacked
    against (closer than ``pad``) the label of another axis whose tick is not at that corner,
    when its own axis keeps at least ``keep`` other tick labels. hovey-5.1–5.4: y's "8" at the
    corner where the z axis starts and z's "−2" just above it (z runs from −3.3 to cover
    P_02) read as one column "0, −2, 8" of z; without the "8" the z column ends at "−2" and
    the y axis reads 0, 2, 4, 6 up to its tick at 8. Two labels both at the corner (the "0"
    over "1" of a box's two-tick axes, 5.6) are left to :func:`relaxed`."""
    kept = list(labels)
    ticks = [lab for lab in labels if not lab.title]
    for lab in ticks:
        if not lab.at_corner or lab not in kept:
            continue
        others = sum(1 for o in kept if o.axis == lab.axis and not o.title and o is not lab)
        if others < keep:
            continue
        if any(
            o.axis != lab.axis and not o.title and not o.at_corner and overlap(lab, o, pad)
            for o in kept
        ):
            kept.remove(lab)
    return kept


def one_per_value(labels: list[AxisText], stacked=STACKED) -> list[AxisText]:
    """The axis labels with one of two end-tick labels of different axes that show the same
    value stacked at the corner the axes share (centres less than ``stacked[0]`` pixels apart
    across, boxes less than ``stacked[1]`` apart up and down): "0" over "0" at hovey-5.11's
    y = z = 0 corner reads as one "0", as matplotlib's would; the z label goes first, as in
    :func:`unpiled`. Different values ("1" over "0"), and labels side by side, are kept."""

    def on_top(p: AxisText, q: AxisText) -> bool:
        d = np.abs(np.asarray(p.centre) - np.asarray(q.centre))
        return bool(d[0] < stacked[0] and d[1] < (p.size[1] + q.size[1]) / 2 + stacked[1])

    kept = list(labels)
    ends = sorted((lab for lab in labels if lab.at_end and not lab.title), key=lambda la: -la.axis)
    for lab in ends:
        if any(
            o is not lab and o.axis != lab.axis and o.at_end and not o.title
            and o.text == lab.text and on_top(lab, o)
            for o in kept
        ):  # fmt: skip
            kept.remove(lab)
    return kept
