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
from bsviz.figures.config import (
    MAX_GRID_POINTS,
    net_array,
    samples_per_vector,
    surface_options,
)
from bsviz.figures.description import Markers, Polyline, Scene, Surface, View3D
from bsviz.figures.style import NET as CONTROL
from bsviz.figures.style import PATCH_COLORS
from bsviz.geometry.surface import BSplineSurface, DirectionError

__all__ = [
    "PATCH_COLORS",
    "grid_points",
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


def _limits(options: dict, key: str, points: np.ndarray, axis: int):
    if key in options:
        return options[key]
    lo, hi = float(points[..., axis].min()), float(points[..., axis].max())
    if hi - lo < 1e-12:
        lo, hi = lo - 0.5, hi + 0.5
    return lo, hi


def _patch_weights(options: dict, nets: list[np.ndarray]) -> list:
    if "weights" not in options:
        return [None] * len(nets)
    w = options["weights"]
    if len(nets) == 1:
        return [w]
    if not isinstance(w, list) or len(w) != len(nets):
        raise BsvizError(f"key 'weights' needs one [t][u] grid per patch ({len(nets)})")
    return list(w)


def surfaces_from_config(config: dict) -> list[BSplineSurface]:
    """The patches of a ``view_bspline`` dictionary of class ``surface``.

    ``coefficients`` is the net as [t-rows][u-columns][x, y, z] (Table 5.2 layout), or a list
    of such nets sharing the knot vectors and degrees (a multi-patch shape, bsviz extension);
    ``weights`` (optional) one positive weight per control point (Hovey eq. 4.2). Knot counts
    follow Hovey eq. 5.4–5.5; ``ncp``, if given, must be the number of control points of the
    whole net (Hovey's files: 12 for a 4 × 3 net). Every key is checked first
    (:func:`bsviz.figures.config.surface_options`).
    """
    options = surface_options(config)
    nets = net_array(options["coefficients"])
    ncp = options.get("ncp")
    total = sum(P.shape[0] * P.shape[1] for P in nets)
    if ncp is not None and ncp != total:
        shapes = " + ".join(f"{P.shape[0]} × {P.shape[1]}" for P in nets)
        raise BsvizError(
            f"key 'ncp' is {ncp} but the net has {shapes} = {total} control points; "
            "fix 'ncp' or drop it"
        )
    patches = []
    for k, (net, weights) in enumerate(zip(nets, _patch_weights(options, nets), strict=True)):
        try:
            patches.append(
                BSplineSurface(
                    options["knot_vector_t"],
                    options["knot_vector_u"],
                    options["degree_t"],
                    options["degree_u"],
                    net,
                    weights,
                )
            )
        except BsvizError as exc:
            where = f"patch {k}: " if len(nets) > 1 else ""
            key = "weights" if "weight" in str(exc) else "coefficients"
            if isinstance(exc, DirectionError):
                prefix = "knot_vector" if exc.part == "knots" else "degree"
                key = f"{prefix}_{exc.direction}"
            raise BsvizError(f"key '{key}': {where}{exc}") from None
    return patches


def grid_points(patches: Sequence[BSplineSurface], nbi: int) -> int:
    """How many evaluation points :meth:`BSplineSurface.grid` makes for ``patches`` at ``nbi``."""
    return sum(
        samples_per_vector(p.knots_t, nbi) * samples_per_vector(p.knots_u, nbi) for p in patches
    )


def surface_scene_from_config(
    config: dict,
    *,
    size: tuple[int, int] = (900, 900),
    box_aspect: tuple[float, float, float] = (4.0, 4.0, 3.0),
    zoom: float = 1.0,
) -> Scene:
    """The scene of a ``view_bspline`` dictionary of class ``surface`` (Hovey's schema).

    Keys used: coefficients, weights, knot_vector_t, knot_vector_u, degree_t, degree_u, ncp,
    nbi (default 2), control_points_shown (default true), control_net_shown (false),
    evaluation_points_shown (true), surface_triangulation (true: draw the surface; false:
    points and net only), surface_triangulation_alpha (opacity, 0.6), camera-elevation (30),
    camera-azimuth (−60), xlim/ylim/zlim (default: the net's range), xticks/yticks/zticks,
    xlabel/ylabel/zlabel, colors (patch colours), title; the rest as in
    :data:`bsviz.figures.config.SCHEMA`. The evaluation grid is counted before it is made (at
    most :data:`~bsviz.figures.config.MAX_GRID_POINTS` points). Raises
    :class:`~bsviz.errors.BsvizError` with a one-line message on a bad value.
    """
    options = surface_options(config)
    patches = surfaces_from_config(config)
    nbi = options.get("nbi", 2)
    points = grid_points(patches, nbi)
    if points > MAX_GRID_POINTS:
        raise BsvizError(
            f"the surface asks for {points:,} evaluation points; the limit is "
            f"{MAX_GRID_POINTS:,}: lower 'nbi' (now {nbi}) or use fewer knots or patches"
        )
    layers = patch_layers(
        patches,
        nbi,
        options.get("colors"),
        surface=options.get("surface_triangulation", True),
        control_points=options.get("control_points_shown", True),
        control_net=options.get("control_net_shown", False),
        evaluation_points=options.get("evaluation_points_shown", True),
        opacity=options.get("surface_triangulation_alpha", 0.6),
    )
    P = np.concatenate([p.net.reshape(-1, 3) for p in patches])
    view = View3D(
        xlim=_limits(options, "xlim", P, 0),
        ylim=_limits(options, "ylim", P, 1),
        zlim=_limits(options, "zlim", P, 2),
        elevation=options.get("camera-elevation", 30.0),
        azimuth=options.get("camera-azimuth", -60.0),
        xticks=options.get("xticks"),
        yticks=options.get("yticks"),
        zticks=options.get("zticks"),
        zoom=zoom,
        box_aspect=tuple(box_aspect),
        xlabel=options.get("xlabel", "x"),
        ylabel=options.get("ylabel", "y"),
        zlabel=options.get("zlabel", "z"),
    )
    return Scene(layers=layers, view=view, size=size, title=options.get("title"))
