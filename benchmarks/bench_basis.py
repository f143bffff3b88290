"""Benchmark: all basis functions of a cubic with 50 control points at 100 to 100,000 values of t.

bsviz's compact basis (``basis_nonzero``: the p + 1 live values a row, what scipy's sparse
``design_matrix`` holds) and dense basis (``basis_functions``) against scipy, and, where
installed, splinepy's ``basis_and_support`` and splipy's ``BSplineBasis.evaluate``. The dense
array of 100,000 × 50 floats costs at least the time to write it: that *memory-write limit* is
measured as ``np.empty(shape).fill(0.0)`` and the dense basis is kept within 1.3× of it.

Paired, interleaved medians of CPU time, one BLAS thread (``common.py``).
With ``--build``, also the time to build Hovey chapter 1's 23 figures with --jobs 1 and 2.

    python benchmarks/bench_basis.py [--build]
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
import time

import common  # noqa: I001  (sets the BLAS thread count before numpy loads)
import numpy as np
from scipy.interpolate import BSpline

from bsviz import basis_functions
from bsviz.geometry.basis import basis_nonzero
from bsviz.geometry.knots import open_uniform_knots


def main() -> None:
    p, n = 3, 50
    T = open_uniform_knots(p, n, end=1.0)
    print(f"cubic, {n} control points, clamped uniform knots")
    print(common.header(ref="reference"))
    for m in (100, 10_000, 100_000):
        x = np.linspace(0.0, 1.0, m)
        assert np.allclose(basis_functions(T, p, x), BSpline.design_matrix(x, T, p).toarray())
        fns = {
            "compact": lambda x=x: basis_nonzero(T, p, x),
            "dense": lambda x=x: basis_functions(T, p, x),
            "design_matrix": lambda x=x: BSpline.design_matrix(x, T, p),
            "scipy_dense": lambda x=x: BSpline(T, np.eye(n), p)(x),
            "write": lambda m=m: np.empty((m, n)).fill(0.0),
        }
        if common.has("splinepy"):
            import splinepy

            sp = splinepy.BSpline(degrees=[p], knot_vectors=[T], control_points=np.zeros((n, 1)))
            q = x[:, None]
            fns["splinepy"] = lambda q=q, sp=sp: sp.basis_and_support(q, nthreads=1)
        if common.has("splipy"):
            import splipy

            basis = splipy.BSplineBasis(p + 1, T)
            fns["splipy"] = lambda x=x, b=basis: b.evaluate(x)  # a scipy sparse matrix
        big = m >= 100_000
        r = common.medians(fns, rounds=7 if big else 21, target=0.05 if big else 0.003)
        dm = r["design_matrix"]
        # the targets are for 100,000 values, where the dense array (40 MB) is beyond every cache
        print(
            common.row(f"{m:,} t: compact vs design_matrix", r["compact"], dm, 0.5 if big else None)
        )
        print(common.row(f"{m:,} t: dense vs design_matrix", r["dense"], dm))
        print(common.row(f"{m:,} t: dense vs scipy dense", r["dense"], r["scipy_dense"]))
        write = 1.3 if big else None
        print(common.row(f"{m:,} t: dense vs memory-write limit", r["dense"], r["write"], write))
        for peer in ("splinepy", "splipy"):
            if peer in r:
                print(common.row(f"{m:,} t: compact vs {peer}", r["compact"], r[peer]))


def build_times() -> None:
    print("\nbuilding Hovey chapter 1 (23 figures), median of 3 cold runs (wall time):")
    for jobs in (1, 2):
        times = []
        for _ in range(3):
            with tempfile.TemporaryDirectory() as out:
                start = time.perf_counter()
                cmd = [sys.executable, "-m", "bsviz.app.cli", "build", "hovey-1.*"]
                cmd += ["--out", out, "--jobs", str(jobs)]
                subprocess.run(cmd, check=True, capture_output=True)
                times.append(time.perf_counter() - start)
        secs = statistics.median(times)
        print(f"  --jobs {jobs}: {secs:6.2f} s in all, {secs / 23:5.3f} s a figure")


if __name__ == "__main__":
    main()
    if "--build" in sys.argv[1:]:
        build_times()
