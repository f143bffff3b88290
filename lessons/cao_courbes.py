"""Cao, « Courbes pour la CAO : courbes de Bézier et B-Splines » (FIG. 1–15).

Bézier curves, B-spline basis functions B_{i,k} on knots t_0 ≤ … ≤ t_m, B-spline curves (open,
clamped, periodic) and the spline approximation S_f of a function with its error against the
mesh h. The text gives no coordinates: the control polygons are bsviz's choice, in
``data/cao_*.json``. Notation is the text's: B_{i,k} of degree k, knots t_i, points P_i.
Run on its own: ``python lessons/cao_courbes.py --out DIR``.
"""

from __future__ import annotations

import numpy as np

from bsviz.figures import (
    Graph,
    Label,
    Markers,
    Panel,
    Polyline,
    Scene,
    Series,
    Source,
    View2D,
    figure,
    load_json,
    style,
)
from bsviz.figures.layout import normal_offsets, outward_offsets, subscript
from bsviz.geometry.basis import basis_functions
from bsviz.geometry.casteljau import bezier_curve
from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.fit import spline_approximation
from bsviz.geometry.knots import uniform_knots
from bsviz.geometry.periodic import periodic_curve

SRC = "cao"
PER_SPAN = 48  # curve samples per knot span
BEZIER_SAMPLES = 400
HULL = "#909090"  # the convex hull, and the Bézier curve drawn for comparison

# -- inputs -------------------------------------------------------------------------------------


def control_points(name: str) -> np.ndarray:
    """The control polygon stored in ``data/<name>.json`` (chosen by bsviz)."""
    return np.asarray(load_json(f"{name}.json")["control_points"], dtype=float)


# -- scenes -------------------------------------------------------------------------------------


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
    labelled t_j (index of the knot's first occurrence; on a closed curve the seam is labelled
    once, t_k = t_{n+k}).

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
    texts = ["t" + subscript(j) for j in first]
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
    return Polyline(points, color=kw.pop("color", style.CURVE), width=kw.pop("width", 3.0), **kw)


def plane_view(xlim, ylim, step: float = 1.0) -> View2D:
    """A plane view with ticks every ``step`` inside the limits."""

    def ticks(lim):
        lo, hi = np.ceil(lim[0] / step) * step, np.floor(lim[1] / step) * step
        return [float(v) for v in np.arange(lo, hi + step / 2, step)]

    return View2D(xlim=xlim, ylim=ylim, xticks=ticks(xlim), yticks=ticks(ylim))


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


# -- graphs -------------------------------------------------------------------------------------


def parameters(knots, per_span: int = 64) -> np.ndarray:
    """Parameter values over all of [t_0, t_m], ``per_span`` steps on each non-empty span."""
    T = np.unique(np.asarray(knots, dtype=float))
    pieces = [
        np.linspace(a, b, per_span, endpoint=False) for a, b in zip(T[:-1], T[1:], strict=True)
    ]
    return np.concatenate([*pieces, T[-1:]])


def b_label(i, k) -> str:
    return rf"$B_{{{i},{k}}}$"


def sum_series(t, values, label=r"$\sum_i B_{i,k}$") -> Series:
    return Series(t, values, label=label, color=style.SUM, linestyle=":", linewidth=2.0, role="sum")


def basis_panel(knots, k: int, xlim, title=None) -> Panel:
    t = parameters(knots)
    B = basis_functions(knots, k, t)
    series = [
        Series(t, B[:, i], label=b_label(i, k), index=i, meta={"i": i, "k": k})
        for i in range(B.shape[1])
    ]
    series.append(sum_series(t, B.sum(axis=1), rf"$\sum_i B_{{i,{k}}}$"))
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


# -- the approximated function (cao-11 … cao-15) -----------------------------------------------

F_NAME = "f(x) = cos(2πx)"
F_TEX = r"$f(x) = \cos 2\pi x$"
F2_SUP = 4 * np.pi**2  # ‖f''‖∞ on [0, 1]
DEGREE = 3
CONVERGENCE_N = [10, 20, 40, 80, 160, 320]  # n ≥ 7: the uniform-knot formulas hold


def f(x):
    return np.cos(2 * np.pi * x)


def df(x):
    return -2 * np.pi * np.sin(2 * np.pi * x)


def approximation(n: int):
    return spline_approximation(f, degree=DEGREE, n=n, interval=(0.0, 1.0))


def fitted_slope(h, e) -> float:
    """Least-squares slope of log e against log h."""
    return float(np.polyfit(np.log(h), np.log(e), 1)[0])


def approximation_graph(n: int) -> Graph:
    """f (dotted), S_f (navy), the points (t_i*, f(t_i*)) and below them f − S_f with bounds."""
    s = approximation(n)
    x = parameters(s.knots, 32)
    fx, sx = f(x), s(x)
    err = float(np.abs(fx - sx).max())
    valid, printed = s.error_bound(F2_SUP), s.printed_error_bound(F2_SUP)
    knots = [float(v) for v in np.unique(s.knots)]
    top = Panel(
        [
            Series(
                s.greville,
                s.coefficients,
                label=r"$(t_i^*, f(t_i^*))$",
                color=style.CONTROL,
                marker="o",
                linestyle="--",
                linewidth=1.0,
                role="control",
            ),
            Series(x, fx, label=F_TEX, color=style.SUM, linestyle=":", linewidth=2.2, role="f"),
            Series(
                x,
                sx,
                label=rf"$S_f$, $n = {n}$, $k = {DEGREE}$",
                color=style.CURVE,
                linewidth=2.2,
                role="S_f",
            ),
        ],
        xlabel="$x$",
        ylabel="$y$",
        xlim=(-0.02, 1.02),
        ylim=(-1.25, 1.25),
        xticks=[0, 0.2, 0.4, 0.6, 0.8, 1.0],
        yticks=[-1, -0.5, 0, 0.5, 1],
        legend=True,
        knots=knots,
    )
    scale = 1.35 * max(valid, err)
    bottom = Panel(
        [
            Series(
                x,
                fx - sx,
                label=rf"$f - S_f$ (max {err:.3g})",
                color=style.CURVE,
                linewidth=2.0,
                role="error",
            ),
            *[
                Series(
                    x[[0, -1]],
                    [sgn * valid] * 2,
                    color=style.SUM,
                    linestyle="--",
                    linewidth=1.4,
                    label=(
                        rf"valid bound $\frac{{k+1}}{{24}}h^2\|f''\|_\infty$ = {valid:.3g}"
                        if sgn > 0
                        else None
                    ),
                    role="bound",
                    meta={"bound": valid},
                )
                for sgn in (1, -1)
            ],
            *[
                Series(
                    x[[0, -1]],
                    [sgn * printed] * 2,
                    color=style.basis_color(1),
                    linestyle=":",
                    linewidth=1.8,
                    label=(
                        rf"text's bound $\frac{{h^2}}{{2k^2}}\|f''\|_\infty$ = {printed:.3g}"
                        " (false)"
                        if sgn > 0
                        else None
                    ),
                    role="printed_bound",
                    meta={"bound": printed},
                )
                for sgn in (1, -1)
            ],
        ],
        xlabel="$x$",
        ylabel=r"$f - S_f$",
        xlim=(-0.02, 1.02),
        ylim=(-scale, scale),
        xticks=[0, 0.2, 0.4, 0.6, 0.8, 1.0],
        legend=True,
        knots=knots,
    )
    return Graph([top, bottom], rows=2, size=(10.0, 7.0))


def convergence_graph(norm: str) -> Graph:
    """Errors of S_f and S_f' against h on log-log axes with fitted slopes (norm: linf or l2)."""
    runs = [approximation(n) for n in CONVERGENCE_N]
    h = np.array([s.mesh for s in runs])
    errs = [s.errors(f, df) for s in runs]
    e_f = np.array([e[norm] for e in errs])
    e_d = np.array([e[f"{norm}_derivative"] for e in errs])
    sym = r"\infty" if norm == "linf" else "2"
    series = [
        Series(
            h,
            e_f,
            label=rf"$\|f - S_f\|_{sym}$, slope {fitted_slope(h, e_f):.2f}",
            color=style.CURVE,
            marker="o",
            linestyle="-",
            role="error_f",
            meta={"n": CONVERGENCE_N, "slope": fitted_slope(h, e_f)},
        ),
        Series(
            h,
            e_d,
            label=rf"$\|f' - S_f'\|_{sym}$, slope {fitted_slope(h, e_d):.2f}",
            color=style.basis_color(2),
            marker="o",
            linestyle="-",
            role="error_derivative",
            meta={"n": CONVERGENCE_N, "slope": fitted_slope(h, e_d)},
        ),
    ]
    if norm == "linf":
        valid = np.array([s.error_bound(F2_SUP) for s in runs])
        printed = np.array([s.printed_error_bound(F2_SUP) for s in runs])
        bound = Series(
            h,
            valid,
            label=r"valid bound $\frac{k+1}{24}h^2\|f''\|_\infty$",
            color="#b8b8b8",
            linestyle="-",
            linewidth=6.0,
            role="bound",
        )
        text = Series(
            h,
            printed,
            label=r"text's bound $\frac{h^2}{2k^2}\|f''\|_\infty$ (false)",
            color=style.basis_color(1),
            linestyle=":",
            linewidth=2.2,
            role="printed_bound",
        )
        series = [bound, *series, text]
    panel = Panel(
        series,
        xlabel="mesh $h$",
        ylabel=r"$L^\infty$ error" if norm == "linf" else r"$L^2$ error",
        xscale="log",
        yscale="log",
        legend=True,
        title=(rf"{F_TEX}, $k = {DEGREE}$, $n$ = " + ", ".join(map(str, CONVERGENCE_N))),
    )
    return Graph([panel], size=(10.0, 5.6))


# -- Courbes de Bézier --------------------------------------------------------------------------


@figure(
    "cao-1",
    "Elementary cubic Bézier curve and its control polygon",
    "The cubic Bézier curve starts at P₀ and ends at P₃, tangent there to P₀P₁ and P₂P₃ "
    "(S'(0) = 3·P₀P₁, S'(1) = 3·P₂P₃; the text's minus sign is a typo), and stays inside the "
    "convex hull of its four control points.",
    Source(SRC, "1"),
    data=("cao_bezier_cubic.json",),
)
def fig_1():
    P = control_points("cao_bezier_cubic")
    t = np.linspace(0.0, 1.0, BEZIER_SAMPLES + 1)
    layers = [*polygon_layers(P), curve_layer(bezier_curve(P, t), role="curve")]
    return Scene(layers, plane_view((-0.6, 5.8), (-0.6, 4.2)))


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


@figure(
    "cao-2",
    "Bézier curve of a 10-point control polygon",
    "With 10 control points the Bézier curve has degree 9: it passes through P₀ and P₉ only, "
    "stays in the convex hull (grey) of the polygon, and moving any one point changes the "
    "whole curve.",
    Source(SRC, "2"),
    data=("cao_polygon10.json",),
)
def fig_2():
    P = control_points("cao_polygon10")
    t = np.linspace(0.0, 1.0, BEZIER_SAMPLES + 1)
    H = convex_hull(P)
    hull = Polyline(H, color=HULL, width=1.5, closed=True, role="hull")
    top = int(np.argmax(H[:, 1]))
    edge = (H[top] + H[top - 1]) / 2  # the middle of the hull's edge at its highest vertex
    note = Label(edge, "convex hull", color=HULL, size=14, offset=(0, 16))
    layers = [hull, *polygon_layers(P), curve_layer(bezier_curve(P, t), role="curve"), note]
    return Scene(layers, plane_view((-1.0, 13.0), (-1.5, 6.0)), size=(1000, 620))


# -- Les B-Splines ------------------------------------------------------------------------------


@figure(
    "cao-3",
    "Five uniform B-splines and their sum, degrees 1 to 3",
    "On uniform knots t_i = i each B_{i,k} is B_{0,k} shifted by i, supported on [i, i+k+1]. "
    "Five of them sum to 1 only where all k+1 functions of a span are present, t_k ≤ t < t_5.",
    Source(SRC, "3"),
)
def fig_3():
    panels = [
        basis_panel(uniform_knots(k + 6), k, (-0.2, 8.2), title=f"degree k = {k}")
        for k in (1, 2, 3)
    ]
    return Graph(panels, rows=3, size=(10.0, 8.6))


CAO4_KNOTS = [0, 0, 0, 0, 1, 2, 3, 4, 5, 6]


@figure(
    "cao-4",
    "B_{0,3} … B_{5,3} for the knots 0,0,0,0,1,2,3,4,5,6 and their sum",
    "Ten knots (m = 9) carry six cubic B-splines. The fourfold knot at 0 makes B_{0,3}(0) = 1; "
    "the sum is 1 on t_3 ≤ t < t_6, that is [0, 3), and below 1 after, where B_{6,3}, … "
    "would be needed.",
    Source(SRC, "4"),
)
def fig_4():
    panel = basis_panel(CAO4_KNOTS, 3, (-0.1, 6.1))
    return Graph([panel], size=(10.0, 4.2))


# -- Courbes B-Spline ---------------------------------------------------------------------------


@figure(
    "cao-5",
    "Cubic spline with 4 control points and uniform knots",
    "One cubic piece, for t_3 ≤ t ≤ t_4: it starts at (P₀+4P₁+P₂)/6 and ends at (P₁+4P₂+P₃)/6, "
    "far from P₀ and P₃. Four control points need m + 1 = n + k + 1 = 8 knots t_0…t_7 "
    "(the text says 7).",
    Source(SRC, "5"),
    data=("cao_spline4.json",),
)
def fig_5():
    config = load_json("cao_spline4.json")
    curve = BSplineCurve(config["knot_vector_t"], config["degree_t"], config["control_points"])
    return spline_scene(curve, plane_view((-0.6, 5.6), (-0.6, 3.9)))


@figure(
    "cao-6",
    "Cubic spline with 9 control points and 13 uniform knots",
    "Knots t_0…t_12 give six cubic pieces on t_3 ≤ t ≤ t_9; each piece S_i uses only P_i…P_{i+3}"
    " (the α form), and consecutive pieces join with equal position, tangent and second "
    "derivative (C²).",
    Source(SRC, "6"),
    data=("cao_polygon9.json",),
)
def fig_6():
    curve = BSplineCurve(uniform_knots(13), 3, control_points("cao_polygon9"))
    return spline_scene(curve, plane_view((-1.0, 11.0), (-1.8, 6.2)), size=(1000, 760))


@figure(
    "cao-7",
    "Cubic spline, the 10-point polygon of FIG. 2, 14 uniform knots",
    "Uniform knots t_0…t_13: seven cubic pieces on t_3 ≤ t ≤ t_10. Unlike the Bézier curve of "
    "FIG. 2 the spline follows the polygon closely, but it does not reach P₀ or P₉.",
    Source(SRC, "7"),
    data=("cao_polygon10.json",),
)
def fig_7():
    curve = BSplineCurve(uniform_knots(14), 3, control_points("cao_polygon10"))
    return spline_scene(curve, plane_view((-1.0, 13.0), (-1.5, 6.0)), size=(1000, 620))


CAO8_KNOTS = [0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7, 7]


@figure(
    "cao-8",
    "Cubic spline, the same polygon, knots 0 0 0 0 1 2 3 4 5 6 7 7 7 7",
    "Fourfold end knots clamp the spline: it starts at P₀ and ends at P₉, tangent to the first "
    "and last legs, and in between follows the polygon like the uniform spline of FIG. 7 "
    "(thin green), much closer than the Bézier curve of FIG. 2 (thin grey).",
    Source(SRC, "8"),
    data=("cao_polygon10.json",),
)
def fig_8():
    P = control_points("cao_polygon10")
    curve = BSplineCurve(CAO8_KNOTS, 3, P)
    uniform = BSplineCurve(uniform_knots(14), 3, P)
    bezier = bezier_curve(P, np.linspace(0.0, 1.0, BEZIER_SAMPLES + 1))
    green = style.basis_color(2)
    extra = [
        Polyline(bezier, color=HULL, width=1.6, role="compare_bezier"),
        Polyline(uniform(uniform.sample(PER_SPAN)), color=green, width=1.6, role="compare_uniform"),
        Label(np.array([6.5, 5.55]), "—  Bézier curve (FIG. 2)", color=HULL, size=14),
        Label(np.array([6.5, 5.05]), "—  uniform knots (FIG. 7)", color=green, size=14),
    ]
    return spline_scene(curve, plane_view((-1.0, 13.0), (-1.5, 6.0)), size=(1000, 620), extra=extra)


# -- Courbe spline fermée -----------------------------------------------------------------------

PERIODIC_CAPTION = (
    "With P_{i+n} = P_i the uniform spline closes on itself after n = 5 pieces. (The text's "
    "n' = n + k + 1 wrapped points would run one piece past the period; n + k close it once.)"
)


@figure(
    "cao-9",
    "Periodic spline of degree 2 with 5 control points",
    "The closed quadratic spline touches the midpoint of every side of the pentagon and is C¹. "
    + PERIODIC_CAPTION,
    Source(SRC, "9"),
    data=("cao_periodic5.json",),
)
def fig_9():
    curve = periodic_curve(control_points("cao_periodic5"), 2)
    return spline_scene(curve, plane_view((-2.2, 7.2), (-2.0, 6.0)), closed=True, n_labels=5)


@figure(
    "cao-10",
    "Periodic spline of degree 3 with 5 control points",
    "The closed cubic spline is C² everywhere, the join included, and keeps further inside the "
    "polygon than the quadratic of FIG. 9. " + PERIODIC_CAPTION,
    Source(SRC, "10"),
    data=("cao_periodic5.json",),
)
def fig_10():
    curve = periodic_curve(control_points("cao_periodic5"), 3)
    return spline_scene(curve, plane_view((-2.2, 7.2), (-2.0, 6.0)), closed=True, n_labels=5)


# -- Approximation par B-Splines ----------------------------------------------------------------


@figure(
    "cao-11",
    "Cubic spline approximation S_f of f(x) = cos(2πx), n = 10",
    f"S_f = Σ f(t_i*) B_{{i,3}}, t_i* the mean of 3 knots, for {F_NAME} on [0, 1] (dotted). Its "
    "error 0.127 stays under the valid bound (k+1)h²‖f''‖∞/24 = 0.134 (below, dashed) but not "
    "under the text's h²‖f''‖∞/(2k²) = 0.045 (dotted): for k = 3 the printed bound is false, 3 "
    "times too small; f = x² attains the valid one, with error exactly h²/3 for n ≥ 7.",
    Source(SRC, "11"),
)
def fig_11():
    return approximation_graph(10)


@figure(
    "cao-12",
    "Cubic spline approximation S_f of f(x) = cos(2πx), n = 20",
    f"Doubling n to 20 for {F_NAME} cuts the mesh h from 1/7 to 1/17 and "
    "the error from 0.127 to 0.0226, close to the factor (17/7)² ≈ 5.9 of an h² method; the "
    "error is again under the valid bound and above the text's.",
    Source(SRC, "12"),
)
def fig_12():
    return approximation_graph(20)


@figure(
    "cao-13",
    "Derivatives f' and S_f' of f(x) = cos(2πx) and its cubic approximation, n = 20",
    "S_f' from the text's formula Σ k (f(t_i*) − f(t_{i−1}*))/(t_{i+k} − t_i) B_{i,k−1}: "
    "a quadratic spline close to f' = −2π sin(2πx) inside, with its largest error at the "
    "clamped ends, where it shrinks only like h.",
    Source(SRC, "13"),
)
def fig_13():
    s = approximation(20)
    x = parameters(s.knots, 32)
    d, ds = df(x), s.derivative(x)
    knots = [float(v) for v in np.unique(s.knots)]
    top = Panel(
        [
            Series(
                x,
                d,
                label=r"$f'(x) = -2\pi \sin 2\pi x$",
                color=style.SUM,
                linestyle=":",
                linewidth=2.2,
                role="f'",
            ),
            Series(
                x,
                ds,
                label=r"$S_f'$, $n = 20$, $k = 3$",
                color=style.CURVE,
                linewidth=2.2,
                role="S_f'",
            ),
        ],
        xlabel="$x$",
        ylabel="$y$",
        xlim=(-0.02, 1.02),
        ylim=(-7.5, 7.5),
        xticks=[0, 0.2, 0.4, 0.6, 0.8, 1.0],
        yticks=[-6, -3, 0, 3, 6],
        legend=True,
        knots=knots,
    )
    err = d - ds
    m = float(np.abs(err).max())
    bottom = Panel(
        [
            Series(
                x,
                err,
                label=rf"$f' - S_f'$ (max {m:.3g})",
                color=style.CURVE,
                linewidth=2.0,
                role="error",
            )
        ],
        xlabel="$x$",
        ylabel=r"$f' - S_f'$",
        xlim=(-0.02, 1.02),
        ylim=(-1.2 * m, 1.2 * m),
        xticks=[0, 0.2, 0.4, 0.6, 0.8, 1.0],
        legend=True,
        knots=knots,
    )
    return Graph([top, bottom], rows=2, size=(10.0, 7.0))


@figure(
    "cao-14",
    "L∞ error of S_f and S_f' against the mesh h",
    f"For {F_NAME} and k = 3 the error of S_f falls like h² and that of S_f' like h "
    "(its boundary layer at the clamped ends). The valid bound (k+1)h²‖f''‖∞/24 holds; the "
    "text's h²‖f''‖∞/(2k²) is below the measured error for every h: false for k = 3, by a "
    "factor 3 for f = x².",
    Source(SRC, "14"),
)
def fig_14():
    return convergence_graph("linf")


@figure(
    "cao-15",
    "L2 error of S_f and S_f' against the mesh h",
    f"In the mean square, for {F_NAME}, S_f converges like h² and S_f' like h^1.5: the "
    "derivative's O(h) error lives only in a boundary layer of width about h.",
    Source(SRC, "15"),
)
def fig_15():
    return convergence_graph("l2")


if __name__ == "__main__":
    from bsviz.app.cli import run_lesson_main

    run_lesson_main(__file__)
