"""The sun split's terms: the ray-traced direct sun against Lambert's law and a known shadow, the indirect
term as the bounce parts only, and the one-line errors of `prtkit render --sun-split`."""

from __future__ import annotations

import types
from dataclasses import replace

import numpy as np
import pytest
import trimesh

from prtkit.cli.main import main
from prtkit.io.prtfile import save_prt
from prtkit.lighting import directional_light
from prtkit.render.relight import exit_radiance
from prtkit.render.sunsplit import split_radiance, sun_direct, sun_indirect, sun_visibility


def test_direct_sun_is_lambert_on_a_convex_sphere(closed_form):
    prt = closed_form.sphere_prt(order=3, subdivisions=3, albedo=(0.8, 0.6, 0.4))
    s = np.array([1.0, 2.0, 0.5]) / np.linalg.norm([1.0, 2.0, 0.5])
    E = np.array([3.0, 2.0, 1.0])
    got = sun_direct(prt, s, E)
    lambert = prt.albedo / np.pi * E * np.maximum(prt.normals @ s, 0)[:, None]   # nothing shadows a sphere
    np.testing.assert_allclose(got, lambert, rtol=1e-5, atol=1e-6)


def test_shadow_of_a_box_on_a_plane():
    plane = trimesh.creation.box(extents=(4.0, 0.02, 4.0))
    plane.apply_translation((0, -0.01, 0))
    box = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    box.apply_translation((0, 1.5, 0))
    mesh = trimesh.util.concatenate([plane, box])
    xs = np.array([-1.5, -0.25, 0.0, 0.25, 1.5])
    pos = np.stack([xs, np.zeros(5), np.zeros(5)], axis=1)
    fake = types.SimpleNamespace(mesh_vertices=mesh.vertices, mesh_faces=mesh.faces, positions=pos,
                                 normals=np.tile([0.0, 1.0, 0.0], (5, 1)))
    np.testing.assert_array_equal(sun_visibility(fake, [0, 1, 0]), [1, 0, 0, 0, 1])     # sun overhead
    # a sun 45 degrees towards +x casts the shadow 1.5 units along -x: the point at -1.5 is in it
    assert sun_visibility(fake, [1, 1, 0])[0] == 0 and sun_visibility(fake, [1, 1, 0])[-1] == 1


def test_indirect_is_the_bounce_parts(closed_form):
    prt = closed_form.sphere_prt(order=4, subdivisions=2)
    b0 = prt.transfer
    b1 = 0.2 * b0
    prt = replace(prt, transfer=b0 + b1, bounces=np.stack([b0, b1]))
    s, E = np.array([0.0, 1.0, 0.0]), np.array([2.0, 2.0, 2.0])
    L = directional_light(s, E / np.pi, 4)
    np.testing.assert_allclose(sun_indirect(prt, s, E), exit_radiance(replace(prt, transfer=b1, bounces=None), L),
                               rtol=1e-4, atol=1e-6)
    sky = np.zeros((16, 3))
    sky[0] = 0.3
    total = split_radiance(prt, sky, s, E)
    np.testing.assert_allclose(total, exit_radiance(prt, sky) + sun_indirect(prt, s, E) + sun_direct(prt, s, E),
                               rtol=1e-6)


def _run(args, capsys):
    code = main([str(a) for a in args])
    return code, capsys.readouterr().err


def test_sun_split_cli_errors(tmp_path, closed_form, data_dir, capsys):
    path = tmp_path / "ball.prt"
    save_prt(path, closed_form.sphere_prt(order=3, subdivisions=2))      # no bounce parts
    out = tmp_path / "x.png"
    quarry = data_dir / "probes" / "quarry_01_1k.hdr"
    for args, match in [([quarry], "bounce parts"), (["uffizi+sky:1,1,1"], "not a sum"),
                        ([quarry, "--bounce", 0], "--sun-split")]:
        code, err = _run(["render", path, "--sun-split", "--width", 16, "--height", 16, "-o", out, "--light"]
                         + args, capsys)
        assert code == 2 and match in err and not out.exists(), err


def test_per_pixel_shadow_agrees_with_per_sample_on_a_fine_plane():
    from prtkit.io.prtfile import PRTData
    from prtkit.render.camera import orbit
    from prtkit.render.renderer import View
    from prtkit.render.sunsplit import sun_direct_image
    from prtkit.scene.shapes import plane_mesh

    pv, pf, _ = plane_mesh((4.0, 4.0), 120)
    box = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    box.apply_translation((0, 1.5, 0))
    box = box.subdivide().subdivide()
    v = np.concatenate([pv, box.vertices]).astype(np.float32)
    f = np.concatenate([pf, box.faces + len(pv)]).astype(np.int32)
    n = np.concatenate([np.tile([0.0, 1.0, 0.0], (len(pv), 1)), box.vertex_normals]).astype(np.float32)
    alb = np.full((len(v), 3), 0.5, np.float32)
    prt = PRTData(transfer=np.zeros((len(v), 3, 1), np.float32), order=1, sample_kind="vertices", positions=v,
                  normals=n, albedo=alb, albedo_applied=True, mesh_vertices=v, mesh_faces=f, metadata={})
    s, E = np.array([1.0, 1.0, 0.0]) / np.sqrt(2), np.array([2.0, 2.0, 2.0])
    cam = orbit(0.0, 60.0, bounds=(v.min(0), v.max(0)), width=96, height=96)
    view = View(prt, cam, spp=4)
    per_pixel = sun_direct_image(prt, cam, s, E, spp=4)
    per_sample = view.shade(sun_direct(prt, s, E))
    lit = 0.5 / np.pi * 2.0 * np.cos(np.radians(45))          # the sunlit plane: (rho / pi) E cos 45
    assert per_pixel.max() == pytest.approx(lit, rel=0.02) or per_pixel.max() > lit   # box tops are brighter
    plane_lit = np.isclose(per_pixel[..., 0], lit, rtol=0.02).mean()
    dark = (per_pixel[..., 0] < 0.02 * lit) & (view.alpha > 0.99)
    assert plane_lit > 0.1 and dark.mean() > 0.02                 # a lit plane with a shadow in view
    assert np.abs(per_pixel - per_sample).mean() < 0.03 * np.abs(per_sample).mean() + 1e-3 * lit
