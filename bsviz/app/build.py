"""Building figures: each one computed, rendered and written atomically, in parallel if asked.

A figure is written to ``<out>/<id>.png`` through a temporary file in the same folder and an
atomic rename, so an error or Ctrl-C never leaves a half-written image. A failing figure does not
stop the others.
"""

from __future__ import annotations

import os
import sys
import time
import traceback
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path

from bsviz.errors import BsvizError
from bsviz.figures.description import FigureSpec
from bsviz.files import prepare_out_dir, write_atomically


@dataclass
class Result:
    id: str
    ok: bool
    seconds: float
    path: str | None = None
    error: str | None = None
    cached: bool = False


def build_one(spec: FigureSpec, out: Path, extras=()) -> Result:
    """Compute, render and write one figure.

    An animation is also written as GIF (and MP4 with ``"movie"`` in ``extras``); a 3-D scene
    gets an interactive page with ``"html"``.
    """
    from bsviz.render import render_png, write_extras

    start = time.perf_counter()
    path = Path(out) / f"{spec.id}.png"
    try:
        content = spec.make()
        write_atomically(path, lambda tmp: render_png(content, tmp))
        write_extras(content, path, extras)
        if "walks" in extras and spec.steps is not None:
            from bsviz.app.walk import write_frames

            write_frames(spec, out)
    except Exception as exc:  # a failing figure is reported, the others go on
        detail = "".join(traceback.format_exception_only(type(exc), exc)).strip()
        return Result(spec.id, False, time.perf_counter() - start, error=detail)
    return Result(spec.id, True, time.perf_counter() - start, path=str(path))


def _build_in_worker(lesson_path: str, figure_id: str, out: str, extras=(), lang=None) -> Result:
    from bsviz.app.lessons import load_lesson
    from bsviz.figures.i18n import choose

    spec = next(s for s in load_lesson(Path(lesson_path)) if s.id == figure_id)
    with choose(lang):  # the parent's --lang, set for this figure only
        return build_one(spec, Path(out), extras)


def _outputs(out: Path, figure_id: str) -> list[str]:
    names = [f"{figure_id}.png", f"{figure_id}.gif", f"{figure_id}.mp4", f"{figure_id}.html"]
    steps = sorted(p.relative_to(out).as_posix() for p in (out / figure_id).glob("step-*.png"))
    return [n for n in names if (out / n).exists()] + steps


def build(
    specs: list[FigureSpec],
    out,
    jobs: int = 1,
    on_done=None,
    extras=(),
    force: bool = False,
) -> list[Result]:
    """Build ``specs`` into ``out`` with ``jobs`` processes; ``on_done(result)`` after each.

    Figures whose inputs are unchanged since the last build into ``out`` are skipped (see
    :mod:`bsviz.app.cache`) unless ``force``.
    """
    from bsviz.app import cache
    from bsviz.figures.i18n import chosen

    lang = chosen()
    out = prepare_out_dir(out)
    entries = {} if force else cache.load(out)
    keys = {s.id: cache.figure_key(s) for s in specs}
    results: list[Result] = []
    todo = []
    for spec in specs:
        if cache.is_fresh(entries.get(spec.id), keys[spec.id], out, extras):
            result = Result(spec.id, True, 0.0, path=str(out / f"{spec.id}.png"), cached=True)
            results.append(result)
            if on_done:
                on_done(result)
        else:
            todo.append(spec)

    def finished(result: Result) -> None:
        results.append(result)
        if result.ok:
            entries[result.id] = {
                "key": keys[result.id],
                "files": _outputs(out, result.id),
                "extras": sorted(extras),
            }
        else:
            entries.pop(result.id, None)
        if on_done:
            on_done(result)

    try:
        if jobs <= 1 or len(todo) <= 1:
            for spec in todo:
                finished(build_one(spec, out, extras))
        else:
            with ProcessPoolExecutor(max_workers=min(jobs, len(todo))) as pool:
                futures = {
                    pool.submit(_build_in_worker, s.lesson_path, s.id, str(out), extras, lang): s.id
                    for s in todo
                }
                for future in as_completed(futures):
                    try:
                        result = future.result()
                    except Exception as exc:  # the worker itself died
                        result = Result(futures[future], False, 0.0, error=f"worker failed: {exc}")
                    finished(result)
    finally:
        cache.save(out, entries)
    order = {s.id: k for k, s in enumerate(specs)}
    return sorted(results, key=lambda r: order[r.id])


def build_cli(*args, lang: str | None = None, **kwargs) -> int:
    """The ``build`` command in the language ``lang`` (``--lang``; None: each document's own)."""
    from bsviz.figures.i18n import check_language, choose

    try:
        if lang:
            check_language(lang)
    except BsvizError as exc:
        print(f"bsviz: error: {exc}", file=sys.stderr)
        return 2
    with choose(lang):
        return _build_cli(*args, **kwargs)


def _build_cli(
    patterns,
    out,
    jobs,
    figures=None,
    quiet: bool = False,
    movie: bool = False,
    force: bool = False,
    gallery: bool = True,
    html: bool = False,
    walks: bool = False,
) -> int:
    """The ``build`` command: progress bar, closing summary, exit status (0, 1 or 2)."""
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn

    from bsviz.app.lessons import select

    console = Console(stderr=True)
    try:
        if jobs is not None and jobs < 1:
            raise BsvizError(f"--jobs must be at least 1, got {jobs}")
        specs = select(list(patterns or []), figures)
        if movie:
            from bsviz.render import check_movie_support

            check_movie_support()
        if html:
            from bsviz.render.html3d import check_html_support

            check_html_support()
        extras = tuple(
            name for name, on in (("movie", movie), ("html", html), ("walks", walks)) if on
        )
        jobs = jobs or os.cpu_count() or 1
        with Progress(
            TextColumn("[bold]building"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.description}"),
            console=console,
            disable=quiet or not console.is_terminal,
        ) as progress:
            task = progress.add_task("", total=len(specs))

            def done(r: Result) -> None:
                progress.update(task, advance=1, description=r.id)

            results = build(specs, out, jobs, on_done=done, extras=extras, force=force)
        if gallery and figures is None:
            from bsviz.app.gallery import write_gallery
            from bsviz.app.lessons import all_figures

            write_gallery(list(all_figures()), out)
    except BsvizError as exc:
        print(f"bsviz: error: {exc}", file=sys.stderr)
        return 2
    failed = [r for r in results if not r.ok]
    cached = sum(r.cached for r in results)
    total = sum(r.seconds for r in results)
    if not quiet:
        print(
            f"built {len(results) - len(failed) - cached} of {len(results)} figures into {out}, "
            f"{cached} unchanged ({total:.1f} s of figure time, jobs={jobs})"
        )
    for r in failed:
        print(f"bsviz: figure {r.id} failed: {r.error}", file=sys.stderr)
    if failed:
        print(
            f"bsviz: {len(failed)} figure(s) failed: {', '.join(r.id for r in failed)}",
            file=sys.stderr,
        )
        return 1
    return 0
