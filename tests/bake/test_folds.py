"""Folds of scanned meshes (issue #9): vertices enclosed by the surface are counted in the repairs and, by
default, take the transfer of their nearest visible neighbours."""

from __future__ import annotations

import numpy as np

from prtkit.bake import bake
from prtkit.scene import Scene, object_from_arrays
from prtkit.scene.shapes import plane_mesh


def _floor_with_a_flap():
    """A floor with a small closed pocket: vertex 0 sits under a tent of 4 triangles facing away from it, so all
    its rays hit back faces (what a fold of a decimated scan does)."""
    pv, pf, _ = plane_mesh((2.0, 2.0), 8)
    centre = int(np.argmin(np.linalg.norm(pv, axis=1)))
    h, r = 0.05, 0.2
    tent_v = np.array([[-r, -0.001, -r], [r, -0.001, -r], [r, -0.001, r], [-r, -0.001, r], [0, h, 0]])
    tent_f = np.array([[1, 0, 4], [2, 1, 4], [3, 2, 4], [0, 3, 4]])  # faces out and up, away from the vertex
    v = np.concatenate([pv, tent_v])
    f = np.concatenate([pf, tent_f + len(pv)])
    return Scene([object_from_arrays("floor", v, f, albedo=0.7, orient="keep")]), centre


def test_enclosed_vertex_is_reported_and_filled():
    scene, centre = _floor_with_a_flap()
    raw = bake(scene, order=2, rays=128, mode="shadowed", fix_folds=False, progress=False)
    fixed = bake(scene, order=2, rays=128, mode="shadowed", progress=False)
    assert raw.transfer[centre, 0, 0] == 0.0                   # black: every ray hits the inside of the tent
    assert raw.metadata["enclosed_vertices"] >= 1 and fixed.metadata["enclosed_vertices"] >= 1
    assert any("enclosed by the surface" in r for r in fixed.metadata["repairs"]["floor"])
    # filled from its visible neighbours (themselves partly shadowed by the tent): between them and the open floor
    assert 0.3 * raw.transfer[:, 0, 0].max() < fixed.transfer[centre, 0, 0] <= raw.transfer[:, 0, 0].max()
    # the floor's other vertices keep their transfer (the tent's own vertices, under the floor, may be filled too)
    others = np.arange(raw.n_samples) < 81
    others[centre] = False
    np.testing.assert_array_equal(fixed.transfer[others], raw.transfer[others])
