"""Time the build of every figure: cold and warm, ``--jobs 1`` and ``--jobs 2``.

Each build runs ``bsviz build`` in a subprocess into a fresh folder (cold) and then again into the
same folder (warm: nothing changed, nothing rendered). Printed: wall time, the peak resident
memory of the build and its workers (``ru_maxrss`` of the children), the CPU seconds of the
figures (what each worker process spent building its figures, llvmpipe's rendering threads
included: the number to compare on a shared machine), and the ten slowest figures with the
seconds and CPU seconds the build cache recorded for each. With ``--profile`` a ``--jobs 1``
build runs under cProfile and the shares of its time are printed by where it went (rendering by
VTK, matplotlib, PNG encoding, label placement, mathematics, ...).

    python benchmarks/bench_build.py [--profile] [ID ...]

The machine is shared: quote numbers from one run, side by side.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

BSVIZ = [sys.executable, "-m", "bsviz.app.entry"]  # the `bsviz` script's own entry point
TARGETS = {("cold", 2): 10.0, ("warm", 2): 0.3}


def run_build(out: Path, jobs: int, ids: list[str]) -> float:
    """Seconds of one ``bsviz build`` into ``out``."""
    start = time.perf_counter()
    proc = subprocess.run(
        [*BSVIZ, "build", "--out", str(out), "--jobs", str(jobs), *ids],
        capture_output=True,
        text=True,
    )
    seconds = time.perf_counter() - start
    if proc.returncode not in (0, 1):
        raise SystemExit(f"build failed: {proc.stderr.strip()}")
    return seconds


def recorded(out: Path) -> list[tuple[str, float, float]]:
    """(id, seconds, CPU seconds) of every figure, as the build cache recorded them."""
    entries = json.loads((out / ".bsviz-cache.json").read_text())  # {id: entry}
    return [
        (k, float(v.get("seconds", 0.0)), float(v.get("cpu", 0.0)))
        for k, v in entries.items()
        if isinstance(v, dict)
    ]


def slowest(out: Path, n: int = 10) -> list[tuple[str, float, float]]:
    """The ``n`` figures the cache recorded as slowest."""
    return sorted(recorded(out), key=lambda r: -r[1])[:n]


SHARES = [  # (label, substrings of a function's file path)
    ("VTK rendering (llvmpipe)", ("vtkmodules",)),
    ("PyVista scene set-up", ("pyvista",)),
    ("matplotlib", ("matplotlib",)),
    ("PNG encoding (Pillow)", ("PIL",)),
    ("label placement", ("bsviz/figures/layout",)),
    ("bsviz renderers", ("bsviz/render",)),
    ("mathematics (bsviz.geometry)", ("bsviz/geometry",)),
    ("lessons and figure builders", ("lessons/", "bsviz/figures")),
    ("numpy / scipy", ("numpy", "scipy")),
]


def profile_shares(ids: list[str]) -> None:
    """Shares of a ``--jobs 1`` cold build's time (cProfile, self time by file)."""
    import cProfile
    import pstats

    from bsviz.app.build import build_cli

    with tempfile.TemporaryDirectory() as tmp:
        prof = cProfile.Profile()
        prof.enable()
        build_cli(ids, tmp, 1, quiet=True, force=True, gallery=False)
        prof.disable()
    stats = pstats.Stats(prof)
    total = sum(v[2] for v in stats.stats.values())
    shares = dict.fromkeys([label for label, _ in SHARES] + ["other"], 0.0)
    for (path, _, name), (_, _, tt, _, _) in stats.stats.items():
        where = name if path == "~" else path  # a C method: "<method 'Render' of 'vtkmodules..."
        for label, keys in SHARES:
            if any(k in where for k in keys):
                shares[label] += tt
                break
        else:
            shares["other"] += tt
    print(f"\nprofile of a cold --jobs 1 build ({total:.1f} s of self time):")
    for label, t in sorted(shares.items(), key=lambda kv: -kv[1]):
        print(f"  {label:32s} {100 * t / total:5.1f} %")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("ids", nargs="*", help="figure ids or patterns (default: all)")
    parser.add_argument("--profile", action="store_true", help="also profile a --jobs 1 build")
    args = parser.parse_args()
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"{'build':>14s} {'seconds':>9s} {'target':>8s}")
    for jobs in (1, 2):
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp)
            print(f"{'':>14s} load average {os.getloadavg()[0]:.1f} before the cold build")
            cold = run_build(out, jobs, args.ids)
            figures = recorded(out)
            warm = run_build(out, jobs, args.ids)
            for kind, t in (("cold", cold), ("warm", warm)):
                target = TARGETS.get((kind, jobs))
                mark = f"< {target:g}" if target else ""
                print(f"{kind + f' --jobs {jobs}':>14s} {t:9.2f} {mark:>8s}")
            figure_s, cpu_s = sum(r[1] for r in figures), sum(r[2] for r in figures)
            print(f"{'':>14s} figures: {figure_s:.1f} s, {cpu_s:.1f} s CPU")
            if jobs == 1:
                top = slowest(out)
    print(f"load average {os.getloadavg()[0]:.1f} at the end")
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    print(f"\npeak memory of one build process: {peak:.0f} MB")
    print("\nthe ten slowest figures (--jobs 1, seconds and CPU seconds the cache recorded):")
    for figure_id, seconds, cpu in top:
        print(f"  {figure_id:22s} {seconds:6.2f} {cpu:6.2f}")
    if args.profile:
        profile_shares(args.ids)


if __name__ == "__main__":
    main()
