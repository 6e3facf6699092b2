"""The .vol file: volume samples and their layout (docs/formats.md, ".vol").

An npz container (prtkit.io.npzfile) with header ``{"format": "prtkit.vol", "version": 1, ...}`` and arrays:

=================  ===================================  =====================================================
array              shape, dtype                         meaning
=================  ===================================  =====================================================
positions          (n, 3) float64                       probe positions
transfer           (n, c, n_out^2, n_in^2) float32      L_in(x_p)[:, ch] = transfer[p, ch] @ l[:, ch]; c in {1, 3}
backface           (n,) float32                         fraction of back-face hits
valid              (n,) bool                            False: inside geometry (dilated values, weight 0)
depth              (n, r, r, 2) float32                 octahedral mean distance and mean squared distance
gradients          (n, g, c, n_out^2, n_in^2) float32   optional: d transfer / d s along gradient_dirs
gradient_dirs      (g, 3) float64                       optional
tets               (t, 4) int32                         tetrahedral layout only: probe indices
=================  ===================================  =====================================================

Header keys: ``order_in``, ``order_out``, ``max_depth``, ``layout`` ("grid" with ``origin``, ``spacing``,
``shape``; or "tetrahedra" with ``box``), ``metadata``.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from .npzfile import read_npz, write_npz

__all__ = ["VOL_FORMAT", "VOL_VERSION", "VOL_ARRAYS", "write_vol", "read_vol"]

VOL_FORMAT = "prtkit.vol"
VOL_VERSION = 1
VOL_ARRAYS = ("positions", "transfer", "backface", "valid", "depth", "gradients", "gradient_dirs", "tets")
_REQUIRED = ("positions", "transfer", "backface", "valid", "depth")


def write_vol(path, header: dict, arrays: dict):
    """Write a .vol atomically; `header` holds order_in, order_out, max_depth, layout, metadata."""
    if str(path).lower().endswith(".vol") is False:
        raise PrtkitError(f"{path}: a volume file must end in .vol")
    h = {"format": VOL_FORMAT, "version": VOL_VERSION, **header}
    return write_npz(path, h, {k: v for k, v in arrays.items() if v is not None})


def read_vol(path) -> tuple[dict, dict]:
    """Read and check a .vol: (header, arrays); any inconsistency names the file."""
    header, arrays = read_npz(path, VOL_FORMAT, VOL_VERSION, VOL_ARRAYS)
    missing = [k for k in _REQUIRED if k not in arrays]
    if missing:
        raise PrtkitError(f"{path}: .vol file lacks {', '.join(missing)}")
    n = len(arrays["positions"])
    t = arrays["transfer"]
    try:
        oi, oo = int(header["order_in"]), int(header["order_out"])
        layout = header["layout"]
        kind = layout["kind"]
    except (KeyError, TypeError, ValueError):
        raise PrtkitError(f"{path}: .vol header lacks order_in, order_out or layout") from None
    if arrays["positions"].shape != (n, 3) or t.ndim != 4 or t.shape[0] != n or t.shape[1] not in (1, 3) \
            or t.shape[2:] != (oo * oo, oi * oi):
        raise PrtkitError(f"{path}: .vol arrays do not match (positions {arrays['positions'].shape}, transfer "
                          f"{t.shape}, orders {oi} -> {oo})")
    if arrays["backface"].shape != (n,) or arrays["valid"].shape != (n,) or arrays["depth"].shape[0] != n:
        raise PrtkitError(f"{path}: .vol per-probe arrays do not have {n} rows")
    if kind == "grid":
        shape = layout.get("shape")
        if shape is None or int(np.prod(shape)) != n:
            raise PrtkitError(f"{path}: grid shape {shape} does not hold {n} probes")
    elif kind == "tetrahedra":
        if "tets" not in arrays or arrays["tets"].max(initial=0) >= n:
            raise PrtkitError(f"{path}: tetrahedral layout without valid tets")
    else:
        raise PrtkitError(f"{path}: unknown layout {kind!r}")
    if ("gradients" in arrays) != ("gradient_dirs" in arrays):
        raise PrtkitError(f"{path}: gradients and gradient_dirs come together")
    if not np.all(np.isfinite(t)):
        raise PrtkitError(f"{path}: transfer holds NaN or infinite values")
    return header, arrays
