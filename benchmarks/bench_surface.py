"""Benchmark: a bicubic B-spline surface (20 × 20 net) on a 200 × 200 parameter grid.

bsviz (Nt · P · Nuᵀ from dense basis matrices, Hovey eq. 5.8) against scipy: the same tensor
product from two sparse ``BSpline.design_matrix`` matrices, and ``NdBSpline`` at the 40 000 grid
points. Each timing is the median of several runs, including building the basis matrices.

Run:  .venv/bin/python benchmarks/bench_surface.py

BLAS runs single-threaded unless OPENBLAS_NUM_THREADS is set: scipy's sparse products are
single-threaded too, and on a small shared machine a threaded BLAS call of this size (a 200 × 20
by 20 × 600 product) can stall for milliseconds waiting for a busy core. Run with
OPENBLAS_NUM_THREADS=2 (or more) to see the threaded figures.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import statistics  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
from scipy.interpolate import BSpline, NdBSpline  # noqa: E402

from bsviz.geometry.knots import open_uniform_knots  # noqa: E402
from bsviz.geometry.surface import BSplineSurface  # noqa: E402

N_CONTROL = 20
N_GRID = 200
DEGREE = 3
RUNS = 31


def interleaved_medians(fns: dict, runs: int = RUNS) -> dict[str, float]:
    """Median time of each function, the functions taking turns in every round.

    Taking turns keeps a load change on the machine from favouring one contender.
    """
    for fn in fns.values():
        fn()  # warm up
    times = {name: [] for name in fns}
    for _ in range(runs):
        for name, fn in fns.items():
            start = time.perf_counter()
            fn()
            times[name].append(time.perf_counter() - start)
    return {name: statistics.median(ts) for name, ts in times.items()}


def main() -> None:
    rng = np.random.default_rng(0)
    knots = open_uniform_knots(DEGREE, N_CONTROL, end=1.0)
    net = rng.normal(size=(N_CONTROL, N_CONTROL, 3))
    t = np.linspace(0.0, 1.0, N_GRID)
    u = np.linspace(0.0, 1.0, N_GRID)
    surface = BSplineSurface(knots, knots, DEGREE, DEGREE, net)

    def bsviz_grid():
        return surface.evaluate(t, u)

    def scipy_tensor():
        Dt = BSpline.design_matrix(t, knots, DEGREE)
        Du = BSpline.design_matrix(u, knots, DEGREE)
        A = (Dt @ net.reshape(N_CONTROL, -1)).reshape(N_GRID, N_CONTROL, 3)
        B = Du @ A.transpose(1, 0, 2).reshape(N_CONTROL, -1)  # (len u, len t * 3)
        return B.reshape(N_GRID, N_GRID, 3).transpose(1, 0, 2)

    spline = NdBSpline((knots, knots), net, (DEGREE, DEGREE))
    xi = np.stack(np.meshgrid(t, u, indexing="ij"), axis=-1).reshape(-1, 2)

    def scipy_ndbspline():
        return spline(xi).reshape(N_GRID, N_GRID, 3)

    ref = scipy_tensor()
    err_tensor = np.max(np.abs(bsviz_grid() - ref))
    err_nd = np.max(np.abs(scipy_ndbspline() - ref))

    # a second case whose t and u knot vectors differ (no shared basis evaluation)
    knots_u = np.concatenate([[0.0] * 4, np.sort(rng.uniform(0, 1, N_CONTROL - 4)), [1.0] * 4])
    other = BSplineSurface(knots, knots_u, DEGREE, DEGREE, net)

    def bsviz_other():
        return other.evaluate(t, u)

    def scipy_other():
        Dt = BSpline.design_matrix(t, knots, DEGREE)
        Du = BSpline.design_matrix(u, knots_u, DEGREE)
        A = (Dt @ net.reshape(N_CONTROL, -1)).reshape(N_GRID, N_CONTROL, 3)
        B = Du @ A.transpose(1, 0, 2).reshape(N_CONTROL, -1)
        return B.reshape(N_GRID, N_GRID, 3).transpose(1, 0, 2)

    err_other = np.max(np.abs(bsviz_other() - scipy_other()))

    med = interleaved_medians(
        {
            "bsviz": bsviz_grid,
            "scipy": scipy_tensor,
            "bsviz2": bsviz_other,
            "scipy2": scipy_other,
        }
    )
    med.update(interleaved_medians({"normals": lambda: surface.normals(t, u)}, runs=11))
    med.update(interleaved_medians({"nd": scipy_ndbspline}, runs=5))

    print(
        f"bicubic surface, {N_CONTROL}x{N_CONTROL} net, {N_GRID}x{N_GRID} grid, median of "
        f"{RUNS} interleaved runs, OPENBLAS_NUM_THREADS={os.environ['OPENBLAS_NUM_THREADS']}"
    )
    print("same open uniform knot vector in t and u:")
    print(f"  bsviz BSplineSurface.evaluate   {med['bsviz'] * 1e3:8.3f} ms")
    print(f"  scipy design_matrix tensor      {med['scipy'] * 1e3:8.3f} ms")
    print(f"  scipy NdBSpline (40 000 points) {med['nd'] * 1e3:8.3f} ms")
    print(f"  ratio bsviz / scipy tensor      {med['bsviz'] / med['scipy']:8.2f}  (target <= 1.5)")
    print(f"  ratio bsviz / NdBSpline         {med['bsviz'] / med['nd']:8.3f}")
    print("different knot vectors in t and u:")
    print(f"  bsviz BSplineSurface.evaluate   {med['bsviz2'] * 1e3:8.3f} ms")
    print(f"  scipy design_matrix tensor      {med['scipy2'] * 1e3:8.3f} ms")
    print(f"  ratio bsviz / scipy tensor      {med['bsviz2'] / med['scipy2']:8.2f}")
    print(f"unit normals on the grid (bsviz)  {med['normals'] * 1e3:8.3f} ms")
    print(
        f"max |bsviz - scipy| = {max(err_tensor, err_other):.1e}, "
        f"max |NdBSpline - tensor| = {err_nd:.1e}"
    )


if __name__ == "__main__":
    main()
