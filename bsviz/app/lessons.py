"""Finding lessons and the figures they declare.

A lesson is a file ``lessons/<name>.py``; each figure in it is a small function decorated with
:func:`bsviz.figures.figure` (see :mod:`bsviz.figures.recipe`, which also says where the lesson
files live).
"""

from __future__ import annotations

import dataclasses
import difflib
import fnmatch
import importlib.util
import re
import sys
from functools import cache, partial
from pathlib import Path

from bsviz.errors import BsvizError
from bsviz.figures import style
from bsviz.figures.description import FigureSpec, Scene, Walk
from bsviz.figures.placement import prepare_content, prepare_scene
from bsviz.figures.recipe import lessons_dir
from bsviz.figures.walks import registered


def natural_key(figure_id: str):
    """Sort key that puts hovey-1.2 before hovey-1.10."""
    return [int(p) if p.isdigit() else p for p in re.split(r"(\d+)", figure_id)]


def load_lesson(path: Path) -> list[FigureSpec]:
    """Import one lesson file and return its figures in the order they are declared."""
    name = f"bsviz_lesson_{path.stem}"
    module = sys.modules.get(name)
    if module is None:
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        with style.light_palette():  # the colours a lesson captures at import are the light ones
            spec.loader.exec_module(module)
    found = []
    for value in vars(module).values():
        spec = getattr(value, "__bsviz_figure__", None)
        if isinstance(spec, FigureSpec):
            spec.lesson = path.stem
            spec.lesson_path = str(path)
            declared = registered(spec.id)  # a walk declared in bsviz/figures/walks
            if spec.walk is None and declared is not None:
                spec.walk = partial(_prepared_walk, declared, spec)
            found.append(spec)
    return sorted(found, key=lambda s: natural_key(s.id))


@cache
def all_figures() -> tuple[FigureSpec, ...]:
    """Every figure of every lesson, in document order."""
    figures: list[FigureSpec] = []
    for path in sorted(lessons_dir().glob("*.py")):
        if not path.name.startswith("_"):
            figures.extend(load_lesson(path))
    ids = [f.id for f in figures]
    dupes = {i for i in ids if ids.count(i) > 1}
    if dupes:
        raise RuntimeError(f"figure ids declared twice: {sorted(dupes)}")
    return tuple(sorted(figures, key=lambda s: natural_key(s.id)))


def select(patterns: list[str] | None, figures=None) -> list[FigureSpec]:
    """Figures named by ids or glob patterns (``hovey-1.*``); all when ``patterns`` is empty.

    An id or pattern that matches nothing is a user error that suggests close matches.
    """
    figures = list(all_figures() if figures is None else figures)
    if not patterns:
        return figures
    ids = [f.id for f in figures]
    chosen: list[str] = []
    for pattern in patterns:
        hits = [i for i in ids if fnmatch.fnmatchcase(i, pattern)]
        if not hits:
            close = difflib.get_close_matches(pattern, ids, n=3, cutoff=0.6)
            hint = f"did you mean {', '.join(close)}? " if close else ""
            raise BsvizError(
                f"unknown figure id '{pattern}': {hint}run 'bsviz list' to see all ids"
            )
        chosen.extend(h for h in hits if h not in chosen)
    by_id = {f.id: f for f in figures}
    return [by_id[i] for i in chosen]


def _prepared_walk(declared, spec: FigureSpec) -> Walk:
    """The walk ``declared`` for ``spec``, its frames' labels placed once where it is described
    (as the figure decorator does for figures: the renderer never moves a label)."""
    walk = declared(spec)
    if walk.frames is None:  # layered: labels the walk added are placed, the figure's stay
        if not isinstance(walk.scene, Scene) or walk.scene.prepared:
            return walk
        scene, step_of = prepare_scene(walk.scene, walk.step_of)
        return dataclasses.replace(walk, scene=scene, step_of=step_of)
    frames = [prepare_content(f) for f in walk.frames]
    return dataclasses.replace(walk, frames=frames, scene=frames[-1])
