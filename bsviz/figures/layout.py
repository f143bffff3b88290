"""Plane-scene geometry in pixels: the data-to-pixel frame, text metrics, label offsets.

Scenes in the plane have equal scales in x and y, so a direction in data space is the same
direction in pixels: labels are placed by a direction and a distance in pixels.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Pixels around the plot rectangle of a plane scene (room for ticks, axis labels, a title).
MARGIN = {"left": 90, "right": 30, "top": 60, "bottom": 80}
#: Extra pixels above the plot for a title, and for each further line of a wrapped title: the
#: pitch of a title's lines, ≈ 1.25 × its em (``TITLE_SIZE`` × :data:`EM_PER_SIZE` = 35 px).
TITLE_BAND, TITLE_LINE = 40, 44
TITLE_SIZE = 18  # font size of a scene's title
#: The line spacing of a title that gives the pitch :data:`TITLE_LINE`, measured: 44 px in the
#: PNG (VTK's text property) and in the SVG/PDF (matplotlib's ``linespacing``); VTK's 1.1, which
#: other texts keep, made 34 px, less than the em.
TITLE_LINE_SPACING = 1.27


def wrap_text(text: str, width: float, size: float = TITLE_SIZE) -> str:
    """``text`` broken at spaces into lines no wider than ``width`` pixels at font ``size``
    (a single word wider than that stays whole on its line). A no-break space (French « ; »,
    ``(0,48 ; 1,2)``) is no break: only ASCII spaces are."""
    lines: list[str] = []
    for word in str(text).replace("\n", " ").replace("\t", " ").split(" "):
        if not word:
            continue
        if lines and text_size(f"{lines[-1]} {word}", size)[0] <= width:
            lines[-1] = f"{lines[-1]} {word}"
        else:
            lines.append(word)
    return "\n".join(lines)


def balanced_breaks(m: int, count: int, size, width: float, fits, bonus=None):
    """The even breaking of ``m`` units into ``count`` lines: the (first, past-last) unit indices
    of each line, for the least sum of the squared line widths (``size(i, j)``, units i..j-1 on
    one line, as parts of ``width``) less ``bonus(j)`` for a line ending before unit j (a
    clause), over the lines ``fits(i, j)`` allows; None if none does. Ties go to the earliest
    break. It serves the walk titles (``app.walk.wrap_narration``) and the mathtext titles
    (``render.graphs.math_lines``)."""
    inf = float("inf")
    best = [[inf] * (m + 1) for _ in range(count + 1)]  # best[k][j]: units :j in k lines
    cut = [[0] * (m + 1) for _ in range(count + 1)]
    best[0][0] = 0.0
    for k in range(1, count + 1):
        for j in range(1, m + 1):
            for i in range(j):
                if best[k - 1][i] == inf or not fits(i, j):
                    continue
                cost = best[k - 1][i] + (size(i, j) / width) ** 2
                if bonus is not None:
                    cost -= bonus(j)
                if cost < best[k][j]:
                    best[k][j], cut[k][j] = cost, i
    if best[count][m] == inf:
        return None
    lines, j = [], m
    for k in range(count, 0, -1):
        lines.insert(0, (cut[k][j], j))
        j = cut[k][j]
    return lines


def title_drop(title) -> int:
    """Pixels a title is moved down when its first line has an accented capital (« Étape »):
    the accent rises above the font's ascent, where the title's top would otherwise be."""
    first = title.split("\n", 1)[0] if isinstance(title, str) else ""
    return 6 if any(c.isupper() and not c.isascii() for c in first) else 0


def title_band(title, size: float | None = None) -> int:
    """Pixels a title adds above the plot: ``title`` is a bool or the title's text, ``size``
    its font size (None: :data:`TITLE_SIZE`); a larger title's band and line pitch grow with
    its size (a walk's frame titles, :attr:`~bsviz.figures.description.Walk.title_size`)."""
    if not title:
        return 0
    lines = title.count("\n") + 1 if isinstance(title, str) else 1
    band, pitch = TITLE_BAND, TITLE_LINE
    if size is not None and size != TITLE_SIZE:
        band, pitch = round(TITLE_BAND * size / TITLE_SIZE), round(TITLE_LINE * size / TITLE_SIZE)
    return band + pitch * (lines - 1) + title_drop(title)


@dataclass
class Frame2D:
    """The exact map between data and pixels of a plane scene."""

    width: int
    height: int
    scale: float  # data units per pixel
    cx: float  # data point at the window's centre
    cy: float
    x0: int  # the plot rectangle, in pixels
    y0: int
    x1: int
    y1: int

    @staticmethod
    def margins(view, title, title_size=None) -> tuple[float, float, float, float]:
        """(left, right, bottom, top) pixels around the plot rectangle; ``title`` a bool or the
        title text (each line after the first adds :data:`TITLE_LINE` pixels), ``title_size``
        its font size (None: :data:`TITLE_SIZE`; :func:`title_band`)."""
        if not view.axes:  # nothing to label around the plot: a thin border of air
            return 12, 12, 12, 12 + title_band(title, title_size)
        top = MARGIN["top"] if view.top_margin is None else view.top_margin
        top += title_band(title, title_size)
        return MARGIN["left"], MARGIN["right"], MARGIN["bottom"], top

    @classmethod
    def fitted_size(cls, view, size, title, title_size=None) -> tuple[int, int]:
        """``size`` shrunk so that the equal-aspect plot fills it: no empty bands."""
        W, H = size
        left, right, bottom, top = cls.margins(view, title, title_size)
        pw, ph = W - left - right, H - top - bottom
        xr = view.xlim[1] - view.xlim[0]
        yr = view.ylim[1] - view.ylim[0]
        s = max(xr / pw, yr / ph)
        return int(round(W - (pw - xr / s))), int(round(H - (ph - yr / s)))

    @classmethod
    def fit(cls, view, size, title, title_size=None) -> Frame2D:
        W, H = size
        left, right, bottom, top = cls.margins(view, title, title_size)
        pw, ph = W - left - right, H - top - bottom
        xr = view.xlim[1] - view.xlim[0]
        yr = view.ylim[1] - view.ylim[0]
        s = max(xr / pw, yr / ph)  # equal scales: the tighter direction decides
        # centre the data window inside the plot rectangle
        pcx, pcy = left + pw / 2, bottom + ph / 2
        dcx, dcy = sum(view.xlim) / 2, sum(view.ylim) / 2
        cx = dcx + (W / 2 - pcx) * s
        cy = dcy + (H / 2 - pcy) * s
        f = cls(W, H, s, cx, cy, 0, 0, 0, 0)
        f.x0, f.y0 = (int(round(v)) for v in f.to_px(view.xlim[0], view.ylim[0]))
        f.x1, f.y1 = (int(round(v)) for v in f.to_px(view.xlim[1], view.ylim[1]))
        return f

    def to_px(self, x, y):
        return self.width / 2 + (x - self.cx) / self.scale, self.height / 2 + (
            y - self.cy
        ) / self.scale

    def to_data(self, px, py):
        return self.cx + (px - self.width / 2) * self.scale, self.cy + (
            py - self.height / 2
        ) * self.scale


def ring_radius(label) -> float:
    """Pixel radius of the ring around a ``circled`` label: room for two digits inside."""
    return 1.2 * label.size


SUBSCRIPTS = str.maketrans("0123456789+-=()", "₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎")


def subscript(text) -> str:
    """``subscript(12)`` → '₁₂' (DejaVu Sans, the scenes' font, has these glyphs)."""
    return str(text).translate(SUBSCRIPTS)


def outward_offsets(anchors, center=None, distance: float = 24.0) -> list[tuple[float, float]]:
    """Pixel offsets that push each label away from ``center`` (default: the anchors' centroid).

    Labels of control points and knots placed this way sit outside the polygon.
    """
    A = np.asarray(anchors, dtype=float)[:, :2]
    c = A.mean(axis=0) if center is None else np.asarray(center, dtype=float)[:2]
    out = []
    for a in A:
        d = a - c
        n = np.linalg.norm(d)
        d = np.array([0.0, 1.0]) if n < 1e-12 else d / n
        out.append((float(d[0] * distance), float(d[1] * distance)))
    return out


def normal_offsets(points, tangents, center=None, distance: float = 24.0):
    """Offsets along each point's curve normal, on the side away from ``center``."""
    P = np.asarray(points, dtype=float)[:, :2]
    D = np.asarray(tangents, dtype=float)[:, :2]
    c = P.mean(axis=0) if center is None else np.asarray(center, dtype=float)[:2]
    out = []
    for p, d in zip(P, D, strict=True):
        n = np.array([-d[1], d[0]])
        norm = np.linalg.norm(n)
        n = np.array([0.0, 1.0]) if norm < 1e-12 else n / norm
        if np.dot(n, p - c) < 0:
            n = -n
        out.append((float(n[0] * distance), float(n[1] * distance)))
    return out


def spread_labels(
    anchor_px,
    offsets,
    min_gap: float = 26.0,
    iterations: int = 60,
    obstacles=None,
    clearance: float = 20.0,
):
    """Nudge label positions (pixels) apart until no two are closer than ``min_gap``.

    ``anchor_px`` are the labelled points in pixels; ``obstacles`` are fixed points (markers)
    that a label keeps ``clearance`` pixels away from. Returns new offsets. Deterministic.
    """
    A = np.asarray(anchor_px, dtype=float)
    pos = A + np.asarray(offsets, dtype=float)
    O = np.zeros((0, 2)) if obstacles is None else np.asarray(obstacles, dtype=float).reshape(-1, 2)
    for _ in range(iterations):
        moved = False
        for i in range(len(pos)):
            for j in range(i + 1, len(pos)):
                d = pos[j] - pos[i]
                dist = np.hypot(*d)
                if dist < min_gap:
                    unit = d / dist if dist > 1e-9 else np.array([1.0, 0.0])
                    push = unit * (min_gap - dist) / 2
                    pos[i] -= push
                    pos[j] += push
                    moved = True
            for o in O:
                d = pos[i] - o
                dist = np.hypot(*d)
                if dist < clearance:
                    unit = d / dist if dist > 1e-9 else np.array([0.0, 1.0])
                    pos[i] += unit * (clearance - dist)
                    moved = True
        if not moved:
            break
    return [tuple(map(float, o)) for o in pos - A]


# -- label placement ------------------------------------------------------------------------------

#: Advance widths of DejaVu Sans (the scenes' font) in ems, measured with FreeType.
_ADVANCE = {
    0.23: "′",
    0.25: "₍₎",
    0.27: "'",
    0.28: "ijlî",
    0.29: "IJ",
    0.32: " \u00a0,.·",  # the no-break space of French typography is a space
    0.34: "/:;\\|",
    0.35: "f",
    0.36: "-",
    0.37: "″",
    0.39: "()[]t",
    0.4: "!₀₁₂₃₄₅₆₇₈₉⁰¹²³⁴⁵⁶⁷⁸⁹",
    0.41: "r",
    0.46: '"',
    0.5: "*_`–",
    0.52: "sz∂",
    0.53: "?₊₋₌",
    0.54: "ε",
    0.55: "cç",
    0.56: "L",
    0.58: "Fk",
    0.59: "vxyγκλ",
    0.6: "Pτπ",
    0.61: "TYaoθδâàô«»",
    0.62: "eéèê",
    0.63: "ESbdghnpquσΣû",
    0.64: "$0123456789{}βμ",
    0.66: "Kαφψ",
    0.68: "AVΔ",
    0.69: "BRXZ",
    0.7: "C",
    0.73: "U",
    0.75: "HN",
    0.77: "DG",
    0.78: "&",
    0.79: "OQ",
    0.82: "w",
    0.83: "∞",
    0.84: "#+<=>^~−×ω≤≥≈",
    0.86: "M",
    0.95: "%",
    0.97: "m½¼¾",
    0.99: "W",
    1.0: "@…—",
    1.02: "œ",
}
_WIDTH = {ch: w for w, chars in _ADVANCE.items() for ch in chars}
#: Pixels per em of a PyVista text of font size 1 (measured: size 16 sets 10 "H" in 234 px).
EM_PER_SIZE = 1.95


def text_size(text: str, size: float) -> tuple[float, float]:
    """Pixel width and height of ``text`` drawn by the scenes at font ``size`` (one line each).

    Widths come from DejaVu Sans' advance widths (unknown characters count 0.64 em); the height
    is the font's ink height from descender to accent, 0.95 em, per line.
    """
    em = EM_PER_SIZE * size
    lines = str(text).split("\n")
    width = max(sum(_WIDTH.get(ch, 0.64) for ch in line) for line in lines)
    return width * em + 2.0, 0.95 * em * len(lines) + 2.0


#: the y-axis title's centre, pixels left of the plot frame, when no tick label is in its way
YLABEL_OFFSET = 62


def ylabel_x(x0: float, cy: float, ylabel: str, ticks_px) -> float:
    """Pixel x of the centre of the rotated y-axis title of a plane scene.

    ``ticks_px`` holds (text, pixel y) of the y tick labels, drawn right-aligned 12 px left of
    the frame at font 13; the title (font 15, turned 90°, centred at pixel y ``cy``) keeps
    :data:`YLABEL_OFFSET` left of the frame unless a tick label level with it would touch it:
    then it moves left to keep 8 px clear of that label.
    """
    length, thick = text_size(ylabel, 15)  # turned: its width runs along y
    x = x0 - YLABEL_OFFSET
    for text, py in ticks_px:
        w, h = text_size(text, 13)
        if abs(py - cy) < (length + h) / 2:
            x = min(x, x0 - 12 - w - 8 - thick / 2)
    return x


def label_box(label) -> tuple[float, float]:
    """Pixel (width, height) a label takes: its text, or its ring for a ``circled`` label."""
    if label.circled or label.boxed:
        d = 2 * ring_radius(label) + 2.0
        return d, d
    return text_size(label.text, label.size)


#: pixels added at the left and right of a page of panels: a panel's title may be as wide as its
#: canvas, and a title beside another panel has that panel's margin, but one at the page's edge
#: would sit 5 px from it; the edge never widens a page past PROJECTOR_WIDTH (a 1920-px
#: projector shows such a page at its own pixel size)
PANEL_EDGE = 8
PROJECTOR_WIDTH = 1920


def panel_layout(sizes, cols: int) -> tuple[int, int, list[tuple[int, int]]]:
    """The page of a figure's panels (``sizes``: each panel's (width, height) in pixels) in rows
    of ``cols``: (page width, page height, each panel's top-left corner). Each column is as wide
    as its widest panel and each row as tall as its tallest, so a narrow panel leaves no gap
    beside it; a panel narrower than its column is centred in it, and every panel of a row
    starts at the row's top, so the panels' titles (a), (b), (c) stay on one line; the page
    keeps :data:`PANEL_EDGE` free at its left and right (less if that would make it wider than
    :data:`PROJECTOR_WIDTH`)."""
    rows = -(-len(sizes) // cols)
    widths = [0] * cols
    heights = [0] * rows
    for k, (w, h) in enumerate(sizes):
        r, c = divmod(k, cols)
        widths[c] = max(widths[c], int(w))
        heights[r] = max(heights[r], int(h))
    edge = max(0, min(PANEL_EDGE, (PROJECTOR_WIDTH - sum(widths)) // 2))
    left = edge + np.concatenate([[0], np.cumsum(widths)]).astype(int)
    top = np.concatenate([[0], np.cumsum(heights)]).astype(int)
    corners = []
    for k, (w, _) in enumerate(sizes):
        r, c = divmod(k, cols)
        corners.append((int(left[c] + (widths[c] - int(w)) // 2), int(top[r])))
    return int(left[-1]) + edge, int(top[-1]), corners
