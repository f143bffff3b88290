"""Benchmark: all basis functions of a cubic with 50 control points at 100,000 values of t.

bsviz against scipy (an independent reference, never used by bsviz itself); medians of 7 runs in
one process, ratios printed. Then the time to build Hovey chapter 1's 23 figures with --jobs 1
and --jobs 2. Not a test: these machines are shared and noisy, so read the ratios, not the times.

    python benchmarks/bench_basis.py
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.interpolate import BSpline

from bsviz import basis_functions
from bsviz.geometry.basis import basis_nonzero
from bsviz.geometry.knots import open_uniform_knots

RUNS = 7


def median_time(f, runs=RUNS):
    f()  # warm up
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    p, n, m = 3, 50, 100_000
    T = open_uniform_knots(p, n, end=1.0)
    x = np.linspace(0.0, 1.0, m)
    assert np.allclose(basis_functions(T, p, x), BSpline.design_matrix(x, T, p).toarray())
    rows = [
        ("bsviz basis_nonzero (compact, like CSR)", median_time(lambda: basis_nonzero(T, p, x))),
        ("bsviz basis_functions (dense array)", median_time(lambda: basis_functions(T, p, x))),
        ("scipy BSpline.design_matrix (CSR)", median_time(lambda: BSpline.design_matrix(x, T, p))),
        (
            "scipy BSpline(T, eye(n), p)(x) (dense)",
            median_time(lambda: BSpline(T, np.eye(n), p)(x)),
        ),
    ]
    ref = rows[2][1]
    print(f"cubic, {n} control points, clamped uniform knots, {m:,} values of t; median of {RUNS}")
    print(f"{'':44s}{'ms':>9s}{'× design_matrix':>18s}")
    for name, secs in rows:
        print(f"{name:44s}{secs * 1e3:9.2f}{secs / ref:18.2f}")
    dense = rows[3][1]
    print(f"dense against dense: bsviz / scipy BSpline(eye) = {rows[1][1] / dense:.2f}")

    print("\nbuilding Hovey chapter 1 (23 figures), median of 3 cold runs:")
    for jobs in (1, 2):

        def run(jobs=jobs):
            with tempfile.TemporaryDirectory() as out:
                subprocess.run(
                    [
                        sys.executable,
                        "-m",
                        "bsviz.app.cli",
                        "build",
                        "hovey-1.*",
                        "--out",
                        out,
                        "--jobs",
                        str(jobs),
                    ],
                    check=True,
                    capture_output=True,
                )

        secs = median_time(run, runs=3)
        print(f"  --jobs {jobs}: {secs:6.2f} s in all, {secs / 23:5.3f} s a figure")


if __name__ == "__main__":
    main()
