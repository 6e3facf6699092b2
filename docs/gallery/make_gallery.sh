#!/usr/bin/env bash
# Rebuild the pictures of docs/gallery.md from a fresh `prtkit demo` (about 1-2 minutes on 2 cores).
set -euo pipefail
cd "$(dirname "$0")"
PRTKIT=${PRTKIT:-../../.venv/bin/prtkit}
PYTHON=${PYTHON:-../../.venv/bin/python}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$PRTKIT" demo -o "$work/demo"
cp "$work/demo/side_by_side.png" demo_side_by_side.png
cp "$work/demo/bounces.png" demo_bounces.png
# The lighting turntable, small enough for a web page.
"$PRTKIT" render "$work/demo/demo.prt" --light uffizi --rotate -60,0,0 --camera 25,18,0.5 --width 180 --height 144 \
    --spp 4 --turntable 20 --fps 8 -o turntable.gif
# The same bake under another probe, from another side, with a sun added.
"$PRTKIT" render "$work/demo/demo.prt" --light grace --rotate 200,0,0 --camera -50,30,0.5 --width 480 \
    --height 360 --spp 8 -o grace_probe.png
"$PRTKIT" render "$work/demo/demo.prt" --light sun:-0.6,0.7,0.4:3,2.8,2.5+sky:0.05,0.07,0.12 --camera 25,25,0.5 \
    --width 480 --height 360 --spp 8 --background black -o sun_and_sky.png
# A texel bake: Spot (Keenan Crane's cow, CC0) with its texture as albedo, 256x256 texels, one bounce.
"$PRTKIT" bake ../../../shared/data/meshes/spot_triangulated.obj --texels 256x256 --rays 512 --bounces 1 \
    -o "$work/spot.prt"
"$PRTKIT" render "$work/spot.prt" --light uffizi --rotate 90,0,0 --camera 150,15 --width 480 --height 360 \
    --spp 8 -o spot_texels.png
# The sky through a day and the sun split (docs/sky.md): an order-10 bake with its bounce part.
"$PRTKIT" bake demo --order 10 --rays 2048 --bounces 1 -o "$work/demo10.prt"
"$PRTKIT" render "$work/demo10.prt" --light "daylight:lat=48.14,lon=11.58,turbidity=3" --sun-split \
    --time-lapse 2026-06-21T03:00/2026-06-21T19:30/12 --width 240 --height 180 --spp 4 --camera 30,25 \
    -o sky_time_lapse.gif
"$PYTHON" -c "
import numpy as np; from PIL import Image, ImageSequence
fr = [np.asarray(f.convert('RGB')) for f in ImageSequence.Iterator(Image.open('sky_time_lapse.gif'))]
Image.fromarray(np.concatenate([np.concatenate(fr[i:i + 4], 1) for i in (0, 4, 8)], 0)).save(
    'sky_time_lapse_sheet.png', optimize=True)"
"$PYTHON" make_sun_split.py "$work/demo10.prt" sun_split_quarry.png
ls -l ./*.png ./*.gif
