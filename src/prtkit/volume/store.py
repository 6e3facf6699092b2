"""Saving and loading volumes as .vol files (prtkit.io.volfile has the format)."""

from __future__ import annotations

import numpy as np

from ..io.volfile import read_vol, write_vol
from .grid import ProbeGrid
from .samples import VolumeSamples
from .tetra import TetLayout
from .volume import Volume

__all__ = ["save_volume", "load_volume"]


def _jsonable(d):
    import json

    return json.loads(json.dumps(d, default=lambda o: o.tolist() if hasattr(o, "tolist") else str(o)))


def save_volume(path, vol: Volume):
    """Write `vol` to a .vol file (atomically); returns the path."""
    s = vol.samples
    lay = vol.layout
    if isinstance(lay, ProbeGrid):
        layout = {"kind": "grid", "origin": list(lay.origin), "spacing": list(lay.spacing), "shape": list(lay.shape)}
        tets = None
    else:
        layout = {"kind": "tetrahedra", "box": np.asarray(lay.box).tolist()}
        tets = lay.tets
    header = {"order_in": s.order_in, "order_out": s.order_out, "max_depth": s.max_depth, "layout": layout,
              "metadata": _jsonable(vol.metadata)}
    return write_vol(path, header, {"positions": s.positions, "transfer": s.transfer, "backface": s.backface,
                                    "valid": s.valid, "depth": s.depth, "gradients": s.gradients,
                                    "gradient_dirs": s.gradient_dirs, "tets": tets})


def load_volume(path) -> Volume:
    """Read a .vol file into a `Volume`."""
    h, a = read_vol(path)
    s = VolumeSamples(a["positions"], a["transfer"], int(h["order_in"]), int(h["order_out"]), a["backface"],
                      a["depth"], float(h["max_depth"]), valid=a["valid"].astype(bool), gradients=a.get("gradients"),
                      gradient_dirs=a.get("gradient_dirs"), metadata=dict(h.get("metadata", {})))
    lay = h["layout"]
    if lay["kind"] == "grid":
        layout = ProbeGrid(tuple(lay["origin"]), tuple(lay["spacing"]), tuple(int(x) for x in lay["shape"]))
    else:
        layout = TetLayout(s.positions, a["tets"], np.asarray(lay["box"], np.float64))
    return Volume(s, layout, dict(s.metadata))
