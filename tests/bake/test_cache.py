"""The surface cache (bake/cache.py): a hit's cache interpolation reproduces any linear function exactly, the
grids follow the spacing, and bounce light no longer depends on how a surface is tessellated."""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.bake.cache import build_surface_cache
from prtkit.bake.transport import cache_corners


def _two_triangles():
    v = np.array([[0.0, 0, 0], [3, 0, 0.5], [0.4, 0, -2.5], [3, 0, -3]])
    f = np.array([[0, 1, 2], [1, 3, 2]])
    n = np.tile([0.0, 1.0, 0.0], (4, 1))
    return v, f, n


@pytest.mark.parametrize("shading", ["smooth", "face"])
@pytest.mark.parametrize("refine", [False, True])
def test_hit_interpolation_is_exact_for_linear_functions(shading, refine):
    v, f, n = _two_triangles()
    # refinement: cells nearer than 1.0 to the line x = 1 get finer grids (levels vary from cell to cell)
    prox = (lambda p, nn, o: np.abs(p[:, 0] - 1.0) + 0.05) if refine else None
    c = build_surface_cache(v, n, np.ones((4, 3)), n, f, n[:2], 0.37, shading, proximity=prox)
    assert int(c.tri_level.max()) == 11
    assert (c.cell_level.max() > 2) == refine
    allpos = np.concatenate([v, c.positions])
    rng = np.random.default_rng(0)
    for t in range(3000):
        u, w = rng.random(2)
        if u + w > 1:
            u, w = 1 - u, 1 - w
        ff = t % 2
        x0, x1, x2, w0, w1, w2 = cache_corners(ff, u, w, c.tri_level, c.tri_cells, c.cell_level, c.cell_start, c.ids)
        assert min(w0, w1, w2) >= -1e-9 and abs(w0 + w1 + w2 - 1) < 1e-9
        q = w0 * allpos[x0] + w1 * allpos[x1] + w2 * allpos[x2]
        p = (1 - u - w) * v[f[ff, 0]] + u * v[f[ff, 1]] + w * v[f[ff, 2]]
        np.testing.assert_allclose(q, p, atol=1e-12)


def test_fine_meshes_add_no_points_and_face_shading_gets_its_own_corners():
    v, f, n = _two_triangles()
    smooth = build_surface_cache(v, n, np.ones((4, 3)), n, f, n[:2], 10.0, "smooth")
    face = build_surface_cache(v, n, np.ones((4, 3)), n, f, n[:2], 10.0, "face")
    assert smooth.n_points == 0 and face.n_points == 6
    np.testing.assert_array_equal(face.normals, np.repeat(n[:2], 3, axis=0))


def test_bounce_light_above_a_two_triangle_floor_matches_the_subdivided_floor(data_dir):
    """Issue #9: bake_points around the bunny on a floor of 2 triangles and on the same floor as a 32 x 32 grid.

    With the same seed the output samples' own noise is shared, so what differs is what the tessellation changes.
    Reference values are the dense floor's; without the cache (bounce light from the floor's 4 corners) the
    2-triangle floor is wrong by far more (the issue's 18-21% on the interreflected parts, more here)."""
    import trimesh

    from prtkit.bake import bake_points
    from prtkit.scene import Scene, object_from_arrays
    from prtkit.scene.shapes import plane_mesh

    m = trimesh.load(data_dir / "meshes" / "bunny.ply", process=False)
    bunny = object_from_arrays("bunny", np.asarray(m.vertices), np.asarray(m.faces), albedo=(0.75, 0.7, 0.6))
    lo, hi = bunny.vertices.min(0), bunny.vertices.max(0)
    c, w = 0.5 * (lo + hi), float(max(hi[0] - lo[0], hi[2] - lo[2]))

    def scene(div):
        pv, pf, _ = plane_mesh((3 * w, 3 * w), div)
        return Scene([bunny, object_from_arrays("ground", pv + (c[0], lo[1], c[2]), pf, albedo=(0.2, 0.45, 0.8),
                                                orient="keep")])

    rng = np.random.default_rng(1)
    ang, rad = rng.uniform(0, 2 * np.pi, 100), rng.uniform(0.55, 1.4, 100) * 0.5 * w
    ground_pts = np.stack([c[0] + rad * np.cos(ang), np.full(100, lo[1]), c[2] + rad * np.sin(ang)], 1)
    pick = rng.choice(len(bunny.faces), 100, replace=False)
    tri = bunny.vertices[bunny.faces[pick]]
    fn = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    pts = np.concatenate([tri.mean(axis=1), ground_pts])
    nrm = np.concatenate([fn / np.linalg.norm(fn, axis=1, keepdims=True), np.tile([0.0, 1.0, 0.0], (100, 1))])
    kw = dict(order=3, rays=256, bounces=3, seed=3, progress=False)

    def bounce_light(div, **extra):
        return bake_points(scene(div), pts, nrm, albedo=(0.6, 0.6, 0.6), **kw, **extra).bounces[1:].sum(axis=0)

    def rel(a, b):
        return float(np.sqrt(np.sum((a - b) ** 2) / np.sum(b ** 2)))

    dense = bounce_light(32)
    assert rel(bounce_light(1), dense) < 0.02
    assert rel(bounce_light(1, cache_spacing=float("inf")), dense) > 0.15
