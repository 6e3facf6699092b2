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

__all__ = ["sun_position", "sun_direction", "parse_time"]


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


def _check_place(latitude: float, longitude: float) -> tuple[float, float]:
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

    lat, lon = _check_place(latitude, longitude)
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
