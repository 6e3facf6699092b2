"""`prtkit bake`: output, summary, and one-line errors with exit code 2 and nothing half-written."""

import numpy as np
import pytest

from prtkit.cli.main import main
from prtkit.io.prtfile import load_prt


def test_bake_mesh_and_summary(tmp_path, data_dir, capsys):
    out = tmp_path / "bunny.prt"
    rc = main(["bake", str(data_dir / "meshes" / "bunny.ply"), "-o", str(out), "--order", "3", "--rays", "32",
               "--bounces", "1", "--seed", "2"])
    assert rc == 0
    captured = capsys.readouterr()
    assert "baked 1839 vertices" in captured.out and "rays/s" in captured.out and "MB" in captured.out
    prt = load_prt(out)
    assert prt.transfer.shape == (1839, 1, 9) and prt.metadata["seed"] == 2 and prt.metadata["bounces"] == 1
    assert np.all(np.isfinite(prt.transfer))


def test_bake_texels_scene_file(tmp_path, capsys):
    scene = tmp_path / "s.toml"
    scene.write_text('[[objects]]\nshape = "plane"\ndivisions = 4\n[[objects]]\nshape = "sphere"\nradius = 0.2\n'
                     'subdivisions = 1\nrole = "blocker"\ntranslate = [0, 0.5, 0]\n')
    out = tmp_path / "t.prt"
    assert main(["bake", str(scene), "-o", str(out), "--texels", "16x8", "--order", "2", "--rays", "16",
                 "--mode", "shadowed", "-q"]) == 0
    prt = load_prt(out)
    assert prt.sample_kind == "texels" and prt.texel_resolution == (16, 8)


@pytest.mark.parametrize("args, message", [
    (["missing.ply"], "missing.ply: no such file"),
    (["{mesh}", "--order", "0"], "Invalid value for '--order'"),
    (["{mesh}", "--rays", "0"], "Invalid value for '--rays'"),
    (["{mesh}", "--texels", "64x64"], "has no UVs"),
    (["{mesh}", "--texels", "big"], "--texels"),
    (["{mesh}", "--mode", "glossy"], "glossy"),
    (["{bad}"], "not a readable PLY"),
    (["{txt}"], "unknown scene format"),
])
def test_bad_input_exits_2_with_one_line(tmp_path, data_dir, capsys, args, message):
    bad = tmp_path / "bad.ply"
    bad.write_bytes(b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n")
    txt = tmp_path / "scene.txt"
    txt.write_text("x")
    args = [a.format(mesh=data_dir / "meshes" / "bunny.ply", bad=bad, txt=txt) for a in args]
    out = tmp_path / "out.prt"
    rc = main(["bake", *args, "-o", str(out), "-q"])
    err = capsys.readouterr().err.strip()
    assert rc == 2
    assert message in err and err.startswith("prtkit: error:") and len(err.splitlines()) == 1
    assert not out.exists() and not list(tmp_path.glob(".out.*"))  # nothing half-written


def test_output_suffix_checked(tmp_path, data_dir, capsys):
    rc = main(["bake", str(data_dir / "meshes" / "bunny.ply"), "-o", str(tmp_path / "x.npz"), "-q"])
    assert rc == 2 and "must end in .prt" in capsys.readouterr().err
