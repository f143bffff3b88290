"""The build cache: a figure is rebuilt only when something it depends on changed.

A figure's key is a content hash (as sphinx-gallery does) of its lesson file, its data files,
bsviz's own code and the versions of the libraries that draw it. ``out/.bsviz-cache.json`` maps
each figure id to its key and the files it wrote; a figure whose key matches and whose files all
exist is not rebuilt. ``bsviz build --force`` ignores the cache.
"""

from __future__ import annotations

import hashlib
import json
from functools import cache
from importlib import metadata
from pathlib import Path

from bsviz.figures.description import FigureSpec

CACHE_NAME = ".bsviz-cache.json"
LIBRARIES = ("numpy", "vtk", "pyvista", "matplotlib", "pillow")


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
    from bsviz.figures.i18n import LOCALE_DIR, language_of
    from bsviz.figures.recipe import data_dir

    h = hashlib.sha256(code_hash().encode())
    h.update(spec.id.encode())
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


def load(out: Path) -> dict:
    try:
        data = json.loads((Path(out) / CACHE_NAME).read_text())
        return data if isinstance(data, dict) else {}
    except (OSError, ValueError):
        return {}


def save(out: Path, entries: dict) -> None:
    from bsviz.files import write_atomically

    text = json.dumps(entries, indent=1, sort_keys=True)
    write_atomically(Path(out) / CACHE_NAME, lambda tmp: Path(tmp).write_text(text))


def is_fresh(entry, key: str, out: Path, extras=()) -> bool:
    """True when ``entry`` was made with ``key`` (and at least the asked ``extras``, such as
    ``"html"``) and every file it lists still exists."""
    if not isinstance(entry, dict) or entry.get("key") != key:
        return False
    if not set(extras) <= set(entry.get("extras", ())):
        return False
    files = entry.get("files") or []
    return bool(files) and all((Path(out) / f).exists() for f in files)
