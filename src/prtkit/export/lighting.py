"""Lighting files for engines: SH radiance coefficients converted from prtkit's convention (docs/exports.md).

The conversions themselves (signs, frames, normalisations, convolution) are prtkit.sh.conventions; this module
only writes them in each engine's file layout:

    three.js   LightProbe as ObjectLoader JSON ({"metadata", "object": {"type": "LightProbe", "sh": [27]}})
    glTF       EXT_lights_image_based light with "irradianceCoefficients" (9 x RGB); specular images omitted
    Unity      SphericalHarmonicsL2 as JSON: coefficients[channel][i] = sh[channel, i], 3 x 9
    Filament   IndirectLight irradiance, 9 RGB lines as cmgen's sh.txt
"""

from __future__ import annotations

import json
import uuid
from pathlib import Path

import numpy as np

from .._util import atomic_path
from ..errors import PrtkitError

__all__ = ["lighting_documents", "write_threejs_probe", "write_gltf_ibl", "write_unity_sh", "write_filament_sh",
           "WRITERS"]


def _conventions():
    try:
        from ..sh import conventions
    except ImportError:
        raise PrtkitError("engine lighting export needs prtkit.sh.conventions, which this prtkit lacks") from None
    return conventions


def _order3(coeffs) -> np.ndarray:
    """(9, 3) float64: engines take order-3 (L2) lighting; higher bands are dropped, missing ones are zero."""
    c = np.asarray(coeffs, dtype=np.float64)
    if c.ndim != 2 or c.shape[1] != 3 or c.shape[0] < 1:
        raise PrtkitError(f"lighting coefficients must have shape (order**2, 3), got {c.shape}")
    out = np.zeros((9, 3))
    out[: min(9, len(c))] = c[:9]
    return out


def threejs_document(coeffs, name: str = "prtkit probe") -> dict:
    """three.js ObjectLoader JSON of a LightProbe (SphericalHarmonics3, 9 RGB radiance coefficients)."""
    sh = np.asarray(_conventions().to_threejs_sh3(_order3(coeffs)), dtype=np.float64).reshape(9, 3)
    return {"metadata": {"version": 4.6, "type": "Object", "generator": "prtkit export"},
            "object": {"uuid": str(uuid.uuid4()), "type": "LightProbe", "name": name, "layers": 1,
                       "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], "up": [0, 1, 0],
                       "color": 16777215, "intensity": 1, "sh": sh.reshape(-1).tolist()}}


def gltf_ibl_document(coeffs, name: str = "prtkit probe") -> dict:
    """An EXT_lights_image_based block with one light's irradianceCoefficients (9 RGB)."""
    irr = np.asarray(_conventions().to_gltf_irradiance_coefficients(_order3(coeffs)), dtype=np.float64)
    return {"extensionsUsed": ["EXT_lights_image_based"],
            "extensions": {"EXT_lights_image_based": {"lights": [{
                "name": name, "rotation": [0.0, 0.0, 0.0, 1.0], "intensity": 1.0,
                "irradianceCoefficients": irr.reshape(9, 3).tolist()}]}},
            "note": "prtkit writes the diffuse (irradiance) part only; specularImages must come from the probe"}


def unity_document(coeffs, name: str = "prtkit probe") -> dict:
    """Unity SphericalHarmonicsL2 numbers: coefficients[channel][i] as sh[channel, i]."""
    sh = np.asarray(_conventions().to_unity_sh_l2(_order3(coeffs)), dtype=np.float64)
    if sh.shape == (9, 3):
        sh = sh.T
    return {"type": "UnityEngine.Rendering.SphericalHarmonicsL2", "name": name,
            "coefficients": sh.reshape(3, 9).tolist(),
            "usage": "var sh = new SphericalHarmonicsL2(); for c in 0..2, i in 0..8: sh[c, i] = coefficients[c][i]"}


def filament_text(coeffs) -> str:
    """Filament IndirectLight irradiance (9 RGB, pre-scaled) as cmgen's sh.txt lines."""
    sh = np.asarray(_conventions().to_filament_irradiance(_order3(coeffs)), dtype=np.float64).reshape(9, 3)
    names = ["L00", "L1-1", "L10", "L11", "L2-2", "L2-1", "L20", "L21", "L22"]
    return "".join(f"({r:.9g}, {g:.9g}, {b:.9g}); // {nm}, irradiance, pre-scaled base\n"
                   for (r, g, b), nm in zip(sh, names))


def _write_json(path, doc) -> Path:
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(doc, indent=1) + "\n")
    return path


def write_threejs_probe(path, coeffs, name: str = "prtkit probe") -> Path:
    return _write_json(path, threejs_document(coeffs, name))


def write_gltf_ibl(path, coeffs, name: str = "prtkit probe") -> Path:
    return _write_json(path, gltf_ibl_document(coeffs, name))


def write_unity_sh(path, coeffs, name: str = "prtkit probe") -> Path:
    return _write_json(path, unity_document(coeffs, name))


def write_filament_sh(path, coeffs, name: str = "prtkit probe") -> Path:
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_text(filament_text(coeffs))
    return path


#: option name -> writer(path, coeffs, name)
WRITERS = {"threejs": write_threejs_probe, "gltf_ibl": write_gltf_ibl, "unity": write_unity_sh,
           "filament": write_filament_sh}


def lighting_documents(coeffs, name: str = "prtkit probe") -> dict:
    """All engine lighting documents of `coeffs` (for tests and the web export)."""
    return {"threejs": threejs_document(coeffs, name), "gltf_ibl": gltf_ibl_document(coeffs, name),
            "unity": unity_document(coeffs, name), "filament": filament_text(coeffs)}
