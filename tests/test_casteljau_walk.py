"""The de Casteljau walk of Cao's FIG. 2 (degree 9): the magnifier that makes the last levels
legible (bsviz/figures/walks/casteljau.py)."""

import numpy as np

from bsviz.app.lessons import select
from bsviz.app.walk import walk_of
from bsviz.figures import i18n
from bsviz.figures.description import Label, Markers
from bsviz.figures.polar import clip_polyline
from bsviz.figures.recipe import load_json
from bsviz.figures.walks.casteljau import MAGNIFY, TARGET


def frames():
    (spec,) = select(["cao-2"])
    with i18n.choose("en"):
        return walk_of(spec)


def test_clip_keeps_only_what_lies_in_the_rectangle():
    pieces = clip_polyline(np.array([[-1.0, 0.5], [2.0, 0.5], [2.0, 2.0]]), np.zeros(2), np.ones(2))
    assert len(pieces) == 1 and np.allclose(pieces[0], [[0, 0.5], [1, 0.5]])
    assert clip_polyline(np.array([[2.0, 2.0], [3.0, 3.0]]), np.zeros(2), np.ones(2)) == []


def test_the_last_levels_are_named_in_the_magnifier_at_2_5_times_their_distance():
    walk = frames()
    s8, s9 = walk.frames[7], walk.frames[8]
    names = {lab.text: lab for lab in s8.of_role("magnified_label")}
    assert set(names) >= {"P₀⁸", "P₁⁸"}  # both points of level 8, named where they are legible
    # de Casteljau by hand at t = 2/5 on the data: P₀⁸, P₁⁸ and S(2/5) = P₀⁹
    level = np.asarray(load_json("cao_polygon10.json")["control_points"], float)
    for _ in range(8):
        level = 0.6 * level[:-1] + 0.4 * level[1:]
    S = 0.6 * level[0] + 0.4 * level[1]
    shown = [m.points for m in s8.of_role("magnified_construction") if isinstance(m, Markers)]
    expected = TARGET + MAGNIFY * (level - S)  # 2.5 times as far from S, around TARGET
    assert any(p.shape == (2, 2) and np.allclose(p, expected) for p in shown)
    (point,) = s9.of_role("magnified_curve_point")
    assert np.allclose(point.points, [TARGET]) and point.size > 18  # S(2/5), centred, enlarged
    (curve_point,) = s9.of_role("curve_point")
    assert np.allclose(curve_point.points, [S])
    assert "magnified" in walk.narration[8] and "P₀⁸ to P₁⁸" in walk.narration[8]
    (caption,) = [
        lab for lab in s9.layers if isinstance(lab, Label) and lab.role.startswith("magnifier")
    ]
    assert caption.text == "magnified ×2.5"


def _boxes(frame):
    """Each label of ``frame`` as (label, centre px, half size px), and the frame's pixel map."""
    from bsviz.figures.layout import Frame2D, label_box

    fr = Frame2D.fit(frame.view, frame.size, frame.title)
    out = []
    for lab in frame.layers:
        if isinstance(lab, Label):
            a = np.array(fr.to_px(float(lab.position[0]), float(lab.position[1])))
            out.append((lab, a + np.asarray(lab.offset, float), np.asarray(label_box(lab)) / 2))
    return out, fr


def _gap(c, half, points) -> float:
    """Pixels between a box (centre, half size) and the nearest of ``points`` (k, 2)."""
    d = np.maximum(np.abs(points - c) - half, 0.0)
    return float(np.hypot(d[:, 0], d[:, 1]).min())


def test_level_names_are_one_per_frame_clear_of_the_magnified_region_and_leaderless():
    """Every frame names only its new level's P₀ˢ (the previous level's name sat beside it on
    a leader across the curve at steps 5–7), REGION_CLEAR px off the grey frame of the
    magnified region; P₀⁸, inside the region, is named in the magnifier only; no name in the
    frame or the magnifier takes a leader; the polygon's names keep one place through the walk."""
    from bsviz.figures.walks.casteljau import REGION_CLEAR

    walk = frames()
    places = None
    for s, frame in enumerate(walk.frames, start=1):
        boxes, fr = _boxes(frame)
        (region,) = frame.of_role("magnified_region")
        corners = np.vstack([region.points, region.points[:1]])
        edge = np.vstack([a + (b - a) * np.linspace(0, 1, 200)[:, None]
                          for a, b in zip(corners[:-1], corners[1:], strict=True)])  # fmt: skip
        edge_px = np.column_stack(fr.to_px(edge[:, 0], edge[:, 1]))
        names = [(lab, c, h) for lab, c, h in boxes if lab.role == "label"]
        levels = [(lab, c, h) for lab, c, h in names
                  if any(ch in lab.text for ch in "¹²³⁴⁵⁶⁷⁸⁹")]  # fmt: skip
        expected = [] if s == 8 else ["P₁³" if s == 3 else "P₀" + "¹²³⁴⁵⁶⁷⁸⁹"[s - 1]]
        assert [lab.text for lab, _c, _h in levels] == expected, s
        for lab, c, h in levels:
            assert _gap(c, h, edge_px) >= REGION_CLEAR + region.width / 2, (s, lab.text)
        assert frame.of_role("leader") == [], s
        loupe = {lab.text for lab in frame.of_role("magnified_label")}
        assert s != 8 or {"P₀⁸", "P₁⁸"} <= loupe
        level_texts = {lab.text for lab, _c, _h in levels}
        # offsets from their points, in pixels (the scale is the same in every frame)
        polygon = {lab.text: tuple(np.round(lab.offset, 6)) for lab, _c, _h in names
                   if lab.text not in level_texts}  # fmt: skip
        assert places is None or polygon == places, s
        places = polygon


def test_each_level_name_lies_on_its_points_side_of_the_curve():
    """P₀³'s name sat across the curve (the level before runs through P₀³ and the edges P₀P₁,
    P₁P₂ close the wedge above it: no clean spot within a leader's reach), where it read as the
    curve's; step 3 names P₁³ instead, above its point, and says so in its title and narration.
    Every other step names P₀ˢ, on its point's side (S(2/5), on the curve, has no side)."""
    from bsviz.figures.polar import bezier_samples
    from bsviz.figures.walks.casteljau import curve_side

    walk = frames()
    curve = bezier_samples(np.asarray(load_json("cao_polygon10.json")["control_points"], float))
    for s, frame in enumerate(walk.frames, start=1):
        for lab in frame.of_role("label"):
            if lab.text[-1] in "¹²³⁴⁵⁶⁷⁸":
                side = curve_side(curve, lab.position)
                assert float(np.dot(lab.offset, side)) > 0, (s, lab.text, lab.offset, side)
    assert "P₁³ = " in walk.narration[2] and "P₁³ = " in walk.heading(3)
    assert "P₀⁴ = " in walk.narration[3]
