"""SH rotation: re-projection by quadrature, group laws, orthogonality, ZH, z rotations, batches, bad input."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from prtkit.errors import PrtkitError
from prtkit.sh import (
    clamped_cosine_zh, eval_sh, euler_to_matrix, rotate_sh, rotate_sh_batch, rotate_sh_z, sh_rotation_matrix,
    sphere_quadrature, zh_to_sh,
)

ROTS = Rotation.random(6, random_state=7).as_matrix()


def _reproject(f, R, order):
    """Coefficients of g(d) = f(R^T d) by exact quadrature: the independent reference."""
    d, w = sphere_quadrature(2 * (order - 1))
    y = eval_sh(d, order)
    g = eval_sh(d @ R, order) @ f           # row d -> R^T d
    return y.T @ (w[:, None] * g) if g.ndim == 2 else y.T @ (w * g)


@pytest.mark.parametrize("order", [2, 3, 7, 12])
def test_rotation_equals_reprojection_of_the_rotated_function(order):
    f = np.random.default_rng(order).normal(size=(order * order, 3))
    for R in ROTS[:3]:
        ref = _reproject(f, R, order)
        assert np.abs(rotate_sh(f, R) - ref).max() < 1e-12
        assert np.abs(sh_rotation_matrix(R, order) @ f - ref).max() < 1e-12


def test_worked_example_lobe_at_z_turns_to_x():
    R = euler_to_matrix(90, 0, 0)            # 90 deg about +Y
    assert np.allclose(R @ [0, 0, 1], [1, 0, 0])
    for order in (2, 5):
        assert np.allclose(rotate_sh(eval_sh([0, 0, 1], order), R), eval_sh([1, 0, 0], order))


def test_composition_inverse_and_identity():
    order = 8
    A, B = ROTS[0], ROTS[1]
    DA, DB, DAB = sh_rotation_matrix(np.stack([A, B, A @ B]), order)
    assert np.abs(DA @ DB - DAB).max() < 1e-12
    assert np.abs(sh_rotation_matrix(A.T, order) - DA.T).max() < 1e-12
    assert np.abs(sh_rotation_matrix(np.eye(3), order) - np.eye(order * order)).max() < 1e-15


def test_orthogonal_to_1e_10_at_order_20():
    D = sh_rotation_matrix(ROTS, 20)
    assert D.shape == (6, 400, 400)
    assert np.abs(D @ np.swapaxes(D, 1, 2) - np.eye(400)).max() < 1e-10


def test_block_diagonal():
    D = sh_rotation_matrix(ROTS[0], 5)
    l = np.repeat(np.arange(5), 2 * np.arange(5) + 1)
    assert np.all(D[l[:, None] != l[None, :]] == 0)


def test_zh_rotation_equals_full_rotation_of_the_zh_vector():
    order = 6
    zh = clamped_cosine_zh(order)
    on_z = zh_to_sh(zh, [0, 0, 1])
    for R in ROTS[:3]:
        axis = R @ [0, 0, 1]
        assert np.abs(zh_to_sh(zh, axis) - rotate_sh(on_z, R)).max() < 1e-13


def test_rotate_z_equals_general_rotation_about_z():
    f = np.random.default_rng(1).normal(size=(49, 2))
    for a in (0.3, -2.0, np.pi):
        Rz = Rotation.from_rotvec([0, 0, a]).as_matrix()
        assert np.abs(rotate_sh_z(f, a) - rotate_sh(f, Rz)).max() < 1e-13
    assert np.allclose(rotate_sh_z(f, 30, degrees=True), rotate_sh_z(f, np.pi / 6))


def test_batch_equals_dense_matrices_including_degenerate_angles():
    order = 9
    special = np.stack([
        np.eye(3), euler_to_matrix(0, 0, 37), euler_to_matrix(0, 180, 0), euler_to_matrix(20, 180, 5),
        euler_to_matrix(0, 1e-9, 0), Rotation.from_rotvec([1e-9, 1e-9, 1.0]).as_matrix(),
        Rotation.from_rotvec([np.pi, 0, 0]).as_matrix(), Rotation.from_rotvec([0, np.pi, 1e-12]).as_matrix(),
    ])
    Rs = np.concatenate([special, Rotation.random(40, random_state=3).as_matrix()])
    f = np.random.default_rng(2).normal(size=(len(Rs), 3, order * order))
    ref = np.einsum("kij,krj->kri", sh_rotation_matrix(Rs, order), f)
    assert np.abs(rotate_sh_batch(f, Rs) - ref).max() < 1e-12
    out32 = rotate_sh_batch(f.astype(np.float32), Rs)
    assert out32.dtype == np.float32 and np.abs(out32 - ref).max() < 1e-5


def test_transfer_layout_axis_and_dtypes():
    R = ROTS[2]
    f = np.random.default_rng(3).normal(size=(5, 3, 16))            # (..., n)
    ref = np.einsum("ij,pcj->pci", sh_rotation_matrix(R, 4), f)
    assert np.abs(rotate_sh(f, R, axis=-1) - ref).max() < 1e-13
    assert rotate_sh(f.astype(np.float32), R, axis=-1).dtype == np.float32


def test_euler_convention():
    assert np.allclose(euler_to_matrix(0, 90, 0) @ [0, 1, 0], [0, 0, 1])     # pitch about +X
    assert np.allclose(euler_to_matrix(0, 0, 90) @ [1, 0, 0], [0, 1, 0])     # roll about +Z
    y, p, r = 30.0, -20.0, 75.0
    ref = Rotation.from_euler("YXZ", [y, p, r], degrees=True).as_matrix()     # intrinsic Y-X-Z = Ry Rx Rz
    assert np.allclose(euler_to_matrix(y, p, r), ref)
    assert euler_to_matrix(np.zeros(4), 0, 0).shape == (4, 3, 3)


@pytest.mark.parametrize("R, match", [
    (np.eye(2), r"\(\.\.\., 3, 3\)"),
    (np.diag([1.0, 1.0, -1.0]), "determinant"),
    (np.eye(3) * 1.001, "orthonormal"),
    (np.full((3, 3), np.nan), "NaN"),
])
def test_bad_rotations_raise(R, match):
    with pytest.raises(PrtkitError, match=match):
        sh_rotation_matrix(R, 3)
    with pytest.raises(PrtkitError, match=match):
        rotate_sh(np.zeros(9), R)
    if R.shape == (3, 3):
        with pytest.raises(PrtkitError, match=match):
            rotate_sh_batch(np.zeros((2, 9)), np.stack([np.eye(3), R]))


def test_bad_coefficient_shapes_raise():
    with pytest.raises(PrtkitError, match="square"):
        rotate_sh(np.zeros(8), np.eye(3))
    with pytest.raises(PrtkitError, match="match"):
        rotate_sh_batch(np.zeros((3, 9)), np.stack([np.eye(3)] * 2))
    with pytest.raises(PrtkitError, match="axis"):
        rotate_sh(np.zeros(9), np.eye(3), axis=2)
    with pytest.raises(PrtkitError, match="order"):
        sh_rotation_matrix(np.eye(3), 0)


def test_batch_paths_agree_large_and_small():
    # the large batch takes the parallel lane kernel, a single vector the per-vector kernel
    order = 6
    Rs = Rotation.random(700, random_state=9).as_matrix()
    f = np.random.default_rng(4).normal(size=(700, 3, order * order))
    ref = np.einsum("kij,krj->kri", sh_rotation_matrix(Rs, order), f)
    assert np.abs(rotate_sh_batch(f, Rs) - ref).max() < 1e-12
    assert np.abs(rotate_sh_batch(f[:1, :1], Rs[:1]) - ref[:1, :1]).max() < 1e-12
    assert np.abs(rotate_sh_batch(f[:, 0], Rs) - ref[:, 0]).max() < 1e-12
