"""The .prv file: a parameterised radiance volume (docs/formats.md, ".prv"; prtkit.volume.prv).

An npz container (prtkit.io.npzfile) with header ``{"format": "prtkit.prv", "version": 1, ...}`` and, for each
level i (coarse first, at most MAX_LEVELS), arrays named ``L{i}_<name>``:

=================  ===================================  =====================================================
array              shape, dtype                         meaning
=================  ===================================  =====================================================
L{i}_coeffs        (m, D) float32 or float16            control points' flattened transfer (absent with PCA)
L{i}_slope         (m, D) float32 or float16            a slice's derivative out of the slice (absent with PCA)
L{i}_active        (m,) int32                           sparse level: control-point indices, sorted
L{i}_labels        (m,) uint16                          PCA: cluster of each control point
L{i}_weights       (m, N) float32 or float16            PCA: weights
L{i}_means         (K, D') float32 or float16           PCA: cluster means (D' = 2 D with a slope)
L{i}_basis         (K, N, D') float32 or float16        PCA: orthonormal vectors
=================  ===================================  =====================================================

D = c n_out^2 n_in^2 (row-major over channel, output SH, input SH), or n_out^2 n_in^2 for a luminance level.
Header keys: ``order_in``, ``order_out``, ``channels``, ``bounds`` (2 x 3), ``slice_y`` (or null), ``slab``,
``levels`` (per level: ``lo``, ``cell``, ``cells`` (0: a flat axis), ``luma``), ``metadata``.
"""

from __future__ import annotations

from ..errors import PrtkitError
from .npzfile import read_npz, write_npz

__all__ = ["PRV_FORMAT", "PRV_VERSION", "MAX_LEVELS", "LEVEL_ARRAYS", "write_prv", "read_prv"]

PRV_FORMAT = "prtkit.prv"
PRV_VERSION = 1
MAX_LEVELS = 8
LEVEL_ARRAYS = ("coeffs", "slope", "active", "labels", "weights", "means", "basis")


def write_prv(path, header: dict, levels: list[dict]):
    """Write a .prv atomically; `levels` holds one dict of arrays (LEVEL_ARRAYS, None for absent) per level."""
    if not str(path).lower().endswith(".prv"):
        raise PrtkitError(f"{path}: a PRV file must end in .prv")
    if len(levels) > MAX_LEVELS:
        raise PrtkitError(f"{path}: at most {MAX_LEVELS} levels, got {len(levels)}")
    arrays = {f"L{i}_{k}": v for i, lv in enumerate(levels) for k, v in lv.items() if v is not None}
    return write_npz(path, {"format": PRV_FORMAT, "version": PRV_VERSION, **header}, arrays)


def read_prv(path) -> tuple[dict, list[dict]]:
    """Read and check a .prv: (header, per-level dicts of arrays); any inconsistency names the file."""
    names = [f"L{i}_{k}" for i in range(MAX_LEVELS) for k in LEVEL_ARRAYS]
    header, arrays = read_npz(path, PRV_FORMAT, PRV_VERSION, names)
    try:
        oi, oo, c = int(header["order_in"]), int(header["order_out"]), int(header["channels"])
        specs = list(header["levels"])
        for sp in specs:
            _ = (sp["lo"], sp["cell"], sp["cells"])
    except (KeyError, TypeError, ValueError):
        raise PrtkitError(f"{path}: .prv header lacks order_in, order_out, channels or levels") from None
    if not specs or len(specs) > MAX_LEVELS:
        raise PrtkitError(f"{path}: .prv holds {len(specs)} levels (1 to {MAX_LEVELS})")
    out = []
    for i, sp in enumerate(specs):
        lv = {k: arrays.get(f"L{i}_{k}") for k in LEVEL_ARRAYS}
        D = oo * oo * oi * oi * (1 if sp.get("luma") else c)
        if lv["coeffs"] is None and lv["means"] is None:
            raise PrtkitError(f"{path}: level {i} has neither coefficients nor a PCA code")
        if lv["coeffs"] is not None and (lv["coeffs"].ndim != 2 or lv["coeffs"].shape[1] != D):
            raise PrtkitError(f"{path}: level {i} coefficients {lv['coeffs'].shape} do not match {D} per point "
                              f"(orders {oi} -> {oo}, {c} channel(s))")
        out.append(lv)
    return header, out
