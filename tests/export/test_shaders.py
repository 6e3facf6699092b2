"""The decoding shaders that `prtkit export --shaders` writes: they compile (glslang, GLSL ES and HLSL), and the
GLSL one, run in WebGL2 (headless Chromium on SwiftShader) on a real bake's `.glb`, gives the exit radiance of
`prtkit.compress.exit_radiance` to float32 rounding.

The shader is run unmodified except for its documented `#define NW` (4 x the number of `_PRT_WEIGHTS`
attributes), with the .glb's own vertex attributes bound as its layout says (int16 weights as normalised
shorts). Its output is read back twice: the vertex shader's `vRadiance` by transform feedback, and the fragment
shader's colour, one point per vertex, from an RGBA32F target with readPixels.
"""

from __future__ import annotations

import base64
import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

HERE = Path(__file__).resolve().parent
EPS32 = float(np.finfo(np.float32).eps)
TEX_WIDTH = 4096                      # the GLSL's row width of the constants texture
# (weights, vectors, clusters, --albedo-apart): one weight attribute (NW 4) and two (NW 8).
CASES = {"float32-nw4": ("float32", 3, 16, False), "int16-nw8": ("int16", 6, 8, True)}


def cli(*args):
    from prtkit.cli.main import main

    assert main([str(a) for a in args]) == 0, args


@pytest.fixture(scope="module")
def exported(data_dir, tmp_path_factory):
    """{case: (glb path, prtc path, shader folder)}: `prtkit bake` of the real bunny (order 3, one bounce),
    `prtkit compress`, then `prtkit export --gltf --shaders`, as a user runs them."""
    out = {}
    for case, (weights, vectors, clusters, apart) in CASES.items():
        d = tmp_path_factory.mktemp(case)
        cli("bake", data_dir / "meshes" / "bunny.ply", "-o", d / "b.prt", "--order", 3, "--rays", 64,
            "--mode", "interreflected", "--bounces", 1, "-q", *(["--albedo-apart"] if apart else []))
        cli("compress", d / "b.prt", "-o", d / "b.prtc", "-k", clusters, "-n", vectors, "--weights", weights)
        cli("export", d / "b.prtc", "--gltf", d / "b.glb", "--shaders", d / "shaders")
        out[case] = (d / "b.glb", d / "b.prtc", d / "shaders")
    return out


def glslang_compile(exe, path: Path, *args) -> subprocess.CompletedProcess:
    return subprocess.run([exe, *args, str(path)], capture_output=True, text=True, timeout=60)


def test_exported_shaders_are_the_shipped_ones(exported):
    from prtkit.export import SHADER_DIR

    _, _, folder = exported["float32-nw4"]
    names = sorted(p.name for p in folder.iterdir())
    assert names == sorted(p.name for p in SHADER_DIR.iterdir() if p.is_file())
    assert names == ["ldprt.frag.glsl", "ldprt.hlsl", "ldprt.vert.glsl",          # LDPRT's (tests/ldprt)
                     "prt_cpca.frag.glsl", "prt_cpca.hlsl", "prt_cpca.vert.glsl"]
    for n in names:
        assert (folder / n).read_bytes() == (SHADER_DIR / n).read_bytes()


@pytest.mark.parametrize("nw", [4, 8])
def test_exported_glsl_compiles_and_links(glslang, exported, nw, tmp_path):
    """GLSL ES 3.00 vertex and fragment shader, each NW the .glb can ask for, compiled and linked by glslang."""
    _, _, folder = exported["float32-nw4"]
    vert, frag = folder / "prt_cpca.vert.glsl", folder / "prt_cpca.frag.glsl"
    for path, stage in ((vert, "vert"), (frag, "frag")):
        r = glslang_compile(glslang, path, "-S", stage, "-l", f"-DNW={nw}")
        assert r.returncode == 0, r.stdout + r.stderr
    # Linked together: the vertex shader's outputs feed the fragment shader's inputs.
    lv, lf = tmp_path / "prt.vert", tmp_path / "prt.frag"
    shutil.copyfile(vert, lv)
    shutil.copyfile(frag, lf)
    r = subprocess.run([glslang, "-l", f"-DNW={nw}", str(lv), str(lf)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stdout + r.stderr


@pytest.mark.parametrize("nw", [4, 8])
@pytest.mark.parametrize("entry, stage", [("PRTVertexShader", "vert"), ("PRTPixelShader", "frag")])
def test_exported_hlsl_compiles(glslang, exported, nw, entry, stage, tmp_path):
    """HLSL (glslang's HLSL front end, to SPIR-V) for both entry points and each NW."""
    _, _, folder = exported["float32-nw4"]
    r = glslang_compile(glslang, folder / "prt_cpca.hlsl", "-D", "-V", "-e", entry, "-S", stage, f"-DNW={nw}",
                        "-o", str(tmp_path / f"{entry}.spv"))
    assert r.returncode == 0, r.stdout + r.stderr
    assert (tmp_path / f"{entry}.spv").read_bytes()[:4] == b"\x03\x02\x23\x07"      # SPIR-V magic, little endian


def test_glslang_rejects_a_broken_shader(glslang, exported, tmp_path):
    """The compile checks can fail: one undeclared name in each exported shader is an error."""
    _, _, folder = exported["float32-nw4"]
    glsl = (folder / "prt_cpca.vert.glsl").read_text().replace("fetchTexel(base).rgb", "fetchTexel(bse).rgb")
    hlsl = (folder / "prt_cpca.hlsl").read_text().replace("ClusterConstants[base].rgb", "ClusterConstants[bse].rgb")
    (tmp_path / "bad.vert").write_text(glsl)
    (tmp_path / "bad.hlsl").write_text(hlsl)
    assert glslang_compile(glslang, tmp_path / "bad.vert", "-S", "vert").returncode != 0
    assert glslang_compile(glslang, tmp_path / "bad.hlsl", "-D", "-V", "-e", "PRTVertexShader", "-S", "vert",
                           "-o", str(tmp_path / "bad.spv")).returncode != 0


def with_nw(source: str, nw: int) -> str:
    """The shader with `#define NW nw` after its #version line (the documented way to set NW)."""
    first, rest = source.split("\n", 1)
    assert first.startswith("#version")
    return f"{first}\n#define NW {nw}\n{rest}"


def b64(a: np.ndarray) -> str:
    return base64.b64encode(np.ascontiguousarray(a).tobytes()).decode()


def run_in_webgl(run_node, glb: Path, shaders: Path, light, tmp_path):
    """(feedback (n, 3), rendered (n, 4), constants (K, 1 + N, 3), weights (n, NW), ids (n,), albedo factor (n, 3)):
    the exported GLSL run in WebGL2 on the .glb's attributes."""
    from prtkit.export import EXTENSION, accessor_array, cluster_constants, read_glb

    doc, binary = read_glb(glb)
    prim = doc["meshes"][0]["primitives"][0]
    ext = prim["extensions"][EXTENSION]
    K, N, A = ext["clusters"], ext["vectors"], ext["weightAttributes"]
    NW = 4 * A
    table = accessor_array(doc, binary, ext["table"]).reshape(K, 1 + N, ext["channels"], ext["order"] ** 2)
    # The CPU side (docs/shaders.md): per cluster k, texel k (1 + NW) + j holds B_kj . L (j = 0: M_k . L),
    # zero for j > N.
    const = cluster_constants(table, light)                                      # (K, 1 + N, 3) float64
    texels = np.zeros((K, 1 + NW, 4), np.float32)
    texels[:, :1 + N, :3] = const
    texels = texels.reshape(-1, 4)
    height = -(-len(texels) // TEX_WIDTH)
    texels = np.concatenate([texels, np.zeros((height * TEX_WIDTH - len(texels), 4), np.float32)])

    attributes = {}
    for name in ("POSITION", "COLOR_0", "_PRT_CLUSTER", *[f"_PRT_WEIGHTS{a}" for a in range(A)]):
        acc = doc["accessors"][prim["attributes"][name]]
        data = accessor_array(doc, binary, prim["attributes"][name])
        attributes[name] = {"b64": b64(data), "type": {5126: "FLOAT", 5122: "SHORT"}[acc["componentType"]],
                            "size": 1 if data.ndim == 1 else data.shape[1], "normalized": bool(acc.get("normalized"))}
    n = doc["accessors"][prim["attributes"]["POSITION"]]["count"]
    albedo_mul = 0.0 if ext["albedoApplied"] else 1.0
    spec = {"vert": with_nw((shaders / "prt_cpca.vert.glsl").read_text(), NW),
            "frag": (shaders / "prt_cpca.frag.glsl").read_text(), "n": n, "width": 64, "attributes": attributes,
            "constants": {"b64": b64(texels), "width": TEX_WIDTH, "height": height},
            "uniforms": {"uAlbedoMul": albedo_mul}}
    spec_path, out_path = tmp_path / "spec.json", tmp_path / "out.json"
    spec_path.write_text(json.dumps(spec))
    r = run_node(HERE / "run_webgl.mjs", spec_path, out_path)
    assert out_path.exists(), f"run_webgl.mjs failed (exit {r.returncode}): {r.stderr[-3000:]}"
    out = json.loads(out_path.read_text())
    assert "error" not in out, out["error"]
    feedback = np.frombuffer(base64.b64decode(out["feedback"]), np.float32).reshape(n, 3)
    pixels = np.frombuffer(base64.b64decode(out["pixels"]), np.float32).reshape(out["height"], out["width"], 4)
    rendered = pixels.reshape(-1, 4)[:n]                   # row 0 at the bottom = vertices 0..W-1, as placed
    assert np.all(pixels.reshape(-1, 4)[n:] == 0), "points landed outside their pixels"
    ids = accessor_array(doc, binary, prim["attributes"]["_PRT_CLUSTER"]).astype(np.int64)
    w = np.concatenate([accessor_array(doc, binary, prim["attributes"][f"_PRT_WEIGHTS{a}"]) for a in range(A)],
                       axis=1).astype(np.float64)
    if ext["weights"] == "int16":
        w = np.maximum(w / 32767.0, -1.0)             # GL's normalised SHORT decoding
    albedo = accessor_array(doc, binary, prim["attributes"]["COLOR_0"]).astype(np.float64)
    return feedback, rendered, const, w, ids, albedo if albedo_mul else np.ones_like(albedo)


@pytest.mark.parametrize("case", list(CASES))
def test_exported_glsl_decodes_to_compress_exit_radiance(case, exported, run_node, tmp_path):
    """Per vertex, the shader's radiance equals prtkit.compress.exit_radiance of the .prtc that was exported,
    within a float32 rounding bound, in the vertex stage (transform feedback) and after the fragment stage."""
    from prtkit.compress import exit_radiance
    from prtkit.io.prtcfile import load_prtc

    glb, prtc_path, shaders = exported[case]
    light = np.random.default_rng(5).normal(size=(9, 3)) + [[2.0, 1.8, 1.5]] + np.zeros((9, 1))
    feedback, rendered, const, w, ids, albedo = run_in_webgl(run_node, glb, shaders, light, tmp_path)
    ref = exit_radiance(load_prtc(prtc_path), light).astype(np.float64)
    assert np.abs(ref).max() > 0.1
    # Rounding bound: both sides sum 1 + N float32 products (constants and decoded weights rounded to float32
    # too), so each is within about (N + 3) eps sum|terms| of the exact sum: 2 (N + 3) eps sum|terms| for the
    # two. Measured: at most 0.13 of this bound (2.4e-7 and 3.6e-7 absolute, radiance up to 1.9).
    N = const.shape[1] - 1
    terms = (np.abs(const[ids, 0]) + np.einsum("pj,pjc->pc", np.abs(w[:, :N]), np.abs(const[ids, 1:]))) * albedo
    tol = 2 * (N + 3) * EPS32 * terms + 1e-30
    for got, stage in ((feedback, "vertex"), (rendered[:, :3], "fragment")):
        err = np.abs(got - ref)
        assert np.all(err <= tol), (stage, float((err / tol).max()), float(err.max()))
    assert np.all(rendered[:, 3] == 1.0)
    # The comparison can fail: the mean alone (weights dropped) or the clusters shifted by one is far off.
    means_only = const[ids, 0] * albedo
    shifted = (const[(ids + 1) % len(const), 0]
               + np.einsum("pj,pjc->pc", w[:, :N], const[(ids + 1) % len(const), 1:])) * albedo
    for wrong in (means_only, shifted):
        assert np.abs(wrong - ref).max() > 100 * tol.max()
