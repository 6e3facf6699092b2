"""Zonal harmonics (ZH): circularly symmetric functions about +z, and convolution (Funk-Hecke).

A ZH vector z (order,) holds the m = 0 coefficients. Convolving SH coefficients f with a kernel h symmetric
about +z gives (h * f)_lm = sqrt(4 pi / (2l+1)) h_l f_lm  (Funk-Hecke; docs/conventions.md, sec. 5).
"""

from __future__ import annotations

from math import exp, isqrt, lgamma, log
from typing import Callable

import numpy as np

from ..errors import PrtkitError
from .basis import band_of, check_order, eval_sh

__all__ = [
    "clamped_cosine_zh", "convolve", "irradiance_from_radiance", "lambertian_band_factors", "project_zonal",
    "zh_to_sh",
]


def project_zonal(f_of_cos_theta: Callable[[np.ndarray], np.ndarray], order: int, panels: int = 16,
                  nodes_per_panel: int | None = None) -> np.ndarray:
    """ZH coefficients z_l = 2 pi int_-1^1 h(t) Y_l0(t) dt of a function h(cos theta) symmetric about +z.

    Y_l0(t) = sqrt((2l+1)/(4 pi)) P_l(t) (docs/conventions.md, sec. 5). The integral uses composite
    Gauss-Legendre quadrature on `panels` equal panels of [-1, 1]: exact for polynomials of degree
    < 2 * nodes_per_panel, and exact for piecewise polynomials whose kinks lie on panel edges (with an even
    number of panels, t = 0, as for the clamped cosine max(t, 0)).

    Parameters
    ----------
    f_of_cos_theta : callable
        Takes t = cos(theta) as (k,) float64 and returns (k,) or (k, c) values.
    order : int
        Number of bands.
    panels : int
        Number of equal panels on [-1, 1].
    nodes_per_panel : int, optional
        Gauss-Legendre nodes per panel; default order + 8.

    Returns
    -------
    (order,) float64, or (order, c) for a function with c channels.

    Examples
    --------
    >>> np.allclose(project_zonal(lambda t: np.maximum(t, 0.0), 6), clamped_cosine_zh(6))
    True
    """
    order = check_order(order)
    if isinstance(panels, bool) or not isinstance(panels, (int, np.integer)) or panels < 1:
        raise PrtkitError(f"panels must be a positive integer, got {panels!r}")
    q = order + 8 if nodes_per_panel is None else int(nodes_per_panel)
    if q < 1:
        raise PrtkitError(f"nodes_per_panel must be >= 1, got {nodes_per_panel!r}")
    x, w = np.polynomial.legendre.leggauss(q)
    edges = np.linspace(-1.0, 1.0, panels + 1)
    half = 0.5 * np.diff(edges)
    t = (edges[:-1, None] + half[:, None] * (x[None, :] + 1.0)).ravel()
    wt = (half[:, None] * w[None, :]).ravel()
    vals = np.asarray(f_of_cos_theta(t), dtype=np.float64)
    if vals.shape[:1] != t.shape:
        raise PrtkitError(f"f_of_cos_theta returned shape {vals.shape} for {t.shape[0]} inputs")
    # Y_l0(t) through the Legendre recurrence (stable upward in l)
    p = np.empty((order, t.size))
    p[0] = 1.0
    if order > 1:
        p[1] = t
    for l in range(2, order):
        p[l] = ((2 * l - 1) * t * p[l - 1] - (l - 1) * p[l - 2]) / l
    y = p * np.sqrt((2 * np.arange(order) + 1) / (4.0 * np.pi))[:, None]
    wv = wt.reshape((-1,) + (1,) * (vals.ndim - 1)) * vals
    return 2.0 * np.pi * np.tensordot(y, wv, axes=(1, 0))


def zh_to_sh(zh, axes) -> np.ndarray:
    """SH coefficients of a zonal function rotated so that its +z axis points along `axes`.

    y_lm = sqrt(4 pi / (2l+1)) z_l Y_lm(axis)   (docs/conventions.md, sec. 5; Sloan et al. 2005).

    Parameters
    ----------
    zh : (order,) or (order, c) array_like
        ZH coefficients (the m = 0 coefficients about +z), optionally per channel.
    axes : (3,) or (..., 3) array_like
        Axis directions (normalised; zero-length raises PrtkitError).

    Returns
    -------
    (..., order**2) float64, or (..., order**2, c) when zh has channels; no leading axes for one axis.

    Examples
    --------
    >>> z = clamped_cosine_zh(3)
    >>> np.allclose(zh_to_sh(z, [0, 0, 1])[[0, 2, 6]], z)   # along +z it is the ZH itself
    True
    """
    z = np.asarray(zh, dtype=np.float64)
    if z.ndim not in (1, 2) or z.shape[0] < 1:
        raise PrtkitError(f"zh must have shape (order,) or (order, c), got {z.shape}")
    order = check_order(z.shape[0], name="order of zh")
    y = eval_sh(np.asarray(axes, dtype=np.float64), order)          # (..., n)
    scale = (np.sqrt(4.0 * np.pi / (2 * np.arange(order) + 1))[:, None] * z.reshape(order, -1))[band_of(order)]
    out = y[..., :, None] * scale                                     # (..., n, c)
    return out[..., 0] if z.ndim == 1 else out


def clamped_cosine_zh(order: int) -> np.ndarray:
    """(order,) float64 ZH coefficients of max(cos(theta), 0).

    h_0 = sqrt(pi)/2, h_1 = sqrt(pi/3), h_l = 0 for odd l > 1, and for even l >= 2
    h_l = 2 pi sqrt((2l+1)/(4 pi)) * (-1)^(l/2 - 1) (l-2)! / (2^l (l/2-1)! (l/2+1)!)   [Ramamoorthi-Hanrahan 2001].
    """
    order = check_order(order)
    h = np.zeros(order)
    for l in range(order):
        if l == 0:
            h[l] = np.sqrt(np.pi) / 2.0
        elif l == 1:
            h[l] = np.sqrt(np.pi / 3.0)
        elif l % 2 == 0:
            # (l-2)! / (2^l (k-1)! (k+1)!) through log-gamma: no factorial overflow at high order.
            k = l // 2
            a = (-1.0) ** (k - 1) * exp(lgamma(l - 1) - l * log(2.0) - lgamma(k) - lgamma(k + 2))
            h[l] = 2.0 * np.pi * np.sqrt((2 * l + 1) / (4.0 * np.pi)) * a
    return h


def lambertian_band_factors(order: int) -> np.ndarray:
    """(order,) float64 A_l = sqrt(4 pi/(2l+1)) h_l: pi, 2pi/3, pi/4, 0, -pi/24, ... (Ramamoorthi-Hanrahan)."""
    l = np.arange(check_order(order))
    return np.sqrt(4.0 * np.pi / (2 * l + 1)) * clamped_cosine_zh(order)


def _sh_axis_of(c: np.ndarray, axis) -> int:
    """The SH axis of coefficients: `axis` if given; else 0 for lighting (n, c) with c <= 4 channels and a
    square n > 1, else the last axis (transfer (..., n), or (n,))."""
    if axis is not None:
        if isinstance(axis, bool) or not isinstance(axis, (int, np.integer)) or not -c.ndim <= axis < c.ndim:
            raise PrtkitError(f"axis {axis!r} is out of range for coefficients of shape {c.shape}")
        return int(axis) % c.ndim
    if c.ndim == 0:
        raise PrtkitError("coefficients must have at least one axis")
    n0 = c.shape[0]
    if c.ndim >= 2 and c.shape[-1] <= 4 and n0 > 1 and isqrt(n0) ** 2 == n0:
        return 0
    return c.ndim - 1


def convolve(coeffs, zh, axis: int | None = None) -> np.ndarray:
    """Convolve SH coefficients with a zonal kernel (Funk-Hecke, docs/conventions.md, sec. 5).

    (h * f)_lm = sqrt(4 pi / (2l+1)) h_l f_lm.

    Parameters
    ----------
    coeffs : array_like
        SH coefficients: lighting (order**2, c) with c <= 4 (SH axis first), or (..., order**2) (SH axis last).
    zh : (order,) array_like
        ZH coefficients of the kernel.
    axis : int, optional
        The SH axis, to override the layout rule above.

    Returns
    -------
    ndarray of coeffs' shape, float64.

    Examples
    --------
    >>> convolve(np.ones(4), clamped_cosine_zh(2)).round(6).tolist()   # A_0 = pi, A_1 = 2 pi / 3
    [3.141593, 2.094395, 2.094395, 2.094395]
    """
    c = np.asarray(coeffs, dtype=np.float64)
    z = np.asarray(zh, dtype=np.float64)
    if z.ndim != 1 or z.shape[0] < 1:
        raise PrtkitError(f"zh must have shape (order,), got {z.shape}")
    order = z.shape[0]
    n = order * order
    ax = _sh_axis_of(c, axis)
    if c.shape[ax] != n:
        raise PrtkitError(f"coefficients of shape {c.shape} do not match a kernel of order {order}")
    scale = (np.sqrt(4.0 * np.pi / (2 * np.arange(order) + 1)) * z)[band_of(order)]
    shape = [1] * c.ndim
    shape[ax] = n
    return c * scale.reshape(shape)


def irradiance_from_radiance(coeffs, axis: int | None = None) -> np.ndarray:
    """Irradiance E(n) SH coefficients from radiance coefficients: E_lm = A_l L_lm (RH 2001; sec. 5).

    Same layouts and `axis` rule as `convolve`; any order.

    Examples
    --------
    >>> L = np.zeros((9, 3)); L[0] = np.sqrt(4 * np.pi)            # constant radiance 1
    >>> float((irradiance_from_radiance(L)[0, 0] / np.sqrt(4 * np.pi)).round(12))   # E = pi everywhere
    3.14159265359
    """
    c = np.asarray(coeffs, dtype=np.float64)
    ax = _sh_axis_of(c, axis)
    order = isqrt(c.shape[ax])
    if order < 1 or order * order != c.shape[ax]:
        raise PrtkitError(f"coefficients of shape {c.shape} have {c.shape[ax]} entries on the SH axis, "
                          "not a square number")
    return convolve(c, clamped_cosine_zh(order), axis=ax)
