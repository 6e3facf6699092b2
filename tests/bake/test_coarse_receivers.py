"""Coarse receivers in vertex bakes (issue #9): the bake says when a receiver's vertices are too far apart for
the shadows on it, and max_edge subdivides receivers (keeping their attributes) so that the shadow appears."""

from __future__ import annotations

import dataclasses

import numpy as np

from prtkit.bake import bake
from prtkit.scene import Scene, object_from_arrays
from prtkit.scene.shapes import plane_mesh, sphere_mesh
from prtkit.scene.subdivide import subdivide_to_edge


def _ball_on_floor():
    sv, sf = sphere_mesh(0.5, 2)[:2]
    ball = object_from_arrays("ball", sv + (0, 0.52, 0), sf, role="blocker")
    pv, pf, puv = plane_mesh((4.0, 4.0), 1)
    floor = object_from_arrays("floor", pv, pf, uvs=puv, albedo=(0.6, 0.5, 0.4), orient="keep")
    return Scene([floor, ball])


def test_two_triangle_floor_is_reported_and_max_edge_makes_its_shadow():
    coarse = bake(_ball_on_floor(), order=2, rays=128, mode="shadowed", progress=False)
    assert any("'floor'" in n and "max_edge" in n for n in coarse.metadata["notes"]), coarse.metadata["notes"]
    # 4 corner samples, all in the open: no shadow at all
    assert coarse.n_samples == 4 and coarse.transfer[:, 0, 0].min() > 0.9 * coarse.transfer[:, 0, 0].max()
    fine = bake(_ball_on_floor(), order=2, rays=128, mode="shadowed", max_edge=0.25, progress=False)
    assert fine.n_samples > 200 and not any("'floor'" in n for n in fine.metadata["notes"])
    # the vertex under the ball is in its shadow (a sphere of radius 0.5 just above: at most ~half the sky)
    under = np.argmin(np.linalg.norm(fine.positions - [0, 0, 0], axis=1))
    assert fine.transfer[under, 0, 0] < 0.5 * fine.transfer[:, 0, 0].max()
    assert any("--max-edge" in r for r in fine.metadata["repairs"]["floor"])


def test_subdivision_keeps_attributes():
    pv, pf, puv = plane_mesh((2.0, 2.0), 1)
    albedo = np.array([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0], [1.0, 1.0, 1.0]])
    floor = dataclasses.replace(object_from_arrays("floor", pv, pf, uvs=puv, orient="keep"), albedo=albedo)
    fine = subdivide_to_edge(floor, 0.3)
    e = np.linalg.norm(fine.vertices[fine.faces] - fine.vertices[np.roll(fine.faces, 1, axis=1)], axis=2)
    assert e.max() <= 0.3 + 1e-12
    # UVs follow positions (u = x / 2 + 0.5, v = 0.5 - z / 2 on this plane), albedo is bilinear-ish inside
    np.testing.assert_allclose(fine.uvs[:, 0], fine.vertices[:, 0] / 2 + 0.5, atol=1e-12)
    np.testing.assert_allclose(fine.uvs[:, 1], 0.5 - fine.vertices[:, 2] / 2, atol=1e-12)
    assert fine.albedo.min() >= 0 and fine.albedo.max() <= 1 and np.allclose(fine.normals, [0, 1, 0])
