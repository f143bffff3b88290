"""``bsviz walk --list``: the figures with a walkthrough and their step counts."""

import os
import re
import subprocess
import sys

from bsviz.app.lessons import all_figures
from bsviz.app.walk import walk_of, walks


def bsviz(*args):
    env = dict(os.environ, COLUMNS="160")
    return subprocess.run(
        [sys.executable, "-m", "bsviz.app.cli", *args],
        capture_output=True,
        text=True,
        timeout=300,
        env=env,
    )


def test_walks_are_the_figures_with_steps():
    found = walks(all_figures())
    assert [s.id for s, _ in found] == [f.id for f in all_figures() if f.steps is not None]
    assert all(count == walk_of(spec).count > 0 for spec, count in found)


def test_walk_list_prints_every_walk_with_its_step_count():
    proc = bsviz("walk", "--list")
    assert proc.returncode == 0, proc.stderr
    rows = dict(re.findall(r"^\W*(\S+-[\d.]+)\s*\W\s*(\d+)\s", proc.stdout, re.M))
    expected = {spec.id: str(count) for spec, count in walks(all_figures())}
    assert rows == expected
    assert f"{len(expected)} walkthroughs" in proc.stdout


def test_walk_without_id_or_with_both_is_one_line_exit_2():
    for args, message in [
        ((), "walk needs a figure id; 'bsviz walk --list' shows the figures with steps"),
        (("sederberg-5.6", "--list"), "walk --list takes no figure id"),
    ]:
        proc = bsviz("walk", *args)
        assert proc.returncode == 2
        assert proc.stderr.strip() == f"bsviz: error: {message}"
