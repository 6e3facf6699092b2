"""The CPU side of the CPCA PRT shader, and the whole per-vertex sum for checking exports (docs/shaders.md).

    const[k, 0] = M_k . L,   const[k, 1 + j] = B_kj . L     per RGB channel, once per light change
    L_o(p)      = const[k_p, 0] + sum_j w_pj const[k_p, 1 + j]       per vertex (the shaders in shaders/)

Monochrome transfer (c == 1) is applied to each light channel.

The glossy shader of matrix bakes (prt_glossy.vert.glsl / .hlsl; prtkit.export.gltf_glossy) has the same split:
`matrix_constants` per light change, `shade_glossy_vertices` the per-vertex sums toward the eye.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["SHADER_DIR", "cluster_constants", "shade_vertices", "matrix_constants", "shade_glossy_vertices"]

#: GLSL (WebGL2) and HLSL versions of the per-vertex shader.
SHADER_DIR = Path(__file__).resolve().parent / "shaders"


def cluster_constants(table, light) -> np.ndarray:
    """(K, 1 + N, 3) float64 constants from the table (K, 1 + N, c, order**2) and light (order**2, 3).

    Examples
    --------
    >>> t = np.zeros((1, 1, 1, 1)); t[0, 0, 0, 0] = 2.0
    >>> cluster_constants(t, [[1.0, 2.0, 3.0]]).tolist()
    [[[2.0, 4.0, 6.0]]]
    """
    table = np.asarray(table, dtype=np.float64)
    c, n2 = table.shape[2], table.shape[3]
    L = np.asarray(light, dtype=np.float64)[:n2]
    if c == 1:
        table = np.repeat(table, 3, axis=2)
    return np.einsum("kjci,ic->kjc", table, L)


def shade_vertices(cluster_ids, weights, table, light) -> np.ndarray:
    """(n, 3) float64 exit radiance per vertex from the shader inputs (weights already decoded, (n, N))."""
    const = cluster_constants(table, light)
    k = np.asarray(cluster_ids).astype(np.int64)
    w = np.asarray(weights, dtype=np.float64)
    N = const.shape[1] - 1
    return const[k, 0] + np.einsum("pj,pjc->pc", w[:, :N], const[k, 1:])


def matrix_constants(table, light) -> np.ndarray:
    """(K, 1 + N, n_out**2, 3) float64 constants (A_kj l)_o of the glossy shader from the table
    (K, 1 + N, c, n_out**2, n_in**2) and light (n_in**2, 3); monochrome matrices apply to each light channel.

    Examples
    --------
    >>> t = np.zeros((1, 1, 1, 1, 1)); t[..., 0, 0] = 2.0
    >>> matrix_constants(t, [[1.0, 2.0, 3.0]]).tolist()
    [[[[2.0, 4.0, 6.0]]]]
    """
    table = np.asarray(table, dtype=np.float64)
    L = np.asarray(light, dtype=np.float64)[:table.shape[4]]
    if table.shape[2] == 1:
        return np.einsum("kjoi,ic->kjoc", table[:, :, 0], L)
    return np.einsum("kjcoi,ic->kjoc", table, L)


def shade_glossy_vertices(positions, normals, albedo, cluster_ids, lobe_ids, weights, table, light, eye,
                          diffuse_zh, lobes) -> np.ndarray:
    """(n, 3) float64 exit radiance toward `eye` from the glossy shader's inputs (prt_glossy.vert.glsl's sums:
    L_in = const[k, 0] + sum_j w_j const[k, 1 + j]; albedo diffuse_zh[l] Y(n) . L_in + F lobe zh[l] Y(R) . L_in).

    Parameters
    ----------
    positions, normals, albedo : (n, 3)
    cluster_ids, lobe_ids : (n,)
    weights : (n, >= N) decoded weights
    table : (K, 1 + N, c, n_out**2, n_in**2)
    light : (n_in**2, 3)
    eye : (3,)
    diffuse_zh : (n_out,)
    lobes : list of dict with zh (n_out,) and fresnelF0 (the glTF extension's `lobes`)
    """
    from ..sh import eval_sh

    const = matrix_constants(table, light)
    N, n_out = const.shape[1] - 1, int(round(np.sqrt(const.shape[2])))
    k = np.asarray(cluster_ids).astype(np.int64)
    lin = const[k, 0] + np.einsum("pj,pjoc->poc", np.asarray(weights, np.float64)[:, :N], const[k, 1:])
    n = np.asarray(normals, np.float64)
    n = n / np.linalg.norm(n, axis=1, keepdims=True)
    v = np.asarray(eye, np.float64) - np.asarray(positions, np.float64)
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    nv = np.sum(n * v, axis=1)
    R = 2.0 * nv[:, None] * n - v
    band = np.repeat(np.arange(n_out), 2 * np.arange(n_out) + 1)
    b = np.asarray(lobe_ids).astype(np.int64)
    lobe_zh = np.array([lb["zh"] for lb in lobes], np.float64)[b][:, band]            # (n, n_out^2)
    f0 = np.array([lb["fresnelF0"] for lb in lobes], np.float64)[b]
    d = np.einsum("po,poc->pc", np.asarray(diffuse_zh, np.float64)[band] * eval_sh(n, n_out), lin)
    s = np.einsum("po,poc->pc", lobe_zh * eval_sh(R, n_out), lin)
    F = np.where(f0 > 0, (f0 + (1 - f0) * (1 - np.clip(nv, 0, 1)) ** 5) / np.where(f0 > 0, f0, 1), 1.0)
    return np.asarray(albedo, np.float64) * d + F[:, None] * s
