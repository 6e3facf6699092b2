"""A dynamic PRT object lit from a PRV (render/dynamic.py): incident light from the spline, the gradient
analytically from its derivative, rotated into the object's frame. Reference: volume samples at every world
vertex (as tests/volume/test_dynamic.py does for the probe grid) and central differences of the samples."""

import numpy as np

from prtkit.bake import bake
from prtkit.render.dynamic import object_exit_radiance
from prtkit.scene import Scene, object_from_arrays
from prtkit.scene.shapes import sphere_mesh
from prtkit.sh import euler_to_matrix
from prtkit.volume import bake_volume, volume_samples
from prtkit.volume.prv import fit_prv
from prtkit.volume.volume import irradiance_from_incident

from .conftest import sky_coeffs


def test_object_lit_from_the_spline_with_its_analytic_gradient(disk_exitance):
    v, f, _ = sphere_mesh(0.25, 2)
    prt = bake(Scene([object_from_arrays("ball", v, f, albedo=1.0)]), mode="unshadowed", order=3, rays=64,
               progress=False)
    vol = bake_volume(None, exitance=disk_exitance, bounds=((-0.8, 0.1, -0.8), (0.8, 1.3, 0.8)), spacing=0.2,
                      rays=1024, progress=False)
    prv = fit_prv(vol.samples, levels=2, coarse=2, progress=False)
    R = euler_to_matrix(40, 25, -10)
    centre = np.array([0.15, 0.45, -0.1])
    world = prt.positions @ R.T + centre
    light = sky_coeffs(3)
    truth = irradiance_from_incident(volume_samples(disk_exitance, world, 3, 3, 2048, progress=False).radiance(light),
                                     prt.normals @ R.T) / np.pi

    def err(**kw):
        b = object_exit_radiance(prt, prv, light, centre, R, **kw)
        return np.sqrt(np.mean((b - truth) ** 2) / np.mean(truth ** 2))

    e_centre, e_grad = err(), err(world_vertices=world)
    assert e_grad < 0.05 and e_grad < e_centre / 2, (e_centre, e_grad)
    b_wrong = object_exit_radiance(prt, prv, light, centre, np.eye(3), world_vertices=world)
    assert np.sqrt(np.mean((b_wrong - truth) ** 2) / np.mean(truth ** 2)) > 2 * e_grad

    # the spline's analytic gradient against central differences of the samples themselves. Step 0.1: at 0.02
    # the differences are ray noise (57% apart at 1024 rays, whole rays flip at the disk's rim; docs/volume.md),
    # at 0.05 12%, at 0.1 6%
    h = 0.1
    pts = centre + np.concatenate([np.eye(3) * h, -np.eye(3) * h])
    s = volume_samples(disk_exitance, pts, 3, 3, 1024, progress=False).radiance(light)
    fd = (s[:3] - s[3:]) / (2 * h)                               # (3 axes, 9, 3)
    _, g = prv.transfer_and_gradient_at([centre])
    an = np.einsum("acoi,ic->aoc", g[0], light) if g.shape[2] == 3 else np.einsum("aoi,ic->aoc", g[0, :, 0], light)
    # bands 0 and 1 (what irradiance mostly sees)
    assert np.linalg.norm(an[:, :4] - fd[:, :4]) < 0.12 * np.linalg.norm(fd[:, :4])
