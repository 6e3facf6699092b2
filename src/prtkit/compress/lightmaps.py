"""Joint CPCA of light maps (the talk: "Compression ... worth using for other scenarios (multiple light maps in
particular)"; docs/compression.md, "Light maps").

A sample's N light maps times RGB are one signal x_p (3N numbers), clustered and compressed with the transfer
compressor's CPCA (prtkit.compress.cpca): x_p ~= m_k + sum_i w_pi b_ki. Relighting with RGB light scales s (N, 3)
never rebuilds x_p: per cluster, the scales are applied to the mean and to each basis vector once,

    c_k0 = sum_l s_l * m_k[l],   c_ki = sum_l s_l * b_ki[l]        (K (V + 1) RGB cluster constants)

and per sample the exit radiance is c_k0 + sum_i w_pi c_ki (V multiply-adds): the talk's shader.

The .prtlc file (the shared sample container prtkit.io.container, `PRTLC_FILE`, format "prtkit.prtlc") stores
means (K, N, 3), basis (K, V, N, 3) float32, weights (n, V) float32, cluster_ids (n,) uint16, the light list and
the bake's geometry.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from ..errors import PrtkitError
from ..io.container import SampleContainer
from ..io.lightmapfile import LightMapData, check_light_list
from ..io.samples import SampleGeometry, check_real_array
from .cpca import iterative_cpca, static_cpca

__all__ = ["CompressedLightMaps", "compress_light_maps", "decompress_light_maps", "cluster_constants",
           "light_map_radiance", "PRTLC_FILE", "save_prtlc", "load_prtlc"]

FORMAT_VERSION = 1


@dataclass(kw_only=True)
class CompressedLightMaps(SampleGeometry):
    """CPCA-compressed light maps (module docstring).

    Attributes
    ----------
    means : (K, N, 3) float32
    basis : (K, V, N, 3) float32
    weights : (n, V) float32
    cluster_ids : (n,) uint16
    lights : list of dict
        As LightMapData.lights.
    """

    means: np.ndarray
    basis: np.ndarray
    weights: np.ndarray
    cluster_ids: np.ndarray
    lights: list = field(default_factory=list)

    @property
    def n_samples(self) -> int:
        return int(self.weights.shape[0])

    @property
    def n_lights(self) -> int:
        return int(self.means.shape[1])

    @property
    def names(self) -> list:
        return [m["name"] for m in self.lights]

    def payload_bytes(self) -> int:
        """Bytes relighting reads: means, basis, weights (float32) and cluster ids (uint16)."""
        return int(4 * (self.means.size + self.basis.size + self.weights.size) + 2 * self.cluster_ids.size)

    def validate(self, source: str = "CompressedLightMaps") -> "CompressedLightMaps":
        def bad(msg):
            raise PrtkitError(f"{source}: {msg}")

        self.validate_order(bad)
        m, b, w, ids = self.means, self.basis, self.weights, self.cluster_ids
        if not all(isinstance(a, np.ndarray) for a in (m, b, w, ids)):
            bad("means, basis, weights and cluster_ids must be arrays")
        if m.ndim != 3 or m.shape[2] != 3 or b.ndim != 4 or b.shape[0] != m.shape[0] or b.shape[2:] != m.shape[1:]:
            bad(f"means must be (K, N, 3) and basis (K, V, N, 3), got {m.shape} and {b.shape}")
        n = w.shape[0] if w.ndim == 2 else -1
        if w.ndim != 2 or w.shape[1] != b.shape[1] or ids.shape != (n,):
            bad(f"weights must be (n, {b.shape[1]}) and cluster_ids (n,), got {w.shape} and {ids.shape}")
        for name, a in (("means", m), ("basis", b), ("weights", w)):
            check_real_array(a, name, bad)
        check_real_array(ids, "cluster_ids", bad, integer=True)
        if n and (ids.min() < 0 or ids.max() >= m.shape[0]):
            bad("cluster_ids outside the clusters")
        check_light_list(self.lights, m.shape[1], bad)
        self.validate_geometry(n, bad)
        return self


def compress_light_maps(data: LightMapData, clusters: int = 16, vectors: int = 4, mode: str = "static",
                        seed: int = 0, max_iter: int = 10) -> CompressedLightMaps:
    """CPCA of a light-map bake's N maps as one 3N signal per sample.

    Parameters
    ----------
    data : LightMapData
    clusters, vectors : int
        K clusters (1..min(n, 65535)) and V basis vectors per cluster (0..3N).
    mode : {"static", "iterative"}
    seed, max_iter : as prtkit.compress.compress.

    Returns
    -------
    CompressedLightMaps, with metadata["compression"]: clusters, vectors, mode, rel_rms, payload_bytes,
    separate_bytes (N maps of n RGB float32), ratio, time_s.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> d = LightMapData(order=1, sample_kind="points", positions=np.zeros((50, 3)), normals=np.ones((50, 3)),
    ...                  albedo=np.ones((50, 3)), maps=rng.random((50, 2, 3)).astype(np.float32),
    ...                  lights=[{"name": "a"}, {"name": "b"}])
    >>> c = compress_light_maps(d, clusters=2, vectors=6)        # 6 vectors span the 6 numbers: exact
    >>> bool(c.metadata["compression"]["rel_rms"] < 1e-6)
    True
    """
    t0 = time.perf_counter()
    if not isinstance(data, LightMapData):
        raise PrtkitError(f"compress_light_maps needs a LightMapData, got {type(data).__name__}")
    x = np.ascontiguousarray(data.maps.reshape(data.n_samples, -1), dtype=np.float32)
    n, d = x.shape
    for name, v, lo, hi in (("clusters", clusters, 1, min(n, 65535)), ("vectors", vectors, 0, d)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not lo <= v <= hi:
            raise PrtkitError(f"{name} must be an integer in {lo}..{hi}, got {v!r}")
    if mode not in ("static", "iterative"):
        raise PrtkitError(f"mode must be static or iterative, got {mode!r}")
    model = static_cpca(x, int(clusters), int(vectors), seed=seed)
    if mode == "iterative":
        model = iterative_cpca(x, model, int(vectors), max_iter=max_iter)
    k, nmax = model.means.shape[0], model.basis.shape[1]
    nl = data.n_lights
    out = CompressedLightMaps(**data.geometry(), metadata=dict(data.metadata), lights=list(data.lights),
                              means=model.means.astype(np.float32).reshape(k, nl, 3),
                              basis=model.basis.astype(np.float32).reshape(k, nmax, nl, 3),
                              weights=model.weights(x).astype(np.float32), cluster_ids=model.labels.astype(np.uint16))
    r = decompress_light_maps(out).reshape(n, -1).astype(np.float64)
    err = float(np.sqrt(((r - x) ** 2).sum() / max(float((x.astype(np.float64) ** 2).sum()), 1e-300)))
    raw = int(x.size * 4)
    out.metadata["compression"] = {"clusters": int(clusters), "vectors": int(vectors), "mode": mode, "seed": seed,
                                   "rel_rms": err, "payload_bytes": out.payload_bytes(), "separate_bytes": raw,
                                   "ratio": raw / out.payload_bytes(), "time_s": time.perf_counter() - t0}
    return out.validate()


def decompress_light_maps(c: CompressedLightMaps) -> np.ndarray:
    """(n, N, 3) float32: m_k + sum_i w_pi b_ki per sample."""
    ids = c.cluster_ids.astype(np.int64)
    return c.means[ids] + np.einsum("ni,nilc->nlc", c.weights, c.basis[ids])


def cluster_constants(c: CompressedLightMaps, scales: np.ndarray) -> np.ndarray:
    """(K, V + 1, 3) float32: the scales (N, 3) applied to each cluster's mean (column 0) and basis vectors."""
    s = np.asarray(scales, dtype=np.float32)
    if s.shape != (c.n_lights, 3):
        raise PrtkitError(f"light scales must be ({c.n_lights}, 3), got {s.shape}")
    return np.concatenate([np.einsum("klc,lc->kc", c.means, s)[:, None],
                           np.einsum("kilc,lc->kic", c.basis, s)], axis=1)


def light_map_radiance(data, scales) -> np.ndarray:
    """(n, 3) float32 exit radiance of a LightMapData or CompressedLightMaps under RGB light scales (N, 3).

    Examples
    --------
    >>> d = LightMapData(order=1, sample_kind="points", positions=np.zeros((1, 3)), normals=np.ones((1, 3)),
    ...                  albedo=np.ones((1, 3)), maps=np.ones((1, 2, 3), np.float32),
    ...                  lights=[{"name": "a"}, {"name": "b"}])
    >>> light_map_radiance(d, [[1, 1, 1], [2, 0, 0]]).tolist()
    [[3.0, 1.0, 1.0]]
    """
    s = np.asarray(scales, dtype=np.float32)
    if isinstance(data, CompressedLightMaps):
        const = cluster_constants(data, s)[data.cluster_ids.astype(np.int64)]  # (n, V + 1, 3)
        return const[:, 0] + np.einsum("ni,nic->nc", data.weights, const[:, 1:])
    if s.shape != (data.n_lights, 3):
        raise PrtkitError(f"light scales must be ({data.n_lights}, 3), got {s.shape}")
    return np.einsum("nlc,lc->nc", data.maps, s)


PRTLC_FILE = SampleContainer(format="prtkit.prtlc", version=FORMAT_VERSION,
                             arrays={"means": np.float32, "basis": np.float32, "weights": np.float32,
                                     "cluster_ids": np.uint16},
                             required=("means", "basis", "weights", "cluster_ids"), header_values=("lights",))


def save_prtlc(path, c: CompressedLightMaps):
    """Write a .prtlc atomically."""
    return PRTLC_FILE.save(path, c)


def load_prtlc(path) -> CompressedLightMaps:
    """Read a .prtlc; PrtkitError naming the file on any problem."""
    return PRTLC_FILE.load(path, CompressedLightMaps)
