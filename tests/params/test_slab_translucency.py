"""Slab transport (Monte Carlo against the analytic single-scattering slab and the subsurface module's
half-space) and the translucency models (fitted against ad-hoc, against a new simulation), inward thickness."""

import numpy as np
import pytest

from prtkit.bake.subsurface.dipole import single_scattering_albedo
from prtkit.errors import PrtkitError
from prtkit.params.slab import simulate_slab, single_scattering
from prtkit.params.thickness import inward_thickness
from prtkit.params.translucency import (TranslucencySettings, adhoc_model, compare_models, fit_translucency,
                                        transfer_function)

MU = np.array([0.15, 0.5, 0.9])


@pytest.mark.parametrize("tau,alpha", [(0.2, 0.95), (1.0, 0.7), (4.0, 0.99)])
def test_single_scattering_matches_the_analytic_slab(tau, alpha):
    """Photons scattered exactly once, through and back, against eqs. (3)-(4) (Hanrahan & Krueger 1993)."""
    n = 100_000
    r = simulate_slab(MU, tau, alpha, photons=n, seed=3)
    T1, R1 = single_scattering(MU, tau, alpha)
    for mc, ref in ((r.T1, T1), (r.R1, R1)):
        sigma = np.sqrt(ref * alpha / n) + 1e-12          # binomial noise of a weight-alpha tally
        assert np.all(np.abs(mc - ref) < 5 * sigma + 1e-4), (mc, ref)


def test_thick_slab_single_scattering_is_the_subsurface_half_space():
    """Diffuse incidence on a thick slab, once scattered and reflected: (2/3)(1 - ln 2) at alpha 1, which the
    subsurface module (prtkit.bake.subsurface.dipole.single_scattering_albedo, eta 1) computes on its own."""
    x, w = np.polynomial.legendre.leggauss(16)
    mu, w = 0.5 * (x + 1), 0.5 * w
    for alpha in (1.0, 0.6):
        _, R1 = single_scattering(mu, 60.0, alpha)
        assert abs(2 * np.sum(w * mu * R1) - float(single_scattering_albedo(alpha, 1.0))) < 1e-6
    r = simulate_slab(mu, 15.0, 1.0, photons=10_000, seed=1)     # e^(-15) is the half-space here
    assert abs(2 * np.sum(w * mu * r.R1) - 2 / 3 * (1 - np.log(2))) < 0.01


def test_energy_is_conserved_without_absorption():
    r = simulate_slab(MU, 1.5, 1.0, photons=50_000, seed=2)
    ballistic = np.exp(-1.5 / MU)
    assert np.allclose(r.T + r.R + ballistic, 1.0, atol=0.01)
    assert np.all(r.T1 < r.T) and np.all(r.R1 < r.R)


def test_slab_input_is_checked():
    with pytest.raises(PrtkitError, match="cosines"):
        simulate_slab([0.0], 1.0, 0.5)
    with pytest.raises(PrtkitError, match="thickness"):
        simulate_slab([0.5], -1.0, 0.5)


@pytest.fixture(scope="module")
def models():
    s = TranslucencySettings(order=6, thickness_range=(0.1, 20.0), thicknesses=10, photons=3000, cosines=12)
    fitted = fit_translucency(s)
    d = fitted.thickness_mm
    mid = np.sqrt(d[1:] * d[:-1])
    return fitted, mid, compare_models([fitted, adhoc_model("skin1", 6, mid)], "skin1", mid, 12, 3000)


def test_fitted_model_is_much_closer_to_simulated_transport_than_the_ad_hoc_one(models):
    _, _, r = models
    floor, fitted, adhoc = r["SH projection of the simulation"][0], r["fitted"][0], r["ad-hoc"][0]
    assert fitted < floor + 0.03            # interpolation between slabs adds little to the SH truncation
    assert adhoc > 4 * fitted


def test_transmission_falls_with_thickness_and_reddens(models):
    """Skin: the scattered light through thick slabs is mostly red (lowest absorption), and beyond the thickness
    of best scattering it falls; the back lobe is the transmitted part."""
    fitted, _, _ = models
    back0 = fitted.back[:, :, 0]
    thick = fitted.thickness_mm > 3.0
    assert np.all(np.diff(back0[thick, 0]) < 0)
    assert np.all(back0[thick, 0] > back0[thick, 2])


def test_transfer_is_two_zonal_lobes_about_the_normal(models):
    """Against the zonal function evaluated directly: t . Y(w) = f(n . w) for random directions."""
    from prtkit.sh import eval_sh

    fitted, _, _ = models
    rng = np.random.default_rng(0)
    n = rng.standard_normal((5, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    d = np.array([0.1, 0.7, 2.0, 9.0, 50.0])
    t = fitted.transfer(n, d)
    w = rng.standard_normal((5, 3))
    w /= np.linalg.norm(w, axis=1, keepdims=True)
    f, b = fitted.lobes(d)
    direct = np.stack([transfer_function(f[i], b[i], np.array([n[i] @ w[i]]))[:, 0] for i in range(5)])
    via_sh = np.einsum("pcn,pn->pc", t, eval_sh(w, 6))
    assert np.allclose(via_sh, direct, atol=1e-12)
    assert np.allclose(fitted.lobes([50.0])[0], fitted.front[-1])       # constant beyond the grid


def test_inward_thickness_of_a_box_is_its_width():
    import trimesh

    box = trimesh.creation.box(extents=(2.0, 0.2, 2.0))
    box = box.subdivide().subdivide()
    v, f = np.asarray(box.vertices), np.asarray(box.faces)
    top = np.abs(v[:, 1] - 0.1) < 1e-9
    inner = top & (np.abs(v[:, 0]) < 0.9) & (np.abs(v[:, 2]) < 0.9)
    n = np.tile([0.0, 1.0, 0.0], (inner.sum(), 1))
    assert np.allclose(inward_thickness(v, f, v[inner], n), 0.2, atol=1e-5)
    assert np.allclose(inward_thickness(v, f, v[inner], n, rays=9), 0.2, atol=1e-5)   # depth along -N
    open_sheet = inward_thickness(v, f[:2], v[inner][:1], n[:1], max_distance=7.0)
    assert open_sheet.tolist() == [7.0]
