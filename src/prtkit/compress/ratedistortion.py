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

__all__ = ["Spectra", "cluster_spectra", "Candidate", "plan", "search_candidates", "first_meeting", "sweep", "DEFAULT_CLUSTER_GRID"]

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


def search_candidates(x: np.ndarray, energy: float, clusters: int | None, vectors: int | None, kmax: int,
                      weights: str, uneven: bool, max_error: float | None, max_bytes: int | None, seed: int,
                      show_progress: bool = True) -> tuple[list[Candidate], dict]:
    """The (K, N) candidates meeting a target, best first, and the spectra they came from (K -> Spectra).

    K runs over DEFAULT_CLUSTER_GRID up to `kmax` (or is `clusters`), N over 0..min(D, 64) (or is `vectors`);
    one k-means per K (module docstring). PrtkitError when no choice on the grid reaches the target.

    Parameters
    ----------
    x : (n, D) float32
        Flattened transfer (vectors or matrices).
    energy : float
        sum_p |x_p|^2.
    clusters, vectors : int or None
        Fixed K or N, or None to search it.
    kmax : int
        Largest K.
    weights, uneven, max_error, max_bytes, seed : as in `prtkit.compress.compress`.
    """
    from .._util import progress
    from ..errors import PrtkitError

    d = x.shape[1]
    grid_k = [clusters] if clusters is not None else [k for k in DEFAULT_CLUSTER_GRID if k <= kmax]
    grid_n = [vectors] if vectors is not None else list(range(0, min(d, 64) + 1))
    spectrum = min(d, 2 * max(grid_n)) if uneven else min(d, max(grid_n))
    spectra = {}
    bar = progress(len(grid_k), "rate-distortion search", "K", disable=None if show_progress else True)
    for k in grid_k:
        spectra[k] = cluster_spectra(x, k, seed, max(spectrum, 1))
        bar.update(1)
    bar.close()
    cands = plan(spectra, d, energy, weights, uneven, grid_n, max_error, max_bytes)
    if not cands:
        what = f"relative RMS error {max_error}" if max_error is not None else f"{max_bytes} bytes"
        raise PrtkitError(f"no clusters/vectors choice in K {grid_k[0]}..{grid_k[-1]}, N {grid_n[0]}.."
                          f"{grid_n[-1]} reaches {what}")
    return cands, spectra


#: Candidates a search fits at most before it gives up.
SEARCH_TRIES = 8


def first_meeting(cands, fit, error_of, bytes_of, max_error: float | None, max_bytes: int | None):
    """Fit the candidates best first (`fit(candidate)`) and return the first result whose real error
    (`error_of(result)`) or size (`bytes_of(result)`) meets the target: the prediction is for static CPCA with
    float weights, so iterative refits and int16 rounding are checked here. PrtkitError after SEARCH_TRIES."""
    from ..errors import PrtkitError

    for cand in cands[:SEARCH_TRIES]:
        result = fit(cand)
        if max_error is not None and error_of(result) <= max_error:
            return result
        if max_bytes is not None and bytes_of(result) <= max_bytes:
            return result
    raise PrtkitError(f"the rate-distortion search found no result meeting the target "
                      f"(max_error {max_error}, max_bytes {max_bytes}) in {SEARCH_TRIES} tries")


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
