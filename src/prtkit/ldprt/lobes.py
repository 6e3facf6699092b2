"""Several ZH lobes per sample: least squares over the axes and the ZH coefficients (Sloan et al. 2005, sec. 4.2).

The model of a transfer vector t (c channels, order**2 coefficients) with N lobes is

    t_lc ~ sum_k z_klc u_l(a_k),      u_l(a) = sqrt(4 pi / (2l+1)) Y_l(a)   (unit band vectors, `zhfit` eq. 1)

For fixed axes A the coefficients are linear and decouple over bands and channels: band l solves the N x N ridge
system

    (G_l + lambda I) z_l = U_l t_l,   G_l[j, k] = u_l(a_j) . u_l(a_k) = P_l(a_j . a_k)                 (5)

(addition theorem), U_l = [u_l(a_1) ... u_l(a_N)]^T. The objective minimised over the axes is the variable
projection (Golub & Pereyra 1973)

    f(A) = min_z sum_l sum_c ||t_lc - U_l^T z_lc||^2 + lambda ||z||^2                                    (6)

and by the envelope theorem its gradient is that of the inner objective at the optimal z, with z held fixed:

    df/da_k = -2 sum_l sum_c z_klc (d u_l(a_k) / d a_k)^T r_lc,    r_lc = t_lc - U_l^T z_lc              (7)

where d u_l / d a comes from `prtkit.sh.eval_sh_grad` (analytic). Axes are parametrised per lobe by two numbers
in the tangent plane of the start axis a0 (a = normalise(a0 + u e1 + v e2)), which covers the hemisphere about
a0 without a pole; a lobe and its antipode are the same model (z_l -> (-1)^l z_l).

lambda > 0 is the regularised fit: it keeps nearly parallel lobes from getting large, cancelling coefficients
that blow up after rounding to half floats. `bands` drops bands from (6), for explicitly stored linears.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from ..sh import band_of, eval_sh
from .bfgs import bfgs_batch
from .frames import orthonormal_tangent
from .zhfit import band_scale, linear_axis

__all__ = ["lobe_objective", "solve_zh", "fit_axes", "fit_axes_scipy", "best_single_axis", "fit_lobes",
           "lobes_to_sh", "hemisphere_directions"]


def hemisphere_directions(k: int = 24) -> np.ndarray:
    """(k, 3) float64 unit directions spread over the upper (+z) hemisphere (Fibonacci spiral): the candidate
    lobe axes of a greedy start (a lobe about a and about -a are the same model)."""
    i = np.arange(k) + 0.5
    z = 1.0 - i / k
    r = np.sqrt(1.0 - z * z)
    phi = np.pi * (3.0 - np.sqrt(5.0)) * i
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def _bands(order: int, bands) -> list[int]:
    return list(range(order)) if bands is None else [int(l) for l in bands if 0 <= l < order]


def lobe_objective(t, dirs, bands=None, lam: float = 0.0, grad: bool = True):
    """Objective (6), its gradient (7) and the optimal ZH coefficients for every sample.

    Parameters
    ----------
    t : (B, c, order**2) float
    dirs : (B, N, 3) float
        Lobe axes, not necessarily unit (the gradient is with respect to these vectors).
    bands : iterable of int, optional
        Bands in the objective (default all).
    lam : float
        Ridge weight lambda of (5)-(6).
    grad : bool

    Returns
    -------
    f : (B,) float64, g : (B, N, 3) float64 or None, z : (B, N, c, order) float64 (0 outside `bands`)

    Examples
    --------
    >>> from prtkit.sh import zh_to_sh
    >>> t = zh_to_sh([1.0, 0.5, 0.2], [0.0, 0.6, 0.8])[None, None]
    >>> f, g, z = lobe_objective(t, np.array([[[0.0, 1.2, 1.6]]]))
    >>> bool(f[0] < 1e-20), z[0, 0, 0].round(6).tolist()
    (True, [1.0, 0.5, 0.2])
    """
    from ..sh.jit import legendre_tables
    from ._kernels import lobe_objective_kernel

    t = np.ascontiguousarray(t, dtype=np.float64)
    d = np.ascontiguousarray(dirs, dtype=np.float64)
    B, N, _ = d.shape
    order = int(round(np.sqrt(t.shape[2])))
    use = np.zeros(order, dtype=np.bool_)
    use[_bands(order, bands)] = True
    f = np.empty(B)
    g = np.empty((B, N, 3))
    z = np.empty((B, N, t.shape[1], order))
    pmm, sq, a, ab = legendre_tables(order)
    lobe_objective_kernel(t, d, use, float(lam), pmm, sq, a, ab, band_scale(order), bool(grad), f, g, z)
    if not grad:
        g = None
    return f, g, z


def solve_zh(t, axes, bands=None, lam: float = 0.0) -> np.ndarray:
    """(B, N, c, order) float64 optimal ZH coefficients (5) for given axes (B, N, 3)."""
    return lobe_objective(t, axes, bands, lam, grad=False)[2]


def lobes_to_sh(axes, zh) -> np.ndarray:
    """(B, c, order**2) float64 SH coefficients of lobes, eq. (1) summed over lobes.

    Parameters
    ----------
    axes : (B, N, 3) float, zh : (B, N, c, order) float
    """
    a = np.asarray(axes, dtype=np.float64)
    z = np.asarray(zh, dtype=np.float64)
    B, N, c, order = z.shape
    U = eval_sh(a.reshape(-1, 3), order).reshape(B, N, -1) * band_scale(order)[band_of(order)]
    return np.einsum("bkcm,bkm->bcm", z[:, :, :, band_of(order)], U)


def _tangent_basis(a0: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    e1 = orthonormal_tangent(a0.reshape(-1, 3)).reshape(a0.shape)
    return e1, np.cross(a0, e1)


def fit_axes(t, axes0, bands=None, lam: float = 0.0, max_iter: int = 40):
    """Optimise N lobe axes per sample from `axes0` (B, N, 3) by batched BFGS on (6) with gradient (7).

    Returns
    -------
    axes : (B, N, 3) float64 unit, f : (B,) float64 objective, converged : (B,) bool

    The iterate starts at axes0 and BFGS only accepts decreasing steps, so f never exceeds f(axes0).
    """
    t = np.asarray(t, dtype=np.float64)
    a = np.asarray(axes0, dtype=np.float64)
    a = a / np.linalg.norm(a, axis=-1, keepdims=True)
    B, N, _ = a.shape
    f = np.full(B, np.inf)
    ok = np.zeros(B, dtype=bool)
    rows = np.arange(B)
    # far from a0 the tangent-plane chart stretches (gradients shrink like 1/|d|): samples that moved more than
    # ~17 degrees are re-centred on their new axes and optimised again (at most 3 rounds)
    for _round in range(3):
        a_r, f_r, ok_r, moved = _fit_axes_chart(t[rows], a[rows], bands, lam, max_iter)
        a[rows], f[rows], ok[rows] = a_r, f_r, ok_r
        rows = rows[moved]
        if len(rows) == 0:
            break
    return a, f, ok


def _fit_axes_chart(t, a0, bands, lam, max_iter):
    B, N, _ = a0.shape
    e1, e2 = _tangent_basis(a0)

    def dirs_of(x, rows):
        uv = x.reshape(len(rows), N, 2)
        return a0[rows] + uv[:, :, :1] * e1[rows] + uv[:, :, 1:] * e2[rows]

    def fg(x, rows):
        f, g, _ = lobe_objective(t[rows], dirs_of(x, rows), bands, lam)
        gx = np.stack([(g * e1[rows]).sum(-1), (g * e2[rows]).sum(-1)], axis=-1)
        return f, gx.reshape(len(rows), 2 * N)

    x, f, ok = bfgs_batch(fg, np.zeros((B, 2 * N)), max_iter=max_iter)
    d = dirs_of(x, np.arange(B))
    moved = np.abs(x).max(axis=1) > 0.3
    return d / np.linalg.norm(d, axis=-1, keepdims=True), f, ok, moved


def fit_axes_scipy(t, axes0, bands=None, lam: float = 0.0, max_iter: int = 200):
    """The same optimisation as `fit_axes` for one sample, with `scipy.optimize.minimize(method="BFGS")`.

    t : (c, order**2), axes0 : (N, 3). Returns axes (N, 3) unit and the objective. The reference the batched
    BFGS is tested against; too slow (a Python call per sample) for whole meshes.
    """
    from scipy.optimize import minimize

    t = np.asarray(t, dtype=np.float64)[None]
    a0 = np.asarray(axes0, dtype=np.float64)[None]
    a0 = a0 / np.linalg.norm(a0, axis=-1, keepdims=True)
    N = a0.shape[1]
    e1, e2 = _tangent_basis(a0)

    def dirs(x):
        uv = x.reshape(1, N, 2)
        return a0 + uv[:, :, :1] * e1 + uv[:, :, 1:] * e2

    def fg(x):
        f, g, _ = lobe_objective(t, dirs(x), bands, lam)
        return f[0], np.stack([(g * e1).sum(-1), (g * e2).sum(-1)], axis=-1).ravel()

    res = minimize(fg, np.zeros(2 * N), jac=True, method="BFGS", options={"maxiter": max_iter, "gtol": 1e-12})
    d = dirs(res.x)[0]
    return d / np.linalg.norm(d, axis=-1, keepdims=True), float(res.fun)


def data_frames(t, fallback=None) -> np.ndarray:
    """(B, 3, 3) float64 rotation-equivariant frames of transfer vectors (columns x, y, z): z the linear axis,
    x the principal axis of the band-2 quadratic form d^T Q d = sum_m t_2m Y_2m(d) in the plane orthogonal to z,
    its sign fixed by the band-3 cubic form (positive at x). Starts defined in these frames make the fit of
    R t the rotation by R of the fit of t; degenerate cases fall back to `orthonormal_tangent`."""
    t = np.asarray(t, dtype=np.float64)
    B = len(t)
    order = int(round(np.sqrt(t.shape[2])))
    s = t.sum(axis=1)
    z = linear_axis(t, fallback)
    x = orthonormal_tangent(z)
    if order >= 3:
        e = np.eye(3)
        pairs = [(0, 1), (0, 2), (1, 2)]
        dirs = np.concatenate([e, np.array([(e[i] + e[j]) / np.sqrt(2) for i, j in pairs])])
        f2 = s[:, 4:9] @ eval_sh(dirs, 3)[:, 4:9].T                     # (B, 6)
        Q = np.zeros((B, 3, 3))
        for i in range(3):
            Q[:, i, i] = f2[:, i]
        for k, (i, j) in enumerate(pairs):
            Q[:, i, j] = Q[:, j, i] = f2[:, 3 + k] - 0.5 * (f2[:, i] + f2[:, j])
        u, v = x, np.cross(z, x)
        a = np.einsum("bi,bij,bj->b", u, Q, u)
        c = np.einsum("bi,bij,bj->b", v, Q, v)
        b = np.einsum("bi,bij,bj->b", u, Q, v)
        ok = np.hypot(a - c, 2 * b) > 1e-9 * (np.abs(s).max(axis=1) + 1e-300)
        ang = 0.5 * np.arctan2(2 * b, a - c)                            # principal axis of the 2x2 form
        xp = np.cos(ang)[:, None] * u + np.sin(ang)[:, None] * v
        if order >= 4:
            f3 = np.einsum("bm,bm->b", s[:, 9:16], eval_sh(xp, 4)[:, 9:16])
            xp[f3 < 0] *= -1.0
        x = np.where(ok[:, None], xp, x)
    return np.stack([x, np.cross(z, x), z], axis=2)


def best_single_axis(t, bands=None, lam: float = 0.0, fallback=None, candidates: int = 24, frames=None):
    """(B, 3) the best start axis for one lobe: the linear axis (if band 1 counts) or the best of `candidates`
    hemisphere directions (in `frames`, default `data_frames(t)`), by objective (6)."""
    t = np.asarray(t, dtype=np.float64)
    B = len(t)
    order = int(round(np.sqrt(t.shape[2])))
    D = data_frames(t, fallback) if frames is None else frames
    cand = [np.einsum("bij,kj->bki", D, hemisphere_directions(candidates))]
    if 1 in _bands(order, bands):
        cand.insert(0, linear_axis(t, fallback)[:, None, :])
    cand = np.concatenate(cand, axis=1)
    K = cand.shape[1]
    f = lobe_objective(np.repeat(t, K, axis=0), cand.reshape(-1, 1, 3), bands, lam, grad=False)[0].reshape(B, K)
    return cand[np.arange(B), np.argmin(f, axis=1)]


def fit_lobes(t, n_lobes: int, bands=None, lam: float = 0.0, starts: int = 3, max_iter: int = 40,
              seed: int = 0, fallback=None, restart_tol: float = 1e-3):
    """Fit `n_lobes` lobes to every transfer vector: greedy start, joint BFGS, several starts, best kept.

    Greedy start (the talk: "iteratively approximate a single lobe, compute residual, repeat"): lobe k is the
    best single lobe (start `best_single_axis`, then `fit_axes`) of the residual left by lobes 1..k-1. The joint
    optimisation of all axes then starts from the greedy axes, and from `starts - 1` random perturbations of
    them (about 30 degrees, seeded, in the sample's `data_frames`), to escape local minima; each sample keeps
    its best result. Samples whose first joint fit leaves less than `restart_tol` of their squared norm are not
    restarted (the jitter is still drawn for every sample, so the others' starts do not depend on which).

    Parameters
    ----------
    t : (B, c, order**2) float
    n_lobes : int, 1..8
    bands, lam : see `lobe_objective`
    starts : int >= 1
    max_iter : int
        BFGS iterations per optimisation.
    seed : int
    fallback : (B, 3), optional
        Axis where a transfer vector has no linear part (the normal).
    restart_tol : float
        Relative residual (f / |t|^2) under which a sample skips the extra starts; 0 restarts every sample.

    Returns
    -------
    axes : (B, N, 3) float64, zh : (B, N, c, order) float64, f : (B,) objective (6), converged : (B,) bool
    """
    if not 1 <= n_lobes <= 8:
        raise PrtkitError(f"lobes must be between 1 and 8, got {n_lobes}")
    t = np.asarray(t, dtype=np.float64)
    res = t.copy()
    greedy = []
    D = data_frames(t, fallback)          # candidates and jitter live in it: the fit is rotation-equivariant
    for k in range(n_lobes):
        a0 = best_single_axis(res, bands, lam, fallback if k == 0 else None, frames=D)
        a, _, _ = fit_axes(res, a0[:, None], bands, lam, max_iter)
        z = solve_zh(res, a, bands, lam)
        res -= lobes_to_sh(a, z)
        greedy.append(a[:, 0])
    A = np.stack(greedy, axis=1)
    best_a, best_f, best_ok = fit_axes(t, A, bands, lam, max_iter)
    if n_lobes > 1:
        rng = np.random.default_rng(seed)
        # Restart only samples the greedy start left with a residual above restart_tol of their energy: on the
        # demo bake the 20% below 1e-3 hold 0.6% of what the restarts gain (measured, docs/ldprt.md).
        redo = np.flatnonzero(~(best_f <= restart_tol * (t ** 2).sum(axis=(1, 2))))
        for _ in range(starts - 1):
            jitter = A + 0.55 * np.einsum("bij,bkj->bki", D, rng.standard_normal(A.shape[1:])[None].repeat(
                len(A), axis=0))
            if len(redo) == 0:
                continue
            a, f, ok = fit_axes(t[redo], jitter[redo], bands, lam, max_iter)
            better = f < best_f[redo]
            rows = redo[better]
            best_a[rows], best_f[rows], best_ok[rows] = a[better], f[better], ok[better]
    z = solve_zh(t, best_a, bands, lam)
    return best_a, z, best_f, best_ok
