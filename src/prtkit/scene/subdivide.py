"""Subdividing receivers to a target edge length (`prtkit bake --max-edge`; docs/scenes.md, "Coarse receivers").

A vertex bake samples transfer at vertices only: a floor of 2 triangles has 4 samples, so a shadow cast in its
middle cannot appear (the talk's "spatial sampling" problem). `subdivide_to_edge` splits an object's triangles
until no edge is longer than `max_edge` (trimesh.remesh.subdivide_to_size, midpoint subdivision) and carries its
attributes over: every new vertex lies in one original triangle, and its normal, UV and albedo are interpolated
there barycentrically (normals renormalised).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..errors import PrtkitError
from .objects import Scene, SceneObject

__all__ = ["subdivide_to_edge", "subdivide_receivers", "MAX_SUBDIVIDED_FACES"]

#: Refuse a subdivision that would make more triangles than this (memory of the bake grows with it).
MAX_SUBDIVIDED_FACES = 20_000_000


def subdivide_to_edge(obj: SceneObject, max_edge: float) -> SceneObject:
    """`obj` with its triangles split until every edge is at most `max_edge` long (world units).

    Examples
    --------
    >>> from prtkit.scene import object_from_arrays
    >>> from prtkit.scene.shapes import plane_mesh
    >>> floor = object_from_arrays("floor", *plane_mesh((4.0, 4.0), 1)[:2], orient="keep")
    >>> fine = subdivide_to_edge(floor, 0.5)
    >>> fine.n_faces, bool(np.allclose(fine.normals, [0, 1, 0]))
    (256, True)
    """
    import trimesh

    if not (isinstance(max_edge, (int, float)) and np.isfinite(max_edge) and max_edge > 0):
        raise PrtkitError(f"max_edge must be a length > 0, got {max_edge!r}")
    v, f = obj.vertices, np.asarray(obj.faces, np.int64)
    longest = float(np.max(np.linalg.norm(v[f] - v[np.roll(f, 1, axis=1)], axis=2))) if len(f) else 0.0
    if longest <= max_edge:
        return obj
    # each split halves the longest edges: estimate the face count before doing it
    edges = np.linalg.norm(v[f] - v[np.roll(f, 1, axis=1)], axis=2).max(axis=1)
    est = float(np.sum(4.0 ** np.ceil(np.log2(np.maximum(edges / max_edge, 1.0)))))
    if est > MAX_SUBDIVIDED_FACES:
        raise PrtkitError(f"object {obj.name!r}: --max-edge {max_edge:g} would make about {est:,.0f} triangles "
                          f"(at most {MAX_SUBDIVIDED_FACES:,}); choose a longer edge")
    nv, nf, idx = trimesh.remesh.subdivide_to_size(v, f, max_edge, max_iter=64, return_index=True)
    # barycentrics of every new vertex in the original triangle its faces came from
    owner = np.full(len(nv), -1, np.int64)
    owner[nf.ravel()] = np.repeat(idx, 3)
    tri = v[f[owner]]  # (n, 3, 3)
    e1, e2, d = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0], nv - tri[:, 0]
    d11, d12, d22 = (e1 * e1).sum(1), (e1 * e2).sum(1), (e2 * e2).sum(1)
    dp1, dp2 = (d * e1).sum(1), (d * e2).sum(1)
    den = d11 * d22 - d12 * d12
    b1 = (d22 * dp1 - d12 * dp2) / den
    b2 = (d11 * dp2 - d12 * dp1) / den
    bary = np.clip(np.stack([1 - b1 - b2, b1, b2], axis=1), 0.0, 1.0)
    bary /= bary.sum(axis=1, keepdims=True)
    interp = lambda a: np.einsum("nk,nkj->nj", bary, a[f[owner]])  # noqa: E731
    normals = interp(obj.normals)
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-300)
    note = f"subdivided to edges <= {max_edge:g}: {obj.n_faces} -> {len(nf)} triangles (--max-edge)"
    return replace(obj, vertices=np.asarray(nv, np.float64), faces=np.asarray(nf, np.int32), normals=normals,
                   albedo=np.clip(interp(obj.albedo), 0.0, 1.0), uvs=None if obj.uvs is None else interp(obj.uvs),
                   active=None, repairs=list(obj.repairs) + [note])


def subdivide_receivers(scene: Scene, max_edge: float) -> Scene:
    """The scene with every receiver subdivided to `max_edge` (blockers are left as they are: they get no
    samples, and the surface cache already carries their bounce light at any tessellation)."""
    objs = [subdivide_to_edge(o, max_edge) if o.role == "receiver" else o for o in scene.objects]
    return Scene(objs, name=scene.name, source=scene.source)
