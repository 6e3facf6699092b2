"""Subsurface transfer against Mitsuba 3 (scalar_rgb, `volpath`): a homogeneous medium with the same
coefficients (sigma_t = sigma_a + sigma_s', albedo alpha', isotropic phase: the similarity-reduced medium the
dipole assumes) inside a smooth `dielectric` boundary of the material's eta.

Mitsuba's exit is averaged over cosine-distributed directions at a surface point (exitance / pi, what a
Lambertian transfer stands for); the boundary's specular reflection is taken out: analytically on the slab
(rho_dr(eta) under a constant sky), by a second render with a black (absorbing) interior on the bunny.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from prtkit.bake import bake
from prtkit.bake.subsurface import MEASURED, SubsurfaceSettings
from prtkit.bake.subsurface.dipole import diffuse_fresnel_external
from prtkit.render.relight import exit_radiance
from prtkit.scene import Scene, object_from_arrays
from prtkit.scene.shapes import box_mesh

Y00 = 0.5 / np.sqrt(np.pi)
#: Russian roulette off: with the default rr_depth (5) volpath returns 0.70 instead of 1 in a white furnace
#: (albedo-1 marble slab under a constant sky, measured); without it, 1.02 +- 0.02.
#: Camera rays start this far (times the point's largest coordinate) above the surface point they look at.
OFFSET = 1e-4
VOLPATH = {"type": "volpath", "max_depth": -1, "rr_depth": 100000}


def _medium(mi, material, ch, black=False, mm_per_unit=1.0):
    """Channel `ch` of the material as a grey medium, coefficients per scene unit: in an RGB medium whose albedo
    differs per channel the volpath weights of a path of ~1000 scattering events are a product of 1000 ratios,
    and the estimate's variance explodes; one grey medium per channel keeps every weight at 1."""
    st = float(material.sigma_a[ch] + material.sigma_s_prime[ch])
    alb = float(material.sigma_s_prime[ch]) / st
    st *= mm_per_unit
    if black:
        st, alb = 1e3, 0.0
    return {"type": "homogeneous", "scale": st, "sigma_t": 1.0, "albedo": alb, "phase": {"type": "isotropic"}}


def _cosine_exit(mi, scene, point, normal, n, seed, frame, rng):
    """Mean radiance leaving `point` over n cosine-distributed directions about `normal`."""
    integrator = scene.integrator()
    sampler = mi.load_dict({"type": "independent"})
    sampler.seed(seed)
    u1, u2 = rng.random(n), rng.random(n)
    r = np.sqrt(u1)
    local = np.stack([r * np.cos(2 * np.pi * u2), r * np.sin(2 * np.pi * u2), np.sqrt(1 - u1)], 1)
    dirs = local @ frame(normal)
    acc = np.zeros(3)
    scale = OFFSET * max(1.0, float(np.abs(point).max()))
    for d in dirs:
        L, _, _ = integrator.sample(scene, sampler, mi.Ray3f(mi.Point3f(*(point + scale * d)), mi.Vector3f(*(-d))))
        sampler.advance()
        acc += (L[0], L[1], L[2])
    return acc / n


@pytest.mark.parametrize("name", ["marble", "skin2"])
def test_thick_slab_within_10_percent(mitsuba_ref, name):
    """A slab 200 x 60 x 200 mm (7 diffusion lengths of marble's red thick) under a constant sky, at the top
    face's centre."""
    mi = mitsuba_ref.mi
    m = MEASURED[name]
    half = np.array([100.0, 30.0, 100.0])
    ref = np.zeros(3)
    for ch in range(3):
        scene = mi.load_dict({"type": "scene", "integrator": VOLPATH,
                              "env": {"type": "constant", "radiance": {"type": "rgb", "value": 1.0}},
                              "slab": {"type": "cube", "to_world": mi.ScalarTransform4f().scale(half.tolist()),
                                       "bsdf": {"type": "dielectric", "int_ior": float(m.eta[ch]),
                                                "ext_ior": 1.0},
                                       "interior": _medium(mi, m, ch)}})
        ref[ch] = _cosine_exit(mi, scene, np.array([6.0, 30.0, -2.0]), np.array([0.0, 1.0, 0.0]), 2000, 1 + ch,
                               mitsuba_ref.frame, np.random.default_rng(3 + ch))[0]
    ref -= diffuse_fresnel_external(m.eta)
    v, f, _ = box_mesh(tuple(2 * half), 24)
    slab = object_from_arrays("slab", v, f, orient="keep")
    prt = bake(Scene([slab]), order=1, rays=16, mode="unshadowed", progress=False,
               subsurface=SubsurfaceSettings(material=m, scale=1.0))
    top = (prt.positions[:, 1] > 29.9) & (np.abs(prt.positions[:, 0]) < 25) & (np.abs(prt.positions[:, 2]) < 25)
    ours = exit_radiance(prt, np.full((1, 3), 1 / Y00))[top].mean(axis=0)  # constant sky of radiance 1
    err = ours / ref - 1
    ss = bake(Scene([slab]), order=1, rays=16, mode="unshadowed", progress=False,
              subsurface=SubsurfaceSettings(material=m, scale=1.0, single_scattering=True))
    err_ss = exit_radiance(ss, np.full((1, 3), 1 / Y00))[top].mean(axis=0) / ref - 1
    print(f"slab {name}: prtkit", ours, "mitsuba", ref, "relative error", err, "with single scattering", err_ss)
    assert np.all(np.abs(err) < 0.10), err
    assert np.all(err_ss > err)  # the single-scattering term only adds light


@pytest.mark.parametrize("name, scale, n_points, n_paths", [("skimmilk", 5.0, 12, 1000), ("marble", 50.0, 5, 300)])
def test_bunny_error_reported(mitsuba_ref, data_dir, tmp_path, name, scale, n_points, n_paths):
    """The small bunny (10 units, watertight) in skim milk at 5 mm per unit (50 mm, under 3 red diffusion lengths)
    and in marble at 50 mm per unit (0.5 m, 60 of them), under an order-2 sky; face centres of random faces
    (marble's long paths cost more: fewer points and paths).
    The dipole's known biases (flat semi-infinite medium, Euclidean distances across thin ears, Lambertian exit,
    no single scattering) set the error; reported, and bounded loosely."""
    mi = mitsuba_ref.mi
    m = MEASURED[name]
    mesh = trimesh.load(data_dir / "meshes" / "bunny.ply", process=False)
    bunny = object_from_arrays("bunny", np.asarray(mesh.vertices), np.asarray(mesh.faces))
    light = np.zeros((4, 3))
    light[0] = 1 / Y00                    # radiance 1 everywhere ...
    light[1] = 0.8 / Y00 / np.sqrt(3)     # ... plus a lobe from +y: radiance 1 + 0.8 y, non-negative
    prt = bake(Scene([bunny]), order=2, rays=256, mode="interreflected", bounces=2, progress=False,
               subsurface=SubsurfaceSettings(material=m, scale=scale))
    exit_v = exit_radiance(prt, light)
    rng = np.random.default_rng(7)
    pick = rng.choice(len(bunny.faces), n_points, replace=False)
    tri = bunny.vertices[bunny.faces[pick]]
    pts = tri.mean(axis=1)
    fn = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    fn /= np.linalg.norm(fn, axis=1, keepdims=True)
    ours = exit_v[bunny.faces[pick]].mean(axis=1)
    path = tmp_path / "bunny.ply"
    trimesh.Trimesh(bunny.vertices, bunny.faces, process=False).export(path)
    bitmap = mitsuba_ref.envmap_bitmap(light)
    ref = np.zeros_like(ours)
    for ch in range(3):
        for black in (False, True):
            scene = mi.load_dict({"type": "scene", "integrator": VOLPATH,
                                  "env": {"type": "envmap", "bitmap": mi.Bitmap(bitmap)},
                                  "bunny": {"type": "ply", "filename": str(path), "face_normals": True,
                                            "bsdf": {"type": "dielectric", "int_ior": float(m.eta[ch]),
                                                     "ext_ior": 1.0},
                                            "interior": _medium(mi, m, ch, black, scale)}})
            for i, (p, n) in enumerate(zip(pts, fn)):
                e = _cosine_exit(mi, scene, p, n, n_paths, 11 + i, mitsuba_ref.frame,
                                 np.random.default_rng(100 + i))
                ref[i, ch] += -e[ch] if black else e[ch]
    err = mitsuba_ref.rel_rms(ours, ref)
    print(f"bunny {name} at {scale:g} mm/unit: relative RMS error {100 * err:.1f}%, mean ratio "
          f"{ours.mean() / ref.mean():.3f}")
    assert err < 0.2, err
