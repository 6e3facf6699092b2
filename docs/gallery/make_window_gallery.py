"""docs/gallery/window_exit_criterion_bunny.png: the demo's bunny under Uffizi (turned as in the demo) with no
window, the reconstruction criterion (the light itself non-negative) and the exit-radiance criterion (every
relit sample non-negative; docs/lighting.md, "Windowing for relighting"), at the exposure of the first.

    .venv/bin/python docs/gallery/make_window_gallery.py
"""

from pathlib import Path

import numpy as np

from prtkit.bake import BakeSettings, bake
from prtkit.scene import demo_scene
from prtkit.lighting import bundled_probe, load_probe
from prtkit.lighting.relighting import relighting_coeffs
from prtkit.render.relight import exit_radiance, rotation_matrix
from prtkit.render.background import probe_environment, rotated
from prtkit.render.camera import orbit
from prtkit.render.renderer import View
from prtkit.render.tonemap import auto_exposure, to_uint8, tonemap
from prtkit.render.output import labelled_row, write_png
from prtkit.render.window_transfer import window_transfer
prt = bake(demo_scene(), BakeSettings(order=6, rays=256, mode="interreflected", bounces=2, seed=0))
probe = load_probe(bundled_probe("uffizi"))
R = rotation_matrix((-60.0, 0.0, 0.0))
n = 35947
v = prt.positions[:n]
lo, hi = v.min(0), v.max(0)
pad = 0.25 * (hi - lo) * np.array([1.0, 0.0, 1.0])
cam = orbit(25.0, 18.0, bounds=np.stack([lo - pad, hi + pad]), width=300, height=300)
view = View(prt, cam, spp=2)
env = rotated(probe_environment(probe), R)
lights = {"none": relighting_coeffs(probe, 6, "none"), "old auto (light >= 0)": relighting_coeffs(probe, 6),
          "new auto (exit >= 0)": relighting_coeffs(probe, 6, transfer=window_transfer(prt), rotations=[R])}
hdr = {k: view.shade(exit_radiance(prt, L, rotation=R), env) for k, L in lights.items()}
stops = auto_exposure(hdr["none"], view.alpha)
row = labelled_row([to_uint8(tonemap(h, stops, "filmic")) for h in hdr.values()], list(hdr))
write_png(Path(__file__).with_name("window_exit_criterion_bunny.png"), row)
