"""Windowing (deringing) of SH expansions (docs/conventions.md, sec. 8).

Truncating a sharp signal to a few bands rings (Gibbs): a small bright light source projected to order 3..6
reconstructs with negative lobes, which shade as negative light. Scaling band l by a factor w_l that falls
towards 0 at the cut-off trades sharpness for less ringing (Sloan, "Stupid Spherical Harmonics (SH) Tricks",
GDC 2008, sec. "Windowing"). A window is a zonal kernel, so windowing is a convolution and commutes with
rotation. With the window width w (in bands; default `order`, the first band that is not stored):

- Hanning:  w_l = (1 + cos(pi l / w)) / 2      for l < w, else 0
- Lanczos:  w_l = sin(pi l / w) / (pi l / w)   for 0 < l < w, w_0 = 1, else 0   (the sigma factors)

A larger width is a gentler window (w -> infinity leaves the coefficients unchanged). The automatic window
searches, by bisection on 1 / width, the gentlest Hanning window whose reconstruction is non-negative
everywhere (Sloan's deringing); the minimum of a reconstruction is found by dense sampling and a local
refinement with the analytic gradient (`eval_sh_grad`).

Non-negative light is sufficient for non-negative shading, but far from necessary. What is shown is the exit
radiance of each relit sample, e_p = sum_i T_pi L_i = integral of T_p(w) L(w) over the sphere with T_p >= 0
(visibility x cosine x albedo, Sloan, Kautz & Snyder 2002, eq. 7), and that needs only e_p >= 0. When the
transfer being relit is known, `exit_window` bisects the same Hanning family for the gentlest window whose
exit radiance is non-negative at every given sample (the *exit-radiance criterion*); real probes then keep
their bands >= 2 where the reconstruction criterion keeps only bands 0 and half of 1.
"""

from __future__ import annotations

from functools import lru_cache
from math import isqrt

import numpy as np
from scipy.optimize import minimize

from ..errors import PrtkitError
from .basis import band_of, check_order, eval_sh, eval_sh_grad
from .rotation import rotate_sh

__all__ = [
    "hanning_window", "lanczos_window", "apply_window", "reconstruction_minimum", "auto_window", "exit_window",
    "window_coefficients", "WINDOW_KINDS", "EXIT_TOLERANCE",
]

#: Values accepted by `window_coefficients(kind=...)`.
WINDOW_KINDS = ("none", "hanning", "lanczos", "auto")


def _check_width(order: int, width) -> float:
    if width is None:
        return float(order)
    if isinstance(width, bool) or not isinstance(width, (int, float, np.integer, np.floating)):
        raise PrtkitError(f"window width must be a number of bands, got {width!r}")
    if not (np.isfinite(width) and width > 0):
        raise PrtkitError(f"window width must be a positive number of bands, got {width}")
    return float(width)


def hanning_window(order: int, width: float | None = None) -> np.ndarray:
    """(order,) float64 Hanning factors w_l = (1 + cos(pi l / width)) / 2 for l < width, else 0.

    Examples
    --------
    >>> hanning_window(3).round(4).tolist()          # width 3
    [1.0, 0.75, 0.25]
    """
    order = check_order(order)
    w = _check_width(order, width)
    l = np.arange(order, dtype=np.float64)
    return np.where(l < w, 0.5 * (1.0 + np.cos(np.pi * l / w)), 0.0)


def lanczos_window(order: int, width: float | None = None) -> np.ndarray:
    """(order,) float64 Lanczos sigma factors sinc(l / width) = sin(pi l / w) / (pi l / w) for l < w, else 0.

    Examples
    --------
    >>> lanczos_window(3).round(4).tolist()          # width 3
    [1.0, 0.827, 0.4135]
    """
    order = check_order(order)
    w = _check_width(order, width)
    l = np.arange(order, dtype=np.float64)
    return np.where(l < w, np.sinc(l / w), 0.0)      # np.sinc(x) = sin(pi x) / (pi x), 1 at 0


def _sh_order(c: np.ndarray, name: str = "coeffs") -> int:
    if c.ndim not in (1, 2):
        raise PrtkitError(f"{name} must have shape (n,) or (n, c) with the SH axis first, got {c.shape}")
    order = isqrt(c.shape[0])
    if order < 1 or order * order != c.shape[0]:
        raise PrtkitError(f"{name} has {c.shape[0]} coefficients, which is not a square number")
    return check_order(order, name=f"order of {name}")


def apply_window(coeffs, factors) -> np.ndarray:
    """Scale band l of `coeffs` ((n,) or (n, c), SH axis first) by factors[l] ((order,) or (order, c)).

    Examples
    --------
    >>> apply_window(np.ones(4), [1.0, 0.5]).tolist()
    [1.0, 0.5, 0.5, 0.5]
    """
    c = np.asarray(coeffs, dtype=np.float64)
    order = _sh_order(c)
    f = np.asarray(factors, dtype=np.float64)
    if f.shape[0] != order or f.ndim > 2 or (f.ndim == 2 and (c.ndim != 2 or f.shape[1] != c.shape[1])):
        raise PrtkitError(f"window factors of shape {f.shape} do not match coefficients of shape {c.shape}")
    per = f[band_of(order)]
    return c * (per[:, None] if (c.ndim == 2 and f.ndim == 1) else per)


@lru_cache(maxsize=8)
def _sample_basis(order: int) -> tuple[np.ndarray, np.ndarray]:
    """Near-uniform (Fibonacci) directions, dense enough for `order` (spacing << 1/order), and Y there."""
    n = max(2000, 64 * order * order)
    k = np.arange(n) + 0.5
    z = 1.0 - 2.0 * k / n
    phi = np.pi * (1.0 + 5.0 ** 0.5) * k
    s = np.sqrt(1.0 - z * z)
    d = np.stack([s * np.cos(phi), s * np.sin(phi), z], axis=-1)
    y = eval_sh(d, order)
    d.flags.writeable = False
    y.flags.writeable = False
    return d, y


def _refine(c: np.ndarray, order: int, d0: np.ndarray) -> tuple[float, np.ndarray]:
    """Local minimum of sum_i c_i Y_i(d / |d|) near d0, by BFGS in the tangent plane at d0.

    d(u, v) = d0 + u e1 + v e2 (normalised by the basis itself); the analytic gradient of Y(d/|d|)
    (`eval_sh_grad`) projected on e1, e2 is the exact gradient in (u, v).
    """
    e1 = np.cross(d0, [1.0, 0.0, 0.0] if abs(d0[0]) < 0.9 else [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(d0, e1)
    basis = np.stack([e1, e2])                      # (2, 3)

    def fun(uv):
        d = d0 + uv @ basis
        v, g = eval_sh_grad(d, order)
        return float(v @ c), basis @ (g.T @ c)

    res = minimize(fun, np.zeros(2), jac=True, method="BFGS", options={"gtol": 1e-10, "maxiter": 100})
    d = d0 + res.x @ basis
    d /= np.linalg.norm(d)
    v = float(eval_sh(d, order) @ c)
    v0 = float(eval_sh(d0, order) @ c)
    return (v, d) if v <= v0 else (v0, d0.copy())


def reconstruction_minimum(coeffs, candidates: int = 4) -> tuple[np.ndarray, np.ndarray]:
    """Minimum over the sphere of the function the coefficients reconstruct, and where it is.

    Dense sampling (at least 64 order^2 near-uniform directions) picks the `candidates` lowest samples per
    channel, each refined by BFGS with the analytic gradient; the lowest result wins.

    Parameters
    ----------
    coeffs : (n,) or (n, c) array_like, SH axis first.

    Returns
    -------
    min_value : (c,) float64 (shape () for (n,) input)
    direction : (c, 3) float64 unit vectors (shape (3,) for (n,) input)

    Examples
    --------
    >>> c = np.zeros(4); c[0], c[2] = 1.0, 1.0       # 0.2821 + 0.4886 z: minimum at -z
    >>> v, d = reconstruction_minimum(c)
    >>> round(float(v), 6), bool(np.allclose(d, [0, 0, -1]))
    (-0.206508, True)
    """
    c = np.asarray(coeffs, dtype=np.float64)
    order = _sh_order(c)
    c2 = c.reshape(c.shape[0], -1)
    dirs, y = _sample_basis(order)
    vals = y @ c2                                                     # (samples, channels)
    mins = np.empty(c2.shape[1])
    where = np.empty((c2.shape[1], 3))
    for ch in range(c2.shape[1]):
        best_v, best_d = np.inf, None
        for idx in np.argsort(vals[:, ch])[:candidates]:
            v, d = (vals[idx, ch], dirs[idx]) if order == 1 else _refine(c2[:, ch], order, dirs[idx])
            if v < best_v:
                best_v, best_d = v, d
        mins[ch], where[ch] = best_v, best_d
    if c.ndim == 1:
        return mins[0], where[0]
    return mins, where


def _hann_by_t(order: int, t: float) -> np.ndarray:
    """Hanning factors with width 1/t (t = 0: no window)."""
    l = np.arange(order, dtype=np.float64)
    x = l * t
    return np.where(x < 1.0, 0.5 * (1.0 + np.cos(np.pi * np.minimum(x, 1.0))), 0.0)


def auto_window(coeffs, per_channel: bool = False, tol: float = 0.0, iterations: int = 24):
    """Gentlest Hanning window that makes the reconstruction non-negative (bisection on 1 / width).

    Parameters
    ----------
    coeffs : (n,) or (n, c) array_like, SH axis first.
    per_channel : bool
        One width per channel (True) or one shared width (False, default: keeps colours in proportion).
    tol : float
        The reconstruction counts as non-negative when its minimum is >= -tol.
    iterations : int
        Bisection steps on t = 1 / width in [0, 1]; the result is the non-negative end of the bracket.

    Returns
    -------
    windowed : coefficients of coeffs' shape
    widths : (c,) float64 per-channel widths (inf where no window was needed); shared: all equal
    """
    c = np.asarray(coeffs, dtype=np.float64)
    order = _sh_order(c)
    c2 = c.reshape(c.shape[0], -1)
    groups = [[k] for k in range(c2.shape[1])] if per_channel else [list(range(c2.shape[1]))]
    t_out = np.zeros(c2.shape[1])

    _, y = _sample_basis(order)

    def ok(t, chans):
        w = apply_window(c2[:, chans], _hann_by_t(order, t))
        if np.min(y @ w) < -tol:          # a sample is already negative: no refinement needed
            return False
        m, _ = reconstruction_minimum(w, candidates=2)
        return bool(np.all(m >= -tol))

    for chans in groups:
        if ok(0.0, chans):
            continue
        lo, hi = 0.0, 1.0            # lo: rings; hi: width 1 keeps only the constant band
        for _ in range(iterations):
            mid = 0.5 * (lo + hi)
            if ok(mid, chans):
                hi = mid
            else:
                lo = mid
        t_out[chans] = hi
    factors = np.stack([_hann_by_t(order, t) for t in t_out], axis=1)    # (order, c)
    out = apply_window(c2, factors)
    widths = np.where(t_out > 0, 1.0 / np.maximum(t_out, 1e-300), np.inf)
    return out.reshape(c.shape), widths


#: `exit_window`: an exit radiance counts as non-negative when it is >= -EXIT_TOLERANCE x the largest exit radiance
#: of the constant band (max_p t_p0 L_0: the same for every window and light rotation).
EXIT_TOLERANCE = 1e-6


def _rows3(transfer, order: int, channels: int) -> np.ndarray:
    """The transfer rows as (n, 1 or channels, order**2), shape checked."""
    T = np.asarray(transfer)
    if T.ndim == 2:
        T = T[:, None, :]
    n2 = order * order
    if T.ndim != 3 or T.shape[-1] != n2 or T.shape[1] not in (1, channels):
        raise PrtkitError(f"transfer of shape {T.shape} does not match lighting with {n2} coefficients and "
                          f"{channels} channels: expected (n, {n2}) or (n, c, {n2}) with c 1 or {channels}")
    return T


def _band_exit(T: np.ndarray, lights: list, order: int) -> np.ndarray:
    """(rows x lights x channels, order) float32 exit radiance of each band alone, for each light:
    P[p, r, k, l] = sum_{i in band l} T[p, k, i] L_r[i, k] (a mono transfer row applies to every channel); one
    matrix product per band (and channel) for all the lights together."""
    L = np.stack(lights, axis=1)                                          # (order**2, lights, channels)
    n, nl, nc = T.shape[0], L.shape[1], L.shape[2]
    out = np.empty((n, nl, nc, order), dtype=np.float32)
    for l in range(order):
        sl = slice(l * l, (l + 1) * (l + 1))
        Tl = np.asarray(T[:, :, sl], dtype=np.float64)                  # (rows, 1 or c, 2l + 1)
        if Tl.shape[1] == 1:
            out[..., l] = (Tl[:, 0, :] @ L[sl].reshape(2 * l + 1, nl * nc)).reshape(n, nl, nc)
        else:
            for k in range(nc):
                out[:, :, k, l] = Tl[:, k, :] @ L[sl, :, k]
    return out.reshape(-1, order)


def _band_norms(x: np.ndarray, order: int) -> np.ndarray:
    """(..., order) Euclidean norm of each band of x (..., order**2): rotation invariant."""
    return np.stack([np.linalg.norm(x[..., l * l:(l + 1) ** 2], axis=-1) for l in range(order)], axis=-1)


def exit_window(coeffs, transfer, rotations=None, tol: float = EXIT_TOLERANCE, iterations: int = 24):
    """Gentlest Hanning window under which the relit exit radiance is non-negative (the exit-radiance
    criterion, module docstring): bisection on t = 1 / width as in `auto_window`.

    The exit radiance of sample p under the light turned by R, windowed by factors w_l (Sloan, Kautz & Snyder
    2002, eq. 7), is linear in the w_l: e_p = sum_l w_l P_pl with P_pl = t_p,l . (D_l(R) L_l), so it is split
    into bands once and each bisection step is one small product. Rows that no window in [0, 1] and no rotation
    can make negative are dropped first, exactly: e_p >= t_p0 L_0 - sum_{l>=1} |t_p,l| |L_l| (Cauchy-Schwarz;
    band norms are rotation invariant). A sample counts as non-negative when e_p >= -tol x max_p t_p0 L_0 (every
    channel; all channels share one width, so colours stay in proportion).

    Parameters
    ----------
    coeffs : (order**2,) or (order**2, c) array_like
        Radiance coefficients, SH axis first.
    transfer : (n, order**2) or (n, k, order**2) array_like, k 1 or c
        Transfer rows of the samples being relit (prtkit's transfer layout; a mono row lights every channel).
    rotations : sequence of (3, 3) rotations, optional
        The light will be shown turned by each (g(d) = f(R^T d), `prtkit.sh.rotation.rotate_sh`); every one must
        keep the samples non-negative. Default: only the light as it is.
    tol : float
        Relative tolerance (default EXIT_TOLERANCE).
    iterations : int
        Bisection steps on t in [0, 1]; the result is the non-negative end of the bracket.

    Returns
    -------
    windowed : coefficients of coeffs' shape
    width : float, the window width in bands (inf where no window was needed)

    Examples
    --------
    >>> c = np.zeros(4); c[0], c[2] = 1.0, 1.0      # rings below the horizon (reconstruction >= -0.21)
    >>> up = np.array([[0.886, 0.0, 1.023, 0.0]])   # the clamped cosine around +z: a surface facing up
    >>> w, width = exit_window(c, up)               # it sees only the bright side: nothing to window
    >>> width
    inf
    >>> down = np.array([[0.886, 0.0, -1.023, 0.0]])  # facing -z: exit radiance 0.886 - 1.023 < 0
    >>> w, width = exit_window(c, down)
    >>> bool((down @ w)[0] >= -1e-6 * 0.886), round(width, 2)    # within the tolerance
    (True, 4.19)
    """
    c = np.asarray(coeffs, dtype=np.float64)
    order = _sh_order(c)
    if not np.all(np.isfinite(c)):
        raise PrtkitError("coefficients contain NaN or infinite values")
    c2 = c.reshape(c.shape[0], -1)
    T = _rows3(transfer, order, c2.shape[1])
    norms_t = _band_norms(np.asarray(T, dtype=np.float64), order)        # (n, k, order)
    if not np.all(np.isfinite(norms_t)):
        raise PrtkitError("transfer contains NaN or infinite values")
    norms_l = _band_norms(c2.T, order)                                   # (c, order)
    ambient = np.asarray(T[:, :, 0], dtype=np.float64) * c2[0]            # (n, c): t_p0 L_0, every rotation
    lower = ambient - (norms_t[:, 0, 1:] @ norms_l[:, 1:].T if norms_t.shape[1] == 1 else
                       np.einsum("pkl,kl->pk", norms_t[:, :, 1:], norms_l[:, 1:]))
    scale = max(float(ambient.max()), 0.0) if ambient.size else 0.0
    at_risk = np.nonzero((lower < -tol * scale).any(axis=1))[0]
    Tr = np.asarray(T[at_risk])
    lights = [c2]
    if rotations is not None:
        lights = [c2 if R is None else np.asarray(rotate_sh(c2, R), dtype=np.float64) for R in rotations]
    P = _band_exit(Tr, lights, order) if lights else np.zeros((0, order), np.float32)

    def ok(t):
        return bool(P.shape[0] == 0 or (P @ _hann_by_t(order, t).astype(np.float32)).min() >= -tol * scale)

    t = 0.0
    if not ok(0.0):
        lo, hi = 0.0, 1.0            # lo: negative samples; hi: width 1 keeps only the constant band
        for _ in range(iterations):
            mid = 0.5 * (lo + hi)
            if ok(mid):
                hi = mid
            else:
                lo = mid
        t = hi
    out = apply_window(c2, _hann_by_t(order, t)).reshape(c.shape)
    return out, (1.0 / t if t > 0 else np.inf)


def window_coefficients(coeffs, kind: str = "none", width: float | None = None, transfer=None,
                        rotations=None) -> tuple[np.ndarray, dict]:
    """Window SH coefficients: the single entry point used by the CLI.

    Parameters
    ----------
    coeffs : (n,) or (n, c) array_like
        Coefficients, SH axis first (lighting layout).
    kind : {'none', 'hanning', 'lanczos', 'auto'}
        'auto' finds the gentlest Hanning window (shared by all channels; `width` is ignored) whose relit exit
        radiance is non-negative at every row of `transfer` (`exit_window`), or, without a transfer, whose
        reconstruction is non-negative everywhere (`auto_window`). If it already is, nothing changes and
        info['width'] is None.
    width : float, optional
        Window width in bands for 'hanning' / 'lanczos'; default `order`.
    transfer : (n, order**2) or (n, k, order**2) array_like, optional
        Transfer rows of what is relit, for 'auto' (`exit_window`); ignored by the other kinds.
    rotations : sequence of (3, 3), optional
        With `transfer`: the light rotations it will be shown under (`exit_window`).

    Returns
    -------
    windowed : float64 array of coeffs' shape
    info : dict with 'kind' (str), 'width' (float or None), 'min_before' and 'min_after' (float: the lowest
        reconstructed value over the sphere and all channels, before and after).

    Examples
    --------
    >>> c = np.zeros(9); c[0], c[2] = 1.0, 1.0
    >>> w, info = window_coefficients(c, "auto")
    >>> info["min_before"] < 0 <= info["min_after"] + 1e-9, info["kind"]
    (True, 'auto')
    """
    if kind not in WINDOW_KINDS:
        raise PrtkitError(f"window kind must be one of {', '.join(WINDOW_KINDS)}; got {kind!r}")
    c = np.asarray(coeffs, dtype=np.float64)
    order = _sh_order(c)
    if not np.all(np.isfinite(c)):
        raise PrtkitError("coefficients contain NaN or infinite values")
    before = float(np.min(reconstruction_minimum(c)[0]))
    if kind == "none":
        return c.copy(), {"kind": "none", "width": None, "min_before": before, "min_after": before}
    if kind == "auto" and transfer is not None:
        out, w = exit_window(c, transfer, rotations)
        w = float(w) if np.isfinite(w) else None
    elif kind == "auto":
        out, widths = auto_window(c)
        w = float(widths[0]) if np.isfinite(widths[0]) else None
    else:
        w = _check_width(order, width)
        factors = hanning_window(order, w) if kind == "hanning" else lanczos_window(order, w)
        out = apply_window(c, factors)
    after = float(np.min(reconstruction_minimum(out)[0]))
    return out, {"kind": kind, "width": w, "min_before": before, "min_after": after}
