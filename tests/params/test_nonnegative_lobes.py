"""Non-negative translucency lobes (prtkit.params.nonnegative): the fitted and ad-hoc models shade the bunny
non-negatively under the demo's back light at every thickness scale and light turn, and the projection is the
L2-nearest non-negative lobe (checked against a general-purpose constrained solver)."""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.params.nonnegative import nonnegative_zh, zonal_minimum
from prtkit.sh import clamped_cosine_zh


def test_nearest_nonnegative_lobe_matches_a_general_qp_solver():
    """eq. (1) solved by SLSQP (the same constraints written out, a different algorithm) for the clamped cosine
    and a random ringing lobe: the same minimiser; an already non-negative lobe is returned unchanged."""
    from scipy.optimize import minimize

    from prtkit.params.nonnegative import NODES, zonal_basis

    x = -np.cos(np.pi * np.arange(NODES) / (NODES - 1))
    A = zonal_basis(x, 6)
    rng = np.random.default_rng(3)
    for z0 in (clamped_cosine_zh(6), np.r_[1.0, 0.3 * rng.standard_normal(5)]):
        assert zonal_minimum(z0) < 0
        qp = minimize(lambda z: np.sum((z - z0) ** 2), z0, jac=lambda z: 2 * (z - z0), method="SLSQP",
                      constraints=[{"type": "ineq", "fun": lambda z: A @ z, "jac": lambda z: A}],
                      options={"ftol": 1e-15, "maxiter": 500})
        z = nonnegative_zh(z0)
        assert zonal_minimum(z) >= 0
        assert qp.success and zonal_minimum(qp.x) > -1e-4 * np.linalg.norm(z0)     # dips between its nodes
        # the same point (to the 1e-6 lift of the constant band), and no farther from z0 than SLSQP's
        assert np.linalg.norm(z - qp.x) < 1e-4 * np.linalg.norm(z0), (z, qp.x)
        assert np.linalg.norm(z - z0) < np.linalg.norm(qp.x - z0) * (1 + 1e-4)
    ok = np.array([1.0, 0.5, 0.1, 0.0, 0.0, 0.0])            # 1 + x/2-ish: positive everywhere
    assert zonal_minimum(ok) > 0 and np.array_equal(nonnegative_zh(ok), ok)


@pytest.fixture(scope="module")
def bunny():
    from prtkit.cli.params_cmd import translucent_inputs, view_direction
    from prtkit.render.camera import orbit

    v, f, n, d = translucent_inputs("bunny", None, None)
    bounds = np.stack([v.min(0), v.max(0)])
    return n[::3], d[::3], view_direction(orbit(0.0, 10.0, bounds=bounds), bounds)     # a third: fast enough


@pytest.mark.parametrize("kind", ["fitted", "ad-hoc", "shipped"])
def test_bunny_under_the_back_light_has_no_negative_radiance(kind, bunny, data_dir):
    """The demo (`prtkit params render skin.prtp --mesh bunny`, `prtkit view`): every vertex's exit radiance is
    >= 0 in every channel at thickness scales 0.1-10 and two turns of the light. The plain order-6 projections
    gave negative red on 14-18% of the vertices (blue-green stains) at scales 0.4-10."""
    from prtkit.params.paramfile import load_params
    from prtkit.params.translucency import TranslucencySettings, adhoc_model, fit_translucency
    from prtkit.render.params import back_light, translucent_radiance

    if kind == "fitted":
        model = fit_translucency(TranslucencySettings(thicknesses=6, photons=2000, cosines=12))
    elif kind == "ad-hoc":
        model = adhoc_model("skin1", 6)
    else:
        model = load_params(data_dir / "params" / "skin1_fitted.prtp")
    n, d, view_dir = bunny
    peak = 0.0
    for scale in (0.1, 0.4, 2.0, 10.0):
        for turn in (0.0, 2.5):
            r = translucent_radiance(model, n, d * scale, back_light(view_dir, model.order, turn))
            peak = max(peak, r.max())
            assert r.min() >= -1e-9 * r.max(), (scale, turn, (r < 0).mean(0), r.min(0))
    assert peak > 0.5                                          # lit: the light reaches the bunny
