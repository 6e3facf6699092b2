"""The baker against independent references: analytic irradiance, an analytic occluder, the white furnace,
ray-count convergence, texel/vertex agreement, the gutter, real meshes, determinism and bad input."""

import numpy as np
import pytest
from scipy import integrate
from scipy.special import eval_legendre

from prtkit.bake import bake, bake_points
from prtkit.errors import PrtkitError
from prtkit.io.prtfile import load_prt, save_prt
from prtkit.scene import Scene, load_scene, object_from_arrays
from prtkit.scene.shapes import box_mesh, disk_mesh, plane_mesh, sphere_mesh
from prtkit.sh import eval_sh

Y00 = 0.5 / np.sqrt(np.pi)


def rh_irradiance(L, n):
    """Ramamoorthi-Hanrahan 2001 eq. 13, written out with the SH constants (not prtkit's tables).

    L (9,) in prtkit's basis (Condon-Shortley phase): RH's Y_1-1, Y_11, Y_2-1, Y_21 are the negatives of ours.
    """
    x, y, z = n[:, 0], n[:, 1], n[:, 2]
    k1 = np.sqrt(3 / (4 * np.pi))
    k2 = np.sqrt(15 / (4 * np.pi))
    k20 = np.sqrt(5 / (16 * np.pi))
    k22 = np.sqrt(15 / (16 * np.pi))
    a0, a1, a2 = np.pi, 2 * np.pi / 3, np.pi / 4  # Int max(cos, 0) P_l: pi, 2pi/3, pi/4
    return (a0 * Y00 * L[0]
            + a1 * k1 * (-L[1] * y + L[2] * z - L[3] * x)
            + a2 * (k2 * (L[4] * x * y - L[5] * y * z - L[7] * x * z) + k20 * L[6] * (3 * z * z - 1)
                    + k22 * L[8] * (x * x - y * y)))


def sphere_scene(albedo=0.7):
    v, f, _ = sphere_mesh(1.0, 3)
    return Scene([object_from_arrays("ball", v, f, albedo=albedo)])


def test_unshadowed_sphere_is_rh_irradiance_exactly():
    scene = sphere_scene(0.7)
    prt = bake(scene, order=3, mode="unshadowed", progress=False)
    assert prt.transfer.shape == (642, 1, 9) and prt.metadata["rays_cast"] == 0
    L = np.random.default_rng(3).normal(size=9)
    exit_radiance = prt.transfer[:, 0, :].astype(np.float64) @ L
    expected = 0.7 / np.pi * rh_irradiance(L, prt.normals.astype(np.float64))
    assert np.abs(exit_radiance - expected).max() < 1e-6


def test_shadowed_convex_equals_unshadowed_within_noise():
    scene = sphere_scene(1.0)
    a = bake(scene, order=4, mode="unshadowed", progress=False).transfer
    b = bake(scene, order=4, mode="shadowed", rays=1024, progress=False).transfer
    # stratified MC error of a smooth hemispherical integral at 1024 rays; measured ~4e-4
    assert np.abs(a - b).max() < 3e-3
    assert np.abs(a - b).mean() < 5e-4


def disk_reference(order, alpha):
    """Transfer of a point with normal +Y under a disk subtending half-angle alpha about +Y (rho = 1).

    Visible directions theta in (alpha, 90 deg): a zonal function cos(theta) restricted there. Its ZH
    coefficients g_l = 2 pi Int_0^cos(alpha) Y_l0(mu) mu dmu, rotated to +Y: t_lm = (1/pi) sqrt(4pi/(2l+1)) g_l
    Y_lm(+Y) (Funk-Hecke), integrated here with scipy.
    """
    t = np.zeros(order * order)
    ylm = eval_sh(np.array([[0.0, 1.0, 0.0]]), order)[0]
    for l in range(order):
        g, _ = integrate.quad(lambda mu: np.sqrt((2 * l + 1) / (4 * np.pi)) * eval_legendre(l, mu) * mu, 0,
                              np.cos(alpha), epsabs=1e-13)
        g *= 2 * np.pi
        for m in range(-l, l + 1):
            t[l * l + l + m] = np.sqrt(4 * np.pi / (2 * l + 1)) * g * ylm[l * l + l + m] / np.pi
    return t


def disk_scene():
    v, f, _ = disk_mesh(1.0, 512)
    return Scene([object_from_arrays("lid", v + (0.0, 1.0, 0.0), f, role="blocker", orient="keep")])


def test_disk_occluder_matches_analytic_and_converges():
    order, n_pts = 4, 256
    ref = disk_reference(order, np.arctan(1.0))  # unit disk at height 1: 45 degrees
    scene = disk_scene()
    pts = np.zeros((n_pts, 3))
    nrm = np.tile([0.0, 1.0, 0.0], (n_pts, 1))
    errs = {}
    for rays in (64, 1024):
        e = []
        for seed in range(3):
            prt = bake_points(scene, pts, nrm, order=order, rays=rays, mode="shadowed", seed=seed, progress=False)
            e.append(np.sqrt(np.mean((prt.transfer[:, 0, :] - ref) ** 2)))
        errs[rays] = float(np.mean(e))
    # independent reference, small error at 1024 rays
    assert errs[1024] < 2e-3
    # error falls at least as fast as 1/sqrt(rays) (16x rays -> 1/4 of the error), with 25% slack
    assert errs[1024] / errs[64] < 0.25 * 1.25, errs


@pytest.mark.parametrize("a", [0.5, 0.8])
def test_white_furnace(a):
    v, f, _ = box_mesh(2.0, 4, inward=True)
    box = object_from_arrays("box", v, f, albedo=a, role="blocker", orient="keep")
    rng = np.random.default_rng(1)
    pts = rng.uniform(-0.6, 0.6, (40, 3))
    nrm = rng.normal(size=(40, 3))
    L = np.zeros(4)
    L[0] = 1 / Y00  # uniform radiance 1
    for k in (1, 3):
        prt = bake_points(Scene([box]), pts, nrm, albedo=(a, a, a), order=2, rays=128, bounces=k,
                          direct="unshadowed", progress=False)
        rad = prt.transfer[:, 0, :] @ L
        assert np.allclose(rad, a * (1 - a ** (k + 1)) / (1 - a), rtol=1e-4)
        assert prt.bounces.shape == (k + 1, 40, 1, 4)
        assert np.allclose(prt.bounces[-1, :, 0, :] @ L, a ** (k + 1), rtol=1e-4)
    tol = 1e-3
    prt = bake_points(Scene([box]), pts, nrm, albedo=(a, a, a), order=2, rays=128, tolerance=tol,
                      direct="unshadowed", progress=False)
    k = prt.metadata["bounces"]
    assert a ** k <= tol < a ** (k - 1)  # stopped at the first bounce adding less than tol of the direct light
    assert np.allclose(prt.transfer[:, 0, :] @ L, a * (1 - a ** (k + 1)) / (1 - a), rtol=1e-4)
    assert abs(float(np.mean(prt.transfer[:, 0, :] @ L)) - a / (1 - a)) < tol * a / (1 - a) * 2 / (1 - a)


def test_white_furnace_from_a_scene_file(tmp_path):
    p = tmp_path / "room.toml"
    p.write_text('[[objects]]\nname = "room"\nshape = "box"\nsize = 2.0\ndivisions = 3\ninward = true\n'
                 'albedo = 0.6\nrole = "blocker"\n')
    scene = load_scene(p)
    prt = bake_points(scene, [[0.1, 0.2, -0.3]], [[0.0, 1.0, 0.0]], albedo=(0.6, 0.6, 0.6), order=2, rays=64,
                      bounces=2, direct="unshadowed", progress=False)
    assert abs(prt.transfer[0, 0, 0] / Y00 - 0.6 * (1 - 0.6 ** 3) / 0.4) < 1e-4


def plane_with_ball(div=16):
    """A plane whose vertices sit exactly on texel centres of a (div+1)^2 layout, a ball above it."""
    v, f, _ = plane_mesh((2.0, 2.0), div)
    n = div + 1
    i = np.arange(n)
    uu, ww = np.meshgrid((i + 0.5) / n, (i + 0.5) / n)
    uv = np.stack([uu, 1 - ww], -1).reshape(-1, 2)
    sv, sf, _ = sphere_mesh(0.4, 2)
    return Scene([object_from_arrays("plane", v, f, uvs=uv, albedo=0.6, orient="keep"),
                  object_from_arrays("ball", sv + (0.2, 0.5, 0.0), sf, albedo=0.6, role="blocker")]), n


def test_texel_and_vertex_bakes_agree():
    scene, n = plane_with_ball(16)
    kw = dict(order=3, rays=512, bounces=1, progress=False)
    vert = bake(scene, **kw)
    vert2 = bake(scene, seed=7, **kw)
    tex = bake(scene, texels=(n, n), **kw)
    assert tex.sample_kind == "texels" and tex.texel_resolution == (n, n)
    # match texels to vertices by texel coordinates: vertex (i, j) sits at texel (i, j)
    col, row = tex.texel_coords[:, 0], tex.texel_coords[:, 1]
    inner = np.arange(len(col)) < tex.metadata["n_inner_texels"]
    idx = row[inner] * n + col[inner]
    assert np.allclose(tex.positions[inner], vert.positions[idx], atol=1e-6)
    noise = np.sqrt(np.mean((vert.transfer - vert2.transfer) ** 2))  # MC noise of a difference of two bakes
    diff = np.sqrt(np.mean((tex.transfer[inner] - vert.transfer[idx]) ** 2))
    assert noise > 0 and diff < 1.5 * noise, (diff, noise)


def test_gutter_covers_every_bilinear_lookup(data_dir):
    scene = load_scene(data_dir / "meshes" / "spot_triangulated.obj")
    w = h = 64
    prt = bake(scene, order=2, rays=16, mode="shadowed", texels=(w, h), progress=False)
    filled = np.zeros((h, w), bool)
    filled[prt.texel_coords[:, 1], prt.texel_coords[:, 0]] = True
    assert prt.metadata["n_gutter_texels"] > 0
    obj = scene.objects[0]
    rng = np.random.default_rng(0)
    f = obj.faces[rng.integers(0, len(obj.faces), 20000)]
    b = rng.dirichlet((1, 1, 1), 20000)
    uv = np.einsum("nk,nkj->nj", b, obj.uvs[f])
    x = uv[:, 0] * w - 0.5
    y = (1 - uv[:, 1]) * h - 0.5
    x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
    inside = (uv[:, 0] >= 0) & (uv[:, 0] <= 1) & (uv[:, 1] >= 0) & (uv[:, 1] <= 1)
    for dx in (0, 1):
        for dy in (0, 1):
            cx = np.clip(x0 + dx, 0, w - 1)
            cy = np.clip(y0 + dy, 0, h - 1)
            assert filled[cy[inside], cx[inside]].all()


COMPUTED_NORMALS = "normals computed (angle-weighted face normals)"


# The repairs each real mesh needs, from tests/data/SOURCES.md: bun_zipper.ply winds inward and references
# 34,834 of its 35,947 vertices; the dragon decimation has 16 unreferenced vertices; Spot and the Cornell box
# (per object) need nothing but normals (the files have none). The dragon also has 80 vertices under folds of the
# decimated scan (bake/folds.py; seed 0), filled from their visible neighbours.
@pytest.mark.parametrize("name, expected", [
    ("bun_zipper.ply", {"bun_zipper": ["1113 vertices are used by no triangle", "triangles wound inward",
                                       COMPUTED_NORMALS]}),
    ("dragon_vrip_res3.ply", {"dragon_vrip_res3": ["16 vertices are used by no triangle", COMPUTED_NORMALS,
                                                   "80 vertices enclosed by the surface"]}),  # folds (#9)
    ("CornellBox-Original.obj", {o: [COMPUTED_NORMALS] for o in ("light", "tallBox", "shortBox", "leftWall",
                                                                  "rightWall", "backWall", "ceiling", "floor")}),
    ("spot_triangulated.obj", {"spot_triangulated": [COMPUTED_NORMALS]}),
])
def test_real_meshes_bake_without_nan(data_dir, name, expected):
    prt = bake(data_dir / "meshes" / name, order=3, rays=32, bounces=1, progress=False)
    assert np.all(np.isfinite(prt.transfer))
    active_dc = prt.transfer[:, :, 0].max(axis=1)
    assert (active_dc > 0).mean() > 0.9  # outward normals: most vertices see the sky
    assert_repairs(prt.metadata["repairs"], expected)


def assert_repairs(got: dict, expected: dict):
    """Each object's repair notes are exactly the expected ones, in order (each note starts with its text)."""
    assert set(got) == set(expected), got
    for name, notes in expected.items():
        assert len(got[name]) == len(notes) and all(g.startswith(e) for g, e in zip(got[name], notes)), \
            (name, got[name])


def test_a_mesh_built_to_need_repairs_gets_exactly_those(tmp_path):
    """An icosphere (trimesh's, closed and welded) wound inward, plus one zero-area triangle through a copy of one of
    its vertices, written as PLY and baked by `prtkit bake`: the zero-area face is dropped, its vertex is left unused,
    the winding is flipped, and the bake then sees the sky outward (unoccluded convex surface: t_00 = Y00)."""
    import trimesh

    from prtkit.cli.main import main

    ico = trimesh.creation.icosphere(subdivisions=2)
    v, f = np.asarray(ico.vertices), np.asarray(ico.faces)[:, ::-1]               # inward
    a, b = f[0, 0], f[0, 1]
    v = np.vstack([v, v[a]])                                                     # a copy of vertex a
    f = np.vstack([f, [a, len(v) - 1, b]])                     # two coincident corners: zero area (in float32 too)
    trimesh.Trimesh(v, f, process=False).export(tmp_path / "ball.ply")
    assert main(["bake", str(tmp_path / "ball.ply"), "-o", str(tmp_path / "ball.prt"), "--order", "2",
                 "--rays", "64", "--mode", "shadowed", "-q"]) == 0
    prt = load_prt(tmp_path / "ball.prt")
    assert_repairs(prt.metadata["repairs"], {"ball": ["dropped 1 zero-area triangles",
                                                      "1 vertices are used by no triangle",
                                                      "triangles wound inward", COMPUTED_NORMALS]})
    assert len(prt.mesh_faces) == len(ico.faces)
    np.testing.assert_array_equal(np.sort(prt.mesh_faces[:, ::-1], axis=1), np.sort(ico.faces, axis=1))
    dc = prt.transfer[:-1, :, 0] / prt.albedo[:-1]                               # albedo applied: divide it out
    np.testing.assert_allclose(dc, Y00, rtol=0.02)
    assert np.all(prt.transfer[-1] == 0)                                         # the unused vertex
    # A clean mesh needs no repair but its normals.
    trimesh.Trimesh(ico.vertices, ico.faces, process=False).export(tmp_path / "clean.ply")
    assert main(["bake", str(tmp_path / "clean.ply"), "-o", str(tmp_path / "clean.prt"), "--order", "2",
                 "--rays", "16", "--mode", "shadowed", "-q"]) == 0
    assert_repairs(load_prt(tmp_path / "clean.prt").metadata["repairs"], {"clean": [COMPUTED_NORMALS]})


def test_outward_bunny_sees_the_sky(data_dir):
    """Mean DC of the bunny's shadowed transfer: with inward normals it would be near zero."""
    prt = bake(data_dir / "meshes" / "bun_zipper.ply", order=2, rays=64, mode="shadowed", progress=False)
    used = np.linalg.norm(prt.transfer[:, 0, :], axis=1) > 0
    visibility = prt.transfer[used, 0, 0] / (0.8 * Y00)  # fraction of cosine-weighted sky seen
    assert 0.6 < visibility.mean() < 1.0


def test_deterministic_and_seeded():
    scene, _ = plane_with_ball(8)
    a = bake(scene, order=3, rays=64, bounces=1, seed=3, progress=False, threads=2)
    b = bake(scene, order=3, rays=64, bounces=1, seed=3, progress=False, threads=1)
    c = bake(scene, order=3, rays=64, bounces=1, seed=4, progress=False)
    assert np.array_equal(a.transfer, b.transfer)
    assert not np.array_equal(a.transfer, c.transfer)


def test_albedo_apart_and_colour_bleeding():
    v, f, _ = plane_mesh((4.0, 4.0), 8)
    wall_v, wall_f, _ = plane_mesh((4.0, 2.0), 4)
    wall_v = wall_v @ np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0.0]]).T + (0, 1, -1)  # faces +Z, stands at z=-1
    scene = Scene([object_from_arrays("floor", v, f, albedo=0.5, orient="keep"),
                   object_from_arrays("red", wall_v, wall_f, albedo=(0.9, 0.1, 0.1), role="blocker",
                                      orient="keep")])
    kw = dict(order=3, rays=256, bounces=1, progress=False)
    apart = bake(scene, albedo_apart=True, **kw)
    applied = bake(scene, **kw)
    assert apart.n_channels == 3 and not apart.albedo_applied  # red bounce light makes transfer RGB
    assert np.allclose(applied.transfer, apart.transfer * 0.5, atol=1e-6)
    bounce = applied.bounces[1][:, :, 0]  # DC of the first bounce at floor vertices
    near = (applied.positions[:, 2] > -0.9) & (applied.positions[:, 2] < -0.4)
    assert (bounce[near, 0] > 3 * bounce[near, 1]).all()  # the floor near the red wall turns red


def test_bounce_rays_and_order():
    scene, _ = plane_with_ball(8)
    full = bake(scene, order=4, rays=256, bounces=1, bounce_rays=256, progress=False)
    low = bake(scene, order=4, rays=256, bounces=1, bounce_rays=64, bounce_order=2, progress=False)
    assert np.array_equal(full.bounces[0], low.bounces[0])  # direct pass unchanged
    assert np.all(low.bounces[1][:, :, 4:] == 0)  # bounce truncated to order 2
    assert low.metadata["bounce_rays"] == 64 and low.metadata["bounce_order"] == 2
    # the truncated, cheaper bounce is unbiased: it differs from the full one by no more than two cheap
    # bakes of different seeds differ from each other (pure MC noise)
    low2 = bake(scene, order=4, rays=256, bounces=1, bounce_rays=64, bounce_order=2, seed=5, progress=False)
    rms = lambda a: float(np.sqrt(np.mean(a ** 2)))  # noqa: E731
    noise = rms(low.bounces[1][:, :, :4] - low2.bounces[1][:, :, :4])
    assert 0 < rms(low.bounces[1][:, :, :4] - full.bounces[1][:, :, :4]) < 1.2 * noise


def test_tmax_limits_shadows_to_nearby_occluders():
    scene = disk_scene()
    p, n = np.zeros((1, 3)), np.array([[0.0, 1.0, 0.0]])
    near = bake_points(scene, p, n, order=2, rays=256, mode="shadowed", tmax=0.5, progress=False)
    far = bake_points(scene, p, n, order=2, rays=256, mode="shadowed", progress=False)
    assert abs(near.transfer[0, 0, 0] - Y00) < 1e-6  # the lid at distance >= 1 is ignored
    assert far.transfer[0, 0, 0] < 0.6 * Y00


def test_save_and_load_roundtrip(tmp_path):
    scene, _ = plane_with_ball(4)
    prt = bake(scene, order=3, rays=32, bounces=1, progress=False)
    path = save_prt(tmp_path / "x.prt", prt)
    back = load_prt(path)
    assert np.array_equal(back.transfer, prt.transfer) and back.metadata["mode"] == "interreflected"
    path.write_bytes(path.read_bytes()[:200])
    with pytest.raises(PrtkitError, match="x.prt"):
        load_prt(path)


@pytest.mark.parametrize("kwargs, message", [
    (dict(order=0), "order"), (dict(order=17), "order"), (dict(rays=0), "rays"), (dict(rays=2.5), "rays"),
    (dict(mode="glossy"), "mode"), (dict(bounces=-1), "bounces"), (dict(tolerance=2.0), "tolerance"),
    (dict(bounce_rays=4096), "bounce_rays"), (dict(bounce_order=9), "bounce_order"), (dict(tmin=-1.0), "tmin"),
    (dict(tmin=2.0, tmax=1.0), "tmax"), (dict(direct="soft"), "direct"), (dict(texels=(0, 8)), "texels"),
])
def test_bad_arguments(kwargs, message):
    scene, _ = plane_with_ball(2)
    with pytest.raises(PrtkitError, match=message):
        bake(scene, progress=False, **kwargs)


def test_bad_points():
    scene = disk_scene()
    with pytest.raises(PrtkitError, match="normals"):
        bake_points(scene, [[0, 0, 0]], [[0, 0, 0]], progress=False)
    with pytest.raises(PrtkitError, match="points"):
        bake_points(scene, [[np.nan, 0, 0]], [[0, 1, 0]], progress=False)
    with pytest.raises(PrtkitError, match="albedo"):
        bake_points(scene, [[0, 0, 0]], [[0, 1, 0]], albedo=(2, 0, 0), progress=False)


def test_recasting_past_the_hit_budget_gives_the_same_bake():
    """With no room to keep hits, every bounce casts its rays again (same seed, same rays): same result."""
    scene, _ = plane_with_ball(8)
    kept = bake(scene, order=3, rays=64, bounces=2, progress=False)
    recast = bake(scene, order=3, rays=64, bounces=2, hit_budget=0, progress=False)
    assert kept.metadata["stored_hits"] > 0 and recast.metadata["stored_hits"] == 0
    # plane and ball vertices (both are bounce sources) and the surface-cache points of the plane's triangles
    n_sources = 81 + 162 + kept.metadata["surface_cache"]["extra_points"]
    assert recast.metadata["rays_cast"] == kept.metadata["rays_cast"] + 2 * n_sources * 16  # 2 bounces, 64/4
    assert np.array_equal(kept.transfer, recast.transfer)
