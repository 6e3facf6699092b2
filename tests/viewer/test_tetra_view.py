"""The viewer's volume mode on an adaptive (tetrahedral) volume: a PRT bunny in the Godot living room, lit by the
room's adaptive probe volume (`prtkit volume bake --adaptive`), looked up on the page's CPU once per frame
(three-prt's ProbeTetra) as Unity's light probes are, in headless Chromium (software WebGL2).

References: prtkit.volume.Volume's own query on the TetLayout (scipy's Delaunay point location and barycentric
weights) for the page's query, and `prtkit render --object`'s shading (prtkit.render.dynamic.object_exit_radiance
shaded by the ray caster) for the object's pixels, as tests/viewer/test_volume_view.py does for the grid.
"""

from __future__ import annotations

import numpy as np
import pytest

from .conftest import served

W, H = 200, 160
SCALE = 0.1
#: Out in the courtyard under the open sky, and inside the house under its roof (test_volume_view.py's places).
LIT = (0.0, 1.5, 10.0)
SHADE = (0.3, 1.5, 0.0)


@pytest.fixture(scope="module")
def tet_room(data_dir):
    """(scene PRTData, adaptive Volume, object PRTData): a coarse 2-unit grid refined once near the walls."""
    from prtkit.bake import bake
    from prtkit.bake.exitance import exit_transfer
    from prtkit.scene import load_scene
    from prtkit.volume import TetLayout, bake_volume

    scene = load_scene(data_dir / "scenes" / "godot_living_room.glb")
    ex = exit_transfer(scene, mode="interreflected", bounces=1, order=3, rays=64, progress=False)
    vol = bake_volume(None, exitance=ex, bounds=((-5, -1.5, -2.5), (5, 4, 12)), spacing=2.0, rays=256,
                      adaptive=True, gradients=3, progress=False)
    assert isinstance(vol.layout, TetLayout)
    prt = bake(scene, order=3, rays=32, mode="shadowed", progress=False)
    obj = bake(data_dir / "meshes" / "bunny.ply", order=3, rays=64, mode="shadowed", progress=False)
    return prt, vol, obj


@pytest.fixture(scope="module")
def tet_url(tet_room, probes):
    from prtkit.viewer import build_payload
    from prtkit.viewer.payload_volume import add_volume

    prt, vol, obj = tet_room
    p = build_payload(prt, name="room.prt", probes=probes, compress=False, show_progress=False)
    add_volume(p, vol, obj, name="bunny.prt", start=LIT, scale=SCALE)
    with served(p) as url:
        yield url, p


def test_tetra_query_matches_the_python_volume(drive, tet_url, tet_room, page_errors):
    """ProbeTetra.query (what lights the moving object, once per frame) against prtkit.volume.Volume on the
    TetLayout at 100 random points, some outside the box (clamped): the Hermite-like blend with visibility
    weights and the blended gradients, then without the visibility test; within 1e-5 of the largest value.
    A query that took the tetrahedron beside the right one would be off by far more (checked below)."""
    from prtkit.volume import radiance_probes

    url, payload = tet_url
    _, vol, _ = tet_room
    rng = np.random.default_rng(3)
    b = vol.bounds
    pts = rng.uniform(b[0] - 0.5, b[1] + 0.5, (100, 3))
    n2, g = vol.samples.order_out ** 2, vol.samples.gradients.shape[1]
    js = f"""
const v = window.prtViewer.viewer, m = window.prtViewer.volume;
await v.setProbe('uffizi');
const out = {{light: Array.from(v.light), n: m.grid.n, tets: m.grid.nTets, perVertexQuery: m.shading.perVertexQuery,
             probes: m.probes.count}};
const pts = {pts.reshape(-1).tolist()};
const L = new Float32Array({n2 * 3}), dL = new Float32Array({g * n2 * 3});
for (const vis of [true, false]) {{
  m.setVisibility(vis);
  const c = [];
  for (let q = 0; q < pts.length / 3; q++) {{
    m.grid.query(pts.slice(3 * q, 3 * q + 3), L, dL);
    c.push(Array.from(L).concat(Array.from(dL)));
  }}
  out[vis ? 'vis' : 'plain'] = c;
}}
m.setVisibility(true);
return out;"""
    out = drive({"url": url, "width": 320, "height": 240, "steps": [{"eval": js}]})
    assert page_errors(out) == []
    res = out["results"][0]
    assert res["n"] == vol.samples.n and res["probes"] == vol.samples.n
    assert res["perVertexQuery"] is False            # the object is lit from the CPU query's uniforms
    light = np.asarray(res["light"]).reshape(-1, 3)[:vol.samples.order_in ** 2]
    for key, vis in (("vis", True), ("plain", False)):
        page = np.asarray(res[key]).reshape(len(pts), 1 + g, n2, 3)
        L = vol.radiance_at(pts, light, visibility=vis)
        dL = np.stack([radiance_probes(vol.gradient_at(pts, visibility=vis)[:, a], light) for a in range(g)], 1)
        ref = np.concatenate([L[:, None], dL], axis=1)
        err = np.abs(page - ref).max() / np.abs(ref).max()
        print(f"ProbeTetra.query vs prtkit.volume ({key}, {res['tets']} tets): max abs error {err:.2e} "
              "of the largest value")
        assert err < 1e-5, (key, err)
    # the same points in the wrong tetrahedron (each point's first non-flat neighbour across a face) give a large error, so
    # the comparison above sees a wrong lookup
    lay = vol.layout
    p = np.clip(pts, b[0], b[1])
    tri = lay._tri
    s = tri.find_simplex(p, tol=1e-9)
    nb = tri.neighbors[s]
    wrong = np.array([next(t for t in row if t >= 0 and np.isfinite(tri.transform[t]).all()) for row in nb])
    T = tri.transform[wrong]
    bw = np.einsum("qij,qj->qi", T[:, :3], p - T[:, 3])
    w = np.concatenate([bw, 1 - bw.sum(1, keepdims=True)], 1)
    w = np.clip(w, 0, None)
    w /= w.sum(1, keepdims=True)
    E = np.einsum("qc,qcij->qij", w, vol.samples.transfer[tri.simplices[wrong]][:, :, 0])
    right = vol.transfer_at(p, visibility=False, gradients=False)[:, 0]
    wrong_err = np.abs(E - right)[..., 0].max() / np.abs(right[..., 0]).max()
    diff = np.abs(np.asarray(res["vis"]) - np.asarray(res["plain"])).max() / np.abs(ref).max()
    print(f"visibility test on against off: {diff:.2e} of the largest value")
    assert diff > 0.01, diff                         # the test changes the answer, so the comparison sees it
    print(f"the neighbouring tetrahedron's blend instead: {wrong_err:.2e} of the largest value")
    assert wrong_err > 1e-3, wrong_err


def test_object_in_the_tetra_volume_matches_the_cpu_renderer_and_darkens_in_shadow(
        drive, tet_url, tet_room, cpu_ref, decode_linear, page_errors, moving_object, tmp_path):
    """The page's object pixels against `prtkit render --object`'s shading of the same adaptive volume at the
    same place: < 2% mean abs. difference in the courtyard and inside the house; inside it is much darker; the
    probe display draws every probe."""
    url, payload = tet_url
    _, vol, obj = tet_room
    light = np.asarray(next(p for p in payload.manifest["probes"] if p["id"] == "sky")["sh"])
    mo = moving_object((0.6, 0.5, 2.2), SCALE, W, H)
    shot = tmp_path / "tetra_probes.png"
    show = """
const v = window.prtViewer.viewer, m = window.prtViewer.volume;
v.bgMesh.visible = true; v.prtMesh.visible = true;
v.setCamera([9, 9, 20], [0, 1, 5], [0, 1, 0], 50);
document.getElementById('volumeProbes').click();
v.renderOnce();
return {visible: m.probes.visible, count: m.probes.count};"""
    out = drive({"url": url, "width": 480, "height": 360, "steps": [mo.read(LIT), mo.read(SHADE),
                                                                    {"eval": show}, {"screenshot": str(shot)}]})
    assert page_errors(out) == []
    res = out["results"]
    means = []
    for centre, r in zip((LIT, SHADE), res):
        rgb, alpha = decode_linear(r)
        ref, ref_alpha = mo.reference(obj, vol, light, centre)
        err, n_pix = cpu_ref.rel_mad(rgb, alpha, ref, ref_alpha)
        assert n_pix > 0.05 * W * H, f"{centre}: the bunny covers too few pixels ({n_pix})"
        print(f"tetra volume mode, page vs CPU at {centre}: {100 * err:.3f}% over {n_pix} pixels")
        assert err < 0.02, f"{centre}: {100 * err:.2f}% mean abs. difference"
        means.append(float(rgb[alpha > 0.5].mean()))
    lit, shade = means
    print(f"object mean radiance: courtyard {lit:.4f}, inside the house {shade:.4f} ({lit / shade:.1f}x)")
    assert shade < 0.4 * lit, (lit, shade)             # measured 3.3x darker
    assert res[2] == {"visible": True, "count": vol.samples.n}
