"""Figure 5.24 (c)'s triple knot corner magnified in a panel of its own beside (c) (Sederberg
§5.13): the de Boor construction it shows is named there, each label beside its own point and
outside the curve, and the page has no empty band."""

import numpy as np

from bsviz.app.lessons import select
from bsviz.figures.description import Label, Markers, Scene


def panels() -> list[Scene]:
    """The panels of sederberg-5.24: (a), (b), (c) and the magnified view of (c)'s grey box."""
    (spec,) = select(["sederberg-5.24"])
    return spec.make().scenes


def _frame(sc: Scene):
    from bsviz.figures.layout import Frame2D

    return Frame2D.fit(sc.view, sc.size, sc.title)


def _to_data(f):
    def to_data(q):
        u, v = f.to_px(0.0, 0.0), f.to_px(1.0, 1.0)  # the frame is affine, y up or down
        return (np.asarray(q) - u) / (np.asarray(v) - u)

    return to_data


def _inside(q, polygon) -> bool:
    """Whether ``q`` lies inside the closed ``polygon`` (ray casting)."""
    x, y = q
    P, Q = polygon, np.roll(polygon, -1, axis=0)
    up = (P[:, 1] > y) != (Q[:, 1] > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xs = P[:, 0] + (y - P[:, 1]) * (Q[:, 0] - P[:, 0]) / (Q[:, 1] - P[:, 1])
    return bool(np.count_nonzero(up & (x < xs)) % 2)


def _box_points(f, lab):
    """A grid of points of ``lab``'s drawn box (data units of the pixel frame ``f``)."""
    from bsviz.figures.layout import label_box

    c = np.array(f.to_px(*lab.position[:2])) + np.asarray(lab.offset)
    w, h = label_box(lab)
    to_data = _to_data(f)
    return [to_data(c + (dx * w / 2, dy * h / 2)) for dx in (-1, 0, 1) for dy in (-1, 0, 1)]


def test_5_24_magnified_panel_frames_c_s_grey_box_at_least_3x_beside_c_no_empty_band():
    """(c) frames a grey box whose magnified view is the fourth panel, beside (c) under (b):
    the same box in data units, drawn at least 3× (c)'s scale; (a), (b) in the first row,
    (c) and the view in the second, so no row has an empty band under a shorter panel (the
    inset under (c) left 265 px under (a) and (b)); the page fits a 1920-px projector."""
    from bsviz.figures.layout import panel_layout

    a, b, c, m = panels()
    (region,) = c.of_role("magnified_region")
    (target,) = m.of_role("magnifier")
    assert np.allclose(region.points, target.points)
    assert _frame(c).scale / _frame(m).scale >= 3.0
    width, height, _corners = panel_layout([s.size for s in (a, b, c, m)], 2)
    assert width <= 1920
    for row in ((a, b), (c, m)):
        heights = [s.size[1] for s in row]
        assert max(heights) - min(heights) <= 0.1 * max(heights), heights


def test_5_24_triple_knot_corner_magnified_labels_beside_their_points_outside_the_curve():
    """In the magnified view P(t,t,t)'s label keeps within 20 px of its point (it was 48 px
    off, across the curve) and nearer it than any other point, and no interval label lies
    inside the curve, in (c) or in the magnified view (the 0, 0 and 2 sat inside it round
    P(t,t,t)); the two zeros are named in the magnified view."""
    from bsviz.figures.layout import label_box

    _a, _b, c, m = panels()
    f = _frame(m)
    (curve,) = c.of_role("curve")
    (pt,) = c.of_role("de_boor_point")
    (lab,) = [la for la in m.layers if isinstance(la, Label) and la.text == "P(t,t,t)"]
    assert np.allclose(lab.position, pt.points[0], atol=1e-9)
    a = np.array(f.to_px(*lab.position[:2]))
    centre = a + np.asarray(lab.offset)
    half = np.asarray(label_box(lab)) / 2

    def gap(q):
        return np.hypot(*np.maximum(np.abs(np.asarray(q) - centre) - half, 0.0))

    assert gap(a) <= 20
    others = [
        np.array(f.to_px(*q[:2]))
        for layer in m.layers
        if isinstance(layer, Markers)
        for q in layer.points
        if np.linalg.norm(np.asarray(q[:2]) - lab.position) > 1e-9
    ]
    assert len(others) >= 3 and all(gap(q) > gap(a) for q in others)
    for sc in (c, m):
        for la in (la for la in sc.layers if isinstance(la, Label) and la.role == "interval"):
            for q in _box_points(_frame(sc), la):
                assert not _inside(q, curve.points[:, :2]), la.text
    zeros = [la.text for la in m.layers if isinstance(la, Label) and la.role == "interval"]
    assert zeros == ["0", "0"]


def test_5_24_each_top_interval_nearest_its_own_edge():
    """The expanded top edges carry 1, 0, 0, 2 (the text's split of the interval 3): each of
    these labels is nearer its own edge than any other, in the panel that draws it (the zeros
    in the magnified one), and the two zeros name the two different zero edges."""
    from bsviz.figures.interval_sketches import square_data
    from bsviz.figures.layout import label_box
    from bsviz.geometry.intervals import expand_split_interval

    P, iv = square_data()
    E, e = expand_split_interval(P, iv, 0, [1, 0, 0, 2])
    assert list(e.d[:4]) == [1, 0, 0, 2]
    _a, _b, c, m = panels()
    s = np.linspace(0.0, 1.0, 201)[:, None]
    nearest = []
    for sc in (c, m):
        f = _frame(sc)
        for la in sc.layers:
            if not (isinstance(la, Label) and la.role == "interval" and la.text in "012"):
                continue
            centre = np.array(f.to_px(*la.position[:2])) + np.asarray(la.offset)
            half = np.asarray(label_box(la)) / 2
            gaps = []
            for k in range(4):
                a, b = (np.array(f.to_px(*E[i][:2])) for i in (k, k + 1))
                along = a + s * (b - a)
                gaps.append(np.hypot(*np.maximum(np.abs(along - centre) - half, 0.0).T).min())
            k = int(np.argmin(gaps))
            assert e.d[k] == float(la.text), (la.text, gaps)
            nearest.append(k)
    assert sorted(nearest) == [0, 1, 2, 3]
