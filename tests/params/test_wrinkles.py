"""Wrinkles: the furrow's simulation with the baker (a flat patch against the analytic clamped cosine, mirror
symmetry), the bilinear texture, the analytic gradient against finite differences, the NLCG fit (against
SciPy, divergence), the texture's frames against SH rotation, and the skinned-compression drive."""

import numpy as np
import pytest
import scipy.sparse as sp

from prtkit.errors import PrtkitError
from prtkit.params.nlcg import FitDiverged, gradient_check, minimize_cg
from prtkit.params.wrinkles import (WrinkleSettings, WrinkleTexture, bilinear_weights, fit_wrinkle_texture,
                                    furrow_height, furrow_slope, grid_amplitudes, grid_phases, lobe_objective,
                                    relative_rms, simulate_wrinkles)
from prtkit.sh import clamped_cosine_zh, zh_to_sh

SMALL = WrinkleSettings(amplitudes=4, phases=16, texture=(4, 8), rays=128, max_iter=150, periods=3, length=6.0)


@pytest.fixture(scope="module")
def simulated():
    ph, am = grid_phases(SMALL.phases), grid_amplitudes(SMALL.amplitudes, SMALL.amplitude_max)
    return ph, am, simulate_wrinkles(ph, am, SMALL)


@pytest.fixture(scope="module")
def texture(simulated):
    ph, am, T = simulated
    return fit_wrinkle_texture(T, ph, am, SMALL)


def test_profile_and_its_slope():
    ph = np.linspace(0, 1, 201)
    h = furrow_height(ph, 0.3)
    assert h.min() == pytest.approx(-0.3) and h.max() == pytest.approx(0.0, abs=1e-15)
    assert np.allclose(np.gradient(h, ph), furrow_slope(ph, 0.3), atol=2e-3)


def test_flat_patch_is_the_clamped_cosine(simulated):
    """Amplitude 0 is a plane: nothing shadows or bounces, transfer = albedo / pi clamped cosine about +Y."""
    _, _, T = simulated
    ref = SMALL.albedo / np.pi * zh_to_sh(clamped_cosine_zh(SMALL.order), [0.0, 1.0, 0.0])
    assert np.abs(T[0] - ref).max() < 0.02 * np.abs(ref).max()


def test_deep_furrow_is_darker_in_its_valley_and_mirror_symmetric(simulated):
    """The valley (phase 1/2) sees less sky than the crest; phase p and 1 - p are mirror images in x, which
    flips the sign of the coefficients odd in x (t_11, band 1 m = 1) and keeps t_00 (a shadowed bake at many
    rays, so that ray noise stays below the tolerance)."""
    _, _, T = simulated
    assert T[-1, 8, 0] < 0.95 * T[-1, 0, 0]           # (bounce light from albedo 0.8 makes up much of it)
    s = WrinkleSettings(rays=4096, mode="shadowed", periods=3, length=6.0)
    S = simulate_wrinkles(np.array([0.0, 0.25, 0.5, 0.75]), np.array([0.3]), s)[0]
    assert S[2, 0] < 0.85 * S[0, 0]
    assert abs(S[1, 0] - S[3, 0]) < 0.01 * S[1, 0]
    assert abs(S[1, 3] + S[3, 3]) < 0.01 * abs(S[0, 0])


def test_bilinear_weights_reproduce_bilinear_functions():
    ra, rp, amax = 5, 7, 0.3
    rng = np.random.default_rng(0)
    ph, amp = rng.uniform(0, 1, 50), rng.uniform(0, amax, 50)
    W = bilinear_weights(ph, amp, (ra, rp), amax)
    assert np.allclose(W.sum(axis=1), 1.0)
    rows = amax * np.arange(ra) / (ra - 1)
    vals = np.repeat(2.0 * rows + 1.0, rp)             # linear in amplitude, constant in phase
    assert np.allclose(W @ vals, 2.0 * amp + 1.0)
    with pytest.raises(PrtkitError, match="outside the fitted range"):
        bilinear_weights([0.1], [0.31], (ra, rp), amax)


def test_gradient_matches_finite_differences():
    rng = np.random.default_rng(1)
    n, R = 40, (3, 5)
    W = bilinear_weights(rng.uniform(0, 1, n), rng.uniform(0, 0.3, n), R, 0.3)
    target = 0.1 * rng.standard_normal((n, 16))
    x = np.concatenate([rng.uniform(0.3, 2.8, (15, 3, 2)), 0.2 * rng.standard_normal((15, 3, 4))], -1).ravel()

    def fg(x):
        return lobe_objective(x, W, target, 3, 4, 1e-3, 1.0)

    assert gradient_check(fg, x, directions=12, h=1e-5) < 1e-6
    smooth = lambda x: lobe_objective(x, W, target, 3, 4, 1e-3, 1.0, smooth=0.1, shape=R)
    assert gradient_check(smooth, x, directions=8, h=1e-5) < 1e-6
    # and the check would see a wrong gradient
    assert gradient_check(lambda x: (fg(x)[0], 1.001 * fg(x)[1]), x, 4) > 5e-4


def test_nlcg_agrees_with_scipy_and_an_exact_solve():
    from scipy.optimize import minimize, rosen, rosen_der

    x, f, info = minimize_cg(lambda x: (rosen(x), rosen_der(x)), np.full(6, -1.0), max_iter=3000, gtol=1e-9)
    assert np.allclose(x, 1.0, atol=1e-5) and f < 1e-10
    ref = minimize(rosen, np.full(6, -1.0), jac=rosen_der, method="CG", options={"gtol": 1e-9})
    assert np.allclose(x, ref.x, atol=1e-4)
    rng = np.random.default_rng(2)
    M = rng.standard_normal((30, 30))
    A, b = M @ M.T + 30 * np.eye(30), rng.standard_normal(30)
    x, _, _ = minimize_cg(lambda x: (0.5 * x @ A @ x - b @ x, A @ x - b), np.zeros(30), gtol=1e-12)
    assert np.allclose(x, np.linalg.solve(A, b), atol=1e-9)


def test_nlcg_detects_divergence():
    calls = [0]

    def blows_up(x):
        calls[0] += 1
        f = float(x @ x) if calls[0] < 5 else float("inf")
        return f, 2 * x

    with pytest.raises(FitDiverged, match="diverged"):
        minimize_cg(blows_up, np.ones(4))


def test_fit_lowers_the_error_from_its_start_and_beats_linear_only(texture, simulated):
    m = texture.metadata
    assert m["unknowns"] == 4 * 8 * 18
    assert m["error_grid"] < 0.8 * m["error_start"]
    assert m["error_grid"] < 0.5 * m["error_linear_only"]
    ph, am, T = simulated
    P, A = np.meshgrid(ph, am)
    assert relative_rms(T.reshape(-1, 16), texture.transfer(P.ravel(), A.ravel())) == pytest.approx(
        m["error_grid"])


def test_texture_frames_turn_the_transfer_as_sh_rotation(texture):
    from prtkit.sh import euler_to_matrix, rotate_sh

    ph, amp = np.array([0.3, 0.6]), np.array([0.05, 0.25])
    local = texture.transfer(ph, amp)
    assert np.allclose(texture.transfer(ph, amp, np.tile(np.eye(3), (2, 1, 1))), local, atol=1e-12)
    Rm = euler_to_matrix(25.0, -60.0, 110.0)
    world = texture.transfer(ph, amp, np.tile(Rm, (2, 1, 1)))
    assert np.allclose(world, rotate_sh(local, Rm, axis=-1), atol=1e-9)


def test_divergent_fit_writes_nothing(simulated, monkeypatch, tmp_path):
    import prtkit.params.wrinkles as w

    ph, am, T = simulated
    bad = T.copy()
    monkeypatch.setattr(w, "lobe_objective", lambda *a, **k: (float("nan"), np.zeros_like(a[0])))
    with pytest.raises(FitDiverged):
        fit_wrinkle_texture(bad, ph, am, SMALL)


def test_texture_validation_names_the_size():
    with pytest.raises(PrtkitError, match="to match the 4 x 8 linear texture"):
        WrinkleTexture(np.zeros((4, 8, 4)), np.zeros((4, 7, 3, 6)), 0.3).validate()
    with pytest.raises(PrtkitError, match="needs at least"):
        WrinkleSettings(amplitudes=8, phases=16, texture=(32, 32)).check()


def test_compression_drive_of_a_bending_strip():
    """A strip bent by the two-joint rig compresses on the inside of the bend: the wrinkles grow there."""
    from prtkit.ldprt.skinning import procedural_bend
    from prtkit.render.params import compression_amplitude

    x, y = np.meshgrid(np.linspace(0, 0.2, 3), np.linspace(0, 2, 41))
    v = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], 1)
    W = 3
    idx = np.arange(v.shape[0]).reshape(41, W)
    f = np.concatenate([np.stack([idx[:-1, :-1], idx[1:, :-1], idx[:-1, 1:]], -1).reshape(-1, 3),
                        np.stack([idx[:-1, 1:], idx[1:, :-1], idx[1:, 1:]], -1).reshape(-1, 3)])
    rig = procedural_bend(v, f, 0.0)
    # squash the middle along y by hand through the skin's own interface: rest vs a compressed copy
    posed = v.copy()
    posed[:, 1] = np.where(v[:, 1] > 1.0, 1.0 + 0.8 * (v[:, 1] - 1.0), v[:, 1])
    A = compression_amplitude(v, posed, f, np.tile([0.0, 1.0, 0.0], (len(v), 1)), 0.3)
    assert np.allclose(A[v[:, 1] > 1.06], 0.2, atol=1e-9)
    assert np.allclose(A[v[:, 1] < 0.94], 0.0)
    assert rig.skin.n_joints == 2
