"""Light maps of local lights against Mitsuba 3 (issue #18): the Cornell box lit by its own area light.

The scene is tests/data/meshes/CornellBox-Original.obj as it is: its `light` material's Ke 17 12 4 makes the
light quad an emissive surface (prtkit.scene.local_lights), and Mitsuba gets an `area` emitter of that radiance
on the same quad (one-sided, like prtkit's). Every object is a flat-shaded diffuse surface of its Kd.

Mitsuba's exit radiance at a point p of normal n and albedo rho is split where each estimator is good:

    B(p) = rho / pi E_direct(p) + rho mean_j [L_in(w_j) - L_e(first hit of w_j)]

E_direct by Mitsuba's own emitter sampling (`Scene.sample_emitter_direction` with its visibility test, 2048
samples), the rest by 4096 stratified cosine rays of a `path` integrator (unlimited depth, Russian roulette: all
bounces, unbiased) less the emission each ray sees directly. prtkit bakes the same points with every bounce
(tolerance 1e-4 of the direct light) and face normals at bounce hits (Mitsuba's `face_normals=true`).
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from prtkit.bake.local_lights import bake_light_maps
from prtkit.scene import load_scene

#: The issue's bound on relative RMS over the points, all bounces.
TOL_ALL = 0.02


def _surface_points(scene, n, rng):
    """n points spread by area over every object but the light, with face normals and the object's albedo."""
    objs = [o for o in scene.objects if o.emission is None]
    tris = np.concatenate([o.vertices[o.faces] for o in objs])
    alb = np.concatenate([np.repeat(o.albedo[:1], len(o.faces), axis=0) for o in objs])
    cr = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    area = 0.5 * np.linalg.norm(cr, axis=1)
    t = rng.choice(len(tris), size=n, p=area / area.sum())
    u, v = rng.random(n), rng.random(n)
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    # keep away from edges, where one estimator's ray offset could pass through a seam
    u, v = 0.05 + 0.9 * u, 0.05 + 0.9 * v
    w = 1 - u - v
    w, u, v = np.maximum(w, 0.02), u, v
    s = w + u + v
    p = (w / s)[:, None] * tris[t, 0] + (u / s)[:, None] * tris[t, 1] + (v / s)[:, None] * tris[t, 2]
    nrm = cr[t] / np.linalg.norm(cr[t], axis=1, keepdims=True)
    return p, nrm, alb[t]


def _mitsuba_scene(mi, scene, tmp_path):
    d = {"type": "scene", "integrator": {"type": "path", "max_depth": -1}}
    for k, o in enumerate(scene.objects):
        path = tmp_path / f"cornell{k}.ply"
        trimesh.Trimesh(o.vertices, o.faces, process=False).export(path)
        e = {"type": "ply", "filename": str(path), "face_normals": True,
             "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": [float(x) for x in o.albedo[0]]}}}
        if o.emission is not None:
            e["emitter"] = {"type": "area", "radiance": {"type": "rgb", "value": [float(x) for x in o.emission]}}
        d[f"m{k}"] = e
    return mi.load_dict(d)


def _mitsuba_exit(mi_ref, scene, pts, nrm, alb, seed, n_side=64, n_direct=2048):
    mi = mi_ref.mi
    integrator = scene.integrator()
    sampler = mi.load_dict({"type": "independent"})
    sampler.seed(seed)
    rng = np.random.default_rng(seed)
    out = np.zeros((len(pts), 3))
    for i, (x, n) in enumerate(zip(pts, nrm)):
        o = x + 1e-5 * n
        it = mi.Interaction3f()
        it.p = mi.Point3f(*o)
        it.n = mi.Normal3f(*n)
        e = np.zeros(3)
        for u in rng.random((n_direct, 2)):
            ds, w = scene.sample_emitter_direction(it, mi.Point2f(*u), True)
            e += np.array([w[0], w[1], w[2]]) * max(0.0, float(n @ [ds.d[0], ds.d[1], ds.d[2]]))
        acc = np.zeros(3)
        for d in mi_ref.stratified_cosine(n_side, rng) @ mi_ref.frame(n):
            ray = mi.Ray3f(mi.Point3f(*o), mi.Vector3f(*d))
            L, _, _ = integrator.sample(scene, sampler, ray)
            si = scene.ray_intersect(ray)
            le = si.emitter(scene).eval(si) if si.is_valid() and si.shape.is_emitter() else [0.0, 0.0, 0.0]
            acc += (L[0] - le[0], L[1] - le[1], L[2] - le[2])
        out[i] = alb[i] * (e / n_direct / np.pi + acc / n_side ** 2)
    return out


def test_cornell_box_area_light_all_bounces(mitsuba_ref, data_dir, tmp_path):
    scene = load_scene(data_dir / "meshes" / "CornellBox-Original.obj")
    pts, nrm, alb = _surface_points(scene, 32, np.random.default_rng(7))
    lm = bake_light_maps(scene, points=pts, normals=nrm, albedo=alb, tolerance=1e-4, rays=1024, bounce_rays=256,
                         area_samples=128, shading_normals="face", progress=False)
    assert lm.names == ["light"] and lm.metadata["bounces"] >= 10
    ours = lm.maps[:, 0].astype(np.float64)
    ms = _mitsuba_scene(mitsuba_ref.mi, scene, tmp_path)
    ref = _mitsuba_exit(mitsuba_ref, ms, pts, nrm, alb, seed=1)
    direct_share = float(np.mean(lm.bounces[0, :, 0]) / np.mean(ours))
    err = mitsuba_ref.rel_rms(ours, ref)
    print(f"Cornell box, {len(pts)} points: relative RMS {err:.4f} (direct is {direct_share:.0%} of the light)")
    assert 0.3 < direct_share < 0.9  # the bounces matter here
    assert err < TOL_ALL
