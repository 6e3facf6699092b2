"""The closed-wall test: a lit room beside a dark room, the wall (0.05) thinner than the probe spacing (0.5).

The dark room is closed, so its true light is 0 (its own probes read <= 0.05% of the sky's DC, the surface
cache's share; see conftest). Leaked light = mean interpolated irradiance at random points of the dark room over
the mean in the lit room.
"""

import numpy as np

from prtkit.volume import bake_volume

from .conftest import WALL

SKY = np.zeros((9, 3))
SKY[0] = np.sqrt(4 * np.pi)  # radiance 1 from the whole sky


def _points(rng, x0, x1, n=3000):
    return np.stack([rng.uniform(x0, x1, n), rng.uniform(0.1, 1.9, n), rng.uniform(-0.9, 0.9, n)], axis=1)


def test_chebyshev_visibility_keeps_leaks_under_one_percent(rooms_exitance):
    # probes at x = +-0.25, +-0.75, ...: the wall lies between two probe rows
    vol = bake_volume(None, exitance=rooms_exitance, bounds=((-1.9, 0.1, -0.9), (1.9, 1.9, 0.9)), spacing=0.5,
                      rays=512, progress=False)
    assert vol.samples.valid.all()
    rng = np.random.default_rng(0)
    lit, dark = _points(rng, -1.9, -WALL / 2 - 0.005), _points(rng, WALL / 2 + 0.005, 1.9)
    up = np.tile([0.0, 1.0, 0.0], (len(lit), 1))
    e_lit = vol.irradiance_at(lit, up, SKY, visibility=True)[:, 0].mean()
    leak_plain = vol.irradiance_at(dark, up, SKY, visibility=False)[:, 0].mean() / e_lit
    leak_vis = vol.irradiance_at(dark, up, SKY, visibility=True)[:, 0].mean() / e_lit
    assert leak_plain > 0.015        # trilinear leaks (measured 2.5%): the test can fail
    assert leak_vis < 0.01, leak_vis  # measured 0.62%
    # the lit side keeps its light: interpolation with visibility changes it by < 5%
    e_plain = vol.irradiance_at(lit, up, SKY, visibility=False)[:, 0].mean()
    assert abs(e_lit / e_plain - 1) < 0.05


def test_probes_inside_the_wall_are_invalidated_and_dilated(rooms_exitance):
    # probes at x = 0 lie inside the wall
    vol = bake_volume(None, exitance=rooms_exitance, bounds=((-1.5, 0.25, -0.75), (1.5, 1.75, 0.75)),
                      spacing=0.5, rays=256, progress=False)
    s = vol.samples
    inside = np.abs(s.positions[:, 0]) < 1e-9
    assert inside.sum() == 4 * 4
    # (the floor and ceiling planes run on inside the wall: up to ~7% of the rays hit their front faces)
    assert np.all(s.backface[inside] > 0.9) and np.all(s.backface[~inside] == 0.0)
    assert np.array_equal(~s.valid, inside)
    # dilated: the mean of the valid neighbours (both rooms), no longer the black inside of the wall
    assert np.all(s.transfer[inside][:, :, 0, 0] > 0.1)
    # an invalid probe gets no weight: a point next to the wall on the lit side is interpolated from lit probes
    e = vol.irradiance_at([[-0.05, 1.0, 0.0]], [[0, 1, 0]], SKY)[0, 0]
    e_lit = vol.irradiance_at([[-0.5, 1.0, 0.0]], [[0, 1, 0]], SKY)[0, 0]
    assert abs(e / e_lit - 1) < 0.05
