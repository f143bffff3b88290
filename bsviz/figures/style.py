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


# -- themes and scale (issue #13) -----------------------------------------------------------------
# Two palettes: "light" is every constant above, exactly; "dark" (dim rooms; Hovey's own PDF pages
# are #232323 with light text) re-chooses each colour for contrast on the dark background, with
# the same hue per role and per index (N_i's colour keeps its hue in both). One switch selects
# them: :func:`look` (a context manager) or :func:`set_look`, which rebind this module's names so
# that ``style.X`` reads follow; :func:`themed` translates any colour of the light palette (and
# the few names the figures use) into the current theme, for descriptions that captured a light
# colour at import time; the renderers draw descriptions through
# :func:`bsviz.figures.theming.themed_content` and their own colours through :func:`themed`.

THEMES = ("light", "dark")
#: ``--scale`` bounds: a 1000 × 800 scene at 4× is 4000 × 3200 pixels (SSAA renders twice that).
SCALE_RANGE = (0.5, 4.0)

BACKGROUND = "white"  # the figure's background
FRAME = "#303030"  # the frame, ticks and axes of a plane scene
AXES_EDGE = "#404040"  # matplotlib spines
FAINT_INK = "#b8b8b8"  # text of earlier walk steps

_ROLES = (
    "BASIS_COLORS", "DEGREE_COLORS", "CURVE", "CONTROL", "KNOT", "SUM", "GRID", "TEXT",
    "LEVEL_COLORS", "GUIDE", "INTERVAL", "NOTE", "COMB", "COMB_TOOTH", "COMPARE", "BOUND",
    "SAMPLE", "PATCH_COLORS", "NET", "EVALUATION", "RESULT", "BACKGROUND", "FRAME", "AXES_EDGE",
    "FAINT_INK", "MPL_RC",
)  # fmt: skip
LIGHT = {name: globals()[name] for name in _ROLES}

DARK_BACKGROUND = "#232323"  # Hovey's PDF page
# N_i on dark: the light palette's hue per index, lighter (CIELAB L 62–84), WCAG contrast ≥ 5:1
# against the background; same-dash pairs ΔE > 30, all pairs ΔE > 10 (tests/test_style.py).
DARK_BASIS_COLORS = [
    "#5aa9ff",  # 0 blue
    "#ffa040",  # 1 orange
    "#5fd35f",  # 2 green
    "#ff6f6f",  # 3 red
    "#c59cff",  # 4 purple
    "#e49660",  # 5 sienna
    "#ff6ac8",  # 6 magenta
    "#2fd0b5",  # 7 teal
    "#f2cc3a",  # 8 goldenrod
    "#a9d46a",  # 9 olive drab
    "#e88a8a",  # 10 brown-red
    "#8fa2ff",  # 11 indigo
    "#cfae90",  # 12 umber
    "#d4d45a",  # 13 dark olive
    "#58d6ea",  # 14 dark cyan
    "#b070ff",  # 15 violet
]
DARK = {
    "BASIS_COLORS": DARK_BASIS_COLORS,
    # one hue, growing lighter (more contrast on dark) with the degree
    "DEGREE_COLORS": ["#3a70a8", "#3f7fbf", "#5ea3e6", "#93c4f5", "#cfe6ff"],
    "CURVE": "#9ec5ff",
    "CONTROL": "#ff5c5c",
    "KNOT": "#3fe0d0",
    "SUM": "#f0f0f0",
    "GRID": "#4a4a4a",
    "TEXT": "#ebebeb",  # not #e8e8e8: a light-theme fill (a table's header) must not read as text
    "LEVEL_COLORS": ["#ff6f6f", "#5fd35f", "#c59cff", "#ffa040", "#cfae90"],
    "GUIDE": "#8a8a8a",
    "INTERVAL": "#7fb8e6",
    "NOTE": "#c4c4c4",
    "COMB": "#ffa040",
    "COMB_TOOTH": "#6a6a6a",
    "COMPARE": "#ffa040",
    "BOUND": "#5a5a5a",
    "SAMPLE": "#ffb347",
    "PATCH_COLORS": ["#5aa9ff", "#ffa040", "#5fd35f", "#ff6f6f", "#c59cff", "#58d6ea"],
    "NET": "#ff7a7a",
    "EVALUATION": "#9ec5ff",
    "RESULT": "#ff4fb4",
    "BACKGROUND": DARK_BACKGROUND,
    "FRAME": "#cacaca",
    "AXES_EDGE": "#b4b4b4",
    "FAINT_INK": "#5c5c5c",
}
DARK["MPL_RC"] = {
    **MPL_RC,
    "grid.color": DARK["GRID"],
    "axes.edgecolor": DARK["AXES_EDGE"],
    "axes.facecolor": DARK_BACKGROUND,
    "axes.labelcolor": DARK["TEXT"],
    "text.color": DARK["TEXT"],
    "xtick.color": DARK["AXES_EDGE"],
    "ytick.color": DARK["AXES_EDGE"],
    "xtick.labelcolor": DARK["TEXT"],
    "ytick.labelcolor": DARK["TEXT"],
    "legend.facecolor": "#2c2c2c",
    "legend.edgecolor": "#6a6a6a",
    "savefig.facecolor": DARK_BACKGROUND,
    "figure.facecolor": DARK_BACKGROUND,
}
PALETTES = {"light": LIGHT, "dark": DARK}

THEME = "light"
SCALE = 1.0

# the colour names the figures and renderers use, as #rrggbb
NAMED = {
    "white": "#ffffff", "black": "#000000", "navy": "#000080", "red": "#ff0000",
    "orange": "#ffa500", "darkcyan": "#008b8b", "blue": "#0000ff", "green": "#008000",
    "gray": "#808080", "grey": "#808080",
}  # fmt: skip


def _hex(color) -> str | None:
    """``color`` as lowercase ``#rrggbb``, or None when it is not a name of :data:`NAMED` or hex."""
    if not isinstance(color, str):
        return None
    c = NAMED.get(color.lower(), color.lower())
    if c.startswith("#") and len(c) == 4:
        c = "#" + "".join(ch * 2 for ch in c[1:])
    if c.startswith("#") and len(c) == 7:
        try:
            int(c[1:], 16)
        except ValueError:
            return None
        return c
    return None


def _pairs(light, dark) -> list[tuple[str, str]]:
    if isinstance(light, list):
        return [p for a, b in zip(light, dark, strict=True) for p in _pairs(a, b)]
    return [(_hex(light), _hex(dark))]


def _dark_map() -> dict[str, str]:
    """Every colour of the light palette → its dark counterpart (one answer per colour)."""
    out: dict[str, str] = {}
    for name in _ROLES:
        if name == "MPL_RC":
            continue
        for a, b in _pairs(LIGHT[name], DARK[name]):
            out.setdefault(a, b)
    return out


DARK_MAP = _dark_map()
DARK_VALUES = frozenset(
    v for name in _ROLES if name != "MPL_RC" for _, v in _pairs(DARK[name], DARK[name])
)


def relative_luminance(color) -> float:
    """WCAG 2 relative luminance of ``#rrggbb`` (sRGB linearised)."""
    c = _hex(color)
    rgb = [int(c[k : k + 2], 16) / 255 for k in (1, 3, 5)]
    lin = [v / 12.92 if v <= 0.04045 else ((v + 0.055) / 1.055) ** 2.4 for v in rgb]
    return 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2]


def contrast(a, b) -> float:
    """WCAG 2 contrast ratio of two colours (1 to 21)."""
    la, lb = sorted((relative_luminance(a), relative_luminance(b)), reverse=True)
    return (la + 0.05) / (lb + 0.05)


def _on_dark(c: str) -> str:
    """A colour outside the palette, for the dark background: its HLS lightness mirrored between
    the background's and the text's (white → background, black → text, a faint tint stays faint),
    hue and saturation kept (a pale tint's saturation lowered); ink that was legible on white
    (contrast ≥ 3) stays ≥ 3 on dark."""
    import colorsys

    r, g, b = (int(c[k : k + 2], 16) / 255 for k in (1, 3, 5))
    h, lum, s = colorsys.rgb_to_hls(r, g, b)
    lo, hi = 0x23 / 255, 0xF0 / 255
    light = hi - lum * (hi - lo)
    if lum > 0.85:  # a pale tint (a highlighted cell's fill): a muted dark tint, not a vivid one
        s *= 0.45

    def rgb(lightness):
        return "#" + "".join(f"{round(v * 255):02x}" for v in colorsys.hls_to_rgb(h, lightness, s))

    out = rgb(light)
    if contrast(c, "#ffffff") >= 3:
        while contrast(out, DARK_BACKGROUND) < 3 and light < 0.95:
            light += 0.02
            out = rgb(light)
    return out


_FINAL: set[str] = set()


def final(color: str) -> str:
    """Mark ``color`` (made for the current dark theme, e.g. a faint mix with its background) as
    already themed: :func:`themed` returns it unchanged."""
    c = _hex(color)
    if c is not None:
        _FINAL.add(c)
    return color


def mix(color, other, keep: float) -> str:
    """``keep`` of ``color`` and ``1 - keep`` of ``other``, as ``#rrggbb``; a colour that is
    not hex or a known name gives :data:`FAINT_INK`."""
    a, b = _hex(color), _hex(other)
    if a is None or b is None:
        return FAINT_INK
    pa, pb = ([int(c[k : k + 2], 16) for k in (1, 3, 5)] for c in (a, b))
    return "#" + "".join(f"{round(y + keep * (x - y)):02x}" for x, y in zip(pa, pb, strict=True))


def themed(color):
    """``color`` in the current theme: unchanged in the light one; in the dark one the light
    palette's counterpart, a dark-palette colour kept, any other colour mirrored
    (:func:`_on_dark`)."""
    if THEME == "light" or color is None:
        return color
    c = _hex(color)
    if c is None:
        return color  # "none", matplotlib names: left to the renderer
    if c in DARK_VALUES or c in _FINAL:
        return c
    if c in DARK_MAP:
        return DARK_MAP[c]
    return _on_dark(c)


def set_look(theme: str = "light", scale: float = 1.0) -> None:
    """Select the palette (``light`` or ``dark``) and the pixel scale for what is drawn next."""
    from bsviz.errors import BsvizError

    if theme not in PALETTES:
        raise BsvizError(f"--theme {theme}: choose light or dark")
    scale = check_scale(scale)
    global THEME, SCALE
    if theme != "light":
        _LightImports.install()
    globals().update(PALETTES[theme])
    THEME, SCALE = theme, scale


class light_palette:
    """``with style.light_palette():`` runs code (a module's first import) with the light
    palette's colours in this module, the theme and scale otherwise unchanged, then restores
    the current palette: what the code captures (``from bsviz.figures.style import CONTROL``,
    ``HULL = style.GUIDE``) is the light colour that :func:`themed` translates."""

    def __enter__(self):
        self.saved = {name: globals()[name] for name in _ROLES}
        globals().update(LIGHT)
        return self

    def __exit__(self, *exc):
        globals().update(self.saved)
        return False


class _LightImports:
    """A ``sys.meta_path`` finder, installed when a dark look is first selected: a ``bsviz``
    module imported for the first time runs in :class:`light_palette`. Without it a module first
    imported under the dark look keeps dark colours as its "light" ones, and a later light
    figure in the same process (a test, a presenter) draws them on white."""

    installed = False

    @classmethod
    def install(cls) -> None:
        import sys

        if not cls.installed:
            sys.meta_path.insert(0, cls())
            cls.installed = True

    def find_spec(self, name, path=None, target=None):
        import sys

        if not name.startswith("bsviz."):
            return None
        for finder in sys.meta_path:
            if finder is self or not hasattr(finder, "find_spec"):
                continue
            spec = finder.find_spec(name, path, target)
            if spec is not None:
                if spec.loader is not None and hasattr(spec.loader, "exec_module"):
                    spec.loader = _LightLoader(spec.loader)
                return spec
        return None


class _LightLoader:
    """A module's loader whose ``exec_module`` runs in :class:`light_palette`."""

    def __init__(self, loader):
        self.loader = loader

    def create_module(self, spec):
        return self.loader.create_module(spec)

    def exec_module(self, module):
        with light_palette():
            self.loader.exec_module(module)

    def __getattr__(self, name):
        return getattr(self.loader, name)


def check_scale(scale) -> float:
    """``scale`` as a float within :data:`SCALE_RANGE`, else a one-line error."""
    from bsviz.errors import BsvizError

    lo, hi = SCALE_RANGE
    try:
        value = float(scale)
    except (TypeError, ValueError):
        raise BsvizError(f"--scale {scale}: not a number; use e.g. 1, 1.5 or 2") from None
    if not lo <= value <= hi:  # also refuses nan
        raise BsvizError(f"--scale {scale}: choose a number from {lo:g} to {hi:g}")
    return value


def scale_of_dpi(dpi) -> float:
    """The scale of ``--dpi D``: D / :data:`DPI` (100 dpi is today's 1×)."""
    from bsviz.errors import BsvizError

    try:
        value = float(dpi)
    except (TypeError, ValueError):
        raise BsvizError(f"--dpi {dpi}: not a number; use e.g. 100, 150 or 200") from None
    lo, hi = (DPI * v for v in SCALE_RANGE)
    if not lo <= value <= hi:
        raise BsvizError(f"--dpi {dpi}: choose a number from {lo:g} to {hi:g}")
    return value / DPI


def current_look() -> tuple[str, float]:
    """(theme, scale) now selected."""
    return THEME, SCALE


class look:
    """``with style.look("dark", 2):`` draws in that theme and scale, then restores the former."""

    def __init__(self, theme: str | None = "light", scale: float | None = 1.0):
        self.theme, self.scale = theme, scale

    def __enter__(self):
        self.saved = current_look()
        theme = self.saved[0] if self.theme is None else self.theme
        scale = self.saved[1] if self.scale is None else self.scale
        set_look(theme, scale)
        return self

    def __exit__(self, *exc):
        set_look(*self.saved)
        return False
