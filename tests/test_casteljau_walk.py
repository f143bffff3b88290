"""The de Casteljau walk of Cao's FIG. 2 (degree 9): the magnifier that makes the last levels
legible (bsviz/figures/walks/casteljau.py)."""

import numpy as np

from bsviz.app.lessons import select
from bsviz.app.walk import walk_of
from bsviz.figures import i18n
from bsviz.figures.description import Label, Markers
from bsviz.figures.recipe import load_json
from bsviz.figures.walks.casteljau import MAGNIFY, TARGET, clip_polyline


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
