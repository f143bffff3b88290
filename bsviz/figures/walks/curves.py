"""Walks of curve figures: interpolation (Hovey Fig. 3.1), periodic elements (Fig. 2.6)."""

from __future__ import annotations

import dataclasses
from fractions import Fraction

import numpy as np

from bsviz.figures.description import FigureSpec, Label, Markers, Polyline, Table, Walk
from bsviz.figures.layout import subscript as sub
from bsviz.figures.placement import prepare_scene
from bsviz.figures.polar import SUBSCRIPT_LABEL
from bsviz.figures.recipe import load_json
from bsviz.figures.style import CONTROL, SAMPLE, TEXT
from bsviz.figures.walks import NB, faint_color, fraction_text, held, scene_frames, walk_for
from bsviz.geometry.basis import basis_functions
from bsviz.geometry.fit import fit_knots, interpolate, sample_parameters


def _point(p) -> str:
    """``(−1/2, 1)``: exact fractions, with a minus sign, not a hyphen."""
    text = ", ".join(fraction_text(round(float(v), 9), 100) for v in p)
    return "(" + text.replace("-", "−") + ")"


def _entry(v: float) -> str:
    """A matrix entry of eq. 3.4 to four decimals; a non-zero one that rounds to 0.0000 with
    the digit that shows it is not zero (N₀(9/17) = (1/28)³ = 0.00005), a zero as ``0``."""
    if not v:
        return "0"
    digits = 4
    while not float(f"{v:.{digits}f}") and digits < 12:
        digits += 1
    return f"{v:.{digits}f}"


def _decimal(p) -> str:
    text = ", ".join(f"{float(v):.2f}".replace("-0.00", "0.00") for v in p)
    return "(" + text.replace("-", "−") + ")"


STEP_2_ONLY = ("chord", "chord_length", "parameter")
#: The step that solves for the control points: from it on the τ labels are left out.
SOLVED = 5
#: Pixels between a sample's name and the ", τₖ = …" after it (the placer keeps labels 4 apart).
BESIDE_GAP = 4.05
#: Pixels a τ label beside its name keeps from its own sample's point (the diamond's half size).
SAMPLE_CLEAR = 16.0
#: Q₃'s name left of its point, in the room the chords leave free, beyond the P₂P₃ edge that
#: passes 0.35 units left of it: at the placer's first ring (a gap of 19 px) it fitted only
#: to the right, among the chords, where its τ label then needed a leader.
NAME_SIDE = {3: ((-1.0, 0.6), 32.0)}
#: The side of a sample shared by a knot where the last step's « Q₄ = C(T₅) » goes: Q₄'s end
#: of the curve rises from it, so right of it is free (its outward side is the plot's edge)
SHARED_SIDE = {4: (1.0, 0.0)}


def _named_parameters(scene, step_of: list[int], last: int):
    """The walk's labels placed once, in rounds. First every label but the parameters, against
    everything drawn. Then each τ_k label right after its sample's name, on its line and joined
    by a comma ("Q₂, τ₂ = 9/17", anchored at the name's placed centre), against what is drawn
    while it is shown (steps 2 to ``last`` − 1: not the control polygon and curve of the steps
    from ``last`` on, which leave it out) and the first round's labels. A τ label whose line
    would run over its own sample (the name is left of it) is placed beside the sample instead;
    one the placer moved off the name's line loses its comma and is placed again near the name
    (under it), clear of those kept."""
    from bsviz.figures.layout import Frame2D, label_box

    def is_tau(la):
        return isinstance(la, Label) and la.role == "parameter"

    def at(la):
        return tuple(map(float, np.asarray(la.position, float)[:2]))

    layers = scene.layers
    first = [k for k, la in enumerate(layers) if not is_tau(la)]
    a, a_steps = prepare_scene(
        dataclasses.replace(scene, layers=[layers[k] for k in first]), [step_of[k] for k in first]
    )
    scale = Frame2D.fit(a.view, a.size, a.title).scale  # data units per pixel
    names = {at(la): la for la in a.layers if isinstance(la, Label) and la.role == "sample_label"}

    def near_name(la, comma: bool):
        name = names[at(la)]
        centre = np.asarray(name.position[:2], float) + scale * np.asarray(name.offset, float)
        if not comma:  # under the name
            return dataclasses.replace(la, position=centre, direction=(0.0, -1.0),
                                       offset=(0.0, 0.0), distance=label_box(name)[1] / 2
                                       + BESIDE_GAP)  # fmt: skip
        return dataclasses.replace(la, text=", " + la.text, position=centre, direction=(1.0, 0.0),
                                   offset=(0.0, 0.0), distance=label_box(name)[0] / 2
                                   + BESIDE_GAP)  # fmt: skip

    def over_sample(la, sample) -> bool:
        """Whether ``la`` (beside its name) would cover ``sample`` (±SAMPLE_CLEAR px)."""
        w, h = label_box(la)
        dx, dy = (np.asarray(sample, float) - np.asarray(la.position[:2], float)) / scale
        start = la.distance  # pixels right of the name's centre where the box starts
        inside = start - SAMPLE_CLEAR < dx < start + w + SAMPLE_CLEAR
        return inside and abs(dy) < h / 2 + SAMPLE_CLEAR

    def kept(la) -> bool:
        """Whether the placer left a τ label where it was wanted, on its name's line."""
        want = la.distance + label_box(la)[0] / 2
        return abs(la.offset[0] - want) < 0.5 and abs(la.offset[1]) < 0.5

    shown = [la for la, st in zip(a.layers, a_steps, strict=True)
             if st < last and getattr(la, "role", None) != "leader"]  # fmt: skip
    taus = [la for la in layers if is_tau(la)]
    wanted = [near_name(la, True) for la in taus]
    # a name set left of its sample (NAME_SIDE) has its sample on its line: the τ label goes
    # beside the sample (at SUBSCRIPT_LABEL, Q₃'s name pushed its τ label off the line)
    left = {
        at(la)
        for la in layers
        if getattr(la, "role", None) == "sample_label" and la.direction is not None
    }  # fmt: skip  (only NAME_SIDE's names have one)
    covers = [over_sample(w, at(la)) or at(la) in left for w, la in zip(wanted, taus, strict=True)]
    # beside its sample, on the side of the other samples (its name is on the free side)
    at_sample = [dataclasses.replace(la, direction=(1.0, 0.1), distance=8.0)
                 for la, c in zip(taus, covers, strict=True) if c]  # fmt: skip
    beside = [w for w, c in zip(wanted, covers, strict=True) if not c]
    b = prepare_scene(dataclasses.replace(scene, layers=shown + beside, size=a.size))
    good = [la for la in b.layers if is_tau(la) and kept(la)]
    kept_texts = {la.text for la in good}
    moved = [near_name(la, False) for la, c in zip(taus, covers, strict=True)
             if not c and ", " + la.text not in kept_texts]  # fmt: skip
    b = prepare_scene(
        dataclasses.replace(scene, layers=shown + good + at_sample + moved, size=a.size)
    )
    # the τ labels and any leader the last round drew (its fixed labels have none): step 2
    new = [la for la in b.layers if is_tau(la) or getattr(la, "role", None) == "leader"]
    return dataclasses.replace(a, layers=[*a.layers, *new]), [*a_steps, *[2] * len(new)]


def _one_name_a_point(last, Q):
    """The last step with one label where a knot's point is a sample: « Q₀ = C(T₀) » (the
    curve passes through the sample at its parameter, eq. 3.1) in the knot's colour, instead
    of the names « Q₀ » and « T₀ » side by side at one point, which read « Q₀ T₀ ». The merged
    label is placed against the labels kept where they were, on the free side of the curve's
    end (``direction``: ``SHARED_SIDE``); the control point's name there (P₀ = Q₀ at a clamped
    end) is placed again after it."""
    layers = list(last.layers)
    merged, moved = [], []
    for la in [la for la in layers if getattr(la, "role", None) == "knot_label"]:
        at = np.asarray(la.position, float)[:2]
        k = next((k for k, q in enumerate(Q) if np.allclose(q, at, atol=1e-9)), None)
        if k is None:
            continue
        here = [x for x in layers if isinstance(x, Label)
                and np.allclose(np.asarray(x.position, float)[:2], at, atol=1e-9)]  # fmt: skip
        layers = [x for x in layers if all(x is not h for h in here)]
        direction = SHARED_SIDE.get(k, None)
        merged.append(dataclasses.replace(la, text=f"Q{sub(k)} = C({la.text})", placed=False,
                                          direction=direction))  # fmt: skip
        moved += [dataclasses.replace(x, placed=False, offset=(0.0, 0.0), direction=(0.0, -1.0))
                  for x in here if x.text.startswith("P")]  # fmt: skip
    if not merged:
        return last
    return prepare_scene(dataclasses.replace(last, layers=layers + merged + moved, prepared=False))


@walk_for("hovey-3.1")
def interpolation_walk(spec: FigureSpec) -> Walk:
    """Chord parameters (eq. 3.7), averaged knots (eq. 3.13), the system N P = Q (eq. 3.4–3.5),
    the curve through the samples."""
    scene = spec.make()
    cfg = load_json("Piegl_Ex9p1.json")
    Q = np.array(cfg["samples"], float)
    p = int(cfg["degree_t"])
    n = len(Q)
    tau = sample_parameters(Q, "chord")
    T = fit_knots(tau, p, n, "average")
    curve = interpolate(Q, p)
    chords = np.hypot(*np.diff(Q, axis=0).T)
    total = chords.sum()
    tau_f = [Fraction(0)]
    for c in chords:
        tau_f.append(tau_f[-1] + Fraction(fraction_text(c)) / Fraction(fraction_text(total)))
    inner = [Fraction(fraction_text(k)) for k in T[p + 1 : -(p + 1)]]
    tau_text = ", ".join(str(x) for x in tau_f)
    knot_text = ", ".join(str(x) for x in inner)

    role_step = {"samples": 1, "sample_centres": 1, "polygon": 5, "control_points": 5}
    layers, step_of = [], []
    for layer in scene.layers:
        role = getattr(layer, "role", None)
        if role == "knot_label":  # T₀, T₄, T₅ beside the walk's names, their subscripts as tall
            layer = dataclasses.replace(layer, size=SUBSCRIPT_LABEL, placed=False)  # as the ticks
        layers.append(layer)
        step_of.append(role_step.get(role, 6))  # the curve, its knots and their labels: last
    center = Q.mean(axis=0)

    def add(layer, s):
        layers.append(layer)
        step_of.append(s)

    P = curve.control_points
    # P₀ lies on Q₀ and T₀: placed first, it gets the room beside them (placed last, 45 px off
    # with a leader); the other P_j, clear of the samples, last
    add(Label(P[0], "P₀", CONTROL, SUBSCRIPT_LABEL, (22, 18)), 5)
    for k, q in enumerate(Q):
        out = q - center
        out = 34 * out / (np.linalg.norm(out) or 1.0)
        offset = (float(out[0]), float(out[1]))
        name = Label(q, f"Q{sub(k)}", TEXT, SUBSCRIPT_LABEL, offset, role="sample_label")
        if k in NAME_SIDE:
            direction, gap = NAME_SIDE[k]
            name = dataclasses.replace(name, direction=direction, distance=gap)
        add(name, 1)
    for k in range(n - 1):  # step 2: the chords and their lengths
        add(Polyline(Q[k : k + 2], SAMPLE, 1.5, True, role="chord"), 2)
        add(Label(Q[k : k + 2].mean(axis=0), fraction_text(chords[k]), SAMPLE, 15, (0, -18),
                  role="chord_length"), 2)  # fmt: skip
    for k, q in enumerate(Q):
        out = q - center
        out = 34 * out / (np.linalg.norm(out) or 1.0)
        inward = -1.6 * out if k not in (0, n - 1) else np.array([60.0, 0.0])
        # its own role: a point's name and its parameter are two labels, never "Q₂ = τ₂"
        offset = (float(inward[0]), float(inward[1]))
        # « τ = 5/17 » beside (or under) its sample's name: no subscript, which at a label's
        # size is smaller than the tick digits, and at SUBSCRIPT_LABEL crowds the chords
        add(Label(q, f"τ = {tau_f[k]}", TEXT, 15, offset, role="parameter"), 2)
    for j, pj in enumerate(P[1:], start=1):  # away from the polygon's middle: P₃'s name
        out = pj - P.mean(axis=0)  # goes below it, not up beside Q₃'s
        out = 22 * out / (np.linalg.norm(out) or 1.0)
        add(Label(pj, f"P{sub(j)}", CONTROL, SUBSCRIPT_LABEL, (float(out[0]), float(out[1]))), 5)
    box = np.array([scene.view.xlim[1] - 0.5, scene.view.ylim[0] + 0.6])
    add(Label(box, f"T = {{0×4, {knot_text}, 1×4}}", TEXT, 16, (-150, 0)), 3)
    count = 6
    # every label placed once, against everything the walk will draw: a label stays where it
    # is from step to step (each step placed on its own moved τ₂ and Q₃ as the P_j came in);
    # the τ labels last, each after its sample's name or beside it (_named_parameters)
    full, step_of = _named_parameters(type(scene)(layers, scene.view, scene.size), step_of, SOLVED)
    frames = scene_frames(full, step_of, count)

    def without(roles, s):
        """Frame ``s`` with the layers of ``roles`` (and step 2's leaders) left out."""
        keep = [
            k
            for k, (la, st) in enumerate(zip(full.layers, step_of, strict=True))
            if not (getattr(la, "role", None) in roles or st == 2 and la.role == "leader")
        ]
        cut = type(full)([full.layers[k] for k in keep], full.view, full.size, prepared=True)
        return scene_frames(cut, [step_of[k] for k in keep], count)[s - 1]

    # the control points' step leaves out the τ labels, which steps 2–4 use (placed against
    # what those steps draw, they would crowd P₀'s name); the last step shows what it states:
    # the curve through the named samples, its control points and knots, without step 2's
    # chords, their lengths and the τ labels, so nothing faint is left around Q_k
    frames[SOLVED - 1] = without(("parameter",), SOLVED)
    frames[-1] = _one_name_a_point(without(STEP_2_ONLY, count), Q)

    N = basis_functions(T, p, tau)
    # rows named by their parameter, columns by j (« τ₁ = 5/17 », « N₀(τ) » set subscripts
    # 10 px tall beside the 18-px digits of the entries); the title says what a cell holds
    rows = [
        [f"τ = {tau_f[k]}", *[_entry(N[k, j]) for j in range(n)]] + [_point(q)]
        for k, q in enumerate(Q)
    ]
    header = ["", *[f"j = {j}" for j in range(n)], "Q"]
    frames[3] = Table(
        header,
        rows,
        highlight={
            (k, j + 1): CONTROL for k in range(n) for j in range(n) if N[k, j] and abs(k - j) <= 1
        },
    )

    narration = [
        "The five samples Q₀…Q₄ = " + ", ".join(_point(q) for q in Q) + " to interpolate",
        "Chord lengths "
        + " + ".join(fraction_text(c) for c in chords)
        + f" = {fraction_text(total)}"
        f": τ = {{{tau_text}}} (eq. 3.7)",
        f"Averaged knots (eq. 3.13): T{sub(p + 1)} = ({' + '.join(map(str, tau_f[1 : p + 1]))})/{p}"
        f" = {knot_text}, so T = {{0×4, {knot_text}, 1×4}}",
        f"The banded system N P = Q (eq. 3.4): row k holds N_j^{p}(τ_k); "
        f"at most {p + 1} non-zeros a row",
        "Solving it gives the control points P₀…P₄ = " + ", ".join(_decimal(pj) for pj in P),
        "The curve C(t) = Σ Nⱼ(t) Pⱼ passes through every Qₖ at τₖ: "
        f"C({tau_f[1]}) = {_point(curve(np.array([tau[1]]))[0])}",
    ]
    # the frame titles without subscripts (at the title's size one is 15 px tall, under the
    # 19-px tick digits): the samples and control points by their coordinates
    titles = [
        "The five samples to interpolate: " + ", ".join(_point(q) for q in Q),
        narration[1],
        f"Averaged knots (eq. 3.13): the{NB}inner{NB}knot "
        f"({' + '.join(map(str, tau_f[1 : p + 1]))})/{p} = {knot_text}, "
        f"so T = {{0×4, {knot_text}, 1×4}}",
        f"The banded system N P = Q (eq. 3.4): in row τ, column j, the cubic basis function "
        f"j at τ; at most {p + 1} non-zeros a row",
        "Solving it gives the control points " + ", ".join(_decimal(pj) for pj in P),
        "The curve passes through every sample at its parameter: "
        f"C({tau_f[1]}) = {_point(curve(np.array([tau[1]]))[0])}",
    ]
    # τ₁'s label as placed: ", τ = 5/17" when it follows Q₁'s name
    tau_1 = next(la.text for la in full.layers if getattr(la, "role", None) == "parameter"
                 and la.text.endswith(f"τ = {tau_f[1]}"))  # fmt: skip
    results = [
        [],
        [tau_1],
        [f"T = {{0×4, {knot_text}, 1×4}}"],
        [],
        ["P₀", "control_points"],
        ["curve", "knots"],
    ]
    return Walk(frames[-1], [], narration, frames=frames, results=results, titles=titles)


#: Opacity of the control polygon behind the periodic elements' walks.
BACKDROP = 0.4


@walk_for("hovey-2.6", "hovey-2.7")
def elements_walk(spec: FigureSpec) -> Walk:
    """One periodic modified Bézier element a step (eq. 1.22), its ends computed."""
    from bsviz.figures.config import read_points_csv
    from bsviz.figures.recipe import data_path

    scene = spec.make()
    P = read_points_csv(data_path("circle-points.csv"))
    N = len(P)
    step_of, k_line, k_label = [], 0, 0
    for layer in scene.layers:
        if getattr(layer, "role", None) == "element":
            k_line += 1
            step_of.append(k_line)
        else:
            k_label += 1
            step_of.append(k_label)
    elements = [layer.points for layer in scene.layers if getattr(layer, "role", None) == "element"]
    narration, titles = [], []
    for k, points in enumerate(elements):
        a, b = points[0], points[-1]  # the element's ends, as the geometry computed them
        j, m = (k + 1) % N, (k + 2) % N
        # the frame titles name the points by their coordinates only: a subscript there (P₀)
        # is smaller than the tick digits; the narration and the frame's labels name them
        if spec.id == "hovey-2.6":
            middle = _point(points[len(points) // 2])
            narration.append(
                f"Element {k} runs from (P{sub(k)} + P{sub(j)})/2 = {_point(a)} to "
                f"(P{sub(j)} + P{sub(m)})/2 = {_point(b)}, pulled toward P{sub(j)} = "
                f"{_point(P[j])}; its middle is {middle}"
            )
            titles.append(
                held(f"Element {k} runs") + " " + held(f"from {_point(a)} to {_point(b)},")
                + " " + held(f"pulled toward the control point {_point(P[j])};") + " "
                + held(f"its middle is {middle}")
            )  # fmt: skip
        else:
            narration.append(
                f"Element {k} is the side from P{sub(k)} = {_point(a)} to P{sub(j)} = {_point(b)}"
            )
            titles.append(
                f"Element {k} is the{NB}polygon’s{NB}side from {_point(a)} to {_point(b)}"
            )
    # the control points the narration names, faint in the background of every step (Hovey's
    # figure leaves them out; "pulled toward P₁ = (1, 1)" needs them); no polygon: its sides
    # would lie on the straight elements (element 3's red under the polygon's red)
    background = [Markers(P, CONTROL, 11.0, True, "control_points", opacity=BACKDROP)]
    name_color = faint_color(CONTROL, keep=0.7)
    for j, pj in enumerate(P):
        out = 32 * pj / (np.linalg.norm(pj) or 1.0)  # clear of its ring at SUBSCRIPT_LABEL
        offset = (float(out[0]), float(out[1]))
        background.append(
            Label(pj, f"P{sub(j)}", name_color, SUBSCRIPT_LABEL, offset, role="control_label")
        )  # its subscript as tall as the tick digits
    scene, step_of = prepare_scene(
        dataclasses.replace(scene, layers=[*background, *scene.layers], prepared=False),
        [0] * len(background) + step_of,
    )
    frames = scene_frames(scene, step_of, N)
    results = [[str(k)] for k in range(N)]
    return Walk(frames[-1], [], narration, frames=frames, results=results, titles=titles)
