"""CPCA of transfer matrices (Sloan, Hall, Hart and Snyder 2003; docs/glossy.md, "Compression").

Each sample's matrices (all channels, c n_out^2 n_in^2 numbers) are flattened into one vector and clustered with
the vector compressor's CPCA (prtkit.compress.cpca: k-means then PCA per cluster, optionally refit):

    T_p ~= M_k + sum_i w_pi B_ki,        k = cluster of p

Relighting never rebuilds T_p: per cluster the light is applied to the mean and to each basis matrix once
(M_k l, B_ki l: (K, N + 1, n_out^2, 3), `cluster_incident`), and per sample the incident radiance is the
weighted sum of those, L_in(p) = M_k l + sum_i w_pi B_ki l, then shaded toward the viewer (prtkit.render.glossy).

The .prtmc file (the container of .prt, format "prtkit.prtmc") stores means (K, c, n_out^2, n_in^2), basis
(K, N, c, n_out^2, n_in^2), weights (n, N) float32 or int16 (q / 32767, the per-cluster scale folded into the
basis as for .prtc) and cluster_ids (n,) uint16, plus the bake's geometry.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import PrtkitError
from ..io.matrixfile import MatrixData
from ..io.container import SampleContainer
from ..io.samples import SampleGeometry
from .cpca import fit_subspaces, iterative_cpca, static_cpca
from ..io.prtcfile import NormalisedWeights

__all__ = ["CompressedMatrices", "compress_matrices", "decompress_matrices", "matrix_compression_error",
           "cluster_incident", "PRTMC_FILE", "save_prtmc", "load_prtmc"]

FORMAT_VERSION = 1


@dataclass(kw_only=True)
class CompressedMatrices(NormalisedWeights, SampleGeometry):
    """CPCA-compressed transfer matrices (module docstring); `order` is n_in.

    Attributes
    ----------
    order_out : int
    means : (K, c, n_out**2, n_in**2) float32
    basis : (K, N, c, n_out**2, n_in**2) float32
    weights : (n, N) float32, or int16 q standing for q / 32767 (the scale folded into `basis`)
    cluster_ids : (n,) uint16
    """

    order_out: int
    means: np.ndarray
    basis: np.ndarray
    weights: np.ndarray
    cluster_ids: np.ndarray

    @property
    def n_samples(self) -> int:
        return int(self.weights.shape[0])

    @property
    def n_channels(self) -> int:
        return int(self.means.shape[1])

    @property
    def n_clusters(self) -> int:
        return int(self.means.shape[0])

    def payload_bytes(self) -> int:
        """Bytes of what relighting reads: means, basis (float32), weights (4 or 2 bytes) and cluster ids (uint16)."""
        return int(self.means.size * 4 + self.basis.size * 4 + self.weights.size * self.weights.dtype.itemsize
                   + self.cluster_ids.size * 2)

    def validate(self, source: str = "CompressedMatrices") -> "CompressedMatrices":
        def bad(msg):
            raise PrtkitError(f"{source}: {msg}")

        self.validate_order(bad)
        m, b = self.means, self.basis
        shape = (self.order_out ** 2, self.order ** 2)
        if m.ndim != 4 or m.shape[2:] != shape or b.ndim != 5 or b.shape[0] != m.shape[0] or b.shape[2:] != m.shape[1:]:
            bad(f"means/basis must be (K, c, {shape[0]}, {shape[1]}) and (K, N, c, ...), got {m.shape}, {b.shape}")
        n = self.weights.shape[0]
        if self.weights.shape != (n, b.shape[1]) or self.cluster_ids.shape != (n,):
            bad(f"weights must be (n, {b.shape[1]}) and cluster_ids (n,), got {self.weights.shape}, "
                f"{self.cluster_ids.shape}")
        if self.weights.dtype not in (np.float32, np.int16):
            bad(f"weights must be float32 or int16, got {self.weights.dtype.name}")
        if n and (int(self.cluster_ids.max()) >= m.shape[0]):
            bad("cluster_ids outside the clusters")
        self.validate_geometry(n, bad)
        return self


def _flatten(data: MatrixData) -> np.ndarray:
    t = data.transfer
    return np.ascontiguousarray(t.reshape(t.shape[0], -1), dtype=np.float32)


def compress_matrices(data: MatrixData, clusters: int | None = 32, vectors: int | None = 8, mode: str = "static",
                      seed: int = 0, max_iter: int = 10, weights: str = "float32", max_error: float | None = None,
                      max_bytes: int | None = None, show_progress: bool = False) -> CompressedMatrices:
    """CPCA of a matrix bake's total transfer (module docstring).

    Parameters
    ----------
    data : MatrixData
    clusters, vectors : int or None
        K clusters and N basis matrices per cluster (None with a target: searched).
    mode : {"static", "iterative"}
    seed, max_iter : as in prtkit.compress.compress.
    weights : {"float32", "int16"}
        int16: D3DX's normalised weights (prtkit.compress.encode.int16_weights), the scale folded into the basis.
    max_error, max_bytes : float or int, optional
        Target relative RMS error or payload bytes: the cheapest (most accurate) K x N on the rate-distortion
        curves of the flattened matrices that meets it (prtkit.compress.ratedistortion, as for vectors).
    show_progress : bool

    Returns
    -------
    CompressedMatrices, with metadata["compression"]: clusters, vectors, mode, weights, rel_rms, payload_bytes,
    uncompressed_bytes, ratio, target, time_s.

    Examples
    --------
    >>> m = MatrixData(order=2, order_out=2, sample_kind="points", positions=np.zeros((40, 3)),
    ...                normals=np.ones((40, 3)), albedo=np.ones((40, 3)),
    ...                transfer=np.random.default_rng(0).normal(size=(40, 1, 4, 4)).astype(np.float32))
    >>> c = compress_matrices(m, clusters=4, vectors=16)       # 16 vectors hold 16 numbers: exact
    >>> bool(c.metadata["compression"]["rel_rms"] < 1e-5)
    True
    >>> q = compress_matrices(m, clusters=4, vectors=16, weights="int16")
    >>> q.weights.dtype.name, bool(q.metadata["compression"]["rel_rms"] < 1e-4)
    ('int16', True)
    """
    from .ratedistortion import first_meeting, search_candidates

    t0 = time.perf_counter()
    if not isinstance(data, MatrixData):
        raise PrtkitError(f"compress_matrices needs a MatrixData, got {type(data).__name__}")
    x = _flatten(data)
    n, d = x.shape
    kmax = min(n, 65535)
    if clusters is not None and not 1 <= int(clusters) <= kmax:
        raise PrtkitError(f"clusters must be 1..{kmax}, got {clusters}")
    if vectors is not None and not 0 <= int(vectors) <= d:
        raise PrtkitError(f"vectors must be 0..{d} (the numbers in one sample's matrices), got {vectors}")
    if mode not in ("static", "iterative"):
        raise PrtkitError(f"mode must be static or iterative, got {mode!r}")
    if weights not in ("float32", "int16"):
        raise PrtkitError(f"weights must be float32 or int16, got {weights!r}")
    if max_error is not None and max_bytes is not None:
        raise PrtkitError("give either max_error or max_bytes, not both")
    if max_error is not None and not (np.isfinite(max_error) and max_error > 0):
        raise PrtkitError(f"max_error must be a relative RMS error > 0, got {max_error!r}")

    def fit(k, nv, labels=None):
        model = static_cpca(x, int(k), int(nv), seed=seed) if labels is None else fit_subspaces(x, labels, k, nv)
        if mode == "iterative":
            model = iterative_cpca(x, model, int(nv), max_iter=max_iter)
        return _encode(data, model, x, weights)

    if max_error is None and max_bytes is None:
        out = fit(32 if clusters is None else clusters, 8 if vectors is None else vectors)
    else:
        energy = float(np.einsum("ij,ij->", x, x, dtype=np.float64))
        cands, spectra = search_candidates(x, energy, clusters, vectors, kmax, weights, False, max_error,
                                           max_bytes, seed, show_progress)
        out = first_meeting(cands, lambda c: fit(c.clusters, c.vectors, spectra[c.clusters].labels),
                            lambda r: matrix_compression_error(data, r), lambda r: r.payload_bytes(),
                            max_error, max_bytes)
    err = matrix_compression_error(data, out)
    raw = int(x.size * 4)
    out.metadata["compression"] = {"clusters": out.n_clusters, "vectors": int(out.basis.shape[1]), "mode": mode,
                                   "weights": weights, "seed": seed, "rel_rms": err,
                                   "payload_bytes": out.payload_bytes(), "uncompressed_bytes": raw,
                                   "ratio": raw / out.payload_bytes(),
                                   "target": None if max_error is None and max_bytes is None else
                                   {"max_error": max_error, "max_bytes": max_bytes},
                                   "time_s": time.perf_counter() - t0}
    return out.validate()


def _encode(data: MatrixData, model, x: np.ndarray, weights: str) -> CompressedMatrices:
    """The stored form of a CPCA model of the flattened matrices: float32 or int16 weights (scale in the basis)."""
    from .encode import int16_weights

    w = model.weights(x)
    k, nmax = model.means.shape[0], model.basis.shape[1]
    basis = model.basis.astype(np.float64)
    if weights == "int16":
        w, scale = int16_weights(w, model.labels, k)
        basis = basis * scale[:, :, None]
    shape = data.transfer.shape[1:]
    return CompressedMatrices(**data.geometry(), metadata=dict(data.metadata), order_out=data.order_out,
                              means=model.means.astype(np.float32).reshape((k,) + shape),
                              basis=basis.astype(np.float32).reshape((k, nmax) + shape),
                              weights=w if weights == "int16" else w.astype(np.float32),
                              cluster_ids=model.labels.astype(np.uint16))


def decompress_matrices(c: CompressedMatrices) -> np.ndarray:
    """(n, ch, n_out**2, n_in**2) float32: M_k + sum_i w_pi B_ki per sample."""
    ids = c.cluster_ids.astype(np.int64)
    return c.means[ids] + np.einsum("ni,ni...->n...", c.decoded_weights(), c.basis[ids])


def matrix_compression_error(data: MatrixData, c: CompressedMatrices) -> float:
    """Relative RMS error sqrt(sum_p |T_p - T~_p|^2 / sum_p |T_p|^2) of the matrices (all channels)."""
    t = data.transfer.astype(np.float64)
    r = decompress_matrices(c).astype(np.float64)
    e = float(((t - r) ** 2).sum())
    energy = float((t ** 2).sum())
    return float(np.sqrt(e / energy)) if energy > 0 else 0.0


def cluster_incident(c: CompressedMatrices, light: np.ndarray) -> np.ndarray:
    """(K, N + 1, n_out**2, 3) float64: each cluster's mean (index 0) and basis matrices applied to the light
    (n_in**2, 3) per channel: what a page computes once per light change."""
    mats = np.concatenate([c.means[:, None], c.basis], axis=1)          # (K, N+1, ch, o, i)
    if mats.shape[2] == 1:
        return np.einsum("kjoi,ic->kjoc", mats[:, :, 0], light, optimize=True)
    return np.einsum("kjcoi,ic->kjoc", mats, light, optimize=True)


def incident_from_clusters(c: CompressedMatrices, proj: np.ndarray) -> np.ndarray:
    """(n, n_out**2, 3) float64 per-sample incident radiance from `cluster_incident`: M_k l + sum_i w_pi B_ki l."""
    ids = c.cluster_ids.astype(np.int64)
    return proj[ids, 0] + np.einsum("ni,nioc->noc", c.decoded_weights(), proj[ids, 1:], optimize=True)


#: The .prtmc format in the shared container (prtkit.io.container).
PRTMC_FILE = SampleContainer(format="prtkit.prtmc", version=FORMAT_VERSION,
                             arrays={"means": np.float32, "basis": np.float32, "weights": None,
                                     "cluster_ids": np.uint16},
                             required=("means", "basis", "weights", "cluster_ids"), header_ints=("order_out",))


def save_prtmc(path, c: CompressedMatrices) -> Path:
    """Write a .prtmc file atomically."""
    return PRTMC_FILE.save(path, c)


def load_prtmc(path) -> CompressedMatrices:
    """Read a .prtmc file; PrtkitError naming the file on any problem."""
    return PRTMC_FILE.load(path, CompressedMatrices)
