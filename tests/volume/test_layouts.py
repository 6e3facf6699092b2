"""Probe layouts: the grid (spacing, budget, memory), trilinear and tetrahedral interpolation, the adaptive
refinement, interpolated irradiance against samples evaluated at the query points, quantisation."""

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.volume import TetLayout, bake_volume, probe_grid, volume_samples
from prtkit.volume.quantize import SCHEMES, quantize_probes
from prtkit.volume.volume import irradiance_from_incident

from .conftest import sky_coeffs


def test_grid_reproduces_linear_functions_and_clamps():
    g = probe_grid([[0, 0, 0], [2, 1, 3]], spacing=0.5)
    f = g.positions() @ [1.0, -2.0, 0.5] + 3
    rng = np.random.default_rng(1)
    q = rng.uniform([0, 0, 0], [2, 1, 3], (200, 3))
    i, w = g.corners(q)
    np.testing.assert_allclose(np.sum(w * f[i], axis=1), q @ [1.0, -2.0, 0.5] + 3, atol=1e-12)
    i, w = g.corners([[-5.0, 0.5, 9.0]])  # outside: clamped onto the box (x = 0, z = 3)
    np.testing.assert_allclose(w[0] @ g.positions()[i[0]], [0.0, 0.5, 3.0])


def test_grid_budget_and_memory_message():
    assert probe_grid([[0, 0, 0], [10, 3, 5]], probes=500).n <= 500
    with pytest.raises(PrtkitError, match=r"gives 1,030,301 probes .* at most 1,000 fit in memory"):
        probe_grid([[0, 0, 0], [1, 1, 1]], spacing=0.01, bytes_per_probe=1000, memory=1_000_000)
    with pytest.raises(PrtkitError, match="exactly one"):
        probe_grid([[0, 0, 0], [1, 1, 1]])


def test_tetrahedra_have_linear_precision():
    rng = np.random.default_rng(2)
    pts = np.concatenate([probe_grid([[0, 0, 0], [1, 1, 1]], spacing=1.0).positions(), rng.uniform(0, 1, (40, 3))])
    lay = TetLayout.from_points(pts)
    q = rng.uniform(-0.2, 1.2, (300, 3))  # some outside: clamped onto the unit box
    i, w = lay.corners(q)
    np.testing.assert_allclose(np.einsum("qk,qkj->qj", w, pts[i]), np.clip(q, 0, 1), atol=1e-9)
    assert np.all(w >= 0)


def test_interpolated_irradiance_converges_to_samples(disk_exitance):
    """Irradiance interpolated from the grid at random points against the sample taken at those points (same
    rays): the error falls as the spacing halves (trilinear: O(h^2) until the estimator's noise floor; measured
    3.0x from 0.8 to 0.4, 2.1x from 0.4 to 0.2 at 1024 rays)."""
    light = sky_coeffs(3)
    rng = np.random.default_rng(4)
    q = rng.uniform([-0.8, 0.2, -0.8], [0.8, 1.0, 0.8], (150, 3))
    nrm = rng.normal(size=(150, 3))
    truth = irradiance_from_incident(volume_samples(disk_exitance, q, 3, 3, 1024, progress=False).radiance(light),
                                     nrm)
    errs = []
    for h in (0.8, 0.4):
        vol = bake_volume(None, exitance=disk_exitance, bounds=((-0.8, 0.2, -0.8), (0.8, 1.0, 0.8)), spacing=h,
                          rays=1024, progress=False)
        e = vol.irradiance_at(q, nrm, light, visibility=False)
        errs.append(np.sqrt(np.mean((e - truth) ** 2) / np.mean(truth ** 2)))
    assert errs[0] < 0.05 and errs[1] < errs[0] / 2.5, errs


def test_adaptive_layout_refines_near_the_disk(disk_exitance):
    b = ((-1.2, 0.05, -1.2), (1.2, 2.45, 1.2))
    grid = bake_volume(None, exitance=disk_exitance, bounds=b, spacing=0.6, rays=256, progress=False)
    ada = bake_volume(None, exitance=disk_exitance, bounds=b, spacing=0.6, rays=256, adaptive=True, progress=False)
    assert isinstance(ada.layout, TetLayout) and ada.samples.n > grid.samples.n
    extra = ada.samples.positions[grid.samples.n:]
    assert np.median(extra[:, 1]) < 1.0  # the new probes sit near the disk (y = 0), not in the open sky above
    light = sky_coeffs(3)
    rng = np.random.default_rng(5)
    q = rng.uniform(b[0], b[1], (100, 3))
    q[:, 1] = rng.uniform(0.05, 0.6, 100)
    nrm = np.tile([0.0, 1.0, 0.0], (100, 1))
    truth = irradiance_from_incident(volume_samples(disk_exitance, q, 3, 3, 256, progress=False).radiance(light),
                                     nrm)

    def err(v):
        e = v.irradiance_at(q, nrm, light, visibility=False)
        return np.sqrt(np.mean((e - truth) ** 2) / np.mean(truth ** 2))

    assert err(ada) < 0.8 * err(grid)


@pytest.mark.parametrize("k", [4, 9])
def test_quantisation_errors_are_bounded(k):
    rng = np.random.default_rng(6)
    d = rng.normal(size=(64, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    from prtkit.sh import eval_sh

    # non-negative radiance: a sum of positive lobes, projected
    sh = np.stack([eval_sh(d[i * 4:(i + 1) * 4], 3).sum(axis=0) for i in range(16)])[:, :k, None] * [1, 0.7, 0.4]
    sh[:, 0] += 2.0
    for scheme in SCHEMES:
        r = quantize_probes(sh, scheme)
        err = np.abs(r - sh).max() / np.abs(sh[:, 0]).max()
        assert err < {"float32": 1e-6, "float16": 1e-3, "ratio8": 0.02, "ratio8-luma": 0.5}[scheme], (scheme, err)
