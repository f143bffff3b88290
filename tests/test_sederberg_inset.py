"""Figure 5.24 (c)'s magnified view of the triple knot (Sederberg §5.13): the de Boor
construction it shows is named there, each label beside its own point and outside the curve."""

import numpy as np

from bsviz.app.lessons import select
from bsviz.figures.description import Label, Markers, Scene


def panel_c() -> Scene:
    """Panel (c), the expanded form, of sederberg-5.24."""
    (spec,) = select(["sederberg-5.24"])
    return spec.make().scenes[2]


def _magnifier_map(sc: Scene):
    """The map from a point of the magnified view of ``sc`` back to the box it magnifies, read
    off the two grey frames (not from the code that drew them), the magnification and the
    magnified view's corners; without a magnified view, the identity, 1 and an empty box."""
    if not sc.of_role("magnifier"):
        return (lambda q: np.asarray(q, float)), 1.0, (np.full(2, np.inf), np.full(2, -np.inf))
    (region,) = sc.of_role("magnified_region")
    (target,) = sc.of_role("magnifier")
    lo, hi = region.points.min(axis=0), region.points.max(axis=0)
    tlo, thi = target.points.min(axis=0), target.points.max(axis=0)
    m = (thi - tlo) / (hi - lo)
    assert np.allclose(m[0], m[1])  # one magnification in x and y
    return (lambda q: lo + (np.asarray(q, float) - tlo) / m), float(m[0]), (tlo, thi)


def _inside(q, polygon) -> bool:
    """Whether ``q`` lies inside the closed ``polygon`` (ray casting)."""
    x, y = q
    P, Q = polygon, np.roll(polygon, -1, axis=0)
    up = (P[:, 1] > y) != (Q[:, 1] > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xs = P[:, 0] + (y - P[:, 1]) * (Q[:, 0] - P[:, 0]) / (Q[:, 1] - P[:, 1])
    return bool(np.count_nonzero(up & (x < xs)) % 2)


def _box_points(f, lab, to_data):
    """A grid of points of ``lab``'s drawn box (data units; ``to_data`` of the pixel frame)."""
    from bsviz.figures.layout import label_box

    c = np.array(f.to_px(*lab.position[:2])) + np.asarray(lab.offset)
    w, h = label_box(lab)
    return [to_data(c + (dx * w / 2, dy * h / 2)) for dx in (-1, 0, 1) for dy in (-1, 0, 1)]


def test_5_24_triple_knot_corner_magnified_labels_beside_their_points_outside_the_curve():
    """(c)'s triple knot corner is shown magnified (at least 3×, in the panel, under the
    square): there P(t,t,t)'s label keeps within 20 px of its point (it was 48 px off, across
    the curve) and nearer it than any other point, and no interval label lies inside the curve,
    in the full view or the magnified one (the 0, 0 and 2 sat inside it round P(t,t,t))."""
    from bsviz.figures.layout import Frame2D

    c = panel_c()
    f = Frame2D.fit(c.view, c.size, c.title)

    def to_data(q):
        u, v = f.to_px(0.0, 0.0), f.to_px(1.0, 1.0)  # the frame is affine, y up or down
        return (np.asarray(q) - u) / (np.asarray(v) - u)

    back, m, (tlo, thi) = _magnifier_map(c)
    (curve,) = c.of_role("curve")
    (pt,) = c.of_role("de_boor_point")
    from bsviz.figures.layout import label_box

    (lab,) = [la for la in c.layers if isinstance(la, Label) and la.text == "P(t,t,t)"]
    assert np.allclose(back(lab.position), pt.points[0], atol=1e-9)  # P(t,t,t), magnified
    a = np.array(f.to_px(*lab.position[:2]))
    centre = a + np.asarray(lab.offset)
    half = np.asarray(label_box(lab)) / 2

    def gap(q):
        return np.hypot(*np.maximum(np.abs(np.asarray(q) - centre) - half, 0.0))

    assert gap(a) <= 20
    others = [
        np.array(f.to_px(*q[:2]))
        for layer in c.layers
        if isinstance(layer, Markers)
        for q in layer.points
        if np.linalg.norm(np.asarray(q[:2]) - lab.position) > 1e-9
    ]
    assert len(others) >= 3 and all(gap(q) > gap(a) for q in others)
    zeros = 0
    for la in (la for la in c.layers if isinstance(la, Label) and la.role == "interval"):
        magnified = bool(np.all(la.position >= tlo) and np.all(la.position <= thi))
        zeros += magnified
        for q in _box_points(f, la, to_data):
            assert not _inside(back(q) if magnified else q, curve.points[:, :2]), la.text
    assert zeros == 2  # the two zero intervals, named in the magnified view
    assert m >= 3.0 and np.all(lab.position >= tlo) and np.all(lab.position <= thi)


def test_5_24_each_top_interval_nearest_its_own_edge():
    """The expanded top edges carry 1, 0, 0, 2 (the text's split of the interval 3): each of
    these labels is nearer its own edge than any other, in the view that draws it (the zeros in
    the magnified one), and the two zeros name the two different zero edges."""
    from bsviz.figures.interval_sketches import square_data
    from bsviz.figures.layout import Frame2D, label_box
    from bsviz.geometry.intervals import expand_split_interval

    P, iv = square_data()
    E, e = expand_split_interval(P, iv, 0, [1, 0, 0, 2])
    assert list(e.d[:4]) == [1, 0, 0, 2]
    c = panel_c()
    f = Frame2D.fit(c.view, c.size, c.title)
    _back, m, (tlo, thi) = _magnifier_map(c)
    lo = np.min([r.points.min(axis=0) for r in c.of_role("magnified_region")] or [[0, 0]], axis=0)

    def px(p, magnified):
        q = tlo + (np.asarray(p, float) - lo) * m if magnified else np.asarray(p, float)
        return np.array(f.to_px(*q[:2]))

    s = np.linspace(0.0, 1.0, 201)[:, None]
    nearest = []
    for la in c.layers:
        if not (isinstance(la, Label) and la.role == "interval" and la.text in "012"):
            continue
        magnified = bool(np.all(la.position >= tlo) and np.all(la.position <= thi))
        centre = px(la.position, False) + np.asarray(la.offset)
        half = np.asarray(label_box(la)) / 2
        gaps = []
        for k in range(4):
            a, b = px(E[k], magnified), px(E[k + 1], magnified)
            along = a + s * (b - a)
            gaps.append(np.hypot(*np.maximum(np.abs(along - centre) - half, 0.0).T).min())
        k = int(np.argmin(gaps))
        assert e.d[k] == float(la.text), (la.text, gaps)
        nearest.append(k)
    assert sorted(nearest) == [0, 1, 2, 3]
