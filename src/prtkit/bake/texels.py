"""Texel samples of a UV layout, with a gutter (docs/baking.md, "Texel bakes").

Texel (c, r) of a W x H layout has its centre at u = (c + 0.5) / W, v = 1 - (r + 0.5) / H (row 0 at the top).
An *inner* texel has its centre inside a triangle in UV space; it is sampled at that point (barycentric
position, normal and albedo). A bilinear lookup at a point x inside a triangle reads the four texels whose
centres lie within Chebyshev distance 1 of x, so every texel whose centre is closer than sqrt(2) texels to some
triangle must hold a valid value: those that are not inner form the *gutter*. Like D3DX's TextureGutterHelper
they are filled by dilation; here the dilation is geometric: a gutter texel is baked at the closest point of its
nearest triangle, so it holds the true transfer just across the edge rather than a copy.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["rasterize_uv", "bilinear_lookup", "GUTTER_RADIUS"]

#: Texel-centre distance (in texels) to a triangle within which a texel belongs to the gutter.
GUTTER_RADIUS = 1.5


@njit(cache=True)
def _closest_on_segment(px, py, ax, ay, bx, by):
    ex, ey = bx - ax, by - ay
    l2 = ex * ex + ey * ey
    t = 0.0 if l2 == 0.0 else ((px - ax) * ex + (py - ay) * ey) / l2
    t = min(1.0, max(0.0, t))
    qx, qy = ax + t * ex, ay + t * ey
    return qx, qy, (px - qx) ** 2 + (py - qy) ** 2


@njit(cache=True)
def _raster_kernel(xy, faces, w, h, radius, best_d, best_f, best_b):
    for f in range(faces.shape[0]):
        ax, ay = xy[faces[f, 0], 0], xy[faces[f, 0], 1]
        bx, by = xy[faces[f, 1], 0], xy[faces[f, 1], 1]
        cx, cy = xy[faces[f, 2], 0], xy[faces[f, 2], 1]
        det = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
        if det == 0.0:
            continue  # zero UV area: no texel can be assigned to it
        x0 = int(np.floor(min(ax, bx, cx) - radius))
        x1 = int(np.ceil(max(ax, bx, cx) + radius))
        y0 = int(np.floor(min(ay, by, cy) - radius))
        y1 = int(np.ceil(max(ay, by, cy) + radius))
        for r in range(max(y0, 0), min(y1 + 1, h)):
            py = r + 0.5
            for c in range(max(x0, 0), min(x1 + 1, w)):
                px = c + 0.5
                l1 = ((px - ax) * (cy - ay) - (cx - ax) * (py - ay)) / det
                l2 = ((bx - ax) * (py - ay) - (px - ax) * (by - ay)) / det
                l0 = 1.0 - l1 - l2
                if l0 >= 0.0 and l1 >= 0.0 and l2 >= 0.0:
                    d2 = 0.0
                    qx, qy = px, py
                else:
                    qx, qy, d2 = _closest_on_segment(px, py, ax, ay, bx, by)
                    q2x, q2y, e2 = _closest_on_segment(px, py, bx, by, cx, cy)
                    if e2 < d2:
                        qx, qy, d2 = q2x, q2y, e2
                    q2x, q2y, e2 = _closest_on_segment(px, py, cx, cy, ax, ay)
                    if e2 < d2:
                        qx, qy, d2 = q2x, q2y, e2
                    if d2 >= radius * radius:
                        continue
                if d2 < best_d[r, c]:  # strict: the first triangle covering a texel keeps it
                    best_d[r, c] = d2
                    best_f[r, c] = f
                    m1 = ((qx - ax) * (cy - ay) - (cx - ax) * (qy - ay)) / det
                    m2 = ((bx - ax) * (qy - ay) - (qx - ax) * (by - ay)) / det
                    best_b[r, c, 0] = 1.0 - m1 - m2
                    best_b[r, c, 1] = m1
                    best_b[r, c, 2] = m2


def rasterize_uv(uvs: np.ndarray, faces: np.ndarray, resolution: tuple[int, int], radius: float = GUTTER_RADIUS):
    """Assign texels of a W x H layout to triangles.

    Parameters
    ----------
    uvs : (V, 2) float64
    faces : (F, 3) int
    resolution : (W, H)
    radius : float
        Gutter radius in texels.

    Returns
    -------
    coords : (n, 2) int32 (column, row), inner texels first, then gutter texels
    tri : (n,) int64 face of each texel
    bary : (n, 3) float64 barycentrics of the sample point (inside the face; for gutter texels the closest point)
    n_inner : int

    Examples
    --------
    >>> uv = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    >>> coords, tri, bary, n_inner = rasterize_uv(uv, np.array([[0, 1, 2]]), (4, 4))
    >>> n_inner, len(coords)   # 10 centres on or below the diagonal; 5 within 1.5 texels above it
    (10, 15)
    """
    w, h = int(resolution[0]), int(resolution[1])
    xy = np.stack([uvs[:, 0] * w, (1.0 - uvs[:, 1]) * h], axis=-1).astype(np.float64)
    best_d = np.full((h, w), np.inf, np.float32)  # 20 bytes per texel: 8192^2 needs 1.3 GB
    best_f = np.full((h, w), -1, np.int32)
    best_b = np.zeros((h, w, 3), np.float32)
    _raster_kernel(xy, np.ascontiguousarray(faces, np.int64), w, h, float(radius), best_d, best_f, best_b)
    inner = best_d == 0.0
    gutter = (best_f >= 0) & ~inner
    rows_i, cols_i = np.nonzero(inner)
    rows_g, cols_g = np.nonzero(gutter)
    rows = np.concatenate([rows_i, rows_g])
    cols = np.concatenate([cols_i, cols_g])
    coords = np.stack([cols, rows], axis=-1).astype(np.int32)
    return coords, best_f[rows, cols].astype(np.int64), best_b[rows, cols].astype(np.float64), int(len(rows_i))


def bilinear_lookup(uv: np.ndarray, resolution, index: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Bilinear lookup of a W x H texel layout at uv (k, 2): the sample index (k, 4) of the four texels read
    (from `index` (H, W), the sample each texel holds) and their weights (k, 4) float64.

    Texel (c, r) is centred at u = (c + 0.5) / W, v = 1 - (r + 0.5) / H; lookups clamp at the layout's border.

    Examples
    --------
    >>> idx, w = bilinear_lookup(np.array([[0.5, 0.5]]), (2, 2), np.arange(4).reshape(2, 2))
    >>> idx.tolist(), w.tolist()
    ([[0, 1, 2, 3]], [[0.25, 0.25, 0.25, 0.25]])
    """
    W, H = int(resolution[0]), int(resolution[1])
    x = np.clip(uv[:, 0] * W - 0.5, 0.0, W - 1.0)
    y = np.clip((1.0 - uv[:, 1]) * H - 0.5, 0.0, H - 1.0)
    x0 = np.minimum(np.floor(x).astype(np.int64), max(W - 2, 0))
    y0 = np.minimum(np.floor(y).astype(np.int64), max(H - 2, 0))
    fx, fy = x - x0, y - y0
    x1, y1 = np.minimum(x0 + 1, W - 1), np.minimum(y0 + 1, H - 1)
    idx = np.stack([index[y0, x0], index[y0, x1], index[y1, x0], index[y1, x1]], axis=1)
    w = np.stack([(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy], axis=1)
    return idx, w
