"""prtkit's baker + relighting against Mitsuba 3's path tracer (scalar_rgb), under band-limited lighting.

Points on the small Stanford bunny (tests/data/meshes/bunny.ply, 3674 triangles), alone and standing on a
ground plane of another colour. The environment is an order-3 SH light (positive everywhere) written into a
Mitsuba envmap, so an order-3 bake sees exactly the light Mitsuba sees. Mitsuba's exit radiance is
rho * mean(L_in) over 32 x 32 stratified cosine-weighted rays per point (conftest.exit_radiance), with
path max_depth 1 (direct, shadowed), 2 (direct + one bounce) and 64 with no Russian roulette (all bounces).
prtkit bakes the same points with 1024 rays in every pass (bake_points; 8 bounces stand for "all").
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from prtkit import bake
from prtkit.render.relight import exit_radiance
from prtkit.sh import project_function


BUNNY_ALBEDO = (0.75, 0.7, 0.6)
GROUND_ALBEDO = (0.2, 0.45, 0.8)
ORDER = 3
N_SIDE = 32            # Mitsuba rays per point: 32^2 = 1024, stratified
RAYS = 1024            # prtkit rays per sample
N_BUNNY_POINTS = 120
N_GROUND_POINTS = 40
ALL_BOUNCES = 8
TOL = 0.02


@pytest.fixture(scope="module")
def setups(data_dir):
    from prtkit.scene import Scene, object_from_arrays
    from prtkit.scene.shapes import plane_mesh

    mesh = trimesh.load(data_dir / "meshes" / "bunny.ply", process=False)
    bunny = object_from_arrays("bunny", np.asarray(mesh.vertices), np.asarray(mesh.faces), albedo=BUNNY_ALBEDO)
    lo, hi = bunny.vertices.min(axis=0), bunny.vertices.max(axis=0)
    centre = 0.5 * (lo + hi)
    side = 3.0 * float(max(hi[0] - lo[0], hi[2] - lo[2]))
    pv, pf, _ = plane_mesh((side, side), 24)
    pv = pv + (centre[0], lo[1], centre[2])
    ground = object_from_arrays("ground", pv, pf, albedo=GROUND_ALBEDO, orient="keep")

    rng = np.random.default_rng(11)
    fn = np.cross(bunny.vertices[bunny.faces[:, 1]] - bunny.vertices[bunny.faces[:, 0]],
                  bunny.vertices[bunny.faces[:, 2]] - bunny.vertices[bunny.faces[:, 0]])
    fn /= np.linalg.norm(fn, axis=1, keepdims=True)
    pick = rng.choice(len(bunny.faces), N_BUNNY_POINTS, replace=False)
    b_pts = bunny.vertices[bunny.faces[pick]].mean(axis=1)
    b_nrm = fn[pick]
    # Ground points around the bunny's foot, where its shadow and bounce light fall.
    ang = rng.uniform(0, 2 * np.pi, N_GROUND_POINTS)
    rad = rng.uniform(0.55, 1.1, N_GROUND_POINTS) * 0.5 * float(max(hi[0] - lo[0], hi[2] - lo[2]))
    g_pts = np.stack([centre[0] + rad * np.cos(ang), np.full_like(ang, lo[1]), centre[2] + rad * np.sin(ang)], 1)
    g_pts[:, 1] = lo[1]
    g_nrm = np.tile([0.0, 1.0, 0.0], (N_GROUND_POINTS, 1))
    return {
        "bunny": dict(scene=Scene([bunny]), objects=[bunny], points=b_pts, normals=b_nrm,
                      albedo=np.tile(BUNNY_ALBEDO, (N_BUNNY_POINTS, 1))),
        "bunny_on_ground": dict(scene=Scene([bunny, ground]), objects=[bunny, ground],
                                points=np.concatenate([b_pts, g_pts]), normals=np.concatenate([b_nrm, g_nrm]),
                                albedo=np.concatenate([np.tile(BUNNY_ALBEDO, (N_BUNNY_POINTS, 1)),
                                                       np.tile(GROUND_ALBEDO, (N_GROUND_POINTS, 1))])),
    }


def mitsuba_meshes(objects, tmp_path):
    """PLY files with prtkit's repaired geometry and vertex normals, so both renderers shade the same surface."""
    out = []
    for k, o in enumerate(objects):
        path = tmp_path / f"{o.name}.ply"
        trimesh.Trimesh(o.vertices, o.faces, vertex_normals=o.normals, process=False).export(path, vertex_normal=True)
        out.append((path, np.asarray(o.albedo[0], dtype=float)))
    return out


@pytest.mark.parametrize("name", ["bunny", "bunny_on_ground"])
def test_bake_matches_mitsuba_per_bounce(name, setups, mitsuba_ref, tmp_path, sky):
    s = setups[name]
    light = project_function(sky, ORDER)
    prt = bake.bake_points(s["scene"], s["points"], s["normals"], albedo=s["albedo"], order=ORDER, rays=RAYS,
                           mode="interreflected", bounces=ALL_BOUNCES, bounce_rays=RAYS, seed=3, progress=False)
    ours = {"direct": exit_radiance(prt, light, bounce=0),
            "one bounce": exit_radiance(prt, light, bounce=0) + exit_radiance(prt, light, bounce=1),
            "all": exit_radiance(prt, light)}
    scene = mitsuba_ref.load_mesh_scene(mitsuba_meshes(s["objects"], tmp_path), light)
    errors = {}
    for label, depth in (("direct", 1), ("one bounce", 2), ("all", 64)):
        ref = mitsuba_ref.exit_radiance(scene, s["points"], s["normals"], s["albedo"], n_side=N_SIDE,
                                        seed=depth, max_depth=depth)
        errors[label] = mitsuba_ref.rel_rms(ours[label], ref)
    print(name, {k: f"{100 * v:.2f}%" for k, v in errors.items()})
    assert all(e < TOL for e in errors.values()), errors
    # The bounces matter here (the test could not pass by ignoring them).
    gain = mitsuba_ref.rel_rms(ours["direct"], ours["all"])
    assert gain > 2 * TOL if name == "bunny_on_ground" else gain > 0.5 * TOL, gain
