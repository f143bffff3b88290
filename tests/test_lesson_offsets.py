"""Lessons state where a point's name goes as a preferred direction, never as pixels (issue #10:
labels are "placed once, where the figure is described ... Lessons state a preferred direction,
not pixel offsets"). The placer (``bsviz.figures.placement``) finds the spot.

Read from the lessons' source, since a label's ``offset`` after placement is always pixels: no
``Label(..., offset=...)`` and no assignment to a label's ``.offset`` in ``lessons/*.py``. The
one exemption is a key row's text (``role="key_label"``, ``placed=True``: cao-8's key, its text
set beside its sample line), which names no point; a note (``note()``: ``placed=True``,
centred on the data point chosen for it) has no offset at all.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

LESSONS = sorted((Path(__file__).parent.parent / "lessons").glob("*.py"))
#: label roles whose text is a placed row of its own, not a point's name: it may be set in pixels
TEXT_ROWS = {"key_label"}
#: lessons not converted yet, with the reason: hovey-2.6/2.7's circled element numbers are 30 px
#: toward the loop's centre (a legacy offset the placer reads as a direction and a gap of
#: 30 px minus the box's reach); a direction with one gap moves them 1–3 px (hovey5's lesson)
NOT_YET: dict[str, list[str]] = {}


def _keyword(call: ast.Call, name: str):
    return next((k.value for k in call.keywords if k.arg == name), None)


def pixel_offsets(source: str) -> list[str]:
    """Where ``source`` sets a point label's pixel offset: ``line: what``."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Call):
            f = node.func
            name = getattr(f, "id", None) or getattr(f, "attr", "")
            offset = _keyword(node, "offset")
            if name in {"Label", "label"} and offset is not None:
                role, placed = _keyword(node, "role"), _keyword(node, "placed")
                row = isinstance(role, ast.Constant) and role.value in TEXT_ROWS
                fixed = isinstance(placed, ast.Constant) and placed.value is True
                if not (row and fixed):
                    found.append(f"{node.lineno}: {name}(..., offset={ast.unparse(offset)})")
        elif isinstance(node, ast.Assign | ast.AugAssign):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            for t in targets:
                for leaf in t.elts if isinstance(t, ast.Tuple) else [t]:
                    if isinstance(leaf, ast.Attribute) and leaf.attr == "offset":
                        found.append(f"{node.lineno}: {ast.unparse(leaf)} = ...")
    return sorted(found, key=lambda s: int(s.split(":")[0]))


@pytest.mark.parametrize("path", LESSONS, ids=lambda p: p.name)
def test_lessons_set_no_pixel_offsets_on_point_labels(path):
    """cao-2's P₆ at (−36, +12) px and its moved-point note at (−270, 8), cao-8's P₀, t₀ = … = t₃,
    t₅ and t₈ (``lab.offset = ...``, ``placed_by_hand``) were; hovey-2.6/2.7's element numbers
    still are (:data:`NOT_YET`)."""
    found = pixel_offsets(path.read_text(encoding="utf-8"))
    assert found == NOT_YET.get(path.name, []), path.name


def test_the_check_sees_every_form_of_a_pixel_offset():
    """The forms the lessons used, and the key row it lets through."""
    source = "\n".join(
        [
            "a = Label(p, 'P₆', offset=(-36.0, 12.0))",
            "lab.offset = (-28.0, 22.0)",
            "lab.offset, lab.placed = offsets[lab.text], True",
            "sk.label(q, 'x', offset=off)",
            "b = Label(p, 'key', offset=(h, 0.0), role='key_label', placed=True)",
            "c = Label(p, 'P₀', direction=(-1.0, 0.3), distance=24.0)",
        ]
    )
    assert [s.split(":")[0] for s in pixel_offsets(source)] == ["1", "2", "3", "4"]


def _gap(label) -> float:
    """Pixels between a placed label's point and its text box, along the line between them."""
    import numpy as np

    from bsviz.figures.layout import label_box

    off = np.asarray(label.offset, dtype=float)
    d = float(np.linalg.norm(off))
    if d < 1e-9:
        return 0.0
    u, half = off / d, np.asarray(label_box(label)) / 2
    reach = min(h / abs(c) if abs(c) > 1e-9 else np.inf for h, c in zip(half, u, strict=True))
    return d - reach


@pytest.mark.parametrize("figure_id", ["cao-2", "cao-8"])
def test_cao_names_found_by_the_placer_sit_near_their_points_without_leaders(figure_id):
    """With no hand offsets the placer's finer scan finds the spots a 3–4 px scan found by hand:
    cao-8's t₀ = … = t₃ and t₈ took leaders (53, 56 px out) from the 16 directions alone, cao-2's
    P₆ and cao-8's t₅ sat 36–39 px out; every point and knot name is now within 30 px."""
    from bsviz.app.lessons import select
    from bsviz.figures.description import Label, Polyline
    from bsviz.figures.placement import prepare_scene

    (spec,) = select([figure_id])
    scene = prepare_scene(spec.make())
    assert not [la for la in scene.layers if isinstance(la, Polyline) and la.role == "leader"]
    names = [
        la
        for la in scene.layers
        if isinstance(la, Label) and la.role in {"control_label", "knot_label"}
    ]
    assert len(names) >= 10
    far = {la.text: round(_gap(la), 1) for la in names if _gap(la) > 30.0}
    expected = {"P₂": 38.1, "P₅": 38.1} if figure_id == "cao-2" else {"t₉": 33.3}
    assert far == expected  # P₂, P₅ (cao-2) and t₉ (cao-8) as before: no nearer spot in 60°
