"""Shared test set-up: offscreen rendering, the markers, and figures built only when a test asks.

Markers (registered in pyproject.toml): ``render`` draws pixels, ``browser`` opens headless
Chromium, ``slow`` takes more than a few seconds. ``make test-fast`` runs the rest with
``BSVIZ_NO_RENDER=1``, which makes importing a drawing library fail, so a test that renders but
is not marked shows up at once.
"""

import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
os.environ.setdefault("MPLBACKEND", "Agg")


import pytest  # noqa: E402

DRAWING = ("matplotlib", "pyvista", "vtk", "vtkmodules", "PIL", "imageio", "trame")
WANTED = pytest.StashKey[list]()  # the figure ids the selected image tests compare
WANTS_ALL = pytest.StashKey[bool]()  # a selected test needs the whole gallery


class _NoDrawing:
    """An import hook that refuses the drawing libraries (``BSVIZ_NO_RENDER=1``)."""

    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in DRAWING:
            raise ImportError(f"{name} imported by a test not marked 'render' (BSVIZ_NO_RENDER=1)")
        return None


def pytest_ignore_collect(collection_path, config):
    """Under ``BSVIZ_NO_RENDER=1``, a test module marked ``render`` as a whole
    (``pytestmark = pytest.mark.render``) is not even imported: it imports drawing libraries."""
    if os.environ.get("BSVIZ_NO_RENDER") and collection_path.suffix == ".py":
        text = collection_path.read_text(encoding="utf-8", errors="replace")
        if "\npytestmark = pytest.mark.render" in text:
            return True
    return None


def pytest_configure(config):
    if os.environ.get("BSVIZ_NO_RENDER"):
        import sys

        sys.meta_path.insert(0, _NoDrawing())


@pytest.hookimpl(trylast=True)  # after -k and -m have deselected
def pytest_collection_modifyitems(config, items):
    wanted = []
    for item in items:
        names = getattr(item, "fixturenames", ())
        if "figure_pngs" in names or "built" in names:
            item.add_marker(pytest.mark.render)
        if "figure_pngs" in names:
            wanted.append(item.callspec.params["figure_id"])
    config.stash[WANTED] = wanted
    config.stash[WANTS_ALL] = any("built" in getattr(i, "fixturenames", ()) for i in items)


def _build(ids, out, **extras):
    from bsviz.app.build import build_cli

    code = build_cli(ids, str(out), os.cpu_count() or 1, quiet=True, force=True, **extras)
    assert code in (0, 1)


@pytest.fixture(scope="session")
def built(tmp_path_factory):
    """Every figure built once, in parallel, with its extras (SVG and PDF too) and the gallery.

    Returns ({id: png path}, folder). The browser tests use it, and the image tests when they
    run in the same session.
    """
    import importlib.util

    from bsviz.app.lessons import all_figures

    out = tmp_path_factory.mktemp("gallery")
    html = importlib.util.find_spec("trame_pyvista") is not None
    _build([], out, html=html, walks=True, formats=("svg", "pdf"))
    return {f.id: out / f"{f.id}.png" for f in all_figures()}, out


@pytest.fixture(scope="session")
def figure_pngs(request, tmp_path_factory):
    """{id: png path} of the figures the selected tests compare, built once, in parallel.

    ``pytest -k hovey-1.1`` builds one figure, not the whole gallery.
    """
    if request.config.stash[WANTS_ALL]:
        paths, _ = request.getfixturevalue("built")
        return paths
    ids = sorted(set(request.config.stash[WANTED]))
    out = tmp_path_factory.mktemp("figures")
    _build(ids, out)
    return {i: out / f"{i}.png" for i in ids}
