"""`prtkit params ...` and `prtkit info` on .prtp files: small runs end to end, and bad input (one line, exit 2,
no output file)."""

import numpy as np
import pytest

from prtkit.cli.main import main
from prtkit.params.paramfile import load_params


@pytest.fixture(scope="module")
def translucent(tmp_path_factory):
    out = tmp_path_factory.mktemp("tr") / "skin.prtp"
    assert main(["params", "translucency", "-o", str(out), "--photons", "300", "--thicknesses", "4",
                 "--cosines", "6", "--order", "3", "--no-compare"]) == 0
    return out


@pytest.fixture(scope="module")
def wrinkled(tmp_path_factory):
    out = tmp_path_factory.mktemp("wr") / "wr.prtp"
    assert main(["params", "wrinkles", "-o", str(out), "--amplitudes", "3", "--phases", "8", "--texture", "2",
                 "--rays", "32", "--mode", "shadowed", "--max-iter", "20", "--held-out", "1"]) == 0
    return out


def test_translucency_file_and_info(translucent, capsys):
    m = load_params(translucent)
    assert m.kind == "fitted" and m.front.shape == (4, 3, 3)
    assert main(["info", str(translucent)]) == 0
    out = capsys.readouterr().out
    assert "translucency" in out and "skin1" in out


def test_wrinkle_file_info_and_render(wrinkled, tmp_path, capsys):
    assert main(["info", str(wrinkled)]) == 0
    assert "2 amplitudes x 2 phases" in capsys.readouterr().out
    gif = tmp_path / "w.gif"
    assert main(["params", "render", str(wrinkled), "-o", str(gif), "--frames", "2", "--width", "24",
                 "--height", "24", "--spp", "1"]) == 0
    assert gif.stat().st_size > 0


def test_translucent_render(translucent, tmp_path):
    png = tmp_path / "leaf.png"
    assert main(["params", "render", str(translucent), "-o", str(png), "--mesh", "leaf", "--width", "24",
                 "--height", "24", "--spp", "1", "--thickness-scale", "2"]) == 0
    assert png.stat().st_size > 0


def test_painted_thickness(translucent, tmp_path, capsys):
    from prtkit.render.params import leaf_mesh

    n = len(leaf_mesh()[0])
    good, bad = tmp_path / "good.npy", tmp_path / "bad.npy"
    np.save(good, np.full(n, 2.0))
    np.save(bad, np.full(n + 1, 2.0))
    png = tmp_path / "p.png"
    args = ["params", "render", str(translucent), "--mesh", "leaf", "--width", "16", "--height", "16", "--spp", "1"]
    assert main(args + ["-o", str(png), "--thickness", str(good)]) == 0
    assert main(args + ["-o", str(tmp_path / "q.png"), "--thickness", str(bad)]) == 2
    assert f"{n + 1} values for {n} vertices" in capsys.readouterr().err
    assert not (tmp_path / "q.png").exists()


def test_bad_input_is_one_line_and_exit_2(wrinkled, translucent, tmp_path, capsys):
    out = tmp_path / "x.png"
    assert main(["params", "render", str(wrinkled), "-o", str(out), "--amplitude", "0.9"]) == 2
    assert "outside the texture's range" in capsys.readouterr().err
    assert main(["params", "wrinkles", "-o", str(tmp_path / "w.prtp"), "--amplitudes", "4", "--phases", "8",
                 "--texture", "16"]) == 2
    assert "needs at least 16 amplitudes" in capsys.readouterr().err
    from prtkit.io.npzfile import write_npz

    bad = tmp_path / "bad.prtp"                       # a lobe texture of another size than the linear one
    write_npz(bad, {"format": "prtkit.params", "version": 1, "model": "wrinkles", "amplitude_max": 0.3},
              {"linear": np.zeros((2, 2, 4), np.float32), "lobes": np.zeros((2, 3, 3, 6), np.float32)})
    assert main(["info", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "to match the 2 x 2 linear texture" in err and len(err.strip().splitlines()) == 1
    assert main(["params", "render", str(translucent), "-o", str(out), "--thickness-scale", "nan"]) == 2
    assert main(["params", "translucency", "-o", str(tmp_path / "t.prtp"), "--thickness-range", "5,1"]) == 2
    assert not out.exists() and not (tmp_path / "t.prtp").exists() and not (tmp_path / "w.prtp").exists()


def test_diverging_fit_is_exit_2_and_writes_nothing(monkeypatch, tmp_path, capsys):
    import prtkit.params.wrinkles as w

    monkeypatch.setattr(w, "lobe_objective", lambda *a, **k: (float("nan"), np.zeros_like(a[0])))
    out = tmp_path / "d.prtp"
    assert main(["params", "wrinkles", "-o", str(out), "--amplitudes", "2", "--phases", "4", "--texture", "2",
                 "--rays", "16", "--mode", "shadowed", "--held-out", "0"]) == 2
    assert "diverged" in capsys.readouterr().err
    assert not out.exists()
