"""The viewer's volume mode with a parameterised radiance volume (`prtkit view SCENE.prt --volume scene.prv
--object OBJECT.prt`; docs/prv.md, "In the viewer"), in headless Chromium (software WebGL2).

The PRV is fitted (prtkit.volume.prv.fit_prv) to volume samples of a known smooth transfer field: a colour
times the identity that varies like a sine across the box, a small random matrix that varies along z, and a
local bump that makes the finer level sparse. References: three-prt's GLSL query (BSplineVolume.ts) against
prtkit.volume.prv's own evaluation and analytic gradient; the object's pixels against the CPU path of
`prtkit render --volume X.prv --object` (prtkit.render.dynamic.object_exit_radiance, shaded by the ray caster).
"""

from __future__ import annotations

import threading

import numpy as np
import pytest

W, H = 200, 160
BOX = ((-1.0, 0.0, -1.0), (1.0, 1.6, 1.0))
BUMP = np.array([0.4, 0.6, 0.2])
#: The bunny (~10 units tall) at a height of 0.5, centred near the bump (where the light varies most).
SCALE = 0.05
AT = (0.3, 0.55, 0.1)


def _field(x):
    """(n, 3) points -> (n, 3, 9, 9) float32 transfer (the module docstring's field)."""
    rng = np.random.default_rng(3)
    M = rng.normal(0.0, 1.0, (3, 9, 9))
    colour = np.array([1.0, 0.8, 0.6])
    a = 0.6 + 0.3 * np.sin(1.7 * x[:, 0] + 0.3) * np.cos(1.3 * x[:, 1]) + 0.2 * x[:, 2]
    b = 0.05 * np.cos(2.5 * x[:, 2] + 2.0 * x[:, 0])
    bump = 0.4 * np.exp(-np.sum((x - BUMP) ** 2, axis=1) / 0.05)
    eye = np.eye(9)[None, None]
    T = (a[:, None, None, None] * colour[None, :, None, None] + bump[:, None, None, None]) * eye
    return (T + b[:, None, None, None] * M[None]).astype(np.float32)


@pytest.fixture(scope="module")
def samples():
    from prtkit.volume.samples import VolumeSamples

    ax = [np.arange(lo, hi + 1e-9, 0.1) for lo, hi in zip(*BOX)]
    g = np.stack(np.meshgrid(*ax, indexing="ij"), -1).reshape(-1, 3)
    n = len(g)
    return VolumeSamples(g, _field(g), 3, 3, np.zeros(n), np.zeros((n, 1, 1, 2)), 1.0)


#: The options the page is checked with: two RGB levels (the finer sparse), luminance finer levels with CPCA
#: and half floats, and a single slice with its derivative out of the slice.
VARIANTS = {
    "levels": dict(levels=2, coarse=4, threshold=0.05),
    "luma-pca-half": dict(levels=2, coarse=4, threshold=0.05, luma_fine=True, pca=(4, 4), precision="float16"),
    "slice": dict(levels=2, coarse=4, threshold=0.05, slice_y=0.6, slab=2.0),
}


@pytest.fixture(scope="module")
def prvs(samples):
    from prtkit.volume.prv import fit_prv

    out = {k: fit_prv(samples, progress=False, **kw) for k, kw in VARIANTS.items()}
    for k, prv in out.items():                  # the finer level is sparse, so the page's binary search is used
        assert len(prv.levels) == 2 and prv.levels[1].active is not None
        assert 0 < prv.levels[1].rows < prv.levels[1].grid.n, k
    lp = out["luma-pca-half"].levels
    assert lp[1].luma and lp[0].pca is not None and lp[0].pca.weights.dtype == np.float16
    assert all(lv.slope is not None for lv in out["slice"].levels)
    return out


def _serve(bunny, probes, prv, name):
    from prtkit.viewer import build_payload, make_server
    from prtkit.viewer.payload_prv import add_prv

    _, prt, _ = bunny
    p = build_payload(prt, name="scene.prt", probes=probes, compress=False, show_progress=False)
    add_prv(p, prv, prt, name="bunny.prt", start=AT, scale=SCALE, volume_name=name)
    srv = make_server(p)
    threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.1}, daemon=True).start()
    return srv, f"http://127.0.0.1:{srv.server_address[1]}/", p


def _points(prv, n=200, seed=5):
    """Random points in and around the box (some outside: clamped), float32 as the page holds them."""
    rng = np.random.default_rng(seed)
    b = np.asarray(prv.bounds)
    pts = rng.uniform(b[0] - 0.3, b[1] + 0.3, (n, 3))
    pts[: n // 4] = BUMP + rng.normal(0, 0.15, (n // 4, 3))       # where the sparse finer level has points
    return pts.astype(np.float32).astype(np.float64)


@pytest.mark.parametrize("variant", list(VARIANTS))
def test_glsl_query_matches_the_python_prv(variant, drive, bunny, probes, prvs, page_errors):
    """three-prt's GLSL `incidentSH` for a PRV (read back from a float target) against `PRV.radiance_at` and
    the lit analytic gradient at random points: < 1e-5 of the largest value, for the values and the gradients."""
    prv = prvs[variant]
    srv, url, _ = _serve(bunny, probes, prv, f"{variant}.prv")
    pts = _points(prv)
    n2 = prv.order_out ** 2
    js = f"""
const v = window.prtViewer.viewer, m = window.prtViewer.volume;
await v.setProbe('uffizi');
m.shading.update(v.light);
const pass = m.queryPass({pts.reshape(-1).tolist()});
const k = [];
for (let i = 0; i < {4 * n2}; i++) k.push(Array.from(pass.read(i)));
pass.dispose();
return {{light: Array.from(v.light), k, n: m.grid.n, probes: m.probes === null}};"""
    try:
        out = drive({"url": url, "width": 320, "height": 240, "steps": [{"eval": js}]})
    finally:
        srv.shutdown()
        srv.server_close()
    assert page_errors(out) == []
    res = out["results"][0]
    assert res["n"] == sum(lv.rows for lv in prv.levels) and res["probes"]
    light = np.asarray(res["light"]).reshape(-1, 3)[: prv.order_in ** 2]
    page = np.asarray(res["k"]).reshape(4, n2, len(pts), 3).transpose(2, 0, 1, 3)      # (q, 1 + 3, n2, 3)
    T, G = prv.transfer_and_gradient_at(pts)
    L = np.einsum("qcoi,ic->qoc", T, light)
    dL = np.einsum("qacoi,ic->qaoc", G, light)
    for what, got, ref in (("radiance", page[:, 0], L), ("gradient", page[:, 1:], dL)):
        err = np.abs(got - ref).max() / np.abs(ref).max()
        print(f"GLSL PRV query ({variant}) vs prtkit.volume.prv, {what}: max abs error {err:.2e} of the largest")
        assert err < 1e-5, (variant, what, err)


def test_object_lit_by_the_prv_matches_the_cpu_renderer(drive, bunny, probes, prvs, cpu_ref, decode_linear,
                                                         page_errors, moving_object):
    """The page's object pixels against the CPU path at the same place: < 2% mean abs. difference, upright and
    turned; lit from the centre only (no gradient term) the page is further off, so the comparison can fail;
    turning the sky relights the PRV's control points once."""
    from prtkit.sh import euler_to_matrix

    prv = prvs["levels"]
    _, obj, _ = bunny
    srv, url, payload = _serve(bunny, probes, prv, "scene.prv")
    light = np.asarray(next(p for p in payload.manifest["probes"] if p["id"] == "sky")["sh"])
    R = euler_to_matrix(50, 20, 0)
    cases = [(AT, None), (AT, R)]
    mo = moving_object((0.3, 0.25, 1.1), SCALE, W, H)
    try:
        out = drive({"url": url, "width": 480, "height": 360, "steps": [mo.read(c, r) for c, r in cases] + [
            mo.read(AT, None, "m.setGradients(false); m.setRotation([1, 0, 0, 0, 1, 0, 0, 0, 1]);"),
            {"eval": "const v = window.prtViewer.viewer, s = window.prtViewer.volume.grid, r0 = s.relights;\n"
                     "v.setLightRotation([0, 0, 1, 0, 1, 0, -1, 0, 0]); v.renderOnce();\n"     # the sky turned
                     "return {relights: r0, turned: s.relights - r0, "
                     "panel: document.getElementById('panel').textContent};"}]})
    finally:
        srv.shutdown()
        srv.server_close()
    assert page_errors(out) == []
    res = out["results"]
    for (centre, rot), r in zip(cases, res):
        rgb, alpha = decode_linear(r)
        ref, ref_alpha = mo.reference(obj, prv, light, centre, rot)
        err, n_pix = cpu_ref.rel_mad(rgb, alpha, ref, ref_alpha)
        assert n_pix > 0.05 * W * H, f"the bunny covers too few pixels ({n_pix})"
        print(f"PRV mode, page vs CPU at {centre}{' turned' if rot is not None else ''}: "
              f"{100 * err:.3f}% over {n_pix} pixels")
        assert err < 0.02, f"{centre}: {100 * err:.2f}% mean abs. difference"
    rgb, alpha = decode_linear(res[len(cases)])
    ref, ref_alpha = mo.reference(obj, prv, light, AT)
    e_centre, _ = cpu_ref.rel_mad(rgb, alpha, ref, ref_alpha)
    print(f"PRV mode, page lit from the centre only vs CPU with gradients: {100 * e_centre:.2f}%")
    assert e_centre > 0.02, e_centre
    info = res[len(cases) + 1]
    # the PRV was relit for the sky, and once more when the sky was turned
    assert info["relights"] >= 1 and info["turned"] == 1 and "B-spline levels" in info["panel"], info


def test_cli_prv_view_dispatch_and_bad_input(bunny, prvs, tmp_path, capsys):
    """`prtkit view --volume X.prv --object`: a .prv is read into the PRV payload (the command's own code path);
    a PRV already lit by one sky and a broken .prv get one line naming the file and exit 2."""
    from prtkit.cli.main import main
    from prtkit.cli.view_cmd import _moving_object
    from prtkit.io.prtfile import load_prt
    from prtkit.viewer import build_payload
    from prtkit.viewer.probes import analytic_sky
    from prtkit.volume.prv.store import save_prv

    path, prt, _ = bunny
    good = save_prv(tmp_path / "scene.prv", prvs["slice"])
    add = _moving_object(load_prt(path), good, path, "0.1,0.6,0", SCALE)
    p = add(build_payload(prt, name="scene.prt", probes=[analytic_sky(3)], compress=False, show_progress=False))
    vm = p.manifest["volume"]
    assert vm["layout"] == "prv" and vm["sliceY"] == 0.6 and len(vm["levels"]) == 2
    assert vm["levels"][1]["slope"] is not None and p.manifest["object"]["start"] == [0.1, 0.6, 0.0]

    lit = save_prv(tmp_path / "lit.prv", prvs["levels"].relight(np.asarray(analytic_sky(3)["sh"])))
    broken = tmp_path / "broken.prv"
    broken.write_bytes(b"PK\x03\x04 garbage")
    for vol, expect in [(lit, "lit.prv: this PRV is already lit by one sky"), (broken, "broken.prv")]:
        assert main(["view", str(path), "--volume", str(vol), "--object", str(path)]) == 2, vol
        err = capsys.readouterr().err
        assert err.startswith("prtkit: error: ") and expect in err and err.count("\n") == 1, (vol, err)


def _sphere_hits(cam, centres, radius):
    """Per pixel (row-major, row 0 at the top): the nearest sphere a primary ray hits (-1: none) and the unit
    normal there, by the ray-sphere quadratic |o + t d - c|^2 = r^2."""
    o, d = (np.asarray(a, np.float64) for a in cam.rays())
    best = np.full(len(d), np.inf)
    idx = np.full(len(d), -1)
    for k0 in range(0, len(centres), 64):
        c = centres[k0:k0 + 64]
        oc = o[:1] - c                                                   # (k, 3): one eye for every ray
        b = d @ oc.T                                                     # (q, k)
        disc = b * b - (np.einsum("kj,kj->k", oc, oc) - radius ** 2)[None]
        t = np.where(disc >= 0, -b - np.sqrt(np.maximum(disc, 0)), np.inf)
        t[t <= 0] = np.inf
        j = np.argmin(t, axis=1)
        tj = t[np.arange(len(d)), j]
        closer = tj < best
        best[closer], idx[closer] = tj[closer], k0 + j[closer]
    hit = idx >= 0
    n = np.zeros_like(d)
    n[hit] = (o[hit] + best[hit, None] * d[hit] - centres[idx[hit]]) / radius
    return idx, n, d


def test_show_control_points_per_level(drive, bunny, probes, prvs, decode_linear, page_errors, tmp_path):
    """'show control points, level i' draws that level's stored control points as spheres where they project
    (the page's covered pixels against a CPU ray cast of the same spheres), each shaded as a white diffuse sphere
    lit by the spline at its centre: E(n) / pi with E = PRV.irradiance_at(centre, n) under the page's sky, at the
    pixels facing the camera (Gouraud shading of a 16 x 12 sphere: a few per cent)."""
    from prtkit.render.camera import look_at
    from prtkit.volume.prv import PRV

    prv = prvs["levels"]
    srv, url, payload = _serve(bunny, probes, prv, "scene.prv")
    light = np.asarray(next(p for p in payload.manifest["probes"] if p["id"] == "sky")["sh"])
    w, h = 320, 240
    cam = look_at((0.25, 1.05, 1.55), (0.1, 0.55, 0.0), fov=40.0, width=w, height=h)
    read = f"v.setCamera({cam.eye.tolist()}, {cam.target.tolist()}, {cam.up.tolist()}, {cam.fov});\n" \
           f"return v.readLinear({w}, {h});"
    head = """const v = window.prtViewer.viewer, m = window.prtViewer.volume;
v.bgMesh.visible = false; v.prtMesh.visible = false; m.object.visible = false;
await v.setProbe('sky');"""
    click = "document.getElementById('prvControlPoints{}').click();"
    steps = [{"eval": head + read},
             {"eval": head + click.format(0) + read},
             {"eval": head + click.format(0) + click.format(1) + read},
             {"screenshot": str(tmp_path / "control_points.png")},
             {"eval": "const m = window.prtViewer.volume; return {n: m.controlPoints.map((c) => c.count), "
                      "r: m.controlPoints.map((c) => c.geometry.parameters.radius), "
                      "labels: Array.from(document.querySelectorAll('#panel label')).map((l) => l.textContent)};"}]
    try:
        out = drive({"url": url, "width": w, "height": h, "steps": steps})
    finally:
        srv.shutdown()
        srv.server_close()
    assert page_errors(out) == []
    res = out["results"]
    info = res[4]
    assert info["n"] == [lv.rows for lv in prv.levels], info
    assert "show control points, level 1" in info["labels"], info["labels"]
    _, off = decode_linear(res[0])
    assert (off > 0.5).sum() == 0                           # nothing drawn with the toggles off
    for level, r in ((0, res[1]), (1, res[2])):
        rgb, alpha = decode_linear(r)
        lv = prv.levels[level]
        centres = lv.grid.greville()[lv.active] if lv.active is not None else lv.grid.greville()
        idx, nrm, d = _sphere_hits(cam, centres, info["r"][level])
        page = alpha.reshape(-1) > 0.5
        cpu = idx >= 0
        iou = (page & cpu).sum() / max((page | cpu).sum(), 1)
        assert cpu.sum() > 200 and iou > 0.8, (level, int(cpu.sum()), int(page.sum()), iou)
        front = cpu & page & (np.einsum("ij,ij->i", nrm, -d) > np.cos(np.radians(50)))
        ref = prv.irradiance_at(centres[idx[front]], nrm[front], light) / np.pi
        got = rgb.reshape(-1, 3)[front]
        err = np.abs(got - ref).mean() / np.abs(ref).mean()
        print(f"control points, level {level}: {int(cpu.sum())} pixels covered (IoU with the CPU ray cast "
              f"{iou:.3f}), colour vs the spline's irradiance at {int(front.sum())} front pixels: {100 * err:.2f}% "
              "mean abs. difference")
        assert err < 0.03, (level, err)
        if level == 1:     # the colour is the whole spline's, not the sparse level's own residual
            alone = PRV(prv.order_in, prv.order_out, prv.channels, prv.bounds, [lv])
            wrong = alone.irradiance_at(centres[idx[front]], nrm[front], light) / np.pi
            assert np.abs(got - wrong).mean() / np.abs(ref).mean() > 0.5
