"""Volume samples against analytic references: the sky seen from open space, a lit floor disk below a probe, the
inside of a closed object (back faces)."""

import numpy as np
import pytest

from prtkit.bake.exitance import exit_transfer
from prtkit.errors import PrtkitError
from prtkit.scene import Scene, object_from_arrays
from prtkit.scene.shapes import sphere_mesh
from prtkit.sh import eval_sh, lambertian_band_factors, sphere_quadrature
from prtkit.sh.basis import band_of
from prtkit.volume import radiance_probes, volume_samples

from .conftest import DISK_ALBEDO, DISK_RADIUS, sky_coeffs


def _reference_disk(height, light, order_out):
    """SH projection (quadrature of degree 400, independent of the estimator) of the radiance a point at
    `height` above the disk centre sees: the sky l(w), except the disk's cap below, of exit radiance
    rho E(up) / pi with E(up) = sum_l A_l l_l0-rotated (Ramamoorthi-Hanrahan; exact for a band-limited sky)."""
    d, w = sphere_quadrature(400)
    n_in = int(np.sqrt(len(light)))
    e_up = (lambertian_band_factors(n_in)[band_of(n_in)] * eval_sh(np.array([[0.0, 1.0, 0.0]]), n_in)[0]) @ light
    b = np.asarray(DISK_ALBEDO) * e_up / np.pi                                           # (3,)
    cos_cap = height / np.hypot(height, DISK_RADIUS)
    in_cap = -d[:, 1] >= cos_cap
    f = eval_sh(d, n_in) @ light
    f[in_cap] = b
    return eval_sh(d, order_out).T @ (w[:, None] * f)                                  # (n_out2, 3)


@pytest.mark.parametrize("height", [0.5, 2.0])
def test_probe_above_lit_disk_matches_analytic_projection(disk_exitance, height):
    light = sky_coeffs(3)
    vs = volume_samples(disk_exitance, [[0.0, height, 0.0]], 3, 4, rays=4096, progress=False)
    assert vs.transfer.shape == (1, 3, 16, 9)
    got = vs.radiance(light)[0]
    ref = _reference_disk(height, light, 4)
    rel = np.sqrt(np.mean((got - ref) ** 2) / np.mean(ref ** 2))
    assert rel < 0.01, rel
    assert vs.backface[0] == 0.0


def test_transfer_is_linear_in_the_sky(disk_exitance):
    """T(x) l for two skies and their sum (the sky can change at run time)."""
    vs = volume_samples(disk_exitance, [[0.2, 0.4, -0.1]], 3, 3, rays=512, progress=False)
    a, b = sky_coeffs(3), sky_coeffs(3)[::-1].copy()
    np.testing.assert_allclose(vs.radiance(a + b), vs.radiance(a) + vs.radiance(b), rtol=1e-5, atol=1e-6)


def test_probe_inside_closed_object_sees_only_back_faces():
    ball = object_from_arrays("ball", *sphere_mesh(1.0, 3)[:2], albedo=0.5)
    ex = exit_transfer(Scene([ball]), mode="shadowed", order=2, rays=64, progress=False)
    vs = volume_samples(ex, [[0.1, 0.0, 0.2], [0.0, 3.0, 0.0]], 2, 2, rays=256, progress=False)
    assert vs.backface[0] == 1.0 and np.all(vs.transfer[0] == 0)
    # outside, 2 radii above the ball's top: the ball covers a cap of asin(1/3) below
    assert vs.backface[1] == 0.0
    # the probe is 0.224 from the centre: every distance to the unit sphere lies in [0.776, 1.224]
    assert vs.depth[0, ..., 0].max() < 1.23 and vs.depth[0, ..., 0].min() > 0.77


def test_plain_probes_shape_and_bad_light(disk_exitance):
    vs = volume_samples(disk_exitance, [[0, 1, 0], [0.5, 1, 0]], 3, 2, rays=256, progress=False)
    assert vs.radiance(sky_coeffs(3)).shape == (2, 4, 3)
    with pytest.raises(PrtkitError, match="light must be"):
        radiance_probes(vs.transfer, np.ones((4, 3)))
    with pytest.raises(PrtkitError, match="order_in 4"):
        volume_samples(disk_exitance, [[0, 1, 0]], 4, 2, progress=False)
