"""Light through a wedge: a Monte Carlo simulation of a homogeneous, isotropically scattering wedge lit from
behind, to measure how well the translucency model's one parameter (the local thickness, fed to the slab curve
of `prtkit.params.slab`) predicts the glow where the faces are not parallel.

Same medium conventions as `slab` (optical depth units, sigma_t = 1, albedo alpha, isotropic phase function,
index-matched faces). The wedge is infinite in y and fills

    0 < z < t(x),   t(x) = tau0 + x tan(beta),   X0 < x < X1                                            (1)

the front face z = 0 and a back face tilted by beta through the line z = tau0 at x = 0. Where beta > 0 the two
faces meet at the apex x = -tau0 / tan(beta); X0 is clipped there. The planes x = X0 and x = X1 are open ends
(a photon that reaches one leaves through it).

A collimated beam of unit irradiance travels along -z (the translucency demo's back light, straight through the
front face) and enters the back face over the whole of X0 < x < X1; the power it brings is 1 per unit area of
the front face's projection (the tilted back face receives cos(beta) per unit of its own area, over 1/cos(beta)
as much area). The simulation tallies the power leaving through the front face after at least one scattering
(and exactly one), binned by the exit point x, per unit area of the front face: at beta = 0 and far from the
ends this is the slab's T(mu_i = 1, tau0). The ballistic beam reaches the front face at the x it entered with
e^(-t(x)); it is tallied apart (for the energy balance), not as glow.

Energy without absorption: front (scattered) + back + ends + ballistic = 1 (all fractions of the incident
power).
"""

from __future__ import annotations

import numba as nb
import numpy as np

from ..errors import PrtkitError
from .slab import _next, simulate_slab

__all__ = ["simulate_wedge", "WedgeResult", "local_slab_prediction"]


class WedgeResult:
    """The wedge's exits.

    Attributes
    ----------
    edges : (b + 1,) float64
        Bin edges in x (optical depth) over [X0, X1].
    thickness : (b,) float64
        t(x) at the bin centres, eq. (1).
    T, T1 : (b,) float64
        Power leaving the front face per unit front area in each bin, scattered at least once / exactly once
        (a fraction of the unit incident irradiance).
    back, ends, front, ballistic : float
        Fractions of the total incident power leaving through the back face, the open ends, the front face
        (scattered) and unscattered.
    photons : int
    """

    __slots__ = ("edges", "thickness", "T", "T1", "back", "ends", "front", "ballistic", "photons", "tau0",
                 "beta")

    def __init__(self, **kw):
        for k, v in kw.items():
            setattr(self, k, v)

    @property
    def centres(self) -> np.ndarray:
        """(b,) float64 bin centres in x."""
        return 0.5 * (self.edges[1:] + self.edges[:-1])


@nb.njit(cache=True, parallel=True)
def _wedge_kernel(tau0, tanb, alpha, x0, x1, bins, n_photons, seed, hist, tot):
    """hist (bins, 2): front exit weights T, T1 per bin; tot (4,): back, ends, front (scattered), ballistic."""
    chunk = 2048
    n_chunks = (n_photons + chunk - 1) // chunk
    part = np.zeros((n_chunks, bins, 2))
    ptot = np.zeros((n_chunks, 4))
    width = x1 - x0
    for c in nb.prange(n_chunks):
        state = np.uint64(seed) * np.uint64(1000003) + np.uint64(c) * np.uint64(0x632BE59BD9B4E019)
        for _ in range(c * chunk, min(n_photons, (c + 1) * chunk)):
            state, u = _next(state)
            x = x0 + u * width                                # uniform over the front face's projection
            z = tau0 + x * tanb                               # on the back face
            dx, dy, dz = 0.0, 0.0, -1.0
            w, order = 1.0, 0
            while True:
                state, u = _next(state)
                s = -np.log(u)                                # free path in optical depth
                # distances to the faces along the direction; the nearest one is where the photon would leave
                s_min, face = np.inf, -1
                if dz < 0.0:
                    s_min, face = -z / dz, 0                  # front, z = 0
                g = dz - dx * tanb                            # d/ds of z - t(x): the back face's normal speed
                if g > 0.0:
                    sb = (tau0 + x * tanb - z) / g
                    if sb < s_min:
                        s_min, face = sb, 1
                if dx > 0.0:
                    se = (x1 - x) / dx
                    if se < s_min:
                        s_min, face = se, 2
                elif dx < 0.0:
                    se = (x0 - x) / dx
                    if se < s_min:
                        s_min, face = se, 2
                if s >= s_min:
                    if face == 0:
                        if order == 0:
                            ptot[c, 3] += w
                        else:
                            ptot[c, 2] += w
                            xe = x + s_min * dx
                            b = int((xe - x0) / width * bins)
                            if 0 <= b < bins:
                                part[c, b, 0] += w
                                if order == 1:
                                    part[c, b, 1] += w
                    elif face == 1:
                        ptot[c, 0] += w
                    else:
                        ptot[c, 1] += w
                    break
                x += s * dx
                z += s * dz
                w *= alpha                                    # absorption as weight (implicit capture)
                order += 1
                state, u = _next(state)
                dz = 2.0 * u - 1.0                            # isotropic: cos uniform on [-1, 1], azimuth uniform
                state, u = _next(state)
                phi = 2.0 * np.pi * u
                r = np.sqrt(max(0.0, 1.0 - dz * dz))
                dx, dy = r * np.cos(phi), r * np.sin(phi)     # dy is carried for the 3D walk; y is not tallied
                if w < 1e-4:                                  # Russian roulette, survival 1/10
                    state, u = _next(state)
                    if u > 0.1:
                        break
                    w *= 10.0
    for c in range(n_chunks):
        for b in range(bins):
            hist[b, 0] += part[c, b, 0]
            hist[b, 1] += part[c, b, 1]
        for j in range(4):
            tot[j] += ptot[c, j]


def simulate_wedge(tau0: float, beta_deg: float, alpha: float, x_range=(-10.0, 10.0), bins: int = 20,
                   photons: int = 200_000, seed: int = 0) -> WedgeResult:
    """Monte Carlo transport through the wedge of eq. (1), lit from behind along -z (all cores).

    Parameters
    ----------
    tau0 : float
        Optical thickness at x = 0 (> 0).
    beta_deg : float
        Tilt of the back face in degrees, in [0, 80].
    alpha : float
        Single-scattering albedo in [0, 1].
    x_range : (2,) float
        (X0, X1) in optical depth: the lit extent, the open ends and the binned range; X0 is clipped to the apex.
    bins : int
        Bins of equal width in x over the (clipped) range.
    photons : int
        Photons over the whole range; a bin gets about photons / bins of them.
    seed : int

    Returns
    -------
    WedgeResult

    Examples
    --------
    >>> r = simulate_wedge(1.0, 10.0, 0.0, photons=20000)  # black medium: nothing but the ballistic beam leaves
    >>> float(r.T.sum()), r.front + r.back + r.ends
    (0.0, 0.0)
    >>> t1 = 1.0 + 10.0 * np.tan(np.radians(10.0))          # from the apex (t = 0) to x = 10: mean of e^(-t)
    >>> bool(abs(r.ballistic - (1 - np.exp(-t1)) / t1) < 0.01)
    True
    """
    if not (np.isfinite(tau0) and tau0 > 0):
        raise PrtkitError(f"optical thickness tau0 must be positive, got {tau0}")
    if not (np.isfinite(beta_deg) and 0.0 <= beta_deg <= 80.0):
        raise PrtkitError(f"wedge angle must be in [0, 80] degrees, got {beta_deg}")
    if not 0.0 <= alpha <= 1.0:
        raise PrtkitError(f"single-scattering albedo must be in [0, 1], got {alpha}")
    tanb = float(np.tan(np.radians(beta_deg)))
    x0, x1 = (float(v) for v in x_range)
    if tanb > 0:
        x0 = max(x0, -tau0 / tanb)
    if not (np.isfinite(x0) and np.isfinite(x1) and x1 > x0):
        raise PrtkitError(f"x_range must be an increasing pair inside the wedge (apex clipped), got {x_range}")
    bins, photons = int(bins), int(photons)
    if bins < 1 or photons < 1:
        raise PrtkitError(f"bins and photons must be >= 1, got {bins}, {photons}")
    hist, tot = np.zeros((bins, 2)), np.zeros(4)
    _wedge_kernel(float(tau0), tanb, float(alpha), x0, x1, bins, photons, int(seed) & 0xFFFFFFFF, hist, tot)
    edges = np.linspace(x0, x1, bins + 1)
    # weights are fractions of the total power (x1 - x0 per unit y); per unit front area in a bin of width dx:
    # T = sum(w) / photons * (x1 - x0) / dx = sum(w) / photons * bins
    hist *= bins / photons
    tot /= photons
    c = 0.5 * (edges[1:] + edges[:-1])
    return WedgeResult(edges=edges, thickness=tau0 + c * tanb, T=hist[:, 0], T1=hist[:, 1], back=float(tot[0]),
                       ends=float(tot[1]), front=float(tot[2]), ballistic=float(tot[3]), photons=photons,
                       tau0=float(tau0), beta=float(beta_deg))


def local_slab_prediction(result: WedgeResult, alpha: float, photons: int = 50_000, seed: int = 1,
                          nodes: int = 4) -> np.ndarray:
    """(b,) float64: the one-parameter model's prediction per bin, the slab's T(mu_i = 1, t) at the local
    thickness, averaged over the bin by `nodes`-point Gauss-Legendre in x (t is linear in x over a bin).

    Examples
    --------
    >>> r = simulate_wedge(1.0, 0.0, 0.5, bins=2, photons=1000)
    >>> local_slab_prediction(r, 0.5, photons=1000).shape
    (2,)
    """
    g, gw = np.polynomial.legendre.leggauss(int(nodes))
    lo, hi = result.edges[:-1], result.edges[1:]
    tanb = np.tan(np.radians(result.beta))
    out = np.zeros(lo.size)
    for i in range(lo.size):
        t = result.tau0 + (0.5 * (lo[i] + hi[i]) + 0.5 * (hi[i] - lo[i]) * g) * tanb
        T = [simulate_slab([1.0], float(max(tk, 1e-9)), alpha, photons, seed + 7919 * i + k).T[0]
             for k, tk in enumerate(t)]
        out[i] = 0.5 * np.dot(gw, T)
    return out
