"""Cost of one volume query in GLSL (the viewer's three-prt `incidentSH`) next to the numba query, same volume.

The volume: the Godot living room (tests/data) at 1.0 spacing, 256 rays, 3 gradients, depth moments (990 probes).
GLSL: a full-screen pass of N queries at points spread over the volume's box (three-prt `ProbeQueryPass`, one
query per texel of a float target), timed over several passes (each synced by a 1-pixel readback; the variants interleaved in rounds, the
best round kept), minus the same pass without the query; headless Chromium on SwiftShader (software WebGL2 on the CPU), so the figures are
CPU figures of a shader compiler for SIMD, not of a GPU. Three variants: plain trilinear, with the Chebyshev
visibility test, with visibility and 3 gradients (the Hermite-like blend plus the blended gradients, what the
moving object's vertex shader does). The GLSL queries probes lit once per light change (incident SH, 9 x 3
values per probe).
numba (prtkit.volume.Volume, 2 cores) in the same run, on the same volume: the full transfer matrices
(3 x 9 x 9 per probe, the figures in docs/volume.md) and, like with like, the lit probes (9 x 3 per probe).

PRV (docs/prv.md): a parameterised radiance volume fitted to the same samples (`fit_prv`, --prv-levels levels,
coarse cells of 2 spacings, threshold 0.02), queried by three-prt's BSplineVolume `incidentSH` (27 taps per
level, the value and its analytic gradient along x, y, z, control points lit once per light change), in the
same pass on a second page served in the same run; its coarse level alone as a second variant. numba: the PRV
lit once (`PRV.relight`) and queried with its gradient (`transfer_and_gradient_at`).

Object (--object): the moving object's frame in the viewer (the room hidden, the bunny at 0.1 scale in view), lit
from one CPU query per frame passed as uniforms (three-prt ProbeGrid.query; the default) against the same object
whose vertex shader repeats the GLSL query in every vertex; ms per frame, the difference per vertex, and the CPU
query's own time.

Run: .venv/bin/python benchmarks/volume_glsl_bench.py [--queries N] [--reps R] [--object]   (needs node, chromium,
viewer/node_modules: make browser-deps)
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


def bake_room():
    from prtkit.bake import bake
    from prtkit.bake.exitance import exit_transfer
    from prtkit.scene import load_scene
    from prtkit.volume import bake_volume

    scene = load_scene(DATA / "scenes" / "godot_living_room.glb")
    ex = exit_transfer(scene, mode="interreflected", bounces=1, order=3, rays=64, progress=False)
    vol = bake_volume(None, exitance=ex, bounds=((-5, -1.5, -2.5), (5, 4, 12)), spacing=1.0, rays=256,
                      gradients=3, progress=False)
    prt = bake(scene, order=3, rays=16, mode="shadowed", progress=False)
    obj = bake(DATA / "meshes" / "bunny.ply", order=3, rays=16, mode="shadowed", progress=False)
    return prt, vol, obj


#: The PRV page's timing: the full PRV and its coarse level alone, at points spread over the box.
PRV_BENCH = """
const m = window.prtViewer.volume, d = m.grid.data, b = d.bounds;
let seed = 12345;
const rnd = () => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 4294967296);
const pts = new Float32Array(3 * QUERIES);
for (let i = 0; i < QUERIES; i++) for (let a = 0; a < 3; a++) pts[3 * i + a] = b[0][a] + rnd() * (b[1][a] - b[0][a]);
const coarse = new m.grid.constructor({ ...d, levels: d.levels.slice(0, 1) });
m.grid.relight(v.light);
coarse.relight(v.light);
const out = m.timeQueries(pts, [['prv', m.grid], ['prvCoarse', coarse]], REPS, ROUNDS);
coarse.dispose();
return out;"""


#: The object page's timing: the bunny filling the view, the room hidden.
OBJECT_BENCH = """
const m = window.prtViewer.volume, c = [0.0, 1.5, 10.0];
m.setPosition(c);
v.setCamera([c[0], c[1] + 0.3, c[2] + 2.2], c, [0, 1, 0], 35);
return m.benchObjectFrame(REPS, ROUNDS);"""


def glsl(prt, vol, obj, queries: int, reps: int, rounds: int, prv=None, bench: str | None = None) -> dict:
    from prtkit.viewer import build_payload, make_server
    from prtkit.viewer.payload_prv import add_prv
    from prtkit.viewer.payload_volume import add_volume
    from prtkit.viewer.probes import analytic_sky

    p = build_payload(prt, name="room.prt", probes=[analytic_sky(3)], compress=False, show_progress=False)
    if bench is not None:
        add_volume(p, vol, obj, scale=0.1)
        bench = bench.replace("REPS", str(reps)).replace("ROUNDS", str(rounds))
    elif prv is None:
        add_volume(p, vol, obj, scale=0.1)
        bench = f"return window.prtViewer.volume.benchQuery({queries}, {reps}, {rounds});"
    else:
        add_prv(p, prv, obj, scale=0.1)
        bench = PRV_BENCH.replace("QUERIES", str(queries)).replace("REPS", str(reps)).replace("ROUNDS", str(rounds))
    srv = make_server(p)
    threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.1}, daemon=True).start()
    with tempfile.TemporaryDirectory() as tmp:
        spec, out = Path(tmp) / "spec.json", Path(tmp) / "out.json"
        spec.write_text(json.dumps({
            "url": f"http://127.0.0.1:{srv.server_address[1]}/", "width": 320, "height": 240, "timeoutMs": 590000,
            "steps": [{"eval": "const v = window.prtViewer.viewer; v.prtMesh.visible = false;\n" + bench},
                      {"eval": "const c = document.createElement('canvas').getContext('webgl2'); "
                               "const d = c.getExtension('WEBGL_debug_renderer_info'); "
                               "return d ? c.getParameter(d.UNMASKED_RENDERER_WEBGL) : 'unknown';"}]}))
        r = subprocess.run(["node", str(REPO / "tests/viewer/drive.mjs"), str(spec), str(out)], capture_output=True,
                           text=True, timeout=900)
        srv.shutdown()
        srv.server_close()
        if r.returncode != 0:
            raise SystemExit(f"drive.mjs failed: {r.stderr[-2000:]}")
        res = json.loads(out.read_text())["results"]
    if "evalError" in res[0]:
        raise SystemExit(res[0]["evalError"])
    res[0]["renderer"] = res[1]
    return res[0]


def numba(vol, light, n: int = 200_000, reps: int = 3) -> dict:
    from prtkit.volume import radiance_probes
    from prtkit.volume.interpolate import blend, blend_with_gradients

    rng = np.random.default_rng(0)
    b = vol.bounds
    pts = rng.uniform(b[0], b[1], (n, 3))
    s = vol.samples
    lit = radiance_probes(s.transfer, light)                                   # (n, 9, 3): probes lit once
    glit = np.stack([radiance_probes(s.gradients[:, a], light) for a in range(s.gradients.shape[1])], 1)

    def best(f):
        f()                                                                     # compile / warm up
        t = []
        for _ in range(reps):
            t0 = time.perf_counter()
            f()
            t.append(time.perf_counter() - t0)
        return 1e6 * min(t) / n

    def lit_query(vis, grads):
        p, idx, w = vol.weights(pts, vis)
        if grads:
            blend_with_gradients(lit, glit, s.gradient_dirs, s.positions, p, idx, w)
            blend(glit, idx, w)
        else:
            blend(lit, idx, w)

    out = {
        "matrices": {"trilinear": best(lambda: vol.transfer_at(pts, visibility=False, gradients=False)),
                     "visibility": best(lambda: vol.transfer_at(pts, visibility=True, gradients=False)),
                     "gradients": best(lambda: (vol.transfer_at(pts, visibility=True), vol.gradient_at(pts)))},
        "lit": {"trilinear": best(lambda: lit_query(False, False)), "visibility": best(lambda: lit_query(True, False)),
                "gradients": best(lambda: lit_query(True, True))},
        "queries": n,
    }
    return out


def numba_prv(prv, light, n: int = 50_000, reps: int = 3) -> float:
    """us per query of the PRV lit once (`PRV.relight`), radiance and analytic gradient, numba."""
    rng = np.random.default_rng(0)
    pts = rng.uniform(prv.bounds[0], prv.bounds[1], (n, 3))
    lit = prv.relight(light)
    lit.transfer_and_gradient_at(pts[:100])                                    # compile / warm up
    t = []
    for _ in range(reps):
        t0 = time.perf_counter()
        lit.transfer_and_gradient_at(pts)
        t.append(time.perf_counter() - t0)
    return 1e6 * min(t) / n


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--queries", type=int, default=65536, help="GLSL queries per pass")
    ap.add_argument("--reps", type=int, default=2, help="timed passes per variant and round")
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds (the best is kept)")
    ap.add_argument("--prv-levels", type=int, default=2, help="levels of the PRV fitted to the room's samples")
    ap.add_argument("--object", action="store_true", help="only the moving object's frame: CPU query vs per vertex")
    a = ap.parse_args()
    from prtkit.viewer.probes import analytic_sky

    t0 = time.perf_counter()
    prt, vol, obj = bake_room()
    print(f"living room volume: {vol.samples.n} probes {vol.layout.shape}, 3 gradients, "
          f"{int((~vol.samples.valid).sum())} inside geometry (baked in {time.perf_counter() - t0:.1f} s)")
    if a.object:
        o = glsl(prt, vol, obj, 0, a.reps, a.rounds, bench=OBJECT_BENCH)
        print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; WebGL renderer: {o['renderer']}")
        print(f"moving object ({o['vertices']:,} vertices, 320 x 240): one CPU query per frame as uniforms "
              f"{o['cpuQueryFrameMs']:.1f} ms a frame, the GLSL query in every vertex {o['perVertexFrameMs']:.1f} ms "
              f"({o['perVertexFrameMs'] / o['cpuQueryFrameMs']:.1f}x; {o['perVertexUs']:.1f} us per vertex); the "
              f"CPU query itself {o['cpuQueryUs']:.1f} us")
        return
    from prtkit.volume.prv import fit_prv

    t0 = time.perf_counter()
    prv = fit_prv(vol.samples, levels=a.prv_levels, coarse=2, threshold=0.02, progress=False)
    print(f"PRV fitted to it: {' + '.join(str(lv.rows) for lv in prv.levels)} control points "
          f"({time.perf_counter() - t0:.1f} s)")
    g = glsl(prt, vol, obj, a.queries, a.reps, a.rounds)
    gp = glsl(prt, vol, obj, a.queries, a.reps, a.rounds, prv)
    sky = np.asarray(analytic_sky(3)["sh"])
    nb = numba(vol, sky)
    nbp = numba_prv(prv, sky)
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; WebGL renderer: {g['renderer']}")
    print(f"GLSL pass of {g['queries']:,} queries; the empty pass takes {g['emptyPassMs']:.1f} ms\n")
    print("| query (per point, us) | GLSL (SwiftShader) | numba, lit probes (9 x 3) | numba, matrices (3 x 9 x 9) |")
    print("|---|---|---|---|")
    for k, label in (("trilinear", "trilinear"), ("visibility", "+ Chebyshev visibility"),
                     ("gradients", "+ visibility, 3 gradients (Hermite + blended gradients)")):
        print(f"| {label} | {g[k + 'Us']:.3f} ({g[k + 'PassMs']:.0f} ms a pass) | {nb['lit'][k]:.3f} | "
              f"{nb['matrices'][k]:.3f} |")
    print(f"\nratios in this run: GLSL / numba lit: " + ", ".join(
        f"{k} {g[k + 'Us'] / nb['lit'][k]:.2f}x" for k in ("trilinear", "visibility", "gradients")))
    print("GLSL visibility / trilinear: {:.2f}x, gradients / trilinear: {:.2f}x".format(
        g["visibilityUs"] / g["trilinearUs"], g["gradientsUs"] / g["trilinearUs"]))
    n_lv = len(prv.levels)
    print(f"\n| PRV query, radiance + analytic gradient (per point, us) | GLSL (SwiftShader) | numba, lit once |")
    print("|---|---|---|")
    print(f"| {n_lv} levels ({' + '.join(str(lv.rows) for lv in prv.levels)} control points) | "
          f"{gp['prvUs']:.3f} ({gp['prvPassMs']:.0f} ms a pass) | {nbp:.3f} |")
    print(f"| coarse level alone ({prv.levels[0].rows} control points) | {gp['prvCoarseUs']:.3f} | |")
    print(f"ratios in this run: GLSL PRV / GLSL grid with visibility and 3 gradients: "
          f"{gp['prvUs'] / g['gradientsUs']:.2f}x, / grid trilinear {gp['prvUs'] / g['trilinearUs']:.2f}x; "
          f"GLSL PRV / numba PRV lit: {gp['prvUs'] / nbp:.2f}x")


if __name__ == "__main__":
    main()
