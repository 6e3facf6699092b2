"""Rebuild docs/gallery/prv_view_moving.png: `prtkit view room.prt --volume room.prv --object bunny.prt` in
headless Chromium (SwiftShader): a bunny lit from a PRV fitted to the living room's volume, out in the courtyard
and inside the house, as page screenshots side by side. With `--control-points`, docs/gallery/
prv_control_points.png instead: the same two views with the panel's "show control points" on, level 0 (left)
and level 1 (right).

    .venv/bin/python docs/gallery/make_prv_view.py [--control-points]  (needs node, chromium, viewer/node_modules)
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
#: The object's centre out in the courtyard and inside the house (tests/viewer/test_volume_view.py), and where
#: the camera stands from it.
PLACES = [((0.0, 1.5, 10.0), (0.9, 0.9, -2.8)), ((0.3, 1.5, 0.0), (0.9, 0.7, 2.6))]


def main(control_points: bool = False):
    from PIL import Image

    sys.path.insert(0, str(REPO / "benchmarks"))
    from volume_glsl_bench import bake_room

    from prtkit.viewer import build_payload, make_server
    from prtkit.viewer.payload_prv import add_prv
    from prtkit.viewer.probes import analytic_sky
    from prtkit.volume.prv import fit_prv

    prt, vol, obj = bake_room()
    prv = fit_prv(vol.samples, levels=2, coarse=2, threshold=0.02, progress=False)
    p = build_payload(prt, name="room.prt", probes=[analytic_sky(3)], compress=False, show_progress=False)
    add_prv(p, prv, obj, name="bunny.prt", start=PLACES[0][0], scale=0.15, volume_name="room.prv")
    srv = make_server(p)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        steps = []
        for i, (c, off) in enumerate(PLACES):
            eye = [a + b for a, b in zip(c, off)]
            show = ""
            if control_points:       # level i's toggle, the other level's off
                show = "document.getElementById('info').style.display = 'none'; " + "".join(
                    f"m.controlPoints[{k}].visible = {'true' if k == i else 'false'}; " for k in range(2))
                if i == 0:
                    eye = [a + 1.6 * b for a, b in zip(c, off)]
            steps += [{"eval": f"const v = window.prtViewer.viewer, m = window.prtViewer.volume; "
                               f"document.getElementById('panel').style.display = 'none'; await v.setProbe('sky'); "
                               f"m.setPosition({list(c)}); {show}v.setCamera({eye}, {list(c)}, [0, 1, 0], 40); "
                               f"v.renderOnce(); return 0;"},
                      {"screenshot": str(tmp / f"shot{i}.png")}]
        spec = tmp / "spec.json"
        spec.write_text(json.dumps({"url": f"http://127.0.0.1:{srv.server_address[1]}/", "width": 480,
                                    "height": 360, "timeoutMs": 300000, "steps": steps}))
        subprocess.run(["node", str(REPO / "tests/viewer/drive.mjs"), str(spec), str(tmp / "out.json")], check=True)
        shots = [Image.open(tmp / f"shot{i}.png").convert("RGB") for i in range(len(PLACES))]
        out = Image.new("RGB", (sum(s.width for s in shots), shots[0].height))
        x = 0
        for s in shots:
            out.paste(s, (x, 0))
            x += s.width
        dest = REPO / "docs" / "gallery" / ("prv_control_points.png" if control_points else "prv_view_moving.png")
        out.save(dest, optimize=True)
        print(f"wrote {dest} ({dest.stat().st_size // 1024} kB)")
    srv.shutdown()


if __name__ == "__main__":
    main(control_points="--control-points" in sys.argv[1:])
