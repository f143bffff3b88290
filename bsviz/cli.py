"""The command line: ``bsviz list``, ``bsviz build``.

User errors (unknown figure id, unwritable --out, bad numbers) print one line on stderr and exit
with status 2, never a traceback.
"""

from __future__ import annotations

import json
import os
import sys

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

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
    from bsviz.lessons import select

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
) -> None:
    """Build figures into OUT/<id>.png."""
    from bsviz.build import build_cli

    raise typer.Exit(build_cli(patterns or [], out, jobs))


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
