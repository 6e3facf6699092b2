"""The viewer payload of an LDPRT model (.ldprt): its glTF, the table bases and the probes (docs/viewer.md).

The page plays the model as the `prtkit ldprt export` glTF (`model.glb`: the `_LDPRT_*` attributes, the skin and
every animation; three-prt's LDPRTExtension reads it), so the viewer and any three.js app shade the same file.
Next to it travel the least-squares bases of the light-specialised tables (`prtkit.ldprt.evaluate.basis_tables`,
eq. 10 of docs/ldprt.md: texels x order**2 float32 for the 64x32 lat-long and the bordered 16x16 cube), from
which the page fills the band tables f_l = s_l sum_m L_lm T_lm on each light change, as `prtkit render
--evaluation latlong|cube` does.

Manifest (format "prtkit.view.ldprt"): name, order, lobes, channels, explicitLinear, albedoApplied, nVertices,
nFaces, bounds (rest pose), glb {url, bytes}, animations [{name, duration}], tables {latlong, cube} (array
references), probes and defaultProbe as in `payload.build_payload`.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from .payload import FORMAT_VERSION, Payload, _bounds, add_probes

__all__ = ["LDPRT_FORMAT", "build_ldprt_payload", "is_ldprt_file"]

LDPRT_FORMAT = "prtkit.view.ldprt"
#: The page's uniform array uL holds order**2 vec3 (WebGL2 guarantees 256 vertex uniform vectors).
MAX_ORDER = 8


def is_ldprt_file(path) -> bool:
    """Whether `path` is an .ldprt (by suffix; its header is checked when loaded)."""
    return str(path).lower().endswith(".ldprt")


def build_ldprt_payload(model, name: str = "model", probes: list[dict] | None = None,
                        server_api: str | None = None) -> Payload:
    """Payload of an LDPRTData vertex model for the viewer.

    Parameters
    ----------
    model : LDPRTData
        A vertex fit (`prtkit ldprt fit`), with or without a skin.
    probes : list of dict
        From `prtkit.viewer.probes.viewer_probes(model.order)`.
    server_api : str, optional
        The server's probe-projection endpoint.

    Examples
    --------
    >>> p = build_ldprt_payload(load_ldprt("fox.ldprt"), probes=viewer_probes(6))   # doctest: +SKIP
    >>> sorted(p.blobs)[:2]                                                          # doctest: +SKIP
    ['model.glb', 'probes/0_uffizi.bin']
    """
    from ..export.gltf_ldprt import ldprt_glb_bytes
    from ..ldprt.evaluate import basis_tables

    if model.order > MAX_ORDER:
        raise PrtkitError(f"{name}: the viewer shades LDPRT up to order {MAX_ORDER}, this model has order "
                          f"{model.order}")
    order = model.order
    p = Payload(manifest={})
    glb = ldprt_glb_bytes(model, name)
    p.blobs["model.glb"] = glb
    tables = {
        "latlong": p.add_array("tables/latlong.bin", basis_tables(order, "latlong", (32, 64)).astype(np.float32)),
        "cube": p.add_array("tables/cube.bin", basis_tables(order, "cube", (18, 18)).astype(np.float32)),
    }
    skin = model.skin
    animations = ([{"name": a, "duration": float(skin.duration(a))} for a in skin.animation_names]
                  if skin is not None else [])
    entries = add_probes(p, probes, order)
    p.manifest = {
        "format": LDPRT_FORMAT, "version": FORMAT_VERSION, "name": name, "order": order,
        "lobes": int(model.n_lobes), "channels": int(model.n_channels), "explicitLinear": model.linear is not None,
        "albedoApplied": bool(model.albedo_applied), "nVertices": int(len(model.mesh_vertices)),
        "nFaces": int(len(model.mesh_faces)), "bounds": _bounds(np.asarray(model.mesh_vertices, np.float64)),
        "glb": {"url": "model.glb", "bytes": len(glb)}, "animations": animations, "tables": tables,
        "probes": entries, "defaultProbe": entries[0]["id"],
    }
    if server_api:
        p.manifest["server"] = {"probeApi": server_api}
    return p
