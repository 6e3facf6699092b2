"""Probes become lighting through an automatic ringing window by default (issue #9): no negative radiance on a
real mesh at order 6 under a probe with strong sources, and --window none still gives the raw projection."""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.bake import bake
from prtkit.cli.main import main
from prtkit.io.prtfile import save_prt
from prtkit.render.lights import parse_light
from prtkit.render.relight import exit_radiance
from prtkit.scene import load_scene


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
