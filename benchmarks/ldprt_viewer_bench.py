"""LDPRT in the viewer: frame cost of full evaluation against the light-specialised tables, in headless Chromium
(software WebGL2 on SwiftShader: CPU figures, not a GPU's), and the per-light-change table fill. The tables are
timed both ways in the same page: filtered by the texture unit (float32 LINEAR, OES_texture_float_linear) and by
four texelFetch and mixes (the fallback); bands 0-1 are in closed form in both.

The model is a dense sphere (`--subdivisions 7`: 163,842 vertices) rigged by `procedural_bend` and posed half-way
through its bend, RGB, order 6, 3 lobes with random axes and coefficients (the shader's cost does not depend on the
values). The canvas is small (160 x 120) so that the vertex shader, where the lobes are shaded, dominates the
frame. Baseline in the same page: the same frame with the mesh hidden (what the frame costs without LDPRT).

Run: .venv/bin/python benchmarks/ldprt_viewer_bench.py [--subdivisions 7] [--lobes 3] [--frames 20] [--per-lobe]
     .venv/bin/python benchmarks/ldprt_viewer_bench.py --picture docs/gallery/ldprt_viewer_fox.png
(needs node, chromium and viewer/node_modules: make browser-deps). --picture instead writes the gallery picture:
the page playing the Fox (tests/data/scenes/Fox.glb; shadowed bake, 256 rays, 3 lobes) at Walk 0.5 s, beside
`prtkit render`'s frame of the same pose.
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
DATA = REPO / "tests" / "data"

BENCH_JS = """
const v = window.prtViewer.viewer;
v.bgMesh.visible = false;
v.setAnimation('bend'); v.setTime(0.5);
v.setOrbit(30, 20, v.framingDistance());
const out = {};
const runs = [['full', 'auto'], ['latlong', 'hardware'], ['cube', 'hardware'], ['latlong', 'manual'], ['cube', 'manual']];
out.floatLinear = !!v.stage.renderer.getContext().getExtension('OES_texture_float_linear');
for (const rep of [0, 1]) for (const [e, f] of runs) {
  if (f === 'hardware' && !out.floatLinear) continue;
  v.setEvaluation(e); v.setFilter(f);
  v.renderOnce(); v.renderOnce();
  const ms = v.benchFrames(FRAMES);
  const key = e === 'full' ? e : `${e}-${f}`;
  (out[key] = out[key] || []).push(ms);
}
v.setFilter('auto');
v.mesh.visible = false;
out.empty = [v.benchFrames(FRAMES)];
v.mesh.visible = true;
const fills = {};
for (const e of ['latlong', 'cube']) {
  v.setEvaluation(e);
  let s = 0;
  for (let i = 0; i < 50; i++) { v.setLightRotation([Math.cos(i), 0, Math.sin(i), 0, 1, 0, -Math.sin(i), 0, Math.cos(i)]); s += v.tableFillMs; }
  fills[e] = s / 50;
}
out.fills = fills;
out.renderer = (() => { const gl = v.stage.renderer.getContext(); const d = gl.getExtension('WEBGL_debug_renderer_info');
  return d ? gl.getParameter(d.UNMASKED_RENDERER_WEBGL) : 'unknown'; })();
return out;
"""


def dense_model(subdivisions: int, lobes: int, order: int = 6, seed: int = 0):
    """An LDPRTData on a bend-rigged sphere with random lobes (RGB)."""
    from prtkit.ldprt.model import LDPRTData
    from prtkit.ldprt.skinning import procedural_bend
    from prtkit.scene.shapes import sphere_mesh

    v, f, _ = sphere_mesh(1.0, subdivisions)
    v = v.astype(np.float32)
    n = v / np.linalg.norm(v, axis=1, keepdims=True)
    t = np.cross(n, [0.0, 1.0, 0.0])
    t[np.linalg.norm(t, axis=1) < 1e-6] = [1.0, 0, 0]
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    rng = np.random.default_rng(seed)
    axes = rng.normal(size=(len(v), lobes, 3))
    axes[..., 2] = np.abs(axes[..., 2])
    axes /= np.linalg.norm(axes, axis=-1, keepdims=True)
    zh = (rng.normal(size=(len(v), lobes, 3, order)) * np.exp(-0.5 * np.arange(order))).astype(np.float16)
    skin = procedural_bend(v, f, 60.0).skin
    return LDPRTData(order=order, sample_kind="vertices", axes=axes.astype(np.float16), zh=zh, positions=v,
                     normals=n.astype(np.float32), albedo=np.full((len(v), 3), 0.8, np.float32), mesh_vertices=v,
                     mesh_faces=f.astype(np.int32), vertex_normals=n.astype(np.float32),
                     vertex_tangents=t.astype(np.float32), skin=skin)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--subdivisions", type=int, default=7)
    ap.add_argument("--lobes", type=int, default=3)
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--picture", default=None)
    ap.add_argument("--per-lobe", action="store_true",
                    help="time 1-lobe and 3-lobe models and print the cost of one lobe per path (shared costs cancel)")
    args = ap.parse_args()
    if args.picture:
        return picture(Path(args.picture))
    if args.per_lobe:
        return per_lobe(args)
    model = dense_model(args.subdivisions, args.lobes)
    best, res, wall = measure(model, args.frames)
    keys = list(best)
    load = os.getloadavg()[0]
    print(f"LDPRT viewer benchmark: {len(model.mesh_vertices):,} vertices, RGB, order 6, {args.lobes} lobes, "
          f"skinned (2 joints), canvas 160x120; {res['renderer']}; OES_texture_float_linear "
          f"{'yes' if res['floatLinear'] else 'no (hardware filtering not measured)'}; load average {load:.1f}; "
          f"page run {wall:.0f} s")
    print(f"  frame (synced, best of 2 x {args.frames}): " + ", ".join(f"{k} {best[k]:.1f} ms" for k in keys[:-1])
          + f"; mesh hidden {best['empty']:.1f} ms")
    e = best["empty"]
    for k in keys[1:-1]:
        print(f"  full / {k}: whole frame {best['full'] / best[k]:.2f}x, LDPRT mesh pass "
              f"{(best['full'] - e) / max(best[k] - e, 1e-9):.2f}x")
    print(f"  table fill per light change (CPU, in the page): lat-long {res['fills']['latlong']:.2f} ms, "
          f"cube {res['fills']['cube']:.2f} ms")


def measure(model, frames: int):
    """Best frame time (ms) per evaluation path of `model` in one page, the page's raw results, the wall time."""
    from prtkit.viewer import make_server
    from prtkit.viewer.payload_ldprt import build_ldprt_payload
    from prtkit.viewer.probes import probe_from_file

    probe = probe_from_file(DATA / "probes" / "uffizi_latlong_256x128.hdr", 6, "uffizi", "uffizi")
    payload = build_ldprt_payload(model, name="sphere.ldprt", probes=[probe])
    srv = make_server(payload)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    url = f"http://127.0.0.1:{srv.server_address[1]}/?exposure=0"
    spec = {"url": url, "width": 160, "height": 120, "timeoutMs": 590000,
            "steps": [{"eval": BENCH_JS.replace("FRAMES", str(frames))}]}
    with tempfile.TemporaryDirectory() as tmp:
        sp, op = Path(tmp) / "spec.json", Path(tmp) / "out.json"
        sp.write_text(json.dumps(spec))
        t0 = time.perf_counter()
        r = subprocess.run(["node", str(REPO / "tests" / "viewer" / "drive.mjs"), str(sp), str(op)],
                           capture_output=True, text=True, timeout=900)
        wall = time.perf_counter() - t0
        srv.shutdown()
        if r.returncode != 0 or not op.exists():
            raise SystemExit(f"drive.mjs failed: {r.stderr[-2000:]}")
        res = json.loads(op.read_text())["results"][0]
    if "evalError" in res:
        raise SystemExit(res["evalError"])
    keys = [k for k in ("full", "latlong-hardware", "cube-hardware", "latlong-manual", "cube-manual", "empty")
            if k in res]
    return {k: min(res[k]) for k in keys}, res, wall


def per_lobe(args) -> None:
    """The cost of shading one lobe: frames of a 3-lobe and a 1-lobe model on the same mesh, subtracted. What the
    two share (skinning, the frame, rasterisation) cancels, so the ratio is that of the evaluations themselves
    (per lobe: fetch its axis and ZH, turn the axis, then the full SH basis against bands 0-1 in closed form and
    one lookup per band from 2), the figure the CPU kernels are compared on."""
    m1 = dense_model(args.subdivisions, 1)
    b1, res, w1 = measure(m1, args.frames)
    b3, _, w3 = measure(dense_model(args.subdivisions, 3), args.frames)
    print(f"LDPRT viewer, per-lobe cost: {res['renderer']}; {len(m1.mesh_vertices):,} vertices, RGB, "
          f"order 6; load average {os.getloadavg()[0]:.1f}; page runs {w1:.0f} + {w3:.0f} s")
    for k in b1:
        if k != "empty":
            print(f"  {k}: 1 lobe {b1[k]:.1f} ms, 3 lobes {b3[k]:.1f} ms, per lobe {(b3[k] - b1[k]) / 2:.1f} ms")
    d_full = b3["full"] - b1["full"]
    for k in b1:
        if k not in ("full", "empty"):
            print(f"  full / {k}, per lobe: {d_full / max(b3[k] - b1[k], 1e-9):.2f}x "
                  f"(whole 3-lobe frame {b3['full'] / b3[k]:.2f}x)")


def picture(out: Path) -> None:
    """The page (tone mapped, with its panel) and prtkit render's frame of the Fox at Walk 0.5 s, side by side."""
    from PIL import Image

    from prtkit.ldprt.fit import FitSettings, fit_ldprt
    from prtkit.ldprt.gltfskin import load_skinned_mesh
    from prtkit.ldprt.skinning import bake_skinned
    from prtkit.render.camera import orbit
    from prtkit.render.ldprt import ldprt_frame
    from prtkit.render.tonemap import auto_exposure, to_uint8, tonemap
    from prtkit.viewer import make_server
    from prtkit.viewer.payload_ldprt import build_ldprt_payload
    from prtkit.viewer.probes import probe_from_file

    mesh = load_skinned_mesh(DATA / "scenes" / "Fox.glb")
    model = fit_ldprt(bake_skinned(mesh, order=6, rays=256, mode="shadowed"), FitSettings(lobes=3, regularise=True))
    model.skin = mesh.skin
    probe = probe_from_file(DATA / "probes" / "uffizi_latlong_256x128.hdr", 6, "uffizi", "uffizi")
    payload = build_ldprt_payload(model, name="Fox.ldprt", probes=[probe])
    v = np.asarray(model.mesh_vertices)
    cam = orbit(40.0, 12.0, bounds=np.stack([v.min(0), v.max(0)]), fov=35.0, width=400, height=400)
    srv = make_server(payload)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    with tempfile.TemporaryDirectory() as tmp:
        shot = Path(tmp) / "page.png"
        js = f"""const v = window.prtViewer.viewer;
v.setAnimation('Walk'); v.setTime(0.5); v.setEvaluation('latlong');
v.setCamera({cam.eye.tolist()}, {cam.target.tolist()}, {cam.up.tolist()}, {cam.fov});
v.renderOnce(); return 0;"""
        spec = {"url": f"http://127.0.0.1:{srv.server_address[1]}/?animation=Walk", "width": 960, "height": 400,
                "steps": [{"eval": js}, {"screenshot": str(shot)}]}
        sp, op = Path(tmp) / "spec.json", Path(tmp) / "out.json"
        sp.write_text(json.dumps(spec))
        r = subprocess.run(["node", str(REPO / "tests" / "viewer" / "drive.mjs"), str(sp), str(op)],
                           capture_output=True, text=True, timeout=600)
        srv.shutdown()
        if r.returncode != 0:
            raise SystemExit(f"drive.mjs failed: {r.stderr[-2000:]}")
        page = Image.open(shot).convert("RGB")
    L = np.asarray(payload.manifest["probes"][0]["sh"])
    rgb, alpha = ldprt_frame(model, L, cam, "Walk", 0.5, "latlong", spp=4)
    cpu = Image.fromarray(to_uint8(tonemap(rgb, auto_exposure(rgb, alpha), "filmic")))
    canvas = Image.new("RGB", (page.width + cpu.width, max(page.height, cpu.height)), (17, 17, 17))
    canvas.paste(page, (0, 0))
    canvas.paste(cpu, (page.width, 0))
    out.parent.mkdir(parents=True, exist_ok=True)
    canvas.save(out, optimize=True)
    print(f"wrote {out} ({out.stat().st_size / 1024:.0f} KiB): left the page (lat-long tables), right prtkit render")


if __name__ == "__main__":
    main()
