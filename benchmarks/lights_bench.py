"""Light maps of local lights: joint CPCA against N separate maps (error and bytes), and relighting time.

    .venv/bin/python benchmarks/lights_bench.py [--lights N] [--max-edge E]

Scene: the Cornell box of tests/data (its ceiling light, an emissive surface) plus N - 1 point lights of
different colours spread through the box, subdivided to --max-edge; one light map per light, 3 bounces.

Printed (all measured in this run):
1. the bake: samples, maps, time;
2. bytes and relative RMS error (over all samples, lights and channels) of
   - N separate float32 maps (the reference, error 0),
   - N separate CPCA-compressed maps (each light's RGB signal alone, K clusters, V of its 3 dimensions),
   - the joint CPCA of the 3N signal (K clusters, V vectors);
3. relighting time per frame (new intensities for every light): the weighted sum of N maps against the joint
   CPCA shader (K (V + 1) cluster constants + V multiply-adds per sample), with their ratio.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np

from prtkit.bake.local_lights import bake_light_maps
from prtkit.compress.lightmaps import compress_light_maps, light_map_radiance
from prtkit.io.lightmapfile import LightMapData
from prtkit.scene import load_scene
from prtkit.scene.local_lights import LocalLight

DATA = Path(__file__).resolve().parents[1] / "tests" / "data" / "meshes" / "CornellBox-Original.obj"


def rel(a, b) -> float:
    return float(np.sqrt(np.sum((np.asarray(a, np.float64) - b) ** 2) / np.sum(np.asarray(b, np.float64) ** 2)))


def best_time(fn, repeat=7) -> float:
    fn()
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lights", type=int, default=8)
    ap.add_argument("--max-edge", type=float, default=0.05)
    args = ap.parse_args()
    print(f"load average at start: {os.getloadavg()[0]:.2f}")
    scene = load_scene(DATA)
    rng = np.random.default_rng(3)
    scene.lights = [LocalLight(f"lamp{i}", "point", rng.uniform(0.2, 1.0, 3),
                               position=rng.uniform([-0.8, 0.3, -0.8], [0.8, 1.7, 0.8]))
                    for i in range(args.lights - 1)]
    t = time.perf_counter()
    lm = bake_light_maps(scene, max_edge=args.max_edge, bounces=3, rays=256, bounce_rays=64, area_samples=16,
                         progress=False)
    print(f"bake: {lm.n_samples} vertices, {lm.n_lights} maps, {time.perf_counter() - t:.1f} s")
    n, N = lm.n_samples, lm.n_lights
    ref = lm.maps.astype(np.float64)
    print(f"\n{'what':<44} {'bytes':>11} {'ratio':>6} {'rel RMS':>9}")
    print(f"{'N separate float32 maps':<44} {ref.size * 4:>11,} {1.0:>6.1f} {0.0:>9.4f}")
    for k, v in ((16, 1), (64, 1), (64, 2)):
        parts, size = [], 0
        for light in range(N):
            one = LightMapData(**lm.geometry(), maps=lm.maps[:, light:light + 1].copy(),
                               lights=[lm.lights[light]])
            c = compress_light_maps(one, clusters=k, vectors=v)
            size += c.payload_bytes()
            parts.append(c.means[c.cluster_ids.astype(np.int64)][:, 0]
                         + np.einsum("ni,nic->nc", c.weights, c.basis[c.cluster_ids.astype(np.int64)][:, :, 0]))
        err = rel(np.stack(parts, axis=1), ref)
        print(f"{f'N separate CPCA maps, K={k} V={v} each':<44} {size:>11,} {ref.size * 4 / size:>6.1f} {err:>9.4f}")
    joint = {}
    for k, v in ((16, 4), (64, 4), (64, 8), (64, 12), (256, 8)):
        c = compress_light_maps(lm, clusters=k, vectors=v)
        m = c.metadata["compression"]
        joint[(k, v)] = c
        print(f"{f'joint CPCA of the {3 * N}-number signal, K={k} V={v}':<44} {m['payload_bytes']:>11,} "
              f"{m['ratio']:>6.1f} {m['rel_rms']:>9.4f}")
    scales = rng.uniform(0, 2, (N, 3)).astype(np.float32)
    c = joint[(64, 8)]
    t_sum = best_time(lambda: light_map_radiance(lm, scales))
    t_cpca = best_time(lambda: light_map_radiance(c, scales))
    print(f"\nrelight, {n} samples, {N} lights: weighted sum of N maps {1e3 * t_sum:.2f} ms, joint CPCA (K=64, V=8) "
          f"{1e3 * t_cpca:.2f} ms, ratio {t_cpca / t_sum:.2f}")
    print(f"  error of the relit picture (random intensities): {rel(light_map_radiance(c, scales), light_map_radiance(lm, scales)):.4f}")
    print(f"load average at end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
