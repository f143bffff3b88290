"""Image regression: every figure against tests/baseline/<id>.png.

Metric: ``pyvista.compare_images`` (vtkImageDifference, mean error per pixel), threshold
``THRESHOLD``. Measured here (see README, "Image baselines"): rebuilding a figure gives 0; the
smallest meaningful change tried, one cell label of hovey-1.9, gives 106; moving one curve of
hovey-1.21 by 0.02 gives 2524; a changed legend entry 12119. A threshold of 20 keeps a wide
margin on both sides. On failure the new image and an amplified diff are written to
``tests/failed/`` for a person to look at. Baselines change only through ``make baselines``
(one figure: ``make baselines ID=hovey-1.5``). Only the selected tests' figures are built
(``pytest -k hovey-1.1`` builds one).
"""

from pathlib import Path

import numpy as np
import pytest

from bsviz.app.build import build_one
from bsviz.app.lessons import all_figures, select

pytestmark = pytest.mark.render

THRESHOLD = 20.0
HERE = Path(__file__).parent
BASELINE = HERE / "baseline"
FAILED = HERE / "failed"


def _write_diff(a: Path, b: Path, out: Path) -> None:
    from PIL import Image

    x = np.asarray(Image.open(a).convert("RGB"), dtype=np.int16)
    y = np.asarray(Image.open(b).convert("RGB"), dtype=np.int16)
    if x.shape != y.shape:
        return
    d = np.abs(x - y).max(axis=2)
    img = np.full(x.shape, 255, dtype=np.uint8)
    img[d > 0] = [255, 0, 0]
    Image.fromarray(img).save(out)


@pytest.mark.parametrize("figure_id", [f.id for f in all_figures()])
def test_figure_matches_baseline(figure_id, figure_pngs):
    import pyvista

    new = figure_pngs[figure_id]
    assert new.exists(), f"{figure_id} was not built"
    base = BASELINE / f"{figure_id}.png"
    assert base.exists(), f"no baseline for {figure_id}: look at {new}, then run 'make baselines'"
    error = pyvista.compare_images(str(base), str(new))
    if error > THRESHOLD:
        FAILED.mkdir(exist_ok=True)
        kept = FAILED / f"{figure_id}.png"
        kept.write_bytes(new.read_bytes())
        _write_diff(base, new, FAILED / f"{figure_id}-diff.png")
        pytest.fail(f"{figure_id}: image error {error:.1f} > {THRESHOLD}; see {kept} and its diff")


def test_building_twice_gives_identical_pixels(tmp_path):
    (spec,) = select(["hovey-1.9"])
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    a = build_one(spec, tmp_path / "a")
    b = build_one(spec, tmp_path / "b")
    assert Path(a.path).read_bytes() == Path(b.path).read_bytes()
