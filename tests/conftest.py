import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
os.environ.setdefault("MPLBACKEND", "Agg")


import pytest  # noqa: E402


@pytest.fixture(scope="session")
def built(tmp_path_factory):
    """Every figure built once, in parallel, with its extras and the gallery page.

    Returns ({id: png path}, folder). The image-regression and browser tests share it.
    """
    import importlib.util

    from bsviz.app.build import build_cli
    from bsviz.app.lessons import all_figures

    out = tmp_path_factory.mktemp("figures")
    html = importlib.util.find_spec("trame_pyvista") is not None
    code = build_cli(
        [], str(out), os.cpu_count() or 1, quiet=True, force=True, html=html, walks=True
    )
    assert code in (0, 1)
    return {f.id: out / f"{f.id}.png" for f in all_figures()}, out
