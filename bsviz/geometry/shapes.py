"""The multi-patch shapes and morphs of Hovey §5.3 (shape primitives), and the NURBS circle.

Each shape is a list of patches (:class:`~bsviz.geometry.surface.BSplineSurface`), in the order the
original colours them (blue, orange, green, red, purple, cyan). The control nets are those of
``hovey-surface-nets.md``: rows follow t (index i), columns follow u (index j), entries (x, y, z).
Linear patches use the knot vector {0, 0, 1, 1} in t and u, quadratic patches {0, 0, 0, 1, 1, 1}:
every patch is a Bézier patch (Hovey eq. 1.28).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bsviz.errors import BsvizError
from bsviz.geometry.basis import basis_functions
from bsviz.geometry.morph import morph
from bsviz.geometry.surface import BSplineSurface, refined_parameters

__all__ = [
    "TABLE_5_2_NET",
    "table_5_2_surface",
    "bilinear_shape_function",
    "trilinear_cube",
    "triquadratic_cube",
    "quad_to_tri",
    "square_net",
    "triangle_net",
    "square_to_triangle_net",
    "square_to_triangle",
    "quarter_cylinder",
    "quarter_cylinder_to_sphere",
    "half_cylinder_to_sphere_nets",
    "half_cylinder_to_sphere",
    "QuarterCircleComparison",
    "quarter_circle_comparison",
]

LINEAR = (0.0, 0.0, 1.0, 1.0)
QUADRATIC = (0.0, 0.0, 0.0, 1.0, 1.0, 1.0)
CUBIC = (0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0)

#: Table 5.2: the 4 × 3 net of Example 30 (p = 3 in t, q = 2 in u).
TABLE_5_2_NET = np.array(
    [
        [(0, 0, 0), (0, 4, 0), (0, 8, -3)],
        [(2, 0, 6), (2, 4, 0), (2, 8, 0)],
        [(4, 0, 0), (4, 4, 0), (4, 8, 3)],
        [(6, 0, 0), (6, 4, -3), (6, 8, 0)],
    ],
    dtype=float,
)
TABLE_5_2_NET.setflags(write=False)


def _linear(net) -> BSplineSurface:
    return BSplineSurface(LINEAR, LINEAR, 1, 1, net)


def _quadratic(net, weights=None) -> BSplineSurface:
    return BSplineSurface(QUADRATIC, QUADRATIC, 2, 2, net, weights)


def table_5_2_surface() -> BSplineSurface:
    """Example 30 (hovey-5.1 to 5.4): the cubic × quadratic Bézier patch of Table 5.2.

    T = {0×4, 1×4} (Hovey eq. 5.15), U = {0×3, 1×3} (eq. 5.16).
    """
    return BSplineSurface(CUBIC, QUADRATIC, 3, 2, TABLE_5_2_NET)


def bilinear_shape_function() -> list[BSplineSurface]:
    """hovey-5.5: the first bilinear Bézier shape function as a surface, z = (1 − t)(1 − u).

    P00 = (0, 0, 1), P01 = (0, 1, 0), P10 = (1, 0, 0), P11 = (1, 1, 0), so x = t and y = u.
    """
    net = [[(0, 0, 1), (0, 1, 0)], [(1, 0, 0), (1, 1, 0)]]
    return [_linear(net)]


def _cube_nets(values: np.ndarray) -> list[np.ndarray]:
    """The six face nets of the unit cube in the order x−, x+, y−, y+, z−, z+.

    With a = values[i] (rows) and b = values[j] (columns): x±: (0|1, a, b), y±: (b, 0|1, a),
    z±: (a, b, 0|1), as in hovey-surface-nets.md.
    """
    a, b = np.meshgrid(values, values, indexing="ij")
    zero, one = np.zeros_like(a), np.ones_like(a)
    faces = [
        (zero, a, b),
        (one, a, b),
        (b, zero, a),
        (b, one, a),
        (a, b, zero),
        (a, b, one),
    ]
    return [np.stack(f, axis=-1) for f in faces]


def trilinear_cube() -> list[BSplineSurface]:
    """hovey-5.6: the unit cube as six bilinear patches (faces x−, x+, y−, y+, z−, z+)."""
    return [_linear(net) for net in _cube_nets(np.array([0.0, 1.0]))]


def triquadratic_cube() -> list[BSplineSurface]:
    """hovey-5.7: the unit cube as six biquadratic patches, 3 × 3 nets at 0, 0.5, 1."""
    return [_quadratic(net) for net in _cube_nets(np.array([0.0, 0.5, 1.0]))]


def square_net(x: float = 0.0) -> np.ndarray:
    """The biquadratic square at x: P_ij = (x, 0.5 i, 0.5 j) (hovey-5.8 at x = 0)."""
    i, j = np.meshgrid([0.0, 0.5, 1.0], [0.0, 0.5, 1.0], indexing="ij")
    return np.stack([np.full_like(i, x), i, j], axis=-1)


def triangle_net(x: float = 0.0) -> np.ndarray:
    """The quarter-cylinder end cap at x (hovey-5.8 at x = 3): column u = 0 coalesces at (x, 0, 0).

    Its perimeter is a triangle: two straight edges and the quadratic quarter arc.
    """
    net = np.array(
        [
            [(0, 0, 0), (0, 0, 0.5), (0, 0, 1)],
            [(0, 0, 0), (0, 0.5, 0.5), (0, 1, 1)],
            [(0, 0, 0), (0, 0.5, 0), (0, 1, 0)],
        ],
        dtype=float,
    )
    net[..., 0] = x
    return net


def quad_to_tri() -> list[BSplineSurface]:
    """hovey-5.8: a biquadratic square (x = 0) turning into a quarter-cylinder end cap (x = 3).

    Four patches at x = 0, 1, 2, 3; from x = 2 on the column u = 0 coalesces at (x, 0, 0) and
    the perimeter control points are rebalanced. Nets verbatim from hovey-surface-nets.md.
    """
    x1 = [
        [(1, 0, 0), (1, 0, 0.5), (1, 0, 1)],
        [(1, 0.25, 0), (1, 0.375, 0.5), (1, 0.5, 1)],
        [(1, 0.5, 0), (1, 0.75, 0.5), (1, 1, 1)],
    ]
    x2 = [
        [(2, 0, 0), (2, 0, 0.5), (2, 0, 1)],
        [(2, 0, 0), (2, 0.25, 0.5), (2, 0.5, 1)],
        [(2, 0, 0), (2, 0.5, 0.5), (2, 1, 1)],
    ]
    return [
        _quadratic(square_net(0.0)),
        _quadratic(x1),
        _quadratic(x2),
        _quadratic(triangle_net(3)),
    ]


def square_to_triangle_net(s: float) -> np.ndarray:
    """hovey-5.9, the net at morph parameter s, written out as in hovey-surface-nets.md.

    Row 0 is fixed; s = 0 is the square, s = 1 the end cap of hovey-5.8 (at x = 0). Equal to
    ``morph(square_net(), triangle_net(), s)``.
    """
    s = float(s)
    return np.array(
        [
            [(0, 0, 0), (0, 0, 0.5), (0, 0, 1)],
            [(0, 0.5 * (1 - s), 0), (0, 0.5, 0.5), (0, 0.5 * (1 + s), 1)],
            [(0, 1 - s, 0), (0, 1 - 0.5 * s, 0.5 * (1 - s)), (0, 1, 1 - s)],
        ],
        dtype=float,
    )


def square_to_triangle(s: float) -> list[BSplineSurface]:
    """hovey-5.9: the planar square → triangle morph at s ∈ [0, 1] (one patch at x = 0)."""
    return [_quadratic(morph(square_net(), triangle_net(), s))]


def quarter_cylinder() -> list[BSplineSurface]:
    """hovey-5.10/5.11: quarter cylinder along x ∈ [0, 3]: cap, cylinder, cap.

    Non-rational, so the arc is not exactly circular (see :func:`quarter_circle_comparison`):
    its radius is 1 at the arc's ends and 3√2/4 ≈ 1.061 at its middle (u = 1/2, eq. 1.28 with
    the control arc (1, 0), (1, 1), (0, 1)), on the cylinder and on the caps' rims alike.
    """
    cylinder = [
        [(0, 1, 0), (0, 1, 1), (0, 0, 1)],
        [(1.5, 1, 0), (1.5, 1, 1), (1.5, 0, 1)],
        [(3, 1, 0), (3, 1, 1), (3, 0, 1)],
    ]
    return [_quadratic(triangle_net(0)), _quadratic(cylinder), _quadratic(triangle_net(3))]


def quarter_cylinder_to_sphere() -> list[BSplineSurface]:
    """hovey-5.12/5.13: the quarter cylinder morphed toward a sphere by pole coalescence.

    The caps (at x = 0 and x = 2, radius 0.5 at the arc's ends and 0.5 · 3√2/4 ≈ 0.530 at its
    middle) keep the column u = 0 coalesced at (x, 0, 0); the middle patch bulges to radius
    0.75 at the arc's ends and 0.75 · 3√2/4 ≈ 0.795 at its middle at x = 1 (t = 1/2: the rows
    of radius 0.5, 1, 0.5 weighted 1/4, 1/2, 1/4), never to the middle row's radius 1.
    """
    cap = 0.5 * triangle_net(0)
    middle = [
        [(0, 0.5, 0), (0, 0.5, 0.5), (0, 0, 0.5)],
        [(1, 1, 0), (1, 1, 1), (1, 0, 1)],
        [(2, 0.5, 0), (2, 0.5, 0.5), (2, 0, 0.5)],
    ]
    cap2 = cap.copy()
    cap2[..., 0] = 2.0
    return [_quadratic(cap), _quadratic(middle), _quadratic(cap2)]


def half_cylinder_to_sphere_nets(s: float) -> tuple[np.ndarray, np.ndarray]:
    """hovey-5.14: the nets of patches A and B (B is A with y → −y) at morph parameter s.

    With a = 1 − 0.25 s, b = 2 − 1.25 s, c = 1 − s: row 0 is fixed at x = 0, row 1 moves to
    x = a and row 2 to x = b while its arc shrinks by c; at s = 1 row 2 coalesces at the pole
    (0.75, 0, 0). Every coordinate is linear in
    s, so ``morph(nets(0), nets(1), s) == nets(s)``.
    """
    s = float(s)
    if not 0.0 <= s <= 1.0:
        raise BsvizError(f"morph parameter s = {s!r} is outside [0, 1]; use 0 <= s <= 1")
    a, b, c = 1 - 0.25 * s, 2 - 1.25 * s, 1 - s
    A = np.array(
        [
            [(0, 1, 0), (0, 1, 1), (0, 0, 1)],
            [(a, 1, 0), (a, 1, 1), (a, 0, 1)],
            [(b, c, 0), (b, c, c), (b, 0, c)],
        ],
        dtype=float,
    )
    B = A * np.array([1.0, -1.0, 1.0])
    return A, B


def half_cylinder_to_sphere(s: float) -> list[BSplineSurface]:
    """hovey-5.14: the two mirrored patches of the half-cylinder → half-sphere morph at s.

    Mirroring reverses orientation: S_t × S_u points inward on A and outward on B.
    """
    return [_quadratic(net) for net in half_cylinder_to_sphere_nets(s)]


# --------------------------------------------------------------------------------------------
# extra-nurbs-circle
# --------------------------------------------------------------------------------------------

#: The quadratic quarter arc of the hovey-5.10 cross-section, in the (y, z) plane.
QUARTER_ARC = np.array([(1.0, 0.0), (1.0, 1.0), (0.0, 1.0)])
QUARTER_ARC.setflags(write=False)


@dataclass(frozen=True)
class QuarterCircleComparison:
    """Both quarter arcs sampled at the same parameters t, with their radial errors |C(t)| − 1.

    ``polynomial`` uses weights (1, 1, 1) (the non-rational arc of hovey-5.10), ``rational``
    the weights (1, √2/2, 1) of the exact NURBS circle (Hovey eq. 4.2–4.3). ``*_angle`` is the
    polar angle atan2(z, y) of each point, for plotting the error along the arc.
    """

    t: np.ndarray
    control_points: np.ndarray
    weights: np.ndarray
    polynomial: np.ndarray
    rational: np.ndarray
    polynomial_error: np.ndarray
    rational_error: np.ndarray
    polynomial_angle: np.ndarray
    rational_angle: np.ndarray


def rational_curve_points(knots, degree: int, control_points, weights, t) -> np.ndarray:
    """C(t) = Σ R_i^p(t) P_i with R_i^p = N_i^p w_i / Σ_k N_k^p w_k (Hovey eq. 4.2–4.3)."""
    N = basis_functions(knots, degree, t)
    w = np.asarray(weights, dtype=float)
    P = np.asarray(control_points, dtype=float)
    Nw = N * w
    return (Nw @ P) / Nw.sum(axis=1, keepdims=True)


def quarter_circle_comparison(nbi: int = 6) -> QuarterCircleComparison:
    """extra-nurbs-circle: the non-rational quarter arc against the exact rational quarter circle.

    Both use the quadratic control polygon (1, 0), (1, 1), (0, 1) of the hovey-5.10 cross-section
    with knots {0, 0, 0, 1, 1, 1}, sampled at 2^nbi + 1 parameters. The polynomial arc bulges
    outward to radius 3√2/4 ≈ 1.0607 at t = 1/2; the rational one has radius 1 up to rounding.
    """
    t = refined_parameters(QUADRATIC, nbi, 2)
    w = np.array([1.0, np.sqrt(2.0) / 2.0, 1.0])
    poly = rational_curve_points(QUADRATIC, 2, QUARTER_ARC, np.ones(3), t)
    rat = rational_curve_points(QUADRATIC, 2, QUARTER_ARC, w, t)
    return QuarterCircleComparison(
        t=t,
        control_points=QUARTER_ARC.copy(),
        weights=w,
        polynomial=poly,
        rational=rat,
        polynomial_error=np.hypot(poly[:, 0], poly[:, 1]) - 1.0,
        rational_error=np.hypot(rat[:, 0], rat[:, 1]) - 1.0,
        polynomial_angle=np.arctan2(poly[:, 1], poly[:, 0]),
        rational_angle=np.arctan2(rat[:, 1], rat[:, 0]),
    )
