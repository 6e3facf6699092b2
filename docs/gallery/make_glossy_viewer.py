"""Rebuild docs/gallery/viewer_glossy.png: `prtkit view` of a glossy matrix bake in headless Chromium
(SwiftShader), the glossy set and the diffuse-only set of the same bake side by side, as page screenshots.

    .venv/bin/python docs/gallery/make_glossy_viewer.py      (needs node, chromium, viewer/node_modules)
"""

from __future__ import annotations

import json
import subprocess
import tempfile
import threading
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]


def main():
    import sys

    from PIL import Image

    sys.path.insert(0, str(REPO / "tests" / "viewer"))
    from conftest import make_glossy_bunny

    from prtkit.compress.matrices import compress_matrices
    from prtkit.scene.brdf import BRDF
    from prtkit.viewer import build_payload, make_server, viewer_probes

    data = make_glossy_bunny(REPO / "tests/data/meshes/bunny.ply", BRDF("phong", 10.0, 0.35, fresnel=True),
                             rays=1024, bounces=1, albedo=(0.55, 0.4, 0.28), floor_divisions=24)
    comp = compress_matrices(data, clusters=32, vectors=8)
    payload = build_payload(comp, name="glossy_bunny.prtmc", probes=viewer_probes(3), show_progress=False)
    srv = make_server(payload)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        steps = []
        for set_id in ("glossy", "total"):
            steps += [{"eval": f"""const v = window.prtViewer.viewer; await v.setProbe('uffizi');
await v.setSet('{set_id}'); v.setLightRotation([0.5, 0, 0.866, 0, 1, 0, -0.866, 0, 0.5]);
v.setOrbit(35, 15, 0.42 * v.framingDistance()); v.renderOnce(); return 0;"""},
                      {"screenshot": str(tmp / f"{set_id}.png")}]
        spec = tmp / "spec.json"
        spec.write_text(json.dumps({"url": f"http://127.0.0.1:{srv.server_address[1]}/", "width": 720,
                                    "height": 540, "steps": steps}))
        r = subprocess.run(["node", str(REPO / "tests/viewer/drive.mjs"), str(spec), str(tmp / "out.json")],
                           capture_output=True, text=True, timeout=600)
        srv.shutdown()
        if r.returncode != 0:
            raise SystemExit(r.stderr[-2000:])
        imgs = [Image.open(tmp / f"{s}.png").convert("RGB") for s in ("glossy", "total")]
        w, h = imgs[0].size
        sheet = Image.new("RGB", (2 * w, h))
        for i, im in enumerate(imgs):
            sheet.paste(im, (i * w, 0))
        sheet = sheet.resize((2 * w * 3 // 4, h * 3 // 4), Image.LANCZOS)
        out = REPO / "docs/gallery/viewer_glossy.png"
        sheet.save(out, optimize=True)
        print(f"wrote {out} ({out.stat().st_size / 1024:.0f} KiB); CPCA rel. RMS "
              f"{100 * comp.metadata['compression']['rel_rms']:.2f}%")


if __name__ == "__main__":
    main()
