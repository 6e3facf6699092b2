"""The viewer in headless Chromium (software WebGL2) against prtkit's CPU renderer and SH code.

References are independent of the page: prtkit.render (ray-cast CPU renderer), prtkit.sh (evaluation and
rotation), prtkit.lighting.project_probe, prtkit.compress.exit_radiance.
"""

from __future__ import annotations

import json

import numpy as np

W, H = 240, 180


def _read_step(set_id: str, R, cam, probe: str = "uffizi") -> dict:
    return {"eval": f"""
const v = window.prtViewer.viewer;
v.bgMesh.visible = false;
await v.setProbe({json.dumps(probe)});
await v.setSet({json.dumps(set_id)});
v.setLightRotation({json.dumps(np.asarray(R, float).reshape(-1).tolist())});
v.setCamera({cam.eye.tolist()}, {cam.target.tolist()}, {cam.up.tolist()}, {cam.fov});
return v.readLinear({W}, {H});"""}


def _yaw(deg):
    a = np.radians(deg)
    return np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])


def test_page_matches_cpu_renderer(drive, cpu_ref, viewer_url, bunny, payload, page_errors, decode_linear):
    """Linear readback of the page vs `prtkit render`'s renderer: < 2% mean abs. difference, per set, and
    after rotating the light (programmatically and by a shift-drag)."""
    from prtkit.compress import exit_radiance as cpca_radiance
    from prtkit.render.relight import exit_radiance

    _, prt, prtc = bunny
    cam = cpu_ref.camera(prt)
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
        ref, ref_alpha = cpu_ref.image(prt, rad, cam)
        err, n_pix = cpu_ref.rel_mad(rgb, alpha, ref, ref_alpha)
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
    ref, ref_alpha = cpu_ref.image(prt, cpca_radiance(prtc, L, rotation=R_drag), cam)    # after the loop: compressed
    err, _ = cpu_ref.rel_mad(rgb, alpha, ref, ref_alpha)
    print(f"page vs CPU renderer after a shift-drag: {100 * err:.3f}%")
    assert err < 0.02, f"after shift-drag: {100 * err:.2f}%"


def test_page_controls_and_bad_drop_keep_working(drive, viewer_url, data_dir, tmp_path, page_errors):
    """Every set, probe, tone map and the sun render without a logged error; a dropped .hdr is projected by
    the server like relighting_coeffs; a dropped non-HDR file gives a message on the page and the server goes on."""
    from prtkit.lighting import load_probe
    from prtkit.lighting.relighting import relighting_coeffs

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
    # the server makes relighting coefficients: the probe's projection, windowed by default (issue #9)
    ref = relighting_coeffs(load_probe(data_dir / "probes" / "grace_latlong_256x128.hdr"), 3)
    np.testing.assert_allclose(np.array(res[5]), ref, rtol=1e-9, atol=1e-9)


def test_static_export_page_projects_a_dropped_hdr(drive, static_site, data_dir, page_errors):
    """The `export --web` site works without the server: the page projects a dropped .hdr itself, windowed like
    every probe that becomes lighting (three-prt's automatic window, as prtkit's relighting_coeffs)."""
    from prtkit.lighting.relighting import relighting_coeffs

    url, _ = static_site
    hdr = data_dir / "probes" / "uffizi_latlong_256x128.hdr"
    steps = [{"eval": "return {ready: window.prtViewer.ready, server: !!window.prtViewer.viewer.manifest.server};"},
             {"drop": {"path": str(hdr), "name": "uffizi.hdr"}},
             {"eval": "const v = window.prtViewer.viewer; return v.probes[v.probes.length - 1].sh;"}]
    out = drive({"url": url, "steps": steps})
    assert page_errors(out) == []
    res = out["results"]
    assert res[0] == {"ready": True, "server": False}
    assert res[1]["probes"] == 1, res[1]
    # in-page projection (midpoint solid angles) and window vs prtkit's exact pixel solid angles and window
    light = relighting_coeffs(hdr, 3)
    assert np.abs(np.array(res[2]) - light).max() < 2e-3 * np.abs(light[0]).max()


def test_static_export_page_honours_window_none(drive, static_site_unwindowed, data_dir, page_errors):
    """`export --web --window none`: the page projects a dropped .hdr without a window (the manifest carries the
    spec); the windowed projection differs from it by far more than the tolerance, so the check can fail."""
    from prtkit.lighting.relighting import relighting_coeffs

    url, folder = static_site_unwindowed
    assert json.loads((folder / "data" / "manifest.json").read_text())["window"] == "none"
    hdr = data_dir / "probes" / "uffizi_latlong_256x128.hdr"
    steps = [{"drop": {"path": str(hdr), "name": "uffizi.hdr"}},
             {"eval": "const v = window.prtViewer.viewer; return v.probes[v.probes.length - 1].sh;"}]
    out = drive({"url": url, "steps": steps})
    assert page_errors(out) == []
    got, raw = np.array(out["results"][1]), relighting_coeffs(hdr, 3, "none")
    scale = np.abs(raw[0]).max()
    assert np.abs(got - raw).max() < 2e-3 * scale
    assert np.abs(relighting_coeffs(hdr, 3) - raw).max() > 20 * 2e-3 * scale


def test_production_bundle_has_no_test_hooks():
    """The page's only global is the documented scripting API (window.prtViewer = {ready, errors, viewer});
    the SH, glTF and LightProbe checks run on three-prt's harness page (test_three_prt.py) instead."""
    from prtkit.viewer.server import STATIC

    js = "".join(f.read_text() for f in (STATIC / "assets").glob("*.js"))
    for hook in ("__prtkitTest", "inspectGLTF", "lightProbeIrradiance", "projectEquirect:", "rotationBlocks"):
        assert hook not in js, hook


def test_texel_bake_matches_cpu_renderer(drive, cpu_ref, texel_viewer_url, spot_texels, probes, page_errors,
                                         decode_linear):
    """A real texel bake (Spot, 64 x 64, shadowed) is shaded per pixel, bilinear over the layout, uncompressed
    and compressed (int16 weights), within 2% of the CPU renderer."""
    from prtkit.compress import exit_radiance as cpca_radiance
    from prtkit.render.relight import exit_radiance

    prt, prtc = spot_texels
    cam = cpu_ref.camera(prt)
    L = np.asarray(probes[0]["sh"])
    R = _yaw(-60.0)
    cases = [("total", np.eye(3)), ("compressed", R)]
    out = drive({"url": texel_viewer_url, "steps": [_read_step(s, rot, cam) for s, rot in cases]})
    assert page_errors(out) == []
    for (set_id, rot), res in zip(cases, out["results"]):
        rgb, alpha = decode_linear(res)
        rad = cpca_radiance(prtc, L, rotation=rot) if set_id == "compressed" else exit_radiance(prt, L, rotation=rot)
        ref, ref_alpha = cpu_ref.image(prt, rad, cam)
        err, n_pix = cpu_ref.rel_mad(rgb, alpha, ref, ref_alpha)
        print(f"page vs CPU renderer, texel bake, {set_id}: {100 * err:.3f}% over {n_pix} pixels")
        assert n_pix > 0.1 * W * H and err < 0.02, (set_id, err, n_pix)


def test_background_turns_with_the_light(drive, cpu_ref, viewer_url, bunny, probes, page_errors, decode_linear):
    """The probe behind the model is the rotated environment g(d) = f(R^T d), as prtkit.render draws it."""
    from prtkit.lighting.envmap import sample_equirect
    from prtkit.render.background import rotated

    _, prt, _ = bunny
    cam = cpu_ref.camera(prt)
    R = _yaw(75.0) @ np.array([[1, 0, 0], [0, np.cos(0.5), -np.sin(0.5)], [0, np.sin(0.5), np.cos(0.5)]])
    bg = np.asarray(probes[0]["background"], np.float32)
    step = _read_step("total", R, cam)
    step["eval"] = step["eval"].replace("v.bgMesh.visible = false;", "v.bgMesh.visible = true;")
    out = drive({"url": viewer_url, "steps": [step]})
    assert page_errors(out) == []
    rgb, alpha = decode_linear(out["results"][0])
    ref, ref_alpha = cpu_ref.image(prt, np.zeros((len(prt.mesh_vertices), 3)), cam)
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
