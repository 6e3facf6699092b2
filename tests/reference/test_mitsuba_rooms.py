"""The baker's bounce light on real geometry against Mitsuba 3 (issue #9): rooms of a few large triangles, the
bunny on a 2-triangle floor, and both shading-normal choices at bounce hits.

The light is the order-3 sky of conftest.py (`positive_sky`); Mitsuba's exit radiance is rho * mean(L_in) over 32 x 32
stratified cosine rays per point (conftest.exit_radiance), path max_depth 1 (direct) and 64 without Russian
roulette (all bounces). prtkit bakes the same points at its default settings (surface-cache spacing, smooth
shading normals); only the ray and bounce counts are set, as a budget. Every check is relative RMS over all
points and channels. The bunny on a 2-triangle floor must be within 1% for all bounces; the rooms, where the
references are noisy, are checked beyond noise: the box room within 1% against a stored reference of many paths
(tests/data/reference/box_room_mitsuba.npz, made by make_box_room_reference.py), the living room within
TOL_ROOM against references computed here.

The living room (tests/data/scenes/godot_living_room.glb) is used as it is: sky reaches its inside through the
openings of its front (+z) wall; the points are on its inner surfaces (|x| < 3.9, 1 < y < 3.5, -2 < z < 2.1).
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from prtkit.bake import bake_points
from prtkit.render.relight import exit_radiance
from prtkit.scene import Scene, object_from_arrays
from prtkit.scene.shapes import plane_mesh
from prtkit.sh import project_function

from .conftest import positive_sky as sky
from .conftest import rel_rms
from .test_mitsuba_bake import BUNNY_ALBEDO, GROUND_ALBEDO, ORDER

TOL_ALL = 0.01
TOL_DIRECT = 0.01
#: The living room: per-point Mitsuba noise at 1024 paths is 3-6% (small openings), so it is checked by the error
#: beyond both estimates' noise (`compare`, two runs each), whose own uncertainty is about 1% at these point
#: counts (two runs of the box room's unbiased direct light at 512 rays gave 0.0-1.9% "beyond noise" over 8
#: pairs). Measured: living room 0.0% (direct 0.3%); 2.5% is asserted. The box room uses a stored reference and
#: TOL_ALL (test_box_room_of_large_triangles).
TOL_ROOM = 0.025


def _quad(p0, p1, p2, p3, inward):
    """Two triangles p0 p1 p2, p0 p2 p3 (own vertices, so flat normals), wound to face `inward`."""
    v = np.array([p0, p1, p2, p3], dtype=np.float64)
    f = np.array([[0, 1, 2], [0, 2, 3]])
    if np.dot(np.cross(v[1] - v[0], v[2] - v[0]), inward) < 0:
        f = f[:, ::-1]
    return v, f


def _merge(quads):
    vs, fs, k = [], [], 0
    for v, f in quads:
        vs.append(v)
        fs.append(f + k)
        k += len(v)
    return np.concatenate(vs), np.concatenate(fs)


def box_room():
    """A 4 x 3 x 4 room of 18 large triangles with a 2 x 2 opening in the ceiling, and a 1 m block on the floor.

    Sky light enters through the opening only, so most of the room is lit by bounce light."""
    X, Y, Z = 4.0, 3.0, 4.0
    q = [
        _quad((0, 0, 0), (X, 0, 0), (X, 0, Z), (0, 0, Z), (0, 1, 0)),                  # floor
        _quad((0, 0, 0), (X, 0, 0), (X, Y, 0), (0, Y, 0), (0, 0, 1)),                  # walls
        _quad((0, 0, Z), (X, 0, Z), (X, Y, Z), (0, Y, Z), (0, 0, -1)),
        _quad((0, 0, 0), (0, 0, Z), (0, Y, Z), (0, Y, 0), (1, 0, 0)),
        _quad((X, 0, 0), (X, 0, Z), (X, Y, Z), (X, Y, 0), (-1, 0, 0)),
    ]
    for x0, x1, z0, z1 in ((0, X, 0, 1), (0, X, 3, Z), (0, 1, 1, 3), (3, X, 1, 3)):     # ceiling around the hole
        q.append(_quad((x0, Y, z0), (x1, Y, z0), (x1, Y, z1), (x0, Y, z1), (0, -1, 0)))
    room_v, room_f = _merge(q)
    a, b, c0, c1 = 0.5, 1.5, 2.5, 3.5                                                   # the block, no bottom
    blk = [_quad((a, 1, c0), (b, 1, c0), (b, 1, c1), (a, 1, c1), (0, 1, 0)),
           _quad((a, 0, c0), (b, 0, c0), (b, 1, c0), (a, 1, c0), (0, 0, -1)),
           _quad((a, 0, c1), (b, 0, c1), (b, 1, c1), (a, 1, c1), (0, 0, 1)),
           _quad((a, 0, c0), (a, 0, c1), (a, 1, c1), (a, 1, c0), (-1, 0, 0)),
           _quad((b, 0, c0), (b, 0, c1), (b, 1, c1), (b, 1, c0), (1, 0, 0))]
    blk_v, blk_f = _merge(blk)
    room = object_from_arrays("room", room_v, room_f, albedo=(0.6, 0.55, 0.5), orient="keep")
    block = object_from_arrays("block", blk_v, blk_f, albedo=(0.3, 0.5, 0.7), orient="keep")
    return [room, block]


#: The box room's test points (`box_room_points`), for which tests/data/reference/box_room_mitsuba.npz holds the
#: reference.
BOX_ROOM_POINTS = 100


def box_room_points(objects):
    """The box room test's points, normals and albedos: BOX_ROOM_POINTS by area, seed 2."""
    return surface_points(objects, BOX_ROOM_POINTS, np.random.default_rng(2))


def surface_points(objects, n, rng, keep=None):
    """n points spread over the objects' triangles by area (uniform barycentrics), with face normals and the
    object's albedo; `keep(p, nrm)` filters candidates."""
    tris, owners = [], []
    for k, o in enumerate(objects):
        tris.append(o.vertices[o.faces])
        owners.append(np.full(len(o.faces), k))
    tris, owners = np.concatenate(tris), np.concatenate(owners)
    cr = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    area = 0.5 * np.linalg.norm(cr, axis=1)
    fn = cr / np.maximum(2 * area, 1e-30)[:, None]
    out_p, out_n, out_a = [], [], []
    while sum(len(x) for x in out_p) < n:
        f = rng.choice(len(tris), 4 * n, p=area / area.sum())
        r1, r2 = rng.random(len(f)), rng.random(len(f))
        s = np.sqrt(r1)
        w = np.stack([1 - s, s * (1 - r2), s * r2], axis=1)
        p = np.einsum("nk,nkj->nj", w, tris[f])
        ok = np.ones(len(f), bool) if keep is None else keep(p, fn[f])
        out_p.append(p[ok])
        out_n.append(fn[f][ok])
        out_a.append(np.array([objects[k].albedo[0] for k in owners[f][ok]]).reshape(-1, 3))
    return (np.concatenate(out_p)[:n], np.concatenate(out_n)[:n], np.concatenate(out_a)[:n])


def mitsuba_scene(mi_ref, objects, light, tmp_path, face_normals=False):
    """Mitsuba scene of the objects (PLY with prtkit's vertex normals) under the SH sky."""
    mi = mi_ref.mi
    d = {"type": "scene", "env": {"type": "envmap", "bitmap": mi.Bitmap(mi_ref.envmap_bitmap(light))}}
    for k, o in enumerate(objects):
        path = tmp_path / f"{o.name}.ply"
        trimesh.Trimesh(o.vertices, o.faces, vertex_normals=o.normals, process=False).export(path, vertex_normal=True)
        d[f"mesh{k}"] = {"type": "ply", "filename": str(path), "face_normals": bool(face_normals),
                         "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb",
                                                                     "value": [float(x) for x in o.albedo[0]]}}}
    return mi.load_dict(d)


def _bake(objects, pts, nrm, alb, seed, **kw):
    prt = bake_points(Scene(list(objects)), pts, nrm, albedo=alb, order=ORDER, seed=seed, progress=False, **kw)
    light = project_function(sky, ORDER)
    return exit_radiance(prt, light, bounce=0), exit_radiance(prt, light), prt


def compare(mi_ref, objects, pts, nrm, alb, tmp_path, face_normals=False, seeds=(3,), **bake_kw):
    """Relative RMS of prtkit against Mitsuba for the direct light and all bounces.

    With one seed: the plain relative RMS. With two seeds (rooms, where both estimates are noisy): also the
    error beyond noise, sqrt(max(0, E|a - b|^2 - var_a - var_b)) / rms(b) for the means a, b of the two runs of
    each, with var the variance of such a mean (a quarter of E|x_1 - x_2|^2): what is left is bias."""
    light = project_function(sky, ORDER)
    kw = dict(bake_kw, shading_normals="face" if face_normals else "smooth")
    runs = [_bake(objects, pts, nrm, alb, s, **kw) for s in seeds]
    scene = mitsuba_scene(mi_ref, objects, light, tmp_path, face_normals)
    out = {}
    for label, depth, k in (("direct", 1, 0), ("all", 64, 1)):
        refs = [mi_ref.exit_radiance(scene, pts, nrm, alb, n_side=32, seed=depth + i, max_depth=depth)
                for i in range(len(seeds))]
        ours = [r[k] for r in runs]
        a, b = np.mean(ours, axis=0), np.mean(refs, axis=0)
        out[label] = mi_ref.rel_rms(a, b)
        if len(seeds) == 2:
            var = sum(np.mean((x[0] - x[1]) ** 2) / 4 for x in (ours, refs))
            out[label + "_beyond_noise"] = float(np.sqrt(max(0.0, np.mean((a - b) ** 2) - var) / np.mean(b ** 2)))
            out[label + "_ref_noise"] = mi_ref.rel_rms(refs[0], refs[1])
        if label == "all":
            out["direct_vs_all"] = mi_ref.rel_rms(np.mean([r[0] for r in runs], axis=0), b)
    return out, runs[0][2]


def _bunny_on_floor(data_dir, divisions):
    mesh = trimesh.load(data_dir / "meshes" / "bunny.ply", process=False)
    bunny = object_from_arrays("bunny", np.asarray(mesh.vertices), np.asarray(mesh.faces), albedo=BUNNY_ALBEDO)
    lo, hi = bunny.vertices.min(axis=0), bunny.vertices.max(axis=0)
    centre = 0.5 * (lo + hi)
    side = 3.0 * float(max(hi[0] - lo[0], hi[2] - lo[2]))
    pv, pf, _ = plane_mesh((side, side), divisions)
    ground = object_from_arrays("ground", pv + (centre[0], lo[1], centre[2]), pf, albedo=GROUND_ALBEDO,
                                orient="keep")
    return bunny, ground, centre, 0.5 * float(max(hi[0] - lo[0], hi[2] - lo[2]))


def test_bunny_on_a_two_triangle_floor(data_dir, mitsuba_ref, tmp_path):
    bunny, ground, centre, r = _bunny_on_floor(data_dir, 1)
    rng = np.random.default_rng(5)
    bp, bn, ba = surface_points([bunny], 80, rng)
    # floor points near the bunny's foot, where its shadow and the light it bounces fall
    gp, gn, ga = surface_points([ground], 50, rng, keep=lambda p, n: np.hypot(p[:, 0] - centre[0],
                                                                               p[:, 2] - centre[2]) < 2.2 * r)
    pts, nrm, alb = np.concatenate([bp, gp]), np.concatenate([bn, gn]), np.concatenate([ba, ga])
    err, prt = compare(mitsuba_ref, [bunny, ground], pts, nrm, alb, tmp_path, rays=1024, bounces=8,
                       bounce_rays=1024)
    print("bunny on a 2-triangle floor", {k: f"{100 * v:.2f}%" for k, v in err.items()},
          prt.metadata["surface_cache"])
    assert err["direct"] < TOL_DIRECT and err["all"] < TOL_ALL, err
    assert err["direct_vs_all"] > 5 * TOL_ALL  # the bounces matter here


def beyond_noise(ours, refs, norm) -> float:
    """Relative RMS error left after both estimates' noise: sqrt(max(0, E|a - b|^2 - var_a - var_b)) / rms(norm),
    with a, b the means of the runs in `ours` and `refs` (k, n, 3) and var the variance of such a mean (the
    sample variance over the k runs, per point and channel, / k): what is left is bias."""
    ours, refs = np.asarray(ours, np.float64), np.asarray(refs, np.float64)
    a, b = ours.mean(axis=0), refs.mean(axis=0)
    var = sum(np.mean(x.var(axis=0, ddof=1)) / len(x) for x in (ours, refs))
    return float(np.sqrt(max(0.0, np.mean((a - b) ** 2) - var) / np.mean(np.asarray(norm) ** 2)))


def _box_room_errors(objects, pts, nrm, alb, ref, direct, **bake_kw):
    """Errors beyond noise of prtkit's direct light, bounce light (all bounces minus direct, relative to the
    RMS of all the light), one bounce, and all bounces, against the stored Mitsuba runs `ref`."""
    light = project_function(sky, ORDER)
    runs = [bake_points(Scene(list(objects)), pts, nrm, albedo=alb, order=ORDER, seed=s, progress=False,
                        **bake_kw) for s in (3, 4)]
    bounce = [exit_radiance(p, light) - exit_radiance(p, light, bounce=0) for p in runs]
    first = [exit_radiance(p, light, bounce=1) for p in runs]
    r_all, r_one, r_dir = ref["depth64"], ref["depth2"], ref["depth1"]
    norm = r_all.mean(axis=0)
    err = {"direct": beyond_noise(direct, r_dir, r_dir.mean(axis=0)),
           "bounce_light": beyond_noise(bounce, r_all - r_dir, norm),
           "one_bounce": beyond_noise([d + f for d, f in zip(direct, first)], r_one, r_one.mean(axis=0)),
           "all": beyond_noise([d + b for d, b in zip(direct, bounce)], r_all, norm),
           "raw_all": rel_rms(np.mean(direct, axis=0) + np.mean(bounce, axis=0), norm),
           "ref_noise_all": rel_rms(r_all[0], r_all[1]),
           "direct_vs_all": rel_rms(np.mean(direct, axis=0), norm)}
    return err, runs[0]


def test_box_room_of_large_triangles(data_dir):
    """The box room against a stored Mitsuba reference (tests/data/reference/box_room_mitsuba.npz, made by
    tests/reference/make_box_room_reference.py: 4 runs of 128^2 paths per point at max_depth 1, 2 and 64).

    Through the small ceiling hole a path tracer at 1024 paths has 3-6% noise per point, and prtkit's direct
    light at 512 rays about 5%: with two runs of each, the error beyond noise scatters between 0 and 2% around
    a bias of about 0.3% (the variance estimates of two runs are themselves that noisy), which is what the
    earlier "1.7%" was. So the direct light, which needs no bounce sources, is baked at the points alone with
    8192 rays (cheap), and the bounce light at the default settings (512 rays, 128 bounce rays, cache spacing
    diag/32, 10 bounces); each is checked beyond noise against the reference, and so is their sum."""
    ref = np.load(data_dir / "reference" / "box_room_mitsuba.npz")
    objects = box_room()
    pts, nrm, alb = box_room_points(objects)
    # the reference is of this scene and these points (regenerate it when either changes)
    np.testing.assert_allclose(ref["room_vertices"], np.concatenate([o.vertices for o in objects]))
    np.testing.assert_allclose(ref["points"], pts)
    np.testing.assert_allclose(ref["normals"], nrm)
    np.testing.assert_allclose(ref["albedo"], alb)
    light = project_function(sky, ORDER)
    direct = [exit_radiance(bake_points(Scene(list(objects)), pts, nrm, albedo=alb, order=ORDER, mode="shadowed",
                                        rays=8192, seed=s, progress=False), light) for s in (3, 4)]
    err, prt = _box_room_errors(objects, pts, nrm, alb, ref, direct, rays=512, bounces=10)
    print("box room", {k: f"{100 * v:.2f}%" for k, v in err.items()}, prt.metadata["surface_cache"])
    assert err["direct"] < TOL_DIRECT and err["bounce_light"] < TOL_ALL and err["all"] < TOL_ALL, err
    assert err["one_bounce"] < TOL_ALL, err
    assert err["direct_vs_all"] > 0.3  # most of the light is bounce light
    # The check can fail: without the cache (bounce light from the 28 triangles' corners only) it does.
    bad, _ = _box_room_errors(objects, pts, nrm, alb, ref, direct, rays=512, bounces=10,
                              cache_spacing=float("inf"))
    print("box room without the surface cache", {k: f"{100 * v:.2f}%" for k, v in bad.items()})
    assert bad["bounce_light"] > 5 * TOL_ALL, bad


def test_godot_living_room(data_dir, mitsuba_ref, tmp_path):
    """The room has openings in its front (+z) wall; points inside it are lit mostly by bounce light."""
    from prtkit.scene import load_scene

    scene = load_scene(data_dir / "scenes" / "godot_living_room.glb")
    inside = lambda p, n: ((np.abs(p[:, 0]) < 3.9) & (p[:, 1] > 0.99) & (p[:, 1] < 3.49) & (p[:, 2] > -1.99)  # noqa
                           & (p[:, 2] < 2.1))
    pts, nrm, alb = surface_points(scene.objects, 60, np.random.default_rng(4), keep=inside)
    err, prt = compare(mitsuba_ref, scene.objects, pts, nrm, alb, tmp_path, seeds=(3, 4), rays=256, bounces=6)
    print("living room", {k: f"{100 * v:.2f}%" for k, v in err.items()}, prt.metadata["surface_cache"])
    assert err["direct_beyond_noise"] < TOL_ROOM and err["all_beyond_noise"] < TOL_ROOM, err
    assert err["direct_vs_all"] > 0.1


@pytest.mark.parametrize("face_normals", [False, True], ids=["smooth", "face"])
def test_shading_normals_at_bounce_hits_match_mitsuba_each_way(face_normals, data_dir, mitsuba_ref, tmp_path):
    """prtkit's shading_normals="smooth" (the default) against Mitsuba's vertex normals, and "face" against
    Mitsuba's face_normals=true, on the bunny alone (its interreflections are what the choice changes)."""
    mesh = trimesh.load(data_dir / "meshes" / "bunny.ply", process=False)
    bunny = object_from_arrays("bunny", np.asarray(mesh.vertices), np.asarray(mesh.faces), albedo=BUNNY_ALBEDO)
    pts, nrm, alb = surface_points([bunny], 100, np.random.default_rng(8))
    err, _ = compare(mitsuba_ref, [bunny], pts, nrm, alb, tmp_path, face_normals=face_normals, rays=1024,
                     bounces=6, bounce_rays=1024)
    print("bunny, shading normals", "face" if face_normals else "smooth", {k: f"{100 * v:.2f}%" for k, v in err.items()})
    assert err["direct"] < TOL_DIRECT and err["all"] < TOL_ALL, err
