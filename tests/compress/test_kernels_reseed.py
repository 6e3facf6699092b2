"""The k-means / CPCA kernels' floating-point contract and empty-cluster reseeding (issue 8)."""

from __future__ import annotations

import numpy as np

from prtkit.compress import _kernels
from prtkit.compress.kmeans import reseed_empty


def test_kernels_do_not_assume_finite_math():
    """numba's fastmath=True includes nnan/ninf, under which any inf (the old np.inf start value) is UB."""
    for fn in (_kernels.nearest_from_products, _kernels.best_subspace_from_products):
        flags = fn.targetoptions.get("fastmath")
        assert flags is not True and not {"nnan", "ninf", "fast"} & set(flags or ()), flags


def test_nearest_matches_numpy_argmin():
    rng = np.random.default_rng(1)
    g = rng.normal(size=(50, 7)).astype(np.float32)
    c2 = rng.random(7).astype(np.float32)
    x2 = (rng.random(50) + 10).astype(np.float32)
    labels = np.empty(50, np.int64)
    d = np.empty(50)
    _kernels.nearest_from_products(g, c2, x2, labels, d)
    v = c2[None, :] - 2.0 * g
    assert np.array_equal(labels, np.argmin(v, axis=1))
    np.testing.assert_allclose(d, v.min(axis=1) + x2, rtol=1e-6)


def test_reseeding_never_empties_another_cluster():
    """Two empty clusters, and the two worst samples both in a cluster of two: with the counts taken once
    (the old code) both moved and emptied that cluster; counts updated per move keep every cluster filled."""
    labels = np.array([0, 0, 1, 1, 1])
    err = np.array([9.0, 8.0, 1.0, 2.0, 3.0])
    out = reseed_empty(labels.copy(), err, 4)
    assert np.bincount(out, minlength=4).min() >= 1
    assert out[0] == 2 and out[4] == 3      # the worst sample, then the worst of a cluster that can spare one


def test_reseeding_leaves_full_clusterings_alone():
    labels = np.array([0, 1, 2, 1])
    assert reseed_empty(labels.copy(), np.arange(4.0), 3).tolist() == labels.tolist()
