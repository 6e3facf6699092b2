"""The dipole diffusion profile of Jensen, Marschner, Levoy and Hanrahan 2001, "A Practical Model for Subsurface
Light Transport" (SIGGRAPH 2001), section 2.4 and appendix, and its Fresnel terms.

All lengths are in the units of the coefficients (1/sigma); `DipoleProfile` works per colour channel.

    sigma_t' = sigma_a + sigma_s',  alpha' = sigma_s' / sigma_t',  sigma_tr = sqrt(3 sigma_a sigma_t')
    F_dr(eta) = -1.440 / eta^2 + 0.710 / eta + 0.668 + 0.0636 eta           (Egan and Hilgeman; JMLH eq. 5)
    A = (1 + F_dr) / (1 - F_dr),  z_r = 1 / sigma_t',  z_v = z_r (1 + 4 A / 3)
    R_d(r) = alpha' / (4 pi) [ z_r (1 + sigma_tr d_r) e^(-sigma_tr d_r) / d_r^3
                              + z_v (1 + sigma_tr d_v) e^(-sigma_tr d_v) / d_v^3 ],  d = sqrt(r^2 + z^2)
    R_d(alpha', eta) = alpha' / 2 (1 + e^(-4/3 A sqrt(3 (1 - alpha')))) e^(-sqrt(3 (1 - alpha')))   (eq. 6)

Since d/dd [-e^(-sigma d) / d] = (1 + sigma d) e^(-sigma d) / d^2 and r dr = d dd, the profile integrates in
closed form over a disk of radius R:

    int_0^R R_d(r) 2 pi r dr = alpha' / 2 sum_(z in z_r, z_v) [ e^(-sigma_tr z) - z e^(-sigma_tr D) / D ],
    D = sqrt(R^2 + z^2),

which tends to R_d(alpha', eta) as R grows (`DipoleProfile.cumulative`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["fresnel_diffuse_reflectance", "fresnel_dielectric", "diffuse_fresnel_external", "DipoleProfile",
           "total_diffuse_reflectance", "single_scattering_albedo"]


def fresnel_diffuse_reflectance(eta):
    """F_dr(eta): the diffuse Fresnel reflectance inside the medium, Egan and Hilgeman's fit (JMLH 2001 eq. 5).

    Examples
    --------
    >>> round(float(fresnel_diffuse_reflectance(1.3)), 4)
    0.4448
    """
    eta = np.asarray(eta, dtype=np.float64)
    return -1.440 / eta ** 2 + 0.710 / eta + 0.668 + 0.0636 * eta


def fresnel_dielectric(cos_i, eta):
    """Unpolarised Fresnel reflectance of light arriving from outside (index 1) on a medium of relative index
    `eta`, at incidence cosine `cos_i` (Born and Wolf; pbrt-v4 FrDielectric).

    Examples
    --------
    >>> round(float(fresnel_dielectric(1.0, 1.5)), 4)      # ((eta - 1) / (eta + 1))^2
    0.04
    """
    cos_i = np.clip(np.asarray(cos_i, dtype=np.float64), 0.0, 1.0)
    eta = np.asarray(eta, dtype=np.float64)
    sin_t2 = (1.0 - cos_i ** 2) / eta ** 2
    cos_t = np.sqrt(np.maximum(0.0, 1.0 - sin_t2))
    r_par = (eta * cos_i - cos_t) / (eta * cos_i + cos_t)
    r_perp = (cos_i - eta * cos_t) / (cos_i + eta * cos_t)
    return 0.5 * (r_par ** 2 + r_perp ** 2)


def diffuse_fresnel_external(eta, n: int = 512):
    """rho_dr(eta) = 2 int_0^1 F_r(eta, mu) mu dmu: the share of diffuse (cosine-weighted) light from outside that
    the smooth boundary reflects; 1 - rho_dr enters the medium (Gauss-Legendre quadrature, `n` nodes).

    Examples
    --------
    >>> round(float(diffuse_fresnel_external(1.3)), 4)
    0.0611
    """
    x, w = np.polynomial.legendre.leggauss(n)
    mu = 0.5 * (x + 1.0)
    eta = np.asarray(eta, dtype=np.float64)
    return np.sum(0.5 * w * 2.0 * mu * fresnel_dielectric(mu, eta[..., None]), axis=-1)


def total_diffuse_reflectance(reduced_albedo, eta):
    """R_d(alpha', eta), JMLH 2001 eq. 6: the profile integrated over the whole plane.

    Examples
    --------
    >>> round(float(total_diffuse_reflectance(1.0, 1.3)), 6)     # no absorption: every photon comes back
    1.0
    """
    a = np.asarray(reduced_albedo, dtype=np.float64)
    f = fresnel_diffuse_reflectance(eta)
    big_a = (1.0 + f) / (1.0 - f)
    s = np.sqrt(3.0 * (1.0 - a))
    return 0.5 * a * (1.0 + np.exp(-4.0 / 3.0 * big_a * s)) * np.exp(-s)


def single_scattering_albedo(reduced_albedo, eta, n: int = 128):
    """R_1(alpha', eta): the share of diffuse (cosine-weighted) incident light that leaves a semi-infinite medium
    after exactly one scattering event, isotropic phase (the reduced medium), smooth Fresnel boundary.

    Light refracted to internal cosine m_i scatters first at depth z (pdf e^(-z/m_i) / m_i, unit sigma_t'); a
    fraction alpha' scatters, isotropically, and leaves towards internal cosine m_o with probability
    e^(-z/m_o) dm_o / 2. Integrating z (Hanrahan and Krueger 1993, single scattering of a half-space):

        R_1 = int_0^1 2 mu T(mu) [ alpha'/2 int_0^1 m_o / (m_i + m_o) T_in(m_o) dm_o ] dmu

    with T = 1 - F_r the transmission from outside at cosine mu, m_i its refracted cosine, T_in the transmission
    from inside at m_o (0 beyond the critical angle: total internal reflection). Gauss-Legendre in both.

    Examples
    --------
    >>> round(float(single_scattering_albedo(1.0, 1.0)), 4)     # index matched: (2/3)(1 - ln 2)
    0.2046
    """
    a = np.asarray(reduced_albedo, dtype=np.float64)
    eta = np.asarray(eta, dtype=np.float64)
    x, w = np.polynomial.legendre.leggauss(n)
    mu, wq = 0.5 * (x + 1.0), 0.5 * w
    e = eta[..., None, None]
    # exit: internal cosine m_o refracts out with outside cosine sqrt(1 - eta^2 (1 - m_o^2)); Stokes: the
    # transmission inside at m_o equals the transmission outside at that outside cosine
    sin_out2 = e ** 2 * (1.0 - mu[None, :] ** 2)
    cos_out = np.sqrt(np.maximum(0.0, 1.0 - sin_out2))
    t_in = np.where(sin_out2 < 1.0, 1.0 - fresnel_dielectric(cos_out, e), 0.0)  # (..., 1, n) over m_o
    m_i = np.sqrt(1.0 - (1.0 - mu[:, None] ** 2) / e ** 2)  # (..., n, 1) over incident mu
    inner = np.sum(wq * mu[None, :] / (m_i + mu[None, :]) * t_in, axis=-1)  # (..., n)
    t_out = 1.0 - fresnel_dielectric(mu, eta[..., None])
    return 0.5 * a * np.sum(wq * 2.0 * mu * t_out * inner, axis=-1)


@dataclass(frozen=True)
class DipoleProfile:
    """The dipole of one material: (c,) float64 arrays, one entry per colour channel.

    Parameters
    ----------
    sigma_a, sigma_s_prime : (c,) float
        Absorption and reduced scattering coefficients, in 1 / length.
    eta : (c,) float
        Relative index of refraction (medium / outside).

    Examples
    --------
    >>> p = DipoleProfile.from_coefficients([0.0021], [2.19], [1.5])     # marble, red, per mm
    >>> round(float(p.total()[0]), 2)
    0.83
    """

    sigma_a: np.ndarray
    sigma_s_prime: np.ndarray
    eta: np.ndarray

    @classmethod
    def from_coefficients(cls, sigma_a, sigma_s_prime, eta) -> "DipoleProfile":
        sa = np.atleast_1d(np.asarray(sigma_a, dtype=np.float64))
        ss = np.atleast_1d(np.asarray(sigma_s_prime, dtype=np.float64))
        e = np.broadcast_to(np.atleast_1d(np.asarray(eta, dtype=np.float64)), sa.shape).copy()
        return cls(sa, ss, e)

    def scaled(self, factor: float) -> "DipoleProfile":
        """The same medium with lengths divided by `factor` (coefficients times it): per mm -> per scene unit."""
        return DipoleProfile(self.sigma_a * factor, self.sigma_s_prime * factor, self.eta)

    @property
    def sigma_t_prime(self) -> np.ndarray:
        return self.sigma_a + self.sigma_s_prime

    @property
    def reduced_albedo(self) -> np.ndarray:
        return self.sigma_s_prime / self.sigma_t_prime

    @property
    def sigma_tr(self) -> np.ndarray:
        """Effective transport coefficient sqrt(3 sigma_a sigma_t'), 1 / length."""
        return np.sqrt(3.0 * self.sigma_a * self.sigma_t_prime)

    @property
    def mean_free_path(self) -> np.ndarray:
        """l_u = 1 / sigma_t', the depth z_r of the real source."""
        return 1.0 / self.sigma_t_prime

    @property
    def z_r(self) -> np.ndarray:
        return 1.0 / self.sigma_t_prime

    @property
    def z_v(self) -> np.ndarray:
        f = fresnel_diffuse_reflectance(self.eta)
        return self.z_r * (1.0 + 4.0 / 3.0 * (1.0 + f) / (1.0 - f))

    def rd(self, r) -> np.ndarray:
        """R_d(r), (..., c) float64 for distances r (...,): diffuse reflectance per unit area (1 / length^2)."""
        r = np.asarray(r, dtype=np.float64)[..., None]
        st = self.sigma_tr
        out = 0.0
        for z in (self.z_r, self.z_v):
            d = np.sqrt(r * r + z * z)
            out = out + z * (1.0 + st * d) * np.exp(-st * d) / d ** 3
        return self.reduced_albedo / (4.0 * np.pi) * out

    def cumulative(self, radius) -> np.ndarray:
        """int_0^R R_d(r) 2 pi r dr, (..., c) float64, in closed form (module docstring)."""
        big_r = np.asarray(radius, dtype=np.float64)[..., None]
        st = self.sigma_tr
        out = 0.0
        for z in (self.z_r, self.z_v):
            d = np.sqrt(big_r * big_r + z * z)
            out = out + np.exp(-st * z) - z * np.exp(-st * d) / d
        return 0.5 * self.reduced_albedo * out

    def total(self) -> np.ndarray:
        """R_d(alpha', eta), (c,): `cumulative` at infinity (JMLH eq. 6)."""
        return total_diffuse_reflectance(self.reduced_albedo, self.eta)

    def entry_transmission(self) -> np.ndarray:
        """(c,) 1 - rho_dr(eta): the share of diffuse incident light that crosses the smooth boundary."""
        return 1.0 - diffuse_fresnel_external(self.eta)
