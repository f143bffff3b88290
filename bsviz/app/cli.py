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
) -> None:
    """List figures: id, title, lesson and source."""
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
) -> None:
    """Build figures into OUT/<id>.png (animations also as OUT/<id>.gif)."""
    from bsviz.app.build import build_cli

    raise typer.Exit(
        build_cli(patterns or [], out, jobs, movie=movie, force=force, html=html, walks=walks)
    )


@app.command()
def walk(
    figure_id: str = typer.Argument(None, help="Figure id with a construction (sederberg-5.6)."),
    out: str = typer.Option(
        None, "--out", "-o", help="Write OUT/<id>/step-NN.png (default without a display: out)."
    ),
    gif: bool = typer.Option(False, "--gif", help="Also write the steps as an animated GIF."),
    list_walks: bool = typer.Option(
        False, "--list", help="List every figure that has a walk, with its step count."
    ),
) -> None:
    """Walk through a figure's construction step by step, each step narrated.

    With a display and no --out/--gif: a window (→ or n next, ← or p previous). Otherwise the
    steps are written as OUT/<id>/step-NN.png, earlier steps faint and the new one highlighted.
    """
    from rich.console import Console

    from bsviz.app.lessons import select
    from bsviz.app.walk import is_scene_walk, listing, show_live, walk_of, write_frames

    console = Console()
    if list_walks:
        from rich.table import Table

        rows = listing(select([figure_id] if figure_id else []))
        table = Table("id", "steps", "title")
        for fid, count, title in rows:
            table.add_row(fid, str(count), title)
        console.print(table)
        console.print(f"{len(rows)} walks, {sum(r[1] for r in rows)} steps")
        return
    if figure_id is None:
        raise BsvizError("walk needs a figure id (or --list)")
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


@app.command()
def view(
    file: str = typer.Argument(..., help="A JSON file in the schema of Hovey's view_bspline."),
    out: str = typer.Option(None, "--out", "-o", help="Output PNG (default: <name>.png)."),
) -> None:
    """Render a figure from a JSON file of Hovey's view_bspline tool."""
    from pathlib import Path

    from bsviz.figures.config import read_config
    from bsviz.figures.curves import config_content
    from bsviz.files import write_atomically
    from bsviz.render import render_png

    cfg = read_config(file)
    for warning in cfg.warnings:
        print(f"bsviz: warning: {warning}", file=sys.stderr)
    content = config_content(cfg)
    path = Path(out) if out else Path(f"{cfg.name}.png")
    if path.suffix.lower() != ".png":
        raise BsvizError(f"--out {path}: the output must be a .png file")
    if not path.parent.is_dir():
        raise BsvizError(f"--out {path}: folder {path.parent} does not exist; create it first")
    try:
        write_atomically(path, lambda tmp: render_png(content, tmp))
    except PermissionError:
        raise BsvizError(f"--out {path}: cannot write there; choose another path") from None
    print(f"wrote {path}")


@app.command()
def show(
    figure_id: str = typer.Argument(..., help="A figure id, e.g. hovey-2.2."),
) -> None:
    """Open a figure in a window whose control points can be dragged (needs a display)."""
    from bsviz.app.lessons import select
    from bsviz.render.live import show as show_scene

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
    try:
        code = app(args or ["--help"], prog_name="bsviz", standalone_mode=False)
    except BsvizError as exc:
        print(f"bsviz: error: {exc}", file=sys.stderr)
        sys.exit(2)
    except typer.Exit as exc:
        sys.exit(exc.exit_code)
    except (typer.Abort, KeyboardInterrupt):
        print("bsviz: interrupted", file=sys.stderr)
        sys.exit(130)
    except typer.TyperException as exc:  # usage errors: unknown option, bad number, ...
        ctx = getattr(exc, "ctx", None)
        where = ctx.command_path if ctx is not None else "bsviz"
        print(f"bsviz: error: {exc.format_message()} (see '{where} --help')", file=sys.stderr)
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
    args = parser.parse_args()
    figures = load_lesson(Path(path).resolve())
    raise SystemExit(build_cli(args.ids, args.out, args.jobs, figures=figures))
