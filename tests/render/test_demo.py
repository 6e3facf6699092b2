"""`prtkit demo` end to end at the reduced size (PRTKIT_DEMO_FAST=1): every promised file, readable."""

from __future__ import annotations

import numpy as np
from PIL import Image

from prtkit.cli.main import main


def test_demo_writes_every_promised_file(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("PRTKIT_DEMO_FAST", "1")
    monkeypatch.setenv("PRTKIT_PROGRESS", "0")
    assert main(["demo"]) == 0
    out = tmp_path / "prtkit-demo"
    for name in ("side_by_side.png", "unshadowed.png", "shadowed.png", "interreflected.png", "bounces.png",
                 "bounce_0.png", "bounce_1.png", "bounce_2.png", "turntable.gif", "demo.prt", "report.md"):
        assert (out / name).is_file() and (out / name).stat().st_size > 0, name
    assert not [p for p in out.iterdir() if p.name.startswith(".")]          # no temporary files left
    side = np.asarray(Image.open(out / "side_by_side.png"))
    single = np.asarray(Image.open(out / "shadowed.png"))
    assert side.shape[1] == 3 * single.shape[1] and side.shape[0] > single.shape[0]
    # Shadows and bounces do something: the three pictures differ, and light adds up (interreflected >= shadowed).
    imgs = [np.asarray(Image.open(out / f"{k}.png")).astype(float)
            for k in ("unshadowed", "shadowed", "interreflected")]
    assert np.abs(imgs[0] - imgs[1]).mean() > 0.5 and imgs[2].mean() > imgs[1].mean()
    gif = Image.open(out / "turntable.gif")
    assert gif.n_frames == 4
    report = (out / "report.md").read_text()
    for word in ("bake interreflected", "rays/s", "demo.prt", "turntable.gif", "FAST"):
        assert word in report, word
    from prtkit.io.prtfile import load_prt

    prt = load_prt(out / "demo.prt")
    assert prt.bounces.shape[0] == 3 and prt.sample_kind == "vertices"
    assert "wrote" in capsys.readouterr().out
