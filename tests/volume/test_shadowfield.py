"""The object occlusion field (prtkit.volume.shadowfield; Zhou et al. 2005) against re-bakes of the floor with
the object in place (the baker's own shadow rays), for a turned box above a floor under a sky."""

import numpy as np
import pytest

from prtkit.bake import bake
from prtkit.scene import Scene, object_from_arrays
from prtkit.scene.shapes import box_mesh, plane_mesh
from prtkit.sh import euler_to_matrix
from prtkit.volume.shadowfield import shadow_field, shadowed_exit_radiance

ORDER = 4


def _sky():
    rng = np.random.default_rng(11)
    l = rng.normal(0, 0.25, (ORDER * ORDER, 3))
    l[0] = 3.0
    l[2] = 1.5                                    # brighter overhead: a soft shadow under the box
    return l


@pytest.fixture(scope="module")
def scene():
    fv, ff = plane_mesh(3.0, 24)[:2]
    floor = object_from_arrays("floor", fv, ff, albedo=0.7)
    bv, bf, _ = box_mesh((0.5, 0.3, 0.4), 2)
    field = shadow_field(bv, bf, order=ORDER, shells=10, resolution=16, reach=6.0, rays=1024)
    alone = bake(Scene([floor]), mode="shadowed", order=ORDER, rays=1024, progress=False)
    return floor, (bv, bf), field, alone


@pytest.mark.parametrize("centre, angles, turned", [((0.2, 0.45, -0.1), (30, 0, 70), True),
                                                    ((-0.5, 0.8, 0.3), (60, 20, 10), False)])
def test_shadow_field_against_a_rebake_with_the_object(scene, centre, angles, turned):
    """Measured: ignoring the object 7.6% / 4.9%, the shadow field 0.48% / 0.46% (relative RMS on the floor
    within 2 of the box), the field left unturned 0.81% on the box tipped on its side."""
    floor, (bv, bf), field, alone = scene
    R = euler_to_matrix(*angles)
    placed = object_from_arrays("box", bv @ R.T + np.asarray(centre), bf, albedo=0.5, role="blocker")
    rebake = bake(Scene([floor, placed]), mode="shadowed", order=ORDER, rays=1024, progress=False)
    light = _sky()
    truth = np.einsum("vci,ic->vc", np.broadcast_to(rebake.transfer, (rebake.n_samples, 3, ORDER ** 2)), light)
    base = np.einsum("vci,ic->vc", np.broadcast_to(alone.transfer, (alone.n_samples, 3, ORDER ** 2)), light)
    got = shadowed_exit_radiance(alone.transfer, alone.positions, light, field, centre, R)
    near = np.linalg.norm(alone.positions - np.asarray(centre), axis=1) < 2.0     # the shadow's neighbourhood

    def rel(a):
        return float(np.sqrt(np.mean((a[near] - truth[near]) ** 2) / np.mean(truth[near] ** 2)))

    e_none, e_field = rel(base), rel(got)
    assert e_none > 0.03                            # the object does darken the floor
    assert e_field < 0.3 * e_none and e_field < 0.03
    if turned:   # leaving the field in the world's frame is measurably worse: the rotation matters
        wrong = shadowed_exit_radiance(alone.transfer, alone.positions, light, field, centre, np.eye(3))
        assert rel(wrong) > 1.3 * e_field
