"""Parameterised models in the viewer (`prtkit view X.prtp`): how long the page takes to remake every vertex's
lobes when the slider moves, against prtkit's CPU path (NumPy) making the same transfer in the same run, and the
frame time; headless Chromium (software WebGL2 on SwiftShader: CPU figures, not a GPU's).

Models: tests/data/params (the fitted skin 1 translucency, order 6, on the bunny, 1000 mm per unit; the fitted
32x32 wrinkle texture on the forehead, 6 wrinkles).

Run: .venv/bin/python benchmarks/params_viewer_bench.py [--sets 10]
     .venv/bin/python benchmarks/params_viewer_bench.py --picture docs/gallery/params_viewer.png
(needs node, chromium and viewer/node_modules: make browser-deps). --picture writes the gallery picture: the page,
with its info line, for the bunny at thickness scale 0.4 and 3 and the wrinkles at amplitude 0.3.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
DATA = REPO / "tests" / "data" / "params"

BENCH_JS = """
const v = window.prtViewer.viewer, [lo, hi] = v.range;
let s = 0;
for (let i = 0; i < SETS; i++) { v.setValue(lo + (hi - lo) * (i + 0.5) / SETS); s += v.lobes.updateMs; }
v.renderOnce(); v.renderOnce();
return {updateMs: s / SETS, frameMs: v.benchFrames(5), vertices: v.params.nVertices};
"""

# the compression drive: each time step blends the skinned forehead's keyframes (positions, amplitudes) and remakes
# the lobes from per-vertex amplitudes
BENCH_COMPRESS_JS = """
const v = window.prtViewer.viewer;
v.setDrive('compression');
let s = 0;
for (let i = 0; i < SETS; i++) { const t0 = performance.now(); v.setTime((i + 0.5) / SETS); s += performance.now() - t0; }
v.renderOnce(); v.renderOnce();
return {updateMs: s / SETS, frameMs: v.benchFrames(5), vertices: v.params.nVertices};
"""


def _drive(payload, steps, width=640, height=400, query=""):
    from prtkit.viewer import make_server

    srv = make_server(payload)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    with tempfile.TemporaryDirectory() as tmp:
        spec = {"url": f"http://127.0.0.1:{srv.server_address[1]}/{query}", "width": width, "height": height,
                "timeoutMs": 590000, "steps": steps}
        sp, op = Path(tmp) / "spec.json", Path(tmp) / "out.json"
        sp.write_text(json.dumps(spec))
        r = subprocess.run(["node", str(REPO / "tests" / "viewer" / "drive.mjs"), str(sp), str(op)],
                           capture_output=True, text=True, timeout=900)
        srv.shutdown()
        if r.returncode != 0 or not op.exists():
            raise SystemExit(f"drive.mjs failed: {r.stderr[-2000:]}")
        return json.loads(op.read_text())["results"]


def _payloads():
    from prtkit.cli.params_cmd import params_view_payload
    from prtkit.render.params import WrinkleDrive

    return {"translucency": params_view_payload(DATA / "skin1_fitted.prtp", "bunny", None, None, 6, []),
            "wrinkles": params_view_payload(DATA / "wrinkles_fitted.prtp", "bunny", None, None, 6, []),
            "compression": params_view_payload(DATA / "wrinkles_fitted.prtp", "bunny", None, None, 6, [],
                                               drive=WrinkleDrive(amplitude_from="compression"))}


def _cpu_ms(kind, sets):
    """Milliseconds prtkit's NumPy path takes to make every vertex's lobes once, the page's work: the table
    interpolation (`TranslucencyModel.lobes`) or the bilinear lookup (`WrinkleTexture.lookup`) and the lobe axes
    (`lobe_axes`); the shading itself is the GPU's on the page."""
    from prtkit.cli.params_cmd import translucent_inputs
    from prtkit.params.paramfile import load_params
    from prtkit.params.wrinkles import lobe_axes
    from prtkit.render.params import wrinkle_scene

    if kind == "translucency":
        model = load_params(DATA / "skin1_fitted.prtp")
        d = translucent_inputs("bunny", None, None)[3]
        run = lambda s: model.lobes(d * s)                                         # noqa: E731
        values = np.geomspace(0.1, 10, sets)
    else:
        tex = load_params(DATA / "wrinkles_fitted.prtp")
        sc = wrinkle_scene(6)
        run = lambda a: lobe_axes(tex.lookup(sc.phase, a * sc.falloff)[1])        # noqa: E731
        values = np.linspace(0, tex.amplitude_max, sets)
    t0 = time.perf_counter()
    for x in values:
        run(x)
    return 1000 * (time.perf_counter() - t0) / sets


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sets", type=int, default=10)
    ap.add_argument("--picture", default=None)
    args = ap.parse_args()
    if args.picture:
        return picture(Path(args.picture))
    payloads = _payloads()
    print(f"params viewer benchmark: load average {os.getloadavg()[0]:.1f}, canvas 640x400, {args.sets} slider sets")
    for kind, p in payloads.items():
        js = BENCH_COMPRESS_JS if kind == "compression" else BENCH_JS
        res = _drive(p, [{"eval": js.replace("SETS", str(args.sets))}])[0]
        if "evalError" in res:
            raise SystemExit(res["evalError"])
        cpu = _cpu_ms("wrinkles" if kind == "compression" else kind, args.sets)
        print(f"  {kind}: {res['vertices']:,} vertices; lobes remade on the page {res['updateMs']:.1f} ms per slider "
              f"move, prtkit NumPy lobes {cpu:.1f} ms (page / NumPy {res['updateMs'] / cpu:.2f}x); "
              f"frame {res['frameMs']:.1f} ms")


def picture(out: Path) -> None:
    """Four screenshots of the page side by side: bunny at thickness scale 0.4 and 3, wrinkles at 0.3, and the
    wrinkles driven by the skinned forehead's compression with its brow raised the most (t = 0.5)."""
    from PIL import Image

    payloads = _payloads()
    shots = []
    with tempfile.TemporaryDirectory() as tmp:
        for kind, value, exposure in (("translucency", 0.4, 1.0), ("translucency", 3.0, 1.0), ("wrinkles", 0.3, -0.5),
                                      ("compression", 0.3, -0.5)):
            shot = Path(tmp) / f"{kind}{value}.png"
            js = ("document.getElementById('panel').style.display = 'none';"     # the picture, not the controls
                  + ("window.prtViewer.viewer.setTime(0.5);" if kind == "compression" else "")
                  + "await new Promise((r) => setTimeout(r, 300)); return 0;")
            drive = "&drive=compression" if kind == "compression" else ""
            _drive(payloads[kind], [{"eval": js}, {"screenshot": str(shot)}], 520, 420,
                   f"?value={value}&exposure={exposure}{drive}")
            shots.append(Image.open(shot).convert("RGB"))
    canvas = Image.new("RGB", (sum(s.width for s in shots), max(s.height for s in shots)), (17, 17, 17))
    x = 0
    for s in shots:
        canvas.paste(s, (x, 0))
        x += s.width
    out.parent.mkdir(parents=True, exist_ok=True)
    canvas.save(out, optimize=True)
    print(f"wrote {out} ({out.stat().st_size / 1024:.0f} KiB)")


if __name__ == "__main__":
    main()
