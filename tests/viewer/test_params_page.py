"""`prtkit view X.prtp` in headless Chromium (software WebGL2): the thickness-scale and amplitude sliders.

The page makes each vertex's LDPRT lobes from its parameters (three-prt's ParamsLobes: the thickness table
interpolated in log thickness; the wrinkle texture looked up bilinearly) and shades them with LDPRTMaterial. The
reference is prtkit's CPU path, independent of the page: `prtkit.render.params` (what `prtkit params render`
draws: `TranslucencyModel.transfer` / `WrinkleTexture.transfer` in NumPy, ray casting) at the same view, light and
slider value. The models are real fits (tests/data/params, made by `prtkit params translucency|wrinkles`).
"""

from __future__ import annotations

import json
import threading

import numpy as np
import pytest

W, H = 240, 240


def _serve(payload):
    from prtkit.viewer import make_server

    srv = make_server(payload)
    threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.1}, daemon=True).start()
    return srv, f"http://127.0.0.1:{srv.server_address[1]}/"


def _read(value: float, cam) -> dict:
    return {"eval": f"""
const v = window.prtViewer.viewer;
v.bgMesh.visible = false;
v.setValue({value});
v.setCamera({cam.eye.tolist()}, {cam.target.tolist()}, {cam.up.tolist()}, {cam.fov});
return v.readLinear({W}, {H});"""}


# the slider in the panel drives the model (log10 of the thickness scale / the amplitude)
SLIDER = """
const v = window.prtViewer.viewer, s = document.getElementById('paramsValue');
s.value = '{pos}'; s.dispatchEvent(new Event('input'));
await new Promise((r) => setTimeout(r, 300));        // the info line is written by the next frame
return {{value: v.value, label: document.getElementById('paramsLabel').textContent,
         info: document.getElementById('info').textContent, ms: v.lobes.updateMs}};"""


def _compare(drive, page_errors, decode_linear, cpu_ref, payload, values, reference, extra_steps, read=_read):
    srv, url = _serve(payload)
    try:
        out = drive({"url": url, "width": 360, "height": 360,
                     "steps": [read(x, reference.cam) for x in values] + extra_steps})
    finally:
        srv.shutdown()
        srv.server_close()
    assert page_errors(out) == []
    images = []
    for x, r in zip(values, out["results"]):
        rgb, alpha = decode_linear(r)
        ref, ref_alpha = reference(x)
        err, n_pix = cpu_ref.rel_mad(rgb, alpha, ref, ref_alpha)
        print(f"{payload.manifest['model']} page vs prtkit.render.params at {x}: {100 * err:.3f}% over {n_pix} pixels")
        assert n_pix > 0.05 * W * H, (x, n_pix)
        assert err < 0.02, (x, err)
        images.append(rgb)
    # the slider changes the picture (so matching at both values can fail)
    a, b = images[0], images[1]
    change = np.abs(a - b).mean() / np.abs(a).mean()
    print(f"picture change between {values[0]} and {values[1]}: {100 * change:.1f}%")
    assert change > 0.05
    return out["results"][len(values):]


def test_translucency_thickness_scale_matches_cpu(data_dir, tmp_path, drive, page_errors, decode_linear, cpu_ref):
    """A fitted skin model on the leaf (Embree inward thickness, 100 mm per unit), lit from behind: the page at
    thickness scales 0.3 and 4 against `prtkit params render --mesh leaf --thickness-scale S`'s radiance."""
    from prtkit.cli.params_cmd import params_view_payload, translucent_inputs, view_direction
    from prtkit.params.paramfile import load_params
    from prtkit.render.camera import orbit
    from prtkit.render.params import back_light, render_samples, translucent_radiance

    path = data_dir / "params" / "skin1_fitted.prtp"
    model = load_params(path)
    payload = params_view_payload(path, "leaf", None, None, 6, [], 0.0, 40.0)    # from above: the leaf's face
    m = payload.manifest
    assert m["format"] == "prtkit.view.params" and m["model"] == "translucency" and m["order"] == 6
    v, f, n, d = translucent_inputs("leaf", None, None)
    bounds = np.stack([v.min(0), v.max(0)])
    cam = orbit(0.0, 40.0, bounds=bounds, width=W, height=H)
    L = back_light(view_direction(cam, bounds), model.order)
    assert np.allclose(np.asarray(m["probes"][0]["sh"]), L)

    def reference(scale):
        return render_samples(v, f, translucent_radiance(model, n, d * scale, L), cam, spp=1)
    reference.cam = cam
    ui = _compare(drive, page_errors, decode_linear, cpu_ref, payload, [0.3, 4.0], reference,
                  [{"eval": SLIDER.format(pos=np.log10(2.0))}])
    assert abs(ui[0]["value"] - 10 ** 0.3) < 1e-9 and "x2.00" in ui[0]["label"] and "thickness scale 2.00" in ui[0]["info"]


def test_wrinkle_amplitude_matches_cpu(data_dir, drive, page_errors, decode_linear, cpu_ref):
    """The fitted 32x32 wrinkle texture on the forehead (6 wrinkles): the page at amplitudes 0.12 and 0.3 against
    `prtkit params render wrinkles.prtp --amplitude A`'s radiance; play runs the time curve."""
    from prtkit.cli.params_cmd import params_view_payload
    from prtkit.params.paramfile import load_params
    from prtkit.render.camera import orbit
    from prtkit.render.params import WRINKLE_ALBEDO, render_samples, wrinkle_light, wrinkle_radiance, wrinkle_scene

    path = data_dir / "params" / "wrinkles_fitted.prtp"
    tex = load_params(path)
    payload = params_view_payload(path, "bunny", None, None, 6, [])
    assert payload.manifest["model"] == "wrinkles" and payload.manifest["table"]["lobes"]["shape"] == [32, 32, 3, 6]
    sc = wrinkle_scene(6)
    cam = orbit(0.0, 10.0, bounds=np.stack([sc.vertices.min(0), sc.vertices.max(0)]), width=W, height=H)
    L = wrinkle_light(0.0, tex.order)

    def reference(A):
        rad = wrinkle_radiance(tex, sc.phase, A * sc.falloff, sc.normals, sc.tangents, L, albedo=WRINKLE_ALBEDO)
        return render_samples(sc.vertices, sc.faces, rad, cam, spp=1)
    reference.cam = cam
    play = {"eval": """
const v = window.prtViewer.viewer, wait = (ms) => new Promise((r) => setTimeout(r, ms));
v.setTime(0.1); const a0 = v.value;
document.getElementById('paramsPlay').click();
await wait(1200);
const playing = v.playing, label = document.getElementById('paramsPlay').textContent;
v.play(false);
return {a0, a1: v.value, t: v.time, playing, label, amax: v.range[1]};"""}
    ui = _compare(drive, page_errors, decode_linear, cpu_ref, payload, [0.12, 0.3], reference,
                  [{"eval": SLIDER.format(pos=0.2)}, play])
    assert abs(ui[0]["value"] - 0.2) < 1e-9 and "amplitude 0.200" in ui[0]["info"]
    p = ui[1]
    from prtkit.render.params import breathing

    assert p["playing"] and p["label"] == "pause" and p["t"] != 0.1
    assert abs(p["a0"] - breathing(0.1, 0.3)) < 1e-9 and abs(p["a1"] - breathing(p["t"], 0.3)) < 1e-9


def _read_compressed(time: float, cam) -> dict:
    return {"eval": f"""
const v = window.prtViewer.viewer;
v.bgMesh.visible = false;
v.setDrive('compression');
v.setTime({time});
v.setCamera({cam.eye.tolist()}, {cam.target.tolist()}, {cam.up.tolist()}, {cam.fov});
return v.readLinear({W}, {H});"""}


def test_wrinkle_compression_drive_matches_cpu(data_dir, drive, page_errors, decode_linear, cpu_ref):
    """`prtkit view wrinkles.prtp --amplitude-from compression`: the skinned forehead (its brow raised by the
    rig's animation) deforms on the page and each vertex's amplitude is its local compression; at t = 0.25 and
    0.5 (keyframes) against `prtkit params render --amplitude-from compression`'s radiance on the posed mesh
    (`posed_wrinkles`); back on the slider the mesh returns to rest; the panel's select switches the drive."""
    from prtkit.cli.params_cmd import params_view_payload
    from prtkit.params.paramfile import load_params
    from prtkit.render.camera import orbit
    from prtkit.render.params import (WRINKLE_ALBEDO, WrinkleDrive, posed_wrinkles, render_samples, wrinkle_light,
                                      wrinkle_radiance, wrinkle_scene)

    path = data_dir / "params" / "wrinkles_fitted.prtp"
    tex = load_params(path)
    dr = WrinkleDrive(amplitude_from="compression")
    payload = params_view_payload(path, "bunny", None, None, 6, [], drive=dr)
    deform = payload.manifest["params"]["deform"]
    assert deform["frames"] == 16 and deform["amplitude"]["shape"] == [16, payload.manifest["nVertices"]]
    sc = wrinkle_scene(6, dr)
    cam = orbit(0.0, 10.0, bounds=np.stack([sc.vertices.min(0), sc.vertices.max(0)]), width=W, height=H)
    L = wrinkle_light(0.0, tex.order)

    def reference(t):
        posed, A = posed_wrinkles(sc, t, tex.amplitude_max)
        assert A.max() > 0.4 * tex.amplitude_max                    # compressed: wrinkles appear
        rad = wrinkle_radiance(tex, sc.phase, A, sc.normals, sc.tangents, L, albedo=WRINKLE_ALBEDO)
        return render_samples(posed, sc.faces, rad, cam, spp=1)
    reference.cam = cam
    back = {"eval": """
const v = window.prtViewer.viewer, wait = (ms) => new Promise((r) => setTimeout(r, ms));
v.setTime(0.5);
const lifted = v.mesh.geometry.getAttribute('position').array[1];
v.setDrive('slider');
const rest = v.mesh.geometry.getAttribute('position').array[1], drive0 = v.drive;
const s = document.getElementById('paramsDrive');
s.value = 'compression'; s.dispatchEvent(new Event('change'));
await wait(600);
const out = {lifted, rest, drive0, drive1: v.drive, playing: v.playing, info: document.getElementById('info').textContent};
v.play(false);
return out;"""}
    ui = _compare(drive, page_errors, decode_linear, cpu_ref, payload, [0.25, 0.5], reference, [back],
                  read=_read_compressed)
    r = ui[0]
    assert r["drive0"] == "slider" and r["drive1"] == "compression" and r["playing"]
    assert abs(r["rest"] - sc.vertices[0, 1]) < 1e-6 and r["lifted"] > r["rest"] + 0.05      # vertex 0: the brow
    assert "skin compression" in r["info"]


def test_view_cli_rejects_bad_input(tmp_path, capsys, data_dir):
    """`prtkit view X.prtp` on a file that is not a .prtp, with a bad --mm-per-unit, or a painted thickness of the
    wrong length: one line naming the file or option, exit 2, no server."""
    from prtkit.cli.main import main

    bad = tmp_path / "broken.prtp"
    bad.write_bytes(b"not an npz container")
    painted = tmp_path / "painted.npy"
    np.save(painted, np.ones(5))
    skin = str(data_dir / "params" / "skin1_fitted.prtp")
    for args, what in (([str(bad)], "broken.prtp"), ([skin, "--mm-per-unit", "-1"], "--mm-per-unit"),
                       ([skin, "--mesh", "leaf", "--thickness", str(painted)], "painted.npy"),
                       ([str(data_dir / "params" / "wrinkles_fitted.prtp"), "--phase", "uv:w"], "--phase"),
                       ([str(data_dir / "params" / "wrinkles_fitted.prtp"), "--phase", str(painted)], "painted.npy")):
        assert main(["view", *args]) == 2, args
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and what in err[0], err


def test_payload_rejects_missing_parameters(data_dir):
    from prtkit.errors import PrtkitError
    from prtkit.params.paramfile import load_params
    from prtkit.viewer.payload_params import build_params_payload

    v = np.eye(3)
    f = np.array([[0, 1, 2]])
    probe = [{"id": "l", "label": "l", "sh": np.ones((36, 3))}]
    model = load_params(data_dir / "params" / "skin1_fitted.prtp")
    with pytest.raises(PrtkitError, match="thickness"):
        build_params_payload(model, v, f, v, probe)
    with pytest.raises(PrtkitError, match="thickness must be finite"):
        build_params_payload(model, v, f, v, probe, thickness_mm=[1.0, np.nan, 1.0])
