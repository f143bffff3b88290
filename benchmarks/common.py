"""Shared timing for the benchmark scripts: paired, interleaved medians in one process.

The machines these run on are shared and noisy, so absolute times mean little; what a script
prints is the ratio of medians measured in the same rounds. Every contender runs once per
round, in turn, with enough repetitions per run to last about ``target`` seconds, so a change of
load on the machine affects all of them alike. Times are this process's CPU time
(``time.process_time``), not wall time: on two cores shared with other work, time spent waiting
for a core is then not counted. Everything timed is single-threaded (BLAS is limited to one
thread before numpy loads; splinepy is called with ``nthreads=1``).
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import importlib.util  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from collections.abc import Callable  # noqa: E402


def has(module: str) -> bool:
    """True if ``module`` can be imported (splinepy, splipy are optional: the ``bench`` extra)."""
    return importlib.util.find_spec(module) is not None


def _loops(fn: Callable[[], object], target: float) -> int:
    fn()  # warm up (caches, lazy imports)
    n = 1
    while True:
        start = time.process_time()
        for _ in range(n):
            fn()
        elapsed = time.process_time() - start
        if elapsed >= target / 4 or n >= 1 << 20:
            return max(1, int(n * target / max(elapsed, 1e-9)))
        n *= 4


def medians(
    fns: dict[str, Callable[[], object]], rounds: int = 15, target: float = 0.01
) -> dict[str, float]:
    """Median seconds per call of each function, measured in interleaved rounds."""
    loops = {name: _loops(fn, target) for name, fn in fns.items()}
    times: dict[str, list[float]] = {name: [] for name in fns}
    for _ in range(rounds):
        for name, fn in fns.items():
            n = loops[name]
            start = time.process_time()
            for _ in range(n):
                fn()
            times[name].append((time.process_time() - start) / n)
    return {name: statistics.median(ts) for name, ts in times.items()}


def fmt_time(seconds: float) -> str:
    if seconds < 1e-3:
        return f"{seconds * 1e6:8.1f} µs"
    return f"{seconds * 1e3:8.2f} ms"


def row(label: str, ours: float, ref: float, target: float | None = None, width: int = 46) -> str:
    """One line: label, both times, the ratio and the target beside it (with met / MISSED)."""
    ratio = ours / ref
    text = f"{label:<{width}} {fmt_time(ours)} {fmt_time(ref)} {ratio:7.2f}×"
    if target is not None:
        text += f"   target ≤ {target:g}× {'MET' if ratio <= target else 'MISSED'}"
    return text


def header(ours: str = "bsviz", ref: str = "scipy", width: int = 46) -> str:
    return f"{'':<{width}} {ours:>11} {ref:>11} {'ratio':>8}"


def medians_fresh(
    cases: dict[str, tuple[Callable[[], object], Callable[[object], object]]],
    rounds: int = 15,
    loops: int = 20,
) -> dict[str, float]:
    """Like :func:`medians` for operations that change their input (splinepy's in-place knot
    insertion and elevation): ``cases[name] = (setup, op)``; every timed call gets a fresh
    ``setup()`` made, untimed, before its round."""
    times: dict[str, list[float]] = {name: [] for name in cases}
    for setup, op in cases.values():
        op(setup())  # warm up
    for _ in range(rounds):
        for name, (setup, op) in cases.items():
            objs = [setup() for _ in range(loops)]
            start = time.process_time()
            for obj in objs:
                op(obj)
            times[name].append((time.process_time() - start) / loops)
    return {name: statistics.median(ts) for name, ts in times.items()}
