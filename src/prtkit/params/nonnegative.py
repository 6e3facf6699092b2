"""The nearest non-negative zonal lobe: derings a ZH expansion at fit time, so that the lobe can be relit by any
light without going negative.

A zonal lobe of order N, f(x) = sum_{l<N} z_l Y_l0(x) with x = cos(angle to its axis), that is the L2 projection of
a non-negative transfer function (a clamped cosine, a slab's reflected or transmitted light) rings below zero
where the function has a kink (Gibbs; for translucency the horizon, where the light that leaves the face falls to
0). Relit by a small bright light, t . L = int f L, the ringing shows as negative radiance. The lobe kept here is
instead the nearest one, in L2 over the sphere, whose function is non-negative on all of [-1, 1]:

    z* = argmin ||z - z0||^2   subject to   sum_l z_l Y_l0(x_k) >= 0   at K nodes x_k in [-1, 1]          (1)

(the Y_l0 are orthonormal over the sphere, so ||z - z0|| is the L2 distance between the two zonal functions, and
since z0 is the L2 projection of the target g, ||z - g||^2 = ||z - z0||^2 + ||g - z0||^2: z* is also the closest
non-negative order-N lobe to g itself). (1) is the projection onto a polyhedral cone, whose dual is a
non-negative least-squares problem: z* = z0 + A^T lambda with lambda = argmin_{lambda >= 0} ||A^T lambda + z0||,
A_kl = Y_l0(x_k) (KKT: A z* >= 0, lambda >= 0, lambda_k (A z*)_k = 0), solved by SciPy's NNLS.

Why this fixes relighting and not only the lobe: a non-negative band-limited transfer function f and any
non-negative light L give int f L >= 0, and that integral is exactly sum_{l<N} f_l L_l, whatever L's higher bands
(they are orthogonal to f). So every light, at every rotation, shades the lobe non-negatively; sums and convex
combinations of such lobes (two lobes per sample, a table interpolated between thicknesses) stay non-negative.
The light itself needs no window.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import nnls

__all__ = ["nonnegative_zh", "zonal_minimum", "zonal_basis"]

#: The lobe's minimum on the fine grid is lifted to MARGIN x its peak, so that the dips between grid points
#: (1e-9 of the peak) stay above 0: a bias far below the SH truncation error (several %).
MARGIN = 1e-6

#: Nodes x_k of eq. (1) on [-1, 1] (Chebyshev-Lobatto: the ends, where ringing is worst, are nodes).
NODES = 513


def zonal_basis(x, order: int) -> np.ndarray:
    """(len(x), order) float64 Y_l0(x) = sqrt((2l+1)/(4 pi)) P_l(x), the zonal harmonics at cosines x."""
    p = np.polynomial.legendre.legvander(np.asarray(x, np.float64), order - 1)
    return p * np.sqrt((2 * np.arange(order) + 1) / (4.0 * np.pi))


def zonal_minimum(z, samples: int = 8193) -> np.ndarray:
    """(...) float64 minimum over x in [-1, 1] of the zonal functions sum_l z_l Y_l0(x), z (..., order), by
    dense sampling.

    Examples
    --------
    >>> from prtkit.sh import clamped_cosine_zh
    >>> bool(zonal_minimum(clamped_cosine_zh(6)) < 0)      # the clamped cosine rings at order 6
    True
    """
    z = np.asarray(z, np.float64)
    return (z @ zonal_basis(np.linspace(-1.0, 1.0, samples), z.shape[-1]).T).min(axis=-1)


def nonnegative_zh(z0) -> np.ndarray:
    """The nearest ZH coefficients whose zonal function is non-negative on [-1, 1] (eq. 1), for each lobe.

    Parameters
    ----------
    z0 : (..., order) array_like
        ZH coefficients (the L2 projections of non-negative functions, e.g. eq. 3 of `prtkit.params.translucency`).

    Returns
    -------
    (..., order) float64
        Unchanged where the lobe is already non-negative; otherwise the projection of eq. (1), its constant band
        then lifted until its minimum on a grid 16 times finer than the nodes is MARGIN (1e-6) x its peak, so
        that it is non-negative between the grid points too.

    Examples
    --------
    >>> from prtkit.sh import clamped_cosine_zh
    >>> h = clamped_cosine_zh(6)
    >>> z = nonnegative_zh(h)
    >>> bool(zonal_minimum(z) >= 0), round(float(np.linalg.norm(z - h) / np.linalg.norm(h)), 3)
    (True, 0.029)
    """
    z0 = np.asarray(z0, np.float64)
    order = z0.shape[-1]
    flat = z0.reshape(-1, order)
    x = -np.cos(np.pi * np.arange(NODES) / (NODES - 1))
    A = zonal_basis(x, order)                                               # (K, order)
    fine = zonal_basis(np.linspace(-1.0, 1.0, 16 * NODES), order)
    out = flat.copy()
    for i, z in enumerate(flat):
        if (fine @ z).min() >= 0.0:
            continue
        lam, _ = nnls(A.T, -z, maxiter=50 * NODES)
        zi = z + A.T @ lam
        f = fine @ zi
        floor = MARGIN * f.max()
        if f.min() < floor:                                           # between nodes: lift by the constant band
            zi[0] += (floor - f.min()) / zonal_basis(np.zeros(1), 1)[0, 0]
        out[i] = zi
    return out.reshape(z0.shape)
