"""Fast kernels behind the SH API. Plain-NumPy reference for now; see basis.eval_sh_numpy."""

from __future__ import annotations

import numpy as np


def eval_sh_into(d: np.ndarray, order: int, out: np.ndarray) -> None:
    """Fill out (n, order**2) with the SH basis at unit directions d (n, 3)."""
    from .basis import eval_sh_numpy

    out[...] = eval_sh_numpy(d, order)
