"""Rotation of SH coefficients at any order (docs/conventions.md, sec. 6).

Convention: rotating coefficients f by a 3x3 rotation R gives the coefficients of g(d) = f(R^T d), so a lobe
pointing along a rotates to point along R a. The map R -> D(R) is a group homomorphism: D(R1 R2) = D(R1) D(R2),
D(R^T) = D(R)^T, and D(R) is block diagonal with one (2l+1) x (2l+1) orthogonal block per band.

Two algorithms, both exact to rounding:

- Dense matrices (`sh_rotation_matrix`): the Ivanic-Ruedenberg recurrences (J. Phys. Chem. 100,
  6342 (1996) and the 1998 erratum) build band l from band l-1 and the 3x3 matrix itself, for real SH with the
  Condon-Shortley phase; band 1 is R permuted to (y, z, x) with the signs of Y_1m = (-y, z, -x) * 0.4886.
- Application to coefficients (`rotate_sh`, `rotate_sh_batch`): R = Rz(alpha) Ry(beta) Rz(gamma) with
  Ry(beta) = X Rz(beta) X^T, X = Rx(-90 deg). Rotations about z cost O(order^2); D(X) and D(X^T) are fixed,
  sparse (a quarter of their block entries are non-zero) and computed once per order, so no per-rotation
  matrix is built: per vector, three z rotations and two sparse products.
"""

from __future__ import annotations

from math import isqrt

import numpy as np

from ..errors import PrtkitError
from . import _kernels
from .basis import check_order

__all__ = [
    "sh_rotation_matrix", "rotate_sh", "rotate_sh_batch", "rotate_sh_z", "euler_to_matrix", "check_rotation",
    "ORTHONORMAL_TOL",
]

#: How far R^T R may be from the identity (max abs entry) for R to count as a rotation.
ORTHONORMAL_TOL = 1e-6


def check_rotation(R, name: str = "R") -> np.ndarray:
    """Validate rotation matrices (..., 3, 3); return them as C-contiguous float64.

    Raises PrtkitError when the shape is not (..., 3, 3), an entry is not finite, R^T R differs from I by more
    than ORTHONORMAL_TOL, or det R < 0 (a reflection: SH rotation matrices cannot represent it).
    """
    R = np.asarray(R)
    if not (np.issubdtype(R.dtype, np.floating) or np.issubdtype(R.dtype, np.integer)):
        raise PrtkitError(f"{name} must be a numeric array, got dtype {R.dtype}")
    if R.ndim < 2 or R.shape[-2:] != (3, 3):
        raise PrtkitError(f"{name} must have shape (..., 3, 3), got {R.shape}")
    R = np.ascontiguousarray(R, dtype=np.float64)
    flat = R.reshape(-1, 3, 3)
    status = _kernels.check_rotations(flat, ORTHONORMAL_TOL)
    if status.any():
        k = int(np.flatnonzero(status)[0])
        where = "" if R.ndim == 2 else f" (matrix {np.unravel_index(k, R.shape[:-2])})"
        why = {1: "contains NaN or infinite values",
               2: f"is not orthonormal (|R^T R - I| > {ORTHONORMAL_TOL:g})",
               3: "has determinant -1 (a reflection, not a rotation)"}[int(status[k])]
        raise PrtkitError(f"{name}{where} {why}")
    return R


def sh_rotation_matrix(R, order: int) -> np.ndarray:
    """Dense block-diagonal SH rotation matrix D(R) (Ivanic-Ruedenberg), batched over leading axes of R.

    Parameters
    ----------
    R : (..., 3, 3) array_like
        Rotation matrices (orthonormal to 1e-6, det +1).
    order : int
        Number of bands.

    Returns
    -------
    (..., order**2, order**2) float64 with D @ f = coefficients of f(R^T d).

    Examples
    --------
    >>> D = sh_rotation_matrix(euler_to_matrix(90, 0, 0), 2)   # 90 deg about +Y: +z -> +x
    >>> (D @ [0, 0, 1, 0]).round(12).tolist()   # Y10 (z) becomes -Y11 (x, since Y11 = -0.4886 x)
    [0.0, 0.0, 0.0, -1.0]
    """
    order = check_order(order)
    R = check_rotation(R)
    lead = R.shape[:-2]
    n = order * order
    flat = R.reshape(-1, 3, 3)
    out = np.zeros((flat.shape[0], n, n))
    _kernels.rotation_matrices_into(flat, order, out)
    return out.reshape(lead + (n, n))


def _order_of(n: int, name: str) -> int:
    order = isqrt(n)
    if order * order != n or order < 1:
        raise PrtkitError(f"{name} has {n} coefficients along the SH axis, which is not a square number")
    return check_order(order, name=f"order of {name}")


def _to_last(c: np.ndarray, ax: int) -> np.ndarray:
    """View of c with axis ax moved last (cheap paths for the two layouts used in practice)."""
    if ax == c.ndim - 1:
        return c
    if c.ndim == 2:
        return c.T
    return np.moveaxis(c, ax, -1)


def _from_last(c: np.ndarray, ax: int) -> np.ndarray:
    """Inverse of _to_last."""
    if ax == c.ndim - 1:
        return c
    if c.ndim == 2:
        return c.T
    return np.moveaxis(c, -1, ax)


def _sh_axis(c: np.ndarray, axis) -> int:
    if isinstance(axis, bool) or not isinstance(axis, (int, np.integer)) or not -c.ndim <= axis < c.ndim:
        raise PrtkitError(f"axis {axis!r} is out of range for coefficients of shape {c.shape}")
    return int(axis) % c.ndim


def rotate_sh(coeffs, R, axis: int = 0) -> np.ndarray:
    """Rotate SH coefficients by one rotation R: coefficients of g(d) = f(R^T d).

    Parameters
    ----------
    coeffs : array_like
        SH coefficients with the SH axis at `axis`: lighting layout (n,) or (n, c) with axis=0 (default);
        transfer layout (..., n) with axis=-1.
    R : (3, 3) array_like
        Rotation matrix.
    axis : int
        The SH axis of `coeffs`.

    Returns
    -------
    ndarray of coeffs' shape; float32 input stays float32, anything else becomes float64.

    Examples
    --------
    >>> from prtkit.sh import eval_sh
    >>> f = eval_sh([0, 0, 1], 3)                    # a lobe at +z (projected delta)
    >>> g = rotate_sh(f, euler_to_matrix(90, 0, 0))  # 90 deg about +Y
    >>> np.allclose(g, eval_sh([1, 0, 0], 3))        # now at +x
    True
    """
    c = np.asarray(coeffs)
    if c.ndim == 0:
        raise PrtkitError("coeffs must have at least one axis (the SH axis)")
    ax = _sh_axis(c, axis)
    order = _order_of(c.shape[ax], "coeffs")
    R = check_rotation(R)
    if R.shape != (3, 3):
        raise PrtkitError(f"R must be one (3, 3) matrix for rotate_sh (use rotate_sh_batch for many), got {R.shape}")
    dtype = np.float32 if c.dtype == np.float32 else np.float64
    x = np.ascontiguousarray(_to_last(c, ax), dtype=np.float64)
    lead = x.shape[:-1]
    x2 = x.reshape(1, -1, order * order)
    out = np.empty_like(x2)
    _kernels.rotate_zyz_into(R.reshape(1, 3, 3), x2, order, out)   # same result as D(R) @ f, cheaper
    return _from_last(out.reshape(lead + (order * order,)), ax).astype(dtype, copy=False)


def rotate_sh_batch(coeffs, R) -> np.ndarray:
    """Rotate m coefficient sets by m rotations, one each (deformable PRT: one rotation per vertex).

    Parameters
    ----------
    coeffs : (m, ..., n) array_like
        SH axis last (transfer layout); every vector in coeffs[k] is rotated by R[k].
    R : (m, 3, 3) array_like
        Rotations, validated in a compiled kernel (orthonormal to 1e-6, det +1).

    Returns
    -------
    (m, ..., n) ndarray; float32 input stays float32, anything else becomes float64.

    Notes
    -----
    Uses the ZYZ factorisation of the module docstring; cost per vector is about 2 * sum_l (2l+1)^2
    multiply-adds plus three rotations about z, and nothing per rotation is stored.

    Examples
    --------
    >>> from prtkit.sh import eval_sh
    >>> f = np.stack([eval_sh([0, 0, 1], 4)] * 2)
    >>> R = np.stack([np.eye(3), euler_to_matrix(0, -90, 0)])   # -90 deg about +X: +z -> +y
    >>> np.allclose(rotate_sh_batch(f, R)[1], eval_sh([0, 1, 0], 4))
    True
    """
    c = np.asarray(coeffs)
    if c.ndim < 2:
        raise PrtkitError(f"coeffs must have shape (m, ..., n), got {c.shape}")
    R = check_rotation(R)
    if R.ndim != 3 or R.shape[0] != c.shape[0]:
        raise PrtkitError(f"R must have shape ({c.shape[0]}, 3, 3) to match coeffs {c.shape}, got {R.shape}")
    order = _order_of(c.shape[-1], "coeffs")
    dtype = np.float32 if c.dtype == np.float32 else np.float64
    rows = int(np.prod(c.shape[1:-1], dtype=np.int64))
    x = np.ascontiguousarray(c, dtype=np.float64).reshape(c.shape[0], rows, c.shape[-1])
    out = np.empty_like(x)
    _kernels.rotate_zyz_into(R, x, order, out)
    return out.reshape(c.shape).astype(dtype, copy=False)


def rotate_sh_z(coeffs, angle: float, axis: int = 0, degrees: bool = False) -> np.ndarray:
    """Rotate SH coefficients about +z by `angle` (right-handed): g(d) = f(Rz(angle)^T d). O(n) per vector.

    For each band l and m > 0 the pair (f_l,m, f_l,-m) turns by m * angle (sec. 6):
    g_l,m = f_l,m cos(m a) - f_l,-m sin(m a),   g_l,-m = f_l,m sin(m a) + f_l,-m cos(m a).

    Parameters
    ----------
    coeffs : array_like, SH axis at `axis` (0: lighting layout (n,) / (n, c); -1: transfer layout).
    angle : float, radians (or degrees with degrees=True).

    Returns
    -------
    ndarray of coeffs' shape (float32 stays float32, else float64).

    Examples
    --------
    >>> from prtkit.sh import eval_sh
    >>> np.allclose(rotate_sh_z(eval_sh([1, 0, 0], 3), 90, degrees=True), eval_sh([0, 1, 0], 3))
    True
    """
    c = np.asarray(coeffs)
    if c.ndim == 0:
        raise PrtkitError("coeffs must have at least one axis (the SH axis)")
    if not np.isfinite(angle):
        raise PrtkitError(f"angle must be finite, got {angle}")
    ax = _sh_axis(c, axis)
    order = _order_of(c.shape[ax], "coeffs")
    a = np.deg2rad(angle) if degrees else float(angle)
    dtype = np.float32 if c.dtype == np.float32 else np.float64
    x = _to_last(np.asarray(c, dtype=np.float64), ax)
    out = x.copy()
    for l in range(1, order):
        base = l * l + l
        m = np.arange(1, l + 1)
        cs, sn = np.cos(m * a), np.sin(m * a)
        fp, fm = x[..., base + m], x[..., base - m]
        out[..., base + m] = fp * cs - fm * sn
        out[..., base - m] = fp * sn + fm * cs
    return _from_last(out, ax).astype(dtype, copy=False)


def euler_to_matrix(yaw, pitch, roll, degrees: bool = True) -> np.ndarray:
    """Rotation matrix from yaw (about +Y, up), pitch (about +X) and roll (about +Z), right-handed.

    Applied roll first, then pitch, then yaw: R = Ry(yaw) @ Rx(pitch) @ Rz(roll), so a vector v maps to R v.
    Positive angles turn counter-clockwise when looking down the axis towards the origin (yaw 90 deg takes
    +Z to +X; pitch 90 deg takes +Y to +Z; roll 90 deg takes +X to +Y). Inputs broadcast: scalars give (3, 3),
    arrays of shape S give (*S, 3, 3).

    Examples
    --------
    >>> (euler_to_matrix(90, 0, 0) @ [0, 0, 1]).round(12).tolist()
    [1.0, 0.0, 0.0]
    """
    yaw, pitch, roll = np.broadcast_arrays(*(np.asarray(v, dtype=np.float64) for v in (yaw, pitch, roll)))
    if not (np.all(np.isfinite(yaw)) and np.all(np.isfinite(pitch)) and np.all(np.isfinite(roll))):
        raise PrtkitError("yaw, pitch and roll must be finite")
    if degrees:
        yaw, pitch, roll = np.deg2rad(yaw), np.deg2rad(pitch), np.deg2rad(roll)
    cy, sy = np.cos(yaw), np.sin(yaw)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cr, sr = np.cos(roll), np.sin(roll)
    o, z = np.ones_like(cy), np.zeros_like(cy)
    ry = np.stack([np.stack([cy, z, sy], -1), np.stack([z, o, z], -1), np.stack([-sy, z, cy], -1)], -2)
    rx = np.stack([np.stack([o, z, z], -1), np.stack([z, cp, -sp], -1), np.stack([z, sp, cp], -1)], -2)
    rz = np.stack([np.stack([cr, -sr, z], -1), np.stack([sr, cr, z], -1), np.stack([z, z, o], -1)], -2)
    return ry @ rx @ rz
