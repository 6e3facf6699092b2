"""glTF 2.0 binary (.glb) of a compressed PRT bake, for engines (docs/exports.md).

The mesh carries the CPCA-compressed transfer (Sloan et al. 2003) as application-specific vertex attributes,
whose names start with an underscore as glTF 2.0 requires (section 3.7.2.1):

    POSITION, NORMAL        float32 VEC3
    COLOR_0                 float32 VEC3, the diffuse albedo (as baked)
    _PRT_CLUSTER            float32 SCALAR, the cluster id k of the vertex (exact below 2^24)
    _PRT_WEIGHTS0..A-1      VEC4 of the N weights, padded with zeros: float32, or int16 normalised
                            (q / 32767, the weight scale folded into the basis, as prtkit.io.prtcfile)

The cluster table sits in the mesh primitive's extension PRTKIT_cpca_transfer (listed in extensionsUsed,
not required, so any loader still draws the mesh):

    {"version": 1, "order": 3, "channels": 1 | 3, "clusters": K, "vectors": N, "weights": "float32" | "int16",
     "table": <accessor: float32 SCALAR, K * (1 + N) * c * order**2 values>,
     "layout": "[k][j][channel][i]; j = 0 is the mean M_k, j >= 1 the basis B_k(j-1)",
     "albedoApplied": bool, "shConvention": "prtkit (real orthonormal, Condon-Shortley, index l*l+l+m, +Y up)"}

Exit radiance of channel ch at a vertex, for radiance SH lighting L (order**2, 3) in the same frame:

    L_o[ch] = sum_i L[i, ch] (M_k[c(ch), i] + sum_j w_j B_kj[c(ch), i]),  c(ch) = ch if c == 3 else 0
    (times COLOR_0 when albedoApplied is false)
"""

from __future__ import annotations

import json
import struct
from pathlib import Path

import numpy as np

from .._util import atomic_path
from ..errors import PrtkitError

__all__ = ["EXTENSION", "glb_bytes", "write_glb", "read_glb", "accessor_array"]

EXTENSION = "PRTKIT_cpca_transfer"
#: Layout version of the extension; readers (three-prt's PRTExtension) refuse newer ones with a clear error.
FORMAT_VERSION = 1
_ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER = 34962, 34963
_FLOAT, _SHORT, _UNSIGNED_INT = 5126, 5122, 5125
_TYPES = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4"}


class _Builder:
    """Collects bufferViews and accessors into one binary buffer (each view 4-byte aligned)."""

    def __init__(self):
        self.chunks: list[bytes] = []
        self.offset = 0
        self.views: list[dict] = []
        self.accessors: list[dict] = []

    def add(self, a: np.ndarray, component: int, target: int | None, normalized: bool = False,
            minmax: bool = False) -> int:
        a = np.ascontiguousarray(a)
        a = a.astype(a.dtype.newbyteorder("<"), copy=False)
        data = a.tobytes()
        view = {"buffer": 0, "byteOffset": self.offset, "byteLength": len(data)}
        if target is not None:
            view["target"] = target
        self.views.append(view)
        pad = (-len(data)) % 4
        self.chunks.append(data + b"\0" * pad)
        self.offset += len(data) + pad
        width = 1 if a.ndim == 1 else a.shape[1]
        acc = {"bufferView": len(self.views) - 1, "componentType": component, "count": int(a.shape[0]),
               "type": _TYPES[width]}
        if normalized:
            acc["normalized"] = True
        if minmax:
            acc["min"] = np.atleast_1d(a.min(axis=0)).astype(float).tolist()
            acc["max"] = np.atleast_1d(a.max(axis=0)).astype(float).tolist()
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def view(self, data: bytes) -> int:
        """A bufferView of raw bytes (an image), no accessor; returns its index."""
        self.views.append({"buffer": 0, "byteOffset": self.offset, "byteLength": len(data)})
        pad = (-len(data)) % 4
        self.chunks.append(data + b"\0" * pad)
        self.offset += len(data) + pad
        return len(self.views) - 1

    def binary(self) -> bytes:
        return b"".join(self.chunks)


def glb_bytes(prtc, name: str = "prt", extras: dict | None = None) -> bytes:
    """The .glb file of a PRTCData vertex bake (layout in the module docstring) or texel bake (gltf_texels.py).

    Parameters
    ----------
    prtc : PRTCData
        Compressed vertex bake with its mesh (mesh_vertices (V, 3), mesh_faces (F, 3)).
    name : str
        Node and mesh name.
    extras : dict, optional
        JSON-serialisable; stored in the asset's extras (prtkit puts the lighting's SH here).

    Returns
    -------
    bytes

    Examples
    --------
    >>> data = glb_bytes(compress(load_prt("bunny.prt"), clusters=32, vectors=4))   # doctest: +SKIP
    >>> data[:4]                                                                     # doctest: +SKIP
    b'glTF'
    """
    if prtc.mesh_vertices is None or prtc.mesh_faces is None or len(prtc.mesh_faces) == 0:
        raise PrtkitError(f"{name}: the bake carries no mesh to export")
    if prtc.sample_kind == "texels":
        from .gltf_texels import texel_glb_document

        b = _Builder()
        doc = texel_glb_document(prtc, b, name, _extension(prtc, b), _unit)
        return _pack(doc, b, extras)
    if prtc.sample_kind != "vertices":
        raise PrtkitError(f"{name}: glTF export needs a vertex bake or a texel bake; this is a {prtc.sample_kind!r} bake")
    v = np.asarray(prtc.mesh_vertices, dtype=np.float32)
    n = len(v)
    N = np.asarray(prtc.basis).shape[1]
    w = np.asarray(prtc.weights)
    int16 = w.dtype == np.int16
    A = max(1, -(-N // 4))
    wp = np.zeros((n, 4 * A), dtype=np.int16 if int16 else np.float32)
    wp[:, :N] = w

    b = _Builder()
    attributes = {
        "POSITION": b.add(v, _FLOAT, _ARRAY_BUFFER, minmax=True),
        "NORMAL": b.add(_unit(prtc.normals), _FLOAT, _ARRAY_BUFFER),
        "COLOR_0": b.add(np.clip(np.asarray(prtc.albedo, np.float32), 0, 1), _FLOAT, _ARRAY_BUFFER),
        "_PRT_CLUSTER": b.add(np.asarray(prtc.cluster_ids).astype(np.float32), _FLOAT, _ARRAY_BUFFER),
    }
    for a in range(A):
        attributes[f"_PRT_WEIGHTS{a}"] = b.add(wp[:, 4 * a:4 * a + 4], _SHORT if int16 else _FLOAT,
                                               _ARRAY_BUFFER, normalized=int16)
    indices = b.add(np.asarray(prtc.mesh_faces, dtype=np.uint32).reshape(-1), _UNSIGNED_INT,
                    _ELEMENT_ARRAY_BUFFER)
    ext = _extension(prtc, b)
    doc = {
        "asset": {"version": "2.0", "generator": "prtkit export"},
        "extensionsUsed": [EXTENSION],
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": name}],
        "meshes": [{"name": name, "primitives": [{
            "attributes": attributes, "indices": indices, "material": 0, "mode": 4,
            "extensions": {EXTENSION: ext}}]}],
        "materials": [{"name": f"{name} albedo", "pbrMetallicRoughness": {
            "baseColorFactor": [1.0, 1.0, 1.0, 1.0], "metallicFactor": 0.0, "roughnessFactor": 1.0}}],
    }
    return _pack(doc, b, extras)


def _extension(prtc, b: _Builder) -> dict:
    """The PRTKIT_cpca_transfer block; the cluster table goes into `b`."""
    basis = np.asarray(prtc.basis, dtype=np.float32)
    means = np.asarray(prtc.means, dtype=np.float32)
    K, N, c, n2 = basis.shape
    int16 = np.asarray(prtc.weights).dtype == np.int16
    table = np.concatenate([means[:, None], basis], axis=1).reshape(-1)
    return {"version": FORMAT_VERSION, "order": int(prtc.order), "channels": int(c), "clusters": int(K), "vectors": int(N),
            "weights": "int16" if int16 else "float32", "weightAttributes": max(1, -(-N // 4)),
            "table": b.add(table, _FLOAT, None),
            "layout": "[k][j][channel][i]; j = 0 is the mean M_k, j >= 1 the basis B_k(j-1)",
            "albedoApplied": bool(prtc.albedo_applied),
            "shConvention": "prtkit: real orthonormal SH, Condon-Shortley phase, index l*l+l+m, +Y up"}


def _pack(doc: dict, b: _Builder, extras: dict | None) -> bytes:
    """The GLB container (header, JSON chunk, BIN chunk) of a document whose arrays are in `b`."""
    doc["buffers"] = [{"byteLength": b.offset}]
    doc["bufferViews"] = b.views
    doc["accessors"] = b.accessors
    if extras:
        doc["asset"]["extras"] = extras
    return pack_glb(doc, b.binary())


def pack_glb(doc: dict, binary: bytes) -> bytes:
    """A .glb from its JSON document and binary buffer (glTF 2.0 sec. 4.4: 12-byte header, JSON and BIN chunks,
    each padded to 4 bytes)."""
    js = json.dumps(doc, separators=(",", ":")).encode("utf-8")
    js += b" " * ((-len(js)) % 4)
    total = 12 + 8 + len(js) + 8 + len(binary)
    return (struct.pack("<4sII", b"glTF", 2, total) + struct.pack("<I4s", len(js), b"JSON") + js
            + struct.pack("<I4s", len(binary), b"BIN\0") + binary)


def _unit(normals) -> np.ndarray:
    nrm = np.asarray(normals, dtype=np.float64)
    length = np.linalg.norm(nrm, axis=1, keepdims=True)
    length[length == 0] = 1.0
    return (nrm / length).astype(np.float32)


def write_glb(path, prtc, name: str | None = None, extras: dict | None = None) -> Path:
    """Write the .glb of a PRTCData, or of compressed transfer matrices (gltf_glossy.py), atomically (no
    half-written file on failure); returns the path."""
    path = Path(path)
    if getattr(prtc, "order_out", None) is not None:      # compressed transfer matrices: the glossy glb
        from .gltf_glossy import glossy_glb_bytes

        data = glossy_glb_bytes(prtc, name or path.stem, extras)
    else:
        data = glb_bytes(prtc, name or path.stem, extras)
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)
    return path


def read_glb(path) -> tuple[dict, bytes]:
    """(JSON document, binary chunk) of a .glb; PrtkitError if it is not one."""
    raw = Path(path).read_bytes()
    if len(raw) < 20 or raw[:4] != b"glTF":
        raise PrtkitError(f"{path}: not a binary glTF (.glb) file")
    _, version, total = struct.unpack_from("<4sII", raw, 0)
    if version != 2 or total != len(raw):
        raise PrtkitError(f"{path}: glTF version {version}, length {total} (file has {len(raw)} bytes)")
    jlen, jtype = struct.unpack_from("<I4s", raw, 12)
    doc = json.loads(raw[20:20 + jlen].decode("utf-8"))
    binary = b""
    if 20 + jlen < len(raw):
        blen, _ = struct.unpack_from("<I4s", raw, 20 + jlen)
        binary = raw[28 + jlen:28 + jlen + blen]
    return doc, binary


def accessor_array(doc: dict, binary: bytes, index: int) -> np.ndarray:
    """The accessor's data as a NumPy array (tightly packed views only, as prtkit writes them)."""
    acc = doc["accessors"][index]
    view = doc["bufferViews"][acc["bufferView"]]
    dtype = {_FLOAT: np.float32, _SHORT: np.int16, 5123: np.uint16, _UNSIGNED_INT: np.uint32}[acc["componentType"]]
    width = {v: k for k, v in _TYPES.items()}[acc["type"]]
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    a = np.frombuffer(binary, dtype=dtype, count=acc["count"] * width, offset=start)
    return a.reshape(acc["count"], width) if width > 1 else a
