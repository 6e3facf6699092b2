"""Where a wrinkled surface's parameters come from (`prtkit.render.params.WrinkleDrive`): the phase from UVs or a
painted attribute (`--phase uv:u|uv:v|FILE.npy`, scale and offset), and the amplitude from the skinned forehead's
local compression (`--amplitude-from compression`), end to end through `prtkit params render`."""

from __future__ import annotations

import numpy as np
import pytest

from prtkit.cli.main import main
from prtkit.render.params import WrinkleDrive, posed_wrinkles, wrinkle_scene

RENDER = ["--width", "64", "--height", "64", "--spp", "1"]


def _png(path):
    from PIL import Image

    return np.asarray(Image.open(path).convert("RGB"), np.float64)


@pytest.fixture(scope="module")
def wrinkles(data_dir):
    return str(data_dir / "params" / "wrinkles_fitted.prtp")


def test_phase_from_uv_or_paint_reproduces_the_height(wrinkles, tmp_path):
    """On the forehead, v runs up it as the height does: `--phase uv:v` (scale: --wrinkles) and a painted
    attribute holding the height (`--phase-scale 6`) draw the default picture; `--phase uv:u` (wrinkles running
    up the forehead) does not."""
    h = wrinkle_scene(6)
    painted = tmp_path / "height.npy"
    v = h.vertices[:, 1]
    np.save(painted, (v - v.min()) / (v.max() - v.min()))
    shots = {}
    for name, extra in (("height", []), ("uv_v", ["--phase", "uv:v"]),
                        ("painted", ["--phase", str(painted), "--phase-scale", "6"]),
                        ("uv_u", ["--phase", "uv:u"])):
        out = tmp_path / f"{name}.png"
        assert main(["params", "render", wrinkles, "-o", str(out), "--amplitude", "0.3", *RENDER, *extra]) == 0
        shots[name] = _png(out)
    assert np.abs(shots["uv_v"] - shots["height"]).max() <= 1.0
    assert np.abs(shots["painted"] - shots["height"]).max() <= 1.0
    assert np.abs(shots["uv_u"] - shots["height"]).mean() > 0.1 * shots["height"].mean()


def test_phase_scale_offset_and_tangents():
    """phase = (coordinate x scale + offset) mod 1; the tangent (direction of increasing phase) is the surface
    gradient of the coordinate: +Y up the forehead, around the cylinder (cos a, 0, -sin a) for u."""
    base = wrinkle_scene(6)
    v = base.vertices[:, 1]
    h = (v - v.min()) / (v.max() - v.min())
    s = wrinkle_scene(6, WrinkleDrive(phase="uv:v", phase_scale=4.0, phase_offset=0.25))
    d = np.abs(s.phase - np.mod(4 * h + 0.25, 1.0))
    assert np.minimum(d, 1 - d).max() < 1e-12
    assert np.allclose(s.tangents, [0.0, 1.0, 0.0], atol=1e-9)
    u = wrinkle_scene(6, WrinkleDrive(phase="uv:u"))
    a = np.arctan2(u.vertices[:, 0], u.vertices[:, 2])
    assert np.allclose(u.tangents, np.stack([np.cos(a), 0 * a, -np.sin(a)], 1), atol=1e-6)


@pytest.mark.parametrize("what", ["length", "nan", "range", "spec", "missing"])
def test_bad_phase_is_one_line_and_exit_2(what, wrinkles, tmp_path, capsys):
    n = len(wrinkle_scene(6).vertices)
    f = tmp_path / "phase.npy"
    spec = str(f)
    if what == "length":
        np.save(f, np.zeros(n + 3))
    elif what == "nan":
        np.save(f, np.r_[np.full(n - 1, 0.5), np.nan])
    elif what == "range":
        np.save(f, np.full(n, 1.5))
    elif what == "spec":
        spec = "uv:w"
    else:
        spec = str(tmp_path / "nowhere.npy")
    out = tmp_path / "x.png"
    assert main(["params", "render", wrinkles, "-o", str(out), "--phase", spec, *RENDER]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and ("--phase" in err[0] or "phase.npy" in err[0]), err
    assert {"length": f"{n + 3} values for {n} vertices", "nan": "NaN", "range": "[0, 1]", "spec": "uv:w",
            "missing": "no such file"}[what] in err[0]
    assert not out.exists()


def test_compression_amplitude_of_the_raised_brow_is_analytic():
    """The rig lifts the brow by 0.2 of the height through smoothstep weights, so at the top of its animation
    the skin at height x (0..1) is compressed along the wrinkles' tangent to 1 - 0.2 x 6x(1 - x): the amplitude
    is A_max min(4x(1 - x), 1); at rest it is 0 everywhere."""
    sc = wrinkle_scene(6, WrinkleDrive(amplitude_from="compression"))
    v = sc.vertices[:, 1]
    x = (v - v.min()) / (v.max() - v.min())
    rest, A0 = posed_wrinkles(sc, 0.0, 0.3)
    assert np.allclose(rest, sc.vertices) and np.abs(A0).max() < 1e-9
    posed, A = posed_wrinkles(sc, 0.5, 0.3)
    assert np.allclose(posed[:, [0, 2]], sc.vertices[:, [0, 2]])             # it moves only upward
    assert np.abs(A - 0.3 * np.minimum(4 * x * (1 - x), 1.0)).max() < 0.02 * 0.3


def test_render_with_the_compression_drive(wrinkles, tmp_path, capsys):
    """`--amplitude-from compression`: the wrinkles appear as the skinned brow rises (an animation whose first
    frame, at rest, is smooth), and it excludes --amplitude."""
    gif = tmp_path / "c.gif"
    assert main(["params", "render", wrinkles, "-o", str(gif), "--amplitude-from", "compression", "--frames", "4",
                 *RENDER]) == 0
    from PIL import Image

    im = Image.open(gif)
    frames = []
    for k in range(4):
        im.seek(k)
        frames.append(np.asarray(im.convert("L"), np.float64))
    rows = [f[f > 8].std() for f in frames]                  # wrinkles: stripes of light and shade
    assert rows[2] > 2 * rows[0], rows
    out = tmp_path / "x.png"
    assert main(["params", "render", wrinkles, "-o", str(out), "--amplitude-from", "compression",
                 "--amplitude", "0.2", *RENDER]) == 2
    assert "exclude each other" in capsys.readouterr().err and not out.exists()
