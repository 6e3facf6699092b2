"""Bad input to the commands that landed after issue 8's sweep (`volume`, `ldprt`, `bake --transfer matrix`,
`render --time-lapse` / daylight / `--object`, subsurface keys): exit 2, one line naming the file or option,
no traceback, nothing written. The cases marked "was:" gave exit 0, a note before the error, or ran on."""

from __future__ import annotations

import pytest

from prtkit.cli.main import main

from .conftest import small_prt
from .test_bad_input import _listing

PATH = ["--path", "0,0.3,0:0.1,0.3,0", "-l", "sky:1,1,1", "--eye", "0,1,3"]
VRENDER = ["volume", "render", "good.prt", "good.vol", "--object", "good.prt"]
OUTSIDE = ["--at", "5,5,5"]   # outside the volume: a note would be printed, so errors must come first

CASES = [
    # volume bake
    (["volume", "bake", "plane.toml", "-q", "--spacing", "nan", "-o", "v.vol"], ["spacing must be > 0", "nan"]),
    (["volume", "bake", "plane.toml", "-q", "--probes", "0", "-o", "v.vol"], ["--probes"]),
    (["volume", "bake", "plane.toml", "-q", "--probes", "1000000000000", "-o", "v.vol"], ["probes", "memory"]),
    (["volume", "bake", "plane.toml", "-q", "--bounds", "1,1,1,0,0,0", "-o", "v.vol"], ["bounds", "min <= max"]),
    (["volume", "bake", "plane.toml", "-q", "--bounds", "nan,0,0,1,1,1", "-o", "v.vol"], ["--bounds", "finite"]),
    (["volume", "bake", "plane.toml", "-q", "-o", "a_file/v.vol"], ["--output", "a_file"]),   # was: after the bake
    (["volume", "bake", "good.prt", "-q", "-o", "v.vol"], ["good.prt", "scene"]),
    # volume query (was: a note, then the error)
    (["volume", "query", "good.vol", "--at", "nan,0,0", "-l", "sky:1,1,1"], ["--at", "finite"]),
    (["volume", "query", "good.vol", *OUTSIDE, "--normal", "nan,1,0", "-l", "sky:1,1,1"], ["--normal", "finite"]),
    (["volume", "query", "good.vol", *OUTSIDE, "-l", "missing.hdr"], ["missing.hdr"]),
    (["volume", "query", "good.vol", *OUTSIDE, "-l", "sky:nan,1,1"], ["sky:nan,1,1"]),
    (["volume", "query", "good.prt", "--at", "0,0,0", "-l", "sky:1,1,1"], ["good.prt", "not a prtkit .vol"]),
    (["volume", "query", "trunc.vol", "--at", "0,0,0", "-l", "sky:1,1,1"], ["trunc.vol", "not a readable"]),
    # volume export
    (["volume", "export", "good.vol", "-l", "sky:1,1,1", "--json", "a_file/x.json"], ["--json", "a_file"]),
    # volume render (was: exit 0 with a scale of 0, -1 or NaN; 100000 frames ran on)
    ([*VRENDER, *PATH, "--scale", "0", "-o", "r.png"], ["--scale"]),
    ([*VRENDER, *PATH, "--scale", "-1", "-o", "r.png"], ["--scale"]),
    ([*VRENDER, *PATH, "--scale", "nan", "-o", "r.png"], ["--scale", "finite"]),
    ([*VRENDER, *PATH, "--frames", "100000", "-o", "r.gif"], ["--frames"]),
    ([*VRENDER, *PATH, "--spp", "0", "-o", "r.png"], ["--spp"]),
    ([*VRENDER, *PATH, "--exposure", "nan", "-o", "r.png"], ["--exposure", "finite"]),
    ([*VRENDER, *PATH, "--fov", "nan", "-o", "r.png"], ["--fov", "degrees"]),
    ([*VRENDER, *PATH, "-o", "a_file/r.png"], ["--output", "a_file"]),
    (["volume", "render", "good.prt", "good.vol", "--object", "good.vol", *PATH, "-o", "r.png"],
     ["good.vol", "not a prtkit .prt"]),
    # render --object / --volume
    (["render", "good.prt", "-l", "sky:1,1,1", "--volume", "good.vol", "-o", "r.png"], ["--volume", "--object"]),
    (["render", "good.prt", "-l", "sky:1,1,1", "--object", "good.prt", "-o", "r.png"], ["--object", "--volume"]),
    # ldprt (was: exit 0 for --time nan / -1 and --parts -1)
    (["ldprt", "bake", "char.glb", "-q", "--time", "nan", "-o", "l.prt"], ["--time", "seconds"]),
    (["ldprt", "bake", "char.glb", "-q", "--time", "-1", "-o", "l.prt"], ["--time"]),
    (["ldprt", "bake", "char.glb", "-q", "--parts", "-1", "-o", "l.prt"], ["--parts"]),
    (["ldprt", "bake", "char.glb", "-q", "-o", "a_file/l.prt"], ["--output", "a_file"]),
    (["ldprt", "bake", "good.prt", "-q", "-o", "l.prt"], ["good.prt", "glTF"]),
    (["ldprt", "fit", "good.vol", "-q", "-o", "f.ldprt"], ["good.vol", "not a prtkit .prt"]),
    (["ldprt", "fit", "good.prt", "-q", "--lobes", "5", "-o", "f.ldprt"], ["--lobes"]),
    (["ldprt", "export", "good.prt", "-o", "e.glb"], ["good.prt", "not a prtkit .ldprt"]),
    # matrix bakes
    (["bake", "plane.toml", "-q", "--transfer", "matrix", "--texels", "16x16", "-o", "m.prtm"], ["--texels"]),
    (["bake", "plane.toml", "-q", "--stream", "-o", "m.prt"], ["--stream"]),
    (["bake", "plane.toml", "-q", "--transfer", "matrix", "--order-out", "0", "-o", "m.prtm"], ["--order-out"]),
    (["bake", "plane.toml", "-q", "--transfer", "matrix", "-o", "m.png"], ["m.png", ".prtm"]),
    # time-lapse and daylight
    (["render", "good.prt", "-l", "daylight:lat=48,lon=11", "--time-lapse", "2026-06-21T05:00/2026-06-21T21:00/0",
      "-o", "t.gif"], ["--time-lapse", "FRAMES"]),
    (["render", "good.prt", "-l", "daylight:lat=48,lon=11", "--time-lapse", "2026-06-21T21:00/2026-06-21T05:00/3",
      "-o", "t.gif"], ["--time-lapse", "END must come after START"]),
    (["render", "good.prt", "-l", "sky:1,1,1", "--time-lapse", "2026-06-21T05:00/2026-06-21T21:00/3", "-o", "t.gif"],
     ["--time-lapse", "daylight"]),
    (["render", "good.prt", "-l", "daylight:lat=95,lon=11", "-o", "d.png"], ["latitude 95"]),
    (["render", "good.prt", "-l", "daylight:lat=48,lon=11,turbidity=nan", "-o", "d.png"], ["turbidity", "finite"]),
    # subsurface keys and options
    (["bake", "sub_bad.toml", "-q", "-o", "s.prt"], ["ball", "subsurface", "'nope'"]),
    (["bake", "sub_neg.toml", "-q", "-o", "s.prt"], ["ball", "sigma_a", "negative"]),
    (["bake", "plane.toml", "-q", "--subsurface", "marble", "--scale", "nan", "-o", "s.prt"], ["scale", "nan"]),
    (["bake", "plane.toml", "-q", "--subsurface", "missing.toml", "-o", "s.prt"], ["missing.toml"]),
]


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    """A folder with a tiny scene, its .prt and .vol, a truncated .vol, scene files with bad subsurface keys."""
    from prtkit.io.prtfile import save_prt

    d = tmp_path_factory.mktemp("bad_new")
    (d / "plane.toml").write_text("[[objects]]\nname='floor'\nshape='plane'\ndivisions=2\n")
    save_prt(d / "good.prt", small_prt())
    ball = "[[objects]]\nname='ball'\nshape='sphere'\nradius=0.3\n"
    (d / "sub_bad.toml").write_text(ball + "subsurface='nope'\n")
    (d / "sub_neg.toml").write_text(ball + "subsurface={sigma_a=[-0.01, 0.02, 0.05], sigma_s_prime=1.2, eta=1.4}\n")
    (d / "a_file").write_text("not a folder")
    (d / "char.glb").write_bytes(b"")   # options are refused before the character is read
    rc = main(["volume", "bake", str(d / "plane.toml"), "-q", "--probes", "8", "--rays", "16", "--surface-rays",
               "16", "--surface-mode", "shadowed", "-o", str(d / "good.vol")])
    assert rc in (0, None)
    (d / "trunc.vol").write_bytes((d / "good.vol").read_bytes()[:3000])
    return d


@pytest.mark.parametrize("argv, words", CASES, ids=[" ".join(c[0])[:70] for c in CASES])
def test_new_commands_bad_input_one_line_exit_2_nothing_written(inputs, monkeypatch, capsys, argv, words):
    monkeypatch.chdir(inputs)
    monkeypatch.setenv("PRTKIT_PROGRESS", "0")
    monkeypatch.setenv("PRTKIT_MAX_MEMORY", "4G")
    capsys.readouterr()
    before = _listing(inputs)
    rc = main(argv)
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert rc == 2, err
    assert len(lines) == 1 and lines[0].startswith("prtkit: error: "), err
    for w in words:
        assert w in lines[0], (w, lines[0])
    assert _listing(inputs) == before
