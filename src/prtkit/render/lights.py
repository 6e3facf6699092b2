"""Light specifications for rendering: a probe file, a coefficient file or analytic lights, as SH + background.

A specification is one or more terms joined by '+' (their SH coefficients add up):

    uffizi | grace                a probe bundled with prtkit (prtkit.lighting.bundled_probe)
    PATH.hdr|.exr|.pfm|.dds|...   a light probe in any layout prtkit reads (equirect, angular map, cube cross,
                                  DDS cube); projected to the bake's order and windowed against ringing
                                  (prtkit.lighting.relighting; window 'auto' unless told otherwise)
    PATH.json                     SH radiance coefficients (prtkit.io.coeffs)
    sun:dx,dy,dz[:r,g,b]          a directional light from direction (dx, dy, dz) (towards the light); colour =
                                  exit radiance of a white diffuse surface facing it, D3DX's normalisation
                                  (prtkit.lighting.analytic.directional_light)
    sky:r,g,b                     constant radiance from every direction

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

__all__ = ["Light", "parse_light", "BUNDLED"]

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


def _term(spec: str, order: int, window: str = RELIGHT_WINDOW):
    """(coeffs, environment or None, is_probe) for one term."""
    s = spec.strip()
    low = s.lower()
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
                          "sun:dx,dy,dz[:r,g,b] or sky:r,g,b")
    if path.suffix.lower() == ".json":
        coeffs, meta = load_coeffs(path)
        if meta.get("quantity", "radiance") != "radiance":
            raise PrtkitError(f"{path}: holds {meta.get('quantity')!r} coefficients; rendering needs radiance")
        return coeffs, sh_environment(coeffs), False
    probe = load_probe(path)
    return relighting_coeffs(probe, order, window), probe_environment(probe), True


def parse_light(spec: str, order: int, window: str = RELIGHT_WINDOW) -> Light:
    """Resolve a light specification (module docstring) at SH `order`; probe terms are windowed by `window`
    (auto | none | hanning:W | lanczos:W, prtkit.lighting.relighting).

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
        c, e, is_probe = _term(term, order, window)
        n = min(len(c), order * order)
        total[:n] += np.asarray(c, dtype=np.float64)[:n]
        if is_probe and env is None:
            env = e
        elif e is not None and env_sh is None:
            env_sh = e
    if env is None and env_sh is not None:
        env = sh_environment(total)     # coefficient files (plus any analytic terms) shown as SH
    return Light(total, env, spec)
