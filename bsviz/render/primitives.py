"""Drawing primitives shared by the 2-D and 3-D scene renderers: the plotter (one per process,
anti-aliased), strokes and markers as one triangle mesh per layer, dashes of fixed pixel length,
screen text and axis ticks.

Anti-aliasing is PyVista's SSAA (``enable_anti_aliasing("ssaa")``): the scene is rendered at a
larger size and averaged down. Measured here: deterministic (two renders byte-identical), it
works offscreen under EGL (where ``multi_samples`` does nothing), text keeps its pixel size, and a
1000×800 frame costs ≈0.1 s more than without. Rendering at 2× and downsampling with Pillow
would look the same but every text size and pixel offset would have to be doubled. Under SSAA
a VTK line of width w comes out ≈w/2 wide, so VTK line widths are multiplied by
:data:`LINE_SCALE`; the 2-D scenes draw their strokes as triangles of exact width instead
(:func:`stroke_mesh`), which also closes the slits VTK leaves at the joins of wide lines.
"""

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

#: The one anti-aliasing setting of every PyVista render.
ANTI_ALIASING = "ssaa"
#: VTK line widths are in supersampled pixels under SSAA: multiply by this to keep their look.
LINE_SCALE = 2.0
#: The thinnest stroke in a final image (pixels), for legibility on a projector.
MIN_WIDTH = 2.0
#: Dash patterns in pixels (on, off, on, off, ...), fixed on screen whatever the scale.
DASH_PATTERNS = {"dashed": (10.0, 6.0), "dashdot": (10.0, 4.5, 2.5, 4.5)}

_SHARED: dict = {}
#: Largest side of the shared window; a bigger figure gets a plotter of its own exact size.
MAX_WINDOW = 2048


def make_plotter(size, off_screen: bool = True) -> pv.Plotter:
    """A new plotter with the one fixed anti-aliasing setting (SSAA) and a white background."""
    theme = pv.themes.DocumentTheme()
    theme.multi_samples = style.MULTI_SAMPLES
    theme.anti_aliasing = None
    theme.lighting = True
    plotter = pv.Plotter(off_screen=off_screen, window_size=list(size), theme=theme)
    plotter.set_background(style.BACKGROUND)
    if off_screen:
        plotter.enable_anti_aliasing(ANTI_ALIASING)
    return plotter


def shared_plotter(size) -> pv.Plotter:
    """The process's offscreen plotter, emptied and set up to draw a ``size`` image, without
    depth peeling (a 3-D figure with translucent patches turns it on, :mod:`bsviz.render.peeling`).

    Creating and closing a plotter per figure cost 12% of a cold build, and under SSAA the first
    render at a new window size costs ≈0.3 s more (resizing an SSAA window leaves stale buffers).
    So one window (power-of-two sides, grown when a figure needs more) serves every figure: the
    renderer's viewport is the figure's ``size`` in its lower-left corner and :func:`snapshot`
    crops it (images identical to those of a plotter of exactly that size, in any order). A
    figure with a side over :data:`MAX_WINDOW` gets a plotter of its exact size. Actors, legend
    and camera state are cleared; rendering is suppressed until :func:`snapshot`.
    """
    w, h = scaled_size(size)
    plotter = _SHARED.get("plotter")
    if _pow2(w) > MAX_WINDOW or _pow2(h) > MAX_WINDOW:  # a huge figure: its own exact window
        if plotter is not None and not plotter._closed:
            plotter.close()
        plotter = make_plotter((w, h))
        _SHARED.update(plotter=plotter, window=(w, h), exact=True)
    elif plotter is None or plotter._closed or _SHARED.get("exact"):
        if plotter is not None and not plotter._closed:
            plotter.close()
        old = _SHARED.get("window", (0, 0)) if not _SHARED.get("exact") else (0, 0)
        W, H = max(_pow2(w), old[0]), max(_pow2(h), old[1])
        plotter = make_plotter((W, H))
        _SHARED.update(plotter=plotter, window=(W, H), exact=False)
    else:
        W, H = _SHARED["window"]
        if _pow2(w) > W or _pow2(h) > H:
            plotter.close()
            W, H = max(_pow2(w), W), max(_pow2(h), H)
            plotter = make_plotter((W, H))
            _SHARED.update(plotter=plotter, window=(W, H), exact=False)
    W, H = _SHARED["window"]
    if _SHARED.get("background") != style.BACKGROUND:  # the theme changed since the last figure
        plotter.set_background(style.BACKGROUND)
        _SHARED["background"] = style.BACKGROUND
    # once rendered, a plotter re-renders on every added actor: not while a figure is drawn
    plotter.suppress_rendering = True
    if getattr(plotter, "_bsviz_peeling", False):  # the figure before peeled: this one need not
        from bsviz.render.peeling import disable_peeling

        disable_peeling(plotter)
    plotter.clear_actors()
    plotter.remove_legend()
    cam = plotter.camera
    cam.parallel_projection = False
    cam.view_angle = 30.0
    plotter.renderer.viewport = (0.0, 0.0, w / W, h / H)
    _SHARED["size"] = (w, h)
    return plotter


def scaled_size(size) -> tuple[int, int]:
    """The pixels of an image of logical ``size`` at the current ``--scale``
    (:data:`bsviz.figures.style.SCALE`): every pixel quantity of a figure is in logical pixels,
    the window is this size, and world geometry sized from logical pixels scales with it."""
    k = style.SCALE
    if k == 1.0:
        return int(size[0]), int(size[1])
    return int(round(size[0] * k)), int(round(size[1] * k))


def _scale_widths(plotter) -> None:
    """At ``--scale`` k ≠ 1, VTK line widths and point sizes (screen pixels) × k, once per actor."""
    k = style.SCALE
    if k == 1.0:
        return
    for actor in list(plotter.renderer.actors.values()):
        if getattr(actor, "_bsviz_scaled", False) or not hasattr(actor, "GetProperty"):
            continue
        prop = actor.GetProperty()
        if hasattr(prop, "SetLineWidth"):
            prop.SetLineWidth(prop.GetLineWidth() * k)
            prop.SetPointSize(prop.GetPointSize() * k)
        try:
            actor._bsviz_scaled = True
        except AttributeError:
            pass


def _pow2(n: int) -> int:
    """The power of two ≥ ``n``: with such a window every viewport fraction ``w / W`` is exact in
    binary, so a figure renders the same pixels whatever the window's earlier figures made it
    (with 727/779 one tick label moved a pixel)."""
    return 1 << max(int(n) - 1, 1).bit_length()


def snapshot(plotter) -> np.ndarray:
    """Render ``plotter`` once and return its RGB image (height, width, 3); a shared plotter's
    image is cropped to the size it was set up for."""
    _scale_widths(plotter)
    plotter.suppress_rendering = False
    if plotter is _SHARED.get("plotter") and not plotter._first_time:
        plotter.render()  # and read back only the figure's corner of the window
        return _front_pixels(plotter, *_SHARED["size"])
    plotter.render()  # a new plotter's first render is the screenshot's (PyVista's first show)
    image = plotter.screenshot(return_img=True)
    if plotter is _SHARED.get("plotter"):
        w, h = _SHARED["size"]
        image = image[image.shape[0] - h :, :w]
    return np.ascontiguousarray(image)


def _front_pixels(plotter, w: int, h: int) -> np.ndarray:
    """The RGB pixels of the window's lower-left ``w`` × ``h`` corner, top row first, from the
    front buffer as ``screenshot`` reads them, without copying the rest of the window (up to
    2048 × 2048 for a 400 × 440 flip-book frame: 1–13 ms a read-back here)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkUnsignedCharArray

    data = vtkUnsignedCharArray()
    window = plotter.render_window
    window.MakeCurrent()
    window.GetPixelData(0, 0, w - 1, h - 1, 1, data, 0)
    return np.ascontiguousarray(vtk_to_numpy(data).reshape(h, w, 3)[::-1])


def lift(points: np.ndarray, z: float) -> np.ndarray:
    p = np.asarray(points, dtype=float)
    if p.shape[1] == 3:
        return p
    return np.column_stack([p, np.full(len(p), z)])


def pattern_of(layer: Polyline) -> tuple[float, ...] | None:
    """The dash pattern (pixels) of a polyline layer, or None for a solid line."""
    name = getattr(layer, "linestyle", None) or ("dashed" if layer.dashed else "solid")
    if name != "solid" and name not in DASH_PATTERNS:
        raise ValueError(f"linestyle {name!r}: use 'solid', 'dashed' or 'dashdot'")
    return DASH_PATTERNS.get(name)


def dash_pattern(points: np.ndarray, pattern, unit: float = 1.0) -> list[np.ndarray]:
    """Split a polyline into its "on" pieces for ``pattern`` (pixel lengths × ``unit``).

    The pattern runs on along the whole polyline, through its vertices, so a dash that meets a
    join bends with the line instead of breaking there.
    """
    points = np.asarray(points, dtype=float)
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    total = s[-1]
    if total == 0:
        return []
    lengths = np.asarray(pattern, dtype=float) * unit
    period = lengths.sum()
    reps = int(np.ceil(total / period)) + 1
    edges = np.concatenate([[0.0], np.cumsum(np.tile(lengths, reps))])
    starts, stops = edges[:-1:2], edges[1::2]
    keep = starts < total
    starts, stops = starts[keep], np.minimum(stops[keep], total)
    out = []
    for a, b in zip(starts, stops, strict=True):
        inner = np.flatnonzero((s > a) & (s < b))
        ts = np.concatenate([[a], s[inner], [b]])
        out.append(
            np.column_stack([np.interp(ts, s, points[:, k]) for k in range(points.shape[1])])
        )
    return out


def dashes(points: np.ndarray, dash: float, gap: float) -> list[np.ndarray]:
    """Split a polyline into dashes of length ``dash`` separated by ``gap`` (data units)."""
    return dash_pattern(points, (dash, gap))


def lines_mesh(polylines: list[np.ndarray]) -> pv.PolyData:
    pts = np.concatenate(polylines)
    cells = []
    k = 0
    for pl in polylines:
        cells.append(np.concatenate([[len(pl)], np.arange(k, k + len(pl))]))
        k += len(pl)
    return pv.PolyData(pts, lines=np.concatenate(cells))


def _faces(tris: np.ndarray) -> np.ndarray:
    return np.column_stack([np.full(len(tris), 3), tris]).ravel()


def stroke_mesh(polylines: list[np.ndarray], half_width: float, miter_limit: float = 3.0):
    """Plane polylines (k, 3) as triangles ``2 half_width`` wide (data units), mitred joins.

    Each polyline is one strip: at an interior vertex both sides move along the bisector of the
    two segment normals by ``half_width / cos(θ/2)`` (at most ``miter_limit · half_width``), so
    consecutive segments share their edge and no slit opens at the join. Returns
    (points, triangles) or None when there is nothing to draw.
    """
    all_pts, all_tris, base = [], [], 0
    for P in polylines:
        P = np.asarray(P, dtype=float)
        if len(P) > 1:
            step = np.linalg.norm(np.diff(P[:, :2], axis=0), axis=1)
            P = P[np.concatenate([[True], step > 1e-12 * max(half_width, 1e-300)])]
        if len(P) < 2:
            continue
        t = np.diff(P[:, :2], axis=0)
        t /= np.linalg.norm(t, axis=1, keepdims=True)
        n = np.column_stack([-t[:, 1], t[:, 0]])
        m = np.vstack([n[:1], n[:-1] + n[1:], n[-1:]])
        norm = np.linalg.norm(m, axis=1, keepdims=True)
        m = np.where(norm > 1e-9, m / np.maximum(norm, 1e-300), np.vstack([n, n[-1:]]))
        seg_n = np.vstack([n, n[-1:]])
        cos = np.abs(np.sum(m * seg_n, axis=1))
        length = half_width / np.maximum(cos, 1.0 / miter_limit)
        off = m * length[:, None]
        left = P.copy()
        right = P.copy()
        left[:, :2] += off
        right[:, :2] -= off
        k = len(P)
        pts = np.empty((2 * k, 3))
        pts[0::2], pts[1::2] = left, right
        i = np.arange(k - 1)
        a, b, c, d = 2 * i, 2 * i + 1, 2 * i + 2, 2 * i + 3
        tris = np.concatenate([np.column_stack([a, b, c]), np.column_stack([b, d, c])])
        all_pts.append(pts)
        all_tris.append(tris + base)
        base += 2 * k
    if not all_pts:
        return None
    return pv.PolyData(np.concatenate(all_pts), faces=_faces(np.concatenate(all_tris)))


def ring_mesh(centers, radius, inner=0.0, axes=None, n: int = 40) -> pv.PolyData:
    """Every circle of a marker layer as one triangle mesh, built in numpy.

    ``radius``/``inner`` (scalars or one per centre): outer and inner radius; ``inner == 0``
    gives a disc. ``axes`` = (u, v), two orthonormal vectors spanning the circles' plane (default
    the x–y plane; the 3-D renderer passes the camera's right and up vectors, so rings face the
    viewer). ≈1 ms for 100 rings, against 110–160 ms for one ``pv.Disc`` each merged.
    """
    C = np.atleast_2d(np.asarray(centers, dtype=float))
    m = len(C)
    R = np.broadcast_to(np.asarray(radius, dtype=float), (m,))
    r_in = np.broadcast_to(np.asarray(inner, dtype=float), (m,))
    u, v = (np.eye(3)[0], np.eye(3)[1]) if axes is None else (np.asarray(a, float) for a in axes)
    ang = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    circle = np.cos(ang)[:, None] * u + np.sin(ang)[:, None] * v  # (n, 3)
    outer = C[:, None, :] + R[:, None, None] * circle  # (m, n, 3)
    j = np.arange(n)
    jn = (j + 1) % n
    if np.all(r_in <= 0):
        pts = np.concatenate([C[:, None, :], outer], axis=1).reshape(-1, 3)  # centre first
        off = (np.arange(m) * (n + 1))[:, None]
        tris = np.stack([np.zeros(n, int) + off, 1 + j + off, 1 + jn + off], axis=-1)
    else:
        ring_in = C[:, None, :] + np.maximum(r_in, 0)[:, None, None] * circle
        pts = np.concatenate([outer, ring_in], axis=1).reshape(-1, 3)
        off = (np.arange(m) * 2 * n)[:, None]
        a, b, c, d = j + off, jn + off, n + j + off, n + jn + off
        tris = np.concatenate([np.stack([a, b, c], -1), np.stack([b, d, c], -1)], axis=1)
    return pv.PolyData(pts, faces=_faces(tris.reshape(-1, 3)))


def screen_text(
    plotter, text, px, py, size, color, halign="center", valign="center", angle=0.0,
    line_spacing=None,
):  # fmt: skip
    """Text at logical pixel (``px``, ``py``) of font ``size``; at ``--scale`` k both × k;
    ``line_spacing`` the pitch of its lines in VTK's factor (None: VTK's 1.1)."""
    k = style.SCALE
    px, py = px * k, py * k
    actor = plotter.add_text(
        text, position=(px, py), font_size=size, color=color, font_file=FONT_FILE
    )
    prop = actor.GetTextProperty()
    if k != 1.0:  # PyVista sets the VTK size to twice font_size
        prop.SetFontSize(int(round(2 * size * k)))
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
    if line_spacing is not None:
        prop.SetLineSpacing(line_spacing)
    actor.SetPosition(px, py)
    return actor


def ticks(lim, ticks):
    if ticks is not None:
        return [t for t in ticks if lim[0] - 1e-9 <= t <= lim[1] + 1e-9]
    return list(matplotlib.ticker.MaxNLocator(7).tick_values(*lim))


def tick_text(v: float) -> str:
    """A tick value as text, with a real minus sign (U+2212) as matplotlib writes it."""
    return (f"{v:g}" if abs(v) >= 1e-12 else "0").replace("-", "\u2212")


def ring(center, radius, inner, n=40) -> pv.PolyData:
    return ring_mesh([center], radius, inner, n=n)


def add_polyline(plotter, layer: Polyline, points: np.ndarray, dashes) -> None:
    """Draw ``layer`` through ``points`` (world coordinates) as VTK lines: closed if asked, and
    split by ``dashes(points, pattern)`` into pieces of fixed pixel length when not solid.

    The 3-D renderer uses it; the width is scaled by :data:`LINE_SCALE` for SSAA and is at least
    :data:`MIN_WIDTH` pixels.
    """
    if layer.closed:
        points = np.vstack([points, points[:1]])
    pattern = pattern_of(layer)
    lines = [points] if pattern is None else _call_dashes(dashes, points, pattern)
    if lines:
        plotter.add_mesh(
            lines_mesh(lines),
            color=layer.color,
            line_width=max(layer.width, MIN_WIDTH) * LINE_SCALE,
            opacity=layer.opacity,
            lighting=False,
        )


def _call_dashes(dashes, points, pattern):
    code = getattr(dashes, "__code__", None)
    if code is not None and code.co_argcount < 2:  # a dasher of the one-argument form
        return dashes(points)
    return dashes(points, pattern)


def add_stroke(plotter, layer: Polyline, points: np.ndarray, unit: float) -> None:
    """Draw a plane polyline layer as one triangle mesh of exact pixel width.

    ``points`` in world coordinates (k, 3), ``unit`` world units per pixel. Width at least
    :data:`MIN_WIDTH` pixels; dashes and dash-dots from :data:`DASH_PATTERNS` in pixels.
    """
    if layer.closed:
        points = np.vstack([points, points[:1]])
    pattern = pattern_of(layer)
    pieces = [points] if pattern is None else dash_pattern(points, pattern, unit)
    width = max(float(layer.width), MIN_WIDTH)
    mesh = stroke_mesh(pieces, width / 2 * unit)
    if mesh is not None:
        plotter.add_mesh(mesh, color=layer.color, opacity=layer.opacity, lighting=False)
