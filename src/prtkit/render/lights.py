"""Light specifications for rendering: a probe file, a coefficient file or analytic lights, as SH + background.

A specification is one or more terms joined by '+' (their SH coefficients add up):

    uffizi | grace                a probe bundled with prtkit (prtkit.lighting.bundled_probe)
    PATH.hdr|.exr|.pfm|.dds|...   a light probe in any layout prtkit reads (equirect, angular map, cube cross,
                                  DDS cube); projected to the bake's order and windowed against ringing
                                  (prtkit.lighting.relighting; window 'auto' unless told otherwise, against
                                  the exit radiance of `transfer` when it is given)
    PATH.json                     SH radiance coefficients (prtkit.io.coeffs)
    sun:dx,dy,dz[:r,g,b]          a directional light from direction (dx, dy, dz) (towards the light); colour =
                                  exit radiance of a white diffuse surface facing it, D3DX's normalisation
                                  (prtkit.lighting.analytic.directional_light)
    sky:r,g,b                     constant radiance from every direction
    daylight:KEY=VALUE,...        the Preetham clear sky plus the sun (prtkit.lighting.sky, sun; docs/sky.md):
                                  time=ISO (default UTC), lat=, lon= (degrees) or elevation=, azimuth= (degrees
                                  clockwise from north); turbidity= (3), albedo= (ground, 0.2), sun=1|0 (the
                                  sun as an SH directional light, on by default). Units: kcd/m^2 and klx.

The background of a render is the first probe term (seen through its own lookup, full resolution), else the
SH reconstruction of coefficient files; analytic terms alone give a black background.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import PrtkitError
from ..io.coeffs import load_coeffs
from ..lighting.probe import load_probe
from ..lighting.relighting import RELIGHT_WINDOW, relighting_coeffs
from .background import probe_environment, sh_environment

__all__ = ["Light", "parse_light", "parse_daylight", "daylight", "BUNDLED", "DAYLIGHT_KEYS"]

BUNDLED = ("uffizi", "grace")


@dataclass
class Light:
    """Lighting resolved for one bake order.

    Attributes
    ----------
    coeffs : (order**2, 3) float64
        Radiance SH coefficients in prtkit's +Y-up frame.
    environment : callable or None
        `env(directions (k, 3)) -> (k, 3)` radiance for the background; None when only analytic lights.
    description : str
        What it was made from, for reports and image metadata.
    """

    coeffs: np.ndarray
    environment: object
    description: str


def _floats(text: str, n: int, what: str) -> np.ndarray:
    try:
        vals = np.array([float(x) for x in text.split(",")], dtype=np.float64)
    except ValueError:
        raise PrtkitError(f"light {what!r}: expected {n} comma-separated numbers, got {text!r}") from None
    if vals.shape != (n,) or not np.all(np.isfinite(vals)):
        raise PrtkitError(f"light {what!r}: expected {n} comma-separated finite numbers, got {text!r}")
    return vals


DAYLIGHT_KEYS = ("time", "lat", "lon", "elevation", "azimuth", "turbidity", "albedo", "sun")


def parse_daylight(text: str) -> dict:
    """The KEY=VALUE pairs of a daylight term (module docstring) as a dict of strings, keys checked.

    Examples
    --------
    >>> parse_daylight("time=2026-06-21T12:00,lat=48.1,lon=11.6")["lat"]
    '48.1'
    """
    out = {}
    for item in filter(None, (x.strip() for x in text.split(","))):
        key, eq, value = item.partition("=")
        key = key.strip().lower()
        if not eq or key not in DAYLIGHT_KEYS:
            raise PrtkitError(f"light 'daylight:{text}': {item!r} is not KEY=VALUE with KEY one of "
                              f"{', '.join(DAYLIGHT_KEYS)}")
        out[key] = value.strip()
    if "time" in out and ("elevation" in out or "azimuth" in out):
        raise PrtkitError(f"light 'daylight:{text}': give either time= (with lat=, lon=) or elevation=, azimuth=")
    return out


def _number(params: dict, key: str, default: float) -> float:
    try:
        v = float(params.get(key, default))
    except ValueError:
        raise PrtkitError(f"daylight {key}={params[key]!r} is not a number") from None
    if not np.isfinite(v):
        raise PrtkitError(f"daylight {key}={params[key]!r} must be finite")
    return v


def daylight(params: dict, order: int, when=None):
    """(coeffs (order**2, 3), environment, sky) of a daylight term; `when` (datetime) overrides time=."""
    from ..lighting.analytic import directional_light
    from ..lighting.sky import PreethamSky, sky_sh
    from ..lighting.sun import check_place, sun_irradiance, sun_position

    lat, lon = check_place(_number(params, "lat", 0.0), _number(params, "lon", 0.0))
    turbidity = _number(params, "turbidity", 3.0)
    albedo = _number(params, "albedo", 0.2)
    if when is not None or "time" in params:
        elevation, azimuth = sun_position(when if when is not None else params["time"], lat, lon)
    else:
        elevation, azimuth = _number(params, "elevation", 45.0), _number(params, "azimuth", 180.0)
    with_sun = params.get("sun", "1").lower() not in ("0", "off", "no", "false")
    E_sun = sun_irradiance(elevation, turbidity) if with_sun else np.zeros(3)
    sky = PreethamSky(elevation, azimuth, turbidity, albedo, sun_irradiance=E_sun)   # the ground sees the sun
    coeffs = sky_sh(sky, order)
    if E_sun.any():
        # directional_light's colour is the exit radiance of a white diffuse surface facing it: E / pi.
        coeffs = coeffs + directional_light(sky.sun, E_sun / np.pi, order)
    return coeffs, (lambda d: np.asarray(sky.radiance(d), dtype=np.float32)), sky


def _term(spec: str, order: int, window: str = RELIGHT_WINDOW, when=None, transfer=None, rotations=None):
    """(coeffs, environment or None, is_probe) for one term."""
    s = spec.strip()
    low = s.lower()
    if low.startswith("daylight:") or low == "daylight":
        coeffs, env, _ = daylight(parse_daylight(s[9:]), order, when)
        return coeffs, env, True
    if low.startswith("sun:"):
        parts = s[4:].split(":")
        if len(parts) > 2:
            raise PrtkitError(f"light {s!r}: use sun:dx,dy,dz or sun:dx,dy,dz:r,g,b")
        d = _floats(parts[0], 3, s)
        if np.linalg.norm(d) < 1e-12:
            raise PrtkitError(f"light {s!r}: the sun direction must not be zero")
        colour = _floats(parts[1], 3, s) if len(parts) == 2 else np.ones(3)
        from ..lighting.analytic import directional_light

        return np.asarray(directional_light(d / np.linalg.norm(d), colour, order), dtype=np.float64), None, False
    if low.startswith("sky:"):
        c = np.zeros((order * order, 3))
        c[0] = _floats(s[4:], 3, s) * np.sqrt(4.0 * np.pi)   # L(d) = c00 Y00, Y00 = 1 / sqrt(4 pi)
        return c, None, False
    if low in BUNDLED:
        from ..lighting import bundled_probe

        s = str(bundled_probe(low))
    path = Path(s)
    if not path.is_file():
        raise PrtkitError(f"light {spec!r}: no such file, and not one of {', '.join(BUNDLED)}, "
                          "sun:dx,dy,dz[:r,g,b], sky:r,g,b or daylight:...")
    if path.suffix.lower() == ".json":
        coeffs, meta = load_coeffs(path)
        if meta.get("quantity", "radiance") != "radiance":
            raise PrtkitError(f"{path}: holds {meta.get('quantity')!r} coefficients; rendering needs radiance")
        return coeffs, sh_environment(coeffs), False
    probe = load_probe(path)
    return relighting_coeffs(probe, order, window, transfer, rotations), probe_environment(probe), True


def parse_light(spec: str, order: int, window: str = RELIGHT_WINDOW, when=None, transfer=None,
                rotations=None) -> Light:
    """Resolve a light specification (module docstring) at SH `order`; probe terms are windowed by `window`
    (auto | none | hanning:W | lanczos:W, prtkit.lighting.relighting); `when` (a datetime) sets the time of
    its daylight terms (a time-lapse frame). `transfer`: the rows 'auto' keeps non-negative
    (prtkit.render.window_transfer), under each of `rotations` of the light (default: as it is); None for the
    reconstruction criterion.

    Examples
    --------
    >>> light = parse_light("sun:0,1,0:3,3,3+sky:0.1,0.1,0.2", order=3)
    >>> light.coeffs.shape, light.environment is None
    ((9, 3), True)
    """
    if not isinstance(spec, str) or not spec.strip():
        raise PrtkitError("no light given (a probe, a coefficient .json, sun:dx,dy,dz or sky:r,g,b)")
    total = np.zeros((order * order, 3))
    env = env_sh = None
    for term in spec.split("+"):
        if not term.strip():
            raise PrtkitError(f"light {spec!r}: empty term (join a probe, a coefficient .json, sun:... and "
                              "sky:... with '+')")
        c, e, is_probe = _term(term, order, window, when, transfer, rotations)
        n = min(len(c), order * order)
        total[:n] += np.asarray(c, dtype=np.float64)[:n]
        if is_probe and env is None:
            env = e
        elif e is not None and env_sh is None:
            env_sh = e
    if env is None and env_sh is not None:
        env = sh_environment(total)     # coefficient files (plus any analytic terms) shown as SH
    return Light(total, env, spec)
