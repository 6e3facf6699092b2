"""Detail textures: texel LDPRT of a bumpy surface, applied to its flat base (the talk's "replacement for
normal maps"; Sloan, Luna & Snyder 2005, sec. 6).

A height field h(u, v) over the unit square is displaced along +Y and baked per texel of its UV layout (the
texel transfer includes the bumps' self-shadowing, and with interreflection their bounce light). Fitting
lobes to it and re-expressing the lobe axes in the frame of the *flat* base surface, a_flat = F_flat^T F_bump a,
gives a texture of lobes that any flat or low-poly surface with the same UVs shades under any light: the bumps'
shading, shadows included, without their geometry. A normal map of the same height field keeps only the
unshadowed cosine about the bumped normal,

    L_normal map(p) = rho / pi  sum_l zhat_l s_l sum_m Y_lm(n_bump(p)) L_lm      (zhat: clamped cosine, sec. 2)

which is what a one-lobe LDPRT of an *unshadowed* bake of the same bumps converges to (tested).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..errors import PrtkitError
from .frames import frames_from, vertex_tangents

__all__ = ["height_field_mesh", "bumps", "bake_detail", "on_flat_base", "normal_map_radiance"]


def height_field_mesh(height: np.ndarray, size: float = 1.0, scale: float = 1.0):
    """Grid mesh of a height field: vertices (H*W, 3) float64, faces (2 (H-1)(W-1), 3) int32, uvs (H*W, 2).

    Vertex (i, j) (row i, column j) sits at x = size j / (W - 1), z = size i / (H - 1), y = scale h[i, j];
    its UV is (j / (W - 1), i / (H - 1)), so u runs along +X and v along +Z; triangles face +Y.

    Examples
    --------
    >>> v, f, uv = height_field_mesh(np.zeros((2, 3)))
    >>> v.shape, f.shape, uv[-1].tolist()
    ((6, 3), (4, 3), [1.0, 1.0])
    """
    h = np.asarray(height, np.float64)
    if h.ndim != 2 or min(h.shape) < 2 or not np.all(np.isfinite(h)):
        raise PrtkitError(f"height field must be a finite (H >= 2, W >= 2) array, got shape {h.shape}")
    H, W = h.shape
    jj, ii = np.meshgrid(np.arange(W) / (W - 1), np.arange(H) / (H - 1))
    v = np.stack([size * jj, scale * h, size * ii], axis=-1).reshape(-1, 3)
    uv = np.stack([jj, ii], axis=-1).reshape(-1, 2)
    idx = np.arange(H * W).reshape(H, W)
    a, b, c, d = idx[:-1, :-1], idx[:-1, 1:], idx[1:, :-1], idx[1:, 1:]
    # (a, c, b) and (b, c, d): counter-clockwise seen from +Y (x right, z towards the viewer)
    f = np.concatenate([np.stack([a, c, b], -1).reshape(-1, 3), np.stack([b, c, d], -1).reshape(-1, 3)])
    return v, f.astype(np.int32), uv


def bumps(n: int = 65, count: int = 12, radius: float = 0.09, height: float = 0.12, seed: int = 0) -> np.ndarray:
    """(n, n) float64 height field of `count` smooth round bumps (cos^2 profile) of the given radius and height
    on the unit square, placed at random (reproducible by seed), kept off the border.

    Examples
    --------
    >>> h = bumps(33, count=1, radius=0.2, height=0.1)
    >>> round(float(h.max()), 3) <= 0.1, float(h[0, 0])
    (True, 0.0)
    """
    rng = np.random.default_rng(seed)
    x = np.linspace(0.0, 1.0, n)
    X, Z = np.meshgrid(x, x)
    h = np.zeros((n, n))
    for cx, cz in rng.uniform(radius + 0.02, 1.0 - radius - 0.02, size=(count, 2)):
        r = np.hypot(X - cx, Z - cz) / radius
        h = np.maximum(h, np.where(r < 1.0, height * np.cos(0.5 * np.pi * np.minimum(r, 1.0)) ** 2, 0.0))
    return h


def bake_detail(height: np.ndarray, texels: int, settings=None, **bake_kwargs):
    """Texel bake (`prtkit.bake.bake`, texels (texels, texels)) of the height field's displaced grid.

    Parameters
    ----------
    height : (H, W) height field over the unit square (`height_field_mesh`)
    texels : int
        Texture resolution.
    **bake_kwargs
        order, rays, mode, ... as for `prtkit.bake.bake`.

    Returns
    -------
    PRTData (sample_kind "texels")
    """
    from ..bake import bake
    from ..scene import Scene
    from ..scene.scenefile import object_from_arrays

    v, f, uv = height_field_mesh(height)
    obj = object_from_arrays("bumps", v, f, uvs=uv, albedo=bake_kwargs.pop("albedo", 0.8), orient="keep",
                             source="height field")
    return bake(Scene([obj], name="bumps"), texels=(texels, texels), **bake_kwargs)


def on_flat_base(model):
    """The LDPRT texel model of a bumpy surface re-expressed on its flat base (same UVs, height 0).

    The lobes keep their world directions in the rest pose, a_flat = F_flat^T F_bump a; the explicit linears'
    band 1 turns the same way. Shading the result on the flat base (or on any surface with those UVs, posed
    through its frames) reproduces the bumps' shading.
    """
    from .model import band1_to_vector, vector_to_band1

    if model.sample_kind != "texels":
        raise PrtkitError("a detail texture needs a texel fit (prtkit ldprt fit of a texel bake)")
    F_bump = model.frames()
    flat = np.asarray(model.mesh_vertices, np.float64).copy()
    flat[:, 1] = 0.0
    vn = np.tile([0.0, 1.0, 0.0], (len(flat), 1))
    vt = vertex_tangents(flat, np.asarray(model.mesh_faces, np.int64), vn, model.mesh_uvs)
    corners = np.asarray(model.mesh_faces, np.int64)[model.texel_tri]
    bary = model.texel_bary.astype(np.float64)
    F_flat = frames_from(np.einsum("nk,nkj->nj", bary, vn[corners]), np.einsum("nk,nkj->nj", bary, vt[corners]))
    turn = np.einsum("pji,pjk->pik", F_flat, F_bump)                 # F_flat^T F_bump, (n, 3, 3)
    axes = np.einsum("pij,pkj->pki", turn, model.axes.astype(np.float64))
    linear = model.linear
    if linear is not None:
        lin = linear.astype(np.float64)
        w = np.einsum("pij,pcj->pci", turn, band1_to_vector(lin[..., 1:]))
        linear = np.concatenate([lin[..., :1], vector_to_band1(w)], axis=-1).astype(model.linear.dtype)
    return dataclasses.replace(model, axes=axes.astype(model.axes.dtype), linear=linear,
                               mesh_vertices=flat.astype(np.float32), vertex_normals=vn.astype(np.float32),
                               vertex_tangents=vt.astype(np.float32),
                               metadata={**model.metadata, "detail": "on flat base"})


def normal_map_radiance(prt, light: np.ndarray) -> np.ndarray:
    """(n, 3) float64 exit radiance of normal mapping at the texels of a bake: albedo / pi times the irradiance
    about each texel's bumped normal (the bake's `normals`), the unshadowed clamped cosine."""
    from ..sh import clamped_cosine_zh, zh_to_sh

    order = prt.order
    L = np.zeros((order * order, 3))
    m = min(len(light), order * order)
    L[:m] = np.asarray(light, np.float64)[:m]
    n = np.asarray(prt.normals, np.float64)
    t = zh_to_sh(clamped_cosine_zh(order), n / np.linalg.norm(n, axis=1, keepdims=True)) / np.pi
    return (t @ L) * np.asarray(prt.albedo, np.float64)
