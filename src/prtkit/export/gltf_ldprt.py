"""glTF 2.0 binary (.glb) of an LDPRT model, with its skin and animations (docs/exports.md, "LDPRT glTF").

Vertex attributes (application-specific ones start with an underscore, glTF 2.0 sec. 3.7.2.1); N lobes,
c channels, order n; k = lobe, ch = channel, j = 0..ceil(n/4)-1:

    POSITION, NORMAL, TANGENT (w = +1)   rest pose; the tangent frame the lobes live in is (T, N x T, N)
    COLOR_0                              float32 VEC3, the diffuse albedo
    JOINTS_0, WEIGHTS_0                  the skin (uint16 / float32 VEC4), when the model has one
    _LDPRT_AXIS{k}                       float32 VEC3, lobe k's unit axis in the tangent frame
    _LDPRT_ZH{k}_C{ch}_{j}               float32 VEC4, ZH coefficients z_l, l = 4j .. 4j+3 (zero padded)
    _LDPRT_LINEAR_C{ch}                  float32 VEC4 (t_00, t_1-1, t_10, t_11) in the tangent frame, when the
                                         linears are explicit

Exit radiance of channel ch for radiance SH light L (prtkit convention, +Y up), axis a_k = T x + B y + N z:

    L_o[ch] = sum_k sum_l z_kl sqrt(4 pi / (2l+1)) sum_m Y_lm(a_k) L_lm[ch]  (+ linears; x COLOR_0 when the
              asset's extras say albedoApplied is false)

`export/shaders/ldprt.*` evaluate it (full and light-specialised, mono or RGB, with or without linears); they read
the ZH and linears from a float texture (more than WebGL2's 16 attributes otherwise), which `coefficient_texels`
packs from the attributes in the order the shaders document. The skeleton's nodes, the skin and every
animation are written as glTF nodes, skins and animations, so any glTF player poses the mesh.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .._util import atomic_path
from ..errors import PrtkitError
from .gltf import _ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER, _FLOAT, _UNSIGNED_INT, _Builder, _unit, pack_glb

__all__ = ["ldprt_glb_bytes", "write_ldprt_glb", "coefficient_texels"]

_UNSIGNED_SHORT = 5123


def _add_mat4(b: _Builder, m: np.ndarray) -> int:
    """MAT4 accessor of (J, 4, 4) row-major matrices (glTF stores them column-major)."""
    idx = b.add(np.ascontiguousarray(m.transpose(0, 2, 1), np.float32).reshape(-1, 4), _FLOAT, None)
    b.accessors[idx].update(count=int(len(m)), type="MAT4")
    return idx


def coefficient_texels(attributes: dict[str, np.ndarray], lobes: int, channels: int, order: int) -> np.ndarray:
    """(n * NT, 4) float32 texels of the shaders' coefficient texture uCoef, from the .glb's attribute arrays.

    NT = lobes * channels * NJ (+ channels with explicit linears), NJ = ceil(order / 4); vertex v's texels start at
    v * NT: `_LDPRT_ZH{k}_C{ch}_{j}` at (k * channels + ch) * NJ + j, then `_LDPRT_LINEAR_C{ch}` at
    lobes * channels * NJ + ch. In GLSL the texture is 4096 texels wide (row-major, zero padded).

    Parameters
    ----------
    attributes : dict of name -> (n, 4) arrays
        At least the `_LDPRT_ZH*` (and, if present, `_LDPRT_LINEAR_C*`) attributes.
    lobes, channels, order : int
        As in the asset's `extras.prtkit_ldprt`.

    Examples
    --------
    >>> a = {"_LDPRT_ZH0_C0_0": np.ones((2, 4)), "_LDPRT_ZH0_C0_1": np.zeros((2, 4))}
    >>> coefficient_texels(a, 1, 1, 6)[:, 0].tolist()
    [1.0, 0.0, 1.0, 0.0]
    """
    nj = -(-order // 4)
    names = [f"_LDPRT_ZH{k}_C{ch}_{j}" for k in range(lobes) for ch in range(channels) for j in range(nj)]
    names += [f"_LDPRT_LINEAR_C{ch}" for ch in range(channels) if f"_LDPRT_LINEAR_C{ch}" in attributes]
    missing = [nm for nm in names if nm not in attributes]
    if missing:
        raise PrtkitError(f"LDPRT attributes missing: {', '.join(missing)}")
    return np.stack([np.asarray(attributes[nm], np.float32) for nm in names], axis=1).reshape(-1, 4)


def ldprt_glb_bytes(model, name: str = "ldprt") -> bytes:
    """The .glb of an LDPRTData vertex model as bytes (layout in the module docstring)."""
    if model.sample_kind != "vertices":
        raise PrtkitError(f"{name}: glTF export needs a vertex fit (one set of lobes per vertex), not "
                          f"{model.sample_kind!r}")
    b = _Builder()
    N, c, order = model.n_lobes, model.n_channels, model.order
    J4 = -(-order // 4)
    tangents = np.concatenate([_unit(model.vertex_tangents), np.ones((model.n_samples, 1), np.float32)], axis=1)
    attributes = {
        "POSITION": b.add(np.asarray(model.mesh_vertices, np.float32), _FLOAT, _ARRAY_BUFFER, minmax=True),
        "NORMAL": b.add(_unit(model.vertex_normals), _FLOAT, _ARRAY_BUFFER),
        "TANGENT": b.add(tangents, _FLOAT, _ARRAY_BUFFER),
        "COLOR_0": b.add(np.clip(np.asarray(model.albedo, np.float32), 0, 1), _FLOAT, _ARRAY_BUFFER),
    }
    axes = model.axes.astype(np.float32)
    axes /= np.linalg.norm(axes, axis=-1, keepdims=True)
    zh = np.zeros((model.n_samples, N, c, 4 * J4), np.float32)
    zh[..., :order] = model.zh
    for k in range(N):
        attributes[f"_LDPRT_AXIS{k}"] = b.add(axes[:, k], _FLOAT, _ARRAY_BUFFER)
        for ch in range(c):
            for j in range(J4):
                attributes[f"_LDPRT_ZH{k}_C{ch}_{j}"] = b.add(zh[:, k, ch, 4 * j:4 * j + 4], _FLOAT, _ARRAY_BUFFER)
    if model.linear is not None:
        for ch in range(c):
            attributes[f"_LDPRT_LINEAR_C{ch}"] = b.add(model.linear[:, ch].astype(np.float32), _FLOAT,
                                                       _ARRAY_BUFFER)
    doc_nodes, skins, animations = [], [], []
    skin = model.skin
    roots = []
    if skin is not None:
        attributes["JOINTS_0"] = b.add(skin.vertex_joints.astype(np.uint16), _UNSIGNED_SHORT, _ARRAY_BUFFER)
        w = skin.vertex_weights.astype(np.float32)
        w /= w.sum(axis=1, keepdims=True)
        attributes["WEIGHTS_0"] = b.add(w, _FLOAT, _ARRAY_BUFFER)
        M = len(skin.parent)
        children = [[] for _ in range(M)]
        for i, p in enumerate(skin.parent):
            if p >= 0:
                children[p].append(i)
            else:
                roots.append(i)
        for i in range(M):
            node = {"name": f"node{i}"}
            if skin.has_matrix[i]:
                node["matrix"] = skin.rest_matrix[i].T.reshape(-1).astype(float).tolist()
            else:
                node.update(translation=skin.rest_t[i].tolist(), rotation=skin.rest_r[i].tolist(),
                            scale=skin.rest_s[i].tolist())
            if children[i]:
                node["children"] = children[i]
            doc_nodes.append(node)
        skins.append({"joints": skin.joints.astype(int).tolist(), "inverseBindMatrices": _add_mat4(b, skin.inverse_bind)})
        for aname, chans in skin.animations.items():
            samplers, channels = [], []
            for ch in chans:
                inp = b.add(ch.times.astype(np.float32), _FLOAT, None, minmax=True)
                out = b.add(ch.values.astype(np.float32), _FLOAT, None)
                samplers.append({"input": inp, "output": out, "interpolation": ch.interpolation})
                channels.append({"sampler": len(samplers) - 1, "target": {"node": int(ch.node), "path": ch.path}})
            if channels:
                animations.append({"name": aname, "samplers": samplers, "channels": channels})
    mesh_node = {"mesh": 0, "name": name}
    if skin is not None:
        mesh_node["skin"] = 0
    doc_nodes.append(mesh_node)
    indices = b.add(np.asarray(model.mesh_faces, np.uint32).reshape(-1), _UNSIGNED_INT, _ELEMENT_ARRAY_BUFFER)
    doc = {
        "asset": {"version": "2.0", "generator": "prtkit export (LDPRT)", "extras": {"prtkit_ldprt": {
            "order": order, "lobes": N, "channels": c, "explicitLinear": model.linear is not None,
            "albedoApplied": bool(model.albedo_applied),
            "shConvention": "prtkit: real orthonormal SH, Condon-Shortley phase, index l*l+l+m, +Y up"}}},
        "scene": 0,
        "scenes": [{"nodes": roots + [len(doc_nodes) - 1]}],
        "nodes": doc_nodes,
        "meshes": [{"name": name, "primitives": [{"attributes": attributes, "indices": indices, "material": 0,
                                                   "mode": 4}]}],
        "materials": [{"name": f"{name} albedo", "pbrMetallicRoughness": {
            "baseColorFactor": [1.0, 1.0, 1.0, 1.0], "metallicFactor": 0.0, "roughnessFactor": 1.0}}],
        "buffers": [{"byteLength": b.offset}],
        "bufferViews": b.views,
        "accessors": b.accessors,
    }
    if skins:
        doc["skins"] = skins
    if animations:
        doc["animations"] = animations
    return pack_glb(doc, b.binary())


def write_ldprt_glb(path, model, name: str | None = None) -> Path:
    """Write the LDPRT .glb atomically; returns the path."""
    path = Path(path)
    data = ldprt_glb_bytes(model, name or path.stem)
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)
    return path
