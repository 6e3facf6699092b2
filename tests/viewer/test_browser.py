"""The viewer in headless Chromium (software WebGL2) against prtkit's CPU renderer and SH code.

References are independent of the page: prtkit.render (ray-cast CPU renderer), prtkit.sh (evaluation and
rotation), prtkit.lighting.project_probe, prtkit.compress.exit_radiance.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

W, H = 240, 180


def _camera(prt):
    from prtkit.render.camera import orbit

    v = prt.mesh_vertices
    return orbit(30.0, 20.0, bounds=np.stack([v.min(0), v.max(0)]), fov=35.0, width=W, height=H)


def _read_step(set_id: str, R, cam, probe: str = "uffizi") -> dict:
    return {"eval": f"""
const v = window.prtViewer.viewer;
v.bgMesh.visible = false;
await v.setProbe({json.dumps(probe)});
await v.setSet({json.dumps(set_id)});
v.setLightRotation({json.dumps(np.asarray(R, float).reshape(-1).tolist())});
v.setCamera({cam.eye.tolist()}, {cam.target.tolist()}, {cam.up.tolist()}, {cam.fov});
return v.readLinear({W}, {H});"""}


def _cpu_image(prt, radiance, cam):
    from prtkit.render.renderer import View

    view = View(prt, cam, spp=1)
    return view.shade(radiance), view.alpha


def _rel_mad(page_rgb, page_alpha, ref_rgb, ref_alpha) -> tuple[float, int]:
    """Mean absolute difference over the object's pixels, relative to the reference's mean there.

    Object pixels: covered in both images and not on the silhouette (1-pixel erosion), where the
    rasteriser's and the ray caster's coverage rules may disagree.
    """
    from scipy.ndimage import binary_erosion

    mask = binary_erosion((page_alpha > 0.5) & (ref_alpha > 0.5))
    d = np.abs(page_rgb[mask] - ref_rgb[mask]).mean()
    return float(d / np.abs(ref_rgb[mask]).mean()), int(mask.sum())


def _yaw(deg):
    a = np.radians(deg)
    return np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])


def test_page_matches_cpu_renderer(drive, viewer_url, bunny, payload, page_errors, decode_linear):
    """Linear readback of the page vs `prtkit render`'s renderer: < 2% mean abs. difference, per set, and
    after rotating the light (programmatically and by a shift-drag)."""
    from prtkit.compress import exit_radiance as cpca_radiance
    from prtkit.render.relight import exit_radiance

    _, prt, prtc = bunny
    cam = _camera(prt)
    L = np.asarray(next(p for p in payload.manifest["probes"] if p["id"] == "uffizi")["sh"])
    R = _yaw(90.0) @ np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]], float)     # yaw 90 after pitch 90
    I = np.eye(3)
    cases = [("total", I), ("compressed", I), ("bounce1", I), ("unshadowed", I), ("total", R), ("compressed", R)]
    steps = [_read_step(s, rot, cam) for s, rot in cases]
    steps += [{"eval": "window.prtViewer.viewer.setLightRotation([1, 0, 0, 0, 1, 0, 0, 0, 1]); return 0;"},
              {"shiftDrag": [350, 250, 440, 300]}, {"eval": f"""
const v = window.prtViewer.viewer;
v.setCamera({cam.eye.tolist()}, {cam.target.tolist()}, {cam.up.tolist()}, {cam.fov});
return v.readLinear({W}, {H});"""}]
    out = drive({"url": viewer_url, "width": 480, "height": 360, "steps": steps})
    assert page_errors(out) == []
    res = out["results"]
    images = [decode_linear(r) for r in res[: len(cases)]]

    from prtkit.viewer.payload import unshadowed_transfer
    from dataclasses import replace

    unsh = replace(prt, transfer=unshadowed_transfer(prt.normals, prt.albedo, 3, 3, True), bounces=None)
    for (set_id, rot), (rgb, alpha) in zip(cases, images):
        rot_arg = None if rot is I else rot
        if set_id == "compressed":
            rad = cpca_radiance(prtc, L, rotation=rot_arg)
        elif set_id == "bounce1":
            rad = exit_radiance(prt, L, rotation=rot_arg, bounce=1)
        elif set_id == "unshadowed":
            rad = exit_radiance(unsh, L, rotation=rot_arg)
        else:
            rad = exit_radiance(prt, L, rotation=rot_arg)
        ref, ref_alpha = _cpu_image(prt, rad, cam)
        err, n_pix = _rel_mad(rgb, alpha, ref, ref_alpha)
        assert n_pix > 0.1 * W * H, f"{set_id}: the bunny covers too few pixels ({n_pix})"
        print(f"page vs CPU renderer, {set_id}, {'rotated' if rot_arg is not None else 'identity'}: "
              f"{100 * err:.3f}% over {n_pix} pixels")
        assert err < 0.02, f"{set_id}, rotation {rot.tolist()}: {100 * err:.2f}% mean abs. difference"

    # rotating the light really changes the picture (so the comparison above can fail)
    (a, _), (b, _) = images[0], images[4]
    assert np.abs(a - b).mean() > 0.05 * np.abs(a).mean()

    # the shift-drag turned the light by a proper rotation, and the picture follows the CPU renderer
    R_drag = np.asarray(res[len(cases) + 1], float).reshape(3, 3)
    assert np.allclose(R_drag @ R_drag.T, np.eye(3), atol=1e-9) and np.linalg.det(R_drag) > 0
    assert np.abs(R_drag - np.eye(3)).max() > 0.1
    rgb, alpha = decode_linear(res[len(cases) + 2])
    ref, ref_alpha = _cpu_image(prt, cpca_radiance(prtc, L, rotation=R_drag), cam)    # after the loop: compressed
    err, _ = _rel_mad(rgb, alpha, ref, ref_alpha)
    print(f"page vs CPU renderer after a shift-drag: {100 * err:.3f}%")
    assert err < 0.02, f"after shift-drag: {100 * err:.2f}%"


def test_sh_code_in_page_matches_python(drive, viewer_url, data_dir, page_errors):
    """The page's TypeScript SH evaluation, Ivanic-Ruedenberg rotation and equirect projection against
    prtkit.sh.eval_sh, prtkit.sh.rotation.rotate_sh, the definition g(d) = f(R^T d), and project_probe."""
    from scipy.spatial.transform import Rotation

    from prtkit.io.images import load_image
    from prtkit.lighting import project_probe
    from prtkit.sh import eval_sh
    from prtkit.sh.rotation import rotate_sh

    rng = np.random.default_rng(5)
    order = 7
    dirs = rng.normal(size=(20, 3))
    Rs = Rotation.random(4, random_state=3).as_matrix()
    coeffs = rng.normal(size=(order * order, 3))
    img = load_image(data_dir / "probes" / "uffizi_latlong_256x128.hdr")[::2, ::2]      # 128 x 64
    steps = [{"eval": f"return {json.dumps(dirs.tolist())}.map(d => window.prtViewer.sh.evalSH(d, 9));"},
             {"eval": f"return {json.dumps([R.reshape(-1).tolist() for R in Rs])}.map(R => "
                      f"window.prtViewer.sh.rotateSH({json.dumps(coeffs.reshape(-1).tolist())}, R, {order}));"},
             {"eval": f"return window.prtViewer.sh.projectEquirect({json.dumps(img.reshape(-1).astype(float).tolist())}, "
                      f"{img.shape[1]}, {img.shape[0]}, 3);"}]
    out = drive({"url": viewer_url, "steps": steps})
    assert page_errors(out) == []
    ys, rots, proj = out["results"]
    np.testing.assert_allclose(np.array(ys), eval_sh(dirs, 9), atol=1e-10)
    d = rng.normal(size=(50, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    for R, got in zip(Rs, rots):
        got = np.array(got).reshape(order * order, 3)
        np.testing.assert_allclose(got, rotate_sh(coeffs, R), atol=1e-9)
        # definition: sum_i c'_i Y_i(d) = sum_i c_i Y_i(R^T d)
        np.testing.assert_allclose(eval_sh(d, order) @ got, eval_sh(d @ R, order) @ coeffs, atol=1e-9)
    # midpoint solid angles in the page vs exact pixel solid angles in prtkit: agree to 1e-3 of L00
    from prtkit.lighting.probe import Probe

    ref = project_probe(Probe("equirect", img.astype(np.float32)), 3)
    assert np.abs(np.array(proj).reshape(9, 3) - ref).max() < 1e-3 * np.abs(ref[0]).max()


def test_page_controls_and_bad_drop_keep_working(drive, viewer_url, data_dir, tmp_path, page_errors):
    """Every set, probe, tone map and the sun render without a logged error; a dropped .hdr is projected by
    the server like project_probe; a dropped non-HDR file gives a message on the page and the server goes on."""
    from prtkit.lighting import project_probe

    junk = tmp_path / "notes.txt"
    junk.write_text("this is not an image\n")
    fake = tmp_path / "broken.hdr"
    fake.write_bytes(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4 +X 4\n\x01\x02")
    steps = [{"eval": """
const v = window.prtViewer.viewer, seen = [];
for (const s of v.manifest.sets) { await v.setSet(s.id); v.renderOnce(); seen.push(s.id); }
for (const p of v.manifest.probes) { await v.setProbe(p.id); v.renderOnce(); }
for (const t of ['none', 'linear', 'reinhard', 'aces', 'agx', 'neutral']) {
  const sel = document.getElementById('tonemap'); sel.value = t; sel.dispatchEvent(new Event('change')); v.renderOnce(); }
await v.setSet('total');
window.dispatchEvent(new KeyboardEvent('keydown', {key: 'c'}));
await new Promise(r => setTimeout(r, 200));
const flipped = v.stats.set;
v.bgMesh.visible = false;
const mean = (r) => { const a = new Float32Array(Uint8Array.from(atob(r.base64), c => c.charCodeAt(0)).buffer);
  let s = 0; for (let i = 0; i < a.length; i += 4) s += a[i] + a[i + 1] + a[i + 2]; return s; };
const noSun = mean(v.readLinear(160, 120));
const sun = document.getElementById('sun'); sun.checked = true; sun.dispatchEvent(new Event('change')); v.renderOnce();
const withSun = mean(v.readLinear(160, 120));
const info = document.getElementById('info').textContent;
return {seen, info, flipped, noSun, withSun};"""},
             {"screenshot": str(tmp_path / "controls.png")},
             {"drop": {"path": str(junk), "name": "notes.txt"}},
             {"drop": {"path": str(fake), "name": "broken.hdr"}},
             {"drop": {"path": str(data_dir / "probes" / "grace_latlong_256x128.hdr"), "name": "grace.hdr"}},
             {"eval": "const v = window.prtViewer.viewer; return v.probes[v.probes.length - 1].sh;"}]
    out = drive({"url": viewer_url, "steps": steps})
    # the two refused drops answer 400 (counted by Chromium as failed loads); nothing else may fail
    errors = [e for e in page_errors(out) if "status of 400" not in e]
    assert errors == []
    res = out["results"]
    assert set(res[0]["seen"]) == {"unshadowed", "total", "bounce0", "bounce1", "compressed"}
    assert "vertices" in res[0]["info"] and "received" in res[0]["info"]
    assert res[0]["flipped"] == "compressed"                     # the c key: uncompressed -> compressed
    assert res[0]["withSun"] > 1.05 * res[0]["noSun"] > 0        # the sun adds light on top of the PRT sky
    assert res[2]["probes"] == 0 and res[2]["messageClass"] == "error" and "not a Radiance .hdr" in res[2]["message"]
    assert res[3]["probes"] == 0 and res[3]["messageClass"] == "error" and "broken.hdr" in res[3]["message"]
    assert res[4]["probes"] == 1, res[4]
    ref = project_probe(data_dir / "probes" / "grace_latlong_256x128.hdr", 3)
    np.testing.assert_allclose(np.array(res[5]), ref, rtol=1e-9, atol=1e-9)


def test_static_export_page_glb_and_light_probe(drive, static_site, bunny, data_dir, tmp_path, page_errors):
    """The `export --web` site works without the server (the page projects a dropped .hdr itself), the .glb
    loads in three.js's GLTFLoader with the PRT attributes, and the three.js LightProbe JSON gives, in
    three.js, the irradiance prtkit computes."""
    from prtkit.export import write_glb
    from prtkit.lighting import project_probe

    url, folder = static_site
    _, prt, prtc = bunny
    write_glb(folder / "bunny.glb", prtc)
    hdr = data_dir / "probes" / "uffizi_latlong_256x128.hdr"
    steps = [{"eval": "return {ready: window.prtViewer.ready, server: !!window.prtViewer.viewer.manifest.server};"},
             {"drop": {"path": str(hdr), "name": "uffizi.hdr"}},
             {"eval": "const v = window.prtViewer.viewer; return v.probes[v.probes.length - 1].sh;"},
             {"eval": "return await window.prtViewer.inspectGLTF('bunny.glb');"}]
    light = project_probe(hdr, 3)
    normals = np.array([[0, 1, 0], [1, 0, 0], [0, 0, -1], [0.6, -0.8, 0]], float)
    from prtkit.export.lighting import threejs_document

    probe_json = threejs_document(light)
    steps.append({"eval": f"return window.prtViewer.lightProbeIrradiance({json.dumps(probe_json)}, "
                          f"{json.dumps(normals.tolist())});"})
    out = drive({"url": url, "steps": steps})
    assert page_errors(out) == []
    res = out["results"]
    assert res[0] == {"ready": True, "server": False}
    assert res[1]["probes"] == 1, res[1]
    # in-page projection (midpoint solid angles) vs prtkit's exact pixel solid angles
    assert np.abs(np.array(res[2]) - light).max() < 2e-3 * np.abs(light[0]).max()
    g = res[3]
    attrs = g["meshes"][0]["attributes"]
    n = len(prt.mesh_vertices)
    assert attrs["position"]["count"] == n and attrs["_prt_cluster"]["count"] == n
    assert attrs["_prt_weights0"]["itemSize"] == 4
    assert g["meshes"][0]["indexCount"] == 3 * len(prt.mesh_faces)
    np.testing.assert_allclose(attrs["_prt_cluster"]["first"], prtc.cluster_ids[:8])
    assert "PRTKIT_cpca_transfer" in g["primitiveExtensions"]
    irr = np.array(res[4]["irradiance"])
    from prtkit.sh import eval_sh, lambertian_band_factors

    A = np.repeat(lambertian_band_factors(3), [1, 3, 5])
    ref = eval_sh(normals, 3) @ (A[:, None] * light)       # E(n) = sum A_l L_lm Y_lm(n)
    np.testing.assert_allclose(irr, ref, rtol=1e-4, atol=1e-4 * np.abs(ref).max())


def test_texel_bake_matches_cpu_renderer(drive, texel_viewer_url, spot_texels, probes, page_errors,
                                         decode_linear):
    """A real texel bake (Spot, 64 x 64, shadowed) is shaded per pixel, bilinear over the layout, uncompressed
    and compressed (int16 weights), within 2% of the CPU renderer."""
    from prtkit.compress import exit_radiance as cpca_radiance
    from prtkit.render.relight import exit_radiance

    prt, prtc = spot_texels
    cam = _camera(prt)
    L = np.asarray(probes[0]["sh"])
    R = _yaw(-60.0)
    cases = [("total", np.eye(3)), ("compressed", R)]
    out = drive({"url": texel_viewer_url, "steps": [_read_step(s, rot, cam) for s, rot in cases]})
    assert page_errors(out) == []
    for (set_id, rot), res in zip(cases, out["results"]):
        rgb, alpha = decode_linear(res)
        rad = cpca_radiance(prtc, L, rotation=rot) if set_id == "compressed" else exit_radiance(prt, L, rotation=rot)
        ref, ref_alpha = _cpu_image(prt, rad, cam)
        err, n_pix = _rel_mad(rgb, alpha, ref, ref_alpha)
        print(f"page vs CPU renderer, texel bake, {set_id}: {100 * err:.3f}% over {n_pix} pixels")
        assert n_pix > 0.1 * W * H and err < 0.02, (set_id, err, n_pix)


def test_background_turns_with_the_light(drive, viewer_url, bunny, probes, page_errors, decode_linear):
    """The probe behind the model is the rotated environment g(d) = f(R^T d), as prtkit.render draws it."""
    from prtkit.lighting.envmap import sample_equirect
    from prtkit.render.background import rotated

    _, prt, _ = bunny
    cam = _camera(prt)
    R = _yaw(75.0) @ np.array([[1, 0, 0], [0, np.cos(0.5), -np.sin(0.5)], [0, np.sin(0.5), np.cos(0.5)]])
    bg = np.asarray(probes[0]["background"], np.float32)
    step = _read_step("total", R, cam)
    step["eval"] = step["eval"].replace("v.bgMesh.visible = false;", "v.bgMesh.visible = true;")
    out = drive({"url": viewer_url, "steps": [step]})
    assert page_errors(out) == []
    rgb, alpha = decode_linear(out["results"][0])
    ref, ref_alpha = _cpu_image(prt, np.zeros((len(prt.mesh_vertices), 3)), cam)
    from prtkit.render.renderer import View

    ref = View(prt, cam, spp=1).shade(np.zeros((len(prt.mesh_vertices), 3), np.float32),
                                      background=rotated(lambda d: sample_equirect(bg, d), R))
    mask = (alpha < 0.5) & (ref_alpha < 0.5)
    err = np.abs(rgb[mask] - ref[mask]).mean() / np.abs(ref[mask]).mean()
    unrotated = View(prt, cam, spp=1).shade(np.zeros((len(prt.mesh_vertices), 3), np.float32),
                                            background=lambda d: sample_equirect(bg, d))
    err_unrotated = np.abs(rgb[mask] - unrotated[mask]).mean() / np.abs(ref[mask]).mean()
    print(f"background vs CPU renderer: {100 * err:.3f}% (unrotated would be {100 * err_unrotated:.1f}%)")
    assert mask.sum() > 0.5 * W * H and err < 0.02 and err_unrotated > 0.1
