"""Zonal harmonics (ZH): circularly symmetric functions about +z, and convolution (Funk-Hecke).

A ZH vector z (order,) holds the m = 0 coefficients. Convolving SH coefficients f with a kernel h symmetric
about +z gives (h * f)_lm = sqrt(4 pi / (2l+1)) h_l f_lm  (Funk-Hecke; docs/conventions.md, sec. 5).
"""

from __future__ import annotations

from math import exp, lgamma, log

import numpy as np

from ..errors import PrtkitError
from .basis import band_of, check_order

__all__ = ["clamped_cosine_zh", "convolve", "irradiance_from_radiance", "lambertian_band_factors"]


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


def convolve(coeffs, zh) -> np.ndarray:
    """Convolve SH coefficients with a zonal kernel (Funk-Hecke).

    Parameters
    ----------
    coeffs : (..., order**2) or (order**2, c) array
        SH coefficients; the SH axis is the one of length order**2 (the last axis, or the first when the last
        is a colour axis of length 1..4 and the first is a square number).
    zh : (order,) array
        ZH coefficients of the kernel.

    Returns
    -------
    ndarray of coeffs' shape, float64.
    """
    c = np.asarray(coeffs, dtype=np.float64)
    zh = np.asarray(zh, dtype=np.float64)
    order = zh.shape[0]
    n = order * order
    scale = (np.sqrt(4.0 * np.pi / (2 * np.arange(order) + 1)) * zh)[band_of(order)]
    if c.shape[-1] == n:
        return c * scale
    if c.ndim >= 2 and c.shape[0] == n:
        return c * scale.reshape((n,) + (1,) * (c.ndim - 1))
    raise PrtkitError(f"coefficients of shape {c.shape} do not match a kernel of order {order}")


def irradiance_from_radiance(coeffs) -> np.ndarray:
    """Irradiance E(n) SH coefficients from radiance coefficients: E_lm = A_l L_lm (RH 2001)."""
    c = np.asarray(coeffs, dtype=np.float64)
    n = c.shape[0] if (c.ndim >= 2 and int(round(np.sqrt(c.shape[0]))) ** 2 == c.shape[0]
                       and not int(round(np.sqrt(c.shape[-1]))) ** 2 == c.shape[-1]) else c.shape[-1]
    order = int(round(np.sqrt(n)))
    return convolve(c, clamped_cosine_zh(order))
