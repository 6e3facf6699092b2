"""BFGS on many independent small problems at once (one per sample), vectorised over the batch.

Each problem has its own iterate x_i (d,), inverse-Hessian estimate H_i (d, d) and step length; an iteration is
the textbook quasi-Newton step (Nocedal & Wright, "Numerical Optimization", 2nd ed., alg. 6.1, update (6.17)),

    p_i = -H_i g_i,   x_i <- x_i + alpha_i p_i,   H_i <- (I - rho s y^T) H_i (I - rho y s^T) + rho s s^T,

with a backtracking line search satisfying the Armijo condition f(x + alpha p) <= f(x) + 1e-4 alpha g.p, and
the update skipped when the curvature y.s is not positive. It is what `scipy.optimize.minimize(method="BFGS")`
does for one problem; the tests check that both reach the same minimum. SciPy has no batched BFGS and a Python
loop over 10^5 samples of scipy calls costs minutes, hence this module (the per-sample scipy path stays available
as `prtkit.ldprt.lobes.fit_axes_scipy`).
"""

from __future__ import annotations

from typing import Callable

import numpy as np

__all__ = ["bfgs_batch"]


def bfgs_batch(fun_grad: Callable, x0: np.ndarray, max_iter: int = 40, gtol: float = 1e-10,
               ftol: float = 1e-12, step0: float = 0.25) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Minimise B independent functions by BFGS, all in one vectorised loop.

    Parameters
    ----------
    fun_grad : callable
        fun_grad(x (b, d), rows (b,) int) -> (f (b,), g (b, d)): values and gradients of problems `rows` at x.
    x0 : (B, d) float64
        Starting points.
    max_iter : int
    gtol : float
        Stop a problem when |g|^2 <= gtol (1 + f^2).
    ftol : float
        Stop when an accepted step lowers f by less than ftol (|f| + tiny).
    step0 : float
        Length of the first step (along -g), in units of x; the inverse Hessian is then scaled by
        y.s / y.y before its first update (Nocedal & Wright eq. 6.20), so later steps need no scale.

    Returns
    -------
    x : (B, d) float64, f : (B,) float64, converged : (B,) bool

    Examples
    --------
    >>> c = np.array([[1.0, -2.0], [3.0, 0.5]])
    >>> fg = lambda x, r: (((x - c[r]) ** 2).sum(1), 2 * (x - c[r]))
    >>> x, f, ok = bfgs_batch(fg, np.zeros((2, 2)))
    >>> np.allclose(x, c), bool(ok.all())
    (True, True)
    """
    x = np.array(x0, dtype=np.float64)
    B, d = x.shape
    rows = np.arange(B)
    f, g = fun_grad(x, rows)
    H = np.broadcast_to(np.eye(d), (B, d, d)).copy()
    fresh = np.ones(B, dtype=bool)                         # H not updated yet: first step has length step0
    tiny = 1e-300
    done = ~np.isfinite(f)
    converged = np.zeros(B, dtype=bool)
    eye = np.eye(d)
    for _ in range(max_iter):
        small = (g * g).sum(1) <= gtol * (1.0 + f * f)
        converged |= small & ~done
        done |= small
        act = np.flatnonzero(~done)
        if len(act) == 0:
            break
        ga, Ha, xa, fa = g[act], H[act], x[act], f[act]
        p = -np.einsum("bij,bj->bi", Ha, ga)
        gp = (ga * p).sum(1)
        uphill = gp >= 0                                   # H lost positive definiteness: restart from -g
        if uphill.any():
            Ha[uphill] = eye
            p[uphill] = -ga[uphill]
            fresh[act[uphill]] = True
        first = fresh[act]
        if first.any():
            gn = np.sqrt((ga[first] ** 2).sum(1))
            p[first] = -step0 * ga[first] / np.maximum(gn, tiny)[:, None]
        gp = (ga * p).sum(1)
        alpha = np.ones(len(act))
        x_new, f_new, g_new = xa.copy(), fa.copy(), ga.copy()
        pending = np.arange(len(act))
        for _ls in range(12):
            trial = xa[pending] + alpha[pending, None] * p[pending]
            ft, gt = fun_grad(trial, act[pending])
            ok = np.isfinite(ft) & (ft <= fa[pending] + 1e-4 * alpha[pending] * gp[pending])
            acc = pending[ok]
            x_new[acc], f_new[acc], g_new[acc] = trial[ok], ft[ok], gt[ok]
            pending = pending[~ok]
            if len(pending) == 0:
                break
            alpha[pending] *= 0.5
        stuck = np.zeros(len(act), dtype=bool)
        stuck[pending] = True                              # no decrease found: at a minimum to precision
        s = x_new - xa
        yv = g_new - ga
        sy = (s * yv).sum(1)
        upd = (sy > 1e-300) & ~stuck
        if upd.any():
            rho = 1.0 / sy[upd]
            Hu = Ha[upd]
            f_upd = first[upd]
            if f_upd.any():                                # scale I to the curvature seen (N&W 6.20)
                yy = (yv[upd][f_upd] ** 2).sum(1)
                Hu[f_upd] = eye * (sy[upd][f_upd] / np.maximum(yy, tiny))[:, None, None]
            A = eye - rho[:, None, None] * s[upd, :, None] * yv[upd, None, :]
            Ha[upd] = A @ Hu @ A.transpose(0, 2, 1) + rho[:, None, None] * s[upd, :, None] * s[upd, None, :]
        fresh[act[upd]] = False
        # a failed quasi-Newton step restarts from steepest descent; a failed steepest-descent step means the
        # minimum is reached to working precision
        retry = stuck & ~first
        Ha[retry] = eye
        fresh[act[retry]] = True
        flat = ((fa - f_new) <= ftol * (np.abs(fa) + 1e-30)) & ~first & ~stuck
        x[act], f[act], g[act], H[act] = x_new, f_new, g_new, Ha
        stop = (stuck & first) | flat
        converged[act[stop]] = True
        done[act[stop]] = True
    return x, f, converged
