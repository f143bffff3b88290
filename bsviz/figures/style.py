"""The visual language of every figure, in one place.

Colours follow the catalogue's conventions: control points and polygon red, the curve navy, knots
dark cyan, and one colour and line style per basis index i (N_i keeps its look in every figure).
Sizes, fonts and anti-aliasing are fixed so that image baselines stay valid.
"""

from __future__ import annotations

# matplotlib's tab10, the palette of Hovey's own plots, indexed by basis function i.
BASIS_COLORS = [
    "#1f77b4",
    "#ff7f0e",
    "#2ca02c",
    "#d62728",
    "#9467bd",
    "#8c564b",
    "#e377c2",
    "#7f7f7f",
    "#bcbd22",
    "#17becf",
]
BASIS_LINESTYLES = ["-", "--", "-."]

CURVE = "navy"
CONTROL = "red"
KNOT = "darkcyan"
SUM = "black"
GRID = "#d0d0d0"
TEXT = "#202020"
# Construction levels (de Casteljau, Böhm, de Boor): one colour per step level in every figure.
LEVEL_COLORS = ["#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]
# Construction figures: secondary lines, knot-interval labels and a construction's result.
GUIDE = "#909090"  # Bézier polygons under a B-spline, phantom edges, convex hulls
INTERVAL = "#1f5f8b"  # knot-interval labels
RESULT = "#e377c2"  # a construction's result (Bézier polygon, degenerate piece): pink
NOTE = "#404040"  # annotations that are not labels of a point (ducks, tick values)
COMB = "#ff7f0e"  # a curvature comb's tips
COMB_TOOTH = "#b0b0b0"  # a curvature comb's teeth
COMPARE = "#ff7f0e"  # a curve drawn against the main one (the polynomial arc against NURBS)
BOUND = "#b8b8b8"  # a proven error bound, drawn broad under the measured errors
SAMPLE = "orange"  # sample points a curve interpolates

# Surfaces (Hovey ch. 5): patch colours in the order of his figures (blue, orange, green, red,
# purple, cyan), the control net a lighter red, the evaluation grid navy.
PATCH_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#17becf"]
NET = "#f03c3c"
EVALUATION = "navy"

DPI = 100
GRAPH_WIDTH = 10.0  # inches: every graph is 1000 px wide
PANEL_HEIGHT = 2.6  # inches per stacked panel
LINEWIDTH = 2.0
FONT_SIZE = 13

# One fixed anti-aliasing setting for PyVista scenes (PyVista's own test suite uses 1).
MULTI_SAMPLES = 1
WINDOW_SIZE = (1000, 800)

MPL_RC = {
    "font.family": "DejaVu Sans",
    "font.size": FONT_SIZE,
    "mathtext.fontset": "dejavusans",
    "axes.titlesize": FONT_SIZE + 1,
    "axes.labelsize": FONT_SIZE + 1,
    "legend.fontsize": FONT_SIZE - 1,
    "xtick.labelsize": FONT_SIZE - 1,
    "ytick.labelsize": FONT_SIZE - 1,
    "lines.antialiased": True,
    "patch.antialiased": True,
    "text.antialiased": True,
    "text.hinting": "default",
    "axes.grid": True,
    "grid.color": GRID,
    "grid.linestyle": ":",
    "axes.edgecolor": "#404040",
    "savefig.facecolor": "white",
    "figure.facecolor": "white",
    "svg.hashsalt": "bsviz",
    "path.simplify": False,
}


def basis_color(i: int) -> str:
    """The colour of N_i in every figure."""
    return BASIS_COLORS[i % len(BASIS_COLORS)]


def basis_linestyle(i: int) -> str:
    """The line style of N_i (period 3, prime to the palette's 10, so N_i and N_{i+10} differ)."""
    return BASIS_LINESTYLES[i % len(BASIS_LINESTYLES)]
