"""Benchmark: bicubic B-spline surfaces on parameter grids, against scipy (a script, not a test).

bsviz's ``BSplineSurface.evaluate`` (compact basis, contracted per knot span) against scipy's
tensor product: two sparse ``BSpline.design_matrix`` matrices and two sparse products, the
cheapest grid evaluation scipy offers; ``NdBSpline`` at the grid points once for scale. Grids
17² to 1000² (17² and 65² are Hovey's nbi = 4 figures), nets 4² (a Bézier patch) to 100². Every
timing includes building the basis. Then splinepy and splipy, where installed.

Paired, interleaved medians in one process, one BLAS thread (``common.py``); the target, ≤ 1.0×
scipy, is printed beside each ratio.

Run:  .venv/bin/python benchmarks/bench_surface.py
"""

from __future__ import annotations

import common  # noqa: I001  (sets the BLAS thread count before numpy loads)
import numpy as np
from scipy.interpolate import BSpline, NdBSpline

from bsviz.geometry.knots import open_uniform_knots
from bsviz.geometry.surface import BSplineSurface

DEGREE = 3
CASES = [(17, 4), (17, 10), (65, 4), (65, 20), (200, 20), (200, 100), (1000, 20), (1000, 100)]


def scipy_tensor(t, u, knots_t, knots_u, net):
    n_t, n_u, d = net.shape
    Dt = BSpline.design_matrix(t, knots_t, DEGREE)
    Du = BSpline.design_matrix(u, knots_u, DEGREE)
    A = (Dt @ net.reshape(n_t, -1)).reshape(t.size, n_u, d)  # along t
    B = Du @ A.transpose(1, 0, 2).reshape(n_u, -1)  # along u: (len u, len t · d)
    return B.reshape(u.size, t.size, d).transpose(1, 0, 2)


def main() -> None:
    rng = np.random.default_rng(0)
    print("bicubic surfaces, same knots in t and u unless said; times include the basis")
    print(common.header())
    for grid, n in CASES:
        knots = open_uniform_knots(DEGREE, n, end=1.0)
        knots_u = np.concatenate([[0.0] * 4, np.sort(rng.uniform(0, 1, n - 4)), [1.0] * 4])
        net = rng.normal(size=(n, n, 3))
        t = np.linspace(0.0, 1.0, grid)
        same = BSplineSurface(knots, knots, DEGREE, DEGREE, net)
        other = BSplineSurface(knots, knots_u, DEGREE, DEGREE, net)
        for s, ku in ((same, knots), (other, knots_u)):
            assert np.abs(s.evaluate(t, t) - scipy_tensor(t, t, knots, ku, net)).max() < 1e-11
        big = grid * grid * n > 2e7
        r = common.medians(
            {
                "same": lambda s=same, t=t: s.evaluate(t, t),
                "same_ref": lambda t=t, k=knots, p=net: scipy_tensor(t, t, k, k, p),
                "other": lambda s=other, t=t: s.evaluate(t, t),
                "other_ref": lambda t=t, k=knots, ku=knots_u, p=net: scipy_tensor(t, t, k, ku, p),
            },
            rounds=7 if big else 21,
            target=0.05 if big else 0.003,
        )
        label = f"{grid}² grid, {n}² net"
        print(common.row(label, r["same"], r["same_ref"], 1.0))
        print(common.row(label + ", two knot vectors", r["other"], r["other_ref"], 1.0))

    grid, n = 200, 20
    knots = open_uniform_knots(DEGREE, n, end=1.0)
    net = rng.normal(size=(n, n, 3))
    t = np.linspace(0.0, 1.0, grid)
    surface = BSplineSurface(knots, knots, DEGREE, DEGREE, net)
    xi = np.stack(np.meshgrid(t, t, indexing="ij"), axis=-1).reshape(-1, 2)
    nd = NdBSpline((knots, knots), net, (DEGREE, DEGREE))
    fns = {
        "bsviz": lambda: surface.evaluate(t, t),
        "nd": lambda: nd(xi),
        "normals": lambda: surface.normals(t, t),
    }
    if common.has("splinepy"):
        import splinepy

        sp = splinepy.BSpline(
            degrees=[DEGREE] * 2, knot_vectors=[knots] * 2, control_points=net.reshape(-1, 3)
        )
        # splinepy numbers control points with the first parametric direction fastest
        sp.control_points = net.transpose(1, 0, 2).reshape(-1, 3)
        assert (
            np.abs(sp.evaluate(xi, nthreads=1).reshape(grid, grid, 3) - fns["bsviz"]()).max()
            < 1e-11
        )
        fns["splinepy"] = lambda: sp.evaluate(xi, nthreads=1)
    if common.has("splipy"):
        import splipy

        basis = splipy.BSplineBasis(DEGREE + 1, knots)
        ss = splipy.Surface(basis, basis, net.transpose(1, 0, 2).reshape(-1, 3))
        assert np.abs(ss(t, t) - fns["bsviz"]()).max() < 1e-11
        fns["splipy"] = lambda: ss(t, t)
    r = common.medians(fns, rounds=7, target=0.01)
    print(f"\n{grid}² grid, {n}² net, other libraries")
    print(common.row("vs scipy NdBSpline at the grid points", r["bsviz"], r["nd"]))
    for peer in ("splinepy", "splipy"):
        if peer in r:
            print(common.row(f"vs {peer}", r["bsviz"], r[peer], 1.0))
    print(f"unit normals on the grid (bsviz): {common.fmt_time(r['normals'])}")


if __name__ == "__main__":
    main()
