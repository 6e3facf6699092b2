"""Glossy PRT (matrix bake + lobe shading) against Mitsuba 3's path tracer (scalar_rgb), under band-limited light.

The small Stanford bunny (tests/data) on a ground plane, as in test_mitsuba_bake.py, lit by the same positive
order-3 SH sky written into a Mitsuba envmap (so an order-3 bake sees exactly Mitsuba's light). The bunny is
glossy: Lambert rho_d plus a normalised Phong lobe rho_s (s+1)/(2 pi) max(R.w, 0)^s about the reflection R of the
view toward a fixed eye. At each of 40 bunny vertices facing the eye, Mitsuba's path integrator gives the incident
radiance along rays (max_depth 1: the sky, shadowed; 2: plus one bounce off the diffuse surfaces), and the
BRDF is applied here by importance sampling (stratified): cosine-distributed rays times rho_d, Phong-lobe rays
about R times rho_s (rays below the tangent plane count 0), so Mitsuba does all the transport and this file
only the lobe. prtkit: `bake_matrices` (order 3 light -> order 6 incident radiance, 4096 rays) then
`glossy_exit_radiance`. The lobe, Phong 10, is at order 6's band limit (BRDF.required_order() == 6).

Not done here: a per-pixel image comparison with a Mitsuba BSDF plugin (the comparison is at vertices, where
prtkit's samples are), and glossy inter-reflection (bounce light leaves the surfaces diffusely in both).
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from prtkit.bake.matrix import bake_matrices
from prtkit.render.glossy import glossy_exit_radiance, reflect
from prtkit.scene.brdf import BRDF
from prtkit.sh import project_function

BUNNY_ALBEDO = 0.3
SPECULAR = 0.5
GROUND_ALBEDO = (0.2, 0.45, 0.8)
N_POINTS = 40
N_SIDE = 24            # Mitsuba rays per point and lobe: 24^2, stratified
TOL = 0.03


@pytest.fixture(scope="module")
def setup(data_dir, tmp_path_factory, sky):
    from prtkit.scene import Scene, object_from_arrays
    from prtkit.scene.shapes import plane_mesh

    mesh = trimesh.load(data_dir / "meshes" / "bunny.ply", process=False)
    bunny = object_from_arrays("bunny", np.asarray(mesh.vertices), np.asarray(mesh.faces), albedo=BUNNY_ALBEDO)
    lo, hi = bunny.vertices.min(axis=0), bunny.vertices.max(axis=0)
    centre = 0.5 * (lo + hi)
    side = 3.0 * float(max(hi[0] - lo[0], hi[2] - lo[2]))
    pv, pf, _ = plane_mesh((side, side), 24)
    ground = object_from_arrays("ground", pv + (centre[0], lo[1], centre[2]), pf, albedo=GROUND_ALBEDO,
                                orient="keep")
    eye = centre + np.array([0.6, 0.5, 1.0]) * 2.5 * float(np.linalg.norm(hi - lo))
    light = project_function(sky, 3)
    tmp = tmp_path_factory.mktemp("glossy_mitsuba")
    meshes = []
    for o in (bunny, ground):
        path = tmp / f"{o.name}.ply"
        trimesh.Trimesh(o.vertices, o.faces, vertex_normals=o.normals, process=False).export(path,
                                                                                           vertex_normal=True)
        meshes.append((path, np.asarray(o.albedo[0], float)))
    return dict(scene=Scene([bunny, ground]), eye=eye, light=light, meshes=meshes, n_bunny=bunny.n_vertices)


def _points(m, eye, n_bunny):
    v = eye - m.positions[:n_bunny]
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    facing = np.flatnonzero(np.einsum("nj,nj->n", v, m.normals[:n_bunny]) > 0.3)
    return np.random.default_rng(4).choice(facing, N_POINTS, replace=False)


def _lobe_dirs(R, s, rng):
    """Stratified directions distributed as (s+1)/(2 pi) (R.w)^s about R."""
    i, j = np.meshgrid(np.arange(N_SIDE), np.arange(N_SIDE), indexing="ij")
    u1 = (i.ravel() + rng.random(i.size)) / N_SIDE
    u2 = (j.ravel() + rng.random(i.size)) / N_SIDE
    ct = u1 ** (1.0 / (s + 1.0))
    st = np.sqrt(np.maximum(0.0, 1 - ct * ct))
    local = np.stack([st * np.cos(2 * np.pi * u2), st * np.sin(2 * np.pi * u2), ct], axis=1)
    return local


def _mitsuba_glossy(mitsuba_ref, scene, points, normals, eye, s, depth, seed):
    mi = mitsuba_ref.mi
    integrator = mi.load_dict({"type": "path", "max_depth": depth, "rr_depth": depth + 1})
    sampler = mi.load_dict({"type": "independent"})
    sampler.seed(seed)
    rng = np.random.default_rng(seed)
    scale = float(np.abs(points).max())
    out = np.zeros((len(points), 3))

    def mean_lin(o, dirs, n):
        acc = np.zeros(3)
        for d in dirs:
            if d @ n > 0:
                L, _, _ = integrator.sample(scene, sampler, mi.Ray3f(o, mi.Vector3f(*d)))
                acc += (L[0], L[1], L[2])
        return acc / len(dirs)

    for p, (x, n) in enumerate(zip(points, normals)):
        n = n / np.linalg.norm(n)
        v = (eye - x) / np.linalg.norm(eye - x)
        R = reflect(v[None], n[None])[0]
        o = mi.Point3f(*(x + 1e-4 * scale * n))
        diffuse = mean_lin(o, mitsuba_ref.stratified_cosine(N_SIDE, rng) @ mitsuba_ref.frame(n), n)
        glossy = mean_lin(o, _lobe_dirs(R, s, rng) @ mitsuba_ref.frame(R), n)
        out[p] = BUNNY_ALBEDO * diffuse + SPECULAR * glossy
    return out


def test_glossy_bunny_matches_mitsuba_and_degrades_when_the_lobe_is_too_sharp(setup, mitsuba_ref):
    s_ok, s_sharp = 10.0, 60.0
    assert BRDF("phong", s_ok, SPECULAR).required_order() == 6 < BRDF("phong", s_sharp, SPECULAR).required_order()
    m = bake_matrices(setup["scene"], mode="interreflected", bounces=1, order=3, order_out=6, rays=4096,
                      bounce_rays=1024, seed=2, progress=False)
    pick = _points(m, setup["eye"], setup["n_bunny"])
    sub = m.__class__(**{**m.__dict__, "transfer": m.transfer[pick], "bounces": m.bounces[:, pick],
                         "positions": m.positions[pick], "normals": m.normals[pick], "albedo": m.albedo[pick],
                         "mesh_vertices": None, "mesh_faces": None, "mesh_uvs": None, "object_ids": None,
                         "sample_kind": "points"})
    scene = mitsuba_ref.load_mesh_scene(setup["meshes"], setup["light"])
    errors = {}
    gain = None
    for s in (s_ok, s_sharp):
        brdf = BRDF("phong", s, SPECULAR)
        direct = glossy_exit_radiance(sub, setup["light"], setup["eye"], bounce=0, brdf=brdf)
        one = direct + glossy_exit_radiance(sub, setup["light"], setup["eye"], bounce=1, brdf=brdf)
        gain = mitsuba_ref.rel_rms(direct, one) if gain is None else gain
        for label, ours, depth in (("shadowed", direct, 1), ("one bounce", one, 2)):
            if s == s_sharp and depth == 2:
                continue
            ref = _mitsuba_glossy(mitsuba_ref, scene, sub.positions, sub.normals, setup["eye"], s, depth, depth)
            errors[(s, label)] = mitsuba_ref.rel_rms(ours, ref)
    print({f"s={k[0]:g} {k[1]}": f"{100 * v:.2f}%" for k, v in errors.items()}, f"bounce share {100 * gain:.1f}%")
    assert errors[(s_ok, "shadowed")] < TOL and errors[(s_ok, "one bounce")] < TOL, errors
    assert errors[(s_sharp, "shadowed")] > 1.5 * errors[(s_ok, "shadowed")], errors
    assert gain > TOL, gain          # the bounce matters: ignoring it could not pass
