"""The build cache: a figure is rebuilt only when something it depends on changed.

A figure's key is a content hash (as sphinx-gallery does) of its lesson file, its data files,
bsviz's own code and the versions of the libraries that draw it. ``out/.bsviz-cache.json`` maps
each figure id to its key, the files it wrote with their size and SHA-256 (so a truncated or
corrupted output is rebuilt), and how long it took (the next build starts the slowest first). A
figure that failed has an entry ``{"failed": message}``: its old files are gone and the gallery
marks it. ``bsviz build --force`` ignores the cache when deciding what to build.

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
from collections.abc import Callable
from functools import cache
from importlib import metadata
from pathlib import Path, PurePosixPath

from bsviz.figures.description import FigureSpec

CACHE_NAME = ".bsviz-cache.json"
LIBRARIES = ("numpy", "vtk", "pyvista", "matplotlib", "pillow")
#: A cache file larger than this is not ours: ignored with a warning (87 figures take ~40 KB).
MAX_CACHE_BYTES = 4 * 1024 * 1024

Warn = Callable[[str], None] | None


@cache
def code_hash() -> str:
    """Hash of every source file of the bsviz package and of the drawing libraries' versions."""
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


def figure_key(spec: FigureSpec) -> str:
    """The content hash that decides whether ``spec`` must be rebuilt."""
    from bsviz.figures import style
    from bsviz.figures.i18n import LOCALE_DIR, language_of
    from bsviz.figures.recipe import data_dir

    h = hashlib.sha256(code_hash().encode())
    h.update(spec.id.encode())
    h.update("theme={} scale={!r}".format(*style.current_look()).encode())  # --theme, --scale
    lang = language_of(spec.source.document)  # its texts: the language and its catalogue
    h.update(lang.encode())
    catalogue = LOCALE_DIR / lang / "LC_MESSAGES" / f"{spec.source.document}.mo"
    if catalogue.exists():
        h.update(catalogue.read_bytes())
    if spec.lesson_path:
        h.update(Path(spec.lesson_path).read_bytes())
    for name in spec.data_files:
        path = data_dir() / name
        h.update(name.encode())
        h.update(path.read_bytes() if path.exists() else b"missing")
    return h.hexdigest()


def file_record(path: Path) -> list | None:
    """``[size, sha256]`` of a regular file, or None when it is missing or not a regular file."""
    try:
        if path.is_symlink() or not path.is_file():
            return None
        data = path.read_bytes()
    except OSError:
        return None
    return [len(data), hashlib.sha256(data).hexdigest()]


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
    return (
        isinstance(entry.get("key"), str)
        and isinstance(files, dict)
        and bool(files)
        and all(
            _safe_name(n)
            and isinstance(r, list)
            and len(r) == 2
            and isinstance(r[0], int)
            and isinstance(r[1], str)
            for n, r in files.items()
        )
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
    """``{name: [size, sha256]}`` of the files ``names`` that exist in ``out``."""
    records = {n: file_record(Path(out) / n) for n in names}
    return {n: r for n, r in records.items() if r is not None}


def is_fresh(entry, key: str, out, extras=()) -> bool:
    """True when ``entry`` was made with ``key`` (and at least the asked ``extras``, such as
    ``"html"``) and every file it lists is still there with the same size and content hash."""
    if not _valid_entry(entry) or "failed" in entry or entry.get("key") != key:
        return False
    if not set(extras) <= set(entry.get("extras", ())):
        return False
    out = Path(out)
    for name, (size, digest) in entry["files"].items():
        path = out / name
        try:
            if path.is_symlink() or path.stat().st_size != size:
                return False
        except OSError:
            return False
        if file_record(path) != [size, digest]:
            return False
    return True


def failures(out) -> dict[str, str]:
    """``{figure id: error}`` of the figures whose last build into ``out`` failed."""
    return {k: v["failed"] for k, v in load(out).items() if "failed" in v}
