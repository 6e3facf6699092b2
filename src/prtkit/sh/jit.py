"""Per-direction SH evaluation for compiled (numba) code in the layers above `prtkit.sh`.

`eval_sh` and `eval_sh_grad` take arrays of directions; a numba kernel that evaluates the basis once per sample
inside its own loop (the LDPRT fit and the light-specialised shading) calls these row functions instead. They
are the same code as the public array functions (the Cartesian recurrences of basis.py, Sloan, JCGT 2013), so
both paths agree to the last bit.

Examples
--------
>>> import numba as nb, numpy as np
>>> from prtkit.sh import eval_sh
>>> from prtkit.sh.jit import legendre_tables, sh_row
>>> @nb.njit
... def basis(d, order, pmm, sq, a, ab):
...     out = np.empty((d.shape[0], order * order))
...     for i in range(d.shape[0]):
...         sh_row(d, i, order, pmm, sq, a, ab, out)
...     return out
>>> d = np.array([[0.3, 0.4, 0.5], [0.0, 1.0, 0.0]])
>>> bool(np.allclose(basis(d, 4, *legendre_tables(4)), eval_sh(d, 4)))
True
"""

from __future__ import annotations

from ._kernels import _eval_sh_grad_row, _eval_sh_row, legendre_tables

__all__ = ["legendre_tables", "sh_row", "sh_grad_row"]

#: ``sh_row(d, i, order, pmm, sq, a, ab, out) -> int``: out[i, :order**2] = Y(d[i] / |d[i]|), d (n, 3) any
#: float dtype, out (n, >= order**2) float64; returns 1 (row set to NaN) for a zero or non-finite direction.
#: The constants come from ``legendre_tables(order)``. Compiled inline into the caller.
sh_row = _eval_sh_row

#: ``sh_grad_row(d, i, order, pmm, sq, a, ab, out, grad) -> int``: as `sh_row`, plus grad[i] (order**2, 3)
#: float64, the gradient of each Y with respect to d[i] (tangent to the sphere, scaled by 1 / |d[i]|).
sh_grad_row = _eval_sh_grad_row
