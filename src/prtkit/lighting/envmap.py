"""Equirectangular (latitude-longitude) maps: pixel directions, exact pixel solid angles, lookups.

Convention (docs/conventions.md; the three.js mapping), for a W x H image with row 0 at the top:

    u = (c + 0.5) / W,  v = (r + 0.5) / H,  phi = 2 pi (u - 0.5),  e = pi (0.5 - v)
    d = (cos e cos phi, sin e, cos e sin phi)                      (+Y up, right-handed)

The centre column looks along +X, u = 0.75 along +Z; the top row is the zenith. A pixel spans
[e_bottom, e_top] x [phi0, phi0 + 2 pi / W], so its solid angle is exactly

    dw = (2 pi / W) (sin e_top - sin e_bottom).
"""

from __future__ import annotations

import numpy as np

__all__ = ["equirect_directions", "equirect_row_solid_angles", "direction_to_equirect", "sample_equirect"]


def equirect_directions(width: int, height: int, rows: slice | None = None) -> np.ndarray:
    """Unit directions of the pixel centres of a W x H equirect map.

    Parameters
    ----------
    width, height : int
    rows : slice, optional
        Only these rows (for chunked processing).

    Returns
    -------
    (h, W, 3) float64, h = number of rows selected.

    Examples
    --------
    >>> d = equirect_directions(4, 2)
    >>> np.round(d[0, 1], 4).tolist()        # upper row, second column: phi = -pi/4, e = pi/4
    [0.5, 0.7071, -0.5]
    """
    r = np.arange(height, dtype=np.float64)
    if rows is not None:
        r = r[rows]
    e = np.pi * (0.5 - (r + 0.5) / height)
    phi = 2.0 * np.pi * ((np.arange(width) + 0.5) / width - 0.5)
    ce, se = np.cos(e)[:, None], np.sin(e)[:, None]
    out = np.empty((len(r), width, 3))
    out[..., 0] = ce * np.cos(phi)[None, :]
    out[..., 1] = se
    out[..., 2] = ce * np.sin(phi)[None, :]
    return out


def equirect_row_solid_angles(width: int, height: int) -> np.ndarray:
    """(H,) float64 solid angle of one pixel in each row: (2 pi / W)(sin e_top - sin e_bottom); sums to 4 pi."""
    edges = np.pi * (0.5 - np.arange(height + 1) / height)
    return (2.0 * np.pi / width) * (np.sin(edges[:-1]) - np.sin(edges[1:]))


def direction_to_equirect(directions, width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """Continuous pixel coordinates (column, row) of directions; pixel (c, r) has its centre at (c, r).

    Parameters
    ----------
    directions : (..., 3) float array of unit vectors

    Returns
    -------
    col, row : (...,) float64, col in [-0.5, W - 0.5), row in [-0.5, H - 0.5]
    """
    d = np.asarray(directions, dtype=np.float64)
    phi = np.arctan2(d[..., 2], d[..., 0])
    e = np.arcsin(np.clip(d[..., 1], -1.0, 1.0))
    col = (phi / (2.0 * np.pi) + 0.5) * width - 0.5
    row = (0.5 - e / np.pi) * height - 0.5
    return col, row


def sample_equirect(image: np.ndarray, directions) -> np.ndarray:
    """Bilinear lookup of an (H, W, 3) equirect image at directions (wraps in azimuth, clamps at the poles).

    Returns
    -------
    (..., 3) float32
    """
    h, w = image.shape[:2]
    col, row = direction_to_equirect(directions, w, h)
    c0 = np.floor(col)
    r0 = np.clip(np.floor(row), 0, h - 1)
    fc = (col - c0)[..., None]
    fr = np.clip(row - r0, 0.0, 1.0)[..., None]
    c0 = c0.astype(np.int64) % w
    c1 = (c0 + 1) % w
    r0 = r0.astype(np.int64)
    r1 = np.minimum(r0 + 1, h - 1)
    top = image[r0, c0] * (1 - fc) + image[r0, c1] * fc
    bot = image[r1, c0] * (1 - fc) + image[r1, c1] * fc
    return (top * (1 - fr) + bot * fr).astype(np.float32)
