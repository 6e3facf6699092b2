"""`.prv` to JSON for engines: each level's B-spline grid and its control points, lit by a sky or as transfer."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..._util import atomic_path

__all__ = ["export_prv_json", "PRV_JSON_FORMAT"]

PRV_JSON_FORMAT = "prtkit.prv.json"


def export_prv_json(prv, light, path, transfer: bool = False):
    """Write a .prv as JSON for engines: each level's grid and control points, lit by `light` ((n_in^2, 3):
    radiance SH (n_out^2 x 3) per control point), or the raw transfer rows with `transfer`. Returns the path."""
    import json

    src = prv if transfer else prv.relight(light)
    doc = {"format": PRV_JSON_FORMAT, "version": 1, "basis": "uniform quadratic B-spline, 27 control points "
           "per query (docs/prv.md)", "order_in": src.order_in, "order_out": src.order_out,
           "channels": src.channels, "bounds": np.asarray(src.bounds).tolist(), "slice_y": src.slice_y,
           "slab": src.slab, "layout": "transfer rows (c, n_out^2, n_in^2)" if transfer else
           "radiance SH rows (3, n_out^2): RGB channel-major", "levels": []}
    for lv in src.levels:
        doc["levels"].append({"lo": list(lv.grid.lo), "cell": list(lv.grid.cell), "cells": list(lv.grid.cells),
                              "shape": list(lv.grid.shape), "luma": bool(lv.luma),
                              "active": None if lv.active is None else np.asarray(lv.active).tolist(),
                              "coeffs": np.round(np.asarray(lv.coeffs, np.float64), 6).tolist(),
                              "slope": None if lv.slope is None else
                              np.round(np.asarray(lv.slope, np.float64), 6).tolist()})
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(doc))
    return path
