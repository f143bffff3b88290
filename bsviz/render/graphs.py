"""matplotlib renderings: graphs of functions (Graph); recursion diagrams are in
:mod:`bsviz.render.diagrams`.

Only the object-oriented Agg API is used (no pyplot state), so renders are reproducible and safe
in worker processes.
"""

from __future__ import annotations

import functools
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
from matplotlib import patheffects, rc_context  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.ticker import AutoMinorLocator, Formatter, FuncFormatter, MultipleLocator  # noqa: E402
from matplotlib.transforms import ScaledTranslation, blended_transform_factory  # noqa: E402

from bsviz.figures import style  # noqa: E402
from bsviz.figures.description import Graph, Panel, Series  # noqa: E402
from bsviz.figures.layout import balanced_breaks  # noqa: E402

# no dates or versions in the files, so that two renders are the same bytes
METADATA = {"png": {"Software": None}, "svg": {"Date": None}, "pdf": {"CreationDate": None}}
ZERO = 1e-12  # |N_i(t)| below this is the zero part outside the support
MIN_LINEWIDTH = 1.5  # points: 2.1 px at 100 dpi, the thinnest data line of any graph
KNOT_SIZE, KNOT_STEP = 7.0, 8.0  # knot circles under the axis: size and stacking pitch (pt)
JUMP_SIZE = 7.5  # the filled and hollow dots at the jumps of a piecewise constant (pt)
LEGEND_WIDTH = 1.3  # inches per legend column: a fixed column, so plot areas do not jump
BERNSTEIN_MARKS = 11  # hollow markers per Bernstein overlay curve
# direct labels (peak indices, notes) keep a white rim: a curve crossing one cannot strike it out
HALO = [patheffects.withStroke(linewidth=3.0, foreground="white")]


def blank_page(width: float, height: float):
    """A figure ``width`` × ``height`` inches with one axes filling it, no axis drawn, its data
    coordinates in inches (diagrams and tables place everything themselves)."""
    fig = Figure(figsize=(width, height))
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_axis_off()
    ax.set_xlim(0, width)
    ax.set_ylim(0, height)
    return fig, ax


def save_figure(fig: Figure, path) -> None:
    """Write ``fig`` in the format of ``path``'s suffix: png, or svg/pdf (bsviz.render.vector)."""
    FigureCanvasAgg(fig)
    fmt = Path(path).suffix.lstrip(".").lower()
    fmt = fmt if fmt in METADATA else "png"
    fig.savefig(path, format=fmt, dpi=style.DPI * style.SCALE, metadata=METADATA[fmt])


def tick_label(v: float, _pos=None) -> str:
    """Tick text as the documents print it: 0, 0.5, 1 (not 0.0, 1.0), with a true minus."""
    text = f"{v:g}" if abs(v) >= 1e-12 else "0"
    return text.replace("-", "\u2212")


def support_only(y: np.ndarray) -> np.ndarray:
    """``y`` with NaN where it is zero and so are both neighbours: a basis function drawn over
    its support only (it still reaches the axis at the support's ends), so the zero parts of
    many functions do not pile up into a band along y = 0."""
    y = np.asarray(y, dtype=float)
    nonzero = np.abs(y) > ZERO
    keep = nonzero.copy()
    keep[1:] |= nonzero[:-1]
    keep[:-1] |= nonzero[1:]
    return np.where(keep, y, np.nan)


def is_steps(s: Series) -> bool:
    """A piecewise constant to be drawn with its jumps: ``s.steps``, or every value 0 or 1."""
    if s.steps is not None:
        return s.steps
    if s.role in ("sum", "bernstein") or (s.marker not in (None, ".")):
        return False
    y = np.asarray(s.y, dtype=float)
    finite = y[np.isfinite(y)]
    return len(finite) > 1 and bool(np.all((finite == 0) | (finite == 1)))


def step_runs(x, y):
    """The pieces of a piecewise constant: (start, stop, value) index ranges [start, stop)."""
    y = np.asarray(y, dtype=float)
    runs, a = [], None
    for j in range(len(y) + 1):
        end = j == len(y) or not np.isfinite(y[j]) or (a is not None and y[j] != y[a])
        if a is not None and end:
            runs.append((a, j, float(y[a])))
            a = None
        if j < len(y) and np.isfinite(y[j]) and a is None:
            a = j
    return runs


def draw_steps(ax, s: Series, color, ls, lw, zeros: bool, dot: float = JUMP_SIZE) -> None:
    """Hovey eq. 1.6: each piece closed at its left end (filled dot), open at its right end
    (hollow dot at the jump); the last piece closed where it reaches the end of the data."""
    x, y = np.asarray(s.x, dtype=float), np.asarray(s.y, dtype=float)
    labelled = False
    filled, hollow = [], []
    for a, b, v in step_runs(x, y):
        if v == 0 and not zeros:
            continue
        x_end = x[b] if b < len(x) else x[b - 1]
        label = None if labelled else s.label
        labelled = True
        if s.marker == ".":  # Hovey's sampled dots
            ax.plot(x[a:b], y[a:b], ls="none", marker=".", ms=4, color=color, label=label)
        else:
            ax.plot([x[a], x_end], [v, v], ls=ls, lw=lw, color=color, label=label)
        if a > 0 or v != 0:
            filled.append((x[a], v))
        if b < len(x):
            hollow.append((x[b], v))
        elif v != 0:
            filled.append((x[b - 1], v))
    common = {"ls": "none", "marker": "o", "ms": dot, "mew": 1.6, "color": color, "clip_on": False}
    if filled:
        ax.plot(*np.transpose(filled), mfc=color, zorder=4, **common)
    if hollow:
        ax.plot(*np.transpose(hollow), mfc=style.BACKGROUND, zorder=4, **common)


def _draw_series(ax, s: Series, many: bool, k: int = 0) -> None:
    color = s.color or (style.basis_color(s.index) if s.index is not None else style.CURVE)
    lw = max(s.linewidth or style.LINEWIDTH, MIN_LINEWIDTH)
    ls = s.linestyle or (style.basis_linestyle(s.index) if s.index is not None else "-")
    if s.role == "bernstein":  # sparse hollow markers: both curves visibly present, coinciding
        n = len(s.x)
        step = max(n // (BERNSTEIN_MARKS - 1), 1)
        ax.plot(
            s.x, s.y, ls="none", marker="o", ms=7, mfc="none", mew=1.4, color=s.color or style.TEXT,
            markevery=slice((k * step // 3) % step, None, step), label=s.label, zorder=3,
        )  # fmt: skip
        return
    if is_steps(s):
        draw_steps(ax, s, color, s.linestyle or "-", lw, zeros=not many)
        return
    y = support_only(s.y) if many and s.index is not None and s.role == "basis" else s.y
    if s.marker:
        hollow = s.marker == "o"  # hollow circles, like the control points of the scenes
        ax.plot(
            s.x,
            y,
            linestyle=s.linestyle or "none",
            lw=lw,
            marker=s.marker,
            markersize=7 if hollow else 4,
            markerfacecolor="none" if hollow else color,
            markeredgewidth=1.5 if hollow else 1.0,
            color=color,
            label=s.label,
        )
        return
    ax.plot(s.x, y, linestyle=ls, color=color, lw=lw, label=s.label)


def knot_rows(knots) -> list[np.ndarray]:
    """The knot values drawn in each row under the axis: row r holds every knot of
    multiplicity > r, so a knot repeated r times shows r stacked circles."""
    values, counts = np.unique(np.round(np.asarray(knots, dtype=float), 12), return_counts=True)
    return [values[counts > r] for r in range(int(counts.max()))] if len(values) else []


def _draw_knots(ax, knots) -> int:
    """Knots as dark-cyan hollow circles just under the x axis, stacked one per repeat; returns
    the number of rows (the tick labels move down by as many pitches)."""
    rows = knot_rows(knots)
    base = blended_transform_factory(ax.transData, ax.transAxes)
    for r, xs in enumerate(rows):
        down = (KNOT_SIZE / 2 + 2.0 + r * KNOT_STEP) / 72
        shift = ScaledTranslation(0, -down, ax.figure.dpi_scale_trans)
        ax.plot(
            xs, np.zeros(len(xs)), transform=base + shift, ls="none", marker="o", ms=KNOT_SIZE,
            mfc=style.BACKGROUND, mec=style.KNOT, mew=1.6, clip_on=False, zorder=6,
        )  # fmt: skip
    return len(rows)


def _minor_locator(panel: Panel, ticks, lim):
    """Quarters where the major ticks fall on quarters at most a unit apart (Hovey's grid, so ½
    and ¾ lie on grid lines), else matplotlib's automatic minors; ``panel.minor`` overrides."""
    if panel.minor:
        return MultipleLocator(panel.minor)
    if ticks is not None and len(ticks) > 1:
        q = np.sort(np.asarray(ticks, dtype=float)) * 4
        if np.allclose(q, np.round(q)) and np.diff(q).min() <= 4 and q[-1] - q[0] <= 64:
            return MultipleLocator(0.25)
    return AutoMinorLocator()


def _draw_panel(ax, panel: Panel, show_x: bool = True) -> None:
    ax.set_xscale(panel.xscale)
    ax.set_yscale(panel.yscale)
    many = sum(1 for s in panel.series if s.role == "basis" and s.index is not None) > 1
    for k, s in enumerate(panel.series):
        _draw_series(ax, s, many, k)
    if panel.xlim:
        ax.set_xlim(*panel.xlim)
    if panel.ylim:
        ax.set_ylim(*panel.ylim)
    if panel.xticks is not None:
        ax.set_xticks(panel.xticks)
    if panel.yticks is not None:
        ax.set_yticks(panel.yticks)
    ax.set_xlabel(panel.xlabel if show_x else "")
    ax.set_ylabel(panel.ylabel)
    if panel.title and not above(panel):  # a legend above the axes is headed by the title
        ax.set_title(panel.title)
    if panel.equal_aspect:
        ax.set_aspect("equal", adjustable="box")
    if panel.xscale == "linear":
        ax.xaxis.set_minor_locator(_minor_locator(panel, panel.xticks, ax.get_xlim()))
        ax.xaxis.set_major_formatter(FuncFormatter(tick_label))
    if panel.yscale == "linear":
        ax.yaxis.set_minor_locator(_minor_locator(panel, panel.yticks, ax.get_ylim()))
        ax.yaxis.set_major_formatter(FuncFormatter(tick_label))
    ax.grid(True, which="major", linestyle="-", color=style.GRID, lw=0.8)
    ax.grid(True, which="minor", linestyle=":", color=style.GRID, lw=0.6)
    ax.set_axisbelow(True)
    if panel.knots is not None and len(panel.knots):
        rows = _draw_knots(ax, panel.knots)
        ax.tick_params(axis="x", which="both", direction="in")
        ax.tick_params(axis="x", pad=3.0 + rows * KNOT_STEP)
    if not show_x:
        ax.tick_params(axis="x", which="both", labelbottom=False)
    for x, y, text, *rest in panel.texts:  # direct labels, at tick-label size
        ha, color = (list(rest) + ["center", style.TEXT][len(rest) :])[:2]
        ax.text(
            x, y, text, ha=ha, va="center", color=color, zorder=7,
            fontsize=style.MPL_RC["xtick.labelsize"], path_effects=HALO,
        )  # fmt: skip
    if panel.note:  # inside the plot, top left, as large as the tick labels
        ax.text(
            0.01, 0.97, panel.note, transform=ax.transAxes, ha="left", va="top",
            fontsize=style.MPL_RC["xtick.labelsize"], color=style.TEXT, zorder=7,
            bbox={"boxstyle": "round,pad=0.3", "fc": style.BACKGROUND, "ec": style.GRID,
                  "alpha": 0.9},
        )  # fmt: skip
    if panel.decimal != ".":
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_major_formatter(DecimalSign(axis.get_major_formatter(), panel.decimal))
            axis.set_minor_formatter(DecimalSign(axis.get_minor_formatter(), panel.decimal))


def _shares_x(graph: Graph) -> bool:
    """Stacked panels over the same x axis show its ticks and label once, at the bottom."""
    panels = graph.panels
    if graph.cols != 1 or len(panels) < 2:
        return False
    first = panels[0]
    return all(
        (p.xlim, p.xticks, p.xlabel, p.xscale)
        == (first.xlim, first.xticks, first.xlabel, first.xscale)
        and p.xlim is not None
        for p in panels
    )


@functools.lru_cache(4096)
def text_width(text: str, fontsize: float) -> float:
    """The advance width in points of one line of ``text`` at ``fontsize`` as a figure's text
    sets it: mathtext when it holds ``$…$`` (matplotlib's own rule), else DejaVu Sans."""
    from matplotlib.cbook import is_math_text
    from matplotlib.font_manager import FontProperties
    from matplotlib.textpath import TextToPath

    with rc_context(style.MPL_RC):
        prop = FontProperties(family=style.MPL_RC["font.family"], size=fontsize)
        w, _h, _d = TextToPath().get_text_width_height_descent(text, prop, is_math_text(text))
    return float(w)


#: Plain words that never end a line of a mathtext title: they go with what follows.
_HELD_WORDS = frozenset({"the", "its", "their", "a", "an", "at", "is", "on", "of", "to", "in"})


def _math_units(text: str) -> list[str]:
    """``text`` cut at its spaces outside ``$…$`` and outside parentheses (« (eq. 1.8) »,
    « ($i = 0$) »), a word of :data:`_HELD_WORDS` joined to the next."""
    units, start, math, depth = [], 0, False, 0
    for k, ch in enumerate(text):
        if ch == "$" and (k == 0 or text[k - 1] != "\\"):
            math = not math
        elif not math and ch in "([{":
            depth += 1
        elif not math and ch in ")]}":
            depth = max(0, depth - 1)
        elif ch == " " and not math and depth == 0:
            units.append(text[start:k])
            start = k + 1
    units.append(text[start:])
    units = [u for u in units if u]
    joined: list[str] = []
    for unit in units:
        if joined and joined[-1].rsplit(" ", 1)[-1].lower() in _HELD_WORDS:
            joined[-1] = f"{joined[-1]} {unit}"
        else:
            joined.append(unit)
    return joined


def math_lines(text: str, width_in: float, fontsize: float) -> str:
    """``text`` (with ``$…$`` mathtext) in as few lines as fit ``width_in`` inches less half an
    inch at ``fontsize``, measured as drawn (:func:`text_width`), as even as they can be (the
    least sum of squared widths); broken only between :func:`_math_units`, so each line is
    whole mathtext and no formula or parenthesis is split. Its own line breaks are kept."""
    room = (width_in - 0.5) * 72
    space = text_width("a a", fontsize) - text_width("aa", fontsize)
    lines = []
    for part in text.split("\n"):
        units = _math_units(part)
        widths = [text_width(u, fontsize) for u in units]

        def width(i, j, widths=widths):  # units i..j-1 on one line
            return sum(widths[i:j]) + space * (j - i - 1)

        count, used = 1, 0.0  # the greedy fill's line count
        for k, w in enumerate(widths):
            if k and used + space + w > room:
                count, used = count + 1, w
            else:
                used += (space if k else 0.0) + w
        breaks = balanced_breaks(
            len(units), count, width, room, lambda i, j: j - i == 1 or width(i, j) <= room
        )
        lines += [" ".join(units[i:j]) for i, j in breaks]
    return "\n".join(lines)


def wrap_title(text: str, width_in: float, fontsize: float) -> str:
    """``text`` wrapped to lines that fit ``width_in`` inches at ``fontsize`` points (DejaVu
    Sans averages about 0.55 em a character; a margin of half an inch is kept). A reference
    stays on one line: "Table 1.1", "eq. 1.8" are not split after their first word."""
    import re
    import textwrap

    text = re.sub(r"\b(Table|eq\.|Eq\.|Fig\.|Figure) (?=\d)", "\\1\u00a0", text)
    chars = max(20, int((width_in - 0.5) * 72 / (0.55 * fontsize)))
    lines = [w for line in text.splitlines() for w in (textwrap.wrap(line, chars) or [""])]
    return "\n".join(lines)


def legible(text: str) -> str:
    r"""Legend text whose fractions are set at full size: mathtext's inline ``\frac`` shrinks
    numerator and denominator to ≈8 px, below the tick labels; ``\dfrac`` does not."""
    return text.replace(r"\frac", r"\dfrac") if "$" in text else text


def above(panel: Panel) -> bool:
    """The legend goes over the axes, outside them (``legend_loc="above"``): where the data
    leave no empty corner large enough for it."""
    return panel.legend and panel.legend_loc == "above"


def _legend(target, ax, panel: Panel, inside: bool):
    handles, labels = ax.get_legend_handles_labels()
    if not labels:
        if above(panel) and panel.title:
            ax.set_title(panel.title)
        return None
    labels = [legible(label) for label in labels]
    if inside and above(panel):  # constrained layout makes room for it between title and plot
        return ax.legend(
            handles, labels, loc="lower center", bbox_to_anchor=(0.5, 1.0),
            ncols=panel.legend_columns, frameon=False, borderaxespad=0.2, title=panel.title,
            title_fontsize=style.MPL_RC["axes.titlesize"],
        )  # fmt: skip
    if inside:
        loc = panel.legend_loc
        return ax.legend(handles, labels, loc=loc, ncols=panel.legend_columns, frameon=True)
    return target.legend(
        handles, labels, loc="upper left", bbox_to_anchor=(0.0, 1.0), ncols=panel.legend_columns,
        frameon=True, borderaxespad=0.0,
    )  # fmt: skip


class DecimalSign(Formatter):
    """Tick text of ``inner`` with ``sign`` for the decimal point (the French comma; ``{,}``
    in mathtext so that no space follows it)."""

    def __init__(self, inner: Formatter, sign: str):
        self.inner, self.sign = inner, sign

    def set_locs(self, locs):
        """Let the wrapped formatter see the tick locations (it picks its format from them)."""
        self.inner.set_locs(locs)

    def get_offset(self):
        """The offset text (×10ⁿ, +c) with the decimal sign swapped."""
        return self._swap(self.inner.get_offset())

    def __call__(self, x, pos=None):
        """The wrapped formatter's text for ``x``, decimal sign swapped."""
        return self._swap(self.inner(x, pos))

    def _swap(self, text: str) -> str:
        return text.replace(".", "{" + self.sign + "}" if "$" in text else self.sign)


def render_graph(graph: Graph, path) -> None:
    """Draw ``graph`` into the PNG file ``path`` (see :func:`graph_figure`)."""
    with rc_context(style.MPL_RC):
        save_figure(graph_figure(graph), path)


def graph_figure(graph: Graph) -> Figure:
    """The matplotlib figure of ``graph`` (call inside ``rc_context(style.MPL_RC)``).

    Legends of a single column of panels sit in a fixed-width column on the right (one
    ``LEGEND_WIDTH`` per legend column), so graphs of one size have plot areas of one size; a
    legend repeated on stacked panels is shown once. Side-by-side panels, equal-aspect panels
    and ``legend_inside`` panels keep their legend inside the axes; ``legend_loc="above"`` puts
    it over its axes, headed by the panel's title.
    """
    size = graph.size or (style.GRAPH_WIDTH, style.PANEL_HEIGHT * graph.rows + 0.4)
    if graph.title and graph.title_size:  # the plots keep the size the figure gives them
        title = math_lines(graph.title, size[0], graph.title_size)
        extra = (title.count("\n") + 1) * 1.25 * graph.title_size / 72 + 0.1
        size = (size[0], round((size[1] + extra) * style.DPI) / style.DPI)
    fig = Figure(figsize=size, layout="constrained")
    shared = _shares_x(graph)
    outside = [
        p.legend and not (p.legend_inside or p.equal_aspect or above(p)) for p in graph.panels
    ]
    column = graph.cols == 1 and any(outside)
    if column:
        ncols = max(p.legend_columns for p, o in zip(graph.panels, outside, strict=True) if o)
        width = LEGEND_WIDTH * ncols
        gs = fig.add_gridspec(graph.rows, 2, width_ratios=[size[0] - width, width])
        axes, legend_axes = [], []
        for r in range(graph.rows):
            share = axes[0] if shared and axes else None
            axes.append(fig.add_subplot(gs[r, 0], sharex=share))
            legend_axes.append(fig.add_subplot(gs[r, 1]))
            legend_axes[-1].set_axis_off()
    else:
        grid = fig.subplots(graph.rows, graph.cols, squeeze=False, sharex=shared)
        axes, legend_axes = list(grid.ravel()), [None] * (graph.rows * graph.cols)
    shown = []
    last = len(graph.panels) - 1
    for k, (ax, panel) in enumerate(zip(axes, graph.panels, strict=False)):
        _draw_panel(ax, panel, show_x=not shared or k == last)
        if not panel.legend:
            continue
        inside = not (column and outside[k])
        labels = ax.get_legend_handles_labels()[1]
        if not inside and labels in shown:
            continue  # the same legend as a panel above: shown once
        shown.append(labels)
        _legend(legend_axes[k] if not inside else None, ax, panel, inside)
    for ax in axes[len(graph.panels) :]:
        ax.set_visible(False)
    if graph.title and graph.title_size:  # a walk's mathtext title, in measured lines
        fig.suptitle(title, fontsize=graph.title_size)
    elif graph.title:  # a walk step's narration, wrapped to the figure's width
        fs = style.FONT_SIZE + 2
        fig.suptitle(wrap_title(graph.title, size[0], fs), fontsize=fs)
    return fig
