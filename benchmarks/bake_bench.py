"""Baker benchmarks (docs/baking.md, "Performance"). Prints figures and ratios measured in the same run.

    .venv/bin/python benchmarks/bake_bench.py                 # all cases
    .venv/bin/python benchmarks/bake_bench.py --case bunny    # one case: bunny | million | error | bounce

Cases (each in its own process, so peak memory is the case's own):
- bunny:   the full Stanford bunny (bun_zipper, 35,947 vertices), order 6, 1024 rays, shadowed + 2 bounces.
           Baseline: Embree alone, through the same binding, casting the same rays (same origins/directions,
           same queries, same chunks and threads). Ratio = whole bake / Embree alone (target <= 1.3).
- million: the bunny subdivided twice (trimesh, 1.1M triangles), order 6, 64 rays + 1 bounce; time and peak
           memory, with the time scaled to 1024 rays.
- error:   RMS transfer error against a 16384-ray reference on 2000 bunny vertices, for a plain random baker
           (independent uniform sphere directions per sample, as PIFu/GAMES202) and prtkit's stratified pattern.
           Plot: bench-out/bake_error_vs_rays.png.
- bounce:  what fewer bounce rays / a lower bounce order cost in error and save in time (small bunny + ground).
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data" / "meshes"
OUT = ROOT / "bench-out"


def peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def case_bunny() -> dict:
    from threadpoolctl import threadpool_limits

    from prtkit._util import n_threads
    from prtkit.bake import bake
    from prtkit.bake.api import World
    from prtkit.bake.settings import BakeSettings, default_bounce_rays
    from prtkit.scene.offset import OFFSET_FRACTION
    from prtkit.bake.sampling import STREAM_SOURCES, cosine_pattern, generate_rays, sample_frames
    from prtkit.bake.transport import RAYS_PER_CHUNK
    from prtkit.scene import load_scene
    from prtkit.scene.raycast import RayCaster, parallel_chunks

    scene = load_scene(DATA / "bun_zipper.ply")
    order, rays, bounces = 6, 1024, 2
    bake(scene, order=3, rays=4, bounces=1, progress=False)  # compile the numba kernels outside the timing
    t0, c0 = time.perf_counter(), time.process_time()
    prt = bake(scene, order=order, rays=rays, bounces=bounces, progress=False)
    t_bake, c_bake = time.perf_counter() - t0, time.process_time() - c0
    m = prt.metadata

    # Embree alone: the very same rays, chunks, queries and threads, generated beforehand (not timed).
    world = World(scene, BakeSettings(order=order, rays=rays, bounces=bounces))
    sources = world.sources()  # vertices and surface-cache points: the samples the bake casts rays from
    rb = default_bounce_rays(rays)
    caster = RayCaster(world.positions, world.faces)
    ids = np.flatnonzero(sources.active)
    chunk = max(1, RAYS_PER_CHUNK // rays)
    pattern = cosine_pattern(rays, 0)
    offset = OFFSET_FRACTION * scene.diagonal()
    batches = []
    for a in range(0, len(ids), chunk):
        sel = ids[a:a + chunk]
        frames = sample_frames(sources.normals[sel], sel, 0, STREAM_SOURCES)
        batches.append(generate_rays(sources.positions[sel], sources.offset_dirs[sel], frames, pattern, offset, rb))

    # the bake's auxiliary closest-hit rays (surface-cache proximity, folds test): as many again, same query
    n_aux = sum(m.get("auxiliary_rays", {}).values())
    aux = []
    for o1, d1, _, _ in batches:
        if n_aux <= 0:
            break
        aux.append((o1[:n_aux], d1[:n_aux]))
        n_aux -= len(aux[-1][0])

    def cast(a, b):
        if a < len(batches):
            o1, d1, o2, d2 = batches[a]
            caster._scene.run(o1, d1, output=1)
            caster._scene.run(o2, d2, query="OCCLUDED")
        else:
            o, d = aux[a - len(batches)]
            caster._scene.run(o, d, output=1)

    with threadpool_limits(1):
        t0, c0 = time.perf_counter(), time.process_time()
        parallel_chunks(cast, len(batches) + len(aux), 1, n_threads())
        t_embree, c_embree = time.perf_counter() - t0, time.process_time() - c0
    # the bake again, right after the baseline, so that a change of load between the two is averaged out
    t0, c0 = time.perf_counter(), time.process_time()
    bake(scene, order=order, rays=rays, bounces=bounces, progress=False)
    t_bake = 0.5 * (t_bake + time.perf_counter() - t0)
    c_bake = 0.5 * (c_bake + time.process_time() - c0)
    n_rays = sum(len(b[0]) + len(b[2]) for b in batches)
    assert n_rays == m["rays_cast"], (n_rays, m["rays_cast"])
    n_rays += sum(len(a[0]) for a in aux)
    t_direct = m["timings_s"]["direct"]
    return {
        "case": "bunny", "vertices": prt.n_samples, "order": order, "rays": rays, "bounce_rays": rb,
        "bounces": bounces, "bake_s (mean of the runs before and after the baseline)": round(t_bake, 2),
        "timings_s": m["timings_s"], "rays_cast": m["rays_cast"], "auxiliary_rays": m.get("auxiliary_rays"),
        "surface_cache_points": (m.get("surface_cache") or {}).get("extra_points"),
        "rays_per_s_M": round(n_rays / t_bake / 1e6, 2),
        "shadowed_pass_rays_per_s_M": round(m["rays_cast"] / t_direct / 1e6, 2),
        "vertex_samples_per_s": round(prt.n_samples / t_bake), "embree_alone_s": round(t_embree, 2),
        "embree_alone_rays_per_s_M": round(n_rays / t_embree / 1e6, 2),
        "ratio_bake_to_embree": round(t_bake / t_embree, 3),
        "ratio_direct_pass_to_embree": round(t_direct / t_embree, 3),
        # CPU seconds (all threads): robust when other processes share the cores
        "cpu_s": {"bake": round(c_bake, 2), "embree_alone": round(c_embree, 2)},
        "ratio_cpu_bake_to_embree": round(c_bake / c_embree, 3),
        "rays_per_cpu_s_M": round(n_rays / c_bake / 1e6, 2),
        "load_average_1min": round(__import__("os").getloadavg()[0], 2),
        "threads": n_threads(), "rotation": m["rotation"], "peak_rss_MB": round(peak_rss_mb()),
    }


def case_million() -> dict:
    import trimesh

    from prtkit.bake import bake
    from prtkit.scene import Scene, load_scene, object_from_arrays

    (bunny,) = load_scene(DATA / "bun_zipper.ply").objects
    v, f = bunny.vertices, bunny.faces
    for _ in range(2):
        v, f = trimesh.remesh.subdivide(v, f)
    obj = object_from_arrays("bunny_x16", v, f, albedo=0.8, orient="keep")
    scene = Scene([obj])
    rays, bounces = 64, 1
    rss0 = peak_rss_mb()
    t0, c0 = time.perf_counter(), time.process_time()
    prt = bake(scene, order=6, rays=rays, bounces=bounces, progress=False)
    t, c = time.perf_counter() - t0, time.process_time() - c0
    m = prt.metadata
    return {"case": "million", "vertices": obj.n_vertices, "triangles": obj.n_faces, "order": 6, "rays": rays,
            "bounce_rays": m["bounce_rays"], "bounces": bounces, "bake_s": round(t, 1),
            "timings_s": m["timings_s"], "rays_cast": m["rays_cast"],
            "rays_per_s_M": round(m["rays_cast"] / t / 1e6, 2),
            "scaled_to_1024_rays_s": round(t * 1024 / rays, 0), "cpu_s": round(c, 1),
            "rays_per_cpu_s_M": round(m["rays_cast"] / c / 1e6, 2),
            "load_average_1min": round(__import__("os").getloadavg()[0], 2), "peak_rss_MB": round(peak_rss_mb()),
            "rss_before_bake_MB": round(rss0), "transfer_MB": round(prt.transfer.nbytes / 1e6),
            "bounces_MB": round(prt.bounces.nbytes / 1e6)}


def _random_baker(caster, pos, nrm, order, rays, seed, offset, cosine=False):
    """A plain random baker: R independent uniform sphere directions per sample,
    t = (4 pi / R) sum Y(d) V(d) max(n.d, 0) / pi (the estimator of PIFu's prt_util / GAMES202).

    cosine=True: independent cosine-weighted directions instead, t = 1/R sum Y V (prtkit's estimator without
    the stratification), to separate what importance sampling and stratification each gain."""
    from prtkit.sh import eval_sh

    rng = np.random.default_rng(seed)
    out = np.zeros((len(pos), order * order))
    step = max(1, (1 << 20) // rays)
    for a in range(0, len(pos), step):
        p, n = pos[a:a + step], nrm[a:a + step]
        d = rng.normal(size=(len(p), rays, 3))
        d /= np.linalg.norm(d, axis=-1, keepdims=True)
        if cosine:  # a uniform sphere point plus the normal is cosine-distributed about the normal
            d = d + n[:, None, :]
            d /= np.maximum(np.linalg.norm(d, axis=-1, keepdims=True), 1e-12)
        cos = np.einsum("prk,pk->pr", d, n)
        o = np.repeat(p + offset * n, rays, axis=0)
        vis = ~caster.occluded(o, d.reshape(-1, 3)).reshape(len(p), rays)
        w = vis * (np.full_like(cos, 1.0 / rays) if cosine else np.maximum(cos, 0) * (4.0 / rays))
        out[a:a + step] = np.einsum("pr,pri->pi", w, eval_sh(d, order))
    return out


def case_error() -> dict:
    from prtkit.bake import bake_points
    from prtkit.scene.offset import OFFSET_FRACTION
    from prtkit.scene import Scene, load_scene
    from prtkit.scene.raycast import RayCaster

    (bunny,) = load_scene(DATA / "bun_zipper.ply").objects
    bunny.role = "blocker"
    scene = Scene([bunny])
    rng = np.random.default_rng(0)
    idx = rng.choice(np.flatnonzero(bunny.active), 2000, replace=False)
    pos, nrm = bunny.vertices[idx], bunny.normals[idx]
    order = 6
    kw = dict(order=order, mode="shadowed", progress=False)
    ref = bake_points(scene, pos, nrm, rays=16384, seed=99, **kw).transfer[:, 0, :].astype(np.float64)
    scale = np.sqrt(np.mean(np.sum(ref ** 2, axis=1)))
    caster = RayCaster(bunny.vertices, bunny.faces)
    offset = OFFSET_FRACTION * scene.diagonal()
    budgets = [16, 64, 256, 1024, 4096]
    res = {"stratified": [], "random": [], "random_cosine": [], "stratified_s": [], "random_s": []}
    for r in budgets:
        t0 = time.perf_counter()
        s = bake_points(scene, pos, nrm, rays=r, seed=1, **kw).transfer[:, 0, :]
        res["stratified_s"].append(round(time.perf_counter() - t0, 2))
        t0 = time.perf_counter()
        q = _random_baker(caster, pos, nrm, order, r, 1, offset)
        res["random_s"].append(round(time.perf_counter() - t0, 2))
        qc = _random_baker(caster, pos, nrm, order, r, 2, offset, cosine=True)
        for name, x in (("stratified", s), ("random", q), ("random_cosine", qc)):
            res[name].append(float(np.sqrt(np.mean(np.sum((x - ref) ** 2, axis=1))) / scale))
    # rays a random baker needs to match the stratified error at 1024 rays (log-log interpolation)
    target = res["stratified"][budgets.index(1024)]
    lr, le = np.log(budgets), np.log(res["random"])
    slope_random = float(np.polyfit(lr, le, 1)[0])
    slope_strat = float(np.polyfit(lr, np.log(res["stratified"]), 1)[0])
    rays_random = float(np.exp(lr[-1] + (np.log(target) - le[-1]) / slope_random))
    lc = np.log(res["random_cosine"])
    slope_cos = float(np.polyfit(lr, lc, 1)[0])
    rays_cos = float(np.exp(lr[-1] + (np.log(target) - lc[-1]) / slope_cos))
    OUT.mkdir(exist_ok=True)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 4))
    ax.loglog(budgets, res["random"], "o-", label=f"plain random (slope {slope_random:.2f})")
    ax.loglog(budgets, res["random_cosine"], "^-", label=f"random cosine-weighted (slope {slope_cos:.2f})")
    ax.loglog(budgets, res["stratified"], "s-", label=f"prtkit stratified (slope {slope_strat:.2f})")
    ax.loglog(budgets, res["random"][0] * (np.array(budgets) / budgets[0]) ** -0.5, "k:", label="1/sqrt(R)")
    ax.set_xlabel("rays per sample")
    ax.set_ylabel("relative RMS transfer error (order 6)")
    ax.set_title("bunny, 2000 vertices, shadowed")
    ax.legend()
    fig.tight_layout()
    fig.savefig(OUT / "bake_error_vs_rays.png", dpi=120)
    return {"case": "error", "budgets": budgets, "rel_rms_error": {k: [round(x, 5) for x in res[k]] for k in
                                                                     ("stratified", "random", "random_cosine")},
            "time_s": {"stratified": res["stratified_s"], "random": res["random_s"]},
            "slopes": {"stratified": round(slope_strat, 3), "random": round(slope_random, 3),
                       "random_cosine": round(slope_cos, 3)},
            "random_rays_for_stratified_1024_error": round(rays_random),
            "ray_saving_factor": round(rays_random / 1024, 1),
            "random_cosine_rays_for_stratified_1024_error": round(rays_cos),
            "ray_saving_factor_vs_random_cosine": round(rays_cos / 1024, 1),
            "plot": str(OUT / "bake_error_vs_rays.png")}


def case_bounce() -> dict:
    from prtkit.bake import bake
    from prtkit.scene import Scene, object_from_arrays
    from prtkit.scene.shapes import plane_mesh

    import trimesh

    m = trimesh.load(DATA / "bunny.ply", process=False)
    bunny = object_from_arrays("bunny", np.asarray(m.vertices), np.asarray(m.faces), albedo=0.8)
    lo, hi = bunny.vertices.min(0), bunny.vertices.max(0)
    pv, pf, puv = plane_mesh((3 * (hi[0] - lo[0]),) * 2, 32)
    ground = object_from_arrays("ground", pv + (0.5 * (lo[0] + hi[0]), lo[1], 0.5 * (lo[2] + hi[2])), pf,
                                albedo=(0.7, 0.5, 0.3), orient="keep")
    scene = Scene([bunny, ground])
    rays = 2048
    kw = dict(order=6, rays=rays, bounces=2, progress=False)
    t0 = time.perf_counter()
    ref = bake(scene, bounce_rays=rays, **kw)
    t_ref = time.perf_counter() - t0
    ref_b = ref.bounces[1:].sum(axis=0)
    scale = float(np.sqrt(np.mean(ref.transfer ** 2)))
    out = {"case": "bounce", "samples": ref.n_samples, "rays": rays, "reference_bounce_rays": rays,
           "reference_s": round(t_ref, 2), "bounce_share_of_transfer": round(float(
               np.sqrt(np.mean(ref_b ** 2)) / scale), 3), "variants": []}
    for br, bo in ((512, 6), (128, 6), (32, 6), (512, 3), (128, 3)):
        t0 = time.perf_counter()
        prt = bake(scene, bounce_rays=br, bounce_order=bo, seed=1, **kw)
        t = time.perf_counter() - t0
        b = prt.bounces[1:].sum(axis=0)
        out["variants"].append({"bounce_rays": br, "bounce_order": bo, "time_s": round(t, 2),
                                "bounce_time_s": prt.metadata["timings_s"].get("bounces"),
                                "rel_rms_error_of_total_transfer": round(float(
                                    np.sqrt(np.mean((b - ref_b) ** 2)) / scale), 5)})
    # the direct light's own MC noise at these rays, for scale: two seeds
    d2 = bake(scene, mode="shadowed", rays=rays, order=6, seed=1, progress=False).transfer
    out["direct_noise_rel_rms"] = round(float(np.sqrt(np.mean((d2 - ref.bounces[0]) ** 2)) / scale), 5)
    return out


CASES = {"bunny": case_bunny, "million": case_million, "error": case_error, "bounce": case_bounce}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", choices=sorted(CASES))
    args = ap.parse_args()
    if args.case:
        print(json.dumps(CASES[args.case]()))
        return
    results = []
    for name in CASES:
        proc = subprocess.run([sys.executable, __file__, "--case", name], capture_output=True, text=True)
        if proc.returncode != 0:
            print(f"{name}: failed\n{proc.stderr}", file=sys.stderr)
            sys.exit(1)
        res = json.loads(proc.stdout.strip().splitlines()[-1])
        results.append(res)
        print(json.dumps(res, indent=1))
    OUT.mkdir(exist_ok=True)
    (OUT / "bake_bench.json").write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
