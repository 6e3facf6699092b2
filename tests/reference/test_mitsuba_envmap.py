"""Mitsuba's envmap orientation against prtkit's convention, checked on its own before any bake comparison."""

from __future__ import annotations

import numpy as np

from prtkit.sh import eval_sh, project_function


def test_mitsuba_envmap_shows_the_sh_light_in_prtkit_directions(mitsuba_ref, tmp_path):
    """Rays that escape see L(d) = sum c_i Y_i(d) in the direction d prtkit means (+Y up, as is)."""
    mi = mitsuba_ref.mi
    # A lopsided light: differs under any flip or swap of axes.
    f = lambda d: np.stack([1 + 0.8 * d[:, 0] + 0.3 * d[:, 1] * d[:, 2],
                            1 + 0.6 * d[:, 1] - 0.2 * d[:, 0] * d[:, 0],
                            1 - 0.7 * d[:, 2] + 0.1 * d[:, 0]], axis=1)
    coeffs = project_function(f, 3)
    scene = mitsuba_ref.load_scene([], coeffs, max_depth=1, tmp_path=tmp_path)
    integrator = scene.integrator()
    sampler = mi.load_dict({"type": "independent"})
    rng = np.random.default_rng(7)
    d = rng.normal(size=(300, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    seen = np.array([list(integrator.sample(scene, sampler, mi.Ray3f(mi.Point3f(0, 0, 0), mi.Vector3f(*x)))[0])
                     for x in d])
    expected = f(d)
    np.testing.assert_allclose(eval_sh(d, 3) @ coeffs, expected, atol=1e-10)   # the SH light is f itself
    assert np.abs(seen - expected).max() < 2e-3 * np.abs(expected).max()
    # The check can fail: the same light under a z flip or an x/z swap is far off.
    for wrong in (d * [1, 1, -1], d[:, [2, 1, 0]]):
        assert np.abs(seen - f(wrong)).max() > 0.2
