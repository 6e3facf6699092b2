"""Viewer benchmark: frame time, per-light-change CPU cost and bytes sent, in headless Chromium (software
WebGL2, SwiftShader), for the real bunny (1,839 vertices) and a one-million-vertex mesh.

Baselines measured in the same run:
- frame time and bytes: the uncompressed transfer (data texture, 3 * order**2 floats per vertex) against the
  compressed form (cluster id + N weights per vertex, per-cluster constants);
- light change: relighting every vertex on the CPU in the page (the dot product per vertex, what a page without
  PRT shaders would do) against the talk's per-cluster constants (M_k . L, B_kj . L).

Run: .venv/bin/python benchmarks/viewer_bench.py [--quick]   (needs node, chromium, viewer/node_modules)
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
DATA = REPO.parent / "shared" / "data"
sys.path.insert(0, str(REPO / "tests" / "viewer"))

CANVAS = (640, 480)
#: Per transfer set: synced frame, empty frame, mesh pass, light change (CPU only, and with a frame); the page
#: script of both viewer benchmarks (benchmarks/glossy_viewer_bench.py too), SET_IDS a JS array of set ids.
SET_TIMINGS_JS = """
const v = window.prtViewer.viewer;
v.bgMesh.visible = false;
const out = {};
for (const id of SET_IDS) {
  await v.setSet(id);
  v.setOrbit(30, 20, v.framingDistance());
  v.renderOnce();
  const frame = v.benchFrames(FRAMES);
  v.prtMesh.visible = false;
  const empty = v.benchFrames(FRAMES);
  v.prtMesh.visible = true;
  const lc = v.benchLightChange(LIGHTS);
  const tc = performance.now();
  for (let i = 0; i < 200; i++) v.lightChanged();
  const cpuMs = (performance.now() - tc) / 200;
  out[id] = {frameMs: frame, emptyFrameMs: empty, meshPassMs: frame - empty, lightChangeCpuMs: cpuMs,
             lightChangeWithFrameMs: lc.withFrameMs, gpuBytes: v.stats.gpuBytes};
}
"""
BENCH_JS = SET_TIMINGS_JS.replace("SET_IDS", "['compressed', 'total']") + """
// baseline: relight every vertex on the CPU from the full transfer (n x c x n2 dot products), per light change
const set = v.manifest.sets.find(s => s.id === 'total');
const T = new Float32Array(await (await fetch(new URL(set.transfer.url, v.loader.base))).arrayBuffer());
const n = v.manifest.nVertices, S4 = 4 * set.texelsPerVertex, n2 = v.manifest.order ** 2, c = set.channels;
const rgb = new Float32Array(3 * n);
const L = v.light;
const t0 = performance.now();
const reps = REPS;
for (let r = 0; r < reps; r++) {
  for (let p = 0; p < n; p++) {
    const o = p * S4;
    for (let k = 0; k < 3; k++) {
      const b = o + (c === 3 ? k * n2 : 0);
      let acc = 0;
      for (let i = 0; i < n2; i++) acc += T[b + i] * L[3 * i + k];
      rgb[3 * p + k] = acc;
    }
  }
}
out.cpuPerVertexRelightMs = (performance.now() - t0) / reps;
out.bytesDefaultView = v.loader.bytes - T.byteLength;   // geometry + probes + both sets as loaded above
out.software = true;
return out;
"""


def terrain(n_side: int):
    """An n_side x n_side displaced height field (n_side**2 vertices): a mesh of a million vertices."""
    x, z = np.meshgrid(np.linspace(-1, 1, n_side), np.linspace(-1, 1, n_side))
    y = 0.15 * np.sin(6 * x) * np.cos(5 * z) + 0.05 * np.sin(23 * x + 17 * z)
    v = np.stack([x, y, z], -1).reshape(-1, 3).astype(np.float32)
    i = np.arange(n_side * n_side).reshape(n_side, n_side)
    a, b, c, d = i[:-1, :-1], i[:-1, 1:], i[1:, :-1], i[1:, 1:]
    f = np.concatenate([np.stack([a, c, b], -1).reshape(-1, 3), np.stack([b, c, d], -1).reshape(-1, 3)])
    return v, f.astype(np.int32)


def bake_like(v, f, order=3):
    """A vertex PRTData with diffuse unshadowed transfer (the viewer's cost does not depend on the values)."""
    import trimesh

    from prtkit.io.prtfile import PRTData
    from prtkit.viewer.payload import unshadowed_transfer

    n = np.asarray(trimesh.Trimesh(v, f, process=False).vertex_normals, np.float32)
    albedo = np.full((len(v), 3), 0.7, np.float32)
    T = unshadowed_transfer(n, albedo, order, 3, True)
    return PRTData(transfer=T, order=order, sample_kind="vertices", positions=v, normals=n, albedo=albedo,
                   albedo_applied=True, mesh_vertices=v, mesh_faces=f, metadata={"mode": "unshadowed"})


def measure(name, prt, probes, frames, lights, reps, workdir: Path):
    from prtkit.compress import compress
    from prtkit.viewer import build_payload, make_server

    t0 = time.perf_counter()
    prtc = compress(prt, clusters=64, vectors=8, mode="static", show_progress=False)
    t_comp = time.perf_counter() - t0
    payload = build_payload(prt, name=name, probes=probes, compressed_form=prtc, show_progress=False)
    sizes = {s["id"]: sum(len(payload.blobs[r["url"]]) for k, r in s.items()
                          if isinstance(r, dict) and "url" in r) for s in payload.manifest["sets"]}
    geometry = sum(len(payload.blobs[r["url"]]) for r in payload.manifest["geometry"].values())
    srv = make_server(payload)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    url = f"http://127.0.0.1:{srv.server_address[1]}/?exposure=0"
    js = BENCH_JS.replace("FRAMES", str(frames)).replace("LIGHTS", str(lights)).replace("REPS", str(reps))
    spec = {"url": url, "width": CANVAS[0], "height": CANVAS[1], "timeoutMs": 590000, "steps": [{"eval": js}]}
    (workdir / "spec.json").write_text(json.dumps(spec))
    t0 = time.perf_counter()
    r = subprocess.run(["node", str(REPO / "tests/viewer/drive.mjs"), str(workdir / "spec.json"),
                        str(workdir / "out.json")], capture_output=True, text=True, timeout=900)
    wall = time.perf_counter() - t0
    srv.shutdown()
    srv.server_close()
    if r.returncode != 0:
        raise SystemExit(f"drive.mjs failed: {r.stderr[-2000:]}")
    res = json.loads((workdir / "out.json").read_text())["results"][0]
    if "evalError" in res:
        raise SystemExit(res["evalError"])
    return {"name": name, "vertices": len(prt.mesh_vertices), "triangles": len(prt.mesh_faces),
            "compress_s": t_comp, "geometry_bytes": geometry, "set_bytes": sizes, "page": res, "wall_s": wall}


def main():
    quick = "--quick" in sys.argv
    import trimesh

    from prtkit.viewer.probes import analytic_sky, probe_from_file

    probes = [probe_from_file(DATA / "probes" / "uffizi_latlong_256x128.hdr", 3, "uffizi", "uffizi"),
              analytic_sky(3)]
    m = trimesh.load(DATA / "meshes" / "bunny.ply", process=False)
    cases = [("bunny (bunny.ply)", bake_like(np.asarray(m.vertices, np.float32), np.asarray(m.faces, np.int32)),
              20, 50, 20)]
    side = 300 if quick else 1000
    v, f = terrain(side)
    cases.append((f"height field {side}x{side}", bake_like(v, f), 3, 5, 3))
    print(f"viewer benchmark: headless Chromium, software WebGL2 (SwiftShader), canvas {CANVAS[0]}x{CANVAS[1]}, "
          "order 3 RGB, CPCA 64 clusters x 8 vectors")
    with tempfile.TemporaryDirectory() as tmp:
        for name, prt, frames, lights, reps in cases:
            r = measure(name, prt, probes, frames, lights, reps, Path(tmp))
            p = r["page"]
            c, t = p["compressed"], p["total"]
            MiB = 2 ** 20
            print(f"\n{r['name']}: {r['vertices']:,} vertices, {r['triangles']:,} triangles "
                  f"(compression {r['compress_s']:.1f} s, page run {r['wall_s']:.1f} s)")
            print(f"  bytes sent: geometry {r['geometry_bytes'] / MiB:.2f} MiB + compressed set "
                  f"{r['set_bytes']['compressed'] / MiB:.2f} MiB = "
                  f"{(r['geometry_bytes'] + r['set_bytes']['compressed']) / MiB:.2f} MiB;"
                  f" uncompressed set {r['set_bytes']['total'] / MiB:.2f} MiB "
                  f"(ratio {r['set_bytes']['total'] / r['set_bytes']['compressed']:.2f}x)")
            print(f"  frame (synced, incl. tone-map pass): compressed {c['frameMs']:.1f} ms, uncompressed "
                  f"{t['frameMs']:.1f} ms; empty frame {c['emptyFrameMs']:.1f} ms")
            print(f"  mesh pass: compressed {c['meshPassMs']:.1f} ms, uncompressed {t['meshPassMs']:.1f} ms "
                  f"(uncompressed / compressed {t['meshPassMs'] / max(c['meshPassMs'], 1e-3):.2f}x)")
            print(f"  light change, CPU in page: cluster constants {c['lightChangeCpuMs']:.3f} ms, "
                  f"full-transfer uniforms {t['lightChangeCpuMs']:.3f} ms; baseline per-vertex CPU relight "
                  f"{p['cpuPerVertexRelightMs']:.2f} ms "
                  f"(baseline / constants {p['cpuPerVertexRelightMs'] / max(c['lightChangeCpuMs'], 1e-3):.0f}x)")
            print(f"  light change + synced frame: compressed {c['lightChangeWithFrameMs']:.1f} ms, "
                  f"uncompressed {t['lightChangeWithFrameMs']:.1f} ms")


if __name__ == "__main__":
    main()
