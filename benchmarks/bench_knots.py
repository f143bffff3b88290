"""Benchmark the knot algorithms of bsviz curves against scipy and splinepy (a script).

A 2-D cubic with 50 control points on open uniform knots (47 spans):

1. inserting one knot: ``insert_knot`` against scipy's ``BSpline.insert_knot`` (and splinepy);
2. one knot in the middle of every span (47 knots): ``insert_knots`` in one pass against
   splinepy's batch ``insert_knots`` and against 47 calls of scipy's ``insert_knot``;
3. Bézier extraction: ``bezier_segments`` against splinepy's ``extract_bezier_patches``;
4. degree elevation by one: ``elevate_degree`` against splinepy's ``elevate_degrees``.

bsviz returns new curves; splinepy changes its spline in place, so each splinepy call gets a
fresh copy made, untimed, beforehand. Paired, interleaved medians, one BLAS thread
(``common.py``), targets (≤ 1.0× splinepy) printed beside the ratios.

Run: ``.venv/bin/python benchmarks/bench_knots.py``
"""

from __future__ import annotations

import common  # noqa: I001  (sets the BLAS thread count before numpy loads)
import numpy as np
from scipy.interpolate import BSpline

from bsviz.geometry.curve import BSplineCurve
from bsviz.geometry.knots import open_uniform_knots

ROUNDS = 21


def main() -> None:
    rng = np.random.default_rng(0)
    T = open_uniform_knots(3, 50, 0.0, 1.0)
    P = rng.uniform(-1, 1, (50, 2))
    curve, spline = BSplineCurve(T, 3, P), BSpline(T, P, 3)
    mids = 0.5 * (np.unique(T)[1:] + np.unique(T)[:-1])
    u = 0.4321

    def scipy_all():
        s = spline
        for v in mids:
            s = s.insert_knot(v)
        return s

    ref = scipy_all()
    assert np.abs(curve.insert_knots(mids).control_points - ref.c).max() < 1e-12
    assert np.abs(curve.insert_knot(u).control_points - spline.insert_knot(u).c).max() < 1e-12
    r = common.medians(
        {
            "one": lambda: curve.insert_knot(u),
            "one_ref": lambda: spline.insert_knot(u),
            "all": lambda: curve.insert_knots(mids),
            "all_ref": scipy_all,
            "bezier": curve.bezier_segments,
            "elevate": curve.elevate_degree,
        },
        rounds=ROUNDS,
        target=0.005,
    )
    print(f"2-D cubic, 50 control points, {mids.size} spans")
    print(common.header())
    print(common.row("insert one knot", r["one"], r["one_ref"]))
    print(common.row(f"insert {mids.size} knots (one pass vs one by one)", r["all"], r["all_ref"]))
    if not common.has("splinepy"):
        print("(splinepy not installed: pip install -e '.[bench]' to compare with it)")
        return
    import splinepy

    sp = splinepy.BSpline(degrees=[3], knot_vectors=[T], control_points=P)
    patches = sp.extract_bezier_patches()
    ours = curve.bezier_segments()
    assert len(patches) == len(ours)
    assert all(
        np.abs(b.control_points - s[2]).max() < 1e-12 for b, s in zip(patches, ours, strict=True)
    )
    high = sp.copy()
    high.elevate_degrees([0])
    assert np.abs(curve.elevate_degree().control_points - high.control_points).max() < 1e-10
    s = sp.copy()
    s.insert_knots(0, mids)
    assert np.abs(curve.insert_knots(mids).control_points - s.control_points).max() < 1e-12
    fresh = common.medians_fresh(
        {
            "one": (sp.copy, lambda s: s.insert_knots(0, [u])),
            "all": (sp.copy, lambda s: s.insert_knots(0, mids)),
            "elevate": (sp.copy, lambda s: s.elevate_degrees([0])),
        },
        rounds=ROUNDS,
    )
    bez = common.medians({"bezier": sp.extract_bezier_patches}, rounds=ROUNDS, target=0.005)
    print(common.header(ref="splinepy"))
    print(common.row("insert one knot", r["one"], fresh["one"], 1.0))
    print(common.row(f"insert {mids.size} knots, batch", r["all"], fresh["all"], 1.0))
    print(common.row("Bézier extraction", r["bezier"], bez["bezier"], 1.0))
    print(common.row("degree elevation by one", r["elevate"], fresh["elevate"], 1.0))


if __name__ == "__main__":
    main()
