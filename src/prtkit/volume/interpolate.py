"""Interpolating a volume at query points: weighted sums of probe values, with optional gradients.

Plain (trilinear on the grid, barycentric on the tetrahedra):   f(x) = sum_c w_c f_c.

With gradients (docs/volume.md, "SH gradients"): each probe's first-order Taylor expansion at x, taken half-way,

    f(x) ~= sum_c w_c (f_c + 1/2 g_c . (x - x_c)).

Why one half: for linear-precision weights (sum_c w_c (x_c - x) = 0) the trilinear error is
+1/2 sum_c w_c d_c^T H d_c (d_c = x_c - x, H the Hessian), and the full Taylor blend's is -1/2 of the same sum;
their mean cancels the O(h^2) term and leaves O(h^3) (a Hermite-like scheme that needs no cross derivatives).
With only some gradient directions stored, g_c . (x - x_c) uses the components along them.

Guarded (`guard=True`): where the probes' gradients disagree (a feature smaller than a cell: a shadow edge, a
disk's rim between probes), the Taylor terms add error instead of removing it. Each corner's full Taylor
prediction T_c = f_c + g_c . (x - x_c) estimates f(x); when the gradients describe the data, the T_c agree
(exactly, for a linear f) while the raw f_c spread. The blend keeps the fraction

    alpha = min(1, V_f / V_T)^2,   V_f = sum_c w_c |f_c - f_bar|^2,   V_T = sum_c w_c |T_c - T_bar|^2

of the Hermite-like correction (norms over every coefficient), so it falls back towards trilinear where the
Taylor predictions spread more than the values they correct (squared: the fall-back is quick once they do).
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

__all__ = ["blend", "blend_with_gradients", "normalise_weights"]


def normalise_weights(w: np.ndarray, extra: np.ndarray | None) -> np.ndarray:
    """(q, k) weights w * extra renormalised to sum 1; rows where the product vanishes keep w (no probe is
    trusted more than another, so fall back to the plain weights)."""
    if extra is None:
        return w
    ww = w * extra
    s = ww.sum(axis=1, keepdims=True)
    bad = s[:, 0] <= 1e-12
    ww[bad] = w[bad]
    s[bad] = w[bad].sum(axis=1, keepdims=True)
    return ww / s


@njit(cache=True, nogil=True, parallel=True)
def _blend(values, idx, w, out):
    for q in prange(idx.shape[0]):
        for k in range(values.shape[1]):
            acc = 0.0
            for c in range(idx.shape[1]):
                acc += w[q, c] * values[idx[q, c], k]
            out[q, k] = acc


def blend(values: np.ndarray, index: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """(q, ...) float64: sum_c weight[:, c] values[index[:, c]].

    Parameters
    ----------
    values : (n, ...) float, index : (q, k) int, weight : (q, k) float

    Examples
    --------
    >>> blend(np.array([[0.0], [2.0]]), np.array([[0, 1]]), np.array([[0.25, 0.75]])).tolist()
    [[1.5]]
    """
    v = np.asarray(values)
    flat = np.ascontiguousarray(v.reshape(len(v), -1), dtype=np.float32 if v.dtype == np.float32 else np.float64)
    out = np.empty((len(index), flat.shape[1]))
    _blend(flat, np.ascontiguousarray(index, np.int64), np.ascontiguousarray(weight, np.float64), out)
    return out.reshape((len(index),) + v.shape[1:])


@njit(cache=True, nogil=True, parallel=True)
def _blend_grad_guarded(values, grads, dirs, probes, points, idx, w, out):
    g = dirs.shape[0]
    K = values.shape[1]
    for q in prange(idx.shape[0]):
        nc = idx.shape[1]
        d = np.zeros((nc, K))
        fbar = np.zeros(K)
        dbar = np.zeros(K)
        for c in range(nc):
            p = idx[q, c]
            s = np.empty(g)
            for a in range(g):
                s[a] = ((points[q, 0] - probes[p, 0]) * dirs[a, 0] + (points[q, 1] - probes[p, 1]) * dirs[a, 1]
                        + (points[q, 2] - probes[p, 2]) * dirs[a, 2])
            wc = w[q, c]
            for k in range(K):
                acc = 0.0
                for a in range(g):
                    acc += s[a] * grads[p, a, k]
                d[c, k] = acc
                fbar[k] += wc * values[p, k]
                dbar[k] += wc * acc
        vf = 0.0
        vt = 0.0
        for c in range(nc):
            p = idx[q, c]
            wc = w[q, c]
            for k in range(K):
                e = values[p, k] - fbar[k]
                vf += wc * e * e
                e2 = e + d[c, k] - dbar[k]
                vt += wc * e2 * e2
        alpha = 1.0 if vt <= vf else (vf / vt) ** 2
        for k in range(K):
            out[q, k] = fbar[k] + 0.5 * alpha * dbar[k]


@njit(cache=True, nogil=True, parallel=True)
def _blend_grad(values, grads, dirs, probes, points, idx, w, half, out):
    g = dirs.shape[0]
    for q in prange(idx.shape[0]):
        for c in range(idx.shape[1]):
            p = idx[q, c]
            s = np.empty(g)
            for a in range(g):
                s[a] = half * ((points[q, 0] - probes[p, 0]) * dirs[a, 0] + (points[q, 1] - probes[p, 1]) * dirs[a, 1]
                               + (points[q, 2] - probes[p, 2]) * dirs[a, 2])
            wc = w[q, c]
            for k in range(values.shape[1]):
                acc = values[p, k]
                for a in range(g):
                    acc += s[a] * grads[p, a, k]
                out[q, k] += wc * acc


def blend_with_gradients(values, gradients, directions, probes, points, index, weight, half: bool = True,
                         guard: bool = False):
    """(q, ...) float64: sum_c w_c (f_c + 1/2 sum_a (g_c,a (x - x_c) . s_a)) (module docstring).

    Parameters
    ----------
    values : (n, ...) float, probe values f_c
    gradients : (n, g, ...) float, directional derivatives along `directions`
    directions : (g, 3) float orthonormal unit vectors
    probes : (n, 3) float, points : (q, 3) float
    index, weight : (q, k)
    half : bool
        False: the plain first-order Taylor blend (the extrapolation of a single probe uses this).
    guard : bool
        Keep only the fraction alpha of the correction where the gradients disagree (module docstring).
    """
    v = np.asarray(values)
    n = len(v)
    flat = np.ascontiguousarray(v.reshape(n, -1), np.float64)
    gr = np.ascontiguousarray(np.asarray(gradients).reshape(n, len(directions), -1), np.float64)
    out = np.zeros((len(index), flat.shape[1]))
    if guard:
        _blend_grad_guarded(flat, gr, np.ascontiguousarray(directions, np.float64),
                            np.ascontiguousarray(probes, np.float64), np.ascontiguousarray(points, np.float64),
                            np.ascontiguousarray(index, np.int64), np.ascontiguousarray(weight, np.float64), out)
        return out.reshape((len(index),) + v.shape[1:])
    _blend_grad(flat, gr, np.ascontiguousarray(directions, np.float64), np.ascontiguousarray(probes, np.float64),
                np.ascontiguousarray(points, np.float64), np.ascontiguousarray(index, np.int64),
                np.ascontiguousarray(weight, np.float64), 0.5 if half else 1.0, out)
    return out.reshape((len(index),) + v.shape[1:])
