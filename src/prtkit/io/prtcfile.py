"""The .prtc compressed-transfer file (docs/formats.md, ".prtc"; docs/compression.md).

A .prtc holds clustered-PCA (CPCA) compressed transfer (Sloan, Hall, Hart, Snyder 2003): each sample p belongs to
cluster c_p and is reconstructed as

    T_p ~= M_{c_p} + sum_i w_{p,i} B_{c_p,i}                     (CPCA; the talk's "CPCA" slide)

with per-cluster mean M (c, order**2) and basis vectors B (c, order**2). Like .prt it is a NumPy .npz archive
with a JSON header array `header`; the geometry fields of the .prt are copied through unchanged.
Format version: FORMAT_VERSION; loading checks version and shapes.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import PrtkitError
from .container import SampleContainer
from .prtfile import PRTData
from .samples import SampleGeometry, check_real_array

__all__ = ["FORMAT_VERSION", "INT16_SCALE", "NormalisedWeights", "PRTCData", "PRTC_FILE", "save_prtc", "load_prtc", "decompress"]

FORMAT_VERSION = 1
#: int16 weights q decode to q / INT16_SCALE in [-1, 1] (D3DX NormalizeData).
INT16_SCALE = 32767.0


class NormalisedWeights:
    """CPCA weights stored as float32 or as D3DX's normalised int16 (q stands for q / INT16_SCALE, the scale
    folded into the basis); for PRTCData and the compressed matrices (prtkit.compress.matrices)."""

    weights: np.ndarray

    @property
    def weight_kind(self) -> str:
        """'int16' or 'float32'."""
        return "int16" if self.weights.dtype == np.int16 else "float32"

    def decoded_weights(self) -> np.ndarray:
        """(n, Nmax) float32 weights as they multiply `basis` (int16 q -> q / 32767)."""
        if self.weight_kind == "int16":
            return self.weights.astype(np.float32) * np.float32(1.0 / INT16_SCALE)
        return np.asarray(self.weights, np.float32)


@dataclass(kw_only=True)
class PRTCData(NormalisedWeights, SampleGeometry):
    """CPCA-compressed transfer and the geometry it lives on (the shared fields: SampleGeometry).

    Attributes
    ----------
    means : (K, c, order**2) float32
        Cluster means M_k.
    basis : (K, Nmax, c, order**2) float32
        Basis vectors, as the renderer multiplies them with the decoded weights. For float32 weights these are
        orthonormal (over the flattened c * order**2 axis); for int16 weights vector (k, i) is the orthonormal
        one times weight_scale[k, i]. Vectors i >= n_vectors[k] are zero.
    n_vectors : (K,) int32
        PCA vectors used by each cluster (equal for all clusters unless allocated unevenly).
    cluster_ids : (n,) uint8 if K <= 256 else uint16
    weights : (n, Nmax) float32 or int16
        Per-sample PCA weights; int16 q stands for q / 32767 (in [-1, 1]). Weights past n_vectors are zero.
    weight_scale : (K, Nmax) float32
        The factor folded into `basis` (max |w| over the cluster for int16 weights; 1 for float32).
    order, sample_kind, positions, normals, albedo, albedo_applied, mesh_vertices, mesh_faces, mesh_uvs,
    texel_resolution, texel_coords, object_ids :
        Copied from the source PRTData (see prtkit.io.samples.SampleGeometry).
    metadata : dict
        The source metadata plus metadata["compression"]: mode, clusters, vectors, weights, seed, errors, bytes.

    Examples
    --------
    >>> prtc = load_prtc("bunny.prtc")                   # doctest: +SKIP
    >>> prtc.n_clusters, prtc.max_vectors                # doctest: +SKIP
    (64, 8)
    """

    means: np.ndarray
    basis: np.ndarray
    n_vectors: np.ndarray
    cluster_ids: np.ndarray
    weights: np.ndarray
    weight_scale: np.ndarray

    @property
    def n_samples(self) -> int:
        return int(self.cluster_ids.shape[0])

    @property
    def n_channels(self) -> int:
        return int(self.means.shape[1])

    @property
    def n_clusters(self) -> int:
        return int(self.means.shape[0])

    @property
    def max_vectors(self) -> int:
        return int(self.basis.shape[1])


    def payload_bytes(self) -> int:
        """Bytes a renderer keeps: means, used basis vectors, per sample the id and its cluster's weights.

        Per sample: 1 byte id (2 if K > 256) plus n_vectors[c_p] weights of 4 (float32) or 2 (int16) bytes;
        per cluster: the mean and n_vectors[k] basis vectors, float32. Padding to Nmax is not counted
        (the file pads; a renderer sorts by cluster or uses equal N).
        """
        d = self.n_channels * self.order ** 2
        counts = np.bincount(self.cluster_ids, minlength=self.n_clusters)
        return payload_bytes(self.n_clusters, self.n_vectors, counts, d, self.weight_kind)

    def validate(self, source: str = "PRTCData") -> "PRTCData":
        """Check shapes, dtypes and finiteness; raise PrtkitError naming `source` on any problem."""
        def bad(msg):
            raise PrtkitError(f"{source}: {msg}")

        self.validate_order(bad)
        n2 = self.order ** 2
        for name in ("means", "basis", "n_vectors", "cluster_ids", "weights", "weight_scale"):
            check_real_array(getattr(self, name), name, bad, integer=name in ("n_vectors", "cluster_ids"))
        m = self.means
        if m.ndim != 3 or m.shape[1] not in (1, 3) or m.shape[2] != n2 or m.shape[0] < 1:
            bad(f"means must have shape (K >= 1, 1 or 3, {n2}), got {m.shape}")
        k, c = m.shape[:2]
        b = self.basis
        if b.ndim != 4 or b.shape[0] != k or b.shape[2:] != (c, n2):
            bad(f"basis must have shape ({k}, Nmax, {c}, {n2}), got {b.shape}")
        nmax = b.shape[1]
        if nmax > c * n2:
            bad(f"basis has {nmax} vectors per cluster, more than the dimension {c * n2}")
        nv = self.n_vectors
        if nv.shape != (k,) or not np.issubdtype(nv.dtype, np.integer) or (k and (nv.min() < 0 or nv.max() > nmax)):
            bad(f"n_vectors must be ({k},) integers in 0..{nmax}")
        ids = self.cluster_ids
        want_id = np.uint8 if k <= 256 else np.uint16
        if ids.ndim != 1 or ids.dtype != want_id:
            bad(f"cluster_ids must be a 1-D {np.dtype(want_id).name} array for {k} clusters, got "
                f"{ids.dtype.name} {ids.shape}")
        n = ids.shape[0]
        if n and int(ids.max()) >= k:
            bad(f"cluster_ids refer to cluster {int(ids.max())} but there are only {k}")
        w = self.weights
        if w.shape != (n, nmax) or w.dtype not in (np.float32, np.int16):
            bad(f"weights must be ({n}, {nmax}) float32 or int16, got {w.dtype.name} {w.shape}")
        if self.weight_scale.shape != (k, nmax):
            bad(f"weight_scale must have shape ({k}, {nmax}), got {self.weight_scale.shape}")
        self.validate_geometry(n, bad)
        for name in ("means", "basis", "weight_scale"):
            if not np.all(np.isfinite(getattr(self, name))):
                bad(f"{name} contains NaN or infinite values")
        if w.dtype == np.float32 and not np.all(np.isfinite(w)):
            bad("weights contain NaN or infinite values")
        return self


def payload_bytes(n_clusters: int, n_vectors, counts, dim: int, weight_kind: str) -> int:
    """Renderer-side bytes of a CPCA model (see PRTCData.payload_bytes).

    Parameters
    ----------
    n_clusters : int
    n_vectors : (K,) int
        Vectors per cluster.
    counts : (K,) int
        Samples per cluster.
    dim : int
        c * order**2.
    weight_kind : {'float32', 'int16'}
    """
    n_vectors = np.asarray(n_vectors, dtype=np.int64)
    counts = np.asarray(counts, dtype=np.int64)
    id_bytes = 1 if n_clusters <= 256 else 2
    wb = 2 if weight_kind == "int16" else 4
    per_cluster = 4 * dim * (n_clusters + int(n_vectors.sum()))
    per_sample = id_bytes * int(counts.sum()) + wb * int((counts * n_vectors).sum())
    return per_cluster + per_sample


#: The .prtc format in the shared container (prtkit.io.container); ids and weights keep their dtype (uint8 or
#: uint16; float32 or int16).
PRTC_FILE = SampleContainer(format="prtkit.prtc", version=FORMAT_VERSION,
                            arrays={"means": np.float32, "basis": np.float32, "n_vectors": np.int32,
                                    "cluster_ids": None, "weights": None, "weight_scale": np.float32},
                            required=("means", "basis", "n_vectors", "cluster_ids", "weights", "weight_scale"))


def save_prtc(path, data: PRTCData) -> Path:
    """Write `data` to `path` (.prtc) atomically: a failure never leaves a half-written file.

    Examples
    --------
    >>> save_prtc("bunny.prtc", compress(load_prt("bunny.prt"), clusters=64, vectors=8))   # doctest: +SKIP
    """
    return PRTC_FILE.save(path, data)


def load_prtc(path) -> PRTCData:
    """Read a .prtc file; raise PrtkitError naming the file if it is missing, corrupt or of another version."""
    return PRTC_FILE.load(path, PRTCData)


def decompress(prtc: PRTCData) -> PRTData:
    """Reconstruct the transfer T_p = M_{c_p} + sum_i w_{p,i} B_{c_p,i} and return it as a PRTData.

    Parameters
    ----------
    prtc : PRTCData

    Returns
    -------
    PRTData
        transfer (n, c, order**2) float32 and the geometry fields copied back; bounces is None.

    Examples
    --------
    >>> prt = decompress(load_prtc("bunny.prtc"))        # doctest: +SKIP
    """
    prtc.validate()
    k, c, n2 = prtc.means.shape
    d = c * n2
    ids = prtc.cluster_ids.astype(np.int64)
    w = prtc.decoded_weights()
    out = np.empty((prtc.n_samples, d), dtype=np.float32)
    order = np.argsort(ids, kind="stable")
    bounds = np.searchsorted(ids[order], np.arange(k + 1))
    means = prtc.means.reshape(k, d).astype(np.float64)
    basis = prtc.basis.reshape(k, prtc.max_vectors, d).astype(np.float64)
    for j in range(k):  # grouped by cluster: one small GEMM each instead of an (n, Nmax, d) gather
        idx = order[bounds[j]:bounds[j + 1]]
        if idx.size == 0:
            continue
        nv = int(prtc.n_vectors[j])
        out[idx] = means[j] + w[idx, :nv].astype(np.float64) @ basis[j, :nv]
    meta = dict(prtc.metadata)
    return PRTData(**{**prtc.geometry(), "metadata": meta}, transfer=out.reshape(-1, c, n2), bounces=None)
