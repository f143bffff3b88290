"""The visual language of every figure, in one place.

Colours follow the catalogue's conventions: control points and polygon red, the curve navy, knots
dark cyan, and one colour and line style per basis index i (N_i keeps its look in every figure).
Sizes, fonts and anti-aliasing are fixed so that image baselines stay valid.
"""

from __future__ import annotations

# One colour per basis function i, readable on a projector: N_0…N_4 keep tab10's blue, orange,
# green, red and purple (Hovey's own plots); tab10's washed-out members (light pink #e377c2, grey
# #7f7f7f, olive #bcbd22, cyan #17becf) and its near-black brown #8c564b are replaced by
# saturated colours of CIELAB lightness 30–70. Colours of similar hue sit at indices of different
# line style (i mod 3), so colour plus dash tells any two apart; 16 entries, prime to the three
# line styles, so N_i and N_{i+16} differ too.
BASIS_COLORS = [
    "#1f77b4",  # 0 blue
    "#ff7f0e",  # 1 orange
    "#2ca02c",  # 2 green
    "#d62728",  # 3 red
    "#9467bd",  # 4 purple
    "#cc7c56",  # 5 light sienna (L* 60; sienna #a0522d, L* 44, read dark when projected)
    "#e7298a",  # 6 magenta
    "#00897b",  # 7 teal
    "#b8860b",  # 8 dark goldenrod
    "#6b8e23",  # 9 olive drab
    "#a52a2a",  # 10 brown-red
    "#3f51b5",  # 11 indigo
    "#795548",  # 12 umber
    "#827717",  # 13 dark olive
    "#00838f",  # 14 dark cyan
    "#7b1fa2",  # 15 violet
]
BASIS_LINESTYLES = ["-", "--", "-."]

# A sequential palette for figures where the degree p varies and the index does not (Hovey
# Fig. 1.10): one hue (N_0's blue), darker with rising degree, so colour never claims an index.
DEGREE_COLORS = ["#9ecae1", "#6baed6", "#3182bd", "#08519c", "#08306b"]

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

# The result of a construction (its new or Bézier polygon, the piece it produces): one colour in
# every figure, far from every level colour, the control red and the curve navy.
RESULT = "#ff1493"  # deep pink: ΔE(CIELAB) ≥ 54 from every level colour, red and navy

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
    """The line style of N_i (period 3, prime to the palette's 16, so N_i and N_{i+16} differ)."""
    return BASIS_LINESTYLES[i % len(BASIS_LINESTYLES)]


def degree_color(p: int) -> str:
    """The colour of degree p where the degree varies (Hovey Fig. 1.10)."""
    return DEGREE_COLORS[min(p, len(DEGREE_COLORS) - 1)]
