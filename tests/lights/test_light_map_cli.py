"""Joint CPCA of light maps and the command line: `prtkit lights bake|compress|info`, `prtkit render MAPS
--light-intensities`, and their bad input (one line, exit code 2)."""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.bake.local_lights import bake_light_maps
from prtkit.cli.main import main
from prtkit.compress.lightmaps import (cluster_constants, compress_light_maps, decompress_light_maps,
                                       light_map_radiance, load_prtlc, save_prtlc)
from prtkit.scene import Scene, object_from_arrays
from prtkit.scene.local_lights import lights_from_spec
from prtkit.scene.shapes import box_mesh

SCENE = """
name = "room"
[[objects]]
name = "room"
shape = "box"
size = [4.0, 2.0, 4.0]
divisions = 8
inward = true
translate = [0, 1, 0]
albedo = [0.7, 0.6, 0.5]
[[objects]]
name = "block"
shape = "box"
size = [0.6, 0.8, 0.6]
divisions = 4
translate = [0.2, 0.4, -0.3]
[[lights]]
name = "lamp"
kind = "point"
position = [0.5, 1.5, 0.2]
power = 5
[[lights]]
name = "panel"
kind = "quad"
corner = [-0.3, 1.95, -0.3]
edge1 = [0.6, 0, 0]
edge2 = [0, 0, 0.6]
radiance = [0.5, 0.7, 1.0]
"""


@pytest.fixture(scope="module")
def maps():
    lights = lights_from_spec([
        {"name": f"lamp{i}", "kind": "point", "position": [x, 1.5, z], "power": 3 + i}
        for i, (x, z) in enumerate([(-1.2, -1.2), (1.2, -1.2), (-1.2, 1.2), (1.2, 1.2), (0, 0)])], "test")
    v, f, _ = box_mesh((4.0, 2.0, 4.0), 10, inward=True)
    room = object_from_arrays("room", v + [0, 1, 0], f, albedo=[0.7, 0.6, 0.5])
    v, f, _ = box_mesh((0.6, 0.8, 0.6), 4)
    block = object_from_arrays("block", v + [0.2, 0.4, -0.3], f, albedo=0.8)
    return bake_light_maps(Scene([room, block], lights=lights), bounces=2, rays=64, progress=False)


def test_cpca_shader_is_the_weighted_sum_of_the_decompressed_maps(maps):
    """K (V + 1) cluster constants and V multiply-adds per sample give what rebuilding every map would."""
    c = compress_light_maps(maps, clusters=8, vectors=4)
    s = np.random.default_rng(1).random((maps.n_lights, 3))
    ref = np.einsum("nlc,lc->nc", decompress_light_maps(c), s)
    np.testing.assert_allclose(light_map_radiance(c, s), ref, rtol=1e-4, atol=1e-6)
    assert cluster_constants(c, s).shape == (8, 5, 3)
    # and it approximates the uncompressed maps, in fewer bytes than 5 separate maps
    m = c.metadata["compression"]
    exact = light_map_radiance(maps, s)
    err = np.sqrt(np.sum((light_map_radiance(c, s) - exact) ** 2) / np.sum(exact ** 2))
    assert m["rel_rms"] < 0.05 and err < 0.05, (m["rel_rms"], err)
    assert m["payload_bytes"] < 0.5 * m["separate_bytes"]
    full = compress_light_maps(maps, clusters=2, vectors=3 * maps.n_lights)   # every dimension kept: exact
    assert full.metadata["compression"]["rel_rms"] < 1e-5


def test_prtlc_round_trip(maps, tmp_path):
    c = compress_light_maps(maps, clusters=4, vectors=3)
    back = load_prtlc(save_prtlc(tmp_path / "m.prtlc", c))
    np.testing.assert_array_equal(back.weights, c.weights)
    assert back.names == maps.names


def _run(capsys, *args):
    rc = main([str(a) for a in args])
    out = capsys.readouterr()
    return rc, out.out, out.err


def test_cli_bake_compress_render(tmp_path, capsys):
    scene = tmp_path / "room.toml"
    scene.write_text(SCENE)
    prtl, prtlc = tmp_path / "room.prtl", tmp_path / "room.prtlc"
    rc, out, err = _run(capsys, "lights", "bake", scene, "-o", prtl, "--rays", 64, "--area-samples", 8,
                        "--bounces", 1, "-q")
    assert rc == 0 and "2 light map(s) (lamp, panel)" in out, err
    rc, out, err = _run(capsys, "lights", "compress", prtl, "-o", prtlc, "--clusters", 8, "--vectors", 3)
    assert rc == 0 and "separate maps" in out, err
    rc, out, _ = _run(capsys, "lights", "info", prtlc)
    assert rc == 0 and "panel" in out and "quad" in out
    for src in (prtl, prtlc):
        png = tmp_path / f"{src.suffix[1:]}.png"
        rc, out, err = _run(capsys, "render", src, "--light-intensities", "lamp=0.5 panel=2,1,0.5,0.2",
                            "--width", 48, "--height", 48, "--spp", 1, "-o", png)
        assert rc == 0 and png.stat().st_size > 0, err
    # turning a light off in the render leaves the other one's light
    from PIL import Image

    rc, _, err = _run(capsys, "render", prtl, "--light-intensities", "lamp=0", "--light-intensities", "panel=0",
                      "--width", 48, "--height", 48, "--spp", 1, "--exposure", 0, "-o", tmp_path / "off.png")
    assert rc == 0, err
    assert np.asarray(Image.open(tmp_path / "off.png"))[..., :3].max() == 0


@pytest.mark.parametrize("args, msg", [
    (["--light-intensities", "sun=2"], "no light named 'sun'"),
    (["--light-intensities", "lamp0=-1"], "must be >= 0"),
    (["--light-intensities", "lamp0"], "expected NAME=SCALE"),
    (["--light", "uffizi"], "light maps are lit by their own lights"),
])
def test_cli_render_bad_light_intensities(tmp_path, capsys, maps, args, msg):
    from prtkit.io.lightmapfile import save_prtl

    prtl = save_prtl(tmp_path / "m.prtl", maps)
    out = tmp_path / "x.png"
    rc, _, err = _run(capsys, "render", prtl, *args, "--width", 16, "--height", 16, "-o", out)
    assert rc == 2 and msg in err and len(err.strip().splitlines()) == 1, err
    assert not out.exists()


@pytest.mark.parametrize("edit, msg", [
    (("power = 5", "power = -5"), "negative power"),
    (('kind = "point"', 'kind = "torch"'), "unknown light kind 'torch'"),
])
def test_cli_bad_scene_lights(tmp_path, capsys, edit, msg):
    scene = tmp_path / "room.toml"
    scene.write_text(SCENE.replace(*edit))
    rc, _, err = _run(capsys, "lights", "bake", scene, "-o", tmp_path / "r.prtl", "-q")
    assert rc == 2 and msg in err and len(err.strip().splitlines()) == 1, err
    assert not (tmp_path / "r.prtl").exists()


def test_cli_light_outside_the_scene_warns(tmp_path, capsys):
    scene = tmp_path / "room.toml"
    scene.write_text(SCENE.replace("position = [0.5, 1.5, 0.2]", "position = [0.5, 30, 0.2]"))
    rc, _, err = _run(capsys, "lights", "bake", scene, "-o", tmp_path / "r.prtl", "--rays", 16,
                      "--area-samples", 4, "--bounces", 0, "-q")
    assert rc == 0 and "warning: light 'lamp' (point) lies outside the scene's bounds" in err
