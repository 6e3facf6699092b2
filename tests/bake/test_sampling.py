"""Ray patterns, frames and the local-to-world SH rotation, against analytic facts."""

import numpy as np

from prtkit.bake.frames import rotate_local_to_world
from prtkit.bake.sampling import cosine_pattern, generate_rays, sample_frames
from prtkit.bake.texels import rasterize_uv
from prtkit.sh import eval_sh


def test_cosine_pattern_moments():
    d = cosine_pattern(4096, seed=3)
    assert np.allclose(np.linalg.norm(d, axis=1), 1.0) and np.all(d[:, 2] >= 0)
    # under pdf cos/pi: E[cos] = 2/3, E[cos^2] = 1/2, E[x] = E[y] = 0
    assert abs(d[:, 2].mean() - 2 / 3) < 1e-3
    assert abs((d[:, 2] ** 2).mean() - 0.5) < 1e-3
    assert abs(d[:, 0].mean()) < 2e-3 and abs(d[:, 1].mean()) < 2e-3
    # the 256-prefix is stratified too (what the bounces use)
    assert abs(d[:256, 2].mean() - 2 / 3) < 5e-3


def test_frames_are_rotations_about_the_normal_and_independent_of_chunking():
    rng = np.random.default_rng(0)
    n = rng.normal(size=(500, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    n[0] = (0, 0, -1.0)  # the branch of the orthonormal basis at z < 0
    F = sample_frames(n, seed=5)
    assert np.allclose(np.einsum("pij,pkj->pik", F, F), np.eye(3), atol=1e-12)
    assert np.allclose(np.linalg.det(F), 1.0)
    assert np.allclose(F[:, :, 2], n)
    part = sample_frames(n[200:300], np.arange(200, 300), seed=5)
    assert np.array_equal(part, F[200:300])
    assert not np.allclose(sample_frames(n, seed=6), F)  # twists depend on the seed


def test_rays_leave_along_the_hemisphere():
    n = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])
    F = sample_frames(n)
    o1, d1, o2, d2 = generate_rays(np.zeros((2, 3)), n, F, cosine_pattern(64), 0.01, 16)
    assert o1.shape == (32, 3) and o2.shape == (96, 3)
    assert np.allclose(o1[:16], (0, 0.01, 0)) and np.allclose(o2[48:], (0.01, 0, 0))
    assert np.all(d1[:16, 1] > 0) and np.all(d2[48:, 0] > 0)


def test_local_to_world_rotation_matches_eval_sh_both_methods():
    rng = np.random.default_rng(1)
    n = rng.normal(size=(300, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    F = sample_frames(n, seed=2)
    s = rng.normal(size=(300, 3))  # a random local direction per sample
    s /= np.linalg.norm(s, axis=1, keepdims=True)
    local = eval_sh(s, 5)  # coefficients of a zonal lobe about s (in the local frame)
    world_dir = np.einsum("pij,pj->pi", F, s)
    expected = eval_sh(world_dir, 5)  # the same lobe about F s
    assert np.allclose(rotate_local_to_world(local, F, 5), expected, atol=1e-10)
    assert np.allclose(rotate_local_to_world(local, F, 5, method="quadrature"), expected, atol=1e-10)


def test_rasterize_counts_texels_of_a_half_square():
    uv = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    coords, tri, bary, n_inner = rasterize_uv(uv, np.array([[0, 1, 2]]), (8, 8))
    # centres (c + 0.5, r + 0.5) in texel space with the triangle covering x <= y: c <= r -> 36 texels
    assert n_inner == 36
    inner = coords[:n_inner]
    assert np.all(inner[:, 0] <= inner[:, 1])
    assert np.allclose(bary.sum(axis=1), 1.0) and np.all(bary >= -1e-12)
    gutter = coords[n_inner:]
    assert len(gutter) > 0 and np.all(gutter[:, 0] > gutter[:, 1])
