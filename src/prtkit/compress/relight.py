"""Relighting straight from the compressed form (the talk's "How Compression Improves Rendering").

    e_p = T_p . L ~= (M_{c_p} . L) + sum_i w_pi (B_{c_p,i} . L)

The K (N + 1) dot products of length order**2 (per channel) are done once per frame; each sample then costs
N multiply-adds per channel, independent of order**2, and reads only its id and N weights.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from ..errors import PrtkitError
from ..io.prtcfile import INT16_SCALE, PRTCData

__all__ = ["cluster_projections", "exit_radiance"]


def cluster_projections(prtc: PRTCData, light: np.ndarray) -> np.ndarray:
    """Per-cluster dot products with the light: (K, 1 + Nmax, 3) float32.

    Row 0 is M_k . L, row 1 + i is B_ki . L (times 1/32767 for int16 weights, so raw q can be used).
    For monochrome transfer (c = 1) the one channel is dotted with each light channel.
    """
    k, nmax = prtc.n_clusters, prtc.max_vectors
    a = np.concatenate([prtc.means[:, None], prtc.basis], axis=1).astype(np.float64)  # (K, 1+N, c, n2)
    if prtc.n_channels == 3:
        p = np.einsum("kjci,ic->kjc", a, light)
    else:
        p = a[:, :, 0, :] @ light
    if prtc.weight_kind == "int16":
        p[:, 1:] *= 1.0 / INT16_SCALE
    return np.ascontiguousarray(p, dtype=np.float32).reshape(k, nmax + 1, 3)


@nb.njit(parallel=True, fastmath=True, cache=True, nogil=True)
def _shade(ids, w, proj_t, albedo, apply_albedo, out):
    """out[p] = proj_t[k, :, 0] + sum_i w[p, i] proj_t[k, :, 1 + i] with k = ids[p] (times albedo[p]).

    proj_t is (K, 3, 1 + Nmax), channel-major: the weights of one channel are contiguous, so the loop over i is
    one vector multiply-add per channel (measured about 1.3x faster than the (K, 1 + Nmax, 3) layout).
    """
    n, nmax = w.shape
    for p in nb.prange(n):
        k = ids[p]
        r = proj_t[k, 0, 0]
        g = proj_t[k, 1, 0]
        b = proj_t[k, 2, 0]
        for i in range(nmax):  # weights and basis past n_vectors[k] are zero: a fixed trip count is exact
            wi = np.float32(w[p, i])
            r += wi * proj_t[k, 0, i + 1]
            g += wi * proj_t[k, 1, i + 1]
            b += wi * proj_t[k, 2, i + 1]
        if apply_albedo:
            r *= albedo[p, 0]
            g *= albedo[p, 1]
            b *= albedo[p, 2]
        out[p, 0] = r
        out[p, 1] = g
        out[p, 2] = b


def exit_radiance(prtc: PRTCData, light, rotation=None, out: np.ndarray | None = None) -> np.ndarray:
    """Exit radiance of every sample under SH lighting, computed from the compressed form.

    Parameters
    ----------
    prtc : PRTCData
    light : (order**2, 3) array_like
        Lighting SH coefficients (radiance), SH axis first, RGB last.
    rotation : (3, 3) array_like, optional
        Rotate the lighting by R first (g(d) = f(R^T d), prtkit.sh.rotation.rotate_sh).
    out : (n, 3) float32, optional
        Buffer to write into (saves an allocation per frame).

    Returns
    -------
    (n, 3) float32
        e_p = sum_i L_i T_pi, times the albedo when it was kept apart (albedo_applied False).

    Examples
    --------
    >>> e = exit_radiance(load_prtc("bunny.prtc"), light)     # doctest: +SKIP
    """
    n2 = prtc.order ** 2
    light = np.asarray(light, dtype=np.float64)
    if light.shape != (n2, 3):
        raise PrtkitError(f"light must have shape ({n2}, 3) for order {prtc.order} transfer, got {light.shape}")
    if not np.all(np.isfinite(light)):
        raise PrtkitError("light contains NaN or infinite values")
    if rotation is not None:
        from ..sh.rotation import rotate_sh   # the SH layer's rotation (g(d) = f(R^T d))
        light = np.asarray(rotate_sh(light, np.asarray(rotation, dtype=np.float64)), dtype=np.float64)
    proj = cluster_projections(prtc, light)
    n = prtc.n_samples
    if out is None:
        out = np.empty((n, 3), dtype=np.float32)
    elif out.shape != (n, 3) or out.dtype != np.float32:
        raise PrtkitError(f"out must be a ({n}, 3) float32 array")
    albedo = np.ascontiguousarray(prtc.albedo, dtype=np.float32)
    proj_t = np.ascontiguousarray(proj.transpose(0, 2, 1))   # (K, 3, 1 + Nmax): see _shade
    _shade(prtc.cluster_ids, prtc.weights, proj_t, albedo, not prtc.albedo_applied, out)
    return out
