"""The sun split (docs/sky.md) against Mitsuba 3 per pixel (issue #18): the bunny on its plane under the quarry
probe's real sun, both rendered through the same camera, compared over the object's pixels at orders 3 to 10.

prtkit: one interreflected bake at order 10 (one bounce), truncated to each order n (the order-n transfer is a
prefix of the order-10 one: same rays); the split image is `prtkit.render.sunsplit.split_image` (PRT of the
sky minus the sun's disk, windowed as every relit probe (relighting_coeffs, window "auto"), the sun's bounces
by PRT, its direct light by ray-traced shadows per primary ray), PRT alone the bake under the whole probe
(plain projection: the auto window, which must keep a probe with a sun non-negative, blurs it far more).
Mitsuba: the same smooth-shaded meshes under an `envmap` of the cut probe and a `directional` emitter of the
measured sun, path max_depth 3 (direct light and one bounce, as the bake), a box-filtered perspective sensor of
the same eye, target, up and vertical field of view. Mitsuba is rendered twice (two seeds) so its own noise
can be taken out: the error is the relative RMS beyond noise, sqrt(max(0, E|a - m|^2 - var_m)) / rms(m), with
m the mean of the two renders and var_m a quarter of E|r_1 - r_2|^2 (as tests/reference/test_mitsuba_rooms.py).
Pixels: covered in both pictures, one-pixel erosion of the silhouettes.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import trimesh

from prtkit.bake import bake
from prtkit.lighting import load_probe
from prtkit.lighting.envmap import sample_equirect
from prtkit.lighting.relighting import relighting_coeffs
from prtkit.lighting.sundisk import remove_sun
from prtkit.render.camera import look_at
from prtkit.render.renderer import View
from prtkit.render.source import radiance_of
from prtkit.render.sunsplit import split_image
from prtkit.scene.objects import Scene
from prtkit.scene.scenefile import object_from_arrays
from prtkit.scene.shapes import plane_mesh

from .conftest import diffuse, mitsuba_envmap_directions

W, H, SPP = 96, 72, 128
#: The issue's bound: met per pixel from order 5 with the plain projection of the cut sky, from order 8 with the
#: default relighting window (per vertex from order 5: test_mitsuba_sun_split.py).
TOL_SPLIT = 0.03


def _mitsuba_images(mi, objects, cut, sun, cam, tmp_path):
    env = sample_equirect(cut.pixels, mitsuba_envmap_directions(1024, 513).reshape(-1, 3)).reshape(513, 1024, 3)
    d = {"type": "scene", "integrator": {"type": "path", "max_depth": 3},
         "env": {"type": "envmap", "bitmap": mi.Bitmap(np.asarray(env, np.float32))},
         "sun": {"type": "directional", "direction": [float(x) for x in -sun.direction],
                 "irradiance": {"type": "rgb", "value": [float(x) for x in sun.irradiance]}},
         "sensor": {"type": "perspective", "fov": float(cam.fov), "fov_axis": "y",
                    "to_world": mi.ScalarTransform4f().look_at(origin=cam.eye.tolist(), target=cam.target.tolist(),
                                                               up=cam.up.tolist()),
                    "film": {"type": "hdrfilm", "width": W, "height": H, "pixel_format": "rgba",
                             "rfilter": {"type": "box"}},
                    "sampler": {"type": "independent", "sample_count": SPP}}}
    for k, o in enumerate(objects):
        path = tmp_path / f"split{k}.ply"
        trimesh.Trimesh(o.vertices, o.faces, vertex_normals=o.normals, process=False).export(path)
        d[f"m{k}"] = {"type": "ply", "filename": str(path), "face_normals": False, "bsdf": diffuse(o.albedo[0])}
    scene = mi.load_dict(d)
    return [np.asarray(mi.render(scene, seed=s), dtype=np.float64) for s in (1, 2)]


def test_sun_split_per_pixel_against_mitsuba(mitsuba_ref, data_dir, tmp_path):
    m = trimesh.load(data_dir / "meshes" / "bunny.ply", process=False)
    v = np.asarray(m.vertices, np.float64)
    v = (v - v.min(axis=0)) / np.ptp(v[:, 1])                       # height 1, standing on y = 0
    bunny = object_from_arrays("bunny", v, np.asarray(m.faces), albedo=(0.8, 0.78, 0.74))
    pv, pf, puv = plane_mesh((4.0, 4.0), 24)
    pv = pv + (0.5 * v[:, 0].max(), 0.0, 0.5 * v[:, 2].max())
    ground = object_from_arrays("ground", pv, pf, uvs=puv, albedo=(0.62, 0.42, 0.3), orient="keep")
    prt = bake(Scene(objects=[bunny, ground], name="bunny on a plane"), order=10, rays=256,
               mode="interreflected", bounces=1, progress=False)
    probe = load_probe(data_dir / "probes" / "quarry_01_1k.hdr")
    cut, sun = remove_sun(probe)
    centre = 0.5 * np.array([v[:, 0].max(), 1.0, v[:, 2].max()])
    cam = look_at(centre + np.array([1.6, 0.9, 2.2]), centre, fov=35.0, width=W, height=H)
    r1, r2 = _mitsuba_images(mitsuba_ref.mi, (bunny, ground), cut, sun, cam, tmp_path)
    view = View(prt, cam, spp=16)
    from scipy.ndimage import binary_erosion

    mask = binary_erosion((view.alpha > 0.99) & (r1[..., 3] > 0.99) & (r2[..., 3] > 0.99))
    assert mask.sum() > 0.3 * W * H
    ref = 0.5 * (r1[..., :3] + r2[..., :3])[mask]
    var = float(np.mean((r1[..., :3][mask] - r2[..., :3][mask]) ** 2)) / 4

    def beyond_noise(img):
        return float(np.sqrt(max(0.0, np.mean((img[mask] - ref) ** 2) - var) / np.mean(ref ** 2)))

    rows = {}
    for n in (3, 4, 5, 6, 8, 10):
        p = replace(prt, order=n, transfer=prt.transfer[:, :, :n * n].copy(),
                    bounces=prt.bounces[:, :, :, :n * n].copy())
        split = split_image(p, view, relighting_coeffs(cut, n), sun.direction, sun.irradiance, None, 1.0)
        plain = split_image(p, view, relighting_coeffs(cut, n, "none"), sun.direction, sun.irradiance, None, 1.0)
        alone = view.shade(radiance_of(p, relighting_coeffs(probe, n, "none")))
        alone_w = view.shade(radiance_of(p, relighting_coeffs(probe, n)))
        rows[n] = (beyond_noise(split), beyond_noise(plain), beyond_noise(alone))
        print(f"order {n:2d}: sun split {100 * rows[n][0]:.2f}% (sky unwindowed {100 * rows[n][1]:.2f}%), "
              f"PRT alone {100 * rows[n][2]:.2f}% (windowed {100 * beyond_noise(alone_w):.2f}%) "
              f"(relative RMS beyond Mitsuba's noise, {int(mask.sum())} pixels)")
    print(f"Mitsuba noise (one render, relative RMS): {np.sqrt(4 * var / np.mean(ref ** 2)) / np.sqrt(2):.4f}")
    for n, (split, plain, alone) in rows.items():
        # the window the CLI applies by default ("auto") blurs the cut sky: within 3% from order 8, unwindowed
        # from order 5 (measured: 4.5% / 2.3% at order 5, 2.4% / 1.7% at order 8)
        if n >= 8:
            assert split < TOL_SPLIT, (n, split)
        if n >= 5:
            assert plain < TOL_SPLIT, (n, plain)
        assert alone > 2 * plain, (n, plain, alone)
