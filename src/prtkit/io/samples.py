"""What .prt and .prtc data share: the samples, the geometry they live on, and the header fields (docs/formats.md).

`SampleGeometry` holds the 12 fields both formats carry (order, sample_kind, positions, normals, albedo,
albedo_applied, mesh_vertices, mesh_faces, mesh_uvs, texel_resolution, texel_coords, object_ids) plus metadata;
`PRTData` and `PRTCData` extend it with their transfer representation. Validation checks shapes, dtypes
(real numbers where numbers are meant: no strings, complex or booleans) and finiteness, and names the source.
"""

from __future__ import annotations

import numbers
from dataclasses import dataclass, field

import numpy as np

from ..errors import PrtkitError

__all__ = ["SAMPLE_KINDS", "GEOMETRY_FIELDS", "GEOMETRY_ARRAYS", "SampleGeometry", "check_real_array",
           "shared_header"]

SAMPLE_KINDS = ("vertices", "texels", "points")
#: The fields .prt and .prtc share, in order.
GEOMETRY_FIELDS = ("order", "sample_kind", "positions", "normals", "albedo", "albedo_applied", "mesh_vertices",
                   "mesh_faces", "mesh_uvs", "texel_resolution", "texel_coords", "object_ids")
#: The shared fields stored as arrays, with their file dtypes (None: float32).
GEOMETRY_ARRAYS = {"positions": None, "normals": None, "albedo": None, "mesh_vertices": None,
                   "mesh_faces": np.int32, "mesh_uvs": None, "texel_coords": np.int32, "object_ids": np.int16}


def check_real_array(a, name: str, bad, integer: bool = False, finite: bool = True) -> None:
    """Call `bad(message)` unless `a` is an ndarray of real numbers (integers if `integer`), finite if `finite`.

    Examples
    --------
    >>> def bad(msg):
    ...     raise ValueError(msg)
    >>> check_real_array(np.array(["1"]), "positions", bad)
    Traceback (most recent call last):
    ...
    ValueError: positions must hold real numbers, got dtype <U1
    """
    if not isinstance(a, np.ndarray):
        bad(f"{name} must be an array, got {type(a).__name__}")
    kinds = "iu" if integer else "iuf"
    if a.dtype.kind not in kinds:
        bad(f"{name} must hold {'integers' if integer else 'real numbers'}, got dtype {a.dtype.str}")
    if finite and a.dtype.kind == "f" and not np.all(np.isfinite(a)):
        bad(f"{name} contains NaN or infinite values")


def shared_header(data) -> dict:
    """The shared JSON header entries of any sample data (order, sample_kind, albedo_applied, texel_resolution,
    metadata), in file order; `data` needs those attributes (a SampleGeometry, or an LDPRTData).

    Examples
    --------
    >>> g = SampleGeometry(order=2, sample_kind="points", positions=np.zeros((1, 3)), normals=np.ones((1, 3)),
    ...                    albedo=np.ones((1, 3)))
    >>> list(shared_header(g))
    ['order', 'sample_kind', 'albedo_applied', 'texel_resolution', 'metadata']
    """
    res = data.texel_resolution
    return {"order": int(data.order), "sample_kind": data.sample_kind, "albedo_applied": bool(data.albedo_applied),
            "texel_resolution": None if res is None else [int(x) for x in res], "metadata": data.metadata}


@dataclass(kw_only=True)
class SampleGeometry:
    """The samples and geometry of a bake, as both .prt (PRTData) and .prtc (PRTCData) store them.

    Attributes
    ----------
    order : int
        SH order (bands).
    sample_kind : {"vertices", "texels", "points"}
    positions, normals : (n, 3) float32
        World-space sample positions and unit normals.
    albedo : (n, 3) float32
        Diffuse albedo at each sample.
    albedo_applied : bool
        True when the transfer already includes the albedo; else exit radiance = albedo * (light . transfer).
    mesh_vertices : (V, 3) float32, mesh_faces : (F, 3) int32, mesh_uvs : (V, 2) float32 or None
        The receiver geometry (world space, all receivers concatenated) used to render the samples.
        For sample_kind "vertices", sample p is mesh vertex p.
    texel_resolution : (W, H) or None; texel_coords : (n, 2) int32 (column, row) or None
        For texel bakes: the UV layout resolution and which texel each sample is (row 0 = v = 1, top).
    object_ids : (V,) int16 or None
        Which scene object each mesh vertex came from; metadata["objects"] names them.
    metadata : dict
        JSON-serialisable: mode, rays, seed, time_s, prtkit version, scene description, ...

    Examples
    --------
    >>> g = SampleGeometry(order=2, sample_kind="points", positions=np.zeros((1, 3)), normals=np.ones((1, 3)),
    ...                    albedo=np.ones((1, 3)))
    >>> sorted(g.geometry())[:3]
    ['albedo', 'albedo_applied', 'mesh_faces']
    """

    order: int
    sample_kind: str
    positions: np.ndarray
    normals: np.ndarray
    albedo: np.ndarray
    albedo_applied: bool = True
    mesh_vertices: np.ndarray | None = None
    mesh_faces: np.ndarray | None = None
    mesh_uvs: np.ndarray | None = None
    texel_resolution: tuple[int, int] | None = None
    texel_coords: np.ndarray | None = None
    object_ids: np.ndarray | None = None
    metadata: dict = field(default_factory=dict)

    def geometry(self) -> dict:
        """The shared fields as a dict (to build the other format from this one: PRTCData(**g, ...))."""
        return {name: getattr(self, name) for name in GEOMETRY_FIELDS}

    def header_fields(self) -> dict:
        """The shared JSON header entries (order, sample_kind, albedo_applied, texel_resolution, metadata)."""
        return shared_header(self)

    def geometry_arrays(self) -> dict:
        """The shared arrays present, in their file dtypes."""
        return {name: np.asarray(getattr(self, name), dtype=dt or np.float32)
                for name, dt in GEOMETRY_ARRAYS.items() if getattr(self, name) is not None}

    def validate_order(self, bad) -> None:
        if isinstance(self.order, bool) or not isinstance(self.order, numbers.Integral) \
                or not 1 <= self.order <= 64:
            bad(f"order must be an integer in 1..64, got {self.order!r}")

    def validate_geometry(self, n: int, bad) -> None:
        """Check the shared fields for `n` samples; call `bad(message)` (which raises) on the first problem."""
        if not isinstance(self.sample_kind, str) or self.sample_kind not in SAMPLE_KINDS:
            bad(f"sample_kind must be one of {SAMPLE_KINDS}, got {self.sample_kind!r}")
        if not isinstance(self.albedo_applied, (bool, np.bool_)):
            bad(f"albedo_applied must be true or false, got {self.albedo_applied!r}")
        if not isinstance(self.metadata, dict):
            bad(f"metadata must be a JSON object, got {type(self.metadata).__name__}")
        for name in ("positions", "normals", "albedo"):
            a = getattr(self, name)
            if not isinstance(a, np.ndarray) or a.shape != (n, 3):
                bad(f"{name} must have shape ({n}, 3), got {getattr(a, 'shape', type(a).__name__)}")
            check_real_array(a, name, bad)
        if self.mesh_vertices is not None:
            v = self.mesh_vertices
            check_real_array(v, "mesh_vertices", bad)
            if v.ndim != 2 or v.shape[1] != 3:
                bad(f"mesh_vertices must have shape (V, 3), got {v.shape}")
            f = self.mesh_faces
            if f is None or not isinstance(f, np.ndarray) or f.ndim != 2 or f.shape[1] != 3:
                bad("mesh_faces must have shape (F, 3)")
            check_real_array(f, "mesh_faces", bad, integer=True)
            if f.size and (f.min() < 0 or f.max() >= len(v)):
                bad("mesh_faces index outside mesh_vertices")
            if self.sample_kind == "vertices" and len(v) != n:
                bad(f"a vertex bake needs one sample per mesh vertex ({len(v)}), got {n}")
            if self.mesh_uvs is not None:
                check_real_array(self.mesh_uvs, "mesh_uvs", bad)
                if self.mesh_uvs.shape != (len(v), 2):
                    bad(f"mesh_uvs must have shape ({len(v)}, 2), got {self.mesh_uvs.shape}")
            if self.object_ids is not None:
                check_real_array(self.object_ids, "object_ids", bad, integer=True)
                if self.object_ids.shape != (len(v),):
                    bad(f"object_ids must have shape ({len(v)},), got {self.object_ids.shape}")
        elif self.mesh_faces is not None:
            bad("mesh_faces given without mesh_vertices")
        if self.texel_resolution is not None:
            res = self.texel_resolution
            if len(res) != 2 or not all(isinstance(x, numbers.Integral) and not isinstance(x, bool) and x >= 1
                                        for x in res):
                bad(f"texel_resolution must be two integers >= 1, got {res!r}")
        if self.sample_kind == "texels":
            tc = self.texel_coords
            if self.texel_resolution is None or tc is None or not isinstance(tc, np.ndarray) or tc.shape != (n, 2):
                bad("a texel bake needs texel_resolution and texel_coords of shape (n, 2)")
            check_real_array(tc, "texel_coords", bad, integer=True)
            if n and (tc.min() < 0 or tc[:, 0].max() >= self.texel_resolution[0]
                      or tc[:, 1].max() >= self.texel_resolution[1]):
                bad(f"texel_coords outside the {self.texel_resolution[0]}x{self.texel_resolution[1]} layout")

    @staticmethod
    def fields_from_header(header: dict, path, kind: str) -> dict:
        """The shared non-array fields from a file's JSON header; PrtkitError naming `path` if one is wrong."""
        def bad(msg):
            raise PrtkitError(f"{path}: {kind} header: {msg}")

        if "order" not in header or "sample_kind" not in header:
            bad("needs `order` and `sample_kind`")
        order = header["order"]
        if isinstance(order, bool) or not isinstance(order, int):
            bad(f"order must be an integer, got {order!r}")
        res = header.get("texel_resolution")
        if res is not None and (not isinstance(res, list) or len(res) != 2
                                or not all(isinstance(x, int) and not isinstance(x, bool) for x in res)):
            bad(f"texel_resolution must be null or [W, H] integers, got {res!r}")
        applied = header.get("albedo_applied", True)
        if not isinstance(applied, bool):
            bad(f"albedo_applied must be true or false, got {applied!r}")
        meta = header.get("metadata", {})
        if not isinstance(meta, dict):
            bad(f"metadata must be a JSON object, got {type(meta).__name__ if meta is not None else 'null'}")
        return {"order": order, "sample_kind": header["sample_kind"], "albedo_applied": applied,
                "texel_resolution": None if res is None else (res[0], res[1]), "metadata": meta}
