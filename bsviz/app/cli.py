"""The command line: ``bsviz list``, ``bsviz build``.

User errors (unknown figure id, unwritable --out, bad numbers) print one line on stderr and exit
with status 2, never a traceback.
"""

from __future__ import annotations

import json
import os
import sys

from bsviz.display import display_name, offscreen_without_display

offscreen_without_display()  # before VTK is imported

import typer  # noqa: E402

from bsviz import __version__  # noqa: E402
from bsviz.errors import BsvizError  # noqa: E402

app = typer.Typer(
    name="bsviz",
    help="Figures of Bézier curves, B-splines, NURBS and B-spline surfaces, rebuilt from the "
    "mathematics of three course documents.",
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
)


def _version(value: bool) -> None:
    if value:
        print(f"bsviz {__version__}")
        raise typer.Exit()


@app.callback()
def _main(
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Print the version and exit."
    ),
) -> None:
    """bsviz: teaching figures for B-splines."""


@app.command("list")
def list_figures(
    patterns: list[str] = typer.Argument(None, help="Figure ids or glob patterns (hovey-1.*)."),
    as_json: bool = typer.Option(False, "--json", help="Print JSON instead of a table."),
    lang: str = typer.Option(None, "--lang", help="Language of titles and captions (en, fr)."),
) -> None:
    """List figures: id, title, lesson and source."""
    from bsviz.figures.i18n import choose

    with choose(lang):
        _list_figures(patterns, as_json)


def _list_figures(patterns, as_json: bool) -> None:
    from bsviz.app.lessons import select

    figures = select(patterns or [])
    if as_json:
        rows = [
            {
                "id": f.id,
                "title": f.title,
                "caption": f.caption,
                "lesson": f.lesson,
                "source": {
                    "document": f.source.document,
                    "figure": f.source.figure,
                    "page": f.source.page,
                },
            }
            for f in figures
        ]
        print(json.dumps(rows, indent=2, ensure_ascii=False))
        return
    from rich.console import Console
    from rich.table import Table

    table = Table("id", "title", "lesson", "source")
    for f in figures:
        table.add_row(f.id, f.title, f.lesson, str(f.source))
    Console().print(table)


THEME_HELP = "light (default) or dark (a near-black background for dim rooms)."
SCALE_HELP = "Pixels × N with the same layout (0.5 to 4; e.g. 2 for print or a 4K projector)."
DPI_HELP = "The same as --scale D/100: 100 is the default size, 200 twice the pixels."


def checked_look(theme: str | None, scale: float | None, dpi: float | None) -> tuple[str, float]:
    """(theme, scale) from ``--theme``, ``--scale`` and ``--dpi``, else a one-line error."""
    from bsviz.figures import style

    if scale is not None and dpi is not None:
        raise BsvizError("--scale and --dpi say the same thing: give one of them")
    theme = (theme or "light").lower()
    if theme not in style.THEMES:
        raise BsvizError(f"--theme {theme}: choose light or dark")
    value = (
        style.scale_of_dpi(dpi)
        if dpi is not None
        else style.check_scale(1.0 if scale is None else scale)
    )
    return theme, value


@app.command()
def build(
    patterns: list[str] = typer.Argument(None, help="Figure ids or glob patterns; default all."),
    out: str = typer.Option("out", "--out", "-o", help="Output folder."),
    jobs: int = typer.Option(None, "--jobs", "-j", help="Worker processes (default: cores)."),
    movie: bool = typer.Option(
        False, "--movie", help="Also write animations as OUT/<id>.mp4 (needs bsviz[movie])."
    ),
    force: bool = typer.Option(False, "--force", help="Rebuild even unchanged figures."),
    html: bool = typer.Option(
        False, "--html", help="Also write OUT/<id>.html, a 3-D page that rotates (bsviz[html])."
    ),
    walks: bool = typer.Option(
        False, "--walks", help="Also write each construction's steps as OUT/<id>/step-NN.png."
    ),
    formats: list[str] = typer.Option(
        None,
        "--format",
        "-f",
        help="png, svg or pdf; repeat for several (--format svg --format pdf). SVG and PDF are "
        "written beside the PNG, which is always made for the gallery.",
    ),
    lang: str = typer.Option(
        None,
        "--lang",
        help="Language of the figures' texts and the gallery (en, fr); default: each "
        "document's own (Cao in French), where a catalogue exists.",
    ),
    theme: str = typer.Option(None, "--theme", help=THEME_HELP),
    scale: float = typer.Option(None, "--scale", help=SCALE_HELP),
    dpi: float = typer.Option(None, "--dpi", help=DPI_HELP),
) -> None:
    """Build figures into OUT/<id>.png (animations also as OUT/<id>.gif)."""
    from bsviz.app.build import build_cli

    formats = checked_formats(formats or [])
    theme, scale = checked_look(theme, scale, dpi)
    raise typer.Exit(
        build_cli(
            patterns or [],
            out,
            jobs,
            movie=movie,
            force=force,
            html=html,
            walks=walks,
            formats=formats,
            lang=lang,
            theme=theme,
            scale=scale,
        )
    )


def checked_formats(formats: list[str]) -> tuple[str, ...]:
    """The ``--format`` values, lowercase, each png, svg or pdf (else a one-line error)."""
    if not formats:
        return ()  # bsviz.render not loaded: a build of nothing changed needs no drawing code
    from bsviz.render import FORMATS

    chosen = tuple(dict.fromkeys(f.lower().lstrip(".") for f in formats))
    for f in chosen:
        if f not in FORMATS:
            raise BsvizError(f"--format {f}: choose png, svg or pdf (repeat for several)")
    return chosen


@app.command()
def walk(
    figure_id: str = typer.Argument(
        None, help="Figure id with a construction (sederberg-5.6); see --list."
    ),
    out: str = typer.Option(
        None, "--out", "-o", help="Write OUT/<id>/step-NN.png (default without a display: out)."
    ),
    gif: bool = typer.Option(False, "--gif", help="Also write the steps as an animated GIF."),
    list_walks: bool = typer.Option(
        False, "--list", help="List the figures that have a walkthrough, with their step counts."
    ),
    lang: str = typer.Option(None, "--lang", help="Language of the narration (en, fr)."),
    theme: str = typer.Option(None, "--theme", help=THEME_HELP),
    scale: float = typer.Option(None, "--scale", help=SCALE_HELP),
    dpi: float = typer.Option(None, "--dpi", help=DPI_HELP),
) -> None:
    """Walk through a figure's construction step by step, each step narrated.

    With a display and no --out/--gif: a window (→ or n next, ← or p previous). Otherwise the
    steps are written as OUT/<id>/step-NN.png, earlier steps faint and the new one highlighted.
    """
    from bsviz.figures import style
    from bsviz.figures.i18n import choose

    with choose(lang), style.look(*checked_look(theme, scale, dpi)):
        _walk(figure_id, out, gif, list_walks)


def _walk(figure_id: str, out, gif: bool, list_walks: bool = False) -> None:
    from rich.console import Console

    from bsviz.app.lessons import select
    from bsviz.app.walk import is_scene_walk, show_live, walk_of, write_frames

    console = Console()
    if list_walks:
        if figure_id is not None:
            raise BsvizError("walk --list takes no figure id")
        list_walkthroughs()
        return
    if figure_id is None:
        raise BsvizError("walk needs a figure id; 'bsviz walk --list' shows the figures with steps")
    specs = select([figure_id])
    if len(specs) != 1:
        raise BsvizError(f"walk takes one figure id, not a pattern: {figure_id}")
    spec = specs[0]
    steps = walk_of(spec)  # a figure without steps: one line, exit 2
    display = display_name()
    if display and out is None and not gif and is_scene_walk(steps):
        show_live(spec, console)
        return
    paths = write_frames(spec, out or "out", gif=gif, console=console)
    console.print(f"wrote {len(paths)} file(s) into {os.path.dirname(paths[0])}")


def list_walkthroughs() -> None:
    """``bsviz walk --list``: id, number of steps and title of every figure with a walkthrough."""
    from rich.console import Console
    from rich.table import Table

    from bsviz.app.lessons import all_figures
    from bsviz.app.walk import walks
    from bsviz.figures.notation import to_unicode

    found = walks(all_figures())
    table = Table("id", "steps", "title", title=f"{len(found)} walkthroughs")
    for spec, count in found:
        table.add_row(spec.id, str(count), to_unicode(spec.title))
    console = Console()
    console.print(table)
    console.print(f"{len(found)} walks, {sum(count for _, count in found)} steps")


@app.command()
def view(
    file: str = typer.Argument(..., help="A JSON file in the schema of Hovey's view_bspline."),
    out: str = typer.Option(
        None, "--out", "-o", help="Output PNG (default: out/<name>.png, name from the file)."
    ),
    theme: str = typer.Option(None, "--theme", help=THEME_HELP),
    scale: float = typer.Option(None, "--scale", help=SCALE_HELP),
    dpi: float = typer.Option(None, "--dpi", help=DPI_HELP),
) -> None:
    """Render a figure from a JSON file of Hovey's view_bspline tool (schema: README)."""
    from bsviz.figures import style

    with style.look(*checked_look(theme, scale, dpi)):
        _view(file, out)


def _view(file: str, out) -> None:
    from bsviz.figures.config import read_config
    from bsviz.figures.curves import config_content
    from bsviz.files import prepare_out_dir, printable

    cfg = read_config(file)
    for warning in cfg.warnings:
        print(f"bsviz: warning: {printable(warning, 300)}", file=sys.stderr)
    content = config_content(cfg)
    size = tall_canvas(content)
    if size is not None:
        content = config_content(cfg, size)
    path = _view_target(out, cfg.name, prepare_out_dir)
    _write_view(content, path)
    print(f"wrote {printable(path, 300)}")


DEFAULT_OUT = "out"
#: A plane view whose limits are this much taller than wide (data units) gets a taller canvas,
#: up to TALL_HEIGHT pixels: at 800 px high, sin_x_full_cycle.json (x 0–1, y −1–1, equal
#: scales) was 515 px wide and two of its 22 knot labels took leaders.
TALL, TALL_HEIGHT = 1.25, 1000


def tall_canvas(content) -> tuple[int, int] | None:
    """The canvas of a tall plane view (height / width of its limits over ``TALL``): as wide,
    taller in proportion up to ``TALL_HEIGHT``; ``None`` for any other content."""
    from bsviz.figures.description import Scene, View2D

    if not isinstance(content, Scene) or not isinstance(content.view, View2D):
        return None
    (x0, x1), (y0, y1) = content.view.xlim, content.view.ylim
    ratio = (y1 - y0) / max(x1 - x0, 1e-300)
    if ratio <= TALL:
        return None
    w, h = content.size
    return w, int(min(TALL_HEIGHT, round(h * ratio / TALL)))


def _view_target(out, name: str, prepare_out_dir):
    """Where ``view`` writes: ``--out`` (a .png path in an existing folder) or out/<name>.png.

    Without ``--out`` the picture goes into the default output folder, never the current
    directory under a name chosen by the file.
    """
    from pathlib import Path

    from bsviz.files import printable

    if out is None:
        return prepare_out_dir(DEFAULT_OUT) / f"{name}.png"
    path = Path(out)
    shown = printable(path)
    try:
        if path.is_dir():
            raise BsvizError(f"--out {shown} is a folder; give a file path such as {shown}/x.png")
        if path.suffix.lower() != ".png":
            raise BsvizError(f"--out {shown}: the output must be a .png file")
        if not path.parent.is_dir():
            raise BsvizError(
                f"--out {shown}: folder {printable(path.parent)} does not exist; create it first"
            )
    except (OSError, ValueError) as exc:  # a NUL byte, a name too long
        if isinstance(exc, BsvizError):
            raise
        raise BsvizError(f"--out {shown}: not a usable path ({exc}); choose another") from None
    return path


def _write_view(content, path) -> None:
    from bsviz.files import printable, write_atomically
    from bsviz.render import render_png

    try:
        write_atomically(path, lambda tmp: render_png(content, tmp))
    except OSError as exc:
        raise BsvizError(
            f"--out {printable(path)}: cannot write there ({exc.strerror or exc}); "
            "choose another path"
        ) from None


@app.command()
def show(
    figure_id: str = typer.Argument(..., help="A figure id, e.g. hovey-2.2."),
    theme: str = typer.Option(None, "--theme", help=THEME_HELP),
    scale: float = typer.Option(None, "--scale", help=SCALE_HELP),
    dpi: float = typer.Option(None, "--dpi", help=DPI_HELP),
) -> None:
    """Open a figure in a window whose control points can be dragged (needs a display)."""
    from bsviz.app.lessons import select
    from bsviz.figures import style
    from bsviz.render.live import show as show_scene

    with style.look(*checked_look(theme, scale, dpi)):
        (spec,) = select([figure_id])[:1]
        show_scene(spec.make())


@app.command()
def doctor() -> None:
    """Report the OpenGL window VTK uses, library versions, the display and a test render."""
    from rich.console import Console
    from rich.table import Table

    from bsviz.app.doctor import FIX, checks

    rows = checks()
    table = Table("check", "finding", "")
    for what, finding, ok in rows:
        table.add_row(what, finding, "ok" if ok else "FAILED")
    Console().print(table)
    if not all(ok for _, _, ok in rows):
        print(f"bsviz: error: {FIX}", file=sys.stderr)
        raise typer.Exit(1)


def main(argv: list[str] | None = None) -> None:
    """Entry point: run the app, turning user errors into one line and exit status 2."""
    args = sys.argv[1:] if argv is None else list(argv)
    from bsviz.app import cache

    cache.COMMAND_LINE = args  # recorded by a complete build for bsviz.app.entry's shortcut
    try:
        code = app(args or ["--help"], prog_name="bsviz", standalone_mode=False)
    except BsvizError as exc:
        from bsviz.files import printable

        print(f"bsviz: error: {printable(exc, 500)}", file=sys.stderr)
        sys.exit(2)
    except typer.Exit as exc:
        sys.exit(exc.exit_code)
    except (typer.Abort, KeyboardInterrupt):
        print("bsviz: interrupted", file=sys.stderr)
        sys.exit(130)
    except typer.TyperException as exc:  # usage errors: unknown option, bad number, ...
        ctx = getattr(exc, "ctx", None)
        where = ctx.command_path if ctx is not None else "bsviz"
        from bsviz.files import printable

        message = printable(exc.format_message(), 500)
        print(f"bsviz: error: {message} (see '{where} --help')", file=sys.stderr)
        sys.exit(2)
    sys.exit(code if isinstance(code, int) else 0)


if __name__ == "__main__":
    main()


def run_lesson_main(path: str) -> None:
    """``python lessons/<lesson>.py [--out DIR] [ID ...]``: build that lesson's figures."""
    import argparse
    from pathlib import Path

    from bsviz.app.build import build_cli
    from bsviz.app.lessons import load_lesson

    parser = argparse.ArgumentParser(description=f"Build the figures of lesson {Path(path).stem}")
    parser.add_argument("ids", nargs="*", help="figure ids or patterns (default: all)")
    parser.add_argument("--out", default="out", help="output folder (default: out)")
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--lang", default=None, help="en or fr (default: the document's own)")
    parser.add_argument("--theme", default="light", help="light or dark")
    parser.add_argument("--scale", type=float, default=1.0, help="pixels × N, same layout")
    args = parser.parse_args()
    figures = load_lesson(Path(path).resolve())
    code = build_cli(
        args.ids, args.out, args.jobs, figures=figures, lang=args.lang, theme=args.theme,
        scale=args.scale,
    )  # fmt: skip
    raise SystemExit(code)
