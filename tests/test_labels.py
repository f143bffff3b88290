"""Labels of plane scenes where they are drawn: the placed result the renderer uses.

The renderer draws a label's text centred at ``Frame2D.fit(view, size, title).to_px(position) +
offset`` and never moves it (``render_scene_2d`` only prepares a scene that was not prepared
where it was described, with the same function). These tests recompute that pixel for every
label of every plane figure and walk, and check its text box (``layout.label_box``): inside the
image (and inside the plot frame when there are axes), apart from every other label, off every
marker and off every polyline.
"""

from __future__ import annotations

import numpy as np
import pytest

from bsviz.app.lessons import all_figures
from bsviz.figures.description import Label, Markers, Panels, Polyline, Scene, View2D
from bsviz.figures.layout import Frame2D, label_box
from bsviz.figures.placement import MAX_KNOT_LABELS, line_obstacles, prepare_scene

# Figures whose dense constructions still defeat the placer (a label still touches a line or
# another label); each is listed in the report of the change that added this test.
STILL_CROWDED: dict[str, str] = {}


def plane_scenes(spec) -> list[Scene]:
    content = spec.make()
    scenes = content.scenes if isinstance(content, Panels) else [content]
    if spec.steps is not None:
        scenes = [*scenes, spec.steps().scene]
    return [s for s in scenes if isinstance(s, Scene) and isinstance(s.view, View2D)]


PLANE = [s.id for s in all_figures() if plane_scenes(s)]


def drawn_boxes(scene: Scene):
    frame = Frame2D.fit(scene.view, scene.size, scene.title)
    out = []
    for layer in scene.layers:
        if isinstance(layer, Label):
            a = np.array(frame.to_px(float(layer.position[0]), float(layer.position[1])))
            c = a + np.asarray(layer.offset, dtype=float)
            out.append((c, np.asarray(label_box(layer)) / 2, layer))
    return frame, out


def problems(scene: Scene) -> list[str]:
    frame, boxes = drawn_boxes(scene)
    W, H = scene.size
    found = []

    def to_px(P):
        P = np.asarray(P, dtype=float)[:, :2]
        return np.column_stack(frame.to_px(P[:, 0], P[:, 1]))

    circles = []
    for layer in scene.layers:
        if isinstance(layer, Markers) and len(layer.points):
            P = to_px(layer.points)
            circles.append((np.column_stack([P, np.full(len(P), layer.size / 2)]), "marker"))
        elif isinstance(layer, Polyline) and layer.role != "leader" and len(layer.points) > 1:
            P = to_px(layer.points)
            if layer.closed:
                P = np.vstack([P, P[:1]])
            circles.append((line_obstacles(P, max(layer.width, 2.0) / 2, 1.0), "line"))
    for i, (c, h, lab) in enumerate(boxes):
        if not (c[0] - h[0] >= 0 and c[0] + h[0] <= W and c[1] - h[1] >= 0 and c[1] + h[1] <= H):
            found.append(f"{lab.text!r} outside the image")
        if scene.view.axes and not (
            frame.x0 <= c[0] - h[0]
            and c[0] + h[0] <= frame.x1
            and frame.y0 <= c[1] - h[1]
            and c[1] + h[1] <= frame.y1
        ):
            found.append(f"{lab.text!r} cut by the plot frame")
        for c2, h2, lab2 in boxes[i + 1 :]:
            if np.all(np.abs(c - c2) < h + h2):
                found.append(f"{lab.text!r} overlaps {lab2.text!r}")
        for circ, kind in circles:
            dx = np.maximum(np.abs(circ[:, 0] - c[0]) - h[0], 0.0)
            dy = np.maximum(np.abs(circ[:, 1] - c[1]) - h[1], 0.0)
            if np.any(np.hypot(dx, dy) < circ[:, 2]):
                found.append(f"{lab.text!r} on a {kind}")
                break
    return found


@pytest.mark.parametrize(
    "figure_id",
    [
        pytest.param(i, marks=pytest.mark.xfail(strict=True, reason=STILL_CROWDED[i]))
        if i in STILL_CROWDED
        else i
        for i in PLANE
    ],
)
def test_drawn_labels_are_inside_apart_and_off_lines_and_markers(figure_id):
    (spec,) = [s for s in all_figures() if s.id == figure_id]
    found = [p for scene in plane_scenes(spec) for p in problems(scene)]
    assert not found, f"{figure_id}: " + "; ".join(found[:6])


def test_every_plane_figure_is_prepared_where_it_is_described():
    for spec in all_figures():
        for scene in plane_scenes(spec):
            assert scene.prepared, spec.id
            assert all(la.placed for la in scene.layers if isinstance(la, Label)), spec.id
            assert prepare_scene(scene) is scene  # the renderer's call moves nothing


def _scene(labels, markers=(), lines=(), axes=True):
    layers = [Polyline(np.asarray(p, float), width=4.0) for p in lines]
    layers += [Markers(np.asarray(markers, float).reshape(-1, 2), size=14)] if len(markers) else []
    layers += labels
    return Scene(layers, View2D((0.0, 10.0), (0.0, 10.0), axes=axes), size=(600, 600))


def test_coincident_labels_of_one_role_are_merged():
    p = np.array([5.0, 5.0])
    labels = [
        Label(p, "T₀", role="knot_label", offset=(20, 0)),
        Label(p, "T₉", role="knot_label", offset=(20, 0)),
        Label(p, "P₀", role="control_label", offset=(-20, 0)),
    ]
    texts = sorted(la.text for la in prepare_scene(_scene(labels)).layers if isinstance(la, Label))
    assert texts == ["P₀", "T₀ = T₉"]


def test_end_labels_keep_their_whole_text_inside_the_frame():
    """A long label at the frame's corner is kept inside with its full width (no spine cut)."""
    labels = [Label(np.array([0.0, 0.0]), "a long label text", offset=(-30, -30))]
    scene = prepare_scene(_scene(labels))
    assert not problems(scene)


def test_a_label_is_not_struck_through_by_a_line():
    """The preferred spot lies on a horizontal line: the label moves off it."""
    line = [[0.0, 6.0], [10.0, 6.0]]
    labels = [Label(np.array([5.0, 5.0]), "Q", direction=(0.0, 1.0), distance=10.0)]
    scene = prepare_scene(_scene(labels, lines=[line]))
    assert not problems(scene)


def test_the_checker_sees_a_label_struck_through_or_cut():
    """The checks above can fail: a label placed on a line and half outside is reported."""
    line = [[0.0, 5.0], [10.0, 5.0]]
    lab = Label(np.array([0.0, 5.0]), "Q", placed=True)
    scene = _scene([lab], lines=[line])
    scene.prepared = True
    found = problems(scene)
    assert any("on a line" in f for f in found) and any("plot frame" in f for f in found)


def test_knot_labels_on_a_dense_curve_are_thinned():
    P = np.column_stack([np.linspace(1, 9, 60), np.full(60, 5.0)])
    labels = [Label(p, f"T{i}", role="knot_label", offset=(0, 20)) for i, p in enumerate(P)]
    scene = prepare_scene(_scene(labels))
    kept = [la.text for la in scene.layers if isinstance(la, Label)]
    assert len(kept) == MAX_KNOT_LABELS and kept[0] == "T0" and kept[-1] == "T59"


def test_a_hundred_labels_around_a_spiral_are_all_apart():
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent.parent / "benchmarks"))
    from bench_labels import spiral_scene

    scene = prepare_scene(spiral_scene(100))
    assert not [p for p in problems(scene) if "overlaps" in p or "outside" in p]


def test_panels_leave_no_gap_beside_a_narrow_panel():
    """A page of panels (sederberg-5.22, 5.24): each column as wide as its widest panel, each
    row as tall as its tallest, a narrower panel centred in its column, every panel at its
    row's top, PANEL_EDGE at the page's left and right (equal cells left a 180-px gap beside
    5.22's panel (a))."""
    from bsviz.figures.layout import PANEL_EDGE, panel_layout

    width, height, corners = panel_layout([(100, 50), (300, 80)], 2)
    assert (width, height) == (400 + 2 * PANEL_EDGE, 80)
    assert corners == [(PANEL_EDGE, 0), (PANEL_EDGE + 100, 0)]
    width, height, corners = panel_layout([(100, 50), (300, 80), (60, 40)], 2)
    assert (width, height) == (400 + 2 * PANEL_EDGE, 120)
    assert corners[2] == (PANEL_EDGE + 20, 80)  # centred under the 100-px panel
    width, _, corners = panel_layout([(959, 600), (959, 600)], 2)  # sederberg-5.8
    assert width == 1920 and corners[0] == (1, 0)  # the edge stops at the projector's width


def test_y_axis_title_clears_a_tick_label_level_with_it():
    """The y title (turned, font 15) keeps 8 px from a tick label beside it (hovey-2.4 step 6 drew
    "y" touching "55"); a tick label above or below it leaves it at its usual place."""
    from bsviz.figures.layout import YLABEL_OFFSET, text_size, ylabel_x

    x0, cy = 90.0, 400.0
    assert ylabel_x(x0, cy, "y", [("50", 300.0), ("60", 500.0)]) == x0 - YLABEL_OFFSET
    x = ylabel_x(x0, cy, "y", [("55", cy + 3)])
    tick_left = x0 - 12 - text_size("55", 13)[0]
    assert tick_left - (x + text_size("y", 15)[1] / 2) >= 8 - 1e-9
    assert x < x0 - YLABEL_OFFSET
