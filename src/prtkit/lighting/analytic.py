"""Analytic lights projected onto SH, as DirectXMath's SHMath (XMSHEval*Light, from D3DX) defines them.

Every light here is circularly symmetric about an axis a, so it is a zonal profile h_l (its ZH coefficients
about +z) turned to a (Sloan, "Stupid SH tricks", eq. for rotating a ZH):

    c_lm = sqrt(4 pi / (2l + 1)) h_l Y_lm(a) color                                             (1)

and the exit radiance it gives an unshadowed diffuse surface of albedo 1 facing a is, with the Lambertian band
factors A_l = pi, 2pi/3, pi/4, 0, -pi/24, ... (Ramamoorthi-Hanrahan 2001) and sum_m Y_lm(a)^2 = (2l+1)/(4 pi):

    B(a) = (1/pi) sum_{l<N} A_l h_l sqrt((2l + 1) / (4 pi)).                                   (2)

Normalisation `"exit"` (the default) scales the unit light so that (2), computed with the order-N coefficients
a renderer uses, is exactly 1. For the directional light this is D3DX's own normalisation, pi / CosWtInt(N)
(CosWtInt = 1/4 + 1/2 + 5/16 - 3/32 ... = the partial sums of (2) for a delta), so it depends on the order.
`"d3dx"` reproduces D3DX's factor for the cone (1 / sin^2 min(r, pi/2), exact before truncation) and the
hemisphere (3/2); `"none"` leaves plain radiance (color over the cap, or the linear sky-ground blend).
"""

from __future__ import annotations

import numpy as np
from scipy.special import eval_legendre

from ..errors import PrtkitError
from ..sh import eval_sh, lambertian_band_factors
from ..sh.basis import check_order

__all__ = ["directional_light", "cone_light", "hemisphere_light", "spherical_light", "cap_zh",
           "NORMALIZATIONS"]

NORMALIZATIONS = ("exit", "d3dx", "none")


#: How far above pi a cone radius may be: 8 float32 ulps at pi (float32(pi) = pi + 8.74e-8).
PI_TOLERANCE = 8 * float(np.spacing(np.float32(np.pi)))

def _color(color, name: str = "color") -> np.ndarray:
    c = np.asarray(color, dtype=np.float64)
    if c.ndim == 0:
        c = np.repeat(c, 3)
    if c.shape != (3,) or not np.all(np.isfinite(c)):
        raise PrtkitError(f"{name} must be a finite RGB triple (or one number), got {color!r}")
    return c


def _axis(direction, name: str = "direction") -> np.ndarray:
    d = np.asarray(direction, dtype=np.float64)
    if d.shape != (3,) or not np.all(np.isfinite(d)) or not np.any(d):
        raise PrtkitError(f"{name} must be a finite non-zero 3-vector, got {direction!r}")
    return d / np.linalg.norm(d)


def _check_norm(normalization: str) -> None:
    if normalization not in NORMALIZATIONS:
        raise PrtkitError(f"normalization must be one of {NORMALIZATIONS}, got {normalization!r}")


def _rotate_zh(h: np.ndarray, axis: np.ndarray, order: int) -> np.ndarray:
    """(order**2,) coefficients of the ZH profile h turned to `axis`, eq. (1)."""
    l = np.arange(order)
    band = np.repeat(l, 2 * l + 1)
    return (np.sqrt(4.0 * np.pi / (2 * l + 1)) * h)[band] * eval_sh(axis, order)


def _exit_radiance(h: np.ndarray) -> float:
    """Exit radiance B of eq. (2) for a ZH profile h, facing its axis."""
    order = len(h)
    l = np.arange(order)
    return float(np.sum(lambertian_band_factors(order) * h * np.sqrt((2 * l + 1) / (4.0 * np.pi))) / np.pi)


def cap_zh(radius: float, order: int) -> np.ndarray:
    """(order,) ZH coefficients of radiance 1 over the cap theta <= radius about +z.

    h_l = 2 pi sqrt((2l+1)/(4 pi)) int_{cos r}^1 P_l(z) dz, with int_x^1 P_l = (P_{l-1}(x) - P_{l+1}(x)) / (2l+1)
    (l >= 1) and 1 - x (l = 0).
    """
    x = np.cos(radius)
    l = np.arange(order)
    integral = np.empty(order)
    integral[0] = 1.0 - x
    if order > 1:
        ll = l[1:]
        integral[1:] = (eval_legendre(ll - 1, x) - eval_legendre(ll + 1, x)) / (2 * ll + 1)
    return 2.0 * np.pi * np.sqrt((2 * l + 1) / (4.0 * np.pi)) * integral


def directional_light(direction, color, order: int) -> np.ndarray:
    """A distant light along `direction`, normalised as D3DX's XMSHEvalDirectionalLight.

    c_lm = Y_lm(a) color pi / S_N with S_N = sum_{l<N} A_l (2l+1)/(4 pi) (= D3DX's CosWtInt for N <= 6), so
    the order-N expansion gives exit radiance exactly `color` on a diffuse surface of albedo 1 facing the light.

    Parameters
    ----------
    direction : (3,) array, towards the light (normalised here)
    color : (3,) array or float
    order : int

    Returns
    -------
    (order**2, 3) float64

    Examples
    --------
    >>> c = directional_light([0, 1, 0], [1, 1, 1], 3)
    >>> round(float(c[0, 0] / 0.2820948), 4)          # pi / (1/4 + 1/2 + 5/16)
    2.9568
    """
    order = check_order(order)
    a, col = _axis(direction), _color(color)
    l = np.arange(order)
    h = np.sqrt((2 * l + 1) / (4.0 * np.pi))  # ZH of a unit delta at +z
    return np.outer(_rotate_zh(h, a, order) / _exit_radiance(h), col)


def cone_light(direction, radius: float, color, order: int, normalization: str = "exit") -> np.ndarray:
    """Constant radiance over a cone (spherical cap) of half-angle `radius` radians about `direction`.

    Parameters
    ----------
    direction : (3,) array
    radius : float, in [0, pi] (up to pi + PI_TOLERANCE, so pi stored as float32, 3.1415927, is accepted as
        DirectXSH accepts it; the cap is clamped to pi); below 1e-4 the light is the directional light (as D3DX)
    color : (3,) array or float
    order : int
    normalization : {"exit", "d3dx", "none"}
        "exit": the order-N coefficients give exit radiance `color` on a diffuse surface of albedo 1 facing the
        cone (continuous with the directional light as radius -> 0); "d3dx": XMSHEvalConeLight's
        1/sin^2(min(radius, pi/2)); "none": radiance `color` inside the cap.

    Returns
    -------
    (order**2, 3) float64

    Examples
    --------
    >>> c = cone_light([0, 1, 0], np.pi, 1.0, 2, normalization="none")   # the whole sphere at radiance 1
    >>> round(float(c[0, 0]), 6), bool(np.allclose(c[1:], 0.0))     # 2 sqrt(pi): Y00 = 1 / (2 sqrt(pi))
    (3.544908, True)
    >>> bool(np.allclose(cone_light([0, 1, 0], float(np.float32(np.pi)), 1.0, 2, "none"), c))
    True
    """
    order = check_order(order)
    _check_norm(normalization)
    if not np.isfinite(radius) or not (0.0 <= radius <= np.pi + PI_TOLERANCE):
        raise PrtkitError(f"cone radius must be between 0 and pi radians, got {float(radius):.9g}")
    a, col = _axis(direction), _color(color)
    if radius < 1e-4 and normalization != "none":
        return directional_light(a, col, order)
    h = cap_zh(min(radius, np.pi), order)
    if normalization == "exit":
        h = h / _exit_radiance(h)
    elif normalization == "d3dx":
        h = h / np.sin(min(radius, np.pi / 2)) ** 2
    return np.outer(_rotate_zh(h, a, order), col)


def hemisphere_light(direction, sky_color, ground_color, order: int, normalization: str = "exit") -> np.ndarray:
    """Sky-and-ground light: radiance blends linearly in d . a from `ground_color` (at -a) to `sky_color` (at a).

    L(d) = ground + (sky - ground) (1 + d . a) / 2, as D3DX's XMSHEvalHemisphereLight (band-limited to l <= 1;
    higher coefficients are zero). "exit" scales so that sky 1, ground 0 gives exit radiance 1 on a surface
    facing a (factor 6/5 for order >= 2); "d3dx" uses D3DX's factor 3/2 (which gives 5/4); "none" leaves L(d).

    Parameters
    ----------
    direction : (3,) array, the sky's zenith (e.g. (0, 1, 0))
    sky_color, ground_color : (3,) arrays or floats
    order : int
    normalization : {"exit", "d3dx", "none"}

    Returns
    -------
    (order**2, 3) float64

    Examples
    --------
    >>> c = hemisphere_light([0, 1, 0], 1.0, 0.0, 3)
    >>> round(float(c[0, 0]), 6)                       # 6/5 * 0.5 * 2 sqrt(pi)
    2.126945
    """
    order = check_order(order)
    _check_norm(normalization)
    a, sky, ground = _axis(direction), _color(sky_color, "sky_color"), _color(ground_color, "ground_color")
    const = np.zeros(order)
    const[0] = 2.0 * np.sqrt(np.pi)  # ZH of L = 1
    blend = 0.5 * const.copy()  # ZH of (1 + cos theta) / 2
    if order > 1:
        blend[1] = 0.5 * np.sqrt(4.0 * np.pi / 3.0)
    scale = {"exit": 1.0 / _exit_radiance(blend), "d3dx": 1.5, "none": 1.0}[normalization]
    c_const = _rotate_zh(const, a, order) * scale
    c_blend = _rotate_zh(blend, a, order) * scale
    return np.outer(c_const, ground) + np.outer(c_blend, sky - ground)


def spherical_light(position, radius: float, color, order: int) -> np.ndarray:
    """A sphere of radiance `color` and given radius centred at `position`, seen from the origin.

    It covers the cap of half-angle asin(radius / |position|) about position / |position| (XMSHEvalSphericalLight;
    no normalisation, as there). When the origin is inside the sphere it fills every direction (D3DX instead
    clamps the cap to a hemisphere).

    Parameters
    ----------
    position : (3,) array, centre of the sphere relative to the shaded point
    radius : float > 0
    color : (3,) array or float, radiance of the sphere's surface
    order : int

    Returns
    -------
    (order**2, 3) float64

    Examples
    --------
    >>> c = spherical_light([0, 0, 2], 1.0, 1.0, 1)    # cap of 30 degrees: 2 pi (1 - cos 30) * Y00
    >>> round(float(c[0, 0]), 6)
    0.237464
    """
    order = check_order(order)
    p = np.asarray(position, dtype=np.float64)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise PrtkitError(f"position must be a finite 3-vector, got {position!r}")
    if not np.isfinite(radius) or radius <= 0:
        raise PrtkitError(f"sphere radius must be positive, got {float(radius):g}")
    dist = float(np.linalg.norm(p))
    if dist <= radius:
        return cone_light([0.0, 1.0, 0.0], np.pi, color, order, normalization="none")
    return cone_light(p, float(np.arcsin(radius / dist)), color, order, normalization="none")
