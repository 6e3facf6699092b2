"""CPCA fitting: exact recovery, monotone errors, eigenvalue references, uneven allocation, targets."""

import itertools

import numpy as np
import pytest

from prtkit.compress import allocate_vectors, compress, compression_error, decompress, kmeans
from prtkit.compress.cpca import fit_subspaces, iterative_cpca, static_cpca
from prtkit.compress.encode import flatten_transfer

from .conftest import make_prt, subspace_data


@pytest.mark.parametrize("mode", ["static", "iterative"])
@pytest.mark.parametrize("channels,order", [(3, 3), (1, 5)])
def test_exact_recovery_of_affine_subspaces(mode, channels, order):
    # 6 clusters on 3-dimensional affine subspaces: K = 6, N = 3 must reproduce the data to float rounding
    t, lab = subspace_data(6, 3, channels, order, 1200, seed=3)
    prt = make_prt(t, order)
    prtc = compress(prt, clusters=6, vectors=3, mode=mode, show_progress=False)
    err = compression_error(prt, prtc)
    assert err["rel_rms"] < 1e-6
    # the clustering is the true partition (one label per true cluster, one true cluster per label)
    pairs = set(zip(lab.tolist(), prtc.cluster_ids.tolist()))
    assert len(pairs) == 6


def test_pure_vq_recovers_points():
    # N = 0 is vector quantisation: 5 distinct points repeated give zero error with K = 5
    rng = np.random.default_rng(0)
    pts = rng.normal(size=(5, 1, 9)) * 5
    t = pts[rng.integers(5, size=500)]
    prt = make_prt(t, 3)
    prtc = compress(prt, clusters=5, vectors=0, show_progress=False)
    assert compression_error(prt, prtc)["rel_rms"] < 1e-7


def test_single_cluster_error_is_trailing_eigenvalues(smooth_prt):
    # K = 1: the PCA error equals the sum of the squared singular values of the centred data past N
    x = flatten_transfer(smooth_prt).astype(np.float64)
    s = np.linalg.svd(x - x.mean(axis=0), compute_uv=False)
    for nv in (0, 1, 5, 20):
        prtc = compress(smooth_prt, clusters=1, vectors=nv, show_progress=False)
        err = compression_error(smooth_prt, prtc)["sse"]
        ref = float(np.sum(s[nv:] ** 2))
        assert err == pytest.approx(ref, rel=1e-4, abs=1e-6 * float(np.sum(s ** 2)))


def test_error_falls_with_vectors(smooth_prt):
    # one clustering, N = 0..16 vectors: the error can only fall (each PCA vector removes one eigenvalue)
    x = flatten_transfer(smooth_prt)
    labels = kmeans(x, 8, seed=2).labels
    errs = [fit_subspaces(x, labels, 8, nv).sse for nv in (0, 1, 2, 4, 8, 16)]
    assert all(b < a for a, b in zip(errs, errs[1:]))
    assert errs[-1] < 0.05 * errs[0]
    # and the full pipeline with the same seed stores exactly that model
    prtc = compress(smooth_prt, clusters=8, vectors=4, seed=2, show_progress=False)
    assert compression_error(smooth_prt, prtc)["sse"] == pytest.approx(errs[3], rel=1e-4)


def test_iterative_never_above_static_and_never_rising(smooth_prt):
    for k, nv in ((4, 2), (24, 3)):
        st = compress(smooth_prt, clusters=k, vectors=nv, mode="static", seed=5, show_progress=False)
        it = compress(smooth_prt, clusters=k, vectors=nv, mode="iterative", seed=5, show_progress=False)
        e_st = compression_error(smooth_prt, st)["sse"]
        e_it = compression_error(smooth_prt, it)["sse"]
        assert e_it <= e_st * (1 + 1e-5)
        hist = it.metadata["compression"]["history"]
        assert hist[0] == pytest.approx(e_st, rel=1e-4)           # starts from the static fit
        assert all(b <= a for a, b in zip(hist, hist[1:]))         # never rises
        assert hist[-1] == pytest.approx(e_it, rel=1e-4)          # the stored result is the last accepted one
    assert it.metadata["compression"]["iterations"] >= 1
    assert e_it < 0.97 * e_st                                     # and it does help here


def test_iterative_finds_subspaces_kmeans_misses():
    # two long crossing lines through one point: k-means cuts them by distance, affine clustering separates them
    rng = np.random.default_rng(4)
    d = 9
    a, b = np.zeros(d), np.zeros(d)
    a[0], b[1] = 1.0, 1.0
    s = rng.uniform(-10, 10, size=(400, 1))
    x = np.concatenate([s[:200] * a, s[200:] * b]) + 0.3 * rng.normal(size=(400, 1)) * np.eye(d)[2]
    prt = make_prt(x[:, None, :], 3)
    st = compression_error(prt, compress(prt, clusters=2, vectors=1, mode="static", show_progress=False))
    it = compression_error(prt, compress(prt, clusters=2, vectors=1, mode="iterative", show_progress=False))
    assert it["sse"] < 0.5 * st["sse"]


def test_allocate_vectors_matches_brute_force():
    rng = np.random.default_rng(1)
    eig = -np.sort(-rng.exponential(size=(4, 5)) ** 2, axis=1)
    for budget in (0, 3, 7, 11, 20):
        got = allocate_vectors(eig, budget)
        assert got.sum() == min(budget, eig.size)
        gain = sum(eig[k, :got[k]].sum() for k in range(4))
        best = max(sum(eig[k, :c[k]].sum() for k in range(4))
                   for c in itertools.product(range(6), repeat=4) if sum(c) == min(budget, eig.size))
        assert gain == pytest.approx(best, rel=1e-12)


def test_uneven_allocation_not_worse(smooth_prt):
    x = flatten_transfer(smooth_prt)
    labels = kmeans(x, 16, seed=0).labels
    even = fit_subspaces(x, labels, 16, 4)
    uneven = fit_subspaces(x, labels, 16, 4, uneven=True)
    assert uneven.n_vectors.sum() == 16 * 4
    assert uneven.sse <= even.sse * (1 + 1e-9)
    assert len(set(uneven.n_vectors.tolist())) > 1
    prtc = compress(smooth_prt, clusters=16, vectors=4, uneven=True, show_progress=False)
    assert prtc.n_vectors.sum() == 64 and prtc.max_vectors == 8
    # weights past a cluster's n_vectors and its unused basis vectors are zero
    used = np.arange(prtc.max_vectors)[None, :] < prtc.n_vectors[prtc.cluster_ids][:, None]
    assert np.all(prtc.weights[~used] == 0)
    assert np.all(prtc.basis[np.arange(prtc.max_vectors)[None, :] >= prtc.n_vectors[:, None]] == 0)


def test_model_error_equals_decompressed_error(smooth_prt):
    # the error the fit reports (from eigenvalues) is the error of the stored, decompressed transfer
    prtc = compress(smooth_prt, clusters=12, vectors=3, mode="iterative", show_progress=False)
    m = prtc.metadata["compression"]
    t = smooth_prt.transfer.astype(np.float64)
    r = decompress(prtc).transfer.astype(np.float64)
    sse = float(np.sum((t - r) ** 2))
    assert m["model_sse"] == pytest.approx(sse, rel=1e-4)
    assert m["rel_rms"] == pytest.approx(np.sqrt(sse / np.sum(t ** 2)), rel=1e-6)


def test_basis_orthonormal(smooth_prt):
    prtc = compress(smooth_prt, clusters=8, vectors=6, show_progress=False)
    b = prtc.basis.reshape(8, 6, -1).astype(np.float64)
    g = np.einsum("kid,kjd->kij", b, b)
    assert np.allclose(g, np.eye(6)[None], atol=1e-5)


def test_kmeans_separated_blobs():
    rng = np.random.default_rng(2)
    centers = rng.normal(size=(7, 12)) * 20
    lab = rng.integers(7, size=2000)
    x = (centers[lab] + rng.normal(size=(2000, 12))).astype(np.float32)
    res = kmeans(x, 7, seed=0)
    assert len(set(zip(lab.tolist(), res.labels.tolist()))) == 7
    # inertia of the true partition is ~ n * D * 1; k-means must reach it
    assert res.inertia == pytest.approx(float(((x - centers[lab]) ** 2).sum()), rel=0.02)


def test_seed_reproducible(smooth_prt):
    a = compress(smooth_prt, clusters=8, vectors=2, seed=11, show_progress=False)
    b = compress(smooth_prt, clusters=8, vectors=2, seed=11, show_progress=False)
    assert np.array_equal(a.cluster_ids, b.cluster_ids) and np.array_equal(a.weights, b.weights)


def test_max_error_target(smooth_prt):
    for target in (0.02,):
        prtc = compress(smooth_prt, max_error=target, show_progress=False)
        err = compression_error(smooth_prt, prtc)["rel_rms"]
        assert err <= target
        m = prtc.metadata["compression"]
        # cheaper than the plain choice that also meets it: one vector less at the chosen K misses the target
        if m["vectors"] > 0:
            less = compress(smooth_prt, clusters=m["clusters"], vectors=m["vectors"] - 1, show_progress=False)
            assert compression_error(smooth_prt, less)["rel_rms"] > target or less.payload_bytes() >= \
                prtc.payload_bytes()


def test_max_bytes_target(smooth_prt):
    budget = 60_000
    prtc = compress(smooth_prt, clusters=8, max_bytes=budget, weights="int16", show_progress=False)
    assert prtc.payload_bytes() <= budget and prtc.n_clusters == 8
    # the next N up would not fit
    assert compress(smooth_prt, clusters=8, vectors=prtc.max_vectors + 1, weights="int16",
                    show_progress=False).payload_bytes() > budget
    # bytes = 4 D (K + K N) + n (1 + 2 N) with D = 48, K = 8, n = 3000: N = 7 is the largest that fits
    assert prtc.max_vectors == 7 and prtc.payload_bytes() == 4 * 48 * (8 + 56) + 3000 * 15


def test_static_cpca_direct_api():
    t, _ = subspace_data(3, 2, 1, 3, 300, seed=9)
    x = t.reshape(300, -1).astype(np.float32)
    m = static_cpca(x, 3, 2)
    m2 = iterative_cpca(x, m, 2)
    assert m.sse < 1e-6 * float(np.sum(x.astype(np.float64) ** 2))
    assert m2.sse <= m.sse
