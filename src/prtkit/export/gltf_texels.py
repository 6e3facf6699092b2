"""glTF 2.0 binary (.glb) of a compressed *texel* bake: the mesh with TEXCOORD_1 and the CPCA transfer as
textures that line up with it (docs/exports.md, "Texel bakes").

    POSITION, NORMAL        float32 VEC3
    TEXCOORD_1              float32 VEC2, the light-map layout (glTF convention: (0, 0) is the image's top left)
    TEXCOORD_0              the same accessor (glTF asks for TEXCOORD_0 first; a bake keeps no texture UVs)
    material                baseColorTexture = the baked albedo (sRGB PNG), read through TEXCOORD_1

and in the primitive's PRTKIT_cpca_transfer extension (the vertex export's fields, plus "texels"):

    "texels": {"width": W, "height": H, "texCoord": 1,
               "clusterTexture": t,       RGBA8 PNG: cluster id k = R + 256 G
               "weightTextures": [t...],  RGBA16 PNG, weights 4a..4a+3 in R, G, B, A
               "weightRange": [[lo_j, hi_j] per weight j]:  w_j = lo_j + (hi_j - lo_j) q / 65535
               "filter": "nearest"}

Image row r / column c is texel (c, r) of the bake; texels no sample covers hold their nearest baked texel's
values (as prtkit.render does), so a fetch anywhere near a chart reads valid data. Cluster ids must not be
filtered: sample all textures with NEAREST and blend the decoded *exit radiance* of the four texels around the
lookup point (manual bilinear), exactly as the CPU renderer does. The exit radiance of one texel is the vertex
export's formula with its k and w.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError

__all__ = ["texel_images", "texel_glb_document"]

_NEAREST, _CLAMP = 9728, 33071


def _png(a: np.ndarray) -> bytes:
    import imagecodecs

    return imagecodecs.png_encode(np.ascontiguousarray(a))


def texel_images(prtc) -> dict:
    """The texture arrays of a texel bake: cluster ids (H, W, 4) uint8, weights A x (H, W, 4) uint16 with their
    ranges (N, 2) float64, and the albedo (H, W, 4) uint8 sRGB.

    Returns
    -------
    dict with "cluster" (H, W, 4) uint8, "weights" list of (H, W, 4) uint16, "range" (N, 2) float64,
    "albedo" (H, W, 4) uint8, "index" (H, W) int64 (the sample each texel holds).
    """
    from ..render.renderer import texel_index_map

    W, H = int(prtc.texel_resolution[0]), int(prtc.texel_resolution[1])
    index, _ = texel_index_map(prtc.texel_coords, (W, H))
    ids = np.asarray(prtc.cluster_ids).astype(np.int64)[index]
    if ids.max() >= 1 << 16:
        raise PrtkitError(f"texel glTF export stores cluster ids in 16 bits; {ids.max() + 1} clusters is too many")
    cluster = np.zeros((H, W, 4), np.uint8)
    cluster[..., 0] = ids & 255
    cluster[..., 1] = ids >> 8
    cluster[..., 3] = 255
    w = np.asarray(prtc.decoded_weights(), np.float64)
    N = w.shape[1]
    lo, hi = w.min(axis=0), w.max(axis=0)
    span = np.where(hi > lo, hi - lo, 1.0)
    q = np.rint((w - lo) / span * 65535.0).clip(0, 65535).astype(np.uint16)[index]  # (H, W, N)
    A = max(1, -(-N // 4))
    planes = []
    for a in range(A):
        p = np.zeros((H, W, 4), np.uint16)
        p[..., :min(4, N - 4 * a)] = q[..., 4 * a:4 * a + 4]
        planes.append(p)
    lin = np.clip(np.asarray(prtc.albedo, np.float64), 0, 1)
    srgb = np.where(lin <= 0.0031308, 12.92 * lin, 1.055 * lin ** (1 / 2.4) - 0.055)  # IEC 61966-2-1 OETF
    albedo = np.full((H, W, 4), 255, np.uint8)
    albedo[..., :3] = np.rint(srgb * 255).astype(np.uint8)[index]
    return {"cluster": cluster, "weights": planes, "range": np.stack([lo, hi], axis=1), "albedo": albedo,
            "index": index}


def texel_glb_document(prtc, builder, name: str, ext: dict, unit_normals) -> dict:
    """The glTF document of a texel bake (arrays go into `builder`, gltf._Builder); `ext` is the vertex
    export's extension block, to which "texels" is added."""
    from .gltf import _ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER, _FLOAT, _UNSIGNED_INT, EXTENSION

    if prtc.mesh_uvs is None or prtc.texel_resolution is None or prtc.texel_coords is None:
        raise PrtkitError(f"{name}: a texel bake needs mesh_uvs, texel_resolution and texel_coords to export")
    img = texel_images(prtc)
    b = builder
    v = np.asarray(prtc.mesh_vertices, dtype=np.float32)
    uv = np.asarray(prtc.mesh_uvs, dtype=np.float64)
    uv1 = np.stack([uv[:, 0], 1.0 - uv[:, 1]], axis=-1).astype(np.float32)  # glTF: v = 0 at the top row
    import trimesh

    normals = trimesh.Trimesh(prtc.mesh_vertices, prtc.mesh_faces, process=False).vertex_normals
    attributes = {"POSITION": b.add(v, _FLOAT, _ARRAY_BUFFER, minmax=True),
                  "NORMAL": b.add(unit_normals(normals), _FLOAT, _ARRAY_BUFFER),
                  "TEXCOORD_0": None, "TEXCOORD_1": b.add(uv1, _FLOAT, _ARRAY_BUFFER)}
    # glTF wants TEXCOORD_n continuous from 0; the bake keeps no texture UVs, so TEXCOORD_0 shares the layout's
    attributes["TEXCOORD_0"] = attributes["TEXCOORD_1"]
    indices = b.add(np.asarray(prtc.mesh_faces, dtype=np.uint32).reshape(-1), _UNSIGNED_INT,
                    _ELEMENT_ARRAY_BUFFER)
    images = []

    def image(a: np.ndarray) -> int:
        images.append({"bufferView": b.view(_png(a)), "mimeType": "image/png"})
        return len(images) - 1

    textures = [{"source": image(img["albedo"]), "sampler": 0}, {"source": image(img["cluster"]), "sampler": 0}]
    for p in img["weights"]:
        textures.append({"source": image(p), "sampler": 0})
    W, H = int(prtc.texel_resolution[0]), int(prtc.texel_resolution[1])
    ext = dict(ext, weights="texture16", texels={"width": W, "height": H, "texCoord": 1, "clusterTexture": 1,
                            "weightTextures": list(range(2, len(textures))),
                            "weightRange": img["range"].tolist(), "filter": "nearest",
                            "decode": "k = R + 256 G of clusterTexture; w_j = lo_j + (hi_j - lo_j) q_j / 65535"})
    return {
        "asset": {"version": "2.0", "generator": "prtkit export"},
        "extensionsUsed": [EXTENSION],
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "name": name}],
        "meshes": [{"name": name, "primitives": [{"attributes": attributes, "indices": indices, "material": 0,
                                                 "mode": 4, "extensions": {EXTENSION: ext}}]}],
        "materials": [{"name": f"{name} albedo", "pbrMetallicRoughness": {
            "baseColorTexture": {"index": 0, "texCoord": 1}, "metallicFactor": 0.0, "roughnessFactor": 1.0}}],
        "samplers": [{"magFilter": _NEAREST, "minFilter": _NEAREST, "wrapS": _CLAMP, "wrapT": _CLAMP}],
        "images": images, "textures": textures,
    }
