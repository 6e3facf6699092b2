"""The viewer payload's volume mode: a baked scene, its probe volume and a moving PRT object
(`prtkit view SCENE.prt --volume SCENE.vol --object OBJECT.prt`; docs/volume.md, "In the viewer").

The scene's own payload (prtkit.viewer.payload) is extended with two manifest entries:

- ``volume``: the regular probe grid as `prtkit.volume.Volume` holds it (origin, spacing, shape, orders) or an
  adaptive layout (``layout: "tetrahedra"``: the box and the tetrahedra ``(t, 4) uint32``), the
  transfer matrices ``(n, c, n_out**2, n_in**2) float32``, the gradients ``(n, g, c, n_out**2, n_in**2)`` and
  their directions, the probe positions (relocated ones moved), ``valid`` (uint8) and the depth moments
  ``(n, r, r, 2)``. The page lights every probe once per light change and queries the grid in GLSL
  (three-prt's ProbeVolume.ts) exactly as `Volume.transfer_at` / `gradient_at` do; tetrahedra are looked up on
  the CPU (ProbeTetra.ts), once per frame at the object's centre, as Unity's light probes.
- ``object``: the object's own vertex bake (mesh, normals, albedo and the full transfer packed as the viewer's
  "full" sets), its bounding-box centre (the point placed at the object's position, as
  prtkit.render.dynamic.place_object), a scale and a start position.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from .payload import Payload, _bounds, pack_full, texels_per_vertex

__all__ = ["add_volume", "add_object", "check_volume", "load_object_bake", "MAX_VOLUME_ORDER"]

#: Bands the page's volume query handles (the GLSL keeps n_out^2 RGB coefficients per vertex in registers).
MAX_VOLUME_ORDER = 4


def load_object_bake(path):
    """The moving object's vertex bake: a .prt, or a .prtc decompressed to its full transfer."""
    from ..io.prtcfile import PRTCData, decompress
    from .payload import load_bake

    data = load_bake(path)
    if isinstance(data, PRTCData):
        data = decompress(data)
    if data.sample_kind != "vertices":
        raise PrtkitError(f"{path}: a moving object needs a vertex bake, got a {data.sample_kind!r} bake")
    if data.mesh_faces is None or len(data.mesh_faces) == 0:
        raise PrtkitError(f"{path}: the object bake carries no mesh")
    if len(data.mesh_vertices) != data.n_samples:
        raise PrtkitError(f"{path}: the object's mesh and its samples differ in count")
    return data


def check_volume(volume, volume_name: str = "volume"):
    """PrtkitError naming `volume_name` if the page cannot draw this volume (an unknown layout, tetrahedra that
    name missing probes, too many bands)."""
    from ..volume.grid import ProbeGrid
    from ..volume.tetra import TetLayout

    lay = volume.layout
    if not isinstance(lay, (ProbeGrid, TetLayout)):
        raise PrtkitError(f"{volume_name}: the viewer draws volumes on a regular grid or on tetrahedra, "
                          f"not on a {type(lay).__name__}")
    if isinstance(lay, TetLayout):
        t = np.asarray(lay.tets)
        if t.ndim != 2 or t.shape[1] != 4 or len(t) == 0 or t.min() < 0 or t.max() >= volume.samples.n:
            raise PrtkitError(f"{volume_name}: its tetrahedra name probes outside 0..{volume.samples.n - 1}")
    if volume.samples.order_out > MAX_VOLUME_ORDER:
        raise PrtkitError(f"{volume_name}: order_out {volume.samples.order_out} is above the viewer's limit of "
                          f"{MAX_VOLUME_ORDER}")


def _query_tets(lay) -> np.ndarray:
    """(t, 4) uint32: the tetrahedra `TetLayout.corners` looks points up in (the Delaunay tetrahedralisation of
    the probes as they are now, which a loaded layout rebuilds; relocated probes can change it), so the page's
    query picks the same tetrahedron as the Python one."""
    return lay.query_tets().astype(np.uint32)


def add_volume(payload: Payload, volume, obj, name: str = "object", start=None, scale: float = 1.0,
               volume_name: str = "volume") -> Payload:
    """Add the volume and the moving object to a scene payload (module docstring); returns `payload`.

    Parameters
    ----------
    payload : Payload of the scene's bake (prtkit.viewer.build_payload)
    volume : prtkit.volume.Volume on a regular grid or tetrahedra
    obj : PRTData, the object's own vertex bake in its frame
    start : (3,) float, optional
        Where the object's centre starts (default: the middle of the volume's lower half).
    scale : float
        The object's scale about its bounding-box centre.

    Examples
    --------
    >>> p = add_volume(build_payload(scene), load_volume("scene.vol"), load_prt("bunny.prt"))   # doctest: +SKIP
    >>> p.manifest["volume"]["shape"]                                                            # doctest: +SKIP
    [11, 6, 15]
    """
    check_volume(volume, volume_name)
    s = volume.samples
    lay = volume.layout
    b = volume.bounds
    if start is None:
        start = [0.5 * (b[0, 0] + b[1, 0]), b[0, 1] + 0.25 * (b[1, 1] - b[0, 1]), 0.5 * (b[0, 2] + b[1, 2])]
    g = 0 if s.gradients is None else int(s.gradients.shape[1])
    if hasattr(lay, "tets"):   # tetrahedra: looked up on the page's CPU (three-prt ProbeTetra)
        geo = {"layout": "tetrahedra", "box": np.asarray(lay.box, float).tolist(),
               "tets": payload.add_array("volume/tets.bin", _query_tets(lay))}
    else:
        geo = {"layout": "grid", "origin": list(map(float, lay.origin)), "spacing": list(map(float, lay.spacing)),
               "shape": [int(x) for x in lay.shape]}
    vm = {
        **geo, "orderIn": int(s.order_in), "orderOut": int(s.order_out),
        "channels": int(s.channels), "nProbes": int(s.n), "nInvalid": int((~s.valid).sum()),
        "transfer": payload.add_array("volume/transfer.bin", np.asarray(s.transfer, np.float32)),
        "positions": payload.add_array("volume/positions.bin", np.asarray(s.positions, np.float32)),
        "valid": payload.add_array("volume/valid.bin", np.asarray(s.valid, np.uint8)),
        "gradientDirs": [] if not g else np.asarray(s.gradient_dirs, float).reshape(-1).tolist(),
        "gradients": None if not g else payload.add_array("volume/gradients.bin", np.asarray(s.gradients, np.float32)),
        "depth": None, "depthResolution": 0, "bounds": np.asarray(b, float).tolist(), "name": volume_name,
    }
    if s.depth is not None and s.depth.size:
        vm["depth"] = payload.add_array("volume/depth.bin", np.asarray(s.depth, np.float32))
        vm["depthResolution"] = int(s.depth.shape[1])
    payload.manifest["volume"] = vm
    return add_object(payload, obj, name, start, scale)


def add_object(payload: Payload, obj, name: str, start, scale: float) -> Payload:
    """Add the moving object's manifest entry (its vertex bake, centre, `scale` and `start`); returns `payload`."""
    if not np.isfinite(scale) or scale <= 0:
        raise PrtkitError(f"--object-scale must be > 0, got {scale}")
    order = int(obj.order)
    if order > 8:
        raise PrtkitError(f"{name}: order {order} is above the viewer's limit of 8")
    start = np.asarray(start, np.float64).reshape(3)
    v = np.asarray(obj.mesh_vertices, np.float64)
    centre = 0.5 * (v.min(axis=0) + v.max(axis=0))
    c = int(obj.transfer.shape[1])
    payload.manifest["object"] = {
        "name": name, "order": order, "channels": c, "albedoApplied": bool(obj.albedo_applied),
        "nVertices": int(len(v)), "nFaces": int(len(obj.mesh_faces)),
        "centre": centre.tolist(), "scale": float(scale), "start": start.tolist(), "bounds": _bounds(v),
        "texelsPerVertex": texels_per_vertex(c, order),
        "positions": payload.add_array("object/positions.bin", v.astype(np.float32)),
        "normals": payload.add_array("object/normals.bin", np.asarray(obj.normals, np.float32)),
        "albedo": payload.add_array("object/albedo.bin", np.asarray(obj.albedo, np.float32)),
        "indices": payload.add_array("object/indices.bin", np.asarray(obj.mesh_faces, np.uint32)),
        "transfer": payload.add_array("object/transfer.bin", pack_full(np.asarray(obj.transfer, np.float32))),
    }
    return payload
