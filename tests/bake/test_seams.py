"""Seam discontinuity and the least-squares seam stitch on light-map (xatlas) texel bakes."""

import numpy as np
import pytest

from prtkit.bake import bake
from prtkit.bake.seams import seam_discontinuity, seam_operator
from prtkit.scene import Scene, load_scene, object_from_arrays
from prtkit.scene.shapes import sphere_mesh


def test_smooth_field_shows_no_seam():
    """Unshadowed transfer is a smooth function of the normal, so lookups on both sides of a correctly paired
    seam agree to the interpolation error; a wrong pairing (mismatched ends, other edges) would not."""
    v, f, _ = sphere_mesh(1.0, 3)
    prt = bake(Scene([object_from_arrays("ball", v, f, albedo=0.5)]), order=2, rays=8, mode="unshadowed",
               texel_density=24, progress=False)
    D, _ = seam_operator(prt)
    assert D is not None and D.shape[0] > 100          # the sphere is cut into charts with smooth seams
    assert seam_discontinuity(prt) < 0.03
    assert prt.metadata["seams"]["stitched"] is False


def test_stitch_removes_noise_seams_on_the_living_room(data_dir):
    """A small real-scene texel bake (Godot living room, 4 texels/m): lookups on the two sides of its smooth
    seams disagree (Monte Carlo noise of different texels, and footprints at sub-texel seam edges that reach
    another chart's texels); the stitch brings that down more than tenfold, changes only texels the seams read,
    and leaves the bounce parts summing to the transfer."""
    scene = load_scene(data_dir / "scenes" / "godot_living_room.glb")
    kw = dict(order=2, rays=32, bounces=1, texel_density=4, progress=False)
    plain = bake(scene, **kw)
    st = bake(scene, stitch_seams=True, **kw)
    seams = st.metadata["seams"]
    assert seams["discontinuity"] == pytest.approx(plain.metadata["seams"]["discontinuity"])
    assert seams["discontinuity"] > 0.05
    assert seams["discontinuity_after"] < seams["discontinuity"] / 10
    assert seam_discontinuity(st) == pytest.approx(seams["discontinuity_after"], rel=1e-3)
    changed = np.flatnonzero(np.abs(st.transfer - plain.transfer).reshape(st.n_samples, -1).max(axis=1) > 0)
    assert 0 < len(changed) <= seams["changed_texels"] < 0.2 * st.n_samples
    np.testing.assert_allclose(st.bounces.sum(axis=0), st.transfer, atol=1e-5)
