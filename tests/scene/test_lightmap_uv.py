"""Light-map UVs: glTF TEXCOORD_1 is read, xatlas layouts do not overlap and have the asked texel density,
WebP textures load through percent-encoded URIs, and texel bakes use the light-map layout."""

import json
import struct

import numpy as np
import pytest

from prtkit.bake import bake
from prtkit.errors import PrtkitError
from prtkit.io.meshes import load_mesh_file, uv_area
from prtkit.scene import Scene, load_scene, object_from_arrays
from prtkit.scene.lightmap_uv import lightmap_uvs, surface_area
from prtkit.scene.shapes import box_mesh, plane_mesh


def _glb(path, positions, faces, attrs):
    """A one-primitive GLB with POSITION, indices and float VEC2 attributes (name -> (V, 2) array)."""
    blobs, views, accessors = [], [], []

    def add(arr, kind, ctype, target):
        data = np.ascontiguousarray(arr).tobytes()
        views.append({"buffer": 0, "byteOffset": sum(len(b) for b in blobs), "byteLength": len(data),
                      "target": target})
        blobs.append(data + b"\0" * (-len(data) % 4))
        acc = {"bufferView": len(views) - 1, "componentType": ctype, "count": len(arr), "type": kind}
        if kind == "VEC3":
            acc["min"] = arr.min(axis=0).tolist()
            acc["max"] = arr.max(axis=0).tolist()
        accessors.append(acc)
        return len(accessors) - 1

    prim = {"attributes": {"POSITION": add(positions.astype(np.float32), "VEC3", 5126, 34962)},
            "indices": add(faces.astype(np.uint32).ravel(), "SCALAR", 5125, 34963), "material": 0}
    for name, a in attrs.items():
        prim["attributes"][name] = add(a.astype(np.float32), "VEC2", 5126, 34962)
    binary = b"".join(blobs)
    tree = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
            "meshes": [{"primitives": [prim]}], "materials": [{"pbrMetallicRoughness": {}}],
            "buffers": [{"byteLength": len(binary)}], "bufferViews": views, "accessors": accessors}
    js = json.dumps(tree).encode()
    js += b" " * (-len(js) % 4)
    path.write_bytes(struct.pack("<4sII", b"glTF", 2, 28 + len(js) + len(binary)) + struct.pack("<I4s", len(js), b"JSON")
                     + js + struct.pack("<I4s", len(binary), b"BIN\0") + binary)


def _quad():
    pos = np.array([[0, 0, 0], [1, 0, 0], [1, 0, -1], [0, 0, -1]], float)
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    return pos, faces


def test_texcoord_1_is_read_with_the_v_flip(tmp_path):
    pos, faces = _quad()
    uv0 = np.array([[0, 1], [1, 1], [1, 0], [0, 0]], float)
    uv1 = np.array([[0.1, 0.2], [0.4, 0.2], [0.4, 0.5], [0.1, 0.5]], float)   # glTF: origin top left
    _glb(tmp_path / "q.glb", pos, faces, {"TEXCOORD_0": uv0, "TEXCOORD_1": uv1})
    (part,) = load_mesh_file(tmp_path / "q.glb")
    np.testing.assert_allclose(part.lightmap_uvs, np.c_[uv1[:, 0], 1 - uv1[:, 1]], atol=1e-7)
    np.testing.assert_allclose(part.uvs, np.c_[uv0[:, 0], 1 - uv0[:, 1]], atol=1e-7)
    obj = load_scene(tmp_path / "q.glb").objects[0]
    assert obj.lightmap_uvs is not None and obj.describe()["has_lightmap_uvs"]


def test_placeholder_texcoord_1_is_ignored_with_a_note(tmp_path):
    pos, faces = _quad()
    _glb(tmp_path / "q.glb", pos, faces, {"TEXCOORD_1": np.tile([0.0, 1.0], (4, 1))})  # as mannequiny.glb
    (part,) = load_mesh_file(tmp_path / "q.glb")
    assert part.lightmap_uvs is None
    assert any("TEXCOORD_1 has zero UV area" in n for n in part.notes)


def test_webp_texture_through_a_percent_encoded_uri(tmp_path):
    from PIL import Image

    (tmp_path / "tex").mkdir()
    Image.new("RGB", (8, 8), (255, 0, 0)).save(tmp_path / "tex" / "red.webp", lossless=True)
    pos, faces = _quad()
    _glb(tmp_path / "q.glb", pos, faces, {"TEXCOORD_0": np.array([[0, 1], [1, 1], [1, 0], [0, 0]], float)})
    data = (tmp_path / "q.glb").read_bytes()
    n = struct.unpack_from("<I", data, 12)[0]
    tree = json.loads(data[20:20 + n])
    binary = data[28 + n:]
    tree["buffers"] = [{"byteLength": len(binary), "uri": "q.bin"}]
    tree["images"] = [{"uri": "tex%2Fred.webp"}]   # as truck_town's town_model.gltf
    tree["textures"] = [{"extensions": {"EXT_texture_webp": {"source": 0}}}]
    tree["extensionsUsed"] = ["EXT_texture_webp"]
    tree["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    (tmp_path / "q.bin").write_bytes(binary)
    (tmp_path / "q.gltf").write_text(json.dumps(tree))
    (part,) = load_mesh_file(tmp_path / "q.gltf")
    assert part.texture is not None
    np.testing.assert_allclose(part.texture.reshape(-1, 3).mean(axis=0), [1, 0, 0], atol=1e-6)


def _texel_owners(uv, faces, res):
    """How many faces contain each texel centre (brute force barycentric test)."""
    w, h = res
    cx, cy = np.meshgrid((np.arange(w) + 0.5) / w, 1 - (np.arange(h) + 0.5) / h)
    p = np.c_[cx.ravel(), cy.ravel()]
    count = np.zeros(len(p), int)
    for a, b, c in uv[faces]:
        lo, hi = np.minimum(np.minimum(a, b), c), np.maximum(np.maximum(a, b), c)
        sel = np.flatnonzero(np.all((p >= lo) & (p <= hi), axis=1))
        d = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
        q = p[sel]
        l1 = ((q[:, 0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (q[:, 1] - a[1])) / d
        l2 = ((b[0] - a[0]) * (q[:, 1] - a[1]) - (q[:, 0] - a[0]) * (b[1] - a[1])) / d
        inside = (l1 > 1e-9) & (l2 > 1e-9) & (1 - l1 - l2 > 1e-9)
        count[sel[inside]] += 1
    return count


@pytest.mark.parametrize("atlas", ["scene", "object"])
def test_xatlas_layout_has_no_overlap_and_the_density(atlas):
    v, f, _ = box_mesh((2.0, 1.0, 3.0), inward=True)
    pv, pf, _ = plane_mesh((1.0, 1.0), (4, 4))
    scene = Scene([object_from_arrays("room", v, f, albedo=0.5), object_from_arrays("rug", pv + [0, -0.49, 0], pf,
                                                                                    albedo=0.3)])
    density = 12.0
    out, layout = lightmap_uvs(scene, density, padding=2, atlas=atlas)
    w, h = layout.resolution
    uv = np.concatenate([o.lightmap_uvs for o in out.objects])
    faces = np.concatenate([o.faces + k for o, k in zip(out.objects, [0, out.objects[0].n_vertices])])
    assert uv.min() >= 0 and uv.max() <= 1
    assert _texel_owners(uv, faces, (w, h)).max() == 1          # charts never share a texel centre
    # texel density: UV area in texels over world area is density^2 (xatlas scales each chart to it)
    for o in out.objects:
        ratio = np.sqrt(uv_area(o.lightmap_uvs, o.faces) * w * h / surface_area(o))
        assert ratio == pytest.approx(density, rel=0.1)
    # positions survived the vertex split at seams: same surface
    assert sum(surface_area(o) for o in out.objects) == pytest.approx(sum(surface_area(o) for o in scene.objects))
    if atlas == "object":
        (x0, y0, w0, h0), (x1, y1, w1, h1) = layout.rects.values()
        assert x0 + w0 <= x1 or x1 + w1 <= x0 or y0 + h0 <= y1 or y1 + h1 <= y0


def test_bad_lightmap_options():
    v, f, _ = box_mesh()
    scene = Scene([object_from_arrays("box", v, f)])
    with pytest.raises(PrtkitError, match="texel density"):
        lightmap_uvs(scene, -1)
    with pytest.raises(PrtkitError, match="larger than 8192"):
        lightmap_uvs(scene, 1e5)
    with pytest.raises(PrtkitError, match="atlas must be"):
        lightmap_uvs(scene, 4, atlas="mesh")


def test_texel_density_bake_covers_the_surface():
    """An open plane under unshadowed light: every inner texel gets the exact (1/pi) A_l Y_lm(n) transfer, and
    the number of inner texels is the plane's area times density^2 (within the packing's rounding)."""
    pv, pf, _ = plane_mesh((2.0, 1.0), (3, 2))
    scene = Scene([object_from_arrays("floor", pv, pf, albedo=1.0)])
    prt = bake(scene, order=2, rays=16, mode="unshadowed", texel_density=16, progress=False)
    assert prt.sample_kind == "texels" and tuple(prt.texel_resolution) == tuple(prt.metadata["lightmap"]["resolution"])
    n_inner = prt.metadata["n_inner_texels"]
    assert n_inner == pytest.approx(2.0 * 16 ** 2, rel=0.1)
    # normal +y: (1/pi) A_l Y_lm(n) with A_0 = pi, A_1 = 2 pi / 3 (Ramamoorthi-Hanrahan 2001); prtkit's basis
    # (D3DX, docs/conventions.md) has Y_1-1 = -sqrt(3 / 4pi) y
    expected = [0.5 / np.sqrt(np.pi), -2 / 3 * np.sqrt(3 / (4 * np.pi)), 0.0, 0.0]
    t = prt.transfer[:n_inner, 0]
    np.testing.assert_allclose(t, np.broadcast_to(expected, t.shape), atol=1e-5)
