"""The viewer's volume mode (`prtkit view SCENE.prt --volume SCENE.vol --object OBJECT.prt`): a PRT bunny moved
through the Godot living room, lit by the room's probe volume, in headless Chromium (software WebGL2).

Reference: `prtkit render --object`'s code path (prtkit.render.dynamic.object_exit_radiance, the Python volume
query, shaded by prtkit's ray-cast renderer) at the same position and camera. The volume is a real bake of the
room (interreflected surfaces, 3 gradients, depth moments), the object a real shadowed bake of the bunny.
"""

from __future__ import annotations

import numpy as np
import pytest

from .conftest import served

W, H = 200, 160
#: Object scale (the bunny is ~10 units tall) and two centres: out in the courtyard under the open sky, and
#: inside the house behind the window wall, under its roof.
SCALE = 0.1
LIT = (0.0, 1.5, 10.0)
SHADE = (0.3, 1.5, 0.0)


@pytest.fixture(scope="module")
def room(data_dir, tmp_path_factory):
    """(scene PRTData, Volume, object PRTData, folder with room.prt / room.vol / bunny.prt)."""
    from prtkit.bake import bake
    from prtkit.bake.exitance import exit_transfer
    from prtkit.io.prtfile import save_prt
    from prtkit.scene import load_scene
    from prtkit.volume import bake_volume
    from prtkit.volume.store import save_volume

    d = tmp_path_factory.mktemp("room")
    scene = load_scene(data_dir / "scenes" / "godot_living_room.glb")
    ex = exit_transfer(scene, mode="interreflected", bounces=1, order=3, rays=64, progress=False)
    vol = bake_volume(None, exitance=ex, bounds=((-5, -1.5, -2.5), (5, 4, 12)), spacing=1.0, rays=256,
                      gradients=3, progress=False)
    prt = bake(scene, order=3, rays=32, mode="shadowed", progress=False)
    obj = bake(data_dir / "meshes" / "bunny.ply", order=3, rays=64, mode="shadowed", progress=False)
    save_prt(d / "room.prt", prt)
    save_volume(d / "room.vol", vol)
    save_prt(d / "bunny.prt", obj)
    return prt, vol, obj, d


@pytest.fixture(scope="module")
def volume_url(room, probes):
    from prtkit.viewer import build_payload
    from prtkit.viewer.payload_volume import add_volume

    prt, vol, obj, _ = room
    p = build_payload(prt, name="room.prt", probes=probes, compress=False, show_progress=False)
    add_volume(p, vol, obj, name="bunny.prt", start=LIT, scale=SCALE)
    with served(p) as url:
        yield url, p


def test_object_in_the_volume_matches_the_cpu_renderer_and_darkens_in_shadow(drive, volume_url, room, cpu_ref,
                                                                           decode_linear, page_errors, moving_object):
    """The page's object pixels against `prtkit render --object`'s shading at the same place: < 2% mean abs.
    difference, in the sun-lit courtyard, inside the house and turned; and moving it inside darkens it."""
    from prtkit.sh import euler_to_matrix

    url, payload = volume_url
    prt, vol, obj, _ = room
    light = np.asarray(next(p for p in payload.manifest["probes"] if p["id"] == "sky")["sh"])
    R = euler_to_matrix(50, 20, 0)
    cases = [(LIT, None), (SHADE, None), (LIT, R)]
    mo = moving_object((0.6, 0.5, 2.2), SCALE, W, H)
    out = drive({"url": url, "width": 480, "height": 360, "steps": [mo.read(c, r) for c, r in cases] + [
        {"eval": "const m = window.prtViewer.volume; return {n: m.grid.n, relights: m.grid.relights, "
                 "mode: !!m, pos: m.position};"},
        mo.read(LIT, None, "m.setGradients(false); m.setRotation([1, 0, 0, 0, 1, 0, 0, 0, 1]);")]})
    assert page_errors(out) == []
    res = out["results"]
    assert res[len(cases)]["mode"] and res[len(cases)]["n"] == vol.samples.n
    means = []
    for (centre, rot), r in zip(cases, res):
        rgb, alpha = decode_linear(r)
        ref, ref_alpha = mo.reference(obj, vol, light, centre, rot)
        err, n_pix = cpu_ref.rel_mad(rgb, alpha, ref, ref_alpha)
        assert n_pix > 0.05 * W * H, f"{centre}: the bunny covers too few pixels ({n_pix})"
        print(f"volume mode, page vs CPU at {centre}{' turned' if rot is not None else ''}: "
              f"{100 * err:.3f}% over {n_pix} pixels")
        assert err < 0.02, f"{centre}: {100 * err:.2f}% mean abs. difference"
        means.append(float(rgb[alpha > 0.5].mean()))
    lit, shade, _ = means
    # without the gradient term across the object the page no longer matches (so the comparison can fail)
    rgb, alpha = decode_linear(res[len(cases) + 1])
    ref, ref_alpha = mo.reference(obj, vol, light, LIT)
    e_centre, _ = cpu_ref.rel_mad(rgb, alpha, ref, ref_alpha)
    print(f"volume mode, page lit from the centre only vs CPU with gradients: {100 * e_centre:.2f}%")
    assert e_centre > 0.02, e_centre
    print(f"object mean radiance: courtyard {lit:.4f}, inside the house {shade:.4f} ({lit / shade:.1f}x)")
    assert shade < 0.25 * lit, (lit, shade)             # measured 4.3x darker


def test_drag_and_keys_move_the_object_and_probes_show(drive, volume_url, room, page_errors, tmp_path):
    """A left-drag that starts on the object moves it along the horizontal plane (the camera does not orbit);
    the arrow keys and PageUp move it by a quarter of the spacing; the probe display draws every probe."""
    _, vol, _, _ = room
    c = np.array(LIT)
    eye = c + np.array([0.0, 3.0, 4.0])
    setup = f"""
const v = window.prtViewer.viewer, m = window.prtViewer.volume;
document.getElementById('panel').style.display = 'none';
m.setPosition({c.tolist()});
v.setCamera({eye.tolist()}, {c.tolist()}, [0, 1, 0], 35);
v.renderOnce();
return {{pos: m.position, eye: v.stage.camera.position.toArray()}};"""
    after = "const v = window.prtViewer.viewer; return {pos: window.prtViewer.volume.position, " \
            "eye: v.stage.camera.position.toArray()};"
    keys = """
const m = window.prtViewer.volume, p0 = m.position;
for (const key of ['ArrowRight', 'ArrowRight', 'PageUp']) window.dispatchEvent(new KeyboardEvent('keydown', {key}));
return {p0, p1: m.position};"""
    shots = tmp_path / "probes.png"
    show = """
const v = window.prtViewer.viewer, m = window.prtViewer.volume;
v.setCamera([9, 9, 20], [0, 1, 5], [0, 1, 0], 50);
document.getElementById('volumeProbes').click();
v.renderOnce();
return {visible: m.probes.visible, count: m.probes.count};"""
    out = drive({"url": volume_url[0], "width": 480, "height": 360, "steps": [
        {"eval": setup}, {"drag": [240, 180, 330, 180]}, {"eval": after}, {"eval": keys}, {"eval": show},
        {"screenshot": str(shots)}]})
    assert page_errors(out) == []
    res = out["results"]
    start, moved, k, probes = res[0], res[2], res[3], res[4]
    d = np.subtract(moved["pos"], start["pos"])
    print(f"drag moved the object by {np.round(d, 3).tolist()}")
    assert d[0] > 0.3 and abs(d[1]) < 1e-6 and abs(d[2]) < 0.3 * d[0], d       # to the right, on the plane
    assert np.allclose(moved["eye"], start["eye"], atol=1e-6)                   # the drag did not orbit
    step = 0.25 * vol.layout.spacing[0]
    assert np.allclose(np.subtract(k["p1"], k["p0"]), [2 * step, step, 0], atol=1e-6)
    assert probes == {"visible": True, "count": vol.samples.n}


def test_glsl_query_matches_the_python_volume(drive, volume_url, room, page_errors):
    """three-prt's GLSL `incidentSH` (read back from a float target), and ProbeGrid.query (the same on the CPU,
    which lights the moving object once per frame), against prtkit.volume.Volume at random points, some outside
    the box (clamped) and some next to probes inside walls: the Hermite-like blend with visibility weights, and
    the blended gradients; then the same with the visibility test off."""
    from prtkit.volume import radiance_probes

    url, payload = volume_url
    _, vol, _, _ = room
    rng = np.random.default_rng(7)
    b = vol.bounds
    pts = rng.uniform(b[0] - 0.5, b[1] + 0.5, (300, 3))
    bad = vol.samples.positions[~vol.samples.valid]
    pts[:40] = bad[rng.choice(len(bad), 40)] + rng.normal(0, 0.3, (40, 3))
    n2, g = vol.samples.order_out ** 2, vol.samples.gradients.shape[1]
    js = f"""
const v = window.prtViewer.viewer, m = window.prtViewer.volume;
await v.setProbe('uffizi');
const out = {{light: Array.from(v.light)}};
for (const vis of [true, false]) {{
  m.setVisibility(vis);
  const pass = m.queryPass({pts.reshape(-1).tolist()});
  const k = [];
  for (let i = 0; i < {n2 * (1 + g)}; i++) k.push(Array.from(pass.read(i)));
  out[vis ? 'vis' : 'plain'] = k;
  pass.dispose();
  // the same query on the CPU (what the moving object's shading passes as uniforms, once per frame)
  const L = new Float32Array({n2 * 3}), dL = new Float32Array({g * n2 * 3}), pts = {pts.reshape(-1).tolist()}, c = [];
  for (let q = 0; q < pts.length / 3; q++) {{
    m.grid.query(pts.slice(3 * q, 3 * q + 3), L, dL);
    c.push(Array.from(L).concat(Array.from(dL)));
  }}
  out[vis ? 'cpuVis' : 'cpuPlain'] = c;
}}
m.setVisibility(true);
out.perVertexQuery = m.shading.perVertexQuery;
return out;"""
    out = drive({"url": url, "width": 320, "height": 240, "steps": [{"eval": js}]})
    assert page_errors(out) == []
    res = out["results"][0]
    light = np.asarray(res["light"]).reshape(-1, 3)[:vol.samples.order_in ** 2]
    for key, vis in (("vis", True), ("plain", False)):
        page = np.asarray(res[key]).reshape(1 + g, n2, len(pts), 3).transpose(2, 0, 1, 3)   # (q, 1 + g, n2, 3)
        L = vol.radiance_at(pts, light, visibility=vis)
        dL = np.stack([radiance_probes(vol.gradient_at(pts, visibility=vis)[:, a], light) for a in range(g)], 1)
        ref = np.concatenate([L[:, None], dL], axis=1)
        err = np.abs(page - ref).max() / np.abs(ref).max()
        print(f"GLSL query vs prtkit.volume ({key}): max abs error {err:.2e} of the largest value")
        assert err < 2e-4, (key, err)
        cpu = np.asarray(res["cpuVis" if vis else "cpuPlain"]).reshape(len(pts), 1 + g, n2, 3)
        err = np.abs(cpu - ref).max() / np.abs(ref).max()
        print(f"three-prt CPU query vs prtkit.volume ({key}): max abs error {err:.2e} of the largest value")
        assert err < 2e-4, (key, err)
    assert res["perVertexQuery"] is False          # the grid lights the object from the CPU query's uniforms
    # the visibility test changes the answer near the walls, so the comparison above sees it
    assert np.abs(np.asarray(res["vis"]) - np.asarray(res["plain"])).max() > 0.01 * np.abs(ref).max()


def test_cli_volume_mode_bad_input_exits_2_with_one_line(room, tmp_path, capsys):
    """`prtkit view --volume --object` mistakes: one line naming the option or file, exit 2, before any work."""
    from prtkit.cli.main import main
    from prtkit.volume.store import save_volume
    from prtkit.volume.tetra import TetLayout
    from prtkit.volume.volume import Volume

    prt, vol, obj, d = room
    # an adaptive (tetrahedral) volume whose tetrahedra name a probe it does not have
    n = vol.samples.n
    tets = Volume(vol.samples, TetLayout(vol.samples.positions, np.array([[0, 1, 2, n]]), vol.bounds))
    save_volume(tmp_path / "tets.vol", tets)
    broken = tmp_path / "broken.prt"
    broken.write_bytes(b"PK\x03\x04 garbage")
    scene, v, o = str(d / "room.prt"), str(d / "room.vol"), str(d / "bunny.prt")
    for args, expect in [(["view", scene, "--volume", v], "--volume and --object go together"),
                         (["view", scene, "--object", o], "--volume and --object go together"),
                         (["view", scene, "--volume", str(tmp_path / "none.vol"), "--object", o], "none.vol"),
                         (["view", scene, "--volume", v, "--object", str(broken)], "broken.prt"),
                         (["view", scene, "--volume", v, "--object", o, "--object-at", "1,2"], "--object-at"),
                         (["view", scene, "--volume", v, "--object", o, "--object-scale", "0"], "--object-scale"),
                         (["view", scene, "--volume", str(tmp_path / "tets.vol"), "--object", o], "tets.vol")]:
        assert main(args) == 2, args
        err = capsys.readouterr().err
        assert err.startswith("prtkit: error: ") and expect in err and err.count("\n") == 1, (args, err)
