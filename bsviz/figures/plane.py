"""Plane scenes of a control polygon and its curve, labelled as Cao's figures label them.

The polygon red and dashed with its points P_i outside the angle at each vertex, the curve navy,
the knots S(t_j) on it as hollow dark-cyan circles labelled t_j off the polygon. The lessons
``cao_courbes`` and ``cao_approximation`` build their scenes and graphs from these.
"""

from __future__ import annotations

import numpy as np

from bsviz.figures import style
from bsviz.figures.description import Label, Markers, Panel, Polyline, Scene, Series, View2D
from bsviz.figures.layout import normal_offsets, outward_offsets, subscript
from bsviz.geometry.basis import basis_functions
from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.knots import span_samples

__all__ = [
    "PER_SPAN",
    "basis_panel",
    "curve_layer",
    "knot_layers",
    "plane_view",
    "polygon_layers",
    "spline_scene",
    "sum_series",
    "vertex_offsets",
]

PER_SPAN = 48  # curve samples per knot span


def vertex_offsets(P: np.ndarray, closed: bool, distance: float = 26.0):
    """Pixel offsets that put each vertex label outside the polygon's angle at that vertex.

    The direction is minus the sum of the unit vectors to the neighbours (the outer bisector);
    an end point looks away from its one neighbour; a straight vertex uses the outward normal.
    """
    centroid = P.mean(axis=0)
    fallback = outward_offsets(P, centroid, distance)
    n = len(P)
    out = []
    for i, p in enumerate(P):
        near = [j for j in (i - 1, i + 1) if closed or 0 <= j < n]
        units = [(P[j % n] - p) / max(np.linalg.norm(P[j % n] - p), 1e-12) for j in near]
        d = -np.sum(units, axis=0)
        if np.linalg.norm(d) < 0.2:  # nearly straight: the side's normal, away from the centroid
            d = np.array([-units[0][1], units[0][0]])
            if np.dot(d, p - centroid) < 0:
                d = -d
        norm = np.linalg.norm(d)
        if norm < 1e-12:
            out.append(fallback[i])
            continue
        d = d / norm
        out.append((float(d[0] * distance), float(d[1] * distance)))
    return out


def polygon_layers(P: np.ndarray, closed: bool = False, labels: bool = True):
    """The control polygon (red dashed), its points (hollow red circles) and labels P_i."""
    layers = [
        Polyline(P, color=style.CONTROL, width=1.8, dashed=True, closed=closed, role="polygon"),
        Markers(P, color=style.CONTROL, size=14, role="control_points"),
    ]
    if labels:
        for i, (p, off) in enumerate(zip(P, vertex_offsets(P, closed), strict=True)):
            layers.append(
                Label(p, "P" + subscript(i), color=style.CONTROL, offset=off, role="control_label")
            )
    return layers


def knot_layers(curve: BSplineCurve, closed: bool = False):
    """Hollow dark-cyan circles at the curve points S(t_j) of the distinct knots of the domain,
    labelled t_j (a knot of multiplicity r > 1 by all its indices, t_j = … = t_{j+r−1}, as the
    text writes the clamped ends; on a closed curve the seam is labelled once, t_k = t_{n+k}).

    Each label sits on the curve's normal, on the side away from the nearest control point, so
    it falls off the polygon (inside a closed curve, on the concave side of a bend).
    """
    a, b = curve.domain
    T, P = curve.knots, curve.control_points
    values = [u for u in np.unique(T) if a <= u <= b]
    first = [int(np.flatnonzero(T == u)[0]) for u in values]
    points = curve(values)
    tangents = curve.derivative_values(values)
    layers = [Markers(points, color=style.KNOT, size=11, role="knots")]
    # a repeated knot names all its indices, as the text states the clamping condition
    # t₀ = t₁ = … = t_k: "t₀ = … = t₃" (two: "t₃ = t₄")
    counts = [int(np.count_nonzero(T == u)) for u in values]
    texts = [
        "t" + subscript(j)
        if r == 1
        else f"t{subscript(j)} = t{subscript(j + 1)}"
        if r == 2
        else f"t{subscript(j)} = … = t{subscript(j + r - 1)}"
        for j, r in zip(first, counts, strict=True)
    ]
    if closed:
        texts[0] = f"{texts[0]} = {texts[-1]}"
        points, tangents, texts = points[:-1], tangents[:-1], texts[:-1]
    centroid = P.mean(axis=0)
    for p, d, text in zip(points, tangents, texts, strict=True):
        near = P[np.argmin(np.linalg.norm(P - p, axis=1))]
        away = near if np.linalg.norm(p - near) > 1e-9 else 2 * p - centroid
        (off,) = normal_offsets([p], [d], away, 22.0)
        layers.append(Label(p, text, color=style.KNOT, size=14, offset=off, role="knot_label"))
    return layers


def curve_layer(points: np.ndarray, **kw) -> Polyline:
    """The curve through ``points``: navy and 3 px wide unless ``kw`` says otherwise."""
    return Polyline(points, color=kw.pop("color", style.CURVE), width=kw.pop("width", 3.0), **kw)


#: Pixels over the plot of a titleless plane view: the air a marker or label on the plot's top
#: edge needs, as Hovey's curves keep (``curves.TOP_MARGIN``), not the default 60-px white band.
TOP_MARGIN = 26


def plane_view(xlim, ylim, step: float = 1.0) -> View2D:
    """A plane view with ticks every ``step`` inside the limits, :data:`TOP_MARGIN` px of air
    over it (every label is placed inside the plot), its labels placed off the horizontal grid
    lines."""

    def ticks(lim):
        lo, hi = np.ceil(lim[0] / step) * step, np.floor(lim[1] / step) * step
        return [float(v) for v in np.arange(lo, hi + step / 2, step)]

    return View2D(
        xlim=xlim,
        ylim=ylim,
        xticks=ticks(xlim),
        yticks=ticks(ylim),
        top_margin=TOP_MARGIN,
        labels_off_grid=True,
    )


def spline_scene(
    curve: BSplineCurve,
    view: View2D,
    size=(1000, 800),
    closed: bool = False,
    n_labels: int | None = None,
    extra=(),
) -> Scene:
    """Polygon, curve sampled ``PER_SPAN`` times a span over its domain, knots on the curve."""
    P = curve.control_points[: n_labels or curve.n_control]
    t = curve.sample(PER_SPAN)
    layers = [
        *extra,
        *polygon_layers(P, closed=closed),
        curve_layer(curve(t), role="curve"),
        *knot_layers(curve, closed),
    ]
    return Scene(layers, view, size=size)


def b_label(i, k) -> str:
    """The legend entry B_{i,k}."""
    return rf"$B_{{{i},{k}}}$"


def sum_series(t, values, label=r"$\Sigma_i\, B_{i,k}$") -> Series:
    """The sum of the basis functions, black and dotted (1 where the basis is complete)."""
    return Series(t, values, label=label, color=style.SUM, linestyle=":", linewidth=2.0, role="sum")


def basis_panel(knots, k: int, xlim, title=None) -> Panel:
    """Every B_{i,k} of ``knots`` (Cao's notation: degree k) and their sum, on one panel."""
    t = span_samples(knots, 64)
    B = basis_functions(knots, k, t)
    series = [
        Series(t, B[:, i], label=b_label(i, k), index=i, meta={"i": i, "k": k})
        for i in range(B.shape[1])
    ]
    # \Sigma_i, not \sum_i: mathtext sets \sum's index under it, into the legend's next row
    series.append(sum_series(t, B.sum(axis=1), rf"$\Sigma_i\, B_{{i,{k}}}$"))
    return Panel(
        series,
        ylabel=rf"$B_{{i,{k}}}(t)$",
        xlim=xlim,
        ylim=(-0.06, 1.12),
        xticks=[float(v) for v in np.arange(np.ceil(xlim[0]), xlim[1] + 0.01)],
        yticks=[0, 0.5, 1],
        legend=True,
        title=title,
        knots=[float(v) for v in knots],
    )
