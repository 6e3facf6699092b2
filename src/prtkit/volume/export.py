"""Export of a volume lit by a fixed sky, for engines: a JSON probe grid whose probes carry
EXT_lights_image_based-style ``irradianceCoefficients`` (9 x 3, E_lm = A_l L_lm, glTF frame; see
prtkit.sh.conventions.to_gltf_irradiance_coefficients)."""

from __future__ import annotations

import json

import numpy as np

from .._util import atomic_path
from ..errors import PrtkitError
from ..sh import to_gltf_irradiance_coefficients
from .grid import ProbeGrid

__all__ = ["volume_to_json", "JSON_FORMAT"]

JSON_FORMAT = "prtkit.volume.json"


def volume_to_json(vol, light, path):
    """Write the probes of `vol` lit by `light` (n_in**2, 3) as JSON (atomically); returns the path.

    Layout: ``{"format", "version": 1, "layout": {"kind": "grid", origin, spacing, shape} or {"kind":
    "tetrahedra", "tets"}, "probes": [{"position", "valid", "irradianceCoefficients"}]}``, probes in index order
    (grid: x slowest, z fastest). Probes inside geometry carry their dilated values and ``valid: false``.
    """
    s = vol.samples
    if s.order_out < 3:
        raise PrtkitError(f"JSON export needs incident radiance of order >= 3 (9 coefficients), the volume has "
                          f"order {s.order_out}")
    sh = s.radiance(light)[:, :9]
    lay = vol.layout
    layout = ({"kind": "grid", "origin": list(lay.origin), "spacing": list(lay.spacing), "shape": list(lay.shape)}
              if isinstance(lay, ProbeGrid) else {"kind": "tetrahedra", "tets": np.asarray(lay.tets).tolist()})
    probes = [{"position": np.round(p, 6).tolist(), "valid": bool(v),
               "irradianceCoefficients": np.round(to_gltf_irradiance_coefficients(c), 6).tolist()}
              for p, v, c in zip(s.positions, s.valid, sh)]
    doc = {"format": JSON_FORMAT, "version": 1, "layout": layout, "probes": probes}
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(doc))
    return path
