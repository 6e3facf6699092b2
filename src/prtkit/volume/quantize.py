"""Bytes per probe: storing a probe's RGB incident-radiance SH (L1: 4 coefficients, L2: 9) compactly.

Schemes (docs/volume.md has the table with the measured irradiance error, against Unity APV's 16 B (L1) and
32 B (L2) and Unreal's volumetric lightmap's 29 B):

* ``float32``, ``float16``: every coefficient as is.
* ``ratio8``: L0 (RGB) as float16 and every higher coefficient as 8 bits of its ratio to L0 of the same channel,
  over [-sqrt(2l+1), sqrt(2l+1)] (the exact bound for a non-negative function: |Y_lm| <= sqrt((2l+1)/(4 pi)),
  so |c_lm| <= sqrt(2l+1) c_00); APV's layout in spirit.
* ``ratio8-luma``: as ratio8 but the higher bands stored once, for luminance, as ratios to L0's luminance
  (chroma only in L0): the directional part is shared by the three channels.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError

__all__ = ["SCHEMES", "quantize_probes", "probe_bytes"]

SCHEMES = ("float32", "float16", "ratio8", "ratio8-luma")
#: Rec. 709 luminance weights.
LUMA = np.array([0.2126, 0.7152, 0.0722])


def probe_bytes(scheme: str, n_coeffs: int) -> int:
    """Bytes of one probe's RGB SH of `n_coeffs` coefficients under `scheme` (unpadded).

    Examples
    --------
    >>> [probe_bytes(s, 4) for s in SCHEMES], [probe_bytes(s, 9) for s in SCHEMES]
    ([48, 24, 15, 9], [108, 54, 30, 14])
    """
    if scheme == "float32":
        return 12 * n_coeffs
    if scheme == "float16":
        return 6 * n_coeffs
    if scheme == "ratio8":
        return 6 + 3 * (n_coeffs - 1)
    if scheme == "ratio8-luma":
        return 6 + (n_coeffs - 1)
    raise PrtkitError(f"unknown quantisation scheme {scheme!r} (one of {', '.join(SCHEMES)})")


def _q8(r, bound):
    code = np.round((np.clip(r / bound, -1, 1) + 1) * 127.5)
    return (code / 127.5 - 1) * bound


def quantize_probes(sh: np.ndarray, scheme: str) -> np.ndarray:
    """Quantise and restore (n, k, 3) RGB SH (k = 4 or 9 or any square): what a runtime would read back.

    Examples
    --------
    >>> sh = np.zeros((1, 4, 3)); sh[0, 0] = 1.0; sh[0, 2] = 0.5
    >>> quantize_probes(sh, "ratio8")[0, 2].round(2).tolist()
    [0.5, 0.5, 0.5]
    """
    x = np.asarray(sh, np.float64)
    probe_bytes(scheme, x.shape[1])
    if scheme == "float32":
        return x.astype(np.float32).astype(np.float64)
    if scheme == "float16":
        return x.astype(np.float16).astype(np.float64)
    order = int(round(np.sqrt(x.shape[1])))
    l = np.repeat(np.arange(order), 2 * np.arange(order) + 1)
    bound = np.sqrt(2 * l + 1.0)[1:, None]
    l0 = x[:, :1].astype(np.float16).astype(np.float64)
    out = np.empty_like(x)
    out[:, :1] = l0
    if scheme == "ratio8":
        den = np.where(np.abs(x[:, :1]) > 1e-20, x[:, :1], 1e-20)
        out[:, 1:] = _q8(x[:, 1:] / den, bound) * l0
    else:
        y0 = x[:, 0] @ LUMA
        ry = (x[:, 1:] @ LUMA) / np.where(np.abs(y0) > 1e-20, y0, 1e-20)[:, None]
        out[:, 1:] = _q8(ry, bound[:, 0])[:, :, None] * l0
    return out
