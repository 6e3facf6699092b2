"""Texels on an edge that rests on another surface (issue #9, the occlusion room's dark specks under its ceiling).

Gutter texels are baked at the nearest surface point, which is on a chart's edge, and texel centres can lie
within the ray offset of one. Where a wall ends flush with a ceiling, such a sample moved along its normal
only stays on the ceiling's plane, and its rays start on it: those going up slip through (sky leaks in) or
hit the ceiling's back (black). Texel origins now also move into their own triangle
(prtkit.scene.offset.surface_point_offsets), like vertices and surface-cache points.

Check, analytic: a 1 x 1 wall (z = 0, facing +z) under a 200 x 200 ceiling at its top edge (y = 1, facing down),
nothing else, uniform sky L. Every point of the wall sees the lower half of its hemisphere (the plane y = 1
splits the cosine-weighted hemisphere in half exactly) and the ceiling hides the upper half (its far edges are
100-200 away), so the exit radiance is rho L / 2 on the whole wall, top edge included, within the noise of
1024 stratified rays. Before the fix the top edge's gutter texels read 2x that.
"""

from __future__ import annotations

import numpy as np

from prtkit.bake import bake
from prtkit.render.relight import exit_radiance
from prtkit.scene import Scene, object_from_arrays

RHO = 0.5


def _wall_under_ceiling():
    v = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    # the chart leaves a margin, so that gutter texels around it are baked at points on its edges
    wall = object_from_arrays("wall", v, np.array([[0, 1, 2], [0, 2, 3]]), uvs=0.1 + 0.8 * v[:, :2],
                              albedo=(RHO,) * 3, orient="keep")
    c = np.array([[-100.0, 1, 0], [100, 1, 0], [100, 1, 200], [-100, 1, 200]])
    ceiling = object_from_arrays("ceiling", c, np.array([[0, 1, 2], [0, 2, 3]]), role="blocker", orient="keep")
    assert wall.normals[0, 2] > 0.99 and ceiling.normals[0, 1] < -0.99
    return Scene([wall, ceiling])


def test_texels_on_an_edge_under_a_flush_ceiling_see_half_the_sky():
    prt = bake(_wall_under_ceiling(), order=1, rays=1024, mode="shadowed", texels=(32, 32), progress=False)
    light = np.ones((1, 3)) * 2 * np.sqrt(np.pi)      # L00 of a uniform sky of radiance 1
    e = exit_radiance(prt, light)[:, 0]
    y = prt.positions[:, 1]
    top = y > 1 - 1.0 / 16
    edge = y > 1 - 1e-6                                 # gutter texels on the top edge
    assert edge.sum() >= 8 and top.sum() > edge.sum()
    half = RHO / 2
    print("top-edge texels", np.round(e[edge] / half, 3), "top 1/16:", float(e[top].min() / half),
          float(e[top].max() / half))
    # before the fix the edge texels read 2x: their rays started on the ceiling's plane and all passed it
    np.testing.assert_allclose(e[edge], half, rtol=0.02)        # 1024 stratified rays: ~1% noise
    assert np.all(np.abs(e[top] / half - 1) < 0.03)
    # the ceiling hides the upper half of every point's hemisphere (without it the wall would read 2x)
    assert np.all(np.abs(e / half - 1) < 0.03)
