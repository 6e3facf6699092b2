"""glTF export of texel bakes: TEXCOORD_1 and the compressed transfer as textures that line up with it."""

from __future__ import annotations

import json

import numpy as np


def _decoded(path):
    """(doc, binary, prim, ext, images as arrays) of an exported texel .glb."""
    import imagecodecs

    from prtkit.export import EXTENSION, read_glb

    doc, binary = read_glb(path)
    prim = doc["meshes"][0]["primitives"][0]
    ext = prim["extensions"][EXTENSION]
    imgs = []
    for im in doc["images"]:
        v = doc["bufferViews"][im["bufferView"]]
        imgs.append(imagecodecs.png_decode(binary[v["byteOffset"]:v["byteOffset"] + v["byteLength"]]))
    return doc, binary, prim, ext, imgs


def test_texel_glb_textures_line_up_and_shade_like_compress(spot_texels, tmp_path):
    """Decoding the textures at each baked texel (nearest fetch, k = R + 256 G, w = lo + (hi - lo) q / 65535)
    gives the compression area's own exit radiance (prtkit.compress.exit_radiance) at that texel's sample, to
    the 16-bit quantisation of the weights; TEXCOORD_1 is the bake's layout in glTF's top-left convention."""
    from prtkit.compress import exit_radiance
    from prtkit.export import accessor_array, shade_vertices, write_glb

    prt, prtc = spot_texels
    path = write_glb(tmp_path / "spot.glb", prtc)
    doc, binary, prim, ext, imgs = _decoded(path)
    tex = ext["texels"]
    W, H = prtc.texel_resolution
    assert (tex["width"], tex["height"], tex["texCoord"]) == (W, H, 1)
    uv1 = accessor_array(doc, binary, prim["attributes"]["TEXCOORD_1"])
    np.testing.assert_allclose(uv1, np.c_[prtc.mesh_uvs[:, 0], 1 - prtc.mesh_uvs[:, 1]], atol=1e-7)
    assert doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] == {"index": 0, "texCoord": 1}
    cluster = imgs[doc["textures"][tex["clusterTexture"]]["source"]].astype(np.int64)
    planes = [imgs[doc["textures"][t]["source"]].astype(np.float64) for t in tex["weightTextures"]]
    c, r = prtc.texel_coords[:, 0], prtc.texel_coords[:, 1]
    ids = cluster[r, c, 0] + 256 * cluster[r, c, 1]
    np.testing.assert_array_equal(ids, prtc.cluster_ids)
    q = np.concatenate(planes, axis=-1)[r, c, :ext["vectors"]]
    rng = np.asarray(tex["weightRange"])
    w = rng[:, 0] + (rng[:, 1] - rng[:, 0]) * q / 65535.0
    np.testing.assert_allclose(w, prtc.decoded_weights(), atol=(rng[:, 1] - rng[:, 0]).max() / 65535 * 0.51)
    K, N = ext["clusters"], ext["vectors"]
    table = accessor_array(doc, binary, ext["table"]).reshape(K, 1 + N, ext["channels"], 9)
    light = np.random.default_rng(3).normal(size=(9, 3))
    got = shade_vertices(ids, w, table, light)
    ref = exit_radiance(prtc, light)
    np.testing.assert_allclose(got, ref, atol=2e-4 * np.abs(ref).max())
    # the albedo texture holds the baked albedo (sRGB, 8 bits) at the baked texels
    alb = imgs[doc["textures"][0]["source"]][r, c, :3] / 255.0
    lin = np.clip(prtc.albedo, 0, 1)
    srgb = np.where(lin <= 0.0031308, 12.92 * lin, 1.055 * lin ** (1 / 2.4) - 0.055)
    np.testing.assert_allclose(alb, srgb, atol=0.5 / 255 + 1e-6)


def test_texel_glb_passes_khronos_validator(node_script, spot_texels, tmp_path):
    from prtkit.export import write_glb

    path = write_glb(tmp_path / "spot.glb", spot_texels[1])
    r = node_script("validate_gltf.mjs", path)
    assert r.returncode == 0, r.stderr
    issues = json.loads(r.stdout)["issues"]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"]
    assert {m["code"] for m in issues["messages"]} <= {"UNSUPPORTED_EXTENSION", "UNUSED_OBJECT"}
