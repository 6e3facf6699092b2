"""The CPU renderer against closed forms: Lambertian spheres, the probe behind them, texel seams."""

from __future__ import annotations

import json

import numpy as np
import pytest

from prtkit.io.prtfile import PRTData
from prtkit.lighting.envmap import equirect_directions
from prtkit.lighting.probe import Probe
from prtkit.render.background import probe_environment, rotated
from prtkit.render.camera import look_at, orbit
from prtkit.render.relight import exit_radiance
from prtkit.render.renderer import View, texel_index_map

ALBEDO = np.array([0.8, 0.6, 0.4])


def sphere_normals_at_pixels(camera, radius=1.0):
    """Analytic ray-sphere intersection at every pixel centre: (H*W, 3) normals, NaN on a miss."""
    o, d = camera.rays()
    o, d = o.astype(np.float64), d.astype(np.float64)
    b = np.einsum("ij,ij->i", o, d)
    disc = b * b - (np.einsum("ij,ij->i", o, o) - radius * radius)
    t = -b - np.sqrt(np.where(disc > 0, disc, np.nan))
    return (o + t[:, None] * d) / radius, d


def interior(camera, normals, d, min_cos=0.35):
    """Pixels well inside the silhouette (facing the camera), where a tessellated sphere is a fair stand-in."""
    return np.isfinite(normals[:, 0]) & (-np.einsum("ij,ij->i", normals, d) > min_cos)


def test_sphere_under_a_directional_light_is_the_sh_limited_lambertian_image(closed_form):
    """Delta light from l, order 3: E(n) = sum_l A_l (2l+1)/(4 pi) P_l(n.l) = 1/4 + cos/2 + 5/32 (3 cos^2 - 1)."""
    prt = closed_form.sphere_prt(order=3, subdivisions=5, albedo=ALBEDO)
    l = np.array([0.5, 0.7, 0.5]) / np.linalg.norm([0.5, 0.7, 0.5])
    from prtkit.sh import eval_sh

    light = eval_sh(l, 3)[:, None] * np.ones((1, 3))          # radiance coefficients of a unit delta light
    cam = orbit(20, 15, distance=4.0, target=(0, 0, 0), fov=40, width=96, height=96)
    img = View(prt, cam, spp=1).shade(exit_radiance(prt, light)).reshape(-1, 3)
    n, d = sphere_normals_at_pixels(cam)
    inside = interior(cam, n, d)
    c = n[inside] @ l
    expected = (ALBEDO / np.pi)[None, :] * (0.25 + c / 2 + 5.0 / 32.0 * (3 * c * c - 1))[:, None]
    assert inside.sum() > 2500
    err = np.abs(img[inside] - expected).max() / expected.max()
    assert err < 0.005, err


def test_sphere_under_grace_cathedral_matches_ramamoorthi_hanrahan_formula(closed_form, data_dir):
    """The published 9 coefficients and R&H's closed-form irradiance (eq. 13, constants c1..c5)."""
    table = json.loads((data_dir / "ramamoorthi2001_sh9.json").read_text())
    rh = table["table_high_precision"]["grace_cathedral"]
    names = table["coefficient_order"]
    L = np.array([rh[k] for k in names], dtype=np.float64)              # (9, 3), R&H basis: no (-1)^m phase
    ours = L * np.array([1, -1, 1, -1, 1, -1, 1, -1, 1])[:, None]        # odd m: Condon-Shortley sign
    prt = closed_form.sphere_prt(order=3, subdivisions=5, albedo=(1.0, 1.0, 1.0))
    cam = orbit(-35, -20, distance=4.5, target=(0, 0, 0), fov=35, width=80, height=80)
    img = View(prt, cam, spp=1).shade(exit_radiance(prt, ours)).reshape(-1, 3)
    n, d = sphere_normals_at_pixels(cam)
    inside = interior(cam, n, d)
    x, y, z = (n[inside][:, i:i + 1] for i in range(3))
    c1, c2, c3, c4, c5 = 0.429043, 0.511664, 0.743125, 0.886227, 0.247708
    Lc = dict(zip(names, L))
    E = (c1 * Lc["L22"] * (x * x - y * y) + c3 * Lc["L20"] * z * z + c4 * Lc["L00"] - c5 * Lc["L20"]
         + 2 * c1 * (Lc["L2m2"] * x * y + Lc["L21"] * x * z + Lc["L2m1"] * y * z)
         + 2 * c2 * (Lc["L11"] * x + Lc["L1m1"] * y + Lc["L10"] * z))
    err = np.abs(img[inside] - E / np.pi).max() / (E / np.pi).max()
    assert err < 0.005, err


def test_background_shows_the_probe_in_the_camera_ray_direction(closed_form):
    """A bright spot in a synthetic equirect probe appears at the pixel whose ray points at it."""
    W, H = 256, 128
    spot = np.array([-0.6, 0.35, -0.72])
    spot /= np.linalg.norm(spot)
    dirs = equirect_directions(W, H)
    probe = np.exp(-(1 - dirs @ spot) * 100.0)[..., None] * np.array([1.0, 0.5, 0.25])
    # The object sits off to the side; the camera looks roughly towards the spot, not straight at it.
    prt = closed_form.sphere_prt(order=1, subdivisions=1, radius=0.1, center=(5, -5, 5))
    cam = look_at((0, 0, 0), spot + np.array([0.1, -0.05, 0.05]), fov=60, width=120, height=90)
    env = probe_environment(Probe("equirect", probe.astype(np.float32)))
    img = View(prt, cam, spp=1).shade(np.zeros((prt.n_samples, 3)), env)
    lum = img[..., 0]
    rows, cols = np.nonzero(lum > 0.5 * lum.max())
    w = lum[rows, cols]
    centre = np.array([np.average(cols + 0.5, weights=w), np.average(rows + 0.5, weights=w)])
    expected = cam.project(cam.eye + spot)[0]
    assert np.abs(centre - expected).max() < 1.0, (centre, expected)
    assert 0.95 < lum.max() <= 1.0
    row, col = np.unravel_index(np.argmax(lum), lum.shape)
    np.testing.assert_allclose(img[row, col] / img[row, col, 0], [1.0, 0.5, 0.25], rtol=1e-4)
    # Turning the lighting by R moves the spot to R spot.
    R = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])       # 90 degrees about +Y
    cam2 = look_at((0, 0, 0), R @ spot, fov=60, width=120, height=90)
    img2 = View(prt, cam2, spp=1).shade(np.zeros((prt.n_samples, 3)), rotated(env, R))
    r2, c2 = np.unravel_index(np.argmax(img2[..., 0]), img2.shape[:2])
    assert abs(r2 + 0.5 - 45) <= 1 and abs(c2 + 0.5 - 60) <= 1 and img2[..., 0].max() > 0.95


def cube_atlas(res=(48, 32)):
    """A cube whose six faces are separate UV charts in a 3x2 atlas with gutters; a texel bake of it.

    Sample radiance = the chart's own colour, so any pixel that mixes in an unbaked (gutter) texel, another
    chart or the background shows a colour that is not one of the six.
    """
    W, H = res
    verts, uvs, faces, ts = [], [], [], []
    axes = [(0, 1), (0, -1), (1, 1), (1, -1), (2, 1), (2, -1)]
    margin = 0.1  # 1.6 texels: a gutter of 3.2 texels between charts, as a texel baker leaves
    for k, (ax, sgn) in enumerate(axes):
        a, b = [i for i in range(3) if i != ax]
        cu, cv = k % 3, k // 3
        for s, t in [(-1, -1), (1, -1), (1, 1), (-1, 1)]:
            p = np.zeros(3)
            p[ax], p[a], p[b] = sgn, s, t
            verts.append(p)
            uvs.append([(cu + margin + (1 - 2 * margin) * (s + 1) / 2) / 3,
                        (cv + margin + (1 - 2 * margin) * (t + 1) / 2) / 2])
        base = 4 * k
        faces += [[base, base + 1, base + 2], [base, base + 2, base + 3]]
    verts, uvs = np.array(verts), np.array(uvs)
    col, row = np.meshgrid(np.arange(W), np.arange(H))
    u, v = (col + 0.5) / W, 1 - (row + 0.5) / H
    chart = np.full((H, W), -1)
    for k in range(6):
        cu, cv = k % 3, k // 3
        inside = ((u > (cu + margin) / 3) & (u < (cu + 1 - margin) / 3)
                  & (v > (cv + margin) / 2) & (v < (cv + 1 - margin) / 2))
        chart[inside] = k
    rr, cc = np.nonzero(chart >= 0)
    colours = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0, 1, 1], [1, 0, 1]], dtype=np.float32)
    n = len(rr)
    prt = PRTData(
        transfer=np.zeros((n, 1, 1), np.float32), order=1, sample_kind="texels",
        positions=np.zeros((n, 3), np.float32), normals=np.tile([0, 1, 0], (n, 1)).astype(np.float32),
        albedo=np.ones((n, 3), np.float32), mesh_vertices=verts.astype(np.float32),
        mesh_faces=np.array(faces, np.int32), mesh_uvs=uvs.astype(np.float32), texel_resolution=(W, H),
        texel_coords=np.stack([cc, rr], axis=1).astype(np.int32))
    return prt.validate(), colours[chart[rr, cc]], colours


def test_texel_bake_render_has_no_gutter_bleeding():
    prt, radiance, colours = cube_atlas()
    cam = orbit(35, 30, bounds=[[-1, -1, -1], [1, 1, 1]], width=120, height=120)
    view = View(prt, cam, spp=1)
    img = view.shade(radiance, background=lambda d: np.full((len(d), 3), 7.0, np.float32))
    covered = view.alpha.ravel() == 1
    px = img.reshape(-1, 3)[covered]
    dist = np.abs(px[:, None, :] - colours[None]).max(axis=2).min(axis=1)
    assert covered.sum() > 3000
    assert dist.max() < 1e-5, f"{(dist > 1e-5).sum()} pixels mix in a colour from outside their chart"
    assert len(np.unique(np.round(px, 4), axis=0)) == 3   # three faces of the cube face the camera


def test_texel_index_map_fills_gutters_with_nearest_baked_texel():
    tc = np.array([[0, 0], [3, 0]])
    index, baked = texel_index_map(tc, (4, 1))
    assert index.tolist() == [[0, 0, 1, 1]] and baked.tolist() == [[True, False, False, True]]


def test_antialiasing_gives_fractional_coverage_only_at_the_silhouette(closed_form):
    prt = closed_form.sphere_prt(order=1, subdivisions=3)
    cam = orbit(0, 0, distance=4.0, target=(0, 0, 0), fov=40, width=64, height=64)
    view = View(prt, cam, spp=16, seed=3)
    frac = (view.alpha > 0) & (view.alpha < 1)
    n, d = sphere_normals_at_pixels(cam)
    rim = np.abs(np.einsum("ij,ij->i", n, d)).reshape(64, 64) < 0.5
    assert frac.sum() > 50
    assert np.all(rim[frac] | ~np.isfinite(n[:, 0]).reshape(64, 64)[frac])
    # Coverage area ~ the projected (tessellated) disc: within 2% of the analytic pi r^2 in pixels.
    r_px = 32 / np.tan(np.radians(20)) * np.tan(np.arcsin(1 / 4.0))
    assert abs(view.alpha.sum() / (np.pi * r_px ** 2) - 1) < 0.02


def test_a_real_texel_bake_renders_without_seams():
    """prtkit's own texel bake of a box with one UV chart per face. A convex box shadows nothing, so under an
    order-2 light each face has one exit radiance, which the vertex bake of the same box gives too. Any texel
    from outside a face's chart (the background, a gutter, another face, a flipped v) would show."""
    from prtkit import bake
    from prtkit.lighting import directional_light
    from prtkit.scene import Scene, object_from_arrays
    from prtkit.scene.shapes import box_mesh, plane_mesh

    v, f, _ = box_mesh((1.0, 1.0, 1.0), 1)
    _, _, puv = plane_mesh((1.0, 1.0), 1)                     # box faces are plane grids in this vertex order
    margin = 0.08
    uvs = np.concatenate([(np.array([k % 3, k // 3]) + margin + (1 - 2 * margin) * puv) / [3, 2]
                          for k in range(6)])
    albedo = np.array([0.7, 0.5, 0.3])
    scene = Scene([object_from_arrays("box", v, f, uvs=uvs, albedo=albedo, orient="keep")])
    texels = bake.bake(scene, order=2, rays=256, mode="shadowed", texels=(48, 32), progress=False)
    verts = bake.bake(scene, order=2, rays=256, mode="shadowed", progress=False)
    assert texels.sample_kind == "texels" and verts.sample_kind == "vertices"
    light = directional_light([0.3, 0.8, 0.5], [1.0, 1.0, 1.0], 2)
    light[0] += np.sqrt(4 * np.pi) * 0.3                       # plus a constant sky of radiance 0.3
    cam = orbit(35, 30, bounds=[[-0.5, -0.5, -0.5], [0.5, 0.5, 0.5]], width=100, height=100)
    view_t, view_v = View(texels, cam, spp=1), View(verts, cam, spp=1)
    assert np.array_equal(view_t.alpha, view_v.alpha)
    red = lambda d: np.full((len(d), 3), 7.0, np.float32)
    img_t = view_t.shade(exit_radiance(texels, light), red).reshape(-1, 3)
    img_v = view_v.shade(exit_radiance(verts, light), red).reshape(-1, 3)
    covered = view_t.alpha.ravel() == 1
    assert covered.sum() > 2500
    faces_seen = np.unique(np.round(img_v[covered], 2), axis=0)
    assert len(faces_seen) == 3                                # three faces, three different radiances
    np.testing.assert_allclose(img_t[covered], img_v[covered], atol=3e-3)
