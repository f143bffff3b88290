"""Scenes of B-spline surfaces as data: patches, nets, control and evaluation points, views.

The support of lesson ``hovey_5_surfaces`` and of ``bsviz view FILE.json`` for class
``surface``. Each patch is sampled on Hovey's evaluation grid (2^nbi intervals per knot span,
:meth:`~bsviz.geometry.surface.BSplineSurface.grid`) of S(t, u) = Σ_i Σ_j N_i^p(t) N_j^q(u) P_ij
(Hovey eq. 5.8) and drawn as a structured grid: semi-transparent, light isoparametric lines,
evaluation points as small navy dots, control points as hollow red circles, the net (rows and
columns of P_ij) as dashed red lines. No drawing imports: the scenes are rendered by
:mod:`bsviz.render`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from bsviz.errors import BsvizError
from bsviz.figures.description import Markers, Polyline, Scene, Surface, View3D
from bsviz.figures.style import NET as CONTROL
from bsviz.figures.style import PATCH_COLORS
from bsviz.geometry.surface import BSplineSurface, DirectionError

__all__ = [
    "PATCH_COLORS",
    "net_polylines",
    "patch_layers",
    "surface_scene",
    "surfaces_from_config",
    "surface_scene_from_config",
]


def net_polylines(net) -> list[np.ndarray]:
    """The control net as polylines: every row P_i,· (along u) and every column P_·,j (along t)."""
    P = np.asarray(net, dtype=float)
    return [P[i] for i in range(P.shape[0])] + [P[:, j] for j in range(P.shape[1])]


def patch_layers(
    patches: Sequence[BSplineSurface],
    nbi: int,
    colors: Sequence[str] | None = None,
    *,
    surface: bool = True,
    control_points: bool = True,
    control_net: bool = False,
    evaluation_points: bool = True,
    isolines: bool = True,
    opacity: float | Sequence[float] = 0.6,
) -> list:
    """Layers for ``patches``: surfaces first, then nets and control points (drawn on top).

    Each surface is evaluated at 2^nbi intervals per knot span in t and u (Hovey eq. 5.8) and
    carries its unit normals (limits at collapsed control points, so shading stays finite).
    At nbi ≤ 1 the cells are shaded flat (``faceted``), so a coarse evaluation looks coarse
    (Hovey Fig. 5.3) instead of like one smooth sheet. ``opacity`` is one value for every
    patch or one per patch.
    """
    colors = list(colors or PATCH_COLORS)
    opacities = [float(opacity)] * len(patches) if np.isscalar(opacity) else list(opacity)
    if len(opacities) != len(patches):
        raise BsvizError(f"{len(opacities)} opacities for {len(patches)} patches")
    layers: list = []
    if surface:
        for k, patch in enumerate(patches):
            t, u, points = patch.grid(nbi)
            layers.append(
                Surface(
                    points=points,
                    color=colors[k % len(colors)],
                    opacity=opacities[k],
                    isolines=isolines,
                    points_shown=evaluation_points,
                    normals=patch.normals(t, u),
                    faceted=nbi <= 1,
                    role="surface",
                )
            )
    if control_net:
        for patch in patches:
            for line in net_polylines(patch.net):
                layers.append(Polyline(line, color=CONTROL, width=2.0, dashed=True, role="net"))
    if control_points:
        for patch in patches:
            layers.append(
                Markers(patch.net.reshape(-1, 3), color=CONTROL, size=17, role="control_points")
            )
    return layers


def surface_scene(layers: list, view: View3D, size=(900, 900), title=None) -> Scene:
    """A 3-D scene of the given layers."""
    return Scene(layers=layers, view=view, size=size, title=title)


# -- Hovey's view_bspline files, class "surface" ------------------------------------------------


def _depth(value) -> int:
    d = 0
    while isinstance(value, list | tuple) and value:
        value = value[0]
        d += 1
    return d


def _limits(config: dict, key: str, points: np.ndarray, axis: int):
    if key in config:
        lo, hi = (float(v) for v in config[key])
        if not lo < hi:
            raise BsvizError(f"key '{key}' must be [low, high] with low < high, got {config[key]}")
        return lo, hi
    lo, hi = float(points[..., axis].min()), float(points[..., axis].max())
    if hi - lo < 1e-12:
        lo, hi = lo - 0.5, hi + 0.5
    return lo, hi


def surfaces_from_config(config: dict) -> list[BSplineSurface]:
    """The patches of a ``view_bspline`` dictionary of class ``surface``.

    ``coefficients`` is the net as [t-rows][u-columns][x, y, z] (Table 5.2 layout), or a list
    of such nets sharing the knot vectors and degrees (a multi-patch shape, bsviz extension).
    Knot counts follow Hovey eq. 5.4–5.5.
    """
    if config.get("class") != "surface":
        raise BsvizError(f"class must be 'surface', got {config.get('class')!r}")
    for key in ("coefficients", "degree_t", "degree_u", "knot_vector_t", "knot_vector_u"):
        if key not in config:
            raise BsvizError(f"class 'surface' needs key '{key}'")
    coefficients = config["coefficients"]
    depth = _depth(coefficients)
    if depth == 3:
        nets = [coefficients]
    elif depth == 4:
        nets = list(coefficients)
    else:
        raise BsvizError(
            "key 'coefficients' must be a net [t-rows][u-columns][x, y, z] "
            f"(or a list of nets), got {depth} levels of lists"
        )
    patches = []
    for k, net in enumerate(nets):
        try:
            patches.append(
                BSplineSurface(
                    config["knot_vector_t"],
                    config["knot_vector_u"],
                    config["degree_t"],
                    config["degree_u"],
                    net,
                )
            )
        except BsvizError as exc:
            where = f"patch {k}: " if len(nets) > 1 else ""
            key = "coefficients"
            if isinstance(exc, DirectionError):
                prefix = "knot_vector" if exc.part == "knots" else "degree"
                key = f"{prefix}_{exc.direction}"
            raise BsvizError(f"key '{key}': {where}{exc}") from None
    return patches


def surface_scene_from_config(
    config: dict,
    *,
    size: tuple[int, int] = (900, 900),
    box_aspect: tuple[float, float, float] = (4.0, 4.0, 3.0),
    zoom: float = 1.0,
) -> Scene:
    """The scene of a ``view_bspline`` dictionary of class ``surface`` (Hovey's schema).

    Keys used: coefficients, knot_vector_t, knot_vector_u, degree_t, degree_u, nbi (default 2),
    control_points_shown (default true), control_net_shown (false), evaluation_points_shown
    (true), surface_triangulation (true: draw the surface; false: points and net only),
    camera-elevation (30), camera-azimuth (−60), xlim/ylim/zlim (default: the net's range),
    xticks/yticks/zticks, colors (patch colours), title. Raises
    :class:`~bsviz.errors.BsvizError` with a one-line message on a bad value.
    """
    patches = surfaces_from_config(config)
    nbi = config.get("nbi", 2)
    if isinstance(nbi, bool) or not isinstance(nbi, int) or not 0 <= nbi <= 8:
        raise BsvizError(f"key 'nbi' must be a whole number from 0 to 8, got {nbi!r}")
    layers = patch_layers(
        patches,
        nbi,
        config.get("colors"),
        surface=bool(config.get("surface_triangulation", True)),
        control_points=bool(config.get("control_points_shown", True)),
        control_net=bool(config.get("control_net_shown", False)),
        evaluation_points=bool(config.get("evaluation_points_shown", True)),
    )
    P = np.concatenate([p.net.reshape(-1, 3) for p in patches])

    def ticks(key):
        return [float(v) for v in config[key]] if key in config else None

    view = View3D(
        xlim=_limits(config, "xlim", P, 0),
        ylim=_limits(config, "ylim", P, 1),
        zlim=_limits(config, "zlim", P, 2),
        elevation=float(config.get("camera-elevation", 30.0)),
        azimuth=float(config.get("camera-azimuth", -60.0)),
        xticks=ticks("xticks"),
        yticks=ticks("yticks"),
        zticks=ticks("zticks"),
        zoom=zoom,
        box_aspect=tuple(box_aspect),
    )
    return Scene(layers=layers, view=view, size=size, title=config.get("title"))
