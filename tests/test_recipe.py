"""One recipe per figure: the id comes from the source, the data files are recorded as they are
read, and a figure that returns its construction has a walk."""

from __future__ import annotations

import json
import shutil

from bsviz.app.cache import figure_key
from bsviz.app.lessons import all_figures, select
from bsviz.figures import Source, figure, recipe
from bsviz.figures.description import Scene, View2D, Walk
from bsviz.figures.sketch import Sketch


def fresh(spec):
    """The same figure, as if nothing had run it yet."""
    return type(spec)(**{**spec.__dict__, "reads": None, "drawn_walk": None})


def test_the_id_is_the_source():
    for spec in all_figures():
        assert spec.id == f"{spec.source.document}-{spec.source.figure}"


def test_data_files_are_recorded_when_read():
    (spec,) = select(["hovey-2.1"])
    assert fresh(spec).data_files == ("Piegl_Fig3p1.json",)
    (three,) = select(["sederberg-5.3"])
    assert fresh(three).data_files == ("sederberg_cubic.json",)
    (graph,) = select(["hovey-1.1"])
    assert fresh(graph).data_files == ()  # computed from eq. 1.7, reads nothing
    assert all(isinstance(s.data_files, tuple) for s in all_figures())


def test_the_cache_key_follows_a_data_file_the_figure_reads(tmp_path, monkeypatch):
    data = tmp_path / "data"
    shutil.copytree(recipe.data_dir(), data)
    monkeypatch.setattr(recipe, "data_dir", lambda: data)
    (spec,) = select(["hovey-2.1"])
    spec = fresh(spec)
    key = figure_key(spec)
    other = data / "Piegl_Fig3p2.json"  # read by hovey-2.2, not by this figure
    other.write_text(other.read_text() + "\n")
    assert figure_key(spec) == key
    path = data / "Piegl_Fig3p1.json"
    path.write_text(json.dumps(json.loads(path.read_text()), indent=2))
    assert figure_key(spec) != key


def test_a_figure_returning_its_construction_has_a_walk():
    def drawn(steps: int):
        sk = Sketch(View2D(xlim=(0, 1), ylim=(0, 1), axes=False), (200, 200))
        for k in range(steps):
            sk.begin_step(f"step {k + 1}")
            sk.points([0.5, 0.5], "red")
        return sk

    with_steps = figure("t", "c", Source("extra", "walked"))(lambda: drawn(2)).__bsviz_figure__
    assert with_steps.id == "extra-walked"
    assert isinstance(with_steps.make(), Scene)
    walk = with_steps.steps()
    assert isinstance(walk, Walk) and walk.count == 2
    without = figure("t", "c", Source("extra", "plain"))(lambda: drawn(0)).__bsviz_figure__
    assert without.steps is None
    walks = {s.id for s in all_figures() if s.steps is not None}
    walked = [5, 6, 7, 12, 13, 18, 19, 20, 25, 26]  # the constructions drawn step by step
    assert walks >= {f"sederberg-5.{n}" for n in walked}
    from test_walks_all import COUNTS  # and those declared in bsviz/figures/walks

    assert walks == set(COUNTS)
