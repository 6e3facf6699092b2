"""SH basis: orthonormality, hand-written low bands, sphericart, addition theorem, gradients, bad input."""

import numpy as np
import pytest
import sphericart
from scipy.special import eval_legendre

from prtkit.errors import PrtkitError
from prtkit.sh import MAX_ORDER, eval_sh, eval_sh_grad, sphere_quadrature
from prtkit.sh.basis import eval_sh_numpy


def _random_dirs(n, seed=0):
    d = np.random.default_rng(seed).normal(size=(n, 3))
    return d / np.linalg.norm(d, axis=1, keepdims=True)


@pytest.mark.parametrize("order", [1, 2, 5, 13, 30])
def test_orthonormal_by_exact_quadrature(order):
    d, w = sphere_quadrature(2 * (order - 1))
    y = eval_sh(d, order)
    gram = y.T @ (w[:, None] * y)
    assert np.abs(gram - np.eye(order * order)).max() < 1e-10


def test_bands_0_to_2_match_the_published_constants():
    # DirectXMath XMSHEvalDirection / Sloan "Stupid SH Tricks" constants, Condon-Shortley phase included
    d = _random_dirs(50)
    x, y, z = d.T
    ref = np.stack([
        np.full_like(x, 0.28209479177387814), -0.4886025119029199 * y, 0.4886025119029199 * z,
        -0.4886025119029199 * x, 1.0925484305920792 * x * y, -1.0925484305920792 * y * z,
        0.31539156525252005 * (3 * z * z - 1), -1.0925484305920792 * x * z, 0.5462742152960396 * (x * x - y * y),
    ], axis=1)
    assert np.abs(eval_sh(d, 3) - ref).max() < 1e-14


def test_worked_example_of_the_docs():
    v = eval_sh([0.6, 0.8, 0.0], 3)
    ref = [0.2820948, -0.3908820, 0.0, -0.2931615, 0.5244232, 0.0, -0.3153916, 0.0, -0.1529568]
    assert np.allclose(v, ref, atol=5e-8)


@pytest.mark.parametrize("order", [6, 16])
def test_against_sphericart_with_the_condon_shortley_sign(order):
    d = _random_dirs(500, seed=1)
    ref = sphericart.SphericalHarmonics(order - 1).compute(d)    # no CS phase: Y_sc = (-1)^m Y_ours
    l = np.repeat(np.arange(order), 2 * np.arange(order) + 1)
    m = np.arange(order * order) - l * l - l
    assert np.abs(eval_sh(d, order) - ref * (-1.0) ** m).max() < 1e-12


def test_addition_theorem_against_scipy_legendre():
    a, b = _random_dirs(40, seed=2), _random_dirs(40, seed=3)
    order = 25
    ya, yb = eval_sh(a, order), eval_sh(b, order)
    cos = np.sum(a * b, axis=1)
    for l in (0, 1, 2, 7, 24):
        s = slice(l * l, (l + 1) ** 2)
        lhs = np.sum(ya[:, s] * yb[:, s], axis=1)
        rhs = (2 * l + 1) / (4 * np.pi) * eval_legendre(l, cos)
        assert np.abs(lhs - rhs).max() < 1e-12


def test_zonal_terms_are_legendre_polynomials():
    d = _random_dirs(30, seed=4)
    y = eval_sh(d, 12)
    for l in range(12):
        ref = np.sqrt((2 * l + 1) / (4 * np.pi)) * eval_legendre(l, d[:, 2])
        assert np.abs(y[:, l * l + l] - ref).max() < 1e-13


def test_poles_and_high_order_stay_finite_and_match_the_reference():
    d = np.array([[0, 0, 1.0], [0, 0, -1.0], [1e-12, 0, 1.0], [1, 0, 0]])
    y = eval_sh(d, MAX_ORDER)
    assert np.all(np.isfinite(y))
    u = d / np.linalg.norm(d, axis=1, keepdims=True)
    assert np.abs(y - eval_sh_numpy(u, MAX_ORDER)).max() < 1e-10


def test_batch_shapes_float32_and_normalisation():
    d = _random_dirs(24, seed=5).reshape(2, 3, 4, 3)
    y = eval_sh(d * 3.7, 4)
    assert y.shape == (2, 3, 4, 16) and y.dtype == np.float64
    assert np.allclose(y, eval_sh(d, 4))
    y32 = eval_sh(d.astype(np.float32), 4)
    assert y32.dtype == np.float32 and np.abs(y32 - y).max() < 1e-6
    out = np.empty((2, 3, 4, 16))
    assert eval_sh(d, 4, out=out) is out and np.allclose(out, y, rtol=0, atol=1e-14)
    assert eval_sh(np.array([[0, 0, 2]]), 1).tolist() == [[1 / np.sqrt(4 * np.pi)]]   # int input


def test_gradient_against_central_differences():
    d = np.random.default_rng(6).normal(size=(60, 3)) * 1.7    # not unit: gradient of Y(d/|d|)
    order = 9
    v, g = eval_sh_grad(d, order)
    assert np.array_equal(v, eval_sh(d, order))
    h = 1e-6
    fd = np.stack([(eval_sh(d + h * e, order) - eval_sh(d - h * e, order)) / (2 * h) for e in np.eye(3)], -1)
    assert np.abs(g - fd).max() < 1e-6 * np.abs(g).max()
    # tangent to the sphere
    assert np.abs(np.einsum("nkc,nc->nk", g, d)).max() < 1e-12
    v32, g32 = eval_sh_grad(d.astype(np.float32), 3)
    assert g32.dtype == np.float32 and np.abs(g32 - g[:, :9]).max() < 1e-5


def test_gradient_at_the_poles_matches_the_linear_terms():
    _, g = eval_sh_grad([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]], 2)
    c = 0.4886025119029199
    # Y1-1 = -c y, Y11 = -c x: constant gradients; Y10 = c z has no tangent gradient at the poles
    assert np.allclose(g[:, 1], [[0, -c, 0]] * 2) and np.allclose(g[:, 3], [[-c, 0, 0]] * 2)
    assert np.allclose(g[:, 2], 0)


@pytest.mark.parametrize("bad", [[0.0, 0.0, 0.0], [np.nan, 0.0, 1.0], [np.inf, 0.0, 0.0]])
def test_bad_directions_raise(bad):
    with pytest.raises(PrtkitError, match="directions"):
        eval_sh(np.array([[0, 0, 1.0], bad]), 3)
    with pytest.raises(PrtkitError, match="directions"):
        eval_sh_grad(np.array([bad]), 3)


@pytest.mark.parametrize("order", [0, MAX_ORDER + 1, 65, 2.0, 3.5, "3", True, None])
def test_bad_order_raises(order):
    with pytest.raises(PrtkitError, match="order"):
        eval_sh([0, 0, 1.0], order)


def test_bad_shapes_raise():
    with pytest.raises(PrtkitError, match=r"\(\.\.\., 3\)"):
        eval_sh(np.ones((4, 2)), 3)
    with pytest.raises(PrtkitError, match="out"):
        eval_sh(np.ones((4, 3)), 3, out=np.empty((4, 8)))
    with pytest.raises(PrtkitError, match="numeric"):
        eval_sh(np.array([["a", "b", "c"]]), 3)
