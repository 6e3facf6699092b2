"""The PRV's analytic gradient (the light's derivative a dynamic object uses, render/dynamic.py) against
central differences of the volume samples themselves. Shading a turned object from a PRV is tested beside the
probe grid in tests/volume/test_dynamic.py."""

import numpy as np

from prtkit.volume import bake_volume, volume_samples
from prtkit.volume.prv import fit_prv

from .conftest import sky_coeffs


def test_analytic_gradient_against_central_differences_of_the_samples(disk_exitance):
    vol = bake_volume(None, exitance=disk_exitance, bounds=((-0.8, 0.1, -0.8), (0.8, 1.3, 0.8)), spacing=0.2,
                      rays=1024, progress=False)
    prv = fit_prv(vol.samples, levels=2, coarse=2, progress=False)
    light = sky_coeffs(3)
    centre = np.array([0.15, 0.45, -0.1])
    # Step 0.1: at 0.02 the differences are ray noise (57% apart at 1024 rays, whole rays flip at the disk's
    # rim; docs/volume.md), at 0.05 12%, at 0.1 6%
    h = 0.1
    pts = centre + np.concatenate([np.eye(3) * h, -np.eye(3) * h])
    s = volume_samples(disk_exitance, pts, 3, 3, 1024, progress=False).radiance(light)
    fd = (s[:3] - s[3:]) / (2 * h)                               # (3 axes, 9, 3)
    _, g = prv.transfer_and_gradient_at([centre])
    an = np.einsum("acoi,ic->aoc", g[0], light)
    # bands 0 and 1 (what irradiance mostly sees)
    assert np.linalg.norm(an[:, :4] - fd[:, :4]) < 0.12 * np.linalg.norm(fd[:, :4])
    # the test can fail: the gradient of the coarse level alone misses the finer level's share
    coarse = fit_prv(vol.samples, levels=1, coarse=8, progress=False)
    _, gc = coarse.transfer_and_gradient_at([centre])
    ac = np.einsum("acoi,ic->aoc", gc[0], light)
    assert np.linalg.norm(ac[:, :4] - fd[:, :4]) > np.linalg.norm(an[:, :4] - fd[:, :4])
