"""Wedge transport (params/wedge.py) against independent references: the slab simulation (a separate code path)
as the tilt goes to 0, the analytic ballistic beam and energy balance, the analytic single-scattering slab where
the wedge is locally a slab."""

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.params.slab import simulate_slab, single_scattering
from prtkit.params.wedge import local_slab_prediction, simulate_wedge


@pytest.mark.parametrize("beta", [0.0, 0.2])
def test_vanishing_tilt_is_the_slab(beta):
    """Bins far from the open ends of a (nearly) parallel wedge give the slab's T and T_1 at mu_i = 1."""
    n = 400_000
    r = simulate_wedge(1.0, beta, 0.9, (-10.0, 10.0), 10, n, seed=5)
    s = simulate_slab([1.0], 1.0, 0.9, photons=n, seed=6)
    mid = np.abs(r.centres) < 5                       # 5 optical depths from either end: no lateral loss
    n_mid = n * mid.mean()
    for wedge, slab in ((r.T[mid].mean(), s.T[0]), (r.T1[mid].mean(), s.T1[0])):
        sigma = np.sqrt(slab * (1 - slab) / n_mid) + np.sqrt(slab * (1 - slab) / n)
        assert abs(wedge - slab) < 5 * sigma, (wedge, slab)
    assert abs(s.T1[0] - single_scattering([1.0], 1.0, 0.9)[0][0]) < 0.003


def test_energy_balance_and_ballistic_beam():
    """Without absorption all the power leaves (front, back, open ends, unscattered); the unscattered part is
    the mean of e^(-t(x)) over the lit range, (e^(-t0) - e^(-t1)) / (t1 - t0), and the bins hold the front."""
    beta, x0, x1, n = 20.0, -2.0, 6.0, 200_000
    r = simulate_wedge(1.0, beta, 1.0, (x0, x1), 16, n, seed=7)
    assert abs(r.front + r.back + r.ends + r.ballistic - 1.0) < 1e-9
    assert r.ends > 0.01                                     # the open ends carry a share: it is counted
    tb = np.tan(np.radians(beta))
    t0, t1 = 1.0 + x0 * tb, 1.0 + x1 * tb
    ballistic = (np.exp(-t0) - np.exp(-t1)) / (t1 - t0)
    assert abs(r.ballistic - ballistic) < 5 * np.sqrt(ballistic * (1 - ballistic) / n)
    dx = (x1 - x0) / 16
    assert abs(np.sum(r.T) * dx / (x1 - x0) - r.front) < 1e-9
    assert np.allclose(r.thickness, 1.0 + r.centres * tb)


def test_apex_clips_the_range():
    r = simulate_wedge(1.0, 45.0, 0.5, (-5.0, 1.0), 4, 2000)
    assert r.edges[0] == pytest.approx(-1.0) and r.thickness[0] == pytest.approx(0.25)


def test_single_scattering_is_the_local_slab_up_to_the_tilt():
    """Exactly-once-scattered light near x = 0 against the analytic slab T_1 at the local thickness. The tilt
    removes light (downward paths toward the thin side cross the back face): measured deficit about
    0.16 tan^2(beta) at tau0 = 1, alpha 0.9 (0.6% at 10 deg, 1.9% at 20, 5.4% at 30, 2M photons): second order.
    At 5 deg it is within noise; at 30 deg it is there and of that size."""
    n = 600_000
    for beta, lo, hi in ((5.0, -0.01, 0.01), (30.0, -0.09, -0.025)):
        r = simulate_wedge(1.0, beta, 0.9, (-3.0, 3.0), 12, n, seed=8)   # ends >= 2.4 away: no lateral loss
        sel = np.abs(r.centres) < 0.6
        ref = np.array([single_scattering([1.0], t, 0.9)[0][0] for t in r.thickness[sel]])
        rel = r.T1[sel].sum() / ref.sum() - 1.0
        sigma = np.sqrt(0.9 * (1 - ref.mean()) / (ref.mean() * n * sel.mean()))
        assert lo - 5 * sigma < rel < hi + 5 * sigma, (beta, rel, sigma)


def test_model_holds_at_small_tilt_and_overpredicts_at_large():
    """The one-parameter model (slab T at the local thickness) against the wedge's exit (docs/params.md)."""
    errs = []
    for beta in (5.0, 30.0):
        tb = np.tan(np.radians(beta))
        r = simulate_wedge(2.0, beta, 0.95, (-2.0 / tb, 6.0 / tb), 16, 600_000, seed=9)
        sel = (r.thickness > 1.0) & (r.thickness < 3.5)
        model = local_slab_prediction(r, 0.95, photons=40_000, nodes=2)
        errs.append(np.mean(r.T[sel] / model[sel]) - 1.0)
    assert abs(errs[0]) < 0.03 and errs[1] < -0.05, errs     # noise about 0.006; at 30 deg about -0.11


def test_wedge_input_is_checked():
    with pytest.raises(PrtkitError, match="angle"):
        simulate_wedge(1.0, 85.0, 0.5)
    with pytest.raises(PrtkitError, match="tau0"):
        simulate_wedge(0.0, 5.0, 0.5)
    with pytest.raises(PrtkitError, match="x_range"):
        simulate_wedge(1.0, 10.0, 0.5, (-20.0, -10.0))      # all beyond the apex
    with pytest.raises(PrtkitError, match="albedo"):
        simulate_wedge(1.0, 10.0, 1.5)
