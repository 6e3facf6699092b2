"""`prtkit volume fit`, `prtkit info`, `volume query`, `volume export` and `render --volume` on .prv; bad input
ends in one line and exit 2."""

import json

import numpy as np
import pytest

from prtkit.cli.main import main
from prtkit.volume.prv.store import load_prv
from prtkit.volume.store import load_volume

from .test_cli import SCENE  # the ball on a floor


@pytest.fixture(scope="module")
def vol(tmp_path_factory):
    d = tmp_path_factory.mktemp("prv")
    scene = d / "scene.toml"
    scene.write_text(SCENE)
    out = d / "scene.vol"
    assert main(["volume", "bake", str(scene), "-o", str(out), "--spacing", "0.25", "--bounds",
                 "-1,0.05,-1,1,1.05,1", "--rays", "128", "--surface-rays", "64", "-q"]) == 0
    return d, out


def test_fit_prints_the_error_and_writes_a_prv(vol, capsys):
    d, out = vol
    prv_path = d / "scene.prv"
    assert main(["volume", "fit", str(out), "-o", str(prv_path), "--levels", "2", "--coarse", "2",
                 "--holdout", "0.1"]) == 0
    text = capsys.readouterr().out
    assert "fit error" in text and "held-out error" in text and "wrote" in text
    prv = load_prv(prv_path)
    assert len(prv.levels) == 2 and prv.order_in == 3
    # the PRV agrees with the probes it was fitted to (relative RMS of the transfer)
    v = load_volume(out)
    keep = v.samples.valid
    T = v.samples.transfer[keep]
    err = np.linalg.norm(prv.transfer_at(v.samples.positions[keep]) - T) / np.linalg.norm(T)
    assert err < 0.1
    assert main(["info", str(prv_path)]) == 0
    info = capsys.readouterr().out
    assert ".prv" in info and "level 1" in info and "fit error" in info
    assert main(["volume", "query", str(prv_path), "--at", "0.5,0.5,0.5", "--light", "sun:0,1,0:1,1,1"]) == 0
    assert "irradiance" in capsys.readouterr().out
    j = d / "prv.json"
    assert main(["volume", "export", str(prv_path), "--light", "sun:0,1,0:1,1,1", "--json", str(j)]) == 0
    doc = json.loads(j.read_text())
    assert doc["format"] == "prtkit.prv.json" and len(doc["levels"]) == 2
    lv = doc["levels"][0]
    assert np.asarray(lv["coeffs"]).shape == (int(np.prod(lv["shape"])), 27)    # 3 x 9 radiance SH


def test_fit_options(vol, capsys):
    d, out = vol
    p = d / "opt.prv"
    assert main(["volume", "fit", str(out), "-o", str(p), "--slice", "y=0.55", "--luma-fine", "--pca", "4,4",
                 "--levels", "2", "--coarse", "2", "--half", "-q"]) == 0
    prv = load_prv(p)
    assert prv.slice_y == 0.55 and prv.levels[1].luma and prv.levels[0].pca is not None


def test_render_with_a_prv(vol, tmp_path):
    from prtkit.bake import bake
    from prtkit.io.prtfile import save_prt
    from prtkit.scene import Scene, object_from_arrays
    from prtkit.scene.shapes import plane_mesh, sphere_mesh

    d, out = vol
    prv_path = d / "r.prv"
    assert main(["volume", "fit", str(out), "-o", str(prv_path), "--levels", "1", "--coarse", "2", "-q"]) == 0
    floor = object_from_arrays("floor", *plane_mesh(2.0, 4)[:2], albedo=0.6)
    save_prt(tmp_path / "floor.prt", bake(Scene([floor]), order=3, rays=32, mode="unshadowed", progress=False))
    v, f = sphere_mesh(0.15, 1)[:2]
    save_prt(tmp_path / "ball.prt", bake(Scene([object_from_arrays("ball", v, f, albedo=0.8)]), order=3, rays=32,
                                         mode="unshadowed", progress=False))
    png = tmp_path / "frames.png"
    rc = main(["render", str(tmp_path / "floor.prt"), "--light", "sun:0,1,0:1,1,1", "--object",
               str(tmp_path / "ball.prt"), "--volume", str(prv_path), "--object-path", "-0.5,0.6,0:0.5,0.6,0",
               "--frames", "2", "--width", "64", "--height", "48", "--object-shadow", "-o", str(png)])
    assert rc == 0 and png.exists()


@pytest.mark.parametrize("args, message", [
    (["--levels", "4"], "too few samples for 4 levels"),
    (["--slice", "y=7"], "outside the volume's bounds"),
    (["--slice", "x=1"], "expected y=H"),
    (["--order-out", "5"], "unsupported order_out"),
    (["--pca", "3"], "expected K,N"),
])
def test_bad_input_is_one_line_and_exit_2(vol, tmp_path, capsys, args, message):
    _, out = vol
    bad = tmp_path / "bad.prv"
    rc = main(["volume", "fit", str(out), "-o", str(bad), "-q"] + args)
    err = capsys.readouterr().err
    assert rc == 2 and message in err and err.count("\n") == 1, err
    assert not bad.exists()


def test_a_missing_or_wrong_file_is_one_line(tmp_path, capsys):
    assert main(["volume", "fit", str(tmp_path / "none.vol"), "-o", str(tmp_path / "x.prv")]) == 2
    assert "no such file" in capsys.readouterr().err
    (tmp_path / "junk.prv").write_text("junk")
    assert main(["info", str(tmp_path / "junk.prv")]) == 2
    err = capsys.readouterr().err
    assert "junk.prv" in err and err.count("\n") == 1
