"""What the web viewer downloads: a manifest and raw arrays built from a .prt or .prtc (docs/viewer.md).

The page always shades from one of two forms, as in the talk's PRT shader:

- "full" set: the transfer vectors in a data texture, per vertex c * order**2 float32 values padded to a
  multiple of 4 (one RGBA texel per 4 floats); exit radiance L_o = sum_i T_pi . L_i is evaluated per vertex.
- "compressed" set (CPCA, Sloan et al. 2003): per vertex only the cluster id and N weights travel as vertex
  attributes; per cluster the mean and basis ((K, 1 + N, c, order**2) float32, mean first). The page computes
  M_k . L and B_kj . L on the CPU each time the light changes.

Everything is little-endian; each array is listed in the manifest with url, dtype and shape.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
import numpy as np

from ..errors import PrtkitError
from ..io.prtfile import PRTData
from ..sh import eval_sh, lambertian_band_factors
from .payload_sun import SUN_INDIRECT_SET, cut_to_order, sun_indirect_transfer, sun_sh_scale

__all__ = ["Payload", "build_payload", "load_bake", "unshadowed_transfer", "pack_full", "pack_compressed",
           "MANIFEST", "FORMAT_VERSION"]

FORMAT_VERSION = 1
MANIFEST = "manifest.json"
#: The page's shader keeps the light in a uniform array of 3 * ceil(3 * order**2 / 4) vec4 (order <= 8).
MAX_VIEW_ORDER = 8


@dataclass
class Payload:
    """A viewer payload: the manifest dict and the arrays (url -> bytes), relative to the manifest.

    Examples
    --------
    >>> p = build_payload(load_bake("bunny.prt"))          # doctest: +SKIP
    >>> sorted(p.blobs)[:2]                                 # doctest: +SKIP
    ['geometry/albedo.bin', 'geometry/indices.bin']
    """

    manifest: dict
    blobs: dict[str, bytes] = field(default_factory=dict)

    def add_array(self, url: str, a: np.ndarray) -> dict:
        """Store `a` (little-endian, C order) under `url`; return its manifest reference."""
        a = np.ascontiguousarray(a)
        a = a.astype(a.dtype.newbyteorder("<"), copy=False)
        self.blobs[url] = a.tobytes()
        return {"url": url, "dtype": a.dtype.name, "shape": [int(s) for s in a.shape]}

    def manifest_bytes(self) -> bytes:
        return json.dumps(self.manifest, separators=(",", ":")).encode("utf-8")

    def total_bytes(self) -> int:
        return len(self.manifest_bytes()) + sum(len(b) for b in self.blobs.values())


def load_bake(path) -> object:
    """Load a .prt (PRTData) or .prtc (PRTCData), found from the file's header; PrtkitError otherwise."""
    from ..render.source import load_transfer  # the render area's header dispatch

    return load_transfer(path)


def unshadowed_transfer(normals, albedo, order: int, channels: int, albedo_applied: bool) -> np.ndarray:
    """(n, channels, order**2) float32 diffuse unshadowed transfer from the normals.

    L_o = (rho / pi) E(n),  E(n) = sum_lm A_l L_lm Y_lm(n)  (Ramamoorthi & Hanrahan 2001, eq. 7),
    so T_i = (rho / pi) A_l(i) Y_i(n), with rho left out when the bake keeps albedo apart.
    """
    n = np.asarray(normals, dtype=np.float64)
    Y = eval_sh(n, order)                                              # (n, order**2)
    A = np.repeat(lambertian_band_factors(order), 2 * np.arange(order) + 1)
    T = (Y * A / np.pi)[:, None, :]
    if albedo_applied:
        rho = np.asarray(albedo, dtype=np.float64)
        rho = rho if channels == 3 else rho.mean(axis=1, keepdims=True)
        T = T * rho[:, :, None]
    else:
        T = np.broadcast_to(T, (len(n), channels, order * order))
    return np.ascontiguousarray(T, dtype=np.float32)


def texels_per_vertex(channels: int, order: int) -> int:
    return -(-channels * order * order // 4)


def pack_full(transfer: np.ndarray) -> np.ndarray:
    """(n, 4 S) float32: each vertex's c * order**2 values (channel major), zero-padded to S RGBA texels."""
    n, c, n2 = transfer.shape
    S = texels_per_vertex(c, int(round(np.sqrt(n2))))
    out = np.zeros((n, 4 * S), dtype=np.float32)
    out[:, : c * n2] = transfer.reshape(n, c * n2)
    return out


def pack_compressed(prtc) -> dict[str, np.ndarray]:
    """Arrays of the compressed set: basis (K, 1+N, c, n2) with the mean first, weights (n, 4A), cluster ids."""
    means = np.asarray(prtc.means, dtype=np.float32)
    basis = np.asarray(prtc.basis, dtype=np.float32)
    K, N = basis.shape[0], basis.shape[1]
    table = np.concatenate([means[:, None], basis], axis=1)
    A = max(1, -(-N // 4))
    w = np.asarray(prtc.weights)
    wdtype = np.int16 if w.dtype == np.int16 else np.float32
    weights = np.zeros((len(w), 4 * A), dtype=wdtype)
    weights[:, :N] = w
    ids = np.asarray(prtc.cluster_ids)
    ids = ids.astype(np.uint8 if K <= 256 else np.uint16, copy=False)
    return {"basis": table, "weights": weights, "clusterIds": ids, "A": A, "K": K, "N": N}


def _bounds(v: np.ndarray) -> dict:
    lo, hi = v.min(axis=0).astype(float), v.max(axis=0).astype(float)
    return {"min": lo.tolist(), "max": hi.tolist(), "center": ((lo + hi) / 2).tolist(),
            "radius": float(0.5 * np.linalg.norm(hi - lo)) or 1.0}


def _total_label(prt: PRTData) -> str:
    mode = str(prt.metadata.get("mode", "")).lower()
    if prt.bounces is not None and prt.bounces.shape[0] > 1:
        k = prt.bounces.shape[0] - 1
        return f"interreflected ({k} bounce{'s' if k != 1 else ''})"
    return {"unshadowed": "unshadowed (baked)", "shadowed": "shadowed",
            "interreflected": "interreflected"}.get(mode, "transfer (as baked)")


def build_payload(data, name: str = "bake", probes: list[dict] | None = None, clusters: int = 64,
                  vectors: int = 8, compress: bool = True, server_api: str | None = None,
                  show_progress: bool = True, compressed_form=None, daylight: dict | None = None,
                  window: str = "auto") -> Payload:
    """Build the viewer payload of a PRTData (.prt) or PRTCData (.prtc) vertex or texel bake, or of a matrix
    bake (.prtm, .prtmc: `prtkit.viewer.payload_glossy`).

    Parameters
    ----------
    data : PRTData or PRTCData
    name : str
        Shown in the page's title and messages (usually the file name).
    probes : list of dict, optional
        From `prtkit.viewer.probes.viewer_probes` (SH (order**2, 3) and a small equirect background).
    clusters, vectors : int
        CPCA size for a .prt (prtkit.compress.compress, mode 'static'); clamped to the bake's size.
    compress : bool
        Add the compressed set for a .prt (a .prtc is always shown compressed).
    server_api : str, optional
        The URL the page POSTs dropped .hdr files to (set by `prtkit view`).
    compressed_form : PRTCData, optional
        For a .prt: use this compression of it instead of compressing here.
    daylight : dict, optional
        From `prtkit.viewer.daylight.daylight_tables` at the bake's order: the page's time slider.
    window : str
        How a probe dropped on the page is windowed (`--window`: auto | none | hanning[:W] | lanczos[:W]), by
        the server or, in a static export, by three-prt's `windowSH` in the page.

    Returns
    -------
    Payload
    """
    from ..io.prtcfile import PRTCData

    if getattr(data, "order_out", None) is not None:      # a matrix bake (.prtm, .prtmc): glossy shading
        from .payload_glossy import glossy_payload

        p = glossy_payload(data, name=name, probes=probes, clusters=clusters, vectors=vectors,
                           server_api=server_api, show_progress=show_progress, daylight=daylight)
        p.manifest["window"] = window
        return p
    is_prtc = isinstance(data, PRTCData)
    if not isinstance(data, (PRTData, PRTCData)):
        raise PrtkitError(f"{name}: not a PRT bake (got {type(data).__name__})")
    if data.mesh_vertices is None or data.mesh_faces is None or len(data.mesh_faces) == 0:
        raise PrtkitError(f"{name}: the bake carries no mesh; the viewer draws vertex bakes of a mesh")
    if data.sample_kind not in ("vertices", "texels"):
        raise PrtkitError(f"{name}: the viewer draws vertex and texel bakes; this one is a {data.sample_kind!r} "
                          "bake (points do not map onto the mesh)")
    order = int(data.order)
    if order > MAX_VIEW_ORDER:
        raise PrtkitError(f"{name}: order {order} is above the viewer's limit of {MAX_VIEW_ORDER}")
    channels = int(data.means.shape[1] if is_prtc else data.transfer.shape[1])
    v = np.asarray(data.mesh_vertices, dtype=np.float32)
    n = len(v)
    n_samples = int(len(data.normals))

    p = Payload(manifest={})
    texels = None
    if data.sample_kind == "texels":
        texels, vertex_normals, vertex_albedo = _texel_layout(p, data, name)
    else:
        vertex_normals, vertex_albedo = data.normals, data.albedo
    geometry = {
        "positions": p.add_array("geometry/positions.bin", v),
        "normals": p.add_array("geometry/normals.bin", np.asarray(vertex_normals, dtype=np.float32)),
        "albedo": p.add_array("geometry/albedo.bin", np.asarray(vertex_albedo, dtype=np.float32)),
        "indices": p.add_array("geometry/indices.bin", np.asarray(data.mesh_faces, dtype=np.uint32)),
    }
    if texels is not None:
        geometry["uvs"] = p.add_array("geometry/uvs.bin", np.asarray(data.mesh_uvs, dtype=np.float32))
    sets: list[dict] = []

    def full(set_id: str, label: str, transfer: np.ndarray, into: list | None = None):
        (sets if into is None else into).append(
            {"id": set_id, "label": label, "kind": "full", "channels": int(transfer.shape[1]),
             "texelsPerVertex": texels_per_vertex(transfer.shape[1], order),
             "transfer": p.add_array(f"sets/{set_id}.bin", pack_full(transfer))})

    def compressed(prtc, of: str | None, label: str, set_id: str = "compressed", into: list | None = None):
        packed = pack_compressed(prtc)
        (sets if into is None else into).append(
            {"id": set_id, "label": label, "kind": "compressed", "of": of,
             "channels": int(prtc.means.shape[1]), "clusters": packed["K"], "vectors": packed["N"],
             "weightAttributes": packed["A"],
             "clusterIds": p.add_array(f"sets/{set_id}_ids.bin", packed["clusterIds"]),
             "weights": p.add_array(f"sets/{set_id}_weights.bin", packed["weights"]),
             "basis": p.add_array(f"sets/{set_id}_basis.bin", packed["basis"]),
             "weightScale": None})

    sun_sets: list[dict] = []      # the sun's indirect light, lit by the sun's SH (payload_sun.py)
    mode = str(data.metadata.get("mode", "")).lower()
    if mode != "unshadowed":
        full("unshadowed", "unshadowed (from normals)",
             unshadowed_transfer(data.normals, data.albedo, order, channels, data.albedo_applied))
    if is_prtc:
        comp = data.metadata.get("compression", {})
        compressed(data, None, f"compressed ({data.means.shape[0]} clusters, {data.basis.shape[1]} vectors, "
                               f"{comp.get('weights', data.weights.dtype.name)})")
        default = "compressed"
    else:
        data.validate(name)
        full("total", _total_label(data), data.transfer)
        if data.bounces is not None and data.bounces.shape[0] > 1:
            for b in range(data.bounces.shape[0]):
                label = ("direct (shadowed)" if mode != "unshadowed" else "direct") if b == 0 else f"bounce {b} only"
                full(f"bounce{b}", label, data.bounces[b])
        default = "total"
        if compressed_form is not None or compress:
            if compressed_form is not None:
                prtc = compressed_form
                if prtc.cluster_ids.shape[0] != n_samples or prtc.order != order:
                    raise PrtkitError(f"{name}: the compressed form does not match the bake (samples or order)")
            else:
                from ..compress import compress as cpca

                K = max(1, min(int(clusters), n_samples))
                N = max(0, min(int(vectors), channels * order * order))
                prtc = cpca(data, clusters=K, vectors=N, mode="static", show_progress=show_progress)
            K, N = prtc.basis.shape[0], prtc.basis.shape[1]
            err = prtc.metadata.get("compression", {}).get("rel_rms")
            extra = f", rel. RMS {100 * err:.2f}%" if isinstance(err, (int, float)) else ""
            compressed(prtc, "total", f"compressed ({K} clusters, {N} vectors{extra})")
            default = "compressed"
        indirect = sun_indirect_transfer(data)
        if indirect is not None and not (compressed_form is not None or compress):
            full(SUN_INDIRECT_SET, "sun, indirect (bounces >= 1)", indirect.transfer, into=sun_sets)
        elif indirect is not None:
            from ..compress import compress as cpca

            small = cpca(indirect, clusters=prtc.basis.shape[0], vectors=prtc.basis.shape[1], mode="static",
                         show_progress=show_progress)
            compressed(small, None, "sun, indirect (bounces >= 1, compressed)", SUN_INDIRECT_SET, into=sun_sets)

    probe_entries = add_probes(p, probes, order)

    p.manifest = {
        "format": "prtkit.view", "version": FORMAT_VERSION, "name": name, "order": order,
        "albedoApplied": bool(data.albedo_applied), "nVertices": int(n), "nFaces": int(len(data.mesh_faces)),
        "sampleKind": data.sample_kind, "nSamples": n_samples, "texels": texels,
        "bounds": _bounds(v), "geometry": geometry, "sets": sets, "defaultSet": default,
        "probes": probe_entries, "defaultProbe": probe_entries[0]["id"],
        "metadata": _jsonable(data.metadata),
    }
    if sun_sets:
        p.manifest["sunIndirect"] = sun_sets[0]
    if daylight is not None:
        entry = {k: v for k, v in daylight.items() if k not in ("sun", "sky")}
        entry["sun"] = p.add_array("daylight/sun.bin", np.asarray(daylight["sun"], dtype=np.float32))
        entry["sky"] = p.add_array("daylight/sky.bin", np.asarray(daylight["sky"], dtype=np.float32)[:, : order * order])
        if sun_sets:
            entry["sunShScale"] = sun_sh_scale(order)     # the day's sun lights the sunIndirect set too
        p.manifest["daylight"] = entry
    if server_api:
        p.manifest["server"] = {"probeApi": server_api}
    p.manifest["window"] = window
    return p


def _texel_layout(p: Payload, data, name: str):
    """Texel bakes: the (H, W) sample index of every texel (gutters filled as prtkit.render does), the
    per-sample albedo, and per-vertex normals / albedo for the sun pass (the PRT itself is shaded per pixel)."""
    from ..render.renderer import texel_index_map

    if data.mesh_uvs is None or data.texel_resolution is None or data.texel_coords is None:
        raise PrtkitError(f"{name}: a texel bake needs mesh_uvs, texel_resolution and texel_coords")
    W, H = int(data.texel_resolution[0]), int(data.texel_resolution[1])
    if W > 8192 or H > 8192:
        raise PrtkitError(f"{name}: texel layout {W}x{H} is larger than WebGL's 8192 x 8192")
    index, _ = texel_index_map(data.texel_coords, (W, H))
    uv = np.asarray(data.mesh_uvs, dtype=np.float64)
    col = np.clip((uv[:, 0] * W).astype(np.int64), 0, W - 1)
    row = np.clip(((1.0 - uv[:, 1]) * H).astype(np.int64), 0, H - 1)
    vertex_albedo = np.asarray(data.albedo, dtype=np.float32)[index[row, col]]
    import trimesh

    vertex_normals = trimesh.Trimesh(data.mesh_vertices, data.mesh_faces, process=False).vertex_normals
    albedo4 = np.zeros((len(data.albedo), 4), dtype=np.float32)
    albedo4[:, :3] = data.albedo
    texels = {"resolution": [W, H], "index": p.add_array("texels/index.bin", index.astype(np.float32)),
              "albedo": p.add_array("texels/albedo.bin", albedo4)}
    return texels, vertex_normals, vertex_albedo


def add_probes(p: Payload, probes: list[dict] | None, order: int) -> list[dict]:
    """The manifest's probe entries (SH cut to `order`, backgrounds stored in `p`); PrtkitError if none."""
    entries = []
    for i, pr in enumerate(probes or []):
        entry = {"id": pr["id"], "label": pr["label"], "sh": np.asarray(pr["sh"], dtype=float)[: order * order].tolist(),
                 "background": None}
        if pr.get("background") is not None:
            entry["background"] = p.add_array(f"probes/{i}_{_safe(pr['id'])}.bin",
                                              np.asarray(pr["background"], dtype=np.float32))
        if pr.get("sunSplit"):
            entry["sunSplit"] = cut_to_order(pr["sunSplit"], order)
        entries.append(entry)
    if not entries:
        raise PrtkitError("the viewer needs at least one lighting probe")
    return entries


def _safe(s: str) -> str:
    return "".join(ch if ch.isalnum() or ch in "-_" else "_" for ch in s)[:40]


def _jsonable(obj):
    try:
        json.dumps(obj)
        return obj
    except (TypeError, ValueError):
        return json.loads(json.dumps(obj, default=str))


def write_payload(payload: Payload, folder) -> Path:
    """Write manifest.json and the arrays under `folder` (each file atomically)."""
    from .._util import atomic_path

    folder = Path(folder)
    for url, blob in payload.blobs.items():
        with atomic_path(folder / url) as tmp:
            tmp.write_bytes(blob)
    with atomic_path(folder / MANIFEST) as tmp:
        tmp.write_bytes(payload.manifest_bytes())
    return folder / MANIFEST

