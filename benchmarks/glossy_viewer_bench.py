"""Glossy viewer benchmark: frame time and light-change cost of a matrix bake in headless Chromium (software
WebGL2, SwiftShader; no GPU), with baselines measured in the same page run (docs/glossy.md, "Viewer").

Case: the glossy bunny of tests/data on a floor (prtkit.bake.matrix, shadowed, order 3 -> 6), CPCA 16 x 4 and
32 x 8 matrices per cluster.
- frame: the glossy set (per vertex: SH of n and R, (1 + N) n_out^2 constant fetches) against the same bake's
  diffuse-only set (its Lambert term as a transfer vector, the diffuse shader) and an empty frame;
- light change (CPU in the page): the glossy cluster constants M_k l, B_kj l against a baseline page without
  PRT compression, relighting every vertex's uncompressed matrices T_p l (n c n_out^2 n_in^2 MACs in JS).

Run: .venv/bin/python benchmarks/glossy_viewer_bench.py   (needs node, chromium, viewer/node_modules)
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
CANVAS = (640, 480)
#: After viewer_bench.SET_TIMINGS_JS: the per-vertex baseline of a light change.
BENCH_JS = """
// baseline: T_p l for every vertex from the uncompressed matrices (what a page without CPCA does per light)
const T = new Float32Array(await (await fetch('/data/bench/full.bin')).arrayBuffer());
const n = v.manifest.nVertices, ni = v.manifest.order ** 2, no = v.manifest.orderOut ** 2, c = CHANNELS;
const Lin = new Float32Array(n * no * 3), L = v.light;
const t0 = performance.now();
for (let r = 0; r < REPS; r++) {
  for (let p = 0; p < n; p++) for (let k = 0; k < 3; k++) {
    const ch = c === 3 ? k : 0;
    for (let o = 0; o < no; o++) {
      const row = ((p * c + ch) * no + o) * ni;
      let acc = 0;
      for (let i = 0; i < ni; i++) acc += T[row + i] * L[3 * i + k];
      Lin[(p * no + o) * 3 + k] = acc;
    }
  }
}
out.perVertexMatrixRelightMs = (performance.now() - t0) / REPS;
return out;
"""


def main():
    sys.path.insert(0, str(REPO / "benchmarks"))
    from viewer_bench import SET_TIMINGS_JS

    from prtkit.compress.matrices import compress_matrices
    from prtkit.viewer import build_payload, make_server
    from prtkit.viewer.probes import probe_from_file

    sys.path.insert(0, str(REPO / "tests" / "viewer"))
    data = glossy_bunny()
    probes = [probe_from_file(REPO / "tests/data/probes/uffizi_latlong_256x128.hdr", 3, "uffizi", "uffizi")]
    print(f"glossy viewer benchmark: headless Chromium, software WebGL2 (SwiftShader, no GPU), canvas "
          f"{CANVAS[0]}x{CANVAS[1]}; {data.n_samples:,} vertices, order {data.order} -> {data.order_out}, "
          f"{data.n_channels} channel(s); load {os.getloadavg()[0]:.1f}")
    for K, N in ((16, 4), (32, 8)):
        comp = compress_matrices(data, clusters=K, vectors=N)
        payload = build_payload(comp, name="bench.prtmc", probes=probes, show_progress=False)
        payload.blobs["bench/full.bin"] = np.ascontiguousarray(data.transfer, np.float32).tobytes()
        srv = make_server(payload)
        threading.Thread(target=srv.serve_forever, daemon=True).start()
        js = (SET_TIMINGS_JS.replace("SET_IDS", "['glossy', 'total']") + BENCH_JS)
        js = (js.replace("FRAMES", "20").replace("LIGHTS", "20").replace("REPS", "5")
              .replace("CHANNELS", str(data.n_channels)))
        with tempfile.TemporaryDirectory() as tmp:
            spec = Path(tmp) / "spec.json"
            spec.write_text(json.dumps({"url": f"http://127.0.0.1:{srv.server_address[1]}/?exposure=0",
                                        "width": CANVAS[0], "height": CANVAS[1], "timeoutMs": 590000,
                                        "steps": [{"eval": js}]}))
            t0 = time.perf_counter()
            r = subprocess.run(["node", str(REPO / "tests/viewer/drive.mjs"), str(spec), str(Path(tmp) / "o.json")],
                               capture_output=True, text=True, timeout=900)
            wall = time.perf_counter() - t0
            srv.shutdown()
            srv.server_close()
            if r.returncode != 0:
                raise SystemExit(f"drive.mjs failed: {r.stderr[-2000:]}")
            res = json.loads((Path(tmp) / "o.json").read_text())["results"][0]
        if "evalError" in res:
            raise SystemExit(res["evalError"])
        g, d = res["glossy"], res["total"]
        glossy_bytes = sum(len(payload.blobs[x["url"]]) for x in next(
            s for s in payload.manifest["sets"] if s["id"] == "glossy").values() if isinstance(x, dict) and "url" in x)
        print(f"\nK {K} x N {N} (rel. RMS {100 * comp.metadata['compression']['rel_rms']:.2f}%, glossy set "
              f"{glossy_bytes / 2**20:.2f} MiB against {data.transfer.nbytes / 2**20:.2f} MiB of matrices; "
              f"page run {wall:.1f} s)")
        print(f"  frame (synced): glossy {g['frameMs']:.1f} ms, diffuse-only {d['frameMs']:.1f} ms, empty "
              f"{g['emptyFrameMs']:.1f} ms; mesh pass glossy {g['meshPassMs']:.1f} ms vs diffuse "
              f"{d['meshPassMs']:.1f} ms ({g['meshPassMs'] / max(d['meshPassMs'], 1e-3):.1f}x)")
        print(f"  light change, CPU in the page: glossy cluster constants {g['lightChangeCpuMs']:.2f} ms; "
              f"baseline per-vertex T_p l {res['perVertexMatrixRelightMs']:.1f} ms "
              f"({res['perVertexMatrixRelightMs'] / max(g['lightChangeCpuMs'], 1e-3):.0f}x); diffuse set "
              f"{d['lightChangeCpuMs']:.3f} ms")


def glossy_bunny():
    """The fixture of tests/viewer/test_glossy_browser.py (bunny Phong 8 with Fresnel on a Lambertian floor)."""
    from conftest import make_glossy_bunny

    from prtkit.scene.brdf import BRDF

    return make_glossy_bunny(REPO / "tests/data/meshes/bunny.ply", BRDF("phong", 8.0, 0.5, fresnel=True))


if __name__ == "__main__":
    main()
