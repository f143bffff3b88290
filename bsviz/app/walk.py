"""Step-by-step walkthroughs of constructions (``bsviz walk ID``).

A figure's :class:`~bsviz.figures.description.Walk` comes from its sketch, from ``@figure(...,
steps=fn)``, or from :mod:`bsviz.figures.walks` (declared by id). A layered walk holds the
complete scene, the step at which each layer appears, and one sentence per step (the Step's
``narrate()``, e.g. "P(3,3,4) lies 1/3 of the way from P(2,3,4) to P(3,4,5)"). Frame s shows the
background, earlier steps faint and step s highlighted; a framed walk holds one content per step
(a diagram, graph, table or scene), rendered by :func:`bsviz.render.render_png`. Frames are
written as ``<out>/<id>/step-NN.png`` (and optionally an animated GIF), or shown in a live
window (scene walks).
"""

from __future__ import annotations

import copy
from pathlib import Path

from bsviz.errors import BsvizError
from bsviz.figures.description import (
    Diagram,
    FigureSpec,
    Graph,
    Panels,
    Scene,
    Table,
    View2D,
    Walk,
)
from bsviz.figures.notation import parse, to_unicode
from bsviz.figures.walks import layered_frame


def walk_of(spec: FigureSpec) -> Walk:
    """The figure's walk, or a one-line user error if it has none."""
    if spec.steps is None:
        raise BsvizError(f"figure {spec.id} has no construction steps to walk through")
    walk = spec.steps()
    if walk.frames is not None:
        if len(walk.frames) != walk.count:
            raise RuntimeError(f"walk of {spec.id}: one frame per narrated step")
    elif len(walk.step_of) != len(walk.scene.layers):
        raise RuntimeError(f"walk of {spec.id}: step_of must name the step of every layer")
    return walk


def wrap(text: str, width: int) -> str:
    """``text`` broken into lines of at most ``width`` characters (titles must not be clipped)."""
    import textwrap

    return "\n".join(textwrap.wrap(text, width)) or text


def _titled(content, title: str, math: bool = False, size: float | None = None):
    """A copy of a frame's content with ``title`` (the narration) on top, never clipped: a plane
    scene's title is wrapped to its width by measured text and the image grows by the extra lines
    (the plot keeps its scale, the labels their places), at font ``size`` (the walk's
    :attr:`~bsviz.figures.description.Walk.title_size`); a graph's is wrapped at 100 characters.
    A mathtext title (``math``, :attr:`Walk.math_titles`) of a graph or diagram is set as
    written, at :data:`MATH_TITLE_SIZE`, in lines its renderer measures."""
    content = copy.copy(content)
    if math and isinstance(content, Graph | Diagram):
        return _math_titled(content, title)
    if isinstance(content, Diagram):  # its renderer wraps it, at its own size
        return _math_titled(content, math_title(title), None)
    if isinstance(content, Scene):
        return _titled_scene(content, title, size)
    if isinstance(content, Panels):
        first = _titled_scene(copy.copy(content.scenes[0]), title, size)
        content.scenes = [first, *content.scenes[1:]]
    elif isinstance(content, Graph) and content.size is not None:
        content.title = graph_lines(math_title(title), content.size[0])
    elif isinstance(content, Graph | Table):  # the renderer wraps to its width
        content.title = math_title(title)
    return content


#: The size of a walk's mathtext titles: mathtext sets sub- and superscripts at 0.7 of it, so
#: at 18 pt they are 12.6 pt, not smaller than the graphs' 12-pt tick digits (the narration's
#: Unicode N₀¹ drew its indices at ≈0.6 of the title, ≈9 pt, side by side).
MATH_TITLE_SIZE = 18


def _math_titled(content, title: str, size: float | None = MATH_TITLE_SIZE):
    """``content`` (a graph or diagram) with ``title`` at ``size``: its renderer breaks it into
    lines of measured width, never inside ``$…$`` (``render.graphs.math_lines``)."""
    content.title, content.title_size = title, size
    return content


def graph_lines(title: str, width_in: float) -> str:
    """``title`` broken by :func:`wrap_narration` into the lines the graph renderer keeps: its
    budget of characters for a figure ``width_in`` inches wide (``render.graphs.wrap_title``:
    0.55 em a character, half an inch of margin, at the title's FONT_SIZE + 2), so that no line
    ends on « à » and no number is left alone on the last one. The graph keeps its size, so a
    line more squeezes the plot: an inequality (« ≤ (k+1)h²‖f″‖∞/24 ») starts a line when
    holding it to the term before costs one (cao-11's steps 2–4 took 4 lines and lost ticks)."""
    from bsviz.figures import style

    chars = max(20, int((width_in - 0.5) * 72 / (0.55 * (style.FONT_SIZE + 2))))
    lines = wrap_narration(title, chars, balance=True)
    looser = wrap_narration(title, chars, balance=True, loose=INEQUALITIES)
    return "\n".join(looser if len(looser) < len(lines) else lines)


def math_title(text: str) -> str:
    """``text`` for a matplotlib title: each term in Unicode sub/superscripts where Unicode has
    them (``Bᵢ,₃``), else in mathtext (``S_f`` → ``$S_f$``: no subscript f exists, and the raw
    ``S_f`` is what a student must not read); a prime after such a term joins it (``$S_f'$``)
    and a dollar of the text is escaped."""
    out: list[str] = []
    parts = parse(text)
    for k, part in enumerate(parts):
        if isinstance(part, str):
            out.append(part.replace("$", r"\$"))
            continue
        base, sub, sup = part
        source = base + (f"_{{{sub}}}" if sub is not None else "")
        source += f"^{{{sup}}}" if sup is not None else ""
        plain = to_unicode(source)
        if "_" not in plain and "^" not in plain:
            out.append(plain)
            continue
        primes = ""  # the primes written after the term, moved into it
        if k + 1 < len(parts) and isinstance(parts[k + 1], str):
            rest = parts[k + 1]
            primes = rest[: len(rest) - len(rest.lstrip("′″"))]
            parts[k + 1] = rest[len(primes) :]
        ticks = primes.replace("″", "''").replace("′", "'")
        math = base + ("" if sub is None else "_{" + sub + "}") + ticks
        out.append("$" + math + ("" if sup is None else "^{" + sup + "}") + "$")
    return "".join(out)


def frame(walk: Walk, s: int) -> Scene:
    """Scene of step ``s`` (1-based): background, earlier steps faint, step s highlighted."""
    if not 1 <= s <= walk.count:
        raise BsvizError(f"step {s} does not exist; this walk has steps 1..{walk.count}")
    if walk.frames is not None:
        content = _titled(walk.frames[s - 1], walk.heading(s), walk.math_titles, walk.title_size)
        if isinstance(content, Scene) and not isinstance(content.view, View2D):
            # a 3-D frame's title band holds the walk's longest title: one camera for every
            # step, and no empty line over the box where every title is shorter than three
            content.title_lines = max(_title_lines(walk, k) for k in range(1, walk.count + 1))
        return content
    scene = layered_frame(walk.scene, walk.step_of, s)
    return _titled(scene, walk.heading(s), size=walk.title_size)


def _title_lines(walk: Walk, s: int) -> int:
    """How many lines step ``s``'s title takes once wrapped to its frame (:func:`_titled`)."""
    content = _titled(walk.frames[s - 1], walk.heading(s), walk.math_titles, walk.title_size)
    return content.title.count("\n") + 1


#: The font size a 3-D frame draws its wrapped title at (``render.scene3d.NARRATION_FONT``):
#: the title is wrapped to the width it has at that size, not at a plane title's 18.
NARRATION_3D = 14


def _titled_scene(scene: Scene, title: str, size: float | None = None) -> Scene:
    """``scene`` with ``title`` wrapped to its width at font ``size`` (None: ``TITLE_SIZE``);
    the image grows by the title's extra lines (and a larger title's taller band) so the plot
    keeps its scale and its labels their places."""
    from bsviz.figures.description import View2D
    from bsviz.figures.layout import TITLE_SIZE, text_size, title_band

    W, H = scene.size
    font = (size or TITLE_SIZE) if isinstance(scene.view, View2D) else NARRATION_3D
    measure = lambda line: text_size(line, font)[0]  # noqa: E731
    # a line break of the title is kept (hovey-5.14: one clause a line), each part wrapped
    lines = [x for part in title.split("\n") for x in wrap_narration(part, W - 24, measure, True)]
    text = "\n".join(lines)
    if not isinstance(scene.view, View2D):
        scene.title = text
        return scene
    if text_size(text, font)[0] > W - 24:  # one long word: widen the image
        W = int(text_size(text, font)[0]) + 24
    H = H + title_band(text, size) - title_band(scene.title, scene.title_size)
    scene.title, scene.title_size = text, size
    scene.size = (W, H)
    return scene


#: A word of the narration this short never ends a line (« à », « de », « = »): it goes with
#: the next one.
SHORT = 2
#: Words that never end a line either: articles and possessives go with their noun.
GLUED = frozenset({"the", "its", "their", "les", "des", "son", "ses", "leur", "une", "aux"})
#: A relation sign (or « … », « × ») written as a word never starts or ends a line: it stays
#: with the terms either side.
INEQUALITIES = frozenset({"≤", "≥", "<", ">"})
RELATIONS = frozenset({"=", "≤", "≥", "<", ">", "≈", "≠", "→", "…", "×"})
LAST_LINE = 0.2  # a last line of one word narrower than this part of the width takes another


def wrap_narration(
    text: str, width: float, measure=len, balance: bool = False, loose=frozenset()
) -> list[str]:
    """``text`` in lines no wider than ``width`` (``measure`` of a line: characters for the
    terminal, pixels for a frame's title), broken at ASCII spaces only (a no-break space holds
    « (0,4 ; 1,2) » and « 2/5 : » together), no line ending with a word of one or two
    characters, with an article or possessive (« the », « its », « les »: :data:`GLUED`) or
    with « = », no line starting with a relation sign (« = », « ≤ »: it stays with the term
    before it, « (45.41, 57.37) = C(0.9) »), no break inside a parenthesised, bracketed or
    braced expression that fits on one line (« (5/17 + 9/17 + 14/17)/3 »), and no last line a
    lone short word (« 1,2) », « à droite »): it takes the word before it from the line above.
    With ``balance`` (a centred title) the lines, as many as a greedy fill takes, are as even
    as they can be, broken after a clause where that costs little (:func:`_balanced`). The
    signs of ``loose`` may start a line (:func:`graph_lines`: « ≤ » rather than a line more)."""
    words = [w for w in text.replace("\n", " ").replace("\t", " ").split(" ") if w]
    units = _units(words, width, measure, loose)
    lines = _filled(units, width, measure)
    if balance and len(lines) > 1:
        lines = _balanced(units, len(lines), width, measure) or lines
    return [" ".join(line) for line in lines]


#: What a line ending at a clause (« , », « ; », « : ») is worth in :func:`_balanced`, against
#: the squares of the lines' widths (as parts of the line's width).
CLAUSE_BREAK = 0.04


def _balanced(units: list[str], count: int, width: float, measure) -> list[list[str]] | None:
    """``units`` in ``count`` lines no wider than ``width``, as even as they can be (the least
    sum of the squared widths) and broken after a clause where that costs little
    (:data:`CLAUSE_BREAK`); a last line of one short word is refused. None if none fits."""
    from bsviz.figures.layout import balanced_breaks

    m = len(units)
    size = [[0.0] * (m + 1) for _ in range(m + 1)]  # size[i][j]: units i..j-1 on one line
    for i in range(m):
        for j in range(i + 1, m + 1):
            size[i][j] = measure(" ".join(units[i:j]))

    def fits(i, j):  # no wider than the line, and not a lone short word last
        lone = j == m and j - i == 1 and i > 0 and size[i][j] < LAST_LINE * width
        return size[i][j] <= width and not lone

    def bonus(j):
        return CLAUSE_BREAK if j < m and units[j - 1].endswith((",", ";", ":")) else 0.0

    breaks = balanced_breaks(m, count, lambda i, j: size[i][j], width, fits, bonus)
    return None if breaks is None else [units[i:j] for i, j in breaks]


def _filled(units: list[str], width: float, measure) -> list[list[str]]:
    """``units`` filled greedily into lines no wider than ``width``, a lone short last word
    taking the one before it (:func:`wrap_narration`)."""
    lines: list[list[str]] = []
    for unit in units:
        if lines and measure(" ".join([*lines[-1], unit])) <= width:
            lines[-1].append(unit)
        else:
            lines.append([unit])
    while len(lines) > 1 and len(lines[-2]) > 1:  # an orphan: pull the word before it down
        if len(lines[-1]) > 1 or measure(lines[-1][0]) >= LAST_LINE * width:
            break
        moved = [lines[-2][-1], *lines[-1]]
        if measure(" ".join(moved)) > width:
            break
        lines[-2].pop()
        lines[-1] = moved
    return lines


_OPEN, _CLOSE = "([{", ")]}"


def _units(words: list[str], width: float, measure, loose=frozenset()) -> list[str]:
    """``words`` joined into the pieces a line may not break inside: a short (not a closing
    « 1) ») or :data:`GLUED` word with the next, a word ending with « = » with the next, a
    relation sign (:data:`RELATIONS`) with the words either side, and a parenthesised,
    bracketed or braced expression that fits on one line (« (5/17 + 9/17 + 14/17)/3 »,
    « {0×4, 28/51, 1×4} »); a wider one breaks where it must, and a chain of relations wider
    than the line breaks at them (before « ≤ », after « = »)."""
    depth, depths = 0, []  # the brackets still open after each word
    for word in words:
        depth = max(0, depth + sum(map(word.count, _OPEN)) - sum(map(word.count, _CLOSE)))
        depths.append(depth)
    held = [False] * len(words)  # held[i]: no break between words i and i + 1
    for i, word in enumerate(words[:-1]):
        nxt = words[i + 1]
        held[i] = (
            len(word) <= SHORT
            and not word.rstrip(",;:.").endswith(tuple(_CLOSE))
            or word in GLUED
            or word.endswith("=")
            or word in RELATIONS
            or nxt in RELATIONS - loose
        )
    for i in range(len(words)):
        before = depths[i - 1] if i else 0
        if depths[i] <= before:
            continue  # no bracket opens here
        k = next((k for k in range(i, len(words)) if depths[k] <= before), len(words) - 1)
        if measure(" ".join(words[i : k + 1])) <= width:
            held[i:k] = [True] * (k - i)  # the whole expression on one line
    units: list[str] = []
    for i, end in _pieces(held, 0, len(words)):
        if measure(" ".join(words[i:end])) <= width:
            units.append(" ".join(words[i:end]))
            continue
        # a chain of relations wider than the line breaks at them, as a last resort: before
        # « = » or « ≤ », and only where that is not enough after « = »
        for j in range(i, end - 1):
            held[j] = held[j] and not (words[j + 1] in RELATIONS and depths[j] == 0)
        for a, b in _pieces(held, i, end):
            if measure(" ".join(words[a:b])) > width:
                for j in range(a, b - 1):
                    held[j] = held[j] and not (words[j].endswith("=") and depths[j] == 0)
            units += [" ".join(words[c:d]) for c, d in _pieces(held, a, b)]
    return units


def _pieces(held: list[bool], start: int, end: int) -> list[tuple[int, int]]:
    """The (first, past-last) word indices of the runs of ``start:end`` that ``held`` joins."""
    cuts = [j for j in range(start, end) if j == start or not held[j - 1]]
    return list(zip(cuts, [*cuts[1:], end], strict=True))


def narration_panel(walk: Walk, s: int, figure_id: str, width: int = 80):
    """A rich Panel with the sentence of step ``s``, wrapped by :func:`wrap_narration` to a
    terminal of ``width`` columns (the panel's border and padding take 4)."""
    from rich.panel import Panel
    from rich.text import Text

    lines = wrap_narration(to_unicode(walk.narration[s - 1]), max(20, width - 4))
    text = Text("\n".join(lines), no_wrap=True, overflow="ignore")
    return Panel(text, title=f"{figure_id} — {walk.label(s)}", expand=False)


def is_scene_walk(walk: Walk) -> bool:
    """Whether every step of ``walk`` is a plane scene (the live window can show it)."""
    frames = walk.frames if walk.frames is not None else [walk.scene]
    return all(isinstance(f, Scene) for f in frames)


def listing(specs) -> list[tuple[str, int, str]]:
    """(id, step count, title) of every figure among ``specs`` that has a walk."""
    rows = []
    for spec in specs:
        if spec.steps is not None:
            rows.append((spec.id, walk_of(spec).count, spec.title))
    return rows


def _centred(image, size):
    """``image`` centred on a canvas of ``size`` filled with its background (corner) colour."""
    from PIL import Image

    canvas = Image.new("RGB", size, image.getpixel((0, 0)))
    canvas.paste(image, ((size[0] - image.width) // 2, (size[1] - image.height) // 2))
    return canvas


def write_frames(spec: FigureSpec, out, gif: bool = False, console=None) -> list[Path]:
    """Render every step of ``spec``'s walk into ``out/<id>/step-NN.png`` (and ``walk.gif``)."""
    from bsviz.files import prepare_out_dir, write_atomically
    from bsviz.render import render_png

    walk = walk_of(spec)
    folder = prepare_out_dir(Path(out) / spec.id)
    paths = []
    for s in range(1, walk.count + 1):
        if console is not None:
            console.print(narration_panel(walk, s, spec.id, console.width))
        path = folder / f"step-{s:02d}.png"
        scene = frame(walk, s)
        write_atomically(path, lambda tmp, scene=scene: render_png(scene, tmp))
        paths.append(path)
    if gif:
        from PIL import Image

        images = [Image.open(p).convert("RGB") for p in paths]
        # frames of a framed walk may differ in size: each is centred, unscaled, on a canvas
        # of the largest width and height, in its own background colour (its corner pixel)
        size = (max(im.width for im in images), max(im.height for im in images))
        images = [im if im.size == size else _centred(im, size) for im in images]
        gif_path = folder / f"{spec.id}.gif"

        def save(tmp):
            images[0].save(
                tmp,
                format="GIF",
                save_all=True,
                append_images=images[1:],
                duration=1500,
                loop=0,
            )

        write_atomically(gif_path, save)
        paths.append(gif_path)
    return paths


class WalkView:
    """Steps of a walk drawn into a plotter; ``move(+1)``/``move(-1)`` step and redraw.

    The keys of the live window call :meth:`move`; it needs no window, so tests drive it
    offscreen.
    """

    def __init__(self, walk: Walk, plotter, figure_id: str = "", console=None):
        self.walk, self.plotter, self.figure_id, self.console = walk, plotter, figure_id, console
        self.step = 1
        self.show()

    def show(self) -> None:
        """Draw the current step and print its narration."""
        from bsviz.render.scene import draw_scene

        self.plotter.clear_actors()
        draw_scene(frame(self.walk, self.step), self.plotter)
        if self.console is not None:
            self.console.print(
                narration_panel(self.walk, self.step, self.figure_id, self.console.width)
            )
        self.plotter.render()

    def move(self, delta: int) -> None:
        """Go ``delta`` steps forward (or back), staying within the walk."""
        new = min(max(self.step + delta, 1), self.walk.count)
        if new != self.step:
            self.step = new
            self.show()


def show_live(spec: FigureSpec, console=None) -> None:
    """A PyVista window: → or n for the next step, ← or p for the previous one, q to quit."""
    import pyvista as pv

    from bsviz.figures import style

    walk = walk_of(spec)
    if walk.frames is not None and not all(isinstance(f, Scene) for f in walk.frames):
        raise BsvizError(f"{spec.id}: its steps are graphs; write them with --out DIR")
    plotter = pv.Plotter(off_screen=False, window_size=list(walk.scene.size))
    plotter.set_background(style.BACKGROUND)
    view = WalkView(walk, plotter, spec.id, console)
    for key in ("Right", "n"):
        plotter.add_key_event(key, lambda: view.move(+1))
    for key in ("Left", "p"):
        plotter.add_key_event(key, lambda: view.move(-1))
    plotter.show(title=f"bsviz walk {spec.id}")


def walks(figures) -> list[tuple[FigureSpec, int]]:
    """The figures of ``figures`` that have a walkthrough, each with its number of steps."""
    return [(spec, walk_of(spec).count) for spec in figures if spec.steps is not None]
