"""Tone mapping against its formulas; camera placement and projection; image writers."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from prtkit.errors import PrtkitError
from prtkit.render.camera import frame_bounds, look_at, orbit
from prtkit.render.output import labelled_row, save_render
from prtkit.render.tonemap import aces_fitted, auto_exposure, srgb_decode, srgb_encode, to_uint8, tonemap


def test_srgb_curve_values():
    # IEC 61966-2-1: linear segment below 0.0031308, 1.055 x^(1/2.4) - 0.055 above; continuous at the knee.
    x = np.array([0.0, 0.001, 0.0031308, 0.18, 0.5, 1.0, 3.0])
    expect = [0.0, 0.01292, 0.04045, 1.055 * 0.18 ** (1 / 2.4) - 0.055, 0.735357, 1.0, 1.0]
    np.testing.assert_allclose(srgb_encode(x), expect, atol=2e-5)
    np.testing.assert_allclose(srgb_decode(srgb_encode(np.linspace(0, 1, 101))), np.linspace(0, 1, 101), atol=1e-5)


def test_aces_fitted_values():
    x = np.array([0.0, 0.18, 1.0, 10.0, 1e6])
    f = lambda v: v * (2.51 * v + 0.03) / (v * (2.43 * v + 0.59) + 0.14)
    np.testing.assert_allclose(aces_fitted(x), [0.0, f(0.18), 2.54 / 3.16, 1.0, 1.0], rtol=1e-5)
    assert np.all(np.diff(aces_fitted(np.linspace(0, 20, 200))) >= 0)   # monotone


def test_exposure_is_a_power_of_two_and_8bit_rounds():
    rgb = np.random.default_rng(0).random((4, 5, 3)) * 0.4
    np.testing.assert_allclose(tonemap(rgb, exposure=1.0), tonemap(2 * rgb, exposure=0.0), atol=1e-6)
    np.testing.assert_allclose(tonemap(rgb, 0.0, "filmic"), srgb_encode(aces_fitted(rgb)), atol=1e-6)
    assert to_uint8([0.0, 0.5, 1.0, 2.0]).tolist() == [0, 128, 255, 255]
    with pytest.raises(PrtkitError, match="tone map"):
        tonemap(rgb, 0.0, "reinhard")


def test_auto_exposure_maps_the_percentile_to_the_target():
    rgb = np.ones((10, 10, 3)) * 0.1
    assert np.isclose(auto_exposure(rgb, target=0.8), np.log2(8.0))
    assert auto_exposure(np.zeros((3, 3, 3))) == 0.0


def test_camera_rays_project_back_to_their_pixels():
    cam = look_at((1.0, 2.0, 5.0), (0.0, 0.5, 0.0), fov=50, width=40, height=30)
    o, d = cam.rays()
    px = cam.project(o.astype(float) + 3.0 * d)
    rows, cols = np.divmod(np.arange(40 * 30), 40)
    np.testing.assert_allclose(px, np.stack([cols + 0.5, rows + 0.5], axis=1), atol=1e-3)
    u, v, w = cam.basis()
    assert v[1] > 0 and np.isclose(np.dot(u, w), 0)                      # up stays up
    # Top-left pixel ray goes up and left of the view axis.
    assert np.dot(d[0], v) > 0 and np.dot(d[0], u) < 0


def test_orbit_positions_and_auto_framing():
    cam = orbit(90, 0, distance=3.0, target=(0, 0, 0))
    np.testing.assert_allclose(cam.eye, [3, 0, 0], atol=1e-12)             # azimuth 90: on +X
    cam = orbit(0, 90, distance=2.0, target=(1, 1, 1))
    np.testing.assert_allclose(cam.eye, [1, 3, 1], atol=1e-12)             # straight above: still valid
    bounds = np.array([[-1.0, 0.0, -2.0], [3.0, 1.0, 0.5]])
    cam = orbit(37, 25, bounds=bounds, width=200, height=100)
    corners = np.array([[x, y, z] for x in bounds[:, 0] for y in bounds[:, 1] for z in bounds[:, 2]])
    px = cam.project(corners)
    assert np.all((px[:, 0] > 0) & (px[:, 0] < 200) & (px[:, 1] > 0) & (px[:, 1] < 100))
    c, dist = frame_bounds(bounds, 35.0, 200, 100)
    np.testing.assert_allclose(c, bounds.mean(axis=0))


@pytest.mark.parametrize("kwargs, match", [
    ({"azimuth": 0, "elevation": 100, "distance": 1.0, "target": (0, 0, 0)}, "elevation"),
    ({"azimuth": 0, "elevation": 0, "distance": -1.0, "target": (0, 0, 0)}, "distance"),
    ({"azimuth": 0, "elevation": 0, "distance": 1.0, "target": (0, 0, 0), "fov": 0}, "field of view"),
    ({"azimuth": 0, "elevation": 0, "distance": 1.0, "target": (0, 0, 0), "width": 0}, "image size"),
])
def test_bad_camera_is_a_prtkit_error(kwargs, match):
    with pytest.raises(PrtkitError, match=match):
        orbit(**kwargs)


def test_look_at_rejects_coincident_eye_and_target():
    with pytest.raises(PrtkitError, match="coincide"):
        look_at((1, 2, 3), (1, 2, 3))


def test_png_and_exr_outputs(tmp_path):
    rgb = np.zeros((6, 8, 3), np.float32)
    rgb[..., 0] = 0.5
    rgb[2, 3] = [4.0, 2.0, 1.0]
    save_render(tmp_path / "a.png", rgb)
    png = np.asarray(Image.open(tmp_path / "a.png"))
    assert png.shape == (6, 8, 3) and png[0, 0].tolist() == [188, 0, 0]   # sRGB(0.5) = 0.7354 -> 188
    save_render(tmp_path / "a.exr", rgb, alpha=np.ones((6, 8)), exposure=1.0)
    import OpenEXR

    with OpenEXR.File(str(tmp_path / "a.exr"), separate_channels=True) as f:
        ch = f.channels()
        back = np.stack([ch[c].pixels for c in "RGB"], axis=-1)
        assert np.all(ch["A"].pixels == 1.0)
    np.testing.assert_allclose(back, 2.0 * rgb)                            # linear, exposure applied
    with pytest.raises(PrtkitError, match=r"\.png or \.exr"):
        save_render(tmp_path / "a.jpg", rgb)
    assert not (tmp_path / "a.jpg").exists()


def test_labelled_row_size():
    ims = [np.zeros((40, 30, 3), np.uint8), np.full((40, 50, 3), 255, np.uint8)]
    out = labelled_row(ims, ["one", "two"])
    assert out.shape[1] == 80 and out.shape[0] > 40
    assert out[:40, 30:].min() == 255                                      # second picture pasted at x = 30
