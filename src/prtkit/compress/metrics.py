"""Compression error measures, always taken against the uncompressed transfer.

    SSE     = sum_p |T_p - T~_p|^2                 (over all samples, channels and coefficients)
    rel_rms = sqrt(SSE / sum_p |T_p|^2)            (relative RMS error; 0 = exact, 1 = as large as the signal)
    rms     = sqrt(SSE / (n * c * order**2))
"""

from __future__ import annotations

import numpy as np

from ..io.prtcfile import PRTCData, decompress
from ..io.prtfile import PRTData

__all__ = ["compression_error"]


def compression_error(prt: PRTData, prtc: PRTCData) -> dict:
    """Errors of the stored form `prtc` against the original `prt` (decompress, then compare in float64).

    Returns
    -------
    dict with keys sse, rel_rms, rms, energy (sum_p |T_p|^2), max_sample_error (largest |T_p - T~_p|).

    Examples
    --------
    >>> compression_error(prt, compress(prt, clusters=16, vectors=4))["rel_rms"]    # doctest: +SKIP
    0.031
    """
    if prt.transfer.shape != (prtc.n_samples, prtc.n_channels, prtc.order ** 2):
        raise ValueError(f"transfer shapes differ: {prt.transfer.shape} and "
                         f"{(prtc.n_samples, prtc.n_channels, prtc.order ** 2)}")
    t = prt.transfer.reshape(prt.n_samples, -1).astype(np.float64)
    r = decompress(prtc).transfer.reshape(prt.n_samples, -1).astype(np.float64)
    e = np.einsum("ij,ij->i", t - r, t - r)
    sse = float(e.sum())
    energy = float(np.einsum("ij,ij->", t, t))
    return {
        "sse": sse,
        "rel_rms": float(np.sqrt(sse / energy)) if energy > 0 else 0.0,
        "rms": float(np.sqrt(sse / t.size)),
        "energy": energy,
        "max_sample_error": float(np.sqrt(e.max())) if e.size else 0.0,
    }
