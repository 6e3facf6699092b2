"""Light specifications and the turntable writer."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from prtkit.errors import PrtkitError
from prtkit.lighting import bundled_probe, directional_light, project_probe
from prtkit.render.lights import parse_light
from prtkit.render.renderer import View
from prtkit.render.camera import orbit
from prtkit.render.turntable import save_animation, turntable_frames
from prtkit.sh import eval_sh


def test_terms_add_up_and_match_their_sources(data_dir):
    sun = parse_light("sun:0,2,0:1,2,3", 4)
    np.testing.assert_allclose(sun.coeffs, directional_light([0, 1, 0], [1, 2, 3], 4))
    assert sun.environment is None
    sky = parse_light("sky:0.5,0.5,0.5", 2)
    # Constant radiance 0.5 reconstructs to 0.5 in every direction.
    np.testing.assert_allclose(eval_sh(np.eye(3), 2) @ sky.coeffs, 0.5, atol=1e-12)
    both = parse_light("sun:0,2,0:1,2,3+sky:0.5,0.5,0.5", 4)
    np.testing.assert_allclose(both.coeffs, sun.coeffs + parse_light("sky:0.5,0.5,0.5", 4).coeffs)
    probe = parse_light("uffizi", 3, window="none")
    np.testing.assert_allclose(probe.coeffs, project_probe(bundled_probe("uffizi"), 3))
    # by default a probe is windowed against ringing (issue #9): the gentlest Hanning window that is non-negative
    np.testing.assert_allclose(parse_light("uffizi", 3).coeffs,
                               project_probe(bundled_probe("uffizi"), 3, window="auto"))
    # The background of a probe light is the probe at full resolution (not its SH): it shows the zenith.
    path = data_dir / "probes" / "uffizi_latlong_256x128.hdr"
    same = parse_light(str(path), 3)
    np.testing.assert_allclose(same.environment([[0, 1, 0]]), probe.environment([[0, 1, 0]]))


@pytest.mark.parametrize("spec, match", [
    ("", "no light"), ("sun:1,2", "3 comma-separated"), ("sun:1,2,3:1,1", "3 comma-separated"),
    ("sun:1,2,3:1,1,1:5", "sun:dx,dy,dz"), ("sky:a,b,c", "numbers"), ("nowhere.hdr", "no such file"),
])
def test_bad_specs(spec, match):
    with pytest.raises(PrtkitError, match=match):
        parse_light(spec, 3)


def test_turntable_frames_turn_the_light_and_write_gif_and_webp(closed_form, tmp_path):
    prt = closed_form.sphere_prt(order=3, subdivisions=2)
    light = directional_light([1, 0, 0], [1, 1, 1], 3)
    view = View(prt, orbit(0, 0, distance=4, target=(0, 0, 0), width=32, height=32), spp=1)
    frames = turntable_frames(prt, view, light, 4, exposure=0.0)
    assert len(frames) == 4 and frames[0].dtype == np.uint8
    # Yaw 90 takes +X to -Z (the back), yaw 180 to -X: frame 2 is frame 0 mirrored left-right.
    np.testing.assert_allclose(frames[2].astype(int), frames[0][:, ::-1].astype(int), atol=3)
    assert frames[1].astype(int).sum() < frames[0].astype(int).sum()          # lit from behind: darker
    for suffix in (".gif", ".webp"):
        path = save_animation(tmp_path / f"t{suffix}", frames, fps=10)
        im = Image.open(path)
        assert im.n_frames == 4 and im.size == (32, 32)
    with pytest.raises(PrtkitError, match=".gif or .webp"):
        save_animation(tmp_path / "t.mp4", frames)


def test_turntable_frame_zero_is_the_still_render_background_included(closed_form):
    """Frame k turns light and background by yaw(360 k / N) after `rotation`: frame 0 is the still picture."""
    from prtkit.lighting.envmap import equirect_directions
    from prtkit.lighting.probe import Probe
    from prtkit.render.background import probe_environment, rotated
    from prtkit.render.relight import exit_radiance, rotation_matrix
    from prtkit.render.tonemap import to_uint8, tonemap

    dirs = equirect_directions(64, 32)
    probe = Probe("equirect", (1.0 + 0.9 * dirs[..., :1] * np.array([1.0, 0.2, 0.1])).astype(np.float32))
    env = probe_environment(probe)
    prt = closed_form.sphere_prt(order=3, subdivisions=2, radius=0.3)
    light = project_probe(probe, 3)
    view = View(prt, orbit(0, 0, distance=3, target=(0, 0, 0), fov=60, width=40, height=30), spp=1)
    R = rotation_matrix((50.0, 20.0, 0.0))
    frames = turntable_frames(prt, view, light, 4, environment=env, rotation=R, exposure=-1.0)
    still = to_uint8(tonemap(view.shade(exit_radiance(prt, light, rotation=R), rotated(env, R)), -1.0))
    np.testing.assert_array_equal(frames[0], still)
    R1 = rotation_matrix((90.0, 0.0, 0.0)) @ R
    one = to_uint8(tonemap(view.shade(exit_radiance(prt, light, rotation=R1), rotated(env, R1)), -1.0))
    np.testing.assert_array_equal(frames[1], one)
