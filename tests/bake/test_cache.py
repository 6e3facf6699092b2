"""The surface cache (bake/cache.py): a hit's cache interpolation reproduces any linear function exactly, the
grids follow the spacing, and bounce light no longer depends on how a surface is tessellated."""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.bake.cache import build_surface_cache
from prtkit.bake.transport import _corners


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
        x0, x1, x2, w0, w1, w2 = _corners(ff, u, w, c.tri_level, c.tri_cells, c.cell_level, c.cell_start, c.ids)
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
