"""Relighting: exit radiance against explicit sums, rotation against independent quadrature, linearity, I/O."""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.io.prtfile import PRTData, load_prt, save_prt
from prtkit.render.relight import exit_radiance, prepare_light
from prtkit.sh import eval_sh, project_function



def random_prt(n=50, order=4, channels=3, seed=1, albedo_applied=True, n_bounces=3):
    rng = np.random.default_rng(seed)
    b = rng.normal(size=(n_bounces, n, channels, order * order)).astype(np.float32)
    pos = rng.normal(size=(n, 3)).astype(np.float32)
    return PRTData(transfer=b.sum(axis=0), order=order, sample_kind="points", positions=pos,
                   normals=pos / np.linalg.norm(pos, axis=1, keepdims=True),
                   albedo=rng.uniform(0.2, 0.9, (n, 3)).astype(np.float32), albedo_applied=albedo_applied,
                   bounces=b, metadata={"mode": "interreflected"})


def light(order, seed=2):
    return np.random.default_rng(seed).normal(size=(order * order, 3))


def explicit(T, L):
    """Triple loop: L_out[p, k] = sum_i T[p, k or 0, i] L[i, k]."""
    n, c, m = T.shape
    out = np.zeros((n, 3))
    for p in range(n):
        for k in range(3):
            out[p, k] = sum(float(T[p, k if c == 3 else 0, i]) * L[i, k] for i in range(m))
    return out


def test_exit_radiance_is_the_dot_product():
    prt = random_prt()
    L = light(4)
    out = exit_radiance(prt, L)
    assert out.dtype == np.float32 and out.shape == (50, 3)
    np.testing.assert_allclose(out, explicit(prt.transfer, L), rtol=1e-5, atol=1e-4)


def test_mono_transfer_broadcasts_and_albedo_apart_multiplies():
    prt = random_prt(channels=1, albedo_applied=False)
    L = light(4)
    np.testing.assert_allclose(exit_radiance(prt, L), explicit(prt.transfer, L) * prt.albedo, rtol=1e-5, atol=1e-4)


def test_bounces_sum_to_total_and_select():
    prt = random_prt()
    L = light(4)
    parts = [exit_radiance(prt, L, bounce=k) for k in range(3)]
    np.testing.assert_allclose(parts[1], explicit(prt.bounces[1], L), rtol=1e-5, atol=1e-4)
    np.testing.assert_allclose(sum(parts), exit_radiance(prt, L, bounce="all"), rtol=1e-4, atol=1e-3)
    with pytest.raises(PrtkitError, match="bounce 3"):
        exit_radiance(prt, L, bounce=3)


def test_intensity_is_linear_and_orders_fit():
    prt = random_prt()
    L = light(6)
    np.testing.assert_allclose(exit_radiance(prt, L, intensity=2.5), 2.5 * exit_radiance(prt, L), rtol=1e-5, atol=1e-5)
    # Extra light bands meet zero transfer (orthonormal basis): dropping them changes nothing.
    np.testing.assert_allclose(exit_radiance(prt, L), explicit(prt.transfer, L[:16]), rtol=1e-5, atol=1e-4)
    assert prepare_light(L[:4], order=3)[4:].tolist() == [[0.0, 0.0, 0.0]] * 5


def rotation_about(axis, angle_deg):
    a = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    t = np.radians(angle_deg)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K


def test_rotated_light_matches_quadrature_projection():
    """Turning the light by R: <T, rot(L)> = <T, proj(d -> L(R^T d))>, the projection by exact quadrature."""
    prt = random_prt(order=4)
    L = light(4)
    R = rotation_about([0.3, 1.0, -0.5], 70.0)
    rotated = project_function(lambda d: eval_sh(d @ R, 4) @ L, 4)   # rows: (R^T d)^T = d^T R
    np.testing.assert_allclose(exit_radiance(prt, L, rotation=R), explicit(prt.transfer, rotated),
                               rtol=1e-4, atol=1e-3)


def test_rotating_light_equals_rotating_object_back(closed_form):
    """A closed-form unshadowed sphere bake: light turned by R == object turned by R^T (normals R^T n)."""
    prt = closed_form.sphere_prt(order=3, subdivisions=2)
    L = light(3, seed=5)
    R = rotation_about([1.0, 0.2, 0.4], -40.0)
    turned = PRTData(**{**prt.__dict__, "transfer": closed_form.unshadowed_transfer(prt.normals @ R, prt.albedo, 3)})
    np.testing.assert_allclose(exit_radiance(prt, L, rotation=R), exit_radiance(turned, L), rtol=1e-4, atol=1e-5)


def test_yaw_pitch_roll_equals_its_matrix():
    from prtkit.sh import rotation as rot
    prt = random_prt(order=3)
    L = light(3)
    R = rot.euler_to_matrix(30.0, 10.0, -20.0, degrees=True)
    np.testing.assert_allclose(exit_radiance(prt, L, rotation=(30, 10, -20)), exit_radiance(prt, L, rotation=R),
                               rtol=1e-6)


def test_prt_round_trip(tmp_path):
    prt = random_prt(n=20)
    prt.sample_kind = "points"
    L = light(4)
    save_prt(tmp_path / "x.prt", prt)
    back = load_prt(tmp_path / "x.prt")
    np.testing.assert_array_equal(exit_radiance(back, L), exit_radiance(prt, L))


@pytest.mark.parametrize("bad, match", [
    (np.ones((5, 3)), "square"), (np.ones((4, 2)), r"\(order\*\*2, 3\)"), (np.full((4, 3), np.nan), "NaN"),
])
def test_bad_light_is_a_prtkit_error(bad, match):
    with pytest.raises(PrtkitError, match=match):
        exit_radiance(random_prt(), bad)


def test_bad_rotation_is_a_prtkit_error():
    with pytest.raises(PrtkitError, match="rotation"):
        exit_radiance(random_prt(), light(4), rotation=np.diag([1.0, 1.0, -1.0]))


def test_turning_the_light_equals_rebaking_the_turned_object(data_dir):
    """Light turned by R on the bake == the original light on a re-bake of the object turned by R^T (same vertex
    order), within the bakes' Monte Carlo noise. A wrong rotation direction would be far off."""
    from prtkit import bake
    import trimesh

    from prtkit.scene import Scene, object_from_arrays

    mesh = trimesh.load(data_dir / "meshes" / "bunny.ply", process=False)
    v, f = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    R = rotation_about([0.2, 1.0, 0.3], 75.0)
    L = project_function(lambda d: np.stack([1.0 + 0.9 * d[:, 0], 1.0 + 0.8 * d[:, 1], 1.0 - 0.7 * d[:, 2]], 1), 3)
    kw = dict(order=3, rays=512, mode="shadowed", progress=False)
    a = bake.bake(Scene([object_from_arrays("b", v, f, albedo=0.8)]), **kw)
    b = bake.bake(Scene([object_from_arrays("b", v @ R, f, albedo=0.8)]), **kw)        # rows: R^T v
    turned_light = exit_radiance(a, L, rotation=R)
    turned_object = exit_radiance(b, L)
    err = np.linalg.norm(turned_light - turned_object) / np.linalg.norm(turned_object)
    wrong = np.linalg.norm(exit_radiance(a, L, rotation=R.T) - turned_object) / np.linalg.norm(turned_object)
    assert err < 0.02 and wrong > 5 * err, (err, wrong)
