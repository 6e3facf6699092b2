"""The surface cache that carries bounce light between passes (docs/baking.md, "Surface cache").

A bounce pass needs the previous bounce's exit radiance T_(k-1)(q) at every point q a ray hits. Interpolating it
from the hit triangle's three vertices ties bounce light to the tessellation: a wall of two triangles has light
only at its four corners, and a shadow or a bright patch in its middle is lost (18-21% error above a 2-triangle
floor). The cache makes it independent of the tessellation: triangle f, of longest edge L_f, gets a regular
barycentric grid of level n_f = ceil(L_f / h) (points (i/n, j/n), i + j <= n, in Embree's (u, v)), the
transfer of every bounce is computed at the grid points like at vertices, and a hit is interpolated
barycentrically within its grid sub-triangle:

    T(q) = sum_c w_c T(x_c),    x_c the corners of the sub-triangle holding q, w_c its barycentrics there.

A triangle shorter than h has level 1: its grid is its three vertices, so a fine mesh costs nothing extra.

Shading normals: with "smooth" (renderers' default) the grid corners are the shared vertices and the grid
points get the interpolated vertex normal (Phong normal); with "face" every triangle gets its own points, corners
included, shaded by its face normal (Mitsuba's ``face_normals=true``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from ..errors import PrtkitError
from ..scene.offset import surface_point_offsets

__all__ = ["SurfaceCache", "build_surface_cache", "grid_index", "DEFAULT_SPACING_FRACTION", "MIN_SPACING_FRACTION",
           "MAX_LEVEL", "MAX_CELL_LEVEL", "MAX_CACHE_POINTS"]

#: Default cache spacing h, as a fraction of the scene's bounding-box diagonal.
DEFAULT_SPACING_FRACTION = 1.0 / 32
#: Largest grid level of one triangle (level n has (n + 1)(n + 2) / 2 points).
MAX_LEVEL = 256
#: Finest cell spacing near other surfaces, as a fraction of h.
MIN_SPACING_FRACTION = 1.0 / 4
#: Largest grid level of one cell.
MAX_CELL_LEVEL = 4
#: Most cache points beyond the vertices (each costs one sample of every pass: ~ 1 KB per point at order 6).
MAX_CACHE_POINTS = 4_000_000


@njit(cache=True, nogil=True)
def grid_index(i, j, n):
    """Index of grid point (i, j) (i + j <= n) in a level-n triangle grid, rows j = 0..n of n + 1 - j points."""
    return j * (n + 1) - (j * (j - 1)) // 2 + i


@dataclass
class SurfaceCache:
    """Grid points of every triangle, in two levels, and the extra bounce sources they add.

    Triangle f has a top grid of level n_f (spacing about h); each of its n_f**2 grid sub-triangles ("cells")
    has a grid of its own, of level m_c >= 1, finer where other surfaces are near (contact shadows, corners).

    Attributes
    ----------
    tri_level : (F,) int32
        Top grid level n_f of each triangle.
    tri_cells : (F,) int64
        Index of triangle f's first cell (its n_f**2 cells: the lower ones, then the upper ones).
    cell_level : (C,) int32
        Grid level m_c of each cell.
    cell_start : (C,) int64
        Where cell c's (m_c + 1)(m_c + 2) / 2 entries begin in `ids`.
    ids : (sum,) int32
        Bounce-source index of each cell grid point: a vertex index (< V) or V + the index of an extra point.
    positions, normals, albedo, offset_dirs : (P, 3) float64
        The P extra points (grid points that are not vertices).
    """

    tri_level: np.ndarray
    tri_cells: np.ndarray
    cell_level: np.ndarray
    cell_start: np.ndarray
    ids: np.ndarray
    positions: np.ndarray
    normals: np.ndarray
    albedo: np.ndarray
    offset_dirs: np.ndarray

    @property
    def n_points(self) -> int:
        return int(len(self.positions))

    def summary(self, spacing: float, shading: str) -> dict:
        """JSON-serialisable description (for the .prt metadata)."""
        return {"spacing": float(spacing), "shading_normals": shading, "extra_points": self.n_points,
                "subdivided_triangles": int(np.count_nonzero(self.tri_level > 1)),
                "refined_cells": int(np.count_nonzero(self.cell_level > 1)),
                "max_level": int(self.tri_level.max()) if len(self.tri_level) else 0,
                "max_cell_level": int(self.cell_level.max()) if len(self.cell_level) else 0}


def _grid(n: int) -> np.ndarray:
    """(P, 2) int (i, j) of a level-n grid in `grid_index` order."""
    return np.array([(i, j) for j in range(n + 1) for i in range(n + 1 - j)], dtype=np.int64).reshape(-1, 2)


def _grid_bary(n: int) -> np.ndarray:
    """(P, 3) barycentrics (of V0, V1, V2) of a level-n grid's points."""
    ij = _grid(n)
    return np.stack([1.0 - (ij[:, 0] + ij[:, 1]) / n, ij[:, 0] / n, ij[:, 1] / n], axis=1)


def _cells(n: int) -> np.ndarray:
    """(n**2, 3) int: the three corners (indices into the level-n grid) of each cell, lower cells first.

    A lower cell (i, j) has corners (i, j), (i + 1, j), (i, j + 1); an upper one (i + 1, j + 1), (i, j + 1),
    (i + 1, j): its own (u, v) run along its 2nd and 3rd corners, as in `cache_corners`."""
    g = lambda i, j: j * (n + 1) - (j * (j - 1)) // 2 + i  # noqa: E731 (grid_index, vectorised)
    lo = _grid(n - 1)
    out = [np.stack([g(lo[:, 0], lo[:, 1]), g(lo[:, 0] + 1, lo[:, 1]), g(lo[:, 0], lo[:, 1] + 1)], axis=1)]
    if n >= 2:
        up = _grid(n - 2)
        out.append(np.stack([g(up[:, 0] + 1, up[:, 1] + 1), g(up[:, 0], up[:, 1] + 1), g(up[:, 0] + 1, up[:, 1])],
                            axis=1))
    return np.concatenate(out)


def _unit(v: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.where(length > 1e-12, v / np.where(length > 0, length, 1.0), fallback)


class _Points:
    """Extra cache points, appended level group by level group."""

    def __init__(self, vertices, normals, albedo, offset_dirs, shared: bool):
        self.src = (vertices, normals, albedo, offset_dirs)
        self.shared = shared
        self.next_id = len(vertices)
        self.parts: list = []

    def add(self, tri: np.ndarray, bary: np.ndarray, face_normals: np.ndarray) -> np.ndarray:
        """Points at barycentrics bary (m, q, 3) of m triangles (vertex indices tri (m, 3), face normals (m, 3));
        returns their ids (m, q)."""
        m, q = bary.shape[:2]
        if m * q == 0:
            return np.zeros((m, q), np.int64)
        verts, nrm, alb, off = self.src
        interp = lambda a: np.einsum("mqk,mkj->mqj", bary, a[tri]).reshape(-1, 3)  # noqa: E731
        f_n = np.repeat(face_normals, q, axis=0)
        n_out = _unit(interp(nrm), f_n) if self.shared else f_n
        pos = interp(verts)
        # and into the triangle, so that a point on an edge resting on another surface leaves it (scene.offset)
        o = surface_point_offsets(pos, n_out, interp(off), np.repeat(verts[tri].mean(axis=1), q, axis=0))
        self.parts.append((pos, n_out, interp(alb), o))
        ids = self.next_id + np.arange(m * q).reshape(m, q)
        self.next_id += m * q
        return ids

    def arrays(self):
        if not self.parts:
            return [np.zeros((0, 3)) for _ in range(4)]
        return [np.concatenate([p[k] for p in self.parts]) for k in range(4)]


def build_surface_cache(positions: np.ndarray, normals: np.ndarray, albedo: np.ndarray, offset_dirs: np.ndarray,
                        faces: np.ndarray, face_normals: np.ndarray, spacing: float, shading: str = "smooth",
                        proximity=None, min_fraction: float | None = None) -> SurfaceCache:
    """The surface cache of a triangle soup.

    Parameters
    ----------
    positions, normals, albedo, offset_dirs : (V, 3) float64
        The bounce-source vertices (offset_dirs: where their ray origins move, `prtkit.scene.offset`).
    faces : (F, 3) int32
    face_normals : (F, 3) float
    spacing : float
        Target top-grid spacing h (world units); inf: no grid (bounce light from the vertices only).
    shading : {"smooth", "face"}
    proximity : callable, optional
        proximity(points (k, 3), normals (k, 3), offset_dirs (k, 3)) -> (k,) distance to the nearest other
        surface (inf if none): cells whose centroid is closer than h to one get a finer grid of spacing
        max(distance, min_fraction * h). None: no refinement.
    min_fraction : float, optional
        Finest cell spacing, as a fraction of h (default MIN_SPACING_FRACTION).

    Returns
    -------
    SurfaceCache

    Examples
    --------
    >>> v = np.array([[0.0, 0, 0], [1, 0, 0], [0, 0, -1]])
    >>> n = np.tile([0.0, 1, 0], (3, 1))
    >>> c = build_surface_cache(v, n, np.ones((3, 3)), n, np.array([[0, 1, 2]]), n[:1], 0.5)
    >>> int(c.tri_level[0]), c.n_points, len(c.cell_level)   # longest edge sqrt(2) / 0.5: level 3, 9 cells
    (3, 7, 9)
    """
    faces = np.ascontiguousarray(faces, np.int64)
    nf = len(faces)
    fn = np.asarray(face_normals, np.float64)
    p = positions[faces]  # (F, 3, 3)
    longest = np.max(np.linalg.norm(p - np.roll(p, 1, axis=1), axis=2), axis=1)
    if np.isinf(spacing):
        level = np.ones(nf, np.int64)
    else:
        level = np.clip(np.ceil(longest / spacing), 1, MAX_LEVEL).astype(np.int64)
    shared = shading == "smooth"
    n_top = int(np.sum((level + 1) * (level + 2) // 2 - (3 if shared else 0)))
    if n_top > MAX_CACHE_POINTS:
        raise PrtkitError(f"cache_spacing {spacing:.4g} gives {n_top:,} surface-cache points (at most "
                          f"{MAX_CACHE_POINTS:,}): choose a larger spacing")
    pts = _Points(positions, normals, albedo, offset_dirs, shared)
    tri_cells = np.concatenate([[0], np.cumsum(level * level)[:-1]]).astype(np.int64)
    n_cells = int(np.sum(level * level))
    cell_tri = np.empty(n_cells, np.int64)
    cell_ids = np.empty((n_cells, 3), np.int64)   # top-grid point ids of each cell's corners
    cell_bary = np.empty((n_cells, 3, 3))          # their barycentrics in the triangle
    for n in np.unique(level):
        n = int(n)
        sel = np.flatnonzero(level == n)
        bary = _grid_bary(n)
        corner = np.full(len(bary), -1)
        corner[[0, n, len(bary) - 1]] = [0, 1, 2]  # (0, 0) -> V0, (n, 0) -> V1, (0, n) -> V2
        new = np.flatnonzero(corner < 0) if shared else np.arange(len(bary))
        top = np.empty((len(sel), len(bary)), np.int64)
        if shared:
            for k in range(3):
                top[:, int(np.flatnonzero(corner == k)[0])] = faces[sel, k]
        top[:, new] = pts.add(faces[sel], np.broadcast_to(bary[new], (len(sel), len(new), 3)), fn[sel])
        cells = _cells(n)  # (n^2, 3)
        rows = tri_cells[sel][:, None] + np.arange(len(cells))[None, :]  # (m, n^2)
        cell_tri[rows] = sel[:, None]
        cell_ids[rows] = top[:, cells]
        cell_bary[rows] = bary[cells][None]
    # --- second level: finer cells where another surface is near ------------------------------------------
    cell_edge = longest[cell_tri] / level[cell_tri]
    cell_level = np.ones(n_cells, np.int64)
    h_min = (MIN_SPACING_FRACTION if min_fraction is None else min_fraction) * spacing
    if proximity is not None and np.isfinite(spacing):
        probe = np.flatnonzero(cell_edge > h_min)
        if len(probe):
            cb = cell_bary[probe].mean(axis=1)  # centroid barycentrics (k, 3)
            ft = faces[cell_tri[probe]]
            interp = lambda a: np.einsum("kc,kcj->kj", cb, a[ft])  # noqa: E731
            f_n = fn[cell_tri[probe]]
            cn = _unit(interp(normals), f_n) if shared else f_n
            co = _unit(interp(offset_dirs), f_n)
            d = proximity(interp(positions), cn, co)
            h_cell = np.clip(d, h_min, spacing)
            cell_level[probe] = np.clip(np.ceil(cell_edge[probe] / h_cell), 1, MAX_CELL_LEVEL).astype(np.int64)
    sizes = (cell_level + 1) * (cell_level + 2) // 2
    n_all = n_top + int(np.sum(sizes[cell_level > 1] - 3))
    if n_all > MAX_CACHE_POINTS:
        raise PrtkitError(f"the surface cache needs {n_all:,} points (at most {MAX_CACHE_POINTS:,}): choose a "
                          f"larger cache spacing")
    cell_start = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.int64)
    ids = np.empty(int(sizes.sum()), np.int64)
    for m in np.unique(cell_level):
        m = int(m)
        sel = np.flatnonzero(cell_level == m)
        loc = _grid_bary(m)  # (q, 3) in the cell's corners
        slots = cell_start[sel][:, None] + np.arange(len(loc))[None, :]
        corner_slot = [0, m, len(loc) - 1]
        ids[slots[:, corner_slot]] = cell_ids[sel]
        inner = np.setdiff1d(np.arange(len(loc)), corner_slot)
        if len(inner):
            bary = np.einsum("qc,mck->mqk", loc[inner], cell_bary[sel])  # in the triangle
            ids[slots[:, inner]] = pts.add(faces[cell_tri[sel]], bary, fn[cell_tri[sel]])
    pos, nrm, alb, off = pts.arrays()
    return SurfaceCache(tri_level=level.astype(np.int32), tri_cells=tri_cells, cell_level=cell_level.astype(np.int32),
                        cell_start=cell_start, ids=ids.astype(np.int32), positions=pos, normals=nrm, albedo=alb,
                        offset_dirs=off)
