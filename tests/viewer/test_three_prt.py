"""three-prt, the npm package in js/three-prt (issue #17), in headless Chromium against prtkit's own code.

- the example page (js/three-prt/examples) loads a `prtkit export --gltf` file into a plain three.js scene;
  its linear pixels match `prtkit render`'s CPU renderer of prtkit.compress.exit_radiance within 2% over the
  object's pixels, with the three.js the viewer pins (0.187.0) and with the release before it (0.186.1,
  installed from the npm registry into a temporary folder);
- the GLTFLoader plugin leaves a glb without prtkit's extension untouched with a console note, and refuses a
  newer format version with a clear error;
- the package's SH code (evaluation, rotation, projection, three.js LightProbe conversion) equals prtkit.sh;
- `npm pack` gives a tarball that installs into an empty project, imports in Node and type-checks.
"""

from __future__ import annotations

import json
import shutil
import struct
import subprocess

import numpy as np
import pytest

W, H = 240, 180


def _edit_glb(data: bytes, edit) -> bytes:
    """The .glb with its JSON chunk changed by edit(doc) (the binary chunk kept)."""
    jlen = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + jlen])
    edit(doc)
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    rest = data[20 + jlen:]
    head = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(js) + len(rest))
    return head + struct.pack("<I4s", len(js), b"JSON") + js + rest


@pytest.fixture(scope="session")
def glbs(bunny, probes, data_dir, tmp_path_factory):
    """(folder, L): bunny.glb as `prtkit export --gltf` writes it (lighting in asset.extras), plain.glb without
    the prtkit extension, newer.glb claiming format version 2; L the recorded lighting (9, 3)."""
    from prtkit.export import EXTENSION, glb_bytes

    _, _, prtc = bunny
    L = np.asarray(probes[0]["sh"], float)
    folder = tmp_path_factory.mktemp("glbs")
    data = glb_bytes(prtc, "bunny", extras={"prtkit": {"lighting": {"name": "uffizi", "sh": L.tolist()}}})
    (folder / "bunny.glb").write_bytes(data)

    def strip(doc):
        doc.pop("extensionsUsed")
        doc["meshes"][0]["primitives"][0].pop("extensions")

    def newer(doc):
        doc["meshes"][0]["primitives"][0]["extensions"][EXTENSION]["version"] = 2

    (folder / "plain.glb").write_bytes(_edit_glb(data, strip))
    (folder / "newer.glb").write_bytes(_edit_glb(data, newer))
    shutil.copyfile(data_dir / "probes" / "uffizi_latlong_256x128.hdr", folder / "uffizi.hdr")
    return folder, L


def _read_example(cam, R=None) -> dict:
    """Step: the example's scene (sun off, no background) at camera `cam`, light rotated by R, read linear."""
    rot = "" if R is None else f"""
const R = {json.dumps(np.asarray(R, float).reshape(-1).tolist())};
ex.lighting.setRotation(new THREE.Quaternion().setFromRotationMatrix(
  new THREE.Matrix4().set(R[0], R[1], R[2], 0, R[3], R[4], R[5], 0, R[6], R[7], R[8], 0, 0, 0, 0, 1)));"""
    return {"eval": f"""
const THREE = await import('three');
const ex = window.example;
ex.renderer.setAnimationLoop(null);
ex.setSun(false);
ex.scene.background = null;{rot}
const cam = ex.camera, eye = {cam.eye.tolist()}, target = {cam.target.tolist()}, up = {cam.up.tolist()};
cam.up.set(...up); cam.position.set(...eye); cam.fov = {cam.fov}; cam.aspect = {W} / {H};
const d = cam.position.distanceTo(new THREE.Vector3(...target));
cam.near = 0.01 * d; cam.far = 4 * d; cam.lookAt(...target); cam.updateProjectionMatrix();
const rt = new THREE.WebGLRenderTarget({W}, {H}, {{ type: THREE.FloatType }});
ex.renderer.setRenderTarget(rt);
ex.renderer.setClearColor(0x000000, 0);
ex.renderer.clear();
ex.renderer.render(ex.scene, cam);
const buf = new Float32Array({W} * {H} * 4);
ex.renderer.readRenderTargetPixels(rt, 0, 0, {W}, {H}, buf);
ex.renderer.setRenderTarget(null);
const bytes = new Uint8Array(buf.buffer);
let s = '';
for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
return {{ width: {W}, height: {H}, base64: btoa(s), updates: ex.lighting.updates }};"""}


@pytest.mark.parametrize("three", ["0.187.0", "0.186.1"])
def test_example_page_matches_cpu_renderer(three, request, drive, serve_three_prt, glbs, bunny, cpu_ref,
                                           page_errors, decode_linear):
    """The example page (GLTFLoader + PRTExtension + PRTLighting in a plain scene) vs `prtkit render`, with and
    without a light rotation; the constants are refreshed once per light change, never per frame."""
    from prtkit.compress import exit_radiance

    folder, L = glbs
    three_dir = request.getfixturevalue("previous_three") if three == "0.186.1" else None
    url = serve_three_prt(folder, three_dir) + "examples/index.html?glb=/data/bunny.glb"
    _, prt, prtc = bunny
    cam = cpu_ref.camera(prt, W, H)
    a = np.radians(70.0)
    R = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]]) @ \
        np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]], float)
    steps = [{"eval": """
const ex = window.example;
if (ex.error) return {error: ex.error};
const THREE = await import('three');
const before = ex.lighting.updates;
await new Promise((r) => setTimeout(r, 500));           // the render loop runs: no refresh per frame
const mesh = ex.gltf.scene.getObjectByProperty('isMesh', true);
return {revision: THREE.REVISION, before, after: ex.lighting.updates, prt: !!mesh.material.isPRTMaterial,
        type: mesh.material.type, fog: 'fog' in mesh.material, shadows: mesh.castShadow && mesh.receiveShadow};"""},
             _read_example(cam), _read_example(cam, R)]
    out = drive({"url": url, "width": 480, "height": 360, "ready": "window.example", "steps": steps})
    assert page_errors(out) == []
    info, *reads = out["results"]
    assert info.get("revision") == three.split(".")[1], info
    assert info["before"] == info["after"] == 1 and info["prt"] and info["type"] == "MeshStandardMaterial"
    assert info["shadows"]
    assert reads[1]["updates"] == 2                                      # one setRotation, one refresh
    errors = []
    for rot, res in zip([None, R], reads):
        rgb, alpha = decode_linear(res)
        ref, ref_alpha = cpu_ref.image(prt, exit_radiance(prtc, L, rotation=rot), cam)
        err, n_pix = cpu_ref.rel_mad(rgb, alpha, ref, ref_alpha)
        print(f"three-prt example (three {three}) vs CPU renderer, {'rotated' if rot is not None else 'identity'}: "
              f"{100 * err:.3f}% over {n_pix} pixels")
        assert n_pix > 0.1 * W * H
        errors.append(err)
    assert max(errors) < 0.02, errors
    (a_rgb, _), (b_rgb, _) = decode_linear(reads[0]), decode_linear(reads[1])
    assert np.abs(a_rgb - b_rgb).mean() > 0.05 * np.abs(a_rgb).mean()    # the rotation shows: the test can fail


@pytest.mark.parametrize("three", ["0.187.0", "0.186.1"])
def test_plugin_on_foreign_and_newer_files(three, request, drive, serve_three_prt, glbs, bunny, page_errors):
    """Without prtkit's extension: untouched meshes and a console note; a newer version: a clear error. With it:
    PRT materials and the renamed attributes; without the plugin three.js still loads the file's attributes."""
    folder, _ = glbs
    three_dir = request.getfixturevalue("previous_three") if three == "0.186.1" else None
    url = serve_three_prt(folder, three_dir) + "harness/index.html"
    _, prt, prtc = bunny
    step = {"eval": """
const { GLTFLoader } = await import('three/addons/loaders/GLTFLoader.js');
const { PRTExtension } = window.harness.PRT;
const withPlugin = () => new GLTFLoader().register((parser) => new PRTExtension(parser));
const describe = (gltf) => {
  const m = gltf.scene.getObjectByProperty('isMesh', true);
  const attrs = {};
  for (const [name, a] of Object.entries(m.geometry.attributes))
    attrs[name] = { count: a.count, itemSize: a.itemSize, normalized: a.normalized, first: Array.from(a.array.slice(0, 8)) };
  return { prt: !!m.material.isPRTMaterial, type: m.material.type, attrs, indexCount: m.geometry.index.count,
           userData: m.userData.prt ?? null };
};
const plain = describe(await withPlugin().loadAsync('/data/plain.glb'));
let newer = null;
try { await withPlugin().loadAsync('/data/newer.glb'); } catch (e) { newer = String(e.message ?? e); }
const raw = describe(await new GLTFLoader().loadAsync('/data/bunny.glb'));
const prt = describe(await withPlugin().loadAsync('/data/bunny.glb'));
return { plain, newer, raw, prt, revision: window.harness.revision };"""}
    out = drive({"url": url, "ready": "window.harness", "steps": [step]})
    assert page_errors(out) == []
    res = out["results"][0]
    assert res["revision"] == three.split(".")[1]
    n = len(prt.mesh_vertices)
    # a foreign file: untouched, one console note
    assert not res["plain"]["prt"] and res["plain"]["type"] == "MeshStandardMaterial"
    assert "_prt_cluster" in res["plain"]["attrs"] and "prtCluster" not in res["plain"]["attrs"]
    notes = [c["text"] for c in out["console"] if "PRTKIT_cpca_transfer" in c["text"]]
    assert len(notes) == 1 and "left as they are" in notes[0] and \
        next(c["type"] for c in out["console"] if c["text"] == notes[0]) == "warning"
    # a newer format version: a clear error naming the version and what to do
    assert res["newer"] and "format version 2" in res["newer"] and "update three-prt" in res["newer"], res["newer"]
    # without the plugin: three.js's GLTFLoader reads the PRT attributes (lower-cased custom names)
    raw = res["raw"]["attrs"]
    assert raw["position"]["count"] == n and raw["_prt_cluster"]["count"] == n
    assert raw["_prt_weights0"]["itemSize"] == 4 and raw["_prt_weights0"]["normalized"]     # int16 weights
    np.testing.assert_allclose(raw["_prt_cluster"]["first"], prtc.cluster_ids[:8])
    assert res["raw"]["indexCount"] == 3 * len(prt.mesh_faces)
    # with it: a PRT material reading prtCluster / prtW0
    got = res["prt"]
    assert got["prt"] and "prtCluster" in got["attrs"] and "prtW0" in got["attrs"] and "_prt_cluster" not in got["attrs"]
    assert got["userData"] == {"order": 3, "clusters": 16, "vectors": 4, "version": 1}


def test_sh_code_matches_prtkit(drive, serve_three_prt, glbs, data_dir, page_errors):
    """three-prt's SH evaluation, Ivanic-Ruedenberg rotation, quaternion matrices, equirect projection and
    three.js LightProbe conversion against prtkit.sh, scipy, project_probe and prtkit.export's LightProbe JSON."""
    from scipy.spatial.transform import Rotation

    from prtkit.export.lighting import threejs_document
    from prtkit.io.images import load_image
    from prtkit.lighting import project_probe
    from prtkit.lighting.probe import Probe
    from prtkit.sh import eval_sh, lambertian_band_factors
    from prtkit.sh.rotation import rotate_sh

    folder, _ = glbs
    rng = np.random.default_rng(5)
    order = 7
    dirs = rng.normal(size=(20, 3))
    rots = Rotation.random(4, random_state=3)
    Rs = rots.as_matrix()
    coeffs = rng.normal(size=(order * order, 3))
    img = load_image(data_dir / "probes" / "uffizi_latlong_256x128.hdr")[::2, ::2]      # 128 x 64
    light = project_probe(data_dir / "probes" / "uffizi_latlong_256x128.hdr", 3)
    normals = np.array([[0, 1, 0], [1, 0, 0], [0, 0, -1], [0.6, -0.8, 0]], float)
    P = "window.harness.PRT"
    steps = [{"eval": f"return {json.dumps(dirs.tolist())}.map(d => Array.from({P}.evalSH(d[0], d[1], d[2], 9)));"},
             {"eval": f"return {json.dumps([R.reshape(-1).tolist() for R in Rs])}.map(R => "
                      f"Array.from({P}.rotateSH({json.dumps(coeffs.reshape(-1).tolist())}, R, {order})));"},
             {"eval": f"return {json.dumps(rots.as_quat().tolist())}.map(q => {P}.quaternionToMat3(...q));"},
             {"eval": f"return Array.from({P}.projectEquirect({json.dumps(img.reshape(-1).astype(float).tolist())}, "
                      f"{img.shape[1]}, {img.shape[0]}, 3));"},
             {"eval": f"""
const THREE = window.harness.THREE;
const probe = new THREE.ObjectLoader().parse({json.dumps(threejs_document(light))});
const irr = {json.dumps(normals.tolist())}.map((n) => probe.sh.getIrradianceAt(new THREE.Vector3(...n), new THREE.Vector3()).toArray());
return {{ type: probe.type, irradiance: irr, coefficients: Array.from(new {P}.PRTLighting(probe).coefficients) }};"""},
             {"eval": f"""
const lighting = new {P}.PRTLighting();
const img = await lighting.loadHDR('/data/uffizi.hdr', 3, 'none');
let bad = null;
try {{ {P}.projectHDR(new TextEncoder().encode('not an image').buffer, 3, 'notes.txt'); }} catch (e) {{ bad = e.message; }}
return {{ coefficients: Array.from(lighting.coefficients), width: img.width, height: img.height, bad }};"""}]
    out = drive({"url": serve_three_prt(folder) + "harness/index.html", "ready": "window.harness", "steps": steps})
    assert page_errors(out) == []
    ys, rotated, mats, proj, lp, hdr = out["results"]
    np.testing.assert_allclose(np.array(ys), eval_sh(dirs, 9), atol=1e-10)
    d = rng.normal(size=(50, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    for R, got in zip(Rs, rotated):
        got = np.array(got).reshape(order * order, 3)
        np.testing.assert_allclose(got, rotate_sh(coeffs, R), atol=1e-9)
        # definition: sum_i c'_i Y_i(d) = sum_i c_i Y_i(R^T d)
        np.testing.assert_allclose(eval_sh(d, order) @ got, eval_sh(d @ R, order) @ coeffs, atol=1e-9)
    np.testing.assert_allclose(np.array(mats).reshape(-1, 3, 3), Rs, atol=1e-12)
    # midpoint solid angles in the page vs exact pixel solid angles in prtkit: agree to 1e-3 of L00
    ref = project_probe(Probe("equirect", img.astype(np.float32)), 3)
    assert np.abs(np.array(proj).reshape(9, 3) - ref).max() < 1e-3 * np.abs(ref[0]).max()
    # the exported three.js LightProbe: three.js gives E(n) = sum A_l L_lm Y_lm(n), and PRTLighting reads it
    # back into prtkit's convention
    assert lp["type"] == "LightProbe"
    A = np.repeat(lambertian_band_factors(3), [1, 3, 5])
    E = eval_sh(normals, 3) @ (A[:, None] * light)
    np.testing.assert_allclose(np.array(lp["irradiance"]), E, rtol=1e-4, atol=1e-4 * np.abs(E).max())
    np.testing.assert_allclose(np.array(lp["coefficients"]).reshape(9, 3), light, rtol=1e-6, atol=1e-7)
    # PRTLighting.loadHDR(..., 'none'): three.js's HDRLoader + the in-page projection (midpoint solid angles) vs prtkit's
    # exact pixel solid angles; a file that is not an .hdr gets an error naming it
    assert (hdr["width"], hdr["height"]) == (256, 128)
    assert np.abs(np.array(hdr["coefficients"]).reshape(9, 3) - light).max() < 2e-3 * np.abs(light[0]).max()
    assert hdr["bad"].startswith("notes.txt: not a Radiance .hdr image")


def test_npm_pack_installs_into_an_empty_project(three_prt_dist, tmp_path):
    """`npm pack` of the fresh `npm run build`, then the tarball into an empty project with three from the npm
    registry: it imports in Node with the documented names, and a TypeScript file using them type-checks with
    the .d.ts."""
    import tarfile
    from pathlib import Path

    pkg = Path(__file__).resolve().parents[2] / "js" / "three-prt"
    tsc = pkg / "node_modules" / ".bin" / "tsc"
    meta = json.loads((pkg / "package.json").read_text())

    def run(args, cwd, ok=True):
        r = subprocess.run(args, cwd=cwd, capture_output=True, text=True, timeout=300)
        if ok:
            assert r.returncode == 0, f"{' '.join(map(str, args))} failed:\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}"
        return r

    run(["npm", "pack", "--ignore-scripts", "--pack-destination", str(tmp_path)], pkg)   # dist/: just built
    tgz = tmp_path / f"three-prt-{meta['version']}.tgz"
    with tarfile.open(tgz) as t:
        names = set(t.getnames())
    assert {"package/dist/index.js", "package/dist/index.d.ts", "package/dist/PRTExtension.d.ts",
            "package/examples/index.html", "package/README.md", "package/package.json"} <= names
    assert not any("node_modules" in n or n.endswith(".ts") and not n.endswith(".d.ts") for n in names)

    app = tmp_path / "app"
    app.mkdir()
    (app / "package.json").write_text(json.dumps({"name": "app", "private": True, "type": "module"}))
    run(["npm", "install", "--no-audit", "--no-fund", "--prefer-offline", str(tgz), "three@0.187.0",
         "@types/three@0.187.0"], app)
    (app / "use.mjs").write_text("""
import * as THREE from 'three';
import * as P from 'three-prt';
const lighting = new P.PRTLighting([[1, 2, 3], [0, 0, 0], [0.5, 0.5, 0.5], [0, 0, 0]]);
const m = new P.PRTMaterial(P.compressedShading({ order: 2, channels: 1, clusters: 1, vectors: 0,
  weightAttributes: 1, basis: [1, 0, 0.5, 0] }), true);
lighting.materials.add(m);
lighting.setRotation(new THREE.Quaternion());
const c = m.prt.uniforms.uPrtConst.value.image.data;
const clone = m.clone();
console.log(JSON.stringify({ version: P.VERSION, names: Object.keys(P), standard: m.isMeshStandardMaterial,
                             clone: clone.isPRTMaterial && clone.prt === m.prt && clone.albedoApplied,
                             constant: Array.from(c.slice(0, 3)), updates: lighting.updates }));
""")
    got = json.loads(run(["node", "use.mjs"], app).stdout)
    assert got["version"] == meta["version"] == "0.1.0" and got["standard"] and got["updates"] == 1
    assert got["clone"]                                                  # clone() keeps the PRT shading
    assert {"PRTExtension", "PRTLighting", "PRTMaterial", "projectHDR", "rotateSH"} <= set(got["names"])
    # M . L for mean (1, 0, 0.5, 0) and L = rows above: 1 * L0 + 0.5 * L2 per channel
    np.testing.assert_allclose(got["constant"], [1.25, 2.25, 3.25], rtol=1e-6)

    (app / "tsconfig.json").write_text(json.dumps({"compilerOptions": {
        "target": "ES2022", "module": "ESNext", "moduleResolution": "bundler", "strict": True, "noEmit": True,
        "lib": ["ES2022", "DOM"], "skipLibCheck": True, "types": []}, "files": ["app.ts"]}))
    good = """
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { PRTExtension, PRTLighting, type PRTMaterial } from 'three-prt';
const loader = new GLTFLoader().register((parser) => new PRTExtension(parser));
const lighting: PRTLighting = new PRTLighting(new THREE.LightProbe()).setRotation(new THREE.Quaternion());
export async function load(url: string): Promise<PRTMaterial[]> {
  const gltf = await loader.loadAsync(url);
  lighting.add(gltf.scene);
  return [...lighting.materials];
}
"""
    (app / "app.ts").write_text(good)
    run([str(tsc), "-p", "tsconfig.json"], app)
    (app / "app.ts").write_text(good + "lighting.setRotation(42);\n")       # the types really are checked
    bad = run([str(tsc), "-p", "tsconfig.json"], app, ok=False)
    assert bad.returncode != 0 and "not assignable to parameter of type 'Quaternion'" in bad.stdout, bad.stdout
