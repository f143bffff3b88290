"""Benchmark bsviz curves against scipy (a script, not a test).

1. A 2-D cubic B-spline (50 control points, open uniform knots) at 100,000 parameters:
   ``BSplineCurve.__call__`` against ``scipy.interpolate.BSpline.__call__``, parameters in
   increasing order (how curves are drawn) and in random order.
2. Interpolation of 10,000 2-D points (cubic, chord-length parameters, averaged knots):
   ``bsviz.geometry.fit.interpolate`` against ``scipy.interpolate.make_interp_spline`` given the
   same
   parameters and knots.

Each time is the median of 9 runs. Run: ``.venv/bin/python benchmarks/bench_curve.py``.
"""

from __future__ import annotations

import time

import numpy as np
from scipy.interpolate import BSpline, make_interp_spline

from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.fit import fit_knots, interpolate, sample_parameters
from bsviz.geometry.knots import open_uniform_knots

RUNS = 9


def median_time(fn) -> float:
    fn()  # warm-up (also builds bsviz's cached polynomial pieces)
    times = []
    for _ in range(RUNS):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return float(np.median(times))


def report(label: str, ours: float, theirs: float) -> None:
    print(
        f"{label:<44} bsviz {ours * 1e3:8.2f} ms   scipy {theirs * 1e3:8.2f} ms   "
        f"ratio {ours / theirs:5.2f}"
    )


def bench_evaluation() -> None:
    rng = np.random.default_rng(0)
    T = open_uniform_knots(3, 50, 0.0, 1.0)
    P = rng.uniform(-1, 1, (50, 2))
    curve = BSplineCurve(T, 3, P)
    spline = BSpline(T, P, 3)
    for order, t in (("sorted", np.linspace(0, 1, 100_000)), ("random", rng.random(100_000))):
        assert np.abs(curve(t) - spline(t)).max() < 1e-12
        report(
            f"cubic 2-D curve, 100,000 {order} points",
            median_time(lambda t=t: curve(t)),
            median_time(lambda t=t: spline(t)),
        )
    cold = []
    for _ in range(RUNS):
        fresh = BSplineCurve(T, 3, P)
        start = time.perf_counter()
        fresh(t)
        cold.append(time.perf_counter() - start)
    print(
        f"{'  first call (builds the span polynomials)':<44} bsviz {np.median(cold) * 1e3:8.2f} ms"
    )


def bench_interpolation() -> None:
    rng = np.random.default_rng(1)
    s = np.sort(rng.random(10_000))
    Q = np.column_stack([np.cos(7 * s), np.sin(5 * s)]) + 1e-3 * rng.standard_normal((10_000, 2))
    tau = sample_parameters(Q, "chord")
    knots = fit_knots(tau, 3, len(Q), "average")
    ours = interpolate(Q, 3)
    theirs = make_interp_spline(tau, Q, k=3, t=knots)
    assert np.abs(ours.control_points - theirs.c).max() < 1e-8
    report(
        "interpolate 10,000 points (cubic)",
        median_time(lambda: interpolate(Q, 3)),
        median_time(lambda: make_interp_spline(tau, Q, k=3, t=knots)),
    )


if __name__ == "__main__":
    bench_evaluation()
    bench_interpolation()
