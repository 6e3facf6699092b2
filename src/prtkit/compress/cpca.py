"""Clustered principal component analysis (Sloan, Hall, Hart, Snyder 2003, "Clustered Principal Components
for Precomputed Radiance Transfer"; Kambhatla & Leen 1997 VQPCA).

Every sample x_p (a flattened transfer vector, D = c * order**2) is approximated in its cluster's affine
subspace, x_p ~= m_k + sum_i w_pi b_ki with orthonormal b_k (the talk's CPCA slide). Two fits:

- static (D3DX FASTLOWQUALITY): k-means, then one PCA per cluster (optimal for piecewise-constant fits);
- iterative (D3DX SLOWHIGHQUALITY, VQPCA): alternately assign every sample to the subspace that reconstructs
  it best and refit each cluster's PCA; every round can only lower the error, and the best round is kept.

The squared error of cluster k with n_k vectors is sum_{j >= n_k} lambda_kj, the scatter matrix eigenvalues it
leaves out (Eckart-Young), so errors and the uneven allocation of vectors come straight from the spectra.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import scipy.linalg
from threadpoolctl import threadpool_limits

from .._util import n_threads
from ..errors import PrtkitError
from ._kernels import best_subspace_from_products
from .kmeans import kmeans, reseed_empty

__all__ = ["CPCAModel", "fit_subspaces", "allocate_vectors", "assign_subspaces", "static_cpca",
           "iterative_cpca"]


@dataclass
class CPCAModel:
    """A fitted CPCA model in float64 (before quantisation).

    Attributes
    ----------
    means : (K, D) float64
    basis : (K, Nmax, D) float64
        Orthonormal rows; rows i >= n_vectors[k] are zero.
    n_vectors : (K,) int64
    labels : (n,) int64
    eigvals : (K, R) float64
        Scatter eigenvalues of each cluster, descending, zero-padded (R = the largest count kept).
    residual : (K,) float64
        Squared error of each cluster: trace of its scatter minus its kept eigenvalues.
    history : list of float
        Total squared error after each accepted round (static fit first).
    """

    means: np.ndarray
    basis: np.ndarray
    n_vectors: np.ndarray
    labels: np.ndarray
    eigvals: np.ndarray
    residual: np.ndarray
    history: list = field(default_factory=list)

    @property
    def sse(self) -> float:
        """Total squared error sum_p |x_p - x~_p|^2."""
        return float(self.residual.sum())

    def weights(self, x: np.ndarray) -> np.ndarray:
        """Projections w_pi = b_{k,i} . (x_p - m_k) of every sample on its cluster's basis: (n, Nmax) float64."""
        n = x.shape[0]
        w = np.zeros((n, self.basis.shape[1]), dtype=np.float64)
        for k, idx in _groups(self.labels, self.means.shape[0]):
            nv = int(self.n_vectors[k])
            if nv:
                w[idx, :nv] = (x[idx].astype(np.float64) - self.means[k]) @ self.basis[k, :nv].T
        return w


def _groups(labels: np.ndarray, k: int):
    """Yield (cluster, sample indices) for every non-empty cluster."""
    order = np.argsort(labels, kind="stable")
    bounds = np.searchsorted(labels[order], np.arange(k + 1))
    for j in range(k):
        if bounds[j + 1] > bounds[j]:
            yield j, order[bounds[j]:bounds[j + 1]]


def allocate_vectors(eigvals: np.ndarray, budget: int, cap: int | None = None) -> np.ndarray:
    """Spread `budget` PCA vectors over clusters by largest remaining eigenvalue (Sloan et al. 2003, sec. 4).

    Each cluster's error falls by lambda_kj when its j-th vector is added; the eigenvalues fall with j, so
    taking the `budget` largest over all clusters (each cluster a prefix) minimises the total error.

    Parameters
    ----------
    eigvals : (K, R) float64
        Scatter eigenvalues, descending per row.
    budget : int
        Total vectors, e.g. K * N.
    cap : int, optional
        Most vectors in any cluster (default R).

    Returns
    -------
    (K,) int64 vector counts, summing to min(budget, K * cap).
    """
    k, r = eigvals.shape
    cap = r if cap is None else min(cap, r)
    g = eigvals[:, :cap]
    budget = int(min(budget, g.size))
    if budget <= 0:
        return np.zeros(k, dtype=np.int64)
    # ties (zero eigenvalues) broken towards low j so every cluster's choice stays a prefix
    key = g.ravel() - 1e-300 * np.tile(np.arange(cap), k)
    top = np.argpartition(-key, budget - 1)[:budget]
    return np.bincount(top // cap, minlength=k).astype(np.int64)


def fit_subspaces(x: np.ndarray, labels: np.ndarray, k: int, vectors: int, uneven: bool = False,
                  cap: int | None = None, keep_spectrum: int | None = None) -> CPCAModel:
    """Fit one PCA per cluster (the M step of CPCA).

    Parameters
    ----------
    x : (n, D) float32
    labels : (n,) int, values in [0, k)
    k : int
    vectors : int
        N vectors per cluster, or N * K in total with `uneven`.
    uneven : bool
        Allocate the K * N vectors by eigenvalue (allocate_vectors) with at most `cap` per cluster.
    cap : int, optional
        Most vectors in one cluster for uneven allocation (default min(D, 2 N)).
    keep_spectrum : int, optional
        Keep this many eigenvalues per cluster in `eigvals` (default the number of vectors stored).

    Returns
    -------
    CPCAModel
    """
    n, d = x.shape
    cap = min(d, 2 * vectors) if cap is None else min(d, cap)
    nmax = cap if uneven else min(vectors, d)
    r = max(nmax, keep_spectrum or 0)
    means = np.zeros((k, d))
    vecs = np.zeros((k, nmax, d))
    eig = np.zeros((k, r))
    trace = np.zeros(k)

    def fit_one(job):
        j, idx = job
        xs = x[idx].astype(np.float64)
        mu = xs.mean(axis=0)
        y = xs - mu
        means[j] = mu
        trace[j] = float(np.einsum("ij,ij->", y, y))
        m = y.shape[0]
        if m <= 1 or r == 0:
            return
        if m >= d:  # eigen-decomposition of the D x D scatter Y^T Y (eq. of PCA); only the r largest
            if 0 < r < d // 2:
                lam, v = scipy.linalg.eigh(y.T @ y, subset_by_index=[d - r, d - 1], driver="evr")
            else:
                lam, v = np.linalg.eigh(y.T @ y)
            lam, v = lam[::-1], v[:, ::-1].T
        else:       # fewer samples than dimensions: the SVD of Y is cheaper and exact
            _, s, v = np.linalg.svd(y, full_matrices=False)
            lam = s * s
        lam = np.maximum(lam, 0.0)
        t = min(r, lam.size)
        eig[j, :t] = lam[:t]
        t = min(nmax, v.shape[0])
        vecs[j, :t] = v[:t]

    jobs = list(_groups(labels, k))
    threads = min(n_threads(), len(jobs))
    # many small LAPACK calls: one BLAS thread each, clusters spread over our own threads (LAPACK drops the GIL)
    with threadpool_limits(1, user_api="blas"):
        if threads > 1:
            with ThreadPoolExecutor(threads) as pool:
                list(pool.map(fit_one, jobs))
        else:
            for job in jobs:
                fit_one(job)
    if uneven:
        nv = allocate_vectors(eig, k * vectors, cap)
    else:
        nv = np.full(k, min(vectors, d), dtype=np.int64)
    keep = np.arange(nmax)[None, :] < nv[:, None]
    vecs *= keep[:, :, None]
    resid = np.maximum(trace - np.where(keep, eig[:, :nmax], 0.0).sum(axis=1), 0.0)
    return CPCAModel(means=means, basis=vecs, n_vectors=nv, labels=np.asarray(labels, dtype=np.int64),
                     eigvals=eig, residual=resid)


def assign_subspaces(x: np.ndarray, model: CPCAModel, block_floats: int = 1 << 20):
    """Assign every sample to the cluster whose affine subspace reconstructs it best (the E step).

    err_k(x) = |x - m_k|^2 - |B_k (x - m_k)|^2, expanded so that one BLAS product per block gives
    x.m_k and B_k x for all k at once; a numba pass takes the minimum. Blocks run on threads with one BLAS
    thread each. Data and means are first shifted by the global mean to keep the float32 cancellation small.

    Returns
    -------
    labels : (n,) int64
    err : (n,) float64, the chosen cluster's squared error per sample (clipped at 0).
    """
    n, d = x.shape
    k, nmax, _ = model.basis.shape
    g = x.mean(axis=0, dtype=np.float64)
    mu = model.means - g
    a = np.concatenate([mu[:, None, :], model.basis], axis=1).reshape(k * (nmax + 1), d)
    at = np.ascontiguousarray(a.T, dtype=np.float32)
    bmu = np.einsum("knd,kd->kn", model.basis, mu)                 # B_k m_k
    const = (np.einsum("ij,ij->i", mu, mu) - np.einsum("kn,kn->k", bmu, bmu)).astype(np.float32)
    bmu32 = np.ascontiguousarray(bmu, dtype=np.float32)
    nvec = model.n_vectors.astype(np.int64)
    labels = np.empty(n, dtype=np.int64)
    err = np.empty(n, dtype=np.float64)
    block = max(16, min(4096, block_floats // (k * (nmax + 1))))
    gf = g.astype(np.float32)

    def one(s):
        e = min(n, s + block)
        xs = x[s:e] - gf
        x2 = np.einsum("ij,ij->i", xs, xs)
        best_subspace_from_products(xs @ at, nmax + 1, const, bmu32, nvec, x2, labels[s:e], err[s:e])

    with threadpool_limits(1, user_api="blas"), ThreadPoolExecutor(n_threads()) as pool:
        list(pool.map(one, range(0, n, block)))
    return labels, err


def _check(x: np.ndarray, k: int, vectors: int):
    n, d = x.shape
    if not 1 <= k <= n:
        raise PrtkitError(f"clusters must be in 1..{n} (the number of samples), got {k}")
    if not 0 <= vectors <= d:
        raise PrtkitError(f"vectors must be in 0..{d} (the transfer dimension c * order**2), got {vectors}")


def static_cpca(x: np.ndarray, k: int, vectors: int, seed: int = 0, uneven: bool = False,
                cap: int | None = None, kmeans_iter: int = 300, tol: float = 1e-4, on_iter=None) -> CPCAModel:
    """Static CPCA: k-means (VQ) then one PCA per cluster.

    Parameters
    ----------
    x : (n, D) float32
    k, vectors : int
        Clusters and PCA vectors per cluster (K * N in total with `uneven`).
    seed : int
    uneven, cap : see fit_subspaces.

    Examples
    --------
    >>> x = np.random.default_rng(1).normal(size=(500, 12)).astype(np.float32)
    >>> static_cpca(x, 4, 3).basis.shape
    (4, 3, 12)
    """
    _check(x, k, vectors)
    km = kmeans(x, k, seed=seed, max_iter=kmeans_iter, tol=tol, on_iter=on_iter)
    model = fit_subspaces(x, km.labels, k, vectors, uneven=uneven, cap=cap)
    model.history = [model.sse]
    return model


def iterative_cpca(x: np.ndarray, start: CPCAModel, vectors: int, uneven: bool = False, cap: int | None = None,
                   max_iter: int = 30, tol: float = 1e-4, on_iter=None) -> CPCAModel:
    """Iterative CPCA (VQPCA): reassign each sample to its best affine subspace, refit, repeat.

    Stops when a round lowers the total squared error by less than `tol` (relative) or after `max_iter` rounds;
    returns the best model seen, so the error never rises. `history` lists the accepted errors (start first).

    Parameters
    ----------
    x : (n, D) float32
    start : CPCAModel
        Usually static_cpca's result.
    vectors, uneven, cap : as for fit_subspaces.
    on_iter : callable(round, sse), optional
    """
    k = start.means.shape[0]
    best = start
    history = list(start.history) if start.history else [start.sse]
    for it in range(1, max_iter + 1):
        labels, err = assign_subspaces(x, best)
        labels = reseed_empty(labels, err, k)
        model = fit_subspaces(x, labels, k, vectors, uneven=uneven, cap=cap)
        if on_iter is not None:
            on_iter(it, model.sse)
        if model.sse >= best.sse:
            break
        gain = (best.sse - model.sse) / max(best.sse, 1e-300)
        best = model
        history.append(model.sse)
        if gain < tol:
            break
    best.history = history
    return best
