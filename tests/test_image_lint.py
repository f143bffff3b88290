"""A lint of every built image: figures and walkthrough steps (the session build of conftest).

Checked on the PNG itself, whatever drew it:

* **frame** — the outermost 2 pixels are all background (the colour of the corner pixel, within
  8 levels): nothing is drawn on or cut at the image's edge;
* **fill** — the bounding box of everything that differs from the background covers at least
  three quarters of the canvas *by area* (stricter than three quarters of each side: a figure
  that fills 0.87 of both sides passes, one with an empty band of a quarter of its height does
  not);
* **anti-aliasing** — of the neighbouring pixel pairs that differ by more than 100 grey levels,
  at most 40% jump straight from near-white (≥ 245) to dark (≤ 140): anti-aliased strokes pass
  through intermediate greys. Measured: PyVista scenes without anti-aliasing score 0.08–0.40
  soft pairs, with SSAA 0.70–0.90; matplotlib graphs 0.68–0.77; tables of text alone 0.59–0.65
  (hinted glyph stems sit on pixel edges: hovey-3.1's walk table, 0.59). The bar sits between
  the aliased scenes' highest and the text tables' lowest.

Images that still fail are marked ``xfail(strict=True)`` with the reason, so fixing one turns its
mark into an error that asks for the mark to go.
"""

from __future__ import annotations

import numpy as np
import pytest

from bsviz.app.lessons import all_figures

pytestmark = pytest.mark.render

SOFTNESS = 0.5
FILL = 0.75

# id (or "id/step-NN") -> why it still fails; owned by other parts of issue #10.
KNOWN: dict[str, str] = {}


def _image(path) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(path).convert("RGB"), dtype=np.int16)


def frame_is_background(a: np.ndarray) -> bool:
    bg = a[0, 0]
    edge = np.concatenate(
        [
            a[:2].reshape(-1, 3),
            a[-2:].reshape(-1, 3),
            a[:, :2].reshape(-1, 3),
            a[:, -2:].reshape(-1, 3),
        ]
    )
    return bool((np.abs(edge - bg).max(axis=1) <= 8).all())


def fill(a: np.ndarray) -> float:
    ys, xs = np.nonzero(np.abs(a - a[0, 0]).max(axis=2) > 8)
    if not len(ys):
        return 0.0
    h, w = a.shape[:2]
    return float((ys.max() - ys.min() + 1) * (xs.max() - xs.min() + 1) / (h * w))


def softness(a: np.ndarray) -> float:
    g = 0.299 * a[..., 0] + 0.587 * a[..., 1] + 0.114 * a[..., 2]
    big = hard = 0
    for p, q in ((g[:, 1:], g[:, :-1]), (g[1:], g[:-1])):
        lo, hi = np.minimum(p, q), np.maximum(p, q)
        step = hi - lo > 100
        big += int(step.sum())
        hard += int((step & (hi >= 245) & (lo <= 140)).sum())
    return 1.0 - hard / big if big else 1.0


def lint(path) -> list[str]:
    a = _image(path)
    found = []
    if not frame_is_background(a):
        found.append("something is drawn on the outermost 2 pixels")
    if fill(a) < FILL:
        found.append(f"content fills {fill(a):.2f} of the canvas (< {FILL})")
    if softness(a) < SOFTNESS:
        found.append(f"strokes not anti-aliased (softness {softness(a):.2f} < {SOFTNESS})")
    return found


def _names() -> list[str]:
    names = [f.id for f in all_figures()]
    names += [f"{f.id}/walk" for f in all_figures() if f.steps is not None]
    return names


@pytest.mark.parametrize(
    "name",
    [
        pytest.param(n, marks=pytest.mark.xfail(strict=True, reason=KNOWN[n])) if n in KNOWN else n
        for n in _names()
    ],
)
def test_built_image_is_clean(name, built):
    _, out = built
    if name.endswith("/walk"):
        fid = name[: -len("/walk")]
        paths = sorted((out / fid).glob("step-*.png"))
        assert paths, f"no walk steps built for {fid}"
    else:
        paths = [out / f"{name}.png"]
    found = [f"{p.name}: {msg}" for p in paths for msg in lint(p)]
    assert not found, f"{name}: " + "; ".join(found[:4])


def test_the_lint_sees_an_aliased_edge_a_band_and_a_cut():
    """The three checks can fail: a hard-edged square, an empty half, ink on the edge."""
    a = np.full((100, 100, 3), 255, np.int16)
    a[10:90, 10:50] = 0
    assert softness(a) < SOFTNESS and fill(a) < FILL and frame_is_background(a)
    a[0, 50] = 0
    assert not frame_is_background(a)
    # the same kind of shape anti-aliased: a disc drawn at 4× and averaged down
    y, x = np.mgrid[0:400, 0:400]
    big = np.where((x - 200) ** 2 + (y - 200) ** 2 < 185**2, 0.0, 255.0)
    small = big.reshape(100, 4, 100, 4).mean(axis=(1, 3))
    b = np.repeat(small[..., None], 3, axis=2).round().astype(np.int16)
    assert softness(b) > SOFTNESS and fill(b) > FILL and frame_is_background(b)
    hard = np.repeat(big[::4, ::4, None], 3, axis=2).astype(np.int16)
    assert softness(hard) < SOFTNESS
