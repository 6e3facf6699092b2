"""Turning transfer vectors projected in each sample's local frame into world-frame SH coefficients.

With the shared pattern, the projection of a chunk is one GEMM in the local frame,
T_local = V (m, R) @ Y(s_j) (R, n) / R; a local function f(s) becomes g(d) = f(F_p^T d) in the world, i.e. its
coefficients are rotated by F_p (docs/conventions.md: rotating by R gives g(d) = f(R^T d)).

The rotation is `prtkit.sh.rotation.rotate_sh_batch` (ZYZ factorisation, no per-sample matrix). An
independent exact route, used by the tests to check it, is quadrature: g_i = sum_k w_k Y_i(d_k) f(F_p^T d_k)
with a rule exact to degree 2(order-1) (both factors are band-limited to order-1), at K ~ order^2 SH
evaluations per sample.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..errors import PrtkitError
from ..sh import eval_sh, sphere_quadrature
from ..sh.rotation import rotate_sh_batch

__all__ = ["rotate_local_to_world", "ROTATION_METHODS"]

ROTATION_METHODS = ("zyz", "quadrature")


@lru_cache(maxsize=16)
def _quadrature(order: int) -> tuple[np.ndarray, np.ndarray]:
    """Nodes (K, 3) and w_k Y(d_k) (K, n) of a rule exact to degree 2(order-1) (a pure function, cached)."""
    d, w = sphere_quadrature(max(2 * (order - 1), 1))
    return d, w[:, None] * eval_sh(d, order)


def rotate_local_to_world(coeffs: np.ndarray, frames: np.ndarray, order: int, method: str = "zyz") -> np.ndarray:
    """Rotate per-sample SH vectors from their local frames into the world frame.

    Parameters
    ----------
    coeffs : (m, n) or (m, c, n) float array, n = order**2
        Coefficients in each sample's local frame (z = normal).
    frames : (m, 3, 3) float64
        F_p, columns (tangent, bitangent, normal): local s -> world F_p s.
    order : int
    method : {"zyz", "quadrature"}
        `rotate_sh_batch` (fast), or the quadrature projection (slow, independent).

    Returns
    -------
    ndarray of coeffs' shape, float64

    Examples
    --------
    >>> from prtkit.sh import eval_sh
    >>> F = np.array([[[1.0, 0, 0], [0, 0, 1], [0, -1, 0]]])      # local z -> world +Y
    >>> c = eval_sh(np.array([[0.0, 0, 1]]), 3)                   # a delta-ish lobe about local z
    >>> np.allclose(rotate_local_to_world(c, F, 3), eval_sh(np.array([[0.0, 1, 0]]), 3))
    True
    """
    c = np.asarray(coeffs, dtype=np.float64)
    squeeze = c.ndim == 2
    if squeeze:
        c = c[:, None, :]
    m, ch, n = c.shape
    if method not in ROTATION_METHODS:
        raise PrtkitError(f"method must be one of {ROTATION_METHODS}, got {method!r}")
    if method == "zyz":
        # ZYZ factorisation, no per-sample matrix. Called from the ray-casting worker threads, so it is fed in
        # batches small enough (<= 16384 values) that the SH kernels stay on the calling thread instead of
        # launching numba's parallel pool from two threads at once.
        step = max(1, 16384 // (ch * n))
        out = np.empty((m, ch, n))
        for a in range(0, m, step):
            out[a:a + step] = rotate_sh_batch(c[a:a + step], frames[a:a + step])
        return out[:, 0] if squeeze else out
    dirs, wy = _quadrature(order)
    local = np.einsum("pji,kj->pki", frames, dirs)  # F_p^T d_k, (m, K, 3)
    y = eval_sh(local.reshape(-1, 3), order).reshape(m, -1, n)  # (m, K, n)
    f = np.einsum("pkn,pcn->pck", y, c)  # f(F^T d_k)
    out = f @ wy  # (m, c, n)
    return out[:, 0] if squeeze else out
