"""Albedo texture lookups: bilinear, repeating, in the glTF/OBJ UV convention (v = 1 at the top row)."""

from __future__ import annotations

import numpy as np

__all__ = ["sample_texture"]


def sample_texture(texture: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """Bilinear lookup of an (H, W, C) texture at uv (n, 2), wrapping (repeat) outside [0, 1).

    Texel (c, r) has its centre at u = (c + 0.5) / W, v = 1 - (r + 0.5) / H.

    Returns
    -------
    (n, C) float64

    Examples
    --------
    >>> tex = np.arange(4.0).reshape(2, 2, 1)        # rows: [0 1] top, [2 3] bottom
    >>> sample_texture(tex, np.array([[0.25, 0.75], [0.5, 0.5]])).ravel()
    array([0. , 1.5])
    """
    tex = np.asarray(texture, dtype=np.float64)
    h, w = tex.shape[:2]
    uv = np.asarray(uv, dtype=np.float64)
    x = uv[:, 0] * w - 0.5
    y = (1.0 - uv[:, 1]) * h - 0.5
    x0 = np.floor(x)
    y0 = np.floor(y)
    fx = (x - x0)[:, None]
    fy = (y - y0)[:, None]
    x0 = x0.astype(np.int64) % w
    y0 = y0.astype(np.int64) % h
    x1 = (x0 + 1) % w
    y1 = (y0 + 1) % h
    return ((1 - fy) * ((1 - fx) * tex[y0, x0] + fx * tex[y0, x1])
            + fy * ((1 - fx) * tex[y1, x0] + fx * tex[y1, x1]))
