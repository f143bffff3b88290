"""The ``bsviz`` command's entry point: a repeated ``bsviz build`` that would do nothing returns
before the command-line parser (typer, ~0.3 s of imports) is loaded.

The last complete build into a folder records its command line, working directory and ``BSVIZ_*``
environment with the state of every file it read or wrote (:func:`bsviz.app.cache.write_stamp`).
When the same command is given again in the same place and none of those files changed
(:func:`bsviz.app.cache.unchanged_command`), the summary is printed and nothing else runs.
Anything else — another option, a changed file, a missing or damaged stamp — goes to
:func:`bsviz.app.cli.main`, which checks figure by figure as before.
"""

from __future__ import annotations

import sys


def _out_folder(args: list[str]) -> str | None:
    """The ``--out`` folder of ``build`` arguments (default ``out``), or None when the arguments
    are not simple enough to read without the parser (then the parser decides)."""
    out = "out"
    k = 1
    while k < len(args):
        a = args[k]
        if a in ("-o", "--out"):
            if k + 1 >= len(args):
                return None
            out, k = args[k + 1], k + 2
            continue
        if a.startswith("--out="):
            out = a[len("--out=") :]
        elif a in ("--help", "--force") or a.startswith("-o"):
            return None
        k += 1
    return out


def main(argv: list[str] | None = None) -> None:
    """Run ``bsviz``: the unchanged-build shortcut, else the full command line."""
    args = sys.argv[1:] if argv is None else list(argv)
    if args[:1] == ["build"]:
        out = _out_folder(args)
        if out is not None:
            from bsviz.app import cache

            line = cache.unchanged_command(out, args)
            if line is not None:
                print(line)
                sys.exit(0)
    from bsviz.app.cli import main as cli_main

    cli_main(args)


if __name__ == "__main__":
    main()
