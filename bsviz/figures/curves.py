"""Figure descriptions of curves in the plane, shared by the lessons and ``bsviz view``.

Hovey's conventions (ch. 2): the curve navy, the control polygon red and dashed with hollow
points, each distinct knot a hollow dark-cyan circle on the curve labelled T_i with the index of
its first occurrence. No drawing imports: this builds :class:`~bsviz.figures.description.Scene`
data.
"""

from __future__ import annotations

from functools import partial

import numpy as np

from bsviz.errors import BsvizError
from bsviz.figures.config import ViewConfig
from bsviz.figures.description import (
    EditableCurve,
    Graph,
    Label,
    Markers,
    Panel,
    Polyline,
    Scene,
    Series,
    View2D,
)
from bsviz.figures.layout import Frame2D, normal_offsets, outward_offsets, subscript
from bsviz.figures.style import CONTROL, CURVE, KNOT, SAMPLE
from bsviz.geometry.basis import basis_functions
from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.fit import interpolate
from bsviz.geometry.knots import distinct_knots, span_samples

SAMPLE_ROLES = ("samples", "sample_centres")
#: Pixels above the plot of a curve scene: half the top tick label (13 px at font 13) and the
#: 12 px of air the canvas keeps below its axis title, not a 60-px band (labels stay inside the
#: plot, a marker on its top edge reaches 10 px above it).
TOP_MARGIN = 26


def evaluation_parameters(knots, nbi: int = 5) -> np.ndarray:
    """2^nbi evaluation intervals on each non-empty span (Hovey's ``nbi``), knots included."""
    return span_samples(knots, 2**nbi)


def nice_limits(points, margin: float = 0.08) -> tuple[tuple, tuple]:
    """Square-ish data limits around ``points`` with a margin (for files that give no xlim/ylim)."""
    P = np.asarray(points, dtype=float)
    lo, hi = P.min(axis=0), P.max(axis=0)
    pad = margin * max(float((hi - lo).max()), 1e-9)
    return (lo[0] - pad, hi[0] + pad), (lo[1] - pad, hi[1] + pad)


def knot_layers(curve: BSplineCurve, label_distance: float = 30.0) -> list:
    """Hollow dark-cyan circles at each distinct knot of the domain, labelled T_i."""
    a, b = curve.domain
    values, _, first = distinct_knots(curve.knots)
    keep = (values >= a) & (values <= b)
    values, first = values[keep], first[keep]
    points = curve(values)
    tangents = curve.derivative_values(values, 1) if curve.degree > 0 else np.zeros_like(points)
    center = curve.control_points.mean(axis=0)
    offsets = normal_offsets(points, tangents, center=center, distance=label_distance)
    ends = outward_offsets(points, center=center, distance=label_distance)
    offsets[0], offsets[-1] = ends[0], ends[-1]  # the end normals may run along the frame
    layers: list = [Markers(points, color=KNOT, size=20, role="knots")]
    for p, i, off in zip(points, first, offsets, strict=True):
        layers.append(
            Label(p, f"T{subscript(int(i))}", color=KNOT, size=17, offset=off, role="knot_label")
        )
    return layers


def curve_scene(
    curve: BSplineCurve,
    *,
    nbi: int = 5,
    knots_shown: bool = True,
    control_points_shown: bool = True,
    xlim: tuple[float, float] | None = None,
    ylim: tuple[float, float] | None = None,
    xticks: list[float] | None = None,
    yticks: list[float] | None = None,
    title: str | None = None,
    size: tuple[int, int] = (900, 800),
) -> Scene:
    """A plane B-spline curve as Hovey draws it (Figs. 2.1–2.5)."""
    if curve.dim != 2:
        raise BsvizError("plane scenes need 2-D control points [x, y]")
    t = evaluation_parameters(curve.knots[curve.degree : curve.n_control + 1], nbi)
    points = curve(t)
    P = curve.control_points
    layers: list = []
    if control_points_shown:
        layers.append(Polyline(P, color=CONTROL, width=1.5, dashed=True, role="polygon"))
    layers.append(Polyline(points, color=CURVE, width=4.0, role="curve"))
    if control_points_shown:
        layers.append(Markers(P, color=CONTROL, size=14, role="control_points"))
    if knots_shown:
        layers.extend(knot_layers(curve))
    if xlim is None or ylim is None:
        auto_x, auto_y = nice_limits(np.vstack([P, points]))
        xlim, ylim = xlim or auto_x, ylim or auto_y
    look = dict(nbi=nbi, knots_shown=knots_shown, control_points_shown=control_points_shown)
    look |= dict(xlim=xlim, ylim=ylim, xticks=xticks, yticks=yticks, title=title, size=size)
    editable = EditableCurve(curve, partial(curve_scene, **look))
    view = View2D(xlim, ylim, xticks, yticks, top_margin=TOP_MARGIN)
    return Scene(layers, view, size=size, title=title, editable=editable)


def moved_control_point(scene: Scene, index: int, point) -> Scene:
    """The scene of the same curve with control point ``index`` moved to ``point``.

    This is the update behind ``bsviz show``'s dragging: curve, polygon and knot markers follow.
    """
    if scene.editable is None:
        raise BsvizError("this figure has no movable control points")
    return scene.editable.moved(index, point)


def basis_graph(knots, degree: int, nbi: int = 5) -> Graph:
    """Every N_i^p of a knot vector on one axes (Hovey's ``class: basis`` files)."""
    t = evaluation_parameters(knots, nbi)
    N = basis_functions(knots, degree, t)
    series = [
        Series(t, N[:, i], label=rf"$N_{{{i}}}^{{{degree}}}$", index=i) for i in range(N.shape[1])
    ]
    panel = Panel(
        series,
        ylabel=rf"$N_i^{{{degree}}}(t)$",
        ylim=(-0.06, 1.1),
        yticks=[0, 0.5, 1],
        xticks=[float(k) for k in np.unique(knots)],
        legend=True,
        legend_columns=2 if N.shape[1] > 12 else 1,
        knots=[float(k) for k in knots],
    )
    return Graph([panel], size=(10.0, 3.8))


SAMPLE_HALF = 17.0  # pixels from a sample's centre to a corner of its diamond


def sample_marks(samples, scale: float) -> list:
    """Hovey's sample marks (Fig. 3.1): an orange '+' in a diamond outline, ``scale`` data units
    per pixel, so they stay distinct from the round control-point and knot rings they enclose."""
    h = SAMPLE_HALF * scale
    layers: list = []
    for x, y in np.asarray(samples, dtype=float):
        diamond = np.array([[x + h, y], [x, y + h], [x - h, y], [x, y - h], [x + h, y]])
        layers.append(Polyline(diamond, color=SAMPLE, width=2.5, role="samples"))
        for d in ((h / 2, 0.0), (0.0, h / 2)):
            arm = np.array([[x - d[0], y - d[1]], [x + d[0], y + d[1]]])
            layers.append(Polyline(arm, color=SAMPLE, width=2.5, role="sample_plus"))
    return layers


def curvefit_scene(samples, degree: int, method: str = "chord", **view) -> Scene:
    """Interpolation of sample points (Hovey ch. 3): samples, interpolant, polygon and knots."""
    curve = interpolate(samples, degree, parameters=method, knots="average")
    scene = curve_scene(curve, **view)
    scale = Frame2D.fit(scene.view, scene.size, scene.title).scale
    scene.layers[2:2] = sample_marks(samples, scale)
    return scene


def config_content(cfg: ViewConfig, size: tuple[int, int] | None = None):
    """The figure of one ``view_bspline`` file (classes basis, curve, curvefit, surface);
    ``size``, if given, the canvas of a curve or curvefit scene (default: ``curve_scene``'s)."""
    view = {
        "nbi": cfg.nbi,
        "xlim": cfg.xlim,
        "ylim": cfg.ylim,
        "xticks": cfg.xticks,
        "yticks": cfg.yticks,
        "knots_shown": cfg.knots_shown,
        "control_points_shown": cfg.control_points_shown,
        "title": cfg.title,
    }
    if size is not None:
        view["size"] = tuple(size)
    if cfg.kind == "basis":
        graph = basis_graph(cfg.knots, cfg.degree, cfg.nbi)
        panel = graph.panels[0]
        if cfg.xticks is not None:
            panel.xticks = cfg.xticks
        if cfg.xlim is not None:
            panel.xlim = cfg.xlim
        if cfg.title:
            panel.title = cfg.title
        return graph
    if cfg.kind == "curve":
        curve = BSplineCurve(cfg.knots, cfg.degree, cfg.coefficients, cfg.weights)
        scene = curve_scene(curve, **view)
    elif cfg.kind == "curvefit":
        scene = curvefit_scene(cfg.samples, cfg.degree, cfg.time_method, **view)
        if not cfg.samples_shown:
            scene.layers = [
                la for la in scene.layers if getattr(la, "role", "") not in SAMPLE_ROLES
            ]
    elif cfg.kind == "surface":
        from bsviz.figures.surfaces import surface_scene_from_config

        try:
            return surface_scene_from_config(cfg.raw)
        except BsvizError as exc:
            raise BsvizError(f"{cfg.source}: {exc}") from None
    else:
        raise BsvizError(f"{cfg.source}: class {cfg.kind!r} is not supported by 'bsviz view'")
    scene.view.xlabel, scene.view.ylabel = cfg.xlabel, cfg.ylabel
    return scene
