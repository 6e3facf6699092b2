"""The dipole (prtkit.bake.subsurface.dipole) against published and independent references."""

import numpy as np
import pytest
from scipy.integrate import quad

from prtkit.bake.subsurface import MEASURED, MEASURED_RD, DipoleProfile, material_from_spec
from prtkit.bake.subsurface.dipole import diffuse_fresnel_external, fresnel_diffuse_reflectance
from prtkit.errors import PrtkitError

#: The R_d column has two decimals and the printed coefficients two or three digits (sigma_a = 0.0090 for
#: potato moves R_d by ~0.005 per unit of the last digit): within 0.01.
RD_TOL = 0.01


@pytest.mark.parametrize("name", sorted(MEASURED))
def test_total_reflectance_reproduces_jensen_table(name):
    """Eq. 6 at the table's eta (1.3; marble 1.5) gives the table's R_d column (JMLH 2001, Figure 5)."""
    m = MEASURED[name]
    rd = DipoleProfile.from_coefficients(m.sigma_a, m.sigma_s_prime, m.eta).total()
    table = np.array(MEASURED_RD[name])
    if name == "chicken1":
        # Blue is 0.126 by eq. 6 at any eta in [1.0, 1.6] (0.129 .. 0.122) against 0.10 in the table: no eta
        # reproduces it, so the table's entry (or its sigma_a = 0.19) has a typo; red and green match.
        assert abs(rd[2] - table[2]) > 0.02
        rd, table = rd[:2], table[:2]
    assert np.all(np.abs(rd - table) <= RD_TOL), (rd, table)


def test_marble_needs_eta_15():
    """At eta 1.3 marble's R_d is off by 0.04 (the paper measured marble at 1.5)."""
    m = MEASURED["marble"]
    rd13 = DipoleProfile.from_coefficients(m.sigma_a, m.sigma_s_prime, 1.3).total()
    assert np.all(np.abs(rd13 - MEASURED_RD["marble"]) > 0.03)


@pytest.mark.parametrize("name", ["marble", "skin1", "ketchup", "spectralon"])
def test_profile_integrates_to_closed_form(name):
    """int_0^inf R_d(r) 2 pi r dr (adaptive quadrature) equals eq. 6 to 1e-3, and the disk integral too."""
    m = MEASURED[name]
    p = DipoleProfile.from_coefficients(m.sigma_a, m.sigma_s_prime, m.eta)
    for ch in range(3):
        f = lambda r: p.rd(r)[ch] * 2 * np.pi * r  # noqa: E731
        # split at the source depths, where the integrand peaks, and at the diffusion length
        zr, zv = p.z_r[ch], p.z_v[ch]
        edges = [0, zr, zv, 10 * zv, 100 * zv] + ([10 / p.sigma_tr[ch], 60 / p.sigma_tr[ch]]
                                                  if p.sigma_tr[ch] > 0 else [1e4 * zv, 1e6 * zv])
        edges = sorted(set(edges))
        total = sum(quad(f, a, b, limit=200, epsabs=1e-12)[0] for a, b in zip(edges[:-1], edges[1:]))
        tail = 0.0 if p.sigma_tr[ch] > 0 else p.reduced_albedo[ch] / 2 * (zr + zv) / edges[-1]  # 1/r^2 tail
        assert abs(total + tail - p.total()[ch]) < 1e-3, (name, ch, total, p.total()[ch])
        disk = quad(f, 0, 3 * zv, limit=200)[0]
        assert abs(disk - p.cumulative(3 * zv)[ch]) < 1e-6


def test_fresnel_terms():
    """The diffuse Fresnel fit against the exact internal diffuse reflectance, via 1 - F_int = (1 - F_ext) / eta^2
    (Stokes reciprocity for a smooth boundary)."""
    for eta in (1.2, 1.3, 1.5):
        exact_internal = 1 - (1 - diffuse_fresnel_external(eta)) / eta ** 2
        assert abs(fresnel_diffuse_reflectance(eta) - exact_internal) < 0.01
    assert diffuse_fresnel_external(1.0) < 1e-12


@pytest.mark.parametrize("spec, message", [
    ("marbel", "unknown material 'marbel'"),
    ({"sigma_a": [-1, 0, 0], "sigma_s_prime": 1}, "must not be negative"),
    ({"sigma_a": 0, "sigma_s_prime": 0}, "must be positive"),
    ({"sigma_a": 0.1}, "needs sigma_a and sigma_s_prime"),
    ({"material": "marble", "eta": 0.5}, "eta must be in"),
    ({"material": "marble", "colour": 1}, "unknown material key"),
])
def test_bad_materials(spec, message):
    with pytest.raises(PrtkitError, match=message):
        material_from_spec(spec)


def test_material_names_and_tables(tmp_path):
    assert material_from_spec("Skin 1") is MEASURED["skin1"]
    f = tmp_path / "wax.toml"
    f.write_text('name = "wax"\nsigma_a = [0.01, 0.02, 0.05]\nsigma_s_prime = 1.5\neta = 1.4\n')
    m = material_from_spec(str(f))
    assert m.name == "wax" and m.sigma_s_prime.tolist() == [1.5] * 3 and m.eta[0] == 1.4


@pytest.mark.parametrize("alpha, eta", [(0.999, 1.5), (0.9, 1.3), (0.6, 1.0)])
def test_single_scattering_matches_monte_carlo(alpha, eta):
    """R_1 (quadrature) against photons that leave a half-space after exactly one isotropic scattering event:
    cosine-distributed incidence, Fresnel entry, exponential depth, isotropic turn, attenuation to the surface,
    Fresnel exit with total internal reflection (2e6 photons: ~0.5% standard error)."""
    from prtkit.bake.subsurface.dipole import fresnel_dielectric, single_scattering_albedo

    rng = np.random.default_rng(1)
    n = 2_000_000
    mu = np.sqrt(rng.random(n))                                   # cosine-weighted outside cosine
    enters = rng.random(n) >= fresnel_dielectric(mu, eta)
    m_i = np.sqrt(1 - (1 - mu ** 2) / eta ** 2)
    z = -np.log(rng.random(n)) * m_i                             # depth of the first event
    scatters = rng.random(n) < alpha
    m_o = rng.uniform(-1, 1, n)                                   # isotropic: upward when negative
    up = m_o < 0
    reaches = rng.random(n) < np.exp(-z / np.maximum(-m_o, 1e-12))
    sin_out2 = eta ** 2 * (1 - m_o ** 2)
    out_cos = np.sqrt(np.clip(1 - sin_out2, 0, 1))
    leaves = (sin_out2 < 1) & (rng.random(n) >= fresnel_dielectric(out_cos, eta))
    mc = np.mean(enters & scatters & up & reaches & leaves)
    r1 = float(single_scattering_albedo(alpha, eta))
    assert abs(mc - r1) < 4 * np.sqrt(r1 * (1 - r1) / n) + 1e-4, (mc, r1)
