"""Vertices enclosed by their own surface (folds of scanned meshes), and their repair (docs/baking.md, "Folds").

A decimated scan folds over itself in places: a vertex there lies under a flap of the surface, so nearly every
ray it casts hits the back of that flap, and its transfer is black: a single-vertex dark speck. A vertex is
*enclosed* when more than ENCLOSED_FRACTION of FOLD_RAYS cosine-distributed rays from it hit back faces. The
repair (on by default, `fix_folds`) gives an enclosed vertex the mean transfer of its nearest visible mesh
neighbours (rings of the mesh graph, widened until one is found), and the repairs list says how many.
"""

from __future__ import annotations

import numpy as np

__all__ = ["enclosed_vertices", "fill_from_neighbours", "ENCLOSED_FRACTION", "FOLD_RAYS"]

#: Share of back-face hits above which a vertex counts as enclosed.
ENCLOSED_FRACTION = 0.9
#: Rays per vertex of the test.
FOLD_RAYS = 32


def enclosed_vertices(back_fraction: np.ndarray, active: np.ndarray) -> np.ndarray:
    """(V,) bool: active vertices whose rays mostly hit back faces.

    Examples
    --------
    >>> enclosed_vertices(np.array([0.95, 0.5, 1.0]), np.array([True, True, False])).tolist()
    [True, False, False]
    """
    return (back_fraction > ENCLOSED_FRACTION) & active


def fill_from_neighbours(values: np.ndarray, bad: np.ndarray, faces: np.ndarray, max_rings: int = 8) -> int:
    """Replace values[bad] (in place) by the mean over their nearest good mesh neighbours; returns how many
    were filled (a bad vertex with no good vertex within `max_rings` rings keeps its value).

    Examples
    --------
    >>> v = np.array([1.0, 0.0, 3.0]); f = np.array([[0, 1, 2]])
    >>> fill_from_neighbours(v, np.array([False, True, False]), f), v.tolist()
    (1, [1.0, 2.0, 3.0])
    """
    from scipy.sparse import coo_matrix

    n = len(values)
    f = np.asarray(faces, np.int64)
    rows = np.concatenate([f[:, 0], f[:, 1], f[:, 2], f[:, 1], f[:, 2], f[:, 0]])
    cols = np.concatenate([f[:, 1], f[:, 2], f[:, 0], f[:, 0], f[:, 1], f[:, 2]])
    adj = coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n)).tocsr()
    adj.data[:] = 1.0
    good = ~bad
    todo = np.flatnonzero(bad)
    filled = 0
    for v in todo:
        front = np.zeros(n, bool)
        front[v] = True
        seen = front.copy()
        for _ in range(max_rings):
            front = (adj @ front.astype(np.float64) > 0) & ~seen
            seen |= front
            hit = front & good
            if hit.any():
                values[v] = values[hit].mean(axis=0)
                filled += 1
                break
    return filled
