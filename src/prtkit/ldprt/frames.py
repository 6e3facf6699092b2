"""Per-sample tangent frames that deform with the mesh (the frame LDPRT lobe axes are stored in).

A frame F = [t, b, n] (columns) has n the shading normal, t a tangent and b = n x t. The tangent is, in order of
preference:

1. the UV tangent, dP/du, of the triangles around a vertex (Lengyel 2001, "Computing tangent space basis vectors
   for an arbitrary mesh"): per triangle with edges e1, e2 and UV deltas (du1, dv1), (du2, dv2),
   T = (dv2 e1 - dv1 e2) / (du1 dv2 - du2 dv1), summed over the triangles of the vertex weighted by their
   area-independent direction, then Gram-Schmidt against n;
2. without UVs (or where they are degenerate), the edge from the vertex to its *anchor* neighbour, the next
   vertex in the lowest-numbered triangle that uses it, projected into the tangent plane.

Both are functions of the mesh's connectivity and current positions only, so evaluating them on the posed mesh,
or skinning the rest-pose tangent (`prtkit.ldprt.skinning`), gives the same frame up to the skinning's
distortion: the frame is reproducible under deformation. A last fallback (degenerate anchor edge) is the
branchless orthonormal basis of Duff et al. 2017, "Building an orthonormal basis, revisited" (JCGT 6(1)).
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError

__all__ = ["orthonormal_tangent", "vertex_tangents", "frames_from", "texel_hosts", "sample_frames"]


def orthonormal_tangent(n: np.ndarray) -> np.ndarray:
    """(k, 3) float64 unit tangent of unit normals n (k, 3): Duff et al. 2017, listing 3 (branchless, no seam
    except the sign flip at n_z = 0, which is continuous in the tangent direction's span).

    Examples
    --------
    >>> t = orthonormal_tangent(np.array([[0.0, 0.0, 1.0]]))
    >>> t.round(6).tolist()
    [[1.0, -0.0, -0.0]]
    """
    n = np.asarray(n, dtype=np.float64)
    s = np.where(n[:, 2] >= 0, 1.0, -1.0)
    a = -1.0 / (s + n[:, 2])
    b = n[:, 0] * n[:, 1] * a
    return np.stack([1.0 + s * n[:, 0] ** 2 * a, s * b, -s * n[:, 0]], axis=1)


def _project(t: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Tangent-plane part of t and its length."""
    t = t - np.einsum("ij,ij->i", t, n)[:, None] * n
    return t, np.linalg.norm(t, axis=1)


def vertex_tangents(vertices, faces, normals, uvs=None) -> np.ndarray:
    """(V, 3) float64 unit tangents orthogonal to the vertex normals (module docstring for the rules).

    Parameters
    ----------
    vertices : (V, 3) float
    faces : (F, 3) int
    normals : (V, 3) float, unit
    uvs : (V, 2) float or None

    Examples
    --------
    >>> v = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]); f = np.array([[0, 1, 2]])
    >>> n = np.tile([0.0, 0, 1], (3, 1))
    >>> vertex_tangents(v, f, n, uvs=v[:, :2]).round(6).tolist()[0]       # dP/du = +x
    [1.0, 0.0, 0.0]
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    n = np.asarray(normals, dtype=np.float64)
    if v.ndim != 2 or v.shape[1] != 3 or n.shape != v.shape:
        raise PrtkitError(f"vertices and normals must both be (V, 3), got {v.shape} and {n.shape}")
    V = len(v)
    t = np.zeros((V, 3))
    length = np.zeros(V)
    if uvs is not None:
        uv = np.asarray(uvs, dtype=np.float64)
        e1, e2 = v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]
        d1, d2 = uv[f[:, 1]] - uv[f[:, 0]], uv[f[:, 2]] - uv[f[:, 0]]
        det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
        ok = np.abs(det) > 1e-20
        tf = np.zeros((len(f), 3))
        tf[ok] = (d2[ok, 1, None] * e1[ok] - d1[ok, 1, None] * e2[ok]) / det[ok, None]
        lf = np.linalg.norm(tf, axis=1)
        tf[ok] /= np.where(lf[ok] > 0, lf[ok], 1.0)[:, None]   # each triangle votes with a unit direction
        for k in range(3):
            np.add.at(t, f[:, k], tf)
        t, length = _project(t, n)
    # anchor neighbour: the next vertex of the lowest-numbered triangle that uses the vertex
    first = np.full(V, -1, dtype=np.int64)
    nxt = np.full(V, -1, dtype=np.int64)
    for k in (2, 1, 0):                              # reversed so lower triangle indices overwrite
        idx = f[::-1, k]
        first[idx] = np.arange(len(f))[::-1]
    for k in range(3):
        mine = f[first[first >= 0], k] == np.flatnonzero(first >= 0)
        rows = np.flatnonzero(first >= 0)[mine]
        nxt[rows] = f[first[rows], (k + 1) % 3]
    anchor = np.zeros((V, 3))
    has = nxt >= 0
    anchor[has] = v[nxt[has]] - v[has]
    anchor, alen = _project(anchor, n)
    scale = np.linalg.norm(np.ptp(v, axis=0)) or 1.0
    use_anchor = (length < 1e-12) & (alen > 1e-9 * scale)
    t[use_anchor] = anchor[use_anchor]
    length[use_anchor] = alen[use_anchor]
    rest = length <= 1e-12 * max(scale, 1.0)
    if rest.any():
        t[rest] = orthonormal_tangent(n[rest])
        length[rest] = 1.0
    return t / length[:, None]


def frames_from(normals, tangents) -> np.ndarray:
    """(k, 3, 3) float64 frames with columns (t, b = n x t, n), after Gram-Schmidt of t against n.

    Examples
    --------
    >>> F = frames_from([[0.0, 0, 1]], [[1.0, 0, 0.3]])
    >>> np.allclose(F[0], np.eye(3))
    True
    """
    n = np.asarray(normals, dtype=np.float64)
    n = n / np.linalg.norm(n, axis=1, keepdims=True)
    t, length = _project(np.asarray(tangents, dtype=np.float64), n)
    bad = length < 1e-12
    if bad.any():
        t[bad] = orthonormal_tangent(n[bad])
        length[bad] = 1.0
    t = t / length[:, None]
    return np.stack([t, np.cross(n, t), n], axis=2)


def texel_hosts(prt) -> tuple[np.ndarray, np.ndarray]:
    """Triangle (n,) int64 and barycentric weights (n, 3) float64 of every texel sample of a texel bake.

    The layout is rasterised again with the baker's own `rasterize_uv` (deterministic), so the samples match
    the bake's order; a mismatch raises PrtkitError.
    """
    from ..bake.texels import rasterize_uv

    if prt.mesh_uvs is None or prt.texel_resolution is None or prt.texel_coords is None:
        raise PrtkitError("a texel bake needs mesh_uvs, texel_resolution and texel_coords")
    coords, tri, bary, _ = rasterize_uv(np.asarray(prt.mesh_uvs, np.float64), np.asarray(prt.mesh_faces, np.int32),
                                        tuple(prt.texel_resolution))
    if coords.shape != prt.texel_coords.shape or not np.array_equal(coords, prt.texel_coords):
        raise PrtkitError("the texel layout does not rasterise to the bake's texel_coords (was the mesh changed?)")
    return np.asarray(tri, np.int64), np.asarray(bary, np.float64)


def sample_frames(prt, vertex_normals=None, vertex_tangents_=None, hosts=None) -> np.ndarray:
    """(n, 3, 3) float64 tangent frames of the samples of a vertex or texel bake.

    Vertex bakes use the baked normals and `vertex_tangents` of the mesh (UV tangents where the mesh has UVs);
    texel bakes interpolate the vertex normals and tangents at each texel's host point (`texel_hosts`).
    `vertex_normals`/`vertex_tangents_` override the mesh's (posed frames); `hosts` skips the rasterisation.
    """
    if prt.mesh_vertices is None or prt.mesh_faces is None:
        raise PrtkitError("LDPRT needs the mesh the samples live on (a vertex or texel bake of a mesh)")
    verts = np.asarray(prt.mesh_vertices, dtype=np.float64)
    faces = np.asarray(prt.mesh_faces, dtype=np.int64)
    if vertex_normals is None:
        if prt.sample_kind == "vertices":
            vertex_normals = np.asarray(prt.normals, np.float64)
        else:
            from ..scene.repair import angle_weighted_normals
            vertex_normals = angle_weighted_normals(verts, faces)
    if vertex_tangents_ is None:
        vertex_tangents_ = vertex_tangents(verts, faces, vertex_normals, prt.mesh_uvs)
    if prt.sample_kind == "vertices":
        return frames_from(vertex_normals, vertex_tangents_)
    if prt.sample_kind != "texels":
        raise PrtkitError(f"LDPRT fits vertex or texel bakes, not {prt.sample_kind!r} samples")
    tri, bary = texel_hosts(prt) if hosts is None else hosts
    corners = faces[tri]
    nrm = np.einsum("nk,nkj->nj", bary, vertex_normals[corners])
    tan = np.einsum("nk,nkj->nj", bary, vertex_tangents_[corners])
    return frames_from(nrm, tan)
