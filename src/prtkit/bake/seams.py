"""Seams of a texel bake: measure how much bilinear lookups disagree across chart borders, and stitch them
(docs/baking.md, "Seams").

A chart border that is smooth on the surface (the two vertex copies xatlas made have the same position and
normal) is one curve with two UV images. A bilinear lookup at a point of that curve reads four texels on one side
and four on the other; the gutter makes both sides hold transfer of the right surface point, but from
different texels, so the two lookups differ by the texel-scale interpolation error and the Monte Carlo noise
of different texels: a visible line.

*Discontinuity*: for points x_s spaced half a texel along every smooth seam edge, with B_a, B_b the bilinear
weights of its two UV images, D = sqrt(mean_s |(B_a - B_b) T|^2) / sqrt(mean_s |B_a T|^2) (relative RMS over all
coefficients and channels).

*Stitching* (the least-squares seam stitch of Liu, Ferguson and Jacobson, "Seamless: Seam erasure and seam-aware
decoupling of shape from mesh resolution", 2017, without the seam-aware texel subdivision): the texel values
T' minimise

    sum_s |(B_a - B_b)(x_s) T'|^2 + lambda sum_t |T'_t - T_t|^2

over the texels the seams read (a sparse symmetric positive definite system, one solve for all coefficients).
lambda = 0.1 keeps each texel near its baked value; larger lambda, weaker stitch.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from .texels import bilinear_lookup

__all__ = ["seam_edges", "seam_operator", "seam_discontinuity", "stitch_seams", "with_seams"]

#: Normals of the two vertex copies closer than this (cosine) make a smooth seam, stitched; others are creases.
SMOOTH_COS = 0.99


def seam_edges(positions: np.ndarray, normals: np.ndarray, faces: np.ndarray, uvs: np.ndarray) -> np.ndarray:
    """Pairs of mesh edges that are the same curve in space with different UV images.

    Returns
    -------
    (m, 2, 2) int64: for each smooth seam, the vertex pairs (a0, a1) and (b0, b1) of its two sides, with a0/b0
    and a1/b1 at the same points.

    Examples
    --------
    >>> p = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]])
    >>> n = np.tile([0., 0, 1], (6, 1))
    >>> uv = np.array([[0, 0], [.4, 0], [0, .4], [.6, .6], [.6, 1], [1, 1.]])
    >>> seam_edges(p, n, np.array([[0, 1, 2], [3, 5, 4]]), uv).tolist()
    [[[2, 1], [4, 3]]]
    """
    f = np.asarray(faces, np.int64)
    e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    scale = max(float(np.ptp(positions, axis=0).max()), 1e-30)
    q = np.round(np.asarray(positions) / (scale * 1e-7)).astype(np.int64)  # weld positions to 1e-7 of the size
    _, pid = np.unique(q, axis=0, return_inverse=True)
    pid = pid.ravel()
    pa, pb = pid[e[:, 0]], pid[e[:, 1]]
    swap = pa > pb
    e = np.where(swap[:, None], e[:, ::-1], e)  # e[:, 0] now at the smaller position id
    key = np.minimum(pa, pb) * (pid.max() + 1) + np.maximum(pa, pb)
    order = np.argsort(key, kind="stable")
    key, e = key[order], e[order]
    same = np.flatnonzero(key[1:] == key[:-1])
    out = []
    for i in same:
        a, b = e[i], e[i + 1]
        if np.array_equal(a, b) or np.allclose(uvs[a], uvs[b]):
            continue  # an ordinary interior edge: one UV image
        if (np.einsum("ij,ij->i", normals[a], normals[b]) < SMOOTH_COS).any():
            continue  # a crease: transfer may differ across it
        out.append((a, b))
    return np.asarray(out, np.int64).reshape(-1, 2, 2)


def seam_operator(prt, step: float = 0.5):
    """Sparse (S, n) matrix (B_a - B_b) over seam points spaced `step` texels, and (S, n) B_a; or Nones when the
    bake has no smooth seam."""
    from scipy import sparse

    if prt.sample_kind != "texels":
        raise PrtkitError("seams apply to texel bakes")
    W, H = int(prt.texel_resolution[0]), int(prt.texel_resolution[1])
    index = np.full((H, W), -1, np.int64)
    tc = np.asarray(prt.texel_coords, np.int64)
    index[tc[:, 1], tc[:, 0]] = np.arange(len(tc))
    uv = np.asarray(prt.mesh_uvs, np.float64)
    edges = seam_edges(np.asarray(prt.mesh_vertices, np.float64), _vertex_normals(prt), prt.mesh_faces, uv)
    if len(edges) == 0:
        return None, None
    px = np.array([W, H], float)
    length = np.maximum(np.linalg.norm((uv[edges[:, 0, 1]] - uv[edges[:, 0, 0]]) * px, axis=1),
                        np.linalg.norm((uv[edges[:, 1, 1]] - uv[edges[:, 1, 0]]) * px, axis=1))
    counts = np.maximum(2, np.ceil(length / step).astype(np.int64) + 1)
    seg = np.repeat(np.arange(len(edges)), counts)
    t = np.concatenate([np.linspace(0.0, 1.0, c) for c in counts])[:, None]
    ua = (1 - t) * uv[edges[seg, 0, 0]] + t * uv[edges[seg, 0, 1]]
    ub = (1 - t) * uv[edges[seg, 1, 0]] + t * uv[edges[seg, 1, 1]]
    ia, wa = bilinear_lookup(ua, (W, H), index)
    ib, wb = bilinear_lookup(ub, (W, H), index)
    ok = (ia >= 0).all(axis=1) & (ib >= 0).all(axis=1)  # both lookups read baked texels only
    ia, wa, ib, wb = ia[ok], wa[ok], ib[ok], wb[ok]
    S, n = len(ia), len(tc)
    rows = np.repeat(np.arange(S), 4)
    A = sparse.csr_matrix((wa.ravel(), (rows, ia.ravel())), shape=(S, n))
    B = sparse.csr_matrix((wb.ravel(), (rows, ib.ravel())), shape=(S, n))
    return (A - B).tocsr(), A


def _vertex_normals(prt) -> np.ndarray:
    import trimesh

    return np.asarray(trimesh.Trimesh(prt.mesh_vertices, prt.mesh_faces, process=False).vertex_normals)


def seam_discontinuity(prt, transfer: np.ndarray | None = None) -> float:
    """Relative RMS disagreement D of bilinear lookups across the smooth seams (0 when there are none)."""
    D, A = seam_operator(prt)
    if D is None:
        return 0.0
    T = np.asarray(prt.transfer if transfer is None else transfer, np.float64).reshape(prt.n_samples, -1)
    return float(np.sqrt(np.mean((D @ T) ** 2)) / max(np.sqrt(np.mean((A @ T) ** 2)), 1e-30))


def stitch_seams(prt, lam: float = 0.1) -> tuple[np.ndarray, np.ndarray | None, dict]:
    """Least-squares seam stitch of a texel bake's transfer (module docstring).

    The stitch is linear in the texel values, so the per-bounce parts are stitched with the same solve and
    still sum to the stitched transfer.

    Returns
    -------
    transfer : (n, c, order**2) float32, the stitched transfer
    bounces : (B, n, c, order**2) float32 or None, the stitched per-bounce parts
    report : dict with "seam_points", "before" and "after" (discontinuity D), "lambda", "changed_texels"

    Examples
    --------
    >>> prt = bake(scene, texel_density=16, ...)                  # doctest: +SKIP
    >>> t, report = stitch_seams(prt)                              # doctest: +SKIP
    """
    from scipy import sparse
    from scipy.sparse.linalg import splu

    if not (np.isfinite(lam) and lam > 0):
        raise PrtkitError(f"seam stitch lambda must be > 0, got {lam!r}")
    D, A = seam_operator(prt)
    n = prt.n_samples
    T = np.asarray(prt.transfer, np.float64).reshape(n, -1)
    parts = None if prt.bounces is None else np.asarray(prt.bounces)
    if D is None:
        return np.asarray(prt.transfer, np.float32), parts, {"seam_points": 0, "before": 0.0, "after": 0.0,
                                                             "lambda": lam, "changed_texels": 0}
    before = seam_discontinuity(prt, T)
    touched = np.unique(D.indices)
    Ds = D[:, touched]
    lu = splu((Ds.T @ Ds + lam * sparse.identity(len(touched))).tocsc())
    out = T.copy()
    out[touched] = lu.solve(lam * T[touched])
    if parts is not None:
        parts = parts.copy()
        for k in range(len(parts)):
            flat = parts[k].reshape(n, -1)
            flat[touched] = lu.solve(lam * flat[touched].astype(np.float64))
    stitched = out.reshape(prt.transfer.shape).astype(np.float32)
    return stitched, parts, {"seam_points": int(D.shape[0]), "before": before,
                             "after": seam_discontinuity(prt, out), "lambda": lam,
                             "changed_texels": int(len(touched))}


def with_seams(prt, stitch: bool, lam: float = 0.1):
    """The texel bake with metadata["seams"] (discontinuity before, and after when stitched) and, when `stitch`,
    its transfer and bounce parts stitched."""
    from dataclasses import replace

    if not stitch:
        prt.metadata["seams"] = {"discontinuity": seam_discontinuity(prt), "stitched": False}
        return prt
    transfer, parts, rep = stitch_seams(prt, lam)
    meta = dict(prt.metadata, seams={"discontinuity": rep["before"], "stitched": True,
                                     "discontinuity_after": rep["after"], "lambda": lam,
                                     "seam_points": rep["seam_points"], "changed_texels": rep["changed_texels"]})
    return replace(prt, transfer=transfer, bounces=parts, metadata=meta)
