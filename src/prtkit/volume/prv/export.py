"""`.prv` to JSON for engines: each level's B-spline grid and its control points, lit by a sky or as transfer.

An engine evaluates the file with the 27-tap quadratic B-spline of docs/prv.md, per level, and adds the levels:

    u = clamp((x - lo) / h, 0, n),  j = min(floor u, n - 1),  t = u - j          per axis (n = 0: flat, weight 1)
    b0 = (1 - t)^2 / 2,  b1 = (-2 t^2 + 2 t + 1) / 2,  b2 = t^2 / 2              control points j, j + 1, j + 2
    L(x) = sum_levels sum_27 B_i(x) (c_i + (y - H) s_i)                          x clamped onto `bounds` (and the slab)

Lit, each control point carries its radiance SH (`coeffs`, prtkit's convention) and, at order 3 and above, the
same as ``EXT_lights_image_based`` ``irradianceCoefficients`` (9 x 3, E_lm = A_l L_lm, glTF frame), the form
prtkit.volume.export gives a probe grid: the spline is linear in its control points, so the spline of the
control points' irradiance coefficients is the irradiance coefficients of the spline.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..._util import atomic_path
from ...sh import to_gltf_irradiance_coefficients

__all__ = ["export_prv_json", "PRV_JSON_FORMAT"]

PRV_JSON_FORMAT = "prtkit.prv.json"


def _irradiance_rows(rows, no2: int):
    """(m, 9, 3) glTF irradianceCoefficients of radiance rows (m, 3 * no2), RGB channel-major."""
    sh = np.asarray(rows, np.float64).reshape(len(rows), 3, no2).transpose(0, 2, 1)[:, :9]
    return [np.round(to_gltf_irradiance_coefficients(c), 6).tolist() for c in sh]


def export_prv_json(prv, light, path, transfer: bool = False):
    """Write a .prv as JSON for engines (module docstring); returns the path.

    Parameters
    ----------
    prv : PRV
    light : (n_in**2, 3) float64 SH of the sky the control points are lit by (ignored with `transfer`)
    path : str or Path, written atomically
    transfer : bool
        Write the raw transfer rows (c, n_out^2, n_in^2) per control point instead, for an engine that relights.

    Examples
    --------
    >>> export_prv_json(load_prv("scene.prv"), sky, "prv.json")        # doctest: +SKIP
    PosixPath('prv.json')
    """
    src = prv if transfer else prv.relight(light)
    no2 = src.order_out ** 2
    gltf = not transfer and src.order_out >= 3
    doc = {"format": PRV_JSON_FORMAT, "version": 1, "basis": "uniform quadratic B-spline, 27 control points "
           "per query (docs/prv.md)", "order_in": src.order_in, "order_out": src.order_out,
           "channels": src.channels, "bounds": np.asarray(src.bounds).tolist(), "slice_y": src.slice_y,
           "slab": src.slab, "layout": "transfer rows (c, n_out^2, n_in^2)" if transfer else
           "radiance SH rows (3, n_out^2): RGB channel-major", "levels": []}
    if gltf:
        doc["irradianceLayout"] = ("irradianceCoefficients (9 x 3) per control point: EXT_lights_image_based, "
                                   "E_lm = A_l L_lm, glTF frame (prtkit.volume.export)")
    for lv in src.levels:
        entry = {"lo": list(lv.grid.lo), "cell": list(lv.grid.cell), "cells": list(lv.grid.cells),
                 "shape": list(lv.grid.shape), "luma": bool(lv.luma),
                 "active": None if lv.active is None else np.asarray(lv.active).tolist(),
                 "coeffs": np.round(np.asarray(lv.coeffs, np.float64), 6).tolist(),
                 "slope": None if lv.slope is None else np.round(np.asarray(lv.slope, np.float64), 6).tolist()}
        if gltf:
            entry["irradianceCoefficients"] = _irradiance_rows(lv.coeffs, no2)
            entry["slopeIrradianceCoefficients"] = None if lv.slope is None else _irradiance_rows(lv.slope, no2)
        doc["levels"].append(entry)
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(doc))
    return path
