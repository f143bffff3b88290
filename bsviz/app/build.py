"""Building figures: each one computed, rendered and written atomically, in parallel if asked.

A figure is written to ``<out>/<id>.png`` through a temporary file in the same folder and an
atomic rename, so an error or Ctrl-C never leaves a half-written image. A failing figure does not
stop the others; its old files are removed and the cache marks it failed (the gallery says so).
With ``jobs`` > 1, worker processes start once and the parent hands them the figures, slowest
first (the durations the cache kept), one at a time over each worker's pipe. Ctrl-C (SIGINT to
the parent or to the whole process group) stops them within a second: SIGTERM, which unwinds
the figure in progress and removes its temporary file, then SIGKILL after :data:`STOP_GRACE`;
their leftover temporary files are removed by process id. The cache is updated after every
figure, so everything finished before Ctrl-C is kept.
"""

from __future__ import annotations

import contextlib
import json
import multiprocessing as mp
import multiprocessing.connection
import os
import signal
import sys
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from bsviz.errors import BsvizError
from bsviz.files import prepare_out_dir, printable, remove_temporary_files, write_atomically

if TYPE_CHECKING:
    from bsviz.figures.description import FigureSpec


@dataclass
class Result:
    id: str
    ok: bool
    seconds: float
    path: str | None = None
    error: str | None = None
    cached: bool = False
    lang: str | None = None  # the language chosen while it was built (``--lang``; None: its own)
    reads: tuple[str, ...] | None = None  # the data files it read (names under ``data/``)
    cpu: float = 0.0  # CPU seconds of the process that built it (its threads, llvmpipe's too)


def build_one(spec: FigureSpec, out: Path, extras=()) -> Result:
    """Compute, render and write one figure.

    An animation is also written as GIF (and MP4 with ``"movie"`` in ``extras``); a 3-D scene
    gets an interactive page with ``"html"``.
    """
    from bsviz.figures.i18n import chosen
    from bsviz.render import render_png, write_extras
    from bsviz.render.mathtext_cache import share_parses

    share_parses()  # a math label is parsed once per process, not once per graph
    start, cpu = time.perf_counter(), time.process_time()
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
    seconds, cpu = time.perf_counter() - start, time.process_time() - cpu
    return Result(spec.id, True, seconds, path=str(path), lang=chosen(), reads=spec.reads, cpu=cpu)


class BuildInterrupted(KeyboardInterrupt):
    """Ctrl-C during :func:`build`: ``results`` holds the figures finished before it."""

    def __init__(self, results: list[Result], total: int):
        super().__init__()
        self.results, self.total = results, total

    @property
    def line(self) -> str:
        done = sum(r.ok for r in self.results)
        return f"interrupted: {done} of {self.total} figures built"


#: Seconds to wait for stopped workers before killing them (Ctrl-C must end within 2 s).
STOP_GRACE = 0.8
#: A first-build guess of a figure's seconds (3-D scenes and animations are the slow ones).
GUESS_SLOW, GUESS_FAST = 0.5, 0.3
#: A build into a new folder has no durations to go by: these figures' CPU seconds, measured
#: (2026-12-16, one process building every figure), put the two flip-books first so that
#: ``--jobs 2`` does not end with one worker on a 3-s figure while the other waits. Only the
#: order of a first build depends on them; a folder's cache replaces them after one build.
#: sederberg-5.20 (0.7 s) is left out: it grows the shared window to 2048², and the 3-D
#: figures peeling after it in that window raised a --jobs 1 build's peak from 787 to 934 MB.
FIRST_BUILD_SECONDS = {
    "hovey-5.14": 3.2,
    "hovey-5.9": 2.6,
    "hovey-5.6": 1.3,
    "hovey-5.7": 1.2,
    "hovey-5.8": 0.9,
    "hovey-5.11": 0.9,
    "hovey-5.10": 0.9,
    "extra-nurbs-circle": 0.8,
    "hovey-1.9": 0.8,
    "hovey-5.1": 0.8,
    "hovey-5.3": 0.7,
    "hovey-5.12": 0.7,
    "hovey-5.13": 0.7,
    "cao-1": 0.7,
    "hovey-5.4": 0.6,
    "hovey-5.5": 0.6,
    "cao-14": 0.6,
}


def _find_spec(lesson_path: str, figure_id: str) -> FigureSpec:
    from bsviz.app.lessons import load_lesson

    return next(s for s in load_lesson(Path(lesson_path)) if s.id == figure_id)


class _Stop(BaseException):
    """Raised in a worker by SIGTERM: unwinds (removing temporary files) and ends it."""


def _stop(signum, frame):
    # Ends the worker at once. Raising here could land in a weakref callback, which Python
    # reports on stderr and ignores; the parent removes the temporary files of a stopped worker
    # (their names carry its pid, :func:`bsviz.files.remove_temporary_files`).
    os._exit(0)


def _worker(conn, out: str, extras, lang=None, look=("light", 1.0)) -> None:
    """A build worker: receives (lesson, id) tasks on ``conn`` until None, sends back Results.

    Ctrl-C is the parent's to handle (ignored here); SIGTERM from the parent unwinds the figure
    in progress, so :func:`write_atomically` removes its temporary file, and ends the worker.
    ``lang`` is the parent's ``--lang``, chosen around each figure only; ``look`` its
    (``--theme``, ``--scale``), set for the worker's life.
    """
    from bsviz.figures import style
    from bsviz.figures.i18n import choose

    style.set_look(*look)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _stop)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT, signal.SIGTERM})
    try:
        while (task := conn.recv()) is not None:
            lesson_path, figure_id = task
            conn.send("start")  # synchronous: the parent knows this figure was taken
            try:
                spec = _find_spec(lesson_path, figure_id)
            except Exception as exc:  # the lesson cannot be loaded here
                conn.send(Result(figure_id, False, 0.0, error=f"{exc}"))
                continue
            with choose(lang):  # the parent's --lang, set for this figure only
                conn.send(build_one(spec, Path(out), extras))
    except (_Stop, EOFError, OSError):
        pass
    finally:
        os._exit(0)


def _outputs(out: Path, figure_id: str) -> list[str]:
    names = [f"{figure_id}.{ext}" for ext in ("png", "gif", "mp4", "html", "svg", "pdf")]
    steps = sorted(p.relative_to(out).as_posix() for p in (out / figure_id).glob("step-*.png"))
    return [n for n in names if (out / n).exists()] + steps


def _remove_outputs(out: Path, figure_id: str) -> None:
    """Remove a failed figure's old files, so nothing stale looks current."""
    for name in _outputs(out, figure_id):
        with contextlib.suppress(OSError):
            (out / name).unlink()


def _expected_seconds(spec: FigureSpec, entry) -> float:
    if isinstance(entry, dict) and isinstance(entry.get("seconds"), int | float):
        return float(entry["seconds"])
    if spec.id in FIRST_BUILD_SECONDS:
        return FIRST_BUILD_SECONDS[spec.id]
    return GUESS_SLOW if spec.lesson.startswith("hovey_5") else GUESS_FAST


@dataclass
class _Worker:
    process: object
    conn: object
    figure: str | None = None  # the figure handed to it
    started: bool = False  # it said it took that figure


#: What the fork server imports once for every worker (about 1.5 s of CPU per worker here).
PRELOAD = [
    "bsviz.app.build",
    "bsviz.app.lessons",
    "bsviz.render",
    "bsviz.render.scene",
    "bsviz.render.scene3d",
    "bsviz.render.graphs",
    "PIL.PngImagePlugin",
]


def _context():
    """Workers come from a fork server, never a fork of this process: a fork copies the locks
    other threads hold (VTK's, OpenBLAS's, a browser test's), and a worker forked while one was
    held waited forever (seen in the test suite). The server preloads the build module, the
    lessons' modules and the renderers' libraries (:data:`PRELOAD`; importing them starts no
    thread and opens no window), so each worker starts without importing them again."""
    if "forkserver" not in mp.get_all_start_methods():
        return mp.get_context("spawn")
    ctx = mp.get_context("forkserver")
    ctx.set_forkserver_preload(PRELOAD)
    return ctx


def _run_parallel(
    todo: list[FigureSpec], out: Path, jobs: int, extras, finished, lang=None, look=None
) -> None:
    """Build ``todo`` (already ordered) in ``jobs`` worker processes that start once.

    The parent hands each worker its next figure over the worker's own pipe as soon as it
    reports the last one, so the order of ``todo`` is kept, and a worker that dies (a crash in
    C) is seen at once through its process sentinel: its figure fails, a new worker goes on.
    """
    ctx = _context()
    pending = list(reversed(todo))  # pop() gives the next figure
    workers: list[_Worker] = []
    started: list[int] = []
    lost: dict[str, int] = {}  # figure id -> workers that died holding it

    def start_worker() -> _Worker:
        parent_end, child_end = ctx.Pipe()
        # the child must not take a Ctrl-C before it has chosen to ignore it
        old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})
        try:
            process = ctx.Process(
                target=_worker,
                args=(child_end, str(out), extras, lang, look or ("light", 1.0)),
                daemon=True,
            )
            process.start()
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, old)
        child_end.close()
        worker = _Worker(process, parent_end)
        workers.append(worker)
        started.append(process.pid)
        return worker

    def dispatch(worker: _Worker) -> None:
        spec = pending.pop() if pending else None
        worker.figure, worker.started = (spec.id if spec else None), False
        try:
            worker.conn.send(None if spec is None else (spec.lesson_path, spec.id))
        except OSError:  # it has died; its sentinel says so next
            pass

    def receive(worker: _Worker) -> bool:
        """Take the worker's result if it sent one; False when its pipe is closed."""
        try:
            result = worker.conn.recv()
        except (EOFError, OSError):
            return False
        if result == "start":
            worker.started = True
            return True
        worker.figure = None
        finished(result)
        dispatch(worker)
        return True

    try:
        for _ in range(min(jobs, len(todo))):
            dispatch(start_worker())
        while any(w.figure for w in workers):
            busy = [w for w in workers if w.figure]
            by_handle = {}
            for w in busy:
                by_handle[w.conn] = w
                by_handle[w.process.sentinel] = w
            for handle in mp.connection.wait(list(by_handle), timeout=0.5):
                w = by_handle[handle]
                if w.figure is None or w not in workers:
                    continue
                if handle is w.conn and receive(w):
                    continue
                if w.conn.poll() and receive(w):  # what it said before it ended
                    continue
                w.process.join(1.0)
                workers.remove(w)
                lost[w.figure] = lost.get(w.figure, 0) + 1
                if w.started or lost[w.figure] > 2:  # it died building this figure
                    error = f"the worker process died (exit code {w.process.exitcode})"
                    finished(Result(w.figure, False, 0.0, error=error))
                else:  # it died before taking it: another worker builds it
                    pending.append(next(s for s in todo if s.id == w.figure))
                if pending:
                    dispatch(start_worker())
    finally:
        remaining = any(w.figure for w in workers)
        alive = [w for w in workers if w.process.is_alive()]
        if remaining:  # interrupted: stop the workers now
            for w in alive:
                with contextlib.suppress(OSError):
                    os.kill(w.process.pid, signal.SIGTERM)
        deadline = time.monotonic() + (STOP_GRACE if remaining else 10.0)
        for w in alive:
            w.process.join(max(0.0, deadline - time.monotonic()))
        for w in alive:
            if w.process.is_alive():
                w.process.kill()
                w.process.join(1.0)
        for w in workers:
            w.conn.close()
        remove_temporary_files(out, started)


def build(
    specs: list[FigureSpec],
    out,
    jobs: int = 1,
    on_done=None,
    extras=(),
    force: bool = False,
    warn=None,
) -> list[Result]:
    """Build ``specs`` into ``out`` with ``jobs`` processes; ``on_done(result)`` after each.

    Figures whose inputs are unchanged since the last build into ``out`` are skipped (see
    :mod:`bsviz.app.cache`) unless ``force``; the rest are built slowest first (the durations
    of the last build), by workers that start once and take figures from a queue. The cache is
    updated after every figure, so Ctrl-C (raised as :class:`BuildInterrupted`) keeps all the
    finished ones. A failed figure's old files are removed and it is marked failed.
    ``warn(message)`` receives cache problems.
    """
    from bsviz.app import cache
    from bsviz.app.interrupt import catch_ctrl_c
    from bsviz.figures import style
    from bsviz.figures.i18n import chosen

    lang, look = chosen(), style.current_look()
    out = prepare_out_dir(out)
    said: set[str] = set()

    def warn_once(message: str) -> None:
        if warn and message not in said:
            said.add(message)
            warn(message)

    entries = cache.load(out, warn_once)
    by_id = {s.id: s for s in specs}
    # a figure's key from the data files its last build read: no figure runs to find them (an
    # entry of an older bsviz, without them, runs its figure once here)
    recorded = {s.id: cache.recorded_reads(entries.get(s.id)) for s in specs}
    keys = {
        s.id: cache.figure_key(s, recorded[s.id])
        for s in specs
        if not force and "key" in entries.get(s.id, {})
    }
    results: list[Result] = []
    todo = []
    for spec in specs:
        fresh = spec.id in keys and cache.is_fresh(entries.get(spec.id), keys[spec.id], out, extras)
        if not force and fresh:
            result = Result(spec.id, True, 0.0, path=str(out / f"{spec.id}.png"), cached=True)
            results.append(result)
            if on_done:
                on_done(result)
        else:
            todo.append(spec)
    todo.sort(key=lambda s: -_expected_seconds(s, entries.get(s.id)))

    def finished(result: Result) -> None:
        results.append(result)
        if result.ok:
            reads = result.reads
            if reads is None:  # not reported: found by running the figure here
                reads = by_id[result.id].data_files
            if result.id not in keys or list(reads) != recorded[result.id]:
                keys[result.id] = cache.figure_key(by_id[result.id], reads)
            entry = {
                "key": keys[result.id],
                "reads": list(reads),
                "files": cache.outputs_record(out, _outputs(out, result.id)),
                "extras": sorted(extras),
                "seconds": round(result.seconds, 3),
                "cpu": round(result.cpu, 3),
            }
            if not entry["files"]:  # the PNG vanished at once: nothing to trust
                entry = None
        else:
            _remove_outputs(out, result.id)
            entry = {"failed": (result.error or "failed").splitlines()[0][:500]}
        cache.update(out, {result.id: entry}, warn_once)
        if on_done:
            on_done(result)
        if interrupted:  # a Ctrl-C whose KeyboardInterrupt was swallowed: stop here
            raise KeyboardInterrupt

    try:
        with catch_ctrl_c() as interrupted:
            if jobs <= 1 or len(todo) <= 1:
                for spec in todo:
                    finished(build_one(spec, out, extras))
            else:
                _run_parallel(todo, out, jobs, extras, finished, lang, look)
    except KeyboardInterrupt:
        raise BuildInterrupted(results, len(specs)) from None
    order = {s.id: k for k, s in enumerate(specs)}
    return sorted(results, key=lambda r: order[r.id])


def _request(patterns, lang, options: dict) -> dict | None:
    """What a build asks for, as JSON data (compared with the last complete build's); None
    when it cannot be skipped whole: ``--force``, a list of figures, options that are not data."""
    if options.get("force") or options.get("figures") is not None:
        return None
    asked = {k: v for k, v in options.items() if k not in ("quiet", "figures")}
    try:
        return json.loads(json.dumps({"patterns": list(patterns or []), "lang": lang, **asked}))
    except (TypeError, ValueError):
        return None


def build_cli(
    patterns,
    out,
    jobs,
    *,
    lang: str | None = None,
    theme: str = "light",
    scale: float = 1.0,
    **options,
) -> int:
    """The ``build`` command in the language ``lang`` (``--lang``; None: each document's own),
    the theme ``theme`` (``--theme``) and the pixel scale ``scale`` (``--scale``/``--dpi``).

    When the last complete build into ``out`` asked for the same and no file it read or wrote
    has changed (:func:`bsviz.app.cache.unchanged_build`), nothing is loaded or checked further:
    the summary says every figure is unchanged."""
    from bsviz.app import cache

    request = _request(patterns, lang, {**options, "theme": theme, "scale": scale})
    if request is not None and (jobs is None or jobs >= 1):
        count = cache.unchanged_build(out, request)
        if count is not None:
            if not options.get("quiet"):
                print(_unchanged_summary(out, count, jobs))
            return 0
    from bsviz.figures import style
    from bsviz.figures.i18n import check_language, choose

    try:
        if lang:
            check_language(lang)
        look = style.look(theme, scale)
        look.__enter__()
    except BsvizError as exc:
        print(f"bsviz: error: {exc}", file=sys.stderr)
        return 2
    inputs = cache.input_stats() if request is not None else None
    try:
        with choose(lang):
            code = _build_cli(patterns, out, jobs, **options)
    finally:
        look.__exit__(None, None, None)
    if code == 0 and request is not None:
        _stamp(out, request, inputs, jobs)
    return code


def _unchanged_summary(out, count: int, jobs) -> str:
    return (
        f"built 0 of {count} figures into {Path(out)}, {count} unchanged "
        f"(0.0 s of figure time, jobs={jobs or os.cpu_count() or 1})"
    )


def _stamp(out, request: dict, inputs: dict, jobs=None) -> None:
    """After a complete build: the stamp that lets the same build, unchanged, skip everything."""
    from bsviz.app import cache

    entries = cache.load(out)
    ids = [s.id for s in _selected(request)]
    if not all(i in entries and "files" in entries[i] for i in ids):
        return
    names = [n for i in ids for n in entries[i]["files"]]
    names += [n for n in ("index.html", "present.html") if (Path(out) / n).exists()]
    with contextlib.suppress(OSError):
        summary = _unchanged_summary(out, len(ids), jobs)
        cache.write_stamp(out, request, len(ids), inputs, names, summary)


def _selected(request: dict) -> list[FigureSpec]:
    from bsviz.app.lessons import select

    return select(request["patterns"])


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
    formats=(),
) -> int:
    """The ``build`` command: progress, closing summary, exit status (0, 1, 2; Ctrl-C 130).

    ``formats`` may add ``"svg"`` and ``"pdf"`` (written beside each PNG, which is always made:
    the gallery, the presenter and the cache need it)."""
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
        ) + tuple(f for f in dict.fromkeys(formats) if f != "png")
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

            def warn(message: str) -> None:
                print(f"bsviz: warning: {printable(message, 300)}", file=sys.stderr)

            results = build(specs, out, jobs, on_done=done, extras=extras, force=force, warn=warn)
        if gallery and figures is None:
            from bsviz.app.cache import failures
            from bsviz.app.gallery import write_gallery
            from bsviz.app.lessons import all_figures

            write_gallery(list(all_figures()), out, failed=failures(out))
    except BsvizError as exc:
        print(f"bsviz: error: {printable(exc, 500)}", file=sys.stderr)
        return 2
    except BuildInterrupted as stop:
        print(f"bsviz: {stop.line}", file=sys.stderr)
        return 130
    failed = [r for r in results if not r.ok]
    cached = sum(r.cached for r in results)
    total = sum(r.seconds for r in results)
    if not quiet:
        print(
            f"built {len(results) - len(failed) - cached} of {len(results)} figures into {out}, "
            f"{cached} unchanged ({total:.1f} s of figure time, jobs={jobs})"
        )
    for r in failed:
        print(f"bsviz: figure {r.id} failed: {printable(r.error, 500)}", file=sys.stderr)
    if failed:
        print(
            f"bsviz: {len(failed)} figure(s) failed: {', '.join(r.id for r in failed)}",
            file=sys.stderr,
        )
        return 1
    return 0
