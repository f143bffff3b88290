"""Every figure names its source; Hovey's carry the PDF page their caption is on.

The pages below were read from the PDF itself (the page whose text holds "Figure N.M:", found
with pypdf, 2026-12-13); each is one more than the page number printed in the page's header.
"""

from bsviz.app.lessons import all_figures

HOVEY_PDF_PAGE = {
    "1.1": 10, "1.2": 11, "1.3": 15, "1.4": 16, "1.5": 17, "1.6": 18, "1.7": 20, "1.8": 21,
    "1.9": 22, "1.10": 23, "1.11": 26, "1.12": 27, "1.13": 29, "1.14": 31, "1.15": 32,
    "1.16": 33, "1.17": 35, "1.18": 36, "1.19": 37, "1.20": 38, "1.21": 40, "1.22": 41,
    "1.23": 42, "2.1": 46, "2.2": 47, "2.3": 48, "2.4": 49, "2.5": 50, "2.6": 51, "2.7": 52,
    "3.1": 63, "5.1": 72, "5.2": 73, "5.3": 74, "5.4": 75, "5.5": 77, "5.6": 78, "5.7": 79,
    "5.8": 80, "5.9": 81, "5.10": 82, "5.11": 83, "5.12": 84, "5.13": 85, "5.14": 86,
}  # fmt: skip


def test_every_catalogue_figure_is_declared_once():
    ids = [f.id for f in all_figures()]
    want = (
        [f"hovey-{k}" for k in HOVEY_PDF_PAGE]
        + [f"sederberg-5.{k}" for k in range(1, 27)]
        + [f"cao-{k}" for k in range(1, 16)]
        + ["extra-nurbs-circle"]
    )
    assert sorted(ids) == sorted(want)


def test_hovey_pdf_pages():
    for f in all_figures():
        if f.source.document == "hovey":
            assert f.id == f"hovey-{f.source.figure}"
            assert f.source.page == HOVEY_PDF_PAGE[f.source.figure], f.id


def test_titles_and_captions():
    for f in all_figures():
        assert f.title and len(f.caption) > 40, f.id
        assert f.source.document in ("hovey", "sederberg", "cao", "extra"), f.id
