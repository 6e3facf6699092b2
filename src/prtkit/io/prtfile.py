"""The .prt transfer file (docs/formats.md, ".prt").

A .prt is a NumPy .npz archive (uncompressed zip of .npy arrays) with a JSON header array `header`.
It holds everything the run-time needs to relight and render a bake: transfer vectors, the geometry the samples
live on, albedo, and metadata. Format version: FORMAT_VERSION; loading checks version and shapes.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import PrtkitError
from .npzfile import read_npz, write_npz

__all__ = ["FORMAT_VERSION", "SAMPLE_KINDS", "PRTData", "save_prt", "load_prt", "validate_geometry"]

FORMAT_VERSION = 1
SAMPLE_KINDS = ("vertices", "texels", "points")


@dataclass
class PRTData:
    """A baked transfer and what it lives on.

    Attributes
    ----------
    transfer : (n, c, order**2) float32
        Total transfer per sample: exit radiance of channel k is sum_i light[i, k'] * transfer[p, k, i], where
        k' = k for c == 3 and the light's channel k for c == 1 (monochrome transfer, broadcast over RGB).
    order : int
        SH order (bands).
    sample_kind : {"vertices", "texels", "points"}
    positions, normals : (n, 3) float32
        World-space sample positions and unit normals.
    albedo : (n, 3) float32
        Diffuse albedo at each sample.
    albedo_applied : bool
        True when `transfer` already includes the albedo; else exit radiance = albedo * (light . transfer).
    bounces : (b, n, c, order**2) float32 or None
        Per-bounce parts (bounce 0 = direct, shadowed or not); their sum equals `transfer`.
    mesh_vertices : (V, 3) float32, mesh_faces : (F, 3) int32, mesh_uvs : (V, 2) float32 or None
        The receiver geometry (world space, all receivers concatenated) used to render the samples.
        For sample_kind "vertices", sample p is mesh vertex p.
    texel_resolution : (W, H) or None; texel_coords : (n, 2) int32 (column, row) or None
        For texel bakes: the UV layout resolution and which texel each sample is (row 0 = v = 1, top).
    object_ids : (V,) int16 or None
        Which scene object each mesh vertex came from; metadata["objects"] names them.
    metadata : dict
        JSON-serialisable: mode, rays, seed, time_s, prtkit version, scene description, ...
    """

    transfer: np.ndarray
    order: int
    sample_kind: str
    positions: np.ndarray
    normals: np.ndarray
    albedo: np.ndarray
    albedo_applied: bool = True
    bounces: np.ndarray | None = None
    mesh_vertices: np.ndarray | None = None
    mesh_faces: np.ndarray | None = None
    mesh_uvs: np.ndarray | None = None
    texel_resolution: tuple[int, int] | None = None
    texel_coords: np.ndarray | None = None
    object_ids: np.ndarray | None = None
    metadata: dict = field(default_factory=dict)

    @property
    def n_samples(self) -> int:
        return int(self.transfer.shape[0])

    @property
    def n_channels(self) -> int:
        return int(self.transfer.shape[1])

    def validate(self, source: str = "PRTData") -> "PRTData":
        """Check shapes, dtypes and finiteness; raise PrtkitError naming `source` on any problem."""
        def bad(msg):
            raise PrtkitError(f"{source}: {msg}")

        t = self.transfer
        if not isinstance(self.order, (int, np.integer)) or not 1 <= self.order <= 64:
            bad(f"order must be an integer in 1..64, got {self.order!r}")
        if t.ndim != 3 or t.shape[2] != self.order ** 2 or t.shape[1] not in (1, 3):
            bad(f"transfer must have shape (n, 1 or 3, {self.order ** 2}), got {t.shape}")
        validate_geometry(self, t.shape[0], bad)
        if self.bounces is not None and (self.bounces.ndim != 4 or self.bounces.shape[1:] != t.shape):
            bad(f"bounces must have shape (b,) + {t.shape}, got {self.bounces.shape}")
        if not np.all(np.isfinite(t)):
            bad("transfer contains NaN or infinite values")
        return self


def validate_geometry(data, n: int, bad) -> None:
    """Check the sample and mesh fields that .prt and .prtc share (sample_kind, positions, normals, albedo,
    mesh_*, texel_*) for `n` samples; call `bad(message)` (which raises) on the first problem."""
    if data.sample_kind not in SAMPLE_KINDS:
        bad(f"sample_kind must be one of {SAMPLE_KINDS}, got {data.sample_kind!r}")
    for name in ("positions", "normals", "albedo"):
        a = getattr(data, name)
        if a is None or a.shape != (n, 3):
            bad(f"{name} must have shape ({n}, 3), got {None if a is None else a.shape}")
    if data.mesh_vertices is not None:
        v = data.mesh_vertices
        if v.ndim != 2 or v.shape[1] != 3:
            bad(f"mesh_vertices must have shape (V, 3), got {v.shape}")
        f = data.mesh_faces
        if f is None or f.ndim != 2 or f.shape[1] != 3:
            bad("mesh_faces must have shape (F, 3)")
        if f.size and (f.min() < 0 or f.max() >= len(v)):
            bad("mesh_faces index outside mesh_vertices")
        if data.sample_kind == "vertices" and len(v) != n:
            bad(f"a vertex bake needs one sample per mesh vertex ({len(v)}), got {n}")
        if data.mesh_uvs is not None and data.mesh_uvs.shape != (len(v), 2):
            bad(f"mesh_uvs must have shape ({len(v)}, 2), got {data.mesh_uvs.shape}")
    if data.sample_kind == "texels":
        if data.texel_resolution is None or data.texel_coords is None or data.texel_coords.shape != (n, 2):
            bad("a texel bake needs texel_resolution and texel_coords of shape (n, 2)")


_ARRAYS = ("transfer", "positions", "normals", "albedo", "bounces", "mesh_vertices", "mesh_faces",
           "mesh_uvs", "texel_coords", "object_ids")
_DTYPES = {"mesh_faces": np.int32, "texel_coords": np.int32, "object_ids": np.int16}


def save_prt(path, data: PRTData) -> Path:
    """Write `data` to `path` (.prt) atomically: a failure never leaves a half-written file.

    Examples
    --------
    >>> save_prt("bunny.prt", data)        # doctest: +SKIP
    """
    data.validate()
    header = {
        "format": "prtkit.prt",
        "version": FORMAT_VERSION,
        "order": int(data.order),
        "sample_kind": data.sample_kind,
        "albedo_applied": bool(data.albedo_applied),
        "texel_resolution": None if data.texel_resolution is None else [int(x) for x in data.texel_resolution],
        "metadata": data.metadata,
    }
    arrays = {}
    for name in _ARRAYS:
        a = getattr(data, name)
        if a is not None:
            arrays[name] = np.asarray(a, dtype=_DTYPES.get(name, np.float32))
    return write_npz(path, header, arrays)


def load_prt(path) -> PRTData:
    """Read a .prt file; raise PrtkitError naming the file if it is missing, corrupt or of another version."""
    header, arrays = read_npz(path, "prtkit.prt", FORMAT_VERSION, _ARRAYS)
    if "transfer" not in arrays:
        raise PrtkitError(f"{path}: .prt file has no transfer array")
    try:
        res = header.get("texel_resolution")
        data = PRTData(
            order=int(header["order"]), sample_kind=header["sample_kind"],
            albedo_applied=bool(header.get("albedo_applied", True)),
            texel_resolution=None if res is None else (int(res[0]), int(res[1])),
            metadata=header.get("metadata", {}),
            transfer=arrays["transfer"],
            **{name: arrays.get(name) for name in _ARRAYS if name != "transfer"},
        )
    except (KeyError, TypeError, ValueError) as e:
        raise PrtkitError(f"{path}: .prt header is incomplete ({type(e).__name__}: {e})") from None
    return data.validate(str(path))
