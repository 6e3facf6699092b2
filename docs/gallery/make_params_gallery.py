"""Gallery pictures of parameterised models (docs/params.md): the bunny and a leaf lit from behind (ad-hoc
against fitted translucency, and a thickness scale), and a strip of the wrinkle texture at four amplitudes.

    .venv/bin/python docs/gallery/make_params_gallery.py TRANSLUCENCY.prtp WRINKLES.prtp [--out docs/gallery]

The animated wrinkles come from the command line:
    prtkit params render WRINKLES.prtp --frames 16 -o docs/gallery/params_wrinkles.gif --width 200 --height 200 --spp 2 --fps 8
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from prtkit.cli.params_cmd import _frames_images, _render_translucent, _render_wrinkles
from prtkit.params.paramfile import load_params
from prtkit.params.translucency import adhoc_model
from prtkit.render.output import labelled_row, write_png


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("translucency", type=Path)
    ap.add_argument("wrinkles", type=Path)
    ap.add_argument("--out", type=Path, default=Path("docs/gallery"))
    ap.add_argument("--size", type=int, default=240)
    a = ap.parse_args()
    fitted = load_params(a.translucency)
    adhoc = adhoc_model(fitted.metadata["material"]["name"], fitted.order, fitted.thickness_mm)
    s = a.size
    shots = [(adhoc, "bunny", 1.0, "bunny, ad-hoc"), (fitted, "bunny", 1.0, "bunny, fitted"),
             (fitted, "bunny", 0.4, "bunny, fitted, thickness x0.4"),
             (fitted, "leaf", 1.0, "leaf, fitted"), (fitted, "leaf", 3.0, "leaf, fitted, thickness x3")]
    frames = []
    for model, mesh, scale, _ in shots:
        cam = (0.0, 10.0) if mesh == "bunny" else (200.0, -35.0)
        frames.append(_render_translucent(model, mesh, None, scale, None, 1, *cam, s, s, 4)[0])
    imgs = [_frames_images([f], None)[0] for f in frames]       # each its own exposure
    write_png(a.out / "params_translucency.png", labelled_row(imgs, [x[3] for x in shots]))
    tex = load_params(a.wrinkles)
    amps = [0.0, 0.1, 0.2, 0.3]
    fr = [_render_wrinkles(tex, A * tex.amplitude_max / 0.3, 6, 1, 0.0, 5.0, s, s, 4)[0] for A in amps]
    from prtkit.render.tonemap import auto_exposure

    exposure = min(auto_exposure(i, al) for i, al in fr)          # one exposure: deeper is darker
    imgs = _frames_images(fr, exposure)
    write_png(a.out / "params_wrinkles.png", labelled_row(imgs, [f"amplitude {A:g}" for A in amps]))
    print("wrote", a.out / "params_translucency.png", a.out / "params_wrinkles.png")


if __name__ == "__main__":
    main()
