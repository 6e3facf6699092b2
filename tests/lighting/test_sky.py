"""The sun's position against published solar geometry, the Preetham sky against its paper's equations worked by
hand and against physical invariants, its SH projection against an independent equirect projection, and the
sky table's interpolation against direct projection."""

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.lighting import Probe, project_probe
from prtkit.lighting.envmap import equirect_directions
from prtkit.lighting.sky import PreethamSky, SkyTable, sky_sh, zenith_xyY
from prtkit.lighting.sun import sun_direction, sun_position

# Rec. 709 luminance weights (ITU-R BT.709 item 3.2): Y of linear sRGB, independent of the XYZ->RGB matrix used.
LUMA = np.array([0.2126, 0.7152, 0.0722])


def test_sun_at_solstice_noon_greenwich():
    # At solar noon the elevation is 90 - latitude + declination; the 2026 June solstice declination is
    # 23.436 deg (Astronomical Almanac), the Royal Observatory at 51.4779 N; solar noon there is ~12:01:45 UTC.
    e, a = sun_position("2026-06-21T12:01:45", 51.4779, 0.0)
    assert e == pytest.approx(90.0 - 51.4779 + 23.436, abs=0.05)
    assert a == pytest.approx(180.0, abs=0.5)


def test_equation_of_time_early_november():
    # The equation of time peaks at +16 min 25 s about November 3: solar noon at longitude 0 is 11:43:35 UTC,
    # when the sun crosses the meridian (azimuth 180 north of the tropics). 0.5 deg of azimuth is ~1 minute.
    e, a = sun_position("2026-11-03T11:43:35", 45.0, 0.0)
    assert a == pytest.approx(180.0, abs=0.5)
    # Declination on Nov 3 is about -15.0 deg (Almanac): noon elevation 90 - 45 - 15.
    assert e == pytest.approx(30.0, abs=0.4)


def test_equinox_sunrise_east_and_longitude():
    # Near the March equinox the sun rises due east everywhere; 15 deg of longitude west is one hour later.
    e1, a1 = sun_position("2026-03-20T06:07", 0.0, 0.0)
    e2, a2 = sun_position("2026-03-20T07:07", 0.0, -15.0)
    assert a1 == pytest.approx(90.0, abs=0.5) and abs(e1) < 1.0
    assert e2 == pytest.approx(e1, abs=0.05) and a2 == pytest.approx(a1, abs=0.05)


def test_sun_direction_frame():
    np.testing.assert_allclose(sun_direction(90.0, 0.0), [0, 1, 0], atol=1e-12)
    np.testing.assert_allclose(sun_direction(0.0, 0.0), [0, 0, -1], atol=1e-12)    # north = -Z
    np.testing.assert_allclose(sun_direction(0.0, 180.0), [0, 0, 1], atol=1e-12)   # south = +Z


@pytest.mark.parametrize("kwargs", [dict(latitude=91.0), dict(latitude=-90.5), dict(longitude=181.0),
                                    dict(latitude=float("nan"))])
def test_bad_place(kwargs):
    args = dict(latitude=10.0, longitude=0.0) | kwargs
    with pytest.raises(PrtkitError, match="out of range"):
        sun_position("2026-06-21T12:00", **args)


def test_bad_time():
    with pytest.raises(PrtkitError, match="ISO"):
        sun_position("2026-13-45T99:00", 10.0, 0.0)


def test_zenith_by_hand():
    # Preetham appendix A.2 evaluated by hand for T = 4, theta_s = 30 deg (0.5236 rad):
    # chi = (4/9 - 4/120)(pi - 1.0472) = 0.41111 * 2.0944 = 0.86103, tan chi = 1.16398,
    # Y_z = (16.1812 - 4.9710) * 1.16398 - 0.862 + 2.4192 = 14.6056 kcd/m^2.
    # The chromaticity polynomial is re-typed here from the appendix (not imported) and evaluated separately.
    x, y, Y = zenith_xyY(4.0, np.radians(30.0))
    assert Y == pytest.approx(14.6056, rel=1e-4)
    t = np.array([16.0, 4.0, 1.0])
    th = np.array([0.52360 ** 3, 0.52360 ** 2, 0.52360, 1.0])
    mx = np.array([[0.00166, -0.00375, 0.00209, 0], [-0.02903, 0.06377, -0.03202, 0.00394],
                   [0.11693, -0.21196, 0.06052, 0.25886]])
    assert x == pytest.approx(t @ mx @ th, abs=1e-5)
    assert 0.24 < x < 0.30 and 0.25 < y < 0.32      # bluish white, as the paper's sky colours


def test_sky_luminance_and_colour_at_zenith():
    # The RGB radiance at the zenith has the model's zenith luminance (eq. 2 with F/F = 1) and chromaticity.
    for T, e in [(2.0, 60.0), (5.0, 20.0), (9.0, 45.0)]:
        sky = PreethamSky(e, 137.0, T)
        rgb = sky.radiance(np.array([[0.0, 1.0, 0.0]]))[0]
        x, y, Y = zenith_xyY(T, np.radians(90.0 - e))
        assert LUMA @ rgb == pytest.approx(Y, rel=2e-4)
        assert rgb[2] > rgb[0]              # a clear zenith is blue


def test_sky_shape_physics():
    sky = PreethamSky(30.0, 180.0, 3.0, ground_albedo=0.3)
    s = sky.sun
    # circumsolar brightening: 5 deg from the sun is brighter than 90 deg away at the same zenith angle
    near = np.array([s[0], s[1], s[2]]) * np.cos(np.radians(5)) + np.array([0, 1, 0]) * np.sin(np.radians(5))
    near /= np.linalg.norm(near)
    far = np.array([1.0, near[1], 0.0]) / np.linalg.norm([1.0, near[1], 0.0])
    L = sky.radiance(np.stack([near, far])) @ LUMA
    assert L[0] > 3 * L[1]
    # the ground: rho E_h / pi, E_h by a separate brute-force midpoint sum over the upper hemisphere
    n = 400
    t = (np.arange(n) + 0.5) * (np.pi / 2 / n)
    p = (np.arange(2 * n) + 0.5) * (np.pi / n)
    tt, pp = np.meshgrid(t, p, indexing="ij")
    d = np.stack([np.sin(tt) * np.cos(pp), np.cos(tt), np.sin(tt) * np.sin(pp)], -1).reshape(-1, 3)
    w = (np.sin(tt) * np.cos(tt)).ravel() * (np.pi / 2 / n) * (np.pi / n)
    E = w @ sky.radiance(d)
    np.testing.assert_allclose(sky.radiance(np.array([[0.3, -1.0, 0.1]]))[0], 0.3 * E / np.pi, rtol=2e-3)


def test_twilight_and_night():
    day0 = PreethamSky(0.0, 90.0, 3.0)
    dusk = PreethamSky(-3.0, 90.0, 3.0)
    night = PreethamSky(-10.0, 90.0, 3.0)
    d = np.array([[0.0, 1.0, 0.0], [0.5, 0.5, 0.0]])
    np.testing.assert_allclose(dusk.radiance(d), 0.5 * day0.radiance(d), rtol=1e-12)
    assert not night.radiance(d).any()


@pytest.mark.parametrize("bad", [dict(turbidity=1.0), dict(turbidity=12.0), dict(sun_elevation=95.0),
                                 dict(ground_albedo=-0.1), dict(ground_albedo=1.5), dict(sun_irradiance=-1.0)])
def test_bad_sky(bad):
    args = dict(sun_elevation=30.0, sun_azimuth=0.0, turbidity=3.0) | bad
    with pytest.raises(PrtkitError):
        PreethamSky(**args)


def test_sh_projection_against_equirect():
    # An independent route: the sky rasterised to a 1024 x 512 equirect probe and projected by prtkit's probe
    # code (per-pixel solid angles), against the Gauss-Legendre projection split at the horizon.
    sky = PreethamSky(35.0, 120.0, 4.0, ground_albedo=0.25)
    w, h = 1024, 512
    img = sky.radiance(equirect_directions(w, h).reshape(-1, 3)).reshape(h, w, 3).astype(np.float32)
    ref = project_probe(Probe("equirect", img, "sky"), 5)
    c = sky_sh(sky, 5)
    assert np.linalg.norm(c - ref) / np.linalg.norm(ref) < 2e-3
    # and the quadrature has converged: doubling the nodes changes the result by < 1e-4
    c2 = sky_sh(sky, 5, nodes=256)
    assert np.linalg.norm(c - c2) / np.linalg.norm(c2) < 1e-4


def test_table_interpolation():
    el = np.arange(0.0, 90.0 + 1e-9, 10.0)
    tu = [2.0, 2.5, 3.0, 4.0, 6.0, 8.0, 10.0]
    table = SkyTable.build(3, elevations=el, turbidities=tu, ground_albedo=0.2)
    for e, az, T in [(5.0, 100.0, 2.7), (47.0, 250.0, 5.0), (83.0, 10.0, 9.0), (-2.0, 300.0, 3.3)]:
        direct = sky_sh(PreethamSky(e, az, T, 0.2), 3)
        got = table(e, az, T)
        assert np.linalg.norm(got - direct) / np.linalg.norm(direct) < 3e-3, (e, az, T)
    assert not table(-7.0, 0.0, 3.0).any()
    with pytest.raises(PrtkitError):
        table(30.0, 0.0, 1.0)
