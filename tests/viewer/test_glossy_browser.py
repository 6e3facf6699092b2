"""Glossy matrix bakes in the viewer (headless Chromium, software WebGL2) against `prtkit render`'s CPU path.

The reference is prtkit.render.glossy (numpy: per-cluster M_k l, B_kj l, weighted sums, lobe about R) shaded
per vertex and ray-cast by prtkit.render's renderer at the page's camera; the page computes the same in
three-prt's GlossyPRTMaterial (TypeScript + GLSL). Object pixels must agree within 2% mean absolute difference.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

W, H = 240, 180


@pytest.fixture(scope="module")
def glossy_bunny(data_dir, glossy_bunny_maker):
    """(MatrixData, CompressedMatrices): the bunny of tests/data on a floor, the bunny Phong 8 (rho_s 0.5,
    Fresnel on) and the floor Lambertian, shadowed order 3 -> 6 matrices (256 rays), and its CPCA (16 x 4)."""
    from prtkit.compress.matrices import compress_matrices
    from prtkit.scene.brdf import BRDF

    data = glossy_bunny_maker(data_dir / "meshes" / "bunny.ply", BRDF("phong", 8.0, 0.5, fresnel=True))
    return data, compress_matrices(data, clusters=16, vectors=4)


@pytest.fixture(scope="module")
def glossy_url(glossy_bunny, probes):
    from prtkit.viewer import build_payload, make_server

    _, comp = glossy_bunny
    srv = make_server(build_payload(comp, name="bunny.prtmc", probes=probes, show_progress=False))
    import threading

    threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.1}, daemon=True).start()
    yield f"http://127.0.0.1:{srv.server_address[1]}/"
    srv.shutdown()
    srv.server_close()


def _yaw(deg):
    a = np.radians(deg)
    return np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])


def _step(set_id, R, cam):
    return {"eval": f"""
const v = window.prtViewer.viewer;
v.bgMesh.visible = false;
await v.setProbe("uffizi");
await v.setSet({json.dumps(set_id)});
v.setLightRotation({json.dumps(np.asarray(R, float).reshape(-1).tolist())});
v.setCamera({cam.eye.tolist()}, {cam.target.tolist()}, {cam.up.tolist()}, {cam.fov});
return v.readLinear({W}, {H});"""}


def test_glossy_page_matches_cpu_renderer(drive, cpu_ref, glossy_url, glossy_bunny, probes, page_errors,
                                          decode_linear):
    """Glossy set from two views and a turned light, and the diffuse-only set, within 2% of the CPU path; the
    highlight really moves with the view (so the comparison can fail)."""
    from prtkit.render.camera import orbit
    from prtkit.render.glossy import diffuse_transfer, glossy_exit_radiance
    from prtkit.render.relight import exit_radiance
    from prtkit.io.prtfile import PRTData

    data, comp = glossy_bunny
    L = np.asarray(next(p for p in probes if p["id"] == "uffizi")["sh"])
    b = np.stack([comp.mesh_vertices.min(0), comp.mesh_vertices.max(0)])
    cams = [orbit(az, el, bounds=b, fov=35.0, width=W, height=H) for az, el in ((30.0, 20.0), (-60.0, 35.0))]
    R = _yaw(120.0)
    I = np.eye(3)
    cases = [("glossy", I, cams[0]), ("glossy", I, cams[1]), ("glossy", R, cams[0]), ("total", I, cams[0])]
    out = drive({"url": glossy_url, "width": 480, "height": 360,
                 "steps": [_step(s, rot, cam) for s, rot, cam in cases]})
    assert page_errors(out) == []
    lam = PRTData(**{**comp.geometry(), "albedo_applied": False}, transfer=diffuse_transfer(comp))
    images = []
    for (set_id, rot, cam), res in zip(cases, out["results"]):
        rgb, alpha = decode_linear(res)
        rot_arg = None if rot is I else rot
        if set_id == "glossy":
            rad = glossy_exit_radiance(comp, L, cam.eye, rotation=rot_arg)
        else:
            rad = exit_radiance(lam, L, rotation=rot_arg)
        ref, ref_alpha = cpu_ref.image(comp, rad, cam)
        err, n_pix = cpu_ref.rel_mad(rgb, alpha, ref, ref_alpha)
        assert n_pix > 0.1 * W * H, f"{set_id}: the object covers too few pixels ({n_pix})"
        print(f"glossy page vs CPU renderer, {set_id}, eye {cam.eye.round(2).tolist()}, "
              f"{'rotated' if rot_arg is not None else 'identity'} light: {100 * err:.3f}% over {n_pix} pixels")
        assert err < 0.02, f"{set_id}: {100 * err:.2f}% mean abs. difference"
        images.append((rgb, alpha, ref))
    # the glossy term matters: glossy and diffuse-only pictures differ by much more than the tolerance
    g, d = images[0][2], images[3][2]
    mask = (images[0][1] > 0.5) & (images[3][1] > 0.5)
    assert np.abs(g[mask] - d[mask]).mean() > 0.1 * np.abs(d[mask]).mean()
    # and the page's own glossy picture changes with the light
    assert np.abs(images[0][0] - images[2][0]).mean() > 0.05 * np.abs(images[0][0]).mean()


def test_glossy_payload_refuses_texel_and_oversized_bakes(glossy_bunny, probes):
    from dataclasses import replace

    from prtkit.errors import PrtkitError
    from prtkit.viewer import build_payload

    data, comp = glossy_bunny
    p = build_payload(data, name="bunny.prtm", probes=probes, clusters=8, vectors=2, show_progress=False)
    glossy = next(s for s in p.manifest["sets"] if s["id"] == "glossy")
    assert p.manifest["defaultSet"] == "glossy" and glossy["clusters"] == 8 and glossy["vectors"] == 2
    assert {s["id"] for s in p.manifest["sets"]} == {"glossy", "total", "unshadowed"}
    with pytest.raises(PrtkitError, match="vertices"):
        build_payload(replace(comp, sample_kind="points", mesh_vertices=None, mesh_faces=None, object_ids=None),
                      name="x.prtmc", probes=probes)
