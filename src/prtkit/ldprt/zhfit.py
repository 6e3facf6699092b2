"""One zonal-harmonic lobe per sample: the closed-form ZH coefficients for a given axis, and the linear axis.

Derivation (Sloan, Luna & Snyder 2005, "Local, Deformable Precomputed Radiance Transfer", ACM TOG 24(3), sec. 4;
docs/ldprt.md). A ZH lobe with coefficients z_l about the unit axis a has the SH coefficients

    y_lm = sqrt(4 pi / (2l+1)) z_l Y_lm(a) = z_l u_lm(a),   u_l(a) = sqrt(4 pi / (2l+1)) Y_l(a)      (1)

(`prtkit.sh.zh_to_sh`). By the addition theorem sum_m Y_lm(a)^2 = (2l+1) / (4 pi), so every band vector u_l(a)
has unit length. The squared error against a transfer vector t splits over bands,

    e(a, z) = sum_l || t_l - z_l u_l(a) ||^2,

and each band is a one-dimensional least-squares problem with the unit regressor u_l(a):

    z_l(a) = u_l(a) . t_l = sqrt(4 pi / (2l+1)) sum_m t_lm Y_lm(a)                                      (2)
    e(a)   = ||t||^2 - sum_l (u_l(a) . t_l)^2                                                           (3)

With colour the axis is shared and (2) holds per channel, (3) summed over channels. Minimising (3) over a is the
axis optimisation (`prtkit.ldprt.lobes`, whose objective for one lobe is (3)).

The *linear axis* is the direction of maximal visibility, read from band 1 (Sloan's "shading normal"): with the
Condon-Shortley phase (Y_1-1, Y_10, Y_11) = sqrt(3 / (4 pi)) (-y, z, -x), so a lobe has t_1 = z_1 (-a_y, a_z, -a_x)
and the axis that reproduces band 1 exactly is

    a = normalise(-t_11, -t_1-1, t_10)        (channels summed; z_1 >= 0)                               (4)

Where band 1 vanishes the sample's normal is used.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from ..errors import PrtkitError
from ..sh.jit import legendre_tables, sh_row as _eval_sh_row

__all__ = ["linear_axis", "band_scale", "zh_for_axis", "single_lobe"]


def band_scale(order: int) -> np.ndarray:
    """(order,) float64 sqrt(4 pi / (2l+1)), the factor of eq. (1)."""
    return np.sqrt(4.0 * np.pi / (2 * np.arange(order) + 1))


def linear_axis(transfer, fallback=None) -> np.ndarray:
    """(k, 3) float64 unit linear axes, eq. (4), of transfer (k, c, n) (n >= 4); `fallback` (k, 3) where band
    1 is zero (default +z).

    Examples
    --------
    >>> from prtkit.sh import zh_to_sh
    >>> t = zh_to_sh([1.0, 0.5, 0.2], [0.0, 0.6, 0.8])[None, None]
    >>> (linear_axis(t).round(6) + 0.0).tolist()
    [[0.0, 0.6, 0.8]]
    """
    t = np.asarray(transfer, dtype=np.float64)
    if t.ndim != 3 or t.shape[2] < 4:
        raise PrtkitError(f"transfer must be (k, c, n >= 4) for a linear axis, got {t.shape}")
    s = t.sum(axis=1)
    a = np.stack([-s[:, 3], -s[:, 1], s[:, 2]], axis=1)
    length = np.linalg.norm(a, axis=1)
    fb = np.tile([0.0, 0.0, 1.0], (len(t), 1)) if fallback is None else np.asarray(fallback, dtype=np.float64)
    bad = length <= 1e-12 * (np.abs(s).max(axis=1) + 1e-300)
    a[bad] = fb[bad]
    length[bad] = np.linalg.norm(a[bad], axis=1)
    return a / length[:, None]


def zh_for_axis(transfer, axes) -> np.ndarray:
    """(k, c, order) float64 least-squares ZH coefficients, eq. (2), of transfer (k, c, order**2) about axes (k, 3).

    Examples
    --------
    >>> from prtkit.sh import zh_to_sh
    >>> t = zh_to_sh([1.0, 0.5, 0.2], [0.0, 0.6, 0.8])[None, None]
    >>> zh_for_axis(t, [[0.0, 0.6, 0.8]]).round(6).tolist()
    [[[1.0, 0.5, 0.2]]]
    """
    from ..sh import band_of, eval_sh

    t = np.asarray(transfer, dtype=np.float64)
    order = int(round(np.sqrt(t.shape[-1])))
    y = eval_sh(np.asarray(axes, dtype=np.float64), order) * band_scale(order)[band_of(order)]   # u(a)
    prod = t * y[:, None, :]
    out = np.zeros(t.shape[:2] + (order,))
    for l in range(order):
        out[:, :, l] = prod[:, :, l * l:(l + 1) * (l + 1)].sum(axis=2)
    return out


@nb.njit(cache=True, parallel=True, boundscheck=False)
def _single_lobe_kernel(t, normals, order, pmm, sq, a, ab, scale, chunk, axes, zh, err):
    k, c, n = t.shape
    nchunks = (k + chunk - 1) // chunk
    for ci in nb.prange(nchunks):
        d = np.empty((1, 3))
        y = np.empty((1, n))
        for p in range(ci * chunk, min(k, (ci + 1) * chunk)):
            sx = 0.0
            sy = 0.0
            sz = 0.0
            norm2 = 0.0
            for ch in range(c):
                sx -= t[p, ch, 3]
                sy -= t[p, ch, 1]
                sz += t[p, ch, 2]
                for i in range(n):
                    norm2 += np.float64(t[p, ch, i]) ** 2
            ln = np.sqrt(sx * sx + sy * sy + sz * sz)
            if ln <= 1e-30:
                sx, sy, sz = normals[p, 0], normals[p, 1], normals[p, 2]
                ln = np.sqrt(sx * sx + sy * sy + sz * sz)
            d[0, 0] = sx / ln
            d[0, 1] = sy / ln
            d[0, 2] = sz / ln
            axes[p, 0] = d[0, 0]
            axes[p, 1] = d[0, 1]
            axes[p, 2] = d[0, 2]
            _eval_sh_row(d, 0, order, pmm, sq, a, ab, y)
            e = norm2
            for ch in range(c):
                for l in range(order):
                    acc = 0.0
                    for i in range(l * l, (l + 1) * (l + 1)):
                        acc += t[p, ch, i] * y[0, i]
                    acc *= scale[l]
                    zh[p, ch, l] = acc
                    e -= acc * acc
            err[p] = max(e, 0.0)


def single_lobe(transfer, normals=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Closed-form single lobe about the linear axis for every sample (compiled, all cores).

    Parameters
    ----------
    transfer : (k, c, order**2) float32 or float64, order >= 2
        World-frame transfer vectors.
    normals : (k, 3) float, optional
        Axis where band 1 vanishes (default +z).

    Returns
    -------
    axes : (k, 3) float64 unit, eq. (4)
    zh : (k, c, order) float64, eq. (2)
    sq_error : (k,) float64, eq. (3), summed over channels

    Examples
    --------
    >>> from prtkit.sh import zh_to_sh
    >>> t = zh_to_sh([1.0, 0.5, 0.2], [0.0, 0.6, 0.8])[None, None]
    >>> a, z, e = single_lobe(t)
    >>> z.round(6).tolist(), bool(e[0] < 1e-12)
    ([[[1.0, 0.5, 0.2]]], True)
    """
    t = np.asarray(transfer)
    if t.dtype not in (np.float32, np.float64):
        t = t.astype(np.float64)
    t = np.ascontiguousarray(t)
    if t.ndim != 3:
        raise PrtkitError(f"transfer must be (k, c, order**2), got {t.shape}")
    order = int(round(np.sqrt(t.shape[2])))
    if order * order != t.shape[2] or order < 2:
        raise PrtkitError(f"transfer has {t.shape[2]} coefficients: need order**2 with order >= 2")
    k = t.shape[0]
    nrm = np.tile([0.0, 0.0, 1.0], (k, 1)) if normals is None else np.ascontiguousarray(normals, dtype=np.float64)
    pmm, sq, a, ab = legendre_tables(order)
    axes = np.empty((k, 3))
    zh = np.empty((k, t.shape[1], order))
    err = np.empty(k)
    _single_lobe_kernel(t, nrm, order, pmm, sq, a, ab, band_scale(order), 1024, axes, zh, err)
    return axes, zh, err
