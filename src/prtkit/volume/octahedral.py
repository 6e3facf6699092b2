"""Octahedral maps of the sphere (Engelhardt and Dachsbacher 2008; DDGI's probe textures).

A direction w maps to the square [-1, 1]^2 by projecting onto the octahedron |x| + |y| + |z| = 1 and unfolding
the lower half (here the pole is +Y, the world's up):  (u, v) = (w_x, w_z) / (|w_x| + |w_y| + |w_z|), folded
as (1 - |v|, 1 - |u|) sign(u, v) where w_y < 0.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["octahedral_encode", "octahedral_decode", "octahedral_directions"]


@njit(cache=True, nogil=True)
def octahedral_encode(x, y, z):
    """(u, v) in [-1, 1]^2 of the unit direction (x, y, z) (+Y is the centre of the map)."""
    s = abs(x) + abs(y) + abs(z)
    u = x / s
    v = z / s
    if y < 0.0:
        su = 1.0 if u >= 0.0 else -1.0
        sv = 1.0 if v >= 0.0 else -1.0
        u, v = (1.0 - abs(v)) * su, (1.0 - abs(u)) * sv
    return u, v


def octahedral_decode(u, v) -> np.ndarray:
    """(..., 3) unit directions of map coordinates u, v in [-1, 1] (inverse of `octahedral_encode`).

    Examples
    --------
    >>> d = octahedral_decode(np.array([0.3]), np.array([-0.9]))
    >>> u, v = octahedral_encode(*d[0])
    >>> round(u, 6), round(v, 6)
    (0.3, -0.9)
    """
    u = np.asarray(u, np.float64)
    v = np.asarray(v, np.float64)
    y = 1.0 - np.abs(u) - np.abs(v)
    t = np.maximum(-y, 0.0)
    x = u - np.where(u >= 0, t, -t)
    z = v - np.where(v >= 0, t, -t)
    d = np.stack([x, y, z], axis=-1)
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def octahedral_directions(resolution: int) -> np.ndarray:
    """(r, r, 3) float64: the direction of every texel centre of an r x r octahedral map (row = v, col = u)."""
    c = (np.arange(resolution) + 0.5) / resolution * 2.0 - 1.0
    u, v = np.meshgrid(c, c)
    return octahedral_decode(u, v)
