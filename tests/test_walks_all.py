"""Every construction's walk (issue #13): counts, the document's numbers, no answer shown early.

The descriptions are checked, not pixels: what a step's frame shows (:func:`visible_texts`, the
layers' roles) against what the narration says it computes.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from fractions import Fraction

import numpy as np
import pytest

from bsviz.app.lessons import select
from bsviz.app.walk import frame, walk_of
from bsviz.figures.style import LEVEL_COLORS
from bsviz.figures.walks import visible_texts

LEVEL1 = LEVEL_COLORS[1]

COUNTS = {
    "hovey-1.5": 11,
    "hovey-1.6": 11,
    "hovey-1.9": 11,
    "hovey-1.17": 2,
    "hovey-1.18": 3,
    "hovey-1.19": 4,
    "hovey-1.20": 5,
    "hovey-2.4": 7,
    "hovey-2.6": 8,
    "hovey-2.7": 8,
    "hovey-3.1": 6,
    "hovey-5.9": 21,
    "hovey-5.14": 21,
    "cao-1": 3,
    "cao-2": 9,
    "cao-11": 4,
    "cao-12": 4,
    "cao-13": 4,
    "cao-14": 6,
    "sederberg-5.5": 7,
    "sederberg-5.6": 3,
    "sederberg-5.7": 7,
    "sederberg-5.12": 4,
    "sederberg-5.13": 6,
    "sederberg-5.18": 4,
    "sederberg-5.19": 9,
    "sederberg-5.20": 11,
    "sederberg-5.21": 4,
    "sederberg-5.22": 2,
    "sederberg-5.25": 7,
    "sederberg-5.26": 4,
}


def walk(figure_id):
    (spec,) = select([figure_id])
    return walk_of(spec)


@pytest.mark.parametrize("figure_id", sorted(COUNTS))
def test_every_walk_has_its_steps_and_a_frame_per_step(figure_id):
    w = walk(figure_id)
    assert w.count == COUNTS[figure_id]
    for s in range(1, w.count + 1):
        f = frame(w, s)
        title = f.scenes[0].title if hasattr(f, "scenes") else f.title
        word = "Étape" if figure_id.startswith("cao-") else "Step"  # Cao's walks: French
        assert title.startswith(f"{word} {s}/{w.count}")
        if hasattr(f, "scenes") or hasattr(f, "layers"):  # scenes: wrapped where described
            assert all(len(line) <= 110 for line in title.splitlines())  # wrapped, not clipped
        else:  # graphs, diagrams, tables: wrapped by the renderer to the figure's width
            text = re.sub(r"\$[^$]*\$", "", title)  # mathtext where Unicode has no form ($S_{f}$)
            assert "_" not in text and "^{" not in text  # notation shown as Unicode


def test_walk_list_names_every_walk_with_its_count():
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    proc = subprocess.run(
        [sys.executable, "-m", "bsviz.app.cli", "walk", "--list"],
        capture_output=True, text=True, timeout=300, env=env,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    for figure_id, count in COUNTS.items():
        row = next(line for line in proc.stdout.splitlines() if f" {figure_id} " in line)
        assert f" {count} " in row
    assert f"{len(COUNTS)} walks" in proc.stdout


@pytest.mark.parametrize("figure_id", sorted(COUNTS))
def test_no_step_shows_a_result_before_the_step_that_computes_it(figure_id):
    w = walk(figure_id)
    for s, results in enumerate(w.results, start=1):
        for earlier in range(1, s):
            shown = visible_texts(frame(w, earlier))
            roles = {
                getattr(layer, "role", None) for layer in getattr(frame(w, earlier), "layers", [])
            }
            for r in results:
                assert r not in shown and r not in roles, (figure_id, r, earlier, s)
        now = frame(w, s)
        for r in results:
            roles = {getattr(layer, "role", None) for layer in getattr(now, "layers", [])}
            assert r in visible_texts(now) or r in roles, (figure_id, r, s)


def test_interpolation_narrates_chord_parameters_and_averaged_knot():
    from bsviz.geometry.fit import fit_knots, sample_parameters

    Q = [(0, 0), (3, 4), (-1, 4), (-4, 0), (-4, -3)]  # Piegl Ex. 9.1
    tau = sample_parameters(np.array(Q, float), "chord")
    T = fit_knots(tau, 3, 5, "average")
    assert tau[1] == pytest.approx(5 / 17) and T[4] == pytest.approx(28 / 51)
    w = walk("hovey-3.1")
    assert "τ = {0, 5/17, 9/17, 14/17, 1}" in w.narration[1]
    assert "= 28/51" in w.narration[2] and "{0×4, 28/51, 1×4}" in w.narration[2]
    assert "5 + 4 + 5 + 3 = 17" in w.narration[1]
    assert "C(5/17) = (3, 4)" in w.narration[-1]
    table = w.frames[3]
    assert table.rows[1][0] == "τ = 5/17"
    assert sum(float(v) for v in table.rows[1][1:6]) == pytest.approx(1.0, abs=1e-3)


def test_bezier_extraction_walk_of_the_quartic():
    """Hovey Fig. 2.4: every interior knot raised to multiplicity p = 4 gives 9 + 4·3 = 21
    control points and five Bézier elements; de Casteljau on one gives the B-spline's point."""
    from bsviz.geometry.casteljau import bezier_curve
    from bsviz.geometry.curve import BSplineCurve

    w = walk("hovey-2.4")
    assert "T = {0×5, 0.2, 0.4, 0.6, 0.8, 1×5}, 5 elements" in w.narration[0]
    assert "9 → 12 control points" in w.narration[1] and "18 → 21" in w.narration[4]
    assert "[0.6, 0.8], [0.8, 1]" in w.narration[4]
    P = [(5, 10), (15, 25), (30, 30), (45, 5), (55, 5), (70, 40), (60, 60), (35, 60), (20, 40)]
    curve = BSplineCurve([0] * 5 + [0.2, 0.4, 0.6, 0.8] + [1] * 5, 4, P)
    x, y = curve(np.array([0.9]))[0]
    assert f"({x:.2f}, {y:.2f}) = C(0.9)" in w.narration[5]
    pieces = [layer for layer in w.scene.layers if getattr(layer, "role", None) == "bezier_piece"]
    assert len(pieces) == 5
    # the drawn pieces are Bézier curves of the extracted points, checked against C(t) here
    s = np.linspace(0, 1, 161)
    for (t0, t1, Q), drawn in zip(curve.bezier_segments(), pieces, strict=True):
        assert np.allclose(drawn.points, bezier_curve(Q, s), atol=1e-9)
        assert np.allclose(bezier_curve(Q, s), curve(t0 + s * (t1 - t0)), atol=1e-9)
    bound = re.search(r"by at most (\d\.\d) × 10([⁻¹²³⁴⁵⁶⁷⁸⁹⁰]+)$", w.narration[-1])
    power = int(bound[2].translate(str.maketrans("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789")))
    assert float(bound[1]) * 10.0**power < 1e-9, w.narration[-1]


def test_recursion_narrates_eq_1_8_with_numbers():
    from bsviz.geometry.basis import basis_functions

    w = walk("hovey-1.5")
    assert w.narration[-1].startswith("N_0^3 = t/3·N_0^2 + (4 − t)/3·N_1^2")
    peak = basis_functions([0, 1, 2, 3, 4], 3, np.array([2.0]))[0, 0]
    assert Fraction(peak).limit_denominator(100) == Fraction(2, 3)
    assert "N_0^3(2) = 2/3" in w.narration[-1]
    assert "N_0^2(3/2) = 3/4" in " ".join(w.narration)
    # each new cell comes with the two it is built from, at full strength
    f = w.frames[-1]
    new = [k for k, n in enumerate(f.nodes) if n.emphasis == "new"]
    assert len(new) == 1
    sources = {lk.parent for lk in f.links if lk.child == new[0]}
    assert len(sources) == 2 and all(f.nodes[k].emphasis is None for k in sources)
    assert all(n.emphasis == "faint" for k, n in enumerate(f.nodes) if k not in sources | set(new))
    first = w.frames[0]
    assert all(n.emphasis == "hidden" for n in first.nodes if n.degree is not None)


def test_grid_walk_computes_a_cell_after_both_its_sources():
    w = walk("hovey-1.9")
    order = {}
    for s, f in enumerate(w.frames, start=1):
        for k, n in enumerate(f.nodes):
            if n.emphasis == "new":
                order[k] = s
    for lk in w.frames[-1].links:
        assert order[lk.parent] <= order[lk.child]
    assert any(lk.label for lk in w.frames[-1].links)  # the coefficients are on the arrows


def test_recovery_peak_is_the_bernstein_value():
    w = walk("hovey-1.19")
    assert "N_1^3 = B_1^3 = 3t(1−t)²" in w.narration[1]
    assert "peak at t = 1/3 is 4/9" in w.narration[1]  # 3·(1/3)·(2/3)² = 4/9


def test_sederberg_results_are_announced_and_numbered():
    w7 = walk("sederberg-5.7")
    w6 = walk("sederberg-5.6")  # the first step only, as Figure 5.6: the piece, two points
    assert w7.narration[:2] == w6.narration[1:]
    assert "P(3,3,3), P(3,3,4), P(3,4,4), P(4,4,4)" in w6.narration[0]
    assert not [t for t in visible_texts(frame(w6, 3)) if t in ("P(2,3,3)", "P(3,3,3)")]
    assert "P(3,3,3), P(3,3,4), P(3,4,4), P(4,4,4)" in w7.narration[-1]
    pink = [k for lay, k in zip(w7.scene.layers, w7.step_of, strict=True)
            if getattr(lay, "role", None) == "bezier_polygon"]  # fmt: skip
    assert pink and set(pink) == {7}
    w12 = walk("sederberg-5.12")
    assert {k for lay, k in zip(w12.scene.layers, w12.step_of, strict=True)
            if getattr(lay, "role", None) == "new_polygon"} == {4}  # fmt: skip
    w13 = walk("sederberg-5.13")
    assert "(t−2)/3 = 5/6" in w13.narration[0]  # (4.5 − 2)/3
    assert "t−4 = 1/2" in w13.narration[-1] and "C(9/2)" in w13.narration[-1]
    w20 = walk("sederberg-5.20")
    assert "M₁ lies 1/3 of the way from Q₁ to Q₃" in w20.narration[6]  # eq. 5.5's M, named
    assert "M₁" in visible_texts(frame(w20, 7))
    assert "M₁" not in visible_texts(frame(w20, 6))
    w25 = walk("sederberg-5.25")
    assert "P(2,4,4)" in w25.narration[2] and "P(2,4,4)" in visible_texts(frame(w25, 3))
    assert "P(2,4,4)" not in visible_texts(frame(w25, 2))


def test_approximation_steps_state_error_and_bounds():
    from bsviz.figures import i18n
    from bsviz.figures.walks.approximation import refinement

    with i18n.choose("en"):
        w = walk("cao-11")
    french = walk("cao-11")  # Cao's own language, no-break spaces around its signs
    spaced = [text.replace("\u00a0", " ") for text in french.narration]
    for text, fr, n in zip(w.narration, spaced, [10, 20, 40, 80], strict=True):
        s, _x, err, valid, printed = refinement(n)
        assert err <= valid and err > printed  # the valid bound holds, the text's does not
        assert f"n = {n}, h = 1/{n - 3}" in text
        assert f"= {err:.4g} ≤" in text and f"= {valid:.4g}" in text
        assert f"{err:.4g}" != f"{valid:.4g}"  # four digits tell the sharp bound from the error
        assert f"n = {n}, maille h = 1/{n - 3}" in fr and "est dépassée" in fr
        assert f"= {err:.4g} ≤".replace(".", ",") in fr


def test_convergence_walk_adds_one_mesh_a_step_and_ends_on_fig_14():
    from bsviz.figures import i18n

    (spec,) = select(["cao-14"])
    with i18n.choose("en"):
        figure = spec.make()
    by_role = {s.role: s for p in figure.panels for s in p.series}
    h, ns = by_role["error_f"].x, by_role["error_f"].meta["n"]
    assert ns == [10, 20, 40, 80, 160, 320]
    with i18n.choose("en"):
        w = walk("cao-14")
    assert w.count == len(ns)
    for s in range(1, w.count + 1):
        shown = {x.role: x for p in frame(w, s).panels for x in p.series}
        assert len(shown["error_f"].x) == s  # the earlier meshes kept
        assert shown["new_error_f"].x[-1] == h[s - 1]  # this one highlighted
        assert f"n = {ns[s - 1]}, h = 1/{ns[s - 1] - 3}:" in w.narration[s - 1]
        assert ("slopes so far" in w.narration[s - 1]) == (s > 1)
    last = frame(w, w.count)
    for fig_panel, panel in zip(figure.panels, last.panels, strict=True):  # FIG. 14's content
        kept = [x for x in panel.series if not x.role.startswith("new_")]
        assert [x.role for x in kept] == [x.role for x in fig_panel.series]
        for a, b in zip(kept, fig_panel.series, strict=True):
            assert np.array_equal(a.x, b.x) and np.array_equal(a.y, b.y)
            assert (a.label, a.color, a.linestyle) == (b.label, b.color, b.linestyle)
        assert (panel.xlim, panel.ylim) == (fig_panel.xlim, fig_panel.ylim)
    # the catalogue's numbers: slopes 1.99 (S_f) and 1.00 (S_f'), the text's bound exceeded
    # 2.84 (n = 10) to 3.00 (n = 320) times
    assert "slopes so far 1.99 (S_f) and 1.00 (S_f′)" in w.narration[-1]
    assert "is exceeded 2.84×" in w.narration[0] and "is exceeded 3.00×" in w.narration[-1]
    french = walk("cao-14").narration[-1].replace("\u00a0", " ")
    assert "pentes jusqu’ici 1,99 (S_f) et 1,00 (S_f′)" in french and "dépassée 3,00 fois" in french


def test_morph_steps_are_one_per_s():
    w = walk("hovey-5.14")
    assert w.narration[0].startswith("s = 0:") and w.narration[10].startswith("s = 1/2:")
    last = w.narration[-1].replace("\u00a0", " ")  # points keep no-break spaces
    assert "(0.75, 0, 0)" in last and "pole" in last


@pytest.mark.parametrize("figure_id", ["hovey-5.9", "hovey-5.14"])
def test_morph_frame_titles_break_between_formulas_not_inside_one(figure_id):
    """Each step's frame title keeps every formula on one line (on main the title was the
    narration, wrapped at a plane title's font 18 though drawn at 14: "(1 − s)·(0, 1, 0) |
    + s·(0, 0, 0)" and "x = 1 − s/4 | = 1" were split), and fits the three lines whose band
    every step keeps (one camera), each line within the frame at the font it is drawn at."""
    from bsviz.app.walk import NARRATION_3D
    from bsviz.figures.layout import text_size

    w = walk(figure_id)
    for s in range(1, w.count + 1):
        scene = frame(w, s)
        lines = scene.title.split("\n")
        assert 2 <= len(lines) <= 3, lines  # the band of the walk's longest (Scene.title_lines)
        formulas = re.findall(r"P\(2,0\)[^:;]*\)|x = [^,;]*[,;]", w.heading(s))
        assert formulas
        for formula in formulas:
            assert any(formula in line for line in lines), (formula, lines)
        for line in lines:
            assert text_size(line, NARRATION_3D)[0] <= scene.size[0] - 24, line
        numbers = re.findall(r"\d+\.\d+", w.narration[s - 1])
        assert all(n in w.heading(s) for n in numbers)  # one value, one spelling


def test_square_to_triangle_titles_fill_the_band_every_step_keeps():
    """hovey-5.9's titles had two lines in a band of three (render.scene3d.NARRATION_LINES),
    an empty line over every step; they now give the rule the formula follows as well."""
    w = walk("hovey-5.9")
    for s in range(1, w.count + 1):
        lines = frame(w, s).title.replace("\u00a0", " ").split("\n")
        assert len(lines) == 3, lines
        assert "every control point moves linearly in s;" in lines, lines


def test_cylinder_to_sphere_titles_take_one_clause_a_line_in_every_step():
    """hovey-5.14's balanced titles took two lines where the numbers are short (s = 0, 1/10,
    1/2) and three where long, so every other step had an empty line over its box and the
    title jumped; each step now gives row 1, row 2 and P(2,0) a line each."""
    w = walk("hovey-5.14")
    for s in range(1, w.count + 1):
        lines = frame(w, s).title.replace("\u00a0", " ").split("\n")
        assert len(lines) == 3, lines
        assert "row 1 at x = 1 − s/4 = " in lines[0], lines
        assert lines[1].startswith("row 2 at x = 2 − 5s/4 = "), lines
        assert lines[2].startswith("P(2,0) = ("), lines


@pytest.mark.parametrize("figure_id", ["hovey-5.9", "hovey-5.14"])
def test_3d_frames_keep_the_band_of_their_walks_longest_title(figure_id):
    """Every frame of a 3-D walk carries the line count of its walk's longest title
    (``Scene.title_lines``: one camera for every step); it was a fixed band of three lines."""
    w = walk(figure_id)
    frames = [frame(w, s) for s in range(1, w.count + 1)]
    longest = max(f.title.count("\n") + 1 for f in frames)
    assert all(f.title_lines == longest for f in frames)


@pytest.mark.parametrize("figure_id", ["hovey-5.9", "hovey-5.14"])
def test_morph_frames_ring_the_point_their_title_follows(figure_id):
    """P(2,0), whose coordinates each title gives, is ringed in the result colour at them."""
    from bsviz.figures.description import Markers
    from bsviz.figures.style import RESULT

    w = walk(figure_id)
    for s in range(1, w.count + 1):
        text = w.heading(s).replace("\u00a0", " ")
        xyz = re.findall(r"P\(2,0\) = [^;:]*?= \(([^)]*)\)$|P\(2,0\) = \(([^)]*)\)", text)
        point = [float(v) for v in next(a or b for a, b in xyz).split(",")]
        rings = [
            layer
            for layer in w.frames[s - 1].layers
            if isinstance(layer, Markers) and layer.color == RESULT
        ]
        assert len(rings) == 1 and np.allclose(rings[0].points, [point], atol=1e-9)


@pytest.mark.render
@pytest.mark.slow
@pytest.mark.parametrize(
    "figure_id", ["hovey-1.9", "hovey-1.19", "hovey-2.6", "hovey-3.1", "cao-11", "sederberg-5.12"]
)
def test_walk_steps_render(figure_id, tmp_path):
    from bsviz.app.walk import write_frames

    (spec,) = select([figure_id])
    paths = write_frames(spec, tmp_path)
    assert len(paths) == COUNTS[figure_id] and all(p.stat().st_size > 1000 for p in paths)


def test_de_casteljau_levels_end_at_the_curve_point():
    from bsviz.figures.recipe import load_json
    from bsviz.geometry.casteljau import bezier_curve

    P = np.array(load_json("cao_bezier_cubic.json")["control_points"], float)
    S = bezier_curve(P, np.array([0.4]))[0]
    from bsviz.figures import i18n

    with i18n.choose("en"):
        w = walk("cao-1")
    assert f"({S[0]:.3g}, {S[1]:.3g}) is the curve point S(2/5)" in w.narration[-1]
    assert [t.split(":")[0] for t in w.narration] == ["Level 1", "Level 2", "Level 3"]
    french = walk("cao-1")  # Cao's own language: the decimal comma, coordinates split by « ; »
    x, y = (f"{v:.3g}".replace(".", ",") for v in S)
    assert f"({x}\u00a0;\u00a0{y}) est le point S(2/5) de la courbe" in french.narration[-1]
    assert [t.split("\u00a0:")[0] for t in french.narration] == ["Niveau 1", "Niveau 2", "Niveau 3"]
    shown = visible_texts(frame(french, 3))  # Cao's names P_i^r, no polar label P(0,0,t)
    assert {"P₀", "P₃", "P₀¹", "P₂¹", "P₁²", "P₀³"} <= set(shown)
    assert not [t for t in shown if t.startswith("P(")]


@pytest.mark.parametrize(
    "figure_id",
    [
        "sederberg-5.5",
        "sederberg-5.6",
        "sederberg-5.7",
        "sederberg-5.12",
        "sederberg-5.13",
        "sederberg-5.20",
        "sederberg-5.25",
        "sederberg-5.26",
    ],
)
def test_level_1_steps_highlight_the_control_polygon_edge_they_divide(figure_id):
    """A level-1 point's parents are two control points: its step draws the edge between them
    in the level colour (walk only; the figure keeps its dashed polygon), so the frame shows
    which edge is divided, as deeper levels show their construction lines."""
    w = walk(figure_id)
    parents = [(lay, k) for lay, k in zip(w.scene.layers, w.step_of, strict=True)
               if getattr(lay, "role", None) == "parent_edge"]  # fmt: skip
    level1 = {k for lay, k in zip(w.scene.layers, w.step_of, strict=True)
              if getattr(lay, "role", None) == "construction" and lay.color == LEVEL1}  # fmt: skip
    assert parents and {k for _, k in parents} == level1
    (spec,) = select([figure_id])
    assert not [la for la in spec.make().layers if getattr(la, "role", None) == "parent_edge"]


def test_elevation_walk_titles_fit_one_line():
    """5.21's frames are titled by their panel's letter and degree (the titles ran to 4 lines);
    the intervals, the new points and the check stay in the narration."""
    w = walk("sederberg-5.21")
    for s in range(1, w.count + 1):
        assert len(frame(w, s).title.splitlines()) == 1
    assert [t.split(": ", 1)[1] for t in (w.heading(s) for s in range(1, 5))] == [
        "(a) degree 1", "(b) elevated to degree 2", "(c) degree 2", "(d) elevated to degree 3"
    ]  # fmt: skip
    assert "intervals 0, 1, 0, 2, 0, 1, 0" in w.narration[1] and "pink" in w.narration[1]


def test_degree_elevation_interleaves_zero_intervals_and_keeps_the_curve():
    w = walk("sederberg-5.22")
    assert "knot intervals 1, 2, 1, 1, 2, 1" in w.narration[0]
    assert "intervals 0, 1, 0, 2, 0, 1, 0, 1, 0, 2, 0, 1" in w.narration[1]
    distance = float(w.narration[1].split("largest distance ")[1].rstrip(")"))
    assert distance < 1e-9


def test_derivative_walk_builds_s_f_prime_from_the_slopes_of_the_polygon():
    """Cao FIG. 13 (n = 20, k = 3): the coefficients drawn in step 2 are the text's
    k (f(t_i*) − f(t_{i−1}*))/(t_{i+k} − t_i), which are the slopes of the legs of S_f's control
    polygon; the spline of degree k − 1 they make is S_f' (checked against a centred difference
    of S_f); its error is largest at the clamped ends, |f''(0)| h/6 to a few per cent."""
    from bsviz.figures import i18n
    from bsviz.figures.walks.approximation import derivative_coefficients, df, f
    from bsviz.geometry.basis import basis_functions
    from bsviz.geometry.fit import spline_approximation

    s = spline_approximation(f, degree=3, n=20, interval=(0.0, 1.0))
    T, k, c = s.knots, s.degree, s.coefficients
    at, slopes = derivative_coefficients(s)
    i = np.arange(1, 20)
    assert np.allclose(slopes, k * (c[i] - c[i - 1]) / (T[i + k] - T[i]), rtol=1e-12)
    assert at[0] == 0 and at[-1] == 1 and np.all(np.diff(at) > 0)
    x = np.linspace(0.01, 0.99, 197)
    N = basis_functions(T, k - 1, x)[:, 1:20]  # B_{1,2} … B_{19,2}
    assert np.allclose(N @ slopes, s.derivative(x), atol=1e-12)
    step = 1e-6
    assert np.allclose(s.derivative(x), (s(x + step) - s(x - step)) / (2 * step), atol=1e-6)
    assert s.derivative(np.array([0.0]))[0] == pytest.approx(slopes[0])  # S_f'(0): first leg
    h, worst = s.mesh, abs(df(0.0) - slopes[0])
    assert worst == pytest.approx(4 * np.pi**2 * h / 6, rel=0.01)

    with i18n.choose("en"):
        w = walk("cao-13")
    assert "n = 20, h = 1/17" in w.narration[0]
    assert (
        f"from {slopes[0]:.3g} (i = 1) to {slopes[-1]:.3g} (i = 19)".replace("-", "−")
        in (w.narration[1])
    )
    exact = f"S_f′ = {s.derivative(np.array([0.25]))[0]:.3g} against f′ = −2π = −6.28"
    assert exact.replace("-", "−") in w.narration[2]
    assert f"{worst:.3g} at x = 0 and 1" in w.narration[3]
    french = walk("cao-13")
    assert "maille h\u00a0=\u00a01/17" in french.narration[0]
    assert "de −0,387 (i\u00a0=\u00a01) à 0,387 (i\u00a0=\u00a019)" in french.narration[1]
    roles = [[series.role for p in g.panels for series in p.series] for g in w.frames]
    assert "S_f'" not in roles[0] + roles[1] and "error" not in roles[2]
    assert "derivative_control" not in roles[0]


def test_de_casteljau_of_degree_9_reads_two_levels_at_a_time():
    """Cao FIG. 2's walk: step s names only level s (P₀⁸, inside the magnified region, in the
    magnifier only), draws levels s − 1 half strong and those before it at OLD opacity, never
    uses the polygon's red for a level, and ends in the one result colour."""
    from bsviz.figures.description import Label, Markers, Polyline
    from bsviz.figures.style import CONTROL, LEVEL_COLORS, RESULT
    from bsviz.figures.walks.casteljau import OLD, PREVIOUS, cao_name

    w = walk("cao-2")
    assert w.frames is not None and len(w.frames) == 9
    for s, fr in enumerate(w.frames, start=1):
        named = {
            lay.text
            for lay in fr.layers
            if isinstance(lay, Label) and len(lay.text) == 3 and lay.role != "magnified_label"
        }  # fmt: skip  (the magnifier names its own)
        # step 3 names P₁³: P₀³'s name had no room on its side of the curve
        assert named == (set() if s == 8 else {cao_name(int(s == 3), s)}), s
        drawn = [lay for lay in fr.layers if getattr(lay, "role", "") == "construction_line"]
        assert [lay.opacity for lay in drawn] == [OLD] * max(s - 2, 0) + [PREVIOUS] * (s > 1) + [
            1.0
        ] * (s < 9)
        assert all(lay.color not in (CONTROL, LEVEL_COLORS[0]) for lay in drawn)
    last = w.frames[-1]
    point = next(lay for lay in last.layers if getattr(lay, "role", "") == "curve_point")
    label = next(lay for lay in last.layers if isinstance(lay, Label) and lay.text == "P₀⁹")
    assert isinstance(point, Markers) and point.color == RESULT and label.color == RESULT
    assert not [lay for lay in last.layers if isinstance(lay, Polyline) and lay.color == RESULT]


def test_de_casteljau_of_degree_9_names_each_point_on_its_side_of_the_curve():
    """Cao FIG. 2's walk, steps 4-7: P₀ˢ's name lies off its point on the point's side of the
    curve (step 4's sat across the curve and read as the curve's). Step 3's P₀³ had no room on
    its side (the two levels through it and P₁P₂): that step names P₁³ (test_casteljau_walk)."""
    from bsviz.figures.description import Label
    from bsviz.figures.walks.casteljau import cao_name

    w = walk("cao-2")
    curve = next(lay for lay in w.frames[-1].layers if getattr(lay, "role", "") == "curve")
    q = np.asarray(curve.points, float)[:, :2]
    for s in range(4, 8):
        label = next(
            lay for lay in w.frames[s - 1].layers
            if isinstance(lay, Label) and lay.text == cao_name(0, s)
        )  # fmt: skip
        p = np.asarray(label.position, float)[:2]
        side = p - q[np.argmin(np.linalg.norm(q - p, axis=1))]  # from the curve to the point
        assert np.dot(np.asarray(label.offset, float)[:2], side) > 0, s


@pytest.mark.parametrize("theme", ["light", "dark"])
def test_extraction_de_casteljau_levels_differ_from_every_polygon_of_their_frame(theme):
    """hovey-2.4 step 6: the third level was purple, the colour of element 4's faint Bézier
    polygon under it; no level, nor its faint mix, is now the colour of another polygon."""
    from bsviz.figures import style
    from bsviz.figures.walks import faint_color

    with style.look(theme):
        w = walk("hovey-2.4")
        layers = frame(w, 6).layers
        levels = {la.color for la in layers if getattr(la, "role", None) == "construction_line"}
        others = {la.color for la in layers if getattr(la, "role", None) == "bezier_polygon"}
        assert len(levels) == 3 and others
        themed = {style.themed(c) for c in others}
        for c in levels:
            assert style.themed(c) not in themed and faint_color(c) not in others, (c, others)


def test_extraction_de_casteljau_step_is_magnified_without_leaders():
    """hovey-2.4 step 6: the levels in a view about twice the full one's scale, every level
    point inside it, nothing drawn outside it, and no label needing a leader."""
    w = walk("hovey-2.4")
    full, zoom = w.frames[0].view, w.frames[5].view
    assert (full.xlim[1] - full.xlim[0]) / (zoom.xlim[1] - zoom.xlim[0]) > 1.5
    assert "magnified" in w.narration[5]
    x0, x1, y0, y1 = (*zoom.xlim, *zoom.ylim)
    drawn = [la for la in w.frames[5].layers if hasattr(la, "points") and len(la.points)]
    for layer in drawn:
        P = np.atleast_2d(layer.points)
        assert np.all((P[:, 0] >= x0) & (P[:, 0] <= x1) & (P[:, 1] >= y0) & (P[:, 1] <= y1))
    assert not [la for la in w.frames[5].layers if getattr(la, "role", None) == "leader"]
    assert "C(0.9)" in visible_texts(frame(w, 6))
    # the panel takes the levels’ aspect: no empty band above or below them (a 5 : 3 box left
    # the levels 45 % of its height)
    levels = [la for la in w.frames[5].layers if getattr(la, "role", None) == "construction_line"]
    ys = np.vstack([np.atleast_2d(la.points) for la in levels])[:, 1]
    assert np.ptp(ys) / (y1 - y0) > 0.55, (np.ptp(ys), y0, y1)


def test_interpolation_last_step_has_no_leader():
    w = walk("hovey-3.1")
    assert not [la for la in frame(w, 6).layers if getattr(la, "role", None) == "leader"]


def test_interpolation_last_step_names_a_sample_and_its_knot_in_one_label():
    """hovey-3.1 step 6 drew « Q₀ » and « T₀ » side by side at (0, 0) (read « Q₀ T₀ »), and
    « Q₄ », « T₅ » at (−4, −3); each is now one label « Q₀ = C(T₀) » in the knot's colour,
    nearer its own point than any other sample, and no two labels of one point say Q and T."""
    from bsviz.figures.description import Label
    from bsviz.figures.layout import Frame2D

    w = walk("hovey-3.1")
    scene = frame(w, 6)
    Q = np.array([(0, 0), (3, 4), (-1, 4), (-4, 0), (-4, -3)], float)
    scale = Frame2D.fit(scene.view, scene.size, scene.title).scale
    labels = {la.text: la for la in scene.layers if isinstance(la, Label)}
    for k, t in ((0, 0), (4, 5)):
        la = labels[f"Q{chr(0x2080 + k)} = C(T{chr(0x2080 + t)})"]
        assert la.role == "knot_label"
        assert f"Q{chr(0x2080 + k)}" not in labels and f"T{chr(0x2080 + t)}" not in labels
        centre = np.asarray(la.position[:2], float) + scale * np.asarray(la.offset, float)
        assert np.argmin(np.hypot(*(Q - centre).T)) == k, (la.text, centre)
    assert "T₄" in labels  # a knot that is no sample keeps its name


def test_interpolation_parameters_sit_by_their_names():
    """hovey-3.1 steps 2 and 3: no leader (on main τ₃ took one, at Q₃ among the chords); each
    τ_k either follows its name on the name's line, joined by a comma ("Q₂, τ₂ = 9/17"), or sits
    beside its own sample, nearer it than any other; Q₃'s name is left of its point; step 5
    (the control points) leaves the τ labels out."""
    from bsviz.figures.description import Label
    from bsviz.figures.layout import Frame2D, label_box

    w = walk("hovey-3.1")
    Q = np.array([(0, 0), (3, 4), (-1, 4), (-4, 0), (-4, -3)], float)
    for s in (2, 3, 5):
        scene = frame(w, s)
        leaders = [la for la in scene.layers if getattr(la, "role", None) == "leader"]
        assert not leaders, (s, len(leaders))
        scale = Frame2D.fit(scene.view, scene.size, scene.title).scale
        labels = [la for la in scene.layers if isinstance(la, Label)]

        def centre(la, scale=scale):
            return np.asarray(la.position[:2], float) + scale * np.asarray(la.offset, float)

        names = {la.text: centre(la) for la in labels if la.role == "sample_label"}
        sizes = {la.text: la.size for la in labels if la.role == "sample_label"}
        assert names["Q₃"][0] < Q[3, 0] - 0.3, names["Q₃"]
        taus = [la for la in labels if la.role == "parameter"]
        assert len(taus) == (0 if s == 5 else 5), (s, [la.text for la in taus])
        for la in taus:  # « τ = 9/17 »: the sample k by its parameter's value
            k = ["0", "5/17", "9/17", "14/17", "1"].index(la.text.split("τ = ")[1])
            c = centre(la)
            if la.text.startswith(", "):  # on the name's line, right after it
                name = names[f"Q{'₀₁₂₃₄'[k]}"]
                name_w = label_box(Label(Q[k], f"Q{'₀₁₂₃₄'[k]}", size=sizes[f"Q{'₀₁₂₃₄'[k]}"]))[0]
                start = c[0] - label_box(la)[0] / 2 * scale
                assert abs(c[1] - name[1]) < 1e-6, la.text
                assert 0 < (start - (name[0] + name_w / 2 * scale)) / scale < 8, la.text
            else:
                d = np.hypot(*(Q - c).T)
                assert int(np.argmin(d)) == k, (la.text, d)


def test_extraction_elements_are_named_by_their_polygons_without_leaders():
    """hovey-2.4 steps 2–5 and 7: each element named as Hovey's Fig. 2.6 does, a circled k in
    its colour, nearer its own Bézier polygon than any other element's, with no leader ("element
    2" took one, "element 1" sat on an edge of the original polygon)."""
    from bsviz.figures.description import Label, Polyline
    from bsviz.figures.layout import Frame2D

    def gap(c, P):  # distance from c to the polyline P
        a, b = P[:-1], P[1:]
        t = np.clip(np.einsum("ij,ij->i", c - a, b - a) / np.einsum("ij,ij->i", b - a, b - a), 0, 1)
        return float(np.hypot(*(a + t[:, None] * (b - a) - c).T).min())

    w = walk("hovey-2.4")
    for s in (2, 3, 4, 5, 7):
        scene = frame(w, s)
        assert not [la for la in scene.layers if getattr(la, "role", None) == "leader"], s
        scale = Frame2D.fit(scene.view, scene.size, scene.title).scale
        polygons = [la.points for la in scene.layers
                    if isinstance(la, Polyline) and la.role == "bezier_polygon"]  # fmt: skip
        names = [la for la in scene.layers if isinstance(la, Label) and la.role == "element_label"]
        assert len(names) == len(polygons) == {2: 1, 3: 2, 4: 3}.get(s, 5), s
        for la in names:
            assert la.circled and la.text.isdigit(), la.text
            c = np.asarray(la.position[:2], float) + scale * np.asarray(la.offset, float)
            d = [gap(c, np.asarray(P, float)[:, :2]) for P in polygons]
            assert int(np.argmin(d)) == int(la.text), (s, la.text, d)


@pytest.mark.parametrize("figure_id", ["hovey-2.6", "hovey-2.7"])
def test_periodic_element_steps_show_the_control_points_they_name(figure_id):
    """Each step's narration names control points ("pulled toward P₁ = (1, 1)"): the frame
    shows them, named, at the data's coordinates (Hovey's figure has none)."""
    from bsviz.figures.description import Label

    P = np.array([(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1)], float)
    w = walk(figure_id)
    for s in range(1, w.count + 1):
        named = set(re.findall(r"P[₀-₇]", w.narration[s - 1]))
        assert named, s
        labels = {la.text: la for la in frame(w, s).layers if isinstance(la, Label)}
        for name in named:
            assert name in labels, (s, name)
            k = "₀₁₂₃₄₅₆₇".index(name[1])
            assert np.allclose(labels[name].position[:2], P[k]), (s, name)


def test_interpolation_system_shows_no_nonzero_entry_as_zero():
    """hovey-3.1 step 4: N₀(τ₂) = (1 − 27/28)³ = 1/28³ ≈ 0.0000455 is not zero: it is written
    0.00005, not 0.0000; the zeros of the band are written 0."""
    table = walk("hovey-3.1").frames[3]
    assert table.rows[2][1] == "0.00005"
    cells = [c for row in table.rows for c in row[1:6]]
    assert "0" in cells and not [c for c in cells if c != "0" and not float(c)]
