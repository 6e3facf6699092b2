"""Wrinkles, the talk's two-parameter model: phase (the position across a canonical wrinkle) and amplitude (its
depth), a 32x32 texture of LDPRT lobes over (phase, amplitude) fitted to simulations with the baker
("Parameterized Models", "Wrinkle Model", "Fit").

Canonical wrinkle
-----------------
A furrow, periodic in the phase phi in [0, 1) with wavelength 1 (scene units), depth A at phi = 1/2:

    h(phi) = -A sin^4(pi phi)                                                                              (1)

flat crests (h = h' = h'' = 0 at phi = 0) and a valley 0.36 wide at half depth; the steepest slope is
|h'(1/3)| = 4 pi A (sqrt(3)/2)^3 / 2 = 4.08 A, 51 degrees at the default largest amplitude A = 0.3.

Simulation
----------
A height-field patch y = h(x) over `periods` wavelengths across (x) and `length` along the wrinkle (z), the
middle period's columns at the sampled phases, is baked at those vertices (`prtkit.bake.bake_points`: shadowed,
interreflected, albedo applied, one channel) with the smooth normal of (1), once per amplitude: the talk's 64
amplitudes (A_i = A_max i / 63) times 255 phases (phi_j = j / 255). Transfer vectors are in the *wrinkle frame*:
x across the wrinkle (increasing phase), y the flat base's normal, z = x cross y along the wrinkle.

Texture
-------
R_a x R_p texels (32 x 32): phase texel centres at (k + 1/2) / R_p, wrapping; amplitude rows at A_max r /
(R_a - 1), clamped. A sample's parameters are the bilinear interpolation of the four texels about its
(phase, amplitude), W its (n, R_a R_p) weight matrix. Each texel holds

* the DC and linear terms (t_00, t_1-1, t_10, t_11), fitted by linear least squares: min ||W C - T_01||^2;
* three ZH lobes on what the linear terms leave, r = T - [W C, 0], each (theta, phi_a, z_0..z_3) with axis
  a = (sin theta cos phi_a, sin theta sin phi_a, cos theta) in the wrinkle frame (its pole along the wrinkle,
  where by symmetry no lobe points, so the angles stay regular): 18 numbers per texel, 18,432 for 32 x 32, all
  fitted at once by non-linear least squares,

      E(P) = sum_s || sum_k zh_to_sh(z_k(s), a_k(s)) - r_s ||^2 / sum_s ||T_s||^2 + lambda ||z||^2 / n_texels,
      [theta, phi_a, z](s) = (W P)_s                                                                      (2)

  by non-linear conjugate gradients (`prtkit.params.nlcg`) with the analytic gradient of a compiled kernel:
  dE/dz_kl = 2 s_l sum_m e_lm Y_lm(a_k), dE/da_k = 2 sum_lm e_lm s_l z_kl grad Y_lm(a_k) chained with
  da/dtheta and da/dphi_a, then scattered to the texels by W^T (e = model - r, s_l = sqrt(4 pi / (2l+1))).
  A smoothness term over neighbouring texels (phase neighbours wrapping),

      + mu sum_(i, j neighbours) ||P_i - P_j||^2 / n_texels                                               (3)

  keeps the texture from using what the samples cannot see: with two simulated amplitudes per texel row, a
  lobe's angles can wind between rows (theta, phi_a are interpolated linearly) and still pass through the
  samples, which made the error at held-out amplitudes 15x the grid's without it (docs/params.md); it also
  conditions the problem, so NLCG gets further in the same iterations.
  The start is a per-texel fit (`prtkit.ldprt.lobes.fit_lobes`) of the nearest simulated sample, its lobes
  permuted and flipped (a -> -a, z_l -> (-1)^l z_l) to match the previous texel's, so neighbours interpolate
  like lobes.

At render time a sample's phase and amplitude give its lobes by one bilinear lookup, and its frame [t, n, t x n]
(t the direction of increasing phase) turns them into the world (`WrinkleTexture.transfer`).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numba as nb
import numpy as np
import scipy.sparse as sp

from .._util import progress
from ..errors import PrtkitError
from ..sh.jit import legendre_tables, sh_grad_row, sh_row
from .nlcg import minimize_cg

__all__ = ["furrow_height", "furrow_slope", "WrinkleSettings", "wrinkle_patch", "simulate_wrinkles",
           "WrinkleTexture", "bilinear_weights", "lobe_axes", "lobe_objective", "fit_wrinkle_texture",
           "relative_rms", "grid_phases", "grid_amplitudes"]


def furrow_height(phase, amplitude) -> np.ndarray:
    """h(phi) = -A sin^4(pi phi), eq. (1), float64 (broadcast).

    Examples
    --------
    >>> float(furrow_height(0.5, 0.3)), float(furrow_height(0.0, 0.3))
    (-0.3, -0.0)
    """
    return -np.asarray(amplitude, np.float64) * np.sin(np.pi * np.asarray(phase, np.float64)) ** 4


def furrow_slope(phase, amplitude) -> np.ndarray:
    """dh/dphi = -4 pi A sin^3(pi phi) cos(pi phi), float64 (broadcast)."""
    s = np.pi * np.asarray(phase, np.float64)
    return -4.0 * np.pi * np.asarray(amplitude, np.float64) * np.sin(s) ** 3 * np.cos(s)


@dataclass(frozen=True)
class WrinkleSettings:
    """What `simulate_wrinkles` bakes and `fit_wrinkle_texture` fits (defaults: the talk's grid).

    Attributes
    ----------
    amplitudes, phases : int
        Simulated amplitudes (A_max i / (amplitudes - 1)) and phases (j / phases).
    amplitude_max : float
        Deepest furrow, in wavelengths (0 < A_max <= 1).
    texture : (int, int)
        Texels over (amplitude, phase).
    order : int
        SH order of the transfer and the lobes (2..6).
    rays, mode, bounces, albedo, seed : bake settings (`prtkit.bake.BakeSettings`).
    periods : int
        Wavelengths across the patch (odd, >= 3: the middle one is sampled, its neighbours shadow it).
    length : float
        Patch length along the wrinkle, in wavelengths.
    lam : float
        Ridge weight lambda of eq. (2).
    smooth : float
        Weight mu of the smoothness term, eq. (3).
    max_iter : int
        NLCG iterations.
    vertex_cache : bool
        Bounce light from a surface cache at the patch's vertices only (`BakeSettings.cache_spacing` inf).
    """

    amplitudes: int = 64
    phases: int = 255
    amplitude_max: float = 0.3
    texture: tuple = (32, 32)
    order: int = 4
    rays: int = 256
    mode: str = "interreflected"
    bounces: int = 2
    albedo: float = 0.8
    seed: int = 0
    periods: int = 5
    length: float = 10.0
    lam: float = 1e-5
    smooth: float = 1e-2
    max_iter: int = 600
    vertex_cache: bool = True

    def check(self) -> "WrinkleSettings":
        ra, rp = (int(x) for x in self.texture)
        if ra < 2 or rp < 2:
            raise PrtkitError(f"texture must be at least 2 x 2 texels, got {self.texture}")
        if int(self.amplitudes) < ra or int(self.phases) < rp:
            raise PrtkitError(f"a {ra} x {rp} texture needs at least {ra} amplitudes and {rp} phases simulated, "
                              f"got {self.amplitudes} and {self.phases}")
        if not 0 < float(self.amplitude_max) <= 1:
            raise PrtkitError(f"amplitude_max must be in (0, 1] wavelengths, got {self.amplitude_max}")
        if not 2 <= int(self.order) <= 6:
            raise PrtkitError(f"order must be 2..6, got {self.order}")
        if int(self.periods) < 3 or int(self.periods) % 2 == 0:
            raise PrtkitError(f"periods must be odd and >= 3, got {self.periods}")
        if not 0 < float(self.albedo) <= 1:
            raise PrtkitError(f"albedo must be in (0, 1], got {self.albedo}")
        return self


def grid_phases(n: int) -> np.ndarray:
    """(n,) simulated phases j / n."""
    return np.arange(int(n)) / int(n)


def grid_amplitudes(n: int, amplitude_max: float) -> np.ndarray:
    """(n,) simulated amplitudes A_max i / (n - 1)."""
    return float(amplitude_max) * np.arange(int(n)) / (int(n) - 1)


def wrinkle_patch(amplitude: float, phases, settings: WrinkleSettings):
    """Height-field mesh of eq. (1): vertices (V, 3) float64, faces (F, 3) int32, and the indices (p,) of the
    vertices at `phases` (in [0, 1), middle period, z = 0), which are the samples.

    Examples
    --------
    >>> v, f, idx = wrinkle_patch(0.2, [0.0, 0.5], WrinkleSettings())
    >>> v[idx].round(3).tolist()
    [[0.0, -0.0, 0.0], [0.5, -0.2, 0.0]]
    """
    ph = np.asarray(phases, np.float64)
    half = int(settings.periods) // 2
    outer = np.linspace(-half, half + 1, 64 * int(settings.periods) + 1)
    xs = np.union1d(np.round(outer, 12), np.round(ph, 12))
    rows = np.linspace(-0.5 * settings.length, 0.5 * settings.length, 9)      # row 4 is z = 0
    X, Z = np.meshgrid(xs, rows)
    v = np.stack([X, furrow_height(X, amplitude), Z], axis=-1).reshape(-1, 3)
    W = len(xs)
    idx = np.arange(len(rows) * W).reshape(len(rows), W)
    a, b, c, d = idx[:-1, :-1], idx[:-1, 1:], idx[1:, :-1], idx[1:, 1:]
    f = np.concatenate([np.stack([a, c, b], -1).reshape(-1, 3), np.stack([b, c, d], -1).reshape(-1, 3)])
    samples = 4 * W + np.searchsorted(xs, np.round(ph, 12))
    return v, f.astype(np.int32), samples


def simulate_wrinkles(phases, amplitudes, settings: WrinkleSettings = WrinkleSettings(),
                      show_progress: bool = False) -> np.ndarray:
    """(a, p, order**2) float64 transfer of the furrow at every (amplitude, phase), in the wrinkle frame."""
    from ..bake import bake_points
    from ..scene import Scene
    from ..scene.scenefile import object_from_arrays

    s = settings
    ph = np.asarray(phases, np.float64)
    amps = np.asarray(amplitudes, np.float64)
    if np.any((ph < 0) | (ph >= 1)) or np.any((amps < 0) | (amps > 1)):
        raise PrtkitError("phases must lie in [0, 1) and amplitudes in [0, 1] wavelengths")
    out = np.zeros((len(amps), len(ph), s.order ** 2))
    # The patch does not change along the wrinkle, so bounce light interpolated along its long triangles from
    # the vertices (which are dense across) is what a finer surface cache would give (measured: docs/params.md)
    cache = {"cache_spacing": float("inf")} if s.vertex_cache else {}
    bar = progress(len(amps), "wrinkle simulations", "amplitude", disable=None if show_progress else True)
    for i, A in enumerate(amps):
        v, f, idx = wrinkle_patch(float(A), ph, s)
        obj = object_from_arrays("furrow", v, f, albedo=float(s.albedo), orient="keep", source="wrinkle patch")
        normals = np.stack([-furrow_slope(ph, A), np.ones_like(ph), np.zeros_like(ph)], axis=1)
        prt = bake_points(Scene([obj], name="wrinkle"), v[idx], normals, albedo=(s.albedo,) * 3, order=s.order,
                          rays=s.rays, mode=s.mode, bounces=s.bounces, seed=s.seed, progress=False,
                          **cache)
        out[i] = np.asarray(prt.transfer, np.float64)[:, 0]
        bar.update(1)
    bar.close()
    return out


def bilinear_weights(phase, amplitude, resolution, amplitude_max: float) -> sp.csr_matrix:
    """(n, R_a R_p) sparse bilinear weights of the texture lookup (texel (r, k) is column r R_p + k).

    Examples
    --------
    >>> W = bilinear_weights([0.0], [0.15], (2, 2), 0.3)     # between both rows, on the phase wrap
    >>> W.toarray().round(3).tolist()
    [[0.25, 0.25, 0.25, 0.25]]
    """
    ph = np.asarray(phase, np.float64).ravel()
    amp = np.asarray(amplitude, np.float64).ravel()
    ra, rp = (int(x) for x in resolution)
    if ph.shape != amp.shape:
        raise PrtkitError(f"phase and amplitude must have one shape, got {ph.shape} and {amp.shape}")
    if not np.all(np.isfinite(ph)):
        raise PrtkitError("phase contains NaN or infinite values")
    if np.any(~np.isfinite(amp)) or np.any(amp < 0) or np.any(amp > amplitude_max * (1 + 1e-9)):
        bad = amp[~((amp >= 0) & (amp <= amplitude_max * (1 + 1e-9)))][0]
        raise PrtkitError(f"amplitude {bad:g} is outside the fitted range [0, {amplitude_max:g}]")
    u = np.mod(ph, 1.0) * rp - 0.5
    k0 = np.floor(u)
    fu = u - k0
    k0 = k0.astype(np.int64) % rp
    k1 = (k0 + 1) % rp
    v = np.clip(amp / amplitude_max, 0.0, 1.0) * (ra - 1)
    r0 = np.minimum(np.floor(v).astype(np.int64), ra - 2)
    fv = v - r0
    rows = np.repeat(np.arange(len(ph)), 4)
    cols = np.stack([r0 * rp + k0, r0 * rp + k1, (r0 + 1) * rp + k0, (r0 + 1) * rp + k1], 1).ravel()
    vals = np.stack([(1 - fu) * (1 - fv), fu * (1 - fv), (1 - fu) * fv, fu * fv], 1).ravel()
    W = sp.csr_matrix((vals, (rows, cols)), shape=(len(ph), ra * rp))
    W.sum_duplicates()
    return W


def lobe_axes(params: np.ndarray) -> np.ndarray:
    """(..., 3) unit axes of lobe parameters (..., 2 + order): a = (sin th cos ph, sin th sin ph, cos th)."""
    th, ph = params[..., 0], params[..., 1]
    return np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)], axis=-1)


@nb.njit(cache=True, parallel=True, boundscheck=False)
def _lobe_kernel(P, R, order, pmm, sq, a, ab, want_grad, f, G):
    """Per sample s: f[s] = ||sum_k lobe_k - R[s]||^2 and G[s] = df/dP[s]; P (n, N, 2 + order), R (n, order^2).

    Samples run in chunks (one set of scratch arrays per chunk, not per sample)."""
    n, N = P.shape[0], P.shape[1]
    nc = order * order
    scale = np.empty(order)
    for l in range(order):
        scale[l] = np.sqrt(4.0 * np.pi / (2 * l + 1))
    chunk = 512
    for ci in nb.prange((n + chunk - 1) // chunk):
        d = np.empty((N, 3))
        Y = np.empty((N, nc))
        dY = np.empty((N, nc, 3))
        e = np.empty(nc)
        for s in range(ci * chunk, min(n, (ci + 1) * chunk)):
            for i in range(nc):
                e[i] = -R[s, i]
            for k in range(N):
                th, ph = P[s, k, 0], P[s, k, 1]
                st, ct, sp_, cp = np.sin(th), np.cos(th), np.sin(ph), np.cos(ph)
                d[k, 0] = st * cp
                d[k, 1] = st * sp_
                d[k, 2] = ct
                if want_grad:
                    sh_grad_row(d, k, order, pmm, sq, a, ab, Y, dY)
                else:
                    sh_row(d, k, order, pmm, sq, a, ab, Y)
                for l in range(order):
                    zs = P[s, k, 2 + l] * scale[l]
                    for i in range(l * l, (l + 1) * (l + 1)):
                        e[i] += zs * Y[k, i]
            acc = 0.0
            for i in range(nc):
                acc += e[i] * e[i]
            f[s] = acc
            if not want_grad:
                continue
            for k in range(N):
                th, ph = P[s, k, 0], P[s, k, 1]
                st, ct, sp_, cp = np.sin(th), np.cos(th), np.sin(ph), np.cos(ph)
                ga0 = 0.0
                ga1 = 0.0
                ga2 = 0.0
                for l in range(order):
                    gz = 0.0
                    zs = P[s, k, 2 + l] * scale[l]
                    for i in range(l * l, (l + 1) * (l + 1)):
                        gz += e[i] * Y[k, i]
                        ez = e[i] * zs
                        ga0 += ez * dY[k, i, 0]
                        ga1 += ez * dY[k, i, 1]
                        ga2 += ez * dY[k, i, 2]
                    G[s, k, 2 + l] = 2.0 * scale[l] * gz
                # da/dtheta = (cos th cos ph, cos th sin ph, -sin th); da/dphi = (-sin th sin ph, sin th cos ph, 0)
                G[s, k, 0] = 2.0 * (ga0 * ct * cp + ga1 * ct * sp_ - ga2 * st)
                G[s, k, 1] = 2.0 * (-ga0 * st * sp_ + ga1 * st * cp)


def lobe_objective(x: np.ndarray, W: sp.csr_matrix, R: np.ndarray, n_lobes: int, order: int, lam: float,
                   norm: float, grad: bool = True, smooth: float = 0.0, shape=None):
    """E of eq. (2) and its gradient for texel parameters x (flat, n_texels * n_lobes * (2 + order)).

    `smooth` > 0 adds the smoothness term of eq. (3) over the texture of `shape` (R_a, R_p).

    Examples
    --------
    >>> from prtkit.sh import zh_to_sh
    >>> W = sp.identity(1, format="csr")
    >>> x = np.array([1.2, 0.4, 0.5, 0.3, 0.1])
    >>> R = zh_to_sh(x[2:], lobe_axes(x))[None]                 # one texel that is exactly one lobe
    >>> float(lobe_objective(x, W, R, 1, 3, 0.0, 1.0)[0]) < 1e-28
    True
    """
    k = n_lobes * (2 + order)
    X = x.reshape(-1, k)
    P = np.ascontiguousarray((W @ X).reshape(-1, n_lobes, 2 + order))
    f = np.empty(len(P))
    G = np.zeros_like(P)
    _lobe_kernel(P, np.ascontiguousarray(R, np.float64), order, *legendre_tables(order), grad, f, G)
    z = X.reshape(-1, n_lobes, 2 + order)[:, :, 2:]
    val = f.sum() / norm + lam * float((z ** 2).sum()) / len(X)
    if smooth:
        T3 = X.reshape(shape[0], shape[1], k)
        dp = np.roll(T3, -1, axis=1) - T3                   # phase neighbours (wrapping)
        da = T3[1:] - T3[:-1]                               # amplitude neighbours
        val += smooth * (float((dp ** 2).sum()) + float((da ** 2).sum())) / len(X)
    if not grad:
        return val, None
    g = np.asarray(W.T @ G.reshape(len(P), k)) / norm
    g = g.reshape(-1, n_lobes, 2 + order)
    g[:, :, 2:] += 2.0 * lam * z / len(X)
    if smooth:
        gs = -2.0 * dp + 2.0 * np.roll(dp, 1, axis=1)
        gs[1:] += 2.0 * da
        gs[:-1] -= 2.0 * da
        g += (smooth / len(X)) * gs.reshape(g.shape)
    return val, g.ravel()


def relative_rms(truth, approx) -> float:
    """sqrt(sum (approx - truth)^2 / sum truth^2)."""
    t = np.asarray(truth, np.float64)
    return float(np.sqrt(np.sum((np.asarray(approx, np.float64) - t) ** 2) / np.sum(t ** 2)))


@dataclass
class WrinkleTexture:
    """The fitted (phase, amplitude) texture.

    Attributes
    ----------
    linear : (R_a, R_p, 4) float64
        DC and linear terms (t_00, t_1-1, t_10, t_11) in the wrinkle frame.
    lobes : (R_a, R_p, N, 2 + order) float64
        Per lobe (theta, phi_a, z_0 .. z_order-1), axes in the wrinkle frame.
    amplitude_max : float
    metadata : dict
    """

    linear: np.ndarray
    lobes: np.ndarray
    amplitude_max: float
    metadata: dict = field(default_factory=dict)

    @property
    def resolution(self) -> tuple[int, int]:
        return int(self.linear.shape[0]), int(self.linear.shape[1])

    @property
    def order(self) -> int:
        return int(self.lobes.shape[3]) - 2

    @property
    def n_lobes(self) -> int:
        return int(self.lobes.shape[2])

    def validate(self, source: str = "wrinkle texture") -> "WrinkleTexture":
        ra, rp = self.linear.shape[:2] if self.linear.ndim == 3 else (0, 0)
        if self.linear.ndim != 3 or self.linear.shape[2] != 4 or ra < 2 or rp < 2:
            raise PrtkitError(f"{source}: linear must have shape (R_a >= 2, R_p >= 2, 4), got {self.linear.shape}")
        if self.lobes.ndim != 4 or self.lobes.shape[:2] != (ra, rp) or not 3 <= self.lobes.shape[3] <= 10:
            raise PrtkitError(f"{source}: lobes must have shape ({ra}, {rp}, N, 2 + order) to match the "
                              f"{ra} x {rp} linear texture, got {self.lobes.shape}")
        if not (np.all(np.isfinite(self.linear)) and np.all(np.isfinite(self.lobes))):
            raise PrtkitError(f"{source}: the texture contains NaN or infinite values")
        if not (np.isfinite(self.amplitude_max) and self.amplitude_max > 0):
            raise PrtkitError(f"{source}: amplitude_max must be positive")
        return self

    def lookup(self, phase, amplitude) -> tuple[np.ndarray, np.ndarray]:
        """Bilinear lookup: linear (n, 4) and lobe parameters (n, N, 2 + order), float64."""
        W = bilinear_weights(phase, amplitude, self.resolution, self.amplitude_max)
        lin = W @ self.linear.reshape(-1, 4)
        lob = (W @ self.lobes.reshape(W.shape[1], -1)).reshape(-1, self.n_lobes, self.order + 2)
        return np.asarray(lin), np.asarray(lob)

    def transfer(self, phase, amplitude, frames=None) -> np.ndarray:
        """(n, order**2) float64 transfer at (phase, amplitude): in the wrinkle frame, or in the world for
        frames (n, 3, 3) whose columns are [t, n, t x n] (t: increasing phase, n: the base normal)."""
        from ..ldprt.lobes import lobes_to_sh
        from ..ldprt.model import band1_to_vector, vector_to_band1

        lin, lob = self.lookup(phase, amplitude)
        axes = lobe_axes(lob)
        lin = lin.copy()
        if frames is not None:
            F = np.asarray(frames, np.float64)
            axes = np.einsum("pij,pkj->pki", F, axes)
            lin[:, 1:] = vector_to_band1(np.einsum("pij,pj->pi", F, band1_to_vector(lin[:, 1:])))
        t = lobes_to_sh(axes, lob[:, :, None, 2:])[:, 0]
        t[:, :4] += lin
        return t


def _align(prev_axes, axes, zh):
    """Permute and flip the lobes (axes (N, 3), zh (N, order)) to lie closest to prev_axes."""
    N, order = zh.shape
    sign_l = (-1.0) ** np.arange(order)
    best = None
    for perm in itertools.permutations(range(N)):
        for flips in itertools.product((1.0, -1.0), repeat=N):
            a = axes[list(perm)] * np.array(flips)[:, None]
            cost = float(np.sum((a - prev_axes) ** 2))
            if best is None or cost < best[0]:
                z = zh[list(perm)] * np.where(np.array(flips)[:, None] < 0, sign_l, 1.0)
                best = (cost, a, z)
    return best[1], best[2]


def _initial_texture(R, phases, amplitudes, resolution, amplitude_max, n_lobes, lam, seed):
    """(R_a, R_p, N, 2 + order): per-texel lobe fits of the nearest simulated sample, aligned along rows."""
    from ..ldprt.lobes import fit_lobes

    ra, rp = resolution
    order = int(round(np.sqrt(R.shape[-1])))
    tp = (np.arange(rp) + 0.5) / rp
    ta = amplitude_max * np.arange(ra) / (ra - 1)
    jp = np.argmin(np.abs(((phases[None, :] - tp[:, None]) + 0.5) % 1.0 - 0.5), axis=1)
    ja = np.argmin(np.abs(amplitudes[None, :] - ta[:, None]), axis=1)
    t = R[ja][:, jp].reshape(ra * rp, 1, -1)
    axes, zh, _, _ = fit_lobes(t, n_lobes, lam=max(lam, 1e-6), seed=seed, fallback=np.tile([0.0, 1.0, 0.0],
                                                                                         (len(t), 1)))
    axes = axes.reshape(ra, rp, n_lobes, 3)
    zh = zh[:, :, 0].reshape(ra, rp, n_lobes, order)
    prev = axes[0, 0]
    for r in range(ra):
        for k in range(rp):
            ref = prev if k else axes[r - 1, 0] if r else axes[0, 0]
            axes[r, k], zh[r, k] = _align(ref, axes[r, k], zh[r, k])
            prev = axes[r, k]
    th = np.arccos(np.clip(axes[..., 2], -1.0, 1.0))
    ph = np.arctan2(axes[..., 1], axes[..., 0])
    # unwrap phi_a along each row and down the first column, so neighbours do not interpolate across 2 pi
    ph[:, 0] = np.unwrap(ph[:, 0], axis=0)
    ph = np.unwrap(ph, axis=1)
    return np.concatenate([th[..., None], ph[..., None], zh], axis=-1)


def fit_wrinkle_texture(T, phases, amplitudes, settings: WrinkleSettings = WrinkleSettings(),
                        show_progress: bool = False) -> WrinkleTexture:
    """Fit the texture to simulated transfer T (a, p, order**2) at `phases` (p,) and `amplitudes` (a,).

    The metadata records the relative RMS error of the transfer over the simulated grid (DC + linear alone, and
    with the lobes), the NLCG iterations and the fit time.
    """
    import time

    s = settings.check()
    T = np.asarray(T, np.float64)
    ph = np.asarray(phases, np.float64)
    amps = np.asarray(amplitudes, np.float64)
    if T.shape != (len(amps), len(ph), s.order ** 2):
        raise PrtkitError(f"simulated transfer must have shape ({len(amps)}, {len(ph)}, {s.order ** 2}), "
                          f"got {T.shape}")
    if not np.all(np.isfinite(T)):
        raise PrtkitError("simulated transfer contains NaN or infinite values")
    res = tuple(int(x) for x in s.texture)
    t0 = time.perf_counter()
    P, A = np.meshgrid(ph, amps)
    W = bilinear_weights(P.ravel(), A.ravel(), res, s.amplitude_max)
    flat = T.reshape(-1, s.order ** 2)
    # DC + linear: min ||W C - T_01||^2 (normal equations; a tiny ridge for texels no sample reaches)
    WtW = (W.T @ W).toarray() + 1e-10 * np.eye(W.shape[1])
    C = np.linalg.solve(WtW, np.asarray(W.T @ flat[:, :4]))
    Rres = flat.copy()
    Rres[:, :4] -= W @ C
    norm = float(np.sum(flat ** 2))
    X0 = _initial_texture(Rres.reshape(T.shape), ph, amps, res, s.amplitude_max, 3, s.lam, s.seed)
    t_init = time.perf_counter() - t0

    def fg(x):
        return lobe_objective(x, W, Rres, 3, s.order, s.lam, norm, smooth=s.smooth, shape=res)

    x, f, info = minimize_cg(fg, X0.ravel(), max_iter=s.max_iter, gtol=1e-10, show_progress=show_progress,
                             what="wrinkle fit")
    tex = WrinkleTexture(C.reshape(res + (4,)), x.reshape(X0.shape), float(s.amplitude_max))
    fit_s = time.perf_counter() - t0
    lin_only = flat.copy()
    lin_only[:, 4:] = 0.0
    lin_only[:, :4] = W @ C
    model = tex.transfer(P.ravel(), A.ravel())
    tex.metadata = {
        "profile": "h(phi) = -A sin^4(pi phi), wavelength 1",
        "grid": {"amplitudes": int(len(amps)), "phases": int(len(ph)), "amplitude_max": float(s.amplitude_max)},
        "bake": {"order": int(s.order), "rays": int(s.rays), "mode": s.mode, "bounces": int(s.bounces),
                 "albedo": float(s.albedo), "periods": int(s.periods), "length": float(s.length)},
        "unknowns": int(x.size), "lam": float(s.lam), "smooth": float(s.smooth),
        "nlcg": {**info, "f": f}, "fit_seconds": round(fit_s, 2), "start_seconds": round(t_init, 2),
        "error_linear_only": relative_rms(flat, lin_only), "error_start": None,
        "error_grid": relative_rms(flat, model),
    }
    x0_tex = WrinkleTexture(tex.linear, X0, tex.amplitude_max)
    tex.metadata["error_start"] = relative_rms(flat, x0_tex.transfer(P.ravel(), A.ravel()))
    return tex.validate()
