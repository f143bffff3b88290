"""Benchmark bsviz curves against scipy, and splinepy / splipy where installed (a script).

1. Evaluation of a 2-D cubic (50 control points, open uniform knots) at 100 to 100,000 points:
   *built once* (construct the curve and evaluate it once, what a figure does) and *prebuilt*
   (evaluate a curve made earlier), against ``scipy.interpolate.BSpline``.
2. First and second derivatives at the same points: ``derivative_values`` against
   ``BSpline.__call__(t, nu)``.
3. Interpolation (cubic, chord-length parameters, averaged knots) at 10², 10⁴ and 10⁵ points:
   ``bsviz.geometry.fit.interpolate`` given the same parameters and knots as
   ``scipy.interpolate.make_interp_spline``, and with its defaults (it then also computes them).

Paired, interleaved medians in one process, one BLAS thread (see ``common.py``); each ratio is
printed beside its target. Run: ``.venv/bin/python benchmarks/bench_curve.py``.
"""

from __future__ import annotations

import common  # noqa: I001  (sets the BLAS thread count before numpy loads)
import numpy as np
from scipy.interpolate import BSpline, make_interp_spline

from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.fit import fit_knots, interpolate, sample_parameters
from bsviz.geometry.knots import open_uniform_knots

ROUNDS = 31


def bench_evaluation() -> None:
    rng = np.random.default_rng(0)
    T = open_uniform_knots(3, 50, 0.0, 1.0)
    P = rng.uniform(-1, 1, (50, 2))
    print("2-D cubic, 50 control points, sorted parameters")
    print(common.header())
    for m in (100, 200, 10_000, 100_000):
        t = np.linspace(0.0, 1.0, m)
        curve, spline = BSplineCurve(T, 3, P), BSpline(T, P, 3)
        curve(t), curve(t)  # builds its span polynomials
        assert np.abs(curve(t) - spline(t)).max() < 1e-12
        assert np.abs(BSplineCurve(T, 3, P)(t) - spline(t)).max() < 1e-12
        for k in (1, 2):
            assert np.abs(curve.derivative_values(t, k) - spline(t, k)).max() < 1e-8
        r = common.medians(
            {
                "once": lambda t=t: BSplineCurve(T, 3, P)(t),
                "once_ref": lambda t=t: BSpline(T, P, 3)(t),
                "pre": lambda t=t, c=curve: c(t),
                "pre_ref": lambda t=t, s=spline: s(t),
                "d1": lambda t=t, c=curve: c.derivative_values(t, 1),
                "d1_ref": lambda t=t, s=spline: s(t, 1),
                "d2": lambda t=t, c=curve: c.derivative_values(t, 2),
                "d2_ref": lambda t=t, s=spline: s(t, 2),
            },
            rounds=ROUNDS,
            target=0.002,
        )
        small = m <= 200
        once, pre = (3.0, 1.5) if small else (1.0, 1.0)
        print(common.row(f"built once, {m:,} points", r["once"], r["once_ref"], once))
        print(common.row(f"prebuilt, {m:,} points", r["pre"], r["pre_ref"], pre))
        big = m >= 10_000
        print(common.row(f"1st derivative, {m:,}", r["d1"], r["d1_ref"], 1.0 if big else None))
        print(common.row(f"2nd derivative, {m:,}", r["d2"], r["d2_ref"], 1.0 if big else None))
    if common.has("splinepy"):
        import splinepy

        t = np.linspace(0.0, 1.0, 10_000)
        sp = splinepy.BSpline(degrees=[3], knot_vectors=[T], control_points=P)
        curve = BSplineCurve(T, 3, P)
        q = t[:, None]
        assert np.abs(sp.evaluate(q, nthreads=1) - curve(t)).max() < 1e-12
        r = common.medians(
            {"pre": lambda: curve(t), "ref": lambda: sp.evaluate(q, nthreads=1)}, rounds=ROUNDS
        )
        print(common.row("prebuilt, 10,000 points vs splinepy", r["pre"], r["ref"]))
    if common.has("splipy"):
        import splipy

        t = np.linspace(0.0, 1.0, 10_000)
        sc = splipy.Curve(splipy.BSplineBasis(4, T), P)
        curve = BSplineCurve(T, 3, P)
        assert np.abs(sc(t) - curve(t)).max() < 1e-12
        r = common.medians({"pre": lambda: curve(t), "ref": lambda: sc(t)}, rounds=ROUNDS)
        print(common.row("prebuilt, 10,000 points vs splipy", r["pre"], r["ref"]))


def _samples(m: int) -> np.ndarray:
    rng = np.random.default_rng(1)
    s = np.sort(rng.random(m))
    return np.column_stack([np.cos(7 * s), np.sin(5 * s)]) + 1e-3 * rng.standard_normal((m, 2))


def bench_interpolation() -> None:
    print("\ninterpolation, cubic, chord-length parameters, averaged knots (Hovey eq. 3.7, 3.13)")
    print(common.header())
    for m in (100, 10_000, 100_000):
        Q = _samples(m)
        tau = sample_parameters(Q, "chord")
        knots = fit_knots(tau, 3, m, "average")
        ours = interpolate(Q, 3, tau, knots)
        theirs = make_interp_spline(tau, Q, k=3, t=knots)
        assert np.abs(ours.control_points - theirs.c).max() < 1e-8
        fns = {
            "same": lambda Q=Q, tau=tau, knots=knots: interpolate(Q, 3, tau, knots),
            "default": lambda Q=Q: interpolate(Q, 3),
            "scipy": lambda Q=Q, tau=tau, knots=knots: make_interp_spline(tau, Q, k=3, t=knots),
        }
        if common.has("splinepy") and m <= 10_000:
            import splinepy

            fns["splinepy"] = lambda Q=Q, tau=tau, knots=knots: splinepy.helpme.fit.curve(
                Q, degree=3, knot_vector=knots, associated_queries=tau[:, None]
            )
        if common.has("splipy"):
            import splipy
            import splipy.curve_factory

            fit = splipy.curve_factory.interpolate
            basis = splipy.BSplineBasis(4, knots)
            fns["splipy"] = lambda Q=Q, tau=tau, b=basis, f=fit: f(Q, b, tau)
        rounds = ROUNDS if m <= 10_000 else 7
        r = common.medians(fns, rounds=rounds, target=0.002 if m <= 10_000 else 0.05)
        print(common.row(f"{m:,} points, same τ and knots", r["same"], r["scipy"], 1.5))
        print(common.row(f"{m:,} points, bsviz computes them", r["default"], r["scipy"]))
        for peer in ("splinepy", "splipy"):
            if peer in r:
                print(common.row(f"{m:,} points vs {peer}", r["same"], r[peer], 1.0))


if __name__ == "__main__":
    if not common.has("splinepy") or not common.has("splipy"):
        print("(splinepy / splipy not installed: pip install -e '.[bench]' to compare with them)")
    bench_evaluation()
    bench_interpolation()
