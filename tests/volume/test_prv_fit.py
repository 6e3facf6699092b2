"""Fitting PRVs to volume samples (prtkit.volume.prv.fit): exact for quadratic fields, error against held-out
volume samples versus trilinear interpolation of the same probes, sparse finer levels, slices, luminance-only
levels, CPCA, lower output order, dynamic sky, .prv round trip."""

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.volume import VolumeSamples, bake_volume, volume_samples
from prtkit.volume.prv import PRVSettings, fit_prv, irradiance_error, transfer_error
from prtkit.volume.prv.store import load_prv, save_prv

from .conftest import sky_coeffs

BOUNDS = ((-1.0, 0.1, -1.0), (1.0, 1.1, 1.0))


def _synthetic(field, spacing=0.2, c=1, ext=(2.0, 1.0, 1.4), order=1):
    axes = [np.arange(0, e + 1e-9, spacing) for e in ext]
    g = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    T = field(g).reshape(len(g), c, order, order)
    return VolumeSamples(g, T.astype(np.float32), order, 1, np.zeros(len(g)), np.zeros((len(g), 1, 1, 2)), 1.0)


def _quadratic(p):
    x, y, z = p.T
    return np.stack([1 + 0.5 * x - y * z + 0.3 * x * x, 2 - z * z + x * y], axis=1)


@pytest.mark.parametrize("levels, coarse", [(1, 4.0), (2, 4.0), (3, 4.0)])
def test_quadratic_fields_are_fitted_exactly_at_any_level_count(levels, coarse):
    vs = _synthetic(lambda p: _quadratic(p)[:, :, None] * [1.0], c=2) if False else \
        _synthetic(lambda p: _quadratic(p)[:, :1])
    prv = fit_prv(vs, levels=levels, coarse=coarse, smoothness=0.0, threshold=0.0, progress=False)
    q = np.random.default_rng(0).uniform(0, [2.0, 1.0, 1.4], (300, 3))
    assert np.abs(prv.transfer_at(q)[:, 0, 0, 0] - _quadratic(q)[:, 0]).max() < 1e-4


def test_a_linear_field_is_kept_by_the_regulariser():
    """The second-difference regulariser has every linear function in its null space: with it on, a linear
    field is still exact, while a sine is smoothed (the fit is not an interpolation)."""
    lin = _synthetic(lambda p: (1 + p @ [0.3, -0.7, 0.2])[:, None])
    prv = fit_prv(lin, levels=1, coarse=2, smoothness=1.0, progress=False)
    q = np.random.default_rng(1).uniform(0, [2.0, 1.0, 1.4], (200, 3))
    assert np.abs(prv.transfer_at(q)[:, 0, 0, 0] - (1 + q @ [0.3, -0.7, 0.2])).max() < 1e-4
    sine = _synthetic(lambda p: np.sin(4 * p[:, :1]))
    prv = fit_prv(sine, levels=1, coarse=2, smoothness=1.0, progress=False)
    assert prv.metadata["fit_error"] > 0.01


@pytest.fixture(scope="module")
def disk_volume(disk_exitance):
    return bake_volume(None, exitance=disk_exitance, spacing=0.2, bounds=BOUNDS, rays=512, progress=False)


@pytest.fixture(scope="module")
def held_out(disk_exitance):
    """Volume samples at random points between the probes (the same rays: the estimator's own value there)."""
    p = np.random.default_rng(7).uniform(BOUNDS[0], BOUNDS[1], (300, 3))
    ref = volume_samples(disk_exitance, p, rays=512, progress=False)
    n = np.random.default_rng(8).normal(size=(len(p), 3))
    return p, ref.transfer, n / np.linalg.norm(n, axis=1, keepdims=True)


def test_fit_error_against_held_out_samples(disk_volume, held_out):
    """A single level at the probe spacing matches trilinear interpolation of the same probes on held-out
    points (the B-spline is smoother, C1); three levels with thresholding keep that accuracy."""
    p, T, n = held_out
    sky = sky_coeffs()
    tri_t = transfer_error(disk_volume, p, T)
    tri_e = irradiance_error(disk_volume, p, T, sky, n)
    one = fit_prv(disk_volume.samples, levels=1, coarse=1, progress=False)
    three = fit_prv(disk_volume.samples, levels=3, coarse=4, threshold=0.01, progress=False)
    for prv in (one, three):
        assert transfer_error(prv, p, T) < 1.15 * tri_t
        assert irradiance_error(prv, p, T, sky, n) < max(1.15 * tri_e, 0.005)
    assert tri_e < 0.02
    coarse_only = fit_prv(disk_volume.samples, levels=1, coarse=4, progress=False)   # the finer levels matter
    assert transfer_error(coarse_only, p, T) > 1.3 * transfer_error(three, p, T)


def test_finer_levels_are_sparse_where_the_residual_is_small(disk_volume):
    dense = fit_prv(disk_volume.samples, levels=3, coarse=4, threshold=0.0, progress=False)
    sparse = fit_prv(disk_volume.samples, levels=3, coarse=4, threshold=0.03, progress=False)
    assert sparse.levels[2].active is not None
    assert sparse.levels[2].rows < 0.8 * dense.levels[2].rows and sparse.nbytes < dense.nbytes
    assert sparse.metadata["fit_error"] < 0.05


def test_slice_reproduces_fields_linear_in_height():
    """One slice plus its explicit derivative out of the slice: exact for T(x, z) + y S(x, z) (S quadratic)."""
    def f(p):
        x, y, z = p.T
        return (1 + x * z + 0.2 * x * x + y * (0.5 - z + x * z))[:, None]

    vs = _synthetic(f)
    prv = fit_prv(vs, levels=2, coarse=4, slice_y=0.6, slab=2.0, smoothness=0.0, threshold=0.0, progress=False)
    assert all(lv.grid.cells[1] == 0 and lv.slope is not None for lv in prv.levels)
    q = np.random.default_rng(3).uniform([0, 0.4, 0], [2.0, 0.8, 1.4], (200, 3))
    t, g = prv.transfer_and_gradient_at(q)
    assert np.abs(t[:, 0, 0, 0] - f(q)[:, 0]).max() < 1e-4
    x, z = q[:, 0], q[:, 2]
    assert np.abs(g[:, 1, 0, 0, 0] - (0.5 - z + x * z)).max() < 1e-4        # the stored derivative


def test_luminance_only_finer_levels(disk_volume, held_out):
    """Finer levels hold one channel (luminance); the coarse level keeps colour."""
    p, T, _ = held_out
    full = fit_prv(disk_volume.samples, levels=3, coarse=4, progress=False)
    luma = fit_prv(disk_volume.samples, levels=3, coarse=4, luma_fine=True, progress=False)
    assert disk_volume.samples.channels == 3
    assert not luma.levels[0].luma and all(lv.luma for lv in luma.levels[1:])
    assert luma.levels[1].coeffs.shape[1] * 3 == full.levels[1].coeffs.shape[1]
    assert luma.nbytes < 0.6 * full.nbytes
    assert transfer_error(luma, p, T) < 1.5 * transfer_error(full, p, T)


def test_pca_of_control_points_and_lower_order(disk_volume, held_out):
    p, T, n = held_out
    sky = sky_coeffs()
    full = fit_prv(disk_volume.samples, levels=2, coarse=2, progress=False)
    pca = fit_prv(disk_volume.samples, levels=2, coarse=2, pca=(4, 6), progress=False)
    assert pca.levels[0].pca is not None and pca.nbytes < 0.5 * full.nbytes
    assert irradiance_error(pca, p, T, sky, n) < irradiance_error(full, p, T, sky, n) + 0.02
    low = fit_prv(disk_volume.samples, levels=2, coarse=2, order_out=2, progress=False)
    assert low.order_out == 2 and low.nbytes < 0.5 * full.nbytes
    # irradiance needs only the first 2 orders' 4 coefficients to within a few per cent (band 2 is small)
    assert irradiance_error(low, p, T[:, :, :4], sky, n) < irradiance_error(full, p, T[:, :, :4], sky, n) + 1e-3


def test_dynamic_sky_relights_without_refit(disk_volume):
    prv = fit_prv(disk_volume.samples, levels=2, coarse=2, pca=(4, 8), progress=False)
    q = np.random.default_rng(5).uniform(BOUNDS[0], BOUNDS[1], (50, 3))
    for seed in (1, 2):
        sky = np.random.default_rng(seed).normal(0, 0.4, (9, 3))
        sky[0] = 2.5
        lit = prv.relight(sky)
        assert np.allclose(lit.transfer_at(q)[..., 0].transpose(0, 2, 1), prv.radiance_at(q, sky), atol=1e-4)


def test_prv_file_round_trip(disk_volume, tmp_path):
    for kw in (dict(levels=3, coarse=4), dict(levels=2, coarse=2, slice_y=0.5, luma_fine=True),
               dict(levels=2, coarse=2, pca=(4, 6), precision="float16")):
        prv = fit_prv(disk_volume.samples, progress=False, **kw)
        back = load_prv(save_prv(tmp_path / "a.prv", prv))
        q = np.random.default_rng(0).uniform(BOUNDS[0], BOUNDS[1], (40, 3))
        assert np.allclose(back.transfer_at(q), prv.transfer_at(q), atol=1e-6)
        assert back.nbytes == prv.nbytes and back.slice_y == prv.slice_y


@pytest.mark.parametrize("kw, message", [
    (dict(levels=4, coarse=4), "too few samples for 4 levels"),
    (dict(slice_y=5.0), "outside the volume's bounds"),
    (dict(order_out=4), "unsupported order_out"),
    (dict(pca=(0, 3)), "pca must be"),
])
def test_bad_settings(disk_volume, kw, message):
    with pytest.raises(PrtkitError, match=message):
        fit_prv(disk_volume.samples, PRVSettings(**kw), progress=False)


def _two_band_field(p, a0=1.0, a2=2.5):
    """Order-3 output, order-1 input: a constant plus two independent linear variations of unit standard deviation
    over the sample grid, one in output band 0 (times a0) and one in band 2 (times a2). The irradiance metric
    weights them by A_0 = pi and A_2 = pi / 4."""
    x, y, z = p.T
    T = np.zeros((len(p), 9))
    T[:, 0] = 2.0 + a0 * (x - 1.0) / 0.6325          # the standard deviations of the grid's x and z
    T[:, 1] = 0.3
    T[:, 6] = a2 * (z - 0.7) / 0.4583
    return T


def test_pca_basis_from_samples_in_the_irradiance_metric():
    """One PCA vector: from the control points (plain variance) it follows the larger band-2 variation; from the
    samples in the irradiance metric it follows band 0 (pi a0 > pi/4 a2 while a0 < a2), so its irradiance error
    is smaller, ideally by (pi/4 a2) / (pi a0) = 0.625. With two vectors both reproduce the (linear) field."""
    vs = _synthetic(_two_band_field, order=3)
    vs = VolumeSamples(vs.positions, vs.transfer.reshape(vs.n, 1, 9, 1), 1, 3, vs.backface, vs.depth, 1.0)
    q = np.random.default_rng(2).uniform(0, [2.0, 1.0, 1.4], (300, 3))
    ref = _two_band_field(q).reshape(-1, 1, 9, 1)
    nrm = np.random.default_rng(3).normal(size=(300, 3))
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    light = np.ones((1, 3))
    errs = {}
    for basis in ("control_points", "samples"):
        prv = fit_prv(vs, levels=1, coarse=2, smoothness=0.0, pca=(1, 1), pca_basis=basis, progress=False)
        errs[basis] = irradiance_error(prv, q, ref, light, nrm)
        exact = fit_prv(vs, levels=1, coarse=2, smoothness=0.0, pca=(1, 2), pca_basis=basis, progress=False)
        assert np.abs(exact.transfer_at(q) - ref).max() < 1e-4
    assert errs["samples"] < 0.75 * errs["control_points"], errs


def test_pca_basis_from_samples_round_trips_and_relights(disk_volume, tmp_path):
    prv = fit_prv(disk_volume.samples, levels=2, coarse=4, threshold=0.05, luma_fine=True, pca=(2, 8),
                  pca_basis="samples", precision="float16", progress=False)
    assert all(lv.pca is not None for lv in prv.levels)
    back = load_prv(save_prv(tmp_path / "s.prv", prv))
    q = np.random.default_rng(4).uniform(BOUNDS[0], BOUNDS[1], (40, 3))
    assert np.allclose(back.transfer_at(q), prv.transfer_at(q), atol=1e-6)
    sky = sky_coeffs()
    lit = prv.relight(sky)                                      # through the clusters, unscaled bases
    assert np.allclose(lit.transfer_at(q)[..., 0].transpose(0, 2, 1), prv.radiance_at(q, sky), atol=1e-3)
    with pytest.raises(PrtkitError, match="pca_basis must be"):
        PRVSettings(pca_basis="probes")
