"""Relighting straight from the compressed form (the talk's "How Compression Improves Rendering").

    e_p = T_p . L ~= (M_{c_p} . L) + sum_i w_pi (B_{c_p,i} . L)

The K (N + 1) dot products of length order**2 (per channel) are done once per frame; each sample then costs
N multiply-adds per channel, independent of order**2, and reads only its N weights (and where its result goes).
The samples are read grouped by cluster within blocks (compress/clusterruns.py), so that a cluster's dot
products are one broadcast row and the per-sample loop runs in SIMD vectors; results are written in sample order.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from ..errors import PrtkitError
from ..io.prtcfile import INT16_SCALE, PRTCData
from .clusterruns import ClusterRuns, cluster_runs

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


@nb.njit(inline="always", fastmath=True, nogil=True)
def _four_weights(acc_r, acc_g, acc_b, weights_t, o0, m, j0, j1, proj_t, k, i):
    """acc[j] += sum of weights i .. i + 3 times their rows, for the run j0 .. j1 (the first pass, i = 0, starts
    from the mean's row instead of reading acc: no separate fill). Rows of weights_t are m apart."""
    i1, i2, i3, i4 = i + np.uint64(1), i + np.uint64(2), i + np.uint64(3), i + np.uint64(4)
    r0, r1, r2, r3 = proj_t[k, 0, i1], proj_t[k, 0, i2], proj_t[k, 0, i3], proj_t[k, 0, i4]
    g0, g1, g2, g3 = proj_t[k, 1, i1], proj_t[k, 1, i2], proj_t[k, 1, i3], proj_t[k, 1, i4]
    b0, b1, b2, b3 = proj_t[k, 2, i1], proj_t[k, 2, i2], proj_t[k, 2, i3], proj_t[k, 2, i4]
    p0r, p0g, p0b = proj_t[k, 0, 0], proj_t[k, 1, 0], proj_t[k, 2, 0]
    fresh = i == np.uint64(0)
    o1 = o0 + m
    o2 = o1 + m
    o3 = o2 + m
    for j in range(j0, j1):   # `fresh` is loop-invariant: LLVM unswitches it
        x0 = np.float32(weights_t[o0 + j])
        x1 = np.float32(weights_t[o1 + j])
        x2 = np.float32(weights_t[o2 + j])
        x3 = np.float32(weights_t[o3 + j])
        ar = p0r if fresh else acc_r[j]
        ag = p0g if fresh else acc_g[j]
        ab = p0b if fresh else acc_b[j]
        acc_r[j] = (((ar + x0 * r0) + x1 * r1) + x2 * r2) + x3 * r3
        acc_g[j] = (((ag + x0 * g0) + x1 * g1) + x2 * g2) + x3 * g3
        acc_b[j] = (((ab + x0 * b0) + x1 * b1) + x2 * b2) + x3 * b3


@nb.njit(parallel=True, fastmath=True, cache=True, nogil=True)
def _shade_runs(block, position, run_cluster, run_start, block_runs, weights_t, n_vectors, proj_t, albedo,
                apply_albedo, out):
    """out[p] = proj_t[k, :, 0] + sum_i w[p, i] proj_t[k, :, 1 + i], k = c_p (times albedo[p]), run by run.

    The samples come cluster-sorted within blocks (clusterruns.py): in a run of cluster k the row proj_t[k] is
    a broadcast, and the loop over the run's samples (contiguous in weights_t) is one vector multiply-add per
    weight and channel; int16 weights convert to float32 in the same vectors. The sum runs in the order of the
    sample-order formula (the mean first, then i = 0, 1, ...), so results match it within float32 rounding.
    Weights past n_vectors[k] are zero and skipped. Each block's results go back to sample order from its
    accumulators (in cache) through `position` (reading at random positions in cache measured about 2x faster
    than writing there).
    """
    # indices are uint64: numba then emits no negative-index wraparound, and LLVM vectorises the inner loops
    n = np.uint64(out.shape[0])
    nmax = np.uint64(proj_t.shape[2] - 1)
    bs = np.uint64(block)
    for b in nb.prange(block_runs.shape[0] - 1):
        s0 = np.uint64(b) * bs
        m = min(n, s0 + bs) - s0
        acc_r = np.empty(m, np.float32)
        acc_g = np.empty(m, np.float32)
        acc_b = np.empty(m, np.float32)
        base = s0 * nmax
        for r in range(block_runs[b], block_runs[b + 1]):
            k = np.uint64(run_cluster[r])
            j0 = np.uint64(run_start[r]) - s0
            j1 = np.uint64(run_start[r + 1]) - s0
            nk = np.uint64(n_vectors[k])
            i = np.uint64(0)
            if nk < np.uint64(4):
                for j in range(j0, j1):
                    acc_r[j] = proj_t[k, 0, 0]
                    acc_g[j] = proj_t[k, 1, 0]
                    acc_b[j] = proj_t[k, 2, 0]
            while i + np.uint64(4) <= nk:   # four weights per pass: the accumulators move once per four
                _four_weights(acc_r, acc_g, acc_b, weights_t, base + i * m, m, j0, j1, proj_t, k, i)
                i += np.uint64(4)
            while i < nk:
                i1 = i + np.uint64(1)
                pr, pg, pb = proj_t[k, 0, i1], proj_t[k, 1, i1], proj_t[k, 2, i1]
                o0 = base + i * m
                for j in range(j0, j1):
                    x = np.float32(weights_t[o0 + j])
                    acc_r[j] += x * pr
                    acc_g[j] += x * pg
                    acc_b[j] += x * pb
                i = i1
        # back to sample order: sequential writes, reads from the block's accumulators (in cache)
        if apply_albedo:
            for j in range(s0, s0 + m):
                q = np.uint64(position[j])
                out[j, 0] = acc_r[q] * albedo[j, 0]
                out[j, 1] = acc_g[q] * albedo[j, 1]
                out[j, 2] = acc_b[q] * albedo[j, 2]
        else:
            for j in range(s0, s0 + m):
                q = np.uint64(position[j])
                out[j, 0] = acc_r[q]
                out[j, 1] = acc_g[q]
                out[j, 2] = acc_b[q]


def exit_radiance(prtc: PRTCData, light, rotation=None, out: np.ndarray | None = None,
                  runs: ClusterRuns | None = None) -> np.ndarray:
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
    runs : ClusterRuns, optional
        The samples grouped by cluster (compress/clusterruns.py); by default built on the first call (O(n), a
        copy of the weights) and kept on `prtc`, so later frames only read it.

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
    proj_t = np.ascontiguousarray(proj.transpose(0, 2, 1))   # (K, 3, 1 + Nmax): a cluster's row per channel
    if runs is None:
        runs = cluster_runs(prtc)
    elif runs.n_samples != n or runs.n_max != prtc.max_vectors:
        raise PrtkitError(f"runs were built for {runs.n_samples} samples and {runs.n_max} weights, not "
                          f"{n} and {prtc.max_vectors}")
    _shade_runs(runs.block, runs.position, runs.run_cluster, runs.run_start, runs.block_runs, runs.weights_t,
                np.ascontiguousarray(prtc.n_vectors, dtype=np.int64), proj_t, albedo, not prtc.albedo_applied, out)
    return out
