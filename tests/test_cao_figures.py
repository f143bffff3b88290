"""The numbers of the cao document's figures (FIG. 1–15), checked on the figure descriptions."""

import re

import numpy as np
import pytest
from scipy.interpolate import BSpline

from bsviz.app.lessons import select
from bsviz.figures import i18n
from bsviz.figures.description import Graph, Scene
from bsviz.geometry.fit import spline_approximation


def content(figure_id):
    (spec,) = select([figure_id])
    return spec.make()


def spec(figure_id):
    (s,) = select([figure_id])
    return s


def layer(scene: Scene, role: str):
    (found,) = scene.of_role(role)
    return found


def series(graph: Graph, role: str, panel: int | None = None):
    panels = graph.panels if panel is None else [graph.panels[panel]]
    return [s for p in panels for s in p.series if s.role == role]


def test_all_15_figures_are_declared_with_captions():
    ids = [f.id for f in select(["cao-*"])]
    assert ids == [f"cao-{k}" for k in range(1, 16)]
    for s in select(["cao-*"]):
        assert s.title and s.caption and s.source.document == "cao"
        assert s.source.figure == s.id.split("-")[1]


def test_cao_1_bezier_end_point_and_tangent():
    """S(0) = P_0, S'(0) = 3(P_1 − P_0) (the text's minus sign is a typo), S(1) = P_3."""
    scene = content("cao-1")
    P = layer(scene, "control_points").points
    C = layer(scene, "curve").points
    assert P.shape == (4, 2)
    assert np.allclose(C[0], P[0], atol=1e-14) and np.allclose(C[-1], P[3], atol=1e-14)
    dt = 1.0 / (len(C) - 1)
    d0 = (-3 * C[0] + 4 * C[1] - C[2]) / (2 * dt)  # second-order one-sided difference
    assert np.allclose(d0, 3 * (P[1] - P[0]), rtol=1e-4, atol=1e-4)
    d1 = (3 * C[-1] - 4 * C[-2] + C[-3]) / (2 * dt)
    assert np.allclose(d1, 3 * (P[3] - P[2]), rtol=1e-4, atol=1e-4)
    assert not np.allclose(d0, -3 * (P[1] - P[0]))  # the printed sign is wrong


def _inside_convex_polygon(points, hull, tol=1e-12):
    """Every point on the left of (or on) every edge of the counter-clockwise hull."""
    a, b = hull, np.roll(hull, -1, axis=0)
    e, r = b - a, points[:, None, :] - a[None, :, :]
    cross = e[None, :, 0] * r[..., 1] - e[None, :, 1] * r[..., 0]
    return np.all(cross >= -tol, axis=1)


def test_cao_2_bezier_in_convex_hull_and_through_ends():
    scene = content("cao-2")
    P = layer(scene, "control_points").points
    C = layer(scene, "curve").points
    hull = layer(scene, "hull").points
    assert len(P) == 10
    assert np.allclose(C[0], P[0]) and np.allclose(C[-1], P[9])
    assert _inside_convex_polygon(C, hull).all()
    assert _inside_convex_polygon(P, hull, tol=1e-9).all()  # the hull holds the polygon


CLOSED_FORMS = {
    1: [lambda u: u, lambda u: 2 - u],
    2: [lambda u: u**2 / 2, lambda u: (-2 * u**2 + 6 * u - 3) / 2, lambda u: (3 - u) ** 2 / 2],
    3: [
        lambda u: u**3 / 6,
        lambda u: (-3 * u**3 + 12 * u**2 - 12 * u + 4) / 6,
        lambda u: (3 * u**3 - 24 * u**2 + 60 * u - 44) / 6,
        lambda u: (4 - u) ** 3 / 6,
    ],
}


def closed_form(k, u):
    """B_{0,k}(u) as printed in the text, piece by piece on [j, j+1)."""
    out = np.zeros_like(u)
    for j, piece in enumerate(CLOSED_FORMS[k]):
        m = (u >= j) & (u < j + 1)
        out[m] = piece(u[m])
    return out


def test_cao_3_closed_forms_translation_and_sum():
    graph = content("cao-3")
    assert len(graph.panels) == 3
    for k, panel in zip((1, 2, 3), graph.panels, strict=True):
        basis = [s for s in panel.series if s.role == "basis"]
        assert [s.meta["i"] for s in basis] == [0, 1, 2, 3, 4]
        for s in basis:
            i = s.meta["i"]  # B_{i,k}(t) = B_{0,k}(t − i), the text's closed forms
            assert np.allclose(s.y, closed_form(k, s.x - i), atol=1e-13), (k, i)
        (total,) = [s for s in panel.series if s.role == "sum"]
        t = total.x
        complete = (t >= k) & (t < 5)  # t_k ≤ t < t_{m−k}, m = k + 5
        assert np.allclose(total.y[complete], 1.0, atol=1e-13)
        outside = (t < k) | (t > 5)  # at t = 5 the degree-1 hat B_{4,1} still reaches 1
        assert np.all(total.y[outside] < 1 - 1e-9)
        assert np.allclose(total.y, sum(s.y for s in basis))


def test_cao_4_sum_is_one_on_0_3_and_below_after():
    graph = content("cao-4")
    basis = series(graph, "basis")
    assert len(basis) == 6  # B_{0,3}..B_{5,3}
    assert graph.panels[0].knots == [0, 0, 0, 0, 1, 2, 3, 4, 5, 6]
    (total,) = series(graph, "sum")
    t = total.x
    assert np.allclose(total.y[t < 3], 1.0, atol=1e-13)  # t_3 ≤ t < t_6 = 3
    assert np.all(total.y[t > 3] < 1 - 1e-9)  # B_{6,3} would be needed after t_6
    assert np.isclose(total.y[t == 3][0], 1.0)  # the missing B_{6,3} starts from 0 at t_6
    assert basis[0].y[0] == 1.0  # fourfold knot: B_{0,3}(t_0) = 1


def test_cao_5_start_point_and_knot_count_in_caption():
    scene = content("cao-5")
    P = layer(scene, "control_points").points
    C = layer(scene, "curve").points
    assert len(P) == 4
    assert np.allclose(C[0], (P[0] + 4 * P[1] + P[2]) / 6)  # S_0(0)
    assert np.allclose(C[-1], (P[1] + 4 * P[2] + P[3]) / 6)  # S_0(1)
    with i18n.choose("en"):
        caption = spec("cao-5").caption
        (shown,) = content("cao-5").of_role("note")  # the departure, in the image too
    assert "8 knots t_0…t_7" in caption and "says 7" in caption
    assert shown.text == "8 knots t = 0, 1, …, 7 (the text says 7)"
    assert "8 nœuds t = 0, 1, …, 7 (le texte en dit 7)" == layer(scene, "note").text
    labels = [lab.text for lab in scene.of_role("knot_label")]
    assert labels == ["t₃", "t₄"]


def alpha_form(P, i, u):
    """cao's S_i(u) = (α_1 P_i + α_2 P_{i+1} + α_3 P_{i+2} + α_4 P_{i+3}) / 6, S_i', S_i''."""
    u = np.asarray(u, dtype=float)[:, None]
    a = [(1 - u) ** 3, 3 * u**3 - 6 * u**2 + 4, -3 * u**3 + 3 * u**2 + 3 * u + 1, u**3]
    da = [-3 * (1 - u) ** 2, 9 * u**2 - 12 * u, -9 * u**2 + 6 * u + 3, 3 * u**2]
    dda = [6 * (1 - u), 18 * u - 12, -18 * u + 6, 6 * u]
    return [sum(w[j] * P[i + j] for j in range(4)) / 6 for w in (a, da, dda)]


def test_cao_6_curve_is_the_alpha_form_with_c2_joins():
    scene = content("cao-6")
    P = layer(scene, "control_points").points
    C = layer(scene, "curve").points
    assert len(P) == 9
    pieces = len(P) - 3
    per = (len(C) - 1) // pieces
    assert per * pieces + 1 == len(C)
    u = np.arange(per + 1) / per
    for i in range(pieces):
        value, _, _ = alpha_form(P, i, u)
        assert np.allclose(C[i * per : (i + 1) * per + 1], value, atol=1e-12), i
    for i in range(1, pieces):
        left = alpha_form(P, i - 1, [1.0])
        right = alpha_form(P, i, [0.0])
        for order, (a, b) in enumerate(zip(left, right, strict=True)):
            assert np.allclose(a, b, atol=1e-12), (i, order)
        assert np.allclose(right[0], (P[i] + 4 * P[i + 1] + P[i + 2]) / 6)
        assert np.allclose(right[1], (P[i + 2] - P[i]) / 2)
        assert np.allclose(right[2], P[i + 2] - 2 * P[i + 1] + P[i])
    assert len(scene.of_role("knot_label")) == pieces + 1


def test_cao_7_uniform_spline_misses_the_end_points():
    scene = content("cao-7")
    P = layer(scene, "control_points").points
    C = layer(scene, "curve").points
    assert np.array_equal(P, layer(content("cao-2"), "control_points").points)
    assert np.allclose(C[0], (P[0] + 4 * P[1] + P[2]) / 6)
    assert np.linalg.norm(C[0] - P[0]) > 0.5 and np.linalg.norm(C[-1] - P[9]) > 0.5


def test_cao_8_clamped_spline_interpolates_p0_and_p9():
    scene = content("cao-8")
    P = layer(scene, "control_points").points
    C = layer(scene, "curve").points
    assert np.array_equal(P, layer(content("cao-2"), "control_points").points)
    assert np.allclose(C[0], P[0], atol=1e-14) and np.allclose(C[-1], P[9], atol=1e-14)
    # tangent to the first and last legs
    d0 = -3 * C[0] + 4 * C[1] - C[2]  # one-sided second-order differences
    d1 = 3 * C[-1] - 4 * C[-2] + C[-3]
    for d, leg in ((d0, P[1] - P[0]), (d1, P[9] - P[8])):
        cos = np.dot(d, leg) / (np.linalg.norm(d) * np.linalg.norm(leg))
        assert cos > 1 - 1e-5
    assert {lab.text for lab in scene.of_role("knot_label")} >= {"t₀ = … = t₃", "t₁₀ = … = t₁₃"}


@pytest.mark.parametrize("fid, k", [("cao-9", 2), ("cao-10", 3)])
def test_cao_9_10_periodic_splines_are_closed(fid, k):
    scene = content(fid)
    P = layer(scene, "control_points").points
    C = layer(scene, "curve").points
    assert len(P) == 5
    assert np.allclose(C[0], C[-1], atol=1e-13)
    # the curve is the uniform spline of the wrapped polygon P_{i+n} = P_i
    wrapped = P[np.arange(5 + k) % 5]
    ref = BSpline(np.arange(5 + 2 * k + 1, dtype=float), wrapped, k)
    t = np.linspace(k, 5 + k, len(C))
    assert np.allclose(ref(t), C, atol=1e-12)
    # continuity C^{k−1} across the seam t_k ≡ t_{n+k}
    for order in range(1, k):
        d = ref.derivative(order)
        assert np.allclose(d(k), d(5 + k), atol=1e-12), order
    if k == 3:  # C²: also the second derivative
        assert np.allclose(ref.derivative(2)(3.0), ref.derivative(2)(8.0), atol=1e-12)
    else:  # the quadratic touches each side at its midpoint, at the knots
        knots = layer(scene, "knots").points
        mids = (P + np.roll(P, -1, axis=0)) / 2
        for q in knots:
            assert np.min(np.linalg.norm(mids - q, axis=1)) < 1e-12


def f(x):
    return np.cos(2 * np.pi * x)


F2_SUP = 4 * np.pi**2


@pytest.mark.parametrize("fid, n", [("cao-11", 10), ("cao-12", 20)])
def test_cao_11_12_error_within_the_valid_bound_not_the_printed_one(fid, n):
    graph = content(fid)
    (fs,) = series(graph, "f")
    (sf,) = series(graph, "S_f")
    (control,) = series(graph, "control")
    assert len(control.x) == n
    T = np.concatenate([[0.0] * 3, np.linspace(0, 1, n - 2), [1.0] * 3])
    star = np.array([T[i + 1 : i + 4].mean() for i in range(n)])  # t_i*: mean of k knots
    assert np.allclose(control.x, star) and np.allclose(control.y, f(star))
    assert np.allclose(fs.y, f(fs.x))
    assert np.allclose(BSpline(T, f(star), 3)(sf.x), sf.y, atol=1e-13)  # S_f independently
    err = np.abs(fs.y - sf.y).max()
    valid = series(graph, "bound")[0].meta["bound"]
    printed = series(graph, "printed_bound")[0].meta["bound"]
    h = 1 / (n - 3)
    assert np.isclose(printed, h**2 / (2 * 9) * F2_SUP)
    assert np.isclose(valid, (3 + 1) * h**2 / 24 * F2_SUP, rtol=1e-6)
    assert err <= valid
    assert err > printed  # the text's bound fails for k = 3
    assert series(graph, "error")[0].meta["max"] == pytest.approx(err)
    with i18n.choose("en"):
        caption = spec(fid).caption
        legends = [s.label for s in content(fid).panels[1].series if s.label]
    assert f"{err:.3g}" in caption
    # the valid bound is stated for k ≥ 2 only, the text's is said to fail for k ≥ 3 (not "false")
    assert legends[1].startswith("valid bound (k ≥ 2)") and f"= {valid:.3g}" in legends[1]
    assert legends[2].startswith("text’s bound") and legends[2].endswith("(fails for k ≥ 3)")
    assert f"= {printed:.3g}" in legends[2] and "false" not in " ".join(legends)
    assert all(r"\frac" not in t for t in legends)  # \dfrac: fractions at full size
    assert content(fid).panels[0].knots is None  # knots as points on S_f, not a curtain of lines
    (knots,) = series(graph, "knots")
    assert np.allclose(knots.x, np.unique(T)) and np.allclose(knots.y, sf.y[np.isin(sf.x, knots.x)])


def test_printed_bound_fails_by_3_for_x_squared_and_caption_says_so():
    for n in (7, 10, 20, 40):
        s = spline_approximation(lambda x: x**2, degree=3, n=n)
        x = np.linspace(0, 1, 40001)
        err = np.abs(BSpline(s.knots, s.coefficients, 3)(x) - x**2).max()
        assert np.isclose(err, s.mesh**2 / 3, rtol=1e-6)
        assert np.isclose(err / s.printed_error_bound(2.0), 3.0, rtol=1e-6)
        assert err <= s.error_bound(2.0) * (1 + 1e-9)
    with i18n.choose("en"):
        caption = spec("cao-11").caption
        c14 = spec("cao-14").caption
    assert "fails for k ≥ 3" in caption and "holds for k ≤ 2" in caption
    assert "3 times" in caption and "h²/3" in caption and "k ≥ 2" in caption
    assert "cos(2πx)" in caption
    assert "fails for k = 3" in c14 and "true for k ≤ 2" in c14


def test_cao_13_derivative_formula_of_the_text():
    graph = content("cao-13")
    (d,) = series(graph, "f'")
    (ds,) = series(graph, "S_f'")
    n, k = 20, 3
    T = np.concatenate([[0.0] * 3, np.linspace(0, 1, n - 2), [1.0] * 3])
    star = np.array([T[i + 1 : i + 4].mean() for i in range(n)])
    # S_f' as the derivative of the spline Σ f(t_i*) B_{i,3} (scipy, independently)
    ref = BSpline(T, f(star), k).derivative()
    assert np.allclose(ds.y, ref(ds.x), atol=1e-10)
    assert np.allclose(d.y, -2 * np.pi * np.sin(2 * np.pi * d.x))


def _slope(s):
    return np.polyfit(np.log(s.x), np.log(s.y), 1)[0]


def test_cao_14_observed_slopes_and_bound():
    graph = content("cao-14")
    (ef,) = series(graph, "error_f")
    (ed,) = series(graph, "error_derivative")
    (bound,) = series(graph, "bound")
    (printed,) = series(graph, "printed_bound")
    assert abs(_slope(ef) - 2) < 0.05  # observed slope ≈ 2 for f
    assert abs(_slope(ed) - 1) < 0.05  # and ≈ 1 for f' (boundary layer)
    assert f"pente {_slope(ef):.2f}".replace(".", ",") in ef.label
    assert f"pente {_slope(ed):.2f}".replace(".", ",") in ed.label
    assert np.all(ef.y <= bound.y) and np.all(ef.y > printed.y)
    (ratio_valid,) = series(graph, "ratio_valid")  # the ratio panel: the bound is sharp
    (ratio_printed,) = series(graph, "ratio_printed")
    assert np.allclose(ratio_valid.y, ef.y / bound.y) and np.allclose(
        ratio_printed.y, ef.y / printed.y
    )
    assert np.all((ratio_valid.y > 0.94) & (ratio_valid.y <= 1))
    assert np.all((ratio_printed.y > 2.8) & (ratio_printed.y < 3))
    assert np.allclose(ef.x, [1 / (n - 3) for n in ef.meta["n"]])
    assert graph.panels[0].xscale == graph.panels[0].yscale == "log"


@pytest.mark.parametrize("figure_id", ["cao-11", "cao-12", "cao-13"])
def test_error_panels_have_no_empty_band_for_their_legend(figure_id):
    """The error panel ends within 20 % of its largest value (it had 3.3 times the bound, or
    1.6 times the maximum, above the data for the legend)."""
    bottom = content(figure_id).panels[1]
    top = max(float(np.abs(s.y).max()) for s in bottom.series)
    assert top < bottom.ylim[1] < 1.2 * top and -1.2 * top < bottom.ylim[0] < -top * 0.95


def test_cao_14_axes_fit_the_data():
    """No empty band: each axis ends within a decade (top) or 0.2 (ratios) of its data, and the
    top legend, which no corner of the plot can hold, goes over the plot."""
    graph = content("cao-14")
    top, ratios = graph.panels
    ys = np.concatenate([s.y for s in top.series])
    assert ys.min() / 10 < top.ylim[0] <= ys.min() and ys.max() < top.ylim[1] < 4 * ys.max()
    rs = np.concatenate([s.y for s in ratios.series])
    assert rs.min() - 0.2 < ratios.ylim[0] < rs.min() and rs.max() < ratios.ylim[1] < rs.max() + 0.2
    assert top.legend_loc == "above" and ratios.legend_loc != "above"
    labels = [s.label for s in top.series if s.label]  # two columns: the bounds in the first row
    assert [lab.startswith("majoration") for lab in labels] == [True, False, True, False]


@pytest.mark.render
def test_cao_14_legend_over_the_plot_under_its_title():
    """The legend above the top plot sits between the plot's frame and the figure's top, headed
    by the panel title (no separate axes title to collide with it)."""
    from matplotlib import rc_context
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from bsviz.figures import style
    from bsviz.render.graphs import graph_figure

    graph = content("cao-14")
    with rc_context(style.MPL_RC):
        fig = graph_figure(graph)
        FigureCanvasAgg(fig).draw()
        renderer = fig.canvas.get_renderer()
        ax = fig.axes[0]
        box, frame = ax.get_legend().get_window_extent(renderer), ax.get_window_extent(renderer)
        lo, hi = ax.get_ylim()
        ticks = [t for t, v in zip(ax.get_yticklabels(), ax.get_yticks(), strict=True)
                 if lo <= v <= hi]  # fmt: skip
        tick_top = max(t.get_window_extent(renderer).y1 for t in ticks)
        assert box.y0 >= max(frame.y1, tick_top) and box.y1 <= fig.bbox.y1
        assert box.x0 >= 0 and box.x1 <= fig.bbox.x1
        assert (
            ax.get_title() == "" and ax.get_legend().get_title().get_text() == graph.panels[0].title
        )


def test_cao_15_l2_slopes():
    graph = content("cao-15")
    (ef,) = series(graph, "error_f")
    (ed,) = series(graph, "error_derivative")
    assert abs(_slope(ef) - 2) < 0.1
    assert 1.4 < _slope(ed) < 1.7  # h^1.5: O(h) only in a layer of width h
    assert f"pente {_slope(ef):.2f}".replace(".", ",") in ef.label
    # L2 on [0, 1] never exceeds L∞
    linf = series(content("cao-14"), "error_f")[0]
    assert np.all(ef.y <= linf.y)
    # the reference triangles rise by 2^slope over one octave of h, under their error line
    triangles = series(graph, "slope_triangle")
    assert sorted(t.meta["slope"] for t in triangles) == [1.5, 2.0]
    for t, line in zip(sorted(triangles, key=lambda t: -t.meta["slope"]), (ef, ed), strict=True):
        rise = np.log(t.y.max() / t.y.min()) / np.log(t.x.max() / t.x.min())
        assert abs(rise - t.meta["slope"]) < 1e-12 and t.label is None
        under = t.y < np.interp(t.x, line.x[::-1], line.y[::-1])
        assert under.all() or not under.any()  # wholly on one side of its line
    (tf, td) = sorted(triangles, key=lambda t: -t.meta["slope"])
    assert np.all(tf.y < np.interp(tf.x, ef.x[::-1], ef.y[::-1]))  # S_f's under its line
    assert np.all(td.y > np.interp(td.x, ed.x[::-1], ed.y[::-1]))  # S_f''s over, away from S_f
    assert sorted(text for _x, _y, text, _ha in graph.panels[0].texts) == ["1,5", "2"]


def test_cao_notes_state_the_departures_in_the_image():
    """The text's typos and knot counts are corrected in the PNG itself, not only the caption."""
    with i18n.choose("en"):
        notes = {fid: [lab.text for lab in content(fid).of_role("note")] for fid in
                 ("cao-1", "cao-2", "cao-5", "cao-9", "cao-10")}  # fmt: skip
    assert notes["cao-1"] == ["S′(0) = 3·P₀P₁, not −3·P₀P₁\n(a typo in the text)"]
    assert notes["cao-2"] == [
        "S′(0) = 9·P₀P₁, S′(1) = 9·P₈P₉\n(the text: −n·P₀P₁ and 3·Pₙ₋₁Pₙ, typos)"
    ]
    assert notes["cao-9"][0].startswith("n′ = n + k = 7 points")
    assert notes["cao-10"][0].startswith("n′ = n + k = 8 points")
    # the numbers the notes state, from the figures' data
    scene = content("cao-2")
    P, C = layer(scene, "control_points").points, layer(scene, "curve").points
    dt = 1.0 / (len(C) - 1)
    d1 = (3 * C[-1] - 4 * C[-2] + C[-3]) / (2 * dt)
    assert np.allclose(d1, 9 * (P[9] - P[8]), rtol=1e-3)
    d0 = (-3 * C[0] + 4 * C[1] - C[2]) / (2 * dt)  # the same one-sided difference at t = 0
    assert np.allclose(d0, 9 * (P[1] - P[0]), rtol=1e-3)  # +n·P₀P₁, not the text's −n·P₀P₁


def test_cao_2_moving_one_point_changes_the_whole_curve():
    scene = content("cao-2")
    C, G = layer(scene, "curve").points, layer(scene, "moved_curve").points
    P, moved = layer(scene, "control_points").points, layer(scene, "moved_point").points
    assert len(moved) == 1 and not np.allclose(moved[0], P[7])
    gap = np.linalg.norm(C - G, axis=1)
    # the moved point's Bernstein weight B_7^9(t) is > 0 on (0, 1): every point but the ends moves
    assert np.all(gap[1:-1] > 0) and gap[0] < 1e-12 and gap[-1] < 1e-12
    assert gap[len(gap) // 3 : -len(gap) // 3].min() > 0.01  # visibly, in the middle third


def test_cao_3_one_legend_for_the_three_panels():
    graph = content("cao-3")
    assert [p.legend for p in graph.panels] == [True, False, False]
    assert graph.panels[0].legend_inside
    labels = [s.label for s in graph.panels[0].series]
    assert labels[:2] == ["$B_{0,k}$", "$B_{1,k}$"]


def test_cao_4_draws_the_unity_zone():
    graph = content("cao-4")
    (unity,) = series(graph, "unity")
    assert unity.meta["interval"] == (0.0, 3.0) and list(unity.x) == [0.0, 3.0]
    (total,) = series(graph, "sum")
    inside = (total.x >= 0) & (total.x < 3)
    assert np.allclose(total.y[inside], 1.0) and total.y[total.x > 3].max() < 1


def test_cao_4_axes_end_over_the_unity_bar_and_the_legend_goes_above():
    (panel,) = content("cao-4").panels
    (unity,) = series(content("cao-4"), "unity")
    assert unity.y.max() < panel.ylim[1] < unity.y.max() + 0.15  # no empty band over the bar
    assert panel.legend_loc == "above" and panel.legend_columns == 4
    (total,) = series(content("cao-4"), "sum")
    assert r"\sum" not in total.label  # mathtext sets \sum's index under it, into the next row


def test_cao_8_names_every_index_of_the_clamped_end_knots():
    """The knots 0 0 0 0 … 7 7 7 7: S(t₃) = P₀ is labelled t₀ = … = t₃ and S(t₁₀) = P₉
    t₁₀ = … = t₁₃, the text's clamping condition t₀ = t₁ = … = t_k; single knots keep t_j."""
    from bsviz.figures.layout import subscript

    scene = content("cao-8")
    texts = [lab.text for lab in scene.of_role("knot_label")]
    knots = np.array([0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7, 7])
    expected = []
    for u in np.unique(knots):
        (idx,) = np.flatnonzero(knots == u)[[0, -1]].reshape(1, 2)
        a, b = (subscript(int(j)) for j in idx)
        expected.append(f"t{a}" if a == b else f"t{a} = … = t{b}")
    assert texts == expected
    assert texts[0] == "t₀ = … = t₃" and texts[-1] == "t₁₀ = … = t₁₃"
    for fid in ("cao-6", "cao-7"):  # uniform knots: one index a label
        assert all("=" not in lab.text for lab in content(fid).of_role("knot_label")), fid


def test_cao_10_overlays_the_quadratic_of_fig_9():
    q = layer(content("cao-10"), "compare_quadratic").points
    fig9 = layer(content("cao-9"), "curve").points
    assert np.allclose(q, fig9)


def test_cao_13_axis_names_the_derivatives():
    graph = content("cao-13")
    assert graph.panels[0].ylabel == r"$f'$, $S_f'$"
    (err,) = series(graph, "error")
    assert f"{err.meta['max']:.3g}".replace(".", ",") in spec("cao-13").caption


def _numbers(text: str) -> set[str]:
    return set(re.findall(r"(?<![\w^])\d+[.,]\d+", text))


def test_every_decimal_number_of_the_captions_is_the_figures():
    """Each decimal a caption states (errors, bounds, ratios, slopes) is computed here from the
    figure's own data, in English and in French (decimal comma)."""

    def data():
        out = {}
        for fid in ("cao-11", "cao-12"):
            g = content(fid)
            err = series(g, "error")[0].meta["max"]
            valid = series(g, "bound")[0].meta["bound"]
            printed = series(g, "printed_bound")[0].meta["bound"]
            out[fid] = {f"{err:.3g}", f"{valid:.3g}", f"{printed:.3g}"}
            if fid == "cao-11":  # how many times too small the text's bound is
                out[fid].add(f"{err / printed:.3g}")
        out["cao-12"] |= {f"{series(content('cao-11'), 'error')[0].meta['max']:.3g}", "5.9"}
        out["cao-13"] = {f"{series(content('cao-13'), 'error')[0].meta['max']:.3g}"}
        g = content("cao-14")
        ef, ed = series(g, "error_f")[0], series(g, "error_derivative")[0]
        rv, rp = series(g, "ratio_valid")[0].y, series(g, "ratio_printed")[0].y
        out["cao-14"] = {f"{_slope(ef):.2f}", f"{_slope(ed):.2f}", f"{rv.min():.3g}",
                         f"{rv.max():.2f}", f"{rp.min():.3g}", f"{rp.max():.2f}"}  # fmt: skip
        g = content("cao-15")
        ef, ed = series(g, "error_f")[0], series(g, "error_derivative")[0]
        out["cao-15"] = {f"{_slope(ef):.2f}", f"{_slope(ed):.2f}"}
        return out

    with i18n.choose("en"):
        expected = data()
        english = {fid: spec(fid).caption for fid in expected}
    french = {fid: spec(fid).caption for fid in expected}
    assert (17 / 7) ** 2 == pytest.approx(5.9, abs=0.01)
    for fid, wanted in expected.items():
        assert _numbers(english[fid]) == wanted, fid
        assert _numbers(french[fid]) == {w.replace(".", ",") for w in wanted}, fid


# -- keys and legends hide nothing (issue #10) ---------------------------------------------------

GRAPHS = ["cao-3", "cao-4", "cao-11", "cao-12", "cao-13", "cao-14", "cao-15"]
CLEAR = 12.0  # pixels kept free around a legend or key (lines 2.2 px wide, markers 6 px)


def _densified(px: np.ndarray, joined: bool, step: float = 2.0) -> np.ndarray:
    """The pixels of a drawn line: its vertices and, when they are joined, points every
    ``step`` pixels along each segment (a segment can cross a box between two vertices)."""
    if not joined or len(px) < 2:
        return px
    out = [px[:1]]
    for a, b in zip(px[:-1], px[1:], strict=True):
        if not np.all(np.isfinite([a, b])):
            continue
        k = max(int(np.hypot(*(b - a)) / step), 1)
        out.append(a + (b - a) * np.linspace(0.0, 1.0, k + 1)[1:, None])
    return np.vstack(out)


@pytest.mark.render
@pytest.mark.parametrize("figure_id", GRAPHS)
def test_graph_legends_cover_no_plotted_line(figure_id):
    """Every legend inside a plot sits where no line, marker or segment of the data is."""
    from matplotlib import rc_context
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from bsviz.figures import style
    from bsviz.render.graphs import graph_figure

    with rc_context(style.MPL_RC):
        fig = graph_figure(content(figure_id))
        FigureCanvasAgg(fig).draw()
        renderer = fig.canvas.get_renderer()
        checked = 0
        for ax in fig.axes:
            legend = ax.get_legend()
            if legend is None or not ax.lines:
                continue
            box = legend.get_window_extent(renderer).padded(CLEAR)
            frame = ax.get_window_extent(renderer)
            for line in ax.lines:
                px = ax.transData.transform(np.asarray(line.get_xydata(), dtype=float))
                px = _densified(px, line.get_linestyle() not in ("None", "none", ""))
                px = px[np.all(np.isfinite(px), axis=1)]
                seen = px[_within(frame, px)]  # what the axes clip away is not drawn
                hidden = seen[_within(box, seen)]
                assert not len(hidden), f"{figure_id}: legend over {line.get_label()!r}"
            checked += 1
    assert checked, f"{figure_id}: no legend inside a plot to check"


def _within(box, px: np.ndarray) -> np.ndarray:
    return (px[:, 0] > box.x0) & (px[:, 0] < box.x1) & (px[:, 1] > box.y0) & (px[:, 1] < box.y1)


@pytest.mark.parametrize("figure_id", ["cao-8", "cao-10"])
def test_scene_keys_cover_no_plotted_line(figure_id):
    """A scene's key (its line samples and their texts) is drawn where no curve, polygon,
    marker or other label is: CLEAR pixels around it stay free."""
    from bsviz.figures.description import Label, Markers, Polyline
    from bsviz.figures.layout import Frame2D, label_box

    scene = content(figure_id)
    frame = Frame2D.fit(scene.view, scene.size, scene.title)

    def px(points):
        P = np.asarray(points, dtype=float)[:, :2]
        return np.column_stack(frame.to_px(P[:, 0], P[:, 1]))

    keys, data = [], []
    for la in scene.layers:
        if isinstance(la, Label):
            c = px([la.position])[0] + np.asarray(la.offset, dtype=float)
            h = np.asarray(label_box(la)) / 2
            box = (c - h, c + h)
            (keys if la.role == "key_label" else data).append(("box", box, la.text))
        elif isinstance(la, Polyline | Markers) and len(la.points):
            P = px(la.points)
            if isinstance(la, Polyline) and la.closed:
                P = np.vstack([P, P[:1]])
            if la.role == "key":
                keys.append(("box", (P.min(axis=0), P.max(axis=0)), "key sample"))
            else:
                joined = isinstance(la, Polyline)
                data.append(("points", _densified(P, joined), la.role))
    assert len(keys) >= 2, figure_id
    for i, (_k, (lo, hi), what) in enumerate(keys):  # entries (sample, text) apart
        for j, (_k2, (lo2, hi2), what2) in enumerate(keys):
            if i // 2 != j // 2:
                apart = np.any(hi + 4 <= lo2) or np.any(hi2 + 4 <= lo)
                assert apart, f"{figure_id}: key {what!r} runs into {what2!r}"
    for _kind, (lo, hi), what in keys:
        lo, hi = lo - CLEAR, hi + CLEAR
        for kind, item, name in data:
            if kind == "points":
                inside = np.all((item > lo) & (item < hi), axis=1)
                assert not inside.any(), f"{figure_id}: {what!r} over the {name}"
            else:
                a, b = item
                apart = np.any(b <= lo) or np.any(a >= hi)
                assert apart, f"{figure_id}: {what!r} over the label {name!r}"


@pytest.mark.parametrize(
    "figure_id", ["cao-1", "cao-2", "cao-5", "cao-6", "cao-7", "cao-8", "cao-9", "cao-10"]
)
def test_no_horizontal_grid_line_runs_through_a_label_or_a_note(figure_id):
    """The notes sit between two grid lines (cao-5's ran through its middle, cao-2's through its
    second line) and the placer keeps every name GRID_CLEARANCE px off the lines y = k (cao-10's
    t₄ and P₂ sat on y = 2, cao-2's P₅ on y = −1, cao-8's t₀ = … = t₃ on y = 0): 40 of the
    102 labels of these figures were, none is."""
    from bsviz.app.lessons import select
    from bsviz.figures.description import Label
    from bsviz.figures.layout import Frame2D, label_box
    from bsviz.figures.placement import GRID_CLEARANCE, prepare_scene

    (spec,) = select([figure_id])
    scene = prepare_scene(spec.make())
    assert scene.view.labels_off_grid
    fr = Frame2D.fit(scene.view, scene.size, scene.title)
    lines = [fr.to_px(0.0, y)[1] for y in scene.view.yticks]
    for lab in scene.layers:
        if isinstance(lab, Label):
            cy = fr.to_px(float(lab.position[0]), float(lab.position[1]))[1] + lab.offset[1]
            half = label_box(lab)[1] / 2
            gap = min(abs(cy - y) - half for y in lines)
            assert gap >= GRID_CLEARANCE + 0.6 - 0.01, (lab.text, round(gap, 1))
