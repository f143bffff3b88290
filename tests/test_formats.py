"""``bsviz build --format png|svg|pdf``: every kind of figure in every format, text kept as text."""

import subprocess
import sys
import xml.etree.ElementTree as ET
import zlib

import pytest

from bsviz.app.build import build_cli

KINDS = {  # one figure of each kind of content, and the text it must carry as text
    "hovey-1.10": ("graph", "N"),
    "hovey-1.9": ("diagram", "degree"),
    "sederberg-5.6": ("2-D scene", "P(3,4,5)"),
    "sederberg-5.14": ("panels", "P(1,3,4)"),
    "hovey-5.4": ("3-D scene", "z"),
    "sederberg-5.11": ("table", "P(0,1,3)"),
    "hovey-5.9": ("animation sheet", "y"),
}
RASTER = {"hovey-5.4", "hovey-5.9"}  # 3-D: GL2PS geometry raster, texts as text
SVG = "{http://www.w3.org/2000/svg}"

pytestmark = pytest.mark.render


@pytest.fixture(scope="module")
def formats_out(tmp_path_factory):
    out = tmp_path_factory.mktemp("formats")
    code = build_cli(list(KINDS), str(out), 1, quiet=True, force=True, formats=("svg", "pdf"))
    assert code == 0
    return out


def pdf_streams(data: bytes) -> bytes:
    """Every stream of a PDF, inflated where compressed (to look for text operators)."""
    out = []
    for chunk in data.split(b"stream")[1:]:
        body = chunk.split(b"endstream")[0].strip(b"\r\n")
        try:
            out.append(zlib.decompress(body))
        except zlib.error:
            out.append(body)
    return b"\n".join(out)


@pytest.mark.parametrize("figure_id", list(KINDS))
def test_svg_keeps_text_as_text(formats_out, figure_id):
    kind, expected = KINDS[figure_id]
    root = ET.parse(formats_out / f"{figure_id}.svg").getroot()
    assert root.tag == f"{SVG}svg", kind
    texts = ["".join(t.itertext()) for t in root.iter(f"{SVG}text")]
    assert texts, f"{kind}: no <text> in the SVG"
    assert any(expected in t for t in texts), (kind, texts[:20])
    images = list(root.iter(f"{SVG}image"))
    if figure_id in RASTER:  # GL2PS: the geometry is one raster, embedded as PNG
        assert images and all("data:image/png;base64," in str(i.attrib) for i in images)
    else:  # matplotlib, plane scenes included: all vector
        assert not images and list(root.iter(f"{SVG}path"))


@pytest.mark.parametrize("figure_id", list(KINDS))
def test_pdf_keeps_text_as_text(formats_out, figure_id):
    kind, _ = KINDS[figure_id]
    data = (formats_out / f"{figure_id}.pdf").read_bytes()
    assert data.startswith(b"%PDF-"), kind
    assert b"/Font" in data and b"DejaVuSans" in data, f"{kind}: no font resource"
    assert b"/ToUnicode" in data, f"{kind}: text would not be extractable"
    streams = pdf_streams(data)
    assert b"Tj" in streams or b"TJ" in streams, f"{kind}: no text-showing operator"
    if figure_id in RASTER:
        assert b"/Subtype /Image" in data, f"{kind}: the raster is missing"
    else:
        assert b"/Subtype /Image" not in data, f"{kind}: a raster in a vector figure"


def test_png_is_always_written_and_unchanged_by_formats(formats_out, tmp_path):
    assert all((formats_out / f"{i}.png").exists() for i in KINDS)
    assert build_cli(["hovey-1.10"], str(tmp_path), 1, quiet=True, force=True) == 0
    same = (tmp_path / "hovey-1.10.png").read_bytes() == (
        formats_out / "hovey-1.10.png"
    ).read_bytes()
    assert same


def test_asking_a_new_format_rebuilds_a_cached_figure(tmp_path):
    assert build_cli(["sederberg-5.11"], str(tmp_path), 1, quiet=True) == 0
    assert not (tmp_path / "sederberg-5.11.svg").exists()
    assert build_cli(["sederberg-5.11"], str(tmp_path), 1, quiet=True, formats=("svg",)) == 0
    assert (tmp_path / "sederberg-5.11.svg").exists()
    (tmp_path / "sederberg-5.11.svg").unlink()  # a deleted output is noticed by the cache
    assert build_cli(["sederberg-5.11"], str(tmp_path), 1, quiet=True, formats=("svg",)) == 0
    assert (tmp_path / "sederberg-5.11.svg").exists()


def test_unknown_format_is_one_line_and_exit_2(tmp_path):
    proc = subprocess.run(
        [sys.executable, "-m", "bsviz.app.cli", "build", "hovey-1.1", "-o", str(tmp_path)]
        + ["--format", "svg", "--format", "jpg"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 2
    assert (
        proc.stderr.strip()
        == "bsviz: error: --format jpg: choose png, svg or pdf (repeat for several)"
    )
    assert not list(tmp_path.glob("*.png"))
