"""Tone mapping: exposure, the sRGB transfer curve, a filmic (ACES fitted) curve, 8-bit quantisation.

Pipeline: linear radiance x -> x * 2**exposure -> curve -> sRGB encoding -> round(255 * .) as uint8.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from ..io.images import linear_to_srgb, srgb_to_linear

__all__ = ["TONEMAPS", "srgb_encode", "srgb_decode", "aces_fitted", "auto_exposure", "tonemap", "to_uint8"]

TONEMAPS = ("srgb", "filmic", "linear")


def srgb_encode(x) -> np.ndarray:
    """sRGB opto-electronic transfer (IEC 61966-2-1): 12.92 x for x <= 0.0031308, else 1.055 x^(1/2.4) - 0.055.

    Input is clipped to [0, 1]; float32 out (prtkit.io.images.linear_to_srgb).

    Examples
    --------
    >>> [round(float(v), 4) for v in srgb_encode([0.0, 0.5, 1.0])]
    [0.0, 0.7354, 1.0]
    """
    return linear_to_srgb(np.asarray(x, dtype=np.float32))


def srgb_decode(s) -> np.ndarray:
    """Inverse of `srgb_encode`: s / 12.92 for s <= 0.04045, else ((s + 0.055) / 1.055)^2.4."""
    return srgb_to_linear(np.clip(np.asarray(s, dtype=np.float32), 0.0, 1.0))


def aces_fitted(x) -> np.ndarray:
    """Narkowicz's fit of the ACES filmic curve (2016): x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), in [0, 1].

    Maps 0 to 0 and approaches 1 for large x (highlights roll off instead of clipping).
    """
    x = np.maximum(np.asarray(x, dtype=np.float32), 0.0)
    return np.clip(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0).astype(np.float32)


def auto_exposure(rgb, mask=None, percentile: float = 97.0, target: float = 0.6) -> float:
    """Exposure in stops that maps the `percentile` of the luminance (over `mask`) to `target`.

    Luminance is Rec. 709 (0.2126 R + 0.7152 G + 0.0722 B). Returns 0 when the image is black.
    """
    rgb = np.asarray(rgb, dtype=np.float64)
    lum = rgb[..., 0] * 0.2126 + rgb[..., 1] * 0.7152 + rgb[..., 2] * 0.0722
    if mask is not None:
        lum = lum[np.asarray(mask) > 0]
    lum = lum[np.isfinite(lum) & (lum > 0)]
    if lum.size == 0:
        return 0.0
    ref = float(np.percentile(lum, percentile))
    return float(np.log2(target / ref)) if ref > 0 else 0.0


def tonemap(rgb, exposure: float = 0.0, curve: str = "srgb") -> np.ndarray:
    """Display-referred values in [0, 1] (float32) from linear radiance.

    Parameters
    ----------
    rgb : (..., 3) array_like
        Linear radiance.
    exposure : float
        Stops: the radiance is multiplied by 2**exposure first.
    curve : {"srgb", "filmic", "linear"}
        "srgb": clip then sRGB-encode; "filmic": ACES fitted then sRGB-encode; "linear": clip only.
    """
    if curve not in TONEMAPS:
        raise PrtkitError(f"tone map must be one of {', '.join(TONEMAPS)}, got {curve!r}")
    if not np.isfinite(exposure):
        raise PrtkitError(f"exposure must be a finite number of stops, got {exposure}")
    x = np.asarray(rgb, dtype=np.float32) * np.float32(2.0 ** exposure)
    x = np.nan_to_num(x, nan=0.0, posinf=1.0, neginf=0.0)
    if curve == "filmic":
        return srgb_encode(aces_fitted(x))
    if curve == "srgb":
        return srgb_encode(x)
    return np.clip(x, 0.0, 1.0).astype(np.float32)


def to_uint8(display) -> np.ndarray:
    """Quantise display values in [0, 1] to uint8 by rounding (0.5 -> 128)."""
    return np.round(np.clip(np.asarray(display, dtype=np.float32), 0.0, 1.0) * 255.0).astype(np.uint8)
