"""Relighting from samples grouped by cluster (compress/clusterruns.py): blocks, runs and the kernel reading them.

The reference is the explicit float64 dot product with the decompressed transfer (independent of the kernel).
"""

import numpy as np
import pytest

from prtkit.compress import compress, decompress, exit_radiance
from prtkit.compress.clusterruns import ClusterRuns, block_size, cluster_runs
from prtkit.errors import PrtkitError

from .test_prtc_and_render import reference_radiance


def test_runs_are_a_stable_sort_of_each_block():
    rng = np.random.default_rng(0)
    k, n, block = 5, 103, 16                       # a short last block (103 = 6 * 16 + 7), a cluster left out
    ids = rng.choice([0, 1, 3, 4], size=n).astype(np.uint8)
    w = rng.normal(size=(n, 3)).astype(np.float32)
    runs = ClusterRuns.build(ids, w, k, block=block)
    assert runs.block_runs[-1] == len(runs.run_cluster) and runs.run_start[-1] == n
    for b in range(len(runs.block_runs) - 1):
        s0, s1 = b * block, min(n, (b + 1) * block)
        want = s0 + np.argsort(ids[s0:s1], kind="stable")               # sorted position -> sample
        got = np.empty(s1 - s0, np.int64)
        got[runs.position[s0:s1]] = np.arange(s0, s1)
        assert np.array_equal(got, want)
        rs = runs.run_start[runs.block_runs[b]:runs.block_runs[b + 1] + 1]
        assert rs[0] == s0 and rs[-1] == s1
        for r, c in zip(range(runs.block_runs[b], runs.block_runs[b + 1]), runs.run_cluster[runs.block_runs[b]:]):
            assert np.all(ids[want[rs[r - runs.block_runs[b]] - s0:rs[r - runs.block_runs[b] + 1] - s0]] == c)
        wt = runs.weights_t[s0 * 3:s1 * 3].reshape(3, s1 - s0)              # (Nmax, m) in sorted order
        assert np.array_equal(wt, w[want].T)


@pytest.fixture(scope="module")
def uneven_prtc(smooth_prt_module):
    """prtc(weights): the smooth transfer compressed once per weight type for every block size (the block
    only changes how the relighting kernel reads the file)."""
    made = {}

    def prtc(weights):
        if weights not in made:
            made[weights] = compress(smooth_prt_module, clusters=12, vectors=6, weights=weights, uneven=True, show_progress=False)
        return made[weights]

    return prtc


@pytest.mark.parametrize("weights", ["float32", "int16"])
@pytest.mark.parametrize("block", [1, 7, 64, None])
def test_every_block_size_gives_the_decompressed_radiance(uneven_prtc, weights, block):
    prtc = uneven_prtc(weights)
    light = np.random.default_rng(5).normal(size=(16, 3))
    ref = reference_radiance(decompress(prtc), light)                 # albedo kept apart: multiplied in too
    runs = ClusterRuns.build(prtc.cluster_ids, prtc.weights, prtc.n_clusters, block=block)
    e = exit_radiance(prtc, light, runs=runs)
    assert np.abs(e - ref).max() <= 2e-6 * np.abs(ref).max()


def test_many_clusters_and_blocks(smooth_prt):
    # K > 256 (uint16 ids, 16384-sample blocks); 3000 samples repeated to 45000: three blocks, the last short
    prtc = compress(smooth_prt, clusters=300, vectors=2, weights="int16", show_progress=False)
    from dataclasses import replace
    big = replace(prtc, cluster_ids=np.tile(prtc.cluster_ids, 15), weights=np.tile(prtc.weights, (15, 1)),
                  positions=np.tile(prtc.positions, (15, 1)), normals=np.tile(prtc.normals, (15, 1)),
                  albedo=np.tile(prtc.albedo, (15, 1)), sample_kind="points", mesh_vertices=None, mesh_faces=None,
                  mesh_uvs=None)
    assert big.cluster_ids.dtype == np.uint16 and block_size(300) == 19200
    light = np.random.default_rng(1).normal(size=(16, 3))
    e = exit_radiance(big, light)
    assert len(cluster_runs(big).block_runs) == 4
    ref = np.tile(reference_radiance(decompress(prtc), light), (15, 1))
    assert np.abs(e - ref).max() <= 2e-6 * np.abs(ref).max()


def test_layout_is_kept_and_rebuilt_when_the_arrays_change(smooth_prt):
    prtc = compress(smooth_prt, clusters=8, vectors=4, show_progress=False)
    light = np.random.default_rng(2).normal(size=(16, 3))
    e = exit_radiance(prtc, light)
    runs = cluster_runs(prtc)
    assert cluster_runs(prtc) is runs                                  # built once, then read
    prtc.weights = prtc.weights * np.float32(2.0)                      # a new array: the layout follows it
    e2 = exit_radiance(prtc, light)
    assert cluster_runs(prtc) is not runs
    ref2 = reference_radiance(decompress(prtc), light)                   # decompressed with the new weights
    assert np.abs(e2 - ref2).max() <= 2e-6 * np.abs(ref2).max() and np.abs(e2 - e).max() > 0.1
    with pytest.raises(PrtkitError, match="runs were built for"):
        exit_radiance(prtc, light, runs=ClusterRuns.build(prtc.cluster_ids[:10], prtc.weights[:10], 8))
