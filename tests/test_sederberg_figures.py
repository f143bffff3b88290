"""Sederberg chapter 5's figures: the labels, tables and checks of the text, read from the figure
descriptions themselves (no rendering)."""

import re
from fractions import Fraction
from functools import cache

import numpy as np
import pytest

from bsviz.app.lessons import select
from bsviz.figures import load_json
from bsviz.figures.description import Label, Panels, Scene, Table
from bsviz.figures.interval_sketches import cubic_525, square_data
from bsviz.figures.sketch import pixel_map, text_box
from bsviz.geometry.blossom import control_point_labels, with_dummy_knots
from bsviz.geometry.casteljau import bezier_curve
from bsviz.geometry.constructions import (
    boehm_steps,
    cubic_bezier_pieces,
    cubic_insert_knot,
    de_boor_steps,
    de_casteljau_steps,
    insert_knot_steps,
)
from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.intervals import (
    KnotIntervals,
    curve_points,
    elevate_degree_intervals,
    expand_split_interval,
    halve_intervals,
    knot_intervals,
    split_interval,
)
from bsviz.geometry.natural import natural_cubic

IDS = [f"sederberg-5.{n}" for n in range(1, 27)]


@cache
def content(figure_id):
    (spec,) = select([figure_id])
    return spec.make()


def scenes(figure_id) -> list[Scene]:
    c = content(figure_id)
    return list(c.scenes) if isinstance(c, Panels) else [c]


def texts(scene: Scene, role="label") -> list[str]:
    return [lay.text for lay in scene.layers if isinstance(lay, Label) and lay.role == role]


def lesson(figure_id="sederberg-5.1"):
    """The lesson module that declares ``figure_id``."""
    (spec,) = select([figure_id])
    import sys

    return sys.modules[f"bsviz_lesson_{spec.lesson}"]


def curve(knots, degree, P) -> BSplineCurve:
    return BSplineCurve(with_dummy_knots(knots), degree, P)


def test_all_26_figures_are_declared_with_source_and_caption():
    specs = select(["sederberg-*"])
    assert [s.id for s in specs] == IDS
    for n, s in enumerate(specs, start=1):
        assert s.source.document == "sederberg" and s.source.figure == f"5.{n}"
        sentences = len(re.findall(r"[.:;]\s+[A-Z]", s.caption)) + 1
        assert 20 < len(s.caption) < 320 and sentences <= 2, s.id


@pytest.mark.parametrize("figure_id", [i for i in IDS if i != "sederberg-5.11"])
def test_labels_do_not_overlap_and_stay_in_the_window(figure_id):
    """Estimated label boxes (the placement's own metric) overlap no other label."""
    for sc in scenes(figure_id):
        to_px, _, _ = pixel_map(sc.view, sc.size, bool(sc.title))
        boxes = []
        for lay in sc.layers:
            if isinstance(lay, Label):
                c = to_px(lay.position) + np.array(lay.offset)
                w, h = text_box(lay.text, lay.size)
                boxes.append((c, np.array([w * 0.9, h * 0.8]) / 2, lay.text))
                assert 0 <= c[0] - w / 2 and c[0] + w / 2 <= sc.size[0] + 1, lay.text
                assert 0 <= c[1] - h / 2 and c[1] + h / 2 <= sc.size[1] + 1, lay.text
        for i in range(len(boxes)):
            for j in range(i + 1, len(boxes)):
                (c1, h1, t1), (c2, h2, t2) = boxes[i], boxes[j]
                overlap = np.all(np.abs(c1 - c2) < h1 + h2)
                assert not overlap, f"{figure_id}: labels {t1} and {t2} overlap"


def test_5_1_natural_spline_is_curvature_continuous_at_each_duck():
    d = load_json("sederberg_intervals.json")["fig_5_1"]
    x, y = np.array(d["ducks_x"]), np.array(d["ducks_y"])
    s = natural_cubic(x, y)
    assert np.allclose(s(x), y, atol=1e-12)
    eps = 1e-7
    for xi in x[1:-1]:
        for k in (0, 1, 2):
            assert abs(s(xi - eps, k) - s(xi + eps, k)) < 1e-5
        assert abs(s.curvature(xi - eps) - s.curvature(xi + eps)) < 1e-5
    assert abs(s(x[0], 2)) < 1e-12 and abs(s(x[-1], 2)) < 1e-12  # natural ends
    (sc,) = scenes("sederberg-5.1")
    assert texts(sc).count("ducks (weights)") == 1  # one label, not one per duck
    (ducks,) = sc.of_role("ducks")
    assert len(ducks.points) == len(x)
    assert "kink at each duck: κ continuous, κ′ jumps" in texts(sc)
    for xi in x[1:-1]:  # the kink the figure calls out: the third derivative jumps
        assert abs(s(xi - eps, 3) - s(xi + eps, 3)) > 1e-3
    assert sc.of_role("comb") and len(sc.of_role("comb_tooth")) > 50


def test_5_1_matches_scipy_natural_spline():
    scipy = pytest.importorskip("scipy.interpolate")
    x, y = [0, 1, 2.5, 4, 5.2], [0, 1, 0.3, 1.2, 0.4]
    t = np.linspace(0, 5.2, 77)
    ref = scipy.CubicSpline(x, y, bc_type="natural")
    for k in (0, 1, 2):
        assert np.allclose(natural_cubic(x, y)(t, k), ref(t, k), atol=1e-12)


def test_5_2_labels_and_curve_points():
    (sc,) = scenes("sederberg-5.2")
    labels = texts(sc)
    for lab in ["P(0,0,0)", "P(0,0,2)", "P(0,2,2)", "P(2,2,2)", "P(2,2,3)", "P(2,3,3)"]:
        assert lab in labels
    assert "P(3,3,3)" in labels and labels.count("P(2,2,2)") == 1
    d = load_json("sederberg_bezier.json")["fig_5_2"]
    P = np.array(d["first"]["control_points"], float)
    (point,) = [lay.position for lay in sc.layers if getattr(lay, "text", "") == "P(1,1,1)"]
    assert np.allclose(point, bezier_curve(P, [0.5])[0], atol=1e-12)  # t=1 of [0,2]


def test_5_3_labels_as_the_text_gives_them():
    (sc,) = scenes("sederberg-5.3")
    assert texts(sc) == [f"P({i},{i + 1},{i + 2})" for i in range(1, 7)]
    assert texts(sc, "span") == ["[3,4]", "[4,5]", "[5,6]"]


def test_5_4_equal_spacing():
    (sc,) = scenes("sederberg-5.4")
    labels = {lay.text: lay.position for lay in sc.layers if isinstance(lay, Label)}
    pts = [labels[f"P(0,{t},1)"] for t in ("1/4", "1/2", "3/4")]
    P = np.array(load_json("sederberg_bezier.json")["fig_5_4"]["control_points"], float)
    chain = [P[1], *pts, P[2]]
    steps = np.diff(np.array(chain), axis=0)
    assert np.allclose(steps, steps[0], atol=1e-12)


def test_5_5_halves_reproduce_the_curve():
    d = load_json("sederberg_bezier.json")["fig_5_5"]
    P, t = np.array(d["control_points"], float), d["t"]
    con = de_casteljau_steps(P, t, symbol="t")
    assert [str(s.label) for s in con.steps] == [
        "P(0,0,t)",
        "P(0,t,1)",
        "P(t,1,1)",
        "P(0,t,t)",
        "P(t,t,1)",
        "P(t,t,t)",
    ]
    s = np.linspace(0, 1, 41)
    assert np.allclose(bezier_curve(con.extra["left"], s), bezier_curve(P, s * t), atol=1e-12)
    right = bezier_curve(con.extra["right"], s)
    assert np.allclose(right, bezier_curve(P, t + s * (1 - t)), atol=1e-12)
    (sc,) = scenes("sederberg-5.5")
    assert {"P(0,0,t)", "P(0,t,t)", "P(t,t,t)", "P(t,t,1)", "P(t,1,1)"} <= set(texts(sc))
    assert texts(sc, "note") == [f"every new point divides its segment at t = {t}"]  # not six t's
    halves = sc.of_role("new_polygon")
    assert len(halves) == 2
    assert np.allclose(halves[0].points, con.extra["left"], atol=1e-12)
    assert np.allclose(halves[1].points, con.extra["right"], atol=1e-12)


def main_cubic():
    d = load_json("sederberg_cubic.json")
    return d["knots"], d["degree"], np.array(d["control_points"], float)


def test_5_6_first_step_ratios():
    (sc,) = scenes("sederberg-5.6")
    assert {"P(3,3,4)", "P(3,4,4)"} <= set(texts(sc))
    assert "P(3,3,3)" not in texts(sc)
    assert sorted(texts(sc, "ratio")) == ["1/3", "2/3"]
    knots, n, P = main_cubic()
    con = boehm_steps(knots, n, P, (3, 4))
    first = con.steps[0]
    assert first.narrate() == "P(3,3,4) lies 1/3 of the way from P(2,3,4) to P(3,4,5)"
    assert con.steps[1].narrate() == "P(3,4,4) lies 2/3 of the way from P(2,3,4) to P(3,4,5)"


def test_5_7_second_step_and_bezier_equals_bspline():
    knots, n, P = main_cubic()
    con = boehm_steps(knots, n, P, (3, 4))
    by = {str(s.label): s for s in con.steps}
    assert by["P(2,3,3)"].ratio == Fraction(2, 3)
    assert [str(p) for p in by["P(2,3,3)"].parents] == ["P(1,2,3)", "P(2,3,4)"]
    # The text says 2/3 for P(4,4,5); rule 4 gives (4 - 3)/(6 - 3) = 1/3.
    assert by["P(4,4,5)"].ratio == Fraction(1, 3)
    assert by["P(3,3,3)"].narrate() == "P(3,3,3) lies halfway between P(2,3,3) and P(3,3,4)"
    assert by["P(4,4,4)"].narrate() == "P(4,4,4) lies halfway between P(3,4,4) and P(4,4,5)"
    s = np.linspace(0, 1, 33)
    assert np.allclose(bezier_curve(con.result, s), curve(knots, n, P)(3 + s), atol=1e-12)
    (sc,) = scenes("sederberg-5.7")
    assert {"P(2,3,3)", "P(4,4,5)", "P(3,3,3)", "P(4,4,4)"} <= set(texts(sc))
    assert sorted(texts(sc, "ratio")) == ["1/2", "1/2", "1/3", "1/3", "2/3", "2/3"]


def _box_gap(centre, half, q) -> float:
    """Pixels from the point ``q`` to the label box (``centre``, ``half`` sizes)."""
    return float(np.hypot(*np.maximum(np.abs(np.asarray(q) - centre) - half, 0.0)))


@pytest.mark.parametrize("walk", [False, True])
def test_5_7_each_ratio_and_name_nearest_its_own_point(walk):
    """Every ratio and name of 5.7's construction points (the figure, and its walk's frames,
    which draw the parent edges too) is at least twice as near its own point as any other
    construction point, without a leader: P(2,3,3)'s 2/3 and P(3,3,3)'s 1/2 sat side by side
    under the segment joining them, the 2/3 15.8 px from its point and 25.5 from P(3,3,3)."""
    from bsviz.figures.layout import Frame2D, label_box

    (spec,) = select(["sederberg-5.7"])
    sc = spec.steps().scene if walk else content("sederberg-5.7")
    f = Frame2D.fit(sc.view, sc.size, sc.title)
    px = lambda p: np.array(f.to_px(float(p[0]), float(p[1])))  # noqa: E731
    points = [px(p) for m in sc.of_role("construction") for p in np.atleast_2d(m.points)]
    assert len(points) == 6 and not sc.of_role("leader")
    checked = 0
    for lab in (la for la in sc.layers if isinstance(la, Label)):
        a = px(lab.position)
        if lab.role not in ("label", "ratio") or not any(np.allclose(a, q) for q in points):
            continue
        c, half = a + np.asarray(lab.offset), np.asarray(label_box(lab)) / 2
        own = _box_gap(c, half, a)
        other = min(_box_gap(c, half, q) for q in points if not np.allclose(q, a))
        assert own <= 35 and other >= 1.5 * own, (lab.text, own, other)
        if lab.role == "ratio":
            assert other >= 2.5 * own, (lab.text, own, other)
        checked += 1
    assert checked == 12  # six names, six ratios


def test_5_7_no_empty_band_before_the_note_step():
    """The book's-2/3 note lies inside the polygon's box (under the arch), not in a band of
    its own above P(3,4,5)'s name that the walk's first three frames showed empty; and every
    walk frame has the figure's size (the last title on one line)."""
    from bsviz.app.walk import frame

    sc = content("sederberg-5.7")
    (note,) = [la for la in sc.layers if isinstance(la, Label) and la.role == "note"]
    ys = [p[1] for p in sc.of_role("control_polygon")[0].points]
    assert min(ys) < note.position[1] < max(ys)
    (spec,) = select(["sederberg-5.7"])
    walk = spec.steps()
    sizes = {frame(walk, s).size for s in range(1, walk.count + 1)}
    assert sizes == {sc.size}


def test_5_8_double_knot_is_C1_and_degenerate_piece_is_a_point():
    knots, n, P = main_cubic()
    a, b = scenes("sederberg-5.8")
    double = lesson().DOUBLE_KNOTS
    assert texts(b) == [str(x) for x in control_point_labels(double, n)]
    assert "P(5,5,5)" in texts(b, "knot")  # the junction, at the double knot
    assert texts(b, "note") == ["C¹: 2/3 along the pink edge"]
    (edge,) = b.of_role("c1_edge")  # P(5,5,5) lies 2/3 of the way from P(3,5,5) to P(5,5,6)
    p355, p556 = edge.points
    q = curve(double, n, P)(np.array([5.0]))[0]
    assert np.allclose(q, p355 + 2 / 3 * (p556 - p355), atol=1e-12)
    pieces = cubic_bezier_pieces(double, P)
    degenerate = [q for q in pieces if np.allclose(q, q[0], atol=1e-12)]
    assert len(degenerate) == 1
    c = curve(double, n, P)
    assert np.allclose(c(np.array([5.0]))[0], degenerate[0][0], atol=1e-12)
    e = 1e-7
    d1 = c.derivative_values(np.array([5 - e, 5 + e]), 1)
    d2 = c.derivative_values(np.array([5 - e, 5 + e]), 2)
    assert np.allclose(d1[0], d1[1], atol=1e-5)  # C^1
    assert np.linalg.norm(d2[0] - d2[1]) > 1e-2  # not C^2: C^{n-k} = C^1


def test_5_8_fits_a_1920_px_projector_with_labels_as_large_as_tick_labels():
    """Side by side, the two panels are at most 1920 px wide, so on a projector no text shrinks
    below the scenes' 13-px tick labels (it was 2658 px wide: 14-px labels shown at 10 px)."""
    panels = scenes("sederberg-5.8")
    assert len(panels) * max(sc.size[0] for sc in panels) <= 1920
    for sc in panels:
        sizes = [lay.size for lay in sc.layers if isinstance(lay, Label)]
        assert sizes and min(sizes) >= 13
    a, b = panels  # the junctions inside the domain [3, 6]; its ends have no room at this scale
    assert texts(a, "knot") == ["P(4,4,4)", "P(5,5,5)"] and texts(b, "knot") == ["P(5,5,5)"]


SUBSCRIPT_DIGITS = "₀₁₂₃₄₅₆₇₈₉₋"
SUBSCRIPTS = SUBSCRIPT_DIGITS + "ᵢ₊"  # and Sederberg's Pᵢ₊₁, kᵢ₋₂ (5.25, 5.26)


@pytest.mark.parametrize("figure_id", [i for i in IDS if i != "sederberg-5.11"])
def test_subscripts_as_large_as_tick_labels_on_a_1920_px_projector(figure_id):
    """At most 1920 px wide (shown 1:1), every label at least the 13-px tick size, and a label
    with subscripts at SUBSCRIPT_LABEL, where they are as tall as a tick label's digits
    (test_subscript_label_size_is_measured; 5.14 (b) had 14, 5.21 13, 5.9 and 5.15–5.26 13 to
    20). Every Sederberg figure but the table 5.11."""
    from bsviz.figures.layout import panel_layout
    from bsviz.figures.polar import SUBSCRIPT_LABEL, TICK_SIZE

    panels = scenes(figure_id)
    cols = content(figure_id).cols if isinstance(content(figure_id), Panels) else 1
    width, _h, _corners = panel_layout([sc.size for sc in panels], cols)
    assert width <= 1920
    for sc in panels:
        for lab in (la for la in sc.layers if isinstance(la, Label)):
            assert lab.size >= TICK_SIZE, (figure_id, lab.text)  # ratios too (were 12)
            if any(ch in SUBSCRIPTS for ch in lab.text):
                assert lab.size >= SUBSCRIPT_LABEL, (figure_id, lab.text, lab.size)


@pytest.mark.parametrize("figure_id", IDS)
def test_titles_and_walk_frame_titles_keep_subscripts_as_large_as_tick_digits(figure_id):
    """A figure's or panel's title and every walk frame's title are drawn at TITLE_SIZE (18),
    where DejaVu's subscripts are 0.6 of a digit, 11 px (test_subscript_label_size_is_measured:
    below SUBSCRIPT_LABEL they are shorter than the 13-px tick digits): a title with subscripts
    would need SUBSCRIPT_LABEL, so Sederberg's titles name points and intervals without them
    and leave the subscripted names to the labels and the narration (5.15–5.26 had them)."""
    from bsviz.app.walk import walk_of
    from bsviz.figures.layout import TITLE_SIZE
    from bsviz.figures.polar import SUBSCRIPT_LABEL

    (spec,) = select([figure_id])
    titles = [sc.title for sc in scenes(figure_id) if isinstance(getattr(sc, "title", None), str)]
    if spec.steps is not None:
        w = walk_of(spec)
        titles += [w.heading(s) for s in range(1, w.count + 1)]
    for title in titles:
        if any(ch in SUBSCRIPTS for ch in title):
            assert TITLE_SIZE >= SUBSCRIPT_LABEL, (figure_id, title)


@pytest.mark.render
def test_subscript_label_size_is_measured():
    """At SUBSCRIPT_LABEL the ink of DejaVu Sans's '₀'…'₉' is as tall as that of '0'…'9' at the
    13-px tick size, one below it is not (VTK draws font size s at 2 s pixels, as PyVista asks)."""
    from PIL import ImageFont

    from bsviz.figures.polar import SUBSCRIPT_LABEL, TICK_SIZE
    from bsviz.render.primitives import FONT_FILE

    def heights(chars, size):
        font = ImageFont.truetype(FONT_FILE, 2 * size)
        return [font.getbbox(ch)[3] - font.getbbox(ch)[1] for ch in chars]

    tick = max(heights("0123456789", TICK_SIZE))
    letters = SUBSCRIPT_DIGITS[:-1] + "ᵢ"  # ₋ and ₊ are strokes, not letters
    assert min(heights(letters, SUBSCRIPT_LABEL)) >= tick
    assert min(heights(letters, SUBSCRIPT_LABEL - 2)) < tick


def test_5_9_periodic_is_closed_and_C2():
    L = lesson()
    P, iv = L.periodic_data()
    from bsviz.geometry.intervals import unwrap

    s, Q = unwrap(P, iv)
    # First n control points repeated at the end; the knot intervals repeat with period N, so
    # the first 2n - 2 = 4 intervals equal the last four (the text says "the first n").
    N = len(P)
    assert np.allclose(Q[:3], Q[-3:]) and np.allclose(np.diff(s)[:4], np.diff(s)[-4:])
    assert np.allclose(s[N:] - s[:-N], sum(iv.d))
    c = curve(s, 3, Q)
    a, b = c.domain
    for k in (1, 2):
        ends = c.derivative_values(np.array([a, b]), k)
        assert np.allclose(ends[0], ends[1], atol=1e-9)
    assert np.allclose(c(np.array([a]))[0], c(np.array([b]))[0], atol=1e-12)
    (sc,) = scenes("sederberg-5.9")  # the knot list as the text writes numbers: −1, not -1
    (knots,) = [t for t in texts(sc, "note") if t.startswith("knots ")]
    assert knots.startswith("knots −1,0,1,") and "-" not in knots


def test_5_5_names_t_from_the_walks_first_step():
    (spec,) = select(["sederberg-5.5"])
    walk = spec.steps()
    (k,) = [k for lay, k in zip(walk.scene.layers, walk.step_of, strict=True)
            if isinstance(lay, Label) and lay.role == "note"]  # fmt: skip
    assert k == 0  # step titles replace the figure's "Subdivision at t = 0.4"


def test_5_10_labels_and_end_interpolation():
    (sc,) = scenes("sederberg-5.10")
    assert texts(sc) == ["P(0,0,0)", "P(0,0,1)", "P(0,1,3)", "P(1,3,4)", "P(3,4,4)", "P(4,4,4)"]
    d = load_json("sederberg_end.json")
    P = np.array(d["control_points"], float)
    c = curve(d["knots"], 3, P)
    assert np.allclose(c(np.array([0.0, 4.0])), P[[0, -1]], atol=1e-12)
    tangent = c.derivative_values(np.array([0.0]), 1)[0]
    v = P[1] - P[0]
    assert abs(tangent[0] * v[1] - tangent[1] * v[0]) < 1e-9


def test_5_10_end_bezier_polygons_show_beside_the_red_dashes():
    """The two end Bézier polygons start on the control polygon's end edges (their first two
    points are control points), so they are wide light bands under its dashes: a 2.2-px grey
    line there was hidden by them."""
    (sc,) = scenes("sederberg-5.10")
    P = np.array(load_json("sederberg_end.json")["control_points"], float)
    (control,) = [la for la in sc.layers if la.role == "control_polygon"]
    bands = [la for la in sc.layers if la.role == "bezier_polygon"]
    assert len(bands) == 2
    first, last = (np.asarray(b.points, float) for b in bands)
    assert np.allclose(first[:2], P[:2]) and np.allclose(last[-2:], P[-2:])
    for band in bands:
        assert band.width >= 3 * control.width and band.opacity < 1.0
        where = [k for k, la in enumerate(sc.layers) if la is band or la is control]
        assert sc.layers[where[0]] is band  # drawn first: under the dashes


def test_5_11_table():
    t = content("sederberg-5.11")
    assert isinstance(t, Table)
    assert t.rows[0] == ["knot vector", "[0,0,0,1,3,4,4,4]", "[0,0,0,1,2,3,4,4,4]"]
    before = [r[1] for r in t.rows[1:] if r[1]]
    after = [r[2] for r in t.rows[1:] if r[2]]
    assert before == ["P(0,0,0)", "P(0,0,1)", "P(0,1,3)", "P(1,3,4)", "P(3,4,4)", "P(4,4,4)"]
    assert after == [
        "P(0,0,0)",
        "P(0,0,1)",
        "P(0,1,2)",
        "P(1,2,3)",
        "P(2,3,4)",
        "P(3,4,4)",
        "P(4,4,4)",
    ]
    layout = [(r[1], r[2]) for r in t.rows[3:8]]  # the text's interleaving
    assert layout == [
        ("", "P(0,1,2)"),
        ("P(0,1,3)", ""),
        ("", "P(1,2,3)"),
        ("P(1,3,4)", ""),
        ("", "P(2,3,4)"),
    ]


def test_5_12_curve_unchanged():
    d = load_json("sederberg_end.json")
    P = np.array(d["control_points"], float)
    con = insert_knot_steps(d["knots"], 3, P, d["insert"])
    t = np.linspace(0, 4, 81)
    assert np.allclose(curve(con.knots, 3, con.result)(t), curve(d["knots"], 3, P)(t), atol=1e-12)
    (sc,) = scenes("sederberg-5.12")
    assert {"P(0,1,2)", "P(1,2,3)", "P(2,3,4)"} <= set(texts(sc))


def test_5_13_de_boor_ends_at_the_curve_point():
    knots, n, P = main_cubic()
    t = lesson().DE_BOOR_T
    con = de_boor_steps(knots, n, P, t, symbol="t")
    assert str(con.steps[-1].label) == "P(t,t,t)" and len(con.steps) == 6
    assert np.allclose(con.result, curve(knots, n, P)(np.array([t]))[0], atol=1e-12)
    (sc,) = scenes("sederberg-5.13")
    assert {str(s.label) for s in con.steps} <= set(texts(sc))


def test_5_14_intervals_are_knot_differences():
    d = load_json("sederberg_intervals.json")["open_cubic"]
    iv = knot_intervals(d["knots"], 3)
    diffs = np.diff(d["knots"])
    assert np.allclose(iv.start + iv.d + iv.end, diffs)
    a, b = scenes("sederberg-5.14")
    assert texts(b, "interval") == [f"d{'₀₁₂₃'[i]}={x:g}" for i, x in enumerate(iv.d)] + [
        f"d₋₁={iv.start[0]:g}",
        f"d₄={iv.end[0]:g}",
    ]


def test_5_15_segment_for_d1_lengthens():
    P = np.array(load_json("sederberg_intervals.json")["fig_5_15"]["control_points"], float)

    def length(d1):
        iv = KnotIntervals(3, [1, d1, 1, 1], periodic=True)
        t = np.linspace(1, 1 + d1, 400)  # the segment of d_1 starts at d_0 = 1
        pts = curve_points(P, iv, t)
        return np.linalg.norm(np.diff(pts, axis=0), axis=1).sum()

    assert length(3) > length(1) * 1.2
    (spec,) = select(["sederberg-5.15"])
    assert "(4.68 → 8.27 units)" in spec.caption
    assert (f"{length(1):.2f}", f"{length(3):.2f}") == ("4.68", "8.27")
    a, b = scenes("sederberg-5.15")
    assert texts(a, "note") == ["d₁ segment:\nlength 4.68"]  # two lines, inside the curve
    assert texts(b, "note") == ["d₁ segment:\nlength 8.27"]


def test_5_16_zero_intervals_are_multiple_knots():
    a, b = scenes("sederberg-5.16")
    assert "d₀=0" in texts(a, "interval") and "d₁=0" in texts(b, "interval")
    P = np.array(load_json("sederberg_intervals.json")["fig_5_15"]["control_points"], float)
    iv = KnotIntervals(3, [0, 0, 1, 1], periodic=True)
    assert np.allclose(curve_points(P, iv, [0.0])[0], P[1], atol=1e-12)  # triple knot: C^0
    (knot,) = b.of_role("multiple_knot")
    assert np.allclose(knot.points[0], P[1], atol=1e-12)
    assert texts(b, "note") == ["triple knot: C⁰"]
    double = KnotIntervals(3, [0, 1, 1, 1], periodic=True)
    h = 1e-6
    f = curve_points(P, double, [-h, 0.0, h])
    left, right = (f[1] - f[0]) / h, (f[2] - f[1]) / h
    assert np.allclose(left, right, rtol=1e-3, atol=1e-3)  # C¹ at the double knot, as (a) says
    assert "double knot: C¹" in texts(a, "note")


def test_5_16_notes_one_line_beside_their_knot_with_room():
    """(a)'s and (b)'s notes alike: one line, within 50 px of the multiple knot, 8 px or more
    clear of every line and marker (at P₁ the two-line note sat 6 px from the edges, cramped
    in the tip's corner; one line took a leader in the 11-unit-wide view)."""
    from bsviz.figures.layout import Frame2D, label_box
    from bsviz.figures.placement import scene_obstacles

    for sc in scenes("sederberg-5.16"):
        f = Frame2D.fit(sc.view, sc.size, sc.title)

        def px(q, f=f):
            q = np.asarray(q, float).reshape(-1, 2)
            return np.column_stack(f.to_px(q[:, 0], q[:, 1]))

        (note,) = [la for la in sc.layers if isinstance(la, Label) and la.role == "note"]
        c, half = px(note.position)[0] + np.asarray(note.offset), np.asarray(label_box(note)) / 2
        (knot,) = sc.of_role("multiple_knot")
        gap = np.hypot(*np.maximum(np.abs(px(knot.points[0])[0] - c) - half, 0.0))
        drawn = [la for la in sc.layers if not isinstance(la, Label) and la is not knot]
        obs = scene_obstacles(drawn, px)
        clear = np.hypot(*np.maximum(np.abs(obs[:, :2] - c) - half, 0.0).T) - obs[:, 2]
        assert "\n" not in note.text and gap <= 50 and clear.min() >= 8, (note.text, gap, clear)


def test_5_17_labels_as_sums_of_intervals():
    (sc,) = scenes("sederberg-5.17")
    assert texts(sc)[:2] == ["P₀ = P(−d₃,0,d₀)", "P₁ = P(0,d₀,d₀+d₁)"]  # as the caption says
    assert texts(sc, "interval") == ["d₀", "d₁", "d₂", "d₃"]


def test_5_17_knot_ruler_gives_each_label_three_consecutive_knots():
    """The middle of 5.17 (an empty band before) is the knot ruler the labels come from: each
    Pᵢ's arguments are three consecutive knot values on it, and between two knots the interval
    that separates them."""
    (sc,) = scenes("sederberg-5.17")
    knots = texts(sc, "knot_value")
    assert len(knots) == 6 and knots[1] == "0"
    for i, text in enumerate(texts(sc)):
        args = text.split(" = P(")[1].rstrip(")").split(",")
        assert args == knots[i : i + 3], text
    gaps = texts(sc, "ruler_interval")
    for a, b, d in zip(knots[:-1], knots[1:], gaps, strict=True):
        after = "0" if a == "−" + d else (d if a == "0" else f"{a}+{d}")  # a + d
        assert b == after, (a, d, b)


def test_5_18_interval_split_equals_knot_insertion():
    L = lesson("sederberg-5.14")
    P, iv, j, t = L.fig_5_18_data()
    assert t == Fraction(1, 3)
    newP, newiv = split_interval(P, iv, j, float(t))
    s = iv.knot_vector()
    u = s[iv.offset + j] + float(t) * iv.d[j]
    con = insert_knot_steps(list(s), 3, P, u)
    assert np.allclose(newP, con.result, atol=1e-12)
    x = np.linspace(s[2], s[-3], 60)
    assert np.allclose(curve(newiv.knot_vector(), 3, newP)(x), curve(s, 3, P)(x), atol=1e-12)
    a, b = scenes("sederberg-5.18")
    assert {"A", "B", "C"} <= set(texts(b))
    # each part d₁ that A, B, C divide is named on it, in the walk with its point
    assert texts(b, "interval") == [f"d₁={iv[j]:g}"] * 3
    (spec,) = select(["sederberg-5.18"])
    walk = spec.steps()
    step = [(lay.text, k) for lay, k in zip(walk.scene.layers, walk.step_of, strict=True)
            if isinstance(lay, Label) and lay.role == "interval"]  # fmt: skip
    assert [k for _, k in step] == [1, 2, 3]


def _same_periodic_curve(P, iv, Q, qiv, origin=0.0):
    tau = np.linspace(0, sum(iv.d), 97)
    assert np.allclose(curve_points(P, iv, tau), curve_points(Q, qiv, tau, origin), atol=1e-12)


def test_5_19_halving_quadratic_same_curve():
    d = load_json("sederberg_intervals.json")["fig_5_19"]
    P = np.array(d["control_points"], float)
    iv = KnotIntervals(2, d["intervals"])
    Q, qiv = halve_intervals(P, iv)
    s = iv.knot_vector()
    x = np.linspace(s[1], s[-2], 60)
    origin = iv.d[0] / 2
    assert np.allclose(curve_points(P, iv, x), curve_points(Q, qiv, x, origin), atol=1e-12)


def test_5_20_halving_cubic_same_curve():
    P, iv = lesson("sederberg-5.20").halving_data()
    assert len(P) == 5 and len(set(iv.d)) > 1  # its own pentagon, non-uniform
    Q, qiv = halve_intervals(P, iv)
    _same_periodic_curve(P, iv, Q, qiv)


def test_5_20_each_point_label_nearest_its_own_point():
    """Every P, Q and M label's box is nearer its own point than any other named point of 5.20
    (on the hexagon of 5.9, Q₆'s box was 58 px from Q₆ and 20 px from P₃)."""
    from bsviz.figures.layout import label_box

    (sc,) = scenes("sederberg-5.20")
    to_px, _, _ = pixel_map(sc.view, sc.size, bool(sc.title))
    named = [
        la for la in sc.layers if isinstance(la, Label) and re.fullmatch(r"[PQM][₀-₉]+", la.text)
    ]
    points = {la.text: to_px(la.position) for la in named}
    assert len(points) == 5 + 10 + 5
    for la in named:
        c, half = to_px(la.position) + np.asarray(la.offset), np.asarray(label_box(la)) / 2
        gap = {t: np.hypot(*np.maximum(np.abs(p - c) - half, 0.0)) for t, p in points.items()}
        nearest = min(gap, key=gap.get)
        assert nearest == la.text, (la.text, nearest, gap[la.text], gap[nearest])


def test_5_21_5_22_elevation_same_curve():
    L = lesson("sederberg-5.14")
    d = load_json("sederberg_intervals.json")["fig_5_21"]
    P1 = np.array(d["linear"]["control_points"], float)
    iv1 = KnotIntervals(1, d["linear"]["intervals"])
    E1, e1 = elevate_degree_intervals(P1, iv1)
    x = np.linspace(0, sum(iv1.d), 41)
    assert np.allclose(curve_points(P1, iv1, x), curve_points(E1, e1, x), atol=1e-12)
    P2 = np.array(d["quadratic"]["control_points"], float)
    iv2 = KnotIntervals(2, d["quadratic"]["intervals"], periodic=True)
    E2, e2 = elevate_degree_intervals(P2, iv2)
    assert e2.d[1::2] == (0.0,) * len(iv2.d)  # d_1, 0, d_2, 0, ...
    _same_periodic_curve(P2, iv2, E2, e2)
    P3, iv3 = L.periodic_data()
    E3, e3 = elevate_degree_intervals(P3, iv3)
    _same_periodic_curve(P3, iv3, E3, e3)


def test_5_23_5_24_expanded_form_same_curve():
    P, iv = square_data()
    for parts in ([1, 2], [1, 0, 0, 2]):
        E, e = expand_split_interval(P, iv, 0, parts)
        _same_periodic_curve(P, iv, E, e)
    E, e = expand_split_interval(P, iv, 0, [1, 0, 0, 2])
    c = scenes("sederberg-5.24")[2]
    (pt,) = c.of_role("de_boor_point")
    assert np.min(np.linalg.norm(E - pt.points[0], axis=1)) < 1e-12  # the triple knot's point


def test_5_25_closed_forms_equal_the_bspline():
    knots, P, i = cubic_525()
    Q = cubic_bezier_pieces(knots, P)[i - 1]
    a, b = knots[i + 1], knots[i + 2]
    s = np.linspace(0, 1, 33)
    assert np.allclose(bezier_curve(Q, s), curve(knots, 3, P)(a + s * (b - a)), atol=1e-12)
    assert np.allclose(boehm_steps(knots, 3, P, (a, b)).result, Q, atol=1e-12)
    (sc,) = scenes("sederberg-5.25")
    assert {"Q₀", "Q₁", "Q₂", "Q₃", "Pᵢ₊₁", "Pᵢ₊₂", "to Pᵢ", "to Pᵢ₊₃"} <= set(texts(sc))


def test_5_26_closed_form_insertion_same_curve():
    knots, P, i = cubic_525()
    u = load_json("sederberg_intervals.json")["fig_5_25"]["insert"]
    newk, newP = cubic_insert_knot(knots, P, u)
    x = np.linspace(knots[2], knots[-3], 80)
    assert np.allclose(curve(newk, 3, newP)(x), curve(knots, 3, P)(x), atol=1e-12)
    (sc,) = scenes("sederberg-5.26")
    assert {"A", "B", "C"} <= set(texts(sc))
    pts = {lay.text: lay.position for lay in sc.layers if isinstance(lay, Label)}
    assert np.allclose(pts["A"], newP[i], atol=1e-12)
    assert np.allclose(pts["B"], newP[i + 1], atol=1e-12)
    assert np.allclose(pts["C"], newP[i + 2], atol=1e-12)
    rows = texts(sc, "ratio")  # the ratios 0.85, 0.48, 0.1 from the knots 1, 2, 4, 5, 7, 8
    assert rows[0] == "kᵢ₋₂=1, kᵢ₋₁=2, kᵢ=4, kᵢ₊₁=5, kᵢ₊₂=7, kᵢ₊₃=8"
    assert rows[1].startswith("A (eq. 5.15): (4.4−1)/(5−1) = 0.85 of Pᵢ→Pᵢ₊₁")
    assert rows[2].startswith("B (eq. 5.16): (4.4−2)/(7−2) = 0.48 of Pᵢ₊₁→Pᵢ₊₂")
    assert rows[3].startswith("C (eq. 5.17): (4.4−4)/(8−4) = 0.1 of Pᵢ₊₂→Pᵢ₊₃")
    for name, j, f in (("A", i, 0.85), ("B", i + 1, 0.48), ("C", i + 2, 0.1)):
        assert np.allclose(pts[name], P[j - 1] + f * (P[j] - P[j - 1]), atol=1e-12)
    assert "new knot\nt=4.4" in texts(sc, "knot")


def test_5_13_ratio_lines_keep_clear_of_the_curve():
    """The level lines sit inside the arch 15 px or more from the curve (the widest, level 1,
    was 7.5 px from its centre line: its first and last letters touched the curve)."""
    from bsviz.figures.layout import label_box
    from bsviz.figures.placement import line_obstacles

    (sc,) = scenes("sederberg-5.13")
    to_px, _, _ = pixel_map(sc.view, sc.size, bool(sc.title))
    arch = np.vstack([line_obstacles(to_px(c.points), 0, 1.0)[:, :2] for c in sc.of_role("curve")])
    ratios = [lay for lay in sc.layers if isinstance(lay, Label) and lay.role == "ratio"]
    assert len(ratios) == 3
    for lay in ratios:
        c, half = to_px(lay.position) + np.array(lay.offset), np.array(label_box(lay)) / 2
        dx = np.maximum(np.abs(arch[:, 0] - c[0]) - half[0], 0.0)
        dy = np.maximum(np.abs(arch[:, 1] - c[1]) - half[1], 0.0)
        assert np.hypot(dx, dy).min() >= 15, lay.text


def test_5_13_ratios_at_t_written_with_their_values():
    (sc,) = scenes("sederberg-5.13")
    lines = " ".join(texts(sc, "ratio"))
    for part in ("(t−2)/3 = 5/6", "(t−3)/3 = 1/2", "(t−4)/3 = 1/6", "(t−3)/2 = 3/4", "t−4 = 1/2"):
        assert part in lines, part


def test_5_21_5_22_elevated_intervals_keep_their_names():
    a, b, c, d = scenes("sederberg-5.21")
    assert texts(a, "interval") == ["d₀=1", "d₁=2", "d₂=1"]
    assert texts(b, "interval") == ["0", "d₀=1", "0", "d₁=2", "0", "d₂=1", "0"]
    assert texts(c, "interval") == ["d₀=1", "d₁=2", "d₂=1", "d₃=1", "d₄=2"]
    assert texts(d, "interval") == ["d₀=1", "0", "d₁=2", "0", "d₂=1", "0", "d₃=1", "0", "d₄=2", "0"]
    _, e = scenes("sederberg-5.22")
    assert texts(e, "interval")[:4] == ["0", "d₀=1", "0", "d₁=2"]


def test_5_25_knots_and_ratios_written_match_the_points():
    knots, P, i = cubic_525()
    (sc,) = scenes("sederberg-5.25")
    rows = texts(sc, "ratio")
    assert rows[0] == "kᵢ₋₂=1, kᵢ₋₁=2, kᵢ=4, kᵢ₊₁=5, kᵢ₊₂=7, kᵢ₊₃=8"
    assert [float(k) for k in knots[1:7]] == [1, 2, 4, 5, 7, 8]
    Q = cubic_bezier_pieces(knots, P)[i - 1]
    pts = {lay.text: np.asarray(lay.position) for lay in sc.layers if isinstance(lay, Label)}
    Pi1, Pi2 = P[i], P[i + 1]  # P_{i+1}, P_{i+2}
    assert "Q₁: (4−2)/(7−2) = 2/5 of Pᵢ₊₁→Pᵢ₊₂" in rows
    assert "Q₂: (5−2)/(7−2) = 3/5 of Pᵢ₊₁→Pᵢ₊₂" in rows
    assert np.allclose(pts["Q₁"], Pi1 + 0.4 * (Pi2 - Pi1)) and np.allclose(pts["Q₁"], Q[1])
    assert np.allclose(pts["Q₂"], Pi1 + 0.6 * (Pi2 - Pi1)) and np.allclose(pts["Q₂"], Q[2])
    aux = pts["P(2,4,4)"]
    assert np.allclose(aux, P[i - 1] + 0.75 * (P[i] - P[i - 1]))
    assert np.allclose(pts["Q₀"], aux + 2 / 3 * (Q[1] - aux)) and np.allclose(pts["Q₀"], Q[0])
    assert any(r.startswith("Q₀: (4−2)/(5−2) = 2/3") for r in rows)
    assert any(r.startswith("Q₃: (5−4)/(7−4) = 1/3") for r in rows)


def test_5_7_5_9_departures_from_the_text_are_written_on_the_figures():
    (sc7,) = scenes("sederberg-5.7")
    assert texts(sc7, "note") == ["P(4,4,5): 1/3 of the way\n(the book prints 2/3)"]
    knots, n, P = main_cubic()
    con = boehm_steps(knots, n, P, (3, 4))
    (st,) = [s for s in con.steps if str(s.label) == "P(4,4,5)"]
    assert st.ratio == Fraction(1, 3)
    # in the walk the note comes with P(4,4,5), not two steps later with P(4,4,4)
    (spec,) = select(["sederberg-5.7"])
    walk = spec.steps()
    step = {lay.text: k for lay, k in zip(walk.scene.layers, walk.step_of, strict=True)
            if isinstance(lay, Label)}  # fmt: skip
    assert step["P(4,4,5): 1/3 of the way\n(the book prints 2/3)"] == step["P(4,4,5)"] == 4
    # 5.6's walk is the first step only (the piece, P(3,3,4), P(3,4,4)): the pink Bézier
    # polygon is 5.7's to announce, in a step of its own, not drawn unannounced with P(4,4,4)
    (spec6,) = select(["sederberg-5.6"])
    walk6 = spec6.steps()
    assert walk6.narration[1:] == walk.narration[:2]
    assert walk.narration[-1].startswith("The Bézier polygon over [3,4]")
    assert not [lay for lay in walk6.scene.layers if getattr(lay, "role", None) == "bezier_polygon"]
    (sc9,) = scenes("sederberg-5.9")
    assert sc9.title == "Periodic B-spline: first four intervals = last four"
    d = lesson().periodic_data()[1].d
    assert len(d) >= 4 and texts(sc9, "interval") == [
        f"d{chr(0x2080 + i)}={x:g}" for i, x in enumerate(d)
    ]


def test_5_11_5_12_new_points_in_the_result_colour_and_knot_marked():
    from bsviz.figures.style import RESULT

    t = content("sederberg-5.11")
    assert "Figure" not in t.title and "knot 2" in t.title
    assert set(t.highlight.values()) == {RESULT, "red"}
    (sc,) = scenes("sederberg-5.12")
    (poly,) = sc.of_role("new_polygon")
    assert poly.color == RESULT
    assert "new knot t=2" in texts(sc, "knot")
    assert {"t=0", "t=1", "t=3", "t=4"} <= set(texts(sc, "knot"))
    from bsviz.app.walk import walk_of

    walk = walk_of(select(["sederberg-5.12"])[0])  # the new polygon is the walk's last step
    k = next(j for j, lay in enumerate(walk.scene.layers) if lay.role == "new_polygon")
    assert walk.step_of[k] == walk.count == len(walk.narration)


def test_5_23_5_24_split_names_new_points_and_de_boor_levels():
    a, b, c = scenes("sederberg-5.23")
    assert texts(c, "interval") == ["1", "2", "d₁=1", "d₂=1", "d₃=1"]
    assert {"A", "B", "C"} <= set(texts(c))
    (new,) = c.of_role("new_points")
    assert len(new.points) == 3  # one knot inserted: two points replaced by three
    assert "new knot:\nC∞ there" in texts(b, "knot")
    (knot,) = b.of_role("new_knot")
    P, iv = square_data()
    assert np.allclose(knot.points[0], curve_points(P, iv, [1.0])[0], atol=1e-12)
    a, b, c, m = scenes("sederberg-5.24")
    # the zeros in the magnified view, the 2 above its edge, then the placer's
    assert texts(m, "interval") == ["0", "0"]
    assert texts(c, "interval") == ["2", "1", "d₁=1", "d₂=1", "d₃=1"]
    (pt,) = c.of_role("de_boor_point")
    level1, level2 = c.of_role("construction")
    assert len(level1.points) == 3 and len(level2.points) == 2
    mid = level2.points[0] + (level2.points[1] - level2.points[0]) * np.linalg.norm(
        pt.points[0] - level2.points[0]
    ) / np.linalg.norm(level2.points[1] - level2.points[0])
    assert np.allclose(mid, pt.points[0], atol=1e-9)  # P(t,t,t) lies on the level-2 segment


@pytest.mark.parametrize("figure_id", ["sederberg-5.23", "sederberg-5.24"])
def test_5_23_5_24_panels_draw_the_square_on_one_pixel_row(figure_id):
    """The three panels share one scale and one data height, so the square's corners fall on
    the same pixel rows in (a), (b), (c) (cropped alone, 5.24 (c) was 34 px shorter and sat
    high in its row, its top at the row's top); 5.24's (c) is in the row under (a), (b)."""
    from bsviz.figures.layout import Frame2D

    P, _iv = square_data()
    rows = []
    for sc in scenes(figure_id)[: 3 if figure_id == "sederberg-5.23" else 2]:
        f = Frame2D.fit(sc.view, sc.size, sc.title)
        rows.append([f.to_px(*p)[1] for p in P])
        assert sc.size[1] == scenes(figure_id)[0].size[1]
    assert np.allclose(rows, rows[0], atol=1.0)


def _crosses(a, b, c, d) -> bool:
    """Whether the segments ab and cd cross."""

    def side(p, q, r):
        return np.sign((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]))

    return side(a, b, c) != side(a, b, d) and side(c, d, a) != side(c, d, b)


def test_5_24_no_construction_line_between_p_ttt_and_its_label():
    """P(t,t,t)'s label sits on its point's side of the level-1 and level-2 lines (it was up
    and left, across the green line from its point), in the magnified view that names it."""
    from bsviz.figures.layout import Frame2D

    c = scenes("sederberg-5.24")[3]  # the magnified view of (c)'s grey box
    f = Frame2D.fit(c.view, c.size, c.title)
    (lab,) = [la for la in c.layers if isinstance(la, Label) and la.text == "P(t,t,t)"]
    a = np.array(f.to_px(*lab.position[:2]))
    centre = a + np.asarray(lab.offset)
    lines = [la for la in c.layers if la.role == "magnified_construction_line"]
    assert len(lines) == 3
    for line in lines:
        p, q = (np.array(f.to_px(*x[:2])) for x in line.points[[0, -1]])
        u = (q - p) / np.linalg.norm(q - p)
        if abs(u[0] * (a - p)[1] - u[1] * (a - p)[0]) < 3.0:
            continue  # the level-2 line the point lies on
        assert not _crosses(a, centre, p, q)
    assert centre[1] < a[1] and np.linalg.norm(centre - a) < 80  # below it, near


def test_5_26_top_cluster_has_room():
    """1800 px wide (was 1400) and the new knot's note under the curve: around the top, the
    label boxes of A, B, C, P_{i+1}, P_{i+2}, the knots and the note keep 6 px apart."""
    from bsviz.figures.layout import Frame2D, label_box

    (sc,) = scenes("sederberg-5.26")
    assert sc.size[0] <= 1920
    f = Frame2D.fit(sc.view, sc.size, sc.title)
    labels = [la for la in sc.layers if isinstance(la, Label) and la.role != "ratio"]
    boxes = []
    for la in labels:
        c = np.array(f.to_px(*la.position[:2])) + np.asarray(la.offset)
        boxes.append((la.text, c, np.asarray(label_box(la)) / 2))
    for k, (t1, c1, h1) in enumerate(boxes):
        for t2, c2, h2 in boxes[k + 1 :]:
            assert np.any(np.abs(c1 - c2) >= h1 + h2 + 6), (t1, t2)
    (note,) = [b for b in boxes if b[0].startswith("new knot")]
    (knot,) = sc.of_role("new_knot")
    assert note[1][1] < f.to_px(*knot.points[0][:2])[1]  # under its point


def test_5_18_5_19_intervals_and_new_knots_shown():
    from bsviz.figures.style import RESULT

    a, b = scenes("sederberg-5.18")
    shown = set(texts(a, "interval"))
    assert shown == {"d₋₁=1", "d₀=2", "d₁=3", "d₂=2", "d₃=1"}  # the caption's 1/3 of d₁ = 3
    (poly,) = b.of_role("new_polygon")
    assert poly.color == RESULT
    d = load_json("sederberg_intervals.json")["fig_5_18"]
    P = np.array(d["control_points"], float)
    iv = KnotIntervals(3, d["intervals"], d["start"], d["end"])
    newP, newiv = split_interval(P, iv, 1, 1 / 3)
    (knot,) = b.of_role("new_knot")
    assert np.allclose(knot.points[0], curve_points(P, iv, [3.0])[0], atol=1e-12)
    assert np.isclose(newiv.knot_vector(), 3.0).sum() == 1 + np.isclose(iv.knot_vector(), 3.0).sum()
    (sc,) = scenes("sederberg-5.19")
    d = load_json("sederberg_intervals.json")["fig_5_19"]
    P, iv = np.array(d["control_points"], float), KnotIntervals(2, d["intervals"])
    _, e = halve_intervals(P, iv)
    (note,) = texts(sc, "note")
    assert note.endswith(", ".join(f"{x:g}" for x in e.d))
    assert [x * 2 for x in e.d] == [1, 2, 2, 1, 1, 3, 3, 1]  # every interval halved
    (poly,) = sc.of_role("new_polygon")
    assert poly.color == RESULT


def test_5_19_note_inside_the_box_of_the_rest():
    """5.19's note on the new knots and intervals (its last walk step) lies inside the box of
    everything else drawn, under the arch, its list of intervals whole on one line: below the
    polygon it took an 80-px band that the walk's frames 1–8 showed empty."""
    from bsviz.figures.layout import Frame2D, label_box

    (sc,) = scenes("sederberg-5.19")
    f = Frame2D.fit(sc.view, sc.size, sc.title)
    boxes, note = [], None
    for la in sc.layers:
        if isinstance(la, Label):
            c = np.array(f.to_px(*la.position[:2])) + np.asarray(la.offset)
            half = np.asarray(label_box(la)) / 2
            box = np.concatenate([c - half, c + half])
            if la.role == "note":
                note = box
                assert la.text.split("\n")[-1].startswith("0.5, 1, 1,")
                continue
        elif len(getattr(la, "points", ())):
            P = np.asarray(la.points, float)[:, :2]
            P = np.column_stack(f.to_px(P[:, 0], P[:, 1]))
            box = np.concatenate([P.min(axis=0), P.max(axis=0)])
        else:
            continue
        boxes.append(box)
    B = np.array(boxes)
    assert note is not None
    assert (note[:2] >= B[:, :2].min(axis=0)).all() and (note[2:] <= B[:, 2:].max(axis=0)).all()


def test_5_4_ruler_values_on_one_side_polar_labels_on_the_other():
    (sc,) = scenes("sederberg-5.4")
    ticks = [lay for lay in sc.layers if isinstance(lay, Label) and lay.role == "tick_label"]
    polar = [lay for lay in sc.layers if isinstance(lay, Label) and lay.text.startswith("P(0,")]
    polar = [lay for lay in polar if lay.text not in ("P(0,0,1)", "P(0,1,1)", "P(0,0,0)")]
    assert [lay.text for lay in ticks] == ["t=0", "t=1/4", "t=1/2", "t=3/4", "t=1"]
    assert len(polar) == 3
    up = {np.sign(lay.offset[1]) for lay in ticks}
    down = {np.sign(lay.offset[1]) for lay in polar}
    assert len(up) == 1 and len(down) == 1 and up != down


def test_5_22_edge_and_vertex_points_told_apart():
    _, b = scenes("sederberg-5.22")
    P, iv = lesson("sederberg-5.14").periodic_data()
    Q, e = elevate_degree_intervals(P, iv)
    (vertex,) = b.of_role("vertex_points")
    (edge,) = b.of_role("edge_points")
    assert np.allclose(vertex.points, Q[0::2]) and all(x == 0 for x in e.d[0::2])
    assert np.allclose(edge.points, Q[1::2]) and list(e.d[1::2]) == list(iv.d)


def test_captions_state_the_figures_numbers():
    cap = {s.id: s.caption for s in select(["sederberg-*"])}
    assert lesson().DOUBLE_KNOTS == [1, 2, 3, 5, 5, 6, 7, 8]  # knot 4 moved onto 5
    assert "4 moves onto 5 ([1,2,3,5,5,6,7,8]" in cap["sederberg-5.8"]
    P, iv = lesson().periodic_data()
    n = iv.degree
    assert "first four knot intervals equal the last four (2n − 2 = 4" in cap["sederberg-5.9"]
    assert 2 * n - 2 == 4
    k = iv.knot_vector()
    assert np.allclose(np.diff(k)[:4], np.diff(k)[-4:])  # the condition the caption states
    L = lesson("sederberg-5.14")
    Ps, ivs = square_data()
    assert ivs.d[0] == 3 and "interval 3 is written as 1, 2" in cap["sederberg-5.23"]
    assert L.intervals_data("fig_5_24")["parts"] == [1, 0, 0, 2]
    assert "1, 0, 0, 2 inserts a triple knot" in cap["sederberg-5.24"]
    assert "(1/3 of the way, where the book prints 2/3)" in cap["sederberg-5.7"]


@pytest.mark.parametrize("figure_id", [f"sederberg-5.{n}" for n in range(1, 27) if n != 11])
def test_labels_sit_next_to_their_points_without_leaders(figure_id):
    """A label the placer had to put more than 40 px from its point gets a leader line: no
    Sederberg figure has one."""
    leaders = [
        layer
        for scene in scenes(figure_id)
        for layer in scene.layers
        if getattr(layer, "role", None) == "leader"
    ]
    assert not leaders, figure_id


def test_5_13_walk_frame_titles_fit_one_line():
    """Each de Boor frame is titled by its step without the point's coordinates (the narration
    keeps them): one line, where the whole sentence took two and left '(7.17, 10.00)' alone."""
    from bsviz.app.walk import frame, walk_of

    (spec,) = select(["sederberg-5.13"])
    w = walk_of(spec)
    for s in range(1, w.count + 1):
        assert "\n" not in frame(w, s).title, w.heading(s)
    assert "(7.17, 10.00)" in w.narration[0] and "C(9/2)" in w.heading(w.count)


@pytest.mark.parametrize("figure_id", ["sederberg-5.5", "sederberg-5.13"])
def test_p_ttt_is_drawn_in_the_result_colour(figure_id):
    """P(t,t,t), the construction's result (the curve point), has its marker and label in the
    result colour, as cao-1/2 and hovey-2.4 draw theirs (it was its level's orange), in the
    figure and in its walk; the other new points keep their level colours."""
    from bsviz.figures.description import Markers
    from bsviz.figures.style import LEVEL_COLORS, RESULT

    (spec,) = select([figure_id])
    for sc in (content(figure_id), spec.steps().scene):
        (lab,) = [la for la in sc.layers if isinstance(la, Label) and la.text == "P(t,t,t)"]
        assert lab.color == RESULT
        here = [
            m
            for m in sc.layers
            if isinstance(m, Markers)
            and len(m.points) == 1
            and np.allclose(m.points[0][:2], lab.position[:2], atol=1e-9)
        ]
        assert here and all(m.color == RESULT for m in here)
        others = [  # the level-2 points: P(0,t,t), P(t,t,1) or P(4,t,t), P(t,t,5)
            la for la in sc.layers if isinstance(la, Label) and la.text.count("t") == 2
        ]
        assert len(others) == 2 and all(la.color == LEVEL_COLORS[2] for la in others)


def test_5_24_p_ttt_in_the_result_colour_as_the_triple_knot():
    """5.24 (c)'s P(t,t,t), the de Boor curve point, is drawn (marker and label) in the result
    colour of (b)'s triple knot t, the same point (it was level 3's orange)."""
    from bsviz.figures.style import RESULT

    _a, b, c, m = scenes("sederberg-5.24")
    (knot,) = [la for la in b.layers if isinstance(la, Label) and la.role == "knot"]
    (lab,) = [la for la in m.layers if isinstance(la, Label) and la.text == "P(t,t,t)"]
    assert knot.color == lab.color == RESULT
    assert [m.color for m in c.of_role("de_boor_point")] == [RESULT]


def test_5_22_key_clear_of_the_curve_and_polygon():
    """Both lines of 5.22 (b)'s key ("green: edge points …", "purple: vertex points …") keep
    15 px from the curve and the control polygon, their boxes widened 4 % as measured text is
    (the placer had pushed them to 7 and 11 px, and the walk's step 2 showed the curve crossing
    the green line's end)."""
    from bsviz.figures.layout import label_box
    from bsviz.figures.placement import line_obstacles

    _a, sc = scenes("sederberg-5.22")
    to_px, _, _ = pixel_map(sc.view, sc.size, bool(sc.title))
    lines = [lay for lay in sc.layers if lay.role in ("curve", "control_polygon")]
    obs = np.vstack([line_obstacles(to_px(lay.points), 0, 1.0)[:, :2] for lay in lines])
    notes = [lay for lay in sc.layers if isinstance(lay, Label) and lay.role == "note"]
    assert [n.text.split(":")[0] for n in notes] == ["green", "purple"] and len(lines) == 2
    for lay in notes:
        c = to_px(lay.position) + np.array(lay.offset)
        half = np.array(label_box(lay)) / 2 * (1.04, 1.0)
        dx = np.maximum(np.abs(obs[:, 0] - c[0]) - half[0], 0.0)
        dy = np.maximum(np.abs(obs[:, 1] - c[1]) - half[1], 0.0)
        assert np.hypot(dx, dy).min() >= 15, lay.text
