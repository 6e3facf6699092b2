"""The regular probe grid: bounds and a spacing (or a probe budget), trilinear weights.

Probe (i, j, k) sits at origin + (i, j, k) * spacing, index (i * ny + j) * nz + k. A query point outside the
grid's box is clamped onto it (the nearest point of the box) before weighting: the volume holds no information
beyond its probes, and clamping is what engines' probe volumes do at their border (documented in docs/volume.md).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from ..errors import PrtkitError

__all__ = ["ProbeGrid", "probe_grid", "available_memory"]


def available_memory() -> int:
    """Bytes of physical memory (what a probe count is checked against)."""
    return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))


@dataclass(frozen=True)
class ProbeGrid:
    """A regular grid of probes.

    Attributes
    ----------
    origin : (3,) float64, the first probe
    spacing : (3,) float64
    shape : (3,) int, probes along x, y, z (each >= 1)
    """

    origin: tuple
    spacing: tuple
    shape: tuple

    @property
    def n(self) -> int:
        return int(np.prod(self.shape))

    @property
    def bounds(self) -> np.ndarray:
        """(2, 3) float64: the box spanned by the probes."""
        o = np.asarray(self.origin)
        return np.stack([o, o + (np.asarray(self.shape) - 1) * np.asarray(self.spacing)])

    def positions(self) -> np.ndarray:
        """(n, 3) float64 probe positions in index order.

        Examples
        --------
        >>> probe_grid([[0, 0, 0], [1, 2, 1]], spacing=1.0).positions()[:3].tolist()
        [[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]
        """
        axes = [self.origin[a] + np.arange(self.shape[a]) * self.spacing[a] for a in range(3)]
        return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)

    def corners(self, points) -> tuple[np.ndarray, np.ndarray]:
        """Trilinear interpolation: the 8 probes around each point and their weights.

        Parameters
        ----------
        points : (q, 3) float; clamped onto the grid's box first.

        Returns
        -------
        index : (q, 8) int64
        weight : (q, 8) float64, summing to 1

        Examples
        --------
        >>> g = probe_grid([[0, 0, 0], [1, 1, 1]], spacing=1.0)
        >>> i, w = g.corners([[0.25, 0.5, 1.0]])
        >>> float(w[0] @ g.positions()[i[0], 0])     # trilinear reproduces linear functions
        0.25
        """
        p = np.asarray(points, np.float64).reshape(-1, 3)
        idx = np.empty((len(p), 8), np.int64)
        w = np.empty((len(p), 8), np.float64)
        _trilinear(p, np.asarray(self.origin, np.float64), np.asarray(self.spacing, np.float64),
                   np.asarray(self.shape, np.int64), idx, w)
        return idx, w


@njit(cache=True, nogil=True, parallel=True)
def _trilinear(p, origin, spacing, shape, idx, w):
    for q in prange(p.shape[0]):
        base = np.empty(3, np.int64)
        frac = np.empty(3)
        for a in range(3):
            t = (p[q, a] - origin[a]) / spacing[a]
            hi = shape[a] - 1
            t = min(max(t, 0.0), float(hi))  # clamp onto the box
            i = min(int(t), max(hi - 1, 0))
            base[a] = i
            frac[a] = t - i if hi > 0 else 0.0
        c = 0
        for dx in range(2):
            for dy in range(2):
                for dz in range(2):
                    ix = min(base[0] + dx, shape[0] - 1)
                    iy = min(base[1] + dy, shape[1] - 1)
                    iz = min(base[2] + dz, shape[2] - 1)
                    idx[q, c] = (ix * shape[1] + iy) * shape[2] + iz
                    w[q, c] = ((frac[0] if dx else 1.0 - frac[0]) * (frac[1] if dy else 1.0 - frac[1])
                               * (frac[2] if dz else 1.0 - frac[2]))
                    c += 1


def probe_grid(bounds, spacing=None, probes: int | None = None, bytes_per_probe: int = 0,
               memory: int | None = None) -> ProbeGrid:
    """A grid covering `bounds` with the given spacing, or with about `probes` probes (cubic cells).

    Parameters
    ----------
    bounds : (2, 3) float, min and max corners
    spacing : float or (3,) float, optional
    probes : int, optional (exactly one of spacing and probes)
    bytes_per_probe : int
        What one probe costs in the bake (transfer matrix and work arrays); with `memory`, a grid that does not
        fit is an error naming the probe count.
    memory : int, optional
        Bytes available (default: half the physical memory).

    Returns
    -------
    ProbeGrid, its box centred on the bounds (the last probe may lie up to half a spacing beyond them).

    Examples
    --------
    >>> probe_grid([[0, 0, 0], [4, 2, 1]], spacing=1.0).shape
    (5, 3, 2)
    >>> probe_grid([[0, 0, 0], [4, 2, 1]], probes=100).n <= 100
    True
    """
    b = np.asarray(bounds, np.float64)
    if b.shape != (2, 3) or not np.all(np.isfinite(b)) or np.any(b[1] < b[0]):
        raise PrtkitError(f"bounds must be two corners min <= max, got {np.asarray(bounds).tolist()}")
    ext = b[1] - b[0]
    if (spacing is None) == (probes is None):
        raise PrtkitError("give exactly one of spacing and probes")
    if probes is not None:
        if int(probes) < 1:
            raise PrtkitError(f"probes must be >= 1, got {probes}")
        vol_ext = np.maximum(ext, 1e-9 * max(ext.max(), 1e-9))
        h = float(np.cbrt(np.prod(vol_ext) / int(probes)))
        while np.prod(np.floor(ext / h) + 1) > int(probes):  # floor keeps the count within the budget
            h *= 1.02
        sp = np.full(3, h)
    else:
        sp = np.broadcast_to(np.asarray(spacing, np.float64), (3,)).copy()
        if not np.all(np.isfinite(sp)) or np.any(sp <= 0):
            raise PrtkitError(f"spacing must be > 0, got {spacing}")
    shape = np.floor(ext / sp + 1e-9).astype(np.int64) + 1
    count = int(np.prod(shape.astype(np.float64)))
    mem = available_memory() // 2 if memory is None else int(memory)
    if bytes_per_probe and count * float(bytes_per_probe) > mem:
        raise PrtkitError(f"spacing {sp.min():g} gives {count:,} probes ({shape[0]} x {shape[1]} x {shape[2]}), "
                          f"{count * bytes_per_probe / 2**30:.1f} GiB; at most {mem // bytes_per_probe:,} fit in "
                          f"memory (use a larger --spacing or --probes N)")
    centre = 0.5 * (b[0] + b[1])
    origin = centre - 0.5 * (shape - 1) * sp
    return ProbeGrid(tuple(origin.tolist()), tuple(sp.tolist()), tuple(int(s) for s in shape))
