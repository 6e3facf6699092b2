"""The sun's position for a time, date and place, and its direction in prtkit's +Y-up world.

The position comes from `astral` (astral.sun.elevation / azimuth), which implements NOAA's solar position
algorithm (the NOAA Solar Calculator, after Meeus, "Astronomical Algorithms", ch. 25), accurate to about 0.01
degree between 1800 and 2100, with atmospheric refraction included in the elevation.

World frame (docs/conventions.md): +Y is up, north is -Z and east is +X, so a sun at elevation e and azimuth a
(degrees clockwise from north, the surveying convention NOAA uses) points along

    d = (sin a cos e, sin e, -cos a cos e).                                                    (1)
"""

from __future__ import annotations

import datetime as _dt

import numpy as np

from ..errors import PrtkitError

__all__ = ["sun_position", "sun_direction", "parse_time", "check_place", "sun_irradiance", "SOLAR_ILLUMINANCE", "WAVELENGTHS"]

#: Extraterrestrial solar illuminance, klx (= kcd sr / m^2, the sky model's units times sr): 128 klx is the
#: illuminance constant of illuminating engineering (IES Lighting Handbook; Darula et al. 2005 give 133.8).
SOLAR_ILLUMINANCE = 128.0
#: Wavelengths (micrometres) standing for the R, G, B channels in the transmittance (near the sRGB primaries'
#: dominant wavelengths).
WAVELENGTHS = np.array([0.610, 0.550, 0.465])


def parse_time(text: str, name: str = "time") -> _dt.datetime:
    """An ISO 8601 date and time ('2026-06-21T12:00', optional offset, default UTC) as an aware datetime.

    Examples
    --------
    >>> parse_time("2026-06-21T12:00").isoformat()
    '2026-06-21T12:00:00+00:00'
    >>> parse_time("2026-06-21T12:00+02:00").utcoffset().total_seconds()
    7200.0
    """
    try:
        t = _dt.datetime.fromisoformat(str(text).strip())
    except ValueError:
        raise PrtkitError(f"{name} {text!r}: expected an ISO date and time such as 2026-06-21T12:00 "
                          "(optionally with +HH:MM; default UTC)") from None
    return t.replace(tzinfo=_dt.timezone.utc) if t.tzinfo is None else t


def check_place(latitude: float, longitude: float) -> tuple[float, float]:
    """(latitude, longitude) as floats, or a PrtkitError naming the one out of range."""
    lat, lon = float(latitude), float(longitude)
    if not np.isfinite(lat) or not -90.0 <= lat <= 90.0:
        raise PrtkitError(f"latitude {latitude!r} is out of range: it must lie in [-90, 90] degrees")
    if not np.isfinite(lon) or not -180.0 <= lon <= 180.0:
        raise PrtkitError(f"longitude {longitude!r} is out of range: it must lie in [-180, 180] degrees")
    return lat, lon


def sun_position(when: _dt.datetime | str, latitude: float, longitude: float = 0.0) -> tuple[float, float]:
    """The sun's apparent elevation and azimuth, degrees, seen from a place at a time (NOAA, via astral).

    Parameters
    ----------
    when : datetime (naive = UTC) or ISO 8601 string
    latitude : float
        Degrees north, in [-90, 90].
    longitude : float
        Degrees east, in [-180, 180].

    Returns
    -------
    elevation : float
        Degrees above the horizon, refraction included (negative at night).
    azimuth : float
        Degrees clockwise from north, in [0, 360).

    Examples
    --------
    >>> e, a = sun_position("2026-06-21T12:02", 51.4779, 0.0)   # Greenwich, solstice noon: 90 - 51.48 + 23.44
    >>> round(e, 1), round(a) in (179, 180, 181)
    (62.0, True)
    """
    from astral import Observer
    from astral.sun import azimuth, elevation

    lat, lon = check_place(latitude, longitude)
    t = parse_time(when) if isinstance(when, str) else when
    if not isinstance(t, _dt.datetime):
        raise PrtkitError(f"time must be a datetime or an ISO string, got {when!r}")
    if t.tzinfo is None:
        t = t.replace(tzinfo=_dt.timezone.utc)
    obs = Observer(latitude=lat, longitude=lon)
    return float(elevation(obs, t, with_refraction=True)), float(azimuth(obs, t)) % 360.0


def sun_direction(elevation: float, azimuth: float) -> np.ndarray:
    """(3,) float64 unit vector towards the sun in prtkit's world, eq. (1); angles in degrees.

    Examples
    --------
    >>> np.round(sun_direction(0.0, 90.0), 12).tolist()     # on the horizon, due east = +X
    [1.0, 0.0, -0.0]
    """
    e, a = np.radians(float(elevation)), np.radians(float(azimuth))
    return np.array([np.sin(a) * np.cos(e), np.sin(e), -np.cos(a) * np.cos(e)])


def sun_irradiance(elevation: float, turbidity: float = 3.0) -> np.ndarray:
    """(3,) float64 RGB illuminance of the sun's disk on a surface facing it, klx, after the atmosphere.

    Direct transmittance per channel, t = exp(-m (tau_R + tau_A)), with

    - m: the relative air mass of Kasten and Young (1989), m = 1 / (cos z + 0.50572 (96.07995 - z)^-1.6364),
      z the zenith angle in degrees;
    - tau_R = 0.008569 lambda^-4 (1 + 0.0113 lambda^-2 + 0.00013 lambda^-4): Rayleigh optical depth at sea
      level (Hansen and Travis 1974's fit), lambda in micrometres;
    - tau_A = beta lambda^-1.3: Angstrom's aerosol law with Preetham et al. (1999)'s beta = 0.04608 T - 0.04586.

    A broadband approximation: three wavelengths stand for the channels (`WAVELENGTHS`), and ozone and water
    vapour are left out. Below the horizon the sun gives nothing.

    Examples
    --------
    >>> E = sun_irradiance(60.0, 3.0)
    >>> bool(80 < E[1] < 128 and E[0] > E[2])      # a clear noon sun: about 100 klx, slightly warm
    True
    """
    e = float(elevation)
    T = float(turbidity)
    if not np.isfinite(e) or not -90.0 <= e <= 90.0:
        raise PrtkitError(f"sun elevation {elevation!r} is out of range [-90, 90] degrees")
    if not np.isfinite(T) or T < 1.0:
        raise PrtkitError(f"turbidity {turbidity!r} must be >= 1")
    if e <= 0.0:
        return np.zeros(3)
    z = 90.0 - e
    m = 1.0 / (np.cos(np.radians(z)) + 0.50572 * (96.07995 - z) ** -1.6364)
    lam = WAVELENGTHS
    tau_r = 0.008569 * lam ** -4 * (1.0 + 0.0113 * lam ** -2 + 0.00013 * lam ** -4)
    tau_a = (0.04608 * T - 0.04586) * lam ** -1.3
    return SOLAR_ILLUMINANCE * np.exp(-m * (tau_r + tau_a))
