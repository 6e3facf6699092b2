"""The viewer's daylight: tables that let the page relight a bake through a day without projecting anything.

The page's time slider needs, for any minute of the day, the sky's SH and the sun. Both are precomputed here:

- `sun`: (n_times, 6) float32, per 10 minutes over 24 hours from the start time: the sun's elevation and
  azimuth (degrees, NOAA via prtkit.lighting.sun) and its RGB illuminance after the atmosphere (klx);
- `sky`: (n_elevations, order**2, 3) float32, the Preetham sky (minus the sun; ground lit by sky and sun) for
  a sun due north at elevations -6..90 degrees every degree (prtkit.lighting.sky). The page interpolates
  linearly in elevation and turns the coefficients about +Y by the azimuth (Ry(-azimuth)), the same rotation
  `SkyTable` applies. The linear interpolation error at 1 degree is measured in benchmarks/sky_bench.py.

The sun itself is the viewer's shadow-mapped DirectionalLight (docs/sky.md: the terms of the split).
"""

from __future__ import annotations

import datetime as _dt

import numpy as np

from ..errors import PrtkitError
from ..lighting.sky import TWILIGHT_DEGREES, PreethamSky, sky_sh
from ..lighting.sun import check_place, parse_time, sun_irradiance, sun_position

__all__ = ["daylight_tables", "parse_daylight_option", "STEP_MINUTES"]

STEP_MINUTES = 10


def parse_daylight_option(text: str) -> dict:
    """The --daylight value 'time=DATE[THH:MM],lat=..,lon=..[,turbidity=..][,albedo=..]' as typed keywords.

    Examples
    --------
    >>> parse_daylight_option("time=2026-06-21,lat=48.1,lon=11.6")["latitude"]
    48.1
    """
    from ..render.lights import parse_daylight

    params = parse_daylight(text)
    if "time" not in params:
        raise PrtkitError(f"--daylight {text!r}: needs time= (the day's start, e.g. 2026-06-21), lat= and lon=")
    for bad in ("elevation", "azimuth", "sun"):
        if bad in params:
            raise PrtkitError(f"--daylight {text!r}: {bad}= is set by the time and place")
    try:
        lat, lon = float(params.get("lat", 0.0)), float(params.get("lon", 0.0))
        turbidity, albedo = float(params.get("turbidity", 3.0)), float(params.get("albedo", 0.2))
    except ValueError:
        raise PrtkitError(f"--daylight {text!r}: lat, lon, turbidity and albedo must be numbers") from None
    lat, lon = check_place(lat, lon)
    return dict(start=parse_time(params["time"], "--daylight time"), latitude=lat, longitude=lon,
                turbidity=turbidity, albedo=albedo)


def daylight_tables(order: int, start: _dt.datetime, latitude: float, longitude: float, turbidity: float = 3.0,
                    albedo: float = 0.2) -> dict:
    """The manifest fields and arrays of the viewer's daylight (module docstring).

    Returns
    -------
    dict with 'start' (ISO str), 'latitude', 'longitude', 'turbidity', 'albedo', 'stepMinutes',
    'elevations' [first, step, count], 'sun' (n_times, 6) float32 and 'sky' (n_elevations, order**2, 3) float32.
    """
    PreethamSky(45.0, 0.0, turbidity, albedo)               # checks turbidity and albedo before the work
    times = [start + _dt.timedelta(minutes=STEP_MINUTES * k) for k in range(24 * 60 // STEP_MINUTES + 1)]
    sun = np.zeros((len(times), 6), dtype=np.float32)
    for k, t in enumerate(times):
        e, a = sun_position(t, latitude, longitude)
        sun[k, :2] = e, a
        sun[k, 2:5] = sun_irradiance(e, turbidity)
    elevations = np.arange(-TWILIGHT_DEGREES, 90.0 + 1e-9, 1.0)
    sky = np.array([sky_sh(PreethamSky(e, 0.0, turbidity, albedo, sun_irradiance=sun_irradiance(e, turbidity)),
                           order) for e in elevations], dtype=np.float32)
    return {"start": start.isoformat(), "latitude": latitude, "longitude": longitude, "turbidity": turbidity,
            "albedo": albedo, "stepMinutes": STEP_MINUTES, "elevations": [float(elevations[0]), 1.0, len(elevations)],
            "sun": sun, "sky": sky}
