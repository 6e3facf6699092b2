"""LDPRT fitting against independent references: R&H's irradiance, exact zonal functions, rotations, finite
differences, SciPy's BFGS and the linear-algebra facts the talk states."""

import json

import numpy as np
import pytest
from .conftest import random_transfer, sphere_prt

from prtkit.errors import PrtkitError
from prtkit.ldprt.evaluate import full_radiance
from prtkit.ldprt.fit import FitSettings, fit_ldprt, fit_transfer, relative_rms
from prtkit.ldprt.lobes import fit_axes, fit_axes_scipy, lobe_objective, lobes_to_sh
from prtkit.ldprt.zhfit import band_scale, single_lobe
from prtkit.sh import clamped_cosine_zh, eval_sh, rotate_sh_batch, zh_to_sh
from prtkit.sh.rotation import euler_to_matrix


def unit(v):
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def test_clamped_cosine_transfer_gives_rh_band_factors_and_irradiance(data_dir):
    """Unshadowed diffuse transfer t = zh_to_sh(h, n) / pi: the closed-form lobe recovers h, so s_l z_l pi are
    R&H's A_l = {pi, 2 pi / 3, pi / 4}, and the LDPRT exit radiance under Grace Cathedral is R&H's eq. 13."""
    h = clamped_cosine_zh(3)
    prt = sphere_prt(lambda n: zh_to_sh(h, n)[:, None, :] / np.pi, order=3)
    model = fit_ldprt(prt, FitSettings(lobes=1))
    z = model.zh[:, 0, 0].astype(np.float64) * np.pi
    A = band_scale(3) * z
    assert np.allclose(A, [np.pi, 2 * np.pi / 3, np.pi / 4], rtol=2e-3)       # half floats: ~5e-4 relative
    table = json.loads((data_dir / "ramamoorthi2001_sh9.json").read_text())
    names = table["coefficient_order"]
    L = np.array([table["table_high_precision"]["grace_cathedral"][k] for k in names])
    ours = L * np.array([1, -1, 1, -1, 1, -1, 1, -1, 1])[:, None]              # their basis has no CS phase
    rad = full_radiance(model, ours)
    x, y, zc = (prt.normals[:, i:i + 1].astype(np.float64) for i in range(3))
    c1, c2, c3, c4, c5 = (table["irradiance"]["constants"][k] for k in ("c1", "c2", "c3", "c4", "c5"))
    Lc = dict(zip(names, L))
    E = (c1 * Lc["L22"] * (x * x - y * y) + c3 * Lc["L20"] * zc * zc + c4 * Lc["L00"] - c5 * Lc["L20"]
         + 2 * c1 * (Lc["L2m2"] * x * y + Lc["L21"] * x * zc + Lc["L2m1"] * y * zc)
         + 2 * c2 * (Lc["L11"] * x + Lc["L1m1"] * y + Lc["L10"] * zc))
    assert np.abs(rad - E / np.pi).max() / (E / np.pi).max() < 2e-3


@pytest.mark.parametrize("c", [1, 3])
def test_rotated_zonal_vector_is_recovered(c):
    rng = np.random.default_rng(3)
    order, k = 8, 50
    axes = unit(rng.standard_normal((k, 3)))
    z = rng.standard_normal((k, c, order))
    z[:, :, 1] = np.abs(z[:, :, 1]) + 0.1                       # z_1 > 0: the linear axis is +a, not -a
    t = np.stack([np.stack([zh_to_sh(z[p, ch], axes[p]) for ch in range(c)]) for p in range(k)])
    a_fit, z_fit, err = single_lobe(t)
    assert np.abs(a_fit - axes).max() < 1e-6
    assert np.abs(z_fit - z).max() < 1e-6
    assert err.max() < 1e-12
    # the optimised axis starts there and stays (it is the global minimum, error 0)
    a_opt, zh, _, _ = fit_transfer(t, FitSettings(lobes=1, optimise_axis=True))
    assert np.abs(np.abs(np.einsum("pj,pj->p", a_opt[:, 0], axes)) - 1).max() < 1e-9
    assert relative_rms(t, lobes_to_sh(a_opt, zh)) < 1e-6


def test_fit_is_rotation_invariant():
    """Fit of R t equals R applied to the fit of t (two lobes plus noise: a well-posed minimum)."""
    rng = np.random.default_rng(5)
    order, k = 6, 40
    a = unit(rng.standard_normal((k, 2, 3)))
    z = rng.standard_normal((k, 2, 1, order)) + 1.0
    t = lobes_to_sh(a, z) + 0.01 * random_transfer(k, 1, order, seed=6)
    R = np.stack([euler_to_matrix(*rng.uniform(-180, 180, 3)) for _ in range(k)])
    tR = rotate_sh_batch(t, R)
    s = FitSettings(lobes=2)
    a1, z1, _, _ = fit_transfer(t, s)
    a2, z2, _, _ = fit_transfer(tR, s)
    fit_then_rotate = rotate_sh_batch(lobes_to_sh(a1, z1), R)
    assert relative_rms(fit_then_rotate, lobes_to_sh(a2, z2)) < 1e-5
    # single lobe, closed form and optimised
    for s in (FitSettings(lobes=1), FitSettings(lobes=1, optimise_axis=True)):
        a1, z1, _, _ = fit_transfer(t, s)
        a2, z2, _, _ = fit_transfer(tR, s)
        assert relative_rms(rotate_sh_batch(lobes_to_sh(a1, z1), R), lobes_to_sh(a2, z2)) < 1e-5


@pytest.mark.parametrize("bands,lam", [(None, 0.0), (None, 0.05), ([2, 3, 4], 0.0)])
def test_analytic_gradient_matches_finite_differences(bands, lam):
    t = random_transfer(6, 3, 5, seed=7)
    d = np.random.default_rng(8).standard_normal((6, 3, 3))
    f, g, _ = lobe_objective(t, d, bands, lam)
    h = 1e-6
    fd = np.zeros_like(g)
    for k in range(3):
        for j in range(3):
            e = np.zeros_like(d)
            e[:, k, j] = h
            fd[:, k, j] = (lobe_objective(t, d + e, bands, lam, grad=False)[0]
                           - lobe_objective(t, d - e, bands, lam, grad=False)[0]) / (2 * h)
    assert np.abs(g - fd).max() < 1e-6 * (1 + np.abs(g).max())


def test_batched_bfgs_reaches_scipy_bfgs_minimum():
    """One lobe from the linear axis: both BFGS reach the same minimum. Two lobes: SciPy's BFGS, started where
    the batched one stopped, finds nothing lower (it stopped at a true local minimum)."""
    from prtkit.ldprt.zhfit import linear_axis

    t = random_transfer(8, 1, 6, seed=9)
    a0 = linear_axis(t)[:, None]
    _, f, _ = fit_axes(t, a0, max_iter=200)
    for p in range(8):
        _, f_sp = fit_axes_scipy(t[p], a0[p])
        assert abs(f[p] - f_sp) <= 1e-8 * f_sp
    a0 = unit(np.random.default_rng(10).standard_normal((8, 2, 3)))
    a, f, _ = fit_axes(t, a0, max_iter=200)
    for p in range(8):
        _, f_sp = fit_axes_scipy(t[p], a[p])
        assert f_sp >= f[p] * (1 - 1e-8)


def test_three_axes_off_a_great_circle_represent_the_linears_exactly():
    rng = np.random.default_rng(11)
    t = np.zeros((20, 1, 4))
    t[:, 0, 1:] = rng.standard_normal((20, 3))
    axes = unit(rng.standard_normal((20, 3, 3)))               # three random axes: not coplanar (a.s.)
    f, _, z = lobe_objective(t, axes, bands=[1])
    assert f.max() < 1e-18 * 0 + 1e-10 * (t ** 2).sum(-1).max()
    assert np.allclose(lobes_to_sh(axes, z), t, atol=1e-6)
    on_circle = unit(np.concatenate([rng.standard_normal((20, 3, 2)), np.zeros((20, 3, 1))], axis=2))  # z = 0
    t[:, 0, 2] = 1.0                                           # t_10 ~ z: outside their plane
    assert lobe_objective(t, on_circle, bands=[1])[0].min() > 0.5


def test_explicit_linears_make_bands_0_and_1_exact():
    t = random_transfer(30, 3, 6, seed=12)
    for lobes in (1, 3):
        a, z, lin, _ = fit_transfer(t, FitSettings(lobes=lobes, explicit_linear=True))
        rec = lobes_to_sh(a, z)
        rec[..., :4] += lin
        assert np.abs(rec[..., :4] - t[..., :4]).max() < 1e-12
    prt = sphere_prt(lambda n: random_transfer(len(n), 1, 4, seed=13), order=4)
    model = fit_ldprt(prt, FitSettings(lobes=2, explicit_linear=True))
    # through the file's tangent frames and half floats: exact up to float16 rounding
    assert np.abs(model.transfer()[..., :4] - prt.transfer[..., :4]).max() < 2e-3 * np.abs(prt.transfer).max()


def test_optimised_axis_never_worse_and_more_lobes_fit_better():
    t = random_transfer(300, 1, 6, seed=14)
    errs = []
    for s in (FitSettings(1), FitSettings(1, optimise_axis=True), FitSettings(2), FitSettings(3),
              FitSettings(4)):
        a, z, _, _ = fit_transfer(t, s)
        errs.append(((t - lobes_to_sh(a, z)) ** 2).sum(axis=(1, 2)))
    assert np.all(errs[1] <= errs[0] * (1 + 1e-12))            # per sample, not only on average
    totals = [e.sum() for e in errs]
    assert totals[1] < totals[0] and totals[2] < totals[1] and totals[3] < totals[2] and totals[4] < totals[3]


def test_regularised_fit_survives_half_floats():
    """Three lobes on smooth random transfer: the plain fit uses nearly parallel lobes with large cancelling
    coefficients (|z| ~ 500) that half floats break; the ridge fit keeps them small and loses nothing."""
    prt = sphere_prt(lambda n: random_transfer(len(n), 1, 6, seed=1, decay=1.0), order=6)
    plain = fit_ldprt(prt, FitSettings(lobes=3))
    ridge = fit_ldprt(prt, FitSettings(lobes=3, regularise=True))
    p, r = plain.metadata["fit"], ridge.metadata["fit"]
    assert np.abs(plain.zh.astype(np.float64)).max() > 50 > 10 > np.abs(ridge.zh.astype(np.float64)).max()
    assert p["rel_rms_half"] > 1.03 * p["rel_rms"]
    assert r["rel_rms_half"] < 1.001 * r["rel_rms"] and r["rel_rms_half"] < p["rel_rms_half"]


def test_bad_fits_raise():
    prt = sphere_prt(lambda n: 1e6 * random_transfer(len(n), 1, 4, seed=17), order=4)
    with pytest.raises(PrtkitError, match="half floats"):
        fit_ldprt(prt, FitSettings(lobes=1))
    with pytest.raises(PrtkitError, match="lobes"):
        fit_ldprt(prt, FitSettings(lobes=5))
    with pytest.raises(PrtkitError, match="order"):
        fit_ldprt(sphere_prt(lambda n: np.ones((len(n), 1, 1)), order=1), FitSettings())


def test_sanity_of_eval_against_zh_to_sh():
    """lobes_to_sh is eq. (1): the same as prtkit.sh.zh_to_sh lobe by lobe."""
    rng = np.random.default_rng(18)
    a = unit(rng.standard_normal((4, 2, 3)))
    z = rng.standard_normal((4, 2, 1, 5))
    ref = np.stack([sum(zh_to_sh(z[p, k, 0], a[p, k]) for k in range(2)) for p in range(4)])[:, None]
    assert np.allclose(lobes_to_sh(a, z), ref)
    assert np.allclose(eval_sh(a[0, 0], 5)[0], 1 / np.sqrt(4 * np.pi))


def test_restarts_skipped_only_where_the_first_fit_is_already_good():
    """Samples whose first joint fit leaves < restart_tol of their energy skip the extra starts: they keep
    exactly the one-start result, the others exactly the all-restart result (the jitter does not depend on
    which samples restart)."""
    from prtkit.ldprt.lobes import fit_lobes

    t = random_transfer(300, 1, 5, seed=7, decay=0.8)
    t[:150, 0, 0] += 3.0                                         # a large DC term: these fit well at once
    _, _, f1, _ = fit_lobes(t, 2, starts=1)
    _, _, f_all, _ = fit_lobes(t, 2, starts=3, restart_tol=0.0)
    _, _, f_tol, _ = fit_lobes(t, 2, starts=3, restart_tol=1e-3)
    good = f1 <= 1e-3 * (t ** 2).sum(axis=(1, 2))
    assert 0 < good.sum() < len(t)
    assert np.array_equal(f_tol[good], f1[good]) and np.array_equal(f_tol[~good], f_all[~good])
    assert np.all(f_all <= f1 + 1e-15)
