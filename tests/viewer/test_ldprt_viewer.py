"""`prtkit view X.ldprt` in headless Chromium (software WebGL2): the skinned Fox (tests/data/scenes/Fox.glb,
24 joints) baked, fitted with 3 lobes and played from its glTF by three-prt's LDPRTExtension.

The reference is prtkit's CPU path, independent of the page: `prtkit.render.ldprt.ldprt_frame` (what
`prtkit render X.ldprt --animation A --time T` draws: skinning in NumPy, shading by `prtkit.ldprt.evaluate`, ray
casting). The page poses the mesh with three.js's AnimationMixer and SkinnedMesh and shades it in the vertex
shader, so a posed frame matching the CPU's at two times of the animation means skinning and lobes run on the GPU.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
W, H = 320, 240
ANIM = "Walk"


def test_three_prt_chunk_is_the_exported_glsl():
    """js/three-prt/src/ldprtChunks.ts is what tools/gen_ldprt_chunks.py writes from ldprt.vert.glsl."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("gen_ldprt_chunks", REPO / "tools" / "gen_ldprt_chunks.py")
    gen = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gen)
    glsl = gen.GLSL.read_text()
    assert gen.TS.read_text() == gen.typescript(glsl), "run tools/gen_ldprt_chunks.py"
    body = gen.chunk(glsl)
    assert "vec3 ldprtRadiance(" in body and "void shEval(" in body and "LDPRT_TABLE == 2" in body
    assert "void main" not in body                     # the chunk is the formula, not a shader's glue


@pytest.fixture(scope="module")
def fox(data_dir):
    """An LDPRTData of Fox.glb: shadowed bake in the rest pose, order 6, 3 regularised lobes, with its skin."""
    from prtkit.ldprt.fit import FitSettings, fit_ldprt
    from prtkit.ldprt.gltfskin import load_skinned_mesh
    from prtkit.ldprt.skinning import bake_skinned

    mesh = load_skinned_mesh(data_dir / "scenes" / "Fox.glb")
    model = fit_ldprt(bake_skinned(mesh, order=6, rays=64, mode="shadowed"),
                      FitSettings(lobes=3, regularise=True))
    model.skin = mesh.skin
    return model


@pytest.fixture(scope="module")
def fox_payload(fox, data_dir):
    from prtkit.viewer.payload_ldprt import build_ldprt_payload
    from prtkit.viewer.probes import probe_from_file

    # unwindowed: the 'auto' window without a transfer keeps only bands 0-1 of this probe, which the table paths
    # evaluate in closed form, so the tables would not be tested
    probe = probe_from_file(data_dir / "probes" / "uffizi_latlong_256x128.hdr", 6, "uffizi", "uffizi", window="none")
    assert np.abs(np.asarray(probe["sh"])[4:]).max() > 0.05 * np.abs(probe["sh"][0]).max()
    return build_ldprt_payload(fox, name="fox.ldprt", probes=[probe])


@pytest.fixture(scope="module")
def fox_url(fox_payload):
    import threading

    from prtkit.viewer import make_server

    srv = make_server(fox_payload)
    threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.1}, daemon=True).start()
    yield f"http://127.0.0.1:{srv.server_address[1]}/"
    srv.shutdown()
    srv.server_close()


def test_payload_holds_the_glb_and_table_bases(fox, fox_payload):
    from prtkit.ldprt.evaluate import basis_tables

    m = fox_payload.manifest
    assert m["format"] == "prtkit.view.ldprt" and m["lobes"] == 3 and m["order"] == 6
    assert [a["name"] for a in m["animations"]] == ["Survey", "Walk", "Run"]
    assert fox_payload.blobs["model.glb"][:4] == b"glTF"
    lat = np.frombuffer(fox_payload.blobs[m["tables"]["latlong"]["url"]], np.float32).reshape(32 * 64, 36)
    assert np.allclose(lat, basis_tables(6, "latlong", (32, 64)), atol=1e-6)
    assert m["tables"]["cube"]["shape"] == [6 * 18 * 18, 36]


def test_payload_rejects_orders_the_page_cannot_shade(fox):
    from dataclasses import replace

    from prtkit.errors import PrtkitError
    from prtkit.viewer.payload_ldprt import build_ldprt_payload

    big = replace(fox, order=9, zh=np.zeros((fox.n_samples, 3, fox.n_channels, 9)))
    with pytest.raises(PrtkitError, match="order 8"):
        build_ldprt_payload(big, name="big.ldprt", probes=[{"id": "x", "label": "x", "sh": np.zeros((81, 3))}])


def _camera(fox):
    from prtkit.render.camera import orbit

    v = np.asarray(fox.mesh_vertices)
    return orbit(30.0, 15.0, bounds=np.stack([v.min(0), v.max(0)]), fov=35.0, width=W, height=H)


def _step(evaluation: str, t: float, cam, R=None, filt: str = "auto") -> dict:
    rot = "" if R is None else f"v.setLightRotation({json.dumps(np.asarray(R, float).ravel().tolist())});"
    return {"eval": f"""
const v = window.prtViewer.viewer;
v.bgMesh.visible = false;
v.setLightRotation([1, 0, 0, 0, 1, 0, 0, 0, 1]); {rot}
v.setEvaluation({json.dumps(evaluation)});
v.setFilter({json.dumps(filt)});
v.setAnimation({json.dumps(ANIM)});
v.setTime({t});
v.setCamera({cam.eye.tolist()}, {cam.target.tolist()}, {cam.up.tolist()}, {cam.fov});
return v.readLinear({W}, {H});"""}


def test_posed_frames_match_prtkit_render(fox, fox_url, fox_payload, drive, page_errors, decode_linear, cpu_ref):
    """Page vs `prtkit render --animation Walk --time T` (ldprt_frame): < 2% mean abs. difference over the
    fox's pixels, full and both tables, two times of the walk and a turned light; the frame changes with time."""
    from prtkit.render.ldprt import ldprt_frame

    cam = _camera(fox)
    L = np.asarray(fox_payload.manifest["probes"][0]["sh"])
    a = np.radians(70.0)
    R = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
    # the tables filtered by the texture unit ('auto' on SwiftShader, which has OES_texture_float_linear) and by the
    # texelFetch fallback ('manual')
    cases = [("full", 0.2, None, "auto"), ("latlong", 0.2, None, "auto"), ("cube", 0.2, None, "auto"),
             ("full", 0.5, None, "auto"), ("latlong", 0.5, R, "auto"), ("latlong", 0.2, None, "manual"),
             ("cube", 0.5, R, "manual")]
    steps = [_step(e, t, cam, rot, f) for e, t, rot, f in cases]
    steps.append({"eval": """
const v = window.prtViewer.viewer, out = {};
for (const f of ['manual', 'hardware', 'auto']) { v.setEvaluation('latlong'); v.setFilter(f); v.renderOnce();
  out[f] = [v.hardwareFilter, v.material.prt.tables.latlong.texture.magFilter, v.material.prt.tables.latlong.texture.wrapS]; }
out.floatLinear = !!v.stage.renderer.getContext().getExtension('OES_texture_float_linear');
out.info = document.getElementById('info').textContent;
return out;"""})
    # the table paths read bands 2.. from the tables: emptied tables (a zero light) leave only their closed-form
    # bands 0-1, and full evaluation does not change at all
    steps.append({"eval": """
const v = window.prtViewer.viewer, out = {};
const mean = (r) => { const a = new Float32Array(Uint8Array.from(atob(r.base64), c => c.charCodeAt(0)).buffer);
  let s = 0; for (let i = 0; i < a.length; i += 4) s += a[i] + a[i + 1] + a[i + 2]; return s; };
for (const e of ['full', 'latlong', 'cube']) {
  v.setEvaluation(e);
  const before = mean(v.readLinear(80, 60));
  v.material.prt.tables.latlong.fill(new Float64Array(108)); v.material.prt.tables.cube.fill(new Float64Array(108));
  out[e] = [before, mean(v.readLinear(80, 60))];
  v.setEvaluation('full'); v.lighting.refresh();
}
return out;"""})
    # play, pause and the light spin run on the page's own frame loop (requestAnimationFrame)
    steps.append({"eval": """
const v = window.prtViewer.viewer, wait = (ms) => new Promise((r) => setTimeout(r, ms));
v.setAnimation('Walk'); v.setTime(0.1); v.setLightRotation([1, 0, 0, 0, 1, 0, 0, 0, 1]);
v.play(true); v.spin(true);
await wait(1500);
v.play(false); v.spin(false);
const t1 = v.time, R = v.lightRot.slice();
await wait(400);
return {t1, t2: v.time, R, playLabel: document.getElementById('ldprtPlay').textContent};"""})
    steps.append({"eval": """
const v = window.prtViewer.viewer;
const g = v.mesh.geometry, a = Object.keys(g.attributes).sort();
return {skinned: !!v.mesh.isSkinnedMesh, attributes: a, bones: v.mesh.skeleton ? v.mesh.skeleton.bones.length : 0,
        info: document.getElementById('info').textContent};"""})
    out = drive({"url": fox_url, "width": 480, "height": 360, "steps": steps})
    assert page_errors(out) == []
    res = out["results"]
    meta, played, emptied, filters = res[-1], res[-2], res[-3], res[-4]
    # 'auto' takes the texture unit where the context filters float textures (LINEAR = 1006, NEAREST 1003, REPEAT
    # 1000, CLAMP 1001 in three.js); 'manual' and 'hardware' are what they say
    print("filters:", filters)
    assert filters["floatLinear"], "SwiftShader is expected to have OES_texture_float_linear"
    assert filters["manual"] == [False, 1003, 1001] and filters["hardware"] == [True, 1006, 1000]
    assert filters["auto"] == filters["hardware"]
    # the animation advanced while playing and stopped when paused; the light turned about +Y
    assert played["t1"] != 0.1 and played["t2"] == played["t1"] and played["playLabel"] == "play", played
    R = np.asarray(played["R"]).reshape(3, 3)
    assert np.allclose(R @ R.T, np.eye(3), atol=1e-9) and np.allclose(R[1], [0, 1, 0]) and R[0, 0] < 1 - 1e-6
    print("sum of the frame before / after emptying the tables:", emptied)
    assert emptied["full"][0] > 0 and abs(emptied["full"][1] - emptied["full"][0]) < 1e-6 * emptied["full"][0]
    for e in ("latlong", "cube"):
        assert abs(emptied[e][0] - emptied["full"][0]) < 0.02 * emptied["full"][0]
        # bands 0-1 stay (closed form), bands 2.. are gone: the two table paths agree on what is left
        assert 1e-3 * emptied[e][0] < abs(emptied[e][1] - emptied[e][0]) and emptied[e][1] > 0.1 * emptied[e][0], e
    assert abs(emptied["latlong"][1] - emptied["cube"][1]) < 1e-4 * emptied["latlong"][1]
    assert meta["skinned"] and meta["bones"] == 24
    assert "ldprtAxis2" in meta["attributes"] and not any(n.startswith("_ldprt_zh") for n in meta["attributes"])
    images = {}
    for (ev, t, rot, filt), r in zip(cases, res):
        rgb, alpha = decode_linear(r)
        images[(ev, t, rot is not None, filt)] = rgb
        # the page's evaluation against the CPU's same path (light turned: g(d) = f(R^T d))
        light = L if rot is None else _rotated(L, rot)
        ref, ref_alpha = ldprt_frame(fox, light, cam, ANIM, t, ev, spp=1)
        err, n_pix = cpu_ref.rel_mad(rgb, alpha, ref, ref_alpha)
        print(f"LDPRT page vs CPU, {ev} ({filt}), t={t}{', light turned' if rot is not None else ''}: "
              f"{100 * err:.3f}% over {n_pix} pixels")
        assert n_pix > 0.03 * W * H, (ev, t, n_pix)
        assert err < 0.02, (ev, t, err)
    # the pose changes the picture (the mask moves and the shading with it), so matching at both times can fail
    a, b = images[("full", 0.2, False, "auto")], images[("full", 0.5, False, "auto")]
    assert np.abs(a - b).mean() > 0.05 * np.abs(a).mean()


def _rotated(L, R):
    from prtkit.sh import rotate_sh

    return rotate_sh(np.asarray(L, float), np.asarray(R, float))


def test_view_cli_rejects_a_broken_ldprt(tmp_path, capsys):
    """`prtkit view X.ldprt` on a file that is not an .ldprt: one line naming it, exit 2, no server."""
    from prtkit.cli.main import main

    bad = tmp_path / "broken.ldprt"
    bad.write_bytes(b"not an npz container")
    assert main(["view", str(bad)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "broken.ldprt" in err[0]


def test_unskinned_model_in_the_rest_pose(drive, page_errors, decode_linear, cpu_ref, data_dir):
    """A model without a skin (a plain Mesh, no animations) shades as `prtkit render` draws it, explicit linears,
    mono, cube table."""
    import threading

    from prtkit.ldprt.fit import FitSettings, fit_ldprt
    from prtkit.render.ldprt import ldprt_frame
    from prtkit.scene.shapes import sphere_mesh
    from prtkit.sh import clamped_cosine_zh, zh_to_sh
    from prtkit.viewer import make_server
    from prtkit.viewer.payload_ldprt import build_ldprt_payload
    from prtkit.viewer.probes import probe_from_file

    from prtkit.io.prtfile import PRTData

    v, f, _ = sphere_mesh(1.0, 3)
    n = v / np.linalg.norm(v, axis=1, keepdims=True)
    # a transfer that darkens towards -x and -y (not a clamped cosine: the lobes must tilt off the normal)
    t = zh_to_sh(clamped_cosine_zh(4), n)[:, None, :] / np.pi * (0.6 + 0.4 * np.clip(n[:, :1] + n[:, 1:2], -1, 1))[:, :, None]
    prt = PRTData(transfer=t.astype(np.float32), order=4, sample_kind="vertices", positions=v.astype(np.float32),
                  normals=n.astype(np.float32), albedo=np.full((len(v), 3), 0.7, np.float32), albedo_applied=True,
                  mesh_vertices=v.astype(np.float32), mesh_faces=f.astype(np.int32), metadata={"mode": "synthetic"})
    model = fit_ldprt(prt, FitSettings(lobes=2, explicit_linear=True, regularise=True))
    probe = probe_from_file(data_dir / "probes" / "uffizi_latlong_256x128.hdr", 4, "uffizi", "uffizi")
    payload = build_ldprt_payload(model, name="sphere.ldprt", probes=[probe])
    assert payload.manifest["animations"] == [] and payload.manifest["explicitLinear"]
    srv = make_server(payload)
    threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.1}, daemon=True).start()
    from prtkit.render.camera import orbit

    cam = orbit(30.0, 20.0, bounds=np.array([[-1.0, -1, -1], [1, 1, 1]]), fov=35.0, width=160, height=120)
    js = f"""const v = window.prtViewer.viewer;
v.bgMesh.visible = false; v.setEvaluation('cube');
v.setCamera({cam.eye.tolist()}, {cam.target.tolist()}, {cam.up.tolist()}, {cam.fov});
return {{img: v.readLinear(160, 120), skinned: !!v.mesh.isSkinnedMesh}};"""
    try:
        out = drive({"url": f"http://127.0.0.1:{srv.server_address[1]}/", "width": 320, "height": 240,
                     "steps": [{"eval": js}]})
    finally:
        srv.shutdown()
        srv.server_close()
    assert page_errors(out) == []
    res = out["results"][0]
    assert res["skinned"] is False
    rgb, alpha = decode_linear(res["img"])
    L = np.asarray(payload.manifest["probes"][0]["sh"])
    ref, ref_alpha = ldprt_frame(model, L, cam, None, 0.0, "cube", spp=1)
    err, n_pix = cpu_ref.rel_mad(rgb, alpha, ref, ref_alpha)
    print(f"unskinned LDPRT page vs CPU (cube, linears): {100 * err:.3f}% over {n_pix} pixels")
    assert n_pix > 0.1 * 160 * 120 and err < 0.02
