"""`prtkit volume bake | query | export` and `prtkit info` on .vol; bad input ends in one line and exit 2."""

import json

import numpy as np
import pytest

from prtkit.cli.main import main
from prtkit.volume.store import load_volume

SCENE = """
name = "ball on a floor"
[[objects]]
name = "floor"
shape = "plane"
size = [2, 2]
divisions = 4
albedo = [0.7, 0.3, 0.2]
[[objects]]
name = "ball"
shape = "sphere"
radius = 0.3
subdivisions = 2
translate = [0, 0.3, 0]
"""


@pytest.fixture(scope="module")
def baked(tmp_path_factory):
    d = tmp_path_factory.mktemp("vol")
    scene = d / "scene.toml"
    scene.write_text(SCENE)
    out = d / "scene.vol"
    rc = main(["volume", "bake", str(scene), "-o", str(out), "--spacing", "0.5", "--bounds", "-1,0.05,-1,1,1.05,1",
               "--rays", "256", "--surface-rays", "64", "--gradients", "2", "--gradient-rays", "512", "-q"])
    assert rc == 0
    return scene, out


def test_bake_writes_a_volume_that_reads_back(baked):
    _, out = baked
    vol = load_volume(out)
    assert vol.layout.shape == (5, 3, 5) and vol.samples.gradients.shape[:2] == (75, 2)
    assert vol.samples.transfer.shape == (75, 3, 9, 9)
    assert vol.metadata["volume_settings"]["gradient_rays"] == 512
    # exactly two probes, (0, 0.05, 0) and (0, 0.55, 0), lie inside the ball (y from 0 to 0.6)
    p = vol.samples.positions
    inside = np.isclose(p[:, 0], 0) & np.isclose(p[:, 2], 0) & (p[:, 1] < 0.6)
    assert inside.sum() == 2 and np.array_equal(~vol.samples.valid, inside)
    assert np.all(vol.samples.backface[inside] == 1.0)


def test_info_query_export(baked, capsys, tmp_path):
    _, out = baked
    assert main(["info", str(out)]) == 0
    text = capsys.readouterr().out
    assert "grid 5 x 3 x 5" in text and "gradients     2" in text
    assert main(["volume", "query", str(out), "--at", "5,0.5,0", "--light", "sun:0,1,0:1,1,1"]) == 0
    cap = capsys.readouterr()
    assert "clamped" in cap.err and "irradiance" in cap.out
    j = tmp_path / "probes.json"
    assert main(["volume", "export", str(out), "--light", "sun:0,1,0:1,1,1", "--json", str(j)]) == 0
    doc = json.loads(j.read_text())
    assert doc["layout"]["shape"] == [5, 3, 5] and len(doc["probes"]) == 75
    assert np.asarray(doc["probes"][0]["irradianceCoefficients"]).shape == (9, 3)


@pytest.mark.parametrize("args, message", [
    (["--bounds", "50,50,50,60,60,60"], "do not intersect the scene"),
    (["--spacing", "0.0001"], "fit in memory"),
    (["--spacing", "-1"], "spacing must be > 0"),
    (["--bounds", "1,2,3"], "expected 6 comma-separated numbers"),
    (["--order-in", "9"], "order_in must be"),
    (["--gradients", "1", "--gradient-rays", "8"], "gradient_rays must be"),
])
def test_bad_input_is_one_line_and_exit_2(baked, tmp_path, capsys, args, message):
    scene, _ = baked
    out = tmp_path / "bad.vol"
    rc = main(["volume", "bake", str(scene), "-o", str(out), "-q", "--rays", "16", "--surface-rays", "16"] + args)
    err = capsys.readouterr().err
    assert rc == 2 and message in err and err.count("\n") == 1, err
    assert not out.exists()


def test_bad_volume_file(tmp_path, capsys):
    bad = tmp_path / "x.vol"
    bad.write_text("not a volume")
    assert main(["info", str(bad)]) == 2
    assert "not a readable .vol file" in capsys.readouterr().err


def test_render_moving_object(baked, tmp_path, capsys):
    from PIL import Image

    scene, vol = baked
    ball = tmp_path / "ball.toml"
    ball.write_text('[[objects]]\nname = "b"\nshape = "sphere"\nradius = 1.0\nsubdivisions = 2\n')
    assert main(["bake", str(scene), "-o", str(tmp_path / "s.prt"), "--order", "3", "--rays", "32", "--mode",
                 "shadowed", "-q"]) == 0
    assert main(["bake", str(ball), "-o", str(tmp_path / "b.prt"), "--order", "3", "--rays", "32", "--mode",
                 "unshadowed", "-q"]) == 0
    out = tmp_path / "frames.png"
    assert main(["volume", "render", str(tmp_path / "s.prt"), str(vol), "--object", str(tmp_path / "b.prt"),
                 "--path", "-0.7,0.3,0.5:0.7,0.3,0.5", "--frames", "2", "--scale", "0.15", "--light",
                 "sun:0,1,0:2,2,2+sky:0.3,0.3,0.3", "--eye", "0,1.5,2.5", "--size", "64x48", "--spp", "1",
                 "-o", str(out)]) == 0
    img = np.asarray(Image.open(out))
    assert img.shape[:2] == (48, 128) and img[..., :3].max() > 50
    assert main(["volume", "render", str(tmp_path / "s.prt"), str(vol), "--object", str(tmp_path / "b.prt"),
                 "--path", "0,0.3,0", "--light", "sun:0,1,0:1,1,1", "--eye", "0,1,2", "-o",
                 str(tmp_path / "x.jpg")]) == 2
    # the same through `prtkit render` with an object path; the frames match the volume command's
    out2 = tmp_path / "frames2.png"
    assert main(["render", str(tmp_path / "s.prt"), "--object", str(tmp_path / "b.prt"), "--volume", str(vol),
                 "--object-path", "-0.7,0.3,0.5:0.7,0.3,0.5", "--frames", "2", "--object-scale", "0.15",
                 "--light", "sun:0,1,0:2,2,2+sky:0.3,0.3,0.3", "--look-at", "0,1.5,2.5,0,0.3,0.5", "--fov", "50",
                 "--width", "64", "--height", "48", "--spp", "1", "-o", str(out2)]) == 0
    img2 = np.asarray(Image.open(out2))
    assert img2.shape == img.shape and np.abs(img2.astype(int) - img.astype(int)).mean() < 2
    assert main(["render", str(tmp_path / "s.prt"), "--object", str(tmp_path / "b.prt"), "--light",
                 "sun:0,1,0:1,1,1", "-o", str(tmp_path / "y.png")]) == 2
