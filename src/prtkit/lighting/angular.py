"""Debevec angular maps (light-probe format): pixel directions, pixel solid angles, lookups.

For an N x N map, pixel (row i, column j) has its centre at (Ramamoorthi-Hanrahan, prefilter.c)

    u = (j + 0.5 - N/2) / (N/2)  (right),  v = (N/2 - i - 0.5) / (N/2)  (up),  r = sqrt(u^2 + v^2) <= 1,
    theta = pi r,  phi = atan2(v, u),  d_RH = (sin theta cos phi, sin theta sin phi, cos theta),
    dw = (2 pi / N)^2 sin(theta) / theta        (du dv = (2/N)^2 and dw = pi^2 sin(theta)/theta du dv).

The map's centre is the "forward" direction, the rim the direction behind. d_RH is the frame R&H's table is
in, a left-handed one (x right, y up, z forward); prtkit's right-handed world reads it with x mirrored,
world = (-x, y, z), the same reading as D3D cube maps (cubemap.py). So the centre looks along +Z, the image's
right side is world -X and its top +Y. Pixels outside the disc (r > 1) carry no light.
"""

from __future__ import annotations

import numpy as np

__all__ = ["angular_directions", "direction_to_angular", "sample_angular"]


def angular_directions(size: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Pixel-centre directions, solid angles and the disc mask of an N x N angular map.

    Returns
    -------
    directions : (N, N, 3) float64 unit world vectors (arbitrary, but unit, outside the disc)
    solid_angles : (N, N) float64, 0 outside the disc
    inside : (N, N) bool, r <= 1

    Examples
    --------
    >>> d, w, m = angular_directions(2)
    >>> bool(m.all()), round(float(w.sum()), 3)
    (True, 14.141)
    """
    half = size / 2.0
    k = np.arange(size) + 0.5
    u = (k[None, :] - half) / half
    v = (half - k[:, None]) / half
    u, v = np.broadcast_arrays(u, v)
    r = np.hypot(u, v)
    theta = np.pi * r
    phi = np.arctan2(v, u)
    st = np.sin(theta)
    d = np.stack([-(st * np.cos(phi)), st * np.sin(phi), np.cos(theta)], axis=-1)  # x mirrored into the world
    inside = r <= 1.0
    sinc = np.where(theta > 0, st / np.where(theta > 0, theta, 1.0), 1.0)
    w = np.where(inside, (2.0 * np.pi / size) ** 2 * sinc, 0.0)
    return d, w, inside


def direction_to_angular(directions, size: int) -> tuple[np.ndarray, np.ndarray]:
    """Continuous pixel coordinates (column, row) of world directions in an N x N angular map."""
    d = np.asarray(directions, dtype=np.float64)
    x, y, z = -d[..., 0], d[..., 1], d[..., 2]  # world -> R&H frame
    theta = np.arccos(np.clip(z, -1.0, 1.0))
    phi = np.arctan2(y, x)
    r = theta / np.pi
    half = size / 2.0
    col = r * np.cos(phi) * half + half - 0.5
    row = half - r * np.sin(phi) * half - 0.5
    return col, row


def sample_angular(image: np.ndarray, directions) -> np.ndarray:
    """Nearest-pixel lookup of an (N, N, 3) angular map at world directions; returns (..., 3) float32."""
    n = image.shape[0]
    col, row = direction_to_angular(directions, n)
    c = np.clip(np.round(col).astype(np.int64), 0, n - 1)
    r = np.clip(np.round(row).astype(np.int64), 0, n - 1)
    return image[r, c].astype(np.float32)
