"""Hovey, B-Spline Geometry, chapter 5: B-spline surfaces (Figures 5.1–5.14), and the NURBS circle.

Every surface is S(t, u) = Σ_i Σ_j N_i^p(t) N_j^q(u) P_ij (Hovey eq. 5.8), sampled at 2^nbi
evaluation intervals per knot span and drawn as a structured grid. Figures 5.1–5.4 read Hovey's
``view_bspline`` files ``data/hovey_5_N_table_5_2.json`` (Table 5.2); the shapes of §5.3 come
from :mod:`bsviz.geometry.shapes`. 5.9 and 5.14 are animations: the PNG is the printed 2 × 5
flip-book,
the GIF the movie (21 frames forward, then back, 100 ms each).
Run on its own: ``python lessons/hovey_5_surfaces.py --out DIR``.
"""

from __future__ import annotations

import numpy as np

from bsviz.figures import (
    Animation,
    Graph,
    Panel,
    Scene,
    Series,
    Source,
    View3D,
    figure,
    load_json,
    style,
)
from bsviz.figures.surfaces import patch_layers, surface_scene_from_config
from bsviz.geometry.shapes import (
    bilinear_shape_function,
    half_cylinder_to_sphere,
    quad_to_tri,
    quarter_circle_comparison,
    quarter_cylinder,
    quarter_cylinder_to_sphere,
    square_to_triangle,
    trilinear_cube,
    triquadratic_cube,
)

FRAMES = 20  # morph intervals: 21 frames s = i/20 (hovey-5.9, 5.14)
SHEET = list(range(0, 20, 2))  # the printed flip-book: frames 0, 2, ..., 18
LONG = (1000, 820)  # the x-elongated boxes of 5.8, 5.10–5.13
LONG_ASPECT = (2.5, 1.0, 1.0)
UNIT_TICKS = [0.0, 1.0]
# the end caps of 5.10–5.13 (cap, cylinder, cap) more opaque than the cylinder, so a cap seen
# against the cylinder's inside reads as green, not as an olive blend of green and orange
CAPS_OPACITY = (0.8, 0.6, 0.8)
FRAME = (400, 440)  # a flip-book panel and GIF frame: the drawing below its "s = …" title


def table_5_2_scene(n: int) -> Scene:
    """Figures 5.1–5.4 from Hovey's own input files (Table 5.2, eq. 5.13–5.16)."""
    return surface_scene_from_config(load_json(f"hovey_5_{n}_table_5_2.json"), size=(900, 900))


@figure(
    "Twelve control points of Table 5.2",
    "The 4 × 3 control net of Example 30 (cubic in t, quadratic in u): the points alone.",
    Source("hovey", "5.1", 72),
)
def control_points_5_1():
    return table_5_2_scene(1)


@figure(
    "The control net of Table 5.2",
    "Rows (constant i, along u) and columns (constant j, along t) of P_ij connect the points.",
    Source("hovey", "5.2", 73),
)
def control_net_5_2():
    return table_5_2_scene(2)


@figure(
    "Surface at 2¹ evaluation intervals",
    "S(t, u) of eq. 5.8 at t, u ∈ {0, ½, 1}: nine points and 2 × 2 cells, each shaded as two "
    "flat triangles (the cells are not planar). The corners interpolate P_00, P_02, P_30, P_32.",
    Source("hovey", "5.3", 74),
)
def surface_coarse_5_3():
    return table_5_2_scene(3)


@figure(
    "Surface at 2⁴ evaluation intervals",
    "The same patch at 17 × 17 points: the Bézier patch of Table 5.2 inside its net.",
    Source("hovey", "5.4", 75),
)
def surface_fine_5_4():
    return table_5_2_scene(4)


def shape_scene(patches, view: View3D, nbi: int, size=(900, 820), **kw) -> Scene:
    return Scene(layers=patch_layers(patches, nbi, **kw), view=view, size=size)


@figure(
    "The first bilinear Bézier shape function",
    "P_00 = (0, 0, 1) and the other three control points at z = 0: the surface is "
    "z = (1 − t)(1 − u), the product of the linear shape functions N_0^1(t) N_0^1(u).",
    Source("hovey", "5.5", 77),
)
def bilinear_5_5():
    ticks = [0.0, 0.25, 0.5, 0.75, 1.0]
    view = View3D(
        (0, 1), (0, 1), (0, 1), elevation=20, azimuth=30,
        xticks=ticks, yticks=ticks, zticks=ticks,
    )  # fmt: skip
    return shape_scene(bilinear_shape_function(), view, nbi=3, size=(900, 860))


def cube_view() -> View3D:
    return View3D(
        (0, 1), (0, 1), (0, 1), elevation=30, azimuth=-60,
        xticks=UNIT_TICKS, yticks=UNIT_TICKS, zticks=UNIT_TICKS,
    )  # fmt: skip


@figure(
    "Tri-linear cube of six bilinear patches",
    "The unit cube as six bilinear Bézier patches (faces x−, x+, y−, y+, z−, z+), one colour each.",
    Source("hovey", "5.6", 78),
)
def cube_linear_5_6():
    return shape_scene(trilinear_cube(), cube_view(), nbi=2)


@figure(
    "Tri-quadratic cube of six biquadratic patches",
    "The same cube from biquadratic patches: 3 × 3 control points per face at 0, ½, 1.",
    Source("hovey", "5.7", 79),
)
def cube_quadratic_5_7():
    return shape_scene(triquadratic_cube(), cube_view(), nbi=2)


def long_view(xmax: float, azimuth: float = -60.0) -> View3D:
    return View3D(
        (0, xmax), (0, 1), (0, 1), elevation=30, azimuth=azimuth,
        xticks=list(np.arange(0, xmax + 0.5)), yticks=UNIT_TICKS, zticks=UNIT_TICKS,
        box_aspect=LONG_ASPECT, zoom=1.12,
    )  # fmt: skip


@figure(
    "A square turning into a quarter-cylinder end cap",
    "Four biquadratic patches along x: at x = 0 a square; the (0, y, 0) control points "
    "coalesce to the origin and the perimeter points are rebalanced until, at x = 3, the "
    "patch is a triangle bounded by a quadratic quarter arc.",
    Source("hovey", "5.8", 80),
)
def quad_to_tri_5_8():
    patches = quad_to_tri()
    return shape_scene(patches, long_view(3), nbi=3, size=LONG, colors=[style.basis_color(0)] * 4)


def frame_title(s: float) -> str:
    """The panel's morph parameter, e.g. "s = 0.35" (the flip-book's panels are told apart)."""
    return f"s = {s:.2f}"


def morph_animation(frames: list[Scene]) -> Animation:
    forward = list(range(len(frames)))
    return Animation(
        frames=frames,
        sequence=forward + forward[::-1],  # 21 frames forward then back, as the original GIF
        sheet=SHEET,
        sheet_cols=5,
        duration_ms=100,
        loop=0,
    )


def square_to_triangle_frame(s: float) -> Scene:
    view = View3D(
        (0, 1), (0, 1), (0, 1), elevation=0, azimuth=0, parallel=True,
        xticks=UNIT_TICKS, yticks=UNIT_TICKS, zticks=UNIT_TICKS, box_aspect=(1, 1, 1),
        zoom=1.05,
    )  # fmt: skip
    layers = patch_layers(square_to_triangle(s), nbi=3)
    return Scene(layers=layers, view=view, size=FRAME, title=frame_title(s))


@figure(
    "Square → triangle, planar flip-book",
    "The patch of Figure 5.8 seen along x while its control points move linearly in s = i/20: "
    "the square (s = 0) becomes the quarter-cylinder end cap (s = 1). Frames 0, 2, …, 18 "
    "(s = 0 to 0.9); the GIF plays all 21 forward and back.",
    Source("hovey", "5.9", 81),
)
def square_to_triangle_5_9():
    return morph_animation([square_to_triangle_frame(i / FRAMES) for i in range(FRAMES + 1)])


@figure(
    "Tri-quadratic quarter cylinder",
    "Two triangular end caps (x = 0, x = 3) and the cylindrical patch between them, each a "
    "biquadratic Bézier patch. Non-rational: the arc is close to, not on, a circle "
    "(see extra-nurbs-circle).",
    Source("hovey", "5.10", 82),
)
def quarter_cylinder_5_10():
    return shape_scene(quarter_cylinder(), long_view(3), nbi=3, size=LONG, opacity=CAPS_OPACITY)


@figure(
    "Quarter cylinder, alternative view",
    "Figure 5.10 seen from the other side (x and y axes reversed on screen).",
    Source("hovey", "5.11", 83),
)
def quarter_cylinder_5_11():
    view = long_view(3, azimuth=120)
    return shape_scene(quarter_cylinder(), view, nbi=3, size=LONG, opacity=CAPS_OPACITY)


@figure(
    "Quarter cylinder morphed toward a sphere",
    "Pole coalescence: the end caps at x = 0 and x = 2 have their control points at radius ½, "
    "the middle row of the middle patch at radius 1. The surface stays well inside: at x = 1 "
    "its radius is 0.75 on the edges and at most 0.795 (t = u = ½); the caps reach 0.530.",
    Source("hovey", "5.12", 84),
)
def cylinder_to_sphere_5_12():
    patches = quarter_cylinder_to_sphere()
    return shape_scene(patches, long_view(2), nbi=3, size=LONG, opacity=CAPS_OPACITY)


@figure(
    "Quarter cylinder toward a sphere, alternative view",
    "Figure 5.12 from the other side (x and y reversed on screen): the tri-quadratic cylinder "
    "bulging toward a sphere, with both end caps in view.",
    Source("hovey", "5.13", 85),
)
def cylinder_to_sphere_5_13():
    patches, view = quarter_cylinder_to_sphere(), long_view(2, azimuth=120)
    return shape_scene(patches, view, nbi=3, size=LONG, opacity=CAPS_OPACITY)


def half_cylinder_frame(s: float) -> Scene:
    view = View3D(
        (0, 2), (-1, 1), (0, 1), elevation=40, azimuth=70, parallel=True,
        xticks=[0, 1], yticks=[0, 1], zticks=[0, 1], box_aspect=(2, 2, 1),
        zoom=0.95,
    )  # fmt: skip
    # The box is the object's: the half cylinder lives in z ∈ [0, 1] (Hovey's box ran to
    # z = −1, an empty lower half that left the object small in its cell), at equal scales.
    # Two ticks an axis, none at a corner another axis's label shares (z 0 / y −1, y 1 / x 2).
    layers = patch_layers(half_cylinder_to_sphere(s), nbi=2)
    return Scene(layers=layers, view=view, size=FRAME, title=frame_title(s))


@figure(
    "Half cylinder → half sphere, isometric flip-book",
    "Two mirrored biquadratic patches whose rows 1 and 2 move linearly in s: row 1 to "
    "x = 1 − s/4, row 2 to x = 2 − 5s/4 while its arc shrinks by 1 − s, until at s = 1 it "
    "coalesces at the pole (0.75, 0, 0). Frames 0, 2, …, 18 (s = 0 to 0.9); the GIF plays "
    "all 21 forward and back.",
    Source("hovey", "5.14", 86),
)
def half_cylinder_to_sphere_5_14():
    return morph_animation([half_cylinder_frame(i / FRAMES) for i in range(FRAMES + 1)])


@figure(
    "Quarter circle: polynomial arc against NURBS",
    "The quadratic arc of Figure 5.10’s cross-section, control points (1, 0), (1, 1), (0, 1). "
    "With weights 1, 1, 1 (a B-spline) it bulges to radius 3√2/4 ≈ 1.061 at t = ½; with "
    "weights 1, √2/2, 1 (eq. 4.2–4.3) it is the exact unit quarter circle.",
    Source("extra", "nurbs-circle"),
)
def nurbs_circle():
    c = quarter_circle_comparison(nbi=6)
    theta = np.linspace(0, np.pi / 2, 200)
    polygon = c.control_points
    arcs = Panel(
        [
            Series(np.cos(theta), np.sin(theta), label="unit circle (grey band)",
                   color=style.GRID, linestyle="-", linewidth=9.0, role="reference"),
            Series(polygon[:, 0], polygon[:, 1], label="control polygon", color=style.CONTROL,
                   linestyle="--", marker="o", linewidth=1.2, role="polygon"),
            Series(c.polynomial[:, 0], c.polynomial[:, 1], label="B-spline, w = (1, 1, 1)",
                   color=style.COMPARE, role="polynomial"),
            Series(c.rational[:, 0], c.rational[:, 1], label="NURBS, w = (1, √2/2, 1)",
                   color=style.CURVE, linestyle="-", role="rational"),
        ],
        xlabel="$y$", ylabel="$z$", xlim=(-0.05, 1.15), ylim=(-0.05, 1.15), equal_aspect=True,
        xticks=[0, 0.5, 1], yticks=[0, 0.5, 1], legend=True,
        title="the arcs in the (y, z) plane",
    )  # fmt: skip
    error = Panel(
        [
            Series(c.t, c.polynomial_error, label="B-spline", color=style.COMPARE,
                   role="polynomial"),
            Series(c.t, c.rational_error, label="NURBS", color=style.CURVE, role="rational"),
        ],
        xlabel="$t$", ylabel="radial error $|C(t)| - 1$", xlim=(-0.02, 1.02), ylim=(-0.005, 0.07),
        xticks=[0, 0.25, 0.5, 0.75, 1], legend=True,
        title="radial error along the arc",
    )  # fmt: skip
    return Graph([arcs, error], rows=1, cols=2, size=(12.5, 6.0))


if __name__ == "__main__":
    from bsviz.app.cli import run_lesson_main

    run_lesson_main(__file__)
