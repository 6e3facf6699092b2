"""`Volume`: volume samples on a layout (grid or tetrahedra), queried anywhere in space.

A query clamps the point onto the layout's box, takes the layout's interpolation probes and weights, multiplies
the weights by the probes' validity (probes inside geometry get 0) and, if asked, their Chebyshev visibility
(prtkit.volume.leaks), and blends the probes' transfer matrices, with their gradients when stored
(prtkit.volume.interpolate).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import PrtkitError
from ..sh import eval_sh, lambertian_band_factors
from ..sh.basis import band_of
from .interpolate import blend, blend_with_gradients, normalise_weights
from .leaks import visibility_weights
from .samples import VolumeSamples, radiance_probes

__all__ = ["Volume", "irradiance_from_incident"]


def irradiance_from_incident(radiance_sh: np.ndarray, normals) -> np.ndarray:
    """(q, 3) float64 irradiance E(n) = sum_lm A_l L_lm Y_lm(n) from incident radiance SH (q, n2, 3)
    (Ramamoorthi and Hanrahan 2001, eq. 7; exact for band-limited radiance).

    Examples
    --------
    >>> L = np.zeros((1, 4, 3)); L[0, 0] = 2 * np.sqrt(np.pi)      # radiance 1 from every direction
    >>> irradiance_from_incident(L, [[0, 1, 0]]).round(6).tolist()   # E = pi
    [[3.141593, 3.141593, 3.141593]]
    """
    order = int(round(np.sqrt(radiance_sh.shape[1])))
    a = lambertian_band_factors(order)[band_of(order)]
    y = eval_sh(np.asarray(normals, np.float64).reshape(-1, 3), order)
    return np.einsum("qi,qic->qc", y * a, radiance_sh)


@dataclass
class Volume:
    """Volume samples and the layout that joins them.

    Attributes
    ----------
    samples : VolumeSamples
    layout : ProbeGrid or TetLayout (`corners(points)` gives probe indices and weights)
    metadata : dict
    """

    samples: VolumeSamples
    layout: object
    metadata: dict = field(default_factory=dict)

    @property
    def bounds(self) -> np.ndarray:
        """(2, 3) float64: the box queries are clamped to."""
        lay = self.layout
        return lay.bounds if hasattr(lay, "bounds") else lay.box

    def weights(self, points, visibility: bool = True):
        """Clamped points (q, 3), probe indices (q, k) and final weights (q, k) at `points`."""
        p = np.asarray(points, np.float64).reshape(-1, 3)
        if not np.all(np.isfinite(p)):
            raise PrtkitError("volume query points contain NaN or infinite values")
        b = self.bounds
        p = np.clip(p, b[0], b[1])
        idx, w = self.layout.corners(p)
        s = self.samples
        extra = s.valid[idx].astype(np.float64)
        if visibility:
            extra *= visibility_weights(p, idx, s.positions, s.depth)
        return p, idx, normalise_weights(w, extra)

    def transfer_at(self, points, visibility: bool = True, gradients: bool = True, guard: bool = False) -> np.ndarray:
        """(q, c, n_out**2, n_in**2) float64 transfer interpolated at `points` (clamped onto the volume).

        gradients: use the stored SH gradients (Hermite-like blend) when there are any.
        guard: fall back towards trilinear where the gradients disagree (prtkit.volume.interpolate).
        """
        p, idx, w = self.weights(points, visibility)
        s = self.samples
        if gradients and s.gradients is not None:
            return blend_with_gradients(s.transfer, s.gradients, s.gradient_dirs, s.positions, p, idx, w,
                                        guard=guard)
        return blend(s.transfer, idx, w)

    def gradient_at(self, points, visibility: bool = True) -> np.ndarray | None:
        """(q, g, c, n_out**2, n_in**2) float64 probe gradients blended with the interpolation weights at
        `points` (along `samples.gradient_dirs`), or None when the volume stores none."""
        s = self.samples
        if s.gradients is None:
            return None
        _, idx, w = self.weights(points, visibility)
        return blend(s.gradients, idx, w)

    def radiance_at(self, points, light, **kw) -> np.ndarray:
        """(q, n_out**2, 3) float64 incident radiance SH at `points` under the distant light (n_in**2, 3)."""
        return radiance_probes(self.transfer_at(points, **kw), light)

    def irradiance_at(self, points, normals, light, **kw) -> np.ndarray:
        """(q, 3) float64 irradiance at `points` facing `normals` under `light`."""
        return irradiance_from_incident(self.radiance_at(points, light, **kw), normals)
