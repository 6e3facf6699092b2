"""Analytic lights against quadrature of their definitions and against DirectXMath's normalisation."""

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.lighting import cone_light, directional_light, eval_sh_lighting, hemisphere_light, spherical_light


def frame(a):
    a = np.asarray(a, float) / np.linalg.norm(a)
    t = np.cross(a, [1.0, 0, 0] if abs(a[0]) < 0.9 else [0, 1.0, 0])
    t /= np.linalg.norm(t)
    return t, np.cross(a, t), a


def cap_quadrature(axis, z0, n_mu=64, n_phi=128):
    """Nodes and weights for the cap cos(theta) >= z0 about `axis`: Gauss-Legendre in cos(theta) times equal
    azimuths; exact for spherical polynomials of degree < min(2 n_mu, n_phi)."""
    x, wx = np.polynomial.legendre.leggauss(n_mu)
    mu = z0 + (1 - z0) * (x + 1) / 2
    wmu = wx * (1 - z0) / 2
    phi = (np.arange(n_phi) + 0.5) * 2 * np.pi / n_phi
    t1, t2, a = frame(axis)
    s = np.sqrt(1 - mu * mu)
    d = (s[:, None, None] * (np.cos(phi)[None, :, None] * t1 + np.sin(phi)[None, :, None] * t2)
         + mu[:, None, None] * a)
    w = np.repeat(wmu, n_phi) * 2 * np.pi / n_phi
    return d.reshape(-1, 3), w


def exit_radiance(coeffs, normal):
    """(1/pi) int_hemisphere L(w) cos(theta) dw of the SH reconstruction, by exact quadrature: no A_l used."""
    d, w = cap_quadrature(normal, 0.0)
    return eval_sh_lighting(coeffs, d).T @ (w * (d @ (np.asarray(normal) / np.linalg.norm(normal)))) / np.pi


def project_by_quadrature(f, d, w, order):
    from prtkit.sh import eval_sh

    return eval_sh(d, order).T @ (w * f)


AXES = [[0, 1, 0], [0.3, -0.5, 0.8], [-1, 0, 0]]


@pytest.mark.parametrize("order", range(2, 9))
def test_directional_light_unit_exit_radiance(order):
    for a in AXES:
        c = directional_light(a, [1.0, 0.5, 2.0], order)
        assert c.shape == (order * order, 3)
        assert np.allclose(exit_radiance(c, a), [1.0, 0.5, 2.0], rtol=1e-10)


def test_directional_light_matches_d3dx_cos_wt_int():
    """DirectXSH.cpp: coefficients = Y(dir) * pi / CosWtInt(order), CosWtInt = 0.75, 1.0625, 1.0625, 0.96875 ..."""
    cos_wt_int = {2: 0.25 + 0.5, 3: 0.25 + 0.5 + 5 / 16, 4: 0.25 + 0.5 + 5 / 16, 5: 0.25 + 0.5 + 5 / 16 - 3 / 32,
                  6: 0.25 + 0.5 + 5 / 16 - 3 / 32}
    from prtkit.sh import eval_sh

    a = np.array([0.2, 0.9, -0.4])
    for order, cw in cos_wt_int.items():
        want = eval_sh(a, order) * np.pi / cw
        assert np.allclose(directional_light(a, 1.0, order)[:, 0], want, rtol=1e-12)


@pytest.mark.parametrize("radius", [0.05, 0.4, 1.2, np.pi / 2, 2.5, np.pi])
def test_cone_light_is_the_projection_of_a_constant_cap(radius):
    order = 7
    for a in AXES[:2]:
        d, w = cap_quadrature(a, np.cos(radius))
        want = project_by_quadrature(np.ones(len(d)), d, w, order)
        got = cone_light(a, radius, [2.0, 1.0, 0.0], order, normalization="none")
        assert np.allclose(got[:, 0], 2 * want, atol=1e-12)
        assert np.allclose(got[:, 2], 0.0)


def test_cone_light_normalisations():
    a = [0.3, -0.5, 0.8]
    for order in (2, 3, 5, 8):
        for radius in (1e-3, 0.3, 1.0, 2.0):
            assert exit_radiance(cone_light(a, radius, 1.0, order), a)[0] == pytest.approx(1.0, rel=1e-10)
        # D3DX: 1 / sin^2(min(r, pi/2)) times the plain cap
        for radius in (0.3, 2.0):
            plain = cone_light(a, radius, 1.0, order, normalization="none")
            d3dx = cone_light(a, radius, 1.0, order, normalization="d3dx")
            assert np.allclose(d3dx, plain / np.sin(min(radius, np.pi / 2)) ** 2, rtol=1e-12)
    # a tiny cone is the directional light (continuity of the "exit" normalisation)
    assert np.allclose(cone_light(a, 1e-3, 1.0, 6), directional_light(a, 1.0, 6), rtol=1e-5)
    assert np.array_equal(cone_light(a, 0.0, 1.0, 6), directional_light(a, 1.0, 6))


def test_hemisphere_light():
    a = np.array([0.1, 1.0, 0.2])
    an = a / np.linalg.norm(a)
    sky, ground = np.array([0.9, 0.8, 1.0]), np.array([0.1, 0.3, 0.0])
    order = 4
    # definition: L(d) = ground + (sky - ground)(1 + d.a)/2, projected by exact quadrature
    d, w = cap_quadrature(a, -1.0)
    blend = (1 + d @ an) / 2
    want = np.stack([project_by_quadrature(ground[k] + (sky[k] - ground[k]) * blend, d, w, order)
                     for k in range(3)], axis=-1)
    assert np.allclose(hemisphere_light(a, sky, ground, order, normalization="none"), want, atol=1e-12)
    for n in (2, 3, 6):
        # "exit": sky 1, ground 0 gives exit radiance 1 facing the sky; D3DX's factor 3/2 gives 5/4
        assert exit_radiance(hemisphere_light(a, 1.0, 0.0, n), a)[0] == pytest.approx(1.0, rel=1e-12)
        assert exit_radiance(hemisphere_light(a, 1.0, 0.0, n, "d3dx"), a)[0] == pytest.approx(1.25, rel=1e-12)
        assert np.allclose(hemisphere_light(a, 1.0, 0.0, n)[4:], 0.0)


def test_spherical_light():
    # a sphere of radius 1 at distance 2 covers the 30-degree cap about its centre, at its radiance
    p = np.array([0.0, 1.2, -1.6])
    d, w = cap_quadrature(p, np.cos(np.arcsin(1.0 / 2.0)))
    want = project_by_quadrature(np.ones(len(d)), d, w, 6)
    assert np.allclose(spherical_light(p, 1.0, [3.0, 3.0, 3.0], 6)[:, 1], 3 * want, atol=1e-12)
    # the origin inside the sphere: light from everywhere
    inside = spherical_light([0.1, 0, 0], 1.0, 1.0, 3)
    assert inside[0, 0] == pytest.approx(2 * np.sqrt(np.pi)) and np.allclose(inside[1:], 0)


def test_bad_light_arguments():
    with pytest.raises(PrtkitError, match="direction"):
        directional_light([0, 0, 0], 1.0, 3)
    with pytest.raises(PrtkitError, match="color"):
        directional_light([0, 1, 0], [1, 2], 3)
    with pytest.raises(PrtkitError, match="radius"):
        cone_light([0, 1, 0], 4.0, 1.0, 3)
    with pytest.raises(PrtkitError, match="normalization"):
        cone_light([0, 1, 0], 0.5, 1.0, 3, normalization="unit")
    with pytest.raises(PrtkitError, match="order"):
        hemisphere_light([0, 1, 0], 1.0, 0.0, 0)
    with pytest.raises(PrtkitError, match="radius"):
        spherical_light([0, 2, 0], -1.0, 1.0, 3)
    with pytest.raises(PrtkitError, match="position"):
        spherical_light([0, np.nan, 0], 1.0, 1.0, 3)


def d3dx_cap_int(angle):
    """DirectXSH.cpp ComputeCapInt (Maple-generated Y_l0 integrals of a unit cap), transcribed for l = 0..5."""
    c, s = np.cos(angle), np.sin(angle)
    sp = np.sqrt(np.pi)
    return np.array([sp * (1 - c), np.sqrt(3) * sp * s * s / 2, -np.sqrt(5) * sp * c * (c * c - 1) / 2,
                     np.sqrt(7) * sp * (-5 / 8 * c ** 4 + 3 / 4 * c ** 2 - 1 / 8),
                     -3 / 8 * sp * c * (7 * c ** 4 - 10 * c ** 2 + 3),
                     np.sqrt(11) * sp * (-21 / 16 * c ** 6 + 35 / 16 * c ** 4 - 15 / 16 * c ** 2 + 1 / 16)])


# fExtraNormFac of DirectXSH.cpp: 2 sqrt(pi), 2/3 sqrt(3 pi), 2/5 sqrt(5 pi), 2/7 sqrt(7 pi), 2/3 sqrt(pi), ...
D3DX_EXTRA = np.array([2 * np.sqrt(np.pi), 2 / 3 * np.sqrt(3 * np.pi), 2 / 5 * np.sqrt(5 * np.pi),
                       2 / 7 * np.sqrt(7 * np.pi), 2 / 3 * np.sqrt(np.pi), 2 / 11 * np.sqrt(11 * np.pi)])


@pytest.mark.parametrize("radius", [0.1, 0.7, 1.5, 2.4])
def test_cone_and_hemisphere_match_d3dx_formulas(radius):
    from prtkit.sh import eval_sh

    a = np.array([0.5, 0.6, -0.62])
    y = eval_sh(a, 6)
    band = np.repeat(np.arange(6), 2 * np.arange(6) + 1)
    want = (d3dx_cap_int(radius) * D3DX_EXTRA)[band] * y / np.sin(min(radius, np.pi / 2)) ** 2
    assert np.allclose(cone_light(a, radius, 1.0, 6, normalization="d3dx")[:, 0], want, rtol=1e-10, atol=1e-12)
    # XMSHEvalHemisphereLight: band 0 = avg 2 sqrt(pi), band 1 = (top - avg) 2 sqrt(pi/3), times 3/2 and the
    # extra factors; higher bands zero
    top, bottom = 0.8, 0.2
    avg = (top + bottom) / 2
    h = np.array([avg * 2 * np.sqrt(np.pi), (top - avg) * 2 * np.sqrt(np.pi / 3)]) * 1.5 * D3DX_EXTRA[:2]
    want_h = np.concatenate([h[band[:4]] * y[:4], np.zeros(5)])
    assert np.allclose(hemisphere_light(a, top, bottom, 3, normalization="d3dx")[:, 0], want_h, rtol=1e-12)
