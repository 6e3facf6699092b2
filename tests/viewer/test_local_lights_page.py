"""The viewer's local-light sliders (issue #18) in headless Chromium against prtkit's CPU renderer.

A light-map bake of a small room with two lights (prtkit.bake.local_lights), compressed jointly
(prtkit.compress.lightmaps), is served by `prtkit view`'s server from prtkit.viewer.payload_lights. The page's
linear readback under slider settings must match the CPU renderer of the same compressed maps under the same
scales; a light at 0 must vanish from the picture, and a slider's colour must tint it.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

W, H = 200, 150


@pytest.fixture(scope="module")
def room_maps():
    from prtkit.bake.local_lights import bake_light_maps
    from prtkit.compress.lightmaps import compress_light_maps
    from prtkit.scene import Scene, object_from_arrays
    from prtkit.scene.local_lights import lights_from_spec
    from prtkit.scene.shapes import box_mesh

    v, f, _ = box_mesh((4.0, 2.0, 4.0), 8, inward=True)
    room = object_from_arrays("room", v + [0, 1, 0], f, albedo=[0.7, 0.6, 0.5])
    v, f, _ = box_mesh((0.6, 0.8, 0.6), 4)
    block = object_from_arrays("block", v + [0.2, 0.4, -0.3], f, albedo=0.8)
    lights = lights_from_spec([
        {"name": "lamp", "kind": "point", "position": [-1.0, 1.4, 0.8], "power": 6, "color": [1, 0.7, 0.4]},
        {"name": "panel", "kind": "quad", "corner": [0.4, 1.95, -1.2], "edge1": [0.8, 0, 0],
         "edge2": [0, 0, 0.8], "radiance": [0.4, 0.6, 1.0]}], "test")
    lm = bake_light_maps(Scene([room, block], lights=lights), bounces=2, rays=64, area_samples=16, progress=False)
    return compress_light_maps(lm, clusters=16, vectors=4)


@pytest.fixture(scope="module")
def lights_url(room_maps):
    from prtkit.viewer import make_server
    from prtkit.viewer.payload_lights import build_light_payload

    import threading

    srv = make_server(build_light_payload(room_maps, name="room.prtlc"))
    threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.1}, daemon=True).start()
    yield f"http://127.0.0.1:{srv.server_address[1]}/"
    srv.shutdown()
    srv.server_close()


def _step(cam, settings):
    sets = "\n".join(f"ll.set({json.dumps(n)}, {s}, {json.dumps(t)});" for n, s, t in settings)
    return {"eval": f"""
const v = window.prtViewer.viewer;
const ll = v.localLights;
{sets}
v.setCamera({cam.eye.tolist()}, {cam.target.tolist()}, {cam.up.tolist()}, {cam.fov});
return v.readLinear({W}, {H});"""}


def test_sliders_relight_like_the_cpu_renderer(drive, cpu_ref, lights_url, room_maps, page_errors, decode_linear):
    from prtkit.compress.lightmaps import light_map_radiance
    from prtkit.render.camera import look_at

    cam = look_at([1.6, 1.4, 1.9], [-0.3, 0.7, -0.5], fov=70.0, width=W, height=H)
    cases = [[("lamp", 1, [1, 1, 1]), ("panel", 1, [1, 1, 1])],
             [("lamp", 0, [1, 1, 1]), ("panel", 2.5, [1, 1, 1])],
             [("lamp", 1.5, [1, 0.2, 0.2]), ("panel", 0, [1, 1, 1])]]
    steps = [{"eval": "return window.prtViewer.viewer.localLights.lights.map((l) => l.name);"}]
    steps += [_step(cam, c) for c in cases]
    steps.append({"eval": "return [...document.querySelectorAll('#localLights input[type=range]')]"
                          ".map((e) => e.dataset.light);"})
    out = drive({"url": lights_url, "width": 480, "height": 360, "steps": steps})
    assert page_errors(out) == []
    res = out["results"]
    assert res[0] == ["lamp", "panel"] and res[-1] == ["lamp", "panel"]
    images = [decode_linear(r) for r in res[1:1 + len(cases)]]
    for case, (rgb, alpha) in zip(cases, images):
        scales = np.array([[s * c for c in t] for _, s, t in case])
        ref, ref_alpha = cpu_ref.image(room_maps, light_map_radiance(room_maps, scales), cam)
        err, n_pix = cpu_ref.rel_mad(rgb, alpha, ref, ref_alpha)
        print(f"page vs CPU renderer, {case}: {100 * err:.3f}% over {n_pix} pixels")
        assert n_pix > 0.5 * W * H and err < 0.02, (case, err)
    # the sliders really change the picture: the two lights light different places, a red tint is red
    (a, _), (b, _), (c, _) = images
    assert np.abs(a - b).mean() > 0.1 * np.abs(a).mean()
    assert c[..., 0].mean() > 3 * c[..., 2].mean()
