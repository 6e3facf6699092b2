"""Small synthetic transfers for the compression tests (the real bake is used by the benchmark)."""

import numpy as np
import pytest

from prtkit.io.prtfile import PRTData


def make_prt(transfer, order, albedo_applied=True, seed=0) -> PRTData:
    """A PRTData of point samples around `transfer` (n, c, order**2)."""
    rng = np.random.default_rng(seed)
    n = transfer.shape[0]
    nrm = rng.normal(size=(n, 3))
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    return PRTData(transfer=np.asarray(transfer, dtype=np.float32), order=order, sample_kind="points",
                   positions=rng.normal(size=(n, 3)).astype(np.float32), normals=nrm.astype(np.float32),
                   albedo=rng.uniform(0.2, 0.9, size=(n, 3)).astype(np.float32), albedo_applied=albedo_applied,
                   metadata={"source": "synthetic test"})


def subspace_data(k, n_dim, channels, order, n, seed=0, spread=30.0):
    """Samples lying exactly on k affine subspaces of dimension n_dim; returns (transfer, true labels)."""
    rng = np.random.default_rng(seed)
    d = channels * order ** 2
    means = rng.normal(size=(k, d)) * spread
    bases = np.linalg.qr(rng.normal(size=(k, d, n_dim)))[0]           # (k, d, n_dim) orthonormal columns
    lab = np.repeat(np.arange(k), n // k)
    w = rng.normal(size=(lab.size, n_dim))
    x = means[lab] + np.einsum("pn,pdn->pd", w, bases[lab])
    return x.reshape(-1, channels, order ** 2), lab


@pytest.fixture
def smooth_prt():
    """A fresh `smooth_transfer()` for each test (tests may change it)."""
    return smooth_transfer()


@pytest.fixture(scope="module")
def smooth_prt_module():
    """One `smooth_transfer()` shared by a module's tests that only read it."""
    return smooth_transfer()


def smooth_transfer() -> PRTData:
    """A transfer-like signal: unshadowed cosine lobes about random normals with per-sample colour and a
    low-rank 'shadowing' term, order 4, RGB, 3000 samples; albedo kept apart."""
    from prtkit.sh import clamped_cosine_zh, eval_sh, band_of

    rng = np.random.default_rng(7)
    n, order = 3000, 4
    nrm = rng.normal(size=(n, 3))
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    zh = clamped_cosine_zh(order)                                       # (order,) zonal coefficients
    lobe = eval_sh(nrm, order) * (np.sqrt(4 * np.pi / (2 * band_of(order) + 1)) * zh[band_of(order)]) / np.pi
    shadow = 0.2 * np.tanh(rng.normal(size=(n, 4)) @ rng.normal(size=(4, order ** 2)))
    tint = rng.uniform(0.6, 1.0, size=(n, 3, 1))
    t = (lobe + shadow)[:, None, :] * tint
    return make_prt(t, order, albedo_applied=False, seed=1)
