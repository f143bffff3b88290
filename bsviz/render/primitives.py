"""Drawing primitives shared by the 2-D and 3-D scene renderers: the plotter, polylines as one
line mesh, dashes of fixed length, rings, screen text and axis ticks."""

from __future__ import annotations

from pathlib import Path

from bsviz.display import offscreen_without_display

offscreen_without_display()  # before VTK is imported

import matplotlib  # noqa: E402
import numpy as np  # noqa: E402
import pyvista as pv  # noqa: E402

from bsviz.figures import style  # noqa: E402
from bsviz.figures.description import Polyline  # noqa: E402

pv.OFF_SCREEN = True
FONT_FILE = str(Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans.ttf")


def make_plotter(size, off_screen: bool = True) -> pv.Plotter:
    """A plotter with the one fixed anti-aliasing setting and a white background."""
    theme = pv.themes.DocumentTheme()
    theme.multi_samples = style.MULTI_SAMPLES
    theme.anti_aliasing = None
    theme.lighting = True
    plotter = pv.Plotter(off_screen=off_screen, window_size=list(size), theme=theme)
    plotter.set_background("white")
    return plotter


def lift(points: np.ndarray, z: float) -> np.ndarray:
    p = np.asarray(points, dtype=float)
    if p.shape[1] == 3:
        return p
    return np.column_stack([p, np.full(len(p), z)])


def dashes(points: np.ndarray, dash: float, gap: float) -> list[np.ndarray]:
    """Split a polyline into dashes of length ``dash`` separated by ``gap`` (data units)."""
    seg = np.diff(points, axis=0)
    lengths = np.linalg.norm(seg, axis=1)
    s = np.concatenate([[0.0], np.cumsum(lengths)])
    if s[-1] == 0:
        return []
    out = []
    start = 0.0
    while start < s[-1]:
        stop = min(start + dash, s[-1])
        ts = np.concatenate([[start], s[(s > start) & (s < stop)], [stop]])
        pts = np.column_stack([np.interp(ts, s, points[:, k]) for k in range(points.shape[1])])
        out.append(pts)
        start = stop + gap
    return out


def lines_mesh(polylines: list[np.ndarray]) -> pv.PolyData:
    pts = np.concatenate(polylines)
    cells = []
    k = 0
    for pl in polylines:
        cells.append(np.concatenate([[len(pl)], np.arange(k, k + len(pl))]))
        k += len(pl)
    return pv.PolyData(pts, lines=np.concatenate(cells))


def screen_text(plotter, text, px, py, size, color, halign="center", valign="center", angle=0.0):
    actor = plotter.add_text(
        text, position=(px, py), font_size=size, color=color, font_file=FONT_FILE
    )
    prop = actor.GetTextProperty()
    {
        "center": prop.SetJustificationToCentered,
        "left": prop.SetJustificationToLeft,
        "right": prop.SetJustificationToRight,
    }[halign]()
    {
        "center": prop.SetVerticalJustificationToCentered,
        "bottom": prop.SetVerticalJustificationToBottom,
        "top": prop.SetVerticalJustificationToTop,
    }[valign]()
    prop.SetOrientation(angle)
    actor.SetPosition(px, py)
    return actor


def ticks(lim, ticks):
    if ticks is not None:
        return [t for t in ticks if lim[0] - 1e-9 <= t <= lim[1] + 1e-9]
    return list(matplotlib.ticker.MaxNLocator(7).tick_values(*lim))


def tick_text(v: float) -> str:
    return f"{v:g}" if abs(v) >= 1e-12 else "0"


def ring(center, radius, inner, n=40) -> pv.PolyData:
    return pv.Disc(center=center, inner=inner, outer=radius, normal=(0, 0, 1), r_res=1, c_res=n)


def add_polyline(plotter, layer: Polyline, points: np.ndarray, dashes) -> None:
    """Draw ``layer`` through ``points`` (world coordinates): closed if asked, and split by
    ``dashes(points)`` into dashes of fixed pixel length when the layer is dashed."""
    if layer.closed:
        points = np.vstack([points, points[:1]])
    lines = dashes(points) if layer.dashed else [points]
    if lines:
        plotter.add_mesh(
            lines_mesh(lines),
            color=layer.color,
            line_width=layer.width,
            opacity=layer.opacity,
            lighting=False,
        )
