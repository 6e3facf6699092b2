"""Relighting: exit radiance of every baked sample under new SH lighting.

For diffuse PRT the exit radiance at sample p is a dot product per colour channel (Sloan, Kautz & Snyder 2002,
eq. 7; talk text "Precomputed Lighting", sec. "Diffuse transfer"):

    L_out[p, k] = intensity * sum_i T[p, k, i] * L'[i, k],        L' = rotate_sh(L, R)

where L (order**2, 3) are the radiance coefficients of the distant lighting and R turns the lighting
(g(d) = f(R^T d), docs/conventions.md). Turning the light by R is the same as turning the object by R^T,
which is why only the 3-channel light is rotated, never the (n, c, order**2) transfer.

`exit_radiance` is the one public entry for both formats: a PRTData is relit by the dot product above, a
PRTCData (.prtc) from its compressed form (`prtkit.compress.exit_radiance`, the CPCA kernel).
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from ..io.prtfile import PRTData

__all__ = ["exit_radiance", "prepare_light", "rotation_matrix", "transfer_of"]


def rotation_matrix(rotation) -> np.ndarray | None:
    """(3, 3) float64 rotation from None, a 3x3 matrix, or (yaw, pitch, roll) in degrees.

    Yaw turns about +Y (up), pitch about +X, roll about +Z, composed as
    `prtkit.sh.rotation.euler_to_matrix(yaw, pitch, roll, degrees=True)`.

    Examples
    --------
    >>> rotation_matrix(None) is None
    True
    """
    if rotation is None:
        return None
    r = np.asarray(rotation, dtype=np.float64)
    if r.shape == (3,):
        from ..sh.rotation import euler_to_matrix  # the SH area owns the Euler convention

        return np.asarray(euler_to_matrix(float(r[0]), float(r[1]), float(r[2]), degrees=True), dtype=np.float64)
    if r.shape != (3, 3) or not np.all(np.isfinite(r)):
        raise PrtkitError(f"rotation must be (yaw, pitch, roll) degrees or a 3x3 matrix, got shape {r.shape}")
    if not np.allclose(r @ r.T, np.eye(3), atol=1e-5) or np.linalg.det(r) < 0:
        raise PrtkitError("rotation matrix is not a proper rotation (R R^T != I or det(R) < 0)")
    return r


def prepare_light(light, order: int, rotation=None, intensity: float = 1.0) -> np.ndarray:
    """Rotate, scale and fit lighting coefficients to a bake's order.

    Parameters
    ----------
    light : (m, 3) array_like, m a square number
        Radiance SH coefficients, SH axis first, RGB last.
    order : int
        The bake's SH order. Extra bands are dropped (exact: the basis is orthonormal and the transfer has no
        energy there); missing bands are zero.
    rotation : None, (3, 3) or (yaw, pitch, roll) degrees
        Turns the lighting: the result describes g(d) = f(R^T d).
    intensity : float
        Linear scale.

    Returns
    -------
    (order**2, 3) float64

    Examples
    --------
    >>> prepare_light(np.ones((4, 3)), order=1, intensity=2.0).tolist()
    [[2.0, 2.0, 2.0]]
    """
    L = np.asarray(light, dtype=np.float64)
    if L.ndim != 2 or L.shape[1] != 3:
        raise PrtkitError(f"lighting coefficients must have shape (order**2, 3), got {L.shape}")
    m = L.shape[0]
    lo = int(round(np.sqrt(m)))
    if lo * lo != m or m == 0:
        raise PrtkitError(f"lighting has {m} coefficients, not a square number (order**2)")
    if not np.all(np.isfinite(L)):
        raise PrtkitError("lighting coefficients contain NaN or infinite values")
    intensity = float(intensity)
    if not np.isfinite(intensity):
        raise PrtkitError(f"intensity must be a finite number, got {intensity}")
    R = rotation_matrix(rotation)
    if R is not None and not np.allclose(R, np.eye(3)):
        from ..sh.rotation import rotate_sh  # the SH area's rotation (band-wise, exact)

        L = np.asarray(rotate_sh(L, R), dtype=np.float64)
    n = order * order
    out = np.zeros((n, 3))
    k = min(n, m)
    out[:k] = L[:k]
    return out * intensity


def transfer_of(prt: PRTData, bounce=None) -> np.ndarray:
    """The (n, c, order**2) transfer to relight: the total (bounce None or 'all') or bounce k's part.

    Bounce 0 is the direct term (shadowed or not); bounce k the light that arrives after k diffuse
    interreflections. Raise PrtkitError if the bake has no such bounce.
    """
    if bounce is None or (isinstance(bounce, str) and bounce.lower() in ("all", "total")):
        return prt.transfer
    try:
        k = int(bounce)
    except (TypeError, ValueError):
        raise PrtkitError(f"bounce must be an integer >= 0 or 'all', got {bounce!r}") from None
    if prt.bounces is None:
        if k == 0 and prt.metadata.get("mode") in ("unshadowed", "shadowed"):
            return prt.transfer  # a direct-only bake is its own bounce 0
        raise PrtkitError(f"this bake has no per-bounce parts (mode {prt.metadata.get('mode', '?')!r}); "
                          "bake with bounces kept to render one bounce")
    if not 0 <= k < prt.bounces.shape[0]:
        raise PrtkitError(f"bounce {k} is not in the bake (it has bounces 0..{prt.bounces.shape[0] - 1})")
    return prt.bounces[k]


def exit_radiance(prt, light, rotation=None, intensity: float = 1.0, bounce=None) -> np.ndarray:
    """Exit radiance of every sample under SH lighting (eq. at the top of this module), for .prt and .prtc data.

    Parameters
    ----------
    prt : PRTData or PRTCData
        The bake, or its CPCA compression (relit without decompressing; only the total transfer, so `bounce`
        must be None or 'all'). Monochrome transfer (c = 1) is applied to each light channel; albedo is
        multiplied in when the bake keeps it apart (`albedo_applied` False).
    light : (m, 3) array_like
        Radiance SH coefficients (any order; fitted to the bake's, see `prepare_light`).
    rotation : None, (3, 3) or (yaw, pitch, roll) degrees
        Turns the lighting by R before relighting.
    intensity : float
        Linear scale of the light.
    bounce : None, 'all' or int
        Total transfer, or the part that arrives after that many bounces.

    Returns
    -------
    (n_samples, 3) float32 linear radiance.

    Examples
    --------
    >>> rad = exit_radiance(prt, coeffs, rotation=(90, 0, 0))      # doctest: +SKIP
    """
    L = prepare_light(light, prt.order, rotation, intensity)
    if not isinstance(prt, PRTData):
        from ..compress import exit_radiance as cpca_exit_radiance   # compress < render: a downward import

        if bounce is not None and not (isinstance(bounce, str) and bounce.lower() in ("all", "total")):
            raise PrtkitError("a compressed .prtc holds only the total transfer; per-bounce images need the .prt")
        return np.ascontiguousarray(cpca_exit_radiance(prt, L), dtype=np.float32)
    T = transfer_of(prt, bounce)
    if T.shape[1] == 3:
        out = np.einsum("pci,ic->pc", T, L.astype(np.float32), optimize=True)
    else:
        out = T[:, 0, :] @ L.astype(np.float32)
    if not prt.albedo_applied:
        out = out * prt.albedo
    return np.ascontiguousarray(out, dtype=np.float32)
