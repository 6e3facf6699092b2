"""Where ray origins start: the self-intersection guard of every ray cast from a surface.

A ray from a surface point p starts at p + eps o, with eps = OFFSET_FRACTION times the scene's bounding-box
diagonal and o the offset direction: the normal for a general point, and for a vertex the mean normal of every
vertex at the same position (`offset_directions`). See docs/baking.md, "Ray origins".
"""

from __future__ import annotations

import numpy as np

__all__ = ["OFFSET_FRACTION", "offset_directions"]

#: Origin offset, as a fraction of the scene's bounding-box diagonal.
OFFSET_FRACTION = 1e-4


def offset_directions(positions: np.ndarray, normals: np.ndarray, diag: float) -> np.ndarray:
    """Directions to move vertex ray origins along: the normalised sum of the normals of all vertices at the
    same position, to 1e-7 of the scene's diagonal (a crease or a seam between objects has several copies with
    sharp normals, whose coordinates may differ in the last bits).

    A corner vertex of a box moved only along its own face normal stays on the two other walls' planes, and
    rays into those walls start on them and slip through; the mean normal moves it off all three. Where the
    mean is degenerate or leans more than ~78 degrees from the vertex's own normal, the own normal is used.

    Parameters
    ----------
    positions : (V, 3) float64
    normals : (V, 3) float64 unit vertex normals
    diag : float
        The scene's bounding-box diagonal (sets the tolerance of "same position").

    Returns
    -------
    (V, 3) float64 unit directions

    Examples
    --------
    >>> p = np.zeros((2, 3))                          # two copies of a corner on perpendicular walls
    >>> n = np.array([[1.0, 0, 0], [0, 1.0, 0]])
    >>> np.round(offset_directions(p, n, 1.0), 3)
    array([[0.707, 0.707, 0.   ],
           [0.707, 0.707, 0.   ]])
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    pairs = cKDTree(positions).query_pairs(1e-7 * diag, output_type="ndarray")
    if len(pairs) == 0:
        return normals
    n = len(positions)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    acc = np.zeros((label.max() + 1, 3))
    for c in range(3):
        acc[:, c] = np.bincount(label, weights=normals[:, c], minlength=len(acc))
    o = acc[label]
    length = np.linalg.norm(o, axis=1)
    o = o / np.where(length > 0, length, 1.0)[:, None]
    bad = (length < 1e-9) | (np.einsum("ij,ij->i", o, normals) < 0.2)
    o[bad] = normals[bad]
    return o
