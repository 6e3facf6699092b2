"""The viewer payload's volume mode for a parameterised radiance volume
(`prtkit view SCENE.prt --volume scene.prv --object OBJECT.prt`; docs/prv.md, "In the viewer").

Like prtkit.viewer.payload_volume for a probe grid, the scene's payload gets two manifest entries:

- ``volume`` with ``layout: "prv"``: the orders, the box, a slice's height and slab, and per level (coarse first)
  its B-spline grid (``lo``, ``cell``, ``cells``, ``shape``, prtkit.volume.prv.bspline.BSplineGrid), whether it
  holds luminance only, its control points' transfer matrices ``(m, k, n_out**2, n_in**2) float32`` (k = 1 for
  a luminance level, else the channels), a sparse level's sorted ``active`` indices (uint32) and a slice's
  ``slope`` rows. The page relights every control point once per light change and evaluates the spline and its
  analytic gradient in GLSL (three-prt's BSplineVolume.ts) exactly as `PRV.transfer_and_gradient_at` does.
  PCA-coded levels are sent decoded and half floats as float32: the page relights every control point anyway,
  so the code would save download bytes only.
- ``object``: the moving object, as for a grid (`payload_volume.add_object`).
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from .payload import Payload
from .payload_volume import MAX_VOLUME_ORDER, add_object

__all__ = ["add_prv", "check_prv"]


def check_prv(prv, volume_name: str = "volume"):
    """PrtkitError naming `volume_name` if the page cannot draw this PRV (relit already, too many bands)."""
    if prv.metadata.get("relit"):
        raise PrtkitError(f"{volume_name}: this PRV is already lit by one sky (order_in 1); the viewer relights "
                          "a PRV of transfer matrices (prtkit volume fit)")
    if prv.order_out > MAX_VOLUME_ORDER:
        raise PrtkitError(f"{volume_name}: order_out {prv.order_out} is above the viewer's limit of "
                          f"{MAX_VOLUME_ORDER}")


def add_prv(payload: Payload, prv, obj, name: str = "object", start=None, scale: float = 1.0,
            volume_name: str = "volume") -> Payload:
    """Add the PRV and the moving object to a scene payload (module docstring); returns `payload`.

    Parameters
    ----------
    payload : Payload of the scene's bake (prtkit.viewer.build_payload)
    prv : prtkit.volume.prv.PRV
    obj : PRTData, the object's own vertex bake in its frame
    start : (3,) float, optional
        Where the object's centre starts (default: the middle of the box's lower half, or on the slice).
    scale : float
        The object's scale about its bounding-box centre.

    Examples
    --------
    >>> p = add_prv(build_payload(scene), load_prv("scene.prv"), load_prt("bunny.prt"))   # doctest: +SKIP
    >>> p.manifest["volume"]["layout"], len(p.manifest["volume"]["levels"])               # doctest: +SKIP
    ('prv', 3)
    """
    check_prv(prv, volume_name)
    b = np.asarray(prv.bounds, np.float64)
    if start is None:
        y = b[0, 1] + 0.25 * (b[1, 1] - b[0, 1]) if prv.slice_y is None else prv.slice_y
        start = [0.5 * (b[0, 0] + b[1, 0]), y, 0.5 * (b[0, 2] + b[1, 2])]
    ni2, no2 = prv.order_in ** 2, prv.order_out ** 2
    levels = []
    for i, lv in enumerate(prv.levels):
        k = 1 if lv.luma else prv.channels
        g = lv.grid
        coeffs = np.asarray(lv.coeffs, np.float32).reshape(lv.rows, k, no2, ni2)   # PCA decoded, half -> float32
        levels.append({
            "lo": [float(x) for x in g.lo], "cell": [float(x) for x in g.cell], "cells": [int(x) for x in g.cells],
            "shape": [int(x) for x in g.shape], "luma": bool(lv.luma), "rows": int(lv.rows),
            "coeffs": payload.add_array(f"volume/level{i}_coeffs.bin", coeffs),
            "active": None if lv.active is None else payload.add_array(
                f"volume/level{i}_active.bin", np.asarray(lv.active, np.uint32)),
            "slope": None if lv.slope is None else payload.add_array(
                f"volume/level{i}_slope.bin", np.asarray(lv.slope, np.float32).reshape(coeffs.shape)),
        })
    payload.manifest["volume"] = {
        "layout": "prv", "orderIn": int(prv.order_in), "orderOut": int(prv.order_out), "channels": int(prv.channels),
        "bounds": b.tolist(), "sliceY": None if prv.slice_y is None else float(prv.slice_y),
        "slab": float(prv.slab), "levels": levels, "nControl": int(sum(lv.rows for lv in prv.levels)),
        "name": volume_name,
    }
    return add_object(payload, obj, name, start, scale)
