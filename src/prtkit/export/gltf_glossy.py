"""glTF 2.0 binary (.glb) of a CPCA-compressed matrix bake (.prtmc): glossy PRT for engines (docs/exports.md).

Vertex attributes (application-specific names start with an underscore, glTF 2.0 section 3.7.2.1):

    POSITION, NORMAL        float32 VEC3
    COLOR_0                 float32 VEC3, the diffuse albedo rho_d
    _PRT_CLUSTER            float32 SCALAR, the cluster id k of the vertex
    _PRT_LOBE               float32 SCALAR, the index of the vertex's BRDF in the extension's `lobes`
    _PRT_WEIGHTS0..A-1      float32 VEC4 of the N weights w_j, zero-padded (A = ceil(N / 4))

The mesh primitive's extension PRTKIT_glossy_transfer (in extensionsUsed, not required):

    {"version": 1, "orderIn": n_in, "orderOut": n_out, "channels": 1 | 3, "clusters": K, "vectors": N,
     "weightAttributes": A, "table": <accessor: float32 SCALAR, K (1 + N) c n_out^2 n_in^2 values>,
     "layout": "[k][j][channel][o][i]; j = 0 is the mean matrix M_k, j >= 1 the basis B_k(j-1)",
     "diffuseZH": [n_out numbers], "lobes": [{"zh": [n_out numbers], "fresnelF0": F0, "brdf": {...}}, ...],
     "shConvention": ...}

Exit radiance toward the eye e at a vertex p with normal n, for radiance SH lighting L (n_in^2, 3), per
channel ch (c(ch) = ch for c == 3, else 0), v = unit(e - p), R = 2 (n.v) n - v, b = _PRT_LOBE:

    L_in[o]  = sum_i L[i, ch] (M_k[c(ch), o, i] + sum_j w_j B_kj[c(ch), o, i])
    L_o[ch]  = COLOR_0[ch] sum_o diffuseZH[l(o)] Y_o(n) L_in[o]  +  F sum_o lobes[b].zh[l(o)] Y_o(R) L_in[o]
    F        = (F0 + (1 - F0)(1 - n.v)^5) / F0 with F0 = lobes[b].fresnelF0 when F0 > 0, else 1

(prtkit.render.glossy; the shaders prt_glossy.*.glsl / .hlsl of `prtkit export --shaders` implement it).
`prtkit.export.write_glb` writes it for compressed matrices.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from .gltf import _ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER, _FLOAT, _UNSIGNED_INT, _Builder, _pack, _unit

__all__ = ["GLOSSY_EXTENSION", "glossy_glb_bytes"]

GLOSSY_EXTENSION = "PRTKIT_glossy_transfer"
FORMAT_VERSION = 1


def glossy_glb_bytes(c, name: str = "prt", extras: dict | None = None) -> bytes:
    """The .glb of a CompressedMatrices vertex bake (module docstring).

    Parameters
    ----------
    c : prtkit.compress.matrices.CompressedMatrices
        With its mesh (a vertex bake).
    name : str
        Node and mesh name.
    extras : dict, optional
        JSON-serialisable, stored in the asset's extras.

    Examples
    --------
    >>> glossy_glb_bytes(load_prtmc("bunny.prtmc"))[:4]        # doctest: +SKIP
    b'glTF'
    """
    from ..render.glossy import shading_tables

    if c.mesh_vertices is None or c.mesh_faces is None or len(c.mesh_faces) == 0:
        raise PrtkitError(f"{name}: the bake carries no mesh to export")
    if c.sample_kind != "vertices":
        raise PrtkitError(f"{name}: glTF export of matrices needs a vertex bake; this is a {c.sample_kind!r} bake")
    tables = shading_tables(c, name)
    v = np.asarray(c.mesh_vertices, np.float32)
    K, N = c.basis.shape[:2]
    A = max(1, -(-N // 4))
    w = np.zeros((len(v), 4 * A), np.float32)
    w[:, :N] = c.decoded_weights()
    b = _Builder()
    attributes = {
        "POSITION": b.add(v, _FLOAT, _ARRAY_BUFFER, minmax=True),
        "NORMAL": b.add(_unit(c.normals), _FLOAT, _ARRAY_BUFFER),
        "COLOR_0": b.add(np.clip(np.asarray(c.albedo, np.float32), 0, 1), _FLOAT, _ARRAY_BUFFER),
        "_PRT_CLUSTER": b.add(np.asarray(c.cluster_ids).astype(np.float32), _FLOAT, _ARRAY_BUFFER),
        "_PRT_LOBE": b.add(tables["lobeIds"].astype(np.float32), _FLOAT, _ARRAY_BUFFER),
    }
    for a in range(A):
        attributes[f"_PRT_WEIGHTS{a}"] = b.add(w[:, 4 * a:4 * a + 4], _FLOAT, _ARRAY_BUFFER)
    indices = b.add(np.asarray(c.mesh_faces, np.uint32).reshape(-1), _UNSIGNED_INT, _ELEMENT_ARRAY_BUFFER)
    table = np.concatenate([c.means[:, None], c.basis], axis=1).astype(np.float32).reshape(-1)
    ext = {"version": FORMAT_VERSION, "orderIn": int(c.order), "orderOut": int(c.order_out),
           "channels": int(c.n_channels), "clusters": int(K), "vectors": int(N), "weightAttributes": A,
           "table": b.add(table, _FLOAT, None),
           "layout": "[k][j][channel][o][i]; j = 0 is the mean matrix M_k, j >= 1 the basis B_k(j-1)",
           "diffuseZH": tables["diffuseZH"], "lobes": tables["lobes"],
           "shConvention": "prtkit: real orthonormal SH, Condon-Shortley phase, index l*l+l+m, +Y up"}
    doc = {
        "asset": {"version": "2.0", "generator": "prtkit export"},
        "extensionsUsed": [GLOSSY_EXTENSION],
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "name": name}],
        "meshes": [{"name": name, "primitives": [{"attributes": attributes, "indices": indices, "material": 0,
                                                  "mode": 4, "extensions": {GLOSSY_EXTENSION: ext}}]}],
        "materials": [{"name": f"{name} albedo", "pbrMetallicRoughness": {
            "baseColorFactor": [1.0, 1.0, 1.0, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.5}}],
    }
    return _pack(doc, b, extras)
