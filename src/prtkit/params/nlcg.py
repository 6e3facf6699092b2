"""Non-linear conjugate gradients for the large joint fits (the wrinkle texture: ~18k unknowns at once).

The talk: quasi-Newton methods fail here because the approximate inverse Hessian is too large (n^2 numbers:
18k unknowns make 2.6 GB for BFGS), so it used non-linear conjugate gradients, which keep O(n). This is
SciPy's `minimize(method="CG")`: Polak-Ribiere with beta = max(beta_PR, 0), which restarts along the steepest
descent whenever the Polak-Ribiere beta turns negative (PR+, Nocedal & Wright 2006, eq. 5.45), and a strong
Wolfe line search. Around it: a progress bar with the objective, and divergence detection: an objective or
gradient that is NaN or infinite, or a final point that is, stops the fit with a PrtkitError (nothing is written
from it), as does an objective that ends above where it started.

`gradient_check` compares an analytic gradient with central finite differences along random directions.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from .._util import progress
from ..errors import PrtkitError

__all__ = ["FitDiverged", "minimize_cg", "gradient_check"]


class FitDiverged(PrtkitError):
    """A fit whose objective or unknowns became NaN or infinite, or whose objective rose."""


def minimize_cg(fun_grad: Callable[[np.ndarray], tuple[float, np.ndarray]], x0: np.ndarray, max_iter: int = 2000,
                gtol: float = 1e-9, show_progress: bool = False, what: str = "fit"):
    """Minimise f by Polak-Ribiere+ non-linear CG (SciPy) with divergence detection.

    Parameters
    ----------
    fun_grad : callable
        x (n,) float64 -> (f float, grad (n,) float64).
    x0 : (n,) float64
    max_iter : int
        CG iterations.
    gtol : float
        Stop when the gradient's largest component falls below it.
    show_progress : bool
    what : str
        Name in messages ("wrinkle fit").

    Returns
    -------
    x (n,) float64, f float, info dict (iterations, evaluations, f0, message)

    Examples
    --------
    >>> A = np.diag([1.0, 10.0, 100.0])
    >>> x, f, info = minimize_cg(lambda x: (0.5 * x @ A @ x - x.sum(), A @ x - 1.0), np.zeros(3))
    >>> np.allclose(x, [1.0, 0.1, 0.01], atol=1e-6)
    True
    >>> minimize_cg(lambda x: (float("nan"), x), np.ones(2))
    Traceback (most recent call last):
    ...
    prtkit.params.nlcg.FitDiverged: fit diverged: the objective is NaN or infinite at evaluation 1
    """
    from scipy.optimize import minimize

    x0 = np.ascontiguousarray(x0, np.float64)
    evals = [0]
    bar = progress(int(max_iter), what, "iteration", disable=None if show_progress else True)
    state = {"f": None}

    def fg(x):
        evals[0] += 1
        f, g = fun_grad(x)
        f = float(f)
        if not np.isfinite(f) or not np.all(np.isfinite(g)):
            raise FitDiverged(f"{what} diverged: the objective is NaN or infinite at evaluation {evals[0]}")
        state["f"] = f
        return f, g

    def callback(xk):
        bar.update(1)
        bar.set_postfix_str(f"f={state['f']:.6g}", refresh=False)

    try:
        f0, _ = fg(x0)
        res = minimize(fg, x0, jac=True, method="CG", callback=callback,
                       options={"maxiter": int(max_iter), "gtol": float(gtol)})
    finally:
        bar.close()
    if not np.all(np.isfinite(res.x)) or not np.isfinite(res.fun):
        raise FitDiverged(f"{what} diverged: the result is NaN or infinite")
    if res.fun > f0 * (1 + 1e-12) + 1e-300:
        raise FitDiverged(f"{what} diverged: the objective rose from {f0:.6g} to {res.fun:.6g}")
    return res.x, float(res.fun), {"iterations": int(res.nit), "evaluations": evals[0], "f0": f0,
                                   "message": str(res.message)}


def gradient_check(fun_grad, x: np.ndarray, directions: int = 8, h: float = 1e-5, seed: int = 0) -> float:
    """Largest relative error |g.v - (f(x + h v) - f(x - h v)) / 2h| / |g.v| over random unit directions v.

    Examples
    --------
    >>> fg = lambda x: (float(np.sum(np.sin(x))), np.cos(x))
    >>> gradient_check(fg, np.linspace(0, 1, 5)) < 1e-8
    True
    """
    rng = np.random.default_rng(seed)
    x = np.asarray(x, np.float64)
    _, g = fun_grad(x)
    worst = 0.0
    for _ in range(int(directions)):
        v = rng.standard_normal(x.shape)
        v /= np.linalg.norm(v)
        fd = (fun_grad(x + h * v)[0] - fun_grad(x - h * v)[0]) / (2 * h)
        an = float(g @ v)
        worst = max(worst, abs(an - fd) / max(abs(an), 1e-300))
    return worst
