"""Vector quantisation: k-means (Lloyd / LBG) with greedy k-means++ seeding.

The first stage of static CPCA (D3DX's FASTLOWQUALITY; the talk's "Static PCA: VQ, followed by one-time
per-cluster PCA"). Distances use the expansion |x - c|^2 = |x|^2 - 2 x.c + |c|^2 so that the work is one
BLAS matrix product per block of samples, blocks spread over threads (one BLAS thread each, as scikit-learn
does); the nearest-center pass and the centroid sums are numba kernels.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np
from threadpoolctl import threadpool_limits

from .._util import n_threads
from ._kernels import cluster_sums, nearest_from_products

__all__ = ["KMeansResult", "kmeans", "kmeans_plus_plus", "assign_nearest", "reseed_empty"]

_BLOCK = 4096  # at most this many samples per distance block; blocks of ~1M products stay in cache


@dataclass
class KMeansResult:
    """centers (K, D) float32, labels (n,) int64, inertia (sum of squared distances, float), n_iter."""

    centers: np.ndarray
    labels: np.ndarray
    inertia: float
    n_iter: int


def assign_nearest(x: np.ndarray, centers: np.ndarray, x2: np.ndarray | None = None, pool=None):
    """Nearest center of every sample.

    Parameters
    ----------
    x : (n, D) float32
    centers : (K, D) float32
    x2 : (n,) float32, optional
        Precomputed |x|^2.
    pool : concurrent.futures.Executor, optional
        Blocks of samples are spread over its threads (each block: one BLAS product, then a numba pass).

    Returns
    -------
    labels : (n,) int64
    dist2 : (n,) float64
        Squared distance to that center (clipped at 0 against rounding).
    """
    n = x.shape[0]
    if x2 is None:
        x2 = np.einsum("ij,ij->i", x, x)
    c2 = np.einsum("ij,ij->i", centers, centers).astype(np.float32)
    labels = np.empty(n, dtype=np.int64)
    dist2 = np.empty(n, dtype=np.float64)
    ct = np.ascontiguousarray(centers.T, dtype=np.float32)
    block = max(256, min(_BLOCK, (1 << 20) // centers.shape[0]))

    def one(s):
        e = min(n, s + block)
        nearest_from_products(x[s:e] @ ct, c2, x2[s:e], labels[s:e], dist2[s:e])

    starts = range(0, n, block)
    if pool is None:
        for s in starts:
            one(s)
    else:
        list(pool.map(one, starts))
    return labels, dist2


def kmeans_plus_plus(x: np.ndarray, k: int, rng: np.random.Generator, x2: np.ndarray | None = None,
                     pool=None) -> np.ndarray:
    """Greedy k-means++ seeding (Arthur & Vassilvitskii 2007, with 2 + log k local trials per center).

    Each new center is drawn with probability proportional to the squared distance to the nearest chosen one;
    of the trials, the one lowering the potential sum_p min_c |x_p - c|^2 most is kept.

    Parameters
    ----------
    x : (n, D) float32
    k : int
    rng : numpy.random.Generator
    x2 : (n,) float32, optional
        Precomputed |x|^2.
    pool : concurrent.futures.Executor, optional
        Row blocks of the distance computations are spread over its threads.

    Returns
    -------
    (k, D) float32 centers (rows of x).
    """
    n = x.shape[0]
    if x2 is None:
        x2 = np.einsum("ij,ij->i", x, x)
    trials = 2 + int(np.log(k))
    centers = np.empty((k, x.shape[1]), dtype=x.dtype)
    first = int(rng.integers(n))
    centers[0] = x[first]
    closest = np.maximum(x2 - 2.0 * (x @ x[first]) + x2[first], 0.0).astype(np.float64)
    parts = 1 if pool is None else max(1, min(pool._max_workers, n // 2048))
    bounds = np.linspace(0, n, parts + 1).astype(np.int64)
    spans = list(zip(bounds[:-1], bounds[1:]))

    def trial_distances(span, xct, x2c):
        s, e = span
        d = x[s:e] @ xct
        d *= -2.0
        d += x2[s:e, None]
        d += x2c[None, :]
        np.maximum(d, 0.0, out=d)
        d = np.minimum(d, closest[s:e, None])
        return d, d.sum(axis=0)

    for c in range(1, k):
        pot = closest.sum()
        if pot <= 0.0:  # every sample already sits on a center: any remaining choice is as good
            cand = rng.integers(n, size=trials)
        else:
            cand = np.searchsorted(np.cumsum(closest), rng.random(trials) * pot)
            np.minimum(cand, n - 1, out=cand)
        xc = x[cand]
        xct = np.ascontiguousarray(xc.T)
        x2c = x2[cand]
        if pool is None:
            res = [trial_distances(sp, xct, x2c) for sp in spans]
        else:
            res = list(pool.map(lambda sp: trial_distances(sp, xct, x2c), spans))
        best = int(np.argmin(sum(r[1] for r in res)))   # the trial leaving the least potential
        centers[c] = xc[best]
        for (s, e), (d, _) in zip(spans, res):
            closest[s:e] = d[:, best]
    return centers


def _centroids(x: np.ndarray, labels: np.ndarray, k: int):
    """Cluster sums divided by counts: (K, D) float64 means and (K,) int64 counts (empty clusters: 0 rows)."""
    sums, counts = cluster_sums(x, labels, k, 4 * n_threads())
    with np.errstate(invalid="ignore", divide="ignore"):
        means = sums / counts[:, None]
    return means, counts


def kmeans(x: np.ndarray, k: int, seed: int = 0, max_iter: int = 300, tol: float = 1e-4,
           on_iter=None) -> KMeansResult:
    """Lloyd's k-means (LBG vector quantisation) from greedy k-means++ seeds.

    Minimises sum_p |x_p - c_{l_p}|^2. Stops when the labels stop changing, when the total squared center
    shift falls below tol * mean per-dimension variance (scikit-learn's criterion), or after max_iter rounds.
    An empty cluster is re-seeded with the sample farthest from its center.

    Parameters
    ----------
    x : (n, D) float32
    k : int, 1 <= k <= n
    seed : int
    max_iter : int
    tol : float
    on_iter : callable(iteration, inertia), optional
        Progress hook.

    Returns
    -------
    KMeansResult

    Examples
    --------
    >>> x = np.random.default_rng(0).normal(size=(1000, 8)).astype(np.float32)
    >>> kmeans(x, 4).centers.shape
    (4, 8)
    """
    x = np.ascontiguousarray(x, dtype=np.float32)
    # like scikit-learn: one BLAS thread per block and blocks over our threads (robust on loaded machines)
    with threadpool_limits(1, user_api="blas"), ThreadPoolExecutor(n_threads()) as pool:
        return _lloyd(x, k, seed, max_iter, tol, on_iter, pool)


def reseed_empty(labels: np.ndarray, err: np.ndarray, k: int) -> np.ndarray:
    """Give every empty cluster one of the worst-fit samples as a fresh seed (this lowers the error).

    Samples are taken worst first, each only from a cluster that still has more than one sample *after* the
    moves made so far (the counts are updated per move), so reseeding never empties another cluster.

    Parameters
    ----------
    labels : (n,) int64 cluster of each sample (changed in place and returned)
    err : (n,) float64 each sample's fitting error
    k : int

    Examples
    --------
    >>> reseed_empty(np.array([0, 0, 1, 1, 1]), np.array([9.0, 8.0, 1.0, 2.0, 3.0]), 4).tolist()
    [2, 0, 1, 1, 3]
    """
    counts = np.bincount(labels, minlength=k)
    empty = np.flatnonzero(counts == 0)
    if not empty.size:
        return labels
    targets = iter(empty)
    target = next(targets)
    for p in np.argsort(err, kind="stable")[::-1]:
        src = labels[p]
        if counts[src] > 1:
            counts[src] -= 1
            labels[p] = target
            counts[target] += 1
            target = next(targets, None)
            if target is None:
                break
    return labels


def _lloyd(x, k, seed, max_iter, tol, on_iter, pool) -> KMeansResult:
    n = x.shape[0]
    rng = np.random.default_rng(seed)
    x2 = np.einsum("ij,ij->i", x, x)
    centers = kmeans_plus_plus(x, k, rng, x2, pool)
    thresh = tol * float(np.mean(np.var(x, axis=0, dtype=np.float64)))
    labels = None
    it = 0
    for it in range(1, max_iter + 1):
        new_labels, dist2 = assign_nearest(x, centers, x2, pool)
        means, counts = _centroids(x, new_labels, k)
        empty = np.flatnonzero(counts == 0)
        if empty.size:  # re-seed on the worst-fit samples, which lowers the error
            new_labels = reseed_empty(new_labels, dist2, k)
            means, counts = _centroids(x, new_labels, k)
        shift = float(np.sum((means - centers) ** 2))
        centers = means.astype(np.float32)
        if on_iter is not None:
            on_iter(it, float(dist2.sum()))
        if labels is not None and np.array_equal(labels, new_labels):
            labels = new_labels
            break
        labels = new_labels
        if shift <= thresh:
            break
    labels, dist2 = assign_nearest(x, centers, x2, pool)
    return KMeansResult(centers=centers, labels=labels, inertia=float(dist2.sum()), n_iter=it)
