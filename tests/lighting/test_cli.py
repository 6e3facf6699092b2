"""`prtkit sh project` and `prtkit sh preview` on the bundled probe; bad input gives one line and exit 2."""

import re

import numpy as np
import pytest

from prtkit.cli.main import main
from prtkit.io.coeffs import load_coeffs
from prtkit.lighting import bundled_probe, project_probe


def test_project_and_preview_bundled_probe(tmp_path, capsys):
    out = tmp_path / "u.json"
    assert main(["sh", "project", "uffizi", "--order", "4", "-o", str(out)]) == 0
    text = capsys.readouterr().out
    assert "reconstruction minimum" in text
    assert re.search(r"^\s+3\s+3\s", text, re.M) and not re.search(r"^\s+4\s", text, re.M)  # l = 0..3 rows
    coeffs, meta = load_coeffs(out)
    assert coeffs.shape == (16, 3) and meta["source"].endswith("uffizi_latlong_256x128.hdr")
    assert np.allclose(coeffs, project_probe(bundled_probe("uffizi"), 4))
    png = tmp_path / "p.png"
    assert main(["sh", "preview", str(out), "-o", str(png), "--width", "128"]) == 0
    from PIL import Image

    im = np.asarray(Image.open(png))
    assert im.shape == (64 + 18, 3 * 128 + 2 * 4, 3)  # three labelled panels
    # the probe panel (left) shows the bright sky above the dark ground
    sky, ground = im[18:30, :128].mean(), im[-12:, :128].mean()
    assert sky > ground + 20


def test_project_other_layouts(tmp_path, data_dir, capsys):
    out = tmp_path / "g.json"
    assert main(["sh", "project", str(data_dir / "probes" / "grace_probe.float"), "-n", "2", "-q",
                 "-o", str(out)]) == 0
    assert load_coeffs(out)[1]["layout"] == "angular"


@pytest.mark.parametrize("args,needle", [
    (["sh", "project", "nowhere.hdr", "-o", "{tmp}/x.json"], "nowhere.hdr"),
    (["sh", "project", "uffizi", "--order", "0", "-o", "{tmp}/x.json"], "--order"),
    (["sh", "project", "uffizi", "--order", "65", "-o", "{tmp}/x.json"], "--order"),
    (["sh", "project", "{tmp}/junk.hdr", "-o", "{tmp}/x.json"], "junk.hdr"),
    (["sh", "project", "uffizi", "--layout", "sphere", "-o", "{tmp}/x.json"], "--layout"),
    (["sh", "preview", "{tmp}/bad.json", "-o", "{tmp}/x.png"], "bad.json"),
    (["sh", "preview", "{tmp}/missing.json", "-o", "{tmp}/x.png"], "missing.json"),
])
def test_bad_input_one_line_exit_2(tmp_path, capsys, args, needle):
    (tmp_path / "junk.hdr").write_bytes(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4 +X 4\n\x01")
    (tmp_path / "bad.json").write_text("{")
    argv = [a.replace("{tmp}", str(tmp_path)) for a in args]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("prtkit: error:") and needle in err[0]
    assert not (tmp_path / "x.json").exists() and not (tmp_path / "x.png").exists()


def test_project_with_window(tmp_path, capsys):
    from prtkit.sh.windowing import window_coefficients

    out = tmp_path / "w.json"
    assert main(["sh", "project", "uffizi", "-n", "5", "--window", "auto", "-q", "-o", str(out)]) == 0
    text = capsys.readouterr().out
    assert "before window" in text
    coeffs, meta = load_coeffs(out)
    assert meta["window"] == "auto" and meta["window_width"] > 0
    from prtkit.lighting import sh_minimum

    assert sh_minimum(coeffs).min() > -1e-3  # the ringing of the unwindowed order-5 Uffizi (about -1.7) is gone
    raw = project_probe(bundled_probe("uffizi"), 5)
    assert sh_minimum(raw).min() < -1.0
    want, _ = window_coefficients(raw, "hanning", 3.0)
    assert np.allclose(project_probe(bundled_probe("uffizi"), 5, window="hanning", window_width=3.0), want)


def test_light_command(tmp_path, capsys):
    from prtkit.lighting import cone_light, directional_light

    out = tmp_path / "cone.json"
    assert main(["sh", "light", "cone", "--direction", "1", "1", "0", "--angle", "20", "-n", "4",
                 "-o", str(out)]) == 0
    c, meta = load_coeffs(out)
    assert np.allclose(c, cone_light([1, 1, 0], np.radians(20), 1.0, 4))
    assert meta["source"] == "analytic:cone" and meta["light"]["angle_deg"] == 20
    assert main(["sh", "light", "directional", "--color", "2", "1", "0", "-o", str(out)]) == 0
    assert np.allclose(load_coeffs(out)[0], directional_light([0, 1, 0], [2, 1, 0], 3))
    capsys.readouterr()
    assert main(["sh", "light", "cone", "--angle", "200", "-o", str(tmp_path / "x.json")]) == 2
    assert main(["sh", "light", "directional", "--direction", "0", "0", "0", "-o", str(tmp_path / "x.json")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and "--angle" in err[0] and "direction" in err[1]
    assert not (tmp_path / "x.json").exists()
