"""The guarded Hermite-like blend (prtkit.volume.interpolate, guard=True): it keeps the whole correction where the
gradients describe the data and falls back to trilinear where they contradict it."""

import numpy as np

from prtkit.volume.grid import probe_grid
from prtkit.volume.interpolate import blend, blend_with_gradients


def _setup(f, grad):
    g = probe_grid([[0, 0, 0], [1, 1, 1]], spacing=1.0)
    P = g.positions()
    q = np.random.default_rng(0).uniform(0, 1, (50, 3))
    idx, w = g.corners(q)
    dirs = np.eye(3)
    return P, q, idx, w, dirs, f(P)[:, None], grad(P)[:, :, None]


def test_guard_keeps_the_correction_for_consistent_gradients():
    # a quadratic: the Hermite-like blend is exact (module docstring), and the guard leaves it alone
    f = lambda p: (p ** 2).sum(1) + p[:, 0] * p[:, 1]
    grad = lambda p: np.stack([2 * p[:, 0] + p[:, 1], 2 * p[:, 1] + p[:, 0], 2 * p[:, 2]], 1)
    P, q, idx, w, dirs, v, gr = _setup(f, grad)
    plain = blend_with_gradients(v, gr, dirs, P, q, idx, w)
    guarded = blend_with_gradients(v, gr, dirs, P, q, idx, w, guard=True)
    tri = blend(v, idx, w)
    truth = f(q)[:, None]
    assert np.abs(plain - truth).max() < 1e-12
    assert np.abs(guarded - truth).max() < 1e-12
    assert np.abs(tri - truth).max() > 0.05                 # trilinear is not exact, so the check can fail


def test_guard_falls_back_to_trilinear_for_contradicting_gradients():
    # a linear function with gradients that have nothing to do with it (a feature between the probes): the
    # plain blend is far off, the guarded one stays near trilinear (exact here)
    f = lambda p: p @ np.array([1.0, 2.0, -1.0])
    grad = lambda p: np.random.default_rng(1).normal(0, 10, (len(p), 3))
    P, q, idx, w, dirs, v, gr = _setup(f, grad)
    truth = f(q)[:, None]
    plain = blend_with_gradients(v, gr, dirs, P, q, idx, w)
    guarded = blend_with_gradients(v, gr, dirs, P, q, idx, w, guard=True)
    e_plain, e_guard = np.abs(plain - truth).max(), np.abs(guarded - truth).max()
    assert e_plain > 0.5 and e_guard < 0.1 * e_plain, (e_plain, e_guard)
