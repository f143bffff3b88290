"""Degree elevation with knot intervals (Sederberg Figs. 5.21, 5.22, §5.12.4), before → after.

Each step is one panel of the figure, titled by its letter and degree; the narration gives
the intervals before and after (d₀, d₁, … become d₀, 0, d₁, 0, …), which points are new and the
largest distance between the two curves, which the mathematics says is 0.
"""

from __future__ import annotations

import numpy as np

from bsviz.figures.description import FigureSpec, Walk
from bsviz.figures.polar import WALK_TITLE_SIZE, intervals_data, periodic_data
from bsviz.figures.walks import fraction_text, walk_for
from bsviz.geometry.intervals import KnotIntervals, elevate_degree_intervals, interval_curve


def _ivs(iv: KnotIntervals) -> str:
    return ", ".join(fraction_text(d) for d in iv.d)


def _gap(P, iv, Q, jv) -> float:
    """The largest distance between the curve before and after, sampled alike in parameter."""
    a, b = interval_curve(P, iv), interval_curve(Q, jv)
    ta, tb = a.sample(64), b.sample(64)
    u = np.linspace(0.0, 1.0, 400)
    ca = a(np.interp(u, np.linspace(0, 1, len(ta)), ta))
    cb = b(np.interp(u, np.linspace(0, 1, len(tb)), tb))
    return float(np.max(np.min(np.linalg.norm(ca[:, None] - cb[None], axis=2), axis=1)))


def _pair(P, iv, new: str):
    Q, jv = elevate_degree_intervals(P, iv)
    before = f"degree {iv.degree}, {len(P)} points, knot intervals {_ivs(iv)}"
    after = (
        f"elevated to degree {jv.degree}: {len(Q)} points ({new}), intervals "
        f"{_ivs(jv)}; the curve is unchanged (largest distance {_gap(P, iv, Q, jv):.1g})"
    )
    return before, after


@walk_for("sederberg-5.21", "sederberg-5.22")
def elevation_walk(spec: FigureSpec) -> Walk:
    """One step per panel: each curve, then the same curve one degree higher."""
    scenes = spec.make().scenes
    if spec.id == "sederberg-5.21":
        d = intervals_data("fig_5_21")
        pairs = [
            (np.array(d["linear"]["control_points"], float),
             KnotIntervals(1, d["linear"]["intervals"])),
            (np.array(d["quadratic"]["control_points"], float),
             KnotIntervals(2, d["quadratic"]["intervals"], periodic=True)),
        ]  # fmt: skip
    else:
        pairs = [periodic_data()]
    new = "the new ones pink" if spec.id == "sederberg-5.21" else "edge points green, vertex purple"
    narration, titles = [], []
    for k, (P, iv) in enumerate(pairs):
        narration += list(_pair(P, iv, new))
        a, b = "abcd"[2 * k : 2 * k + 2]  # the panels' letters
        titles += [f"({a}) degree {iv.degree}", f"({b}) elevated to degree {iv.degree + 1}"]
    # one-line titles; the intervals, the new points and the check are in the narration
    frames = list(scenes)
    return Walk(frames[-1], [], narration, frames=frames, titles=titles, title_size=WALK_TITLE_SIZE)
