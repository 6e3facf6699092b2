"""`prtkit export` of matrix bakes (.prtmc): glossy .glb, static web site and the glossy GLSL/HLSL shaders.

References: prtkit.render.glossy (the CPU renderer's shading) for the glb's documented sums, the Khronos glTF
validator for the file, glslang for the shaders.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

SCENE = """
[[objects]]
shape = "sphere"
subdivisions = 2
albedo = [0.5, 0.4, 0.3]
brdf = { kind = "phong", exponent = 8, specular = 0.5, fresnel = true }
translate = [0, 1.0, 0]

[[objects]]
shape = "plane"
size = [4.0, 4.0]
albedo = 0.5
"""


def cli(*args):
    from prtkit.cli.main import main

    assert main([str(a) for a in args]) == 0, args


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    """`prtkit bake --transfer matrix`, `compress`, `export --gltf --web --shaders`, as a user runs them."""
    d = tmp_path_factory.mktemp("glossy_export")
    (d / "s.toml").write_text(SCENE)
    cli("bake", d / "s.toml", "--transfer", "matrix", "--order", "3", "--order-out", "6", "--rays", "256",
        "--mode", "shadowed", "-q", "-o", d / "s.prtm")
    cli("compress", d / "s.prtm", "-o", d / "s.prtmc", "-k", "8", "-n", "6")
    cli("export", d / "s.prtmc", "--gltf", d / "s.glb", "--web", d / "site", "--shaders", d / "shaders")
    return d


def test_glossy_glb_shades_like_the_renderer(exported):
    """The glb's attributes, table and lobes, summed as the shaders do (prtkit.export.shade_glossy_vertices),
    give prtkit.render.glossy's exit radiance toward an eye, for the exported light."""
    from prtkit.compress.matrices import load_prtmc
    from prtkit.export import GLOSSY_EXTENSION, accessor_array, read_glb, shade_glossy_vertices
    from prtkit.render.glossy import glossy_exit_radiance

    comp = load_prtmc(exported / "s.prtmc")
    doc, binary = read_glb(exported / "s.glb")
    prim = doc["meshes"][0]["primitives"][0]
    ext = prim["extensions"][GLOSSY_EXTENSION]
    assert GLOSSY_EXTENSION in doc["extensionsUsed"] and ext["orderIn"] == 3 and ext["orderOut"] == 6
    at = {k: accessor_array(doc, binary, i) for k, i in prim["attributes"].items()}
    K, N, c = ext["clusters"], ext["vectors"], ext["channels"]
    table = accessor_array(doc, binary, ext["table"]).reshape(K, 1 + N, c, 36, 9)
    w = np.concatenate([at[f"_PRT_WEIGHTS{a}"] for a in range(ext["weightAttributes"])], axis=1)
    light = np.asarray(doc["asset"]["extras"]["prtkit"]["lighting"]["sh"])
    assert len(ext["lobes"]) == 2 and ext["lobes"][0]["fresnelF0"] == 0.5 and not any(ext["lobes"][1]["zh"])
    for eye in ([0.0, 2.0, 5.0], [4.0, 3.0, -2.0]):
        got = shade_glossy_vertices(at["POSITION"], at["NORMAL"], at["COLOR_0"], at["_PRT_CLUSTER"],
                                    at["_PRT_LOBE"], w, table, light, eye, ext["diffuseZH"], ext["lobes"])
        ref = glossy_exit_radiance(comp, light, eye)
        np.testing.assert_allclose(got, ref, rtol=1e-4, atol=1e-4 * np.abs(ref).max())
    # the view matters on the glossy sphere (so the check above can fail)
    a = glossy_exit_radiance(comp, light, [0.0, 2.0, 5.0])
    b = glossy_exit_radiance(comp, light, [4.0, 3.0, -2.0])
    sphere = at["_PRT_LOBE"] == 0
    assert np.abs(a[sphere] - b[sphere]).mean() > 0.02 * np.abs(a[sphere]).mean()


def test_glossy_glb_passes_khronos_validator(node_script, exported):
    r = node_script("validate_gltf.mjs", exported / "s.glb")
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    issues = report["issues"]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"]
    assert {m["code"] for m in issues["messages"]} <= {"UNSUPPORTED_EXTENSION", "UNUSED_OBJECT"}


@pytest.fixture
def node_script(run_node):
    return lambda name, *args: run_node(Path(__file__).resolve().parents[1] / "viewer" / name, *args)


def test_glossy_web_site_and_shaders(exported):
    from prtkit.export import SHADER_DIR

    manifest = json.loads((exported / "site" / "data" / "manifest.json").read_text())
    assert (exported / "site" / "index.html").is_file() and manifest["defaultSet"] == "glossy"
    names = sorted(p.name for p in (exported / "shaders").iterdir())
    assert names == ["prt_cpca.frag.glsl", "prt_glossy.hlsl", "prt_glossy.vert.glsl"]
    for n in names:
        assert (exported / "shaders" / n).read_bytes() == (SHADER_DIR / n).read_bytes()


@pytest.mark.parametrize("n, order_out", [(4, 6), (8, 6), (16, 10)])
def test_glossy_shaders_compile(glslang, exported, n, order_out, tmp_path):
    """GLSL ES 3.00 (compiled and linked with the shared fragment shader) and HLSL (both entry points, to
    SPIR-V) for weight counts 4..16 and n_out up to the viewer's limit; a broken copy is rejected."""
    folder = exported / "shaders"
    defs = [f"-DN={n}", f"-DORDER_OUT={order_out}"]
    vert, frag = tmp_path / "g.vert", tmp_path / "g.frag"
    vert.write_text((folder / "prt_glossy.vert.glsl").read_text())
    frag.write_text((folder / "prt_cpca.frag.glsl").read_text())
    r = subprocess.run([glslang, "-l", *defs, str(vert), str(frag)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stdout + r.stderr
    for entry, stage in (("PRTGlossyVertexShader", "vert"), ("PRTGlossyPixelShader", "frag")):
        out = tmp_path / f"{entry}.spv"
        r = subprocess.run([glslang, "-D", "-V", "-e", entry, "-S", stage, *defs, "-o", str(out),
                            str(folder / "prt_glossy.hlsl")], capture_output=True, text=True, timeout=60)
        assert r.returncode == 0, r.stdout + r.stderr
        assert out.read_bytes()[:4] == b"\x03\x02\x23\x07"
    bad = tmp_path / "bad.vert"
    bad.write_text((folder / "prt_glossy.vert.glsl").read_text().replace("shEval(R, YR);", "shEval(Rx, YR);"))
    assert subprocess.run([glslang, "-S", "vert", str(bad)], capture_output=True).returncode != 0


def test_export_of_a_points_matrix_bake_is_refused_in_one_line(tmp_path, capsys):
    from prtkit.cli.main import main
    from prtkit.compress.matrices import compress_matrices, save_prtmc
    from prtkit.io.matrixfile import MatrixData

    rng = np.random.default_rng(1)
    m = MatrixData(order=2, order_out=3, sample_kind="points", positions=rng.normal(size=(20, 3)),
                   normals=rng.normal(size=(20, 3)), albedo=np.full((20, 3), 0.5), albedo_applied=False,
                   transfer=rng.normal(size=(20, 1, 9, 4)).astype(np.float32))
    src = save_prtmc(tmp_path / "p.prtmc", compress_matrices(m, clusters=2, vectors=2))
    capsys.readouterr()
    assert main(["export", str(src), "--gltf", str(tmp_path / "p.glb")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no mesh" in err[0] and not (tmp_path / "p.glb").exists()
    assert main(["export", str(src), "--web", str(tmp_path / "site")]) == 2
    assert "vertices" in capsys.readouterr().err and not (tmp_path / "site").exists()


def test_exported_glossy_glsl_runs_to_the_renderers_radiance(exported, run_node, tmp_path):
    """The exported GLSL, run unmodified but for its documented defines in WebGL2 (headless Chromium,
    SwiftShader) on the .glb's attributes, with the constants of prtkit.export.matrix_constants: its per-vertex
    vRadiance (transform feedback) is prtkit.render.glossy's exit radiance toward the eye, to float32 rounding."""
    import base64

    from prtkit.compress.matrices import load_prtmc
    from prtkit.export import GLOSSY_EXTENSION, accessor_array, matrix_constants, read_glb
    from prtkit.render.glossy import glossy_exit_radiance

    doc, binary = read_glb(exported / "s.glb")
    prim = doc["meshes"][0]["primitives"][0]
    ext = prim["extensions"][GLOSSY_EXTENSION]
    K, N, c, no = ext["clusters"], ext["vectors"], ext["channels"], ext["orderOut"]
    table = accessor_array(doc, binary, ext["table"]).reshape(K, 1 + N, c, no * no, ext["orderIn"] ** 2)
    light = np.asarray(doc["asset"]["extras"]["prtkit"]["lighting"]["sh"])
    const = matrix_constants(table, light)                                     # (K, 1 + N, no^2, 3)
    texels = np.zeros((K * (1 + N) * no * no, 4), np.float32)
    texels[:, :3] = const.reshape(-1, 3)
    rows = -(-len(texels) // 4096)
    texels = np.concatenate([texels, np.zeros((rows * 4096 - len(texels), 4), np.float32)])

    def enc(a):
        return base64.b64encode(np.ascontiguousarray(a, np.float32).tobytes()).decode()

    names = ["POSITION", "NORMAL", "COLOR_0", "_PRT_CLUSTER", "_PRT_LOBE",
             *[f"_PRT_WEIGHTS{a}" for a in range(ext["weightAttributes"])]]
    attributes = {}
    for name in names:
        a = accessor_array(doc, binary, prim["attributes"][name])
        attributes[name] = {"b64": enc(a), "type": "FLOAT", "size": 1 if a.ndim == 1 else a.shape[1],
                            "normalized": False}
    lobe_zh = np.zeros((8, no))
    lobe_zh[:len(ext["lobes"])] = [lb["zh"] for lb in ext["lobes"]]
    f0 = np.zeros(8)
    f0[:len(ext["lobes"])] = [lb["fresnelF0"] for lb in ext["lobes"]]
    eye = [0.7, 2.5, 4.0]
    src = (exported / "shaders" / "prt_glossy.vert.glsl").read_text()
    first, rest = src.split("\n", 1)
    vert = f"{first}\n#define ORDER_OUT {no}\n#define N {N}\n{rest}"
    identity = np.eye(4).reshape(-1).tolist()
    spec = {"vert": vert, "frag": (exported / "shaders" / "prt_cpca.frag.glsl").read_text(),
            "n": len(accessor_array(doc, binary, prim["attributes"]["POSITION"])), "width": 64,
            "attributes": attributes, "constants": {"b64": enc(texels), "width": 4096, "height": rows},
            "uniforms": {"modelMatrix": {"fn": "uniformMatrix4fv", "value": identity},
                         "viewProjectionMatrix": {"fn": "uniformMatrix4fv", "value": identity},
                         "uEye": {"fn": "uniform3fv", "value": eye},
                         "uDiffuseZH": {"fn": "uniform1fv", "value": ext["diffuseZH"]},
                         "uLobeZH": {"fn": "uniform1fv", "value": lobe_zh.reshape(-1).tolist()},
                         "uLobeF0": {"fn": "uniform1fv", "value": f0.tolist()}},
            "feedbackOnly": True}
    (tmp_path / "spec.json").write_text(json.dumps(spec))
    r = run_node(Path(__file__).resolve().parent / "run_webgl.mjs", tmp_path / "spec.json", tmp_path / "out.json")
    out = json.loads((tmp_path / "out.json").read_text())
    assert r.returncode == 0 and "error" not in out, (r.stderr[-2000:], out.get("error"))
    got = np.frombuffer(base64.b64decode(out["feedback"]), np.float32).reshape(-1, 3).astype(np.float64)
    ref = glossy_exit_radiance(load_prtmc(exported / "s.prtmc"), light, eye).astype(np.float64)
    err = np.abs(got - ref).max() / np.abs(ref).max()
    print(f"exported glossy GLSL vs prtkit.render.glossy: max abs. difference {err:.2e} of the largest radiance")
    assert err < 1e-4
    # the comparison can fail: the radiance toward another eye is far off
    lam = glossy_exit_radiance(load_prtmc(exported / "s.prtmc"), light, [-4.0, 1.0, -1.0])
    assert np.abs(lam - ref).max() / np.abs(ref).max() > 100 * 1e-4
