"""Probes become lighting through an automatic ringing window by default (issue #9): no negative radiance on a
real mesh at order 6 under a probe with strong sources, and --window none still gives the raw projection.

With the bake known, 'auto' keeps the relit samples' exit radiance non-negative (the exit-radiance criterion,
prtkit.sh.windowing.exit_window), a far gentler window than keeping the light itself non-negative."""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.bake import BakeSettings, bake, bake_points
from prtkit.cli.main import main
from prtkit.io.prtfile import save_prt
from prtkit.lighting import bundled_probe
from prtkit.lighting.relighting import relighting_coeffs
from prtkit.render.lights import parse_light
from prtkit.render.relight import exit_radiance, rotation_matrix
from prtkit.render.window_transfer import window_transfer
from prtkit.scene import demo_scene, load_scene
from prtkit.sh import apply_window, hanning_window


@pytest.fixture(scope="module")
def bunny():
    """The demo's scene (the bundled bunny on a ground plane), interreflected as the demo bakes it, at 2000
    random bunny vertices and the ground's 289 (a demo-like bake in a few seconds)."""
    scene = demo_scene(ground_divisions=16)
    rng = np.random.default_rng(0)
    pts, nrm = [], []
    for o in scene.objects:
        idx = rng.choice(o.n_vertices, min(o.n_vertices, 2000), replace=False)
        pts.append(o.vertices[idx])
        nrm.append(o.normals[idx])
    return bake_points(scene, np.concatenate(pts), np.concatenate(nrm), progress=False,
                       settings=BakeSettings(order=6, rays=256, mode="interreflected", bounces=1, seed=0))


def _band_ratios(w, raw):
    n = int(np.sqrt(len(raw)))
    return [float(np.linalg.norm(w[l * l:(l + 1) ** 2]) / np.linalg.norm(raw[l * l:(l + 1) ** 2]))
            for l in range(n)]


def _negative_samples(rad):
    """Samples with a channel below -1e-6 x the brightest (the criterion's tolerance), with room for the float32
    rounding of the relighting (the window is chosen in float64, exactly at the tolerance)."""
    return int((rad < -2e-6 * rad.max()).any(axis=1).sum())


def test_exit_criterion_keeps_the_bands_of_uffizi_on_the_demo_bunny(bunny):
    raw = relighting_coeffs(bundled_probe("uffizi"), 6, "none")
    old = relighting_coeffs(bundled_probe("uffizi"), 6)                  # no transfer: the light non-negative
    new = relighting_coeffs(bundled_probe("uffizi"), 6, transfer=window_transfer(bunny))
    assert _band_ratios(old, raw)[2] < 0.01                              # the finding of the task: ambient only
    ratios = _band_ratios(new, raw)
    assert ratios[2] > 0.5 and ratios[3] > 0.3, ratios
    assert _negative_samples(exit_radiance(bunny, new)) == 0
    # the gentlest such window: 5% gentler and some sample goes negative
    width = np.pi / np.arccos(2 * ratios[1] - 1)                          # h_1 = (1 + cos(pi / W)) / 2
    gentler = apply_window(raw, hanning_window(6, 1.05 * width))
    assert _negative_samples(exit_radiance(bunny, gentler)) > 0


def test_exit_criterion_removes_the_negative_samples_of_grace(bunny, dragon):
    for prt in (bunny, dragon):
        raw = parse_light("grace", 6, window="none").coeffs
        assert _negative_samples(exit_radiance(prt, raw)) > 0
        new = parse_light("grace", 6, transfer=window_transfer(prt)).coeffs
        assert _negative_samples(exit_radiance(prt, new)) == 0
        assert _band_ratios(new, raw)[2] > _band_ratios(parse_light("grace", 6).coeffs, raw)[2] + 0.1


def test_window_holds_under_the_light_rotations_and_for_the_compressed_form(dragon):
    from prtkit.compress import compress

    turns = [rotation_matrix((40.0 + 90.0 * k, -25.0, 10.0)) for k in range(4)]
    rows = window_transfer(dragon)
    w0 = relighting_coeffs(bundled_probe("grace"), 6, transfer=rows)
    w = relighting_coeffs(bundled_probe("grace"), 6, transfer=rows, rotations=turns)
    # unturned, the window holds only for the light as it is; chosen for the turns, it holds at each of them
    assert sum(_negative_samples(exit_radiance(dragon, w0, rotation=R)) for R in turns) > 0
    assert all(_negative_samples(exit_radiance(dragon, w, rotation=R)) == 0 for R in turns)
    # a random subset of the rows; the CPCA reconstruction of a .prtc is what its relighting shows
    assert window_transfer(dragon, max_rows=1000).shape == (1000, 1, 36)
    prtc = compress(dragon, clusters=8, vectors=4, show_progress=False)
    light = relighting_coeffs(bundled_probe("grace"), 6, "none")
    np.testing.assert_allclose(window_transfer(prtc)[:, 0] @ light, exit_radiance(prtc, light), rtol=1e-3,
                               atol=1e-4)
    wc = relighting_coeffs(bundled_probe("grace"), 6, transfer=window_transfer(prtc))
    assert _negative_samples(exit_radiance(prtc, wc)) == 0
    assert window_transfer(object()) is None


@pytest.fixture(scope="module")
def dragon(data_dir):
    return bake(load_scene(data_dir / "meshes" / "dragon_vrip_res3.ply"), order=6, rays=64, mode="shadowed",
                progress=False)


def test_grace_at_order_6_rings_without_a_window_and_not_by_default(dragon):
    raw = exit_radiance(dragon, parse_light("grace", 6, window="none").coeffs)
    default = exit_radiance(dragon, parse_light("grace", 6).coeffs)
    assert (raw < 0).any(axis=1).sum() > 20            # the stains of the issue: vertices with negative channels
    assert default.min() >= -1e-6 * default.max()
    # the window keeps band 0 (the light's mean radiance) as it is
    np.testing.assert_allclose(parse_light("grace", 6).coeffs[0], parse_light("grace", 6, window="none").coeffs[0])


def test_render_cli_takes_window_and_checks_it(dragon, tmp_path, capsys):
    prt = tmp_path / "dragon.prt"
    save_prt(prt, dragon)
    for w in ("none", "auto", "hanning:5"):
        assert main(["render", str(prt), "--light", "grace", "--window", w, "--width", "32", "--height", "32",
                     "--spp", "1", "-o", str(tmp_path / f"{w.replace(':', '_')}.png")]) == 0
    assert main(["render", str(prt), "--light", "grace", "--window", "hann", "-o", str(tmp_path / "x.png")]) == 2
    assert "--window" in capsys.readouterr().err
