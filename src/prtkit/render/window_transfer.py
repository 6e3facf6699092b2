"""The transfer rows that the relighting window is chosen against (docs/lighting.md, "Windowing for relighting").

The default window 'auto' keeps every relit sample's exit radiance non-negative (the exit-radiance criterion,
prtkit.sh.windowing.exit_window, which also takes the light rotations that will be shown). It needs the rows of
what will be relit: the total transfer of a .prt (its per-bounce parts add up to it), the CPCA reconstruction
of a .prtc (`prtkit.io.prtcfile.decompress`), at most `max_rows` of them drawn at random (a fixed seed, so the
same bake always gets the same window; below that every sample is checked).

Anything else (light maps, glossy matrices, a volume) returns None: the caller then falls back to the
reconstruction criterion.
"""

from __future__ import annotations

import numpy as np

from ..io.prtcfile import PRTCData, decompress
from ..io.prtfile import PRTData

__all__ = ["window_transfer", "MAX_WINDOW_ROWS"]

#: At most this many transfer rows are checked (the rows no window can make negative are dropped at once).
MAX_WINDOW_ROWS = 200_000


def window_transfer(data, max_rows: int = MAX_WINDOW_ROWS, seed: int = 0):
    """(rows, c, order**2) transfer rows to choose the relighting window against, or None.

    Parameters
    ----------
    data : PRTData, PRTCData or anything else (then None)
    max_rows : int
        At most this many rows: all samples, or a random subset of them.
    seed : int
        Seed of the subset.

    Examples
    --------
    >>> from prtkit.io.prtfile import PRTData
    >>> prt = PRTData(transfer=np.ones((5, 1, 4), np.float32), order=2, sample_kind="points",
    ...               positions=np.zeros((5, 3)), normals=np.ones((5, 3)), albedo=np.ones((5, 3)))
    >>> window_transfer(prt).shape, window_transfer(prt, max_rows=2).shape, window_transfer("sky")
    ((5, 1, 4), (2, 1, 4), None)
    """
    if not isinstance(data, (PRTData, PRTCData)):
        return None
    full = data.transfer if isinstance(data, PRTData) else decompress(data).transfer   # T_p = M_k + sum w B
    n = full.shape[0]
    if n <= max_rows:
        return full
    return full[np.sort(np.random.default_rng(seed).choice(n, int(max_rows), replace=False))]
