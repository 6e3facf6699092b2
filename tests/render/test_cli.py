"""`prtkit render` and `prtkit info` end to end, and their one-line errors (exit 2, nothing written)."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from prtkit.cli.main import main
from prtkit.io.prtfile import save_prt


@pytest.fixture
def prt_file(tmp_path, closed_form):
    path = tmp_path / "ball.prt"
    save_prt(path, closed_form.sphere_prt(order=3, subdivisions=3, albedo=(0.9, 0.9, 0.9)))
    return path


def run(args, capsys):
    code = main([str(a) for a in args])
    out = capsys.readouterr()
    return code, out.out, out.err


def test_render_png_sun_lit_from_the_right(prt_file, tmp_path, capsys):
    out = tmp_path / "ball.png"
    code, stdout, _ = run(["render", prt_file, "--light", "sun:1,0,0", "--camera", "0,0", "--width", 64,
                           "--height", 48, "--spp", 1, "--exposure", 0, "--tonemap", "srgb", "-o", out], capsys)
    assert code == 0 and "wrote" in stdout
    img = np.asarray(Image.open(out)).astype(float)
    assert img.shape == (48, 64, 3)
    # Camera on +Z looking at -Z: +X is image right, so the sunlit side is on the right.
    assert img[24, 36:43].mean() > img[24, 21:28].mean() + 100     # the sphere spans columns 20..44
    # sun colour 1 on a white-ish sphere facing it: the brightest pixel is about sRGB(0.9) = 243.
    assert 225 <= img.max() <= 250


def test_render_exr_is_linear_and_rotation_turns_the_light(prt_file, tmp_path, capsys):
    import OpenEXR

    a, b = tmp_path / "a.exr", tmp_path / "b.exr"
    base = ["render", prt_file, "--camera", "0,0", "--width", 32, "--height", 32, "--spp", 1, "--exposure", 0,
            "--background", "black"]
    assert run(base + ["--light", "sun:1,0,0", "-o", a], capsys)[0] == 0
    # yaw 90 turns +Z onto +X: a sun from +Z turned by yaw 90 is the sun from +X.
    assert run(base + ["--light", "sun:0,0,1", "--rotate", "90,0,0", "-o", b], capsys)[0] == 0
    px = []
    for p in (a, b):
        with OpenEXR.File(str(p), separate_channels=True) as f:
            px.append(np.stack([f.channels()[c].pixels for c in "RGB"], -1))
    np.testing.assert_allclose(px[0], px[1], atol=1e-5)
    assert px[0].max() > 0.3 and px[0].dtype == np.float32


def test_render_turntable_gif(prt_file, tmp_path, capsys):
    out = tmp_path / "spin.gif"
    code, _, _ = run(["render", prt_file, "--light", "sun:1,0.5,0", "--width", 40, "--height", 30, "--spp", 1,
                      "--turntable", 6, "-o", out], capsys)
    assert code == 0
    im = Image.open(out)
    assert im.n_frames == 6 and im.size == (40, 30)
    frames = []
    for k in range(6):
        im.seek(k)
        frames.append(np.asarray(im.convert("RGB")).astype(float))
    assert np.abs(frames[0] - frames[3]).mean() > 5          # the light has moved half a turn


def test_info_prints_the_facts(prt_file, capsys):
    code, out, _ = run(["info", prt_file], capsys)
    assert code == 0
    assert "order         3 (9 coefficients)" in out and "642 vertices" in out
    # Unshadowed white-sky response of albedo 0.9: exactly 0.9.
    assert "total       0.9000" in out


@pytest.mark.parametrize("args, match", [
    (["render", "missing.prt", "--light", "sky:1,1,1", "-o", "x.png"], "missing.prt: no such file"),
    (["render", "{prt}", "--light", "moon:1,2", "-o", "x.png"], "no such file, and not one of"),
    (["render", "{prt}", "--light", "sun:0,0,0", "-o", "x.png"], "must not be zero"),
    (["render", "{prt}", "--light", "sky:1,1,1", "--camera", "1,x", "-o", "x.png"], "--camera"),
    (["render", "{prt}", "--light", "sky:1,1,1", "--camera", "0,120", "-o", "x.png"], "elevation"),
    (["render", "{prt}", "--light", "sky:1,1,1", "--look-at", "0,0,0,0,0,0", "-o", "x.png"], "coincide"),
    (["render", "{prt}", "--light", "sky:1,1,1", "--bounce", "2", "-o", "x.png"], "per-bounce"),
    (["render", "{prt}", "--light", "sky:1,1,1", "-o", "x.jpg"], ".png or .exr"),
    (["render", "{prt}", "--light", "sky:1,1,1", "--turntable", "4", "-o", "x.png"], ".gif or .webp"),
    (["render", "{prt}", "--light", "sky:1,1,1", "--rotate", "1,2", "-o", "x.png"], "--rotate"),
    (["render", "{bad}", "--light", "sky:1,1,1", "-o", "x.png"], "not a readable .prt"),
    (["info", "{bad}"], "not a readable .prt"),
    (["info", "missing.prtc"], "no such file"),
])
def test_bad_input_is_one_line_and_exit_2(args, match, prt_file, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    bad = tmp_path / "corrupt.prt"
    bad.write_bytes(b"PK\x03\x04 this is not a zip archive")
    args = [a.format(prt=prt_file, bad=bad) for a in args]
    code, out, err = run(args, capsys)
    assert code == 2
    assert err.startswith("prtkit: error:") and err.count("\n") == 1 and match in err, err
    assert "Traceback" not in err
    assert not any(p.name.startswith("x.") for p in tmp_path.iterdir())


def test_coefficient_file_light_matches_the_same_light_given_as_sky(prt_file, tmp_path, capsys):
    from prtkit.io.coeffs import save_coeffs

    c = np.zeros((9, 3))
    c[0] = np.sqrt(4 * np.pi) * np.array([0.5, 0.25, 1.0])
    save_coeffs(tmp_path / "sky.json", c)
    outs = []
    for spec, name in (("{d}/sky.json", "a.exr"), ("sky:0.5,0.25,1", "b.exr")):
        code, _, _ = run(["render", prt_file, "--light", spec.format(d=tmp_path), "--width", 16, "--height", 16,
                          "--spp", 1, "--exposure", 0, "-o", tmp_path / name], capsys)
        assert code == 0
        import OpenEXR

        with OpenEXR.File(str(tmp_path / name), separate_channels=True) as f:
            outs.append(np.stack([f.channels()[ch].pixels for ch in "RGB"], -1))
    np.testing.assert_allclose(outs[0][8, 8], outs[1][8, 8], rtol=1e-5)
    np.testing.assert_allclose(outs[1][8, 8], 0.9 * np.array([0.5, 0.25, 1.0]), rtol=1e-4)   # unshadowed: rho L
    # The coefficient file is also the background; sky: terms alone give black.
    np.testing.assert_allclose(outs[0][0, 0], [0.5, 0.25, 1.0], rtol=1e-4)
    assert np.all(outs[1][0, 0] == 0)


def test_render_accepts_a_prtc_and_matches_the_prt(prt_file, tmp_path, capsys):
    """A lossless CPCA (vectors = the full dimension) renders the same image as the .prt it came from."""
    from prtkit import compress
    from prtkit.io.prtcfile import save_prtc
    from prtkit.io.prtfile import load_prt
    import OpenEXR

    prtc = compress.compress(load_prt(prt_file), clusters=4, vectors=27, show_progress=False)
    save_prtc(tmp_path / "ball.prtc", prtc)
    imgs = []
    for src in (prt_file, tmp_path / "ball.prtc"):
        out = tmp_path / (src.name + ".exr")
        assert run(["render", src, "--light", "sun:1,1,0.5", "--width", 24, "--height", 24, "--spp", 1,
                    "--exposure", 0, "--rotate", "30,10,0", "-o", out], capsys)[0] == 0
        with OpenEXR.File(str(out), separate_channels=True) as f:
            imgs.append(np.stack([f.channels()[c].pixels for c in "RGB"], -1))
    np.testing.assert_allclose(imgs[1], imgs[0], atol=1e-4)
    code, out, _ = run(["info", tmp_path / "ball.prtc"], capsys)
    assert code == 0 and ".prtc" in out and "clusters      4" in out
    code, _, err = run(["render", tmp_path / "ball.prtc", "--light", "sky:1,1,1", "--bounce", "0", "-o",
                        tmp_path / "x.png"], capsys)
    assert code == 2 and "per-bounce" in err


def test_a_points_bake_is_relit_but_not_rendered(tmp_path, closed_form, capsys):
    prt = closed_form.sphere_prt(order=2, subdivisions=1)
    prt.sample_kind = "points"
    save_prt(tmp_path / "pts.prt", prt)
    code, _, err = run(["render", tmp_path / "pts.prt", "--light", "sky:1,1,1", "-o", tmp_path / "x.png"], capsys)
    assert code == 2 and "cannot render a 'points' bake" in err and not (tmp_path / "x.png").exists()
    assert run(["info", tmp_path / "pts.prt"], capsys)[0] == 0
