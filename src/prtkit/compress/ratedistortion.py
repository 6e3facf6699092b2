"""Rate-distortion: choosing K and N for a target error or size, and the error-against-bytes sweep.

For a clustering with K clusters the static CPCA error at any N follows from the cluster spectra alone
(error = sum_k sum_{j >= N_k} lambda_kj, Eckart-Young), so one k-means run per K gives the whole curve over N
(and over the total budget for uneven allocation). The search takes the cheapest (K, N) on those curves that
meets the target; iterative fitting and int16 weights are then checked on the real result.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..io.prtcfile import payload_bytes
from .cpca import allocate_vectors, fit_subspaces, iterative_cpca
from .kmeans import kmeans

__all__ = ["Spectra", "cluster_spectra", "Candidate", "plan", "sweep", "DEFAULT_CLUSTER_GRID"]

#: K values the --max-error / --max-bytes search tries (those up to the sample count).
DEFAULT_CLUSTER_GRID = (1, 2, 4, 8, 16, 32, 64, 128, 256)


@dataclass
class Spectra:
    """One k-means clustering and each cluster's scatter spectrum.

    labels (n,) int64; eigvals (K, R) float64 descending; trace (K,) float64 (scatter trace = error at N 0);
    counts (K,) int64.
    """

    labels: np.ndarray
    eigvals: np.ndarray
    trace: np.ndarray
    counts: np.ndarray

    @property
    def k(self) -> int:
        return int(self.trace.shape[0])

    def allocation(self, vectors: int, uneven: bool, dim: int) -> np.ndarray:
        """(K,) vectors per cluster for N = vectors (K * N in total when uneven)."""
        if uneven:
            return allocate_vectors(self.eigvals, self.k * vectors, min(dim, 2 * vectors))
        return np.full(self.k, min(vectors, dim), dtype=np.int64)

    def sse(self, n_vectors: np.ndarray) -> float:
        """Static CPCA squared error with n_vectors[k] vectors in cluster k."""
        keep = np.arange(self.eigvals.shape[1])[None, :] < n_vectors[:, None]
        return float(max(self.trace.sum() - np.where(keep, self.eigvals, 0.0).sum(), 0.0))


def cluster_spectra(x: np.ndarray, k: int, seed: int, spectrum: int) -> Spectra:
    """k-means with K clusters, then the first `spectrum` scatter eigenvalues of every cluster."""
    km = kmeans(x, k, seed=seed)
    m = fit_subspaces(x, km.labels, k, 0, keep_spectrum=spectrum)
    counts = np.bincount(km.labels, minlength=k)
    return Spectra(labels=km.labels, eigvals=m.eigvals, trace=m.residual, counts=counts)


@dataclass
class Candidate:
    """A (K, N) choice with its predicted static error and payload size."""

    clusters: int
    vectors: int
    sse: float
    bytes: int


def plan(spectra: dict, dim: int, energy: float, weights: str, uneven: bool, vectors_grid,
         max_error: float | None = None, max_bytes: int | None = None) -> list[Candidate]:
    """Candidates meeting the target, best first.

    Parameters
    ----------
    spectra : dict K -> Spectra
    dim : int
        c * order**2.
    energy : float
        sum_p |T_p|^2 (relative errors are sqrt(sse / energy)).
    weights : {'float32', 'int16'}
    uneven : bool
    vectors_grid : iterable of int
        N values to consider.
    max_error : float, optional
        Relative RMS target: keep sse <= max_error**2 * energy, cheapest first.
    max_bytes : int, optional
        Payload budget: keep bytes <= max_bytes, lowest error first.
    """
    out = []
    for k, s in spectra.items():
        for nv in vectors_grid:
            alloc = s.allocation(nv, uneven, dim)
            out.append(Candidate(k, nv, s.sse(alloc), payload_bytes(k, alloc, s.counts, dim, weights)))
    if max_error is not None:
        limit = max_error ** 2 * energy
        ok = [c for c in out if c.sse <= limit]
        ok.sort(key=lambda c: (c.bytes, c.sse))
    else:
        ok = [c for c in out if c.bytes <= max_bytes]
        ok.sort(key=lambda c: (c.sse, c.bytes))
    return ok


def sweep(x: np.ndarray, clusters_grid, vectors_grid, modes=("static", "iterative"), weights: str = "float32",
          seed: int = 0, on_step=None) -> list[dict]:
    """Error and size for every mode, K and N of the grids (model errors, float weights).

    Parameters
    ----------
    x : (n, D) float32
        Flattened transfer.
    clusters_grid, vectors_grid : iterables of int
        K values (those above n are skipped) and N values (those above D are skipped).
    modes : subset of ('static', 'iterative')
    on_step : callable(), optional
        Called after every (K, N) point.

    Returns
    -------
    list of dict: mode, clusters, vectors, sse, rel_rms, bytes, ratio.
    """
    n, d = x.shape
    energy = float(np.einsum("ij,ij->", x, x, dtype=np.float64))
    raw = n * d * 4
    rows = []
    for k in clusters_grid:
        if k > n:
            continue
        km = kmeans(x, k, seed=seed)
        counts = np.bincount(km.labels, minlength=k)
        for nv in vectors_grid:
            if nv > d:
                continue
            static = fit_subspaces(x, km.labels, k, nv)
            static.history = [static.sse]
            models = {"static": static}
            if "iterative" in modes:   # with one cluster there is nothing to reassign
                models["iterative"] = iterative_cpca(x, static, nv) if k > 1 else static
            for mode in modes:
                m = models[mode]
                counts = np.bincount(m.labels, minlength=k)
                b = payload_bytes(k, m.n_vectors, counts, d, weights)
                rows.append({"mode": mode, "clusters": k, "vectors": nv, "sse": m.sse,
                             "rel_rms": float(np.sqrt(m.sse / energy)) if energy > 0 else 0.0,
                             "bytes": b, "ratio": raw / b})
            if on_step is not None:
                on_step()
    return rows
