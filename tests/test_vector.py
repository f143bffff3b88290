"""Plane scenes as vector SVG and PDF (``bsviz.render.vector2d``): paths, texts, the PNG's picture.

The SVG is rasterised by headless Chromium (skipped without it, unless BSVIZ_REQUIRE_BROWSER),
the PDF by PDFium (pypdfium2, a test dependency), both at one pixel per point, and compared with
the PNG at 1/8 resolution.
"""

import os
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from bsviz.app.build import build_cli
from bsviz.app.lessons import select

pytestmark = pytest.mark.render

SVG = "{http://www.w3.org/2000/svg}"
#: A plane scene without axes, one with axes and knot labels, side-by-side panels.
PLANE = ["sederberg-5.6", "hovey-2.2", "sederberg-5.14"]
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
if CHROMIUM is None and os.environ.get("BSVIZ_REQUIRE_BROWSER"):
    raise RuntimeError("BSVIZ_REQUIRE_BROWSER is set but no chromium is installed")


@pytest.fixture(scope="module")
def plane_out(tmp_path_factory):
    out = tmp_path_factory.mktemp("plane")
    assert build_cli(PLANE, str(out), 1, quiet=True, force=True, formats=("svg", "pdf")) == 0
    return out


def prepared(figure_id):
    from bsviz.figures.placement import prepare_content

    (spec,) = select([figure_id])
    content = prepare_content(spec.make())
    return getattr(content, "scenes", [content])


def styles(root, tag="path") -> list[dict]:
    out = []
    for node in root.iter(f"{SVG}{tag}"):
        pairs = (p.split(":", 1) for p in (node.get("style") or "").split(";") if ":" in p)
        out.append({k.strip(): v.strip() for k, v in pairs} | {"d": node.get("d", "")})
    return out


def svg_texts(root) -> list[str]:
    return ["".join(t.itertext()) for t in root.iter(f"{SVG}text")]


@pytest.mark.parametrize("figure_id", PLANE)
def test_plane_svg_draws_every_layer_as_a_path_and_every_label_as_text(plane_out, figure_id):
    from matplotlib.colors import to_hex

    from bsviz.figures.description import Label, Markers, Polyline

    root = ET.parse(plane_out / f"{figure_id}.svg").getroot()
    assert not list(root.iter(f"{SVG}image")), "a plane scene must not embed a raster"
    paths = styles(root)
    texts = svg_texts(root)
    for scene in prepared(figure_id):
        for layer in scene.layers:
            if isinstance(layer, Polyline):
                colour, width = to_hex(layer.color), max(layer.width, 2.0)
                assert any(
                    p.get("stroke") == colour and float(p.get("stroke-width", 0)) == width
                    for p in paths
                ), (layer.role, colour, width)
            elif isinstance(layer, Markers) and len(layer.points):
                key = "stroke" if layer.hollow else "fill"
                assert any(p.get(key) == to_hex(layer.color) for p in paths), layer.role
            elif isinstance(layer, Label):
                assert layer.text in texts, (layer.text, texts[:30])
        if scene.title:
            assert scene.title in texts


def test_a_curve_is_one_path_through_the_png_pixels(plane_out):
    """hovey-2.2's curve: one ``<path>``; its ends are the PNG camera's pixels of the curve's
    ends (page y down), to a hundredth of a pixel."""
    from bsviz.figures.layout import Frame2D

    (scene,) = prepared("hovey-2.2")
    (curve,) = scene.of_role("curve")
    frame = Frame2D.fit(scene.view, scene.size, scene.title)
    root = ET.parse(plane_out / "hovey-2.2.svg").getroot()
    (path,) = [p for p in styles(root) if p.get("stroke") == "#000080"]
    numbers = [float(v) for v in re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", path["d"])]
    xy = np.array(numbers).reshape(-1, 2)
    assert len(xy) > 50 and path["d"].count("M") == 1
    for end, vertex in ((curve.points[0], xy[0]), (curve.points[-1], xy[-1])):
        px, py = frame.to_px(end[0], end[1])
        assert vertex == pytest.approx([px, scene.size[1] - py], abs=0.01)


@pytest.mark.parametrize("figure_id", PLANE)
def test_plane_pdf_text_is_extractable(plane_out, figure_id):
    import pypdfium2 as pdfium

    doc = pdfium.PdfDocument(str(plane_out / f"{figure_id}.pdf"))
    assert len(doc) == 1
    text = re.sub(r"\s", "", doc[0].get_textpage().get_text_range())
    from bsviz.figures.description import Label

    for scene in prepared(figure_id):
        for label in (la for la in scene.layers if isinstance(la, Label)):
            assert re.sub(r"\s", "", label.text) in text, (label.text, text[:200])


def low_res(image: np.ndarray, k: int = 8) -> np.ndarray:
    h, w = (image.shape[0] // k) * k, (image.shape[1] // k) * k
    grey = image[:h, :w, :3].astype(float).mean(axis=2)
    return grey.reshape(h // k, k, w // k, k).mean(axis=(1, 3))


def difference(a: np.ndarray, b: np.ndarray) -> float:
    """Mean absolute difference of two images at 1/8 resolution (0–255)."""
    assert a.shape[:2] == b.shape[:2], (a.shape, b.shape)
    return float(np.abs(low_res(a) - low_res(b)).mean())


def shifted(image: np.ndarray, dx: int) -> np.ndarray:
    out = np.full_like(image, 255)
    out[:, dx:] = image[:, :-dx]
    return out


def png(path: Path) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(path).convert("RGB"))


def pdf_raster(path: Path) -> np.ndarray:
    import pypdfium2 as pdfium

    page = pdfium.PdfDocument(str(path))[0]
    return np.asarray(page.render(scale=1).to_pil().convert("RGB"))


def svg_rasters(svgs: list[Path], sizes, tmp_path) -> list[np.ndarray]:
    """Every SVG drawn by Chromium at its PNG's pixel size (one page, one screenshot)."""
    rows = "".join(
        f'<img src="{s.as_uri()}" style="display:block;width:{w}px;height:{h}px">'
        for s, (w, h) in zip(svgs, sizes, strict=True)
    )
    page = tmp_path / "svgs.html"
    page.write_text(f'<html><body style="margin:0;background:#fff">{rows}</body></html>')
    shot = tmp_path / "svgs.png"
    width, height = max(w for w, _ in sizes), sum(h for _, h in sizes)
    subprocess.run(
        [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars"]
        + [f"--user-data-dir={tmp_path / 'profile'}", f"--window-size={width},{height}"]
        + [f"--screenshot={shot}", "--force-device-scale-factor=1", page.as_uri()],
        capture_output=True,
        timeout=180,
    )
    sheet, out, y = png(shot), [], 0
    for w, h in sizes:
        out.append(sheet[y : y + h, :w])
        y += h
    return out


def assert_like_the_png(picture, reference, what):
    """The same drawing in the same places: a small difference at 1/8 resolution, at most half
    that of the PNG moved 16 px sideways (what a misplaced layout would give: about as much).
    Glyphs are rasterised by two engines (FreeType in VTK, pdfium or Chromium here), a little
    bolder in the PNG; in a sparse figure lettered at font 22 (sederberg-5.14: 2.46 against
    5.66 moved, its labels checked by eye to sit on the same pixels) that weight alone is 0.43
    of the moved difference."""
    same = difference(picture, reference)
    moved = difference(reference, shifted(reference, 16))
    assert same < 3.0 and same < moved / 2.0, f"{what}: {same:.2f} (PNG moved 16 px: {moved:.2f})"


@pytest.mark.parametrize("figure_id", PLANE)
def test_the_pdf_looks_like_the_png(plane_out, figure_id):
    reference = png(plane_out / f"{figure_id}.png")
    picture = pdf_raster(plane_out / f"{figure_id}.pdf")
    assert picture.shape == reference.shape, "the PDF page is not the PNG's size in points"
    assert_like_the_png(picture, reference, f"{figure_id}.pdf")


@pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed")
def test_the_svg_looks_like_the_png(plane_out, tmp_path):
    references = [png(plane_out / f"{i}.png") for i in PLANE]
    sizes = [(r.shape[1], r.shape[0]) for r in references]
    pictures = svg_rasters([plane_out / f"{i}.svg" for i in PLANE], sizes, tmp_path)
    for figure_id, picture, reference in zip(PLANE, pictures, references, strict=True):
        assert_like_the_png(picture, reference, f"{figure_id}.svg")


def test_two_builds_write_identical_bytes(plane_out, tmp_path):
    assert build_cli(["sederberg-5.14"], str(tmp_path), 1, quiet=True, formats=("svg", "pdf")) == 0
    for suffix in ("svg", "pdf"):
        again = (tmp_path / f"sederberg-5.14.{suffix}").read_bytes()
        assert again == (plane_out / f"sederberg-5.14.{suffix}").read_bytes(), suffix


def scenes_of(content) -> list:
    return list(getattr(content, "scenes", None) or getattr(content, "frames", None) or [content])


@pytest.mark.slow
def test_every_figure_is_written_as_well_formed_svg_and_pdf(built):
    """The session's build of every figure (``--format svg --format pdf``, conftest ``built``):
    each SVG parses and holds text, each PDF opens as one page with extractable text; a figure
    with no 3-D scene has no raster in either; a scene's page is its PNG's size in points."""
    import pypdfium2 as pdfium
    from PIL import Image

    from bsviz.app.lessons import all_figures
    from bsviz.figures.description import Animation, Panels, Scene, View3D

    _, out = built
    for spec in all_figures():
        root = ET.parse(out / f"{spec.id}.svg").getroot()
        assert root.tag == f"{SVG}svg", spec.id
        assert any(t.strip() for t in svg_texts(root)), f"{spec.id}.svg: no text"
        pdf = pdfium.PdfDocument(str(out / f"{spec.id}.pdf"))
        assert len(pdf) == 1, spec.id
        assert pdf[0].get_textpage().get_text_range().strip(), f"{spec.id}.pdf: no text"
        content = spec.make()
        raster = any(
            isinstance(s, Scene) and isinstance(s.view, View3D) for s in scenes_of(content)
        )
        images = list(root.iter(f"{SVG}image"))
        assert bool(images) == raster, (spec.id, len(images))
        if isinstance(content, Scene | Panels | Animation):
            width, height = Image.open(out / f"{spec.id}.png").size
            box = [float(v) for v in root.get("viewBox").split()]
            assert box == pytest.approx([0, 0, width, height], abs=0.01), spec.id
            assert pdf[0].get_size() == pytest.approx((width, height), abs=0.01), spec.id


def test_a_plane_flip_book_is_vector_and_laid_out_as_its_png(tmp_path):
    """No figure has a plane animation yet: a small one, its cells cut to the drawing's box and
    set on grey gaps as the PNG sheet (``bsviz.render.animate``)."""
    import bsviz
    from bsviz.figures.description import Animation, Label, Markers, Polyline, Scene, View2D
    from bsviz.figures.placement import prepare_content

    def frame(k):
        P = np.array([[0, 0], [1, 2 - k], [3, 1 + k], [4, 0]], dtype=float)
        layers = [
            Polyline(P, color="red", width=2, dashed=True, role="polygon"),
            Markers(P, color="red", size=12),
            Label(P[1], f"P{k}", direction=(0, 1), distance=20),
        ]
        view = View2D((-1, 5), (-1, 3))  # axes: every frame the same size, so cells are cut
        return Scene(layers, view, size=(500, 400), title=f"frame {k}")

    animation = Animation([frame(0), frame(1)], sequence=[0, 1], sheet=[0, 1, 1], sheet_cols=2)
    animation = prepare_content(animation)  # as @figure does: labels placed, canvases fitted
    png_path = bsviz.render(animation, tmp_path / "book.png")
    svg_path = bsviz.render(animation, tmp_path / "book.svg")
    pdf_path = bsviz.render(animation, tmp_path / "book.pdf")
    root = ET.parse(svg_path).getroot()
    assert not list(root.iter(f"{SVG}image"))
    assert svg_texts(root).count("frame 1") == 2 and "P0" in svg_texts(root)
    reference, picture = png(png_path), pdf_raster(pdf_path)
    assert picture.shape == reference.shape
    assert_like_the_png(picture, reference, "flip-book")
