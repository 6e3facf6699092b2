"""Saving and loading PRVs as .prv files (prtkit.io.prvfile has the format)."""

from __future__ import annotations

import json

import numpy as np

from ...errors import PrtkitError
from ...io.prvfile import read_prv, write_prv
from .bspline import BSplineGrid
from .model import PCACode, PRV, PRVLevel

__all__ = ["save_prv", "load_prv"]


def save_prv(path, prv: PRV):
    """Write `prv` to a .prv file (atomically); returns the path."""
    specs, arrays = [], []
    for lv in prv.levels:
        g = lv.grid
        specs.append({"lo": list(g.lo), "cell": list(g.cell), "cells": list(g.cells), "luma": bool(lv.luma)})
        a = {"active": None if lv.active is None else np.asarray(lv.active, np.int32)}
        if lv.pca is not None:
            a.update(labels=lv.pca.labels, weights=lv.pca.weights, means=lv.pca.means, basis=lv.pca.basis)
            specs[-1]["slope"] = lv.slope is not None
        else:
            a.update(coeffs=lv.coeffs, slope=lv.slope)
        arrays.append(a)
    meta = json.loads(json.dumps(prv.metadata, default=lambda o: o.tolist() if hasattr(o, "tolist") else str(o)))
    header = {"order_in": prv.order_in, "order_out": prv.order_out, "channels": prv.channels,
              "bounds": np.asarray(prv.bounds).tolist(), "slice_y": prv.slice_y, "slab": prv.slab,
              "levels": specs, "metadata": meta}
    return write_prv(path, header, arrays)


def load_prv(path) -> PRV:
    """Read a .prv file into a `PRV` (PCA-coded levels are decoded for queries; their code is kept)."""
    h, arrays = read_prv(path)
    levels = []
    for i, (sp, a) in enumerate(zip(h["levels"], arrays)):
        g = BSplineGrid(tuple(map(float, sp["lo"])), tuple(map(float, sp["cell"])), tuple(int(x) for x in sp["cells"]))
        active = None if a["active"] is None else a["active"].astype(np.int64)
        rows = g.n if active is None else len(active)
        if active is not None and (np.any(np.diff(active) <= 0) or active.max(initial=0) >= g.n):
            raise PrtkitError(f"{path}: level {i} active indices are not sorted indices below {g.n}")
        pca = None
        if a["means"] is not None:
            try:
                pca = PCACode(a["labels"], a["weights"], a["means"], a["basis"])
                dec = pca.decode()
            except (TypeError, IndexError, ValueError):
                raise PrtkitError(f"{path}: level {i} PCA code is inconsistent") from None
            if sp.get("slope"):
                D = dec.shape[1] // 2
                coeffs, slope = dec[:, :D], dec[:, D:]
            else:
                coeffs, slope = dec, None
        else:
            coeffs, slope = a["coeffs"], a["slope"]
        if len(coeffs) != rows or (slope is not None and slope.shape != coeffs.shape):
            raise PrtkitError(f"{path}: level {i} holds {len(coeffs)} rows for {rows} control points")
        if not np.all(np.isfinite(coeffs)):
            raise PrtkitError(f"{path}: level {i} holds NaN or infinite coefficients")
        levels.append(PRVLevel(g, coeffs, active, bool(sp.get("luma")), slope, pca))
    return PRV(int(h["order_in"]), int(h["order_out"]), int(h["channels"]), np.asarray(h["bounds"], np.float64),
               levels, h.get("slice_y"), float(h.get("slab", 0.0)), dict(h.get("metadata", {})))
