"""Glossy exit radiance toward the viewer from transfer matrices (Sloan, Kautz and Snyder 2002; docs/glossy.md).

At sample p with normal n, viewed from the eye e (v = unit(e - p)), the incident radiance is L_in = T_p l
(SH of order n_out, per channel; prtkit.bake.matrix) and the exit radiance is

    L_o(v) = rho_d / pi  c(n) . L_in   +   F(n.v) / rho_s  g(R) . L_in,        R = 2 (n.v) n - v

with c(n) the clamped cosine's ZH rotated to n and g(R) the specular lobe's ZH (prtkit.scene.brdf) rotated to R:
y_lm = sqrt(4 pi/(2l+1)) z_l Y_lm(axis) (prtkit.sh.zonal.zh_to_sh). Without Fresnel the factor F / rho_s is 1;
with it, F is Schlick's F0 + (1 - F0)(1 - n.v)^5 with F0 = rho_s (Schlick 1994), evaluated at the reflection
(n.R = n.v).
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from ..sh.zonal import clamped_cosine_zh, zh_to_sh
from .relight import prepare_light

__all__ = ["incident_radiance", "glossy_exit_radiance", "reflect", "schlick", "object_brdfs", "diffuse_transfer",
           "shading_tables"]


def reflect(v: np.ndarray, n: np.ndarray) -> np.ndarray:
    """(k, 3) float64 mirror directions R = 2 (n.v) n - v of unit views v about unit normals n.

    Examples
    --------
    >>> reflect(np.array([[1.0, 1.0, 0.0]]) / np.sqrt(2), np.array([[0.0, 1.0, 0.0]])).round(3).tolist()
    [[-0.707, 0.707, 0.0]]
    """
    return 2.0 * np.sum(n * v, axis=-1, keepdims=True) * n - v


def schlick(f0, cos_theta) -> np.ndarray:
    """Schlick's Fresnel approximation F0 + (1 - F0) (1 - cos)^5 (Schlick 1994, eq. 24).

    Examples
    --------
    >>> float(schlick(0.04, 1.0)), float(schlick(0.04, 0.0))
    (0.04, 1.0)
    """
    c = np.clip(np.asarray(cos_theta, np.float64), 0.0, 1.0)
    return f0 + (1.0 - f0) * (1.0 - c) ** 5


def incident_radiance(transfer: np.ndarray, light: np.ndarray) -> np.ndarray:
    """(n, n_out**2, 3) float64 incident radiance SH L_in = T l per channel (c = 1 transfer: broadcast)."""
    t = np.asarray(transfer)
    if t.shape[1] == 1:
        return np.einsum("noi,ic->noc", t[:, 0], light, optimize=True)
    return np.einsum("ncoi,ic->noc", t, light, optimize=True)


def object_brdfs(data):
    """Per-sample BRDF index and the list of BRDFs (prtkit.scene.brdf.BRDF or None) from the bake's metadata."""
    from ..scene.brdf import brdf_from_spec

    specs = data.metadata.get("brdfs") or []
    brdfs = [None if s is None else brdf_from_spec(s, "bake metadata") for s in specs]
    ids = np.zeros(data.n_samples, np.int64) if data.object_ids is None else np.asarray(data.object_ids, np.int64)
    if not brdfs:
        brdfs = [None]
        ids = np.zeros(data.n_samples, np.int64)
    return ids, brdfs


def glossy_exit_radiance(data, light, eye, rotation=None, intensity: float = 1.0, bounce=None,
                         brdf=None) -> np.ndarray:
    """(n, 3) float32 exit radiance of every sample of a matrix bake toward the eye (module docstring).

    Parameters
    ----------
    data : prtkit.io.matrixfile.MatrixData or prtkit.compress.matrices.CompressedMatrices
    light : (m, 3) array_like
        Radiance SH (fitted to the bake's n_in, see `prepare_light`).
    eye : (3,) array_like
        Where the viewer is (a perspective camera's eye).
    rotation, intensity : as in prtkit.render.exit_radiance.
    bounce : None, 'all' or int
        The total, or one part (0: the sky; k: the k-th bounce).
    brdf : prtkit.scene.brdf.BRDF, optional
        Shade every sample with this BRDF instead of the bake's per-object ones, as given: a lobe sharper than
        n_out holds is truncated, not refused (to measure what that costs; the bake's BRDFs are checked).

    Examples
    --------
    >>> from prtkit.io.matrixfile import MatrixData
    >>> T = np.eye(4, dtype=np.float32)[None, None]           # sees the whole sky unchanged
    >>> m = MatrixData(order=2, order_out=2, transfer=T, sample_kind="points", positions=np.zeros((1, 3)),
    ...                normals=np.array([[0.0, 1, 0]]), albedo=np.ones((1, 3)), albedo_applied=False)
    >>> sky = np.zeros((4, 3)); sky[0] = np.sqrt(4 * np.pi)   # radiance 1 everywhere
    >>> glossy_exit_radiance(m, sky, [0, 5, 0]).round(4).tolist()    # white Lambertian: 1
    [[1.0, 1.0, 1.0]]
    """
    from ..compress.matrices import CompressedMatrices, cluster_incident, incident_from_clusters

    n_in, n_out = data.order, data.order_out
    l = prepare_light(light, n_in, rotation, intensity)
    total = bounce is None or (isinstance(bounce, str) and bounce.lower() in ("all", "total"))
    if isinstance(data, CompressedMatrices):
        if not total:
            raise PrtkitError("a compressed matrix bake (.prtmc) holds the total transfer only (no --bounce)")
        lin = incident_from_clusters(data, cluster_incident(data, l))       # per cluster M_k l, then weights
    elif total:
        t = data.transfer
    else:
        k = int(bounce)
        if data.bounces is None or not 0 <= k < data.bounces.shape[0]:
            have = 0 if data.bounces is None else data.bounces.shape[0]
            raise PrtkitError(f"bounce {k} is not in the bake (it has parts 0..{have - 1})")
        t = data.bounces[k]
    if not isinstance(data, CompressedMatrices):
        lin = incident_radiance(t, l)                                               # (n, n_out^2, 3)
    p = np.asarray(data.positions, np.float64)
    nrm = np.asarray(data.normals, np.float64)
    nrm = nrm / np.maximum(np.linalg.norm(nrm, axis=1, keepdims=True), 1e-12)
    v = np.asarray(eye, np.float64)[None, :] - p
    v /= np.maximum(np.linalg.norm(v, axis=1, keepdims=True), 1e-12)
    diffuse = np.einsum("no,noc->nc", zh_to_sh(clamped_cosine_zh(n_out), nrm), lin)
    out = diffuse * (np.asarray(data.albedo, np.float64) / np.pi)
    ids, brdfs = object_brdfs(data)
    if brdf is not None:
        ids, brdfs = np.zeros(len(p), np.int64), [brdf]
    for k, b in enumerate(brdfs):
        sel = np.flatnonzero(ids == k)
        if b is None or b.kind == "lambert" or b.specular == 0 or not len(sel):
            continue
        if brdf is None:
            b.check_order(n_out, "glossy shading")
        R = reflect(v[sel], nrm[sel])
        spec = np.einsum("no,noc->nc", zh_to_sh(b.lobe_zh(n_out), R), lin[sel])
        if b.fresnel:
            spec *= (schlick(b.specular, np.sum(nrm[sel] * v[sel], axis=1)) / b.specular)[:, None]
        out[sel] += spec
    return out.astype(np.float32)


def diffuse_transfer(data, chunk: int = 4096) -> np.ndarray:
    """(n, c, n_in**2) float32 Lambert term of a matrix bake as a diffuse transfer vector (albedo kept apart).

    t_pi = sum_o c_o(n_p) T_p[o, i] / pi with c(n) the clamped cosine's ZH turned to n, so that
    albedo * (t_p . l) is the first term of `glossy_exit_radiance` for every light l: the same sample seen as a
    purely diffuse surface (shadowed and interreflected as baked).

    Parameters
    ----------
    data : MatrixData or CompressedMatrices
    chunk : int
        Samples reconstructed at a time (a compressed bake's matrices are rebuilt chunk by chunk).

    Examples
    --------
    >>> from prtkit.io.matrixfile import MatrixData
    >>> T = np.eye(4, dtype=np.float32)[None, None]               # sees the whole sky unchanged
    >>> m = MatrixData(order=2, order_out=2, transfer=T, sample_kind="points", positions=np.zeros((1, 3)),
    ...                normals=np.array([[0.0, 0, 1]]), albedo=np.ones((1, 3)), albedo_applied=False)
    >>> (diffuse_transfer(m)[0, 0].astype(float) * np.pi).round(4).tolist()    # pi Y00, 2pi/3 Y10(z)
    [0.8862, 0.0, 1.0233, 0.0]
    """
    from ..compress.matrices import CompressedMatrices

    n_out = data.order_out
    nrm = np.asarray(data.normals, np.float64)
    nrm = nrm / np.maximum(np.linalg.norm(nrm, axis=1, keepdims=True), 1e-12)
    cos = zh_to_sh(clamped_cosine_zh(n_out), nrm) / np.pi                      # (n, n_out^2)
    n, c = data.n_samples, data.n_channels
    out = np.empty((n, c, data.order ** 2), np.float32)
    for a in range(0, n, chunk):
        b = min(n, a + chunk)
        if isinstance(data, CompressedMatrices):
            ids = data.cluster_ids[a:b].astype(np.int64)
            t = data.means[ids] + np.einsum("ni,ni...->n...", data.decoded_weights()[a:b], data.basis[ids])
        else:
            t = data.transfer[a:b]
        out[a:b] = np.einsum("no,ncoi->nci", cos[a:b], t, optimize=True)
    return out


def shading_tables(data, where: str = "glossy shading") -> dict:
    """The BRDF numbers a shader needs to shade `data` as `glossy_exit_radiance` does (docs/glossy.md, "Viewer").

    Returns
    -------
    dict with
        lobeIds : (n,) uint8, which entry of `lobes` shades each sample (its scene object's BRDF);
        diffuseZH : list of n_out floats, sqrt(4 pi / (2l + 1)) c_l / pi (c: the clamped cosine's ZH), so the
            Lambert term is albedo * sum_lm diffuseZH[l] Y_lm(n) L_in,lm;
        lobes : list of dict, per BRDF: zh (n_out floats sqrt(4 pi / (2l + 1)) g_l, zeros for a Lambertian
            object; the lobe term is sum_lm zh[l] Y_lm(R) L_in,lm), fresnelF0 (rho_s when the lobe is scaled by
            Schlick's F(n.v) / rho_s, else 0) and brdf (its scene-file table).

    Examples
    --------
    >>> from prtkit.io.matrixfile import MatrixData
    >>> m = MatrixData(order=2, order_out=3, transfer=np.zeros((1, 1, 9, 4), np.float32), sample_kind="points",
    ...                positions=np.zeros((1, 3)), normals=np.ones((1, 3)), albedo=np.ones((1, 3)),
    ...                metadata={"brdfs": [{"kind": "phong", "exponent": 1, "specular": 0.5}]})
    >>> t = shading_tables(m)            # Phong 1 is rho_s / pi times the clamped cosine: A_l / pi and A_l / 2 pi
    >>> np.round(t["diffuseZH"], 4).tolist(), np.round(t["lobes"][0]["zh"], 4).tolist()
    ([1.0, 0.6667, 0.25], [0.5, 0.3333, 0.125])
    """
    from ..sh import lambertian_band_factors

    n_out = int(data.order_out)
    ids, brdfs = object_brdfs(data)
    band = np.sqrt(4.0 * np.pi / (2 * np.arange(n_out) + 1))
    lobes = []
    for b in brdfs:
        glossy = b is not None and b.kind != "lambert" and b.specular != 0
        if glossy:
            b.check_order(n_out, where)                          # as prtkit render refuses it
        lobes.append({"zh": (band * b.lobe_zh(n_out)).tolist() if glossy else [0.0] * n_out,
                      "fresnelF0": float(b.specular) if glossy and b.fresnel else 0.0,
                      "brdf": None if b is None else b.to_dict()})
    if len(lobes) > 255:
        raise PrtkitError(f"{where}: {len(lobes)} BRDFs; at most 255 fit the per-sample uint8 index")
    return {"lobeIds": ids.astype(np.uint8), "diffuseZH": (lambertian_band_factors(n_out) / np.pi).tolist(),
            "lobes": lobes}
