"""Light leaks: probes inside geometry and probes behind walls (docs/volume.md, "Leaks").

* **Inside geometry.** A probe whose rays hit back faces more than `BACKFACE_LIMIT` of the time is inside a
  closed object (a wall, a pillar). It is invalidated: it gets weight 0 in interpolation and its stored values are
  replaced by the mean of its valid neighbours (dilation), for engines that interpolate blindly.
* **Behind a wall.** A wall thinner than the probe spacing lets a probe in the lit room contribute to a point in
  the dark room next door. Each probe keeps depth moments (mean distance mu and mean squared distance mu2 to the
  nearest surface) in an octahedral map; the weight of probe p for query x is Chebyshev's one-sided bound on
  P(depth >= |x - p|) (DDGI: Majercik et al. 2019, eq. 5), cubed as DDGI does to sharpen the falloff:

      w_vis = 1                                      if d <= mu(w)
      w_vis = (sigma^2 / (sigma^2 + (d - mu)^2))^3,  sigma^2 = max(mu2 - mu^2, eps)   otherwise

  with d = |x - p| and w = (x - p) / d; the final weights are w_trilinear * w_vis, renormalised.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from .octahedral import octahedral_encode

__all__ = ["BACKFACE_LIMIT", "visibility_weights", "invalid_probes", "dilate"]

#: Back-face fraction above which a probe counts as inside geometry (DDGI's probe relocation uses 25%).
BACKFACE_LIMIT = 0.25
#: Variance floor of the Chebyshev test, as a fraction of the squared probe-to-query distance.
VARIANCE_FLOOR = 1e-4


def invalid_probes(backface: np.ndarray, limit: float = BACKFACE_LIMIT) -> np.ndarray:
    """(n,) bool: probes inside geometry (back-face fraction above `limit`).

    Examples
    --------
    >>> invalid_probes(np.array([0.0, 0.1, 0.9])).tolist()
    [False, False, True]
    """
    return np.asarray(backface) > limit


def dilate(values: np.ndarray, positions: np.ndarray, valid: np.ndarray, radius: float) -> np.ndarray:
    """Replace the values of invalid probes by the mean of the valid ones within `radius` (repeated, growing the
    valid set, until every probe with a valid neighbour chain is filled).

    Parameters
    ----------
    values : (n, ...) array
    positions : (n, 3) float
    valid : (n,) bool
    radius : float (e.g. sqrt(3) times the grid spacing: the 26 neighbours)

    Returns
    -------
    (n, ...) array, a copy

    Examples
    --------
    >>> v = np.array([1.0, 0.0, 3.0]); p = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0]], float)
    >>> dilate(v, p, np.array([True, False, True]), 1.1).tolist()
    [1.0, 2.0, 3.0]
    """
    from scipy.spatial import cKDTree

    out = np.array(values, copy=True)
    ok = np.asarray(valid, bool).copy()
    tree = cKDTree(positions)
    while not ok.all():
        todo = np.flatnonzero(~ok)
        nbrs = tree.query_ball_point(positions[todo], radius)
        filled = []
        for i, nb in zip(todo, nbrs):
            good = [j for j in nb if ok[j]]
            if good:
                out[i] = out[good].mean(axis=0)
                filled.append(i)
        if not filled:
            break
        ok[filled] = True
    return out


@njit(cache=True, nogil=True)
def _bilinear(depth, p, u, v):
    """Bilinear lookup (clamped at the map's edge) of probe p's depth moments at map coordinates (u, v)."""
    r = depth.shape[1]
    x = min(max((u + 1.0) * 0.5 * r - 0.5, 0.0), r - 1.0)
    y = min(max((v + 1.0) * 0.5 * r - 0.5, 0.0), r - 1.0)
    i0 = min(int(x), r - 2) if r > 1 else 0
    j0 = min(int(y), r - 2) if r > 1 else 0
    fx = x - i0
    fy = y - j0
    m = np.zeros(2)
    for k in range(2):
        a = depth[p, j0, i0, k] * (1 - fx) + depth[p, j0, i0 + 1, k] * fx
        b = depth[p, j0 + 1, i0, k] * (1 - fx) + depth[p, j0 + 1, i0 + 1, k] * fx
        m[k] = a * (1 - fy) + b * fy
    return m[0], m[1]


@njit(cache=True, nogil=True, parallel=True)
def _visibility(points, idx, probes, depth, out):
    for q in prange(points.shape[0]):
        for c in range(idx.shape[1]):
            p = idx[q, c]
            dx = points[q, 0] - probes[p, 0]
            dy = points[q, 1] - probes[p, 1]
            dz = points[q, 2] - probes[p, 2]
            d = np.sqrt(dx * dx + dy * dy + dz * dz)
            if d < 1e-12:
                out[q, c] = 1.0
                continue
            u, v = octahedral_encode(dx / d, dy / d, dz / d)
            mu, mu2 = _bilinear(depth, p, u, v)
            if d <= mu:
                out[q, c] = 1.0
            else:
                var = max(mu2 - mu * mu, VARIANCE_FLOOR * d * d)
                w = var / (var + (d - mu) * (d - mu))
                out[q, c] = w * w * w


def visibility_weights(points, index, probes, depth) -> np.ndarray:
    """(q, k) float64 Chebyshev visibility of each query point from its k interpolation probes (module docstring).

    Parameters
    ----------
    points : (q, 3) float (already clamped to the volume)
    index : (q, k) int64 probe indices
    probes : (n, 3) float probe positions
    depth : (n, r, r, 2) float32 depth moments (VolumeSamples.depth)
    """
    out = np.empty(np.shape(index), np.float64)
    _visibility(np.ascontiguousarray(points, np.float64), np.ascontiguousarray(index, np.int64),
                np.ascontiguousarray(probes, np.float64), np.ascontiguousarray(depth, np.float32), out)
    return out
