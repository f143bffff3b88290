"""Benchmark label placement (a script, not a test).

A plane scene with n control points on a spiral (dashed polygon, hollow markers, a curve through
them, one label "P_i" per point pushed outward) is prepared by
:func:`bsviz.figures.placement.prepare_scene`: canvas fitted, labels merged, thinned and placed
with a KD-tree of obstacles. Printed: the median time of 3 runs for n = 100, 500 and 1000, and,
for n = 100 only, the render-time nudger it replaces (``spread_labels``, pairwise, O(n²) per
iteration; 4.8 s at 100 points and 74 s at 500 before). Run:
``.venv/bin/python benchmarks/bench_labels.py``.
"""

from __future__ import annotations

import time

import numpy as np

from bsviz.figures.description import Label, Markers, Polyline, Scene, View2D
from bsviz.figures.layout import Frame2D, outward_offsets, spread_labels, subscript
from bsviz.figures.placement import prepare_scene


def spiral_scene(n: int) -> Scene:
    t = np.linspace(0.0, 6 * np.pi, n)
    P = np.column_stack([(1 + t) * np.cos(t), (1 + t) * np.sin(t)])
    s = np.linspace(0.0, 6 * np.pi, 20 * n)
    C = np.column_stack([(1 + s) * np.cos(s), (1 + s) * np.sin(s)]) * 0.97
    layers = [
        Polyline(P, "red", 1.8, True, role="polygon"),
        Polyline(C, "navy", 3.0),
        Markers(P, "red", 14),
    ]
    for i, (p, off) in enumerate(zip(P, outward_offsets(P, (0, 0), 24.0), strict=True)):
        layers.append(Label(p, "P" + subscript(i), offset=off, role="control_label"))
    lim = (-22.0, 22.0)
    side = int(max(1000, 12 * np.sqrt(n) * 10))
    return Scene(layers, View2D(lim, lim), size=(side, side))


def median(fn, runs=3) -> float:
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return float(np.median(times))


def main() -> None:
    print(f"{'points':>7} {'prepare_scene':>14} {'spread_labels (old)':>20}")
    for n in (100, 500, 1000):
        scene = spiral_scene(n)
        new = median(lambda scene=scene: prepare_scene(scene))
        old = "—"
        if n == 100:
            frame = Frame2D.fit(scene.view, scene.size, False)
            labels = [la for la in scene.layers if isinstance(la, Label)]
            anchors = np.array([frame.to_px(*la.position) for la in labels])
            offsets = np.array([la.offset for la in labels])
            args = (anchors, offsets, 27.0, 60, anchors.copy(), 14.0)
            old = f"{median(lambda args=args: spread_labels(*args), 1):.3f} s"
        print(f"{n:>7} {new:>12.3f} s {old:>20}")


if __name__ == "__main__":
    main()
