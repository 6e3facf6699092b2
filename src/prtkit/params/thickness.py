"""Thickness behind each sample: the inward ray distance along -N, the translucency model's parameter.

For a sample at p with outward unit normal n the thickness is the distance to the first surface hit by the ray
p - t n, t > eps (Embree, `prtkit.scene.raycast`); a ray that leaves the mesh (an open or one-sided surface) gets
`max_distance`. A painted per-vertex attribute can stand in for it (`prtkit params render --thickness FILE.npy`).
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError

__all__ = ["inward_thickness"]


def inward_thickness(vertices, faces, points=None, normals=None, max_distance: float | None = None,
                     eps: float | None = None) -> np.ndarray:
    """(n,) float64 distance from each point along its inward normal to the next surface, in scene units.

    Parameters
    ----------
    vertices : (V, 3) float; faces : (F, 3) int
        The closed mesh whose thickness is wanted.
    points, normals : (n, 3) float, optional
        Where to measure (default: the vertices, with area-weighted vertex normals).
    max_distance : float, optional
        Value for rays that hit nothing (default: the bounding-box diagonal).
    eps : float, optional
        Self-intersection offset (default 1e-5 of the diagonal).

    Examples
    --------
    >>> from prtkit.scene.shapes import sphere_mesh
    >>> v, f = sphere_mesh(1.0, 3)[:2]
    >>> d = inward_thickness(v, f)
    >>> bool(abs(np.median(d) - 2.0) < 0.01)        # through the centre to the far side
    True
    """
    from ..scene.raycast import RayCaster, parallel_chunks

    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces, np.int64)
    if points is None:
        points = v
    unused = None
    if normals is None:
        fn = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
        normals = np.zeros_like(v)
        for k in range(3):
            np.add.at(normals, f[:, k], fn)
        unused = np.linalg.norm(normals, axis=1) == 0        # vertices no face uses: nothing behind them
        normals[unused] = (0.0, 0.0, 1.0)
    p = np.asarray(points, np.float64)
    n = np.asarray(normals, np.float64)
    if p.shape != n.shape or p.ndim != 2 or p.shape[1] != 3:
        raise PrtkitError(f"points and normals must be (n, 3) arrays of one shape, got {p.shape} and {n.shape}")
    length = np.linalg.norm(n, axis=1, keepdims=True)
    if not np.all(length > 0):
        raise PrtkitError("normals contain zero-length vectors")
    n = n / length
    diag = float(np.linalg.norm(v.max(0) - v.min(0)))
    far = diag if max_distance is None else float(max_distance)
    tmin = 1e-5 * diag if eps is None else float(eps)
    caster = RayCaster(v, f)

    def cast(a, b):
        hits = caster.intersect(p[a:b], -n[a:b], tmin=tmin)
        return hits.t.astype(np.float64), hits.tri

    parts = parallel_chunks(cast, len(p), 65536)
    t = np.concatenate([x[0] for x in parts])
    tri = np.concatenate([x[1] for x in parts])
    out = np.where(tri >= 0, np.minimum(t, far), far)
    if unused is not None:
        out[unused] = far
    return out
