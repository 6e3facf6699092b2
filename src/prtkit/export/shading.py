"""The CPU side of the CPCA PRT shader, and the whole per-vertex sum for checking exports (docs/shaders.md).

    const[k, 0] = M_k . L,   const[k, 1 + j] = B_kj . L     per RGB channel, once per light change
    L_o(p)      = const[k_p, 0] + sum_j w_pj const[k_p, 1 + j]       per vertex (the shaders in shaders/)

Monochrome transfer (c == 1) is applied to each light channel.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["SHADER_DIR", "cluster_constants", "shade_vertices"]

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
