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
                     eps: float | None = None, rays: int = 1, cone_deg: float = 25.0) -> np.ndarray:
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
    rays : int
        Rays per point: 1 casts along -N only; more spread over a cone of half-angle `cone_deg` about -N (a
        fixed spiral, the same for every point) and return the median depth along -N (t cos theta), which keeps a crease or a
        small fold behind one vertex from making it look thin while its neighbours are thick.

    Examples
    --------
    >>> from prtkit.scene.shapes import sphere_mesh
    >>> v, f = sphere_mesh(1.0, 3)[:2]
    >>> d = inward_thickness(v, f)
    >>> bool(abs(np.median(d) - 2.0) < 0.01)        # through the centre to the far side
    True
    """
    from ..ldprt.frames import orthonormal_tangent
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
    k = max(int(rays), 1)
    # directions in the frame of -N: a Fibonacci spiral over the cone's solid angle (the first along -N)
    i = np.arange(k)
    cos_t = 1.0 - (1.0 - np.cos(np.radians(cone_deg))) * i / max(k - 1, 1)
    sin_t = np.sqrt(np.maximum(1.0 - cos_t ** 2, 0.0))
    phi = np.pi * (3.0 - np.sqrt(5.0)) * i
    tx = orthonormal_tangent(-n)
    ty = np.cross(-n, tx)

    def cast(a, b):
        out = np.empty((b - a, k))
        for j in range(k):
            d = (cos_t[j] * -n[a:b] + sin_t[j] * (np.cos(phi[j]) * tx[a:b] + np.sin(phi[j]) * ty[a:b]))
            hits = caster.intersect(p[a:b], d, tmin=tmin)
            # depth along -N of the hit (t cos theta): a slab's thickness whatever the ray's tilt
            out[:, j] = np.where(hits.tri >= 0, np.minimum(hits.t * cos_t[j], far), far)
        return out

    parts = parallel_chunks(cast, len(p), 16384)
    out = np.median(np.concatenate(parts), axis=1)
    if unused is not None:
        out[unused] = far
    return out
