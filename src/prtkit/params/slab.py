"""Light through a slab: a Monte Carlo simulation of a homogeneous, isotropically scattering plane-parallel slab
and the analytic single-scattering result it is tested against.

The slab fills 0 < z < tau in optical depth (sigma_t = 1), with single-scattering albedo alpha and isotropic
phase function p = 1 / (4 pi). Media given by (sigma_a, sigma_s') are simulated as their reduced medium
(similarity relation, sigma_t' = sigma_a + sigma_s', alpha' = sigma_s' / sigma_t', isotropic), as the dipole of
`prtkit.bake.subsurface` does. Boundaries are index matched (eta = 1): a photon that reaches a face leaves.

A collimated beam of unit irradiance E enters the face z = 0 at cosine mu_i. Per incident cosine the simulation
returns the fractions of the incident power that leave through the far face (transmitted, T) and the near face
(reflected, R) after at least one scattering, and the same after exactly one (T_1, R_1). The unscattered
(ballistic) beam, e^(-tau / mu_i), leaves in the incident direction; it is no diffuse glow and is left out.

Single scattering has a closed form (Hanrahan & Krueger 1993, sec. 4; Chandrasekhar 1960). The singly scattered
radiance leaving the far face at cosine mu_o and the near face are

    L_T(mu_o) = alpha E p (e^(-tau/mu_o) - e^(-tau/mu_i)) / (mu_o - mu_i)                               (1)
    L_R(mu_o) = alpha E p (1 - e^(-tau (1/mu_i + 1/mu_o))) / (mu_i + mu_o)                              (2)

and integrating mu_o L over the hemisphere (2 pi p = 1/2),

    T_1(mu_i) = alpha / 2 int_0^1 mu_o (e^(-tau/mu_o) - e^(-tau/mu_i)) / (mu_o - mu_i) dmu_o           (3)
    R_1(mu_i) = alpha / 2 int_0^1 mu_o (1 - e^(-tau (1/mu_i + 1/mu_o))) / (mu_i + mu_o) dmu_o            (4)

(`single_scattering`, by Gauss-Legendre quadrature; the integrand of (3) is smooth at mu_o = mu_i).
"""

from __future__ import annotations

import numba as nb
import numpy as np

from ..errors import PrtkitError

__all__ = ["simulate_slab", "single_scattering", "SlabResult"]


class SlabResult:
    """Fractions of the incident power per incident cosine (all (k,) float64): `T`, `R` (scattered at least
    once), `T1`, `R1` (exactly once), and `photons`, the number simulated per cosine."""

    __slots__ = ("T", "R", "T1", "R1", "photons")

    def __init__(self, T, R, T1, R1, photons):
        self.T, self.R, self.T1, self.R1, self.photons = T, R, T1, R1, photons


@nb.njit(inline="always")
def _next(state):
    """splitmix64 step: (new state, uniform in (0, 1))."""
    state = (state + np.uint64(0x9E3779B97F4A7C15)) & np.uint64(0xFFFFFFFFFFFFFFFF)
    z = state
    z = ((z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)) & np.uint64(0xFFFFFFFFFFFFFFFF)
    z = ((z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)) & np.uint64(0xFFFFFFFFFFFFFFFF)
    z = z ^ (z >> np.uint64(31))
    return state, ((z >> np.uint64(11)) + 0.5) * (1.0 / 9007199254740992.0)


@nb.njit(cache=True, parallel=True)
def _slab_kernel(mu_in, tau, alpha, n_photons, seed, out):
    """out (k, 4): T, R, T1, R1 summed weights for each incident cosine; chunks of photons in parallel."""
    k = mu_in.shape[0]
    chunk = 2048
    n_chunks = (n_photons + chunk - 1) // chunk
    part = np.zeros((k * n_chunks, 4))
    for job in nb.prange(k * n_chunks):
        i = job // n_chunks
        c = job % n_chunks
        state = np.uint64(seed) * np.uint64(1000003) + np.uint64(job) * np.uint64(0x632BE59BD9B4E019)
        mu0 = mu_in[i]
        for _ in range(c * chunk, min(n_photons, (c + 1) * chunk)):
            z, mu, w, order = 0.0, mu0, 1.0, 0
            while True:
                state, u = _next(state)
                z += -np.log(u) * mu                      # free path in optical depth, projected on z
                if z >= tau:
                    if order > 0:
                        part[job, 0] += w
                        if order == 1:
                            part[job, 2] += w
                    break
                if z <= 0.0:
                    if order > 0:
                        part[job, 1] += w
                        if order == 1:
                            part[job, 3] += w
                    break
                w *= alpha                                # absorption as weight (implicit capture)
                order += 1
                state, u = _next(state)
                mu = 2.0 * u - 1.0                        # isotropic: cos uniform on [-1, 1]
                if w < 1e-4:                              # Russian roulette, survival 1/10
                    state, u = _next(state)
                    if u > 0.1:
                        break
                    w *= 10.0
        # no race: each job owns its row
    for job in range(k * n_chunks):
        for j in range(4):
            out[job // n_chunks, j] += part[job, j]


def simulate_slab(mu_in, tau: float, alpha: float, photons: int = 20000, seed: int = 0) -> SlabResult:
    """Monte Carlo transport through the slab for each incident cosine (all cores).

    Parameters
    ----------
    mu_in : (k,) float
        Cosines of incidence in (0, 1].
    tau : float
        Optical thickness (> 0).
    alpha : float
        Single-scattering albedo in [0, 1].
    photons : int
        Photons per incident cosine; the relative noise of T is about sqrt((1 - T) / (T photons)).
    seed : int

    Returns
    -------
    SlabResult

    Examples
    --------
    >>> r = simulate_slab([1.0], 1.0, 0.0, photons=1000)     # no scattering: nothing but the ballistic beam
    >>> float(r.T[0]), float(r.R[0])
    (0.0, 0.0)
    """
    mu = np.ascontiguousarray(mu_in, np.float64).ravel()
    if mu.size == 0 or not np.all((mu > 0) & (mu <= 1)):
        raise PrtkitError("incident cosines must lie in (0, 1]")
    if not (np.isfinite(tau) and tau > 0):
        raise PrtkitError(f"optical thickness must be positive, got {tau}")
    if not 0.0 <= alpha <= 1.0:
        raise PrtkitError(f"single-scattering albedo must be in [0, 1], got {alpha}")
    photons = int(photons)
    if photons < 1:
        raise PrtkitError(f"photons must be >= 1, got {photons}")
    out = np.zeros((mu.size, 4))
    _slab_kernel(mu, float(tau), float(alpha), photons, int(seed) & 0xFFFFFFFF, out)
    out /= photons
    return SlabResult(out[:, 0], out[:, 1], out[:, 2], out[:, 3], photons)


def single_scattering(mu_in, tau: float, alpha: float, nodes: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """(T_1, R_1), each (k,) float64: eqs. (3) and (4) by Gauss-Legendre quadrature over mu_o.

    Examples
    --------
    >>> T1, R1 = single_scattering([0.5], 50.0, 1.0)   # thick: the half-space, (1 - mu_i ln(1 + 1/mu_i)) / 2
    >>> round(float(R1[0]), 6), float(T1[0]) < 1e-12
    (0.225347, True)
    """
    mu_i = np.asarray(mu_in, np.float64).ravel()[:, None]
    x, w = np.polynomial.legendre.leggauss(int(nodes))
    mo, wo = 0.5 * (x + 1.0), 0.5 * w
    d = mo - mu_i
    close = np.abs(d) < 1e-9
    # (e^(-tau/mo) - e^(-tau/mi)) / (mo - mi), with its limit tau e^(-tau/mu) / mu^2 where mo = mi
    ratio = np.where(close, tau * np.exp(-tau / mo) / mo ** 2,
                     (np.exp(-tau / mo) - np.exp(-tau / mu_i)) / np.where(close, 1.0, d))
    T1 = 0.5 * alpha * np.sum(wo * mo * ratio, axis=1)
    R1 = 0.5 * alpha * np.sum(wo * mo * (1.0 - np.exp(-tau * (1.0 / mu_i + 1.0 / mo))) / (mu_i + mo), axis=1)
    return T1, R1
