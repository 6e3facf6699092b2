"""CPCA of transfer matrices (Sloan, Hall, Hart and Snyder 2003; docs/glossy.md, "Compression").

Each sample's matrices (all channels, c n_out^2 n_in^2 numbers) are flattened into one vector and clustered with
the vector compressor's CPCA (prtkit.compress.cpca: k-means then PCA per cluster, optionally refit):

    T_p ~= M_k + sum_i w_pi B_ki,        k = cluster of p

Relighting never rebuilds T_p: per cluster the light is applied to the mean and to each basis matrix once
(M_k l, B_ki l: (K, N + 1, n_out^2, 3), `cluster_incident`), and per sample the incident radiance is the
weighted sum of those, L_in(p) = M_k l + sum_i w_pi B_ki l, then shaded toward the viewer (prtkit.render.glossy).

The .prtmc file (the container of .prt, format "prtkit.prtmc") stores means (K, c, n_out^2, n_in^2), basis
(K, N, c, n_out^2, n_in^2), weights (n, N) float32 and cluster_ids (n,) uint16, plus the bake's geometry.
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
from .cpca import iterative_cpca, static_cpca

__all__ = ["CompressedMatrices", "compress_matrices", "decompress_matrices", "matrix_compression_error",
           "cluster_incident", "PRTMC_FILE", "save_prtmc", "load_prtmc"]

FORMAT_VERSION = 1


@dataclass(kw_only=True)
class CompressedMatrices(SampleGeometry):
    """CPCA-compressed transfer matrices (module docstring); `order` is n_in.

    Attributes
    ----------
    order_out : int
    means : (K, c, n_out**2, n_in**2) float32
    basis : (K, N, c, n_out**2, n_in**2) float32
    weights : (n, N) float32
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

    def decoded_weights(self) -> np.ndarray:
        """(n, N) float32 weights as they multiply `basis`."""
        return np.asarray(self.weights, np.float32)

    def payload_bytes(self) -> int:
        """Bytes of what relighting reads: means, basis, weights (float32) and cluster ids (uint16)."""
        return int(self.means.size * 4 + self.basis.size * 4 + self.weights.size * 4 + self.cluster_ids.size * 2)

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
        if n and (int(self.cluster_ids.max()) >= m.shape[0]):
            bad("cluster_ids outside the clusters")
        self.validate_geometry(n, bad)
        return self


def _flatten(data: MatrixData) -> np.ndarray:
    t = data.transfer
    return np.ascontiguousarray(t.reshape(t.shape[0], -1), dtype=np.float32)


def compress_matrices(data: MatrixData, clusters: int = 32, vectors: int = 8, mode: str = "static", seed: int = 0,
                      max_iter: int = 10) -> CompressedMatrices:
    """CPCA of a matrix bake's total transfer (module docstring).

    Parameters
    ----------
    data : MatrixData
    clusters, vectors : int
        K clusters and N basis matrices per cluster.
    mode : {"static", "iterative"}
    seed, max_iter : as in prtkit.compress.compress.

    Returns
    -------
    CompressedMatrices, with metadata["compression"]: clusters, vectors, mode, rel_rms, payload_bytes,
    uncompressed_bytes, ratio, time_s.

    Examples
    --------
    >>> m = MatrixData(order=2, order_out=2, sample_kind="points", positions=np.zeros((40, 3)),
    ...                normals=np.ones((40, 3)), albedo=np.ones((40, 3)),
    ...                transfer=np.random.default_rng(0).normal(size=(40, 1, 4, 4)).astype(np.float32))
    >>> c = compress_matrices(m, clusters=4, vectors=16)       # 16 vectors hold 16 numbers: exact
    >>> bool(c.metadata["compression"]["rel_rms"] < 1e-5)
    True
    """
    t0 = time.perf_counter()
    if not isinstance(data, MatrixData):
        raise PrtkitError(f"compress_matrices needs a MatrixData, got {type(data).__name__}")
    x = _flatten(data)
    n, d = x.shape
    if not 1 <= int(clusters) <= min(n, 65535):
        raise PrtkitError(f"clusters must be 1..{min(n, 65535)}, got {clusters}")
    if not 0 <= int(vectors) <= d:
        raise PrtkitError(f"vectors must be 0..{d} (the numbers in one sample's matrices), got {vectors}")
    if mode not in ("static", "iterative"):
        raise PrtkitError(f"mode must be static or iterative, got {mode!r}")
    model = static_cpca(x, int(clusters), int(vectors), seed=seed)
    if mode == "iterative":
        model = iterative_cpca(x, model, int(vectors), max_iter=max_iter)
    w = model.weights(x).astype(np.float32)
    shape = data.transfer.shape[1:]
    k, nmax = model.means.shape[0], model.basis.shape[1]
    out = CompressedMatrices(**data.geometry(), metadata=dict(data.metadata), order_out=data.order_out,
                             means=model.means.astype(np.float32).reshape((k,) + shape),
                             basis=model.basis.astype(np.float32).reshape((k, nmax) + shape), weights=w,
                             cluster_ids=model.labels.astype(np.uint16))
    err = matrix_compression_error(data, out)
    raw = int(x.size * 4)
    out.metadata["compression"] = {"clusters": int(clusters), "vectors": int(vectors), "mode": mode, "seed": seed,
                                   "rel_rms": err, "payload_bytes": out.payload_bytes(), "uncompressed_bytes": raw,
                                   "ratio": raw / out.payload_bytes(), "time_s": time.perf_counter() - t0}
    return out.validate()


def decompress_matrices(c: CompressedMatrices) -> np.ndarray:
    """(n, ch, n_out**2, n_in**2) float32: M_k + sum_i w_pi B_ki per sample."""
    ids = c.cluster_ids.astype(np.int64)
    return c.means[ids] + np.einsum("ni,ni...->n...", c.weights, c.basis[ids])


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
    return proj[ids, 0] + np.einsum("ni,nioc->noc", c.weights, proj[ids, 1:], optimize=True)


#: The .prtmc format in the shared container (prtkit.io.container).
PRTMC_FILE = SampleContainer(format="prtkit.prtmc", version=FORMAT_VERSION,
                             arrays={"means": np.float32, "basis": np.float32, "weights": np.float32,
                                     "cluster_ids": np.uint16},
                             required=("means", "basis", "weights", "cluster_ids"), header_ints=("order_out",))


def save_prtmc(path, c: CompressedMatrices) -> Path:
    """Write a .prtmc file atomically."""
    return PRTMC_FILE.save(path, c)


def load_prtmc(path) -> CompressedMatrices:
    """Read a .prtmc file; PrtkitError naming the file on any problem."""
    return PRTMC_FILE.load(path, CompressedMatrices)
