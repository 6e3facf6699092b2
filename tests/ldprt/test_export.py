"""LDPRT glTF export (Khronos validator, attributes read back) and the GLSL/HLSL shaders (glslangValidator)."""

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from prtkit.cli.main import main
from prtkit.export.gltf import accessor_array, read_glb
from prtkit.ldprt.fit import FitSettings, fit_ldprt
from prtkit.ldprt.gltfskin import load_skinned_mesh
from prtkit.ldprt.model import save_ldprt
from prtkit.ldprt.skinning import bake_skinned

REPO = Path(__file__).resolve().parents[2]
SHADERS = REPO / "src" / "prtkit" / "export" / "shaders"
CI = os.environ.get("CI", "").lower() == "true"


def need(ok: bool, reason: str):
    if not ok:
        if CI:
            pytest.fail(f"{reason} (required under CI=true)")
        pytest.skip(reason)


@pytest.fixture(scope="module")
def fox_glb(data_dir, tmp_path_factory):
    mesh = load_skinned_mesh(data_dir / "scenes" / "Fox.glb")
    model = fit_ldprt(bake_skinned(mesh, order=6, rays=32, mode="shadowed"), FitSettings(lobes=2))
    model.skin = mesh.skin
    d = tmp_path_factory.mktemp("ldprt_glb")
    save_ldprt(d / "fox.ldprt", model)
    out = d / "fox.glb"
    assert main(["ldprt", "export", str(d / "fox.ldprt"), "-o", str(out)]) == 0
    return model, out


def test_attributes_skin_and_animations_round_trip(fox_glb):
    model, path = fox_glb
    doc, binary = read_glb(path)
    attr = doc["meshes"][0]["primitives"][0]["attributes"]
    a0 = accessor_array(doc, binary, attr["_LDPRT_AXIS1"])
    assert np.allclose(a0, model.axes[:, 1].astype(np.float32) / np.linalg.norm(
        model.axes[:, 1].astype(np.float32), axis=1, keepdims=True), atol=1e-6)
    z = np.concatenate([accessor_array(doc, binary, attr[f"_LDPRT_ZH0_C0_{j}"]) for j in range(2)], axis=1)
    assert np.array_equal(z[:, :6], model.zh[:, 0, 0].astype(np.float32)) and not z[:, 6:].any()
    assert [a["name"] for a in doc["animations"]] == ["Survey", "Walk", "Run"]
    assert len(doc["skins"][0]["joints"]) == 24 and "JOINTS_0" in attr and "WEIGHTS_0" in attr


def test_glb_passes_khronos_validator(fox_glb):
    _, path = fox_glb
    script = REPO / "tests" / "viewer" / "validate_gltf.mjs"
    have = shutil.which("node") is not None and (REPO / "viewer" / "node_modules" / "gltf-validator").is_dir()
    need(have, "node or viewer/node_modules/gltf-validator missing (make browser-deps)")
    r = subprocess.run(["node", str(script), str(path)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    issues = report["issues"]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"]
    # infos: no normal texture uses TANGENT (the lobes do), and the skeleton's root node is empty
    assert {m["code"] for m in issues["messages"]} <= {"UNUSED_MESH_TANGENT", "NODE_EMPTY"}
    assert report["info"]["animationCount"] == 3


@pytest.mark.parametrize("table", [0, 1, 2])
def test_shaders_compile(table, tmp_path):
    exe = shutil.which("glslangValidator")
    need(exe is not None, "glslangValidator not installed (apt-get install glslang-tools)")
    for lobes, channels, linear in ((1, 1, 0), (4, 3, 1), (2, 3, 0), (3, 1, 1)):
        d = [f"-DLDPRT_TABLE={table}", f"-DLDPRT_LOBES={lobes}", "-DLDPRT_ORDER=6", f"-DLDPRT_CHANNELS={channels}",
             f"-DLDPRT_LINEAR={linear}"]
        r = subprocess.run([exe, "-l", "-S", "vert", *d, str(SHADERS / "ldprt.vert.glsl")], capture_output=True,
                           text=True)
        assert r.returncode == 0, r.stdout + r.stderr
        r = subprocess.run([exe, "-V", "-D", "-e", "main", "-S", "vert", *d, str(SHADERS / "ldprt.hlsl"), "-o",
                            str(tmp_path / "x.spv")], capture_output=True, text=True)
        assert r.returncode == 0, r.stdout + r.stderr
    r = subprocess.run([exe, str(SHADERS / "ldprt.frag.glsl")], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
