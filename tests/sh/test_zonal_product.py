"""Zonal harmonics, Funk-Hecke convolution and SH products against quadrature of the definitions."""

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.special import eval_legendre

from prtkit.errors import PrtkitError
from prtkit.sh import (
    clamped_cosine_zh, convolve, eval_sh, gaunt_table, irradiance_from_radiance, lambertian_band_factors,
    product_matrix, project_function, project_zonal, sh_add, sh_dot, sh_product, sh_scale, sphere_quadrature,
    zh_to_sh,
)


def test_lambertian_band_factors_are_ramamoorthi_hanrahan():
    a = lambertian_band_factors(7)
    assert np.allclose(a[:3], [np.pi, 2 * np.pi / 3, np.pi / 4], rtol=0, atol=1e-14)
    assert abs(a[3]) < 1e-15 and np.isclose(a[4], -np.pi / 24) and np.isclose(a[6], np.pi / 64)


def test_project_zonal_against_scipy_quad():
    z = project_zonal(lambda t: np.exp(3 * t), 8)
    for l in range(8):
        ref = 2 * np.pi * quad(lambda t: np.exp(3 * t) * np.sqrt((2 * l + 1) / (4 * np.pi))
                               * eval_legendre(l, t), -1, 1, epsabs=1e-14)[0]
        assert abs(z[l] - ref) < 1e-12 * max(1.0, abs(ref))
    assert np.abs(project_zonal(lambda t: np.maximum(t, 0.0), 10) - clamped_cosine_zh(10)).max() < 1e-14
    two = project_zonal(lambda t: np.stack([t, 2 * t], axis=1), 3)
    assert two.shape == (3, 2) and np.allclose(two[:, 1], 2 * two[:, 0])


def test_zh_to_sh_equals_projection_of_the_tilted_function():
    axis = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    h = lambda t: np.exp(2 * t)
    order = 6
    ref = project_function(lambda d: h(d @ axis), order, degree=60)
    assert np.abs(zh_to_sh(project_zonal(h, order), axis) - ref).max() < 1e-10


def test_convolution_is_the_kernel_integral():
    # (h * f)(n) = int h(n . w) f(w) dw, checked at a few normals by direct quadrature (Funk-Hecke)
    order = 5
    f = np.random.default_rng(0).normal(size=order * order)
    d, w = sphere_quadrature(60)
    fvals = eval_sh(d, order) @ f
    h = lambda t: np.exp(2 * t)
    conv = convolve(f, project_zonal(h, order))
    for n in np.array([[0, 0, 1.0], [0.6, 0.8, 0], [-0.36, 0.48, 0.8]]):
        direct = np.sum(w * h(d @ n) * fvals)
        assert abs(eval_sh(n, order) @ conv - direct) < 1e-9


def test_irradiance_of_a_directional_lobe_matches_the_cosine_integral():
    # E(n) = int max(n.w, 0) f(w) dw is exact for band-limited f (Funk-Hecke); the tolerance is for the
    # product-grid quadrature of the kinked integrand
    order = 3
    f = np.random.default_rng(1).normal(size=(9, 3))
    d, w = sphere_quadrature(200)
    fv = eval_sh(d, order) @ f
    e = irradiance_from_radiance(f)
    for n in np.array([[0, 1.0, 0], [0.6, 0, 0.8]]):
        direct = (w * np.maximum(d @ n, 0))[None, :] @ fv
        assert np.abs(eval_sh(n, order) @ e - direct[0]).max() < 2e-3   # clamped cosine is not band-limited


@pytest.mark.parametrize("orders", [(3, 3, 3), (4, 2, 5), (6, 6, 6)])
def test_product_against_quadrature_of_the_pointwise_product(orders):
    of, og, oo = orders
    rng = np.random.default_rng(sum(orders))
    f, g = rng.normal(size=(of * of, 3)), rng.normal(size=(og * og, 3))
    d, w = sphere_quadrature(of + og + oo)
    y = lambda o: eval_sh(d, o)
    ref = y(oo).T @ (w[:, None] * (y(of) @ f) * (y(og) @ g))
    assert np.abs(sh_product(f, g, oo) - ref).max() < 1e-12
    ref1 = y(oo).T @ (w * (y(of) @ f[:, 0]) * (y(og) @ g[:, 0]))
    assert np.abs(sh_product(f[:, 0], g[:, 0], oo) - ref1).max() < 1e-12


def test_product_matrix_and_gaunt_symmetry():
    f = np.random.default_rng(2).normal(size=16)
    g = np.random.default_rng(3).normal(size=25)
    M = product_matrix(f, 5)
    assert np.abs(M @ g - sh_product(f, g, 5)).max() < 1e-13
    assert np.abs(M - M.T).max() < 1e-14
    t = gaunt_table(3, 3, 3)
    assert np.isclose(t.value[(t.i == 0) & (t.j == 0) & (t.k == 0)][0], 1 / np.sqrt(4 * np.pi))
    assert t.value.size < 0.3 * 9 ** 3       # sparse


def test_dot_add_scale():
    a = np.random.default_rng(4).normal(size=(9, 3))
    b = np.random.default_rng(5).normal(size=(9, 3))
    d, w = sphere_quadrature(4)
    y = eval_sh(d, 3)
    assert np.allclose(sh_dot(a, b), (w[:, None] * (y @ a) * (y @ b)).sum(0))   # Parseval
    assert np.allclose(sh_add(a[:4], b), np.concatenate([a[:4] + b[:4], b[4:]]))
    assert np.allclose(sh_scale(a, [1, 2, 3])[:, 2], 3 * a[:, 2])
    with pytest.raises(PrtkitError):
        sh_scale(a, [1, 2])
    with pytest.raises(PrtkitError, match="square"):
        sh_product(np.ones(5), np.ones(4))


def test_layouts_of_convolve_and_irradiance():
    a = lambertian_band_factors(2)[[0, 1, 1, 1]]
    one = np.ones((4, 1))                                    # single-channel lighting, SH axis first
    assert np.allclose(irradiance_from_radiance(one)[:, 0], a)
    transfer = np.ones((5, 3, 4))                            # transfer layout, SH axis last
    assert np.allclose(irradiance_from_radiance(transfer), a)
    assert np.allclose(convolve(np.ones((4, 4)), clamped_cosine_zh(2), axis=1), a[None, :])
    with pytest.raises(PrtkitError, match="order"):
        convolve(np.ones(9), clamped_cosine_zh(2))
