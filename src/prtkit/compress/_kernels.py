"""numba kernels behind k-means: row-wise nearest center and per-cluster sums (parallel over samples).

The argmin loops start from the first candidate, not from np.inf, and use LLVM's fast-math flags without
`nnan` / `ninf`: with those flags an infinity or a NaN anywhere is undefined behaviour (numba's fastmath=True
includes them), and the inputs here are only checked finite upstream.
"""

from __future__ import annotations

import numba as nb
import numpy as np

#: fastmath=True minus nnan and ninf (which make any inf or NaN operand undefined behaviour).
_FAST = {"nsz", "arcp", "contract", "afn", "reassoc"}


@nb.njit(fastmath=_FAST, cache=True, nogil=True)
def nearest_from_products(g, c2, x2, labels, dist2):
    """labels[p] = argmin_k |c_k|^2 - 2 g[p, k]; dist2[p] = that + |x_p|^2 (clipped at 0).

    g : (m, K) float32, the products x_p . c_k; c2 : (K,) float32; x2 : (m,) float32;
    labels : (m,) int64 and dist2 : (m,) float64 are written.
    """
    m, k = g.shape
    for p in range(m):  # serial: callers run one block per thread (the GIL is released)
        best = c2[0] - 2.0 * g[p, 0]
        arg = 0
        for j in range(1, k):
            v = c2[j] - 2.0 * g[p, j]
            if v < best:
                best = v
                arg = j
        labels[p] = arg
        d = best + x2[p]
        dist2[p] = d if d > 0.0 else 0.0


@nb.njit(parallel=True, cache=True, nogil=True)
def cluster_sums(x, labels, k, n_chunks):
    """(K, D) float64 sums of the samples of each cluster and (K,) int64 counts.

    Each of n_chunks contiguous sample ranges accumulates into its own buffer (no races), then they are added.
    """
    n, d = x.shape
    part = np.zeros((n_chunks, k, d))
    cnt = np.zeros((n_chunks, k), dtype=np.int64)
    step = (n + n_chunks - 1) // n_chunks
    for c in nb.prange(n_chunks):
        for p in range(c * step, min(n, (c + 1) * step)):
            j = labels[p]
            cnt[c, j] += 1
            for i in range(d):
                part[c, j, i] += x[p, i]
    return part.sum(axis=0), cnt.sum(axis=0)


@nb.njit(fastmath=_FAST, cache=True, nogil=True)
def best_subspace_from_products(p, n1, const, bmu, nvec, x2, labels, err):
    """E step of iterative CPCA for one block of samples (serial; callers run blocks on threads).

    p : (m, K * n1) float32, per cluster k the products [x.m_k, B_k x] (n1 = Nmax + 1 columns);
    const : (K,) float32 = |m_k|^2 - |B_k m_k|^2; bmu : (K, Nmax) float32 = B_k m_k; nvec : (K,) int;
    x2 : (m,) float32. Writes labels (m,) int64 = argmin_k err_k and err (m,) float64, where
    err_k = |x - m_k|^2 - |B_k (x - m_k)|^2 = x2 - 2 x.m_k - |B_k x|^2 + 2 (B_k x).(B_k m_k) + const_k.
    """
    m = p.shape[0]
    k_count = const.shape[0]
    for s in range(m):
        best = 0.0
        arg = 0
        for k in range(k_count):
            base = k * n1
            e = const[k] - 2.0 * p[s, base]
            for i in range(nvec[k]):
                v = p[s, base + 1 + i]
                e += v * (2.0 * bmu[k, i] - v)
            if k == 0 or e < best:
                best = e
                arg = k
        labels[s] = arg
        d = best + x2[s]
        err[s] = d if d > 0.0 else 0.0
