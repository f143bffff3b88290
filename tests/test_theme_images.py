"""The pictures of ``--theme dark`` and ``--scale`` (issue #13).

* every figure, and the walk strip of a construction, built dark (at ``--scale 0.5``: a quarter
  of the pixels, so the whole gallery costs ≈1.5 min on 2 cores) is a dark picture: its commonest
  colour is dark (the background, or the panes of a 3-D box), no 16 × 16 tile is mostly light
  (a light fill or panel left over from the light theme), and it has ink of text contrast
  (≥ 4.5:1); the same lint fails on the light baselines, so it can fail;
* ``--scale 2`` gives exactly twice the pixels of the baseline in each direction, and the image
  averaged down 2 × 2 is the baseline's picture, blurred 9 × 9 (same layout: text, widths,
  offsets scaled), while the baseline moved by 4 pixels is not.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from bsviz.figures import style

pytestmark = pytest.mark.render

ROOT = os.path.dirname(os.path.abspath(__file__))
BASELINE = os.path.join(ROOT, "baseline")
DARK_BG = np.array([0x23, 0x23, 0x23])


def _image(path) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(path).convert("RGB"), dtype=float)


def luminance(a: np.ndarray) -> np.ndarray:
    c = a / 255.0
    lin = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    return lin @ np.array([0.2126, 0.7152, 0.0722])


def dark_lint(a: np.ndarray) -> list[str]:
    """What is wrong with ``a`` as a dark-theme picture (empty: nothing)."""
    problems = []
    colors, counts = np.unique(a.reshape(-1, 3), axis=0, return_counts=True)
    common = colors[counts.argmax()]
    if luminance(common) > 0.04:  # the background, or a 3-D scene's dark panes (#2d2d2d)
        problems.append(f"commonest colour {common.astype(int).tolist()} is not dark")
    L = luminance(a)
    t = 16
    h, w = L.shape[0] // t * t, L.shape[1] // t * t
    tiles = (L[:h, :w] > 0.5).reshape(h // t, t, w // t, t).mean(axis=(1, 3))
    if tiles.max() > 0.6:
        problems.append(f"a light area: a {t}-px tile {tiles.max():.0%} light")
    bg = luminance(DARK_BG.astype(float))
    ink = ((L + 0.05) / (bg + 0.05) >= 4.5).mean()
    if ink < 0.001:
        problems.append(f"no legible ink ({ink:.3%} of pixels at 4.5:1)")
    return problems


@pytest.fixture(scope="module")
def dark_build(tmp_path_factory):
    """Every figure, the gallery and one construction's walk strip, dark at half size."""
    from bsviz.app.build import build_cli
    from bsviz.app.lessons import select
    from bsviz.app.walk import write_frames

    out = tmp_path_factory.mktemp("dark")
    code = build_cli([], str(out), os.cpu_count() or 1, quiet=True, theme="dark", scale=0.5)
    assert code == 0
    with style.look("dark", 0.5):
        (spec,) = select(["sederberg-5.6"])
        steps = write_frames(spec, out)
    return out, steps


def test_the_lint_fails_on_light_pictures():
    for figure in ("hovey-2.6", "sederberg-5.11", "cao-4", "hovey-5.3"):
        assert dark_lint(_image(os.path.join(BASELINE, f"{figure}.png"))), figure


@pytest.mark.slow
def test_every_figure_is_dark_and_legible(dark_build):
    from bsviz.app.lessons import all_figures

    out, steps = dark_build
    bad = {}
    for spec in all_figures():
        problems = dark_lint(_image(out / f"{spec.id}.png"))
        if problems:
            bad[spec.id] = problems
    for path in steps:
        problems = dark_lint(_image(path))
        if problems:
            bad[str(path)] = problems
    assert not bad, bad
    assert len(steps) == 3  # sederberg-5.6's walk: Figure 5.6's one construction


@pytest.mark.slow
def test_the_gallery_is_dark_too(dark_build):
    out, _ = dark_build
    page = (out / "index.html").read_text(encoding="utf-8")
    assert "body{background:#1a1a1a" in page
    assert "body{background:#1a1a1a" in (out / "present.html").read_text(encoding="utf-8")


@pytest.mark.slow
@pytest.mark.parametrize("figure", ["hovey-2.6", "sederberg-5.6", "hovey-5.3", "cao-4"])
def test_scale_2_is_twice_the_pixels_with_the_same_layout(tmp_path, figure):
    from bsviz.app.build import build_cli

    assert build_cli([figure], str(tmp_path), 1, quiet=True, gallery=False, scale=2.0) == 0
    big = _image(tmp_path / f"{figure}.png")
    small = _image(os.path.join(BASELINE, f"{figure}.png"))
    assert big.shape == (2 * small.shape[0], 2 * small.shape[1], 3)
    h, w = small.shape[:2]
    down = big.reshape(h, 2, w, 2, 3).mean(axis=(1, 3))

    def far(a, b) -> tuple[float, float]:
        """Mean and 99.5th percentile of the difference of ``a`` and ``b`` blurred 9 × 9: the
        layout, not the pixel snapping (matplotlib snaps strokes to whole pixels, so a graph
        at 2× sits up to half a 1× pixel off)."""
        d = np.abs(blur(a) - blur(b))
        return float(d.mean()), float(np.percentile(d.max(axis=2), 99.5))

    mean, top = far(down, small)
    assert mean < 2.0 and top < 45, (mean, top)
    mean, top = far(np.roll(small, 4, axis=1), small)  # 4 px off: beyond the bound
    assert not (mean < 2.0 and top < 45), (mean, top)


def blur(a: np.ndarray, k: int = 9) -> np.ndarray:
    """``a`` averaged over k × k pixels (summed-area table; edges repeated)."""
    p = np.pad(a, ((k // 2,) * 2, (k // 2,) * 2, (0, 0)), mode="edge")
    c = np.pad(np.cumsum(np.cumsum(p, 0), 1), ((1, 0), (1, 0), (0, 0)))
    h, w = a.shape[:2]
    return (c[k : k + h, k : k + w] - c[:h, k : k + w] - c[k : k + h, :w] + c[:h, :w]) / k**2
