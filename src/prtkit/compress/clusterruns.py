"""Samples grouped by cluster inside blocks: the layout the relighting kernel reads (compress/relight.py).

CPCA relighting costs, per sample p of cluster k = c_p (Sloan, Hall, Hart, Snyder 2003, eq. 4):

    e_p = P_k0 + sum_i w_pi P_ki,        P_ki = B_ki . L  (P_k0 = M_k . L)

In sample order every sample fetches its own cluster's row P_k, so the loop over samples cannot be vectorised.
Here the samples of each block of B consecutive samples are sorted by cluster (a stable counting sort) and
their weights stored transposed, (Nmax, m) per block: within a run of one cluster P_k is a broadcast and the
loop over the run's samples is a vector multiply-add per weight. `position` finds each sample's result among
the block's accumulators (B * 12 bytes, in the core's cache), so the output is written once, in sample order.

The layout is built once per compressed data set (`ClusterRuns.build`, O(n), parallel over blocks) and does not
change the .prtc file. It holds a copy of the weights (same dtype) and 2 bytes per sample.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba as nb
import numpy as np

from ..errors import PrtkitError

__all__ = ["block_size", "ClusterRuns", "cluster_runs"]


def block_size(n_clusters: int) -> int:
    """Samples per block for K clusters: 64 K within 8192 .. 65536.

    Runs of one cluster are then about 64 samples long (enough for 8- and 16-wide vectors), and a block's
    accumulators and output (B * 24 bytes, 192 KB at B = 8192) stay in a core's L2 cache. At most 65536: the
    positions are uint16.

    Examples
    --------
    >>> block_size(64), block_size(256), block_size(4096)
    (8192, 16384, 65536)
    """
    return int(min(65536, max(8192, 64 * int(n_clusters))))


@dataclass(frozen=True)
class ClusterRuns:
    """Cluster-sorted runs of samples, block by block, with the weights in run order (module docstring).

    Attributes
    ----------
    block : int
        Samples per block B (the last block may be shorter).
    position : (n,) uint16
        position[p] is the sorted position of sample p within its block (the block starting at s0 = p - p % B).
    run_cluster : (R,) int32
        Cluster of each run.
    run_start : (R + 1,) int64
        Runs cover sorted positions run_start[r] .. run_start[r + 1] (global positions, blocks in order).
    block_runs : (n_blocks + 1,) int64
        Block b holds runs block_runs[b] .. block_runs[b + 1].
    weights_t : (n * Nmax,) int16 or float32
        The weights in sorted order, block b's (Nmax, m) matrix at offset b * B * Nmax.
    n_max : int
        Nmax, weights per sample.
    source : tuple
        (cluster_ids, weights) the layout was built from (identity is the cache check of `cluster_runs`).

    Examples
    --------
    >>> ids = np.array([1, 0, 1, 0], np.uint8)
    >>> w = np.arange(8, dtype=np.int16).reshape(4, 2)
    >>> runs = ClusterRuns.build(ids, w, n_clusters=2)
    >>> runs.run_cluster.tolist(), runs.run_start.tolist(), runs.position.tolist()
    ([0, 1], [0, 2, 4], [2, 0, 3, 1])
    >>> runs.weights_t.tolist()     # (Nmax, m): weight 0 of samples 1, 3, 0, 2, then weight 1
    [2, 6, 0, 4, 3, 7, 1, 5]
    """

    block: int
    position: np.ndarray
    run_cluster: np.ndarray
    run_start: np.ndarray
    block_runs: np.ndarray
    weights_t: np.ndarray
    n_max: int
    source: tuple

    @property
    def n_samples(self) -> int:
        return int(self.position.shape[0])

    @property
    def nbytes(self) -> int:
        """Bytes held (the weights copy, positions and run tables)."""
        return sum(int(a.nbytes) for a in (self.position, self.run_cluster, self.run_start, self.block_runs,
                                          self.weights_t))

    @classmethod
    def build(cls, cluster_ids: np.ndarray, weights: np.ndarray, n_clusters: int,
              block: int | None = None) -> "ClusterRuns":
        """Group `cluster_ids` (n,) and `weights` (n, Nmax) by cluster within blocks of `block` samples.

        Parameters
        ----------
        cluster_ids : (n,) uint8 or uint16
            Values in 0 .. n_clusters - 1 (checked by PRTCData.validate).
        weights : (n, Nmax) int16 or float32
        n_clusters : int
        block : int, optional
            Samples per block, 1 .. 65536 (default `block_size(n_clusters)`).
        """
        block = block_size(n_clusters) if block is None else int(block)
        if not 1 <= block <= 65536:
            raise PrtkitError(f"block must be in 1..65536 (position is uint16), got {block}")
        ids = np.ascontiguousarray(cluster_ids)
        w = np.ascontiguousarray(weights)
        n = ids.shape[0]
        if w.ndim != 2 or w.shape[0] != n:
            raise PrtkitError(f"weights must have shape ({n}, Nmax), got {w.shape}")
        n_blocks = (n + block - 1) // block
        counts = _run_counts(ids, n_clusters, block, n_blocks)
        block_runs = np.zeros(n_blocks + 1, np.int64)
        np.cumsum(counts, out=block_runs[1:])
        r = int(block_runs[-1])
        position = np.empty(n, np.uint16)
        run_cluster = np.empty(r, np.int32)
        run_start = np.empty(r + 1, np.int64)
        run_start[r] = n
        weights_t = np.empty(n * w.shape[1], w.dtype)
        _fill(ids, w, n_clusters, block, block_runs, position, run_cluster, run_start, weights_t)
        return cls(block=block, position=position, run_cluster=run_cluster, run_start=run_start, block_runs=block_runs,
                   weights_t=weights_t, n_max=int(w.shape[1]), source=(cluster_ids, weights))


def cluster_runs(prtc) -> ClusterRuns:
    """The ClusterRuns of a PRTCData, built on first use and kept on the object (`prtc._cluster_runs`).

    The cache is rebuilt when `cluster_ids` or `weights` are replaced by other arrays; after changing them in
    place, delete `prtc._cluster_runs` (or call ClusterRuns.build yourself).

    Examples
    --------
    >>> runs = cluster_runs(load_prtc("bunny.prtc"))    # doctest: +SKIP
    """
    cached = prtc.__dict__.get("_cluster_runs")
    if cached is not None and cached.source[0] is prtc.cluster_ids and cached.source[1] is prtc.weights:
        return cached
    runs = ClusterRuns.build(prtc.cluster_ids, prtc.weights, prtc.n_clusters)
    prtc.__dict__["_cluster_runs"] = runs
    return runs


@nb.njit(parallel=True, cache=True, nogil=True)
def _run_counts(ids, k, block, n_blocks):
    """(n_blocks,) int64: how many clusters occur in each block."""
    n = ids.shape[0]
    out = np.zeros(n_blocks, np.int64)
    for b in nb.prange(n_blocks):
        seen = np.zeros(k, np.uint8)
        for p in range(b * block, min(n, (b + 1) * block)):
            seen[ids[p]] = 1
        out[b] = seen.sum()
    return out


@nb.njit(parallel=True, cache=True, nogil=True)
def _fill(ids, w, k, block, block_runs, position, run_cluster, run_start, weights_t):
    """Stable counting sort of each block by cluster: positions, runs and the transposed weights."""
    n, nmax = w.shape
    for b in nb.prange(block_runs.shape[0] - 1):
        s0 = b * block
        m = min(n, s0 + block) - s0
        start = np.zeros(k + 1, np.int64)
        for j in range(m):
            start[ids[s0 + j] + 1] += 1
        r = block_runs[b]
        for c in range(k):   # runs in cluster order; start[c] becomes the first position of cluster c
            if start[c + 1] > 0:
                run_cluster[r] = c
                run_start[r] = s0 + start[c]
                r += 1
            start[c + 1] += start[c]
        base = s0 * nmax
        for j in range(m):
            q = start[ids[s0 + j]]
            start[ids[s0 + j]] = q + 1
            position[s0 + j] = q
            for i in range(nmax):
                weights_t[base + i * m + q] = w[s0 + j, i]
