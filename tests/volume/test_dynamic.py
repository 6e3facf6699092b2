"""A dynamic object lit by the volume: a unit-albedo sphere with its own (unshadowed) PRT, turned, above the red
disk. Reference: the incident radiance sampled exactly at every world vertex (volume_samples there), shaded
as rho / pi E(n) (the sphere is convex: unshadowed transfer is exact)."""

import numpy as np
import pytest

from prtkit.bake import bake
from prtkit.render.dynamic import object_exit_radiance
from prtkit.scene import Scene, object_from_arrays
from prtkit.scene.shapes import sphere_mesh
from prtkit.sh import euler_to_matrix
from prtkit.volume import bake_volume, volume_samples
from prtkit.volume.volume import irradiance_from_incident

from .conftest import sky_coeffs


@pytest.mark.parametrize("kind", ["grid", "prv"])
def test_object_shading_from_the_volume_with_gradients(disk_exitance, kind):
    """kind "grid": the probes' stored gradients; "prv": a parameterised radiance volume (docs/prv.md) fitted to
    a 0.2 grid without gradients, whose gradient is the spline's analytic derivative."""
    v, f, _ = sphere_mesh(0.25, 2)
    ball = object_from_arrays("ball", v, f, albedo=1.0)
    prt = bake(Scene([ball]), mode="unshadowed", order=3, rays=64, progress=False)
    box = ((-0.8, 0.1, -0.8), (0.8, 1.3, 0.8))
    if kind == "grid":
        vol = bake_volume(None, exitance=disk_exitance, bounds=box, spacing=0.4, rays=2048, gradients=3,
                          progress=False)
    else:
        from prtkit.volume.prv import fit_prv

        vol = fit_prv(bake_volume(None, exitance=disk_exitance, bounds=box, spacing=0.2, rays=1024,
                                  progress=False).samples, levels=2, coarse=2, progress=False)
    R = euler_to_matrix(40, 25, -10)
    centre = np.array([0.15, 0.45, -0.1])
    world = prt.positions @ R.T + centre
    light = sky_coeffs(3)
    truth = irradiance_from_incident(volume_samples(disk_exitance, world, 3, 3, 2048, progress=False).radiance(light),
                                     prt.normals @ R.T) / np.pi

    def err(**kw):
        b = object_exit_radiance(prt, vol, light, centre, R, **kw)
        return np.sqrt(np.mean((b - truth) ** 2) / np.mean(truth ** 2))

    e_centre, e_grad = err(), err(world_vertices=world)  # measured 4.4% and 0.9%
    assert e_grad < 0.05 and e_grad < e_centre / 2, (e_centre, e_grad)
    # a wrong frame (no rotation into the object) is visibly wrong: the test can fail
    b_wrong = object_exit_radiance(prt, vol, light, centre, np.eye(3), world_vertices=world)
    assert np.sqrt(np.mean((b_wrong - truth) ** 2) / np.mean(truth ** 2)) > 2 * e_grad


def test_object_darkens_in_the_dark_room(rooms_exitance):
    v, f, _ = sphere_mesh(0.2, 2)
    prt = bake(Scene([object_from_arrays("ball", v, f, albedo=0.8)]), mode="unshadowed", order=3, rays=64,
               progress=False)
    vol = bake_volume(None, exitance=rooms_exitance, bounds=((-1.9, 0.1, -0.9), (1.9, 1.9, 0.9)), spacing=0.5,
                      rays=256, progress=False)
    light = np.zeros((9, 3))
    light[0] = np.sqrt(4 * np.pi)
    lit = object_exit_radiance(prt, vol, light, [-1.0, 0.8, 0.0]).mean()
    dark = object_exit_radiance(prt, vol, light, [1.0, 0.8, 0.0]).mean()
    assert dark < 0.01 * lit
