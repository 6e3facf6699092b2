"""`PRV`: a parameterised radiance volume, the multi-level quadratic B-spline of transfer matrices.

The talk's "Parameterized Radiance Volumes": irradiance volumes extended to dynamic light. The volume stores
transfer T(x) (n_out^2 x n_in^2 per channel), so a new sky relights it at once (no re-fit):

    T(x) = sum_l sum_i c_{l,i} B_{l,i}(x)                   levels l, coarse to fine (prtkit.volume.prv.bspline)
    L_in(x) = T(x) l,    dL_in/dx = (dT/dx) l               the gradient is analytic (the splines are C1)

Options (prtkit.volume.prv.fit): finer levels stored sparsely (only control points whose support holds a
large residual), finer levels holding luminance only (added to every channel: chroma stays coarse), a single
horizontal slice y = H with its explicit derivative out of the slice,

    T(x, y, z) = V(x, z) + (y - H) S(x, z)                  y clamped to the slab the slice was fitted on,

and CPCA of the control points' matrices (prtkit.compress), x_i ~= m_k + sum_j w_ij b_kj.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ...errors import PrtkitError
from ..samples import radiance_probes
from ..volume import irradiance_from_incident
from .bspline import BSplineGrid, evaluate, evaluate_gradient

__all__ = ["PRV", "PRVLevel", "PCACode", "LUMA"]

#: Rec. 709 luminance weights: what a luminance-only level fits (the weighted mean of the channels' residuals).
LUMA = np.array([0.2126, 0.7152, 0.0722])


@dataclass
class PCACode:
    """CPCA code of a level's control-point vectors (prtkit.compress.cpca; Sloan et al. 2003).

    Attributes
    ----------
    labels : (m,) uint16, cluster of each control point
    weights : (m, N) float32 or float16
    means : (K, D) float32 or float16
    basis : (K, N, D) float32 or float16, orthonormal rows
    """

    labels: np.ndarray
    weights: np.ndarray
    means: np.ndarray
    basis: np.ndarray

    def decode(self) -> np.ndarray:
        """(m, D) float32 vectors m_k + w b_k."""
        lab = self.labels.astype(np.int64)
        m, w, b = (np.asarray(a, np.float32) for a in (self.means, self.weights, self.basis))
        return (m[lab] + np.einsum("mn,mnd->md", w, b[lab])).astype(np.float32)

    @property
    def nbytes(self) -> int:
        return self.labels.nbytes + self.weights.nbytes + self.means.nbytes + self.basis.nbytes


@dataclass
class PRVLevel:
    """One level: a B-spline grid and its control points' transfer matrices (flattened).

    Attributes
    ----------
    grid : BSplineGrid
    coeffs : (m, D) float32 or float16
        Row i: control point `active[i]` (or i when dense). D = c n_out^2 n_in^2, or n_out^2 n_in^2 if `luma`.
    active : (m,) int64 or None
        Sorted control-point indices of a sparse level.
    luma : bool
        The rows hold a luminance-only correction added to every channel.
    slope : (m, D) float32 or None
        The slice's derivative out of the slice (S above), same rows as `coeffs`.
    pca : PCACode or None
        When set, `coeffs` (and `slope`, concatenated after it) are its decoding and are not stored.
    """

    grid: BSplineGrid
    coeffs: np.ndarray
    active: np.ndarray | None = None
    luma: bool = False
    slope: np.ndarray | None = None
    pca: PCACode | None = None

    @property
    def nbytes(self) -> int:
        """Bytes this level stores (coefficients or their PCA code, sparse indices as int32)."""
        n = self.pca.nbytes if self.pca is not None else self.coeffs.nbytes + (
            0 if self.slope is None else self.slope.nbytes)
        return n + (0 if self.active is None else 4 * len(self.active))

    @property
    def rows(self) -> int:
        return len(self.coeffs)


@dataclass
class PRV:
    """A parameterised radiance volume (module docstring).

    Attributes
    ----------
    order_in, order_out : int
    channels : int, 1 or 3
    bounds : (2, 3) float64, the box queries are clamped to
    levels : list of PRVLevel, coarse first
    slice_y : float or None, the slice height (then every level's y axis is flat)
    slab : float, half-thickness of the slab a slice was fitted on (queries clamp y to it)
    metadata : dict
    """

    order_in: int
    order_out: int
    channels: int
    bounds: np.ndarray
    levels: list
    slice_y: float | None = None
    slab: float = 0.0
    metadata: dict = field(default_factory=dict)

    #: The analytic gradient's directions (x, y, z), for render/dynamic.py's Taylor term.
    gradient_dirs = np.eye(3)

    @property
    def matrix_size(self) -> int:
        return self.order_out ** 2 * self.order_in ** 2

    @property
    def nbytes(self) -> int:
        """Bytes of the stored representation (all levels)."""
        return int(sum(lv.nbytes for lv in self.levels))

    def clamp(self, points) -> np.ndarray:
        """(q, 3) float64 points clamped onto the volume's box (and a slice's slab)."""
        p = np.asarray(points, np.float64).reshape(-1, 3)
        if not np.all(np.isfinite(p)):
            raise PrtkitError("volume query points contain NaN or infinite values")
        p = np.clip(p, self.bounds[0], self.bounds[1])
        if self.slice_y is not None:
            p[:, 1] = np.clip(p[:, 1], self.slice_y - self.slab, self.slice_y + self.slab)
        return p

    def _flat(self, points, grad: bool):
        """Flattened transfer (q, c * S) and its gradient (q, 3, c * S) float64 at clamped points."""
        p = self.clamp(points)
        S = self.matrix_size
        c = self.channels
        val = np.zeros((len(p), c, S))
        gr = np.zeros((len(p), 3, c, S)) if grad else None
        dy = None if self.slice_y is None else (p[:, 1] - self.slice_y)
        for lv in self.levels:
            k = 1 if lv.luma else c
            parts = [(lv.coeffs, None)] + ([] if lv.slope is None else [(lv.slope, dy)])
            for coeffs, factor in parts:
                if grad:
                    f, g = evaluate_gradient(lv.grid, coeffs, p, lv.active)
                else:
                    f, g = evaluate(lv.grid, coeffs, p, lv.active), None
                f = f.reshape(len(p), k, S)
                if factor is None:
                    val += f
                    if grad:
                        gr += g.reshape(len(p), 3, k, S)
                else:                                   # the slice's out-of-slice term (y - H) S(x, z)
                    val += factor[:, None, None] * f
                    if grad:
                        gr += factor[:, None, None, None] * g.reshape(len(p), 3, k, S)
                        gr[:, 1] += f
        return val, gr

    def transfer_at(self, points, **_) -> np.ndarray:
        """(q, c, n_out**2, n_in**2) float64 transfer at `points` (clamped onto the volume)."""
        v, _ = self._flat(points, False)
        return v.reshape(len(v), self.channels, self.order_out ** 2, self.order_in ** 2)

    def transfer_and_gradient_at(self, points):
        """Transfer (q, c, n_out**2, n_in**2) and its analytic gradient (q, 3, c, n_out**2, n_in**2) float64."""
        v, g = self._flat(points, True)
        shp = (self.channels, self.order_out ** 2, self.order_in ** 2)
        return v.reshape((len(v),) + shp), g.reshape((len(v), 3) + shp)

    def gradient_at(self, points, **_) -> np.ndarray:
        """(q, 3, c, n_out**2, n_in**2) float64 d T / dx, dy, dz at `points` (along `gradient_dirs`)."""
        return self.transfer_and_gradient_at(points)[1]

    def radiance_at(self, points, light, **_) -> np.ndarray:
        """(q, n_out**2, 3) float64 incident radiance SH at `points` under the distant light (n_in**2, 3)."""
        return radiance_probes(self.transfer_at(points), light)

    def irradiance_at(self, points, normals, light, **_) -> np.ndarray:
        """(q, 3) float64 irradiance at `points` facing `normals` under `light`."""
        return irradiance_from_incident(self.radiance_at(points, light), normals)

    def relight(self, light) -> "PRV":
        """The volume lit by one sky: a PRV of incident radiance (n_in = 1, the sky folded in).

        Every level's control points are lit once (through the clusters when PCA-coded: K (N + 1) matrix-
        vector products and N multiply-adds per control point, instead of a full product each), so a query
        costs n_out^2 x 3 per control point instead of n_out^2 x n_in^2 x c. A changed sky is one more call.

        Returns
        -------
        PRV with order_in 1, channels 3: `transfer_at(p)[:, ch, :, 0]` is the radiance SH of channel ch.
        """
        l = np.asarray(light, np.float64)
        ni2, no2 = self.order_in ** 2, self.order_out ** 2
        if l.shape != (ni2, 3):
            raise PrtkitError(f"light must be ({ni2}, 3) SH coefficients, got shape {l.shape}")
        out = []
        for lv in self.levels:
            k = 1 if lv.luma else self.channels

            def lit(x):                                          # (m, k * no2 * ni2) -> (m, 3 * no2)
                t = np.asarray(x, np.float64).reshape(len(x), k, no2, ni2)
                if k == 1:
                    r = np.einsum("moi,ic->mco", t[:, 0], l)
                else:
                    r = np.einsum("mcoi,ic->mco", t, l)
                return r.reshape(len(x), 3 * no2).astype(np.float32)

            if lv.pca is not None:
                code = lv.pca
                D = code.means.shape[1]
                half = D // (2 if lv.slope is not None else 1)
                parts = []
                for sl in (slice(0, half), slice(half, D)) if lv.slope is not None else (slice(0, D),):
                    pm = lit(code.means[:, sl])
                    pb = lit(np.asarray(code.basis[:, :, sl], np.float32).reshape(-1, half))
                    pb = pb.reshape(code.basis.shape[0], code.basis.shape[1], -1)
                    lab = code.labels.astype(np.int64)
                    parts.append(pm[lab] + np.einsum("mn,mnd->md", np.asarray(code.weights, np.float32), pb[lab]))
                coeffs = parts[0].astype(np.float32)
                slope = parts[1].astype(np.float32) if len(parts) > 1 else None
            else:
                coeffs = lit(lv.coeffs)
                slope = None if lv.slope is None else lit(lv.slope)
            out.append(PRVLevel(lv.grid, coeffs, lv.active, False, slope))
        return PRV(1, self.order_out, 3, self.bounds, out, self.slice_y, self.slab,
                   {**self.metadata, "relit": True})
