"""Glossy PRT benchmarks (docs/glossy.md, "Performance"). Prints figures and ratios measured in the same run.

    .venv/bin/python benchmarks/glossy_bench.py [--rays 512] [--order 5]

- gather: the matrix bake's gather (prtkit.bake.matrix, shadowed, order n -> n matrices per vertex of the
  bunny in tests/data) against its baseline, Embree alone casting the same rays (same origins, directions,
  chunks and threads, through the same binding). Ratio = gather / Embree alone (goal <= 1.5).
- relight (CPU, after cpca): a light change (per cluster M_k l, B_ki l) and a view change (per sample the
  weighted sum and the lobe toward the eye) from the compressed matrices, against relighting the uncompressed
  matrices (T_p l for every sample, then the same shading).
- cpca: CPCA of the matrices of the glossy bunny on a ground plane (order 6 -> 6, shadowed + 1 bounce): relative
  RMS error against size for a few K x N (goal: >= 10x compression at <= 5% relative error).
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rays", type=int, default=512)
    ap.add_argument("--order", type=int, default=5)
    ap.add_argument("--cpca-only", action="store_true", help="only the CPCA error-against-size table")
    a = ap.parse_args()
    if a.cpca_only:
        return cpca_case(a.rays)
    from threadpoolctl import threadpool_limits

    from prtkit._util import n_threads
    from prtkit.bake.api import World
    from prtkit.bake.matrix import RAYS_PER_CHUNK, IncidentGather
    from prtkit.bake.settings import BakeSettings
    from prtkit.scene import load_scene
    from prtkit.scene.offset import OFFSET_FRACTION
    from prtkit.scene.raycast import parallel_chunks

    scene = load_scene(ROOT / "tests" / "data" / "meshes" / "bunny.ply")
    s = BakeSettings(order=a.order, rays=a.rays, mode="shadowed")
    with threadpool_limits(1):
        world = World(scene, s)
        n = world.n_receiver_vertices
        origins = world.positions[:n] + OFFSET_FRACTION * world.diag * world.offset_dirs[:n]
        normals = world.normals[:n]
        g = IncidentGather(world.caster, world.diag, a.order, a.order, a.rays, 0, None, parts=True)
        m = max(1, RAYS_PER_CHUNK // g.R * 2)
        threads = n_threads()
        out = np.empty((n, 1, a.order ** 2, a.order ** 2), np.float32)

        def gather(i, e):
            out[i:e] = g.chunk(origins[i:e], normals[i:e])[0][:, :, 0]

        def cast_only(i, e):
            mm = e - i
            up = (g.dirs @ normals[i:e].T > 0).reshape(-1)
            cast = np.flatnonzero(up)
            d = g.dirs32[cast // mm]
            o = origins[i:e].astype(np.float32)[cast % mm]
            world.caster._scene.run(np.ascontiguousarray(o + g.tmin * d), np.ascontiguousarray(d), output=1)

        times = {}
        for name, fn in (("embree", cast_only), ("gather", gather), ("embree", cast_only), ("gather", gather)):
            t = time.perf_counter()
            parallel_chunks(fn, n, m, threads)
            times.setdefault(name, []).append(time.perf_counter() - t)
    te, tg = min(times["embree"]), min(times["gather"])
    print(f"bunny (tests/data, {n} vertices), {a.rays} rays over the sphere (~half cast), order {a.order} -> "
          f"{a.order} ({a.order ** 4} floats per matrix), {threads} threads, load {os.getloadavg()[0]:.1f}")
    print(f"embree alone (same rays): {te:.3f} s; matrix gather: {tg:.3f} s; ratio {tg / te:.2f} (goal <= 1.5)")
    cpca_case(a.rays)


def cpca_case(rays: int):
    from prtkit.bake.matrix import bake_matrices
    from prtkit.compress.matrices import compress_matrices
    from prtkit.scene import Scene, object_from_arrays
    from prtkit.scene.brdf import BRDF
    from prtkit.scene import load_scene
    from prtkit.scene.shapes import plane_mesh

    bunny = load_scene(ROOT / "tests" / "data" / "meshes" / "bunny.ply").objects[0]
    bunny.brdf = BRDF("phong", 12.0, 0.6)
    fv, ff = plane_mesh(24.0, 40)[:2]
    scene = Scene([bunny, object_from_arrays("ground", fv, ff, albedo=0.5)])
    m = bake_matrices(scene, mode="interreflected", bounces=1, order=6, order_out=6, rays=rays, bounce_rays=128,
                      progress=False)
    print(f"cpca: bunny + ground, {m.n_samples} vertices, matrices 36x36, {rays} rays, shadowed + 1 bounce")
    print(f"{'mode':<10}{'K':>4}{'N':>4}{'weights':>9}{'rel. RMS':>10}{'bytes':>10}{'ratio':>8}{'time s':>8}")
    runs = [dict(clusters=k, vectors=n, mode=mode, weights=w) for k, n, mode, w in (
        (64, 4, "static", "float32"), (16, 12, "static", "float32"), (16, 12, "static", "int16"),
        (8, 24, "static", "float32"), (8, 24, "static", "int16"), (16, 10, "iterative", "float32"),
        (16, 10, "iterative", "int16"))]
    runs += [dict(clusters=None, vectors=None, max_error=0.05), dict(clusters=None, vectors=None, max_error=0.05,
                                                                     weights="int16"),
             dict(clusters=None, vectors=None, max_bytes=int(m.transfer.nbytes / 20), weights="int16")]
    for kw in runs:
        cm = compress_matrices(m, **kw)
        c = cm.metadata["compression"]
        tag = ("search " + ", ".join(f"{k}={v}" for k, v in kw.items() if k.startswith("max"))) if c["target"] \
            else c["mode"]
        print(f"{tag:<10}{c['clusters']:>4}{c['vectors']:>4}{c['weights']:>9}{c['rel_rms']:>10.4f}"
              f"{c['payload_bytes']:>10}{c['ratio']:>8.1f}{c['time_s']:>8.1f}")
        if not c["target"] and kw["mode"] == "iterative" and kw["weights"] == "float32":
            keep = cm
    relight_case(m, keep)


def relight_case(m, cm):
    from prtkit.compress.matrices import cluster_incident, incident_from_clusters
    from prtkit.render.glossy import glossy_exit_radiance, incident_radiance

    light = np.random.default_rng(0).normal(0, 0.3, (m.order ** 2, 3))
    light[0] = 3.0
    eye = m.positions.max(axis=0) * 3.0

    def best(fn, reps=5):
        ts = []
        for _ in range(reps):
            t = time.perf_counter()
            fn()
            ts.append(time.perf_counter() - t)
        return min(ts)

    t_light_c = best(lambda: cluster_incident(cm, light))
    proj = cluster_incident(cm, light)
    t_view_c = best(lambda: incident_from_clusters(cm, proj))
    t_full = best(lambda: incident_radiance(m.transfer, light))
    t_shade = best(lambda: glossy_exit_radiance(m, light, eye))
    print(f"relight (CPU, numpy, K {cm.n_clusters} N {cm.basis.shape[1]}): light change (M_k l, B_ki l) "
          f"{1e3 * t_light_c:.1f} ms; per-sample weighted sum {1e3 * t_view_c:.1f} ms; uncompressed T_p l for all "
          f"samples {1e3 * t_full:.1f} ms (ratio {t_full / (t_light_c + t_view_c):.1f}x); whole glossy shading "
          f"(uncompressed, with the lobe toward the eye) {1e3 * t_shade:.1f} ms")


if __name__ == "__main__":
    main()
