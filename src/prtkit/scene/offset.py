"""Where ray origins start: the self-intersection guard of every ray cast from a surface.

A ray from a surface point p starts at p + eps o, with eps = OFFSET_FRACTION times the scene's bounding-box
diagonal and o the offset direction: the normal for a general point, and for a vertex the mean normal of every
vertex at the same position (`offset_directions`), plus a nudge of the same length into the vertex's triangles
(`inward_nudges`) that lifts open edges off surfaces they rest on; a point inside a triangle (a texel, a
surface-cache point) takes its corners' directions, interpolated, plus a nudge towards the triangle's centroid
(`surface_point_offsets`). See docs/baking.md, "Ray origins".
"""

from __future__ import annotations

import numpy as np

__all__ = ["OFFSET_FRACTION", "offset_directions", "inward_nudges", "surface_point_offsets"]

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


def inward_nudges(positions: np.ndarray, faces: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """(V, 3) float64: for each vertex, the mean of the unit directions to its incident triangles' centroids,
    made tangent (perpendicular to its normal): length up to 1 on the open edge of a surface, about 0 inside a
    mesh (the directions cancel), 0 for an unused vertex.

    Added to the offset direction, it moves a vertex on the open edge of a surface off any other surface that
    edge rests on: the bottom edge of a wall standing on a floor, a T-junction where a ceiling panel meets a wall.
    Moving along the normal alone keeps such a vertex on the other surface's plane, and its rays into that
    surface start on it and slip through (light leaks into contact corners). At a vertex inside a mesh the
    directions mostly cancel. It is tangent: on a closed convex mesh the directions all lean inwards, and the
    normal part of their sum would move origins into the surface.

    Examples
    --------
    >>> p = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> n = np.tile([0.0, 0, 1], (3, 1))
    >>> np.round(inward_nudges(p, np.array([[0, 1, 2]]), n), 3)[0]   # the corner moves towards the centroid
    array([0.707, 0.707, 0.   ])
    """
    f = np.asarray(faces, np.int64)
    c = positions[f].mean(axis=1)  # (F, 3) centroids
    acc = np.zeros_like(positions, dtype=np.float64)
    count = np.zeros(len(positions))
    for k in range(3):
        d = c - positions[f[:, k]]
        d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-300)
        np.add.at(acc, f[:, k], d)
        np.add.at(count, f[:, k], 1.0)
    acc -= np.einsum("ij,ij->i", acc, normals)[:, None] * normals
    return acc / np.maximum(count, 1.0)[:, None]


def _unit(v: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.where(length > 1e-12, v / np.where(length > 0, length, 1.0), fallback)


def surface_point_offsets(positions: np.ndarray, normals: np.ndarray, corner_offsets: np.ndarray,
                          centroids: np.ndarray) -> np.ndarray:
    """(n, 3) float64 offset directions of points inside triangles: the triangle corners' offset directions
    interpolated at the point (`corner_offsets`, unit length or not; the normal where that leans more than
    ~78 degrees from it), plus the unit tangent direction towards the triangle's centroid.

    The tangent part lifts a point on (or a fraction of the offset from) an edge that rests on another surface
    off that surface: a texel on the top edge of a wall whose ceiling ends flush with it would start its rays
    on the ceiling's plane, and half of them would hit its back (dark specks along the edge). Inside a
    triangle it moves the origin by about the offset along the surface, which changes nothing there.

    Parameters
    ----------
    positions, normals : (n, 3) float64
        The points and their unit shading normals.
    corner_offsets : (n, 3) float64
        Offset directions of the triangle's corners interpolated at the points (`offset_directions` +
        `inward_nudges` of the vertices).
    centroids : (n, 3) float64
        Centroid of each point's triangle.

    Examples
    --------
    >>> p, n = np.array([[0.5, 0.0, 0.0]]), np.array([[0.0, 0.0, 1.0]])   # on the triangle's edge y = 0
    >>> surface_point_offsets(p, n, n, np.array([[1 / 3, 1 / 3, 0.0]])).round(3)
    array([[-0.447,  0.894,  1.   ]])
    """
    o = _unit(np.asarray(corner_offsets, np.float64), normals)
    o = np.where((np.einsum("ij,ij->i", o, normals) < 0.2)[:, None], normals, o)
    t = _unit(np.asarray(centroids, np.float64) - positions, np.zeros_like(positions))
    return o + t - np.einsum("ij,ij->i", t, normals)[:, None] * normals
