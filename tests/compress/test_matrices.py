"""CPCA of transfer matrices (prtkit.compress.matrices): exactness, relighting per cluster, CLI."""

import numpy as np
import pytest

from prtkit.bake.matrix import bake_matrices
from prtkit.compress.matrices import (compress_matrices, decompress_matrices, load_prtmc,
                                      matrix_compression_error, save_prtmc)
from prtkit.io.matrixfile import save_prtm
from prtkit.render.glossy import glossy_exit_radiance
from prtkit.scene import Scene, object_from_arrays
from prtkit.scene.brdf import BRDF
from prtkit.scene.shapes import plane_mesh, sphere_mesh


@pytest.fixture(scope="module")
def bake():
    fv, ff = plane_mesh(4.0, 10)[:2]
    sv, sf = sphere_mesh(0.6, 2)[:2]
    ball = object_from_arrays("ball", sv + [0.0, 0.7, 0.0], sf, albedo=0.3)
    ball.brdf = BRDF("phong", 5.0, 0.5)
    return bake_matrices(Scene([ball, object_from_arrays("floor", fv, ff, albedo=0.6)]), mode="shadowed",
                         order=3, order_out=4, rays=1024, progress=False)


def test_enough_vectors_are_exact_and_error_falls_with_vectors(bake):
    d = bake.transfer[0].size
    assert matrix_compression_error(bake, compress_matrices(bake, clusters=2, vectors=d)) < 1e-5
    errs = [compress_matrices(bake, clusters=4, vectors=n).metadata["compression"]["rel_rms"] for n in (1, 4, 12)]
    assert errs[0] > errs[1] > errs[2]
    # the stored error is the decompressed matrices' error, computed here independently
    c = compress_matrices(bake, clusters=4, vectors=4)
    t, r = bake.transfer.astype(np.float64), decompress_matrices(c).astype(np.float64)
    assert c.metadata["compression"]["rel_rms"] == pytest.approx(np.sqrt(((t - r) ** 2).sum() / (t ** 2).sum()))


def test_relighting_per_cluster_equals_shading_the_decompressed_matrices(bake, tmp_path):
    c = load_prtmc(save_prtmc(tmp_path / "b.prtmc", compress_matrices(bake, clusters=6, vectors=5)))
    light = np.random.default_rng(2).normal(0, 0.5, (9, 3))
    light[0] = 3.0
    eye = [1.0, 2.0, 4.0]
    fast = glossy_exit_radiance(c, light, eye)                     # M_k l and B_ki l per cluster, then weights
    full = bake.__class__(**{**bake.__dict__, "transfer": decompress_matrices(c), "bounces": None})
    assert np.allclose(fast, glossy_exit_radiance(full, light, eye), rtol=1e-4, atol=1e-5)


def test_cli_compress_info_render(bake, tmp_path, capsys):
    from prtkit.cli.main import main

    src = save_prtm(tmp_path / "b.prtm", bake)
    out = tmp_path / "b.prtmc"
    assert main(["compress", str(src), "-k", "4", "-n", "6", "-o", str(out)]) == 0
    assert "relative RMS error" in capsys.readouterr().out
    assert main(["info", str(out)]) == 0
    assert "CPCA-compressed transfer matrices" in capsys.readouterr().out
    assert main(["render", str(out), "--light", "sky:1,1,1", "--width", "32", "--height", "32", "--spp", "1",
                 "-o", str(tmp_path / "b.png")]) == 0
    assert main(["compress", str(src), "-o", str(tmp_path / "b.prtc")]) == 2
    assert "written as .prtmc" in capsys.readouterr().err
    assert main(["compress", str(src), "--uneven", "-o", str(out)]) == 2
    assert "--uneven" in capsys.readouterr().err
    assert main(["compress", str(src), "--max-error", "0.05", "--weights", "int16", "-o", str(out)]) == 0
    c = load_prtmc(out)
    t, r = bake.transfer.astype(np.float64), decompress_matrices(c).astype(np.float64)
    assert c.weights.dtype == np.int16 and np.sqrt(((t - r) ** 2).sum() / (t ** 2).sum()) <= 0.05
    assert main(["compress", str(src), "--sweep", "--sweep-clusters", "1,4", "--sweep-vectors", "1,4"]) == 0


def test_int16_weights_and_targets(bake, tmp_path):
    """int16 weights cost at most D3DX's rounding bound over float32 and halve the weight bytes; --max-error and
    --max-bytes searches meet their targets, measured on the decompressed matrices and the stored arrays."""
    from prtkit.compress.encode import int16_error_bound

    t = bake.transfer.astype(np.float64)

    def sq_err(c):
        return ((t - decompress_matrices(c).astype(np.float64)) ** 2).reshape(len(t), -1).sum(axis=1)

    f = compress_matrices(bake, clusters=6, vectors=5)
    q = load_prtmc(save_prtmc(tmp_path / "q.prtmc", compress_matrices(bake, clusters=6, vectors=5,
                                                                       weights="int16")))
    assert q.weights.dtype == np.int16 and np.array_equal(q.cluster_ids, f.cluster_ids)
    scale = np.linalg.norm(q.basis.reshape(6, 5, -1).astype(np.float64), axis=2)   # |B_ki| = s_ki (orthogonal)
    bound = int16_error_bound(scale, q.cluster_ids)        # |sum_i d_i B_ki|^2 <= sum_i (s_ki / 65534)^2
    extra = np.sqrt(sq_err(q)) - np.sqrt(sq_err(f))        # triangle inequality: at most sqrt(bound)
    assert np.all(extra <= np.sqrt(bound) + 1e-6 * np.linalg.norm(t.reshape(len(t), -1), axis=1))
    assert np.abs(extra).max() > 0
    assert f.payload_bytes() - q.payload_bytes() == 2 * f.weights.size
    for target in (0.2, 0.05):
        c = compress_matrices(bake, clusters=None, vectors=None, max_error=target)
        assert np.sqrt(sq_err(c).sum() / (t ** 2).sum()) <= target
    budget = 40_000
    c = compress_matrices(bake, clusters=None, vectors=None, max_bytes=budget, weights="int16")
    stored = c.means.nbytes + c.basis.nbytes + c.weights.nbytes + c.cluster_ids.nbytes
    assert stored <= budget and c.weights.dtype == np.int16
