"""Rebuild the glossy PRT pictures of docs/gallery.md (docs/glossy.md): about a minute on 2 cores.

    .venv/bin/python docs/gallery/make_glossy_gallery.py

The small bunny (tests/data) on a ground plane and Spot (Keenan Crane's cow, CC0, /work/shared/data/meshes),
each baked once as transfer matrices (order 4 light -> order 6 incident radiance, 1024 rays, shadowed + one
bounce) and shaded twice: Lambertian (albedo a), and glossy: Lambert 0.75 a + Phong 10 (specular 0.25, at order 6's
band limit). The light: a sun (windowed to order 4) and a blue sky bright enough that no vertex rings negative
(a dim sky left 2% of the glossy vertices below zero: black stains), turned about +Y.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from prtkit.bake.matrix import bake_matrices
from prtkit.render.camera import orbit
from prtkit.render.glossy import glossy_exit_radiance
from prtkit.render.lights import parse_light
from prtkit.render.output import labelled_row
from prtkit.render.relight import prepare_light
from prtkit.render.renderer import View
from prtkit.render.tonemap import auto_exposure, to_uint8, tonemap
from prtkit.render.turntable import save_animation
from prtkit.scene import Scene, load_scene, object_from_arrays
from prtkit.scene.brdf import BRDF
from prtkit.scene.shapes import plane_mesh

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SPOT = ROOT.parent / "shared" / "data" / "meshes" / "spot_triangulated.obj"
GLOSSY = BRDF("phong", 10.0, 0.25)
DIFFUSE = BRDF()
LIGHT = "sun:-0.6,0.7,0.4:1.5,1.4,1.25+sky:0.3,0.35,0.45"


def with_ground(obj, albedo=0.45):
    lo, hi = obj.vertices.min(axis=0), obj.vertices.max(axis=0)
    c = 0.5 * (lo + hi)
    side = 3.0 * float(max(hi[0] - lo[0], hi[2] - lo[2]))
    pv, pf, _ = plane_mesh((side, side), 40)
    return Scene([obj, object_from_arrays("ground", pv + (c[0], lo[1], c[2]), pf, albedo=albedo, orient="keep")])


def bake(scene):
    return bake_matrices(scene, mode="interreflected", bounces=1, order=4, order_out=6, rays=1024,
                         bounce_rays=256, progress=False)


def shade(m, light, cam, view, brdf, n_obj):
    """Exit radiance toward the camera: `brdf` on the object (its diffuse albedo times 0.75 when glossy, so that
    diffuse + specular stay below 1), the ground Lambertian."""
    rad = glossy_exit_radiance(m, light, cam.eye, brdf=DIFFUSE)
    if brdf.kind != "lambert":
        half = m.__class__(**{**m.__dict__, "albedo": m.albedo * 0.75})
        rad[:n_obj] = glossy_exit_radiance(half, light, cam.eye, brdf=brdf)[:n_obj]
    return view.shade(rad)


def camera(m, n_obj, az, el, width, height):
    p = m.positions[:n_obj]
    return orbit(az, el, bounds=np.stack([p.min(0), p.max(0)]), width=width, height=height)


def main():
    bunny = load_scene(ROOT / "tests" / "data" / "meshes" / "bunny.ply").objects[0]
    spot = load_scene(SPOT).objects[0]
    light = parse_light(LIGHT, 4)
    models = {"bunny": (bake(with_ground(bunny)), bunny.n_vertices, (30.0, 20.0)),
              "Spot": (bake(with_ground(spot)), spot.n_vertices, (150.0, 15.0))}
    # glossy against diffuse, two light directions
    tiles, labels = [], []
    for name, (m, n_obj, (az, el)) in models.items():
        cam = camera(m, n_obj, az, el, 240, 200)
        view = View(m, cam, spp=4)
        stops = auto_exposure(shade(m, light.coeffs, cam, view, DIFFUSE, n_obj), view.alpha)
        for yaw in (0.0, 120.0):
            lr = prepare_light(light.coeffs, 4, (yaw, 0.0, 0.0))
            imgs = [shade(m, lr, cam, view, b, n_obj) for b in (DIFFUSE, GLOSSY)]
            for im, b in zip(imgs, ("diffuse", "Phong 10")):
                tiles.append(to_uint8(tonemap(im, stops, "filmic")))
                labels.append(f"{name} {b}, light {yaw:g} deg")
    from PIL import Image

    row1 = labelled_row(tiles[:4], labels[:4], font_size=12)
    row2 = labelled_row(tiles[4:], labels[4:], font_size=12)
    Image.fromarray(np.concatenate([row1, row2], axis=0)).save(HERE / "glossy_vs_diffuse.png", optimize=True)

    # turntables: the view (light fixed) and the light (view fixed), glossy bunny
    m, n_obj, (az, el) = models["bunny"]
    frames_view, frames_light = [], []
    cam0 = camera(m, n_obj, az, el, 200, 160)
    view0 = View(m, cam0, spp=2)
    stops = auto_exposure(shade(m, light.coeffs, cam0, view0, GLOSSY, n_obj), view0.alpha)
    for k in range(24):
        cam = camera(m, n_obj, az + 15.0 * k, el, 200, 160)
        frames_view.append(to_uint8(tonemap(shade(m, light.coeffs, cam, View(m, cam, spp=2), GLOSSY, n_obj),
                                            stops, "filmic")))
        lr = prepare_light(light.coeffs, 4, (15.0 * k, 0.0, 0.0))
        frames_light.append(to_uint8(tonemap(shade(m, lr, cam0, view0, GLOSSY, n_obj), stops, "filmic")))
    save_animation(HERE / "glossy_bunny_view_turntable.gif", frames_view, fps=8)
    save_animation(HERE / "glossy_bunny_light_turntable.gif", frames_light, fps=8)


if __name__ == "__main__":
    main()
