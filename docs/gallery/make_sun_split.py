"""The gallery's sun-split picture: PRT of the whole quarry probe vs the sun split, at orders 4 and 10.

    .venv/bin/python docs/gallery/make_sun_split.py BAKE.prt OUT.png   (BAKE: `prtkit bake demo -n 10 -b 1`)
"""

import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
from PIL import Image

from prtkit.io.prtfile import load_prt
from prtkit.lighting import load_probe, project_probe
from prtkit.lighting.sundisk import remove_sun
from prtkit.render.background import probe_environment
from prtkit.render.camera import orbit
from prtkit.render.output import labelled_row
from prtkit.render.renderer import View
from prtkit.render.source import radiance_of
from prtkit.render.sunsplit import split_image
from prtkit.render.tonemap import auto_exposure, to_uint8, tonemap

REPO = Path(__file__).resolve().parents[2]
prt = load_prt(sys.argv[1])
probe = load_probe(REPO / "tests" / "data" / "probes" / "quarry_01_1k.hdr")
cut, sun = remove_sun(probe)
v = np.asarray(prt.mesh_vertices)
y = v[:, 1]
bunny = v[y > y.min() + 1e-3]
cam = orbit(200.0, 22.0, distance=None, bounds=(bunny.min(0) - 0.6 * np.ptp(bunny, 0), bunny.max(0)), width=300,
            height=240)
view = View(prt, cam, spp=4)
env = probe_environment(probe)
images, labels = [], []
for order in (4, 10):
    m = order * order
    sub = replace(prt, order=order, transfer=prt.transfer[:, :, :m], bounces=prt.bounces[:, :, :, :m])
    images.append(view.shade(radiance_of(sub, project_probe(probe, order)), env))
    labels.append(f"PRT alone, order {order}")
    images.append(split_image(sub, view, project_probe(cut, order), sun.direction, sun.irradiance,
                              probe_environment(cut)))
    labels.append(f"sun split, order {order}")
ev = auto_exposure(images[-1], view.alpha) - 0.7       # the sunlit ground sets the 97th percentile
row = labelled_row([to_uint8(tonemap(im, ev, "filmic")) for im in images], labels)
Image.fromarray(row).save(sys.argv[2], optimize=True)
print(sys.argv[2], row.shape)
