"""Finding and cutting the sun's disk out of a probe: a synthetic sky with a known sun, and the real quarry sun."""

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.lighting import Probe, load_probe, project_probe
from prtkit.lighting.envmap import equirect_directions, equirect_row_solid_angles
from prtkit.lighting.sundisk import find_sun, remove_sun
from prtkit.lighting.sun import sun_direction


def test_synthetic_sun_found_measured_and_cut():
    w, h = 1024, 512
    d = equirect_directions(w, h)
    sky = (1.0 + 0.5 * d[..., 1:2]) * np.array([0.5, 0.7, 1.0])        # a smooth blue-ish gradient
    s = sun_direction(30.0, 70.0)
    disk = d @ s > np.cos(np.radians(0.6))
    sun_rgb = 2e4 * np.array([1.0, 0.9, 0.7])
    img = np.where(disk[..., None], sun_rgb, sky).astype(np.float32)
    dw = np.broadcast_to(equirect_row_solid_angles(w, h)[:, None], (h, w))
    # the disk's light above the sky behind it, summed over the same pixels
    expected = ((sun_rgb - sky[disk]) * dw[disk][:, None]).sum(axis=0)
    cut, sun = remove_sun(Probe("equirect", img, "synthetic"))
    np.testing.assert_allclose(sun.irradiance, expected, rtol=2e-3)
    assert np.degrees(np.arccos(np.clip(sun.direction @ s, -1, 1))) < 0.1
    assert cut.pixels.max() < 1.6 and np.all(sun.mask[disk])


def test_quarry_sun_energy_is_moved_not_lost(data_dir):
    probe = load_probe(data_dir / "probes" / "quarry_01_1k.hdr")
    cut, sun = remove_sun(probe)
    # the whole light (band 0) of the capture = the cut probe's + the sun's (a delta of irradiance E has
    # c00 = E Y00 = E / sqrt(4 pi))
    c, cc = project_probe(probe, 1)[0], project_probe(cut, 1)[0]
    np.testing.assert_allclose(cc + sun.irradiance / np.sqrt(4 * np.pi), c, rtol=2e-3)
    assert sun.irradiance.sum() > 0.4 * (c * np.sqrt(4 * np.pi)).sum()   # the sun carries ~half the light
    assert 0.0 < sun.direction[1] < 1.0 and sun.solid_angle < 1e-2
    assert cut.pixels.max() < 1e-2 * probe.pixels.max()


def test_no_sun_in_a_flat_probe():
    with pytest.raises(PrtkitError, match="no sun"):
        find_sun(Probe("equirect", np.ones((32, 64, 3), np.float32), "flat"))
