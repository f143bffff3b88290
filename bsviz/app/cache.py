"""The build cache: a figure is rebuilt only when something it depends on changed.

A figure's key is a content hash (as sphinx-gallery does) of its lesson file, its data files,
bsviz's own code and the versions of the libraries that draw it. ``out/.bsviz-cache.json`` maps
each figure id to its key, the data files it read, the files it wrote with their size, SHA-256
and modification time (so a truncated or corrupted output is rebuilt), and how long it took (the
next build starts the slowest first). A figure that failed has an entry ``{"failed": message}``:
its old files are gone and the gallery marks it. ``bsviz build --force`` ignores the cache when
deciding what to build.

A warm build (nothing changed) must cost well under a second, so it neither runs a figure nor
hashes what has not changed: the key of a figure is computed from the data files its entry says
it read (the same lesson and code read the same files; a change of either changes the key), and
an output file whose size and ``st_mtime_ns`` are those recorded is taken as written; one whose
size or time differs is hashed again, and rebuilt if its SHA-256 differs. Input files (bsviz's
sources, lessons, data files, catalogues) are hashed once per process (:func:`file_digest`).

The cache is updated after every figure, under an exclusive ``flock`` on the output folder,
by merging the change into what is on disk: Ctrl-C keeps every finished figure, and two builds
into the same folder, or a ``--force`` build of a few figures, keep each other's entries. A cache
file that is unreadable, not a file, or has entries of the wrong shape is ignored (those entries
are rebuilt) with one warning line.
"""

from __future__ import annotations

import contextlib
import fcntl
import hashlib
import json
import os
import stat
from collections.abc import Callable
from functools import cache
from pathlib import Path, PurePosixPath
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from bsviz.figures.description import FigureSpec

CACHE_NAME = ".bsviz-cache.json"
#: What the last complete build into a folder asked for and the state of every file it depended
#: on (see :func:`unchanged_build`).
STAMP_NAME = ".bsviz-warm.json"
LIBRARIES = ("numpy", "vtk", "pyvista", "matplotlib", "pillow")
#: A cache file larger than this is not ours: ignored with a warning (87 figures take ~40 KB).
MAX_CACHE_BYTES = 4 * 1024 * 1024

Warn = Callable[[str], None] | None

#: The ``bsviz`` command line being run (set by :func:`bsviz.app.cli.main`; None when bsviz is
#: used as a library): recorded in the stamp for :func:`unchanged_command`.
COMMAND_LINE: list[str] | None = None


_DIGESTS: dict = {}  # (path, size, mtime_ns, inode) -> SHA-256 of the file's bytes


def file_digest(path: Path) -> bytes | None:
    """SHA-256 of the file ``path`` (None when it is missing), hashed once per process for as
    long as its size, modification time and inode stay the same."""
    try:
        st = os.stat(path)
    except OSError:
        return None
    stamp = (str(path), st.st_size, st.st_mtime_ns, st.st_ino)
    digest = _DIGESTS.get(stamp)
    if digest is None:
        try:
            digest = hashlib.sha256(Path(path).read_bytes()).digest()
        except OSError:
            return None
        _DIGESTS[stamp] = digest
    return digest


@cache
def code_hash() -> str:
    """Hash of every source file of the bsviz package and of the drawing libraries' versions."""
    from importlib import metadata

    h = hashlib.sha256()
    root = Path(__file__).resolve().parent.parent  # the whole bsviz package
    for path in sorted(root.rglob("*.py")):
        if "_lessons" in path.parts:
            continue
        h.update(str(path.relative_to(root)).encode())
        h.update(path.read_bytes())
    for name in LIBRARIES:
        try:
            h.update(f"{name}={metadata.version(name)}".encode())
        except metadata.PackageNotFoundError:
            h.update(f"{name}=-".encode())
    return h.hexdigest()


def figure_key(spec: FigureSpec, reads=None) -> str:
    """The content hash that decides whether ``spec`` must be rebuilt.

    ``reads`` are the data files the figure read when it was last built (its cache entry's);
    without them they come from ``spec.data_files``, which runs the figure once if it has not
    run in this process. The theme and scale in effect (``--theme``, ``--scale``) are part of
    the key."""
    from bsviz.figures import style
    from bsviz.figures.i18n import LOCALE_DIR, language_of
    from bsviz.figures.recipe import data_dir

    h = hashlib.sha256(code_hash().encode())
    h.update(spec.id.encode())
    h.update("theme={} scale={!r}".format(*style.current_look()).encode())  # --theme, --scale
    lang = language_of(spec.source.document)  # its texts: the language and its catalogue
    h.update(lang.encode())
    catalogue = file_digest(LOCALE_DIR / lang / "LC_MESSAGES" / f"{spec.source.document}.mo")
    if catalogue is not None:
        h.update(catalogue)
    if spec.lesson_path:
        h.update(file_digest(Path(spec.lesson_path)) or b"missing")
    for name in spec.data_files if reads is None else reads:
        h.update(name.encode())
        h.update(file_digest(data_dir() / name) or b"missing")
    return h.hexdigest()


def file_record(path: Path) -> list | None:
    """``[size, sha256, mtime_ns]`` of a regular file, or None when it is missing or not one."""
    try:
        with open(path, "rb", opener=_no_follow) as f:
            st = os.fstat(f.fileno())
            if not stat.S_ISREG(st.st_mode):
                return None
            data = f.read()
    except OSError:
        return None
    if len(data) != st.st_size:  # written while read: never trusted
        return None
    return [len(data), hashlib.sha256(data).hexdigest(), st.st_mtime_ns]


def _no_follow(path, flags):
    return os.open(path, flags | os.O_NOFOLLOW | getattr(os, "O_CLOEXEC", 0))


def _safe_name(name) -> bool:
    if not isinstance(name, str) or not name or "\0" in name:
        return False
    p = PurePosixPath(name)
    return not p.is_absolute() and ".." not in p.parts


def _valid_entry(entry) -> bool:
    """True when ``entry`` has the shape this version writes (anything else is rebuilt)."""
    if not isinstance(entry, dict):
        return False
    if "failed" in entry:
        return isinstance(entry["failed"], str)
    files = entry.get("files")
    seconds = entry.get("seconds", 0.0)
    extras = entry.get("extras", [])
    reads = entry.get("reads")
    return (
        isinstance(entry.get("key"), str)
        and isinstance(files, dict)
        and bool(files)
        and all(
            _safe_name(n)
            and isinstance(r, list)
            and len(r) in (2, 3)  # [size, sha256] (older builds), [size, sha256, mtime_ns]
            and all(isinstance(x, int) and not isinstance(x, bool) for x in r[::2])
            and isinstance(r[1], str)
            for n, r in files.items()
        )
        and (reads is None or isinstance(reads, list) and all(_safe_name(n) for n in reads))
        and isinstance(extras, list)
        and all(isinstance(x, str) for x in extras)
        and isinstance(seconds, int | float)
        and not isinstance(seconds, bool)
    )


def load(out, warn: Warn = None) -> dict:
    """The cache entries of ``out`` (valid ones only); problems are passed to ``warn``."""
    path = Path(out) / CACHE_NAME
    say = warn or (lambda message: None)
    if not (path.exists() or path.is_symlink()):
        return {}
    if path.is_symlink() or not path.is_file():
        say(f"{path} is not a regular file; ignoring it, so every figure is rebuilt")
        return {}
    try:
        if path.stat().st_size > MAX_CACHE_BYTES:
            raise ValueError("too large")
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError, RecursionError):
        say(f"{path} is not a valid build cache; ignoring it, so every figure is rebuilt")
        return {}
    if not isinstance(data, dict):
        say(f"{path} is not a valid build cache; ignoring it, so every figure is rebuilt")
        return {}
    good = {k: v for k, v in data.items() if isinstance(k, str) and _valid_entry(v)}
    if len(good) != len(data):
        say(f"{path}: {len(data) - len(good)} entries of the wrong shape ignored (rebuilt)")
    return good


def save(out, entries: dict) -> None:
    """Write ``entries`` as the whole cache of ``out`` (atomically)."""
    from bsviz.files import write_atomically

    text = json.dumps(entries, indent=1, sort_keys=True)
    write_atomically(Path(out) / CACHE_NAME, lambda tmp: Path(tmp).write_text(text))


@contextlib.contextmanager
def locked(out):
    """An exclusive lock on the folder ``out`` (``flock`` on the folder itself: no lock file)."""
    fd = os.open(out, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # releases the lock


def update(out, changes: dict, warn: Warn = None) -> None:
    """Merge ``changes`` ({id: entry, or None to drop it}) into the cache of ``out`` on disk.

    Under :func:`locked`, so concurrent builds into ``out`` never lose each other's entries. A
    cache that cannot be written is reported to ``warn`` and the build goes on uncached.
    """
    if not changes:
        return
    try:
        with locked(out):
            entries = load(out)
            for figure_id, entry in changes.items():
                if entry is None:
                    entries.pop(figure_id, None)
                else:
                    entries[figure_id] = entry
            save(out, entries)
    except OSError as exc:
        if warn:
            warn(f"cannot write the build cache in {out} ({exc.strerror}); nothing is cached")


def outputs_record(out, names) -> dict:
    """``{name: [size, sha256, mtime_ns]}`` of the files ``names`` that exist in ``out``."""
    records = {n: file_record(Path(out) / n) for n in names}
    return {n: r for n, r in records.items() if r is not None}


def recorded_reads(entry) -> list[str] | None:
    """The data files a figure read when ``entry`` was written (None: not recorded)."""
    if _valid_entry(entry) and "failed" not in entry:
        return entry.get("reads")
    return None


def is_fresh(entry, key: str, out, extras=()) -> bool:
    """True when ``entry`` was made with ``key`` (and at least the asked ``extras``, such as
    ``"html"``) and every file it lists is still there with the same size and content hash.

    A regular file with the recorded size and ``st_mtime_ns`` is not read again; any other is
    hashed (a file touched but unchanged stays fresh, one changed in place is rebuilt)."""
    if not _valid_entry(entry) or "failed" in entry or entry.get("key") != key:
        return False
    if not set(extras) <= set(entry.get("extras", ())):
        return False
    out = Path(out)
    for name, (size, digest, *stamp) in entry["files"].items():
        path = out / name
        try:
            st = os.lstat(path)
        except OSError:
            return False
        if not stat.S_ISREG(st.st_mode) or st.st_size != size:
            return False
        if stamp and st.st_mtime_ns == stamp[0]:
            continue
        record = file_record(path)
        if record is None or record[:2] != [size, digest]:
            return False
    return True


def failures(out) -> dict[str, str]:
    """``{figure id: error}`` of the figures whose last build into ``out`` failed."""
    return {k: v["failed"] for k, v in load(out).items() if "failed" in v}


def _stat(path: str) -> list[int] | None:
    try:
        st = os.stat(path)
    except OSError:
        return None
    return [st.st_mode, st.st_size, st.st_mtime_ns, st.st_ino]


def _tree(root: Path) -> list[str]:
    """Every folder and file under ``root`` (bytecode caches left out): a folder's stat changes
    when a file is added, removed or renamed in it, a file's when it is written."""
    found = []
    for folder, subfolders, files in os.walk(root):
        subfolders[:] = sorted(d for d in subfolders if d != "__pycache__")
        found.append(folder)
        found += [os.path.join(folder, f) for f in sorted(files) if not f.endswith(".pyc")]
    return found


def input_stats() -> dict:
    """The stat of every file a build's result depends on: bsviz's code and catalogues, the
    lessons, the data files, and the installed drawing libraries (their ``dist-info`` folders,
    replaced by an upgrade). Taken when a build starts, so an input edited during the build
    makes the next one look again."""
    from importlib import metadata

    from bsviz.figures.recipe import data_dir, lessons_dir

    root = Path(__file__).resolve().parent.parent
    paths = _tree(root) + _tree(lessons_dir()) + _tree(data_dir())
    for name in LIBRARIES:
        try:
            paths.append(str(metadata.distribution(name)._path))
        except (metadata.PackageNotFoundError, AttributeError):
            paths.append(f"<{name} not found>")  # no stat: still not found next time
    return {p: _stat(p) for p in paths}


def _command(args: list[str]) -> dict:
    """What, besides the files, decides what a command line builds: its arguments, the working
    directory (relative paths) and bsviz's environment variables."""
    env = {k: v for k, v in os.environ.items() if k.startswith(("BSVIZ_", "VTK_"))}
    return {"argv": list(args), "cwd": os.getcwd(), "env": env}


def write_stamp(
    out, request: dict, count: int, inputs: dict, outputs, summary: str | None = None
) -> None:
    """Record that the build ``request`` of ``count`` figures into ``out`` succeeded: the stat
    of its ``inputs`` (:func:`input_stats` when it started), of every output file (``outputs``,
    names in ``out``) and of the cache file, so that :func:`unchanged_build` can tell that
    nothing changed without loading a lesson."""
    from bsviz.files import write_atomically

    out = Path(out)
    files = dict(inputs)
    files.update((str(out / n), _stat(str(out / n))) for n in [*outputs, CACHE_NAME])
    stamp = {"request": request, "count": count, "files": files}
    if COMMAND_LINE is not None and summary is not None:
        stamp["command"] = {**_command(COMMAND_LINE), "summary": summary}
    text = json.dumps(stamp, sort_keys=True)
    write_atomically(out / STAMP_NAME, lambda tmp: Path(tmp).write_text(text))


def drop_stamp(out) -> None:
    """Forget the last complete build into ``out`` (the next one checks every figure)."""
    with contextlib.suppress(OSError):
        (Path(out) / STAMP_NAME).unlink()


def _unchanged_stamp(out) -> dict | None:
    """The stamp of the last complete build into ``out`` if no file it lists has changed."""
    path = Path(out) / STAMP_NAME
    try:
        if os.lstat(path).st_size > MAX_CACHE_BYTES:
            return None
        stamp = json.loads(path.read_text(encoding="utf-8"))
        if not isinstance(stamp["count"], int):
            return None
        if not stamp["files"] or any(_stat(p) != st for p, st in stamp["files"].items()):
            return None
    except (OSError, ValueError, RecursionError, KeyError, TypeError, AttributeError):
        return None
    return stamp


def unchanged_command(out, args: list[str]) -> str | None:
    """The summary line of the last complete build into ``out`` when it was run by the same
    command line ``args``, from the same directory with the same ``BSVIZ_*``/``VTK_*``
    environment, and no file it depended on or wrote has changed: that command would do
    nothing. None otherwise (the command line is then parsed and checked as usual)."""
    stamp = _unchanged_stamp(out)
    try:
        command = stamp["command"]
        if {k: command[k] for k in ("argv", "cwd", "env")} != _command(args):
            return None
        return str(command["summary"])
    except (KeyError, TypeError):
        return None


def unchanged_build(out, request: dict) -> int | None:
    """The number of figures of the last build into ``out`` when it asked for ``request`` (the
    same figures, options and language) and no file it depended on or wrote has changed since
    (same mode, size, modification time and inode): that build would do nothing. None otherwise,
    or when the stamp is missing or damaged: the build then checks every figure as usual.

    This costs a few hundred ``stat`` calls and no import of numpy, the lessons or the drawing
    libraries. A file rewritten with its old time and size and inode is the one change missed,
    as by ``make``.
    """
    stamp = _unchanged_stamp(out)
    if stamp is None or stamp.get("request") != request:
        return None
    return stamp["count"]
