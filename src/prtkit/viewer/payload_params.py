"""The viewer payload of a parameterised model (.prtp, docs/params.md): the mesh, each vertex's parameters and the
model's table, from which the page makes the LDPRT lobes at every slider change (docs/viewer.md).

* translucency: per vertex its thickness (mm, at thickness scale 1); the model's ZH table over thickness
  (front lobe about n, back lobe about -n, `TranslucencyModel`), interpolated linearly in log thickness on the
  page as in `TranslucencyModel.lobes`; the page's slider scales every thickness.
* wrinkles: per vertex its phase, amplitude falloff and tangent (the direction of increasing phase); the 32x32
  texture (`WrinkleTexture`: DC + linear and the lobes over amplitude x phase), looked up bilinearly on the page
  as in `prtkit.params.wrinkles.bilinear_weights`; the page's slider (or its time curve) is the amplitude, times
  the falloff.

The lobes are shaded by three-prt's LDPRT chunks (ParamsMaterial.ts, built on LDPRTMaterial): one
implementation of the lobe formula.

Manifest (format "prtkit.view.params"): name, model ("translucency" or "wrinkles"), order, nVertices, nFaces,
bounds, camera {az, el} (the view the payload's light was placed for), albedo (linear RGB, multiplied on the
page; the translucency table holds its albedo), geometry {positions, normals, indices, tangents?} and params
{thickness? | phase?, falloff?, deform? {frames, positions, amplitude}} (array references; deform: the skinned
forehead's keyframes for the compression drive), table {thicknessMm, front, back} or {linear, lobes,
amplitudeMax}, probes and defaultProbe as in `payload.build_payload`.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from .payload import FORMAT_VERSION, Payload, _bounds, add_probes
from .payload_ldprt import MAX_ORDER

__all__ = ["PARAMS_FORMAT", "build_params_payload"]

PARAMS_FORMAT = "prtkit.view.params"


def build_params_payload(model, vertices, faces, normals, probes: list[dict], *, thickness_mm=None,
                         tangents=None, phase=None, falloff=None, albedo=(1.0, 1.0, 1.0), camera=(0.0, 10.0),
                         name: str = "model", deform=None) -> Payload:
    """Payload of a TranslucencyModel (with `thickness_mm`) or a WrinkleTexture (with `tangents`, `phase`,
    `falloff`) on a mesh.

    Parameters
    ----------
    model : TranslucencyModel or WrinkleTexture
    vertices, normals : (V, 3) float64
    faces : (F, 3) int
    probes : list of dict
        Lighting entries {id, label, sh (>= order**2, 3)}; the first is the default.
    thickness_mm : (V,) float64, translucency
        Thickness per vertex at scale 1.
    tangents : (V, 3) float64, wrinkles
        Direction of increasing phase.
    phase, falloff : (V,) float64, wrinkles
        Phase in [0, 1) and the amplitude's falloff in [0, 1] (amplitude = slider value x falloff).
    albedo : (3,) float
        Linear RGB the page multiplies the radiance by.
    camera : (az, el) degrees
        The orbit view the page starts in.
    deform : dict, optional, wrinkles
        A deforming mesh driving the amplitude: {"positions": (K, V, 3), "amplitude": (K, V)} float64, the posed
        vertices and their compression amplitude at K keyframes evenly spread over one unit of time (frame k at
        k / K, looping); the page blends linearly between keyframes.

    Examples
    --------
    >>> from prtkit.params.translucency import adhoc_model
    >>> v = np.eye(3); f = np.array([[0, 1, 2]]); n = np.tile([0.0, 0.0, 1.0], (3, 1))
    >>> p = build_params_payload(adhoc_model("skin1", 3), v, f, n, [{"id": "l", "label": "l", "sh": np.ones((9, 3))}],
    ...                          thickness_mm=np.ones(3))
    >>> p.manifest["model"], p.manifest["table"]["front"]["shape"]
    ('translucency', [24, 3, 3])
    """
    from ..params.translucency import TranslucencyModel
    from ..params.wrinkles import WrinkleTexture

    v = np.asarray(vertices, np.float64)
    nv = len(v)
    if model.order > MAX_ORDER:
        raise PrtkitError(f"{name}: the viewer shades lobes up to order {MAX_ORDER}, this model has order "
                          f"{model.order}")
    p = Payload(manifest={})

    def per_vertex(key, a, cols=None):
        a = np.asarray(a, np.float64)
        want = (nv,) if cols is None else (nv, cols)
        if a.shape != want or not np.all(np.isfinite(a)):
            raise PrtkitError(f"{name}: {key} must be finite with shape {want}, got {a.shape}")
        return p.add_array(f"params/{key}.bin", a.astype(np.float32))

    geometry = {"positions": per_vertex("positions", v, 3), "normals": per_vertex("normals", normals, 3),
                "indices": p.add_array("geometry/indices.bin", np.asarray(faces, np.uint32))}
    if isinstance(model, TranslucencyModel):
        if thickness_mm is None:
            raise PrtkitError(f"{name}: a translucency payload needs a thickness per vertex")
        kind = "translucency"
        params = {"thickness": per_vertex("thickness", thickness_mm)}
        table = {"thicknessMm": p.add_array("table/thickness_mm.bin", np.asarray(model.thickness_mm, np.float32)),
                 "front": p.add_array("table/front.bin", np.asarray(model.front, np.float32)),
                 "back": p.add_array("table/back.bin", np.asarray(model.back, np.float32))}
    elif isinstance(model, WrinkleTexture):
        if tangents is None or phase is None or falloff is None:
            raise PrtkitError(f"{name}: a wrinkle payload needs tangents, phase and falloff per vertex")
        kind = "wrinkles"
        geometry["tangents"] = per_vertex("tangents", tangents, 3)
        params = {"phase": per_vertex("phase", phase), "falloff": per_vertex("falloff", falloff)}
        table = {"linear": p.add_array("table/linear.bin", np.asarray(model.linear, np.float32)),
                 "lobes": p.add_array("table/lobes.bin", np.asarray(model.lobes, np.float32)),
                 "amplitudeMax": float(model.amplitude_max)}
        if deform is not None:
            P, A = np.asarray(deform["positions"], np.float64), np.asarray(deform["amplitude"], np.float64)
            if P.ndim != 3 or P.shape[1:] != (nv, 3) or A.shape != P.shape[:2] or not (
                    np.all(np.isfinite(P)) and np.all(np.isfinite(A))):
                raise PrtkitError(f"{name}: deform needs finite positions (K, {nv}, 3) and amplitude (K, {nv})")
            params["deform"] = {"frames": int(P.shape[0]),
                                "positions": p.add_array("params/deform_positions.bin", P.astype(np.float32)),
                                "amplitude": p.add_array("params/deform_amplitude.bin", A.astype(np.float32))}
    else:
        raise PrtkitError(f"{name}: not a parameterised model ({type(model).__name__})")
    entries = add_probes(p, probes, model.order)
    p.manifest = {
        "format": PARAMS_FORMAT, "version": FORMAT_VERSION, "name": name, "model": kind, "order": int(model.order),
        "nVertices": nv, "nFaces": int(len(faces)), "bounds": _bounds(v),
        "camera": {"az": float(camera[0]), "el": float(camera[1])},
        "albedo": [float(x) for x in albedo], "geometry": geometry, "params": params, "table": table,
        "probes": entries, "defaultProbe": entries[0]["id"],
    }
    return p
