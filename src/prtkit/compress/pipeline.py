"""`compress`: PRTData in, PRTCData out (static or iterative CPCA, even or uneven vectors, or a target)."""

from __future__ import annotations

import time

import numpy as np

from .. import __version__
from .._util import progress
from ..errors import PrtkitError
from ..io.prtcfile import PRTCData, payload_bytes
from ..io.prtfile import PRTData
from .cpca import fit_subspaces, iterative_cpca
from .encode import encode, flatten_transfer
from .kmeans import kmeans
from .metrics import compression_error
from .ratedistortion import first_meeting, search_candidates

__all__ = ["compress", "MODES", "WEIGHT_KINDS", "MAX_CLUSTERS"]

MODES = ("static", "iterative")
WEIGHT_KINDS = ("float32", "int16")
MAX_CLUSTERS = 65536  # uint16 cluster ids


def _check_int(name, value, lo, hi):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not lo <= value <= hi:
        raise PrtkitError(f"{name} must be an integer in {lo}..{hi}, got {value!r}")
    return int(value)


def compress(prt: PRTData, clusters: int | None = None, vectors: int | None = None, mode: str = "static",
             weights: str = "float32", uneven: bool = False, max_error: float | None = None,
             max_bytes: int | None = None, seed: int = 0, max_iter: int = 30, tol: float = 1e-4,
             show_progress: bool = True) -> PRTCData:
    """Compress a transfer with clustered PCA.

    Parameters
    ----------
    prt : PRTData
        transfer (n, c, order**2) float32, any c in (1, 3), order and sample kind.
    clusters : int, optional
        K, 1..min(n, 65536) (default 64, or searched with a target).
    vectors : int, optional
        N PCA vectors per cluster, 0..c * order**2 (default 8, or searched with a target).
    mode : {'static', 'iterative'}
        static: k-means then PCA per cluster (D3DX FASTLOWQUALITY); iterative: then reassign samples to the
        affine subspace that fits them best and refit until the error stops falling (SLOWHIGHQUALITY).
    weights : {'float32', 'int16'}
        int16 stores q = round(32767 w / s) with s folded into the basis (D3DX NormalizeData).
    uneven : bool
        Spread the K * N vectors over clusters by eigenvalue (at most min(D, 2 N) in one cluster).
    max_error : float, optional
        Target relative RMS error; the cheapest (K, N) meeting it is chosen (rate-distortion search).
    max_bytes : int, optional
        Target payload bytes; the most accurate (K, N) that fits is chosen.
    seed : int
        Seeds k-means++ (the result is deterministic for a given seed).
    max_iter, tol : iterative rounds and the relative gain below which they stop.
    show_progress : bool

    Returns
    -------
    PRTCData
        With metadata["compression"]: mode, clusters, vectors, n_vectors_total, uneven, weights, seed,
        iterations, history (sse per round), sse, rel_rms, payload_bytes, uncompressed_bytes, ratio, time_s.

    Examples
    --------
    >>> prtc = compress(load_prt("bunny.prt"), clusters=64, vectors=8, mode="iterative")   # doctest: +SKIP
    >>> prtc = compress(prt, max_error=0.02)                                              # doctest: +SKIP
    """
    t0 = time.perf_counter()
    if not isinstance(prt, PRTData):
        raise PrtkitError(f"compress needs a PRTData, got {type(prt).__name__}")
    prt.validate("input transfer")
    n = prt.n_samples
    if n == 0:
        raise PrtkitError("input transfer has no samples")
    if mode not in MODES:
        raise PrtkitError(f"mode must be one of {MODES}, got {mode!r}")
    if weights not in WEIGHT_KINDS:
        raise PrtkitError(f"weights must be one of {WEIGHT_KINDS}, got {weights!r}")
    x = flatten_transfer(prt)
    d = x.shape[1]
    kmax = min(n, MAX_CLUSTERS)
    if clusters is not None:
        clusters = _check_int("clusters", clusters, 1, kmax)
    if vectors is not None:
        vectors = _check_int("vectors", vectors, 0, d)
    _check_int("max_iter", max_iter, 0, 10 ** 6)
    if max_error is not None and max_bytes is not None:
        raise PrtkitError("give either max_error or max_bytes, not both")
    energy = float(np.einsum("ij,ij->", x, x, dtype=np.float64))
    raw = n * d * 4
    target = None

    if max_error is not None or max_bytes is not None:
        if max_error is not None and not (np.isfinite(max_error) and max_error > 0):
            raise PrtkitError(f"max_error must be a relative RMS error > 0 (float32 storage is not exact), "
                              f"got {max_error!r}")
        if max_bytes is not None:
            max_bytes = _check_int("max_bytes", max_bytes, 1, 2 ** 62)
            least = payload_bytes(1, [0], [n], d, weights)        # one mean, an id byte per sample
            if max_bytes < least:
                raise PrtkitError(f"max_bytes {max_bytes} is below the smallest possible size, {least} bytes "
                                  f"(one cluster mean and one id byte per sample)")
        cands, spectra = search_candidates(x, energy, clusters, vectors, kmax, weights, uneven, max_error,
                                           max_bytes, seed, show_progress)
        target = {"max_error": max_error, "max_bytes": max_bytes}
        result = first_meeting(
            cands, lambda c: _run(prt, x, c.clusters, c.vectors, mode, weights, uneven, seed, max_iter, tol,
                                  spectra[c.clusters].labels, show_progress),
            lambda r: compression_error(prt, r)["rel_rms"], lambda r: r.payload_bytes(), max_error, max_bytes)
    else:
        k = min(64, kmax) if clusters is None else clusters
        nv = min(8, d) if vectors is None else vectors
        result = _run(prt, x, k, nv, mode, weights, uneven, seed, max_iter, tol, None, show_progress)

    err = compression_error(prt, result)
    meta = result.metadata["compression"]
    pb = result.payload_bytes()
    meta.update({"sse": err["sse"], "rel_rms": err["rel_rms"], "rms": err["rms"],
                 "max_sample_error": err["max_sample_error"], "payload_bytes": pb, "uncompressed_bytes": raw,
                 "ratio": raw / pb, "target": target, "time_s": time.perf_counter() - t0,
                 "prtkit": __version__})
    return result


def _run(prt, x, k, nv, mode, weights, uneven, seed, max_iter, tol, labels, show_progress) -> PRTCData:
    """One CPCA fit at fixed K and N (k-means labels reused when given)."""
    disable = None if show_progress else True
    if labels is None:
        bar = progress(300, f"k-means K={k}", "it", disable=disable)
        labels = kmeans(x, k, seed=seed, on_iter=lambda i, e: bar.update(1)).labels
        bar.total = bar.n   # converged before the 300-round cap
        bar.close()
    model = fit_subspaces(x, labels, k, nv, uneven=uneven)
    model.history = [model.sse]
    static_sse = model.sse
    if mode == "iterative" and max_iter > 0:
        bar = progress(max_iter, "iterative CPCA", "round", disable=disable)

        def step(i, sse):
            bar.update(1)
            bar.set_postfix(sse=f"{sse:.4g}")

        model = iterative_cpca(x, model, nv, uneven=uneven, max_iter=max_iter, tol=tol, on_iter=step)
        bar.total = bar.n
        bar.close()
    meta = {"mode": mode, "clusters": int(k), "vectors": int(nv), "uneven": bool(uneven),
            "n_vectors_total": int(model.n_vectors.sum()), "weights": weights, "seed": int(seed),
            "iterations": len(model.history) - 1, "history": [float(h) for h in model.history],
            "static_sse": float(static_sse), "model_sse": float(model.sse)}
    return encode(model, x, prt, weights, meta)
