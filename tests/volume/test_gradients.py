"""SH gradients: against finite differences of the analytic projection, the Taylor error shrinking as O(h^2),
interpolation with gradients against trilinear at the same density, and mid-range local lights (Annen 2004)."""

import numpy as np
import pytest

from prtkit.scene.shapes import sphere_mesh
from prtkit.volume import bake_volume, volume_samples
from prtkit.volume.gradients import central_difference, central_difference_points, gradient_directions
from prtkit.volume.midrange import extrapolation_errors
from prtkit.volume.volume import irradiance_from_incident

from prtkit.lighting import cone_light

from .conftest import DISK_ALBEDO, DISK_RADIUS, sky_coeffs
from .test_samples import _reference_disk


def _grad(ex, x, dirs, step, rays=4096):
    pts = central_difference_points([x], dirs, step)
    t = volume_samples(ex, pts, 3, 3, rays, progress=False).transfer
    return central_difference(t, 1, len(dirs), step)[0]  # (g, c, 9, 9)


def _disk_cap(height, order=3):
    """Incident radiance SH at `height` above the disk centre under the constant sky of radiance 1 (analytic):
    1 everywhere except the disk's cap below, of exit radiance rho (E = pi): 1 + (rho - 1) cap."""
    out = np.zeros((order * order, 3))
    out[0] = np.sqrt(4 * np.pi)
    return out + cone_light([0, -1, 0], np.arctan(DISK_RADIUS / height), np.asarray(DISK_ALBEDO) - 1, order,
                            normalization="none")


@pytest.mark.parametrize("height", [0.5])
def test_vertical_gradient_matches_analytic_derivative(disk_exitance, height):
    """d L_in / d y above the disk centre, constant sky: the estimator's central difference (step 0.05, 4096
    rays) against the derivative of the analytic cap projection (central difference of step 1e-5).

    Measured at h = 0.5: step 0.01 / 0.02 / 0.05 / 0.1 give 13% / 5.7% / 1.0% / 1.7% (4096 rays) and 2.6% / 1.8% /
    0.6% / 0.9% (16384): below ~0.05 the rays crossing the disk's rim (whole rays flip between hit and miss) set a
    noise floor ~ 1 / (R^(3/4) step), above it the O(step^2) truncation grows. The bake's default step is
    spacing / 8."""
    light = np.zeros((9, 3))
    light[0] = np.sqrt(4 * np.pi)
    g = _grad(disk_exitance, [0.0, height, 0.0], gradient_directions(1), 0.05)[0]   # (c, 9, 9)
    got = np.einsum("coi,ic->oc", g, light)
    ref = (_disk_cap(height + 1e-5) - _disk_cap(height - 1e-5)) / 2e-5
    rel = np.sqrt(np.mean((got - ref) ** 2) / np.mean(ref ** 2))
    assert rel < 0.02, rel


def test_taylor_error_shrinks_as_h_squared(disk_exitance):
    """First-order Taylor from the probe at 0.5 above the disk (its value and vertical gradient from the
    estimator) against the analytic incident radiance at 0.5 + h: the error falls ~4x per halving (O(h^2))."""
    light = np.zeros((9, 3))
    light[0] = np.sqrt(4 * np.pi)
    x = [0.0, 0.5, 0.0]
    g = np.einsum("coi,ic->oc", _grad(disk_exitance, x, gradient_directions(1), 0.05)[0], light)
    f0 = volume_samples(disk_exitance, [x], 3, 3, 4096, progress=False).radiance(light)[0]
    errs = [np.abs(f0 + h * g - _disk_cap(0.5 + h)).max() for h in (0.4, 0.2, 0.1)]
    assert errs[0] / errs[1] > 3.0 and errs[1] / errs[2] > 3.0, errs  # below h ~ 0.05 the gradient's ~1% error shows


@pytest.fixture(scope="module")
def disk_truth(disk_exitance):
    """Random points and normals in the volume's box and the irradiance sampled there with 16384 rays: the mean of
    two seeds other than the probes' (no shared ray pattern), and its own relative noise (the seeds' difference,
    / 2 for their mean)."""
    rng = np.random.default_rng(8)
    q = rng.uniform([-0.8, 0.15, -0.8], [0.8, 1.35, 0.8], (150, 3))
    nrm = rng.normal(size=(150, 3))
    light = sky_coeffs(3)
    e1, e2 = (irradiance_from_incident(volume_samples(disk_exitance, q, 3, 3, 16384, seed=s, progress=False)
                                       .radiance(light), nrm) for s in (1, 2))
    noise = 0.5 * np.sqrt(np.mean((e1 - e2) ** 2) / np.mean(e1 ** 2))
    return q, nrm, light, 0.5 * (e1 + e2), noise


def _err(vol, truth_set, **kw):
    q, nrm, light, truth, _ = truth_set
    e = vol.irradiance_at(q, nrm, light, visibility=False, **kw)
    return np.sqrt(np.mean((e - truth) ** 2) / np.mean(truth ** 2))


def test_gradient_interpolation_beats_trilinear(disk_exitance, disk_truth):
    """Same probes (2048 rays; at spacing 0.4 the grid's box is the whole query box, nothing is clamped): the
    Hermite-like blend with 3 gradients is >= 2x more accurate than trilinear against the high-ray reference,
    whose own noise is well below both errors; 1 gradient (vertical) helps less but still helps."""
    b = ((-0.8, 0.15, -0.8), (0.8, 1.35, 0.8))
    vol = bake_volume(None, exitance=disk_exitance, bounds=b, spacing=0.4, rays=2048, gradients=3, progress=False)
    assert np.allclose(vol.bounds, b)
    e_tri = _err(vol, disk_truth, gradients=False)
    e_grad = _err(vol, disk_truth)
    assert disk_truth[4] < e_grad / 4, (disk_truth[4], e_grad)
    assert e_grad < e_tri / 2, (e_tri, e_grad)
    one = bake_volume(None, exitance=disk_exitance, bounds=b, spacing=0.4, rays=2048, gradients=1, progress=False)
    assert _err(one, disk_truth) < e_tri


def _vertical_gradient_error(ex, height, step, rays, gradient_rays=None):
    """The bake's vertical gradient of one probe above the disk centre (constant sky) against the analytic one."""
    vol = bake_volume(None, exitance=ex, bounds=((0, height, 0), (0, height, 0)), spacing=1.0, rays=rays, gradients=1,
                      gradient_step=step, gradient_rays=gradient_rays, progress=False)
    light = np.zeros((9, 3))
    light[0] = np.sqrt(4 * np.pi)
    got = np.einsum("coi,ic->oc", vol.samples.gradients[0, 0].astype(np.float64), light)
    ref = (_disk_cap(height + 1e-5) - _disk_cap(height - 1e-5)) / 2e-5
    return np.sqrt(np.mean((got - ref) ** 2) / np.mean(ref ** 2))


def test_gradient_rays_cut_the_stencils_noise(disk_exitance):
    """A short step (0.02) at 0.5 above the disk is noise-limited: with the probes' 1024 rays the gradient is 41%
    off the analytic derivative (whole rays flip at the rim within the step), with 16384 stencil rays 1.8%."""
    few = _vertical_gradient_error(disk_exitance, 0.5, 0.02, 1024)
    many = _vertical_gradient_error(disk_exitance, 0.5, 0.02, 1024, gradient_rays=16384)
    assert many < 0.03 and many < few / 4, (few, many)


def test_stencil_stays_on_the_probes_side_of_surfaces(disk_exitance):
    """A probe 0.1 above the disk with a step of 0.15: x - h s would lie below the disk (the plain central
    difference is 500% off); the bake shortens the step to half the free distance and matches the analytic
    derivative within 1% (measured 0.46%). Right above the disk it differences one-sidedly."""
    pts = central_difference_points([[0.0, 0.1, 0.0]], gradient_directions(1), 0.15)
    t = volume_samples(disk_exitance, pts, 3, 3, 16384, progress=False).transfer
    light = np.zeros((9, 3))
    light[0] = np.sqrt(4 * np.pi)
    plain = np.einsum("coi,ic->oc", central_difference(t, 1, 1, 0.15)[0, 0], light)
    ref = (_disk_cap(0.1 + 1e-5) - _disk_cap(0.1 - 1e-5)) / 2e-5
    assert np.sqrt(np.mean((plain - ref) ** 2) / np.mean(ref ** 2)) > 1.0
    assert _vertical_gradient_error(disk_exitance, 0.1, 0.15, 1024, gradient_rays=16384) < 0.01
    # 0.005 above it a symmetric step would be 0.0025 (noise-dominated): one-sided into the free side, 5.7%
    assert _vertical_gradient_error(disk_exitance, 0.005, 0.1, 1024, gradient_rays=16384) < 0.1


def test_midrange_light_gradient_error_falls_quadratically():
    """A light of radius 0.1 at distance d from a unit-radius object: centre-only error ~ 1/d, with the gradient
    ~ 1/d^2 (Annen et al. 2004, fig. 4)."""
    v = sphere_mesh(1.0, 2)[0]
    e = {d: extrapolation_errors(v, [0.0, d, 0.3 * d], 0.1, 3) for d in (4.0, 8.0, 16.0)}
    for a, b in ((4.0, 8.0), (8.0, 16.0)):
        assert 1.6 < e[a]["centre"] / e[b]["centre"] < 2.6
        assert e[a]["gradient"] / e[b]["gradient"] > 3.2
    assert all(x["gradient"] < x["centre"] / 3 for x in e.values())
