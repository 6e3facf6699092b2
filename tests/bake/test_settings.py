"""BakeSettings: one validated object for what a bake computes; keyword calls build the same object."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from prtkit.bake import BakeSettings, bake_points
from prtkit.errors import PrtkitError
from prtkit.scene import Scene, object_from_arrays
from prtkit.scene.shapes import sphere_mesh


def _scene():
    return Scene([object_from_arrays("ball", *sphere_mesh(1.0, 2)[:2], role="blocker")])


def test_keywords_and_settings_object_give_the_same_bake():
    kw = dict(order=2, rays=64, mode="shadowed", seed=5)
    pts, nrm = [[0.0, 1.5, 0.0], [1.4, 0.3, 0.0]], [[1.0, 0.2, 0.0], [0.0, 1.0, 0.0]]
    a = bake_points(_scene(), pts, nrm, progress=False, **kw)
    b = bake_points(_scene(), pts, nrm, settings=BakeSettings(**kw), progress=False)
    c = bake_points(_scene(), pts, nrm, settings=BakeSettings(order=2, rays=64, mode="shadowed"), seed=5,
                    progress=False)
    np.testing.assert_array_equal(a.transfer, b.transfer)
    np.testing.assert_array_equal(a.transfer, c.transfer)
    assert a.metadata["settings"] == BakeSettings(**kw).metadata()


@pytest.mark.parametrize("kwargs, match", [
    (dict(order=0), "order"), (dict(rays=2.5), "rays"), (dict(mode="glossy"), "mode"),
    (dict(bounce_rays=2048), "bounce_rays"), (dict(bounce_order=9), "bounce_order"),
    (dict(tmin=1.0, tmax=0.5), "tmax"), (dict(tolerance=0.1, mode="shadowed"), "tolerance"),
    (dict(texels=(0, 4)), "texels"), (dict(cache_spacing=-1.0), "cache_spacing"),
    (dict(shading_normals="phong"), "shading_normals"), (dict(albedo_apart="yes"), "albedo_apart"),
])
def test_settings_are_validated_in_one_place(kwargs, match):
    with pytest.raises(PrtkitError, match=match):
        BakeSettings(**kwargs)


def test_settings_are_frozen_and_unknown_names_are_refused():
    s = BakeSettings()
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.order = 3
    with pytest.raises(PrtkitError, match="unknown bake setting"):
        bake_points(_scene(), [[0, 2, 0]], [[0, 1, 0]], ordr=3, progress=False)
    with pytest.raises(PrtkitError, match="settings must be a BakeSettings"):
        bake_points(_scene(), [[0, 2, 0]], [[0, 1, 0]], (1, 1, 1), 3, progress=False)
