"""The viewer's volume mode (`prtkit view SCENE.prt --volume SCENE.vol --object OBJECT.prt`): a PRT bunny moved
through the Godot living room, lit by the room's probe volume, in headless Chromium (software WebGL2).

Reference: `prtkit render --object`'s code path (prtkit.render.dynamic.object_exit_radiance, the Python volume
query, shaded by prtkit's ray-cast renderer) at the same position and camera. The volume is a real bake of the
room (interreflected surfaces, 3 gradients, depth moments), the object a real shadowed bake of the bunny.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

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
    from prtkit.viewer import build_payload, make_server
    from prtkit.viewer.payload_volume import add_volume

    prt, vol, obj, _ = room
    p = build_payload(prt, name="room.prt", probes=probes, compress=False, show_progress=False)
    add_volume(p, vol, obj, name="bunny.prt", start=LIT, scale=SCALE)
    srv = make_server(p)
    import threading

    threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.1}, daemon=True).start()
    yield f"http://127.0.0.1:{srv.server_address[1]}/", p
    srv.shutdown()
    srv.server_close()


def _camera(centre):
    from prtkit.render.camera import look_at

    c = np.asarray(centre, float)
    return look_at(c + np.array([0.6, 0.5, 2.2]), c, fov=35.0, width=W, height=H)


class _ObjectOnly:
    """The placed object alone, as a vertex bake for the renderer's View."""

    sample_kind = "vertices"

    def __init__(self, world, faces):
        self.mesh_vertices = np.asarray(world, np.float32)
        self.mesh_faces = np.asarray(faces, np.int32)
        self.n_samples = len(world)


def _reference(obj, vol, light, centre, R=None):
    from prtkit.render.dynamic import object_exit_radiance, place_object
    from prtkit.render.renderer import View

    world, R = place_object(obj, centre, SCALE, R)
    rad = object_exit_radiance(obj, vol, light, centre, R, world)
    view = View(_ObjectOnly(world, obj.mesh_faces), _camera(centre), spp=1)
    return view.shade(rad), view.alpha


def _read(centre, R=None, extra: str = "") -> dict:
    cam = _camera(centre)
    rot = "" if R is None else f"m.setRotation({json.dumps(np.asarray(R, float).reshape(-1).tolist())});"
    return {"eval": f"""
const v = window.prtViewer.viewer, m = window.prtViewer.volume;
v.bgMesh.visible = false; v.prtMesh.visible = false;
await v.setProbe('sky');
{rot}
m.setPosition({list(centre)});
{extra}
v.setCamera({cam.eye.tolist()}, {cam.target.tolist()}, {cam.up.tolist()}, {cam.fov});
return v.readLinear({W}, {H});"""}


def test_object_in_the_volume_matches_the_cpu_renderer_and_darkens_in_shadow(drive, volume_url, room, cpu_ref,
                                                                           decode_linear, page_errors):
    """The page's object pixels against `prtkit render --object`'s shading at the same place: < 2% mean abs.
    difference, in the sun-lit courtyard, inside the house and turned; and moving it inside darkens it."""
    from prtkit.sh import euler_to_matrix

    url, payload = volume_url
    prt, vol, obj, _ = room
    light = np.asarray(next(p for p in payload.manifest["probes"] if p["id"] == "sky")["sh"])
    R = euler_to_matrix(50, 20, 0)
    cases = [(LIT, None), (SHADE, None), (LIT, R)]
    out = drive({"url": url, "width": 480, "height": 360, "steps": [_read(c, r) for c, r in cases] + [
        {"eval": "const m = window.prtViewer.volume; return {n: m.grid.n, relights: m.grid.relights, "
                 "mode: !!m, pos: m.position};"}]})
    assert page_errors(out) == []
    res = out["results"]
    assert res[-1]["mode"] and res[-1]["n"] == vol.samples.n
    means = []
    for (centre, rot), r in zip(cases, res):
        rgb, alpha = decode_linear(r)
        ref, ref_alpha = _reference(obj, vol, light, centre, rot)
        err, n_pix = cpu_ref.rel_mad(rgb, alpha, ref, ref_alpha)
        assert n_pix > 0.05 * W * H, f"{centre}: the bunny covers too few pixels ({n_pix})"
        print(f"volume mode, page vs CPU at {centre}{' turned' if rot is not None else ''}: "
              f"{100 * err:.3f}% over {n_pix} pixels")
        assert err < 0.02, f"{centre}: {100 * err:.2f}% mean abs. difference"
        means.append(float(rgb[alpha > 0.5].mean()))
    lit, shade, _ = means
    print(f"object mean radiance: courtyard {lit:.4f}, inside the house {shade:.4f} ({lit / shade:.1f}x)")
    assert shade < 0.25 * lit, (lit, shade)
