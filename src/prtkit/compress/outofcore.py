"""Static CPCA out of core: compress a chunked (.prt.zarr) transfer reading one chunk at a time
(docs/compression.md, "Out of core").

The in-memory static CPCA (pipeline.compress, mode "static") is k-means, then one PCA per cluster. Here:

1. k-means (prtkit.compress.kmeans, the same code) on a fixed subsample: every s-th sample, s = ceil(n / S),
   S = `sample_rows`; its centers are the cluster centers;
2. one pass over the chunks: each sample joins its nearest center; per cluster the count, the sum and the
   scatter sum x x^T (D x D, float64) accumulate, so the mean m_k and covariance C_k = S_k / n_k - m_k m_k^T are
   exact for the whole cluster;
3. the basis of cluster k is the top N eigenvectors of C_k (the PCA of step M of CPCA);
4. a second pass projects each chunk on its clusters (w = B_k (x - m_k)) and adds up the squared error.

Memory: the chunk, the K x D x D scatter and the (n, N) weights (the compressed output itself). With S >= n the
clusters are those of the in-memory k-means, and the PCA is the same up to float rounding.
"""

from __future__ import annotations

import time

import numpy as np

from .. import __version__
from .._util import progress
from ..errors import PrtkitError
from .cpca import CPCAModel
from .encode import encode
from .kmeans import assign_nearest, kmeans

__all__ = ["compress_chunked"]


def _chunks(n: int, chunk: int):
    for a in range(0, n, chunk):
        yield a, min(n, a + chunk)


def compress_chunked(prt, clusters: int = 64, vectors: int = 8, weights: str = "float32", seed: int = 0,
                     sample_rows: int = 200_000, show_progress: bool = True):
    """Static CPCA of a PRTData whose `transfer` is a lazy chunked array (a zarr array from
    prtkit.io.zarrstore.load_zarr_bake), read chunk by chunk.

    Returns
    -------
    PRTCData, with metadata["compression"] as `compress` writes it (mode "static-out-of-core").

    Examples
    --------
    >>> prtc = compress_chunked(load_zarr_bake("room.prt.zarr"), clusters=64, vectors=8)   # doctest: +SKIP
    """
    t0 = time.perf_counter()
    T = prt.transfer
    n, c, n2 = (int(x) for x in T.shape)
    d = c * n2
    chunk = int(getattr(T, "chunks", (65536,))[0])
    if not 1 <= clusters <= min(n, 65536):
        raise PrtkitError(f"clusters must be between 1 and {min(n, 65536)}, got {clusters}")
    if not 0 <= vectors <= d:
        raise PrtkitError(f"vectors must be between 0 and {d}, got {vectors}")
    disable = None if show_progress else True

    def rows(a, b):
        return np.asarray(T[a:b], dtype=np.float32).reshape(b - a, d)

    step = max(1, -(-n // sample_rows))
    sub = np.concatenate([rows(a, b)[(-a) % step::step] for a, b in _chunks(n, chunk)])
    centers = kmeans(sub, clusters, seed=seed).centers
    count = np.zeros(clusters)
    total = np.zeros((clusters, d))
    scatter = np.zeros((clusters, d, d))
    labels = np.empty(n, np.int64)
    energy = 0.0
    with progress(2 * n, "compress (out of core)", "sample", disable=disable) as bar:
        for a, b in _chunks(n, chunk):
            x = rows(a, b).astype(np.float64)
            lab = assign_nearest(x.astype(np.float32), centers)[0]
            labels[a:b] = lab
            np.add.at(count, lab, 1)
            np.add.at(total, lab, x)
            for k in np.unique(lab):
                xk = x[lab == k]
                scatter[k] += xk.T @ xk
            energy += float(np.einsum("ij,ij->", x, x))
            bar.update(b - a)
        means = total / np.maximum(count, 1)[:, None]
        basis = np.zeros((clusters, vectors, d))
        n_vectors = np.zeros(clusters, np.int64)
        eigvals = np.zeros((clusters, d))
        residual = np.zeros(clusters)
        for k in range(clusters):
            if count[k] == 0:
                continue
            cov = scatter[k] - count[k] * np.outer(means[k], means[k])  # sum (x - m)(x - m)^T
            ev, vec = np.linalg.eigh(cov)
            ev, vec = np.clip(ev[::-1], 0, None), vec[:, ::-1]
            nv = int(min(vectors, d, count[k]))
            n_vectors[k] = nv
            basis[k, :nv] = vec[:, :nv].T
            eigvals[k] = ev
            residual[k] = ev[nv:].sum()
        w = np.zeros((n, vectors))
        sse = 0.0
        for a, b in _chunks(n, chunk):
            x = rows(a, b).astype(np.float64)
            lab = labels[a:b]
            r = x - means[lab]
            wk = np.einsum("pd,pjd->pj", r, basis[lab])
            w[a:b] = wk
            sse += float(np.sum((r - np.einsum("pj,pjd->pd", wk, basis[lab])) ** 2))
            bar.update(b - a)
    model = CPCAModel(means=means, basis=basis, n_vectors=n_vectors, labels=labels, eigvals=eigvals,
                      residual=residual, history=[sse])
    meta = {"mode": "static-out-of-core", "clusters": int(clusters), "vectors": int(vectors), "uneven": False,
            "n_vectors_total": int(n_vectors.sum()), "weights": weights, "seed": int(seed), "iterations": 0,
            "history": [sse], "kmeans_rows": int(len(sub)), "sse": sse,
            "rel_rms": float(np.sqrt(sse / max(energy, 1e-300))), "chunk": chunk}
    prtc = encode(model, None, prt, weights, meta, w=w)
    pb = prtc.payload_bytes()
    meta.update({"payload_bytes": pb, "uncompressed_bytes": n * d * 4, "ratio": n * d * 4 / pb,
                 "time_s": time.perf_counter() - t0, "prtkit": __version__, "target": None})
    return prtc
