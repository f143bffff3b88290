"""Invariants on 10,000 random clamped curves, each checked against scipy (issue #11).

Degrees 1–5, clamped knot vectors whose interior knots are drawn from a coarse grid (so they
repeat, up to multiplicity p) and then shifted and scaled by random amounts (so the knots are
not round numbers and the arithmetic rounds). For every curve:

* evaluation agrees with ``scipy.interpolate.BSpline``;
* inserting a random knot (an existing one or a new one, once or several times), and a few
  random knots in one ``insert_knots`` pass, gives the knots and control points of
  ``BSpline.insert_knot`` (Boehm's algorithm in scipy's implementation);
* degree elevation by 1 or 2 gives a curve that scipy, evaluating its knots and control points,
  finds equal to the original (Sederberg §5.12.4), with every interior multiplicity raised by
  the elevation;
* the Bézier segments, evaluated in the Bernstein form (Hovey eq. 1.1) at local parameters,
  agree with scipy's values of the original curve on their spans.

The random generator is seeded, so a failure names a curve that can be rebuilt.
"""

from math import comb

import numpy as np
import pytest
from scipy.interpolate import BSpline

from bsviz.geometry.curve import BSplineCurve

pytestmark = pytest.mark.slow

CURVES = 10_000
LOCAL = np.array([0.0, 0.2, 0.5, 0.7, 1.0])  # local parameters of the Bézier check
TOL = 1e-9


def _random_curve(rng: np.random.Generator):
    p = int(rng.integers(1, 6))
    grid = int(rng.integers(2, 12))  # interior knots on a grid of `grid` steps: repeats
    n_inner = int(rng.integers(0, 3 * p + 4))
    inner = np.sort(rng.integers(1, grid, n_inner)) / grid
    values, counts = np.unique(inner, return_counts=True)
    inner = np.repeat(values, np.minimum(counts, p))  # interior multiplicity at most p
    a = float(rng.uniform(-50, 50))
    scale = float(10.0 ** rng.uniform(-2, 2))
    inner = a + scale * inner
    b = a + scale
    T = np.concatenate([np.full(p + 1, a), inner, np.full(p + 1, b)])
    n = T.size - p - 1
    P = rng.uniform(-1, 1, (n, 2))
    return T, p, P


def _bernstein(p: int, s: np.ndarray) -> np.ndarray:
    """B_i^p(s) for i = 0..p at every s, shape (len(s), p + 1) (Hovey eq. 1.1)."""
    i = np.arange(p + 1)
    c = np.array([comb(p, k) for k in i], dtype=float)
    return c * s[:, None] ** i * (1.0 - s[:, None]) ** (p - i)


def _check_curve(rng: np.random.Generator, index: int) -> None:
    T, p, P = _random_curve(rng)
    curve = BSplineCurve(T, p, P)
    ref = BSpline(T, P, p)
    a, b = T[p], T[-p - 1]
    t = np.concatenate([[a], rng.uniform(a, b, 12), np.unique(T)[1:-1]])
    where = f"curve {index}: degree {p}, knots {T.tolist()}"
    expected = ref(t)
    assert np.abs(curve(t) - expected).max() <= TOL, f"evaluation, {where}"

    # knot insertion: a new knot or an existing one, up to the multiplicity degree + 1 allows
    u = float(rng.choice(np.concatenate([T[p + 1 : -p - 1], rng.uniform(a, b, 2)])))
    room = p + 1 - int(np.count_nonzero(T == u))
    if room > 0:
        m = int(rng.integers(1, room + 1))
        mine = curve.insert_knot(u, m)
        theirs = ref.insert_knot(u, m)
        assert np.array_equal(mine.knots, theirs.t), f"inserted knots, u = {u}, m = {m}, {where}"
        assert np.abs(mine.control_points - theirs.c).max() <= TOL, f"insertion of {u}, {where}"

    # batch insertion of a few knots (one pass) against scipy's one-by-one insertions
    X = np.sort(rng.uniform(a, b, int(rng.integers(1, 4))))
    batch = curve.insert_knots(X)
    theirs = ref
    for v in X:
        theirs = theirs.insert_knot(float(v))
    assert np.array_equal(batch.knots, theirs.t), f"batch knots {X.tolist()}, {where}"
    assert np.abs(batch.control_points - theirs.c).max() <= TOL, f"batch {X.tolist()}, {where}"

    # degree elevation: same curve, every interior multiplicity raised by r
    r = int(rng.integers(1, 3))
    high = curve.elevate_degree(r)
    values, counts = np.unique(T[p + 1 : -p - 1], return_counts=True)
    want = np.concatenate([np.full(p + r + 1, a), np.repeat(values, counts + r)])
    assert np.array_equal(high.knots, np.concatenate([want, np.full(p + r + 1, b)])), where
    lifted = BSpline(high.knots, high.control_points, p + r)(t)
    assert np.abs(lifted - expected).max() <= TOL, f"elevation by {r}, {where}"

    # Bézier extraction: one segment per non-empty span, Bernstein form on it
    segments = curve.bezier_segments()
    assert len(segments) == np.unique(T).size - 1, where
    t0 = np.array([s[0] for s in segments])
    t1 = np.array([s[1] for s in segments])
    pts = np.stack([s[2] for s in segments])  # (segments, p + 1, 2)
    got = np.einsum("lr,srd->sld", _bernstein(p, LOCAL), pts)
    at = t0[:, None] + (t1 - t0)[:, None] * LOCAL
    assert np.abs(got - ref(at.ravel()).reshape(got.shape)).max() <= TOL, f"Bézier, {where}"


def test_ten_thousand_random_curves_agree_with_scipy():
    rng = np.random.default_rng(20261216)
    for index in range(CURVES):
        _check_curve(rng, index)
