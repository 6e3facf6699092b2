"""Volume samples against Mitsuba 3 (scalar_rgb): incident radiance at points in space beside the small
Stanford bunny on a blue ground plane, under the order-3 sky of conftest.py (`positive_sky`).

Mitsuba: radiance sensors, i.e. path-integrator samples along 64 x 64 stratified directions over the whole sphere
from each point, projected to SH (4 pi / N sum Y(w) L(w)); max_depth 2 sees the sky and the surfaces' direct
(shadowed) light, max_depth 3 adds one bounce. prtkit: volume samples (order 3 -> 3, 4096 rays) over surfaces
baked shadowed, then interreflected with one bounce. Compared: the SH coefficients of L_in at every point,
relative RMS over points, coefficients and channels.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from prtkit.sh import eval_sh, project_function

from .conftest import positive_sky as sky
from .test_mitsuba_bake import ORDER, mitsuba_meshes, setups  # noqa: F401 (setups: the fixture)

N_SIDE = 64
TOL = 0.02


def _sphere_dirs(n_side, rng):
    i, j = np.meshgrid(np.arange(n_side), np.arange(n_side), indexing="ij")
    z = 1 - 2 * (i.ravel() + rng.random(i.size)) / n_side
    phi = 2 * np.pi * (j.ravel() + rng.random(i.size)) / n_side
    r = np.sqrt(np.maximum(0, 1 - z * z))
    return np.stack([r * np.cos(phi), z, r * np.sin(phi)], axis=1)


def _mitsuba_incident_sh(mi, scene, points, max_depth, seed):
    integrator = mi.load_dict({"type": "path", "max_depth": int(max_depth), "rr_depth": int(max_depth) + 1})
    sampler = mi.load_dict({"type": "independent"})
    sampler.seed(seed)
    rng = np.random.default_rng(seed)
    out = []
    for x in points:
        d = _sphere_dirs(N_SIDE, rng)
        L = np.array([list(integrator.sample(scene, sampler, mi.Ray3f(mi.Point3f(*x), mi.Vector3f(*w)))[0])
                      for w in d])
        out.append(eval_sh(d, ORDER).T @ L * (4 * np.pi / len(d)))
    return np.array(out)


def test_volume_samples_match_mitsuba(setups, mitsuba_ref, tmp_path):
    from prtkit.bake.exitance import exit_transfer
    from prtkit.volume import volume_samples

    s = setups["bunny_on_ground"]
    bunny = s["objects"][0]
    lo, hi = bunny.vertices.min(axis=0), bunny.vertices.max(axis=0)
    c, size = 0.5 * (lo + hi), float((hi - lo).max())
    # beside the bunny near the ground (its shadow and bounce), above it, and in front of its face
    points = np.array([c + [0.7 * size, -0.4 * size, 0.0], c + [-0.6 * size, -0.35 * size, 0.3 * size],
                       c + [0.0, 0.9 * size, 0.0], c + [0.2 * size, -0.3 * size, -0.7 * size]])
    points[:, 1] = np.maximum(points[:, 1], lo[1] + 0.05 * size)
    light = project_function(sky, ORDER)
    scene = mitsuba_ref.load_mesh_scene(mitsuba_meshes(s["objects"], tmp_path), light)
    errors, gains = {}, {}
    for label, mode, depth in (("shadowed", dict(mode="shadowed"), 2),
                               ("one bounce", dict(mode="interreflected", bounces=1), 3)):
        ex = exit_transfer(s["scene"], order=ORDER, rays=1024, seed=3, progress=False, **mode)
        ours = volume_samples(ex, points, ORDER, ORDER, rays=4096, progress=False).radiance(light)
        ref = _mitsuba_incident_sh(mitsuba_ref.mi, scene, points, depth, seed=depth)
        errors[label] = mitsuba_ref.rel_rms(ours, ref)
        sky_only = _mitsuba_incident_sh(mitsuba_ref.mi, scene, points[:1], 1, seed=9) if label == "shadowed" else None
        if sky_only is not None:
            gains["surfaces"] = mitsuba_ref.rel_rms(sky_only, ref[:1])
    print({k: f"{100 * v:.2f}%" for k, v in errors.items()}, gains)
    assert all(e < TOL for e in errors.values()), errors
    assert gains["surfaces"] > 5 * TOL  # the surfaces' light matters (the test could not pass by ignoring it)
