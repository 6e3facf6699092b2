"""The daylight light term and `prtkit render --time-lapse`: the sky and sun it adds, the sun's atmospheric
transmittance against published optical depths, frames brightening toward noon, and one-line errors."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image, ImageSequence

from prtkit.cli.main import main
from prtkit.errors import PrtkitError
from prtkit.io.prtfile import save_prt
from prtkit.lighting import directional_light
from prtkit.lighting.sky import PreethamSky, sky_sh
from prtkit.lighting.sun import sun_irradiance, sun_position
from prtkit.render.lights import parse_light


def run(args, capsys):
    code = main([str(a) for a in args])
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.fixture
def prt_file(tmp_path, closed_form):
    path = tmp_path / "ball.prt"
    save_prt(path, closed_form.sphere_prt(order=4, subdivisions=3, albedo=(0.8, 0.8, 0.8)))
    return path


def test_sun_transmittance_published_depths():
    # Clean air (T = 1: Preetham's beta = 0.00022), sun at the zenith (Kasten-Young air mass 0.9997): the
    # green channel is attenuated by the Rayleigh optical depth at 550 nm, 0.0973 (Bodhaine et al. 1999, table 3).
    E = sun_irradiance(90.0, 1.0)
    assert E[1] == pytest.approx(128.0 * np.exp(-0.0973 * 0.9997 - 0.00022 * 0.55 ** -1.3), rel=2e-3)
    # Rayleigh depth at 450 nm is 0.2236 (Bodhaine table 3), at 600 nm 0.0684: blue dims most.
    assert E[2] < E[1] < E[0]
    # Lower sun, longer path (air mass 2 at 60 deg zenith): more attenuation, redder.
    low = sun_irradiance(30.0, 3.0)
    assert np.all(low < sun_irradiance(90.0, 3.0)) and low[2] / low[0] < E[2] / E[0]
    assert not sun_irradiance(-1.0, 3.0).any()


def test_daylight_term_is_sky_plus_sun():
    light = parse_light("daylight:time=2026-06-21T10:00,lat=48.14,lon=11.58,turbidity=4,albedo=0.3", 4)
    e, a = sun_position("2026-06-21T10:00", 48.14, 11.58)
    E = sun_irradiance(e, 4.0)
    sky = PreethamSky(e, a, 4.0, 0.3, sun_irradiance=E)
    np.testing.assert_allclose(light.coeffs, sky_sh(sky, 4) + directional_light(sky.sun, E / np.pi, 4),
                               rtol=1e-12)
    skyonly = parse_light(f"daylight:elevation={e},azimuth={a},turbidity=4,albedo=0.3,sun=0", 4)
    np.testing.assert_allclose(skyonly.coeffs, sky_sh(PreethamSky(e, a, 4.0, 0.3), 4), rtol=1e-12)
    # The background is the sky itself (full resolution, not its SH), as for a probe.
    np.testing.assert_allclose(light.environment(np.array([[0.0, 1.0, 0.0]])), sky.radiance([[0, 1, 0]]),
                               rtol=1e-6)


@pytest.mark.parametrize("spec, match", [
    ("daylight:time=2026-06-21T10:00,lat=95", "latitude"), ("daylight:lat=10,foo=1", "KEY=VALUE"),
    ("daylight:time=2026-06-21T10:00,elevation=3", "either"), ("daylight:turbidity=0.5", "turbidity"),
    ("daylight:time=noon", "ISO"), ("daylight:elevation=x", "number"),
])
def test_bad_daylight(spec, match):
    with pytest.raises(PrtkitError, match=match):
        parse_light(spec, 3)


def test_time_lapse_gif(prt_file, tmp_path, capsys):
    out = tmp_path / "day.gif"
    code, stdout, _ = run(["render", prt_file, "--light", "daylight:lat=0,lon=0,turbidity=3", "--time-lapse",
                           "2026-03-20T04:00/2026-03-20T12:00/5", "--camera", "0,0", "--width", 32, "--height",
                           32, "--spp", 1, "--background", "black", "-o", out], capsys)
    assert code == 0 and "5 frames" in stdout
    frames = [np.asarray(f.convert("RGB"), dtype=float) for f in ImageSequence.Iterator(Image.open(out))]
    assert len(frames) == 5
    means = [f.mean() for f in frames]
    # 04:00 at the equator is night (sun 31 deg below the horizon): black; 06:00 is twilight (sun about
    # 2 deg below: a faded sky, no sun); then brighter towards noon.
    assert means[0] == 0
    assert 0 < means[1] < means[2] < means[3] < means[4]


@pytest.mark.parametrize("extra, match", [
    (["--time-lapse", "2026-06-21T05:00/2026-06-21T04:00/3"], "END must come after"),
    (["--time-lapse", "2026-06-21T05:00/2026-06-21T09:00/1"], "FRAMES"),
    (["--time-lapse", "yesterday/today/3"], "ISO"),
])
def test_time_lapse_errors(prt_file, tmp_path, capsys, extra, match):
    out = tmp_path / "x.gif"
    code, _, err = run(["render", prt_file, "--light", "daylight:lat=10"] + extra + ["-o", out], capsys)
    assert code == 2 and match in err and len(err.strip().splitlines()) == 1 and not out.exists()


def test_time_lapse_needs_daylight_and_latitude_in_range(prt_file, tmp_path, capsys):
    out = tmp_path / "x.gif"
    code, _, err = run(["render", prt_file, "--light", "sky:1,1,1", "--time-lapse",
                        "2026-06-21T05:00/2026-06-21T09:00/3", "-o", out], capsys)
    assert code == 2 and "daylight" in err and not out.exists()
    code, _, err = run(["render", prt_file, "--light", "daylight:lat=-91", "--time-lapse",
                        "2026-06-21T05:00/2026-06-21T09:00/3", "-o", out], capsys)
    assert code == 2 and "latitude" in err and len(err.strip().splitlines()) == 1 and not out.exists()
