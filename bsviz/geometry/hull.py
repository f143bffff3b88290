"""The convex hull of plane points: the region a Bézier curve never leaves (Cao, FIG. 2)."""

from __future__ import annotations

import numpy as np

__all__ = ["convex_hull"]


def convex_hull(P: np.ndarray) -> np.ndarray:
    """The convex hull of plane points, counter-clockwise (Andrew's monotone chain)."""
    pts = sorted(map(tuple, P))

    def half(points):
        out = []
        for p in points:
            while len(out) >= 2:
                (ax, ay), (bx, by) = out[-2], out[-1]
                if (bx - ax) * (p[1] - ay) - (by - ay) * (p[0] - ax) > 0:
                    break
                out.pop()
            out.append(p)
        return out[:-1]

    return np.array(half(pts) + half(pts[::-1]))
