"""Real spherical-harmonic basis: indexing and evaluation (docs/conventions.md, sections 1-2).

Convention: real, orthonormal on the unit sphere, Condon-Shortley phase included (as DirectX's
XMSHEvalDirection), index i = l*l + l + m, "order" = number of bands (order 3 -> 9 coefficients).

Evaluation uses the recurrences for fully normalised associated Legendre functions written in Cartesian form
(Sloan, "Efficient Spherical Harmonic Evaluation", JCGT 2013): with z = cos(theta) and
C_m + i S_m = (x + i y)^m,

    Y_l0  = P~_l0(z)
    Y_lm  = sqrt(2) P~_lm(z) C_m      (m > 0)
    Y_l-m = sqrt(2) P~_lm(z) S_m      (m > 0)

where P~_lm = N_lm P_l^m / sin^m(theta) is a polynomial in z, obtained from
    P~_00 = 1/sqrt(4 pi),  P~_mm = -sqrt((2m+1)/(2m)) P~_(m-1)(m-1),
    P~_(m+1)m = sqrt(2m+3) z P~_mm,
    P~_lm = a_lm (z P~_(l-1)m - b_lm P~_(l-2)m),
    a_lm = sqrt((4l^2-1)/(l^2-m^2)),  b_lm = sqrt(((l-1)^2-m^2)/(4(l-1)^2-1)).
No factorials appear, so the evaluation is stable to high order.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError

__all__ = [
    "MAX_ORDER", "n_coeffs", "sh_index", "band_of", "check_order", "normalize_directions", "eval_sh",
    "eval_sh_grad",
]

#: Highest order (number of bands) the library accepts.
MAX_ORDER = 64


def n_coeffs(order: int) -> int:
    """Number of coefficients of an order-`order` SH expansion: order**2."""
    return order * order


def sh_index(l: int, m: int) -> int:
    """Flat coefficient index of band l, degree m: l*l + l + m."""
    return l * l + l + m


def band_of(order: int) -> np.ndarray:
    """(order**2,) int64: the band l of every coefficient index."""
    return np.repeat(np.arange(order), 2 * np.arange(order) + 1)


def check_order(order, name: str = "order", min_order: int = 1, max_order: int = MAX_ORDER) -> int:
    """Validate an SH order and return it as int; raise PrtkitError naming `name` otherwise."""
    if isinstance(order, (bool, np.bool_)) or not isinstance(order, (int, np.integer)):
        raise PrtkitError(f"{name} must be an integer, got {order!r}")
    if not (min_order <= order <= max_order):
        raise PrtkitError(f"{name} must be between {min_order} and {max_order}, got {order}")
    return int(order)


def normalize_directions(directions, name: str = "directions") -> np.ndarray:
    """Return `directions` (..., 3) scaled to unit length, as float32 or float64.

    Non-unit vectors are normalised; zero-length or non-finite ones raise PrtkitError.
    """
    d = np.asarray(directions)
    if d.dtype not in (np.float32, np.float64):
        d = d.astype(np.float64)
    if d.ndim == 0 or d.shape[-1] != 3:
        raise PrtkitError(f"{name} must have shape (..., 3), got {d.shape}")
    if not np.all(np.isfinite(d)):
        raise PrtkitError(f"{name} contain NaN or infinite values")
    norm = np.sqrt(np.sum(d * d, axis=-1, keepdims=True))
    if np.any(norm == 0):
        raise PrtkitError(f"{name} contain a zero-length vector")
    return d / norm


def _legendre_coefficients(order: int) -> tuple[np.ndarray, np.ndarray]:
    """The recurrence constants a_lm, b_lm as (order, order) float64 arrays indexed [l, m]."""
    a = np.zeros((order, order))
    b = np.zeros((order, order))
    for m in range(order):
        for l in range(m + 2, order):
            a[l, m] = np.sqrt((4.0 * l * l - 1.0) / (l * l - m * m))
            b[l, m] = np.sqrt(((l - 1.0) ** 2 - m * m) / (4.0 * (l - 1.0) ** 2 - 1.0))
    return a, b


def _prepare_directions(directions, name: str = "directions") -> np.ndarray:
    """(..., 3) float32/float64 C-contiguous array of `directions`; other dtypes become float64."""
    d = np.asarray(directions)
    if d.dtype not in (np.float32, np.float64):
        if not (np.issubdtype(d.dtype, np.number) or d.dtype == np.bool_):
            raise PrtkitError(f"{name} must be numeric, got dtype {d.dtype}")
        d = d.astype(np.float64)
    if d.ndim == 0 or d.shape[-1] != 3:
        raise PrtkitError(f"{name} must have shape (..., 3), got {d.shape}")
    return np.ascontiguousarray(d)


def _raise_bad_directions(d: np.ndarray, name: str) -> None:
    if not np.all(np.isfinite(d)):
        raise PrtkitError(f"{name} contain NaN or infinite values")
    raise PrtkitError(f"{name} contain a zero-length vector")


def eval_sh(directions, order: int, out: np.ndarray | None = None) -> np.ndarray:
    """Evaluate the real SH basis Y_i(d / |d|) at directions (docs/conventions.md, sec. 2).

    Parameters
    ----------
    directions : (..., 3) float32 or float64
        Directions; non-unit vectors are normalised (inside the kernel, no copy). Zero-length or non-finite
        vectors raise PrtkitError. Other numeric dtypes are converted to float64.
    order : int
        Number of bands, 1..MAX_ORDER.
    out : (..., order**2) array, optional
        C-contiguous output buffer of the directions' dtype (reuse it to skip the allocation).

    Returns
    -------
    (..., order**2) ndarray of the directions' float dtype (float32 values are computed in float64).

    Examples
    --------
    >>> eval_sh([0.0, 0.0, 1.0], 2).round(7)
    array([ 0.2820948, -0.       ,  0.4886025, -0.       ])
    """
    order = check_order(order)
    d = _prepare_directions(directions)
    from ._kernels import eval_sh_into

    lead = d.shape[:-1]
    shape = lead + (order * order,)
    if out is None:
        out = np.empty(shape, dtype=d.dtype)
    elif (not isinstance(out, np.ndarray) or out.shape != shape or out.dtype != d.dtype
          or not out.flags.c_contiguous):
        raise PrtkitError(f"out must be a C-contiguous array of shape {shape} and dtype {d.dtype}")
    if eval_sh_into(d.reshape(-1, 3), order, out.reshape(-1, order * order)):
        _raise_bad_directions(d, "directions")
    return out


def eval_sh_grad(directions, order: int) -> tuple[np.ndarray, np.ndarray]:
    """SH values and their analytic gradients with respect to the direction (docs/conventions.md, sec. 2).

    The gradient is that of the function extended off the sphere as G_i(d) = Y_i(d / |d|): it is tangent to
    the sphere (orthogonal to d) and scales as 1/|d|. At a unit direction it is the surface gradient of Y_i.
    Chain rule: for a unit-speed path d(t) on the sphere, dY_i/dt = grad_i . d'(t).

    Parameters
    ----------
    directions : (..., 3) float32 or float64
        Directions, not necessarily unit; zero-length or non-finite ones raise PrtkitError.
    order : int
        Number of bands, 1..MAX_ORDER.

    Returns
    -------
    values : (..., order**2) of the directions' float dtype
    grad : (..., order**2, 3) of the same dtype; grad[..., i, :] = dG_i/dd.

    Examples
    --------
    >>> v, g = eval_sh_grad([0.0, 0.0, 2.0], 2)   # Y11 = -0.4886 x: gradient (-0.4886, 0, 0) / |d|
    >>> g[3].round(7)
    array([-0.2443013,  0.       ,  0.       ])
    """
    order = check_order(order)
    d = _prepare_directions(directions)
    from ._kernels import eval_sh_grad_into

    lead = d.shape[:-1]
    n = order * order
    out = np.empty(lead + (n,), dtype=d.dtype)
    grad = np.empty(lead + (n, 3), dtype=d.dtype)
    if eval_sh_grad_into(d.reshape(-1, 3), order, out.reshape(-1, n), grad.reshape(-1, n, 3)):
        _raise_bad_directions(d, "directions")
    return out, grad


def eval_sh_numpy(d: np.ndarray, order: int) -> np.ndarray:
    """Reference evaluation in plain NumPy on unit directions (n, 3); returns (n, order**2)."""
    x, y, z = d[:, 0], d[:, 1], d[:, 2]
    n = d.shape[0]
    out = np.empty((n, order * order), dtype=d.dtype)
    a, b = _legendre_coefficients(order)
    c_prev, s_prev = np.ones_like(x), np.zeros_like(x)  # C_0, S_0
    pmm = 1.0 / np.sqrt(4.0 * np.pi)
    sqrt2 = np.sqrt(2.0)
    for m in range(order):
        if m > 0:
            pmm = -np.sqrt((2.0 * m + 1.0) / (2.0 * m)) * pmm
            c_prev, s_prev = x * c_prev - y * s_prev, x * s_prev + y * c_prev
        p_lm2 = np.full_like(x, pmm)          # P~_mm
        p_lm1 = None
        for l in range(m, order):
            if l == m:
                p = p_lm2
            elif l == m + 1:
                p = np.sqrt(2.0 * m + 3.0) * z * p_lm2
                p_lm1 = p
            else:
                p = a[l, m] * (z * p_lm1 - b[l, m] * p_lm2)
                p_lm2, p_lm1 = p_lm1, p
            if m == 0:
                out[:, l * l + l] = p
            else:
                out[:, l * l + l + m] = sqrt2 * p * c_prev
                out[:, l * l + l - m] = sqrt2 * p * s_prev
    return out
