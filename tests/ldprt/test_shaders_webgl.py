"""The exported LDPRT GLSL, run unmodified in WebGL2 (headless Chromium on SwiftShader): per vertex of a posed,
skinned model, its exit radiance equals the CPU's `prtkit.ldprt.evaluate.radiance` of the same pose (full
evaluation, the 64x32 lat-long table and the bordered 16x16 cube), for mono and RGB models, with and without explicit linears.
The tables' bands 0-1 are closed-form in the shader as on the CPU; bands 2.. are looked up either by the texture
unit (LDPRT_FILTER 1: LINEAR-filtered float texture) or by four texelFetch and mixes (LDPRT_FILTER 0, the fallback).

The shader runs on the .glb's own attributes; the per-vertex coefficient texture is packed from the .glb's
`_LDPRT_*` attributes by the layout the shader documents, the band texture from `latlong_tables`. The vertex
shader's `vRadiance` is read back by transform feedback (tests/export/run_webgl.mjs).
"""

from __future__ import annotations

import base64
import json
from pathlib import Path

import numpy as np
import pytest

from prtkit.export.gltf import accessor_array, read_glb
from prtkit.export.gltf_ldprt import write_ldprt_glb
from prtkit.ldprt.evaluate import cube_tables, latlong_tables, radiance
from prtkit.ldprt.fit import FitSettings, fit_ldprt
from prtkit.ldprt.skinning import posed_frames, procedural_bend

from .conftest import random_transfer, sphere_prt

REPO = Path(__file__).resolve().parents[2]
SHADERS = REPO / "src" / "prtkit" / "export" / "shaders"
COEF_WIDTH = 4096
ORDER = 6
# case: (lobes, channels, explicit linears, LDPRT_TABLE, LDPRT_FILTER)
# LDPRT_TABLE: 0 full, 1 lat-long 64x32, 2 cube 16x16 with borders; LDPRT_FILTER: 1 texture unit, 0 texelFetch
CASES = {"rgb-3-full": (3, 3, False, 0, 0), "rgb-2-linear-table": (2, 3, True, 1, 0),
         "mono-2-linear-full": (2, 1, True, 0, 0), "mono-1-table": (1, 1, False, 1, 0), "rgb-3-cube": (3, 3, False, 2, 0),
         "mono-2-linear-cube": (2, 1, True, 2, 0), "rgb-3-table-filtered": (3, 3, False, 1, 1),
         "rgb-3-cube-filtered": (3, 3, False, 2, 1), "mono-2-linear-table-filtered": (2, 1, True, 1, 1)}
METHOD = {0: "full", 1: "latlong", 2: "cube"}


def b64(a: np.ndarray) -> str:
    return base64.b64encode(np.ascontiguousarray(a).tobytes()).decode()


def transfer(n):
    from prtkit.sh import clamped_cosine_zh, zh_to_sh

    t = zh_to_sh(clamped_cosine_zh(ORDER), n)[:, None, :] / np.pi
    return t * np.array([1.0, 0.8, 0.6])[None, :, None] + 0.05 * random_transfer(len(n), 3, ORDER, seed=3, decay=0.6)


@pytest.fixture(scope="module")
def posed_models(tmp_path_factory):
    """{(lobes, channels, linear): (model, glb path)} on a sphere rigged by the procedural two-joint bend."""
    prt = sphere_prt(transfer, order=ORDER, subdivisions=2)
    skin = procedural_bend(prt.mesh_vertices, prt.mesh_faces, 60.0).skin
    out = {}
    d = tmp_path_factory.mktemp("ldprt_webgl")
    for lobes, c, lin, _, _ in set(CASES.values()):
        if (lobes, c, lin) in out:
            continue
        p = prt if c == 3 else prt.__class__(**{**prt.__dict__, "transfer": prt.transfer[:, :1]})
        model = fit_ldprt(p, FitSettings(lobes=lobes, explicit_linear=lin, regularise=True))
        model.skin = skin
        path = d / f"m{lobes}{c}{int(lin)}.glb"
        write_ldprt_glb(path, model)
        out[(lobes, c, lin)] = (model, path)
    return out


def run_glsl(run_node, glb: Path, light: np.ndarray, joints: np.ndarray, table: int, tmp_path,
             filtered: int = 0, bands=None) -> np.ndarray:
    """(n, 3) vRadiance of ldprt.vert.glsl on the .glb's attributes with joint matrices (J, 4, 4); `filtered`:
    LDPRT_FILTER (the band texture LINEAR-filtered, the lat-long repeating in S); `bands` replaces the tables."""
    doc, binary = read_glb(glb)
    attr = doc["meshes"][0]["primitives"][0]["attributes"]
    ext = doc["asset"]["extras"]["prtkit_ldprt"]
    N, c, order, lin = ext["lobes"], ext["channels"], ext["order"], ext["explicitLinear"]
    arrays = {name: accessor_array(doc, binary, i) for name, i in attr.items()}
    # The coefficient texture, in the order the shader's header gives (written here from that text, not by
    # prtkit.export.gltf_ldprt.coefficient_texels, so that the two are checked against each other).
    nj = -(-order // 4)
    per_vertex = [arrays[f"_LDPRT_ZH{k}_C{ch}_{j}"] for k in range(N) for ch in range(c) for j in range(nj)]
    per_vertex += [arrays[f"_LDPRT_LINEAR_C{ch}"] for ch in range(c)] if lin else []
    texels = np.stack(per_vertex, axis=1).reshape(-1, 4).astype(np.float32)
    from prtkit.export.gltf_ldprt import coefficient_texels

    assert np.array_equal(texels, coefficient_texels(arrays, N, c, order))
    rows = -(-len(texels) // COEF_WIDTH)
    texels = np.concatenate([texels, np.zeros((rows * COEF_WIDTH - len(texels), 4), np.float32)])
    if bands is None:
        bands = cube_tables(light, order) if table == 2 else latlong_tables(light, order)
    if table == 2:   # (6, 18, 18, order, 3) -> rows (6 l + f) 18 + j, 18 columns (the shader's header)
        bands = bands.transpose(3, 0, 1, 2, 4).reshape(6 * 18 * order, 18, 3)
    else:
        bands = bands.transpose(2, 0, 1, 3).reshape(32 * order, 64, 3)
    names = {"POSITION": "position", "NORMAL": "normal", "TANGENT": "tangent", "COLOR_0": "color",
             "JOINTS_0": "joints", "WEIGHTS_0": "weights", **{f"_LDPRT_AXIS{k}": f"ldprtAxis{k}" for k in range(N)}}
    attributes = {}
    for gl_name, name in names.items():
        a = arrays[gl_name]
        integer = gl_name == "JOINTS_0"
        attributes[name] = {"b64": b64(a.astype(np.uint16 if integer else np.float32)), "size": a.shape[1],
                            "type": "UNSIGNED_SHORT" if integer else "FLOAT", "normalized": False,
                            "integer": integer}
    first, rest = (SHADERS / "ldprt.vert.glsl").read_text().split("\n", 1)
    defines = (f"#define LDPRT_ORDER {order}\n#define LDPRT_LOBES {N}\n#define LDPRT_CHANNELS {c}\n"
               f"#define LDPRT_LINEAR {int(lin)}\n#define LDPRT_TABLE {table}\n#define LDPRT_FILTER {int(filtered)}\n")
    n = len(arrays["POSITION"])
    spec = {"vert": f"{first}\n{defines}{rest}", "frag": (SHADERS / "ldprt.frag.glsl").read_text(), "n": n,
            "width": 64, "attributes": attributes, "feedbackOnly": True,
            "textures": {"uBands": {"b64": b64(np.ascontiguousarray(bands, np.float32)), "width": bands.shape[1],
                                    "height": bands.shape[0], "format": "RGB",
                                    "filter": "LINEAR" if filtered else "NEAREST",
                                    "wrapS": "REPEAT" if filtered and table == 1 else "CLAMP"},
                         "uCoef": {"b64": b64(texels), "width": COEF_WIDTH, "height": rows}},
            "uniforms": {"uAlbedoApart": 0.0 if ext["albedoApplied"] else 1.0,
                         "uL": {"fn": "uniform3fv", "value": light[:order * order].ravel().tolist()},
                         "uViewProj": {"fn": "uniformMatrix4fv", "value": np.eye(4).ravel().tolist()},
                         "uJoints": {"fn": "uniformMatrix4fv",
                                     "value": joints.transpose(0, 2, 1).ravel().tolist()}}}   # column-major
    spec_path, out_path = tmp_path / "spec.json", tmp_path / "out.json"
    spec_path.write_text(json.dumps(spec))
    r = run_node(REPO / "tests" / "export" / "run_webgl.mjs", spec_path, out_path)
    assert out_path.exists(), f"run_webgl.mjs failed (exit {r.returncode}): {r.stderr[-3000:]}"
    out = json.loads(out_path.read_text())
    assert "error" not in out, out["error"]
    return np.frombuffer(base64.b64decode(out["feedback"]), np.float32).reshape(n, 3).astype(np.float64)


@pytest.mark.parametrize("case", list(CASES))
def test_glsl_matches_cpu_radiance_of_the_pose(case, posed_models, run_node, tmp_path):
    lobes, c, lin, table, filtered = CASES[case]
    model, glb = posed_models[(lobes, c, lin)]
    skin = model.skin
    # The rig's rest pose is its bind pose (sum_j w_j M_j = I), so the shader's B is the CPU's B_pose B_rest^-1.
    assert np.allclose(skin.vertex_matrices(None), np.eye(4), atol=1e-6)
    joints = skin.joint_matrices("bend", 0.7)
    light = np.random.default_rng(4).normal(size=(ORDER * ORDER, 3)) * 0.3 + [[1.5, 1.2, 1.0]] * np.eye(
        ORDER * ORDER)[:, :1]
    got = run_glsl(run_node, glb, light, joints, table, tmp_path, filtered)
    frames, _ = posed_frames(model, "bend", 0.7)
    ref = radiance(model, light, frames, METHOD[table]).astype(np.float64)
    scale = np.abs(ref).max()
    assert scale > 0.5
    # float32 throughout on the GPU (frames, SH recurrence, sums of 3 x 6 products): 2e-5 of the largest value;
    # the table's texel coordinates (acos, atan in float32, times 31 and 64) move a lookup by ~1e-5 texel, and
    # the table's slope makes that up to 1e-4 (measured 2.5e-5). The texture unit's filter (LDPRT_FILTER 1) weighs
    # the taps with its own precision: SwiftShader's is float; a GPU's 8-bit fractional weights would move a lookup
    # by up to 1/512 texel (docs/ldprt.md, "Speed in the viewer"), so the same 1e-4 bound holds only for the former.
    tol = (1e-4 if table else 2e-5) * scale
    err = np.abs(got - ref).max()
    assert err < tol, (case, err / scale)
    # The comparison can fail: the rest pose, or channel 0 for all three channels, is far off.
    rest = radiance(model, light, None, METHOD[table])
    assert np.abs(rest - ref).max() > 20 * tol
    if c == 3:
        mono = radiance(model.__class__(**{**model.__dict__, "zh": model.zh[:, :, :1],
                                           "linear": None if model.linear is None else model.linear[:, :1]}),
                        light, frames, "full")
        assert np.abs(mono - ref).max() > 20 * tol


@pytest.mark.parametrize("table,filtered", [(1, 0), (2, 1)])
def test_glsl_tables_take_bands_0_1_in_closed_form(table, filtered, posed_models, run_node, tmp_path):
    """The table paths evaluate bands 0 and 1 exactly (f_0 = L_00, f_1(d) = -L_1-1 y + L_10 z - L_11 x) and never
    read them from the tables: with those bands of the tables overwritten by 1e3 the shader still matches the CPU,
    and with bands 2.. zeroed it matches the CPU's sum over bands 0-1 alone."""
    model, glb = posed_models[(3, 3, False)]
    joints = model.skin.joint_matrices("bend", 0.7)
    light = np.random.default_rng(5).normal(size=(ORDER * ORDER, 3)) * 0.3
    light[0] += 1.5
    method = METHOD[table]
    tab = cube_tables(light, ORDER) if table == 2 else latlong_tables(light, ORDER)
    frames, _ = posed_frames(model, "bend", 0.7)
    ref = radiance(model, light, frames, method).astype(np.float64)
    scale = np.abs(ref).max()
    poisoned = tab.copy()
    poisoned[..., :2, :] = 1e3
    got = run_glsl(run_node, glb, light, joints, table, tmp_path, filtered, bands=poisoned)
    assert np.abs(got - ref).max() < 1e-4 * scale
    # bands 2.. emptied: what is left is bands 0-1 of full evaluation (exact), far from the whole sum
    low = light.copy()
    low[4:] = 0.0
    ref01 = radiance(model, low, frames, "full").astype(np.float64)
    got01 = run_glsl(run_node, glb, light, joints, table, tmp_path, filtered, bands=np.where(
        np.arange(ORDER)[:, None] >= 2, 0.0, poisoned).astype(np.float32))
    assert np.abs(got01 - ref01).max() < 2e-5 * scale
    assert np.abs(ref01 - ref).max() > 50 * 1e-4 * scale
