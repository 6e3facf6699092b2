"""Bad input for the sky (issue #18): a time or a place out of range ends in one line and exit code 2, for a
single `prtkit render` image and for `prtkit view --daylight`, before any output or server exists."""

from __future__ import annotations

import pytest

from prtkit.cli.main import main


@pytest.fixture(scope="module")
def prt_file(tmp_path_factory):
    from prtkit.bake import bake
    from prtkit.io.prtfile import save_prt
    from prtkit.scene import demo_scene

    return save_prt(tmp_path_factory.mktemp("sky") / "d.prt", bake(demo_scene(8), order=3, rays=16, progress=False))


@pytest.mark.parametrize("term, msg", [
    ("daylight:lat=95", "latitude 95.0 is out of range"),
    ("daylight:lat=-90.5", "latitude -90.5 is out of range"),
    ("daylight:lat=10,lon=200", "longitude 200.0 is out of range"),
    ("daylight:lat=10,time=2026-06-21T25:00", "expected an ISO date and time"),
    ("daylight:lat=10,time=2026-02-30T10:00", "expected an ISO date and time"),
])
def test_render_daylight_out_of_range(prt_file, tmp_path, capsys, term, msg):
    out = tmp_path / "x.png"
    rc = main(["render", str(prt_file), "--light", term, "--width", "8", "--height", "8", "-o", str(out)])
    err = capsys.readouterr().err
    assert rc == 2 and msg in err and len(err.strip().splitlines()) == 1 and not out.exists(), err


@pytest.mark.parametrize("spec, msg", [("time=2026-06-21,lat=95,lon=0", "latitude 95.0 is out of range"),
                                       ("time=2026-06-21,lat=10,lon=-181", "longitude -181.0 is out of range"),
                                       ("time=2026-06-21T25:00,lat=10,lon=0", "expected an ISO date and time")])
def test_view_daylight_out_of_range(prt_file, capsys, spec, msg):
    rc = main(["view", str(prt_file), "--daylight", spec])
    err = capsys.readouterr().err
    assert rc == 2 and msg in err and len(err.strip().splitlines()) == 1, err
