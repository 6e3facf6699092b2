"""The viewer's sun split (issue #18) in headless Chromium against prtkit.render.sunsplit's CPU terms.

The fixture bunny (two bounce parts) is lit by the quarry probe, whose real sun prtkit.lighting.sundisk finds
and cuts out. With the sun on, the page must show PRT(probe minus sun) + PRT_{bounces>=1}(the sun) + the
shadow-mapped sun, not the whole probe's PRT plus a sun (the sun counted twice). The references are the CPU
renderer of `render/sunsplit.py`'s terms (`split_light`, `sun_indirect`, `sun_direct_image`) at the same view.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

W, H = 240, 180
_a = np.radians(70.0)
ROT = np.array([[np.cos(_a), 0, np.sin(_a)], [0, 1, 0], [-np.sin(_a), 0, np.cos(_a)]])   # yaw 70 degrees


@pytest.fixture(scope="module")
def sun_probes(data_dir):
    from prtkit.viewer.probes import probe_from_file

    return [probe_from_file(data_dir / "probes" / "quarry_01_1k.hdr", 3, "quarry", "quarry"),
            probe_from_file(data_dir / "probes" / "uffizi_latlong_256x128.hdr", 3, "uffizi", "uffizi")]


def _served(payload):
    import threading

    from prtkit.viewer import make_server

    srv = make_server(payload)
    threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.1}, daemon=True).start()
    return srv, f"http://127.0.0.1:{srv.server_address[1]}/"


@pytest.fixture(scope="module")
def quarry_url(bunny, sun_probes):
    from prtkit.viewer import build_payload

    payload = build_payload(bunny[1], name="bunny.prt", probes=sun_probes, compress=False, show_progress=False)
    srv, url = _served(payload)
    yield url, payload
    srv.shutdown()
    srv.server_close()


def _read(cam, sun: bool, direct: bool = True, probe: str = "quarry", R=np.eye(3)) -> dict:
    return {"eval": f"""
const v = window.prtViewer.viewer;
await v.setProbe({json.dumps(probe)});
v.setLightRotation({json.dumps(np.asarray(R, float).reshape(-1).tolist())});
v.setBackgroundVisible(false);
v.setSun({json.dumps(sun)}, 3);
v.sun.light.visible = {json.dumps(sun and direct)};
v.setCamera({cam.eye.tolist()}, {cam.target.tolist()}, {cam.up.tolist()}, {cam.fov});
const img = v.readLinear({W}, {H});
return {{...img, split: v.sunSplit.active, note: document.getElementById('message').textContent}};"""}


def test_split_matches_cpu_terms_and_counts_the_sun_once(drive, cpu_ref, quarry_url, bunny, data_dir, page_errors,
                                                         decode_linear):
    from prtkit.render.relight import exit_radiance
    from prtkit.render.sunsplit import split_light, sun_direct_image, sun_indirect

    url, payload = quarry_url
    _, prt, _ = bunny
    cam = cpu_ref.camera(prt, W, H)
    out = drive({"url": url, "width": 480, "height": 360,
                 "steps": [_read(cam, False), _read(cam, True, direct=False), _read(cam, True),
                           _read(cam, True, probe="uffizi"), _read(cam, True, direct=False, R=ROT)]})
    assert page_errors(out) == []
    (off, off_a), (split, split_a), (total, total_a), _, (turned, turned_a) = [decode_linear(r) for r in out["results"]]
    assert [r["split"] for r in out["results"]] == [False, True, True, False, True]
    # a probe without a sun keeps the added sun, and the page says why
    assert "no sun found" in out["results"][3]["note"]

    sky, s, E, _ = split_light(str(data_dir / "probes" / "quarry_01_1k.hdr"), 3)
    entry = payload.manifest["probes"][0]["sunSplit"]
    np.testing.assert_allclose(entry["direction"], s, atol=1e-9)
    # PRT(sky minus sun) + the sun's indirect light (bounce parts) against the CPU renderer: < 2%
    ref, ref_a = cpu_ref.image(prt, exit_radiance(prt, sky) + sun_indirect(prt, s, E), cam)
    err, n_pix = cpu_ref.rel_mad(split, split_a, ref, ref_a)
    print(f"sky minus sun + sun indirect, page vs CPU: {100 * err:.3f}% over {n_pix} pixels")
    assert n_pix > 0.1 * W * H and err < 0.02
    # the light turned: the sky and the sun's SH turn together (the sun to R s)
    ref_t, ref_ta = cpu_ref.image(prt, exit_radiance(prt, sky, rotation=ROT) + sun_indirect(prt, ROT @ s, E), cam)
    r_err, _ = cpu_ref.rel_mad(turned, turned_a, ref_t, ref_ta)
    print(f"turned light: {100 * r_err:.3f}%")
    assert r_err < 0.02
    # the shadow-mapped direct sun against the ray-traced one per pixel (shadow-map texels at the edges)
    direct = sun_direct_image(prt, cam, s, E, spp=1)
    d_err, _ = cpu_ref.rel_mad(total - split, total_a, direct, ref_a)
    print(f"direct sun, shadow map vs ray-traced: {100 * d_err:.3f}%")
    assert d_err < 0.05
    # the whole picture: the three terms of render/sunsplit.py, and not the probe's PRT plus a sun (the old
    # page: the whole probe's SH, sun included, lit the PRT and the shadow-mapped sun was added on top)
    t_err, _ = cpu_ref.rel_mad(total, total_a, ref + direct, ref_a)
    whole = np.asarray(payload.manifest["probes"][0]["sh"])
    ref_whole, _ = cpu_ref.image(prt, exit_radiance(prt, whole), cam)
    o_err, _ = cpu_ref.rel_mad(total, total_a, ref_whole + direct, ref_a)
    print(f"sun on, page vs CPU split: {100 * t_err:.3f}%; vs the whole probe's PRT + the sun: {100 * o_err:.1f}%")
    assert t_err < 0.03 and o_err > 0.1
    # sun off: the whole probe's PRT, as before
    w_err, _ = cpu_ref.rel_mad(off, off_a, ref_whole, ref_a)
    assert w_err < 0.02


def test_a_bake_without_bounce_parts_says_the_indirect_term_is_absent(drive, bunny, sun_probes, page_errors):
    """A .prtc keeps only the total: the page splits the sky and the direct sun, and says the sun's indirect
    light is left out."""
    from prtkit.viewer import build_payload

    payload = build_payload(bunny[2], name="bunny.prtc", probes=sun_probes, show_progress=False)
    assert "sunIndirect" not in payload.manifest
    srv, url = _served(payload)
    try:
        out = drive({"url": url, "width": 320, "height": 240, "steps": [{"eval": """
const v = window.prtViewer.viewer;
await v.setProbe('quarry');
v.setSun(true, 3);
const cut = Array.from(v.lighting.coefficients);
v.setSun(false, 3);
return {cut, whole: Array.from(v.lighting.coefficients), note: document.getElementById('message').textContent,
        noteOn: (v.setSun(true, 3), document.getElementById('message').textContent)};"""}]})
    finally:
        srv.shutdown()
        srv.server_close()
    assert page_errors(out) == []
    r = out["results"][0]
    entry = payload.manifest["probes"][0]
    np.testing.assert_allclose(r["cut"], np.ravel(entry["sunSplit"]["sh"]), rtol=1e-6)
    np.testing.assert_allclose(r["whole"], np.ravel(entry["sh"]), rtol=1e-6)
    assert r["note"] == "" and "no bounce parts" in r["noteOn"]


def test_texel_bake_split(drive, cpu_ref, data_dir, sun_probes, page_errors, decode_linear):
    """A real interreflected texel bake (Spot, 32 x 32 texels, one bounce): the sun's indirect set is shaded per
    pixel over the layout like the shown set; sky minus sun + sun indirect within 2% of the CPU terms."""
    from prtkit.bake import bake
    from prtkit.render.relight import exit_radiance
    from prtkit.render.sunsplit import split_light, sun_indirect
    from prtkit.viewer import build_payload

    prt = bake(data_dir / "meshes" / "spot_triangulated.obj", order=3, rays=32, mode="interreflected", bounces=1,
               texels=(32, 32), progress=False)
    payload = build_payload(prt, name="spot.prt", probes=sun_probes, compress=False, show_progress=False)
    assert payload.manifest["sunIndirect"]["kind"] == "full"
    srv, url = _served(payload)
    cam = cpu_ref.camera(prt, W, H)
    try:
        out = drive({"url": url, "width": 480, "height": 360, "steps": [_read(cam, True, direct=False)]})
    finally:
        srv.shutdown()
        srv.server_close()
    assert page_errors(out) == []
    rgb, alpha = decode_linear(out["results"][0])
    sky, s, E, _ = split_light(str(data_dir / "probes" / "quarry_01_1k.hdr"), 3)
    ref, ref_a = cpu_ref.image(prt, exit_radiance(prt, sky) + sun_indirect(prt, s, E), cam)
    err, n_pix = cpu_ref.rel_mad(rgb, alpha, ref, ref_a)
    print(f"texel bake, sky minus sun + sun indirect, page vs CPU: {100 * err:.3f}% over {n_pix} pixels")
    assert n_pix > 0.1 * W * H and err < 0.02


def test_daylight_sun_lights_the_indirect_set(drive, cpu_ref, bunny, sun_probes, page_errors, decode_linear):
    """--daylight: the PRT sky has no sun in it; the day's sun lights the bounce parts too (its SH made in the
    page from the sun's direction and irradiance), within 2% of the CPU terms for the page's own sky and sun."""
    import datetime as dt

    from prtkit.render.relight import exit_radiance
    from prtkit.render.sunsplit import sun_indirect
    from prtkit.viewer import build_payload
    from prtkit.viewer.daylight import daylight_tables

    prt = bunny[1]
    day = daylight_tables(3, dt.datetime(2026, 6, 21, tzinfo=dt.timezone.utc), latitude=48.14, longitude=11.58,
                          turbidity=3.0, albedo=0.2)
    payload = build_payload(prt, name="bunny.prt", probes=sun_probes, compress=False, show_progress=False,
                            daylight=day)
    srv, url = _served(payload)
    cam = cpu_ref.camera(prt, W, H)
    step = {"eval": f"""
const v = window.prtViewer.viewer;
v.setSun(true, 3);
v.setTimeOfDay(600);
v.sun.light.visible = false;
v.setCamera({cam.eye.tolist()}, {cam.target.tolist()}, {cam.up.tolist()}, {cam.fov});
const img = v.readLinear({W}, {H});
const p = v.sun.light.position, t = v.sun.light.target.position;
return {{...img, light: Array.from(v.light), sunDir: [p.x - t.x, p.y - t.y, p.z - t.z],
        rgb: v.daylightState.sunRGB, shown: v.sunSplit.mesh.visible}};"""}
    try:
        out = drive({"url": url, "width": 480, "height": 360, "steps": [step]})
    finally:
        srv.shutdown()
        srv.server_close()
    assert page_errors(out) == []
    r = out["results"][0]
    assert r["shown"]
    rgb, alpha = decode_linear(r)
    s = np.array(r["sunDir"]) / np.linalg.norm(r["sunDir"])
    sky_part = exit_radiance(prt, np.reshape(r["light"], (9, 3)))
    indirect = sun_indirect(prt, s, np.array(r["rgb"]))
    ref, ref_a = cpu_ref.image(prt, sky_part + indirect, cam)
    err, n_pix = cpu_ref.rel_mad(rgb, alpha, ref, ref_a)
    print(f"daylight, sky + sun indirect, page vs CPU: {100 * err:.3f}% over {n_pix} pixels; "
          f"indirect share {indirect.mean() / (sky_part + indirect).mean():.3f}")
    assert n_pix > 0.1 * W * H and err < 0.02
    assert indirect.mean() > 0.05 * sky_part.mean()           # the term is there to be seen
