"""The transfer rows that the relighting window is chosen against (docs/lighting.md, "Windowing for relighting").

The default window 'auto' keeps every relit sample's exit radiance non-negative (the exit-radiance criterion,
prtkit.sh.windowing.exit_window). It needs the rows of what will be relit: the total transfer of a .prt (its
per-bounce parts add up to it), the CPCA reconstruction of a .prtc, at most `max_rows` of them drawn at random
(a fixed seed, so the same bake always gets the same window). A light turned by R relights sample p as
T_p . D(R) L = (D(R)^T T_p) . L (D orthogonal, prtkit.sh.rotation), so each rotation the light will be seen
under contributes the rows turned by R^T.

Anything else (light maps, glossy matrices, a volume) returns None: the caller then falls back to the
reconstruction criterion.
"""

from __future__ import annotations

import numpy as np

from ..io.prtfile import PRTData
from ..io.prtcfile import PRTCData, decompress
from .relight import rotation_matrix

__all__ = ["window_transfer", "MAX_WINDOW_ROWS"]

#: At most this many transfer rows (samples x rotations) are checked; the bisection is a (rows, order) product.
MAX_WINDOW_ROWS = 50_000


def window_transfer(data, rotations=None, max_rows: int = MAX_WINDOW_ROWS, seed: int = 0):
    """(rows, c, order**2) float32 transfer rows to choose the relighting window against, or None.

    Parameters
    ----------
    data : PRTData, PRTCData or anything else (then None)
    rotations : sequence of None, (3, 3) or (yaw, pitch, roll) degrees, optional
        The rotations the light will be turned by (`prtkit.render.exit_radiance`); default: only the identity.
    max_rows : int
        At most this many rows in all: a random subset of the samples (the same for every rotation).
    seed : int
        Seed of the subset.

    Examples
    --------
    >>> rows = window_transfer(prt, rotations=[None, (90, 0, 0)])      # doctest: +SKIP
    """
    if not isinstance(data, (PRTData, PRTCData)):
        return None
    mats = [rotation_matrix(r) for r in (rotations if rotations is not None else [None])]
    n = data.n_samples
    per = max(1, int(max_rows) // max(1, len(mats)))
    idx = np.arange(n) if n <= per else np.sort(np.random.default_rng(seed).choice(n, per, replace=False))
    full = data.transfer if isinstance(data, PRTData) else decompress(data).transfer   # T_p = M_k + sum w B
    T = np.asarray(full[idx], dtype=np.float32)
    out = []
    for R in mats:
        if R is None or np.allclose(R, np.eye(3)):
            out.append(T)
        else:
            from ..sh.rotation import rotate_sh

            out.append(np.asarray(rotate_sh(T, R.T, axis=-1), dtype=np.float32))
    return np.concatenate(out, axis=0)
