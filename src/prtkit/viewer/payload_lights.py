"""The viewer payload of light maps (.prtl, .prtlc): the joint CPCA as the page's compressed set, and a slider
per light (docs/viewer.md, "Local lights"; docs/lights.md).

The light-map shader is the PRT compressed shader: exit radiance c_k0 + sum_j w_pj c_kj with per-cluster
constants c_kj = sum_l B_kj[l] . s_l, where the PRT shader has sum_i B_kj[i] . L_i. So the N maps travel as a
compressed set of "order" n = ceil(sqrt(N)) (the N lights padded with zero maps to n^2 coefficients), and the
page fills the "light" vector with the sliders' RGB scales (three-prt `lightMapVector`) instead of SH
coefficients; nothing rotates it. The manifest's `localLights` lists the lights: name, kind, colour, power.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from .payload import FORMAT_VERSION, Payload, _bounds, _jsonable, pack_compressed

__all__ = ["build_light_payload", "light_map_order"]


def light_map_order(n_lights: int) -> int:
    """The compressed set's "order" for N light maps: the smallest n with n^2 >= N.

    Examples
    --------
    >>> light_map_order(1), light_map_order(3), light_map_order(9), light_map_order(10)
    (1, 2, 3, 4)
    """
    return int(np.ceil(np.sqrt(n_lights) - 1e-9))


class _Packed:
    """CPCA arrays in the layout `pack_compressed` reads: means (K, 3, n^2), basis (K, V, 3, n^2)."""

    def __init__(self, c, order):
        K, V, N = c.basis.shape[0], c.basis.shape[1], c.n_lights
        self.means = np.zeros((K, 3, order * order), np.float32)
        self.means[:, :, :N] = np.transpose(c.means, (0, 2, 1))
        self.basis = np.zeros((K, V, 3, order * order), np.float32)
        self.basis[:, :, :, :N] = np.transpose(c.basis, (0, 1, 3, 2))
        self.weights = np.asarray(c.weights, np.float32)
        self.cluster_ids = c.cluster_ids


def build_light_payload(data, name: str = "lights", clusters: int = 64, vectors: int = 8,
                        show_progress: bool = True) -> Payload:
    """The payload of a LightMapData (compressed here, static CPCA) or CompressedLightMaps vertex bake.

    Examples
    --------
    >>> p = build_light_payload(load_prtl("room.prtl"))          # doctest: +SKIP
    >>> [x["name"] for x in p.manifest["localLights"]]           # doctest: +SKIP
    ['lamp', 'panel']
    """
    from ..compress.lightmaps import CompressedLightMaps, compress_light_maps
    from ..io.lightmapfile import LightMapData

    if not isinstance(data, (LightMapData, CompressedLightMaps)):
        raise PrtkitError(f"{name}: not light maps (got {type(data).__name__})")
    if data.sample_kind != "vertices" or data.mesh_vertices is None or data.mesh_faces is None:
        raise PrtkitError(f"{name}: the viewer draws light maps of vertices ({data.sample_kind} bake)")
    c = data
    if isinstance(data, LightMapData):
        K = max(1, min(int(clusters), data.n_samples))
        V = max(0, min(int(vectors), 3 * data.n_lights))
        c = compress_light_maps(data, clusters=K, vectors=V)
    order = light_map_order(c.n_lights)
    packed = pack_compressed(_Packed(c, order))
    p = Payload(manifest={})
    v = np.asarray(c.mesh_vertices, dtype=np.float32)
    geometry = {
        "positions": p.add_array("geometry/positions.bin", v),
        "normals": p.add_array("geometry/normals.bin", np.asarray(c.normals, dtype=np.float32)),
        "albedo": p.add_array("geometry/albedo.bin", np.asarray(c.albedo, dtype=np.float32)),
        "indices": p.add_array("geometry/indices.bin", np.asarray(c.mesh_faces, dtype=np.uint32)),
    }
    err = c.metadata.get("compression", {}).get("rel_rms")
    extra = f", rel. RMS {100 * err:.2f}%" if isinstance(err, (int, float)) else ""
    sets = [{"id": "lights", "label": f"light maps ({packed['K']} clusters, {packed['N']} vectors{extra})",
             "kind": "compressed", "of": None, "channels": 3, "clusters": packed["K"], "vectors": packed["N"],
             "weightAttributes": packed["A"],
             "clusterIds": p.add_array("sets/lights_ids.bin", packed["clusterIds"]),
             "weights": p.add_array("sets/lights_weights.bin", packed["weights"]),
             "basis": p.add_array("sets/lights_basis.bin", packed["basis"]), "weightScale": None}]
    lights = []
    for entry in c.lights:
        members = entry.get("lights") or []
        kinds = sorted({m.get("kind", "?") for m in members})
        color = np.mean([m.get("color", [1, 1, 1]) for m in members], axis=0) if members else np.ones(3)
        lights.append({"name": entry["name"], "kind": "/".join(kinds) or "light",
                       "color": [float(x) for x in color],
                       "power": float(sum(m.get("power", 0.0) for m in members))})
    # the page needs a probe to start from; light maps are not lit by it (its SH is never applied to them). Its
    # DC term carries the maps' mean exit radiance, from which the page picks its first exposure.
    from ..compress.lightmaps import light_map_radiance

    mean = float(np.mean(light_map_radiance(c, np.ones((c.n_lights, 3)))))
    sh = np.zeros((order * order, 3))
    sh[0] = max(mean, 1e-6) / 0.28209479177387814
    probes = [{"id": "none", "label": "none (local lights)", "sh": sh.tolist(), "background": None}]
    p.manifest = {
        "format": "prtkit.view", "version": FORMAT_VERSION, "name": name, "order": order, "albedoApplied": True,
        "nVertices": int(len(v)), "nFaces": int(len(c.mesh_faces)), "sampleKind": "vertices",
        "nSamples": int(c.n_samples), "texels": None, "bounds": _bounds(v), "geometry": geometry, "sets": sets,
        "defaultSet": "lights", "probes": probes, "defaultProbe": "none", "localLights": lights,
        "metadata": _jsonable(c.metadata),
    }
    return p
