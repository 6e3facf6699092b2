"""glTF export and engine lighting files against independent references.

The exported GLSL/HLSL shaders are compiled and run (WebGL2) in tests/export/test_shaders.py."""

from __future__ import annotations

import json
import struct

import numpy as np
import pytest


def test_glb_round_trip_shades_like_compress(bunny, tmp_path):
    """The .glb holds the compressed transfer: its attributes and cluster table, read back and summed on the CPU
    (prtkit.export.shade_vertices, the documented sum; the shader itself is run in tests/export/test_shaders.py),
    give prtkit.compress.exit_radiance, for float32 and int16 weights."""
    from prtkit.compress import compress, exit_radiance
    from prtkit.export import EXTENSION, accessor_array, read_glb, shade_vertices, write_glb
    from prtkit.io.prtcfile import INT16_SCALE

    _, prt, _ = bunny
    rng = np.random.default_rng(2)
    light = rng.normal(size=(9, 3))
    for weights in ("float32", "int16"):
        prtc = compress(prt, clusters=8, vectors=5, weights=weights, show_progress=False)
        path = write_glb(tmp_path / f"b_{weights}.glb", prtc)
        doc, binary = read_glb(path)
        prim = doc["meshes"][0]["primitives"][0]
        ext = prim["extensions"][EXTENSION]
        assert doc["asset"]["version"] == "2.0" and EXTENSION in doc["extensionsUsed"]
        assert ext["clusters"] == 8 and ext["vectors"] == 5 and ext["weights"] == weights
        pos = accessor_array(doc, binary, prim["attributes"]["POSITION"])
        np.testing.assert_array_equal(pos, prt.mesh_vertices)
        faces = accessor_array(doc, binary, prim["indices"]).reshape(-1, 3)
        np.testing.assert_array_equal(faces, prt.mesh_faces)
        ids = accessor_array(doc, binary, prim["attributes"]["_PRT_CLUSTER"])
        w = np.concatenate([accessor_array(doc, binary, prim["attributes"][f"_PRT_WEIGHTS{a}"])
                            for a in range(ext["weightAttributes"])], axis=1).astype(np.float64)
        if weights == "int16":
            assert doc["accessors"][prim["attributes"]["_PRT_WEIGHTS0"]]["normalized"] is True
            w = np.maximum(w / INT16_SCALE, -1.0)          # glTF normalised SHORT decoding
        table = accessor_array(doc, binary, ext["table"]).reshape(8, 6, 3, 9)
        got = shade_vertices(ids, w, table, light)
        ref = exit_radiance(prtc, light)
        np.testing.assert_allclose(got, ref, rtol=1e-5, atol=1e-5 * np.abs(ref).max())


def test_glb_passes_khronos_validator(node_script, bunny, tmp_path):
    """The Khronos glTF validator (npm gltf-validator) finds no error and no warning."""
    from prtkit.compress import compress
    from prtkit.export import write_glb

    _, prt, prtc = bunny
    cases = {"int16": prtc, "float32": compress(prt, clusters=8, vectors=6, weights="float32", show_progress=False)}
    for name, c in cases.items():
        path = write_glb(tmp_path / f"{name}.glb", c, extras={"prtkit": {"test": name}})
        r = node_script("validate_gltf.mjs", path)
        assert r.returncode == 0, r.stderr
        report = json.loads(r.stdout)
        issues = report["issues"]
        assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"]
        # the infos are only the validator not knowing prtkit's extension (and so its table accessor)
        assert {m["code"] for m in issues["messages"]} <= {"UNSUPPORTED_EXTENSION", "UNUSED_OBJECT"}
        assert report["info"]["totalVertexCount"] == len(prt.mesh_vertices)


def test_glb_refuses_bad_input(bunny, tmp_path):
    from dataclasses import replace

    from prtkit.errors import PrtkitError
    from prtkit.export import read_glb, write_glb

    _, _, prtc = bunny
    with pytest.raises(PrtkitError, match="vertex bake"):
        write_glb(tmp_path / "x.glb", replace(prtc, sample_kind="points"))
    with pytest.raises(PrtkitError, match="no mesh"):
        write_glb(tmp_path / "y.glb", replace(prtc, mesh_vertices=None))
    assert not (tmp_path / "x.glb").exists() and list(tmp_path.iterdir()) == []
    (tmp_path / "z.glb").write_bytes(b"not a glb at all")
    with pytest.raises(PrtkitError, match="not a binary glTF"):
        read_glb(tmp_path / "z.glb")
    header = struct.unpack_from("<4sII", (tmp_path / "z.glb").read_bytes().ljust(12, b"\0"))
    assert header[0] != b"glTF"


def test_lighting_files_hold_the_converters_output(tmp_path):
    """Each engine file holds exactly what prtkit.sh.conventions computes, in the engine's layout."""
    from prtkit.sh import conventions as conv
    from prtkit.export import write_filament_sh, write_gltf_ibl, write_threejs_probe, write_unity_sh

    rng = np.random.default_rng(4)
    L = rng.normal(size=(16, 3))            # order 4: the files keep the first 9 (L2) coefficients
    L9 = L[:9]
    three = json.loads(write_threejs_probe(tmp_path / "probe.json", L).read_text())
    assert three["object"]["type"] == "LightProbe"
    np.testing.assert_allclose(np.array(three["object"]["sh"]).reshape(9, 3),
                               np.asarray(conv.to_threejs_sh3(L9)).reshape(9, 3))
    ibl = json.loads(write_gltf_ibl(tmp_path / "ibl.json", L).read_text())
    light = ibl["extensions"]["EXT_lights_image_based"]["lights"][0]
    np.testing.assert_allclose(np.array(light["irradianceCoefficients"]),
                               np.asarray(conv.to_gltf_irradiance_coefficients(L9)).reshape(9, 3))
    unity = json.loads(write_unity_sh(tmp_path / "unity.json", L).read_text())
    u = np.asarray(conv.to_unity_sh_l2(L9))
    np.testing.assert_allclose(np.array(unity["coefficients"]), u.T if u.shape == (9, 3) else u.reshape(3, 9))
    lines = write_filament_sh(tmp_path / "sh.txt", L).read_text().splitlines()
    got = np.array([[float(x) for x in ln.split(")")[0].strip("(").split(",")] for ln in lines])
    np.testing.assert_allclose(got, np.asarray(conv.to_filament_irradiance(L9)).reshape(9, 3), rtol=1e-8)
